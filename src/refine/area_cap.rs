//! Smoothing targets kept under an area cap: the point nearest a vertex's
//! target at which every triangle of its star has at most a given area
//! and the vertex encroaches on no subsegment of its link.
//!
//! Why: where Ruppert's mesh is a grid close to the area bound (every
//! triangle of the L-shape at 10⁻³ has 97.7 % of it), Lloyd's iteration
//! spreads the areas by about ±15 %, and the repair then inserts a point
//! in each triangle it pushed over: two thirds more vertices. Moving each
//! target into its star's area band lets the iteration take the nodes off
//! the grid while the areas stay under the cap.
//!
//! The derivation. Let v be at p₀ with counter-clockwise link x₀..x_{k−1},
//! and write a = x_j − p₀, b = x_{j+1} − p₀. With v moved by d, twice the
//! area of (v, x_j, x_{j+1}) is
//!
//! ```text
//! (a − d) × (b − d) = a × b + d × (a − b) = C_j + g_j · d,
//! C_j = a × b,   g_j = (a_y − b_y, b_x − a_x),
//! ```
//!
//! linear in d: the band is the convex polygon {d : g_j · d ≤ 2·cap − C_j
//! for every j}. Ruppert's encroachment (v strictly inside the diametral
//! circle of a subsegment x_j x_{j+1}) is not convex in d; the half-plane
//! beyond the circle's tangent at the circle's point on the ray from its
//! centre m through p₀ lies outside it: with u = p₀ − m and r the radius,
//! u · (u + d) ≥ r·|u|, that is −u · d ≤ |u|² − r·|u|.
//!
//! The move is the point of these half-planes nearest the target d*: the
//! minimiser of |d − d*|² under linear constraints. In the plane it is d*
//! itself, or the projection of d* onto one constraint's line, or the
//! crossing of two constraints' lines (at most two constraints are active
//! at it), so the feasible candidate of these nearest d* is it. Where the
//! neighbours allow no point under the cap, the least cap that some point
//! meets is found by bisection between the cap and the star's present
//! largest area (where d = 0 meets the area constraints): the move that
//! shrinks the star's largest triangle most. When v is inside a diametral
//! circle, d = 0 breaks a half-plane; the upper end is then doubled until
//! some point meets both: leaving the circle comes first.
//!
//! All of it is f64: a target, never a decision. The move itself is
//! decided exactly (`smooth::step`), and every bound is re-decided exactly
//! by Ruppert's loop after the smoothing.

use crate::mesh::Triangulation;

/// A half-plane of offsets d: g · d ≤ h.
type HalfPlane = ([f64; 2], f64);

/// Bisection steps for the least reachable cap (2⁻¹⁰ of the interval).
const BISECTIONS: usize = 10;

/// The diametral circle is kept out of with its radius enlarged by this
/// share: a point the f64 projection puts on the circle must not be
/// inside it by a rounding error (Ruppert's test is exact).
const CIRCLE_MARGIN: f64 = 1e-6;

/// Doublings of the cap past the star's largest area at most, while the
/// subsegments' half-planes leave no point under it.
const DOUBLINGS: usize = 4;

/// `offset` (vertex v's target relative to its position; `link` its
/// counter-clockwise link) moved to the nearest point at which every
/// triangle of v's star has at most `cap` area and v is outside the
/// diametral circle of every subsegment of the link; where no point meets
/// the cap, the nearest point under the least cap some point meets. `None`
/// when no point meets the encroachment half-planes under 2⁴ times the
/// star's present largest area.
pub fn capped_offset(
    t: &Triangulation,
    v: u32,
    link: &[u32],
    offset: [f64; 2],
    cap: f64,
) -> Option<[f64; 2]> {
    let pts = t.points();
    let p = pts.approx(v);
    let ring: Vec<[f64; 2]> = link.iter().map(|&u| pts.approx(u)).collect();
    let k = link.len();
    let fixed: Vec<HalfPlane> = (0..k)
        .filter(|&j| t.is_constrained_pair(link[j], link[(j + 1) % k]))
        .map(|j| outside_diametral_circle(p, ring[j], ring[(j + 1) % k]))
        .collect();
    let mut constraints = Vec::with_capacity(fixed.len() + k);
    let mut under = |cap: f64| {
        constraints.clear();
        constraints.extend_from_slice(&fixed);
        area_constraints(p, &ring, cap, &mut constraints);
        nearest_feasible(offset, &constraints)
    };
    if let Some(d) = under(cap) {
        return Some(d);
    }
    let largest = (0..k)
        .map(|j| {
            let (a, b) = (ring[j], ring[(j + 1) % k]);
            ((a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0])) / 2.0
        })
        .fold(cap, f64::max);
    // The largest area with v where it is, doubled while the subsegments'
    // half-planes exclude every point under it (v inside a diametral
    // circle: leaving it comes first).
    let mut hi = largest;
    let mut best = under(hi);
    for _ in 0..DOUBLINGS {
        if best.is_some() {
            break;
        }
        hi *= 2.0;
        best = under(hi);
    }
    let mut best = best?;
    let mut lo = cap;
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (lo + hi);
        match under(mid) {
            Some(d) => {
                best = d;
                hi = mid;
            }
            None => lo = mid,
        }
    }
    Some(best)
}

/// The area constraints of v at `p` with counter-clockwise link positions
/// `link`: every triangle (v, link[j], link[j+1]) at most `cap` in area.
fn area_constraints(p: [f64; 2], link: &[[f64; 2]], cap: f64, out: &mut Vec<HalfPlane>) {
    let k = link.len();
    for j in 0..k {
        let a = [link[j][0] - p[0], link[j][1] - p[1]];
        let b = [link[(j + 1) % k][0] - p[0], link[(j + 1) % k][1] - p[1]];
        let c = a[0] * b[1] - a[1] * b[0];
        out.push(([a[1] - b[1], b[0] - a[0]], 2.0 * cap - c));
    }
}

/// The half-plane of offsets that keeps v (at `p`) out of the diametral
/// circle of the subsegment a b (see the module's documentation), the
/// radius enlarged by `CIRCLE_MARGIN`.
fn outside_diametral_circle(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> HalfPlane {
    let m = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
    let u = [p[0] - m[0], p[1] - m[1]];
    let r = (1.0 + CIRCLE_MARGIN) * (a[0] - b[0]).hypot(a[1] - b[1]) / 2.0;
    let nu = u[0].hypot(u[1]);
    ([-u[0], -u[1]], nu * nu - r * nu)
}

fn dot(g: [f64; 2], d: [f64; 2]) -> f64 {
    g[0] * d[0] + g[1] * d[1]
}

/// Whether d is in every half-plane, up to a relative 10⁻¹² (the
/// candidates on a constraint's line are computed, not exact).
fn feasible(d: [f64; 2], constraints: &[HalfPlane]) -> bool {
    constraints.iter().all(|&(g, h)| {
        let scale = h.abs().max(g[0].hypot(g[1]) * (d[0].abs() + d[1].abs()));
        dot(g, d) - h <= 1e-12 * scale
    })
}

/// The offset in every half-plane of `constraints` nearest `target`, or
/// `None` when they have no common point.
fn nearest_feasible(target: [f64; 2], constraints: &[HalfPlane]) -> Option<[f64; 2]> {
    if feasible(target, constraints) {
        return Some(target);
    }
    let mut best: Option<([f64; 2], f64)> = None;
    let mut offer = |d: [f64; 2]| {
        if d[0].is_finite() && d[1].is_finite() && feasible(d, constraints) {
            let e = (d[0] - target[0]).powi(2) + (d[1] - target[1]).powi(2);
            if best.is_none_or(|(_, b)| e < b) {
                best = Some((d, e));
            }
        }
    };
    for (i, &(g, h)) in constraints.iter().enumerate() {
        let gg = dot(g, g);
        if gg > 0.0 {
            // The projection of the target onto the line g · d = h.
            let s = (h - dot(g, target)) / gg;
            offer([target[0] + s * g[0], target[1] + s * g[1]]);
        }
        for &(f, e) in &constraints[i + 1..] {
            // The crossing of the two constraints' lines (Cramer).
            let det = g[0] * f[1] - g[1] * f[0];
            if det != 0.0 {
                offer([(h * f[1] - g[1] * e) / det, (g[0] * e - h * f[0]) / det]);
            }
        }
    }
    best.map(|(d, _)| d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn under(link: &[[f64; 2]], target: [f64; 2], cap: f64) -> Option<[f64; 2]> {
        let mut c = Vec::new();
        area_constraints([0.0, 0.0], link, cap, &mut c);
        nearest_feasible(target, &c)
    }

    fn near(d: Option<[f64; 2]>, e: [f64; 2]) -> bool {
        d.is_some_and(|d| (d[0] - e[0]).abs() < 1e-12 && (d[1] - e[1]).abs() < 1e-12)
    }

    /// A vertex at the centre of the square (±1, ±1) (four triangles of
    /// area 1): a target towards (1, 0) under cap 1.25 stops where the
    /// triangle opposite, (v, (−1, 1), (−1, −1)), of area 1 + d_x, reaches
    /// the cap: d_x = 0.25. A diagonal target stops at the corner of two
    /// constraints; under the cap, the target itself; four triangles of
    /// total area 4 fit under 0.9 nowhere.
    #[test]
    fn a_target_stops_where_the_far_triangle_reaches_the_cap() {
        let link = [[1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]];
        assert!(near(under(&link, [0.8, 0.0], 1.25), [0.25, 0.0]));
        assert!(near(under(&link, [0.8, 0.8], 1.25), [0.25, 0.25]));
        assert_eq!(under(&link, [0.1, 0.2], 1.25), Some([0.1, 0.2]));
        assert_eq!(under(&link, [0.1, 0.0], 0.9), None);
    }

    /// The subsegment (−1, 0)–(1, 0) and v at (0, 2): the half-plane is
    /// d_y ≥ −1 + ε (the tangent at the top of the circle of radius 1 + ε,
    /// ε = `CIRCLE_MARGIN`), so a target 3 below stops at (0, −1 + ε).
    #[test]
    fn the_tangent_keeps_the_vertex_out_of_the_diametral_circle() {
        let c = [outside_diametral_circle(
            [0.0, 2.0],
            [-1.0, 0.0],
            [1.0, 0.0],
        )];
        let top = [0.0, -1.0 + CIRCLE_MARGIN];
        assert!(near(nearest_feasible([0.0, -3.0], &c), top));
        assert!(near(nearest_feasible([0.5, 1.0], &c), [0.5, 1.0]));
    }
}
