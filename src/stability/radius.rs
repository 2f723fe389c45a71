//! The stability radius ρ(P): the distance from P to the boundary of its
//! free region, certified as an interval in O(k).
//!
//! ρ(P) = min over the constraint curves of the distance from P to the
//! whole curve (`proofs/stability-radius.md`): the open disc of that radius
//! meets no curve, so every constraint keeps the sign it has at P and the
//! disc lies in R; the segment from P to the nearest curve point x* meets
//! no curve before x*, so x* is in the closure of R but not in R.
//!
//! Distance to a circle with centre c and radius r: |√s - √t| with
//! s = |P - c|², t = r², evaluated as |s - t| / (√s + √t), which has no
//! cancellation. Distance to a line: |g(P)| / |∇g|.

use super::constraints::{
    closed_star, constraints, neighbourhood, sources, ClosedStar, Constraint, ConstraintType,
    MAX_STAR,
};
use super::fast_region::Src;
use super::star_radius::{self, extent, Bounds, Triple, NARROW};
use crate::exact::interval::PREC;
use crate::exact::Ef;
use crate::exact::{Interval, Sign};
use crate::geom::approx::ef_point;
use crate::geom::gcircle::ApproxCircle;
use crate::geom::Point;
use crate::mesh::Triangulation;
use rug::Integer;

/// Distance from p to the curve g = 0, enclosed (at `PREC` bits).
pub fn distance_to_curve(g: &crate::geom::gcircle::GCircle, p: &Point) -> Interval {
    distance_to_curve_at(g, p, PREC)
}

/// Distance from p to the curve g = 0, enclosed at `prec` bits, in
/// integers: with p = (X, Y)/D (D the least common denominator) and g =
/// a(x² + y²) + bx·x + by·y + c, put G = D²·g(p) = a(X² + Y²) + D(bx X +
/// by Y) + c D², S = (2aX + bx D)² + (2aY + by D)² and T = bx² + by² − 4ac.
/// A circle's centre is m = −b/2a and r² = T/4a², so s = |p − m|² =
/// S/(4a²D²), t = r², s − t = g(p)/a and
///   |s − t| / (√s + √t) = 2|G| / (D (√S + D √T)),
/// without cancellation (both roots are added). A line's distance is
/// |D g(p)| / (D √(bx² + by²)) with D g(p) = bx X + by Y + c D. One exact
/// integer over correctly rounded roots: a few units of 2^-prec wide.
pub fn distance_to_curve_at(g: &crate::geom::gcircle::GCircle, p: &Point, prec: u32) -> Interval {
    let d = Integer::from(p.x.denom().lcm_ref(p.y.denom()));
    let x: Integer = p.x.numer() * Integer::from(&d / p.x.denom());
    let y: Integer = p.y.numer() * Integer::from(&d / p.y.denom());
    let lin = Integer::from(&g.bx * &x) + Integer::from(&g.by * &y);
    let b2 = Integer::from(g.bx.square_ref()) + Integer::from(g.by.square_ref());
    let int = |v: &Integer| Interval::of_integer(v, prec);
    if g.is_line() {
        let num = (lin + Integer::from(&g.c * &d)).abs();
        let den = int(&d).mul(&int(&b2).sqrt());
        return int(&num).div(&den).unwrap_or_else(Interval::zero);
    }
    let r2 = Integer::from(x.square_ref()) + Integer::from(y.square_ref());
    let big_g =
        Integer::from(&g.a * &r2) + Integer::from(&d * &lin) + &g.c * Integer::from(d.square_ref());
    let two_a = Integer::from(&g.a * 2u32);
    let sx = Integer::from(&two_a * &x) + Integer::from(&g.bx * &d);
    let sy = Integer::from(&two_a * &y) + Integer::from(&g.by * &d);
    let big_s = Integer::from(sx.square_ref()) + Integer::from(sy.square_ref());
    let big_t = b2 - Integer::from(&g.a * &g.c) * 4u32;
    let num = int(&(big_g.abs() * 2u32));
    let den = int(&d).mul(&int(&big_s).sqrt().add(&int(&d).mul(&int(&big_t).sqrt())));
    num.div(&den).unwrap_or_else(Interval::zero)
}

/// ρ(P) and whether P is on the boundary of its free region (some
/// constraint vanishes at P; then ρ = [0, 0] exactly).
pub fn stability_radius(constraints: &[Constraint], p: &Point) -> (Interval, bool) {
    // The filter's answer when it is narrow (see `stability_radius_fast`).
    let filtered = filtered_radius(constraints, p).filter(|[lo, hi]| hi - lo <= NARROW * hi);
    if let Some([lo, hi]) = filtered {
        let f = |x: f64| rug::Float::with_val(PREC, x);
        return (
            Interval {
                lo: f(lo),
                hi: f(hi),
            },
            false,
        );
    }
    stability_radius_at(constraints, p, PREC)
}

/// [`stability_radius`] with the exact path's distances at `prec` bits
/// (`precision::stability_radius`).
pub fn stability_radius_at(constraints: &[Constraint], p: &Point, prec: u32) -> (Interval, bool) {
    if constraints.iter().any(|c| c.g.sign_at(p) != Sign::Positive) {
        return (Interval::zero(), true);
    }
    let rho = constraints
        .iter()
        .map(|c| distance_to_curve_at(&c.g, p, prec))
        .reduce(|a, b| a.min(&b))
        .unwrap_or_else(|| Interval::infinite(prec));
    (rho, false)
}

/// ρ at a rational point by the running-error filter on the constraints'
/// coefficients (each scaled by a power of two: the same curve), `None`
/// when any sign or bound is beyond it. For a circle g = a(|q - m|² - r²):
/// s - t = g(p)/a with s = |p - m|², t = r² = |m|² - c/a, and the distance
/// is |s - t|/(√s + √t); for a line |g(p)|/|b|.
fn filtered_radius(constraints: &[Constraint], p: &Point) -> Option<[f64; 2]> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::INFINITY);
    for [l, h] in constraint_enclosures(constraints, p)? {
        lo = lo.min(l);
        hi = hi.min(h);
    }
    Some([lo, hi])
}

/// The f64 enclosure of the distance from p to each constraint's curve,
/// `None` when the filter cannot tell or some constraint does not hold
/// strictly at p (as `filtered_radius`).
pub fn constraint_enclosures(constraints: &[Constraint], p: &Point) -> Option<Vec<[f64; 2]>> {
    let q = ef_point(p);
    constraints
        .iter()
        .map(|c| {
            let g = ApproxCircle::of(&c.g);
            let v = g.eval(&q);
            if v.sign()? != Sign::Positive {
                return None;
            }
            let dist = if c.g.is_line() {
                v.div((g.bx.square() + g.by.square()).sqrt()?)?
            } else {
                let two_a = g.a.twice();
                let m = [(-g.bx).div(two_a)?, (-g.by).div(two_a)?];
                let s = (q[0] - m[0]).square() + (q[1] - m[1]).square();
                let t = m[0].square() + m[1].square() - g.c.div(g.a)?;
                v.div(g.a)?.abs().div(s.sqrt()? + t.sqrt()?)?
            };
            Some(enclosure(dist))
        })
        .collect()
}

/// Certified f64 bounds [lo, hi] of a non-negative enclosed quantity (the
/// radius covers the rounding of the bound itself; lo is clamped at 0).
fn enclosure(d: Ef) -> [f64; 2] {
    let r = d.radius();
    [(d.v - r).max(0.0).next_down().max(0.0), (d.v + r).next_up()]
}

/// The certified distance, in f64, from the origin to the curve of a
/// source whose points are given relative to P (so P is the origin), and
/// whether the constraint certainly holds strictly at P; `None` when the
/// filter cannot tell.
///
/// Circle through a, b, c: centre m = a + (|u|² v⊥ - |v|² u⊥)/(2 u×v)
/// with u = b - a, v = c - a; with s = |m|², t = r² = |m - a|²,
/// s - t = 2 m·a - |a|² and the distance is |s - t| / (√s + √t).
/// g(P) has the sign of orient(a, b, c)·(t - s) for incircle, so the
/// constraint holds strictly iff that product is positive (negated for a
/// radial). Line through a, b: distance |a × b| / |b - a|, and
/// orient(a, b, P) = a × b.
fn source_distance(ty: ConstraintType, p: &[[Ef; 2]]) -> Option<(Ef, bool)> {
    let cross = |u: [Ef; 2], v: [Ef; 2]| u[0] * v[1] - u[1] * v[0];
    match p {
        [a, b, c] => {
            let u = [b[0] - a[0], b[1] - a[1]];
            let v = [c[0] - a[0], c[1] - a[1]];
            let d = cross(u, v);
            let orient = d.sign()?;
            if orient == Sign::Zero {
                return None;
            }
            let (u2, v2) = (u[0].square() + u[1].square(), v[0].square() + v[1].square());
            let two_d = d.twice();
            let mx = a[0] + (v[1] * u2 - u[1] * v2).div(two_d)?;
            let my = a[1] + (u[0] * v2 - v[0] * u2).div(two_d)?;
            let s = mx.square() + my.square();
            let t = (mx - a[0]).square() + (my - a[1]).square();
            let diff = Ef::exact(2.0) * (mx * a[0] + my * a[1]) - (a[0].square() + a[1].square());
            let side = diff.sign()?;
            // incircle(a, b, c, P) > 0 iff P inside (ccw) / outside (cw):
            // inside means s < t, i.e. diff = s - t < 0.
            let inside = side == Sign::Negative;
            let holds_incircle = (orient == Sign::Positive) == inside && side != Sign::Zero;
            let holds = if ty == ConstraintType::Radial {
                !holds_incircle && side != Sign::Zero
            } else {
                holds_incircle
            };
            let dist =
                (if side == Sign::Negative { -diff } else { diff }).div(s.sqrt()? + t.sqrt()?)?;
            Some((dist, holds))
        }
        [a, b] => {
            let g = cross(*a, *b);
            let holds = g.sign()? == Sign::Positive;
            let len = ((b[0] - a[0]).square() + (b[1] - a[1]).square()).sqrt()?;
            let dist = (if holds { g } else { -g }).div(len)?;
            Some((dist, holds))
        }
        _ => None,
    }
}

/// The stability radius a node would have at the point q = base + offset
/// (two f64s; an f64 point when offset is 0) (its
/// constraints do not depend on its position): certified f64 bounds of
/// the least distance from q to the sources' curves, and whether every
/// constraint certainly holds strictly at q; `None` when the filter cannot
/// tell (then the exact constraints decide).
pub fn radius_at(
    t: &Triangulation,
    sources: &[Src],
    base: [f64; 2],
    offset: [f64; 2],
) -> Option<([f64; 2], bool)> {
    let pts = t.points();
    // q = base + offset: each point minus base (one rounding), then minus
    // the offset (a second; none when it is 0).
    let (q, z) = (base.map(Ef::exact), offset.map(Ef::exact));
    let shifted = offset != [0.0; 2];
    let rel = |id: u32| {
        let a = pts.ef(id);
        let d = [a[0] - q[0], a[1] - q[1]];
        if shifted {
            [d[0] - z[0], d[1] - z[1]]
        } else {
            d
        }
    };
    let (mut lo, mut hi, mut all) = (f64::INFINITY, f64::INFINITY, true);
    for s in sources {
        let mut p = [[Ef::exact(0.0); 2]; 3];
        for (k, &id) in s.through().iter().enumerate() {
            p[k] = rel(id);
        }
        let (d, holds) = source_distance(s.ty, &p[..s.through().len()])?;
        let [l, h] = enclosure(d);
        lo = lo.min(l);
        hi = hi.min(h);
        all &= holds;
    }
    Some(([lo, hi], all))
}

/// ρ(P) in f64 with certified bounds, straight from the coordinates (no
/// exact arithmetic): `None` when any decision is beyond the filter, or
/// when its enclosure is wider than `NARROW` (2^-24) relatively (a ρ far below
/// the size of the star, near a degeneracy: f64 gives it only to a few
/// ulps of the coordinates); then [`stability_radius`] on the exact
/// constraints decides, to MPFR's precision.
pub fn stability_radius_fast(t: &Triangulation, v: u32) -> Option<([f64; 2], bool)> {
    star_radius(t, v)
        .or_else(|| general_radius(t, v))
        .filter(|([lo, hi], _)| hi - lo <= NARROW * hi)
}

/// The fast path for a node whose link is closed (not on the hull) and of
/// degree at most 32, without allocation: one walk round the star gives
/// the link x_0..x_{k-1} and, across each limit edge x_j x_{j+1}, the far
/// vertex w_j (dest of next of the twin of the edge). The sources are
/// those of `constraints::sources`: lateral (x_{j-1}, x_j, x_{j+1}),
/// radial (x_{j+1}, x_j, w_j) or hull edge (x_j, x_{j+1}) when w_j is the
/// ghost, and orientation (x_j, x_{j+1}). Each is decided and enclosed by
/// the star's static bounds (`star_radius`), or else by the running-error
/// filter; the minimum of enclosures [l_i, h_i] is in [min l_i, min h_i].
fn star_radius(t: &Triangulation, v: u32) -> Option<([f64; 2], bool)> {
    let least = |e: &StarEnclosures| {
        e.enclosures[..3 * e.star.k]
            .iter()
            .fold([f64::INFINITY; 2], |[lo, hi], [l, h]| {
                [lo.min(*l), hi.min(*h)]
            })
    };
    let [mut lo, mut hi] = least(&star_enclosures(t, v, 0.0)?);
    if hi - lo > NARROW * hi {
        // A second pass, narrowing every enclosure that reaches below the
        // least upper bound (filtered), when the first leaves ρ wide.
        [lo, hi] = least(&star_enclosures(t, v, hi)?);
    }
    Some(([lo, hi], false))
}

/// Every source's enclosure of a closed star (`star_enclosures`): source r
/// of spoke j (0 lateral, 1 radial, 2 orientation) at index 3j + r.
pub struct StarEnclosures {
    pub star: ClosedStar,
    pub enclosures: [[f64; 2]; 3 * MAX_STAR],
}

impl StarEnclosures {
    /// The points of source 3j + r, as `constraints::sources` lists them.
    pub fn through(&self, index: usize) -> Vec<u32> {
        let ClosedStar { k, link, far } = &self.star;
        let j = index / 3;
        let (xp, x, xn) = (link[(j + k - 1) % k], link[j], link[(j + 1) % k]);
        match index % 3 {
            0 => vec![xp, x, xn],
            1 => vec![xn, x, far[j]],
            _ => vec![x, xn],
        }
    }
}

/// The enclosures of the distance from P to each of its sources, for a
/// node whose link is closed (not on the hull), every star point an f64
/// and no far vertex the ghost: each decided and enclosed by the star's
/// static bounds (`star_radius`), or else, and wherever the static
/// enclosure's lower end is below `reach`, by the running-error filter.
/// `None` when a sign is beyond both, or a constraint fails at P.
pub fn star_enclosures(t: &Triangulation, v: u32, reach: f64) -> Option<StarEnclosures> {
    use crate::mesh::dcel::GHOST;
    let star = closed_star(t, v)?;
    let ClosedStar { k, link, far } = star;
    let pts = t.points();
    if !pts.is_f64(v) {
        return None;
    }
    let mut lx = [[0.0f64; 2]; 33];
    let mut fx = [[0.0f64; 2]; 32];
    for j in 0..k {
        let (x, w) = (link[j], far[j]);
        if !pts.is_f64(x) || w == GHOST || !pts.is_f64(w) {
            return None;
        }
        lx[j] = pts.approx(x);
        fx[j] = pts.approx(w);
    }
    lx[k] = lx[0];
    let p = pts.approx(v);
    let bounds = Bounds::of(extent(p, &lx[..k]).max(extent(p, &fx[..k])))?;
    let pv = pts.ef(v);
    // The running-error filter for source r of spoke j (0 lateral, 1
    // radial, 2 orientation), where the static bounds do not decide.
    let filtered = |j: usize, r: usize| -> Option<[f64; 2]> {
        let rel = |i: u32| {
            let q = pts.ef(i);
            [q[0] - pv[0], q[1] - pv[1]]
        };
        let (xp, x, xn, w) = (link[(j + k - 1) % k], link[j], link[(j + 1) % k], far[j]);
        let (dist, holds) = match r {
            0 => source_distance(ConstraintType::Lateral, &[rel(xp), rel(x), rel(xn)]),
            1 => source_distance(ConstraintType::Radial, &[rel(xn), rel(x), rel(w)]),
            _ => source_distance(ConstraintType::Orientation, &[rel(x), rel(xn)]),
        }?;
        holds.then(|| enclosure(dist))
    };
    let mut enclosures = [[f64::INFINITY; 2]; 3 * MAX_STAR];
    let mut xp = lx[k - 1];
    for j in 0..k {
        let (x, xn, w) = (lx[j], lx[j + 1], fx[j]);
        let screened = [
            star_radius::circle(&bounds, p, &Triple::of(xp, x, xn), false),
            star_radius::circle(&bounds, p, &Triple::of(xn, x, w), true),
            star_radius::line(&bounds, p, x, xn),
        ];
        xp = x;
        for (r, s) in screened.into_iter().enumerate() {
            enclosures[3 * j + r] = match s {
                Some(Some([l, h])) if l >= reach => [l, h],
                Some(None) => return None, // P on the boundary (the exact path says so)
                _ => filtered(j, r)?,
            };
        }
    }
    Some(StarEnclosures { star, enclosures })
}

/// The fast path through the general source list (hull nodes, high degree).
fn general_radius(t: &Triangulation, v: u32) -> Option<([f64; 2], bool)> {
    let nb = neighbourhood(t, v)?;
    let mut lo = f64::INFINITY;
    let mut hi = f64::INFINITY;
    for src in sources(t, &nb) {
        let (d, holds) = filtered_source(t, v, &src)?;
        if !holds {
            return None;
        }
        let [l, h] = enclosure(d);
        lo = lo.min(l);
        hi = hi.min(h);
    }
    Some(([lo, hi], false))
}

/// The f64 enclosure of the distance from vertex v to one source's curve
/// (`precision::stability_radius` selects by it); `None` when the filter
/// cannot tell.
pub fn source_enclosure(
    t: &Triangulation,
    v: u32,
    src: &super::constraints::Source,
) -> Option<[f64; 2]> {
    filtered_source(t, v, src).map(|(d, _)| enclosure(d))
}

/// [`source_enclosure`] and whether the constraint certainly holds
/// strictly at v (by the same filter).
pub fn source_enclosure_and_sign(
    t: &Triangulation,
    v: u32,
    src: &super::constraints::Source,
) -> Option<([f64; 2], bool)> {
    filtered_source(t, v, src).map(|(d, holds)| (enclosure(d), holds))
}

/// The distance from vertex v to one source's curve, enclosed at `prec`
/// bits, for f64 points: the curve seen from P (`GCircle::seen_from_f64`:
/// P at the origin, every coordinate an integer on the common scale 2^s,
/// small fixed-width arithmetic, no gcd) has g(P) = c, so with D = 1 the
/// integer formula of [`distance_to_curve_at`] becomes 2|c| / (√S + √T),
/// S = bx² + by², T = S − 4ac, for a circle, and |c| / √S for a line
/// (a = 0: two points, or three on a line), in units of 2^-s. One exact
/// integer over correctly rounded roots: a few units of 2^-prec wide.
/// Points that are not all doubles are taken relative to P exactly and
/// scaled by the least common denominator D of their coordinates
/// (integers Z = D(p − P)), the same formulas in units of 1/D. `None` when
/// the constraint has no curve (the caller's exact path then decides).
pub fn tight_source_distance(
    t: &Triangulation,
    v: u32,
    through: &[u32],
    prec: u32,
) -> Option<Interval> {
    let ([a, bx, by, c], unit) = seen_from(t, v, through)?;
    let int = |x: &Integer| Interval::of_integer(x, prec);
    let s2 = Integer::from(bx.square_ref()) + Integer::from(by.square_ref());
    let unit = int(&unit);
    let abs_c = Integer::from(c.abs_ref());
    let d = if a == 0 {
        int(&abs_c).div(&int(&s2).sqrt())?
    } else {
        let t2 = &s2 - Integer::from(&a * &c) * 4u32;
        let den = int(&s2).sqrt().add(&int(&t2).sqrt());
        int(&(abs_c * 2u32)).div(&den)?
    };
    d.div(&unit)
}

/// The curve through `through` (three points: incircle, two: orient) in
/// integer coordinates centred on vertex v, and the unit: its coefficients
/// [a, bx, by, c] (a positive multiple) in coordinates Z with p = P + Z/u.
fn seen_from(t: &Triangulation, v: u32, through: &[u32]) -> Option<([Integer; 4], Integer)> {
    use crate::geom::gcircle::{incircle_coefficients, orient_coefficients, GCircle};
    let pts = t.points();
    if pts.is_f64(v) && through.iter().all(|&i| pts.is_f64(i)) {
        let f: Vec<[f64; 2]> = through.iter().map(|&i| pts.approx(i)).collect();
        if let Some((g, s)) = GCircle::seen_from_f64(&f, pts.approx(v)) {
            return Some((g, Integer::from(1) << s));
        }
    }
    let p = pts.point(v);
    let rel: Vec<rug::Rational> = through
        .iter()
        .flat_map(|&i| {
            let q = pts.point(i);
            [
                rug::Rational::from(&q.x - &p.x),
                rug::Rational::from(&q.y - &p.y),
            ]
        })
        .collect();
    let unit = rel.iter().fold(Integer::from(1), |l, r| l.lcm(r.denom()));
    let z: Vec<Integer> = rel
        .iter()
        .map(|r| r.numer() * Integer::from(&unit / r.denom()))
        .collect();
    let g = match z.as_slice() {
        [x1, y1, x2, y2, x3, y3] => {
            incircle_coefficients([x1, y1, x2, y2, x3, y3].map(|x| x.clone()), 0)
        }
        [x1, y1, x2, y2] => {
            let [bx, by, c] = orient_coefficients([x1, y1, x2, y2].map(|x| x.clone()), 0);
            [Integer::new(), bx, by, c]
        }
        _ => return None,
    };
    g.iter().any(|x| *x != 0).then_some((g, unit))
}

/// `source_distance` of one source of vertex v, its points relative to v.
fn filtered_source(
    t: &Triangulation,
    v: u32,
    src: &super::constraints::Source,
) -> Option<(Ef, bool)> {
    let pts = t.points();
    let pv = pts.ef(v);
    let rel: Vec<[Ef; 2]> = src
        .through
        .iter()
        .map(|&i| {
            let q = pts.ef(i);
            [q[0] - pv[0], q[1] - pv[1]]
        })
        .collect();
    source_distance(src.ty, &rel)
}

/// ρ(P) for vertex v as certified f64 bounds: the fast path, else the exact
/// interval rounded outwards.
pub fn stability_radius_bounds(t: &Triangulation, v: u32) -> Option<([f64; 2], bool)> {
    if let Some(r) = stability_radius_fast(t, v) {
        return Some(r);
    }
    let (rho, on) = exact_radius(t, v)?;
    let lo = rho.lo.to_f64_round(rug::float::Round::Down);
    let hi = rho.hi.to_f64_round(rug::float::Round::Up);
    Some(([lo, hi], on))
}

/// ρ of every point as certified f64 bounds (and whether P is on the
/// boundary), looked up by input index (`Radii::of`): one pass over the
/// edges (`edge_radii`) through the vertices renumbered in memory order
/// (`Triangulation::memory_renumbering`), so that a face's points are read
/// from memory near the previous face's, on the current rayon pool.
pub fn stability_radii(t: &Triangulation) -> Radii {
    super::edge_radii::edge_radii(t)
}

/// The stability radius of every point, stored in the memory order they
/// were computed in (writing them back by input index would be a random
/// write per point, a tenth of the cost at 10⁶ points): certified bounds
/// `lo`, `hi` and a `flag` (`OFF`, `ON` the boundary, or `NONE`: no vertex).
pub struct Radii {
    pub(super) lo: Vec<f64>,
    pub(super) hi: Vec<f64>,
    pub(super) flag: Vec<u8>,
    /// Input index → position in the three arrays.
    pub(super) new_id: Vec<u32>,
}

impl Radii {
    // Apart from `edge_radii`'s DEFER (1), which the same array holds
    // while the edges are read, so a flag is never read as the other kind.
    pub(super) const OFF: u8 = 0;
    pub(super) const ON: u8 = 2;
    pub(super) const NONE: u8 = 3;

    /// Point v's (by input index): certified bounds and whether P is on
    /// the boundary; `None` for a point that is no vertex.
    pub fn of(&self, v: u32) -> Option<([f64; 2], bool)> {
        let k = *self.new_id.get(v as usize)? as usize;
        match self.flag[k] {
            Radii::NONE => None,
            f => Some(([self.lo[k], self.hi[k]], f == Radii::ON)),
        }
    }

    pub fn len(&self) -> usize {
        self.lo.len()
    }

    pub fn is_empty(&self) -> bool {
        self.lo.is_empty()
    }
}

/// ρ(P) for vertex v: the fast certified path, else exact.
pub fn stability_radius_of(t: &Triangulation, v: u32) -> Option<(Interval, bool)> {
    if let Some(([lo, hi], on)) = stability_radius_fast(t, v) {
        let f = |x: f64| rug::Float::with_val(PREC, x);
        return Some((
            Interval {
                lo: f(lo),
                hi: f(hi),
            },
            on,
        ));
    }
    exact_radius(t, v)
}

/// ρ(P) for vertex v from its exact constraints (`stability_radius`).
fn exact_radius(t: &Triangulation, v: u32) -> Option<(Interval, bool)> {
    let nb = neighbourhood(t, v)?;
    Some(stability_radius(&constraints(t, &nb), &t.points().point(v)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filtered_radius_encloses_the_exact_one() {
        use crate::geom::PointSet;
        use crate::mesh::order::SplitMix64;
        let mut rng = SplitMix64(3);
        let pts: Vec<[f64; 2]> = (0..200).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
        let t = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
        let mut decided = 0;
        for v in 0..200u32 {
            let nb = neighbourhood(&t, v).unwrap();
            let cs = constraints(&t, &nb);
            // P itself, and a rational point near it (not an f64).
            let p = t.points().point(v);
            let near = Point::new(&p.x + rug::Rational::from((1, 3_000_007)), p.y.clone());
            for q in [p, near] {
                let exact = cs
                    .iter()
                    .map(|c| distance_to_curve(&c.g, &q))
                    .reduce(|a, b| a.min(&b))
                    .unwrap();
                let holds = cs.iter().all(|c| c.g.sign_at(&q) == Sign::Positive);
                if let Some([lo, hi]) = filtered_radius(&cs, &q) {
                    decided += 1;
                    assert!(holds, "node {v}");
                    assert!(exact.lo <= hi && lo <= exact.hi, "node {v}: [{lo}, {hi}]");
                    // Absolute coordinates cost digits on short distances.
                    assert!(hi - lo <= 1e-8 * hi, "node {v}: [{lo}, {hi}]");
                }
            }
        }
        assert!(decided >= 390, "{decided}");
    }
}
