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
//!   arcs, and an upper bound on the best clearance of any point of R.
//!
//! An unbounded R is cut by a clip box (the node's neighbourhood's
//! bounding box grown by its size on every side), and the result says so.
//! `proofs/centroid-enclosure.md`, `proofs/largest-empty-circle.md`.

use super::constraints::{constraints, neighbourhood, Constraint, NodeKind};
use super::fast_cg::fast_cg;
use super::fast_region::fast_free_region;
use super::free_region::{free_region, free_region_within, FreeRegion, RegionKind};
use super::radius::{stability_radius, stability_radius_bounds, stability_radius_of};
use crate::exact::dyadic::shortest_dyadic_between;
use crate::exact::interval::PREC;
use crate::exact::{simplest_between, to_f64_nearest, Ef, Interval, Sign};
use crate::geom::approx as approx_geom;
use crate::geom::boundary_samples::{cycle_samples, spacing_bound};
use crate::geom::construct::circumcircle;
use crate::geom::gcircle::{ApproxCircle, GCircle};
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
    if method == Method::Cg {
        if let Some(r) = relocate_cg_float_first(t, p, opts) {
            return Some(r);
        }
    }
    relocate_exact(t, p, method, opts)
}

/// The CG relocation by the float-first region and centroid
/// (`fast_cg`); `None` where it steps aside.
pub fn relocate_cg_float_first(t: &Triangulation, p: u32, opts: &Options) -> Option<Relocation> {
    let fr = fast_free_region(t, p)?;
    let nb = neighbourhood(t, p)?;
    let constraints = fr
        .raw_constraints(t, nb.link.len())
        .unwrap_or_else(|| constraints(t, &nb));
    let cg = fast_cg(t, p, &fr, &constraints, opts.precision)?;
    let (rho_before, on_boundary) = stability_radius_bounds(t, p)?;
    if on_boundary {
        return None;
    }
    let mut r = Relocation {
        node: p,
        method: Method::Cg,
        kind: nb.kind,
        constraints,
        clip_box: None,
        centroid: Some(cg.centroid),
        proposed: Some(cg.target),
        inside: cg.inside,
        target: None,
        reason: None,
        rho_before: Interval::of_f64_bounds(rho_before[0], rho_before[1]),
        rho_after: None,
        improves: false,
        lec: None,
    };
    let rho = cg.rho_after.map(|[lo, hi]| Interval::of_f64_bounds(lo, hi));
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
            let (best, detail) = largest_empty_circle(&fr, opts.samples, clip_box.is_some());
            r.lec = detail;
            match best {
                Some(m) => r.proposed = Some(m),
                None => {
                    r.reason =
                        Some("no Voronoi vertex of the samples lies inside the free region".into())
                }
            }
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
fn single_component(fr: &FreeRegion) -> bool {
    fr.components == 1 && fr.curves.len() == fr.used.len()
}

/// For q where every constraint holds strictly: whether it is in P's
/// component. With one component and no clip box, always; else by ray
/// parity (which also checks the clip box's sides).
fn feasible_in_component(fr: &FreeRegion, q: &Point) -> bool {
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
fn component_cycles(fr: &FreeRegion) -> Vec<usize> {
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
/// per piece, in travel order.
fn component_piece_samples(fr: &FreeRegion, cycles: &[usize], s: usize) -> Vec<Vec<Vec<Point>>> {
    cycles
        .iter()
        .map(|&c| {
            cycle_samples(
                &fr.curves,
                &fr.region.vertices,
                &fr.region.cycles[c].pieces,
                s,
            )
        })
        .collect()
}

/// The samples of P's component, one closed polygon per cycle (the outer
/// one counter-clockwise, holes clockwise).
fn component_samples(fr: &FreeRegion, s: usize) -> Vec<Vec<Point>> {
    component_piece_samples(fr, &component_cycles(fr), s)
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

/// Toussaint's largest empty circle of the boundary samples, the centre
/// chosen by certified clearance to the exact arcs. Returns a short
/// rational point near the best centre, and the details.
///
/// The samples S are exact points of the arcs; the Voronoi diagram is
/// that of their nearest doubles S' (fast, still exact predicates), each
/// within e of its sample (e enclosed from the exact difference). Every
/// bound then carries e: dist(x, ∂K) ≤ dist(x, S) ≤ dist(x, S') + e.
fn largest_empty_circle(
    fr: &FreeRegion,
    s: usize,
    clipped: bool,
) -> (Option<Point>, Option<LecDetail>) {
    let cycles = component_cycles(fr);
    let per_cycle = component_piece_samples(fr, &cycles, s);
    let exact: Vec<&Point> = per_cycle.iter().flatten().flatten().collect();
    let mut e2 = Rational::new();
    let mut rounded: Vec<[f64; 2]> = Vec::with_capacity(exact.len());
    for p in &exact {
        let r = [to_f64_nearest(&p.x), to_f64_nearest(&p.y)];
        let dx = Rational::from_f64(r[0]).unwrap_or_default() - &p.x;
        let dy = Rational::from_f64(r[1]).unwrap_or_default() - &p.y;
        let d2 = dx.square() + dy.square();
        if d2 > e2 {
            e2 = d2;
        }
        rounded.push(r);
    }
    let e = Interval::point(&e2).sqrt();
    rounded.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    rounded.dedup();
    let n = rounded.len();
    let Ok(set) = PointSet::from_f64(&rounded) else {
        return (None, None);
    };
    let Ok(dt) = Triangulation::new(set) else {
        return (None, None);
    };
    let spacing = if clipped {
        None
    } else {
        let mut h: Option<Interval> = Some(Interval::zero());
        for (&c, per) in cycles.iter().zip(&per_cycle) {
            let pieces = &fr.region.cycles[c].pieces;
            h = match (
                h,
                spacing_bound(&fr.curves, &fr.region.vertices, pieces, per),
            ) {
                (Some(a), Some(b)) => Some(a.max(&b)),
                _ => None,
            };
        }
        h.map(|h| h.add(&e)) // to the rounded samples
    };
    let approx: Vec<ApproxCircle> = fr
        .constraints
        .iter()
        .map(|c| ApproxCircle::of(&c.g))
        .collect();
    // Voronoi vertices (circumcentres, enclosed in f64): inside K
    // (candidates) or possibly on its closure (they only raise the bound).
    let mut inside: Vec<Candidate> = Vec::new();
    let mut closure_r: f64 = 0.0;
    for tri in dt.triangles() {
        let [a, b, c] = tri.map(|v| dt.points().approx(v).map(Ef::exact));
        let cand = match approx_geom::circumcentre(a, b, c) {
            Some((m, r2)) => {
                let lo = approx_geom::bounds(r2)[0];
                Candidate {
                    m,
                    r: [
                        lo.max(0.0).sqrt().next_down().max(0.0),
                        approx_geom::sqrt_upper(r2),
                    ],
                    exact: None,
                    tri,
                }
            }
            None => {
                let [a, b, c] = tri.map(|v| dt.points().point(v));
                let Some((m, r2)) = circumcircle(&a, &b, &c) else {
                    continue;
                };
                let r = Interval::point(&r2).sqrt().to_f64_pair();
                Candidate {
                    m: [
                        Ef::rounded(to_f64_nearest(&m.x)),
                        Ef::rounded(to_f64_nearest(&m.y)),
                    ],
                    r,
                    exact: Some(m),
                    tri,
                }
            }
        };
        match classify(fr, &approx, &cand, &dt) {
            Some(true) => inside.push(cand),
            Some(false) => {}
            None => closure_r = closure_r.max(cand.r[1]),
        }
    }
    let candidates = inside.len();
    // Largest circles first: a clearance is at most the distance to the
    // samples plus e (they are not in R), so once r + e is below the best
    // clearance's lower end nothing later can win (not for a clipped
    // region: box samples may be in R).
    inside.sort_by(|x, y| y.r[1].total_cmp(&x.r[1]));
    let e_hi = e.to_f64_pair()[1];
    let mut best: Option<(usize, f64)> = None;
    for (k, cand) in inside.iter().enumerate() {
        if !clipped && best.is_some_and(|b| (cand.r[1] + e_hi).next_up() < b.1) {
            break;
        }
        let lo = clearance_lower(fr, &approx, cand);
        if best.is_none_or(|b| lo > b.1) {
            best = Some((k, lo));
        }
    }
    let top = inside.first().map(|c| c.r[1]).unwrap_or(0.0).max(closure_r);
    let optimum_upper = spacing.as_ref().map(|h| {
        h.max(&Interval::point(
            &Rational::from_f64(top).unwrap_or_default(),
        ))
        .add(&e)
    });
    let Some((k, lo)) = best else {
        return (
            None,
            Some(LecDetail {
                samples: n,
                candidates,
                sample_clearance: Interval::infinite(PREC),
                spacing,
                optimum_upper,
            }),
        );
    };
    let cand = &inside[k];
    let f = |x: f64| rug::Float::with_val(PREC, x);
    let detail = LecDetail {
        samples: n,
        candidates,
        sample_clearance: Interval {
            lo: f(cand.r[0]),
            hi: f(cand.r[1]),
        },
        spacing,
        optimum_upper,
    };
    (centre_point(cand, lo, &dt), Some(detail))
}

/// A Voronoi vertex of the rounded samples: its centre enclosed in f64
/// (and exact when the filter could not bound it), and an upper bound on
/// its circumradius.
struct Candidate {
    m: [Ef; 2],
    /// Bounds on the circumradius.
    r: [f64; 2],
    exact: Option<Point>,
    tri: [u32; 3],
}

/// The exact centre of a candidate (computed when needed).
fn exact_centre(cand: &Candidate, dt: &Triangulation) -> Option<Point> {
    if let Some(m) = &cand.exact {
        return Some(m.clone());
    }
    let [a, b, c] = cand.tri.map(|v| dt.points().point(v));
    circumcircle(&a, &b, &c).map(|x| x.0)
}

/// Some(true): the centre is in K; Some(false): certainly not in R's
/// closure; None: otherwise (on the boundary, in another component, or
/// beyond the filter and on the boundary). Exact where the filter is not.
fn classify(
    fr: &FreeRegion,
    approx: &[ApproxCircle],
    cand: &Candidate,
    dt: &Triangulation,
) -> Option<bool> {
    let mut exact: Option<Point> = None;
    let mut all_positive = true;
    for (k, ag) in approx.iter().enumerate() {
        let sg = match ag.eval(&cand.m).sign() {
            Some(s) => s,
            None => {
                if exact.is_none() {
                    exact = exact_centre(cand, dt);
                }
                exact.as_ref().map(|m| fr.constraints[k].g.sign_at(m))?
            }
        };
        match sg {
            Sign::Negative => return Some(false),
            Sign::Zero => all_positive = false,
            Sign::Positive => {}
        }
    }
    if !all_positive {
        return None;
    }
    if single_component(fr) {
        return Some(true);
    }
    let m = exact.or_else(|| exact_centre(cand, dt))?;
    feasible_in_component(fr, &m).then_some(true)
}

/// A certified lower bound on the clearance of a candidate: the filtered
/// distances to every constraint curve, else the exact ones.
fn clearance_lower(fr: &FreeRegion, approx: &[ApproxCircle], cand: &Candidate) -> f64 {
    let mut lo = f64::INFINITY;
    for ag in approx {
        match approx_geom::distance(ag, &cand.m) {
            Some(d) => lo = lo.min(approx_geom::bounds(d)[0]),
            None => {
                let m = Point::new(
                    Rational::from_f64(cand.m[0].v).unwrap_or_default(),
                    Rational::from_f64(cand.m[1].v).unwrap_or_default(),
                );
                // The distance at the centre's approximation, less the
                // approximation's error (distance is 1-Lipschitz).
                let err = cand.m[0].radius().hypot(cand.m[1].radius()) * (1.0 + 1e-15);
                let exact = stability_radius(&fr.constraints, &m).0.to_f64_pair()[0];
                return (exact - err).next_down();
            }
        }
    }
    lo
}

/// A short rational point within ρ·2^-20 per coordinate of the true centre
/// (ρ > 0 its clearance's lower bound): still in K, whose disc of radius ρ
/// about the centre lies in K, and its clearance is at least ρ(1 - 2^-19.5).
/// (The enclosure of the centre is at most half of the tolerance; otherwise
/// the exact centre is used, and returned as it is when ρ is not positive.)
fn centre_point(cand: &Candidate, rho_lo: f64, dt: &Triangulation) -> Option<Point> {
    let delta = rho_lo * 2f64.powi(-21);
    let enc = cand.m[0].radius().max(cand.m[1].radius());
    let (centre, d) = if rho_lo > 0.0 && enc < delta {
        let mid = |k: usize| Rational::from_f64(cand.m[k].v).unwrap_or_default();
        (Point::new(mid(0), mid(1)), delta)
    } else {
        let m = exact_centre(cand, dt)?;
        if rho_lo <= 0.0 {
            return Some(m);
        }
        (m, 2.0 * delta)
    };
    let d = Rational::from_f64(d).unwrap_or_default();
    let near = |v: &Rational| simplest_between(&Rational::from(v - &d), &Rational::from(v + &d));
    Some(Point::new(near(&centre.x), near(&centre.y)))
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
