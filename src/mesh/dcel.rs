//! Half-edge topology of a triangulated sphere, with no positions at all.
//!
//! Faces are triangles, stored three half-edges each: half-edge `e` lies in
//! face `e / 3`, and its successor around the face is the next slot
//! (`3f, 3f+1, 3f+2, 3f, ...`), so `next`, `prev` and `face` are arithmetic
//! and only `origin` and `twin` are stored, side by side (8 bytes per
//! half-edge).
//!
//! The plane's triangulation is closed into a sphere by one vertex at
//! infinity, [`GHOST`]: every convex-hull edge has a *ghost* face on its
//! outer side (CGAL's "infinite faces"). Every half-edge has a twin, so
//! insertion outside the hull, the hull itself and the Voronoi dual's rays
//! need no special cases in the topology.
//!
//! Operations rewrite faces in place: [`Dcel::flip`], [`Dcel::split_face`],
//! [`Dcel::split_edge`]. Deleted faces go to a free list and are reused.

use super::MeshError;

/// No half-edge / no vertex.
pub const NONE: u32 = u32::MAX;
/// The vertex at infinity.
pub const GHOST: u32 = u32::MAX - 1;

#[inline]
pub fn next(e: u32) -> u32 {
    if e % 3 == 2 {
        e - 2
    } else {
        e + 1
    }
}

#[inline]
pub fn prev(e: u32) -> u32 {
    if e.is_multiple_of(3) {
        e + 2
    } else {
        e - 1
    }
}

#[inline]
pub fn face(e: u32) -> u32 {
    e / 3
}

#[derive(Clone, Debug, Default)]
pub struct Dcel {
    /// Per half-edge [origin, twin], side by side: a walk round a vertex
    /// reads both for each half-edge, so one cache line serves a face.
    he: Vec<[u32; 2]>,
    /// One half-edge leaving each vertex (`NONE` if the vertex is not used).
    out: Vec<u32>,
    ghost_out: u32,
    free: Vec<u32>,
}

impl Dcel {
    /// Topology for `vertices` vertices and room for `faces` faces.
    pub fn with_capacity(vertices: usize, faces: usize) -> Dcel {
        Dcel {
            he: Vec::with_capacity(3 * faces),
            out: vec![NONE; vertices],
            ghost_out: NONE,
            free: Vec::new(),
        }
    }

    #[inline]
    pub fn origin(&self, e: u32) -> u32 {
        self.he[e as usize][0]
    }

    #[inline]
    pub fn dest(&self, e: u32) -> u32 {
        self.he[next(e) as usize][0]
    }

    #[inline]
    pub fn twin(&self, e: u32) -> u32 {
        self.he[e as usize][1]
    }

    /// Number of face slots, including free ones.
    pub fn face_slots(&self) -> u32 {
        (self.he.len() / 3) as u32
    }

    pub fn vertex_slots(&self) -> u32 {
        self.out.len() as u32
    }

    /// Whether face slot `f` holds a face (not on the free list).
    #[inline]
    pub fn is_live(&self, f: u32) -> bool {
        self.he[3 * f as usize][0] != NONE
    }

    #[inline]
    pub fn is_ghost_face(&self, f: u32) -> bool {
        let b = 3 * f as usize;
        self.he[b][0] == GHOST || self.he[b + 1][0] == GHOST || self.he[b + 2][0] == GHOST
    }

    /// The three vertices of face `f`, in counter-clockwise order.
    #[inline]
    pub fn face_vertices(&self, f: u32) -> [u32; 3] {
        let b = 3 * f as usize;
        [self.he[b][0], self.he[b + 1][0], self.he[b + 2][0]]
    }

    /// One half-edge leaving `v`, or `NONE`.
    #[inline]
    pub fn out_edge(&self, v: u32) -> u32 {
        if v == GHOST {
            self.ghost_out
        } else {
            self.out[v as usize]
        }
    }

    /// Makes room for vertex ids below `n`.
    pub fn reserve_vertices(&mut self, n: usize) {
        if self.out.len() < n {
            self.out.resize(n, NONE);
        }
    }

    #[inline]
    fn set_out(&mut self, v: u32, e: u32) {
        if v == GHOST {
            self.ghost_out = e;
        } else {
            self.out[v as usize] = e;
        }
    }

    #[inline]
    fn set(&mut self, e: u32, origin: u32, twin: u32) {
        self.he[e as usize] = [origin, twin];
        if twin != NONE {
            self.he[twin as usize][1] = e;
        }
        self.set_out(origin, e);
    }

    /// A new face (a, b, c) with unset twins; returns its first half-edge
    /// (a→b; then b→c, c→a).
    pub fn add_face(&mut self, a: u32, b: u32, c: u32) -> u32 {
        let e = match self.free.pop() {
            Some(f) => 3 * f,
            None => {
                let e = self.he.len() as u32;
                self.he.extend([[NONE; 2]; 3]);
                e
            }
        };
        self.set(e, a, NONE);
        self.set(e + 1, b, NONE);
        self.set(e + 2, c, NONE);
        e
    }

    /// Removes face `f` (its twins are left dangling; the caller relinks).
    pub fn remove_face(&mut self, f: u32) {
        let b = 3 * f as usize;
        for k in 0..3 {
            self.he[b + k] = [NONE; 2];
        }
        self.free.push(f);
    }

    /// Makes `a` and `b` twins.
    #[inline]
    pub fn link(&mut self, a: u32, b: u32) {
        self.he[a as usize][1] = b;
        self.he[b as usize][1] = a;
    }

    /// Flips the edge of `e`. Before: e = a→b in (a, b, c), its twin b→a in
    /// (b, a, d). After: (c, a, d) in e's face and (d, b, c) in the twin's,
    /// the new diagonal d→c / c→d. Returns the half-edges a→d and d→b, the
    /// edges opposite c in the two new faces.
    pub fn flip(&mut self, e: u32) -> (u32, u32) {
        let t = self.twin(e);
        let (e1, e2, t1, t2) = (next(e), prev(e), next(t), prev(t));
        let (a, b, c, d) = (
            self.origin(e),
            self.origin(t),
            self.origin(e2),
            self.origin(t2),
        );
        let (x1, x2, y1, y2) = (self.twin(e1), self.twin(e2), self.twin(t1), self.twin(t2));
        // Face of e becomes (c, a, d): slots e, e1, e2.
        self.set(e, c, x2);
        self.set(e1, a, y1);
        self.set(e2, d, NONE);
        // Face of t becomes (d, b, c): slots t, t1, t2.
        self.set(t, d, y2);
        self.set(t1, b, x1);
        self.set(t2, c, e2);
        let _ = (a, b);
        (e1, t)
    }

    /// Replaces the star of v (its faces, v not on the hull) by the given
    /// counter-clockwise triangles over v's link, which must tile the star's
    /// polygon: the link edges keep their outer twins, the new diagonals are
    /// paired with each other. v is left with no edge. Returns the new faces.
    pub fn replace_star(&mut self, v: u32, triangles: &[[u32; 3]]) -> Vec<u32> {
        let outs: Vec<u32> = self.outgoing(v).collect();
        // The rim x → y of each face (v, x, y), with its outer twin.
        let mut rim: std::collections::HashMap<(u32, u32), u32> = std::collections::HashMap::new();
        for &e in &outs {
            let xy = next(e);
            rim.insert((self.origin(xy), self.dest(xy)), self.twin(xy));
        }
        for &e in &outs {
            self.remove_face(face(e));
        }
        let mut open: std::collections::HashMap<(u32, u32), u32> = std::collections::HashMap::new();
        let mut faces = Vec::with_capacity(triangles.len());
        for t in triangles {
            let e = self.add_face(t[0], t[1], t[2]);
            faces.push(face(e));
            for k in 0..3 {
                let h = e + k as u32;
                let (x, y) = (t[k], t[(k + 1) % 3]);
                if let Some(&outer) = rim.get(&(x, y)) {
                    self.link(h, outer);
                } else if let Some(other) = open.remove(&(y, x)) {
                    self.link(h, other);
                } else {
                    open.insert((x, y), h);
                }
            }
        }
        self.out[v as usize] = NONE;
        faces
    }

    /// Splits face `f` = (a, b, c) at the new vertex v into (a, b, v),
    /// (b, c, v), (c, a, v). Returns the three half-edges opposite v
    /// (a→b, b→c, c→a).
    pub fn split_face(&mut self, f: u32, v: u32) -> [u32; 3] {
        let (e0, e1, e2) = (3 * f, 3 * f + 1, 3 * f + 2);
        let [a, b, c] = self.face_vertices(f);
        let (x1, x2) = (self.twin(e1), self.twin(e2));
        let g = self.add_face(b, c, v);
        let h = self.add_face(c, a, v);
        // (a, b, v) in f: e0 keeps its twin.
        self.set(e1, b, NONE);
        self.set(e2, v, NONE);
        self.set(g, b, x1);
        self.set(h, c, x2);
        self.link(e1, g + 2); // b→v / v→b
        self.link(g + 1, h + 2); // c→v / v→c
        self.link(h + 1, e2); // a→v / v→a
        self.set_out(a, e0);
        [e0, g, h]
    }

    /// Splits the edge of `e` = a→b, with faces (a, b, c) and (b, a, d), at
    /// the new vertex v into (a, v, c), (v, b, c), (b, v, d), (v, a, d).
    /// Returns the four half-edges opposite v: c→a, b→c, d→b, a→d.
    pub fn split_edge(&mut self, e: u32, v: u32) -> [u32; 4] {
        let t = self.twin(e);
        let (e1, e2, t1, t2) = (next(e), prev(e), next(t), prev(t));
        let (a, b, c, d) = (
            self.origin(e),
            self.origin(t),
            self.origin(e2),
            self.origin(t2),
        );
        let (x1, y1) = (self.twin(e1), self.twin(t1));
        let g = self.add_face(v, b, c);
        let h = self.add_face(v, a, d);
        // (a, v, c) in e's face; (b, v, d) in t's face.
        self.set(e, a, NONE);
        self.set(e1, v, NONE);
        self.set(t, b, NONE);
        self.set(t1, v, NONE);
        self.set(g + 1, b, x1);
        self.set(h + 1, a, y1);
        self.link(e, h); // a→v / v→a
        self.link(t, g); // b→v / v→b
        self.link(e1, g + 2); // v→c / c→v
        self.link(t1, h + 2); // v→d / d→v
        self.set_out(c, e2);
        self.set_out(d, t2);
        [e2, g + 1, t2, h + 1]
    }

    /// Half-edges leaving `v`, counter-clockwise.
    pub fn outgoing(&self, v: u32) -> Outgoing<'_> {
        let start = self.out_edge(v);
        Outgoing {
            dcel: self,
            start,
            current: start,
        }
    }

    /// Renames vertex `from` to `to` (used to keep the smallest index of a
    /// group of duplicate points).
    pub fn rename_vertex(&mut self, from: u32, to: u32) {
        let edges: Vec<u32> = self.outgoing(from).collect();
        for &e in &edges {
            self.he[e as usize][0] = to;
        }
        self.set_out(to, self.out_edge(from));
        self.set_out(from, NONE);
    }

    /// Topology of a triangle list (counter-clockwise triangles over vertices
    /// 0..n) whose boundary is one simple cycle, closed with ghost faces.
    pub fn from_triangles(n: usize, triangles: &[[u32; 3]]) -> Result<Dcel, MeshError> {
        let mut d = Dcel::with_capacity(n, triangles.len() * 2 + 2);
        let mut edges: std::collections::HashMap<(u32, u32), u32> = Default::default();
        for (i, t) in triangles.iter().enumerate() {
            if t.iter().any(|&v| v as usize >= n) || t[0] == t[1] || t[1] == t[2] || t[2] == t[0] {
                return Err(MeshError::BadTriangle { index: i });
            }
            let e = d.add_face(t[0], t[1], t[2]);
            for k in 0..3 {
                if edges
                    .insert((t[k as usize], t[(k as usize + 1) % 3]), e + k)
                    .is_some()
                {
                    return Err(MeshError::EdgeTwice {
                        a: t[k as usize],
                        b: t[(k as usize + 1) % 3],
                    });
                }
            }
        }
        let mut boundary: std::collections::HashMap<u32, u32> = Default::default();
        for (&(a, b), &e) in &edges {
            match edges.get(&(b, a)) {
                Some(&t) => d.he[e as usize][1] = t,
                None => {
                    if boundary.insert(a, e).is_some() {
                        return Err(MeshError::PinchedBoundary { vertex: a });
                    }
                }
            }
        }
        if boundary.is_empty() {
            return Err(MeshError::NoBoundary);
        }
        // Ghost (b, a, ∞) on each boundary edge a→b: slots b→a, a→∞, ∞→b.
        let mut ghost_of: std::collections::HashMap<u32, u32> = Default::default();
        let mut sorted: Vec<(u32, u32)> = boundary.iter().map(|(&a, &e)| (a, e)).collect();
        sorted.sort_unstable();
        for &(a, e) in &sorted {
            let b = d.dest(e);
            let g = d.add_face(b, a, GHOST);
            d.link(g, e);
            ghost_of.insert(a, g);
        }
        for &(a, e) in &sorted {
            let b = d.dest(e);
            let g = ghost_of[&a];
            let h = *ghost_of
                .get(&b)
                .ok_or(MeshError::OpenBoundary { vertex: b })?;
            d.link(g + 2, h + 1); // ∞→b / b→∞
        }
        if d.outgoing(GHOST).count() != sorted.len() {
            return Err(MeshError::SeveralBoundaries);
        }
        d.validate()?;
        Ok(d)
    }

    /// Renames every vertex v to `map[v]` (a permutation of 0..n).
    pub fn relabel_vertices(&mut self, map: &[u32]) {
        for [o, _] in &mut self.he {
            if *o != GHOST && *o != NONE {
                *o = map[*o as usize];
            }
        }
        self.relabel_out(map);
    }

    /// Sets the origin of half-edge `e` (a relabelling done half-edge by
    /// half-edge; `relabel_out` then moves the per-vertex entries).
    pub fn set_origin(&mut self, e: u32, v: u32) {
        self.he[e as usize][0] = v;
    }

    /// The per-vertex half-edges moved to the new labels (`map[old]`), the
    /// half-edges' origins left as they are.
    pub fn relabel_out(&mut self, map: &[u32]) {
        let mut out = vec![NONE; self.out.len()];
        for (v, &e) in self.out.iter().enumerate() {
            out[map[v] as usize] = e;
        }
        self.out = out;
    }

    /// Checks the structural invariants; returns a description of the first
    /// violation. Used by tests and by the DCEL reader.
    pub fn validate(&self) -> Result<(), MeshError> {
        for e in 0..self.he.len() as u32 {
            if !self.is_live(face(e)) {
                continue;
            }
            let t = self.twin(e);
            if t == NONE || t as usize >= self.he.len() {
                return Err(MeshError::NoTwin { half_edge: e });
            }
            if self.twin(t) != e {
                return Err(MeshError::TwinOfTwin { half_edge: e });
            }
            if self.origin(t) != self.dest(e) || self.dest(t) != self.origin(e) {
                return Err(MeshError::TwinEnds { half_edge: e });
            }
        }
        for v in 0..self.out.len() as u32 {
            let e = self.out[v as usize];
            if e != NONE && self.origin(e) != v {
                return Err(MeshError::OutEdge { vertex: v });
            }
        }
        Ok(())
    }
}

pub struct Outgoing<'a> {
    dcel: &'a Dcel,
    start: u32,
    current: u32,
}

impl Iterator for Outgoing<'_> {
    type Item = u32;
    fn next(&mut self) -> Option<u32> {
        if self.current == NONE {
            return None;
        }
        let e = self.current;
        // e = v→x in (v, x, y); prev(e) = y→v; its twin v→y is the next
        // outgoing half-edge counter-clockwise.
        let n = self.dcel.twin(prev(e));
        self.current = if n == self.start { NONE } else { n };
        Some(e)
    }
}
