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

use super::constraints::{constraints, neighbourhood, sources, Constraint, ConstraintType};
use crate::exact::interval::PREC;
use crate::exact::Ef;
use crate::exact::{Interval, Sign};
use crate::geom::Point;
use crate::mesh::Triangulation;
use rug::{Integer, Rational};

/// Distance from p to the curve g = 0, enclosed.
pub fn distance_to_curve(g: &crate::geom::gcircle::GCircle, p: &Point) -> Interval {
    match (g.center(), g.radius2()) {
        (Some(c), Some(t)) => {
            let s = Rational::from(&p.x - &c.x).square() + Rational::from(&p.y - &c.y).square();
            let num = Interval::point(&Rational::from(&s - &t).abs());
            let den = Interval::point(&s).sqrt().add(&Interval::point(&t).sqrt());
            num.div(&den).unwrap_or_else(Interval::zero)
        }
        _ => {
            let v = g.value_at(p).abs();
            let n2 = Integer::from(g.bx.square_ref()) + Integer::from(g.by.square_ref());
            let den = Interval::of_integer(&n2, PREC).sqrt();
            Interval::point(&v).div(&den).unwrap_or_else(Interval::zero)
        }
    }
}

/// ρ(P) and whether P is on the boundary of its free region (some
/// constraint vanishes at P; then ρ = [0, 0] exactly).
pub fn stability_radius(constraints: &[Constraint], p: &Point) -> (Interval, bool) {
    if constraints.iter().any(|c| c.g.sign_at(p) != Sign::Positive) {
        return (Interval::zero(), true);
    }
    let rho = constraints
        .iter()
        .map(|c| distance_to_curve(&c.g, p))
        .reduce(|a, b| a.min(&b))
        .unwrap_or_else(|| Interval::infinite(PREC));
    (rho, false)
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
            let two_d = Ef::exact(2.0) * d;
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

/// ρ(P) in f64 with certified bounds, straight from the coordinates (no
/// exact arithmetic): `None` when any decision is beyond the filter
/// (then [`stability_radius`] on the exact constraints decides).
pub fn stability_radius_fast(t: &Triangulation, v: u32) -> Option<([f64; 2], bool)> {
    star_radius(t, v).or_else(|| general_radius(t, v))
}

/// The fast path for a node whose link is closed (not on the hull) and of
/// degree at most 32, without allocation: one walk round the star gives
/// the link x_0..x_{k-1} and, across each limit edge x_j x_{j+1}, the far
/// vertex w_j (dest of next of the twin of the edge). The sources are
/// those of `constraints::sources`: lateral (x_{j-1}, x_j, x_{j+1}),
/// radial (x_{j+1}, x_j, w_j) or hull edge (x_j, x_{j+1}) when w_j is the
/// ghost, and orientation (x_j, x_{j+1}).
fn star_radius(t: &Triangulation, v: u32) -> Option<([f64; 2], bool)> {
    use crate::mesh::dcel::{next, GHOST};
    if !t.is_vertex(v) {
        return None;
    }
    let d = t.dcel();
    let mut link = [0u32; 32];
    let mut far = [0u32; 32];
    let mut k = 0;
    for e in d.outgoing(v) {
        if k == 32 {
            return None;
        }
        let x = d.dest(e);
        if x == GHOST {
            return None; // a hull node
        }
        link[k] = x;
        far[k] = d.dest(next(d.twin(next(e))));
        k += 1;
    }
    let pts = t.points();
    let pv = pts.ef(v);
    let rel = |i: u32| {
        let q = pts.ef(i);
        [q[0] - pv[0], q[1] - pv[1]]
    };
    let (mut lo, mut hi) = (f64::INFINITY, f64::INFINITY);
    let mut take = |ty: ConstraintType, p: &[[Ef; 2]]| -> Option<()> {
        let (dist, holds) = source_distance(ty, p)?;
        if !holds {
            return None;
        }
        let margin = dist.e * (1.0 + 1.0 / (1u64 << 20) as f64);
        lo = lo.min((dist.v - margin).max(0.0).next_down().max(0.0));
        hi = hi.min((dist.v + margin).next_up());
        Some(())
    };
    for j in 0..k {
        let (xp, x, xn) = (link[(j + k - 1) % k], link[j], link[(j + 1) % k]);
        take(ConstraintType::Lateral, &[rel(xp), rel(x), rel(xn)])?;
        let w = far[j];
        if w == GHOST {
            take(ConstraintType::HullEdge, &[rel(x), rel(xn)])?;
        } else {
            take(ConstraintType::Radial, &[rel(xn), rel(x), rel(w)])?;
        }
        take(ConstraintType::Orientation, &[rel(x), rel(xn)])?;
    }
    Some(([lo, hi], false))
}

/// The fast path through the general source list (hull nodes, high degree).
fn general_radius(t: &Triangulation, v: u32) -> Option<([f64; 2], bool)> {
    let nb = neighbourhood(t, v)?;
    let pts = t.points();
    let ef = |i: u32| {
        let [x, y] = pts.approx(i);
        if pts.is_f64(i) {
            [Ef::exact(x), Ef::exact(y)]
        } else {
            [Ef::rounded(x), Ef::rounded(y)]
        }
    };
    let pv = ef(v);
    let mut lo = f64::INFINITY;
    let mut hi = f64::INFINITY;
    for src in sources(t, &nb) {
        let rel: Vec<[Ef; 2]> = src
            .through
            .iter()
            .map(|&i| {
                let q = ef(i);
                [q[0] - pv[0], q[1] - pv[1]]
            })
            .collect();
        let (d, holds) = source_distance(src.ty, &rel)?;
        if !holds {
            return None;
        }
        let margin = d.e * (1.0 + 1.0 / (1u64 << 20) as f64);
        lo = lo.min((d.v - margin).max(0.0).next_down().max(0.0));
        hi = hi.min((d.v + margin).next_up());
    }
    Some(([lo, hi], false))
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
    let nb = neighbourhood(t, v)?;
    Some(stability_radius(&constraints(t, &nb), &t.points().point(v)))
}
