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
//! model by [`Bounds::new`]. The same pieces serve the edge pass over all
//! nodes (`edge_radii`), with bounds from each computation's own
//! magnitudes.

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

/// Static error bounds for circles through points A, B, C seen from P
/// with |a_i| ≤ α (a = A - P) and |u_i|, |w_i| ≤ μ (u = B - A, w = C - A),
/// as computed differences (the exact ones are within 1 + u of them,
/// inside [`GAMMA`]'s slack), and for lines through two points within α of
/// P.
///
/// Permanents (notation of [`Triple`]): perm(D) ≤ 2·2μ² = 4μ², perm(N_i) ≤
/// μ·2μ² + μ·2μ² = 4μ³, perm(H) ≤ 4μ²·2α² + 2·2α·4μ³ = 8α²μ² + 16αμ³,
/// perm(E_i) ≤ 4αμ² + 4μ³; |Ê| + |N̂| is within √2 γ (perm(E) + perm(N)) of
/// |E| + |N|, plus 4u of itself. Line through A, B: perm(a×b) ≤ 2α².
/// For a star, with M the largest coordinate of a star point relative to
/// P: α = M, μ = 2M (perm(H) ≤ 160M⁴).
#[derive(Clone, Copy, Debug)]
pub struct Bounds {
    /// |Ĥ - H| ≤ h for every circle of the star.
    pub h: f64,
    den: f64,
    g: f64,
}

impl Bounds {
    /// The bounds of a star whose points lie within m of P.
    pub fn of(m: f64) -> Option<Bounds> {
        Bounds::new(m, 2.0 * m)
    }

    /// The same bounds with a tighter error bound h for H (of the one
    /// circle computation it was derived for).
    pub fn with_h(self, h: f64) -> Bounds {
        Bounds { h, ..self }
    }

    /// `None` unless α and μ lie in [2^-100, 2^100]: there every term of
    /// degree ≤ 6 in them is far from overflow, and an underflow (absolute
    /// error ≤ 2^-1074, carried through at most degree 3, so below 2^-700)
    /// is far below every bound (≥ 2^-46 · 2^-400).
    pub fn new(alpha: f64, mu: f64) -> Option<Bounds> {
        const LO: f64 = 1.0 / (1u128 << 100) as f64;
        let range = LO..=1.0 / LO;
        if !(range.contains(&alpha) && range.contains(&mu)) {
            return None;
        }
        let mu2 = mu * mu;
        Some(Bounds {
            h: GAMMA * (8.0 * alpha * alpha * mu2 + 16.0 * alpha * mu2 * mu),
            den: GAMMA * 1.5 * (4.0 * alpha * mu2 + 8.0 * mu2 * mu),
            g: GAMMA * 2.0 * alpha * alpha,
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

/// The circle through three points Y1, Y2, Y3 (absolute coordinates) by
/// the parts that do not depend on the point it is seen from: with u =
/// Y2 - Y1, w = Y3 - Y1, D = 2 u×w and N = (w_y|u|² - u_y|w|², u_x|w|² -
/// w_x|u|²), its centre is Y1 + N/D and its radius |N|/|D|.
///
/// Seen from X, with a = Y1 - X: H = D|a|² + 2a·N = D(s - t) for s = |m|²,
/// t = r² (m the centre relative to X), and E = aD + N = Dm.
/// incircle(Y1, Y2, Y3, X) has the sign of -H (X inside a ccw circle makes
/// it positive and s < t), so a lateral constraint (incircle > 0) holds
/// iff H < 0 and a radial one (its negation) iff H > 0. The distance from
/// X to the circle, |s - t|/(√s + √t), is |H|/(|E| + |N|); |H| is
/// 2|incircle| whatever the order of the four points, and |E| + |N| =
/// |D|(|m| + r) does not depend on the order of the three.
#[derive(Clone, Copy, Debug)]
pub struct Triple {
    y1: [f64; 2],
    dd: f64,
    n: [f64; 2],
    n_len: f64,
}

impl Triple {
    pub fn of(y1: [f64; 2], y2: [f64; 2], y3: [f64; 2]) -> Triple {
        let u = [y2[0] - y1[0], y2[1] - y1[1]];
        let w = [y3[0] - y1[0], y3[1] - y1[1]];
        let (u2, w2) = (u[0] * u[0] + u[1] * u[1], w[0] * w[0] + w[1] * w[1]);
        let n = [w[1] * u2 - u[1] * w2, u[0] * w2 - w[0] * u2];
        Triple {
            y1,
            dd: 2.0 * (u[0] * w[1] - u[1] * w[0]),
            n,
            n_len: (n[0] * n[0] + n[1] * n[1]).sqrt(),
        }
    }

    /// H and |E| + |N| seen from x.
    #[inline]
    pub fn at(&self, x: [f64; 2]) -> (f64, f64) {
        let a = [self.y1[0] - x[0], self.y1[1] - x[1]];
        let h = self.dd * (a[0] * a[0] + a[1] * a[1]) + 2.0 * (a[0] * self.n[0] + a[1] * self.n[1]);
        (h, self.den_at(a))
    }

    /// |E| + |N| seen from x.
    #[inline]
    pub fn den(&self, x: [f64; 2]) -> f64 {
        self.den_at([self.y1[0] - x[0], self.y1[1] - x[1]])
    }

    fn den_at(&self, a: [f64; 2]) -> f64 {
        let e = [a[0] * self.dd + self.n[0], a[1] * self.dd + self.n[1]];
        (e[0] * e[0] + e[1] * e[1]).sqrt() + self.n_len
    }
}

/// The distance enclosure |H|/(|E| + |N|) of a circle constraint whose
/// sign is already certified, from H and |E| + |N| computed with errors
/// within the [`Bounds`] (|Ê| and |N̂| within 2u of the computed vectors'
/// norms, those within √2 × the componentwise errors).
#[inline]
pub fn circle_distance(bounds: &Bounds, h: f64, den: f64) -> Option<[f64; 2]> {
    enclose(h, bounds.h, den, bounds.den + 4.0 * U * den)
}

/// The constraint of the circle through `triple` seen from P:
/// `Some(None)` when it certainly does not hold strictly, `Some(Some(d))`
/// when it holds and its distance is in d, `None` when the static bounds
/// decide neither (sign or a narrow enclosure). `radial`: the constraint
/// is the negated incircle. The errors of H and of |E| + |N| are bounded by
/// the star's [`Bounds`].
pub fn circle(
    bounds: &Bounds,
    p: [f64; 2],
    triple: &Triple,
    radial: bool,
) -> Option<Option<[f64; 2]>> {
    let (h, den) = triple.at(p);
    let certain = h.abs() > bounds.h; // false for NaN too
    if !certain {
        return None;
    }
    if (h > 0.0) != radial {
        return Some(None);
    }
    circle_distance(bounds, h, den).map(Some)
}

/// The constraint of the line through A, B (P must stay on its left:
/// orient(A, B, P) = a×b > 0), as [`circle`]; the distance is |a×b| /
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
        let ccw = Triple::of([1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]);
        let (lat, rad) = (circle(&b, p, &ccw, false), circle(&b, p, &ccw, true));
        let [lo, hi] = lat.unwrap().unwrap();
        assert!(lo <= 0.5 && 0.5 <= hi && hi - lo < 1e-11, "[{lo}, {hi}]");
        assert_eq!(rad, Some(None));
        // A clockwise triple is the complement: the same circle, the other side.
        let cw = Triple::of([-1.0, 0.0], [0.0, 1.0], [1.0, 0.0]);
        let [lo, hi] = circle(&b, p, &cw, true).unwrap().unwrap();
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
        let ccw = Triple::of([1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]);
        assert_eq!(circle(&b, [0.0, -1.0], &ccw, false), None);
        assert_eq!(circle(&b, [0.0, -1.0], &ccw, true), None);
        // On the line.
        assert_eq!(line(&b, [0.5, 1.0], [1.0, 1.0], [-1.0, 1.0]), None);
        // Out of the model's range.
        assert!(Bounds::of(0.0).is_none() && Bounds::of(1e40).is_none());
        assert!(Bounds::of(1e-20).is_some());
    }
}
