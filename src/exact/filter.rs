//! Running error analysis in f64: the floating-point filter in front of
//! every exact predicate.
//!
//! An [`Ef`] is a pair (v, e): an f64 value v and a bound e with
//! |exact - v| <= e, where "exact" is the real number the expression would
//! have if every input were exact and every operation exact. The rules
//! below are the standard forward error bounds for IEEE round-to-nearest
//! (Higham, *Accuracy and Stability*, Thm 2.2): fl(a op b) = (a op b)(1+d)
//! + n with |d| <= u = 2^-53 and |n| <= 2^-1075 (n = 0 for + and -).
//!
//! - sum:     |(A±B) - fl(a±b)| <= eA + eB + u|fl(a±b)|
//! - product: |AB - fl(ab)|     <= |a|eB + |b|eA + eA eB + u|fl(ab)| + eta
//!
//! The bound e is itself computed in floating point, so it can come out a
//! little low: by a relative (1+u)^k for an expression of k operations, and
//! by at most eta for each product term that underflows. [`Ef::sign`]
//! therefore decides only when |v| > e(1 + 2^-20) + 2^-900: for the short
//! expressions of sadr's predicates (k < 200) that margin exceeds both
//! losses by many orders of magnitude, so a decided sign is the exact sign.
//! Overflow gives inf or NaN in the bound, and every comparison with those
//! is false, so the filter then answers "undecided" (an exact doubling,
//! [`Ef::twice`], may overflow only its value: then the sign is right).
//! Proof: `proofs/filter.md`.

use super::Sign;
use std::ops::{Add, Mul, Neg, Sub};

/// Unit roundoff of f64 with round-to-nearest.
pub const U: f64 = f64::EPSILON / 2.0;
/// Smallest positive subnormal: the absolute error of an underflowing product.
pub const ETA: f64 = 5e-324;
/// Absolute floor below which the filter never decides (see module docs).
const FLOOR: f64 = f64::from_bits(123u64 << 52); // 2^-900
const MARGIN: f64 = 1.0 + 1.0 / (1u64 << 20) as f64;

/// An f64 approximation with a proven absolute error bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ef {
    pub v: f64,
    pub e: f64,
}

impl Ef {
    /// An input known exactly (an f64 coordinate that *is* the value).
    #[inline]
    pub fn exact(v: f64) -> Ef {
        Ef { v, e: 0.0 }
    }

    /// An input approximated by rounding to nearest: |x - v| <= u|x|, and
    /// u|x| <= u|v| / (1 - u) < 2u|v|; the eta term covers the subnormal
    /// range, where rounding error is absolute.
    #[inline]
    pub fn rounded(v: f64) -> Ef {
        Ef {
            v,
            e: 2.0 * U * v.abs() + ETA,
        }
    }

    /// The exact sign if the bound proves it, else `None`.
    #[inline]
    pub fn sign(self) -> Option<Sign> {
        let threshold = self.e * MARGIN + FLOOR;
        if self.v.abs() > threshold {
            // Decided: |v| above the threshold (> 0), so v > 0 is the
            // sign. Which sign it is is geometry, a coin toss for the
            // branch predictor: a select, not a branch (about 6 % of the
            // free region's wall time by `scripts/bench-pair.sh`).
            Some(std::hint::select_unpredictable(
                self.v > 0.0,
                Sign::Positive,
                Sign::Negative,
            ))
        } else if self.v == 0.0 && self.e == 0.0 {
            // Exact zero: every input exact and every operation exact.
            Some(Sign::Zero)
        } else {
            None
        }
    }

    /// |self|: the same bound encloses the absolute value (|·| is
    /// 1-Lipschitz), whichever sign the approximation has.
    #[inline]
    pub fn abs(self) -> Ef {
        Ef {
            v: self.v.abs(),
            e: self.e,
        }
    }

    #[inline]
    pub fn square(self) -> Ef {
        self * self
    }

    /// 2·self, exactly: doubling a double is exact and |2A - 2a| = 2|A - a|
    /// ≤ 2e. An overflow gives ±inf; with the bound still finite, |v| >
    /// MAX/2 ≥ e, so the sign it shows is right, and every later sum,
    /// product, quotient or root of it has an infinite or NaN bound
    /// (`proofs/filter.md`). Three operations fewer than `Ef::exact(2.0) *
    /// self`, whose zero error terms the compiler must keep (x·0 is not 0
    /// for every double).
    #[inline]
    pub fn twice(self) -> Ef {
        Ef {
            v: 2.0 * self.v,
            e: 2.0 * self.e,
        }
    }

    /// self / o, when o is certainly non-zero:
    /// |A/B - a/b| <= (e_a + |a/b| e_b) / (|b| - e_b), plus rounding.
    #[inline]
    #[allow(clippy::should_implement_trait)] // fallible: not `Div`
    pub fn div(self, o: Ef) -> Option<Ef> {
        let margin = o.v.abs() - o.e * MARGIN - FLOOR;
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
        if !(margin > 0.0) {
            return None;
        }
        let v = self.v / o.v;
        let e = (self.e + v.abs() * o.e) / margin + U * v.abs() + ETA;
        e.is_finite().then_some(Ef { v, e })
    }

    /// √self, when self is certainly positive:
    /// |√A - √a| <= e / (√(a - e) + √a), plus rounding.
    #[inline]
    pub fn sqrt(self) -> Option<Ef> {
        let low = self.v - self.e * MARGIN - FLOOR;
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
        if !(low > 0.0) {
            return None;
        }
        let v = self.v.sqrt();
        let e = self.e / (low.sqrt() + v) + U * v + ETA;
        Some(Ef { v, e: e * MARGIN })
    }

    /// A bound on |exact - v| that also covers the rounding of the bound
    /// itself (the margin and floor of [`Ef::sign`]).
    #[inline]
    pub fn radius(self) -> f64 {
        self.e * MARGIN + FLOOR
    }

    /// m·2^k (|m| ≤ 1, m within 2u of its exact value or exact) as an
    /// approximation, rounded once even far below the normal range: below
    /// 2^-1100 the value is smaller than the eta term itself.
    pub fn of_scaled(m: f64, k: i32) -> Ef {
        if k < -1100 {
            Ef { v: 0.0, e: ETA }
        } else if k < -900 {
            // m·2^(k+300) is normal (exact), one rounding by 2^-300.
            Ef::rounded(m * 2f64.powi(k + 300) * 2f64.powi(-300))
        } else {
            Ef::rounded(m * 2f64.powi(k))
        }
    }

    /// The approximation of an exact integer (to_f64 truncates or rounds:
    /// either way within 2u relative).
    pub fn of_integer(i: &rug::Integer) -> Ef {
        Ef::rounded(i.to_f64())
    }
}

impl Add for Ef {
    type Output = Ef;
    #[inline]
    fn add(self, o: Ef) -> Ef {
        let v = self.v + o.v;
        Ef {
            v,
            e: self.e + o.e + U * v.abs(),
        }
    }
}

impl Sub for Ef {
    type Output = Ef;
    #[inline]
    fn sub(self, o: Ef) -> Ef {
        let v = self.v - o.v;
        Ef {
            v,
            e: self.e + o.e + U * v.abs(),
        }
    }
}

impl Neg for Ef {
    type Output = Ef;
    #[inline]
    fn neg(self) -> Ef {
        Ef {
            v: -self.v,
            e: self.e,
        }
    }
}

impl Mul for Ef {
    type Output = Ef;
    #[inline]
    fn mul(self, o: Ef) -> Ef {
        let v = self.v * o.v;
        // |a|eB + |b|eA + eA eB, with one product fewer.
        let e = (self.v.abs() + self.e) * o.e + o.v.abs() * self.e + U * v.abs() + 4.0 * ETA;
        Ef { v, e }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaled_values_enclose_the_exact_ones_below_the_normal_range() {
        use rug::{Float, Rational};
        for m in [0.5, -0.75, 0.999_999_999_999_9] {
            for k in [0, -500, -1000, -1030, -1074, -1080, -1100, -1200, -5000] {
                let x = Ef::of_scaled(m, k);
                // m·2^k exactly, against the enclosure [v - e, v + e].
                let exact = Rational::from_f64(m).unwrap() >> (-k) as u32;
                let err = Float::with_val(64, &exact - Rational::from_f64(x.v).unwrap()).abs();
                assert!(err <= x.e, "{m}·2^{k}: {x:?}");
            }
        }
    }

    #[test]
    fn exact_zero_is_decided_only_when_exact() {
        assert_eq!((Ef::exact(1.0) - Ef::exact(1.0)).sign(), Some(Sign::Zero));
        assert_eq!((Ef::rounded(0.1) - Ef::rounded(0.1)).sign(), None);
    }

    #[test]
    fn clear_signs_are_decided() {
        let x = Ef::rounded(0.1) * Ef::rounded(3.0) - Ef::rounded(0.2);
        assert_eq!(x.sign(), Some(Sign::Positive));
        assert_eq!((-x).sign(), Some(Sign::Negative));
    }

    #[test]
    fn doubling_is_exact_and_keeps_its_bound() {
        let x = Ef::rounded(0.1) * Ef::rounded(3.0) - Ef::rounded(0.2);
        let y = x.twice();
        assert_eq!((y.v, y.e), (2.0 * x.v, 2.0 * x.e));
        assert_eq!(y.sign(), x.sign());
        assert_eq!(Ef::exact(1e308).twice().twice().v, f64::INFINITY);
        assert_eq!(
            (Ef::exact(1e308).twice() - Ef::exact(1e308).twice()).sign(),
            None
        );
    }

    #[test]
    fn overflow_is_undecided() {
        let big = Ef::exact(1e300);
        assert_eq!((big * big).sign(), None);
        assert_eq!((big * big - big * big).sign(), None);
    }

    #[test]
    fn tiny_values_go_exact() {
        let t = Ef::exact(1e-300);
        assert_eq!((t * t).sign(), None);
        assert_eq!(FLOOR, 2f64.powi(-900));
    }
}
