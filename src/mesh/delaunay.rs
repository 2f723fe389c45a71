//! Incremental Delaunay triangulation: points inserted in BRIO-Hilbert
//! order, located by a remembering stochastic visibility walk, inserted by
//! splitting their face (or edge), then made Delaunay by Lawson flips.
//!
//! Geometry enters only through `PointSet::orient` and
//! `PointSet::incircle`, which are exact; topology only through `Dcel`.
//! Ghost faces (the hull edge seen from infinity) are handled by one rule:
//! a point q is in conflict with the ghost face (a, b, ∞) iff q lies
//! strictly left of a→b, i.e. outside the hull edge b→a (the ghost's
//! "circumcircle" is that open half-plane). With it, Lawson's flips extend
//! the convex hull too. Ties (cocircular points) never flip, so every run
//! gives the same triangulation.

use super::dcel::{face, prev, Dcel, GHOST, NONE};
use super::order::{brio_hilbert, SplitMix64};
use super::MeshError;
use crate::exact::Sign;
use crate::geom::{Point, PointSet};
use std::fmt;

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TriangulationError {
    /// Fewer than three distinct points.
    TooFewPoints { distinct: usize },
    /// Every point on one line: there is no triangle.
    AllCollinear,
}

impl fmt::Display for TriangulationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TriangulationError::TooFewPoints { distinct } => {
                write!(f, "need at least 3 distinct points, got {distinct}")
            }
            TriangulationError::AllCollinear => {
                write!(f, "all points are collinear: no triangulation exists")
            }
        }
    }
}

impl std::error::Error for TriangulationError {}

/// Why a node index names no vertex ([`Triangulation::vertex_named`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NodeError {
    /// `node` is not below the number of points.
    OutOfRange { node: u64, points: usize },
    /// `node` repeats point `kept` and was merged into it.
    Duplicate { node: u64, kept: u32 },
}

impl fmt::Display for NodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NodeError::OutOfRange { node, points } => write!(
                f,
                "node {node} does not exist: the input has {points} points (indices 0 to {})",
                points.saturating_sub(1)
            ),
            NodeError::Duplicate { node, kept } => {
                write!(
                    f,
                    "node {node} is a duplicate of point {kept}; use node {kept}"
                )
            }
        }
    }
}

impl std::error::Error for NodeError {}

/// Where a point is with respect to the triangulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// Strictly inside a real face, or in conflict with a ghost face.
    Face(u32),
    /// In the relative interior of the edge of this half-edge.
    Edge(u32),
    /// Equal to an existing vertex.
    Vertex(u32),
}

/// A renumbering of a triangulation's points (`in_memory_order`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Renumbering {
    /// New id → old id.
    pub order: Vec<u32>,
    /// Old id → new id.
    pub new_id: Vec<u32>,
}

/// A Delaunay triangulation of a point set. Vertex ids are point indices.
#[derive(Clone, Debug)]
pub struct Triangulation {
    points: PointSet,
    dcel: Dcel,
    /// (kept, dropped) pairs, kept being the smallest index of its group.
    duplicates: Vec<(u32, u32)>,
    hint: u32,
    rng: SplitMix64,
    flip_stack: Vec<u32>,
    /// Constrained edges as (min, max) vertex pairs: never flipped
    /// (`cdt`); empty for a plain Delaunay triangulation.
    constrained: cdt::ConstrainedEdges,
    /// Per face slot: in the meshing domain (`cdt::track_domain`); empty
    /// when not tracked. Kept through insertions: new faces inherit the
    /// flag of the face they were split from (flips never cross a
    /// constrained edge, so both faces of a flip share their flag).
    inside: Vec<bool>,
}

mod cdt;
pub use cdt::{EdgeSet, IdBuild, Relocated};

impl Triangulation {
    /// The Delaunay triangulation of `points`; duplicates are merged into
    /// the smallest index of each group.
    pub fn new(points: PointSet) -> Result<Triangulation, TriangulationError> {
        let order = brio_hilbert(points.approx_all(), 0);
        Triangulation::build(points, Some(order), &[])
    }

    /// The Delaunay triangulation with the points inserted in their given
    /// order, point k located by a walk from point `near[k]` (an earlier
    /// one; `u32::MAX`: from the last one touched), for small sets whose
    /// structure gives a better order than a space-filling curve (samples
    /// along a curve).
    pub fn in_given_order(
        points: PointSet,
        near: &[u32],
    ) -> Result<Triangulation, TriangulationError> {
        Triangulation::build(points, None, near)
    }

    /// Inserts the points in `order` (`None`: as given, the k-th from a
    /// face at `near[k]` when given).
    fn build(
        points: PointSet,
        order: Option<Vec<u32>>,
        near: &[u32],
    ) -> Result<Triangulation, TriangulationError> {
        let n = points.len();
        // With an order: build on a copy of the points stored in insertion
        // order, so that consecutive insertions touch neighbouring memory
        // (random access into the input order costs a third of the time at
        // 1e6 points); then relabel the vertices back to input indices.
        let (local, original) = match &order {
            Some(o) => (points.permuted(o), Some(points)),
            None => (points, None),
        };
        let mut t = Triangulation {
            dcel: Dcel::with_capacity(n, 2 * n.max(2)),
            points: local,
            duplicates: Vec::new(),
            hint: 0,
            rng: SplitMix64(0x5ad2),
            flip_stack: Vec::with_capacity(64),
            constrained: Default::default(),
            inside: Vec::new(),
        };
        let first = t.seed_triangle(n as u32)?;
        for v in 0..n as u32 {
            if !first.contains(&v) {
                if let Some(&w) = near.get(v as usize).filter(|&&w| w != u32::MAX) {
                    let e = t.dcel.out_edge(w);
                    if e != NONE && t.dcel.is_live(face(e)) {
                        t.hint = face(e);
                    }
                }
                t.insert_vertex(v);
            }
        }
        if let (Some(order), Some(points)) = (order, original) {
            t.dcel.relabel_vertices(&order);
            for pair in &mut t.duplicates {
                *pair = (order[pair.0 as usize], order[pair.1 as usize]);
            }
            t.points = points;
        }
        t.settle_duplicates();
        Ok(t)
    }

    /// A triangulation given by its triangles (counter-clockwise, over the
    /// point indices), checked exactly: positively oriented faces, one
    /// boundary cycle, convex hull. It need not be Delaunay
    /// ([`Triangulation::check_delaunay`] tells).
    pub fn from_triangles(
        points: PointSet,
        triangles: &[[u32; 3]],
    ) -> Result<Triangulation, MeshError> {
        let dcel = Dcel::from_triangles(points.len(), triangles)?;
        let t = Triangulation {
            dcel,
            points,
            duplicates: Vec::new(),
            hint: 0,
            rng: SplitMix64(0x5ad2),
            flip_stack: Vec::new(),
            constrained: Default::default(),
            inside: Vec::new(),
        };
        for tri in triangles {
            if t.points.orient(tri[0], tri[1], tri[2]) != Sign::Positive {
                return Err(MeshError::ClockwiseTriangle { triangle: *tri });
            }
        }
        for e in t.dcel.outgoing(GHOST) {
            // Ghost (∞, x, y) and the next ghost around ∞: a reflex hull turn
            // puts the far vertex in conflict with the ghost.
            let f = face(e);
            let far = t.dcel.origin(prev(t.dcel.twin(prev(e))));
            if far != GHOST && t.in_conflict(f, far) {
                return Err(MeshError::NotConvex);
            }
        }
        Ok(t)
    }

    /// The same connectivity with point v moved to q. Still the Delaunay
    /// triangulation exactly when q is in v's free region (the caller's
    /// certificate; `check_delaunay` re-verifies it).
    pub fn with_moved_point(
        &self,
        v: u32,
        q: Point,
    ) -> Result<Triangulation, crate::geom::PointError> {
        let mut t = self.clone();
        t.move_point(v, q)?;
        Ok(t)
    }

    /// Moves vertex v to q in place, keeping the connectivity: the caller
    /// certifies that q is in v's free region (then the triangulation stays
    /// the (constrained) Delaunay triangulation; `check_delaunay` tells).
    /// The input points merged into v (its duplicates) are the same vertex
    /// and move with it.
    pub fn move_point(&mut self, v: u32, q: Point) -> Result<(), crate::geom::PointError> {
        let copies: Vec<u32> = self.copies_of(v).collect();
        for d in copies {
            self.points.set(d, q.clone())?;
        }
        self.points.set(v, q)
    }

    /// The Delaunay triangulation of the points with vertex v moved to q
    /// (anywhere), made from this one: v removed (`remove_free_vertex`),
    /// moved, and inserted again (exact), work around v's old and new
    /// positions instead of a new triangulation. Where cocircular points
    /// leave a choice it may pick another Delaunay triangulation than a new
    /// run would. `None` (nothing reused) for a triangulation with
    /// segments, a v that is not a free vertex (on the hull, or a
    /// duplicate) or has duplicates, and a q on another point.
    pub fn with_vertex_moved(&self, v: u32, q: Point) -> Option<Triangulation> {
        if !self.constrained.is_empty() || self.copies_of(v).next().is_some() {
            return None;
        }
        let mut t = self.clone();
        let near = *t.neighbours(v).first()?;
        if !t.remove_free_vertex(v) {
            return None;
        }
        t.points.set(v, q).ok()?;
        // The walk starts next to v's old place: a drag moves it a little.
        let start = t.faces_around(near).first().copied()?;
        match t.insert_point_near(v, start) {
            Location::Vertex(_) => None,
            _ => Some(t),
        }
    }

    /// Sets point v's coordinates to the f64 point q without touching the
    /// connectivity: for trying a position (orientations, bounds) and
    /// putting the old one back. The caller restores validity.
    pub(crate) fn set_point_f64(
        &mut self,
        v: u32,
        q: [f64; 2],
    ) -> Result<(), crate::geom::PointError> {
        self.points.set_f64(v, q[0], q[1])
    }

    /// The input points with vertex v moved to q, together with its
    /// duplicates: the point set whose Delaunay triangulation a relocation
    /// of v must keep. (Moving v alone would leave a copy behind at v's old
    /// position, a new vertex.)
    pub fn moved_input(&self, v: u32, q: &Point) -> Vec<Point> {
        let mut out: Vec<Point> = (0..self.num_points() as u32)
            .map(|i| self.points.point(i))
            .collect();
        for d in self.copies_of(v).chain([v]) {
            out[d as usize] = q.clone();
        }
        out
    }

    /// The dropped duplicates of vertex v.
    fn copies_of(&self, v: u32) -> impl Iterator<Item = u32> + '_ {
        self.duplicates
            .iter()
            .filter(move |d| d.0 == v)
            .map(|d| d.1)
    }

    pub fn points(&self) -> &PointSet {
        &self.points
    }

    pub fn dcel(&self) -> &Dcel {
        &self.dcel
    }

    /// Number of input points (vertex ids are 0..n).
    pub fn num_points(&self) -> usize {
        self.points.len()
    }

    /// Duplicate points as (kept, dropped), sorted by dropped.
    pub fn duplicates(&self) -> &[(u32, u32)] {
        &self.duplicates
    }

    /// The vertices in the memory order of their outgoing half-edges: the
    /// insertion order (BRIO-Hilbert), so that a walk over the vertices in
    /// this order touches neighbouring stars one after the other.
    pub fn vertices_by_locality(&self) -> Vec<u32> {
        let mut v: Vec<(u32, u32)> = (0..self.points.len() as u32)
            .filter_map(|i| {
                let e = self.dcel.out_edge(i);
                (e != NONE).then_some((e, i))
            })
            .collect();
        v.sort_unstable();
        v.into_iter().map(|(_, i)| i).collect()
    }

    /// The vertices renumbered in the memory order of their first
    /// half-edge, points that are no vertex last (`in_memory_order`),
    /// telling `renamed` each half-edge with a real origin and that
    /// origin's new number, in half-edge order (the same pass: a
    /// relabelled copy of the origins for free).
    pub fn memory_renumbering_with(&self, mut renamed: impl FnMut(u32, u32)) -> Renumbering {
        let n = self.points.len();
        let mut new_id = vec![NONE; n];
        let mut order: Vec<u32> = Vec::with_capacity(n);
        for e in 0..3 * self.dcel.face_slots() {
            let v = self.dcel.origin(e);
            if v == GHOST || v == NONE {
                continue;
            }
            if new_id[v as usize] == NONE {
                new_id[v as usize] = order.len() as u32;
                order.push(v);
            }
            renamed(e, new_id[v as usize]);
        }
        for v in 0..n as u32 {
            if new_id[v as usize] == NONE {
                new_id[v as usize] = order.len() as u32;
                order.push(v);
            }
        }
        Renumbering { order, new_id }
    }

    /// A copy with the vertices renumbered in the memory order of their
    /// first half-edge (the insertion order: neighbouring stars next to
    /// each other), the points stored in that order, and the renumbering;
    /// points that are no vertex (dropped duplicates) come last, their
    /// pairs renamed (the kept one need not have the smaller new index).
    /// For sweeps over every vertex that read their neighbours'
    /// coordinates: by input index those reads are random.
    pub fn in_memory_order(&self) -> (Triangulation, Renumbering) {
        // The copy's origins are written in the renumbering's own pass
        // (which reads each new number anyway), not in a second pass of
        // random reads of the map.
        let mut dcel = self.dcel.clone();
        let Renumbering { order, new_id } =
            self.memory_renumbering_with(|e, v| dcel.set_origin(e, v));
        dcel.relabel_out(&new_id);
        let key = |a: u32, b: u32| cdt::key(new_id[a as usize], new_id[b as usize]);
        let t = Triangulation {
            points: self.points.permuted(&order),
            dcel,
            duplicates: self
                .duplicates
                .iter()
                .map(|&(k, d)| (new_id[k as usize], new_id[d as usize]))
                .collect(),
            hint: 0,
            rng: SplitMix64(0x5ad2),
            flip_stack: Vec::new(),
            constrained: self.constrained.iter().map(|&(a, b)| key(a, b)).collect(),
            inside: self.inside.clone(),
        };
        (t, Renumbering { order, new_id })
    }

    /// Whether point v is a vertex of the mesh (false for dropped duplicates).
    pub fn is_vertex(&self, v: u32) -> bool {
        (v as usize) < self.points.len() && self.dcel.out_edge(v) != NONE
    }

    /// The first triangle: the first two distinct points of the order and the
    /// first point not collinear with them.
    fn seed_triangle(&mut self, n: u32) -> Result<[u32; 3], TriangulationError> {
        let pts = &self.points;
        if n == 0 {
            return Err(TriangulationError::TooFewPoints { distinct: 0 });
        }
        let a = 0;
        let Some(b) = (1..n).find(|&v| !pts.same(a, v)) else {
            return Err(TriangulationError::TooFewPoints { distinct: 1 });
        };
        let Some(c) = (b + 1..n).find(|&v| pts.orient(a, b, v) != Sign::Zero) else {
            let distinct = count_distinct(pts, n);
            return Err(if distinct < 3 {
                TriangulationError::TooFewPoints { distinct }
            } else {
                TriangulationError::AllCollinear
            });
        };
        let (a, b) = if pts.orient(a, b, c) == Sign::Positive {
            (a, b)
        } else {
            (b, a)
        };
        let d = &mut self.dcel;
        let f = d.add_face(a, b, c);
        let g0 = d.add_face(b, a, GHOST);
        let g1 = d.add_face(c, b, GHOST);
        let g2 = d.add_face(a, c, GHOST);
        d.link(f, g0);
        d.link(f + 1, g1);
        d.link(f + 2, g2);
        d.link(g0 + 1, g2 + 2); // a→∞ / ∞→a
        d.link(g1 + 1, g0 + 2); // b→∞ / ∞→b
        d.link(g2 + 1, g1 + 2); // c→∞ / ∞→c
        self.hint = face(f);
        Ok([a, b, c])
    }

    /// Inserts point `v` (already in the point set) and restores the
    /// Delaunay property. Returns the location it was found at.
    pub fn insert_vertex(&mut self, v: u32) -> Location {
        let loc = self.locate(v);
        match loc {
            Location::Vertex(u) => self.duplicates.push((u, v)),
            Location::Face(f) => {
                let opposite = self.dcel.split_face(f, v);
                self.inherit(f, &[face(opposite[1]), face(opposite[2])]);
                self.legalize(v, &opposite);
            }
            Location::Edge(e) => {
                // A constrained edge split by v stays constrained in its halves.
                let (a, b) = (self.dcel.origin(e), self.dcel.dest(e));
                let held = !self.constrained.is_empty() && self.constrained.remove(&cdt::key(a, b));
                let (fe, ft) = (face(e), face(self.dcel.twin(e)));
                let opposite = self.dcel.split_edge(e, v);
                self.inherit(fe, &[face(opposite[1])]);
                self.inherit(ft, &[face(opposite[3])]);
                if held {
                    self.constrained.insert(cdt::key(a, v));
                    self.constrained.insert(cdt::key(v, b));
                }
                self.legalize(v, &opposite);
            }
        }
        loc
    }

    /// Locates point `v` by a visibility walk from the last face touched.
    /// Each step crosses an edge that has v strictly on its far side, the
    /// first such edge in an order that starts at a random edge (the
    /// stochastic walk of Devillers, Pion and Teillaud, which terminates).
    pub fn locate(&mut self, v: u32) -> Location {
        let d = &self.dcel;
        let mut f = self.hint;
        if !d.is_live(f) {
            f = (0..d.face_slots()).find(|&g| d.is_live(g)).unwrap_or(0);
        }
        if d.is_ghost_face(f) {
            let e = (0..3)
                .map(|k| 3 * f + k)
                .find(|&e| d.origin(e) != GHOST && d.dest(e) != GHOST);
            f = face(d.twin(e.unwrap_or(3 * f)));
        }
        let mut came = NONE;
        'walk: loop {
            let start = (self.rng.next_u64() % 3) as u32;
            let mut signs = [Sign::Positive; 3];
            for k in 0..3 {
                let slot = (start + k) % 3;
                let e = 3 * f + slot;
                if e == came {
                    continue;
                }
                let s = self.points.orient(d.origin(e), d.dest(e), v);
                if s == Sign::Negative {
                    let t = d.twin(e);
                    f = face(t);
                    came = t;
                    if d.is_ghost_face(f) {
                        self.hint = f;
                        return Location::Face(f);
                    }
                    continue 'walk;
                }
                signs[slot as usize] = s;
            }
            self.hint = f;
            // No edge has v strictly outside: v is in the closed face.
            let z = |k: u32| signs[k as usize] == Sign::Zero;
            return match (z(0), z(1), z(2)) {
                (false, false, false) => Location::Face(f),
                (true, false, false) => Location::Edge(3 * f),
                (false, true, false) => Location::Edge(3 * f + 1),
                (false, false, true) => Location::Edge(3 * f + 2),
                // Edges k and k+1 (mod 3) meet at the origin of edge k+1.
                (true, true, false) => Location::Vertex(d.origin(3 * f + 1)),
                (false, true, true) => Location::Vertex(d.origin(3 * f + 2)),
                (true, false, true) => Location::Vertex(d.origin(3 * f)),
                (true, true, true) => unreachable!("a live real face is not degenerate"),
            };
        }
    }

    /// Whether v is in conflict with face f: strictly inside its circumcircle
    /// (real face), strictly outside its hull edge (ghost face).
    #[inline]
    fn in_conflict(&self, f: u32, v: u32) -> bool {
        let [a, b, c] = self.dcel.face_vertices(f);
        if a == GHOST {
            self.points.orient(b, c, v) == Sign::Positive
        } else if b == GHOST {
            self.points.orient(c, a, v) == Sign::Positive
        } else if c == GHOST {
            self.points.orient(a, b, v) == Sign::Positive
        } else {
            self.points.incircle(a, b, c, v) == Sign::Positive
        }
    }

    /// New faces take the domain flag of the face they came from.
    fn inherit(&mut self, from: u32, new: &[u32]) {
        if self.inside.is_empty() {
            return;
        }
        let n = self.dcel.face_slots() as usize;
        if self.inside.len() < n {
            self.inside.resize(n, false);
        }
        let flag = self.inside[from as usize];
        for &f in new {
            self.inside[f as usize] = flag;
        }
    }

    /// Lawson's flips from the edges opposite the new vertex v.
    fn legalize(&mut self, v: u32, opposite: &[u32]) {
        let mut stack = std::mem::take(&mut self.flip_stack);
        stack.clear();
        stack.extend_from_slice(opposite);
        while let Some(e) = stack.pop() {
            let t = self.dcel.twin(e);
            if !self.constrained.is_empty() && self.is_constrained(e) {
                continue;
            }
            if self.in_conflict(face(t), v) {
                let (x, y) = self.dcel.flip(e);
                stack.push(x);
                stack.push(y);
            }
        }
        self.hint = face(self.dcel.out_edge(v));
        self.flip_stack = stack;
    }

    /// Makes every duplicate group keep its smallest index.
    fn settle_duplicates(&mut self) {
        if self.duplicates.is_empty() {
            return;
        }
        // Each dropped point was found equal to a mesh vertex `kept`.
        let mut groups: std::collections::BTreeMap<u32, Vec<u32>> = Default::default();
        for &(kept, dropped) in &self.duplicates {
            groups.entry(kept).or_default().push(dropped);
        }
        let mut pairs = Vec::with_capacity(self.duplicates.len());
        for (kept, dropped) in groups {
            let smallest = dropped.iter().copied().min().unwrap_or(kept).min(kept);
            if smallest != kept {
                self.dcel.rename_vertex(kept, smallest);
            }
            pairs.extend(
                dropped
                    .into_iter()
                    .chain([kept])
                    .filter(|&x| x != smallest)
                    .map(|x| (smallest, x)),
            );
        }
        pairs.sort_by_key(|p| p.1);
        self.duplicates = pairs;
    }

    /// The vertex a user's node index names, or why it names none: out of
    /// range, or a duplicate merged into another point.
    pub fn vertex_named(&self, node: u64) -> Result<u32, NodeError> {
        let n = self.num_points();
        if node >= n as u64 {
            return Err(NodeError::OutOfRange { node, points: n });
        }
        let v = node as u32;
        if !self.is_vertex(v) {
            let kept = self
                .duplicates()
                .iter()
                .find(|d| d.1 == v)
                .map_or(v, |d| d.0);
            return Err(NodeError::Duplicate { node, kept });
        }
        Ok(v)
    }

    /// The real triangles, counter-clockwise, as point indices, in storage order.
    pub fn triangles(&self) -> impl Iterator<Item = [u32; 3]> + '_ {
        let d = &self.dcel;
        (0..d.face_slots())
            .filter(move |&f| d.is_live(f) && !d.is_ghost_face(f))
            .map(move |f| d.face_vertices(f))
    }

    /// Triangles rotated to start at their smallest index, then sorted: a
    /// canonical form for comparisons.
    pub fn canonical_triangles(&self) -> Vec<[u32; 3]> {
        let mut tris: Vec<[u32; 3]> = self.triangles().map(rotate_min_first).collect();
        tris.sort_unstable();
        tris
    }

    /// The interior unconstrained edges [x, y] (x < y, sorted) whose two
    /// triangles have their four points on one circle, decided exactly:
    /// where the (constrained) Delaunay triangulation is not unique. Empty
    /// iff it is the unique one (a collinear hull side is no tie: its
    /// triangles are forced; a constrained edge cannot flip).
    pub fn cocircular_edges(&self) -> Vec<[u32; 2]> {
        let mut out = Vec::new();
        for [a, b, c] in self.triangles() {
            for (x, y, z) in [(a, b, c), (b, c, a), (c, a, b)] {
                if x > y || self.is_constrained_pair(x, y) {
                    continue; // each interior edge once, from its smaller end
                }
                if let Some(d) = self.apex(y, x).filter(|&d| d != GHOST) {
                    if self.points.incircle(x, y, z, d) == Sign::Zero {
                        out.push([x, y]);
                    }
                }
            }
        }
        out.sort_unstable();
        out
    }

    /// Convex-hull vertices in counter-clockwise order (collinear ones included).
    pub fn hull(&self) -> Vec<u32> {
        // Around ∞, half-edge ∞→x lies in the ghost face (∞, x, y) whose real
        // edge x→y has the outside on its left: the hull runs y→x
        // counter-clockwise, so the destinations around ∞ come clockwise.
        let mut hull: Vec<u32> = self
            .dcel
            .outgoing(GHOST)
            .map(|e| self.dcel.dest(e))
            .collect();
        hull.reverse();
        hull
    }

    /// The third vertex of the triangle to the left of the edge a → b
    /// (GHOST outside the hull); `None` when a → b is not an edge.
    pub fn apex(&self, a: u32, b: u32) -> Option<u32> {
        self.half_edge(a, b)
            .map(|e| self.dcel.dest(super::dcel::next(e)))
    }

    /// Neighbours of vertex v counter-clockwise (GHOST marks the outside of
    /// a hull vertex).
    pub fn neighbours(&self, v: u32) -> Vec<u32> {
        self.dcel.outgoing(v).map(|e| self.dcel.dest(e)).collect()
    }

    /// The same into a reused buffer (cleared first).
    pub fn neighbours_into(&self, v: u32, out: &mut Vec<u32>) {
        out.clear();
        out.extend(self.dcel.outgoing(v).map(|e| self.dcel.dest(e)));
    }

    /// Checks exactly that every edge is locally Delaunay (which implies the
    /// triangulation is Delaunay; constrained edges excepted, which makes it
    /// constrained Delaunay) and that the hull is convex. Returns the
    /// first offending half-edge.
    pub fn check_delaunay(&self) -> Result<(), MeshError> {
        let d = &self.dcel;
        d.validate()?;
        for f in 0..d.face_slots() {
            if !d.is_live(f) {
                continue;
            }
            let [a, b, c] = d.face_vertices(f);
            if !d.is_ghost_face(f) && self.points.orient(a, b, c) != Sign::Positive {
                return Err(MeshError::ClockwiseFace { face: [a, b, c] });
            }
            for k in 0..3 {
                let e = 3 * f + k;
                let opposite = d.origin(prev(d.twin(e)));
                if opposite == GHOST || self.is_constrained(e) {
                    continue;
                }
                if self.in_conflict(f, opposite) {
                    return Err(MeshError::NotDelaunay {
                        a: d.origin(e),
                        b: d.dest(e),
                    });
                }
            }
        }
        Ok(())
    }
}

/// Distinct points among the first n, counted up to 3.
fn count_distinct(pts: &PointSet, n: u32) -> usize {
    let mut reps: Vec<u32> = Vec::new();
    for v in 0..n {
        if !reps.iter().any(|&r| pts.same(r, v)) {
            reps.push(v);
            if reps.len() >= 3 {
                break;
            }
        }
    }
    reps.len()
}

/// Rotates a triangle so that its smallest index comes first (orientation kept).
pub fn rotate_min_first(t: [u32; 3]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}
