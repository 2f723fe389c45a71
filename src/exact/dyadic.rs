//! f64 values as exact dyadic integers: every finite f64 is m·2^e with m
//! an integer below 2^53, so a few of them put on one scale 2^s are
//! integers, and polynomial expressions in them (determinants, constraint
//! coefficients) are integer arithmetic with no rational, no gcd and no
//! division. This is how exact results for f64 inputs are built cheaply.

use super::wide::Wide;
use rug::{Integer, Rational};

/// x = m·2^e with m odd, or m = 0 (then e is irrelevant).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dyadic {
    pub m: i64,
    pub e: i32,
}

impl Dyadic {
    /// The exact dyadic value of a finite f64 (`None` for NaN, ±inf).
    pub fn of(x: f64) -> Option<Dyadic> {
        if !x.is_finite() {
            return None;
        }
        if x == 0.0 {
            return Some(Dyadic { m: 0, e: 0 });
        }
        let bits = x.to_bits();
        let raw_exp = ((bits >> 52) & 0x7ff) as i32;
        let frac = bits & ((1u64 << 52) - 1);
        // Normal: (2^52 + frac)·2^(raw - 1075); subnormal: frac·2^-1074.
        let (mut m, mut e) = if raw_exp == 0 {
            (frac, -1074)
        } else {
            (frac | (1u64 << 52), raw_exp - 1075)
        };
        let tz = m.trailing_zeros();
        m >>= tz;
        e += tz as i32;
        let m = m as i64;
        Some(Dyadic {
            m: if x < 0.0 { -m } else { m },
            e,
        })
    }

    /// The smallest s ≥ 0 with x·2^s an integer.
    pub fn scale(self) -> u32 {
        if self.m == 0 {
            0
        } else {
            (-self.e).max(0) as u32
        }
    }

    /// x·2^s in N fixed-width limbs (`exact::wide`; exact when it fits).
    pub fn wide<const N: usize>(self, s: u32) -> Wide<N> {
        Wide::of_scaled(self.m, (self.e + s as i32) as u32)
    }

    /// x·2^s as an integer; s must be at least [`Dyadic::scale`].
    pub fn scaled(self, s: u32) -> Integer {
        let shift = (self.e + s as i32) as u32;
        Integer::from(self.m) << shift
    }
}

/// The values as dyadics with their common scale s (the least s ≥ 0 with
/// every x_i·2^s an integer) and a bound B with |x_i·2^s| < 2^B.
pub fn on_common_scale<const N: usize>(xs: [f64; N]) -> Option<([Dyadic; N], u32, u32)> {
    let mut d = [Dyadic { m: 0, e: 0 }; N];
    for (k, &x) in xs.iter().enumerate() {
        d[k] = Dyadic::of(x)?;
    }
    let s = d.iter().map(|v| v.scale()).max().unwrap_or(0);
    let bits = d
        .iter()
        .filter(|v| v.m != 0)
        .map(|v| (64 - v.m.unsigned_abs().leading_zeros()) as i64 + v.e as i64 + s as i64)
        .max()
        .unwrap_or(0);
    Some((d, s, bits.max(0) as u32))
}

/// The values x_i·2^s as machine integers when B ≤ 62 (every one below
/// 2^62 in magnitude, so differences fit i64 and products of two i128).
pub fn small_integers<const N: usize>(d: &[Dyadic; N], s: u32, bits: u32) -> Option<[i64; N]> {
    (bits <= 62).then(|| d.map(|v| if v.m == 0 { 0 } else { v.m << (v.e + s as i32) }))
}

/// The values on their common scale: (x_i·2^s, s) with the least s ≥ 0
/// that makes every one an integer; `None` if one is not finite.
pub fn common_scale<const N: usize>(xs: [f64; N]) -> Option<([Integer; N], u32)> {
    let (d, s, _) = on_common_scale(xs)?;
    Some((d.map(|v| v.scaled(s)), s))
}

/// The point of [lo, hi] on the coarsest power-of-two grid (the dyadic
/// with the smallest denominator; 0 when the interval holds 0). Exact in
/// f64: lo / 2^e, its ceiling and the product are exact.
pub fn shortest_dyadic(lo: f64, hi: f64) -> Option<f64> {
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
    if !(lo <= hi) || !lo.is_finite() || !hi.is_finite() {
        return None;
    }
    if lo <= 0.0 && 0.0 <= hi {
        return Some(0.0);
    }
    if hi < 0.0 {
        return shortest_dyadic(-hi, -lo).map(|x| -x);
    }
    // 2^e above hi: no multiple but 0 in (0, hi]; refine until one fits.
    let mut e = hi.log2().ceil() as i32 + 1;
    while e >= -1074 {
        let step = 2f64.powi(e);
        let x = (lo / step).ceil() * step;
        if x <= hi && x >= lo {
            return Some(x);
        }
        e -= 1;
    }
    Some(lo)
}

/// [`shortest_dyadic`] for exact bounds: the point of [lo, hi] on the
/// coarsest power-of-two grid (0 when the interval holds 0).
pub fn shortest_dyadic_between(lo: &Rational, hi: &Rational) -> Option<Rational> {
    if lo > hi {
        return None;
    }
    if lo == hi {
        // A single point: itself if dyadic, else no dyadic at all.
        return lo.denom().is_power_of_two().then(|| lo.clone());
    }
    if *lo <= 0 && *hi >= 0 {
        return Some(Rational::new());
    }
    if *hi < 0 {
        return shortest_dyadic_between(&Rational::from(-hi), &Rational::from(-lo)).map(|x| -x);
    }
    // Start above hi: hi < 2^(bits(numer) - bits(denom) + 1), exactly; on
    // that grid only 0 lies below hi. Then halve.
    let mut e = hi.numer().significant_bits() as i64 - hi.denom().significant_bits() as i64 + 1;
    loop {
        let step = if e >= 0 {
            Rational::from(1) << e as u32
        } else {
            Rational::from(1) >> (-e) as u32
        };
        // lo > 0 and lo < hi: the grid reaches [lo, hi] once 2^e ≤ hi - lo.
        let k = Rational::from(lo / &step).ceil();
        let x = k * &step;
        if x <= *hi {
            return Some(x);
        }
        e -= 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decomposition_is_exact_and_odd() {
        for x in [1.0, -0.75, 0.1, 3.0e300, -5e-324, 2f64.powi(-1022), 6.0] {
            let d = Dyadic::of(x).unwrap();
            assert!(d.m % 2 != 0, "{x}");
            let v = if d.e >= 0 {
                Rational::from(d.m) << d.e as u32
            } else {
                Rational::from(d.m) >> (-d.e) as u32
            };
            assert_eq!(v, Rational::from_f64(x).unwrap(), "{x}");
        }
        assert_eq!(Dyadic::of(6.0), Some(Dyadic { m: 3, e: 1 }));
        assert_eq!(Dyadic::of(f64::NAN), None);
    }

    #[test]
    fn common_scale_gives_integers() {
        let ([a, b, c], s) = common_scale([0.5, -0.125, 12.0]).unwrap();
        assert_eq!(s, 3);
        assert_eq!(
            (a, b, c),
            (Integer::from(4), Integer::from(-1), Integer::from(96))
        );
        let ([z, w], s) = common_scale([0.0, 1024.0]).unwrap();
        assert_eq!((z, w, s), (Integer::new(), Integer::from(1024), 0));
    }

    #[test]
    fn shortest_dyadic_takes_the_coarsest_grid() {
        let q = |a: i64, b: u32| Rational::from((a, b));
        assert_eq!(shortest_dyadic_between(&q(3, 10), &q(6, 10)), Some(q(1, 2)));
        assert_eq!(
            shortest_dyadic_between(&q(-76, 100), &q(-74, 100)),
            Some(q(-3, 4))
        );
        assert_eq!(shortest_dyadic_between(&q(1, 3), &q(1, 3)), None);
        assert_eq!(shortest_dyadic_between(&q(3, 8), &q(3, 8)), Some(q(3, 8)));
        assert_eq!(
            shortest_dyadic_between(&q(51, 10), &q(79, 10)),
            Some(q(6, 1))
        );
        assert_eq!(shortest_dyadic(0.3, 0.6), Some(0.5));
        assert_eq!(shortest_dyadic(0.74, 0.76), Some(0.75));
        assert_eq!(shortest_dyadic(-0.76, -0.74), Some(-0.75));
        assert_eq!(shortest_dyadic(-1.0, 2.0), Some(0.0));
        assert_eq!(shortest_dyadic(3.0, 3.0), Some(3.0));
        assert_eq!(shortest_dyadic(5.1, 7.9), Some(6.0));
        let (lo, hi) = (0.1, 0.1f64.next_up());
        let x = shortest_dyadic(lo, hi).unwrap();
        assert!(x == lo || x == hi);
        assert_eq!(shortest_dyadic(1.0, 0.0), None);
    }
}
