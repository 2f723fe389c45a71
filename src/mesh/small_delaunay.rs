//! The Delaunay triangulation of a small set of doubles (the few hundred
//! boundary samples of one free region), exact and lean: triangles as
//! vertex and neighbour triples in two flat arrays, ghost triangles around
//! the hull, Shewchuk's adaptive predicates (`robust`) on the doubles
//! themselves, which are exact for coordinates in the `Fast` range.
//!
//! It handles general position only and says so: a point on an edge or on
//! a vertex of the triangulation so far, or three first points on a line,
//! gives `None`, and the caller takes `Triangulation::in_given_order`,
//! which handles everything. A cocircular quadruple is no degeneracy here:
//! an edge is flipped only when the fourth point is strictly inside, so
//! the result is a Delaunay triangulation (one of several, with the same
//! circumcentres).
//!
//! The algorithm is the one of `delaunay.rs` on a triangle-based layout:
//! locate by a visibility walk (it terminates in a Delaunay triangulation,
//! Edelsbrunner), split the triangle (a ghost one when the point is
//! outside the hull), then Lawson's flips of the edges opposite the new
//! point. A ghost triangle (a, b, G) stands for the outside of the hull
//! edge a → b; a point conflicts with it when strictly left of a → b
//! (orient(a, b, q) > 0), with a real triangle when strictly inside its
//! circumcircle (incircle > 0).

use crate::geom::point::fast_coordinate;
use robust::Coord;

/// The ghost vertex ("at infinity", beyond every hull edge).
const GHOST: u32 = u32::MAX;

/// The real triangles, counter-clockwise, of the Delaunay triangulation of
/// `points` inserted in their order, point k located by a walk from
/// `near[k]` (an earlier point; anything else: from the last triangle
/// made). `None` on a degeneracy (see the module) or a coordinate outside
/// the range where the predicates are exact.
pub fn small_delaunay(points: &[[f64; 2]], near: &[u32]) -> Option<Vec<[u32; 3]>> {
    if points.len() < 3 || !points.iter().flatten().all(|&c| fast_coordinate(c)) {
        return None;
    }
    let mut m = Mesh::start(points)?;
    for q in 3..points.len() as u32 {
        let from = near.get(q as usize).copied().filter(|&w| w < q);
        let start = from.map_or(m.last, |w| m.at[w as usize]);
        let t = m.locate(q, start)?;
        m.insert(q, t);
    }
    Some(
        m.v.iter()
            .filter(|t| !t.contains(&GHOST))
            .copied()
            .collect(),
    )
}

struct Mesh<'a> {
    p: &'a [[f64; 2]],
    /// Triangle vertices, counter-clockwise (a ghost has GHOST in one slot).
    v: Vec<[u32; 3]>,
    /// n[t][i]: the triangle across the edge opposite v[t][i].
    n: Vec<[u32; 3]>,
    /// A triangle (possibly a ghost) with each inserted point.
    at: Vec<u32>,
    /// The last triangle made.
    last: u32,
    stack: Vec<u32>,
}

impl<'a> Mesh<'a> {
    /// The triangle of the first three points and its three ghosts.
    fn start(p: &'a [[f64; 2]]) -> Option<Mesh<'a>> {
        let (a, mut b, mut c) = (0u32, 1u32, 2u32);
        let mut m = Mesh {
            p,
            v: Vec::with_capacity(2 * p.len()),
            n: Vec::with_capacity(2 * p.len()),
            at: vec![0; p.len()],
            last: 0,
            stack: Vec::with_capacity(16),
        };
        match m.orient(a, b, c) {
            0 => return None,
            o if o < 0 => std::mem::swap(&mut b, &mut c),
            _ => {}
        }
        // Triangle 0 = (a, b, c); ghost k + 1 lies across the edge opposite
        // slot k: (c, b, G), (a, c, G), (b, a, G).
        m.v.extend([[a, b, c], [c, b, GHOST], [a, c, GHOST], [b, a, GHOST]]);
        // Ghost (x, y, G): slot 2 faces triangle 0; slot 0 (edge y → G) the
        // ghost whose hull edge starts at y, slot 1 (G → x) the one ending at x.
        m.n.extend([[1, 2, 3], [3, 2, 0], [1, 3, 0], [2, 1, 0]]);
        Some(m)
    }

    #[inline]
    fn coord(&self, i: u32) -> Coord<f64> {
        let [x, y] = self.p[i as usize];
        Coord { x, y }
    }

    /// The sign of orient2d: > 0 when (a, b, c) turns counter-clockwise.
    #[inline]
    fn orient(&self, a: u32, b: u32, c: u32) -> i8 {
        sign(robust::orient2d(
            self.coord(a),
            self.coord(b),
            self.coord(c),
        ))
    }

    /// Whether q conflicts with triangle t (see the module).
    #[inline]
    fn conflicts(&self, t: u32, q: u32) -> bool {
        let [a, b, c] = self.v[t as usize];
        if a == GHOST {
            self.orient(b, c, q) > 0
        } else if b == GHOST {
            self.orient(c, a, q) > 0
        } else if c == GHOST {
            self.orient(a, b, q) > 0
        } else {
            let d = robust::incircle(self.coord(a), self.coord(b), self.coord(c), self.coord(q));
            sign(d) > 0
        }
    }

    /// The triangle holding q strictly inside (a ghost when q is strictly
    /// outside the hull), by a visibility walk from `start`; `None` when q
    /// is on an edge or a vertex (or the walk runs too long: it cannot).
    fn locate(&self, q: u32, start: u32) -> Option<u32> {
        let mut t = start;
        if let Some(k) = self.v[t as usize].iter().position(|&x| x == GHOST) {
            t = self.n[t as usize][k]; // the real triangle across the hull edge
        }
        'walk: for _ in 0..4 * self.p.len() + 16 {
            let [a, b, c] = self.v[t as usize];
            let mut on_edge = false;
            for (k, (x, y)) in [(b, c), (c, a), (a, b)].into_iter().enumerate() {
                match self.orient(x, y, q) {
                    o if o < 0 => {
                        t = self.n[t as usize][k];
                        if self.v[t as usize].contains(&GHOST) {
                            return Some(t);
                        }
                        continue 'walk;
                    }
                    0 => on_edge = true,
                    _ => {}
                }
            }
            return (!on_edge).then_some(t);
        }
        None
    }

    /// Splits t = (x, y, z) at q into (x, y, q), (y, z, q), (z, x, q) and
    /// flips until Delaunay.
    fn insert(&mut self, q: u32, t: u32) {
        let [x, y, z] = self.v[t as usize];
        let [nx, ny, nz] = self.n[t as usize];
        let (t1, t2) = (self.v.len() as u32, self.v.len() as u32 + 1);
        // (x, y, q): across y–q is t1, across q–x is t2, across x–y the old nz.
        self.v[t as usize] = [x, y, q];
        self.n[t as usize] = [t1, t2, nz];
        // (y, z, q): across z–q t2, across q–y t, across y–z the old nx.
        self.v.push([y, z, q]);
        self.n.push([t2, t, nx]);
        // (z, x, q): across x–q t, across q–z t1, across z–x the old ny.
        self.v.push([z, x, q]);
        self.n.push([t, t1, ny]);
        self.repoint(nx, t, t1);
        self.repoint(ny, t, t2);
        for (w, s) in [(x, t), (y, t1), (z, t2), (q, t)] {
            self.mark(w, s);
        }
        self.last = t;
        let mut stack = std::mem::take(&mut self.stack);
        stack.clear();
        stack.extend([t, t1, t2]);
        while let Some(s) = stack.pop() {
            if let Some(u) = self.flip_if_illegal(s, q) {
                stack.push(s);
                stack.push(u);
            }
        }
        self.stack = stack;
    }

    /// In s = (q, a, b) (some rotation) with u = (d, b, a) across a–b: when
    /// q conflicts with u, flips a–b to q–d, making s = (q, a, d) and
    /// u = (q, d, b); returns u.
    fn flip_if_illegal(&mut self, s: u32, q: u32) -> Option<u32> {
        let vs = self.v[s as usize];
        let k = vs.iter().position(|&x| x == q)?;
        let u = self.n[s as usize][k];
        if !self.conflicts(u, q) {
            return None;
        }
        let (a, b) = (vs[(k + 1) % 3], vs[(k + 2) % 3]);
        let j = self.n[u as usize].iter().position(|&x| x == s)?;
        let d = self.v[u as usize][j];
        let (s_bq, s_qa) = (
            self.n[s as usize][(k + 1) % 3],
            self.n[s as usize][(k + 2) % 3],
        );
        let (u_ad, u_db) = (
            self.n[u as usize][(j + 1) % 3],
            self.n[u as usize][(j + 2) % 3],
        );
        self.v[s as usize] = [q, a, d];
        self.n[s as usize] = [u_ad, u, s_qa];
        self.v[u as usize] = [q, d, b];
        self.n[u as usize] = [u_db, s_bq, s];
        self.repoint(u_ad, u, s);
        self.repoint(s_bq, s, u);
        for (w, t) in [(q, s), (a, s), (d, s), (b, u)] {
            self.mark(w, t);
        }
        Some(u)
    }

    /// In triangle t, the neighbour `old` becomes `new`.
    #[inline]
    fn repoint(&mut self, t: u32, old: u32, new: u32) {
        if let Some(x) = self.n[t as usize].iter_mut().find(|x| **x == old) {
            *x = new;
        }
    }

    #[inline]
    fn mark(&mut self, w: u32, t: u32) {
        if w != GHOST {
            self.at[w as usize] = t;
        }
    }
}

#[inline]
fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_and_its_centre() {
        let p = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0]];
        // The centre is on no edge of the first triangles only after the
        // square's diagonal exists: (0,0),(2,0),(2,2) then (0,2) then (1,1)
        // lies on the diagonal: a degeneracy, reported.
        assert_eq!(small_delaunay(&p, &[]), None);
        let p = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.1]];
        let mut t: Vec<[u32; 3]> = small_delaunay(&p, &[])
            .expect("general position")
            .into_iter()
            .map(canonical)
            .collect();
        t.sort();
        assert_eq!(t, vec![[0, 1, 4], [0, 4, 3], [1, 2, 4], [2, 3, 4]]);
    }

    #[test]
    fn collinear_start_and_duplicates_are_declined() {
        assert_eq!(
            small_delaunay(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [0.0, 1.0]], &[]),
            None
        );
        let p = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 0.0]];
        assert_eq!(small_delaunay(&p, &[]), None);
        assert_eq!(
            small_delaunay(&[[0.0, 0.0], [1e-300, 0.0], [0.0, 1.0]], &[]),
            None
        );
    }

    fn canonical(t: [u32; 3]) -> [u32; 3] {
        let k = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
        [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
    }
}
