//! Relocating a node inside its free region R (the thesis's Algorithms 2
//! and 3), certified.
//!
//! - `Cg`: the centroid of the exact curvilinear region as an interval box
//!   (Green's theorem, `geom::region_area::cycle_moments`), then the
//!   shortest dyadic point of the box, then an exact decision whether it
//!   is in R (P's component). The centroid of a non-convex region can lie
//!   outside it: then no target.
//! - `CgPolygon`: the thesis's method: the polygon Q of rational points
//!   sampled on the arcs (`geom::boundary_samples`) and its exact centroid.
//! - `Lec`: Toussaint's largest empty circle of the samples: the exact
//!   Delaunay triangulation of the samples, its circumcentres (the Voronoi
//!   vertices) inside R ranked by their certified clearance to the exact
//!   arcs, and an upper bound on the best clearance of any point of R
//!   (`lec`).
//!
//! CG and LEC first try the float-first region (`fast_cg`, `fast_lec`:
//! every decision certified in f64, no exact region); where that steps
//! aside, the exact one (`relocate_exact`).
//!
//! An unbounded R is cut by a clip box (the node's neighbourhood's
//! bounding box grown by its size on every side), and the result says so.
//! `proofs/centroid-enclosure.md`, `proofs/largest-empty-circle.md`.

#![warn(missing_docs)]

use super::constraints::{constraints, neighbourhood, Constraint, NodeKind};
use super::fast_cg::fast_cg;
use super::fast_lec::fast_lec;
use super::fast_region::fast_free_region;
use super::free_region::{free_region, free_region_within, FreeRegion, RegionKind};
use super::lec::{largest_empty_circle, sample_schedule, settled};
use super::radius::{stability_radius, stability_radius_bounds, stability_radius_of};
use crate::exact::dyadic::shortest_dyadic_between;
use crate::exact::{to_f64_nearest, Interval, Sign};
use crate::geom::boundary_samples::{cycle_samples, piece_lengths, samples_per_piece, Spread};
use crate::geom::gcircle::GCircle;
use crate::geom::region::{Curve, Located};
use crate::geom::region_area::cycle_moments;
use crate::geom::Point;
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use rug::{Float, Rational};

/// Where a node is moved to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The centre of gravity of its free region (a certified box, a
    /// rational point inside it proposed).
    Cg,
    /// The centre of gravity of the polygon through boundary samples (exact).
    CgPolygon,
    /// The centre of the largest empty circle of its free region (from the
    /// Voronoi vertices of boundary samples).
    Lec,
}

impl Method {
    /// The name the command line and the JSON use.
    pub fn name(self) -> &'static str {
        match self {
            Method::Cg => "cg",
            Method::CgPolygon => "cg-polygon",
            Method::Lec => "lec",
        }
    }
}

/// How a relocation is computed.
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
    /// Number of distinct boundary samples (rational points of the arcs on
    /// the exact path; doubles within a certified distance of them on the
    /// float-first one).
    pub samples: usize,
    /// Voronoi vertices of the samples (circumcentres of their Delaunay
    /// triangles).
    pub voronoi_vertices: usize,
    /// Those examined and found inside K, largest first, until no later
    /// one could win.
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

/// A node's relocation: the target (decided exactly inside its free
/// region), the radii before and after (certified), and what was found.
#[derive(Clone, Debug)]
pub struct Relocation {
    /// The node (its input index).
    pub node: u32,
    /// How the target was found.
    pub method: Method,
    /// Where the node is: interior, next to the hull or on it.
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
    /// ρ at the node's position (certified).
    pub rho_before: Interval,
    /// ρ at the target: its certified clearance to the exact arcs.
    pub rho_after: Option<Interval>,
    /// Certainly more stable than P: rho_after.lo > rho_before.hi.
    pub improves: bool,
    /// What the largest-empty-circle search found (lec only).
    pub lec: Option<LecDetail>,
}

/// Relocates node p by `method`; `None` when p is not a vertex.
pub fn relocate(t: &Triangulation, p: u32, method: Method, opts: &Options) -> Option<Relocation> {
    relocate_float_first(t, p, method, opts).or_else(|| relocate_exact(t, p, method, opts))
}

/// The CG or LEC relocation from the float-first region (`fast_cg`,
/// `fast_lec`); `None` where it steps aside (and for `CgPolygon`, whose
/// polygon is rational by definition).
pub fn relocate_float_first(
    t: &Triangulation,
    p: u32,
    method: Method,
    opts: &Options,
) -> Option<Relocation> {
    if method == Method::CgPolygon {
        return None;
    }
    let fr = fast_free_region(t, p)?;
    let nb = neighbourhood(t, p)?;
    let constraints = fr
        .raw_constraints(t, nb.link.len())
        .unwrap_or_else(|| constraints(t, &nb));
    let (centroid, decided, lec) = if method == Method::Cg {
        let cg = fast_cg(t, p, &fr, &constraints, opts.precision)?;
        (Some(cg.centroid), cg.decided, None)
    } else {
        let l = fast_lec(t, p, &fr, &constraints, opts.samples)?;
        (None, l.decided, Some(l.detail))
    };
    let (rho_before, on_boundary) = stability_radius_bounds(t, p)?;
    if on_boundary {
        return None;
    }
    let mut r = Relocation {
        node: p,
        method,
        kind: nb.kind,
        constraints,
        clip_box: None,
        centroid,
        proposed: Some(decided.target),
        inside: decided.inside,
        target: None,
        reason: None,
        rho_before: Interval::of_f64_bounds(rho_before[0], rho_before[1]),
        rho_after: None,
        improves: false,
        lec,
    };
    let rho = decided.rho.map(|[lo, hi]| Interval::of_f64_bounds(lo, hi));
    judge(&mut r, rho);
    Some(r)
}

/// Relocation through the exact free region (every method).
pub fn relocate_exact(
    t: &Triangulation,
    p: u32,
    method: Method,
    opts: &Options,
) -> Option<Relocation> {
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
        r.reason =
            Some("the free region is empty: P is on its boundary and it has no interior".into());
        return Some(r);
    }
    let origin = t.points().point(p);
    match method {
        Method::Cg => {
            r.centroid = centroid_box(&fr, &origin, opts.precision);
            match &r.centroid {
                Some([x, y]) => {
                    r.proposed = shortest(x).zip(shortest(y)).map(|(x, y)| Point::new(x, y))
                }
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
            // The first settled attempt, else the last with a target.
            let mut best: Option<(Point, Option<LecDetail>, Option<Interval>)> = None;
            for s in sample_schedule(opts.samples) {
                let (q, detail) = largest_empty_circle(&fr, s, clip_box.is_some());
                let Some(q) = q else {
                    r.lec = detail; // what the last attempt without a target saw
                    continue;
                };
                let rho = in_component(&fr, &q).then(|| stability_radius(&fr.constraints, &q).0);
                let upper = detail.as_ref().and_then(|d| d.optimum_upper.as_ref());
                let done = rho
                    .as_ref()
                    .is_some_and(|c| settled(c.to_f64_pair()[0], upper));
                best = Some((q, detail, rho));
                if done {
                    break;
                }
            }
            let Some((q, detail, rho)) = best else {
                r.reason =
                    Some("no Voronoi vertex of the samples lies inside the free region".into());
                return Some(r);
            };
            (r.proposed, r.lec, r.inside) = (Some(q), detail, rho.is_some());
            judge(&mut r, rho);
            return Some(r);
        }
    }
    if let Some(q) = &r.proposed {
        r.inside = in_component(&fr, q);
        let rho = r.inside.then(|| stability_radius(&fr.constraints, q).0);
        judge(&mut r, rho);
    }
    Some(r)
}

/// Target, improvement and reason from the exact decision `r.inside` and
/// the target's certified radius (`Some` when inside).
fn judge(r: &mut Relocation, rho: Option<Interval>) {
    let Some(q) = &r.proposed else { return };
    match rho {
        Some(rho) if r.inside => {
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
        }
        _ => {
            if r.reason.is_none() {
                r.reason = Some(format!(
                    "the {} lies outside the free region",
                    if r.method == Method::Lec {
                        "centre"
                    } else {
                        "centroid"
                    }
                ));
            }
        }
    }
}

/// Whether q lies in the free region's component of P: every constraint
/// strictly positive at q (exact), and q located in P's cycle.
pub fn in_component(fr: &FreeRegion, q: &Point) -> bool {
    fr.constraints
        .iter()
        .all(|c| c.g.sign_at(q) == Sign::Positive)
        && feasible_in_component(fr, q)
}

/// One feasible component and no clip box: every point where all
/// constraints hold is in P's component.
pub(super) fn single_component(fr: &FreeRegion) -> bool {
    fr.components == 1 && fr.curves.len() == fr.used.len()
}

/// For q where every constraint holds strictly: whether it is in P's
/// component. With one component and no clip box, always; else by ray
/// parity (which also checks the clip box's sides).
pub(super) fn feasible_in_component(fr: &FreeRegion, q: &Point) -> bool {
    match fr.cycle {
        Some(_) if single_component(fr) => true,
        Some(k) => fr.region.locate(&fr.curves, q) == Located::Cycle(k),
        None => false,
    }
}

/// The clip box of an unbounded region and its four lines (box on their left).
fn clip_box_of(t: &Triangulation, p: u32) -> ([Rational; 4], Vec<Curve>) {
    let pts = t.points();
    let mut ids: Vec<u32> = t
        .neighbours(p)
        .into_iter()
        .filter(|&v| v != GHOST)
        .collect();
    ids.push(p);
    let first = pts.point(ids[0]);
    let (mut x0, mut y0, mut x1, mut y1) =
        (first.x.clone(), first.y.clone(), first.x.clone(), first.y);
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

/// The cycles of P's component: its boundary and its holes.
pub(super) fn component_cycles(fr: &FreeRegion) -> Vec<usize> {
    let Some(k) = fr.cycle else { return Vec::new() };
    let mut v = vec![k];
    v.extend(fr.region.holes_of(&fr.curves, k));
    v
}

/// The shortest dyadic point of a certified interval (its bounds are
/// dyadic, so there is one).
fn shortest(i: &Interval) -> Option<Rational> {
    shortest_dyadic_between(&i.lo.to_rational()?, &i.hi.to_rational()?)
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
                diam = diam.max(
                    2.0 * to_f64_nearest(&fr.curves[i].g.radius2().unwrap_or_default()).sqrt(),
                );
            }
        }
    }
    if lo[0].is_finite() {
        diam = diam.max(hi[0] - lo[0]).max(hi[1] - lo[1]);
    }
    let tol = Float::with_val(64, diam) >> bits;
    let (ox, oy) = (Interval::point(&origin.x), Interval::point(&origin.y));
    let mut last = None;
    for (exact, prec) in [
        (false, 64),
        (true, 128),
        (true, 256),
        (true, 512),
        (true, 1024),
        (true, 4096),
    ] {
        let mut sum: Option<[Interval; 3]> = None;
        for &c in &cycles {
            let Some(m) = cycle_moments(
                &fr.curves,
                verts,
                &fr.region.cycles[c].pieces,
                origin,
                exact,
                prec,
            ) else {
                sum = None;
                break;
            };
            sum = Some(match sum {
                None => m,
                Some(s) => [s[0].add(&m[0]), s[1].add(&m[1]), s[2].add(&m[2])],
            });
        }
        let Some([a, mx, my]) = sum else { continue };
        let (Some(cx), Some(cy)) = (mx.div(&a), my.div(&a)) else {
            continue;
        };
        let done = cx.width() <= tol && cy.width() <= tol;
        last = Some([cx.add(&ox), cy.add(&oy)]);
        if done {
            break;
        }
    }
    // Bounds rounded outwards to f64 when the box stays narrow enough: then
    // its shortest dyadic is an f64, as on the float-first path, and the
    // moved point set stays an f64 point set.
    last.map(|b| {
        let f = b.clone().map(|i| {
            Interval::of_f64_bounds(
                i.lo.to_f64_round(rug::float::Round::Down),
                i.hi.to_f64_round(rug::float::Round::Up),
            )
        });
        if f.iter().all(|i| i.width() <= tol) {
            f
        } else {
            b
        }
    })
}

/// The samples of P's component per cycle (its boundary, then its holes),
/// per piece, in travel order, `s` spread over the pieces by `spread`.
pub(super) fn component_piece_samples(
    fr: &FreeRegion,
    cycles: &[usize],
    s: usize,
    spread: Spread,
) -> Vec<Vec<Vec<Point>>> {
    let (curves, vertices) = (&fr.curves, &fr.region.vertices);
    let pieces = |c: usize| &fr.region.cycles[c].pieces[..];
    let counts: Vec<Vec<usize>> = match spread {
        Spread::EveryPiece => cycles.iter().map(|&c| vec![s; pieces(c).len()]).collect(),
        Spread::EvenSpacing => {
            let lengths: Vec<Vec<f64>> = cycles
                .iter()
                .map(|&c| piece_lengths(curves, vertices, pieces(c)))
                .collect();
            let longest = lengths.iter().flatten().copied().fold(0.0, f64::max);
            lengths
                .iter()
                .map(|l| samples_per_piece(l, longest, s))
                .collect()
        }
    };
    cycles
        .iter()
        .zip(&counts)
        .map(|(&c, k)| cycle_samples(curves, vertices, pieces(c), k))
        .collect()
}

/// The samples of P's component, one closed polygon per cycle (the outer
/// one counter-clockwise, holes clockwise).
fn component_samples(fr: &FreeRegion, s: usize) -> Vec<Vec<Point>> {
    component_piece_samples(fr, &component_cycles(fr), s, Spread::EveryPiece)
        .into_iter()
        .map(|per| per.into_iter().flatten().collect())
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
            let (px, py) = (
                Rational::from(&p.x - &base.x),
                Rational::from(&p.y - &base.y),
            );
            let (qx, qy) = (
                Rational::from(&q.x - &base.x),
                Rational::from(&q.y - &base.y),
            );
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

/// A neighbour whose stability radius changed with the move.
#[derive(Clone, Debug)]
pub struct NeighbourChange {
    /// The neighbour (its input index).
    pub node: u32,
    /// Its ρ before the move (certified).
    pub before: Interval,
    /// Its ρ after the move (certified).
    pub after: Interval,
}

/// The neighbours of the moved node with their stability radius before and
/// after the move (same connectivity: the target is in R).
pub fn neighbour_changes(t: &Triangulation, r: &Relocation) -> Vec<NeighbourChange> {
    let Some(q) = &r.target else {
        return Vec::new();
    };
    let Ok(moved) = t.with_moved_point(r.node, q.clone()) else {
        return Vec::new();
    };
    t.neighbours(r.node)
        .into_iter()
        .filter(|&v| v != GHOST)
        .filter_map(|v| {
            let before = stability_radius_of(t, v)?.0;
            let after = stability_radius_of(&moved, v)?.0;
            Some(NeighbourChange {
                node: v,
                before,
                after,
            })
        })
        .collect()
}
