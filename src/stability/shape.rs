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
