//! ρ(P) for a node with a closed star, in plain f64 with *static* error
//! bounds: every constraint's sign at P and its distance from P certified
//! from one magnitude per star (no permanents, no running errors); a
//! constraint beyond these bounds is handed to the running-error filter
//! (`radius.rs`).
//!
//! The bounds (Higham, *Accuracy and Stability*, §3.1): a polynomial F
//! evaluated in f64 at depth n, whose inputs are differences of exact f64
//! coordinates (one rounding, the first level), satisfies |F̂ - F| ≤ γ_n
//! perm(F), with perm(F) the same formula on absolute values of the exact
//! inputs and γ_n = nu/(1 - nu). Every formula here has depth below 20, so
//! γ_n < 2^-48; [`GAMMA`] = 2^-46 leaves a factor 4 for the rounding of the
//! bounds themselves and for the computed magnitudes standing in for the
//! exact ones (within 1 + u). Underflow and overflow are kept out of the
//! model by [`Bounds::of`].

/// Unit roundoff of f64, 2^-53.
const U: f64 = f64::EPSILON / 2.0;
/// γ_n for every depth used here, with room to spare.
const GAMMA: f64 = 1.0 / (1u64 << 46) as f64;
/// Above this relative error of the denominator an enclosure is left to
/// the running-error filter.
const MAX_REL: f64 = 0.25;
/// A star's ρ enclosure wider than this, relatively, is narrowed by the
/// running-error filter on the constraints that could be the nearest.
pub const NARROW: f64 = 1.0 / (1u64 << 24) as f64;

/// The static error bounds of one star, from M = the largest coordinate
/// of a star point relative to P (max norm of the computed differences;
/// the exact ones are within 1 + u of it, inside [`GAMMA`]'s slack).
///
/// For a circle through A, B, C of the star (notation of [`circles`]):
/// |a_i| ≤ M and |u_i|, |w_i| ≤ 2M, so perm(D) ≤ 2(4M² + 4M²) = 16M²,
/// perm(N_i) ≤ 2M·8M² + 2M·8M² = 32M³, perm(H) ≤ 16M²·2M² + 2·2·M·32M³
/// = 160M⁴, perm(E_i) ≤ M·16M² + 32M³ = 48M³; |Ê| + |N̂| is within √2 γ
/// (48 + 32)M³ of |E| + |N|, plus 4u of itself. For a line through A, B:
/// perm(a×b) ≤ 2M².
#[derive(Clone, Copy, Debug)]
pub struct Bounds {
    h: f64,
    den: f64,
    g: f64,
}

impl Bounds {
    /// `None` outside [2^-100, 2^100]: there every term of degree ≤ 6 in
    /// M is far from overflow, and an underflow (absolute error ≤ 2^-1074,
    /// carried through at most degree 3, so below 2^-700) is far below
    /// every bound (≥ 2^-46 · 2^-400).
    pub fn of(m: f64) -> Option<Bounds> {
        const LO: f64 = 1.0 / (1u128 << 100) as f64;
        if !(LO..=1.0 / LO).contains(&m) {
            return None;
        }
        let m2 = m * m;
        Some(Bounds {
            h: GAMMA * 160.0 * m2 * m2,
            den: GAMMA * 1.5 * (48.0 + 32.0) * m2 * m,
            g: GAMMA * 2.0 * m2,
        })
    }
}

/// M for a star: the largest coordinate of `points` relative to p.
pub fn extent(p: [f64; 2], points: &[[f64; 2]]) -> f64 {
    points.iter().fold(0.0f64, |m, q| {
        m.max((q[0] - p[0]).abs()).max((q[1] - p[1]).abs())
    })
}

/// Certified f64 bounds [lo, hi] of d = |x|/y from x̂ within e_x of x
/// and ŷ = y(1 ± ρ_y), ρ_y ≤ 1/4, with i = 1/ŷ and d̂ = |x̂| i (each
/// within u): |x|/y lies between (|x̂| - e_x)/(ŷ(1 + ρ_y)) and (|x̂| +
/// e_x)/(ŷ(1 - ρ_y)), so within (e_x i + d̂ ρ_y)(1 + 2ρ_y) of |x̂|/ŷ, and
/// that within 2u of d̂. The factor 1.001 covers the rounding of the
/// radius itself, 10u d̂ that of d̂ and of d̂ ± radius.
fn enclose(x: f64, e_x: f64, y: f64, e_y: f64) -> Option<[f64; 2]> {
    let i = 1.0 / y;
    let rho_y = e_y * i + 4.0 * U;
    if !(y > 0.0 && i.is_finite() && rho_y <= MAX_REL) {
        return None;
    }
    let d = x.abs() * i;
    let r = 1.001 * (e_x * i + d * rho_y) * (1.0 + 2.0 * rho_y) + 10.0 * U * d;
    Some([(d - r).max(0.0), d + r])
}

/// Two lanes of one formula (written so that the compiler can pack them
/// into one SIMD register).
#[inline(always)]
fn lanes(f: impl Fn(usize) -> f64) -> [f64; 2] {
    [f(0), f(1)]
}

/// Two circle constraints, through A_i, B_i, C_i (absolute coordinates,
/// `triples[i]`), seen from P, computed side by side: for each,
/// `Some(None)` when it certainly does not hold strictly, `Some(Some(d))`
/// when it holds and its distance is in d, `None` when the static bounds
/// decide neither (sign or a narrow enclosure). `radial[i]`: the
/// constraint is the negated incircle.
///
/// With a = A - P, u = B - A, w = C - A: D = 2 u×w, N = (w_y|u|² -
/// u_y|w|², u_x|w|² - w_x|u|²), the centre is m = a + N/D, so with s =
/// |m|², t = r² = |N|²/D²: H = D|a|² + 2a·N = D(s - t) and E = aD + N = Dm.
/// incircle(A, B, C, P) has the sign of -H (P inside a ccw circle makes it
/// positive and s < t), so a lateral constraint (incircle > 0) holds iff
/// H < 0 and a radial one (its negation) iff H > 0. The distance |s -
/// t|/(√s + √t) is |H|/(|E| + |N|).
///
/// The errors of H and of |E| + |N| are bounded by the star's [`Bounds`].
pub fn circles(
    bounds: &Bounds,
    p: [f64; 2],
    triples: [[[f64; 2]; 3]; 2],
    radial: [bool; 2],
) -> [Option<Option<[f64; 2]>>; 2] {
    let c = |i: usize, k: usize, x: usize| triples[i][k][x];
    let (ax, ay) = (lanes(|i| c(i, 0, 0) - p[0]), lanes(|i| c(i, 0, 1) - p[1]));
    let (ux, uy) = (
        lanes(|i| c(i, 1, 0) - c(i, 0, 0)),
        lanes(|i| c(i, 1, 1) - c(i, 0, 1)),
    );
    let (wx, wy) = (
        lanes(|i| c(i, 2, 0) - c(i, 0, 0)),
        lanes(|i| c(i, 2, 1) - c(i, 0, 1)),
    );
    let u2 = lanes(|i| ux[i] * ux[i] + uy[i] * uy[i]);
    let w2 = lanes(|i| wx[i] * wx[i] + wy[i] * wy[i]);
    let dd = lanes(|i| 2.0 * (ux[i] * wy[i] - uy[i] * wx[i]));
    let nx = lanes(|i| wy[i] * u2[i] - uy[i] * w2[i]);
    let ny = lanes(|i| ux[i] * w2[i] - wx[i] * u2[i]);
    let h =
        lanes(|i| dd[i] * (ax[i] * ax[i] + ay[i] * ay[i]) + 2.0 * (ax[i] * nx[i] + ay[i] * ny[i]));
    let ex = lanes(|i| ax[i] * dd[i] + nx[i]);
    let ey = lanes(|i| ay[i] * dd[i] + ny[i]);
    let den =
        lanes(|i| (ex[i] * ex[i] + ey[i] * ey[i]).sqrt() + (nx[i] * nx[i] + ny[i] * ny[i]).sqrt());
    let one = |i: usize| {
        let certain = h[i].abs() > bounds.h; // false for NaN too
        if !certain {
            return None;
        }
        if (h[i] > 0.0) != radial[i] {
            return Some(None);
        }
        enclose(h[i], bounds.h, den[i], bounds.den + 4.0 * U * den[i]).map(Some)
    };
    [one(0), one(1)]
}

/// The constraint of the line through A, B (P must stay on its left:
/// orient(A, B, P) = a×b > 0), as [`circles`]; the distance is |a×b| /
/// |B - A|, the norm within 4u (one rounding per component, the sum and
/// the root).
pub fn line(bounds: &Bounds, p: [f64; 2], pa: [f64; 2], pb: [f64; 2]) -> Option<Option<[f64; 2]>> {
    let (a, b) = ([pa[0] - p[0], pa[1] - p[1]], [pb[0] - p[0], pb[1] - p[1]]);
    let (g, e_g) = (a[0] * b[1] - a[1] * b[0], bounds.g);
    let certain = g.abs() > e_g; // false for NaN too
    if !certain {
        return None;
    }
    if g < 0.0 {
        return Some(None);
    }
    let (dx, dy) = (pb[0] - pa[0], pb[1] - pa[1]);
    let len = (dx * dx + dy * dy).sqrt();
    enclose(g, e_g, len, 4.0 * U * len).map(Some)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_unit_circle_seen_from_its_half_radius() {
        // The circle through (1, 0), (0, 1), (-1, 0) (ccw), from P = (1/2, 0):
        // P inside, so the lateral constraint holds, the radial one does not,
        // and the distance is |H|/(|E| + |N|) = 3/6, enclosed to within the
        // static bound on H, 2^-46·160·1.5⁴ ≈ 1.2e-11, over 6 on each side.
        let p = [0.5, 0.0];
        let b = Bounds::of(1.5).unwrap();
        let ccw = [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]];
        let [lat, rad] = circles(&b, p, [ccw, ccw], [false, true]);
        let [lo, hi] = lat.unwrap().unwrap();
        assert!(lo <= 0.5 && 0.5 <= hi && hi - lo < 1e-11, "[{lo}, {hi}]");
        assert_eq!(rad, Some(None));
        // A clockwise triple is the complement: the same circle, the other side.
        let cw = [[-1.0, 0.0], [0.0, 1.0], [1.0, 0.0]];
        let [lo, hi] = circles(&b, p, [cw, cw], [true, true])[0].unwrap().unwrap();
        assert!(lo <= 0.5 && 0.5 <= hi);
        let b = Bounds::of(1.0).unwrap();
        // The line y = 1 from the left (A = (1, 1) to B = (-1, 1)): distance 1.
        let [lo, hi] = line(&b, [0.0, 0.0], [1.0, 1.0], [-1.0, 1.0])
            .unwrap()
            .unwrap();
        assert!(lo <= 1.0 && 1.0 <= hi && hi - lo < 1e-13);
        assert_eq!(line(&b, [0.0, 0.0], [-1.0, 1.0], [1.0, 1.0]), Some(None));
    }

    #[test]
    fn a_point_on_the_curve_is_left_undecided() {
        // P = (0, -1) is on the unit circle: H = 0 exactly, below any bound.
        let b = Bounds::of(2.0).unwrap();
        let ccw = [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]];
        assert_eq!(
            circles(&b, [0.0, -1.0], [ccw, ccw], [false, true]),
            [None, None]
        );
        // On the line.
        assert_eq!(line(&b, [0.5, 1.0], [1.0, 1.0], [-1.0, 1.0]), None);
        // Out of the model's range.
        assert!(Bounds::of(0.0).is_none() && Bounds::of(1e40).is_none());
        assert!(Bounds::of(1e-20).is_some());
    }
}
