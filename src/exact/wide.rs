//! Fixed-width two's-complement integers of N 64-bit limbs, on the stack,
//! for short exact polynomial evaluations (the constraint coefficients of
//! f64 points). +, - and × are exact modulo 2^(64N): the map from the
//! integers to Z/2^(64N) is a ring homomorphism, so a polynomial whose
//! value is known in advance to lie in (-2^(64N-1), 2^(64N-1)) is computed
//! exactly, whatever its intermediate values were. The caller proves that
//! bound from the sizes of the inputs (`GCircle::incircle_of_f64`).

use gmp_mpfr_sys::gmp;
use rug::Integer;
use std::ops::{Add, Mul, Neg, Shl, Sub};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Wide<const N: usize>([u64; N]);

impl<const N: usize> Wide<N> {
    pub const ZERO: Wide<N> = Wide([0; N]);

    /// m·2^shift (reduced modulo 2^(64N)).
    pub fn of_scaled(m: i64, shift: u32) -> Wide<N> {
        let mut r = [0u64; N];
        let (limb, bit) = ((shift / 64) as usize, shift % 64);
        let wide = (m.unsigned_abs() as u128) << bit;
        for (k, part) in [wide as u64, (wide >> 64) as u64].into_iter().enumerate() {
            if limb + k < N {
                r[limb + k] = part;
            }
        }
        let v = Wide(r);
        if m < 0 {
            -v
        } else {
            v
        }
    }

    /// The sign of the signed value.
    pub fn sign(&self) -> crate::exact::Sign {
        use crate::exact::Sign;
        if self.is_negative() {
            Sign::Negative
        } else if self.0.iter().all(|&l| l == 0) {
            Sign::Zero
        } else {
            Sign::Positive
        }
    }

    fn is_negative(&self) -> bool {
        self.0[N - 1] >> 63 == 1
    }

    fn abs(self) -> Wide<N> {
        if self.is_negative() {
            -self
        } else {
            self
        }
    }

    /// The exponent of the largest power of two dividing it (`None` for 0);
    /// two's complement keeps the low zeros of the magnitude.
    pub fn trailing_zeros(&self) -> Option<u32> {
        let k = self.0.iter().position(|&l| l != 0)?;
        Some(64 * k as u32 + self.0[k].trailing_zeros())
    }

    /// The signed value times 2^shift, a negative shift only by at most
    /// [`Wide::trailing_zeros`] (exact): the shifted limbs written straight
    /// into the integer's own block (`mpz_limbs_write`: one allocation of
    /// the final size, no import, no GMP shift; these conversions were
    /// three quarters of a constraint's exact coefficients).
    pub fn to_integer_scaled(self, shift: i32) -> Integer {
        const _: () = assert!(std::mem::size_of::<gmp::limb_t>() == 8);
        let neg = self.is_negative();
        let mag = self.abs().0;
        let used = N - mag.iter().rev().take_while(|&&l| l == 0).count();
        let mut x = Integer::new();
        if used == 0 {
            return x;
        }
        let (q, r) = (
            (shift.unsigned_abs() / 64) as usize,
            shift.unsigned_abs() % 64,
        );
        // Left: limb i goes to i + q and its top r bits to i + q + 1.
        // Right (by at most the trailing zeros, so nothing is lost): limb
        // i + q goes to i, and the low r bits of limb i + q + 1 above it.
        let n = if shift >= 0 {
            used + q + 1
        } else {
            used.saturating_sub(q)
        };
        if n == 0 {
            return x;
        }
        // SAFETY: mpz_limbs_write returns a block of at least n writable
        // limbs of x; every one of the n is written below before
        // mpz_limbs_finish sets x's size to n limbs (it strips high zero
        // limbs itself) and its sign from the sign of the size.
        unsafe {
            let p = gmp::mpz_limbs_write(x.as_raw_mut(), n as gmp::size_t);
            let out = std::slice::from_raw_parts_mut(p, n);
            out.fill(0);
            let mag = &mag[..used];
            if shift >= 0 {
                for (i, &l) in mag.iter().enumerate() {
                    out[q + i] |= l << r;
                    if r > 0 {
                        out[q + i + 1] |= l >> (64 - r);
                    }
                }
            } else {
                for (k, o) in out.iter_mut().enumerate() {
                    *o = mag[k + q] >> r;
                    if r > 0 && k + q + 1 < used {
                        *o |= mag[k + q + 1] << (64 - r);
                    }
                }
            }
            let size = n as gmp::size_t;
            gmp::mpz_limbs_finish(x.as_raw_mut(), if neg { -size } else { size });
        }
        x
    }

    /// (m, e) with the signed value = m·2^e up to rounding m to the nearest
    /// f64 (|m| in [1/2, 1), or (0, 0)): the top 128 bits of the magnitude
    /// with a sticky bit for the rest, so the one rounding of the u128 to
    /// f64 is the correct rounding of the whole value.
    pub fn to_f64_exp(self) -> (f64, i32) {
        let neg = self.is_negative();
        let mag = self.abs().0;
        let Some(i) = mag.iter().rposition(|&l| l != 0) else {
            return (0.0, 0);
        };
        let limb = |k: isize| if k >= 0 { mag[k as usize] as u128 } else { 0 };
        let lz = mag[i].leading_zeros();
        let i = i as isize;
        let window = (limb(i) << 64 | limb(i - 1)) << lz | (limb(i - 2) << lz) >> 64;
        let below = (limb(i - 2) << lz) as u64 != 0 || (0..i - 2).any(|k| limb(k) != 0);
        let m = (window | below as u128) as f64 * 2f64.powi(-128);
        // window has its top bit at 127: value = window·2^(64(i-1) - lz).
        let e = 64 * (i as i32 - 1) - lz as i32 + 128;
        // Rounding may carry into 2^0: the same value as 1/2·2^(e+1).
        let (m, e) = if m == 1.0 { (0.5, e + 1) } else { (m, e) };
        (if neg { -m } else { m }, e)
    }

    /// The integer this represents, read as signed (in (-2^(64N-1), 2^(64N-1))).
    pub fn to_integer(self) -> Integer {
        self.to_integer_scaled(0)
    }

    /// The same value in M ≥ N limbs (sign-extended).
    pub fn widen<const M: usize>(self) -> Wide<M> {
        let fill = if self.is_negative() { u64::MAX } else { 0 };
        let mut r = [fill; M];
        r[..N].copy_from_slice(&self.0);
        Wide(r)
    }
}

impl Wide<4> {
    /// a as a 256-bit integer.
    pub fn of_i128(a: i128) -> Wide<4> {
        let hi = if a < 0 { u64::MAX } else { 0 };
        Wide([a as u64, (a >> 64) as u64, hi, hi])
    }

    /// a·b exactly: |a|, |b| ≤ 2^127 so |ab| ≤ 2^254 fits. Four 64×64
    /// products of the magnitudes' halves, then the sign.
    pub fn product(a: i128, b: i128) -> Wide<4> {
        let (x, y) = (a.unsigned_abs(), b.unsigned_abs());
        let (x0, x1, y0, y1) = (x as u64 as u128, x >> 64, y as u64 as u128, y >> 64);
        let (ll, lh, hl, hh) = (x0 * y0, x0 * y1, x1 * y0, x1 * y1);
        // ll + (lh + hl)·2^64 + hh·2^128, carries by hand.
        let (mid, mid_carry) = lh.overflowing_add(hl);
        let (lo, c0) = ll.overflowing_add(mid << 64);
        let hi = hh + (mid >> 64) + ((mid_carry as u128) << 64) + c0 as u128;
        let v = Wide([lo as u64, (lo >> 64) as u64, hi as u64, (hi >> 64) as u64]);
        if (a < 0) != (b < 0) {
            -v
        } else {
            v
        }
    }
}

impl<const N: usize> Neg for Wide<N> {
    type Output = Wide<N>;
    /// Two's complement: !x + 1.
    fn neg(self) -> Wide<N> {
        let mut r = [0u64; N];
        let mut carry = 1u64;
        for (out, &l) in r.iter_mut().zip(&self.0) {
            let (v, c) = (!l).overflowing_add(carry);
            *out = v;
            carry = c as u64;
        }
        Wide(r)
    }
}

impl<const N: usize> Add for Wide<N> {
    type Output = Wide<N>;
    fn add(self, o: Wide<N>) -> Wide<N> {
        let mut r = [0u64; N];
        let mut carry = false;
        for (out, (&a, &b)) in r.iter_mut().zip(self.0.iter().zip(&o.0)) {
            let (v, c1) = a.overflowing_add(b);
            let (v, c2) = v.overflowing_add(carry as u64);
            *out = v;
            carry = c1 || c2;
        }
        Wide(r)
    }
}

impl<const N: usize> Sub for Wide<N> {
    type Output = Wide<N>;
    fn sub(self, o: Wide<N>) -> Wide<N> {
        self + (-o)
    }
}

impl<const N: usize> Mul for Wide<N> {
    type Output = Wide<N>;
    /// Schoolbook on the magnitudes, limbs above the product's length and
    /// above 2^(64N) skipped, then the sign.
    fn mul(self, o: Wide<N>) -> Wide<N> {
        let neg = self.is_negative() != o.is_negative();
        let (a, b) = (self.abs().0, o.abs().0);
        let len = |x: &[u64; N]| x.iter().rposition(|&l| l != 0).map_or(0, |p| p + 1);
        let (la, lb) = (len(&a), len(&b));
        let mut r = [0u64; N];
        for i in 0..la {
            let mut carry = 0u128;
            for j in 0..lb.min(N - i) {
                let t = a[i] as u128 * b[j] as u128 + r[i + j] as u128 + carry;
                r[i + j] = t as u64;
                carry = t >> 64;
            }
            if i + lb < N {
                r[i + lb] = carry as u64;
            }
        }
        let v = Wide(r);
        if neg {
            -v
        } else {
            v
        }
    }
}

impl<const N: usize> Shl<u32> for Wide<N> {
    type Output = Wide<N>;
    fn shl(self, s: u32) -> Wide<N> {
        let (limbs, bits) = ((s / 64) as usize, s % 64);
        let mut r = [0u64; N];
        for k in (limbs..N).rev() {
            let src = k - limbs;
            let mut v = self.0[src] << bits;
            if bits > 0 && src > 0 {
                v |= self.0[src - 1] >> (64 - bits);
            }
            r[k] = v;
        }
        Wide(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type W = Wide<8>;

    fn int(w: W) -> Integer {
        w.to_integer()
    }

    #[test]
    fn ring_operations_agree_with_rug() {
        let vals: [(i64, u32); 6] = [
            (3, 0),
            (-7, 5),
            ((1 << 53) - 1, 70),
            (-(1 << 52) - 3, 100),
            (1, 63),
            (0, 9),
        ];
        for &(m, s) in &vals {
            let a = W::of_scaled(m, s);
            assert_eq!(int(a), Integer::from(m) << s);
            for &(n, t) in &vals {
                let b = W::of_scaled(n, t);
                let (x, y) = (Integer::from(m) << s, Integer::from(n) << t);
                assert_eq!(int(a + b), Integer::from(&x + &y));
                assert_eq!(int(a - b), Integer::from(&x - &y));
                assert_eq!(int(a * b), Integer::from(&x * &y));
                assert_eq!(int(-a), Integer::from(-&x));
                assert_eq!(int(a << 17), Integer::from(&x << 17));
            }
        }
    }

    #[test]
    fn products_of_i128_are_exact() {
        let vals: [i128; 7] = [
            0,
            1,
            -1,
            i128::MAX,
            i128::MIN + 1,
            (1 << 100) + 12345,
            -((1 << 126) - 987_654_321),
        ];
        for &a in &vals {
            assert_eq!(Wide::<4>::of_i128(a).to_integer(), Integer::from(a));
            for &b in &vals {
                let want = Integer::from(a) * Integer::from(b);
                assert_eq!(Wide::<4>::product(a, b).to_integer(), want, "{a} * {b}");
            }
        }
    }

    #[test]
    fn scaled_conversion_shifts_exactly() {
        let vals: [i128; 6] = [
            1,
            -1,
            i128::MAX,
            i128::MIN + 1,
            (1 << 100) + (1 << 64) + 3,
            -((1i128 << 90) * 5),
        ];
        for &a in &vals {
            let w = Wide::<4>::of_i128(a);
            let v = Integer::from(a);
            for shift in [0i32, 1, 13, 63, 64, 65, 127, 128, 200, 1000] {
                assert_eq!(
                    w.to_integer_scaled(shift),
                    Integer::from(&v << shift as u32),
                    "{a} << {shift}"
                );
            }
            // Right shifts only by the trailing zeros: exact.
            let tz = w.trailing_zeros().expect("non-zero") as i32;
            for shift in [0, 1, tz / 2, tz - 1, tz]
                .into_iter()
                .filter(|&k| k >= 0 && k <= tz)
            {
                assert_eq!(
                    w.to_integer_scaled(-shift),
                    Integer::from(&v >> shift as u32),
                    "{a} >> {shift}"
                );
            }
        }
        // Wider values, negative ones with every limb in use.
        let big = -(Wide::<8>::of_scaled(i64::MAX, 300) + Wide::<8>::of_scaled(7, 0));
        let want = -((Integer::from(i64::MAX) << 300u32) + 7u32);
        assert_eq!(big.to_integer(), want);
        assert_eq!(big.to_integer_scaled(70), Integer::from(&want << 70u32));
        assert_eq!(W::ZERO.to_integer_scaled(40), Integer::new());
    }

    #[test]
    fn rounding_to_f64_is_correct() {
        let cases: [(i64, u32); 6] = [
            (1, 0),
            (-3, 7),
            ((1 << 53) + 1, 100),
            (-((1 << 62) + 12345), 190),
            (987_654_321, 0),
            ((1 << 54) - 1, 64),
        ];
        for &(m, s) in &cases {
            // m·2^s plus a low bit far below: the sticky bit must round up.
            for low in [false, true] {
                let mut v = Wide::<8>::of_scaled(m, s);
                if low {
                    v = v + Wide::<8>::of_scaled(if m < 0 { -1 } else { 1 }, 0);
                }
                let (f, e) = v.to_f64_exp();
                let want = rug::Float::with_val(53, v.to_integer());
                let (wm, we) = want.to_f64_exp();
                assert_eq!((f, e), (wm, we), "{m}·2^{s} + {low}");
            }
        }
        assert_eq!(W::ZERO.to_f64_exp(), (0.0, 0));
    }

    #[test]
    fn widening_keeps_the_value() {
        for a in [0i128, 5, -5, i128::MAX, i128::MIN + 1] {
            let w = Wide::<4>::of_i128(a).widen::<8>();
            assert_eq!(w.to_integer(), Integer::from(a));
        }
    }

    #[test]
    fn overflowing_intermediates_still_give_the_exact_result() {
        // (2^300)² - (2^300)² + 5: the square overflows 512 bits.
        let big = W::of_scaled(3, 300);
        let five = W::of_scaled(5, 0);
        assert_eq!(int(big * big - big * big + five), Integer::from(5));
    }
}
