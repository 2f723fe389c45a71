//! Stability-aware refinement: Ruppert's mesh made stable, every bound
//! kept, every decision exact.
//!
//! Why Ruppert alone is not stable: on an axis-parallel domain its exact
//! Steiner points form dyadic grids of right isosceles triangles, where
//! every node is cocircular with its neighbours (ρ = 0: the free region
//! has no interior, no move keeps the connectivity). A floating-point
//! mesher breaks these ties by rounding noise; an exact one must break
//! them on purpose. And a relocation that raises one node's ρ lowers some
//! neighbours', which one pass never repairs.
//!
//! The stages (`stable_refine`):
//!
//! 1. **Ruppert** with the requested angle and area bounds.
//! 2. **Smoothing** (`smooth`, Lloyd by default) of the free Steiner
//!    points, bounds not enforced, after a seeded offset of each by at most
//!    a fifth of its shortest edge (`smooth::jitter`: a grid node is a
//!    fixed point of Lloyd's iteration): it moves the nodes off the grid
//!    towards a centroidal Voronoi tessellation, whose triangles are close
//!    to equilateral (every spoke far from cocircular). Connectivity
//!    changes by exact flips.
//! 3. **Repair**: Ruppert's loop again (`ruppert::resume`) splits what the
//!    smoothing made encroached, skinny or too large.
//! 4. **Bounded smoothing**: more sweeps in which a move is taken only when
//!    its star keeps the bounds; then Ruppert's loop once more, so that
//!    every bound is re-decided exactly on the final points.
//! 5. **Polish** (`polish`): rounds over the fifth of the free nodes of
//!    least ρ/ℓ (ℓ the shortest edge at the node; visited in Hilbert
//!    order, Gauss–Seidel), each relocated inside its own
//!    free region (certified LEC, or CG) — so the connectivity and with it
//!    the constrained Delaunay property are kept — when its star keeps the
//!    bounds (exact) and the minimum of ρ/ℓ over the node and every node
//!    whose constraints it enters (its link and its far vertices) certainly
//!    rises. Each accepted move raises that local minimum, so a round
//!    never lowers the smallest ρ/ℓ of the nodes it touches. Then every
//!    Steiner point inside a segment slides to the middle of its free
//!    interval along the segment (`stability::slide`; an exact point of the
//!    segment, a double one where the segment allows), on the same
//!    conditions.
//!
//! Guarantees (`proofs/stable-refinement.md`): the output is Ruppert's
//! output for its own points (stage 4 ends with Ruppert's loop, stage 5
//! keeps connectivity and bounds), so every property Ruppert's checks
//! decide holds exactly; every stage ends (a fixed number of sweeps and
//! rounds, and Ruppert's loop under its budget).

use super::ruppert::{resume, ruppert, RuppertOptions, RuppertResult};
use super::smooth::{jitter, shortest_edge, smooth, Bounds, SmoothReport, Smoother};
use super::Mesh;
use crate::geom::Point;
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use crate::stability::radius::{stability_radii, stability_radius_bounds};
use crate::stability::relocate::{relocate, Method, Options};
use crate::stability::slide::{segment_ends, slide_in, Slide};
use rug::Rational;
use std::collections::BTreeMap;

/// The tie-breaking offset before smoothing, relative to the shortest
/// edge (`smooth::jitter`), and its seed.
const JITTER: f64 = 0.2;
const JITTER_SEED: u64 = 0x5AD2;

/// How the stable refinement runs.
#[derive(Clone, Copy, Debug)]
pub struct StableOptions {
    pub smoother: Smoother,
    /// Sweeps of free smoothing (stage 2).
    pub sweeps: usize,
    /// Sweeps of bounded smoothing (stage 4).
    pub bounded_sweeps: usize,
    /// Relocation of the polish (stage 5).
    pub relocate: Method,
    /// Polish rounds (stage 5).
    pub polish_rounds: usize,
    /// Share of the free nodes, lowest ρ/ℓ first, visited per round.
    pub polish_share: f64,
    /// Move the input's free points too (those on no segment), not only the
    /// Steiner points: to smooth a given mesh (its `.poly`).
    pub move_input: bool,
}

/// A baseline smoothing run (`smooth_refine`).
#[derive(Clone, Copy, Debug)]
pub struct Smoothing {
    pub smoother: Smoother,
    pub sweeps: usize,
    /// As `StableOptions::move_input`.
    pub move_input: bool,
    /// Steiner points inside segments slide along them after each sweep
    /// (`smooth::slide_along_segment`; else they stay fixed).
    pub slide: bool,
}

impl Default for StableOptions {
    fn default() -> StableOptions {
        StableOptions {
            smoother: Smoother::Lloyd,
            sweeps: 60,
            bounded_sweeps: 10,
            relocate: Method::Lec,
            polish_rounds: 5,
            polish_share: 0.2,
            move_input: false,
        }
    }
}

/// What the polish did.
#[derive(Clone, Debug, Default)]
pub struct PolishReport {
    pub rounds: usize,
    /// Nodes visited, over all rounds.
    pub tried: usize,
    /// Relocations kept.
    pub moved: usize,
    /// Targets refused because a triangle would break the bounds.
    pub refused_quality: usize,
    /// Targets refused because the local minimum of ρ/ℓ would not surely rise.
    pub refused_neighbours: usize,
    /// Visits skipped: the node's last try was refused and nothing that
    /// decides it has moved since (`Freshness`).
    pub unchanged: usize,
    /// Boundary Steiner points slid along their segment (visits, moves).
    pub slides_tried: usize,
    pub slides: usize,
    /// Wall seconds of the relocations and of the slides (display).
    pub seconds: [f64; 2],
}

/// What the stable refinement did, stage by stage.
#[derive(Clone, Debug, Default)]
pub struct StableReport {
    /// Vertices after Ruppert (stage 1).
    pub ruppert_vertices: usize,
    pub smoothing: SmoothReport,
    pub bounded: SmoothReport,
    /// Steiner points the repair passes added (stages 3 and 4).
    pub repair_points: usize,
    pub polish: PolishReport,
    /// The free Steiner points after Ruppert and their radii (lower ends).
    pub ruppert_free: Vec<u32>,
    pub rho_before: Vec<f64>,
    /// The free Steiner points of the result and their radii (lower ends).
    pub vertices: Vec<u32>,
    pub rho_after: Vec<f64>,
    /// Nodes off the boundary whose ρ is certainly 0 at the end, and why.
    pub zero: Vec<(u32, &'static str)>,
    /// Wall seconds per stage, in order (display).
    pub stage_seconds: Vec<(&'static str, f64)>,
}

/// [min, median, mean] of some radii (display); zeros when empty.
pub fn summary(v: &[f64]) -> [f64; 3] {
    let mut w = v.to_vec();
    w.sort_by(f64::total_cmp);
    let mean = w.iter().sum::<f64>() / w.len().max(1) as f64;
    [
        w.first().copied().unwrap_or(0.0),
        w.get(w.len() / 2).copied().unwrap_or(0.0),
        mean,
    ]
}

/// Whether v is off the boundary: a vertex on no segment and not on the hull.
pub fn off_boundary(t: &Triangulation, v: u32) -> bool {
    t.is_vertex(v) && {
        let nb = t.neighbours(v);
        !nb.contains(&GHOST) && nb.iter().all(|&w| !t.is_constrained_pair(v, w))
    }
}

/// The Steiner points inside segments (they can slide along them).
fn on_segments(r: &RuppertResult) -> Vec<u32> {
    let t = &r.triangulation;
    (r.input_points as u32..t.num_points() as u32)
        .filter(|&v| t.is_vertex(v) && segment_ends(t, v).is_some())
        .collect()
}

/// The free Steiner points (with `move_input`, every free point): those off
/// the boundary, in Hilbert
/// order (sweeps over them then read nearby stars one after the other: at
/// 5·10⁵ points, in Ruppert's insertion order, most stars were cache misses).
fn free_steiner(r: &RuppertResult, move_input: bool) -> Vec<u32> {
    let t = &r.triangulation;
    let first = if move_input { 0 } else { r.input_points as u32 };
    let ids: Vec<u32> = (first..t.num_points() as u32)
        .filter(|&v| off_boundary(t, v))
        .collect();
    crate::mesh::order::hilbert_sorted(t.points().approx_all(), &ids)
}

fn lower_radii(t: &Triangulation, vs: &[u32]) -> Vec<f64> {
    let radii = stability_radii(t);
    vs.iter()
        .map(|&v| radii.of(v).map(|r| r.0[0]).unwrap_or(0.0))
        .collect()
}

/// The mesh the result carries, rebuilt from its triangulation (after
/// moves and flips).
fn refresh(r: &mut RuppertResult) {
    let t = &r.triangulation;
    r.mesh = Mesh {
        points: (0..t.num_points() as u32)
            .map(|v| t.points().point(v))
            .collect(),
        triangles: t
            .domain_faces()
            .into_iter()
            .map(|f| t.face_vertices(f))
            .collect(),
    };
}

/// Ruppert, then `sweeps` sweeps of `smoother` over the free Steiner
/// points (the baseline smoothers: the bounds are not enforced, and the
/// triangles that break them afterwards are counted in `below_bound`,
/// decided exactly).
pub fn smooth_refine(
    points: Vec<Point>,
    segments: &[(u32, u32)],
    holes: &[Point],
    opts: RuppertOptions,
    run: Smoothing,
    mut progress: impl FnMut(&str, usize, usize),
) -> Result<(RuppertResult, SmoothReport), String> {
    let Smoothing {
        smoother,
        sweeps,
        move_input,
        slide,
    } = run;
    let bounds = Bounds::new(opts.bound.clone(), opts.max_area.as_ref());
    let mut r = ruppert(points, segments, holes, opts, |s, n| {
        progress("ruppert", s, n)
    })?;
    let free = free_steiner(&r, move_input);
    let sliding = if slide { on_segments(&r) } else { Vec::new() };
    jitter(&mut r.triangulation, &free, JITTER, JITTER_SEED);
    let rep = smooth(
        &mut r.triangulation,
        &free,
        &sliding,
        smoother,
        sweeps,
        None,
        |k, n| progress(smoother.name(), k, n),
    );
    refresh(&mut r);
    let t = &r.triangulation;
    let broken = r
        .mesh
        .triangles
        .iter()
        .filter(|&&tri| bounds.broken(t, tri))
        .count();
    r.below_bound = broken;
    r.below_bound_reasons = BTreeMap::new();
    if broken > 0 {
        r.below_bound_reasons
            .insert("moved by smoothing (no refinement after it)", broken);
    }
    Ok((r, rep))
}

/// The stable refinement (see the module's documentation).
pub fn stable_refine(
    points: Vec<Point>,
    segments: &[(u32, u32)],
    holes: &[Point],
    opts: RuppertOptions,
    so: StableOptions,
    mut progress: impl FnMut(&str, usize, usize),
) -> Result<(RuppertResult, StableReport), String> {
    let bounds = Bounds::new(opts.bound.clone(), opts.max_area.as_ref());
    let mut clock = std::time::Instant::now();
    let mut lap = |rep: &mut StableReport, stage: &'static str| {
        rep.stage_seconds
            .push((stage, clock.elapsed().as_secs_f64()));
        clock = std::time::Instant::now();
    };
    let mut r = ruppert(points, segments, holes, opts.clone(), |s, n| {
        progress("ruppert", s, n)
    })?;
    let mut rep = StableReport {
        ruppert_vertices: r.mesh.vertex_count(),
        ruppert_free: free_steiner(&r, so.move_input),
        ..Default::default()
    };
    lap(&mut rep, "ruppert");
    rep.rho_before = lower_radii(&r.triangulation, &rep.ruppert_free);
    // Stage 2: free smoothing.
    let free = rep.ruppert_free.clone();
    jitter(&mut r.triangulation, &free, JITTER, JITTER_SEED);
    rep.smoothing = smooth(
        &mut r.triangulation,
        &free,
        &[],
        so.smoother,
        so.sweeps,
        None,
        |k, n| progress(so.smoother.name(), k, n),
    );
    lap(&mut rep, "smoothing");
    // Stage 3: repair.
    let before = r.steiner_points;
    r = resume(r, opts.clone(), |s, n| progress("repair", s, n))?;
    lap(&mut rep, "repair");
    // Stage 4: bounded smoothing, then Ruppert's loop on the final points.
    let free = free_steiner(&r, so.move_input);
    rep.bounded = smooth(
        &mut r.triangulation,
        &free,
        &[],
        so.smoother,
        so.bounded_sweeps,
        Some(&bounds),
        |k, n| progress("bounded smoothing", k, n),
    );
    lap(&mut rep, "bounded smoothing");
    r = resume(r, opts, |s, n| progress("repair", s, n))?;
    rep.repair_points = r.steiner_points - before;
    lap(&mut rep, "repair");
    // Stage 5: polish.
    let free = free_steiner(&r, so.move_input);
    let on_segments = on_segments(&r);
    rep.polish = polish(
        &mut r.triangulation,
        &free,
        &on_segments,
        &bounds,
        so,
        |k, n| progress("polish", k, n),
    );
    lap(&mut rep, "polish");
    refresh(&mut r);
    rep.vertices = free_steiner(&r, so.move_input);
    rep.rho_after = lower_radii(&r.triangulation, &rep.vertices);
    rep.zero = zero_radius_nodes(&r);
    lap(&mut rep, "report");
    Ok((r, rep))
}

/// Nodes off the boundary whose stability radius is certainly 0 (the upper
/// end of its enclosure is 0), with the reason no stage moved them.
fn zero_radius_nodes(r: &RuppertResult) -> Vec<(u32, &'static str)> {
    let t = &r.triangulation;
    let radii = stability_radii(t);
    (0..t.num_points() as u32)
        .filter(|&v| off_boundary(t, v))
        .filter(|&v| radii.of(v).is_some_and(|([_, hi], _)| hi == 0.0))
        .map(|v| {
            let why = if (v as usize) < r.input_points {
                "an input point (never moved)"
            } else if !t.points().is_f64(v) {
                "an exact Steiner point (--exact; not moved)"
            } else {
                "no move kept the bounds"
            };
            (v, why)
        })
        .collect()
}

/// Certified bounds on ρ/ℓ from certified bounds [lo, hi] on ρ and ℓ
/// computed in f64 (every operation of ℓ — two differences, two squares, a
/// sum, a square root — and the quotient within a relative 2⁻⁵² of its
/// exact value, so the factors 1 ± 2⁻⁴⁸ cover them).
fn over_length(lo: f64, hi: f64, l: f64) -> Option<[f64; 2]> {
    const M: f64 = 1.0 / (1u64 << 48) as f64;
    (l > 0.0 && l.is_finite()).then(|| [lo / l * (1.0 - M), hi / l * (1.0 + M)])
}

/// Certified bounds on ρ/ℓ at node v off the boundary.
fn scaled_radius(t: &Triangulation, v: u32) -> Option<[f64; 2]> {
    let ([lo, hi], _) = stability_radius_bounds(t, v)?;
    over_length(lo, hi, shortest_edge(t, v, &t.neighbours(v)))
}

/// v, its link and the far vertex across each limit edge: the nodes whose
/// constraints involve v (the constraints are symmetric in this: u is in
/// v's set iff v is in u's).
fn closed_star_nodes(t: &Triangulation, v: u32) -> Vec<u32> {
    let link = t.neighbours(v);
    let mut out = vec![v];
    let k = link.len();
    for j in 0..k {
        out.push(link[j]);
        if let Some(w) = t.apex(link[(j + 1) % k], link[j]) {
            out.push(w);
        }
    }
    out.sort_unstable();
    out.dedup();
    out.retain(|&u| u != GHOST);
    out
}

/// The nodes off the boundary whose constraints involve v.
fn touched_by(t: &Triangulation, v: u32) -> Vec<u32> {
    let mut out = closed_star_nodes(t, v);
    out.retain(|&u| off_boundary(t, u));
    out
}

/// When each node's polish outcome last may have changed, and when it was
/// last tried in vain. A try depends only on the positions of the closed
/// stars of the nodes whose constraints involve it (its relocation on its
/// own closed star, the acceptance on their radii), so after a move of z
/// only the nodes within two such steps of z can decide differently; the
/// others' refusals stand and they are not tried again.
struct Freshness {
    changed: Vec<u64>,
    refused: Vec<u64>,
    clock: u64,
}

impl Freshness {
    fn new(n: usize) -> Freshness {
        Freshness {
            changed: vec![1; n],
            refused: vec![0; n],
            clock: 1,
        }
    }

    /// Whether v's last try was refused and nothing near it moved since.
    fn stale(&self, v: u32) -> bool {
        self.refused[v as usize] > self.changed[v as usize]
    }

    fn refused(&mut self, v: u32) {
        self.clock += 1;
        self.refused[v as usize] = self.clock;
    }

    fn moved(&mut self, t: &Triangulation, z: u32) {
        self.clock += 1;
        for u in closed_star_nodes(t, z) {
            for w in closed_star_nodes(t, u) {
                if let Some(c) = self.changed.get_mut(w as usize) {
                    *c = self.clock;
                }
            }
        }
    }
}

/// The smallest certified ρ/ℓ over `nodes`: [min of lower ends, min of
/// upper ends]; `None` if one cannot be bounded.
fn local_minimum(t: &Triangulation, nodes: &[u32]) -> Option<[f64; 2]> {
    let mut m = [f64::INFINITY; 2];
    for &u in nodes {
        let [lo, hi] = scaled_radius(t, u)?;
        m = [m[0].min(lo), m[1].min(hi)];
    }
    Some(m)
}

/// The point P + m(b − a) of the segment line, its
/// coordinates rounded to the nearest doubles when that point is still
/// exactly on the line a–b and its parameter still strictly inside the free
/// interval (an axis-parallel segment with f64 coordinates always allows
/// it; f64 points keep the fast predicates); else the exact rational point.
fn slide_target(t: &Triangulation, v: u32, ends: (u32, u32), sl: &Slide, m: &Rational) -> Point {
    use crate::exact::to_f64_nearest;
    let (p, a, b) = (
        t.points().point(v),
        t.points().point(ends.0),
        t.points().point(ends.1),
    );
    let d = [Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y)];
    let q = Point::new(
        Rational::from(&d[0] * m) + &p.x,
        Rational::from(&d[1] * m) + &p.y,
    );
    let rounded = Rational::from_f64(to_f64_nearest(&q.x))
        .zip(Rational::from_f64(to_f64_nearest(&q.y)))
        .map(|(x, y)| Point::new(x, y));
    if let Some(r) = rounded {
        let on_line = crate::geom::predicates::orient_rational(&a, &b, &r) == 0;
        // Its parameter along d, from the larger component of d.
        let k = usize::from(d[1].clone().abs() > d[0].clone().abs());
        let (rc, pc) = if k == 0 { (&r.x, &p.x) } else { (&r.y, &p.y) };
        let m2 = Rational::from(rc - pc) / &d[k];
        if on_line && sl.t_minus.hi < m2 && sl.t_plus.lo > m2 {
            return r;
        }
    }
    q
}

/// v's free interval along its segment in the whole triangulation (every
/// real triangle around v, in the domain or not, must stay valid), and
/// certified bounds on its ρ/ℓ.
fn slide_of(t: &Triangulation, v: u32, ends: (u32, u32)) -> (Slide, Option<[f64; 2]>) {
    let sl = slide_in(t, v, ends, false);
    let lo = sl.radius.lo.to_f64_round(rug::float::Round::Down);
    let hi = sl.radius.hi.to_f64_round(rug::float::Round::Up);
    let scaled = over_length(lo, hi, shortest_edge(t, v, &t.neighbours(v)));
    (sl, scaled)
}

/// Slides boundary Steiner point v to the middle of its free interval when
/// its star keeps the bounds and the minimum of ρ/ℓ over v and the nodes
/// off the boundary whose constraints contain it certainly rises.
fn slide_to_middle(t: &mut Triangulation, v: u32, bounds: &Bounds, rep: &mut PolishReport) -> bool {
    let Some(ends) = segment_ends(t, v) else {
        return false;
    };
    rep.slides_tried += 1;
    let (sl, Some(own)) = slide_of(t, v, ends) else {
        return false;
    };
    let Some(m) = sl.middle() else { return false };
    let q = slide_target(t, v, ends, &sl, &m);
    let p = t.points().point(v);
    let nodes = touched_by(t, v);
    let Some(others) = local_minimum(t, &nodes) else {
        return false;
    };
    let before = [own[0].min(others[0]), own[1].min(others[1])];
    if t.move_point(v, q).is_err() {
        return false;
    }
    if !bounds.star_kept(t, v) {
        rep.refused_quality += 1;
        t.move_point(v, p).expect("the old position was a point");
        return false;
    }
    let after = match (slide_of(t, v, ends).1, local_minimum(t, &nodes)) {
        (Some(o), Some(n)) => Some([o[0].min(n[0]), o[1].min(n[1])]),
        _ => None,
    };
    match after {
        Some(after) if after[0] > before[1] => {
            rep.slides += 1;
            true
        }
        _ => {
            rep.refused_neighbours += 1;
            t.move_point(v, p).expect("the old position was a point");
            false
        }
    }
}

/// Stage 5: rounds of certified relocations of the nodes of least ρ/ℓ
/// (see the module's documentation), then of the Steiner points on
/// segments, slid to the middle of their free interval. `free` are the
/// movable nodes off the boundary, `boundary` the Steiner points on it.
pub fn polish(
    t: &mut Triangulation,
    free: &[u32],
    boundary: &[u32],
    bounds: &Bounds,
    so: StableOptions,
    mut progress: impl FnMut(usize, usize),
) -> PolishReport {
    let mut rep = PolishReport::default();
    let ropts = Options::default();
    let mut fresh = Freshness::new(t.num_points());
    for round in 0..so.polish_rounds {
        let clock = std::time::Instant::now();
        let radii = stability_radii(t);
        let mut order: Vec<(f64, u32)> = free
            .iter()
            .filter(|&&v| t.points().is_f64(v))
            .filter_map(|&v| {
                let l = shortest_edge(t, v, &t.neighbours(v));
                radii.of(v).map(|([lo, _], _)| (lo / l, v))
            })
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        let take = ((order.len() as f64 * so.polish_share).ceil() as usize).min(order.len());
        // The least stable share, visited in Hilbert order (near stars one
        // after the other; least first read a random star per visit).
        let chosen: Vec<u32> = order[..take].iter().map(|x| x.1).collect();
        let chosen = crate::mesh::order::hilbert_sorted(t.points().approx_all(), &chosen);
        for &v in &chosen {
            if fresh.stale(v) {
                rep.unchanged += 1;
                continue;
            }
            rep.tried += 1;
            fresh.refused(v); // until the move below is kept
            let Some(rel) = relocate(t, v, so.relocate, &ropts) else {
                continue;
            };
            let (Some(q), true) = (rel.target, rel.improves) else {
                continue;
            };
            let nodes = touched_by(t, v);
            let Some(before) = local_minimum(t, &nodes) else {
                continue;
            };
            let old = t.points().point(v);
            if t.move_point(v, q).is_err() {
                continue;
            }
            if !bounds.star_kept(t, v) {
                rep.refused_quality += 1;
                t.move_point(v, old).expect("the old position was a point");
                continue;
            }
            match local_minimum(t, &nodes) {
                Some(after) if after[0] > before[1] => {
                    rep.moved += 1;
                    fresh.moved(t, v);
                }
                _ => {
                    rep.refused_neighbours += 1;
                    t.move_point(v, old).expect("the old position was a point");
                }
            }
        }
        rep.seconds[0] += clock.elapsed().as_secs_f64();
        let clock = std::time::Instant::now();
        for &v in boundary {
            if fresh.stale(v) {
                rep.unchanged += 1;
                continue;
            }
            fresh.refused(v);
            if slide_to_middle(t, v, bounds, &mut rep) {
                fresh.moved(t, v);
            }
        }
        rep.seconds[1] += clock.elapsed().as_secs_f64();
        rep.rounds = round + 1;
        progress(round + 1, so.polish_rounds);
    }
    rep
}
