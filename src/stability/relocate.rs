//! Relocating a node inside its free region R (the thesis's Algorithms 2
//! and 3), certified.
//!
//! - `Cg`: the centroid of the exact curvilinear region as an interval box
//!   (Green's theorem, `geom::region_area::cycle_moments`), then the
//!   simplest rational point of the box, then an exact decision whether it
//!   is in R (P's component). The centroid of a non-convex region can lie
//!   outside it: then no target.
//! - `CgPolygon`: the thesis's method: the polygon Q of rational points
//!   sampled on the arcs (`geom::boundary_samples`) and its exact centroid.
//! - `Lec`: Toussaint's largest empty circle of the samples: the exact
//!   Delaunay triangulation of the samples, its circumcentres (the Voronoi
//!   vertices) inside R ranked by their certified clearance to the exact
//!   arcs, and an upper bound on the best clearance of any point of R.
//!
//! An unbounded R is cut by a clip box (the node's neighbourhood's
//! bounding box grown by its size on every side), and the result says so.
//! `proofs/centroid-enclosure.md`, `proofs/largest-empty-circle.md`.

use super::constraints::{Constraint, NodeKind};
use super::free_region::{free_region, free_region_within, FreeRegion, RegionKind};
use super::radius::{stability_radius, stability_radius_of};
use crate::exact::interval::PREC;
use crate::exact::{simplest_between, Interval, Sign};
use crate::geom::boundary_samples::{cycle_samples, spacing_bound};
use crate::geom::construct::circumcircle;
use crate::geom::gcircle::GCircle;
use crate::geom::region::{Curve, Located};
use crate::geom::region_area::cycle_moments;
use crate::geom::{Point, PointSet};
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use rug::{Float, Rational};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    Cg,
    CgPolygon,
    Lec,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Cg => "cg",
            Method::CgPolygon => "cg-polygon",
            Method::Lec => "lec",
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Sample points per boundary piece (cg-polygon, lec).
    pub samples: usize,
    /// The centroid box is at most 2^-precision times the region's diameter wide.
    pub precision: u32,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            samples: 16,
            precision: 40,
        }
    }
}

/// What the largest-empty-circle method found.
#[derive(Clone, Debug)]
pub struct LecDetail {
    /// Number of rational boundary samples.
    pub samples: usize,
    /// Voronoi vertices of the samples inside R.
    pub candidates: usize,
    /// The chosen centre's distance to the nearest sample (Toussaint's
    /// measure; can overstate the true clearance).
    pub sample_clearance: Interval,
    /// Every boundary point is within `spacing.hi` of a sample.
    pub spacing: Option<Interval>,
    /// The best clearance any point of R has is at most `optimum_upper.hi`
    /// (`None` for a clipped region, whose clearance may be unbounded).
    pub optimum_upper: Option<Interval>,
}

#[derive(Clone, Debug)]
pub struct Relocation {
    pub node: u32,
    pub method: Method,
    pub kind: NodeKind,
    /// Every constraint of the node (they do not depend on its position).
    pub constraints: Vec<Constraint>,
    /// [xmin, ymin, xmax, ymax] of the clip box, for an unbounded region.
    pub clip_box: Option<[Rational; 4]>,
    /// The centroid (cg: a certified box; cg-polygon: an exact point, as
    /// degenerate intervals).
    pub centroid: Option<[Interval; 2]>,
    /// The rational point proposed.
    pub proposed: Option<Point>,
    /// Whether the proposed point lies in R (P's component), decided exactly.
    pub inside: bool,
    /// The proposed point when inside.
    pub target: Option<Point>,
    /// Why there is no target, or why it is no improvement.
    pub reason: Option<String>,
    pub rho_before: Interval,
    /// ρ at the target: its certified clearance to the exact arcs.
    pub rho_after: Option<Interval>,
    /// Certainly more stable than P: rho_after.lo > rho_before.hi.
    pub improves: bool,
    pub lec: Option<LecDetail>,
}

/// Relocates node p by `method`; `None` when p is not a vertex.
pub fn relocate(t: &Triangulation, p: u32, method: Method, opts: &Options) -> Option<Relocation> {
    let mut fr = free_region(t, p, RegionKind::Free)?;
    let mut clip_box = None;
    if !fr.bounded && fr.components > 0 && !fr.region.opposed {
        let (b, lines) = clip_box_of(t, p);
        fr = free_region_within(t, p, RegionKind::Free, lines)?;
        clip_box = Some(b);
    }
    let mut r = Relocation {
        node: p,
        method,
        kind: fr.kind,
        constraints: fr.constraints.clone(),
        clip_box: clip_box.clone(),
        centroid: None,
        proposed: None,
        inside: false,
        target: None,
        reason: None,
        rho_before: fr.stability_radius.clone(),
        rho_after: None,
        improves: false,
        lec: None,
    };
    if fr.cycle.is_none() {
        r.reason = Some("the free region is empty: P is on its boundary and it has no interior".into());
        return Some(r);
    }
    let origin = t.points().point(p);
    match method {
        Method::Cg => {
            r.centroid = centroid_box(&fr, &origin, opts.precision);
            match &r.centroid {
                Some([x, y]) => r.proposed = Some(Point::new(simplest(x), simplest(y))),
                None => r.reason = Some("the centroid could not be enclosed".into()),
            }
        }
        Method::CgPolygon => match polygon_centroid(&fr, opts.samples) {
            Some(c) => {
                r.centroid = Some([Interval::point(&c.x), Interval::point(&c.y)]);
                r.proposed = Some(c);
            }
            None => r.reason = Some("the sampled polygon has no area".into()),
        },
        Method::Lec => {
            let (best, detail) = largest_empty_circle(&fr, opts.samples, clip_box.is_some());
            r.lec = detail;
            match best {
                Some((m, clearance)) => r.proposed = Some(shorten(&m, &clearance)),
                None => r.reason = Some("no Voronoi vertex of the samples lies inside the free region".into()),
            }
        }
    }
    if let Some(q) = &r.proposed {
        r.inside = in_component(&fr, q);
        if r.inside {
            let rho = stability_radius(&fr.constraints, q).0;
            r.improves = r.rho_before.below(&rho);
            if !r.improves {
                r.reason = Some(if rho.below(&r.rho_before) {
                    "the target is less stable than the current position".into()
                } else {
                    "the target is not certainly more stable than the current position".into()
                });
            }
            r.rho_after = Some(rho);
            r.target = Some(q.clone());
        } else if r.reason.is_none() {
            r.reason = Some(format!("the {} lies outside the free region", if method == Method::Lec { "centre" } else { "centroid" }));
        }
    }
    Some(r)
}

/// Whether q lies in the free region's component of P: every constraint
/// strictly positive at q (exact), and q located in P's cycle.
pub fn in_component(fr: &FreeRegion, q: &Point) -> bool {
    fr.constraints.iter().all(|c| c.g.sign_at(q) == Sign::Positive)
        && fr.cycle.is_some_and(|k| fr.region.locate(&fr.curves, q) == Located::Cycle(k))
}

/// The clip box of an unbounded region and its four lines (box on their left).
fn clip_box_of(t: &Triangulation, p: u32) -> ([Rational; 4], Vec<Curve>) {
    let pts = t.points();
    let mut ids: Vec<u32> = t.neighbours(p).into_iter().filter(|&v| v != GHOST).collect();
    ids.push(p);
    let first = pts.point(ids[0]);
    let (mut x0, mut y0, mut x1, mut y1) = (first.x.clone(), first.y.clone(), first.x.clone(), first.y);
    for &v in &ids[1..] {
        let q = pts.point(v);
        if q.x < x0 {
            x0 = q.x.clone();
        }
        if q.x > x1 {
            x1 = q.x.clone();
        }
        if q.y < y0 {
            y0 = q.y.clone();
        }
        if q.y > y1 {
            y1 = q.y;
        }
    }
    let w = Rational::from(&x1 - &x0).max(Rational::from(&y1 - &y0));
    let (x0, y0, x1, y1) = (x0 - &w, y0 - &w, x1 + &w, y1 + &w);
    let corners = [
        Point::new(x0.clone(), y0.clone()),
        Point::new(x1.clone(), y0.clone()),
        Point::new(x1.clone(), y1.clone()),
        Point::new(x0.clone(), y1.clone()),
    ];
    let lines = (0..4)
        .map(|k| {
            let (a, b) = (&corners[k], &corners[(k + 1) % 4]);
            let d = [Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y)];
            Curve {
                g: GCircle::line_through(a, &d).expect("a box side is a line"),
                anchor: a.clone(),
                known: Vec::new(),
            }
        })
        .collect();
    ([x0, y0, x1, y1], lines)
}

/// A short rational point within c/2^20 (per coordinate) of the centre m
/// of clearance c: still in R (the disc of radius ρ(m) about m is), and
/// its clearance is at least c(1 - 2^-19.5) (ρ is 1-Lipschitz).
fn shorten(m: &Point, c: &Interval) -> Point {
    let Some(lo) = c.lo.to_rational().filter(|l| *l > 0) else { return m.clone() };
    let d = lo >> 20u32;
    let near = |v: &Rational| simplest_between(&Rational::from(v - &d), &Rational::from(v + &d));
    Point::new(near(&m.x), near(&m.y))
}

/// The cycles of P's component: its boundary and its holes.
fn component_cycles(fr: &FreeRegion) -> Vec<usize> {
    let Some(k) = fr.cycle else { return Vec::new() };
    let mut v = vec![k];
    v.extend(fr.region.holes_of(&fr.curves, k));
    v
}

fn simplest(i: &Interval) -> Rational {
    let lo = i.lo.to_rational().unwrap_or_default();
    let hi = i.hi.to_rational().unwrap_or_default();
    simplest_between(&lo, &hi)
}

/// The centroid of P's component as an interval box at most
/// 2^-bits × diameter wide (when reachable): first from the vertices'
/// f64 enclosures, then from their exact values at growing precision.
/// Moments are taken about P, so the box width does not suffer from the
/// size of the coordinates.
pub fn centroid_box(fr: &FreeRegion, origin: &Point, bits: u32) -> Option<[Interval; 2]> {
    let cycles = component_cycles(fr);
    let verts = &fr.region.vertices;
    let mut diam = 0.0f64;
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for &c in &cycles {
        for pc in &fr.region.cycles[c].pieces {
            for v in [pc.from, pc.to].into_iter().flatten() {
                for k in 0..2 {
                    lo[k] = lo[k].min(verts[v].approx[k].v);
                    hi[k] = hi[k].max(verts[v].approx[k].v);
                }
            }
            if let (None, None, Some(i)) = (pc.from, pc.to, pc.curve) {
                diam = diam.max(2.0 * crate::exact::to_f64_nearest(&fr.curves[i].g.radius2().unwrap_or_default()).sqrt());
            }
        }
    }
    if lo[0].is_finite() {
        diam = diam.max(hi[0] - lo[0]).max(hi[1] - lo[1]);
    }
    let tol = Float::with_val(64, diam) >> bits;
    let (ox, oy) = (Interval::point(&origin.x), Interval::point(&origin.y));
    let mut last = None;
    for (exact, prec) in [(false, 64), (true, 128), (true, 256), (true, 512), (true, 1024), (true, 4096)] {
        let mut sum: Option<[Interval; 3]> = None;
        for &c in &cycles {
            let Some(m) = cycle_moments(&fr.curves, verts, &fr.region.cycles[c].pieces, origin, exact, prec) else {
                sum = None;
                break;
            };
            sum = Some(match sum {
                None => m,
                Some(s) => [s[0].add(&m[0]), s[1].add(&m[1]), s[2].add(&m[2])],
            });
        }
        let Some([a, mx, my]) = sum else { continue };
        let (Some(cx), Some(cy)) = (mx.div(&a), my.div(&a)) else { continue };
        let done = cx.width() <= tol && cy.width() <= tol;
        last = Some([cx.add(&ox), cy.add(&oy)]);
        if done {
            break;
        }
    }
    last
}

/// The samples of P's component, one closed polygon per cycle (the outer
/// one counter-clockwise, holes clockwise).
fn component_samples(fr: &FreeRegion, s: usize) -> Vec<Vec<Point>> {
    component_cycles(fr)
        .iter()
        .map(|&c| {
            cycle_samples(&fr.curves, &fr.region.vertices, &fr.region.cycles[c].pieces, s)
                .into_iter()
                .flatten()
                .collect()
        })
        .collect()
}

/// The exact centroid of the sampled polygons (shoelace about the first
/// sample O, to keep the numbers small): with c_i = (p_i - O) ×
/// (p_{i+1} - O), 2A = Σ c_i and the centroid is
/// O + Σ (p_i + p_{i+1} - 2O) c_i / (6A).
pub fn polygon_centroid(fr: &FreeRegion, s: usize) -> Option<Point> {
    let polys = component_samples(fr, s);
    let (mut a2, mut sx, mut sy) = (Rational::new(), Rational::new(), Rational::new());
    let base = polys.first()?.first()?.clone();
    for poly in &polys {
        let n = poly.len();
        for i in 0..n {
            let (p, q) = (&poly[i], &poly[(i + 1) % n]);
            let (px, py) = (Rational::from(&p.x - &base.x), Rational::from(&p.y - &base.y));
            let (qx, qy) = (Rational::from(&q.x - &base.x), Rational::from(&q.y - &base.y));
            let c = Rational::from(&px * &qy) - Rational::from(&py * &qx);
            sx += Rational::from(&px + &qx) * &c;
            sy += Rational::from(&py + &qy) * &c;
            a2 += c;
        }
    }
    if a2 == 0 {
        return None;
    }
    let d = Rational::from(&a2 * 3u32);
    Some(Point::new(sx / &d + &base.x, sy / d + &base.y))
}

/// Toussaint's largest empty circle of the boundary samples, the centre
/// chosen by certified clearance to the exact arcs. Returns the centre and
/// its clearance, and the details.
fn largest_empty_circle(fr: &FreeRegion, s: usize, clipped: bool) -> (Option<(Point, Interval)>, Option<LecDetail>) {
    let polys = component_samples(fr, s);
    let mut all: Vec<Point> = polys.iter().flatten().cloned().collect();
    all.sort_by(|a, b| a.x.cmp(&b.x).then_with(|| a.y.cmp(&b.y)));
    all.dedup();
    let n = all.len();
    let Ok(set) = PointSet::from_points(all.clone()) else { return (None, None) };
    let Ok(dt) = Triangulation::new(set) else { return (None, None) };
    let cycles = component_cycles(fr);
    let spacing = if clipped {
        None
    } else {
        let mut h: Option<Interval> = Some(Interval::zero());
        for &c in &cycles {
            let pieces = &fr.region.cycles[c].pieces;
            let per = cycle_samples(&fr.curves, &fr.region.vertices, pieces, s);
            h = match (h, spacing_bound(&fr.curves, &fr.region.vertices, pieces, &per)) {
                (Some(a), Some(b)) => Some(a.max(&b)),
                _ => None,
            };
        }
        h
    };
    // Voronoi vertices: inside R (candidates) or on its closure (bound only).
    let mut inside: Vec<(Point, Rational)> = Vec::new();
    let mut closure_r2: Option<Rational> = None;
    for tri in dt.triangles() {
        let [a, b, c] = tri.map(|v| dt.points().point(v));
        let Some((m, r2)) = circumcircle(&a, &b, &c) else { continue };
        let signs: Vec<Sign> = fr.constraints.iter().map(|k| k.g.sign_at(&m)).collect();
        if signs.contains(&Sign::Negative) {
            continue;
        }
        if signs.iter().all(|&g| g == Sign::Positive) && in_component(fr, &m) {
            inside.push((m, r2));
        } else if signs.iter().all(|&g| g != Sign::Negative) && closure_r2.as_ref().is_none_or(|x| r2 > *x) {
            closure_r2 = Some(r2.clone());
        }
    }
    let candidates = inside.len();
    // Largest circles first: a clearance is at most the distance to the
    // samples (they are not in R), so once √r² < the best clearance's lower
    // end nothing later can win (not for a clipped region: box samples may be in R).
    inside.sort_by(|a, b| b.1.cmp(&a.1));
    let mut best: Option<(Point, Interval, Rational)> = None;
    let mut top_r2: Option<Rational> = inside.first().map(|c| c.1.clone());
    for (m, r2) in inside {
        let r = Interval::point(&r2).sqrt();
        if !clipped && best.as_ref().is_some_and(|b| r.below(&b.1)) {
            break;
        }
        let clearance = stability_radius(&fr.constraints, &m).0;
        if best.as_ref().is_none_or(|b| clearance.lo > b.1.lo) {
            best = Some((m, clearance, r2));
        }
    }
    if let Some(c) = closure_r2 {
        if top_r2.as_ref().is_none_or(|t| c > *t) {
            top_r2 = Some(c);
        }
    }
    let optimum_upper = match (&spacing, &top_r2) {
        (Some(h), Some(t)) => Some(h.max(&Interval::point(t).sqrt())),
        (Some(h), None) => Some(h.clone()),
        _ => None,
    };
    let Some((m, clearance, r2)) = best else {
        return (None, Some(LecDetail { samples: n, candidates, sample_clearance: Interval::infinite(PREC), spacing, optimum_upper }));
    };
    let detail = LecDetail { samples: n, candidates, sample_clearance: Interval::point(&r2).sqrt(), spacing, optimum_upper };
    (Some((m, clearance)), Some(detail))
}

/// A neighbour whose stability radius changed with the move.
#[derive(Clone, Debug)]
pub struct NeighbourChange {
    pub node: u32,
    pub before: Interval,
    pub after: Interval,
}

/// The neighbours of the moved node with their stability radius before and
/// after the move (same connectivity: the target is in R).
pub fn neighbour_changes(t: &Triangulation, r: &Relocation) -> Vec<NeighbourChange> {
    let Some(q) = &r.target else { return Vec::new() };
    let Ok(moved) = t.with_moved_point(r.node, q.clone()) else { return Vec::new() };
    t.neighbours(r.node)
        .into_iter()
        .filter(|&v| v != GHOST)
        .filter_map(|v| {
            let before = stability_radius_of(t, v)?.0;
            let after = stability_radius_of(&moved, v)?.0;
            Some(NeighbourChange { node: v, before, after })
        })
        .collect()
}
