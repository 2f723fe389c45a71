//! Certified f64 constructions (the running-error filter `Ef`): the
//! circumcentre of three points and the distance from a point to a
//! generalized circle, each as a value with a proven error bound. They
//! rank and prune; every decision they cannot prove falls back to the
//! exact construction in the caller.

use super::gcircle::ApproxCircle;
use super::Point;
use crate::exact::{Ef, Sign};

/// The circumcentre m of (a, b, c) and the squared radius |m - a|²:
/// with u = b - a, v = c - a and D = 2 u × v,
/// m = a + (v_y|u|² - u_y|v|², u_x|v|² - v_x|u|²) / D (`geom::construct`).
/// `None` when the filter cannot bound D away from 0.
pub fn circumcentre(a: [Ef; 2], b: [Ef; 2], c: [Ef; 2]) -> Option<([Ef; 2], Ef)> {
    let u = [b[0] - a[0], b[1] - a[1]];
    let v = [c[0] - a[0], c[1] - a[1]];
    let d = (u[0] * v[1] - u[1] * v[0]).twice();
    let (u2, v2) = (u[0].square() + u[1].square(), v[0].square() + v[1].square());
    let ox = (v[1] * u2 - u[1] * v2).div(d)?;
    let oy = (u[0] * v2 - v[0] * u2).div(d)?;
    Some(([a[0] + ox, a[1] + oy], ox.square() + oy.square()))
}

/// Bounds [r_lo, r_hi] on the circumradius of (a, b, c), exact doubles, in
/// plain f64 with a static error bound; `None` when the bound cannot be
/// made (a sliver whose u × v the rounding may annul, or magnitudes near
/// under- or overflow).
///
/// r = |u||v||w| / (2|u × v|) with u = b - a, v = c - a, w = c - b. Each
/// computed difference is the exact one times (1 + ε), |ε| ≤ U = 2^-53,
/// so each computed squared length is the exact one times (1 + θ), |θ| ≤
/// γ_4, and their product N̂ is N(1 + θ), |θ| ≤ γ_14 < 15U. The cross
/// product Ĉ = fl(fl(u_x v_y) - fl(u_y v_x)) has |Ĉ - C| ≤ γ_4 Π ≤
/// γ_4/(1 - γ_4) P̂ < 5U P̂, where Π = |u_x v_y| + |u_y v_x| and P̂ is
/// the computed sum of the two products' absolute values. So |C| is at
/// least L = |Ĉ| - 6U P̂ (rounded down) and at most H = |Ĉ| + 6U P̂
/// (rounded up), and r² = N / (4C²) lies between N̂/(4H²)·(1 - 32U) and
/// N̂/(4L²)·(1 + 32U): 15U for N̂, at most 3U more
/// for the square, the factor 4 (exact) and the quotient. The guards keep
/// every intermediate normal, where those relative bounds hold (the
/// float-first LEC's samples, relative to P, are far inside them).
pub fn circumradius(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Option<[f64; 2]> {
    const U: f64 = f64::EPSILON / 2.0;
    // 2^-150 ≤ |difference| ≤ 2^150 (or exactly 0): every product below is
    // normal (or an exact 0), N̂ ≤ 2^903 and H² ≤ 2^604 stay finite.
    const SMALL: f64 = f64::from_bits((1023 - 150) << 52);
    const BIG: f64 = f64::from_bits((1023 + 150) << 52);
    const FLOOR: f64 = f64::from_bits((1023 - 400) << 52); // 2^-400
    const ZERO_BELOW: f64 = f64::from_bits((1023 - 1000) << 52); // 2^-1000
    let d = |p: [f64; 2], q: [f64; 2]| [q[0] - p[0], q[1] - p[1]];
    let (u, v, w) = (d(a, b), d(a, c), d(b, c));
    let fits = |x: f64| {
        let m = x.abs();
        m == 0.0 || (SMALL..=BIG).contains(&m)
    };
    if !(fits(u[0]) && fits(u[1]) && fits(v[0]) && fits(v[1]) && fits(w[0]) && fits(w[1])) {
        return None;
    }
    let n2 = |z: [f64; 2]| z[0] * z[0] + z[1] * z[1];
    let nn = n2(u) * n2(v) * n2(w);
    let (x, y) = (u[0] * v[1], u[1] * v[0]);
    let (cross, perm) = ((x - y).abs(), x.abs() + y.abs());
    let lo = down(cross - 6.0 * U * perm);
    let hi = up(cross + 6.0 * U * perm);
    // L² stays normal.
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
    if !(lo > FLOOR) {
        return None;
    }
    let r2_hi = up(nn / (4.0 * lo * lo) * (1.0 + 32.0 * U));
    let r2_lo = down(nn / (4.0 * hi * hi) * (1.0 - 32.0 * U));
    if !r2_hi.is_finite() {
        return None;
    }
    // Below the normal range the relative bound fails: 0 is a lower bound.
    let r2_lo = if r2_lo < ZERO_BELOW { 0.0 } else { r2_lo };
    Some([down(r2_lo.sqrt()).max(0.0), up(r2_hi.sqrt())])
}

/// The next double up from x ≥ +0 (one more in the bits' order), else
/// `next_up`.
#[inline]
fn up(x: f64) -> f64 {
    if x.is_sign_positive() && x < f64::INFINITY {
        f64::from_bits(x.to_bits() + 1)
    } else {
        x.next_up()
    }
}

/// The next double down from x > 0, else `next_down`.
#[inline]
fn down(x: f64) -> f64 {
    if x > 0.0 && x <= f64::MAX {
        f64::from_bits(x.to_bits() - 1)
    } else {
        x.next_down()
    }
}

/// |x| of an enclosure: |v| with the same bound (|·| is 1-Lipschitz).
fn abs(x: Ef) -> Ef {
    if x.v < 0.0 {
        -x
    } else {
        x
    }
}

/// The distance from q to the curve g = 0. Line: |g(q)| / |β|. Circle
/// with centre m = -β/(2α) and t = r² = |m|² - γ/α: s - t = g(q)/α with
/// s = |q - m|², and the distance |s - t| / (√s + √t) has no
/// cancellation. The coefficients' common power-of-two scale cancels.
pub fn distance(g: &ApproxCircle, q: &[Ef; 2]) -> Option<Ef> {
    let gq = g.eval(q);
    if g.a.v == 0.0 && g.a.e == 0.0 {
        let n = (g.bx.square() + g.by.square()).sqrt()?;
        return abs(gq).div(n);
    }
    let ([mx, my], t) = g.centre_and_radius2()?;
    let s = (q[0] - mx).square() + (q[1] - my).square();
    abs(gq.div(g.a)?).div(s.sqrt()? + t.sqrt()?)
}

/// [v - r, v + r] with r the certified radius of the enclosure.
pub fn bounds(x: Ef) -> [f64; 2] {
    let r = x.radius();
    // One more ulp each way for the rounding of v ± r itself.
    [(x.v - r).next_down(), (x.v + r).next_up()]
}

/// An upper bound on √x for an enclosure x (sqrt is correctly rounded,
/// so one ulp up covers it).
pub fn sqrt_upper(x: Ef) -> f64 {
    bounds(x)[1].max(0.0).sqrt().next_up()
}

/// A rational point as f64 enclosures: exact when the nearest double is
/// the value, else rounded.
pub fn ef_point(p: &Point) -> [Ef; 2] {
    let [x, y] = p.approx();
    let exact = |v: f64, r: &rug::Rational| {
        if rug::Rational::from_f64(v).is_some_and(|a| a == *r) {
            Ef::exact(v)
        } else {
            Ef::rounded(v)
        }
    };
    [exact(x, &p.x), exact(y, &p.y)]
}

/// Whether two enclosed points are certainly different (some coordinate
/// certainly differs).
pub fn apart(z: &[Ef; 2], k: &[Ef; 2]) -> bool {
    (z[0] - k[0]).sign().is_some_and(|s| s != Sign::Zero)
        || (z[1] - k[1]).sign().is_some_and(|s| s != Sign::Zero)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::construct::circumcircle;
    use crate::mesh::order::SplitMix64;

    #[test]
    fn next_doubles_by_bits() {
        for x in [0.0, -0.0, 1.0, 0.1, 5e-324, f64::MAX, -1.0, f64::INFINITY] {
            assert_eq!(up(x).to_bits(), x.next_up().to_bits(), "{x}");
            assert_eq!(down(x).to_bits(), x.next_down().to_bits(), "{x}");
        }
        assert!(up(f64::NAN).is_nan() && down(f64::NAN).is_nan());
    }

    /// Exact r² against the static bounds, for random triangles and for
    /// slivers (the third point nearly on the line of the first two).
    #[test]
    fn circumradius_bounds_hold() {
        let mut rng = SplitMix64(77);
        let (mut held, mut declined) = (0, 0);
        for k in 0..4000 {
            let scale = [1e-6, 1.0, 1e5][k % 3];
            let mut p = || [rng.next_f64() * scale, rng.next_f64() * scale];
            let (a, b) = (p(), p());
            let c = if k % 2 == 0 {
                p()
            } else {
                let t = rng.next_f64();
                let off = (rng.next_f64() - 0.5) * scale * 1e-12;
                [a[0] + t * (b[0] - a[0]) + off, a[1] + t * (b[1] - a[1])]
            };
            let pt = |q: [f64; 2]| Point::from_f64(q[0], q[1]).expect("f64");
            let Some((_, r2)) = circumcircle(&pt(a), &pt(b), &pt(c)) else {
                continue;
            };
            let Some([lo, hi]) = circumradius(a, b, c) else {
                declined += 1;
                continue;
            };
            let sq = |x: f64| rug::Rational::from_f64(x).expect("finite").square();
            assert!(sq(lo) <= r2 && r2 <= sq(hi), "triangle {k}: {lo} {hi}");
            // Tight for a well-shaped triangle.
            if k % 2 == 0 && hi < 1e3 * scale {
                assert!(hi - lo <= 1e-12 * hi, "triangle {k}: {lo} {hi}");
            }
            held += 1;
        }
        assert!(
            held > 3000 && declined < 400,
            "{held} held, {declined} declined"
        );
    }
}
