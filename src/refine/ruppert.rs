//! Ruppert's Delaunay refinement (the thesis's Algorithm 1), on the
//! constrained Delaunay triangulation of a planar straight-line graph.
//!
//! 1. Every encroached subsegment (a vertex strictly inside its diametral
//!    circle: (a - p)·(b - p) < 0, exact) is split at a rational parameter
//!    (its midpoint, or a concentric-shell point): exactly on the segment.
//! 2. A bad triangle of the domain (an angle below the bound, decided
//!    exactly; or twice its area above twice the area bound, exactly) gets
//!    its circumcentre c (exact, or rounded to the nearest f64 by default).
//!    The cavity of c (faces whose circumcircle holds c, reachable without
//!    crossing a subsegment) decides: if c encroaches a subsegment on the
//!    cavity's boundary, or lies beyond one (not visible), those subsegments
//!    are split instead and the triangle waits; else c is inserted.
//! 3. Exemptions: a triangle whose every angle below the bound lies between
//!    two subsegments at one vertex (a small input angle cannot be
//!    improved) or faces a seditious edge (Shewchuk: its ends on two input
//!    segments meeting at less than 60°, on one concentric shell about
//!    their apex; splitting it only starts the cascade one shell further
//!    in; `small_angle_exempt`); a circumcentre that rounds onto an
//!    existing vertex. A Steiner budget ends the run. All are reported.
//!
//! Subsegments with one input-vertex end are split on concentric shells
//! (powers of two from that vertex). Not yet: Chew's second algorithm.

use super::error::{RefineError, SizeLimitAt};
use super::iterative::{Mesh, Steiner};
use super::quality::AngleBound;
use crate::exact::{to_f64_nearest, Ef, Sign};
use crate::geom::approx as approx_geom;
use crate::geom::construct::circumcircle;
use crate::geom::predicates::orient_rational;
use crate::geom::{Point, PointSet};
use crate::mesh::{Location, Triangulation};
use rug::Rational;
use std::collections::{BTreeMap, VecDeque};

#[derive(Clone, Debug)]
pub struct RuppertOptions {
    pub bound: AngleBound,
    /// Triangles with a larger area are split.
    pub max_area: Option<Rational>,
    pub mode: Steiner,
    /// At most this many Steiner points.
    pub budget: usize,
    /// Keep the whole convex hull as the domain (hull edges become segments).
    pub convex_hull: bool,
    /// Chew's second algorithm instead of Ruppert's rule for subsegments.
    pub chew: bool,
}

#[derive(Clone, Debug)]
pub struct RuppertResult {
    /// The domain's triangles over all points (input points first).
    pub mesh: Mesh,
    /// The subsegments (pieces of the input segments), as point pairs.
    pub segments: Vec<(u32, u32)>,
    pub steiner_points: usize,
    /// Triangles of the result still worse than the bound, by reason.
    pub below_bound: usize,
    pub below_bound_reasons: BTreeMap<&'static str, usize>,
    pub budget_reached: bool,
    /// The refined constrained triangulation itself (domain tracked).
    pub triangulation: Triangulation,
    /// Points before this index are the input's.
    pub input_points: usize,
    /// For each Steiner point on a segment, the input segment it lies on.
    pub(crate) on_segment: BTreeMap<u32, (u32, u32)>,
}

/// Whether point p is strictly inside the diametral circle of a–b:
/// (a - p)·(b - p) < 0, by the filter on the f64 shadows, else exactly.
pub(crate) fn encroaches(pts: &PointSet, a: u32, b: u32, p: u32) -> bool {
    let (ea, eb, ep) = (pts.ef(a), pts.ef(b), pts.ef(p));
    let dot = (ea[0] - ep[0]) * (eb[0] - ep[0]) + (ea[1] - ep[1]) * (eb[1] - ep[1]);
    if let Some(s) = dot.sign() {
        return s == Sign::Negative;
    }
    let (a, b, p) = (pts.point(a), pts.point(b), pts.point(p));
    let d = Rational::from(&a.x - &p.x) * Rational::from(&b.x - &p.x)
        + Rational::from(&a.y - &p.y) * Rational::from(&b.y - &p.y);
    d < 0
}

/// How far a run has got, as its progress callback sees it: when a stage
/// begins, every 4096 Steiner points, and, with exact Steiner points,
/// each time their total size has doubled (from 1 MiB on).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Progress {
    /// Steiner points inserted so far (over every stage of the run).
    pub steiner: usize,
    /// Points of the triangulation.
    pub points: usize,
    /// With exact Steiner points (`Steiner::Exact`): the exact
    /// circumcentres' total size in bits (numerators and denominators),
    /// held under `iterative::EXACT_LIMIT_BITS`; 0 otherwise.
    pub exact_bits: u64,
    /// The largest of those circumcentres, in bits.
    pub largest_bits: u64,
}

/// The first exact size reported (1 MiB), doubled after each report.
pub const FIRST_SIZE_REPORT_BITS: u64 = 1 << 23;

struct State {
    t: Triangulation,
    opts: RuppertOptions,
    segs: VecDeque<(u32, u32, bool)>,
    /// Candidate bad triangles: (face slot, its vertices when queued).
    tris: VecDeque<(u32, [u32; 3])>,
    steiner: usize,
    budget_reached: bool,
    /// The size of the exact circumcentres inserted (`--exact`), in bits,
    /// held under `iterative::EXACT_LIMIT_BITS`, and the largest one's.
    exact_bits: u64,
    largest_bits: u64,
    /// The size at which progress is reported next.
    next_size_report: u64,
    /// Twice the area bound, exactly and as an f64 enclosure.
    twice_max: Option<(Rational, Ef)>,
    /// Points below this index are the input's.
    n_input: usize,
    /// For a Steiner point on a segment, the input segment (its two input
    /// ends) it lies on; input vertices (segment ends) and free points have
    /// none.
    on_segment: BTreeMap<u32, (u32, u32)>,
}

impl State {
    fn progress(&self) -> Progress {
        Progress {
            steiner: self.steiner,
            points: self.t.num_points(),
            exact_bits: self.exact_bits,
            largest_bits: self.largest_bits,
        }
    }

    fn pt(&self, v: u32) -> Point {
        self.t.points().point(v)
    }

    fn encroached(&self, a: u32, b: u32) -> bool {
        self.t
            .apexes(a, b)
            .into_iter()
            .any(|w| encroaches(self.t.points(), a, b, w))
    }

    /// Whether the angle at tri[k] is below the bound (filter, else exact).
    fn angle_below(&self, tri: [u32; 3], k: usize) -> bool {
        let (w, x, y) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
        let pts = self.t.points();
        self.opts
            .bound
            .angle_below_filtered(pts.ef(w), pts.ef(x), pts.ef(y))
            .unwrap_or_else(|| {
                self.opts
                    .bound
                    .angle_below_exact(&self.pt(w), &self.pt(x), &self.pt(y))
            })
    }

    /// Some angle is below the bound iff the smallest is; it is opposite
    /// the shortest edge. A corner is skipped only when the filter proves
    /// its opposite edge longer than another edge (so its angle is not the
    /// smallest); the others are tested, each exactly.
    fn skinny(&self, tri: [u32; 3]) -> bool {
        self.min_angle_candidates(tri)
            .any(|k| self.angle_below(tri, k))
    }

    /// The corners that may hold the smallest angle.
    fn min_angle_candidates(&self, tri: [u32; 3]) -> impl Iterator<Item = usize> {
        let p = tri.map(|v| self.t.points().ef(v));
        let len2 = |a: [Ef; 2], b: [Ef; 2]| (a[0] - b[0]).square() + (a[1] - b[1]).square();
        // Edge opposite corner k joins the other two.
        let opp = [len2(p[1], p[2]), len2(p[2], p[0]), len2(p[0], p[1])];
        (0..3).filter(move |&k| !(0..3).any(|j| (opp[k] - opp[j]).sign() == Some(Sign::Positive)))
    }

    /// Whether twice the area exceeds twice the bound (filter, else exact).
    fn too_large(&self, tri: [u32; 3]) -> bool {
        let Some((m, mf)) = &self.twice_max else {
            return false;
        };
        let pts = self.t.points();
        let [a, b, c] = tri.map(|v| pts.ef(v));
        let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        match (cross - *mf).sign() {
            Some(s) => s == Sign::Positive,
            None => {
                let p = tri.map(|v| self.pt(v));
                orient_rational(&p[0], &p[1], &p[2]) > *m
            }
        }
    }

    /// Why the triangle is bad: Some(true) skinny (not exempt), Some(false)
    /// too large, None good or exempt.
    fn bad(&self, tri: [u32; 3]) -> Option<bool> {
        if self.too_large(tri) {
            return Some(false);
        }
        let mut skinny = false;
        for k in self.min_angle_candidates(tri) {
            let (w, x, y) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
            if self.angle_below(tri, k) && !self.small_angle_exempt(w, x, y) {
                skinny = true;
            }
        }
        skinny.then_some(true)
    }

    /// A skinny corner w of (w, x, y) that refinement cannot improve: it
    /// lies between two subsegments (a small input angle at w), or its
    /// opposite edge x–y is seditious (Shewchuk): x and y lie on two input
    /// segments that meet at an apex z at less than 60°, on one concentric
    /// shell about z (|x - z|² / |y - z|² within 1 ± 1/500, exactly, as
    /// Triangle's 0.1 % on lengths). Splitting such a triangle puts a point
    /// nearer z that starts the same cascade one shell further in.
    fn small_angle_exempt(&self, w: u32, x: u32, y: u32) -> bool {
        if self.t.is_constrained_pair(w, x) && self.t.is_constrained_pair(w, y) {
            return true;
        }
        let (Some(sx), Some(sy)) = (self.on_segment.get(&x), self.on_segment.get(&y)) else {
            return false;
        };
        if sx == sy {
            return false;
        }
        let apex = [sx.0, sx.1].into_iter().find(|&z| z == sy.0 || z == sy.1);
        let Some(z) = apex else { return false };
        if x == z || y == z {
            return false;
        }
        let (pz, px, py) = (self.pt(z), self.pt(x), self.pt(y));
        let d = |p: &Point, q: &Point| [Rational::from(&p.x - &q.x), Rational::from(&p.y - &q.y)];
        let (u, v) = (d(&px, &pz), d(&py, &pz));
        let dot = Rational::from(&u[0] * &v[0]) + Rational::from(&u[1] * &v[1]);
        let (uu, vv) = (
            Rational::from(u[0].square_ref()) + Rational::from(u[1].square_ref()),
            Rational::from(v[0].square_ref()) + Rational::from(v[1].square_ref()),
        );
        // Below 60° at z: u·v > 0 and (u·v)² > |u|²|v|²/4.
        let narrow = dot > 0 && Rational::from(dot.square_ref()) * 4u32 > Rational::from(&uu * &vv);
        let ratio = Rational::from(&uu / &vv);
        narrow && ratio > Rational::from((499, 500)) && ratio < Rational::from((501, 500))
    }

    /// The input segment that the subsegment a–b is part of.
    fn input_segment(&self, a: u32, b: u32) -> Option<(u32, u32)> {
        let input = |v: u32| (v as usize) < self.n_input;
        match (input(a), input(b)) {
            (true, true) => Some((a.min(b), a.max(b))),
            (false, _) => self.on_segment.get(&a).copied(),
            (_, false) => self.on_segment.get(&b).copied(),
        }
    }

    /// Pushes the Steiner point of a bad triangle: its exact circumcentre,
    /// or (by default) the circumcentre computed in f64 from the f64
    /// shadows (within a few ulps of it; every later decision is exact on
    /// the point actually inserted), exact when the f64 formula fails.
    fn push_circumcentre(&mut self, tri: [u32; 3]) -> Result<Option<u32>, RefineError> {
        if self.opts.mode == Steiner::Rounded {
            let pts = self.t.points();
            let [a, b, c] = tri.map(|v| pts.approx(v).map(Ef::exact));
            if let Some((m, _)) = approx_geom::circumcentre(a, b, c) {
                if m[0].v.is_finite() && m[1].v.is_finite() {
                    return Ok(Some(self.t.push_point_f64(m[0].v, m[1].v)?));
                }
            }
        }
        let p = tri.map(|v| self.pt(v));
        let Some((c, _)) = circumcircle(&p[0], &p[1], &p[2]) else {
            return Ok(None);
        };
        let c = match self.opts.mode {
            Steiner::Exact => {
                use super::iterative::{point_bits, EXACT_LIMIT_BITS};
                self.exact_bits += point_bits(&c);
                self.largest_bits = self.largest_bits.max(point_bits(&c));
                if self.exact_bits > EXACT_LIMIT_BITS {
                    return Err(RefineError::ExactSizeLimit {
                        limit_bits: EXACT_LIMIT_BITS,
                        at: SizeLimitAt::Steiner {
                            inserted: self.steiner,
                            largest_bits: point_bits(&c),
                        },
                    });
                }
                c
            }
            Steiner::Rounded => Point::new(
                Rational::from_f64(to_f64_nearest(&c.x)).unwrap_or(c.x),
                Rational::from_f64(to_f64_nearest(&c.y)).unwrap_or(c.y),
            ),
        };
        Ok(Some(self.t.push_point(c)?))
    }

    /// The face slot of a triangle given by its vertices, if still a face.
    /// (Slots are reused by flips and splits: the vertices tell.)
    fn face_of(&self, f: u32, tri: [u32; 3]) -> Option<u32> {
        (self.t.in_domain(f) && self.t.face_vertices(f) == tri).then_some(f)
    }

    /// Queues what a new vertex v may have made bad or encroached.
    fn after_insert(&mut self, v: u32) {
        for f in self.t.faces_around(v) {
            let fv = self.t.face_vertices(f);
            if self.t.in_domain(f) {
                self.tris.push_back((f, fv));
            }
            for k in 0..3 {
                let (a, b) = (fv[k], fv[(k + 1) % 3]);
                if self.t.is_constrained_pair(a, b) {
                    self.segs.push_back((a, b, false));
                }
            }
        }
    }

    /// Whether the budget allows one more Steiner point.
    fn can_spend(&mut self) -> bool {
        if self.steiner >= self.opts.budget {
            self.budget_reached = true;
            return false;
        }
        true
    }

    /// Splits the subsegment a–b at its exact midpoint.
    fn split_segment(&mut self, a: u32, b: u32) -> Result<(), RefineError> {
        let (pa, pb) = (self.pt(a), self.pt(b));
        let t = self.split_parameter(a, b);
        let m = Point::new(
            Rational::from(&pb.x - &pa.x) * &t + &pa.x,
            Rational::from(&pb.y - &pa.y) * &t + &pa.y,
        );
        let v = self.t.push_point(m)?;
        if let Some(seg) = self.input_segment(a, b) {
            self.on_segment.insert(v, seg);
        }
        // The hint: near the segment's end a.
        let near = self.t.faces_around(a).first().copied().unwrap_or(0);
        match self.t.insert_point_near(v, near) {
            Location::Edge(_) => {}
            other => {
                return Err(RefineError::SplitPointLost {
                    a,
                    b,
                    found: format!("{other:?}"),
                })
            }
        }
        self.after_insert(v);
        Ok(())
    }

    /// Where to split the subsegment a–b, as the rational parameter t of
    /// a + t(b - a) (so the point is exactly on the segment): 1/2, or,
    /// when exactly one end is an input vertex, Ruppert's concentric
    /// shells: the power of two nearest to half the length measured from
    /// that vertex (kept in [1/4, 3/4]), so that splits near a small input
    /// angle stay on common circles about its apex and do not cascade.
    fn split_parameter(&self, a: u32, b: u32) -> Rational {
        let half = Rational::from((1, 2));
        let (ia, ib) = ((a as usize) < self.n_input, (b as usize) < self.n_input);
        if ia == ib {
            return half;
        }
        let (pa, pb) = (self.t.points().approx(a), self.t.points().approx(b));
        let len = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
        if !(len.is_finite() && len > 0.0) {
            return half;
        }
        let d = 2f64.powf((len / 2.0).log2().round());
        let from_a = (d / len).clamp(0.25, 0.75);
        let t = if ia { from_a } else { 1.0 - from_a };
        Rational::from_f64(t).unwrap_or(half)
    }

    /// Chew's second algorithm, after splitting a–b at its midpoint: every
    /// free Steiner point strictly inside the diametral circle of a–b is
    /// deleted (the constrained triangulation is repaired by
    /// `remove_free_vertex`), and the faces around are queued again.
    fn delete_in_diametral_circle(&mut self, a: u32, b: u32) {
        // Candidates: the vertices reached from a and b through vertices
        // inside the circle (the circle's inside is connected in the mesh).
        let mut stack: Vec<u32> = vec![a, b];
        let mut seen: std::collections::HashSet<u32, crate::mesh::delaunay::IdBuild> =
            Default::default();
        let mut doomed = Vec::new();
        while let Some(u) = stack.pop() {
            for w in self.t.neighbours(u) {
                if w == crate::mesh::dcel::GHOST || !seen.insert(w) || w == a || w == b {
                    continue;
                }
                if encroaches(self.t.points(), a, b, w) {
                    stack.push(w);
                    if (w as usize) >= self.n_input {
                        doomed.push(w);
                    }
                }
            }
        }
        for w in doomed {
            let link = self.t.neighbours(w);
            if self.t.remove_free_vertex(w) {
                self.steiner = self.steiner.saturating_sub(1);
                for u in link {
                    if u != crate::mesh::dcel::GHOST && self.t.is_vertex(u) {
                        for f in self.t.faces_around(u) {
                            if self.t.in_domain(f) {
                                self.tris.push_back((f, self.t.face_vertices(f)));
                            }
                        }
                    }
                }
            }
        }
    }

    /// Handles one bad triangle (face f): Some(true) its circumcentre was
    /// inserted, Some(false) the subsegments in its way were queued and the
    /// triangle waits, None neither is possible (the triangle is exempt).
    fn split_triangle(&mut self, f: u32, tri: [u32; 3]) -> Result<Option<bool>, RefineError> {
        let Some(v) = self.push_circumcentre(tri)? else {
            return Ok(None);
        };
        let Some((faces, walls)) = self.t.constrained_cavity(f, v) else {
            self.t.pop_point();
            return Ok(None);
        };
        let home = faces.iter().copied().find(|&g| self.t.face_contains(g, v));
        let visible = home.is_some();
        let mut blocking = Vec::new();
        for &e in &walls {
            let (a, b) = self.t.edge_ends(e);
            let beyond = self.t.points().orient(a, b, v) == Sign::Negative;
            let encroached = !self.opts.chew && encroaches(self.t.points(), a, b, v);
            if encroached || (!visible && beyond) {
                blocking.push((a, b));
            }
        }
        if !blocking.is_empty() {
            self.t.pop_point();
            for (a, b) in blocking {
                self.segs.push_back((a, b, true));
            }
            self.tris.push_back((f, tri));
            return Ok(Some(false));
        }
        if !visible {
            self.t.pop_point();
            return Ok(None);
        }
        match self.t.insert_point_near(v, home.unwrap_or(f)) {
            Location::Vertex(_) => Ok(None), // rounded onto a vertex
            _ => {
                self.after_insert(v);
                Ok(Some(true))
            }
        }
    }
}

/// Refines the constrained Delaunay triangulation of the graph.
pub fn ruppert(
    points: Vec<Point>,
    segments: &[(u32, u32)],
    holes: &[Point],
    opts: RuppertOptions,
    progress: impl FnMut(&Progress),
) -> Result<RuppertResult, RefineError> {
    ruppert_with(points, segments, holes, opts, Finish::Mesh, progress)
}

/// `ruppert`, building after the loop only what `finish` says (as
/// `resume_in_place`).
pub fn ruppert_with(
    points: Vec<Point>,
    segments: &[(u32, u32)],
    holes: &[Point],
    opts: RuppertOptions,
    finish: Finish,
    progress: impl FnMut(&Progress),
) -> Result<RuppertResult, RefineError> {
    let set = PointSet::from_points(points)?;
    let n_input = set.len();
    let mut t = Triangulation::constrained(set, segments)?;
    if opts.convex_hull || segments.is_empty() {
        t.constrain_hull();
    }
    let inside = t.checked_domain(holes, opts.convex_hull || segments.is_empty())?;
    t.track_domain(inside);
    refine_from(t, n_input, BTreeMap::new(), 0, opts, finish, progress)
}

/// Ruppert's loop once more on a refined mesh whose free points have moved
/// (smoothing, relocation): every subsegment and every triangle is queued
/// again, so that what the moves made bad or encroached is split. The
/// Steiner budget counts the points of the first run too.
pub fn resume(
    r: RuppertResult,
    opts: RuppertOptions,
    progress: impl FnMut(&Progress),
) -> Result<RuppertResult, RefineError> {
    resume_in_place(r, opts, Finish::Mesh, progress)
}

/// `resume` building after the loop only what `finish` says: a caller
/// that goes on moving the points leaves the result's `mesh` empty (its
/// points are copies it would rebuild) and, with `Finish::Nothing`, also
/// `below_bound` and its reasons.
pub fn resume_in_place(
    r: RuppertResult,
    opts: RuppertOptions,
    finish: Finish,
    progress: impl FnMut(&Progress),
) -> Result<RuppertResult, RefineError> {
    refine_from(
        r.triangulation,
        r.input_points,
        r.on_segment,
        r.steiner_points,
        opts,
        finish,
        progress,
    )
}

/// What `refine_from` builds after the loop.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Finish {
    /// The mesh (points and triangles) and the triangles left below the bound.
    Mesh,
    /// The triangles left below the bound only.
    BelowBound,
    /// Neither.
    Nothing,
}

/// The refinement loop on a constrained triangulation with its domain
/// tracked, every subsegment and domain triangle queued.
fn refine_from(
    t: Triangulation,
    n_input: usize,
    on_segment: BTreeMap<u32, (u32, u32)>,
    steiner: usize,
    opts: RuppertOptions,
    finish: Finish,
    mut progress: impl FnMut(&Progress),
) -> Result<RuppertResult, RefineError> {
    let twice_max = opts.max_area.as_ref().map(|m| {
        let t = Rational::from(m * 2u32);
        let f = Ef::rounded(to_f64_nearest(&t));
        (t, f)
    });
    let mut s = State {
        segs: VecDeque::new(),
        tris: VecDeque::new(),
        steiner,
        budget_reached: false,
        exact_bits: 0,
        largest_bits: 0,
        next_size_report: FIRST_SIZE_REPORT_BITS,
        twice_max,
        opts,
        t,
        n_input,
        on_segment,
    };
    s.segs.extend(
        s.t.constrained_edges()
            .into_iter()
            .map(|(a, b)| (a, b, false)),
    );
    let faces = s.t.domain_faces();
    s.tris
        .extend(faces.into_iter().map(|f| (f, s.t.face_vertices(f))));
    let mut exempt: BTreeMap<[u32; 3], &'static str> = BTreeMap::new();
    let mut reported = s.steiner;
    progress(&s.progress()); // the stage has begun
    'refine: loop {
        while let Some((a, b, forced)) = s.segs.pop_front() {
            if !s.t.is_constrained_pair(a, b) || s.t.half_edge(a, b).is_none() {
                continue; // already split
            }
            // Chew splits a subsegment only when a circumcentre lies beyond it.
            if !forced && (s.opts.chew || !s.encroached(a, b)) {
                continue;
            }
            if !s.can_spend() {
                break 'refine;
            }
            s.split_segment(a, b)?;
            if s.opts.chew {
                s.delete_in_diametral_circle(a, b);
            }
            s.steiner += 1;
        }
        let Some((f, tri)) = s.tris.pop_front() else {
            break;
        };
        let Some(f) = s.face_of(f, tri) else { continue };
        if s.bad(tri).is_none() || exempt.contains_key(&tri) {
            continue;
        }
        if !s.can_spend() {
            break;
        }
        match s.split_triangle(f, tri)? {
            Some(true) => s.steiner += 1,
            Some(false) => {}
            None => {
                exempt.insert(
                    tri,
                    "circumcentre not insertable (rounded onto a vertex or outside)",
                );
            }
        }
        if s.steiner >= reported + 4096 || s.exact_bits >= s.next_size_report {
            reported = s.steiner;
            while s.exact_bits >= s.next_size_report {
                s.next_size_report *= 2;
            }
            progress(&s.progress());
        }
    }
    // What remains below the bound, and why.
    let mut reasons: BTreeMap<&'static str, usize> = BTreeMap::new();
    let mut below = 0;
    let tris: Vec<[u32; 3]> = if finish == Finish::Nothing {
        Vec::new()
    } else {
        let faces = s.t.domain_faces();
        faces.iter().map(|&f| s.t.face_vertices(f)).collect()
    };
    for &tri in &tris {
        if !s.skinny(tri) {
            continue;
        }
        below += 1;
        let reason = if s.bad(tri).is_none() {
            "small input angle"
        } else if let Some(r) = exempt.get(&tri) {
            r
        } else {
            "Steiner budget reached"
        };
        *reasons.entry(reason).or_default() += 1;
    }
    let (points, tris) = if finish == Finish::Mesh {
        (
            (0..s.t.num_points() as u32).map(|v| s.pt(v)).collect(),
            tris,
        )
    } else {
        (Vec::new(), Vec::new())
    };
    Ok(RuppertResult {
        segments: s.t.constrained_edges(),
        steiner_points: s.steiner,
        below_bound: below,
        below_bound_reasons: reasons,
        budget_reached: s.budget_reached,
        input_points: n_input,
        on_segment: s.on_segment,
        mesh: Mesh {
            points,
            triangles: tris,
        },
        triangulation: s.t,
    })
}
