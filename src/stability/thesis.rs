//! The thesis's lateral roaming region (the intersection of the lateral
//! triangles' discs) against the exact one, node by node.
//!
//! The exact lateral constraint of a reflex link vertex is a disc
//! *complement*, and P is strictly outside that disc (`proofs/free-region.md`),
//! so the thesis's region misses P exactly when the link has a reflex vertex.

use super::constraints::NodeKind;
use super::free_region::{free_region, FreeRegion, RegionKind};
use crate::exact::Sign;
use crate::geom::gcircle::Shape;
use crate::mesh::Triangulation;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LateralComparison {
    pub kind: NodeKind,
    /// Some lateral constraint is a disc complement (a reflex link vertex).
    pub reflex: bool,
    /// The thesis's region is not the exact one around P (P outside it, or
    /// other vertices).
    pub differs: bool,
    /// P is not inside every thesis disc.
    pub excludes_p: bool,
    /// The thesis's region has no interior at all.
    pub empty: bool,
}

/// Compares the exact lateral region of v with the thesis's; `None` when v
/// is not a vertex.
pub fn compare_lateral(t: &Triangulation, v: u32) -> Option<LateralComparison> {
    let exact = free_region(t, v, RegionKind::Lateral)?;
    let thesis = free_region(t, v, RegionKind::ThesisLateral)?;
    Some(compare(t, v, &exact, &thesis))
}

fn compare(
    t: &Triangulation,
    v: u32,
    exact: &FreeRegion,
    thesis: &FreeRegion,
) -> LateralComparison {
    let reflex = exact
        .used
        .iter()
        .any(|&k| exact.constraints[k].shape() == Shape::Complement);
    let p = t.points().point(v);
    // The thesis's discs: P must be strictly inside every one.
    let p_inside = thesis.used.iter().all(|&k| {
        let mut g = exact.constraints[k].g.clone();
        if g.a > 0 {
            g = g.negated();
        }
        g.is_line() || g.sign_at(&p) == Sign::Positive
    });
    let same = p_inside
        && thesis.vertices.len() == exact.vertices.len()
        && thesis
            .vertices
            .iter()
            .all(|z| exact.vertices.iter().any(|w| w.same(z)));
    LateralComparison {
        kind: exact.kind,
        reflex,
        differs: !same,
        excludes_p: !p_inside,
        empty: thesis.region.opposed || thesis.components == 0,
    }
}

/// The reflex vertices of v's closed link (a turn to the right, b between
/// its link neighbours a and c): where the thesis's lateral region and the
/// exact one part (exact orientation tests).
pub fn reflex_link_vertices(t: &Triangulation, v: u32) -> Vec<u32> {
    let Some(nb) = super::constraints::neighbourhood(t, v) else {
        return Vec::new();
    };
    let k = nb.link.len();
    if !nb.closed {
        return Vec::new();
    }
    (0..k)
        .filter(|&j| {
            let (a, b, c) = (nb.link[(j + k - 1) % k], nb.link[j], nb.link[(j + 1) % k]);
            t.points().orient(a, b, c) == Sign::Negative
        })
        .map(|j| nb.link[j])
        .collect()
}
