//! P's cycle of the float-first free region made precise, for what the
//! float-first relocations integrate (CG) and sample (LEC), and the
//! target they propose, decided by the filter.
//!
//! The clip's own curves carry the error of their construction in f64
//! (some hundred units in the last place); here the cycle's curves are
//! rounded once from their source points moved to P in machine integers
//! (`ApproxCircle::seen_from`), so centres, radii and meets are enclosed
//! to a few units, and the vertices are tightened by one Krawczyk step.

use super::constraints::{Constraint, ConstraintType};
use super::fast_region::FastRegion;
use super::radius::radius_at;
use crate::exact::dyadic::shortest_dyadic;
use crate::exact::filter::U;
use crate::exact::{Ef, Interval};
use crate::geom::clip::{ClipCurve, ClipPiece, VertexKey};
use crate::geom::gcircle::ApproxCircle;
use crate::geom::Point;
use crate::mesh::Triangulation;
use rug::Rational;

/// P's cycle with its curves re-rounded (coordinates relative to P).
pub struct PreciseCycle<'a> {
    pub fr: &'a FastRegion,
    /// Per fast-region curve: the precise curve when it is on the cycle.
    curves: Vec<Option<ClipCurve>>,
}

impl<'a> PreciseCycle<'a> {
    /// `constraints` are the node's exact constraints, which must be the
    /// fast region's sources one for one (same type and points), and P
    /// must be an f64 point; `None` otherwise or where a centre cannot be
    /// placed.
    pub fn new(
        t: &Triangulation,
        p: u32,
        fr: &'a FastRegion,
        constraints: &[Constraint],
    ) -> Option<PreciseCycle<'a>> {
        let pts = t.points();
        let aligned = constraints.len() == fr.sources.len()
            && constraints
                .iter()
                .zip(&fr.sources)
                .all(|(c, s)| c.ty == s.ty && c.through == s.through());
        if !pts.is_f64(p) || !aligned {
            return None;
        }
        let origin = pts.approx(p);
        let mut curves: Vec<Option<ClipCurve>> = vec![None; fr.curves.len()];
        for pc in fr.region.cycle(fr.cycle) {
            let i = pc.curve as usize;
            if curves[i].is_none() {
                let c = &fr.curves[i];
                // From the source points moved to P in integers; the exact
                // coefficients translated where those exceed machine integers.
                let seen = pts
                    .f64_points(fr.sources[i].through())
                    .and_then(|(th, n)| ApproxCircle::seen_from(&th[..n], origin));
                let g = match seen {
                    Some(g) if fr.sources[i].ty == ConstraintType::Radial => g.negated(),
                    Some(g) => g,
                    None => ApproxCircle::translated(&constraints[i].g, origin)?,
                };
                curves[i] = Some(ClipCurve::new(g, c.shape, c.known_ids())?);
            }
        }
        Some(PreciseCycle { fr, curves })
    }

    /// The cycle's pieces, in travel order (R on their left).
    pub fn pieces(&self) -> &'a [ClipPiece] {
        self.fr.region.cycle(self.fr.cycle)
    }

    /// The precise curve of a piece of the cycle.
    pub fn curve(&self, i: u32) -> Option<&ClipCurve> {
        self.curves[i as usize].as_ref()
    }

    /// The distinct curves of the cycle.
    pub fn distinct_curves(&self) -> impl Iterator<Item = &ClipCurve> {
        self.curves.iter().flatten()
    }

    /// A vertex of the cycle, enclosed tightly: an input point exactly; the
    /// meet of two curves by one Krawczyk step from the clip's enclosure E
    /// (`krawczyk`), or E itself when the step does not contract.
    pub fn vertex(&self, v: u32) -> [Ef; 2] {
        let cv = &self.fr.region.vertices[v as usize];
        match cv.key {
            VertexKey::Meet { first, second, .. } => self
                .curve(first)
                .zip(self.curve(second))
                .and_then(|(c1, c2)| krawczyk(&c1.g, &c2.g, &cv.z))
                .unwrap_or(cv.z),
            VertexKey::Known(_) => cv.z,
        }
    }
}

/// The Krawczyk operator on the box B = E (centre ẑ = E's values, radii
/// ε = E's error bounds), which holds a common zero of g1 and g2:
/// K = ẑ - Y g(ẑ) + (I - Y J(B))(B - ẑ), with Y ≈ J(ẑ)⁻¹ in plain f64
/// (any Y is valid) and J(B) the Jacobian over B: row i is ∇g_i(ẑ) =
/// 2a_i ẑ + b_i, widened by 2|a_i| ε. The coefficients' error bounds are
/// carried, so the statement covers the true curves. If K lies inside B,
/// B holds exactly one common zero (Krawczyk), which is therefore E's
/// vertex, and it lies in K: the centre ẑ - Y g(ẑ) (a Newton step) with
/// radius |Y g(ẑ)|'s error + |I - Y J(B)| ε, about the coefficients'
/// uncertainty over |∇g| instead of the general intersection's bound.
fn krawczyk(g1: &ApproxCircle, g2: &ApproxCircle, e: &[Ef; 2]) -> Option<[Ef; 2]> {
    let zhat = [Ef::exact(e[0].v), Ef::exact(e[1].v)];
    let eps = [e[0].radius(), e[1].radius()];
    let two = Ef::exact(2.0);
    let row = |g: &ApproxCircle| {
        let spread = 2.0 * (g.a.v.abs() + g.a.radius()) * (1.0 + 4.0 * U);
        let at = |k: usize, b: Ef| {
            let d = two * g.a * zhat[k] + b;
            Ef {
                v: d.v,
                e: d.e + spread * eps[k],
            }
        };
        [at(0, g.bx), at(1, g.by)]
    };
    let jac = [row(g1), row(g2)];
    let res = [g1.eval(&zhat), g2.eval(&zhat)];
    let det = jac[0][0].v * jac[1][1].v - jac[0][1].v * jac[1][0].v;
    if !det.is_finite() || det == 0.0 {
        return None;
    }
    let y = [
        [jac[1][1].v / det, -jac[0][1].v / det],
        [-jac[1][0].v / det, jac[0][0].v / det],
    ];
    let mut out = [Ef::exact(0.0); 2];
    for k in 0..2 {
        let (yk0, yk1) = (Ef::exact(y[k][0]), Ef::exact(y[k][1]));
        let step = yk0 * res[0] + yk1 * res[1];
        let mut spread = 0.0;
        for j in 0..2 {
            let id = Ef::exact(if j == k { 1.0 } else { 0.0 });
            let m = id - (yk0 * jac[0][j] + yk1 * jac[1][j]);
            spread += (m.v.abs() + m.radius()) * eps[j];
        }
        let centre = e[k].v - step.v;
        let radius =
            (step.radius() + spread * (1.0 + 4.0 * U) + U * centre.abs()) * (1.0 + 4.0 * U);
        // K_k inside B_k: |centre - ẑ_k| + radius < ε_k.
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
        if !((centre - e[k].v).abs() * (1.0 + 4.0 * U) + radius < eps[k]) {
            return None;
        }
        out[k] = Ef {
            v: centre,
            e: radius,
        };
    }
    Some(out)
}

/// A proposed point near a certified box about P.
pub struct Proposal {
    /// The target is base + offset: an f64 point (offset 0) when the
    /// box's absolute f64 bounds are narrow enough, else P + an offset
    /// (exact, with more bits than an f64).
    pub base: [f64; 2],
    pub offset: [f64; 2],
    /// The box, absolute and exact.
    pub boxed: [Interval; 2],
}

/// The shortest dyadic point of the box c about P (`origin`), when the
/// box is at most `tol` wide: absolute when its absolute bounds, rounded
/// outwards to f64, are still that narrow (the moved set stays f64), else
/// P plus the shortest dyadic of the box about P (the f64 spacing at P is
/// too coarse).
pub fn propose(origin: [f64; 2], c: [Ef; 2], tol: f64) -> Option<Proposal> {
    let outward = |x: Ef| [(x.v - x.radius()).next_down(), (x.v + x.radius()).next_up()];
    let rel = c.map(outward);
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
    if !rel.iter().all(|b| b[1] - b[0] <= tol) {
        return None;
    }
    let abs = [0, 1].map(|k| outward(Ef::exact(origin[k]) + c[k]));
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if abs.iter().all(|b| b[1] - b[0] <= tol) {
        Some(Proposal {
            base: [
                shortest_dyadic(abs[0][0], abs[0][1])?,
                shortest_dyadic(abs[1][0], abs[1][1])?,
            ],
            offset: [0.0; 2],
            boxed: abs.map(|[lo, hi]| Interval::of_f64_bounds(lo, hi)),
        })
    } else {
        Some(Proposal {
            base: origin,
            offset: [
                shortest_dyadic(rel[0][0], rel[0][1])?,
                shortest_dyadic(rel[1][0], rel[1][1])?,
            ],
            boxed: [0, 1].map(|k| Interval::of_offset_bounds(origin[k], rel[k])),
        })
    }
}

/// What the filter decided at a proposed point.
#[derive(Clone, Debug)]
pub struct Decided {
    pub target: Point,
    /// Every constraint strictly positive at the target and the target in
    /// P's component, decided exactly (certified signs).
    pub inside: bool,
    /// ρ at the target, certified, when inside.
    pub rho: Option<[f64; 2]>,
}

/// Decides the proposal: strict signs and ρ by the filter on the input
/// points (`radius_at`), P's cycle by ray parity.
pub fn decide(
    t: &Triangulation,
    fr: &FastRegion,
    origin: [f64; 2],
    q: &Proposal,
) -> Option<Decided> {
    let (base, offset) = (q.base, q.offset);
    let (rho, holds) = radius_at(t, &fr.sources, base, offset)?;
    let inside = holds && {
        // The target relative to P (exact when base is P).
        let z = [0, 1].map(|k| Ef::exact(base[k]) - Ef::exact(origin[k]) + Ef::exact(offset[k]));
        fr.region.cycle_around(&fr.curves, &z)? == fr.cycle
    };
    let target = Point::new(
        Rational::from_f64(base[0])? + Rational::from_f64(offset[0])?,
        Rational::from_f64(base[1])? + Rational::from_f64(offset[1])?,
    );
    Some(Decided {
        target,
        inside,
        rho: inside.then_some(rho),
    })
}
