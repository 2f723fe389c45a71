//! ρ of every node in one pass over the edges and faces: one certified
//! incircle sign per edge where the per-node path decides the same
//! determinant four times (once from each vertex of the edge's
//! quadrilateral), and no walk round any star.
//!
//! An interior edge AB with faces (A, B, C) and (B, A, D), both
//! counter-clockwise, carries four constraints, one per vertex of the
//! quadrilateral, all saying "AB stays locally Delaunay": the radial
//! constraints of C (circle through B, A, D) and of D (circle through A, B,
//! C), and the lateral constraints of A at spoke AB (circle through D, B,
//! C: B's neighbours in A's link) and of B (through C, A, D). They are one
//! incircle determinant Δ of the four points (alternating, so one |Δ| for
//! every order): one certified sign, H = 2|Δ| shared, and each vertex's
//! distance |H|/(|E| + |N|) from its own circle (`star_radius::Triple`;
//! the face's own circle serves its edges, the twin face's is set up again
//! for the apex across).
//! A face (a, b, c) carries each vertex's orientation constraint, the line
//! of the opposite edge. That is every constraint of every interior node
//! (`constraints::sources`); a node on the hull, next to it (a hull edge
//! constraint), or with any decision beyond the static bounds is computed
//! by the per-node path instead (`radius::stability_radius_bounds`), as is
//! a node whose enclosure is wider than `star_radius::NARROW`.
//!
//! Error bounds: every difference of quadrilateral points is within 2m,
//! m the largest coordinate of B, C, D relative to A, so `Bounds::new(2m,
//! 2m)` covers the four circles' denominators; H, computed once from the
//! face's triple seen from D, has the tighter bound of that computation's
//! own magnitudes (`Bounds::new(α, μ)`); for a face, with m over b - a,
//! c - a, `Bounds::new(2m, 2m)` covers its three lines (each vertex's two
//! others within 2m of it).

use super::radius::{stability_radius_bounds, Radii};
use super::star_radius::{circle_distance, extent, line, Bounds, Triple, NARROW};
use crate::mesh::dcel::{next, prev, GHOST};
use crate::mesh::Triangulation;

/// Per vertex: the least lower and upper bounds offered so far, and
/// whether the per-node path must decide instead (`flag` is `DEFER`). The
/// same arrays become the result (`Radii`), finished in place.
struct Acc {
    lo: Vec<f64>,
    hi: Vec<f64>,
    flag: Vec<u8>,
}

/// `Acc::flag` while the edges are read: the per-node path decides.
const DEFER: u8 = 1;

impl Acc {
    fn new(n: usize) -> Acc {
        Acc {
            lo: vec![f64::INFINITY; n],
            hi: vec![f64::INFINITY; n],
            flag: vec![0; n],
        }
    }

    #[inline]
    fn offer(&mut self, v: u32, d: Option<[f64; 2]>) {
        let v = v as usize;
        match d {
            Some([l, h]) => {
                self.lo[v] = self.lo[v].min(l);
                self.hi[v] = self.hi[v].min(h);
            }
            None => self.flag[v] = DEFER, // as `defer`
        }
    }

    /// Leaves these vertices to the per-node path.
    #[inline]
    fn defer(&mut self, vs: &[u32]) {
        vs.iter().for_each(|&v| self.flag[v as usize] = DEFER);
    }

    fn merge(mut self, other: Acc) -> Acc {
        for v in 0..self.lo.len() {
            self.lo[v] = self.lo[v].min(other.lo[v]);
            self.hi[v] = self.hi[v].min(other.hi[v]);
            self.flag[v] |= other.flag[v];
        }
        self
    }
}

/// The triangulation as the pass reads it: vertices renumbered in the
/// memory order of their first half-edge (`Triangulation::
/// memory_renumbering`), each half-edge's origin under the new numbers,
/// and the points' f64 values in the new order, so that a face's reads
/// are near the previous face's (by input index they are random). Twins
/// and liveness come from the triangulation itself.
struct Local {
    origin: Vec<u32>,
    xy: Vec<[f64; 2]>,
    /// Whether each point's f64 value is exact (`None`: all are).
    exact: Option<Vec<bool>>,
    order: Vec<u32>,
}

impl Local {
    /// The view and the renumbering's new ids.
    fn of(t: &Triangulation) -> (Local, Vec<u32>) {
        let (d, pts) = (t.dcel(), t.points());
        // GHOST and NONE stay; the renumbering fills in the rest.
        let mut origin: Vec<u32> = (0..3 * d.face_slots()).map(|e| d.origin(e)).collect();
        let r = t.memory_renumbering_with(|e, v| origin[e as usize] = v);
        let local = Local {
            origin,
            xy: r.order.iter().map(|&v| pts.approx(v)).collect(),
            exact: (!pts.all_fast()).then(|| r.order.iter().map(|&v| pts.is_f64(v)).collect()),
            order: r.order,
        };
        (local, r.new_id)
    }

    #[inline]
    fn is_f64(&self, v: u32) -> bool {
        self.exact.as_ref().is_none_or(|x| x[v as usize])
    }
}

/// How many faces ahead the far reads are asked for.
const AHEAD: u32 = 8;

/// The constraints carried by faces `faces` and their edges.
fn accumulate(t: &Triangulation, local: &Local, faces: std::ops::Range<u32>) -> Acc {
    let d = t.dcel();
    let origin = |e: u32| local.origin[e as usize];
    let dest = |e: u32| origin(next(e));
    let xy = |v: u32| local.xy[v as usize];
    let mut acc = Acc::new(t.num_points());
    let all_f64 = local.exact.is_none();
    let end = faces.end;
    for f in faces {
        // The far reads of an edge are its twin's face and the point across
        // it: ask for the twins a few faces ahead, and for the points across
        // a little later, when those twins have arrived.
        let (g, h) = (f + 2 * AHEAD, f + AHEAD);
        if g < end && d.is_live(g) {
            for e in 3 * g..3 * g + 3 {
                if let Some(o) = local.origin.get(prev(d.twin(e)) as usize) {
                    crate::exact::prefetch(o);
                }
            }
        }
        if h < end && d.is_live(h) {
            for e in 3 * h..3 * h + 3 {
                let across = origin(prev(d.twin(e)));
                if across != GHOST {
                    crate::exact::prefetch(&local.xy[across as usize]);
                }
            }
        }
        if !d.is_live(f) {
            continue;
        }
        let vs = [3 * f, 3 * f + 1, 3 * f + 2].map(origin);
        if vs.contains(&GHOST) {
            // Outside hull edge x → y (a slot holds the ghost): x and y are
            // hull nodes, the vertex across x y in the real face has a
            // hull-edge constraint.
            for e in 3 * f..3 * f + 3 {
                let (x, y) = (origin(e), dest(e));
                if x != GHOST && y != GHOST {
                    acc.defer(&[x, y, origin(prev(d.twin(e)))]);
                }
            }
            continue;
        }
        if !all_f64 && !vs.iter().all(|&v| local.is_f64(v)) {
            acc.defer(&vs);
            continue;
        }
        let [pa, pb, pc] = vs.map(xy);
        let y1 = pa; // the face triple's first point
        let mu = extent(pa, &[pb, pc]);
        // The orientation constraints: each vertex left of the opposite edge.
        let m = 2.0 * mu;
        let bounds = Bounds::new(m, m);
        for (v, [p, x, y]) in [
            (vs[0], [pa, pb, pc]),
            (vs[1], [pb, pc, pa]),
            (vs[2], [pc, pa, pb]),
        ] {
            acc.offer(v, bounds.and_then(|b| line(&b, p, x, y)?));
        }
        let face_circle = Triple::of(pa, pb, pc);
        for e in 3 * f..3 * f + 3 {
            let tw = d.twin(e);
            if e > tw {
                continue; // the twin's face carries it
            }
            let dv = origin(prev(tw));
            if dv == GHOST {
                continue; // a hull edge, marked from its ghost face
            }
            let (a, b, c) = (origin(e), dest(e), origin(prev(e)));
            if !all_f64 && !local.is_f64(dv) {
                acc.defer(&[a, b, c, dv]);
                continue;
            }
            let (pa, pb, pc, pd) = (xy(a), xy(b), xy(c), xy(dv));
            debug_assert_eq!(origin(next(tw)), a);
            let m = 2.0 * extent(pa, &[pb, pc, pd]);
            let Some(bounds) = Bounds::new(m, m) else {
                acc.defer(&[a, b, c, dv]);
                continue;
            };
            // D strictly outside the circle of (A, B, C): H > 0 (the
            // radial sign of `Triple`), AB strictly locally Delaunay.
            // The face's triple starts at slot 0, a rotation of (A, B, C):
            // the same circle and orientation, so the same exact H.
            // Its error bound from that triple's own magnitudes: |a_i| ≤ α
            // for a = Y1 - D, |u_i|, |w_i| ≤ μ (tighter than the quadrilateral's).
            let (h, den_d) = face_circle.at(pd);
            let e_h = Bounds::new(extent(y1, &[pd]), mu).map_or(f64::INFINITY, |b| b.h);
            let certain = h > e_h;
            if !certain {
                acc.defer(&[a, b, c, dv]);
                continue;
            }
            let bounds = bounds.with_h(e_h);
            let dist = |den: f64| circle_distance(&bounds, h, den);
            acc.offer(dv, dist(den_d));
            acc.offer(c, dist(Triple::of(pb, pa, pd).den(pc)));
            acc.offer(a, dist(Triple::of(pd, pb, pc).den(pa)));
            acc.offer(b, dist(Triple::of(pc, pa, pd).den(pb)));
        }
    }
    acc
}

/// ρ of every point of `t` as certified f64 bounds (and whether P is on
/// the boundary), stored by the vertex numbering of
/// `Triangulation::memory_renumbering` (`Radii::of` looks one up by input
/// index); `None` for a point that is no vertex. Faces are split into one
/// run per thread of the current rayon pool.
pub fn edge_radii(t: &Triangulation) -> Radii {
    use rayon::prelude::*;
    let (local, new_id) = Local::of(t);
    let slots = t.dcel().face_slots();
    let runs = rayon::current_num_threads().max(1) as u32;
    let step = slots.div_ceil(runs);
    let acc = (0..runs)
        .into_par_iter()
        .map(|r| accumulate(t, &local, r * step..((r + 1) * step).min(slots)))
        .reduce_with(Acc::merge)
        .unwrap_or_else(|| Acc::new(t.num_points()));
    // Finished in place (a fresh array of results would be another 24
    // bytes a point of memory touched for the first time).
    let Acc {
        mut lo,
        mut hi,
        mut flag,
    } = acc;
    lo.par_iter_mut()
        .zip(hi.par_iter_mut())
        .zip(flag.par_iter_mut())
        .enumerate()
        .for_each(|(k, ((lo, hi), flag))| {
            let v = local.order[k];
            let narrow = *hi - *lo <= NARROW * *hi; // false for ∞ - ∞
            let r = if !t.is_vertex(v) {
                None
            } else if *flag == DEFER || !narrow {
                stability_radius_bounds(t, v)
            } else {
                Some(([*lo, *hi], false))
            };
            (*lo, *hi, *flag) = match r {
                Some(([l, h], on)) => (l, h, if on { Radii::ON } else { Radii::OFF }),
                None => (f64::NAN, f64::NAN, Radii::NONE),
            };
        });
    Radii {
        lo,
        hi,
        flag,
        new_id,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::PointSet;
    use crate::mesh::order::SplitMix64;
    use crate::stability::constraints::{constraints, neighbourhood};
    use crate::stability::radius::stability_radius;

    /// The edge pass alone (no per-node path) on uniform points, points far
    /// from the origin and a grid jittered by 2^-25: every node it decides
    /// has an enclosure of the exact ρ; on the first two nearly every one is
    /// narrow (on the grid ρ is about the jitter, and the static bounds give
    /// it to about 2^-12 only: those go to the per-node path).
    #[test]
    fn the_edge_pass_encloses_the_exact_radii() {
        let mut rng = SplitMix64(5);
        let uniform: Vec<[f64; 2]> = (0..300).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
        let far: Vec<[f64; 2]> = uniform
            .iter()
            .map(|p| [1e6 + 1e-3 * p[0], -1e6 + 1e-3 * p[1]])
            .collect();
        let jitter = 1.0 / (1u64 << 30) as f64;
        let grid: Vec<[f64; 2]> = (0..256)
            .map(|k| {
                let (dx, dy) = ((rng.next_f64() - 0.5) * 64.0, (rng.next_f64() - 0.5) * 64.0);
                [
                    (k % 16) as f64 + jitter * dx.round(),
                    (k / 16) as f64 + jitter * dy.round(),
                ]
            })
            .collect();
        for (name, points, share) in [
            ("uniform", uniform, 0.9),
            ("far", far, 0.9),
            ("grid", grid, 0.0),
        ] {
            let t = Triangulation::new(PointSet::from_f64(&points).unwrap()).unwrap();
            let n = t.num_points();
            let (local, new_id) = Local::of(&t);
            let acc = accumulate(&t, &local, 0..t.dcel().face_slots());
            let (mut decided, mut enclosed) = (0, 0);
            for v in 0..n as u32 {
                let nb = neighbourhood(&t, v).unwrap();
                let (exact, on) = stability_radius(&constraints(&t, &nb), &t.points().point(v));
                let [elo, ehi] = exact.to_f64_pair();
                let k = new_id[v as usize] as usize;
                let (lo, hi) = (acc.lo[k], acc.hi[k]);
                if acc.flag[k] == DEFER {
                    continue;
                }
                assert!(!on, "{name} node {v}: on the boundary, yet decided");
                enclosed += 1;
                assert!(
                    lo <= ehi && elo <= hi,
                    "{name} node {v}: [{lo}, {hi}] vs [{elo}, {ehi}]"
                );
                decided += (hi - lo <= NARROW * hi) as usize;
            }
            assert!(
                decided as f64 >= share * n as f64,
                "{name}: {decided} of {n} narrow"
            );
            assert!(enclosed * 2 >= n, "{name}: {enclosed} of {n} enclosed");
        }
    }
}
