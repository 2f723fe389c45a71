//! Certified intervals: MPFR floats (rug) with outward (directed) rounding.
//! Every operation rounds its lower end down and its upper end up, so the
//! exact real value always lies in [lo, hi]. Used for everything that
//! cannot be exact: distances (square roots), areas (angles), centroids.

#![warn(missing_docs)]

use super::oneroot::OneRoot;
use rug::float::{Constant, Round};
use rug::ops::{AddAssignRound, DivAssignRound, MulAssignRound, SubAssignRound};
use rug::{Float, Integer, Rational};

/// Default working precision in bits.
pub const PREC: u32 = 160;

/// A certified enclosure [lo, hi] of a real value: the value is never
/// below `lo` nor above `hi` (every operation rounds outward).
#[derive(Clone, Debug, PartialEq)]
pub struct Interval {
    /// The lower end, rounded down.
    pub lo: Float,
    /// The upper end, rounded up.
    pub hi: Float,
}

impl Interval {
    /// The rational v enclosed at `PREC` bits (a point when v is a float there).
    pub fn point(v: &Rational) -> Interval {
        Interval::of_rational(v, PREC)
    }

    /// The rational v enclosed at `prec` bits.
    pub fn of_rational(v: &Rational, prec: u32) -> Interval {
        Interval {
            lo: Float::with_val_round(prec, v, Round::Down).0,
            hi: Float::with_val_round(prec, v, Round::Up).0,
        }
    }

    /// The integer v enclosed at `prec` bits.
    pub fn of_integer(v: &Integer, prec: u32) -> Interval {
        Interval::of_rational(&Rational::from(v), prec)
    }

    /// [0, 0] exactly.
    pub fn zero() -> Interval {
        Interval {
            lo: Float::new(PREC),
            hi: Float::new(PREC),
        }
    }

    /// (-∞, +∞): nothing known.
    pub fn unbounded(prec: u32) -> Interval {
        let inf = Float::with_val(prec, f64::INFINITY);
        Interval {
            lo: -inf.clone(),
            hi: inf,
        }
    }

    /// [+∞, +∞]: an infinite quantity (area of an unbounded region, radius
    /// with no constraint).
    pub fn infinite(prec: u32) -> Interval {
        let inf = Float::with_val(prec, f64::INFINITY);
        Interval {
            lo: inf.clone(),
            hi: inf,
        }
    }

    /// π enclosed at `prec` bits.
    pub fn pi(prec: u32) -> Interval {
        Interval {
            lo: Float::with_val_round(prec, Constant::Pi, Round::Down).0,
            hi: Float::with_val_round(prec, Constant::Pi, Round::Up).0,
        }
    }

    fn prec(&self) -> u32 {
        self.lo.prec().max(self.hi.prec())
    }

    /// √v for v ≥ 0 (a negative lower end is clamped to 0).
    pub fn sqrt(&self) -> Interval {
        let p = self.prec();
        let mut lo = if self.lo.is_sign_negative() {
            Float::new(p)
        } else {
            self.lo.clone()
        };
        lo.sqrt_round(Round::Down);
        let mut hi = self.hi.clone();
        if hi.is_sign_negative() {
            hi = Float::new(p);
        }
        hi.sqrt_round(Round::Up);
        Interval { lo, hi }
    }

    /// The sum, rounded outward.
    pub fn add(&self, o: &Interval) -> Interval {
        let mut lo = self.lo.clone();
        lo.add_assign_round(&o.lo, Round::Down);
        let mut hi = self.hi.clone();
        hi.add_assign_round(&o.hi, Round::Up);
        Interval { lo, hi }
    }

    /// The difference, rounded outward.
    pub fn sub(&self, o: &Interval) -> Interval {
        let mut lo = self.lo.clone();
        lo.sub_assign_round(&o.hi, Round::Down);
        let mut hi = self.hi.clone();
        hi.sub_assign_round(&o.lo, Round::Up);
        Interval { lo, hi }
    }

    /// The negation (exact).
    pub fn neg(&self) -> Interval {
        Interval {
            lo: -self.hi.clone(),
            hi: -self.lo.clone(),
        }
    }

    /// The product, rounded outward (the extreme of the four corner products).
    pub fn mul(&self, o: &Interval) -> Interval {
        self.corners(o, |x, b, r| {
            x.mul_assign_round(b, r);
        })
    }

    /// self / o for an interval o not containing 0.
    pub fn div(&self, o: &Interval) -> Option<Interval> {
        if o.contains_zero() {
            return None;
        }
        Some(self.corners(o, |x, b, r| {
            x.div_assign_round(b, r);
        }))
    }

    /// The hull of `op` over the four corner pairs, rounded outward: valid
    /// for * and / (monotone in each argument on each sign-constant piece).
    fn corners(&self, o: &Interval, op: impl Fn(&mut Float, &Float, Round)) -> Interval {
        let pairs = [
            (&self.lo, &o.lo),
            (&self.lo, &o.hi),
            (&self.hi, &o.lo),
            (&self.hi, &o.hi),
        ];
        let eval = |k: usize, r: Round| {
            let mut x = pairs[k].0.clone();
            op(&mut x, pairs[k].1, r);
            x
        };
        let mut lo = eval(0, Round::Down);
        let mut hi = eval(0, Round::Up);
        for k in 1..4 {
            let l = eval(k, Round::Down);
            if l < lo {
                lo = l;
            }
            let h = eval(k, Round::Up);
            if h > hi {
                hi = h;
            }
        }
        Interval { lo, hi }
    }

    /// Whether 0 lies in [lo, hi].
    pub fn contains_zero(&self) -> bool {
        self.lo <= 0 && self.hi >= 0
    }

    /// [base + lo, base + hi] rounded outwards (the sums are exact
    /// rationals; their f64 rounding could be too coarse).
    pub fn of_offset_bounds(base: f64, [lo, hi]: [f64; 2]) -> Interval {
        let sum = |x: f64| {
            Rational::from_f64(base)
                .zip(Rational::from_f64(x))
                .map(|(a, b)| a + b)
        };
        match (sum(lo), sum(hi)) {
            (Some(l), Some(h)) => Interval {
                lo: Float::with_val_round(PREC, &l, Round::Down).0,
                hi: Float::with_val_round(PREC, &h, Round::Up).0,
            },
            _ => Interval::of_f64_bounds(f64::NEG_INFINITY, f64::INFINITY),
        }
    }

    /// [lo, hi] from certified f64 bounds (exact at `PREC` bits).
    pub fn of_f64_bounds(lo: f64, hi: f64) -> Interval {
        Interval {
            lo: Float::with_val(PREC, lo),
            hi: Float::with_val(PREC, hi),
        }
    }

    /// The enclosure [v - r, v + r] of a filtered value (r its radius).
    pub fn of_ef(x: super::Ef, prec: u32) -> Interval {
        let (v, r) = (
            Float::with_val(prec, x.v),
            Float::with_val(prec, x.radius()),
        );
        let mut lo = v.clone();
        lo.sub_assign_round(&r, Round::Down);
        let mut hi = v;
        hi.add_assign_round(&r, Round::Up);
        Interval { lo, hi }
    }

    /// The interval of a one-root number a + b√d.
    pub fn of_oneroot(v: &OneRoot, prec: u32) -> Interval {
        let a = Interval::of_rational(&v.a, prec);
        if v.is_rational() {
            return a;
        }
        let s = Interval::of_integer(&v.d, prec).sqrt();
        a.add(&Interval::of_rational(&v.b, prec).mul(&s))
    }

    /// The smaller of two intervals' values: [min lo, min hi].
    pub fn min(&self, o: &Interval) -> Interval {
        let lo = if self.lo < o.lo {
            self.lo.clone()
        } else {
            o.lo.clone()
        };
        let hi = if self.hi < o.hi {
            self.hi.clone()
        } else {
            o.hi.clone()
        };
        Interval { lo, hi }
    }

    /// The larger of two intervals' values: [max lo, max hi].
    pub fn max(&self, o: &Interval) -> Interval {
        let lo = if self.lo > o.lo {
            self.lo.clone()
        } else {
            o.lo.clone()
        };
        let hi = if self.hi > o.hi {
            self.hi.clone()
        } else {
            o.hi.clone()
        };
        Interval { lo, hi }
    }

    /// Whether every value of self is below every value of o.
    pub fn below(&self, o: &Interval) -> bool {
        self.hi < o.lo
    }

    /// [lo, hi] as f64 rounded outward: the JSON contract's certified pair.
    pub fn to_f64_pair(&self) -> [f64; 2] {
        [
            self.lo.to_f64_round(Round::Down),
            self.hi.to_f64_round(Round::Up),
        ]
    }

    /// Whether the interval is tight to `bits` relative bits: hi − lo ≤
    /// 2^-bits · max(|lo|, |hi|) (decided on the MPFR ends, rounded up).
    /// A point (lo = hi, 0 included) is tight; an infinite end is not.
    pub fn is_tight(&self, bits: u32) -> bool {
        if self.lo == self.hi {
            return true;
        }
        if !(self.lo.is_finite() && self.hi.is_finite()) {
            return false;
        }
        let mag = if self.lo.clone().abs() > self.hi.clone().abs() {
            self.lo.clone().abs()
        } else {
            self.hi.clone().abs()
        };
        let mut allowed = Float::with_val(self.prec().max(64), &mag);
        allowed >>= bits;
        self.width() <= allowed
    }

    /// [lo, hi] as decimal strings, lo rounded down and hi up, with
    /// `digits` significant digits: the certified pair beyond f64's 53 bits.
    pub fn to_decimal_pair(&self, digits: usize) -> [String; 2] {
        let s = |x: &Float, r: Round| {
            if x.is_zero() {
                "0".to_string()
            } else {
                x.to_string_radix_round(10, Some(digits), r)
            }
        };
        [s(&self.lo, Round::Down), s(&self.hi, Round::Up)]
    }

    /// hi − lo, rounded up.
    pub fn width(&self) -> Float {
        let mut w = self.hi.clone();
        w.sub_assign_round(&self.lo, Round::Up);
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sqrt_two_is_enclosed() {
        let s = Interval::of_rational(&Rational::from(2), 64).sqrt();
        assert!(s.lo < s.hi);
        let lo2 = Float::with_val(256, &s.lo).square();
        let hi2 = Float::with_val(256, &s.hi).square();
        assert!(lo2 <= 2 && hi2 >= 2);
        let [l, h] = s.to_f64_pair();
        assert!(l <= std::f64::consts::SQRT_2 && h >= std::f64::consts::SQRT_2 && l < h);
    }

    #[test]
    fn tightness_and_decimal_ends() {
        let third = Interval::of_rational(&Rational::from((1, 3)), 200);
        assert!(third.is_tight(190) && !third.is_tight(205));
        let [lo, hi] = third.to_decimal_pair(30);
        assert!(lo.starts_with("3.33333333333333333333333333333") && lo.ends_with("e-1"));
        assert!(hi.starts_with("3.33333333333333333333333333334"), "{hi}");
        assert!(Interval::zero().is_tight(1000));
        assert!(Interval::infinite(64).is_tight(1), "an exact infinity");
        let wide = Interval::of_f64_bounds(1.0, 1.0 + 1e-10);
        assert!(wide.is_tight(30) && !wide.is_tight(40));
    }

    #[test]
    fn a_third_is_enclosed() {
        let t = Interval::point(&Rational::from((1, 3)));
        let three = Interval::point(&Rational::from(3));
        let one = t.mul(&three);
        assert!(one.lo <= 1 && one.hi >= 1);
        let back = one.div(&three).unwrap();
        assert!(back.lo <= t.lo && back.hi >= t.hi);
        assert!(
            Interval::point(&Rational::from(-1))
                .sub(&Interval::point(&Rational::from(1)))
                .hi
                < 0
        );
    }
}
