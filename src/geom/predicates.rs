//! The two predicates of planar Delaunay geometry, decided exactly in three
//! stages (CGAL's filtered-kernel idea):
//!
//! 1. all inputs `Fast` (f64, moderate magnitude): Shewchuk's adaptive
//!    predicates (`robust`), exact on such inputs;
//! 2. otherwise the running-error filter [`Ef`] on the f64 approximations,
//!    with the approximation error of rounded inputs as its starting bound;
//! 3. when the filter cannot decide: the determinant in rug integers, on
//!    homogeneous coordinates (no division, no gcd).
//!
//! Conventions (DESIGN.md section 2):
//! - `orient(a,b,c)` = `det [[ax,ay,1],[bx,by,1],[cx,cy,1]]`
//!   = (bx-ax)(cy-ay) - (by-ay)(cx-ax), > 0 when a, b, c turn left.
//! - `incircle(a,b,c,d)` = det of the rows (x, y, x²+y², 1); subtracting
//!   row d and expanding along the last column gives Shewchuk's 3x3 form
//!   with rows (ax-dx, ay-dy, |a-d|²): > 0 when d is inside the circle
//!   through a, b, c taken counter-clockwise.

use super::point::{Homogeneous, Point, PointSet};
use crate::exact::dyadic::{on_common_scale, small_integers};
use crate::exact::wide::Wide;
use crate::exact::{Ef, Sign};
use robust::Coord;
use rug::{Integer, Rational};

#[inline]
fn coord(p: [f64; 2]) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

impl PointSet {
    /// Point `i` as f64 enclosures for the filter: exact when `is_f64`,
    /// else the rounded shadow.
    #[inline]
    pub fn ef(&self, i: u32) -> [Ef; 2] {
        let [x, y] = self.approx(i);
        if self.is_f64(i) {
            [Ef::exact(x), Ef::exact(y)]
        } else {
            [Ef::rounded(x), Ef::rounded(y)]
        }
    }

    #[inline]
    fn fast(&self, ids: &[u32]) -> bool {
        self.all_fast()
            || ids
                .iter()
                .all(|&i| self.class(i) == super::point::Class::Fast)
    }

    /// Orientation of the triangle (a, b, c): Positive when counter-clockwise.
    #[inline]
    pub fn orient(&self, a: u32, b: u32, c: u32) -> Sign {
        if self.fast(&[a, b, c]) {
            return Sign::of_exact_f64(robust::orient2d(
                coord(self.approx(a)),
                coord(self.approx(b)),
                coord(self.approx(c)),
            ));
        }
        let (pa, pb, pc) = (self.ef(a), self.ef(b), self.ef(c));
        if let Some(s) = orient_filter(pa, pb, pc) {
            return s;
        }
        orient_exact(
            &self.homogeneous(a),
            &self.homogeneous(b),
            &self.homogeneous(c),
        )
    }

    /// Positive when d lies strictly inside the circle through a, b, c
    /// (a, b, c counter-clockwise; the sign flips for clockwise a, b, c).
    #[inline]
    pub fn incircle(&self, a: u32, b: u32, c: u32, d: u32) -> Sign {
        if self.fast(&[a, b, c, d]) {
            return Sign::of_exact_f64(robust::incircle(
                coord(self.approx(a)),
                coord(self.approx(b)),
                coord(self.approx(c)),
                coord(self.approx(d)),
            ));
        }
        let (pa, pb, pc, pd) = (self.ef(a), self.ef(b), self.ef(c), self.ef(d));
        if let Some(s) = incircle_filter(pa, pb, pc, pd) {
            return s;
        }
        incircle_exact(
            &self.homogeneous(a),
            &self.homogeneous(b),
            &self.homogeneous(c),
            &self.homogeneous(d),
        )
    }

    /// Exact orientation with the rug stage only (reference for tests).
    pub fn orient_reference(&self, a: u32, b: u32, c: u32) -> Sign {
        orient_exact(
            &self.homogeneous(a),
            &self.homogeneous(b),
            &self.homogeneous(c),
        )
    }

    /// Exact incircle with the rug stage only (reference for tests).
    pub fn incircle_reference(&self, a: u32, b: u32, c: u32, d: u32) -> Sign {
        incircle_exact(
            &self.homogeneous(a),
            &self.homogeneous(b),
            &self.homogeneous(c),
            &self.homogeneous(d),
        )
    }
}

/// (bx-ax)(cy-ay) - (by-ay)(cx-ax) with a proven error bound.
#[inline]
pub fn orient_filter(a: [Ef; 2], b: [Ef; 2], c: [Ef; 2]) -> Option<Sign> {
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    (bx * cy - by * cx).sign()
}

/// Shewchuk's 3x3 incircle form (rows translated by d) with an error bound.
#[inline]
pub fn incircle_filter(a: [Ef; 2], b: [Ef; 2], c: [Ef; 2], d: [Ef; 2]) -> Option<Sign> {
    let (adx, ady) = (a[0] - d[0], a[1] - d[1]);
    let (bdx, bdy) = (b[0] - d[0], b[1] - d[1]);
    let (cdx, cdy) = (c[0] - d[0], c[1] - d[1]);
    let alift = adx.square() + ady.square();
    let blift = bdx.square() + bdy.square();
    let clift = cdx.square() + cdy.square();
    let det = alift * (bdx * cdy - cdx * bdy)
        + blift * (cdx * ady - adx * cdy)
        + clift * (adx * bdy - bdx * ady);
    det.sign()
}

/// `det [[Xa,Ya,Wa],[Xb,Yb,Wb],[Xc,Yc,Wc]]`: row i is (xi, yi, 1) scaled by
/// Wi > 0, so its sign is the orientation.
pub fn orient_exact(a: &Homogeneous, b: &Homogeneous, c: &Homogeneous) -> Sign {
    let m0 = Integer::from(&b.y * &c.w) - Integer::from(&b.w * &c.y);
    let m1 = Integer::from(&b.x * &c.w) - Integer::from(&b.w * &c.x);
    let m2 = Integer::from(&b.x * &c.y) - Integer::from(&b.y * &c.x);
    let det = m0 * &a.x - m1 * &a.y + m2 * &a.w;
    Sign::of_ordering(det.cmp0())
}

/// The 4x4 determinant with rows (X W, Y W, X² + Y², W²): the lifted row
/// (x, y, x²+y², 1) scaled by W² > 0, so the sign is incircle's.
/// Expanded by 2x2 minors of columns (0,1) against columns (2,3).
pub fn incircle_exact(a: &Homogeneous, b: &Homogeneous, c: &Homogeneous, d: &Homogeneous) -> Sign {
    let row = |p: &Homogeneous| -> [Integer; 4] {
        [
            Integer::from(&p.x * &p.w),
            Integer::from(&p.y * &p.w),
            Integer::from(p.x.square_ref()) + Integer::from(p.y.square_ref()),
            Integer::from(p.w.square_ref()),
        ]
    };
    let m = [row(a), row(b), row(c), row(d)];
    Sign::of_ordering(det4(&m).cmp0())
}

/// Determinant of a 4x4 integer matrix by Laplace expansion along the
/// first two columns: sum over row pairs (i,j) of ± minor01(i,j) * minor23(rest).
pub fn det4(m: &[[Integer; 4]; 4]) -> Integer {
    let minor = |r0: usize, r1: usize, c0: usize, c1: usize| -> Integer {
        Integer::from(&m[r0][c0] * &m[r1][c1]) - Integer::from(&m[r1][c0] * &m[r0][c1])
    };
    let s0 = minor(0, 1, 0, 1);
    let s1 = minor(0, 2, 0, 1);
    let s2 = minor(0, 3, 0, 1);
    let s3 = minor(1, 2, 0, 1);
    let s4 = minor(1, 3, 0, 1);
    let s5 = minor(2, 3, 0, 1);
    let c0 = minor(0, 1, 2, 3);
    let c1 = minor(0, 2, 2, 3);
    let c2 = minor(0, 3, 2, 3);
    let c3 = minor(1, 2, 2, 3);
    let c4 = minor(1, 3, 2, 3);
    let c5 = minor(2, 3, 2, 3);
    s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0
}

/// (b - a) × (c - a) in plain rationals: no filter, no homogeneous
/// integers; for independent checks (the certificate checker, tests).
pub fn orient_rational(a: &Point, b: &Point, c: &Point) -> Rational {
    Rational::from(&b.x - &a.x) * Rational::from(&c.y - &a.y)
        - Rational::from(&b.y - &a.y) * Rational::from(&c.x - &a.x)
}

/// The incircle determinant of (a, b, c, d) after translating d to the
/// origin: rows (x, y, x² + y²) of a - d, b - d, c - d; positive when d
/// is inside the circle of the counter-clockwise triangle (a, b, c).
pub fn incircle_rational(a: &Point, b: &Point, c: &Point, d: &Point) -> Rational {
    let row = |p: &Point| {
        let (x, y) = (Rational::from(&p.x - &d.x), Rational::from(&p.y - &d.y));
        let l = Rational::from(x.square_ref()) + Rational::from(y.square_ref());
        [x, y, l]
    };
    let [r0, r1, r2] = [row(a), row(b), row(c)];
    let minor =
        |i: usize, j: usize| Rational::from(&r1[i] * &r2[j]) - Rational::from(&r1[j] * &r2[i]);
    // Expansion along the first row.
    Rational::from(&r0[0] * &minor(1, 2)) - Rational::from(&r0[1] * &minor(0, 2))
        + Rational::from(&r0[2] * &minor(0, 1))
}

/// orient(a, b, c) = (b - a) × (c - a) of f64 points, exactly, in
/// fixed-width integers on their common scale (`exact::dyadic`, `wide`):
/// no filter, no float decides. Below 2^(2B+3) for |X|, |Y| < 2^B; `None`
/// when that does not fit 256 bits.
pub fn orient_dyadic(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Option<Sign> {
    let (d, s, bits) = on_common_scale([a[0], a[1], b[0], b[1], c[0], c[1]])?;
    if let Some([ax, ay, bx, by, cx, cy]) = small_integers(&d, s, bits) {
        // Differences below 2^63, products below 2^126: i128.
        let w = |u: i64, v: i64| (u - v) as i128;
        let det = w(bx, ax) * w(cy, ay) - w(by, ay) * w(cx, ax);
        return Some(Sign::of_ordering(det.cmp(&0)));
    }
    if 2 * bits + 4 > 256 {
        return None;
    }
    let [ax, ay, bx, by, cx, cy] = d.map(|v| v.wide::<4>(s));
    Some(((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)).sign())
}

/// incircle(a, b, c, d) of f64 points, exactly, in fixed-width integers:
/// d translated to the origin, then the 3×3 determinant of rows
/// (x, y, x² + y²) of a - d, b - d, c - d (positive when d is inside the
/// circle of the counter-clockwise a, b, c). Translated coordinates are
/// below 2^(B+1), lifts below 2^(2B+3), the determinant below 2^(4B+8);
/// `None` when that does not fit 512 bits.
pub fn incircle_dyadic(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<Sign> {
    let (v, s, bits) = on_common_scale([a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]])?;
    if let Some(z) = small_integers(&v, s, bits + 1) {
        // Relative to d: below 2^(bits + 1) ≤ 2^62.
        let rel = |k: usize| z[k] - z[6 + k % 2];
        return Some(small_lifted_det([0, 1, 2, 3, 4, 5].map(rel)).sign());
    }
    let need = 4 * bits + 9;
    if need <= 320 {
        Some(incircle_rows(v.map(|x| x.wide::<5>(s))).sign())
    } else if need <= 512 {
        Some(incircle_rows(v.map(|x| x.wide::<8>(s))).sign())
    } else {
        None
    }
}

/// det[[x1, y1, x1² + y1²], [x2, y2, ..], [x3, y3, ..]] (along the lift
/// column) for |x_i|, |y_i| < 2^62: lifts below 2^125 and 2×2 minors of
/// coordinates below 2^125 (i128), products below 2^250, sum below 2^252.
pub fn small_lifted_det(v: [i64; 6]) -> Wide<4> {
    let [x1, y1, x2, y2, x3, y3] = v.map(|x| x as i128);
    let lift = |x: i128, y: i128| x * x + y * y;
    let p = Wide::<4>::product;
    p(lift(x1, y1), x2 * y3 - x3 * y2) - p(lift(x2, y2), x1 * y3 - x3 * y1)
        + p(lift(x3, y3), x1 * y2 - x2 * y1)
}

fn incircle_rows<const N: usize>(v: [Wide<N>; 8]) -> Wide<N> {
    let [ax, ay, bx, by, cx, cy, dx, dy] = v;
    let row = |x: Wide<N>, y: Wide<N>| {
        let (x, y) = (x - dx, y - dy);
        [x, y, x * x + y * y]
    };
    let ([a0, a1, a2], [b0, b1, b2], [c0, c1, c2]) = (row(ax, ay), row(bx, by), row(cx, cy));
    a0 * (b1 * c2 - b2 * c1) - a1 * (b0 * c2 - b2 * c0) + a2 * (b0 * c1 - b1 * c0)
}
