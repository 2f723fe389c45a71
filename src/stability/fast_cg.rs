//! The float-first centre-of-gravity relocation: the centroid of P's
//! component of the float-first free region (`fast_region`), enclosed in
//! running-error f64 arithmetic (`Ef`), the arcs' angles and θ - sin θ
//! included (reduction and alternating series with their remainders).
//! The target is the shortest dyadic point of that box (an f64), so
//! whether it is in R and its stability radius are decided by the filter
//! on the input points.
//! Anything undecided, or a box wider than asked: `None`, and `relocate`
//! takes the exact path (MPFR moments of the exact region).
//! `proofs/centroid-enclosure.md`, section "Float-first centroid".

use super::constraints::Constraint;
use super::fast_cycle::{decide, propose, Decided, PreciseCycle};
use super::fast_region::FastRegion;
use crate::exact::filter::U;
use crate::exact::{Ef, Interval, Sign};
use crate::geom::clip::ClipPiece;
use crate::mesh::Triangulation;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// What the float-first CG found for P.
#[derive(Clone, Debug)]
pub struct FastCg {
    /// The centroid's certified box, absolute.
    pub centroid: [Interval; 2],
    /// The shortest dyadic point of the box (`fast_cycle::propose`) and
    /// what the filter decided there.
    pub decided: Decided,
}

/// The float-first CG of node p with a box at most 2^-bits × the
/// region's diameter wide; `None` where it steps aside.
///
/// `constraints` are the node's exact constraints, which must be the fast
/// region's sources one for one (`PreciseCycle::new`).
pub fn fast_cg(
    t: &Triangulation,
    p: u32,
    fr: &FastRegion,
    constraints: &[Constraint],
    bits: u32,
) -> Option<FastCg> {
    let cyc = PreciseCycle::new(t, p, fr, constraints)?;
    let origin = t.points().approx(p);
    let [a, mx, my] = precise_moments(&cyc)?;
    let c = [mx.div(a)?, my.div(a)?];
    let tol = diameter_lower(fr) * 0.5f64.powi(bits as i32);
    let q = propose(origin, c, tol)?;
    let decided = decide(t, fr, origin, &q)?;
    Some(FastCg {
        centroid: q.boxed,
        decided,
    })
}

/// A lower bound of the diameter of P's cycle: the extent of its vertices
/// (or a whole circle's diameter), from their approximations minus errors.
fn diameter_lower(fr: &FastRegion) -> f64 {
    let cyc = fr.region.cycle(fr.cycle);
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut diam: f64 = 0.0;
    for pc in cyc {
        let z = &fr.region.vertices[pc.from as usize].z;
        for k in 0..2 {
            lo[k] = lo[k].min(z[k].v + z[k].radius());
            hi[k] = hi[k].max(z[k].v - z[k].radius());
        }
        if pc.from == pc.to {
            if let Some((_, r2)) = fr.curves[pc.curve as usize].circle() {
                diam = diam.max(2.0 * (r2.v - r2.radius()).max(0.0).sqrt() * (1.0 - 4.0 * U));
            }
        }
    }
    diam.max(hi[0] - lo[0]).max(hi[1] - lo[1]).max(0.0) * (1.0 - 4.0 * U)
}

/// The arithmetic the moments are taken in: `Ef` (enclosed, for the
/// certified centroid) or plain `f64` (a relocation target,
/// `approximate_centroid`).
trait Moments:
    Copy + std::ops::Add<Output = Self> + std::ops::Sub<Output = Self> + std::ops::Mul<Output = Self>
{
    /// A constant that is an f64 exactly (0, ½).
    fn exact(v: f64) -> Self;
    /// A constant rounded to the nearest f64 (⅙, 1/12).
    fn constant(v: f64) -> Self;
    /// The counter-clockwise angle from s to e about c, in (0, 2π].
    fn sweep(c: &[Self; 2], whole: bool, s: &[Self; 2], e: &[Self; 2]) -> Option<Self>;
    fn x_minus_sin(x: Self) -> Option<Self>;
    fn flat_offset(theta: Self) -> Option<Self>;
    fn value(self) -> f64;
}

impl Moments for Ef {
    fn exact(v: f64) -> Ef {
        Ef::exact(v)
    }
    fn constant(v: f64) -> Ef {
        Ef::rounded(v)
    }
    fn sweep(c: &[Ef; 2], whole: bool, s: &[Ef; 2], e: &[Ef; 2]) -> Option<Ef> {
        ccw_angle(c, whole, s, e)
    }
    fn x_minus_sin(x: Ef) -> Option<Ef> {
        x_minus_sin(x)
    }
    fn flat_offset(theta: Ef) -> Option<Ef> {
        flat_offset(theta)
    }
    fn value(self) -> f64 {
        self.v
    }
}

/// Plain f64, for a target: the same series where the closed forms
/// cancel, with no remainders kept.
impl Moments for f64 {
    fn exact(v: f64) -> f64 {
        v
    }
    fn constant(v: f64) -> f64 {
        v
    }
    fn sweep(c: &[f64; 2], whole: bool, s: &[f64; 2], e: &[f64; 2]) -> Option<f64> {
        if whole {
            return Some(2.0 * PI);
        }
        let (sx, sy, ex, ey) = (s[0] - c[0], s[1] - c[1], e[0] - c[0], e[1] - c[1]);
        let theta = (sx * ey - sy * ex).atan2(sx * ex + sy * ey);
        let theta = if theta > 0.0 { theta } else { theta + 2.0 * PI };
        (theta > 0.0 && theta.is_finite()).then_some(theta)
    }
    fn x_minus_sin(x: f64) -> Option<f64> {
        if x > 0.5 {
            return Some(x - x.sin());
        }
        // x³/6 - x⁵/120 + …: the terms fall by x²/20 or faster.
        let (x2, mut term, mut sum) = (x * x, x * x * x / 6.0, 0.0);
        for k in 1..12 {
            sum += term;
            let n = (2 * k + 2) * (2 * k + 3);
            term *= -x2 / n as f64;
        }
        Some(sum)
    }
    fn flat_offset(theta: f64) -> Option<f64> {
        // The series of `flat_offset` for Ef, in plain f64.
        let h = theta / 2.0;
        let h2 = h * h;
        let mut p = h * h2 * h2 / 120.0;
        let mut sum = 0.0;
        for k in 2..14u32 {
            let c = 1.5 + 3f64.powi(2 * k as i32 + 1) / 6.0 - 2.0 * (2 * k + 1) as f64;
            sum += if k % 2 == 0 { c * p } else { -c * p };
            p *= h2 / ((2 * k + 2) * (2 * k + 3)) as f64;
        }
        Some(sum / (4.0 * h.sin()))
    }
    fn value(self) -> f64 {
        self
    }
}

/// Area and first moments [A, Mx, My] of P's cycle about P (the origin of
/// the fast region's coordinates), by Green's theorem piece by piece. A
/// segment u → w gives A = ½(u × w), Mx = (wy - uy)(ux² + ux wx + wx²)/6,
/// My = -(wx - ux)(uy² + uy wy + wy²)/6. An arc is its chord (a segment)
/// plus the circular segment between chord and arc, added for a disc
/// (counter-clockwise arc), subtracted for a complement (clockwise: the
/// counter-clockwise arc from w to u). A circular segment of sweep θ on a
/// circle of centre c and radius r, chord d from its start to its end,
/// has area ½ r² (θ - sin θ) and first moment area·c + (|d|²/12)(dy, -dx)
/// (its centroid is 4 r sin³(θ/2) / (3(θ - sin θ)) from c towards the
/// arc's middle, on the right of d, and r sin(θ/2) = |d|/2). Unlike the
/// expansion about the centre (`geom::region_area`), nothing here is large
/// and cancels: θ - sin θ is a short series in θ, and the error of θ
/// enters through 1 - cos θ only.
///
/// `curve(i)` is curve i as (centre, r², whether it is a disc) or `None`
/// for a line; `vertex(v)` the cycle's vertex v.
fn moments<N: Moments>(
    pieces: &[ClipPiece],
    curve: impl Fn(u32) -> Option<Option<([N; 2], N, bool)>>,
    vertex: impl Fn(u32) -> [N; 2],
) -> Option<[N; 3]> {
    let zero = N::exact(0.0);
    let (half, sixth, twelfth) = (
        N::exact(0.5),
        N::constant(1.0 / 6.0),
        N::constant(1.0 / 12.0),
    );
    let (mut a, mut mx, mut my) = (zero, zero, zero);
    for pc in pieces {
        let here = curve(pc.curve)?;
        let (u, w) = (vertex(pc.from), vertex(pc.to));
        let ([ux, uy], [wx, wy]) = (u, w);
        a = a + half * (ux * wy - uy * wx);
        let qx = ux * ux + ux * wx + wx * wx;
        let qy = uy * uy + uy * wy + wy * wy;
        mx = mx + sixth * ((wy - uy) * qx);
        my = my - sixth * ((wx - ux) * qy);
        let Some((c, r2, disc)) = here else {
            continue;
        };
        let (s, e) = if disc { (u, w) } else { (w, u) };
        let theta = N::sweep(&c, pc.from == pc.to, &s, &e)?;
        let seg = half * r2 * N::x_minus_sin(theta)?;
        let d = [e[0] - s[0], e[1] - s[1]];
        let (sx, sy) = if theta.value() <= 1.0 {
            // A flat arc (r ≫ |d|): about the chord's middle, so that no
            // two terms of size seg·r cancel (`flat_offset`).
            let k = r2 * N::flat_offset(theta)?;
            let mid = [half * (s[0] + e[0]), half * (s[1] + e[1])];
            (seg * mid[0] + k * d[1], seg * mid[1] - k * d[0])
        } else {
            let l2 = twelfth * (d[0] * d[0] + d[1] * d[1]);
            (seg * c[0] + l2 * d[1], seg * c[1] - l2 * d[0])
        };
        if disc {
            (a, mx, my) = (a + seg, mx + sx, my + sy);
        } else {
            (a, mx, my) = (a - seg, mx - sx, my - sy);
        }
    }
    Some([a, mx, my])
}

/// The enclosed moments of the precise cycle (`fast_cg`).
fn precise_moments(cyc: &PreciseCycle) -> Option<[Ef; 3]> {
    let curve = |i: u32| {
        let c = cyc.curve(i)?;
        Some(c.circle().map(|(m, r2)| (m, r2, c.shape == Sign::Negative)))
    };
    moments(cyc.pieces(), curve, |v| cyc.vertex(v))
}

/// The centroid of P's cycle of the float-first region, relative to P, in
/// plain f64 from the region's approximate curves and vertices: a
/// relocation target (where to try a move), not an enclosure; `None` for
/// a degenerate cycle.
pub fn approximate_centroid(fr: &FastRegion) -> Option<[f64; 2]> {
    let curve = |i: u32| {
        let c = fr.curves.get(i as usize)?;
        Some(
            c.circle()
                .map(|(m, r2)| ([m[0].v, m[1].v], r2.v, c.shape == Sign::Negative)),
        )
    };
    let vertex = |v: u32| {
        let z = &fr.region.vertices[v as usize].z;
        [z[0].v, z[1].v]
    };
    let [a, mx, my] = moments::<f64>(fr.region.cycle(fr.cycle), curve, vertex)?;
    let c = [mx / a, my / a];
    (a > 0.0 && c[0].is_finite() && c[1].is_finite()).then_some(c)
}

/// F(θ) with the first moment of a circular segment of sweep θ ≤ 1 about
/// its chord's middle m equal to seg·m + r² F(θ) (d_y, -d_x): its centroid
/// lies 4r sin³h / (3(θ - sin θ)) - r cos h (h = θ/2) beyond m along the
/// unit normal (d_y, -d_x)/|d|, |d| = 2r sin h, and seg = ½r²(θ - sin θ),
/// so F = f/(4 sin h) with f = (4/3) sin³h - (θ - sin θ) cos h
/// = (3/2) sin h + (1/6) sin 3h - 2h cos h = Σ_{k≥2} (-1)^k c_k
/// h^(2k+1)/(2k+1)!, c_k = 3/2 + 3^(2k+1)/6 - 2(2k+1) (the h and h³ terms
/// vanish: no cancellation). For h ≤ 1 (θ ≤ 1 and its uncertainty at
/// most 1) the terms decrease from k = 2 (ratio below 11h²/42), so the
/// remainder is below the last term, and so do those of df/dθ (ratio below
/// 11h²/30), so |df/dθ| ≤ (2/3) h⁴ carries θ's uncertainty;
/// sin h = h - (h - sin h).
fn flat_offset(theta: Ef) -> Option<Ef> {
    let v = theta.v;
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
    if !(v > 0.0 && v <= 1.0 && theta.radius() <= 1.0) {
        return None;
    }
    let hv = v / 2.0; // exact
    let (h, h2) = (Ef::exact(hv), Ef::exact(hv) * Ef::exact(hv));
    // t_k = (-1)^k c_k h^(2k+1)/(2k+1)!, from p_k = h^(2k+1)/(2k+1)!.
    let mut p = h * h2 * h2 * Ef::rounded(1.0 / 120.0);
    let mut sum = Ef::exact(0.0);
    let mut last = Ef::exact(0.0);
    for k in 2..14u32 {
        let c = 1.5 + 3f64.powi(2 * k as i32 + 1) / 6.0 - 2.0 * (2 * k + 1) as f64;
        let c = Ef::rounded(c); // 3^(2k+1)/6 is exact below 2^53; rounded for safety
        let term = c * p;
        last = if k % 2 == 0 { term } else { -term };
        sum = sum + last;
        if last.v.abs() + last.e < 1e-18 * sum.v.abs() {
            break;
        }
        let n = ((2 * k + 2) * (2 * k + 3)) as f64;
        p = p * h2 * Ef::rounded(1.0 / n);
    }
    let top = (v + theta.radius()) / 2.0;
    let slope = 2.0 / 3.0 * top.powi(4) * (1.0 + 4.0 * U);
    let f = Ef {
        v: sum.v,
        e: (sum.e + last.v.abs() + last.e + slope * theta.radius()) * (1.0 + 4.0 * U),
    };
    let half_theta = Ef::exact(0.5) * theta;
    let sin_h = half_theta - x_minus_sin(half_theta)?;
    f.div(Ef::exact(4.0) * sin_h)
}

/// θ - sin θ for θ in (0, 2π], enclosed: the alternating series
/// Σ_{k≥1} (-1)^(k+1) θ^(2k+1)/(2k+1)! at the approximation (its terms
/// decrease from k = 3 on for θ ≤ 2π, so the remainder is below the last
/// term), plus the input's uncertainty times the slope 1 - cos θ ≤
/// min(2, θ²/2).
fn x_minus_sin(x: Ef) -> Option<Ef> {
    let v = x.v;
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
    if !(v > 0.0 && v <= 6.3) {
        return None;
    }
    let (xv, v2) = (Ef::exact(v), Ef::exact(v) * Ef::exact(v));
    let mut term = xv * v2 * Ef::rounded(1.0 / 6.0);
    let mut sum = term;
    let mut k = 1;
    loop {
        k += 1;
        let n = (2 * k * (2 * k + 1)) as f64;
        term = -(term * v2 * Ef::rounded(1.0 / n));
        sum = sum + term;
        if k >= 3 && term.v.abs() + term.e < 1e-18 * sum.v.abs() {
            break;
        }
        if k > 40 {
            return None;
        }
    }
    let top = v + x.radius();
    let slope = (top * top / 2.0).min(2.0);
    Some(Ef {
        v: sum.v,
        e: (sum.e + term.v.abs() + term.e + slope * x.radius()) * (1.0 + 4.0 * U),
    })
}

/// The counter-clockwise angle from s to e about c, in (0, 2π]: 2π for
/// a whole circle; atan2 of (cross, dot) when the cross product is
/// certainly positive, 2π more when certainly negative.
fn ccw_angle(c: &[Ef; 2], whole: bool, s: &[Ef; 2], e: &[Ef; 2]) -> Option<Ef> {
    let two_pi = Ef::rounded(2.0 * PI);
    if whole {
        return Some(two_pi);
    }
    let (sx, sy, ex, ey) = (s[0] - c[0], s[1] - c[1], e[0] - c[0], e[1] - c[1]);
    let cross = sx * ey - sy * ex;
    let dot = sx * ex + sy * ey;
    let theta = atan2_ef(cross, dot)?;
    match cross.sign()? {
        Sign::Positive => Some(theta),
        Sign::Negative => Some(theta + two_pi),
        Sign::Zero => None,
    }
}

/// atan2(y, x) for enclosed y certainly non-zero, enclosed, in `Ef` alone:
/// atan(y/x) (+ π sign(y) for x < 0) when x's sign is certain and |x| is
/// the larger, else sign(y) π/2 - atan(x/y) (valid for every x when y ≠ 0).
/// Which identity is used is chosen on the approximations; each holds for
/// the true values, and `Ef` carries the inputs' uncertainty through the
/// division. The quotient t is then at most about 1 in size (`atan_small`).
fn atan2_ef(y: Ef, x: Ef) -> Option<Ef> {
    let ys = match y.sign()? {
        Sign::Zero => return None,
        s => s,
    };
    let sy = if ys == Sign::Positive { 1.0 } else { -1.0 };
    match x.sign() {
        Some(xs) if xs != Sign::Zero && x.v.abs() > y.v.abs() => {
            let base = atan_small(y.div(x)?)?;
            Some(if xs == Sign::Negative {
                base + Ef::exact(sy) * Ef::rounded(PI)
            } else {
                base
            })
        }
        _ => Some(Ef::exact(sy) * Ef::rounded(FRAC_PI_2) - atan_small(x.div(y)?)?),
    }
}

/// atan t for |t| below 3, enclosed: past tan(π/8) ≈ 0.4142 reduced by
/// atan t = sign(t)(π/4 + atan((|t| - 1)/(|t| + 1))), the argument then
/// below ½ in size, for the series.
fn atan_small(t: Ef) -> Option<Ef> {
    if t.v.abs() <= 0.4142 {
        return atan_series(t);
    }
    if t.radius() >= 0.1 {
        return None; // t's sign must be certain
    }
    let a = t.abs();
    let one = Ef::exact(1.0);
    let r = Ef::rounded(FRAC_PI_4) + atan_series((a - one).div(a + one)?)?;
    Some(if t.v < 0.0 { -r } else { r })
}

/// atan u = Σ_k (-1)^k u^(2k+1)/(2k+1) for |u| < ½ (bound b = |u| plus its
/// error): the terms alternate and decrease, so the remainder after the
/// last term taken is below b^(2K+3)/(2K+3); summed until that is below
/// 2^-60 of the sum, and added to the bound.
fn atan_series(u: Ef) -> Option<Ef> {
    let b = u.v.abs() + u.radius();
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
    if !(b < 0.5) {
        return None;
    }
    let u2 = u * u;
    let (mut power, mut sum) = (u, u);
    let mut bound = b; // b^(2k+1)
    let mut k = 0;
    loop {
        k += 1;
        power = power * u2;
        bound *= b * b;
        let term = power * Ef::rounded(1.0 / (2 * k + 1) as f64);
        sum = if k % 2 == 1 { sum - term } else { sum + term };
        let rest = bound * b * b / (2 * k + 3) as f64;
        if rest <= sum.v.abs() * 2f64.powi(-60) || rest < 1e-300 {
            return Some(Ef {
                v: sum.v,
                e: (sum.e + rest) * (1.0 + 4.0 * U),
            });
        }
        if k > 60 {
            return None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Float;

    #[test]
    fn x_minus_sin_is_enclosed() {
        for x in [1e-3, 0.1, 0.5, 1.0, 2.0, PI, 5.0, 2.0 * PI] {
            let h = x_minus_sin(Ef::exact(x)).unwrap();
            // The reference in 256-bit MPFR (x - sin x cancels in f64).
            let big = Float::with_val(256, x);
            let want = (Float::with_val(256, &big - big.clone().sin())).to_f64();
            assert!((h.v - want).abs() <= h.radius() + 4.0 * U * want, "{x}");
            assert!(h.radius() <= 1e-13 * want, "{x}: {h:?}");
        }
        // θ³/6 for small θ, to full relative precision.
        let h = x_minus_sin(Ef::exact(1e-3)).unwrap();
        assert!((h.v / (1e-9 / 6.0) - 1.0).abs() < 1e-6);
        assert!(x_minus_sin(Ef::exact(0.0)).is_none());
    }

    #[test]
    fn flat_segment_offset_is_enclosed() {
        // F(θ) = ((4/3) sin³h - (θ - sin θ) cos h) / (4 sin h), h = θ/2, in
        // 256-bit MPFR (it cancels to O(θ⁴) in f64), for exact θ and for θ
        // known to within 1e-12 (the reference at either end).
        let reference = |x: f64| {
            let t = Float::with_val(256, x);
            let h = Float::with_val(256, &t / 2u32);
            let (s, c) = (h.clone().sin(), h.clone().cos());
            let tms = Float::with_val(256, &t - t.clone().sin());
            let f = Float::with_val(256, s.clone().square() * &s) * 4u32 / 3u32 - tms * c;
            (f / (s * 4u32)).to_f64()
        };
        for x in [1e-3, 0.05, 0.1, 0.5, 0.99, 1.0] {
            let f = flat_offset(Ef::exact(x)).unwrap();
            let want = reference(x);
            assert!((f.v - want).abs() <= f.radius() + 4.0 * U * want, "{x}");
            assert!(f.radius() <= 1e-12 * want, "{x}: {f:?}");
            let fuzzy = flat_offset(Ef { v: x, e: 1e-12 }).unwrap();
            for end in [x - 1e-12, x + 1e-12] {
                assert!((fuzzy.v - reference(end)).abs() <= fuzzy.radius(), "{x}");
            }
        }
        // θ⁴/96 for small θ: f ≈ (4/15)h⁵, sin h ≈ h.
        let f = flat_offset(Ef::exact(1e-3)).unwrap();
        assert!((f.v / (1e-12 / 240.0) - 1.0).abs() < 1e-6, "{f:?}");
        assert!(flat_offset(Ef::exact(1.5)).is_none() && flat_offset(Ef::exact(0.0)).is_none());
    }

    #[test]
    fn atan2_enclosures_contain_the_angle() {
        // Every octant and the axes' neighbourhoods, against 256-bit MPFR.
        for k in 0..64 {
            let phi = -PI + (k as f64 + 0.37) * (2.0 * PI / 64.0);
            let (y, x) = (phi.sin() * 3.0, phi.cos() * 3.0);
            let th = atan2_ef(Ef::exact(y), Ef::exact(x)).unwrap();
            let want = Float::with_val(256, y).atan2(&Float::with_val(256, x));
            let d = Float::with_val(256, &want - th.v).to_f64().abs();
            assert!(d <= th.radius(), "{phi}: {th:?} vs {want}");
            assert!(
                th.radius() <= 16.0 * U * th.v.abs().max(1.0),
                "{phi}: {th:?}"
            );
        }
        // An uncertain point near the branch line is refused.
        assert!(atan2_ef(Ef { v: 1e-20, e: 1e-19 }, Ef::exact(-1.0)).is_none());
        // The enclosure grows with the inputs' uncertainty.
        let wide = atan2_ef(Ef::exact(1.0), Ef { v: 0.0, e: 1e-6 }).unwrap();
        let q = std::f64::consts::FRAC_PI_2;
        assert!((wide.v - q).abs() < 1e-15 && wide.e >= 1e-6);
    }
}
