//! One-root numbers a + b√d (a, b rational, d a non-negative integer that
//! is not a perfect square, or b = 0) with exact sign and comparison; the
//! coordinates of every free-region vertex are of this form (CGAL's
//! `Sqrt_extension`, `proofs/one-root-arithmetic.md`).
//!
//! Signs with one radical: sign(a + b√d) is sign(a) when a and b agree,
//! otherwise the sign of whichever of a² and b²d is larger. Signs with two
//! radicals (comparing coordinates of points on different circles):
//! sign(X + c√e) with X = a + b√d is found the same way, comparing X²
//! (again a one-root number in √d) with c²e.

#![warn(missing_docs)]

use super::Sign;
use rug::{Integer, Rational};
use std::cmp::Ordering;

/// a + b√d, exactly (the module's documentation).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OneRoot {
    /// The rational part.
    pub a: Rational,
    /// The coefficient of √d.
    pub b: Rational,
    /// The radicand; 0 when the number is rational.
    pub d: Integer,
}

/// `a`, or `a + b√d` (`a - b√d` for b < 0), the rationals in lowest terms.
impl std::fmt::Display for OneRoot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.d == 0 || self.b == 0 {
            return write!(f, "{}", self.a);
        }
        let (op, b) = if self.b < 0 {
            ("-", Rational::from(-&self.b))
        } else {
            ("+", self.b.clone())
        };
        write!(f, "{} {op} {b}√{}", self.a, self.d)
    }
}

fn sign_of(r: &Rational) -> Sign {
    Sign::of_ordering(r.cmp0())
}

/// sign(a + b√d) for d ≥ 0.
pub fn sign_one(a: &Rational, b: &Rational, d: &Integer) -> Sign {
    let (sa, sb) = (
        sign_of(a),
        if d.is_zero() { Sign::Zero } else { sign_of(b) },
    );
    if sb == Sign::Zero {
        return sa;
    }
    if sa == Sign::Zero || sa == sb {
        return sb;
    }
    // Opposite signs: the larger magnitude wins.
    let a2 = Rational::from(a.square_ref());
    let b2d = Rational::from(b.square_ref()) * d;
    match a2.cmp(&b2d) {
        Ordering::Greater => sa,
        Ordering::Less => sb,
        Ordering::Equal => Sign::Zero,
    }
}

/// sign(a + b√d + c√e) for d, e ≥ 0.
pub fn sign_two(a: &Rational, b: &Rational, d: &Integer, c: &Rational, e: &Integer) -> Sign {
    let sx = sign_one(a, b, d);
    let sy = if e.is_zero() { Sign::Zero } else { sign_of(c) };
    if sy == Sign::Zero {
        return sx;
    }
    if sx == Sign::Zero || sx == sy {
        return sy;
    }
    // |X| vs |c|√e: sign of X² - c²e = (a² + b²d - c²e) + 2ab√d.
    let p = Rational::from(a.square_ref()) + Rational::from(b.square_ref()) * d
        - Rational::from(c.square_ref()) * e;
    let q = Rational::from(a * b) * 2u32;
    match sign_one(&p, &q, d) {
        Sign::Positive => sx,
        Sign::Negative => sy,
        Sign::Zero => Sign::Zero,
    }
}

impl OneRoot {
    /// The rational a.
    pub fn rational(a: Rational) -> OneRoot {
        OneRoot {
            a,
            b: Rational::new(),
            d: Integer::new(),
        }
    }

    /// a + b√d, folded to a rational when d is a perfect square or b = 0.
    pub fn new(a: Rational, b: Rational, d: Integer) -> OneRoot {
        assert!(d >= 0, "negative radicand");
        if b == 0 || d == 0 {
            return OneRoot::rational(a);
        }
        if d.is_perfect_square() {
            let r = d.sqrt();
            return OneRoot::rational(a + b * r);
        }
        OneRoot { a, b, d }
    }

    /// Whether the number is rational (d = 0).
    pub fn is_rational(&self) -> bool {
        self.d == 0
    }

    /// The exact sign.
    pub fn sign(&self) -> Sign {
        sign_one(&self.a, &self.b, &self.d)
    }

    /// Exact comparison, also between different radicands.
    pub fn cmp_exact(&self, o: &OneRoot) -> Ordering {
        let da = Rational::from(&self.a - &o.a);
        let s = if self.d == o.d {
            sign_one(&da, &Rational::from(&self.b - &o.b), &self.d)
        } else {
            sign_two(&da, &self.b, &self.d, &Rational::from(-&o.b), &o.d)
        };
        match s {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        }
    }

    /// Exact comparison with a rational.
    pub fn cmp_rational(&self, r: &Rational) -> Ordering {
        match sign_one(&Rational::from(&self.a - r), &self.b, &self.d) {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        }
    }

    fn common_d(&self, o: &OneRoot) -> Integer {
        debug_assert!(
            self.d == 0 || o.d == 0 || self.d == o.d,
            "different radicands"
        );
        if self.d == 0 {
            o.d.clone()
        } else {
            self.d.clone()
        }
    }

    /// Sum of two numbers with the same radicand (or a rational).
    pub fn add(&self, o: &OneRoot) -> OneRoot {
        OneRoot::new(
            Rational::from(&self.a + &o.a),
            Rational::from(&self.b + &o.b),
            self.common_d(o),
        )
    }

    /// The difference of two numbers with the same radicand (or a rational).
    pub fn sub(&self, o: &OneRoot) -> OneRoot {
        OneRoot::new(
            Rational::from(&self.a - &o.a),
            Rational::from(&self.b - &o.b),
            self.common_d(o),
        )
    }

    /// Product of two numbers with the same radicand (or a rational):
    /// (a1 + b1√d)(a2 + b2√d) = a1a2 + b1b2 d + (a1b2 + a2b1)√d.
    pub fn mul(&self, o: &OneRoot) -> OneRoot {
        let d = self.common_d(o);
        let a = Rational::from(&self.a * &o.a) + Rational::from(&self.b * &o.b) * &d;
        let b = Rational::from(&self.a * &o.b) + Rational::from(&self.b * &o.a);
        OneRoot::new(a, b, d)
    }

    /// self − r.
    pub fn sub_rational(&self, r: &Rational) -> OneRoot {
        OneRoot {
            a: Rational::from(&self.a - r),
            b: self.b.clone(),
            d: self.d.clone(),
        }
    }

    /// r · self.
    pub fn scale(&self, r: &Rational) -> OneRoot {
        OneRoot::new(
            Rational::from(&self.a * r),
            Rational::from(&self.b * r),
            self.d.clone(),
        )
    }

    /// −self.
    pub fn neg(&self) -> OneRoot {
        OneRoot {
            a: Rational::from(-&self.a),
            b: Rational::from(-&self.b),
            d: self.d.clone(),
        }
    }

    /// A quick f64 approximation (a few ulps; never used to decide).
    pub fn to_f64_fast(&self) -> f64 {
        if self.is_rational() {
            return self.a.to_f64();
        }
        self.a.to_f64() + self.b.to_f64() * self.d.to_f64().sqrt()
    }

    /// Nearest f64 (through a 128-bit evaluation; for display and filters).
    pub fn to_f64(&self) -> f64 {
        if self.is_rational() {
            return super::to_f64_nearest(&self.a);
        }
        let prec = 128;
        let s = rug::Float::with_val(prec, &self.d).sqrt();
        let v = rug::Float::with_val(prec, &self.a) + rug::Float::with_val(prec, &self.b) * s;
        v.to_f64()
    }
}

/// A point whose coordinates share one radicand: (ax + bx√d, ay + by√d).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RootPoint {
    /// The abscissa.
    pub x: OneRoot,
    /// The ordinate.
    pub y: OneRoot,
}

impl RootPoint {
    /// The rational point (x, y).
    pub fn rational(x: Rational, y: Rational) -> RootPoint {
        RootPoint {
            x: OneRoot::rational(x),
            y: OneRoot::rational(y),
        }
    }

    /// The radicand shared by both coordinates (0 if the point is rational).
    pub fn d(&self) -> &Integer {
        if self.x.is_rational() {
            &self.y.d
        } else {
            &self.x.d
        }
    }

    /// Whether both coordinates are rational.
    pub fn is_rational(&self) -> bool {
        self.x.is_rational() && self.y.is_rational()
    }

    /// Exact equality (also between different radicands).
    pub fn same(&self, o: &RootPoint) -> bool {
        self.x.cmp_exact(&o.x) == Ordering::Equal && self.y.cmp_exact(&o.y) == Ordering::Equal
    }

    /// The nearest f64 of each coordinate (display and filters).
    pub fn approx(&self) -> [f64; 2] {
        [self.x.to_f64(), self.y.to_f64()]
    }

    /// self - p for a rational point p: a one-root vector.
    pub fn minus(&self, p: &crate::geom::Point) -> [OneRoot; 2] {
        [self.x.sub_rational(&p.x), self.y.sub_rational(&p.y)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: u64) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn signs_with_one_radical() {
        let two = Integer::from(2);
        assert_eq!(sign_one(&r(-7, 5), &r(1, 1), &two), Sign::Positive); // √2 > 1.4
        assert_eq!(sign_one(&r(-3, 2), &r(1, 1), &two), Sign::Negative); // √2 < 1.5
        assert_eq!(sign_one(&r(3, 1), &r(-3, 2), &Integer::from(4)), Sign::Zero);
        assert_eq!(sign_one(&r(0, 1), &r(-1, 1), &two), Sign::Negative);
    }

    #[test]
    fn signs_with_two_radicals() {
        // √2 + √3 - √10 < 0 < √2 + √3 - √9.8
        let (d2, d3) = (Integer::from(2), Integer::from(3));
        // 1 + √2 - √3 > 0 (2.414 > 1.732)
        assert_eq!(
            sign_two(&r(1, 1), &r(1, 1), &d2, &r(-1, 1), &d3),
            Sign::Positive
        );
        // √2 - √3 + 0.3178 < 0; √2 - √3 + 0.3179 > 0
        assert_eq!(
            sign_two(&r(3178, 10000), &r(1, 1), &d2, &r(-1, 1), &d3),
            Sign::Negative
        );
        assert_eq!(
            sign_two(&r(3179, 10000), &r(1, 1), &d2, &r(-1, 1), &d3),
            Sign::Positive
        );
        // 2√2 - √8 = 0
        assert_eq!(
            sign_two(&r(0, 1), &r(2, 1), &d2, &r(-1, 1), &Integer::from(8)),
            Sign::Zero
        );
    }

    #[test]
    fn folding_and_comparison() {
        let x = OneRoot::new(r(1, 2), r(3, 1), Integer::from(49));
        assert!(x.is_rational());
        assert_eq!(x.a, r(43, 2));
        let s2 = OneRoot::new(r(0, 1), r(1, 1), Integer::from(2));
        let s3 = OneRoot::new(r(0, 1), r(1, 1), Integer::from(3));
        assert_eq!(s2.cmp_exact(&s3), Ordering::Less);
        assert_eq!(s3.cmp_rational(&r(17320508, 10000000)), Ordering::Greater);
        assert!((s2.to_f64() - std::f64::consts::SQRT_2).abs() < 1e-16);
    }
}
