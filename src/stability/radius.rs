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

use super::constraints::Constraint;
use crate::exact::interval::PREC;
use crate::exact::{Interval, Sign};
use crate::geom::Point;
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
        .unwrap_or_else(|| {
            let inf = rug::Float::with_val(PREC, f64::INFINITY);
            Interval {
                lo: inf.clone(),
                hi: inf,
            }
        });
    (rho, false)
}
