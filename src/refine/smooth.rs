//! Smoothing of a refined mesh: Lloyd's centroidal Voronoi iteration and
//! Chen's optimal Delaunay triangulation (ODT), on the constrained
//! Delaunay triangulation, with exact predicates throughout.
//!
//! One sweep visits the movable vertices in turn (Gauss–Seidel: each sees
//! the positions the earlier ones left) and moves each to its target:
//!
//! - **Lloyd**: the centroid of its Voronoi cell. For a vertex P of a
//!   Delaunay triangulation with link x_0..x_{k-1} (counter-clockwise) the
//!   cell is the polygon of the circumcentres c_j of (P, x_j, x_{j+1}), in
//!   that order. Where a limit edge x_j x_{j+1} is a segment, the cell is
//!   clipped by the segment's line (the domain's side, P's), as CGAL's
//!   `lloyd_optimize_mesh_2` clips cells by the domain. Its centroid by
//!   the shoelace formula, relative to P.
//! - **ODT** (Chen 2004): the mean of the circumcentres weighted by the
//!   triangles' areas, Σ|t_j| c_j / Σ|t_j|, the minimiser of the
//!   interpolation error of |x|² over the star.
//!
//! Targets are f64 points: floats choose where to go, never whether the
//! mesh is valid. The move itself (`Triangulation::relocate_free_vertex`)
//! is taken only when every triangle of the star stays positively
//! oriented (exact orientations; otherwise the step is halved, three
//! times at most), then Lawson's flips (exact incircle tests, never across
//! a segment) restore the constrained Delaunay triangulation. With bounds,
//! a move is taken only when every triangle of the moved star keeps the
//! angle bound (exact) and the area bound; a flip never lowers the
//! smallest angle of the two triangles it replaces, so the angle bound
//! holds after the flips too. Areas after flips, and everything Ruppert's
//! checks cover, are re-decided by the caller's final Ruppert pass
//! (`ruppert::resume`).

use super::area_cap::capped_offset;
use super::quality::AngleBound;
use crate::exact::{to_f64_nearest, Ef, Sign};
use crate::geom::predicates::orient_rational;
use crate::mesh::Triangulation;
use rug::Rational;

/// How many sweeps of which smoother, and how far each move goes.
#[derive(Clone, Copy, Debug)]
pub struct Sweeps {
    pub smoother: Smoother,
    pub count: usize,
    /// A vertex is first tried at p + ω·(target − p) (then halved, see
    /// `step`). ω = 1 is the plain iteration; ω > 1 over-relaxes it, which
    /// converges in fewer sweeps (Gauss–Seidel SOR on the fixed-point
    /// map; `StableOptions::relaxation`).
    pub relaxation: f64,
    /// When given, each target (after ω) is moved to the nearest point at
    /// which the star's triangles have at most this area and the vertex
    /// encroaches on no subsegment of its link (`area_cap::capped_offset`;
    /// f64, a target), and taken with ω = 1.
    pub area_cap: Option<f64>,
}

impl Sweeps {
    /// `count` plain sweeps (ω = 1) of `smoother`.
    pub fn plain(smoother: Smoother, count: usize) -> Sweeps {
        Sweeps {
            smoother,
            count,
            relaxation: 1.0,
            area_cap: None,
        }
    }
}

/// Which target a vertex moves to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Smoother {
    /// The centroid of the vertex's Voronoi cell (clipped by segments).
    Lloyd,
    /// The area-weighted mean of the circumcentres of its triangles.
    Odt,
}

impl Smoother {
    pub fn name(self) -> &'static str {
        match self {
            Smoother::Lloyd => "lloyd",
            Smoother::Odt => "odt",
        }
    }
}

/// The quality bounds a move must keep: a minimum angle (exact) and
/// optionally a maximum area.
#[derive(Clone, Debug)]
pub struct Bounds {
    pub angle: AngleBound,
    /// Twice the area bound, exactly and as an f64 enclosure.
    twice_max: Option<(Rational, Ef)>,
}

impl Bounds {
    pub fn new(angle: AngleBound, max_area: Option<&Rational>) -> Bounds {
        let twice_max = max_area.map(|m| {
            let t = Rational::from(m * 2u32);
            let f = Ef::rounded(to_f64_nearest(&t));
            (t, f)
        });
        Bounds { angle, twice_max }
    }

    /// The area bound in f64 (nearest), when there is one: a target's cap.
    pub fn max_area_f64(&self) -> Option<f64> {
        self.twice_max.as_ref().map(|(_, f)| f.v / 2.0)
    }

    /// Twice the area bound, exactly.
    pub fn twice_max_exact(&self) -> Option<&Rational> {
        self.twice_max.as_ref().map(|(m, _)| m)
    }

    /// Whether every domain triangle around v keeps the bounds.
    pub fn star_kept(&self, t: &Triangulation, v: u32) -> bool {
        t.faces_around(v)
            .into_iter()
            .filter(|&f| t.in_domain(f))
            .all(|f| !self.broken(t, t.face_vertices(f)))
    }

    /// Whether triangle `tri` (counter-clockwise) of `t` breaks the bounds:
    /// an angle below the bound that does not lie between two segments (a
    /// small input angle, which no move can mend), or twice its area above
    /// twice the bound. The filter decides first, rationals when it cannot.
    pub fn broken(&self, t: &Triangulation, tri: [u32; 3]) -> bool {
        let pts = t.points();
        if let Some((m, mf)) = &self.twice_max {
            let [a, b, c] = tri.map(|v| pts.ef(v));
            let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            let large = match (cross - *mf).sign() {
                Some(s) => s == Sign::Positive,
                None => {
                    let p = tri.map(|v| pts.point(v));
                    orient_rational(&p[0], &p[1], &p[2]) > *m
                }
            };
            if large {
                return true;
            }
        }
        (0..3).any(|k| {
            let (w, x, y) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
            let below = self
                .angle
                .angle_below_filtered(pts.ef(w), pts.ef(x), pts.ef(y))
                .unwrap_or_else(|| {
                    self.angle
                        .angle_below_exact(&pts.point(w), &pts.point(x), &pts.point(y))
                });
            below && !(t.is_constrained_pair(w, x) && t.is_constrained_pair(w, y))
        })
    }
}

/// What a smoothing run did.
#[derive(Clone, Debug, Default)]
pub struct SmoothReport {
    pub sweeps: usize,
    /// Moves taken, over all sweeps.
    pub moved: usize,
    /// Targets refused because no step towards them kept the star valid.
    pub outside_kernel: usize,
    /// Targets refused because a triangle would break the bounds.
    pub refused_bounds: usize,
    /// Visits skipped because the vertex and its neighbours had settled.
    pub skipped: usize,
    /// Slides of vertices inside segments, over all sweeps.
    pub slid: usize,
    /// The largest step of the last sweep, relative to the vertex's
    /// shortest edge (display: how far from converged).
    pub last_step: f64,
}

impl SmoothReport {
    /// Adds another run's counts (moves, refusals, skips, slides).
    pub fn absorb(&mut self, o: &SmoothReport) {
        self.moved += o.moved;
        self.outside_kernel += o.outside_kernel;
        self.refused_bounds += o.refused_bounds;
        self.skipped += o.skipped;
        self.slid += o.slid;
    }
}

/// The target of vertex v (with its counter-clockwise link), as an offset
/// from v's position; `None` when a circumcentre cannot be formed.
/// `cells`: scratch space for Lloyd's cell (its contents are replaced).
pub fn target_offset(
    t: &Triangulation,
    v: u32,
    link: &[u32],
    smoother: Smoother,
    cells: &mut Vec<[f64; 2]>,
) -> Option<[f64; 2]> {
    let pts = t.points();
    let p = pts.approx(v);
    let rel = |u: u32| {
        let a = pts.approx(u);
        [a[0] - p[0], a[1] - p[1]]
    };
    let k = link.len();
    cells.clear();
    let (mut sw, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for j in 0..k {
        let (a, b) = (rel(link[j]), rel(link[(j + 1) % k]));
        // The circumcentre of (0, a, b) in plain f64: a target, not a decision.
        let den = 2.0 * (a[0] * b[1] - a[1] * b[0]);
        let (a2, b2) = (a[0] * a[0] + a[1] * a[1], b[0] * b[0] + b[1] * b[1]);
        let c = [(b[1] * a2 - a[1] * b2) / den, (a[0] * b2 - b[0] * a2) / den];
        if !(c[0].is_finite() && c[1].is_finite()) {
            return None;
        }
        match smoother {
            Smoother::Odt => {
                let w = a[0] * b[1] - a[1] * b[0];
                sw += w;
                sx += w * c[0];
                sy += w * c[1];
            }
            Smoother::Lloyd => cells.push(c),
        }
    }
    if smoother == Smoother::Lloyd {
        for j in 0..k {
            let (x, y) = (link[j], link[(j + 1) % k]);
            if t.is_constrained_pair(x, y) {
                *cells = clip_left(cells, rel(x), rel(y));
            }
        }
        let n = cells.len();
        for j in 0..n {
            let (a, b) = (cells[j], cells[(j + 1) % n]);
            let w = a[0] * b[1] - a[1] * b[0];
            sw += w;
            sx += w * (a[0] + b[0]);
            sy += w * (a[1] + b[1]);
        }
        sw *= 3.0;
    }
    let q = [sx / sw, sy / sw];
    (sw > 0.0 && q[0].is_finite() && q[1].is_finite()).then_some(q)
}

/// The polygon clipped to the closed half-plane left of the line a → b
/// (Sutherland–Hodgman, f64: a smoothing target, not a decision).
fn clip_left(poly: &[[f64; 2]], a: [f64; 2], b: [f64; 2]) -> Vec<[f64; 2]> {
    let side = |p: [f64; 2]| (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    let mut out = Vec::with_capacity(poly.len() + 1);
    for j in 0..poly.len() {
        let (p, q) = (poly[j], poly[(j + 1) % poly.len()]);
        let (sp, sq) = (side(p), side(q));
        if sp >= 0.0 {
            out.push(p);
        }
        if (sp >= 0.0) != (sq >= 0.0) {
            let s = sp / (sp - sq);
            out.push([p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]);
        }
    }
    out
}

/// The shortest edge at v (f64, display and scale): the square root of the
/// smallest squared length.
pub fn shortest_edge(t: &Triangulation, v: u32, link: &[u32]) -> f64 {
    nearest(t, v, link.iter().copied())
}

/// [`shortest_edge`] with v's link read from the mesh (no allocation).
pub fn shortest_edge_at(t: &Triangulation, v: u32) -> f64 {
    let d = t.dcel();
    nearest(t, v, d.outgoing(v).map(|e| d.dest(e)))
}

/// The distance (f64) from v to the nearest of `link`, GHOST left out.
fn nearest(t: &Triangulation, v: u32, link: impl Iterator<Item = u32>) -> f64 {
    let pts = t.points();
    let p = pts.approx(v);
    link.filter(|&u| u != crate::mesh::dcel::GHOST)
        .map(|u| {
            let a = pts.approx(u);
            let (dx, dy) = (a[0] - p[0], a[1] - p[1]);
            dx * dx + dy * dy
        })
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}

/// Moves v towards `offset` (halving the step up to three times until the
/// star stays valid and, with bounds, keeps them). Returns the step taken
/// (as a fraction of the offset), or why none was.
fn step(
    t: &mut Triangulation,
    v: u32,
    offset: [f64; 2],
    relaxation: f64,
    bounds: Option<&Bounds>,
    flips: bool,
) -> Result<f64, Refusal> {
    use crate::mesh::delaunay::Relocated;
    if !t.points().is_f64(v) {
        // An exact point (--exact) is not moved: trying positions writes
        // doubles over it, which would lose its exact value.
        return Err(Refusal::Kernel);
    }
    let p = t.points().approx(v);
    let mut f = relaxation;
    let mut refusal = Refusal::Kernel;
    for _ in 0..4 {
        let q = [p[0] + f * offset[0], p[1] + f * offset[1]];
        if q != p {
            if let Some(bounds) = bounds {
                // Decide the bounds on the star with v at q before moving.
                match star_at(t, v, q, bounds) {
                    None => {}
                    Some(Refusal::Kernel) => {
                        f *= 0.5;
                        continue;
                    }
                    Some(r) => {
                        refusal = r;
                        f *= 0.5;
                        continue;
                    }
                }
            }
            match t.relocate_free_vertex_with(v, q, flips) {
                Relocated::Moved => return Ok(f),
                Relocated::NeedsFlips => return Err(Refusal::Flips),
                Relocated::Refused => {}
            }
        }
        f *= 0.5;
    }
    Err(refusal)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Refusal {
    Kernel,
    Bounds,
    /// The move needs flips, which the run does not make (`apart`).
    Flips,
}

/// With v (an f64 point) at q: `None` when the star is valid and keeps the bounds, else
/// why not (v is put back either way).
fn star_at(t: &mut Triangulation, v: u32, q: [f64; 2], bounds: &Bounds) -> Option<Refusal> {
    let old = t.points().approx(v);
    t.set_point_f64(v, q).ok()?;
    let mut verdict = None;
    for f in t.faces_around(v) {
        let tri = t.face_vertices(f);
        if t.points().orient(tri[0], tri[1], tri[2]) != Sign::Positive {
            verdict = Some(Refusal::Kernel);
            break;
        }
        if t.in_domain(f) && bounds.broken(t, tri) {
            verdict = Some(Refusal::Bounds);
        }
    }
    t.set_point_f64(v, old).expect("the old position is finite");
    verdict
}

/// A number in [-1, 1) from (seed, v, k), the same on every run (SplitMix64's
/// finaliser on a combination of the three).
fn unit_noise(seed: u64, v: u32, k: u32) -> f64 {
    let mut z = seed
        .wrapping_add(u64::from(v).wrapping_mul(0x9E37_79B9_7F4A_7C15))
        .wrapping_add(u64::from(k).wrapping_mul(0xD1B5_4A32_D192_ED03));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// Breaks the ties of an exact mesh on purpose: every movable vertex is
/// moved by a seeded offset of at most `amplitude` times its shortest edge
/// in each coordinate (halved while the star would not stay valid), with
/// Lawson's flips after each move. A grid node of an exact mesh is a fixed
/// point of Lloyd's and ODT's iterations (its cell is symmetric about it)
/// and cocircular with its neighbours; a floating-point mesher leaves such
/// ties to rounding noise, an exact one must break them itself. Returns the
/// number of vertices moved.
pub fn jitter(t: &mut Triangulation, movable: &[u32], amplitude: f64, seed: u64) -> usize {
    let (mut moved, mut link) = (0, Vec::new());
    for &v in movable {
        t.neighbours_into(v, &mut link);
        let l = shortest_edge(t, v, &link);
        let offset = [
            amplitude * l * unit_noise(seed, v, 0),
            amplitude * l * unit_noise(seed, v, 1),
        ];
        moved += usize::from(step(t, v, offset, 1.0, None, true).is_ok());
    }
    moved
}

/// A vertex whose step, and every neighbour's, stayed below this share of
/// its shortest edge in the last sweep is settled: the next sweep skips it
/// (its target has barely moved). Measured on the study's domains: the
/// quantiles of ρ/ℓ move by under 0.005 against visiting every vertex.
pub const SETTLED: f64 = 1e-3;

/// Slides vertex v, inside a segment between its segment neighbours a and
/// b, towards (a + 2v + b)/4: Lloyd's iteration on the segment (v's cell
/// on it runs from the middle of a–v to the middle of v–b). The point is
/// exact and on the segment (an affine combination of collinear points),
/// rounded to doubles when that stays exactly on the line; the step is
/// halved, three times at most, until the connectivity is kept
/// (`Triangulation::move_keeping_connectivity`) and, with bounds, the star
/// keeps them. Returns whether v moved.
pub fn slide_along_segment(t: &mut Triangulation, v: u32, bounds: Option<&Bounds>) -> bool {
    use crate::exact::to_f64_nearest;
    use crate::geom::Point;
    let Some((a, b)) = crate::stability::slide::segment_ends(t, v) else {
        return false;
    };
    let (pa, pb, pv) = (
        t.points().point(a),
        t.points().point(b),
        t.points().point(v),
    );
    let mut q = Point::new(
        (Rational::from(&pa.x + &pb.x) + Rational::from(&pv.x * 2u32)) / 4u32,
        (Rational::from(&pa.y + &pb.y) + Rational::from(&pv.y * 2u32)) / 4u32,
    );
    for _ in 0..4 {
        let rounded = Rational::from_f64(to_f64_nearest(&q.x))
            .zip(Rational::from_f64(to_f64_nearest(&q.y)))
            .map(|(x, y)| Point::new(x, y))
            .filter(|r| orient_rational(&pa, &pb, r) == 0);
        let target = rounded.unwrap_or_else(|| q.clone());
        if t.move_keeping_connectivity(v, target) {
            if bounds.is_none_or(|bd| bd.star_kept(t, v)) {
                return true;
            }
            t.move_point(v, pv.clone())
                .expect("the old position was a point");
        }
        q = Point::new(
            Rational::from(&q.x + &pv.x) / 2u32,
            Rational::from(&q.y + &pv.y) / 2u32,
        );
    }
    false
}

/// `iterations` Gauss–Seidel sweeps of `smoother` over the movable
/// vertices (free f64 vertices: not on a segment or the hull; others are
/// skipped), settled vertices left out (`SETTLED`); after each sweep the
/// `sliding` vertices (inside segments) slide along them
/// (`slide_along_segment`). `progress(sweep, iterations)` after each sweep.
pub fn smooth(
    t: &mut Triangulation,
    movable: &[u32],
    sliding: &[u32],
    plan: Sweeps,
    bounds: Option<&Bounds>,
    mut progress: impl FnMut(usize, usize),
) -> SmoothReport {
    let mut state = SweepState {
        rep: SmoothReport::default(),
        // The last sweep (plus one) in which each vertex moved by SETTLED·ℓ or more.
        stirred: vec![0u32; t.num_points()],
        largest: 0.0,
        moved: Vec::new(),
    };
    for &v in movable {
        state.stirred[v as usize] = 1;
    }
    for sweep in 0..plan.count {
        let pass = Pass {
            plan: &plan,
            bounds,
            sweep: sweep as u32,
        };
        state.largest = 0.0;
        if movable.len() >= super::apart::APART_FROM {
            pass.apart(t, movable, &mut state);
        } else {
            pass.run(t, movable, &mut state, true);
        }
        for &v in sliding {
            state.rep.slid += usize::from(slide_along_segment(t, v, bounds));
        }
        state.rep.sweeps = sweep + 1;
        state.rep.last_step = state.largest;
        progress(sweep + 1, plan.count);
    }
    state.rep
}

/// What a sweep's visits write besides the mesh.
struct SweepState {
    rep: SmoothReport,
    stirred: Vec<u32>,
    /// The largest step of the sweep so far, relative to the shortest edge.
    largest: f64,
    /// The vertices moved by a run of `Pass::apart` (else empty).
    moved: Vec<u32>,
}

/// One sweep's plan.
struct Pass<'a> {
    plan: &'a Sweeps,
    bounds: Option<&'a Bounds>,
    sweep: u32,
}

impl Pass<'_> {
    /// Visits `nodes` in order (Gauss–Seidel). With `flips` false a move
    /// that needs flips is not made and the node is returned, to be visited
    /// again after (`apart`); the moved vertices are then listed in
    /// `state.moved`.
    fn run(
        &self,
        t: &mut Triangulation,
        nodes: &[u32],
        state: &mut SweepState,
        flips: bool,
    ) -> Vec<u32> {
        let (mut link, mut cells, mut put_off) = (Vec::new(), Vec::new(), Vec::new());
        let (plan, s, rep) = (self.plan, self.sweep, &mut state.rep);
        let stirred = &mut state.stirred;
        for &v in nodes {
            t.neighbours_into(v, &mut link);
            let recent = |u: u32| stirred.get(u as usize).is_some_and(|&k| k >= s);
            if !recent(v) && !link.iter().any(|&u| recent(u)) {
                rep.skipped += 1;
                continue;
            }
            let Some(offset) = target_offset(t, v, &link, plan.smoother, &mut cells) else {
                continue;
            };
            let (offset, relaxation) = match plan.area_cap {
                None => (offset, plan.relaxation),
                Some(cap) => {
                    match capped_offset(t, v, &link, offset.map(|o| o * plan.relaxation), cap) {
                        Some(o) => (o, 1.0),
                        None => {
                            rep.refused_bounds += 1;
                            continue;
                        }
                    }
                }
            };
            let l = shortest_edge(t, v, &link);
            match step(t, v, offset, relaxation, self.bounds, flips) {
                Ok(f) => {
                    rep.moved += 1;
                    let d = f * (offset[0] * offset[0] + offset[1] * offset[1]).sqrt() / l;
                    state.largest = state.largest.max(d);
                    if d >= SETTLED {
                        stirred[v as usize] = s + 1;
                    }
                    if !flips {
                        state.moved.push(v);
                    }
                }
                Err(Refusal::Kernel) => rep.outside_kernel += 1,
                Err(Refusal::Bounds) => rep.refused_bounds += 1,
                Err(Refusal::Flips) => put_off.push(v),
            }
        }
        put_off
    }

    /// The sweep as two runs at once (`apart`): a visit reads positions
    /// within two edges (its star's far vertices) and the settled marks of
    /// its link, and writes its own position and mark; the runs make no
    /// flip, so the connectivity is kept until the band pass, which visits
    /// the band and the put-off nodes in the sweep's order, flips allowed.
    fn apart(&self, t: &mut Triangulation, movable: &[u32], state: &mut SweepState) {
        let split = super::apart::apart(t, movable, 2);
        let mut other = SweepState {
            rep: SmoothReport::default(),
            stirred: state.stirred.clone(),
            largest: 0.0,
            moved: Vec::new(),
        };
        let mut other_t = t.clone();
        let (put_off, other_put_off) = rayon::join(
            || self.run(t, &split.first, state, false),
            || self.run(&mut other_t, &split.second, &mut other, false),
        );
        for &v in &other.moved {
            t.set_point_f64(v, other_t.points().approx(v))
                .expect("a finite point of the other run");
        }
        state.absorb(&other);
        let mut later = vec![false; t.num_points()];
        for v in split.band.into_iter().chain(put_off).chain(other_put_off) {
            later[v as usize] = true;
        }
        let band: Vec<u32> = movable
            .iter()
            .copied()
            .filter(|&v| later[v as usize])
            .collect();
        self.run(t, &band, state, true);
    }
}

impl SweepState {
    /// Takes in another run's writes (its marks from the same state, its
    /// counts from 0): the counts added, the marks the later of the two
    /// (they only rise).
    fn absorb(&mut self, o: &SweepState) {
        self.rep.absorb(&o.rep);
        for (m, x) in self.stirred.iter_mut().zip(&o.stirred) {
            *m = (*m).max(*x);
        }
        self.largest = self.largest.max(o.largest);
        self.moved.clear();
    }
}
