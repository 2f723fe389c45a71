//! Shape of a free region as seen from its node: is P's component
//! star-shaped from P (every point of it visible from P)?
//!
//! With P inside, the component is star-shaped from P iff the angle about
//! P never decreases along its (counter-clockwise) boundary, i.e.
//! (x - P) × x' ≥ 0 everywhere, and it has no hole (a hole hides what is
//! behind it). On a segment with the region on its left this is
//! orient(u, w, P) ≥ 0, which holds (the constraint holds at P). On an arc
//! x = c + r e^{iθ} travelled with orientation σ, (x - P) × x' has the
//! sign of σ (x - P)·(x - c) = σ (r² - (P - c)·(x - c)): positive on a
//! disc's arc (|P - c| < r), and on a disc complement's arc (σ = -1) it
//! needs (P - c)·(x - c) ≥ r², a condition linear in x that holds on the
//! cap of the circle facing P (less than a half circle). So a complement
//! arc is fine iff both its ends are in that cap and it sweeps less than
//! π. Everything is decided exactly on the one-root vertices.

use super::free_region::FreeRegion;
use crate::exact::{OneRoot, RootPoint, Sign};
use crate::geom::region::CycleKind;
use crate::geom::region_area::ccw_sweep_below_pi;
use crate::geom::Point;
use rug::Rational;

/// Whether P's component is star-shaped from P (false when P is on the
/// boundary or the region is empty).
pub fn star_shaped(fr: &FreeRegion, p: &Point) -> bool {
    let Some(k) = fr.cycle else { return false };
    if fr.p_on_boundary || !fr.region.holes_of(&fr.curves, k).is_empty() {
        return false;
    }
    let cyc = &fr.region.cycles[k];
    debug_assert!(cyc.kind != CycleKind::Hole);
    cyc.pieces.iter().all(|pc| {
        let Some(i) = pc.curve else { return true };
        let g = &fr.curves[i].g;
        if g.a <= 0 {
            return true; // segment or disc arc
        }
        let (Some(u), Some(w)) = (pc.from, pc.to) else {
            return false;
        }; // a whole complement circle
        let c = g.center().expect("a circle");
        let r2 = g.radius2().expect("a circle");
        let (u, w) = (fr.region.vertices[u].point(), fr.region.vertices[w].point());
        let in_cap = |x: &RootPoint| {
            // (P - c)·(x - c) - r² ≥ 0.
            let dx = Rational::from(&p.x - &c.x);
            let dy = Rational::from(&p.y - &c.y);
            let f =
                x.x.sub_rational(&c.x)
                    .scale(&dx)
                    .add(&x.y.sub_rational(&c.y).scale(&dy))
                    .sub(&OneRoot::rational(r2.clone()));
            f.sign() != Sign::Negative
        };
        // Clockwise travel from u to w: the counter-clockwise sweep from w to u.
        in_cap(u) && in_cap(w) && ccw_sweep_below_pi(&c, w, u)
    })
}

/// The vertices of P's component (indices into `fr.region.vertices`) at
/// which the boundary of the whole feasible set passes more than once:
/// there the component touches itself or another component in one point
/// (a *pinch*), and the closure of the region is not a disc near it.
/// Each boundary piece leaves its start vertex once, so a vertex is a
/// pinch iff it starts two pieces of the region's cycles (one of them on
/// P's). Empty when P has no component.
pub fn pinch_vertices(fr: &FreeRegion) -> Vec<usize> {
    let Some(k) = fr.cycle else { return Vec::new() };
    let mut starts = vec![0u32; fr.region.vertices.len()];
    for pc in fr.region.cycles.iter().flat_map(|c| &c.pieces) {
        if let Some(v) = pc.from {
            starts[v] += 1;
        }
    }
    let mut out: Vec<usize> = fr.region.cycles[k]
        .pieces
        .iter()
        .filter_map(|pc| pc.from)
        .filter(|&v| starts[v] > 1)
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// The vertices of P's boundary (indices into `fr.vertices`) where it
/// passes from one constraint curve to another that is *tangent* to it
/// there: the two curves (not both lines) meet in that one point only, a
/// double root of their intersection (`GCircle::touches`: a zero
/// discriminant): a cusp of the region, or a join without a corner.
pub fn tangent_joins(fr: &FreeRegion) -> Vec<usize> {
    let b = &fr.boundary;
    let mut out: Vec<usize> = (0..b.len())
        .filter_map(|i| {
            let (p, q) = (&b[i], &b[(i + 1) % b.len()]);
            let (c1, c2, v) = (p.constraint?, q.constraint?, p.to?);
            let (g1, g2) = (&fr.constraints[c1].g, &fr.constraints[c2].g);
            let tangent = c1 != c2 && g1.touches(g2);
            tangent.then_some(v)
        })
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}
