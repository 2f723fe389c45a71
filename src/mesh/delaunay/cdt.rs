//! Constrained Delaunay triangulation: segments forced into a Delaunay
//! triangulation, every other edge locally Delaunay.
//!
//! A segment a–b is inserted by walking from a towards b and collecting
//! the edges it crosses (a vertex exactly on the segment splits it there;
//! crossing a constrained edge is an error: the input segments intersect).
//! The crossing edges are removed by Sloan's flips: an edge whose
//! quadrilateral is strictly convex is flipped, and its new diagonal is
//! queued again if it still crosses a–b; a non-convex one waits its turn
//! (Sloan 1993: this terminates with a–b an edge). Lawson's flips on the
//! new edges, never across a constrained edge, restore the constrained
//! Delaunay property. Every decision is an exact orientation or incircle.

use super::{Location, Sign, Triangulation};
use crate::geom::Point;
use crate::mesh::dcel::{face, next, GHOST};
use crate::mesh::DomainError;
use rug::Rational;
use std::collections::VecDeque;

/// A multiplicative hash for vertex and face ids (the keys are small
/// integers; SipHash's protection against adversarial keys is not needed).
#[derive(Default, Clone, Copy)]
pub struct IdHasher(u64);

impl std::hash::Hasher for IdHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u32(u32::from(b));
        }
    }
    #[inline]
    fn write_u32(&mut self, v: u32) {
        self.0 = (self.0.rotate_left(32) ^ u64::from(v)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
    #[inline]
    fn finish(&self) -> u64 {
        self.0 ^ (self.0 >> 29)
    }
}

pub type IdBuild = std::hash::BuildHasherDefault<IdHasher>;
/// Edges as (min, max) vertex pairs.
pub type EdgeSet = std::collections::HashSet<(u32, u32), IdBuild>;

/// The constrained edges as (min, max) vertex pairs, with the number of
/// them at each vertex: a vertex on none (most of a mesh) answers without
/// hashing.
#[derive(Clone, Debug, Default)]
pub struct ConstrainedEdges {
    set: EdgeSet,
    at: Vec<u32>,
}

impl ConstrainedEdges {
    fn count(&mut self, v: u32) -> &mut u32 {
        let v = v as usize;
        if self.at.len() <= v {
            self.at.resize(v + 1, 0);
        }
        &mut self.at[v]
    }

    /// Adds the edge `k` = (min, max); whether it was new.
    pub fn insert(&mut self, k: (u32, u32)) -> bool {
        let new = self.set.insert(k);
        if new {
            *self.count(k.0) += 1;
            *self.count(k.1) += 1;
        }
        new
    }

    /// Removes the edge `k`; whether it was there.
    pub fn remove(&mut self, k: &(u32, u32)) -> bool {
        let held = self.set.remove(k);
        if held {
            *self.count(k.0) -= 1;
            *self.count(k.1) -= 1;
        }
        held
    }

    /// Whether vertex v is an end of some constrained edge.
    pub fn touches(&self, v: u32) -> bool {
        self.at.get(v as usize).is_some_and(|&c| c > 0)
    }

    pub fn contains(&self, k: &(u32, u32)) -> bool {
        self.touches(k.0) && self.touches(k.1) && self.set.contains(k)
    }

    pub fn is_empty(&self) -> bool {
        self.set.is_empty()
    }

    pub fn iter(&self) -> impl Iterator<Item = &(u32, u32)> {
        self.set.iter()
    }
}

impl FromIterator<(u32, u32)> for ConstrainedEdges {
    fn from_iter<I: IntoIterator<Item = (u32, u32)>>(iter: I) -> Self {
        let mut out = ConstrainedEdges::default();
        for k in iter {
            out.insert(k);
        }
        out
    }
}

/// The set key of the edge a–b.
pub(super) fn key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

impl Triangulation {
    /// The constrained Delaunay triangulation of `points` with the
    /// `segments` (input indices; an endpoint that duplicates an earlier
    /// point stands for the point kept).
    pub fn constrained(
        points: crate::geom::PointSet,
        segments: &[(u32, u32)],
    ) -> Result<Triangulation, DomainError> {
        let n = points.len() as u32;
        let mut t = Triangulation::new(points)?;
        let kept: std::collections::HashMap<u32, u32> =
            t.duplicates().iter().map(|&(k, d)| (d, k)).collect();
        let rep = |v: u32| kept.get(&v).copied().unwrap_or(v);
        for (k, &(a, b)) in segments.iter().enumerate() {
            if a >= n || b >= n {
                return Err(DomainError::MissingEnd { segment: k });
            }
            let (a, b) = (rep(a), rep(b));
            if a == b {
                return Err(DomainError::DegenerateSegment {
                    segment: k,
                    point: a,
                });
            }
            t.insert_segment(a, b).map_err(|e| DomainError::Segment {
                segment: k,
                cause: Box::new(e),
            })?;
        }
        Ok(t)
    }

    /// The constrained Delaunay triangulation of a domain (Triangle's
    /// `-p`): the segments inserted, the outside of the segments and the
    /// holes removed, the domain tracked through later insertions. With no
    /// segments the domain is the convex hull (its edges constrained).
    pub fn of_domain(
        points: crate::geom::PointSet,
        segments: &[(u32, u32)],
        holes: &[Point],
    ) -> Result<Triangulation, DomainError> {
        let mut t = Triangulation::constrained(points, segments)?;
        if segments.is_empty() {
            t.constrain_hull();
        }
        let inside = t.checked_domain(holes, segments.is_empty())?;
        t.track_domain(inside);
        Ok(t)
    }

    /// The tracked domain's triangles (counter-clockwise), or every real
    /// triangle when no domain is tracked.
    pub fn shown_triangles(&self) -> Vec<[u32; 3]> {
        if self.inside.is_empty() {
            return self.triangles().collect();
        }
        self.domain_faces()
            .into_iter()
            .map(|f| self.dcel.face_vertices(f))
            .collect()
    }

    /// Whether the edge of half-edge e is constrained.
    pub fn is_constrained(&self, e: u32) -> bool {
        let d = &self.dcel;
        self.constrained.contains(&key(d.origin(e), d.dest(e)))
    }

    /// The constrained edges, as (min, max) pairs, sorted.
    pub fn constrained_edges(&self) -> Vec<(u32, u32)> {
        let mut v: Vec<(u32, u32)> = self.constrained.iter().copied().collect();
        v.sort_unstable();
        v
    }

    /// The half-edge a → b, if a–b is an edge.
    pub fn half_edge(&self, a: u32, b: u32) -> Option<u32> {
        if a == GHOST || !self.is_vertex(a) {
            return None;
        }
        self.dcel.outgoing(a).find(|&e| self.dcel.dest(e) == b)
    }

    /// Whether x, collinear with a and b, lies beyond a in b's direction:
    /// (x - a)·(b - a) > 0, exactly.
    fn forward(&self, a: u32, x: u32, b: u32) -> bool {
        let (pa, px, pb) = (
            self.points.point(a),
            self.points.point(x),
            self.points.point(b),
        );
        let dot = Rational::from(&px.x - &pa.x) * Rational::from(&pb.x - &pa.x)
            + Rational::from(&px.y - &pa.y) * Rational::from(&pb.y - &pa.y);
        dot > 0
    }

    /// Forces the segment a–b into the triangulation. Returns the pieces
    /// it became (split at vertices lying exactly on it), each now a
    /// constrained edge.
    pub fn insert_segment(&mut self, a: u32, b: u32) -> Result<Vec<(u32, u32)>, DomainError> {
        if a == b || !self.is_vertex(a) || !self.is_vertex(b) {
            return Err(DomainError::NotTwoVertices { a, b });
        }
        let mut pieces = Vec::new();
        let mut from = a;
        while from != b {
            if self.half_edge(from, b).is_some() {
                self.constrained.insert(key(from, b));
                pieces.push((from, b));
                break;
            }
            let (crossing, to) = self.crossed_edges(from, b)?;
            self.remove_crossings(from, to, crossing);
            self.constrained.insert(key(from, to));
            pieces.push((from, to));
            from = to;
        }
        Ok(pieces)
    }

    /// The edges crossed by the segment from a towards b, in order, as
    /// (right, left) vertex pairs, up to b or to the first vertex lying
    /// exactly on the segment (returned as the end).
    fn crossed_edges(&self, a: u32, b: u32) -> Result<(Vec<(u32, u32)>, u32), DomainError> {
        let d = &self.dcel;
        let pts = &self.points;
        let mut first = None;
        for e in d.outgoing(a) {
            let (x, y) = (d.dest(e), d.dest(next(e)));
            if x != GHOST && pts.orient(a, b, x) == Sign::Zero && self.forward(a, x, b) {
                return Ok((Vec::new(), x)); // x on the open segment
            }
            if x != GHOST
                && y != GHOST
                && pts.orient(a, x, b) == Sign::Positive
                && pts.orient(a, y, b) == Sign::Negative
            {
                first = Some(next(e)); // x → y, x right of a→b, y left
                break;
            }
        }
        let mut ce = first.ok_or(DomainError::NoTriangleTowards { a, b })?;
        let mut crossing = Vec::new();
        loop {
            let (u, v) = (d.origin(ce), d.dest(ce));
            if self.is_constrained(ce) {
                return Err(DomainError::SegmentsIntersect { a, b, u, v });
            }
            crossing.push((u, v));
            let t = d.twin(ce); // v → u in the face (v, u, z)
            let z = d.dest(next(t));
            if z == b {
                return Ok((crossing, b));
            }
            if z == GHOST {
                return Err(DomainError::LeavesHull { a, b });
            }
            ce = match pts.orient(a, b, z) {
                Sign::Zero => return Ok((crossing, z)),
                Sign::Positive => next(t),        // exits through u–z
                Sign::Negative => super::prev(t), // exits through z–v
            };
        }
    }

    /// Whether the segments a–b and c–d cross at a point interior to both.
    fn crosses(&self, a: u32, b: u32, c: u32, d: u32) -> bool {
        if c == a || c == b || d == a || d == b {
            return false;
        }
        let p = &self.points;
        let opposite = |s: Sign, t: Sign| {
            (s == Sign::Positive && t == Sign::Negative)
                || (s == Sign::Negative && t == Sign::Positive)
        };
        opposite(p.orient(a, b, c), p.orient(a, b, d))
            && opposite(p.orient(c, d, a), p.orient(c, d, b))
    }

    /// Sloan's flips until a–b is an edge, then Lawson's on the new edges.
    fn remove_crossings(&mut self, a: u32, b: u32, crossing: Vec<(u32, u32)>) {
        let mut queue: VecDeque<(u32, u32)> = crossing.into();
        let mut fresh: Vec<(u32, u32)> = Vec::new();
        while let Some((u, v)) = queue.pop_front() {
            let Some(e) = self.half_edge(u, v) else {
                continue;
            };
            let d = &self.dcel;
            let c = d.dest(next(e));
            let w = d.dest(next(d.twin(e)));
            let (su, sv) = (self.points.orient(c, w, u), self.points.orient(c, w, v));
            let convex = (su == Sign::Positive && sv == Sign::Negative)
                || (su == Sign::Negative && sv == Sign::Positive);
            if !convex {
                queue.push_back((u, v));
                continue;
            }
            self.dcel.flip(e);
            if self.crosses(a, b, c, w) {
                queue.push_back((c, w));
            } else {
                fresh.push((c, w));
            }
        }
        self.constrained.insert(key(a, b));
        // Lawson from the new edges (the segment itself is now constrained).
        self.restore_delaunay(fresh);
    }

    /// Which faces are in the domain (Triangle's `-p`): faces reachable from
    /// outside the convex hull, or from a hole point, without crossing a
    /// constrained edge are removed. Indexed by face slot; ghost and dead
    /// faces are never in the domain.
    pub fn domain(&mut self, holes: &[Point], keep_hull: bool) -> Vec<bool> {
        self.domain_faces_of(holes, keep_hull).0
    }

    /// [`Triangulation::domain`], refusing what makes it meaningless: a
    /// hole point on a segment (which side it removes would be arbitrary)
    /// or a domain with no triangle left.
    pub fn checked_domain(
        &mut self,
        holes: &[Point],
        keep_hull: bool,
    ) -> Result<Vec<bool>, DomainError> {
        let (inside, on_segment) = self.domain_faces_of(holes, keep_hull);
        if let Some(k) = on_segment {
            let h = &holes[k];
            return Err(DomainError::HoleOnSegment {
                hole: k,
                at: [h.x.to_f64(), h.y.to_f64()],
            });
        }
        if !inside.iter().any(|&f| f) {
            return Err(DomainError::EmptyDomain { holes: holes.len() });
        }
        Ok(inside)
    }

    /// The domain's faces and the first hole point (index) that lies on a
    /// constrained edge, if any.
    fn domain_faces_of(&mut self, holes: &[Point], keep_hull: bool) -> (Vec<bool>, Option<usize>) {
        let n = self.dcel.face_slots() as usize;
        let mut out = vec![false; n];
        let mut stack: Vec<u32> = Vec::new();
        if !keep_hull {
            for f in 0..n as u32 {
                if self.dcel.is_live(f) && self.dcel.is_ghost_face(f) {
                    stack.push(f);
                }
            }
        }
        let mut on_segment = None;
        for (k, h) in holes.iter().enumerate() {
            let Some(f) = self.face_containing(h) else {
                continue;
            };
            if on_segment.is_none() && self.on_constrained_edge(f, h) {
                on_segment = Some(k);
            }
            stack.push(f);
        }
        while let Some(f) = stack.pop() {
            if out[f as usize] {
                continue;
            }
            out[f as usize] = true;
            for k in 0..3 {
                let e = 3 * f + k;
                if !self.is_constrained(e) {
                    let g = face(self.dcel.twin(e));
                    if !out[g as usize] {
                        stack.push(g);
                    }
                }
            }
        }
        let inside = (0..n as u32)
            .map(|f| self.dcel.is_live(f) && !self.dcel.is_ghost_face(f) && !out[f as usize])
            .collect();
        (inside, on_segment)
    }

    /// Whether p (in the closure of face f) lies on a constrained edge of f.
    fn on_constrained_edge(&self, f: u32, p: &Point) -> bool {
        use crate::geom::point::Homogeneous;
        use crate::geom::predicates::orient_exact;
        let hp = Homogeneous::of(p);
        (0..3).any(|k| {
            let e = 3 * f + k;
            let h = |v: u32| self.points.homogeneous(v);
            self.is_constrained(e)
                && orient_exact(&h(self.dcel.origin(e)), &h(self.dcel.dest(e)), &hp) == Sign::Zero
        })
    }

    /// A real face whose closure contains p (a walk over all faces: holes
    /// are few).
    fn face_containing(&self, p: &Point) -> Option<u32> {
        use crate::geom::point::Homogeneous;
        use crate::geom::predicates::orient_exact;
        let hp = Homogeneous::of(p);
        let d = &self.dcel;
        (0..d.face_slots()).find(|&f| {
            d.is_live(f) && !d.is_ghost_face(f) && {
                let [a, b, c] = d.face_vertices(f);
                let h = |v: u32| self.points.homogeneous(v);
                [(a, b), (b, c), (c, a)]
                    .iter()
                    .all(|&(x, y)| orient_exact(&h(x), &h(y), &hp) != Sign::Negative)
            }
        })
    }

    /// Keeps `inside` (from [`Triangulation::domain`]) up to date through
    /// later insertions.
    pub fn track_domain(&mut self, inside: Vec<bool>) {
        self.inside = inside;
        if self.inside.is_empty() {
            self.inside.push(false); // tracking on, with no face inside
        }
    }

    /// Whether face slot f is a live face of the tracked domain.
    pub fn in_domain(&self, f: u32) -> bool {
        self.dcel.is_live(f)
            && !self.dcel.is_ghost_face(f)
            && self.inside.get(f as usize).copied().unwrap_or(false)
    }

    /// The tracked domain's faces (slots).
    pub fn domain_faces(&self) -> Vec<u32> {
        (0..self.dcel.face_slots())
            .filter(|&f| self.in_domain(f))
            .collect()
    }

    /// Appends a point to the point set (not yet a vertex); its index.
    pub fn push_point(&mut self, p: Point) -> Result<u32, DomainError> {
        let v = self.points.push(p)?;
        self.dcel.reserve_vertices(v as usize + 1);
        Ok(v)
    }

    /// Appends a point given by f64 coordinates (exact as they are).
    pub fn push_point_f64(&mut self, x: f64, y: f64) -> Result<u32, DomainError> {
        let v = self.points.push_f64(x, y)?;
        self.dcel.reserve_vertices(v as usize + 1);
        Ok(v)
    }

    /// Removes the last pushed point, which must not have been inserted.
    pub fn pop_point(&mut self) {
        let n = self.points.len();
        if n > 0 {
            self.points.truncate(n - 1);
        }
    }

    /// Inserts pushed point v, starting the search at face f (near v).
    pub fn insert_point_near(&mut self, v: u32, f: u32) -> Location {
        if self.dcel.is_live(f) {
            self.hint = f;
        }
        self.insert_vertex(v)
    }

    /// The faces around vertex v (real ones).
    pub fn faces_around(&self, v: u32) -> Vec<u32> {
        self.dcel
            .outgoing(v)
            .map(face)
            .filter(|&f| !self.dcel.is_ghost_face(f))
            .collect()
    }

    /// The vertices of face slot f.
    pub fn face_vertices(&self, f: u32) -> [u32; 3] {
        self.dcel.face_vertices(f)
    }

    /// The faces in conflict with pushed point v that are reachable from
    /// face f without crossing a constrained edge (Bowyer–Watson's cavity
    /// in the constrained triangulation), and the constrained edges on its
    /// boundary as half-edges with the cavity on their left. `None` when
    /// the cavity reaches outside the convex hull.
    pub fn constrained_cavity(&self, f: u32, v: u32) -> Option<(Vec<u32>, Vec<u32>)> {
        let d = &self.dcel;
        let mut faces = vec![f];
        let mut seen: std::collections::HashSet<u32, IdBuild> = Default::default();
        seen.insert(f);
        let mut walls = Vec::new();
        let mut k = 0;
        while k < faces.len() {
            let g = faces[k];
            k += 1;
            for e in [3 * g, 3 * g + 1, 3 * g + 2] {
                if self.is_constrained(e) {
                    walls.push(e);
                    continue;
                }
                let h = face(d.twin(e));
                if seen.contains(&h) || !self.in_conflict(h, v) {
                    continue;
                }
                if d.is_ghost_face(h) {
                    return None;
                }
                seen.insert(h);
                faces.push(h);
            }
        }
        Some((faces, walls))
    }

    /// Removes a free vertex (not on the hull, no constrained edge): its
    /// star polygon (the link, counter-clockwise, simple) is re-triangulated
    /// by clipping ears (a convex corner whose triangle holds no other link
    /// vertex; a simple polygon always has one), then Lawson's flips from
    /// the new diagonals and the link restore the constrained Delaunay
    /// property. The domain flag of the star is kept. Returns false
    /// (nothing changed) for a vertex that is not free.
    pub fn remove_free_vertex(&mut self, v: u32) -> bool {
        if !self.is_vertex(v) {
            return false;
        }
        let link = self.neighbours(v);
        if link.contains(&GHOST) || link.iter().any(|&w| self.is_constrained_pair(v, w)) {
            return false;
        }
        let flag = self
            .dcel
            .outgoing(v)
            .next()
            .map(|e| self.inside.get(face(e) as usize).copied().unwrap_or(false));
        let Some(tris) = self.ear_clip(&link) else {
            return false;
        };
        let faces = self.dcel.replace_star(v, &tris);
        if let Some(flag) = flag {
            if !self.inside.is_empty() {
                let n = self.dcel.face_slots() as usize;
                if self.inside.len() < n {
                    self.inside.resize(n, false);
                }
                for f in faces {
                    self.inside[f as usize] = flag;
                }
            }
        }
        let mut edges: Vec<(u32, u32)> = Vec::new();
        for t in &tris {
            edges.extend([(t[0], t[1]), (t[1], t[2]), (t[2], t[0])]);
        }
        self.restore_delaunay(edges);
        true
    }

    /// Ear clipping of a simple counter-clockwise polygon (exact tests).
    fn ear_clip(&self, polygon: &[u32]) -> Option<Vec<[u32; 3]>> {
        let mut poly = polygon.to_vec();
        let mut out = Vec::with_capacity(poly.len().saturating_sub(2));
        while poly.len() > 3 {
            let n = poly.len();
            let ear = (0..n).find(|&i| {
                let (a, b, c) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
                self.points.orient(a, b, c) == Sign::Positive
                    && poly.iter().all(|&w| {
                        // Every other vertex strictly outside the closed triangle.
                        w == a || w == b || w == c || {
                            let p = &self.points;
                            [p.orient(a, b, w), p.orient(b, c, w), p.orient(c, a, w)]
                                .contains(&Sign::Negative)
                        }
                    })
            })?;
            let (a, b, c) = (poly[(ear + n - 1) % n], poly[ear], poly[(ear + 1) % n]);
            out.push([a, b, c]);
            poly.remove(ear);
        }
        if poly.len() == 3 {
            if self.points.orient(poly[0], poly[1], poly[2]) != Sign::Positive {
                return None;
            }
            out.push([poly[0], poly[1], poly[2]]);
        }
        Some(out)
    }

    /// Lawson's flips from the given edges until every non-constrained edge
    /// reached is locally Delaunay (the flipped quadrilateral's other four
    /// edges are checked in turn).
    fn restore_delaunay(&mut self, mut stack: Vec<(u32, u32)>) {
        while let Some((u, v)) = stack.pop() {
            let Some(e) = self.half_edge(u, v) else {
                continue;
            };
            if self.is_constrained(e) {
                continue;
            }
            let d = &self.dcel;
            let far = d.dest(next(d.twin(e)));
            let c = d.dest(next(e));
            if far == GHOST || c == GHOST || !self.in_conflict(face(e), far) {
                continue;
            }
            self.dcel.flip(e);
            stack.extend([(u, far), (far, v), (v, c), (c, u)]);
        }
    }

    /// Moves the free vertex v (not on the hull, on no constrained edge,
    /// an f64 point) to the f64 point q, when every triangle around v stays
    /// positively oriented with v at q (q strictly inside the star's
    /// kernel, decided exactly); then Lawson's flips from the star's edges
    /// restore the constrained Delaunay property (Lawson's algorithm ends
    /// on the constrained Delaunay triangulation from any triangulation;
    /// flips never cross a constrained edge, so the domain is kept).
    /// Returns false (nothing changed) when v is not such a vertex or q is
    /// not in the kernel.
    pub fn relocate_free_vertex(&mut self, v: u32, q: [f64; 2]) -> bool {
        self.relocate_free_vertex_with(v, q, true) == Relocated::Moved
    }

    /// [`Self::relocate_free_vertex`], with `flips` false: the move is made
    /// only when it needs no flip (`Relocated::NeedsFlips`, v left where it
    /// was, otherwise), so the connectivity is kept.
    pub fn relocate_free_vertex_with(&mut self, v: u32, q: [f64; 2], flips: bool) -> Relocated {
        if !self.is_vertex(v) || !self.points.is_f64(v) || !q[0].is_finite() || !q[1].is_finite() {
            return Relocated::Refused;
        }
        let free = self.dcel.outgoing(v).all(|e| {
            let w = self.dcel.dest(e);
            w != GHOST && !self.is_constrained(e)
        });
        if !free || self.copies_of(v).next().is_some() {
            return Relocated::Refused; // on the hull or a segment; or duplicates would stay behind
        }
        let old = self.points.approx(v);
        if self.points.set_f64(v, q[0], q[1]).is_err() {
            return Relocated::Refused;
        }
        let restore = |t: &mut Self| {
            t.points
                .set_f64(v, old[0], old[1])
                .expect("the old position is finite")
        };
        if !self.star_oriented(v) {
            restore(self);
            return Relocated::Refused;
        }
        // Only edges whose incircle test involves v can have changed: the
        // spokes and the link edges. Most small moves flip none of them, so
        // test them by half-edge first and start Lawson's flips only then.
        if !self.star_locally_delaunay(v) {
            if !flips {
                restore(self);
                return Relocated::NeedsFlips;
            }
            let link = self.neighbours(v);
            let k = link.len();
            let mut edges: Vec<(u32, u32)> = Vec::with_capacity(2 * k);
            for j in 0..k {
                edges.push((link[j], link[(j + 1) % k]));
                edges.push((v, link[j]));
            }
            self.restore_delaunay(edges);
        }
        Relocated::Moved
    }

    /// Moves vertex v to q keeping the connectivity, when with v at q every
    /// real triangle around v is positively oriented and every spoke and
    /// link edge of its star is locally Delaunay or a segment (exact):
    /// then the triangulation is the constrained Delaunay triangulation of
    /// the moved points with the same triangles. Returns false, v left where
    /// it was, otherwise. (For a vertex on a segment, q on the segment's
    /// line: a slide.)
    pub fn move_keeping_connectivity(&mut self, v: u32, q: Point) -> bool {
        if !self.is_vertex(v) || self.copies_of(v).next().is_some() {
            return false;
        }
        let old = self.points.point(v);
        if self.points.set(v, q).is_err() {
            return false;
        }
        if self.star_oriented(v) && self.star_locally_delaunay(v) {
            return true;
        }
        self.points
            .set(v, old)
            .expect("the old position was a point");
        false
    }

    /// Whether every real triangle around v is positively oriented (exact).
    fn star_oriented(&self, v: u32) -> bool {
        let d = &self.dcel;
        d.outgoing(v).all(|e| {
            let f = face(e);
            d.is_ghost_face(f) || {
                let [a, b, c] = d.face_vertices(f);
                self.points.orient(a, b, c) == Sign::Positive
            }
        })
    }

    /// Whether every spoke and every link edge of v's star is locally
    /// Delaunay or constrained (exact incircle tests; a ghost side is
    /// never in conflict here, as v is off the hull). Face (v, x, y) of
    /// each spoke v → x carries two tests: the far vertex across the spoke
    /// and the one across the link edge x → y. On points of class `Fast`
    /// Shewchuk's first stage decides most of them inline
    /// (`incircle_first_stage`); the others go to the exact predicate.
    fn star_locally_delaunay(&self, v: u32) -> bool {
        use crate::geom::point::Class;
        let (d, pts) = (&self.dcel, &self.points);
        let fast = |u: u32| pts.all_fast() || pts.class(u) == Class::Fast;
        let p = pts.approx(v);
        let v_fast = fast(v);
        d.outgoing(v).all(|e| {
            let (x, y) = (d.dest(e), d.dest(next(e)));
            let real = x != GHOST && y != GHOST;
            let tri = real && v_fast && fast(x) && fast(y);
            let (px, py) = if tri {
                (pts.approx(x), pts.approx(y))
            } else {
                (p, p)
            };
            [e, next(e)].into_iter().all(|h| {
                let far = d.dest(next(d.twin(h)));
                if far == GHOST || self.is_constrained(h) {
                    return true;
                }
                if tri && fast(far) {
                    if let Some(inside) = incircle_first_stage(p, px, py, pts.approx(far)) {
                        return !inside;
                    }
                }
                !self.in_conflict(face(h), far)
            })
        })
    }

    /// Whether pushed point v lies in the closed face f (exact orientations).
    pub fn face_contains(&self, f: u32, v: u32) -> bool {
        let [a, b, c] = self.dcel.face_vertices(f);
        [(a, b), (b, c), (c, a)]
            .iter()
            .all(|&(x, y)| self.points.orient(x, y, v) != Sign::Negative)
    }

    /// The edge (origin, destination) of half-edge e.
    pub fn edge_ends(&self, e: u32) -> (u32, u32) {
        (self.dcel.origin(e), self.dcel.dest(e))
    }

    /// The apexes of the faces on both sides of the edge a–b (GHOST left out).
    pub fn apexes(&self, a: u32, b: u32) -> Vec<u32> {
        [self.apex(a, b), self.apex(b, a)]
            .into_iter()
            .flatten()
            .filter(|&w| w != GHOST)
            .collect()
    }

    /// Constrains the convex hull's edges.
    pub fn constrain_hull(&mut self) {
        let h = self.hull();
        for k in 0..h.len() {
            self.constrained.insert(key(h[k], h[(k + 1) % h.len()]));
        }
    }

    /// Whether a–b is a constrained edge.
    pub fn is_constrained_pair(&self, a: u32, b: u32) -> bool {
        self.constrained.contains(&key(a, b))
    }

    /// The faces of `domain` as counter-clockwise triangles.
    pub fn domain_triangles(&self, domain: &[bool]) -> Vec<[u32; 3]> {
        (0..self.dcel.face_slots())
            .filter(|&f| domain.get(f as usize).copied().unwrap_or(false))
            .map(|f| self.dcel.face_vertices(f))
            .collect()
    }
}

/// What `Triangulation::relocate_free_vertex_with` did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relocated {
    /// v is at q (after Lawson's flips, where they were allowed).
    Moved,
    /// v is not a free f64 vertex, q is not a finite point strictly inside
    /// the star's kernel: v is where it was.
    Refused,
    /// q is in the kernel but the move needs flips, which were not allowed:
    /// v is where it was.
    NeedsFlips,
}

/// Shewchuk's first incircle stage (`incircle` in his `predicates.c`:
/// the determinant translated by d, `det > errbound` with errbound =
/// (10 + 96ε)ε · permanent, ε = 2⁻⁵³) on points of class `Fast`, where an
/// answer of the stage is the exact sign (`proofs/filter.md`): `Some(true)`
/// when d is strictly inside the circle through a, b, c (counter-
/// clockwise), `Some(false)` when strictly outside, `None` when the stage
/// cannot tell.
#[inline]
fn incircle_first_stage(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<bool> {
    const EPS: f64 = f64::EPSILON / 2.0;
    const BOUND: f64 = (10.0 + 96.0 * EPS) * EPS;
    let (adx, ady) = (a[0] - d[0], a[1] - d[1]);
    let (bdx, bdy) = (b[0] - d[0], b[1] - d[1]);
    let (cdx, cdy) = (c[0] - d[0], c[1] - d[1]);
    let (bdxcdy, cdxbdy) = (bdx * cdy, cdx * bdy);
    let (cdxady, adxcdy) = (cdx * ady, adx * cdy);
    let (adxbdy, bdxady) = (adx * bdy, bdx * ady);
    let alift = adx * adx + ady * ady;
    let blift = bdx * bdx + bdy * bdy;
    let clift = cdx * cdx + cdy * cdy;
    let det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * alift
        + (cdxady.abs() + adxcdy.abs()) * blift
        + (adxbdy.abs() + bdxady.abs()) * clift;
    let bound = BOUND * permanent;
    if det > bound {
        Some(true)
    } else if -det > bound {
        Some(false)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::incircle_first_stage;
    use crate::geom::predicates::incircle_rational;
    use crate::geom::Point;

    /// On grids with exact cocircularities, points a few ulps off them and
    /// random points, every answer of the inline stage is the exact sign.
    #[test]
    fn the_inline_first_stage_agrees_with_the_exact_incircle() {
        let mut rng = crate::mesh::order::SplitMix64(11);
        let exact = |q: [[f64; 2]; 4]| {
            let p = q.map(|[x, y]| Point::from_f64(x, y).expect("finite"));
            incircle_rational(&p[0], &p[1], &p[2], &p[3])
        };
        let (mut decided, mut undecided) = (0, 0);
        for k in 0..20_000 {
            let mut q = [[0.0; 2]; 4];
            for p in q.iter_mut() {
                *p = if k % 2 == 0 {
                    // A grid: many exact cocircularities.
                    [
                        (rng.next_u64() % 5) as f64 * 0.25,
                        (rng.next_u64() % 5) as f64 * 0.25,
                    ]
                } else {
                    [rng.next_f64(), rng.next_f64()]
                };
            }
            if k % 3 == 0 {
                // A few ulps off the grid point.
                let ulps = (rng.next_u64() % 5) as f64 - 2.0;
                q[3][0] += ulps * f64::EPSILON * q[3][0].abs().max(1e-300);
            }
            let s = exact(q);
            match incircle_first_stage(q[0], q[1], q[2], q[3]) {
                Some(inside) => {
                    decided += 1;
                    assert_eq!(inside, s > 0, "{q:?}");
                    assert!(s != 0, "decided a cocircular case {q:?}");
                }
                None => undecided += 1,
            }
        }
        assert!(decided > 10_000 && undecided > 100, "{decided} {undecided}");
    }
}
