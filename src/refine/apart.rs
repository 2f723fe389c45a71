//! Two runs at once: a Gauss–Seidel pass over a long list of vertices
//! (a smoothing sweep, a polish round) split into two runs that cannot see
//! each other, each on its own copy of the mesh, and the vertices between
//! them after.
//!
//! Why it is the same kind of pass. A visit of v reads the mesh only within
//! `reach` edges of v and writes only v's position and values kept for
//! nodes that near (the caller states its reach). Split the list, in
//! Hilbert order, into its first half A and second half B, and take out of
//! each the nodes within `reach` edges of the other half: no visit of what
//! is left of A reads what a visit of what is left of B writes, or the
//! other way round. So running the two on two copies of the mesh and
//! taking each copy's writes is running them one after the other, in
//! either order, on one mesh; the nodes taken out (the band) are visited
//! after, in their order, on the merged mesh. Each run keeps the
//! connectivity (a visit that would change it is put off to the band
//! pass), so the merge is the moved positions and the kept values.
//!
//! The split depends on the list and the mesh only, not on the number of
//! threads: the result is the same with one thread (`rayon::join` then runs
//! the two one after the other) or more. Where the list is shorter than
//! `APART_FROM` the pass runs as one, as before.

use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;

/// From this many visits in a pass on, they run as two runs at once.
pub const APART_FROM: usize = 20_000;

/// A pass's list as two runs and the band between them, each in the
/// list's order.
pub struct Apart {
    pub first: Vec<u32>,
    pub second: Vec<u32>,
    pub band: Vec<u32>,
}

/// Splits `order` (see the module's documentation): `reach` rounds of
/// spreading each half's mark over the mesh's edges mark every vertex
/// within `reach` edges of it; a node of one half marked by the other goes
/// to the band.
pub fn apart(t: &Triangulation, order: &[u32], reach: usize) -> Apart {
    const FIRST: u8 = 1;
    const SECOND: u8 = 2;
    let (a, b) = order.split_at(order.len() / 2);
    let mut mark = vec![0u8; t.num_points()];
    for (part, bit) in [(a, FIRST), (b, SECOND)] {
        for &v in part {
            mark[v as usize] |= bit;
        }
    }
    if order.len() * SHORT < t.num_points() {
        for (part, bit) in [(a, FIRST), (b, SECOND)] {
            search(t, &mut mark, part, bit, reach);
        }
    } else {
        sweep(t, &mut mark, reach);
    }
    let alone = |part: &[u32], other: u8| -> Vec<u32> {
        part.iter()
            .copied()
            .filter(|&v| mark[v as usize] & other == 0)
            .collect()
    };
    let both = |v: u32| mark[v as usize] == FIRST | SECOND;
    Apart {
        first: alone(a, SECOND),
        second: alone(b, FIRST),
        band: order.iter().copied().filter(|&v| both(v)).collect(),
    }
}

/// A list under this share of the vertices (1/SHORT) is spread by a
/// search from its nodes, a longer one by sweeps over every edge (faster
/// per edge, memory in order).
const SHORT: usize = 8;

/// Spreads every mark over `reach` rounds of sweeps over the mesh's edges.
fn sweep(t: &Triangulation, mark: &mut [u8], reach: usize) {
    let d = t.dcel();
    let mut spread = mark.to_vec();
    for _ in 0..reach {
        for f in (0..d.face_slots()).filter(|&f| d.is_live(f)) {
            for e in 3 * f..3 * f + 3 {
                let (o, w) = (d.origin(e), d.dest(e));
                if o != GHOST && w != GHOST {
                    spread[o as usize] |= mark[w as usize];
                }
            }
        }
        mark.copy_from_slice(&spread);
    }
}

/// Sets `bit` on every vertex within `reach` edges of `part` (whose
/// vertices have it already), by a breadth-first search.
fn search(t: &Triangulation, mark: &mut [u8], part: &[u32], bit: u8, reach: usize) {
    let d = t.dcel();
    let mut frontier = part.to_vec();
    let mut next = Vec::new();
    for _ in 0..reach {
        next.clear();
        for &v in &frontier {
            for e in d.outgoing(v) {
                let w = d.dest(e);
                if w != GHOST && mark[w as usize] & bit == 0 {
                    mark[w as usize] |= bit;
                    next.push(w);
                }
            }
        }
        std::mem::swap(&mut frontier, &mut next);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::PointSet;
    use crate::mesh::order::{hilbert_sorted, SplitMix64};

    /// No node of one run is within `reach` edges of a node of the other,
    /// and every node is in exactly one of the three lists.
    #[test]
    fn the_two_runs_are_out_of_each_others_reach() {
        let mut rng = SplitMix64(5);
        let pts: Vec<[f64; 2]> = (0..3000)
            .map(|_| [rng.next_f64(), rng.next_f64()])
            .collect();
        let t = Triangulation::new(PointSet::from_f64(&pts).expect("points")).expect("mesh");
        let all: Vec<u32> = (0..3000).collect();
        let order = hilbert_sorted(t.points().approx_all(), &all);
        for reach in [1, 2, 4] {
            let s = apart(&t, &order, reach);
            // The search and the sweeps mark the same vertices.
            let mut by_search = vec![0u8; 3000];
            let mut by_sweeps = vec![0u8; 3000];
            for (k, &v) in order.iter().enumerate() {
                let bit = if k < 1500 { 1 } else { 2 };
                by_search[v as usize] |= bit;
                by_sweeps[v as usize] |= bit;
            }
            let (a, b) = order.split_at(1500);
            search(&t, &mut by_search, a, 1, reach);
            search(&t, &mut by_search, b, 2, reach);
            sweep(&t, &mut by_sweeps, reach);
            assert_eq!(by_search, by_sweeps);
            assert_eq!(s.first.len() + s.second.len() + s.band.len(), 3000);
            assert!(!s.first.is_empty() && !s.second.is_empty() && !s.band.is_empty());
            // Distances from the second run by breadth-first search.
            let mut dist = vec![usize::MAX; 3000];
            let mut frontier: Vec<u32> = s.second.clone();
            for &v in &frontier {
                dist[v as usize] = 0;
            }
            for k in 1..=reach {
                let mut next = Vec::new();
                for &v in &frontier {
                    for u in t.neighbours(v) {
                        if u != GHOST && dist[u as usize] == usize::MAX {
                            dist[u as usize] = k;
                            next.push(u);
                        }
                    }
                }
                frontier = next;
            }
            assert!(s.first.iter().all(|&v| dist[v as usize] == usize::MAX));
        }
    }
}
