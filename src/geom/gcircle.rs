//! Generalized circles g(q) = a|q|² + bx·qx + by·qy + c with integer
//! coefficients, and the open set g > 0 they bound: a disc (a < 0), the
//! complement of a disc (a > 0) or a half-plane (a = 0). Every free-region
//! constraint is one (DESIGN.md §2); no division is needed to form it.
//!
//! Coefficients are kept primitive (gcd 1), so two constraints are the same
//! curve with the same side iff their coefficient vectors are equal, and the
//! same curve with opposite sides iff they are negatives of each other.
//! One exception: a float-first relocation's constraints are a positive
//! multiple (`FastRegion::raw_constraints`; nothing compares them there),
//! and [`GCircle::primitive`] gives the primitive form for output.

#![warn(missing_docs)]

use super::point::Homogeneous;
use super::predicates::small_lifted_det;
use super::Point;
use crate::exact::dyadic::{common_scale, on_common_scale, small_integers};
use crate::exact::oneroot::{sign_one, OneRoot, RootPoint};
use crate::exact::wide::Wide;
use crate::exact::{Ef, Sign};
use rug::{Integer, Rational};
use std::ops::{Add, Mul, Neg, Shl, Sub};

/// g(q) = a|q|² + bx·qx + by·qy + c, exactly (the module's documentation).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct GCircle {
    /// The coefficient of |q|².
    pub a: Integer,
    /// The coefficient of qx.
    pub bx: Integer,
    /// The coefficient of qy.
    pub by: Integer,
    /// The constant term.
    pub c: Integer,
}

/// The set g > 0 of a generalized circle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// g > 0 inside a circle (a < 0).
    Disc,
    /// g > 0 outside a circle (a > 0).
    Complement,
    /// g > 0 on one side of a line (a = 0).
    HalfPlane,
}

impl Shape {
    /// The name the JSON uses.
    pub fn name(self) -> &'static str {
        match self {
            Shape::Disc => "disc",
            Shape::Complement => "complement",
            Shape::HalfPlane => "halfplane",
        }
    }
}

fn det3(m: [[&Integer; 3]; 3]) -> Integer {
    let minor = |r: usize, s: usize, c0: usize, c1: usize| {
        Integer::from(m[r][c0] * m[s][c1]) - Integer::from(m[s][c0] * m[r][c1])
    };
    Integer::from(m[0][0] * &minor(1, 2, 1, 2)) - Integer::from(m[0][1] * &minor(1, 2, 0, 2))
        + Integer::from(m[0][2] * &minor(1, 2, 0, 1))
}

/// Integers for the coefficient formulas: rug's, or fixed-width ones.
pub trait Ring:
    Clone
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Shl<u32, Output = Self>
    + Neg<Output = Self>
{
}
impl<T> Ring for T where
    T: Clone
        + Add<Output = T>
        + Sub<Output = T>
        + Mul<Output = T>
        + Shl<u32, Output = T>
        + Neg<Output = T>
{
}

/// (a, bx, by, c) of incircle(p1, p2, p3, q) from the points' scaled
/// integer coordinates [X1, Y1, X2, Y2, X3, Y3] (see
/// `GCircle::incircle_of_f64`): a = -det[X Y 1] 2^2s, bx = -det[Y L 1] 2^s,
/// by = det[X L 1] 2^s, c = det[X Y L].
pub fn incircle_coefficients<T: Ring>(v: [T; 6], s: u32) -> [T; 4] {
    let [x1, y1, x2, y2, x3, y3] = v;
    let lift = |x: &T, y: &T| x.clone() * x.clone() + y.clone() * y.clone();
    let (l1, l2, l3) = (lift(&x1, &y1), lift(&x2, &y2), lift(&x3, &y3));
    let d = |u: &T, w: &T| u.clone() - w.clone();
    let (dx2, dx3, dy2, dy3) = (d(&x2, &x1), d(&x3, &x1), d(&y2, &y1), d(&y3, &y1));
    let (dl2, dl3) = (d(&l2, &l1), d(&l3, &l1));
    let cross = |a: &T, b: &T, c: &T, e: &T| a.clone() * b.clone() - c.clone() * e.clone();
    let m0 = cross(&dy2, &dl3, &dy3, &dl2); // det[Y L 1]
    let m1 = cross(&dx2, &dl3, &dx3, &dl2); // det[X L 1]
    let m2 = cross(&dx2, &dy3, &dx3, &dy2); // det[X Y 1]

    // det[X Y L] along the lift column.
    let m3 = l1 * cross(&x2, &y3, &x3, &y2) - l2 * cross(&x1, &y3, &x3, &y1)
        + l3 * cross(&x1, &y2, &x2, &y1);
    [-(m2 << (2 * s)), -(m0 << s), m1 << s, m3]
}

/// The minors of [`incircle_coefficients`] (det[X Y 1], det[Y L 1],
/// det[X L 1], det[X Y L], unshifted) in machine integers, for scaled
/// coordinates of magnitude below 2^62: differences are below 2^63 (i64),
/// lifts and their differences below 2^125 and the 2×2 determinants of
/// coordinates below 2^127 (i128); the products of those with lifts are
/// below 2^252, each exact in 256 bits (`Wide::product`).
pub fn small_incircle_minors(v: [i64; 6]) -> (i128, Wide<4>, Wide<4>, Wide<4>) {
    let w = v.map(|x| x as i128);
    let [x1, y1, x2, y2, x3, y3] = w;
    let lift = |x: i128, y: i128| x * x + y * y;
    let (l1, l2, l3) = (lift(x1, y1), lift(x2, y2), lift(x3, y3));
    let (dx2, dx3, dy2, dy3) = (x2 - x1, x3 - x1, y2 - y1, y3 - y1);
    let (dl2, dl3) = (l2 - l1, l3 - l1);
    let p = Wide::<4>::product;
    let m2 = dx2 * dy3 - dx3 * dy2;
    let m0 = p(dy2, dl3) - p(dy3, dl2);
    let m1 = p(dx2, dl3) - p(dx3, dl2);
    (m2, m0, m1, small_lifted_det(v))
}

/// The integers v_i·2^(k_i) divided by the largest power of two dividing
/// all of them (a positive multiple of the primitive form), each built at
/// its final size (zeros for all zero).
fn without_common_twos(parts: [(Wide<4>, u32); 4]) -> [Integer; 4] {
    let tz = parts
        .iter()
        .filter_map(|(v, k)| v.trailing_zeros().map(|z| z as i64 + *k as i64))
        .min()
        .unwrap_or(0);
    parts.map(|(v, k)| v.to_integer_scaled((k as i64 - tz) as i32))
}

/// The coefficients of [`GCircle::seen_from_f64`] in machine integers,
/// when the points and q on their common scale are below 2^61 (so their
/// differences are below 2^62): G(Z) in the scaled coordinates Z, and s.
pub fn small_seen_from(points: &[[f64; 2]], q: [f64; 2]) -> Option<([Wide<4>; 4], u32)> {
    match *points {
        [a, b, d] => {
            let (v, s, bits) = on_common_scale([a[0], a[1], b[0], b[1], d[0], d[1], q[0], q[1]])?;
            let z = small_integers(&v, s, bits + 1)?;
            let rel = |k: usize| z[k] - z[6 + k % 2];
            let (m2, m0, m1, m3) = small_incircle_minors([0, 1, 2, 3, 4, 5].map(rel));
            Some(([Wide::of_i128(-m2), -m0, m1, m3], s))
        }
        [a, b] => {
            let (v, s, bits) = on_common_scale([a[0], a[1], b[0], b[1], q[0], q[1]])?;
            let z = small_integers(&v, s, bits + 1)?;
            let [x1, y1, x2, y2] = [0, 1, 2, 3].map(|k| (z[k] - z[4 + k % 2]) as i128);
            let c = x1 * y2 - y1 * x2;
            Some(([0, y1 - y2, x2 - x1, c].map(Wide::of_i128), s))
        }
        _ => None,
    }
}

/// (bx, by, c) of orient(p1, p2, q) from scaled [X1, Y1, X2, Y2].
pub fn orient_coefficients<T: Ring>(v: [T; 4], s: u32) -> [T; 3] {
    let [x1, y1, x2, y2] = v;
    let c = x1.clone() * y2.clone() - y1.clone() * x2.clone();
    [(y1 - y2) << s, (x2 - x1) << s, c]
}

/// The incircle minors of three points relative to the fourth (scaled).
fn relative_circle<const N: usize>(w: [Wide<N>; 8]) -> [Wide<N>; 4] {
    let rel = [
        w[0] - w[6],
        w[1] - w[7],
        w[2] - w[6],
        w[3] - w[7],
        w[4] - w[6],
        w[5] - w[7],
    ];
    incircle_coefficients(rel, 0)
}

impl GCircle {
    /// The constraint with these coefficients made primitive; `None` when
    /// all are zero (no curve). The common power of two goes by a shift;
    /// the odd gcd starts from the shortest odd part and stops at 1.
    pub fn new(a: Integer, bx: Integer, by: Integer, c: Integer) -> Option<GCircle> {
        let mut v = [a, bx, by, c];
        let tz = v.iter().filter_map(|x| x.find_one(0)).min()?;
        if tz > 0 {
            for x in &mut v {
                *x >>= tz;
            }
        }
        // The gcd is odd now, so it divides each odd part: start from the
        // shortest odd part (for a circle the |q|² coefficient's, ~2^2s
        // shorter than the coefficient itself).
        let odd_bits = |x: &Integer| x.significant_bits() - x.find_one(0).unwrap_or(0);
        let first = (0..4)
            .filter(|&k| v[k] != 0)
            .min_by_key(|&k| odd_bits(&v[k]))?;
        let mut g = Integer::from(&v[first] >> v[first].find_one(0).unwrap_or(0));
        g.abs_mut();
        for k in (0..4).filter(|&k| k != first && v[k] != 0) {
            if g == 1 {
                break;
            }
            g.gcd_mut(&v[k]);
        }
        if g != 1 {
            for x in &mut v {
                x.div_exact_mut(&g);
            }
        }
        let [a, bx, by, c] = v;
        Some(GCircle { a, bx, by, c })
    }

    /// The primitive form of these coefficients (a positive multiple of
    /// it, as a float-first relocation lists them, gives the same).
    pub fn primitive(&self) -> GCircle {
        GCircle::new(
            self.a.clone(),
            self.bx.clone(),
            self.by.clone(),
            self.c.clone(),
        )
        .unwrap_or_else(|| self.clone())
    }

    /// `incircle_of` for f64 points, on their common integer scale 2^s
    /// (`exact::dyadic`): rows (X, Y, L = X² + Y², 1). The minors without
    /// the x or y column scale as 2^-3s, the one without the lift as 2^-2s,
    /// the one without 1 as 2^-4s; times 2^4s (positive) the coefficients
    /// are (a' 2^2s, bx' 2^s, by' 2^s, c') with the primed minors in
    /// scaled coordinates. Each 3×3 minor with a column of ones is a 2×2
    /// determinant of differences.
    ///
    /// With |X|, |Y| < 2^B the coefficients are below 2^(2B+3+2s) (a),
    /// 2^(3B+4+s) (b) and 2^(4B+4) (c): when that fits, the arithmetic is
    /// done in fixed-width integers on the stack (`exact::wide`, exact
    /// modulo 2^(64N), so exact for results of known size), else in rug.
    pub fn incircle_of_f64(p: [[f64; 2]; 3]) -> Option<GCircle> {
        let [a, bx, by, c] = GCircle::incircle_raw_f64(p)?;
        GCircle::new(a, bx, by, c)
    }

    /// The coefficients of `incircle_of_f64` before they are made
    /// primitive (a positive multiple of them).
    pub fn incircle_raw_f64(p: [[f64; 2]; 3]) -> Option<[Integer; 4]> {
        let (d, s, b) = on_common_scale([p[0][0], p[0][1], p[1][0], p[1][1], p[2][0], p[2][1]])?;
        if let Some(v) = small_integers(&d, s, b) {
            let (m2, m0, m1, m3) = small_incircle_minors(v);
            return Some(without_common_twos([
                (Wide::of_i128(-m2), 2 * s),
                (-m0, s),
                (m1, s),
                (m3, 0),
            ]));
        }
        let need = (2 * b + 3 + 2 * s).max(3 * b + 4 + s).max(4 * b + 4) + 1;
        Some(if need <= 320 {
            incircle_coefficients(d.map(|v| v.wide::<5>(s)), s).map(Wide::to_integer)
        } else if need <= 512 {
            incircle_coefficients(d.map(|v| v.wide::<8>(s)), s).map(Wide::to_integer)
        } else {
            incircle_coefficients(d.map(|v| v.scaled(s)), s)
        })
    }

    /// `orient_of` for f64 points on their common scale 2^s: bx = Y1 - Y2,
    /// by = X2 - X1 (scale 2^-s) and c = X1 Y2 - Y1 X2 (2^-2s), times 2^2s;
    /// below 2^(B+1+s) and 2^(2B+1) for |X|, |Y| < 2^B (fixed width when
    /// that fits, as in `incircle_of_f64`).
    pub fn orient_of_f64(p: [[f64; 2]; 2]) -> Option<GCircle> {
        let [a, bx, by, c] = GCircle::orient_raw_f64(p)?;
        GCircle::new(a, bx, by, c)
    }

    /// The coefficients of `orient_of_f64` before they are made primitive.
    pub fn orient_raw_f64(p: [[f64; 2]; 2]) -> Option<[Integer; 4]> {
        let (d, s, b) = on_common_scale([p[0][0], p[0][1], p[1][0], p[1][1]])?;
        if let Some([x1, y1, x2, y2]) = small_integers(&d, s, b) {
            // Below 2^62: the differences fit i64, the products i128.
            let c = x1 as i128 * y2 as i128 - y1 as i128 * x2 as i128;
            let (bx, by) = ((y1 - y2) as i128, (x2 - x1) as i128);
            return Some(without_common_twos([
                (Wide::of_i128(0), 0),
                (Wide::of_i128(bx), s),
                (Wide::of_i128(by), s),
                (Wide::of_i128(c), 0),
            ]));
        }
        let need = (b + 1 + s).max(2 * b + 1) + 1;
        let [bx, by, c] = if need <= 256 {
            orient_coefficients(d.map(|v| v.wide::<4>(s)), s).map(Wide::to_integer)
        } else {
            orient_coefficients(d.map(|v| v.scaled(s)), s)
        };
        Some([Integer::new(), bx, by, c])
    }

    /// The curve through f64 points (three: incircle, two: orient) seen
    /// from the f64 point q: points and q on their common scale 2^s
    /// (`exact::dyadic`), translated so that q is the origin, and the exact
    /// coefficients of G(Z) = (positive multiple of) g(q + Z/2^s) in the
    /// scaled coordinates Z: the unshifted minors of `incircle_of_f64`, or
    /// a line's orient coefficients. Translated coordinates are below
    /// 2^(B+1), so the minors are below 2^(4(B+1)+4): fixed-width integers,
    /// `None` beyond 512 bits. The numbers are small when the points are
    /// near q, as a node's constraints are near the node.
    pub fn seen_from_f64(points: &[[f64; 2]], q: [f64; 2]) -> Option<([Integer; 4], u32)> {
        match *points {
            [a, b, d] => {
                let (v, s, bits) =
                    on_common_scale([a[0], a[1], b[0], b[1], d[0], d[1], q[0], q[1]])?;
                let need = 4 * (bits + 1) + 5;
                let coef = if let Some((parts, _)) = small_seen_from(points, q) {
                    parts.map(Wide::to_integer)
                } else if need <= 320 {
                    relative_circle(v.map(|x| x.wide::<5>(s))).map(Wide::to_integer)
                } else if need <= 512 {
                    relative_circle(v.map(|x| x.wide::<8>(s))).map(Wide::to_integer)
                } else {
                    return None;
                };
                Some((coef, s))
            }
            [a, b] => {
                let (v, s, bits) = on_common_scale([a[0], a[1], b[0], b[1], q[0], q[1]])?;
                if 2 * (bits + 1) + 4 > 256 {
                    return None;
                }
                let w = v.map(|x| x.wide::<4>(s));
                let rel = [w[0] - w[4], w[1] - w[5], w[2] - w[4], w[3] - w[5]];
                let [bx, by, c] = orient_coefficients(rel, 0);
                Some(([Wide::ZERO, bx, by, c].map(Wide::to_integer), s))
            }
            _ => None,
        }
    }

    /// Whether h is a positive multiple of self (h = λ self, λ > 0): with
    /// k a non-zero coefficient of self, sign(h_k) =
    /// sign(self_k) and h_i self_k = h_k self_i for every i (then
    /// λ = h_k / self_k).
    pub fn is_positive_multiple(&self, h: &[Integer; 4]) -> bool {
        let g = [&self.a, &self.bx, &self.by, &self.c];
        // λ = 1 (a float-first relocation lists what recomputing gives).
        if (0..4).all(|i| *g[i] == h[i]) {
            return g.iter().any(|x| !x.is_zero());
        }
        let Some(k) = (0..4).find(|&k| *g[k] != 0) else {
            return false;
        };
        h[k].cmp0() == g[k].cmp0()
            && (0..4)
                .filter(|&i| i != k)
                .all(|i| Integer::from(&h[i] * g[k]) == Integer::from(&h[k] * g[i]))
    }

    /// The constraint from rational coefficients (scaled to integers).
    pub fn from_rationals(
        a: &Rational,
        bx: &Rational,
        by: &Rational,
        c: &Rational,
    ) -> Option<GCircle> {
        let den = [a, bx, by, c]
            .iter()
            .fold(Integer::from(1), |l, r| l.lcm(r.denom()));
        let int = |r: &Rational| r.numer() * Integer::from(&den / r.denom());
        GCircle::new(int(a), int(bx), int(by), int(c))
    }

    /// The line through p with direction d, with g > 0 on its left:
    /// g(q) = d × (q - p) = -dy qx + dx qy + (dy px - dx py).
    pub fn line_through(p: &Point, d: &[Rational; 2]) -> Option<GCircle> {
        let c = Rational::from(&d[1] * &p.x) - Rational::from(&d[0] * &p.y);
        GCircle::from_rationals(&Rational::new(), &Rational::from(-&d[1]), &d[0], &c)
    }

    /// g(q) = incircle(p1, p2, p3, q): the 4x4 determinant with rows
    /// (XW, YW, X²+Y², W²) for p1, p2, p3 and (qx, qy, |q|², 1) for q,
    /// expanded along q's row: g = Σ_j q_j C_4j with cofactors
    /// C_4j = (-1)^(4+j) M_4j. Scaling p's rows by W² > 0 keeps the sign.
    pub fn incircle_of(p1: &Homogeneous, p2: &Homogeneous, p3: &Homogeneous) -> Option<GCircle> {
        let rows: Vec<[Integer; 4]> = [p1, p2, p3]
            .iter()
            .map(|p| {
                [
                    Integer::from(&p.x * &p.w),
                    Integer::from(&p.y * &p.w),
                    Integer::from(p.x.square_ref()) + Integer::from(p.y.square_ref()),
                    Integer::from(p.w.square_ref()),
                ]
            })
            .collect();
        let minor = |skip: usize| {
            let cols: Vec<usize> = (0..4).filter(|&c| c != skip).collect();
            det3([0, 1, 2].map(|r| [&rows[r][cols[0]], &rows[r][cols[1]], &rows[r][cols[2]]]))
        };
        // (-1)^(4+j) with j = 1..4 for columns x, y, lift, 1.
        let bx = -minor(0);
        let by = minor(1);
        let a = -minor(2);
        let c = minor(3);
        GCircle::new(a, bx, by, c)
    }

    /// g(q) = orient(p1, p2, q) = `det[[X1,Y1,W1],[X2,Y2,W2],[qx,qy,1]]`
    /// expanded along the last row.
    pub fn orient_of(p1: &Homogeneous, p2: &Homogeneous) -> Option<GCircle> {
        let bx = Integer::from(&p1.y * &p2.w) - Integer::from(&p1.w * &p2.y);
        let by = Integer::from(&p1.w * &p2.x) - Integer::from(&p1.x * &p2.w);
        let c = Integer::from(&p1.x * &p2.y) - Integer::from(&p1.y * &p2.x);
        GCircle::new(Integer::new(), bx, by, c)
    }

    /// −g: the same curve, the other side.
    pub fn negated(&self) -> GCircle {
        GCircle {
            a: -self.a.clone(),
            bx: -self.bx.clone(),
            by: -self.by.clone(),
            c: -self.c.clone(),
        }
    }

    /// Whether g = 0 is a line (a = 0).
    pub fn is_line(&self) -> bool {
        self.a == 0
    }

    /// Where g > 0: a disc, a disc's complement or a half-plane.
    pub fn shape(&self) -> Shape {
        match self.a.cmp0() {
            std::cmp::Ordering::Less => Shape::Disc,
            std::cmp::Ordering::Greater => Shape::Complement,
            std::cmp::Ordering::Equal => Shape::HalfPlane,
        }
    }

    /// Exact sign of g at a rational point: W²g = a(X²+Y²) + bx XW + by YW + cW².
    pub fn sign_at(&self, p: &Point) -> Sign {
        self.sign_at_hom(&Homogeneous::of(p))
    }

    /// [`GCircle::sign_at`] at a point in homogeneous coordinates.
    pub fn sign_at_hom(&self, h: &Homogeneous) -> Sign {
        let v = (&self.a * (Integer::from(h.x.square_ref()) + Integer::from(h.y.square_ref())))
            + Integer::from(&self.bx * &h.x) * &h.w
            + Integer::from(&self.by * &h.y) * &h.w
            + (&self.c * Integer::from(h.w.square_ref()));
        Sign::of_ordering(v.cmp0())
    }

    /// g at a rational point, exactly.
    pub fn value_at(&self, p: &Point) -> Rational {
        let q2 = Rational::from(p.x.square_ref()) + Rational::from(p.y.square_ref());
        q2 * &self.a + Rational::from(&p.x * &self.bx) + Rational::from(&p.y * &self.by) + &self.c
    }

    /// Exact sign of g at a one-root point (x0 + x1√d, y0 + y1√d):
    /// g = A + B√d with A = a(x0² + y0² + (x1² + y1²)d) + bx x0 + by y0 + c
    /// and B = 2a(x0x1 + y0y1) + bx x1 + by y1.
    pub fn sign_at_root(&self, p: &RootPoint) -> Sign {
        let (x0, x1, y0, y1) = (&p.x.a, &p.x.b, &p.y.a, &p.y.b);
        let d = p.d();
        let sq = Rational::from(x0.square_ref()) + Rational::from(y0.square_ref());
        let sq1 = (Rational::from(x1.square_ref()) + Rational::from(y1.square_ref())) * d;
        let big_a = (sq + sq1) * &self.a
            + Rational::from(x0 * &self.bx)
            + Rational::from(y0 * &self.by)
            + &self.c;
        let cross = Rational::from(x0 * x1) + Rational::from(y0 * y1);
        let big_b = cross * Integer::from(&self.a * 2u32)
            + Rational::from(x1 * &self.bx)
            + Rational::from(y1 * &self.by);
        sign_one(&big_a, &big_b, d)
    }

    /// Centre of a circle: -b / (2a).
    pub fn center(&self) -> Option<Point> {
        if self.is_line() {
            return None;
        }
        let two_a = Integer::from(&self.a * 2u32);
        Some(Point::new(
            Rational::from((-self.bx.clone(), two_a.clone())),
            Rational::from((-self.by.clone(), two_a)),
        ))
    }

    /// Squared radius of a circle: |b|² / (4a²) - c / a.
    pub fn radius2(&self) -> Option<Rational> {
        if self.is_line() {
            return None;
        }
        let b2 = Integer::from(self.bx.square_ref()) + Integer::from(self.by.square_ref());
        let four_a2 = Integer::from(self.a.square_ref()) * 4u32;
        Some(Rational::from((b2, four_a2)) - Rational::from((self.c.clone(), self.a.clone())))
    }

    /// The gradient ∇g = (2a qx + bx, 2a qy + by) at a one-root point.
    pub fn gradient_at(&self, p: &RootPoint) -> [OneRoot; 2] {
        let two_a = Rational::from(Integer::from(&self.a * 2u32));
        let comp = |v: &OneRoot, b: &Integer| {
            OneRoot::new(
                Rational::from(&v.a * &two_a) + b,
                Rational::from(&v.b * &two_a),
                v.d.clone(),
            )
        };
        [comp(&p.x, &self.bx), comp(&p.y, &self.by)]
    }

    /// The points where g = 0 and o = 0 (none for equal, concentric or
    /// parallel curves). Two circles meet on their radical line
    /// o.a g - a o = 0; a line meets a circle where its parametrisation
    /// q0 + t dir solves a quadratic; the roots share one radicand.
    pub fn intersect(&self, o: &GCircle) -> Vec<RootPoint> {
        self.meet(o, None)
    }

    /// Root number `r` of [`GCircle::intersect`] alone (the other is not built).
    pub fn intersect_root(&self, o: &GCircle, r: usize) -> Option<RootPoint> {
        self.meet(o, Some(r)).pop()
    }

    fn meet(&self, o: &GCircle, only: Option<usize>) -> Vec<RootPoint> {
        if self.is_line() && o.is_line() {
            return lines_meet(self, o).into_iter().collect();
        }
        match self.circle_and_line(o) {
            Some((circle, line)) => line_meets_circle(&line, circle, only),
            None => Vec::new(),
        }
    }

    /// Whether two curves, not both lines, have exactly one common point
    /// (they touch: a double root of their intersection). Only the
    /// discriminant of `intersect`'s quadratic is formed: zero.
    pub fn touches(&self, o: &GCircle) -> bool {
        if self.is_line() && o.is_line() {
            return false;
        }
        self.circle_and_line(o)
            .is_some_and(|(circle, line)| line_circle_discriminant(&line, circle).0 == 0)
    }

    /// For a circle and a curve: the circle and the line through their
    /// common points (the other curve itself, or the radical line of two
    /// circles); `None` for concentric circles (no radical line).
    fn circle_and_line<'a>(&'a self, o: &'a GCircle) -> Option<(&'a GCircle, GCircle)> {
        match (self.is_line(), o.is_line()) {
            (false, true) => Some((self, o.clone())),
            (true, _) => Some((o, self.clone())),
            (false, false) => {
                let l = GCircle {
                    a: Integer::new(),
                    bx: Integer::from(&o.a * &self.bx) - Integer::from(&self.a * &o.bx),
                    by: Integer::from(&o.a * &self.by) - Integer::from(&self.a * &o.by),
                    c: Integer::from(&o.a * &self.c) - Integer::from(&self.a * &o.c),
                };
                (l.bx != 0 || l.by != 0).then_some((self, l))
            }
        }
    }

    /// A rational point on the line g = 0 (a = 0): -c u / |u|².
    pub fn line_point(&self) -> Point {
        let u2 = Integer::from(self.bx.square_ref()) + Integer::from(self.by.square_ref());
        Point::new(
            Rational::from((-Integer::from(&self.c * &self.bx), u2.clone())),
            Rational::from((-Integer::from(&self.c * &self.by), u2)),
        )
    }

    /// Direction of travel along the curve with g > 0 on the left, at a
    /// point: ∇g rotated clockwise, (∂g/∂y, -∂g/∂x).
    pub fn travel_direction_at(&self, p: &RootPoint) -> [OneRoot; 2] {
        let [gx, gy] = self.gradient_at(p);
        [
            gy,
            OneRoot {
                a: -gx.a,
                b: -gx.b,
                d: gx.d,
            },
        ]
    }
}

/// f64 shadow of a generalized circle's coefficients, with error bounds.
#[derive(Clone, Copy, Debug)]
pub struct ApproxCircle {
    /// a, with its error bound.
    pub a: Ef,
    /// bx, with its error bound.
    pub bx: Ef,
    /// by, with its error bound.
    pub by: Ef,
    /// c, with its error bound.
    pub c: Ef,
}

/// What the filter knows about where two curves meet.
#[derive(Clone, Debug)]
pub enum ApproxMeet {
    /// Certainly no common point.
    Disjoint,
    /// Every common point (the first `.1` of the array), each within its
    /// error bounds.
    Points([[Ef; 2]; 2], usize),
    /// The filter cannot tell (tangency, parallel, huge numbers...).
    Unknown,
}

impl ApproxCircle {
    /// The coefficients scaled by one power of two so that the largest is
    /// near 1 (a positive factor: the same constraint; exact in binary), then
    /// rounded: within 2u relative each, plus the subnormal floor.
    pub fn of(g: &GCircle) -> ApproxCircle {
        let coefs = [&g.a, &g.bx, &g.by, &g.c];
        let top = coefs
            .iter()
            .map(|v| v.significant_bits())
            .max()
            .unwrap_or(0) as i32;
        let scaled = |v: &Integer| {
            if v.is_zero() {
                return Ef::exact(0.0);
            }
            let (m, e) = v.to_f64_exp();
            Ef::of_scaled(m, e as i32 - top)
        };
        ApproxCircle {
            a: scaled(&g.a),
            bx: scaled(&g.bx),
            by: scaled(&g.by),
            c: scaled(&g.c),
        }
    }

    /// g(P + z) as a function of z, for an f64 point P, from the exact
    /// coefficients: with P = (X, Y)/2^s on its integer scale (`dyadic`),
    /// 2^2s g(P + z) = A|z|² + B·z + C with A = 2^2s a,
    /// B = 2^s (2a(X, Y) + 2^s b) and C = a(X² + Y²) + 2^s (b·(X, Y)) + 2^2s c,
    /// computed exactly and rounded once (each within 2u relative): far
    /// tighter than translating the curve in f64.
    pub fn translated(g: &GCircle, p: [f64; 2]) -> Option<ApproxCircle> {
        let ([x, y], s) = common_scale(p)?;
        let two_a = Integer::from(&g.a << 1);
        let big_a = Integer::from(&g.a << (2 * s));
        let bx = (Integer::from(&two_a * &x) + Integer::from(&g.bx << s)) << s;
        let by = (Integer::from(&two_a * &y) + Integer::from(&g.by << s)) << s;
        let lift = Integer::from(x.square_ref()) + Integer::from(y.square_ref());
        let lin = Integer::from(&g.bx * &x) + Integer::from(&g.by * &y);
        let c = Integer::from(&g.a * &lift) + (lin << s) + Integer::from(&g.c << (2 * s));
        Some(ApproxCircle::of(&GCircle {
            a: big_a,
            bx,
            by,
            c,
        }))
    }

    /// The curve through f64 points (three: incircle, two: orient; as
    /// [`GCircle::seen_from_f64`]) in coordinates z relative to the f64
    /// point q, times a positive power of two: the exact minors of the
    /// points moved to q, each rounded once. `None` beyond machine
    /// integers (then [`ApproxCircle::translated`] from exact coefficients).
    pub fn seen_from(points: &[[f64; 2]], q: [f64; 2]) -> Option<ApproxCircle> {
        // G(Z) with Z = 2^s z: the z-coefficients are (α 2^2s, β 2^s, γ).
        let ([a, bx, by, c], s) = small_seen_from(points, q)?;
        let parts = [(a, 2 * s), (bx, s), (by, s), (c, 0)].map(|(v, k)| {
            let (m, e) = v.to_f64_exp();
            (m, e + k as i32)
        });
        let top = parts.iter().filter(|p| p.0 != 0.0).map(|p| p.1).max()?;
        let [a, bx, by, c] = parts.map(|(m, e)| Ef::of_scaled(m, e - top));
        Some(ApproxCircle { a, bx, by, c })
    }

    /// The same curve with the other side: -g.
    pub fn negated(self) -> ApproxCircle {
        ApproxCircle {
            a: -self.a,
            bx: -self.bx,
            by: -self.by,
            c: -self.c,
        }
    }

    /// g at an approximate point.
    #[inline]
    pub fn eval(&self, p: &[Ef; 2]) -> Ef {
        self.a * (p[0].square() + p[1].square()) + self.bx * p[0] + self.by * p[1] + self.c
    }

    /// The sign of g at an enclosed point, as `eval(z).sign()` would give
    /// it, from one plain evaluation and one bound instead of running
    /// errors through every product.
    ///
    /// With v the computed g(ẑ) at the centres (ĝ, ẑ) of the enclosures,
    /// g(z) - v splits in three. Rounding: the evaluation has depth 6
    /// (x², +y², a·, +b_x x, +b_y y, +c), so |v - ĝ(ẑ)| ≤ γ₆ P with P =
    /// |â|(x̂²+ŷ²) + |b̂_x x̂| + |b̂_y ŷ| + |ĉ|, γ₆ < 7u. Coefficients:
    /// |g(z) - ĝ(z)| ≤ e_a(X²+Y²) + e_bx X + e_by Y + e_c with X = |x̂| + e_x
    /// ≥ |x|. Point: |ĝ(z) - ĝ(ẑ)| is at most |â|((2|x̂| + e_x)e_x +
    /// (2|ŷ| + e_y)e_y) plus |b̂_x| e_x + |b̂_y| e_y (x² - x̂² = (x + x̂)(x -
    /// x̂)). The bound's own rounding and underflow are the margin and floor
    /// of [`Ef::sign`].
    pub fn sign_at(&self, z: &[Ef; 2]) -> Option<Sign> {
        let (a, bx, by, c) = (self.a, self.bx, self.by, self.c);
        let ([x, y], [ex, ey]) = ([z[0].v, z[1].v], [z[0].e, z[1].e]);
        let s = x * x + y * y;
        let (t0, t1, t2) = (a.v * s, bx.v * x, by.v * y);
        let v = t0 + t1 + t2 + c.v;
        let rounding = 7.0 * crate::exact::filter::U * (t0.abs() + t1.abs() + t2.abs() + c.v.abs());
        let (big_x, big_y) = (x.abs() + ex, y.abs() + ey);
        let coefficients =
            a.e * (big_x * big_x + big_y * big_y) + bx.e * big_x + by.e * big_y + c.e;
        let point = a.v.abs() * ((2.0 * x.abs() + ex) * ex + (2.0 * y.abs() + ey) * ey)
            + bx.v.abs() * ex
            + by.v.abs() * ey;
        Ef {
            v,
            e: rounding + coefficients + point,
        }
        .sign()
    }

    /// A circle's centre m = -b/(2a) and squared radius r² = |m|² - c/a
    /// (g = a|q - m|² - a r²), with one division: i = 1/(2a), m = -b i,
    /// c/a = 2c i; `None` when the filter cannot bound a away from 0.
    ///
    /// The values are those of the running-error filter; the bounds come
    /// from one derivation each instead of a bound per operation (as
    /// [`ApproxCircle::sign_at`]). With enclosures (v̂, e) of a, b, c and
    /// A = 2a (doubling exact, e_A = 2e_a), and |Â|_lo = |Â| - e_A (the
    /// margin of [`Ef::div`]):
    ///
    /// - |1/A - i| ≤ e_i = |i| e_A / |Â|_lo, plus u|i| for its rounding;
    /// - for m_x = -b_x i, |M_x - m̂_x| ≤ e_bx (|i| + e_i) + |b̂_x| e_i, plus
    ///   u|m̂_x|;
    /// - for r² = m_x² + m_y² - 2c i, each square errs by (2|m̂| + e_m) e_m,
    ///   the product by 2(e_c (|i| + e_i) + |ĉ| e_i), and the rounding of
    ///   the five operations (depth 3) by γ₃ of the sum of their
    ///   magnitudes, taken as 4u.
    ///
    /// Each value that can underflow adds η (4η per product, as [`Ef`]'s
    /// product), and the bounds' own roundings are the margin and floor
    /// that every use of them adds (`Ef::radius`, `Ef::sign`). Test:
    /// `centre_and_radius2_enclose_the_exact_ones`.
    #[inline(always)]
    pub fn centre_and_radius2(&self) -> Option<([Ef; 2], Ef)> {
        use crate::exact::filter::{ETA, U};
        let (two_a, e_two_a) = (2.0 * self.a.v, 2.0 * self.a.e);
        // |Â| - e_A·(1 + 2^-20) - 2^-900, as `Ef::div`: the divisor bounded
        // away from 0 (NaN fails too).
        let lo = two_a.abs() - Ef { v: 0.0, e: e_two_a }.radius();
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(lo > 0.0) {
            return None;
        }
        let inv = 1.0 / two_a;
        let e_inv = inv.abs() * e_two_a / lo + U * inv.abs() + ETA;
        let (bx, by, c) = (self.bx, self.by, self.c);
        let (mx, my) = (-(bx.v * inv), -(by.v * inv));
        let big_inv = inv.abs() + e_inv;
        let e_mx = bx.e * big_inv + bx.v.abs() * e_inv + U * mx.abs() + 4.0 * ETA;
        let e_my = by.e * big_inv + by.v.abs() * e_inv + U * my.abs() + 4.0 * ETA;
        let (sx, sy, ci) = (mx * mx, my * my, 2.0 * (c.v * inv));
        let r2 = sx + sy - ci;
        let e_r2 = (2.0 * mx.abs() + e_mx) * e_mx
            + (2.0 * my.abs() + e_my) * e_my
            + 2.0 * (c.e * big_inv + c.v.abs() * e_inv)
            + 4.0 * U * (sx + sy + ci.abs())
            + 12.0 * ETA;
        let ok = (e_inv + e_r2).is_finite();
        ok.then_some((
            [Ef { v: mx, e: e_mx }, Ef { v: my, e: e_my }],
            Ef { v: r2, e: e_r2 },
        ))
    }

    fn is_line(&self) -> bool {
        self.a.v == 0.0 && self.a.e == 0.0
    }

    /// The circle and the line of [`ApproxCircle::meet`]: the common
    /// points of two curves are those of `circle` with `line` (for two
    /// circles the radical line o.a·self - self.a·o); `None` for two lines.
    fn circle_and_line(&self, o: &ApproxCircle) -> Option<(ApproxCircle, ApproxCircle)> {
        match (self.is_line(), o.is_line()) {
            (true, true) => None,
            (false, true) => Some((*self, *o)),
            (true, false) => Some((*o, *self)),
            (false, false) => {
                let [bx, by] = self.radical_normal(o);
                let c = o.a * self.c - self.a * o.c;
                Some((
                    *self,
                    ApproxCircle {
                        a: Ef::exact(0.0),
                        bx,
                        by,
                        c,
                    },
                ))
            }
        }
    }

    /// The normal (β) of the radical line o.a·self - self.a·o of two circles.
    fn radical_normal(&self, o: &ApproxCircle) -> [Ef; 2] {
        [o.a * self.bx - self.a * o.bx, o.a * self.by - self.a * o.by]
    }

    /// The second common point of two curves that both pass through k
    /// (exactly: a known input point), and its root number in
    /// [`ApproxCircle::meet`] and `GCircle::intersect`, without a square
    /// root. `None` for two lines, and where the filter cannot tell the
    /// curves are not tangent at k (or not the same curve).
    ///
    /// Both points lie on `line` (see `circle_and_line`), k + s·dir with
    /// dir = (-l_y, l_x) the direction `meet` uses. On the circle,
    /// c(k + s·dir) = c(k) + s ∇c(k)·dir + s² a|dir|², and c(k) = 0: the
    /// roots are s = 0 (k) and s = -∇c(k)·dir / (a|dir|²) (the other point).
    /// `meet` numbers its roots by t = (-B ± √D)/(2A), A = a|dir|², root 0
    /// first: root 0 has the larger t·sign(a), so the other point is root
    /// 0 iff s·sign(a) > 0, i.e. iff ∇c(k)·dir < 0. A zero ∇c(k)·dir is a
    /// tangency at k (one double root); a zero dir, the same circle twice.
    pub fn meet_again(&self, o: &ApproxCircle, k: &[Ef; 2]) -> Option<([Ef; 2], u8)> {
        // The line's normal only (its constant term is not needed).
        let (circle, normal) = match (self.is_line(), o.is_line()) {
            (true, true) => return None,
            (false, true) => (self, [o.bx, o.by]),
            (true, false) => (o, [self.bx, self.by]),
            (false, false) => (self, self.radical_normal(o)),
        };
        let dir = [-normal[1], normal[0]];
        let two_a = circle.a.twice();
        let grad = [two_a * k[0] + circle.bx, two_a * k[1] + circle.by];
        let slope = grad[0] * dir[0] + grad[1] * dir[1];
        let root = match slope.sign()? {
            Sign::Negative => 0,
            Sign::Positive => 1,
            Sign::Zero => return None,
        };
        let big_a = circle.a * (dir[0].square() + dir[1].square());
        let s = (-slope).div(big_a)?;
        Some(([k[0] + s * dir[0], k[1] + s * dir[1]], root))
    }

    /// Whether two curves with a common point are certainly different
    /// (not one curve at two scales): for two circles, a radical line with
    /// a certainly non-zero normal (through a common point, a zero normal
    /// means the same circle); for two lines, a certainly non-zero
    /// determinant of their normals. A circle and a line always differ.
    pub fn differs_from(&self, o: &ApproxCircle) -> bool {
        let nonzero = |x: Ef| x.sign().is_some_and(|s| s != Sign::Zero);
        match (self.is_line(), o.is_line()) {
            (true, true) => nonzero(self.bx * o.by - self.by * o.bx),
            (false, false) => self.radical_normal(o).into_iter().any(nonzero),
            _ => true,
        }
    }

    /// The filtered version of [`GCircle::intersect`] (same formulas).
    pub fn meet(&self, o: &ApproxCircle) -> ApproxMeet {
        let Some((circle, line)) = self.circle_and_line(o) else {
            let det = self.bx * o.by - self.by * o.bx;
            let (Some(x), Some(y)) = (
                (o.c * self.by - self.c * o.by).div(det),
                (self.c * o.bx - o.c * self.bx).div(det),
            ) else {
                return if det.sign() == Some(Sign::Zero) {
                    ApproxMeet::Disjoint
                } else {
                    ApproxMeet::Unknown
                };
            };
            return ApproxMeet::Points([[x, y]; 2], 1);
        };
        let u2 = line.bx.square() + line.by.square();
        let (Some(q0x), Some(q0y)) = ((-(line.c * line.bx)).div(u2), (-(line.c * line.by)).div(u2))
        else {
            return ApproxMeet::Unknown;
        };
        let (dx, dy) = (-line.by, line.bx);
        let q0 = [q0x, q0y];
        let big_a = circle.a * u2;
        let big_b = circle.bx * dx + circle.by * dy;
        let big_c = circle.eval(&q0);
        let disc = big_b.square() - big_a.twice().twice() * big_c;
        match disc.sign() {
            Some(Sign::Negative) => ApproxMeet::Disjoint,
            Some(Sign::Positive) => {
                let (Some(root), Some(inv)) = (disc.sqrt(), Ef::exact(1.0).div(big_a.twice()))
                else {
                    return ApproxMeet::Unknown;
                };
                let at = |t: Ef| [q0x + t * dx, q0y + t * dy];
                let pts = [at((-big_b + root) * inv), at((-big_b - root) * inv)];
                ApproxMeet::Points(pts, 2)
            }
            _ => ApproxMeet::Unknown,
        }
    }
}

fn lines_meet(l1: &GCircle, l2: &GCircle) -> Option<RootPoint> {
    let det = Integer::from(&l1.bx * &l2.by) - Integer::from(&l1.by * &l2.bx);
    if det == 0 {
        return None;
    }
    let x = Integer::from(&l2.c * &l1.by) - Integer::from(&l1.c * &l2.by);
    let y = Integer::from(&l1.c * &l2.bx) - Integer::from(&l2.c * &l1.bx);
    Some(RootPoint::rational(
        Rational::from((x, det.clone())),
        Rational::from((y, det)),
    ))
}

/// Points of the line `l` on the circle `c`, in integers over one common
/// denominator. With u = (l.bx, l.by), w = l.c, U = |u|², the line is
/// q0 + t dir with q0 = -w u/U and dir = (-uy, ux) (so q0 ⟂ dir). On the
/// circle: A t² + B t + C = 0 with A = aU, B = b·dir and C = Cn/U,
/// Cn = a w² - w (b·u) + c U; so D = B² - 4AC = B² - 4a Cn is an integer and
/// t = (-B ± √D)/(2aU). Then, over the denominator 2aU:
/// x = (-2a w ux + B uy) ∓ uy √D, y = (-2a w uy - B ux) ± ux √D.
/// The `+` root (t = (-B + √D)/(2A)) comes first, as in `ApproxCircle::meet`.
/// The discriminant D = B² − 4·a·C of the line's parameter quadratic on
/// the circle, with |u|² and B (u = (l.bx, l.by)): see
/// [`line_meets_circle`].
fn line_circle_discriminant(l: &GCircle, c: &GCircle) -> (Integer, Integer, Integer) {
    let (ux, uy, w) = (&l.bx, &l.by, &l.c);
    let big_u = Integer::from(ux.square_ref()) + Integer::from(uy.square_ref());
    let big_b = Integer::from(&c.by * ux) - Integer::from(&c.bx * uy);
    let bu = Integer::from(&c.bx * ux) + Integer::from(&c.by * uy);
    let cn = (&c.a * Integer::from(w.square_ref())) - Integer::from(w * &bu)
        + Integer::from(&c.c * &big_u);
    let d = Integer::from(big_b.square_ref()) - Integer::from(&c.a * &cn) * 4u32;
    (d, big_u, big_b)
}

fn line_meets_circle(l: &GCircle, c: &GCircle, only: Option<usize>) -> Vec<RootPoint> {
    let (ux, uy, w) = (&l.bx, &l.by, &l.c);
    let (d, big_u, big_b) = line_circle_discriminant(l, c);
    if d < 0 {
        return Vec::new();
    }
    let den = Integer::from(&c.a * &big_u) * 2u32;
    let two_aw = Integer::from(&c.a * w) * 2u32;
    let x0 = Integer::from(&big_b * uy) - Integer::from(&two_aw * ux);
    let y0 = -(Integer::from(&two_aw * uy) + Integer::from(&big_b * ux));
    let point = |s: i32| {
        let (bx1, by1) = if s > 0 {
            (Integer::from(-uy), ux.clone())
        } else {
            (uy.clone(), Integer::from(-ux))
        };
        let q = |n: Integer| Rational::from((n, den.clone()));
        RootPoint {
            x: OneRoot::new(q(x0.clone()), q(bx1), d.clone()),
            y: OneRoot::new(q(y0.clone()), q(by1), d.clone()),
        }
    };
    let roots = if d == 0 { 1 } else { 2 };
    match only {
        Some(r) if r < roots => vec![point(if r == 0 { 1 } else { -1 })],
        Some(_) => Vec::new(),
        None if roots == 1 => vec![point(1)],
        None => vec![point(1), point(-1)],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64) -> Point {
        Point::new(Rational::from(x), Rational::from(y))
    }

    fn h(x: i64, y: i64) -> Homogeneous {
        Homogeneous::of(&p(x, y))
    }

    #[test]
    fn f64_constructions_equal_the_homogeneous_ones() {
        let pts = [
            [0.1, 0.7],
            [-3.5, 2.25],
            [1e-9, 4e7],
            [0.0, 0.0],
            [5e-324, -1.0],
            [0.3333333333333333, 0.5],
            [-2.0, -2.0],
            [0.123456789, 0.987654321],
            [0.30001, -0.7],
            [1e-12, 3e-3],
            [0.5000000000000001, 0.25],
        ];
        let hf = |q: [f64; 2]| Homogeneous::of(&Point::from_f64(q[0], q[1]).unwrap());
        for a in pts {
            for b in pts {
                assert_eq!(
                    GCircle::orient_of_f64([a, b]),
                    GCircle::orient_of(&hf(a), &hf(b))
                );
                for c in pts {
                    assert_eq!(
                        GCircle::incircle_of_f64([a, b, c]),
                        GCircle::incircle_of(&hf(a), &hf(b), &hf(c)),
                        "{a:?} {b:?} {c:?}"
                    );
                }
            }
        }
        // Primitive: the unit circle through f64 points.
        let g = GCircle::incircle_of_f64([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]]).unwrap();
        assert_eq!((g.a, g.c), (Integer::from(-1), Integer::from(1)));
    }

    #[test]
    fn small_minors_equal_the_big_integer_ones() {
        // Extremes of the range (|X| < 2^62) and mixed signs: each minor
        // against incircle_coefficients in rug.
        let m = (1i64 << 62) - 1;
        let sets: [[i64; 6]; 5] = [
            [m, m, -m, m, m, -m],
            [-m, -m, m, m, -m, m],
            [m, -m, 0, 0, -m, m],
            [123_456_789, -987, 1 << 40, -(1 << 61), m, 3],
            [1, 2, 3, 5, 8, 13],
        ];
        for v in sets {
            let (m2, m0, m1, m3) = small_incircle_minors(v);
            let [a, bx, by, c] = super::incircle_coefficients(v.map(Integer::from), 0);
            assert_eq!(-Integer::from(m2), a, "{v:?}");
            assert_eq!(-m0.to_integer(), bx, "{v:?}");
            assert_eq!(m1.to_integer(), by, "{v:?}");
            assert_eq!(m3.to_integer(), c, "{v:?}");
        }
    }

    #[test]
    fn seen_from_a_point_is_the_same_curve_translated() {
        let pts = [[0.1, 0.7], [0.35, 0.2], [0.9, 0.55], [0.5, 0.5], [0.3, 0.4]];
        let q = [0.45, 0.5000000000000001];
        let qp = Point::from_f64(q[0], q[1]).unwrap();
        for (i, j, k) in [(0, 1, 2), (2, 1, 0), (1, 3, 4), (0, 2, 4)] {
            let (a, b, d) = (pts[i], pts[j], pts[k]);
            let g = GCircle::incircle_of_f64([a, b, d]).unwrap();
            let (c, s) = GCircle::seen_from_f64(&[a, b, d], q).unwrap();
            // G(0) has the sign of g(q); G vanishes at the points, moved.
            assert_eq!(Sign::of_ordering(c[3].cmp0()), g.sign_at(&qp));
            assert_eq!(
                Sign::of_ordering(c[0].cmp0()),
                Sign::of_ordering(g.a.cmp0())
            );
            for p in [a, b, d] {
                // (p - q) 2^s, exactly: an integer on the common scale.
                let scaled = |x: f64, y: f64| {
                    let r = (Rational::from_f64(x).unwrap() - Rational::from_f64(y).unwrap()) << s;
                    assert_eq!(*r.denom(), 1);
                    r.numer().clone()
                };
                let (zx, zy) = (scaled(p[0], q[0]), scaled(p[1], q[1]));
                let v = (&c[0] * (Integer::from(zx.square_ref()) + zy.square_ref()))
                    + Integer::from(&c[1] * &zx)
                    + Integer::from(&c[2] * &zy)
                    + &c[3];
                assert_eq!(v, 0, "{p:?}");
            }
        }
        let (l, _) = GCircle::seen_from_f64(&[pts[0], pts[1]], q).unwrap();
        let line = GCircle::orient_of_f64([pts[0], pts[1]]).unwrap();
        assert_eq!(Sign::of_ordering(l[3].cmp0()), line.sign_at(&qp));
        assert_eq!(l[0], 0);
    }

    /// The enclosures of `ApproxCircle::centre_and_radius2` hold the exact
    /// centre and squared radius of every circle their coefficients'
    /// enclosures allow: circles at three scales and nearly straight ones,
    /// their coefficients moved within the bounds (up to a relative 1e-9)
    /// and the moved values taken as exact.
    #[test]
    fn centre_and_radius2_enclose_the_exact_ones() {
        use crate::mesh::order::SplitMix64;
        use rug::Rational;
        let r = |x: f64| Rational::from_f64(x).unwrap();
        let mut rng = SplitMix64(23);
        let mut checked = 0;
        for n in 0..3000 {
            let scale = [1e-5, 1.0, 1e5][n % 3];
            let mut q = || [rng.next_f64() * scale, rng.next_f64() * scale];
            let (p1, p2) = (q(), q());
            let p3 = if n % 4 == 0 {
                // Nearly on the line p1 p2: a huge circle.
                let t = 2.5;
                [
                    p1[0] + t * (p2[0] - p1[0]),
                    (p1[1] + t * (p2[1] - p1[1])) * (1.0 + 1e-9),
                ]
            } else {
                q()
            };
            let Some(g) = GCircle::incircle_of_f64([p1, p2, p3]) else {
                continue;
            };
            let mut approx = ApproxCircle::of(&g);
            // The true coefficients: the values moved by up to their bound,
            // widened to a relative 1e-9 for one case in two.
            let wide = n % 2 == 1;
            let mut exact = [
                Rational::new(),
                Rational::new(),
                Rational::new(),
                Rational::new(),
            ];
            for (k, c) in [&mut approx.a, &mut approx.bx, &mut approx.by, &mut approx.c]
                .into_iter()
                .enumerate()
            {
                if wide {
                    c.e = c.v.abs() * 1e-9;
                }
                let t = 2.0 * rng.next_f64() - 1.0;
                exact[k] = r(c.v) + r(t * c.e * 0.999);
            }
            let Some(([mx, my], r2)) = approx.centre_and_radius2() else {
                continue;
            };
            let [a, bx, by, c] = &exact;
            let two_a = Rational::from(a * 2u32);
            let (ex, ey) = (Rational::from(-bx) / &two_a, Rational::from(-by) / &two_a);
            let er2 = Rational::from(&ex * &ex) + Rational::from(&ey * &ey) - Rational::from(c / a);
            for (name, got, want) in [("x", mx, &ex), ("y", my, &ey), ("r2", r2, &er2)] {
                let err = (r(got.v) - want).abs();
                assert!(err <= r(got.e), "case {n}, {name}: {got:?} vs {want}");
            }
            checked += 1;
        }
        assert!(checked > 2900, "{checked}");
    }

    #[test]
    fn incircle_coefficients() {
        // Unit circle through (1,0), (0,1), (-1,0), ccw: g > 0 inside.
        let g = GCircle::incircle_of(&h(1, 0), &h(0, 1), &h(-1, 0)).unwrap();
        assert_eq!(
            g,
            GCircle {
                a: Integer::from(-1),
                bx: Integer::new(),
                by: Integer::new(),
                c: Integer::from(1)
            }
        );
        assert_eq!(g.shape(), Shape::Disc);
        assert_eq!(g.sign_at(&p(0, 0)), Sign::Positive);
        assert_eq!(g.sign_at(&p(0, -1)), Sign::Zero);
        assert_eq!(g.sign_at(&p(2, 0)), Sign::Negative);
        // Clockwise triple: the complement.
        let g = GCircle::incircle_of(&h(-1, 0), &h(0, 1), &h(1, 0)).unwrap();
        assert_eq!(g.shape(), Shape::Complement);
        // Collinear triple: a half-plane.
        let g = GCircle::incircle_of(&h(0, 0), &h(1, 1), &h(2, 2)).unwrap();
        assert_eq!(g.shape(), Shape::HalfPlane);
        assert_eq!(g.center(), None);
    }

    #[test]
    fn orient_coefficients() {
        let g = GCircle::orient_of(&h(0, 0), &h(1, 0)).unwrap();
        assert_eq!(g.sign_at(&p(5, 1)), Sign::Positive);
        assert_eq!(g.sign_at(&p(5, -1)), Sign::Negative);
        assert_eq!(g.sign_at(&p(-3, 0)), Sign::Zero);
    }

    /// `sign_at` against exact signs: a decided sign holds at the corners
    /// and the centre of the point's enclosure, for circles and lines with
    /// rounded coefficients, and points near and far.
    #[test]
    fn signs_at_enclosed_points_are_exact() {
        use crate::mesh::order::SplitMix64;
        let mut rng = SplitMix64(21);
        let (mut decided, mut total) = (0, 0);
        for n in 0..3000 {
            let mut q = || [rng.next_f64() * 2.0 - 1.0, rng.next_f64() * 2.0 - 1.0];
            let (a, b, c, z) = (q(), q(), q(), q());
            let g = if n % 4 == 3 {
                GCircle::orient_of_f64([a, b])
            } else {
                GCircle::incircle_of_f64([a, b, c])
            };
            let Some(g) = g else { continue };
            let approx = ApproxCircle::of(&g);
            // An enclosure of half-width e round z: from exact to wide.
            let e = [0.0, 1e-300, 1e-15, 1e-9, 1e-3][n % 5];
            let pt = [Ef { v: z[0], e }, Ef { v: z[1], e }];
            total += 1;
            let Some(s) = approx.sign_at(&pt) else {
                continue;
            };
            decided += 1;
            for (dx, dy) in [(0.0, 0.0), (-e, -e), (-e, e), (e, -e), (e, e)] {
                let p = Point::new(
                    Rational::from_f64(z[0]).unwrap() + Rational::from_f64(dx).unwrap(),
                    Rational::from_f64(z[1]).unwrap() + Rational::from_f64(dy).unwrap(),
                );
                assert_eq!(g.sign_at(&p), s, "case {n}: {z:?} ± {e}");
            }
        }
        assert!(decided * 10 > total * 9, "{decided} of {total}");
    }

    /// `meet_again` against `intersect`: for curves through a common point
    /// k (two circles, a circle and a line, either first), the root it names
    /// is the exact common point other than k, inside its enclosure.
    #[test]
    fn the_second_common_point_is_the_named_exact_root() {
        use crate::geom::approx::bounds;
        use crate::mesh::order::SplitMix64;
        let mut rng = SplitMix64(5);
        let (mut checked, mut undecided) = (0, 0);
        for n in 0..600 {
            let mut q = || [rng.next_f64() * 4.0 - 2.0, rng.next_f64() * 4.0 - 2.0];
            let (k, a, b, c, d) = (q(), q(), q(), q(), q());
            let circle = |p| GCircle::incircle_of_f64(p);
            let (Some(g1), Some(g2)) = (
                circle([k, a, b]),
                if n % 3 == 2 {
                    GCircle::orient_of_f64([k, c])
                } else {
                    circle([c, k, d])
                },
            ) else {
                continue;
            };
            let (g1, g2) = if n % 2 == 0 { (g1, g2) } else { (g2, g1) };
            let (a1, a2) = (ApproxCircle::of(&g1), ApproxCircle::of(&g2));
            let kz = [Ef::exact(k[0]), Ef::exact(k[1])];
            assert!(a1.differs_from(&a2));
            let Some((z, r)) = a1.meet_again(&a2, &kz) else {
                undecided += 1;
                continue;
            };
            let kp = RootPoint::rational(
                Rational::from_f64(k[0]).unwrap(),
                Rational::from_f64(k[1]).unwrap(),
            );
            let roots = g1.intersect(&g2);
            assert_eq!(roots.len(), 2, "pair {n}");
            assert!(
                roots[1 - r as usize].same(&kp),
                "pair {n}: k is root {}",
                1 - r
            );
            let other = &roots[r as usize];
            assert!(!other.same(&kp), "pair {n}");
            for (x, e) in [(&other.x, z[0]), (&other.y, z[1])] {
                let [lo, hi] = bounds(e);
                let rat = |v: f64| Rational::from_f64(v).unwrap();
                assert!(x.cmp_rational(&rat(lo)).is_ge() && x.cmp_rational(&rat(hi)).is_le());
            }
            checked += 1;
        }
        assert!(checked > 500 && undecided < 5, "{checked} {undecided}");
        // One circle at two scales is not two curves.
        let g = GCircle::incircle_of_f64([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]).unwrap();
        let twice = GCircle {
            a: Integer::from(&g.a * 2u32),
            bx: Integer::from(&g.bx * 2u32),
            by: Integer::from(&g.by * 2u32),
            c: Integer::from(&g.c * 2u32),
        };
        let (a1, a2) = (ApproxCircle::of(&g), ApproxCircle::of(&twice));
        assert!(!a1.differs_from(&a2));
        assert_eq!(a1.meet_again(&a2, &[Ef::exact(0.0); 2]), None);
    }

    #[test]
    fn intersections() {
        let unit = GCircle::incircle_of(&h(1, 0), &h(0, 1), &h(-1, 0)).unwrap();
        let shifted = GCircle::incircle_of(&h(2, 0), &h(1, 1), &h(0, 0)).unwrap(); // centre (1,0), r = 1
        let pts = unit.intersect(&shifted);
        assert_eq!(pts.len(), 2);
        for q in &pts {
            assert_eq!(unit.sign_at_root(q), Sign::Zero);
            assert_eq!(shifted.sign_at_root(q), Sign::Zero);
            assert!(!q.is_rational()); // (1/2, ±√3/2)
            assert_eq!(q.x.a, Rational::from((1, 2)));
        }
        // Through a common rational point: the other point is rational too.
        let c2 = GCircle::incircle_of(&h(1, 0), &h(3, 2), &h(5, 0)).unwrap();
        let pts = unit.intersect(&c2);
        assert!(pts.iter().all(|q| q.is_rational()), "{pts:?}");
        assert!(pts
            .iter()
            .any(|q| q.same(&RootPoint::rational(Rational::from(1), Rational::new()))));
        let l = GCircle::orient_of(&h(0, 0), &h(1, 1)).unwrap();
        assert_eq!(unit.intersect(&l).len(), 2);
        assert_eq!(
            l.intersect(&GCircle::orient_of(&h(0, 1), &h(1, 2)).unwrap())
                .len(),
            0
        );
        let m = GCircle::orient_of(&h(0, 2), &h(2, 0)).unwrap();
        let x = l.intersect(&m);
        assert!(x[0].same(&RootPoint::rational(Rational::from(1), Rational::from(1))));
    }

    /// x² + y² + bx·x + by·y + c (a = 1): centre (−bx/2, −by/2).
    fn circle(cx: i64, cy: i64, r: i64) -> GCircle {
        let c = cx * cx + cy * cy - r * r;
        GCircle::new(1.into(), (-2 * cx).into(), (-2 * cy).into(), c.into()).unwrap()
    }

    #[test]
    fn touching_curves_have_one_common_point() {
        // Externally (centres 5 apart, radii 2 and 3) and internally
        // (radii 5 and 2, centres 3 apart: the 3-4-5 direction).
        assert!(circle(0, 0, 2).touches(&circle(5, 0, 3)));
        assert!(circle(0, 0, 5).touches(&circle(-3, -4, 10)));
        assert!(circle(0, 0, 2).touches(&circle(5, 0, 3).negated()));
        // Crossing, apart, concentric.
        assert!(!circle(0, 0, 2).touches(&circle(3, 0, 2)));
        assert!(!circle(0, 0, 2).touches(&circle(9, 0, 2)));
        assert!(!circle(0, 0, 2).touches(&circle(0, 0, 3)));
        // The line x = 2 touches the circle of radius 2 about 0; x = 1 cuts it.
        let x_is = |k: i64| GCircle::new(0.into(), 1.into(), 0.into(), (-k).into()).unwrap();
        assert!(circle(0, 0, 2).touches(&x_is(2)));
        assert!(x_is(-2).touches(&circle(0, 0, 2)));
        assert!(!circle(0, 0, 2).touches(&x_is(1)));
        // Two lines never touch.
        let y_is = GCircle::new(0.into(), 0.into(), 1.into(), 0.into()).unwrap();
        assert!(!x_is(2).touches(&y_is));
        assert!(!x_is(2).touches(&x_is(3)));
        // touches agrees with intersect's one double root.
        assert_eq!(circle(0, 0, 2).intersect(&circle(5, 0, 3)).len(), 1);
    }
}
