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
    let d = Ef::exact(2.0) * (u[0] * v[1] - u[1] * v[0]);
    let (u2, v2) = (u[0].square() + u[1].square(), v[0].square() + v[1].square());
    let ox = (v[1] * u2 - u[1] * v2).div(d)?;
    let oy = (u[0] * v2 - v[0] * u2).div(d)?;
    Some(([a[0] + ox, a[1] + oy], ox.square() + oy.square()))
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
    let two_a = Ef::exact(2.0) * g.a;
    let mx = (-g.bx).div(two_a)?;
    let my = (-g.by).div(two_a)?;
    let t = mx.square() + my.square() - g.c.div(g.a)?;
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
