//! Certified areas of curvilinear cycles by Green's theorem:
//! area = ½ ∮ (x dy - y dx). A segment from u to w contributes
//! ux wy - uy wx; an arc of the circle with centre c and radius r swept
//! through the signed angle Δ from u to w contributes
//! cx (wy - uy) - cy (wx - ux) + r² Δ (substitute x = cx + r cos θ,
//! y = cy + r sin θ and integrate). Only Δ is transcendental: it is
//! enclosed with MPFR's correctly rounded atan2 at the corners of the
//! (cross, dot) box, after the exact position of w relative to u and its
//! antipode has fixed the branch.

use super::curve_order::circle_cmp;
use super::region::{Curve, Piece, Vertex};
use super::Point;
use crate::exact::interval::PREC;
use crate::exact::oneroot::RootPoint;
use crate::exact::{Interval, OneRoot};
use rug::float::Round;
use rug::{Float, Rational};
use std::cmp::Ordering;

/// Signed area of a bounded cycle (positive counter-clockwise).
pub fn cycle_area(curves: &[Curve], vertices: &[Vertex], pieces: &[Piece]) -> Interval {
    // 64 bits give an enclosure far narrower than the f64 pair reported;
    // more only when the branch of an angle needs it.
    let mut prec = 64;
    loop {
        if let Some(a) = area_at(curves, vertices, pieces, prec) {
            return a;
        }
        prec *= 4;
        if prec > 40_000 {
            // Unreachable for distinct vertices; stay certified but wide.
            let inf = Float::with_val(PREC, f64::INFINITY);
            return Interval {
                lo: -inf.clone(),
                hi: inf,
            };
        }
    }
}

fn iv(v: &OneRoot, prec: u32) -> Interval {
    Interval::of_oneroot(v, prec)
}

fn ivr(r: &Rational, prec: u32) -> Interval {
    Interval::of_rational(r, prec)
}

/// Coordinates of a vertex as intervals: from its f64 enclosure while its
/// exact value has not been computed, else from the exact value.
fn coords(v: &Vertex, prec: u32) -> [Interval; 2] {
    if v.is_materialised() {
        let p = v.point();
        [iv(&p.x, prec), iv(&p.y, prec)]
    } else {
        [Interval::of_ef(v.approx[0], prec), Interval::of_ef(v.approx[1], prec)]
    }
}

fn area_at(curves: &[Curve], vertices: &[Vertex], pieces: &[Piece], prec: u32) -> Option<Interval> {
    let mut sum = Interval::of_rational(&Rational::new(), prec);
    for pc in pieces {
        let i = pc.curve?;
        let g = &curves[i].g;
        let term = match (g.center(), pc.from, pc.to) {
            (None, Some(u), Some(w)) => {
                let ([ux, uy], [wx, wy]) = (coords(&vertices[u], prec), coords(&vertices[w], prec));
                ux.mul(&wy).sub(&uy.mul(&wx))
            }
            (None, _, _) => return None, // unbounded
            (Some(c), from, to) => {
                let r2 = ivr(&g.radius2()?, prec);
                let two_pi = Interval::pi(prec).mul(&ivr(&Rational::from(2), prec));
                match (from, to) {
                    (Some(u), Some(w)) => {
                        let delta = if g.a < 0 { sweep(&c, vertices, u, w, prec)? } else { sweep(&c, vertices, w, u, prec)?.neg() };
                        let ([ux, uy], [wx, wy]) = (coords(&vertices[u], prec), coords(&vertices[w], prec));
                        let lin = ivr(&c.x, prec).mul(&wy.sub(&uy)).sub(&ivr(&c.y, prec).mul(&wx.sub(&ux)));
                        lin.add(&r2.mul(&delta))
                    }
                    _ => {
                        let full = r2.mul(&two_pi);
                        if g.a < 0 {
                            full
                        } else {
                            full.neg()
                        }
                    }
                }
            }
        };
        sum = sum.add(&term);
    }
    Some(sum.mul(&ivr(&Rational::from((1, 2)), prec)))
}

/// The counter-clockwise angle from vertex s to vertex e about c: 2π for
/// the same vertex (vertices are distinct points), the branch from the
/// certified sign of the cross product when the enclosures decide it, else
/// from the exact points (`ccw_sweep`).
fn sweep(c: &Point, vertices: &[Vertex], s: usize, e: usize, prec: u32) -> Option<Interval> {
    let pi = Interval::pi(prec);
    if s == e {
        return Some(pi.mul(&ivr(&Rational::from(2), prec)));
    }
    let ([sx, sy], [ex, ey]) = (coords(&vertices[s], prec), coords(&vertices[e], prec));
    let (cx, cy) = (ivr(&c.x, prec), ivr(&c.y, prec));
    let (sx, sy, ex, ey) = (sx.sub(&cx), sy.sub(&cy), ex.sub(&cx), ey.sub(&cy));
    let cross = sx.mul(&ey).sub(&sy.mul(&ex));
    let dot = sx.mul(&ex).add(&sy.mul(&ey));
    if cross.lo > 0 {
        return Some(atan2_box(&cross, &dot, prec));
    }
    if cross.hi < 0 {
        return Some(atan2_box(&cross, &dot, prec).add(&pi.mul(&ivr(&Rational::from(2), prec))));
    }
    ccw_sweep(c, vertices[s].point(), vertices[e].point(), prec)
}

/// Whether z is strictly inside the counter-clockwise arc from s to e.
pub fn ccw_between(c: &Point, s: &RootPoint, z: &RootPoint, e: &RootPoint) -> bool {
    match circle_cmp(c, s, e) {
        Ordering::Less => {
            circle_cmp(c, s, z) == Ordering::Less && circle_cmp(c, z, e) == Ordering::Less
        }
        Ordering::Greater => {
            circle_cmp(c, s, z) == Ordering::Less || circle_cmp(c, z, e) == Ordering::Less
        }
        Ordering::Equal => circle_cmp(c, s, z) != Ordering::Equal,
    }
}

/// The counter-clockwise angle from s to e about c, in (0, 2π]; `None`
/// when `prec` is too low to separate the (cross, dot) box from the branch.
pub fn ccw_sweep(c: &Point, s: &RootPoint, e: &RootPoint, prec: u32) -> Option<Interval> {
    let pi = Interval::pi(prec);
    if s.same(e) {
        return Some(pi.mul(&ivr(&Rational::from(2), prec)));
    }
    // The antipode of s: 2c - s (same radicand as s).
    let anti = RootPoint {
        x: OneRoot {
            a: Rational::from(&c.x * 2u32) - &s.x.a,
            b: Rational::from(-&s.x.b),
            d: s.x.d.clone(),
        },
        y: OneRoot {
            a: Rational::from(&c.y * 2u32) - &s.y.a,
            b: Rational::from(-&s.y.b),
            d: s.y.d.clone(),
        },
    };
    if e.same(&anti) {
        return Some(pi);
    }
    let upper = ccw_between(c, s, e, &anti); // sweep in (0, π): cross > 0
    let (sx, sy) = (
        iv(&s.x, prec).sub(&ivr(&c.x, prec)),
        iv(&s.y, prec).sub(&ivr(&c.y, prec)),
    );
    let (ex, ey) = (
        iv(&e.x, prec).sub(&ivr(&c.x, prec)),
        iv(&e.y, prec).sub(&ivr(&c.y, prec)),
    );
    let cross = sx.mul(&ey).sub(&sy.mul(&ex));
    let dot = sx.mul(&ex).add(&sy.mul(&ey));
    let separated = if upper { cross.lo > 0 } else { cross.hi < 0 };
    if !separated {
        return None;
    }
    let theta = atan2_box(&cross, &dot, prec);
    Some(if upper {
        theta
    } else {
        theta.add(&pi.mul(&ivr(&Rational::from(2), prec)))
    })
}

/// atan2 over a box that does not meet the line y = 0: atan2 is monotone
/// in each variable there, so its extremes are at the corners.
fn atan2_box(y: &Interval, x: &Interval, prec: u32) -> Interval {
    let corner = |yv: &Float, xv: &Float, r: Round| {
        let mut t = Float::with_val(prec, yv);
        t.atan2_round(xv, r);
        t
    };
    let ys = [&y.lo, &y.hi];
    let xs = [&x.lo, &x.hi];
    let mut lo: Option<Float> = None;
    let mut hi: Option<Float> = None;
    for yv in ys {
        for xv in xs {
            let l = corner(yv, xv, Round::Down);
            let h = corner(yv, xv, Round::Up);
            if lo.as_ref().is_none_or(|v| &l < v) {
                lo = Some(l);
            }
            if hi.as_ref().is_none_or(|v| &h > v) {
                hi = Some(h);
            }
        }
    }
    Interval {
        lo: lo.unwrap_or_else(|| Float::new(prec)),
        hi: hi.unwrap_or_else(|| Float::new(prec)),
    }
}
