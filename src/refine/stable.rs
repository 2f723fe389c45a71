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
//!    to equilateral (every spoke far from cocircular). Each move is
//!    over-relaxed (ω = 1.8), 14 sweeps. Connectivity changes by exact
//!    flips. Before it, where Ruppert's mesh is tight against the area
//!    bound (mean area above 93 % of it), slack points (`slack`) bring the
//!    mean down to 93 %, at most 4.5 % more vertices, and on such a mesh
//!    the free sweeps go on to 100, the capped ones below to 40, and the
//!    polish visits half the nodes, within a work budget (`effort`); after
//!    the free sweeps, 20 capped sweeps (`area_cap`) near the triangles
//!    above 99.5 % of the bound and the vertices inside a diametral circle
//!    move each target to the
//!    nearest point that keeps the star under the cap and out of the
//!    circles, so that the repair has little left to split.
//! 3. **Repair**: Ruppert's loop again (`ruppert::resume`) splits what the
//!    smoothing made encroached, skinny or too large.
//! 4. **Bounded smoothing** of the free points within three edges of the
//!    repair's points (elsewhere stage 2 has done its work): more sweeps in
//!    which a move is taken only when its star keeps the bounds; then
//!    Ruppert's loop once more, so that every bound is re-decided exactly
//!    on the final points.
//! 5. **Polish** (`polish::polish`): rounds over the fifth of the free
//!    nodes of least ρ/ℓ (ℓ the shortest edge at the node), those below
//!    0.44, each tried at the centroid of its free region (an f64 point
//!    from the float-first region; or the certified LEC; when the star
//!    there would break the bounds, the nearest point at which its areas
//!    are under 99.9 % of the bound, halved towards the node at most
//!    twice) and moved there when the exact tests keep its connectivity,
//!    its star keeps the bounds
//!    and the minimum of ρ/ℓ over the node and every node whose constraints
//!    it enters certainly rises; then the Steiner points inside segments
//!    slide to the middle of their free interval on the same conditions.
//!    Rounds end early once at least half the free nodes are certainly at
//!    0.44 or above.
//!
//! Guarantees (`proofs/stable-refinement.md`): the output is Ruppert's
//! output for its own points (stage 4 ends with Ruppert's loop, stage 5
//! keeps connectivity and bounds), so every property Ruppert's checks
//! decide holds exactly; every stage ends (a fixed number of sweeps, at
//! most a fixed number of rounds, and Ruppert's loop under its budget).

use super::error::RefineError;
use super::ruppert::{
    resume_in_place, ruppert, ruppert_with, Finish, RuppertOptions, RuppertResult,
};
use super::slack::{over_cap, slack_points, squeeze, within_rings};
use super::smooth::{jitter, smooth, Bounds, SmoothReport, Smoother, Sweeps};
use super::Mesh;
use crate::geom::Point;
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use crate::stability::radius::{stability_radii, stability_radius_bounds, Radii};
use crate::stability::relocate::Method;
use crate::stability::slide::segment_ends;
use std::collections::BTreeMap;

/// The area cap of the capped sweeps, relative to the bound: under it by
/// a margin that the f64 targets' rounding cannot cross.
const SMOOTHING_CAP: f64 = 0.995;

/// Where Ruppert's whole mesh is tight against the area bound (slack points
/// were needed for its mean, `slack::Slack::whole_mesh`), the capped sweeps can only keep what the free sweeps reached,
/// so the free sweeps go on towards a centroidal Voronoi tessellation and
/// the polish visits a larger share, within a work budget that keeps large
/// meshes at the plain counts: free sweeps up to `TIGHT_SWEEPS` and capped
/// sweeps up to `TIGHT_CAPPED`, each at most `TIGHT_MOVES` vertex moves in
/// all; polish share `TIGHT_SHARE` while the free nodes are at most
/// `TIGHT_POLISH_NODES`. On the L-shape and the unit square at areas
/// 2·10⁻³, 10⁻³ and 5·10⁻⁴ (97.7 % of the bound) the median of ρ/ℓ is
/// 0.43–0.45 with these counts and 0.31–0.38 with the plain ones, the
/// vertices within +4.6 % of Ruppert's (`sadr study refinement`,
/// `docs/refinement.md`). Where only a part is tight (the U-shape and the
/// square with two holes in `docs/domains/`), the plain counts do better:
/// ρ/ℓ at 1 % is 0.18–0.26 with them and 0.001–0.06 with these.
const TIGHT_SWEEPS: usize = 100;
const TIGHT_CAPPED: usize = 40;
const TIGHT_MOVES: usize = 2_000_000;
const TIGHT_SHARE: f64 = 0.5;
const TIGHT_POLISH_NODES: usize = 20_000;

/// The free sweeps, the capped sweeps and the polish share for `free`
/// nodes: the plain ones, or on a tight mesh the larger ones the budget
/// allows (never fewer).
fn effort(so: &StableOptions, tight: bool, free: usize) -> (usize, usize, f64) {
    if !tight {
        return (so.sweeps, so.capped_sweeps, so.polish_share);
    }
    let budget =
        |plain: usize, most: usize| (TIGHT_MOVES / free.max(1)).clamp(plain, most.max(plain));
    let share = if free <= TIGHT_POLISH_NODES {
        so.polish_share.max(TIGHT_SHARE)
    } else {
        so.polish_share
    };
    (
        budget(so.sweeps, TIGHT_SWEEPS),
        budget(so.capped_sweeps, TIGHT_CAPPED),
        share,
    )
}

/// The tie-breaking offset before smoothing, relative to the shortest
/// edge (`smooth::jitter`), and its seed.
const JITTER: f64 = 0.2;
const JITTER_SEED: u64 = 0x5AD2;

/// How the stable refinement runs.
#[derive(Clone, Copy, Debug)]
pub struct StableOptions {
    pub smoother: Smoother,
    /// Sweeps of free smoothing (stage 2; default 14).
    pub sweeps: usize,
    /// Over-relaxation ω of the free smoothing (`smooth::Sweeps`; default 1.8).
    pub relaxation: f64,
    /// Sweeps of capped smoothing after the free smoothing (stage 2, near
    /// the triangles it left above the area cap; `area_cap`).
    pub capped_sweeps: usize,
    /// Sweeps of bounded smoothing (stage 4, near the repair's points).
    pub bounded_sweeps: usize,
    /// Relocation of the polish (stage 5; default CG: as stable as LEC on
    /// the study's domains at about 60 % of its cost).
    pub relocate: Method,
    /// Polish rounds at most (stage 5; they end once the median of ρ/ℓ
    /// certainly reaches `polish_below`).
    pub polish_rounds: usize,
    /// Share of the free nodes, lowest ρ/ℓ first, visited per round.
    pub polish_share: f64,
    /// Nodes whose ρ/ℓ is certainly at least this are not visited by the
    /// polish (within the share; default 0.44, above the median of CGAL
    /// Mesh_2 + 100 Lloyd iterations on the study's domains, 0.39 to 0.42;
    /// above it a move rarely lifts a local minimum).
    pub polish_below: f64,
    /// Move the input's free points too (those on no segment), not only the
    /// Steiner points: to smooth a given mesh (its `.poly`).
    pub move_input: bool,
    /// Measure ρ of Ruppert's mesh and of the result for the report
    /// (`StableReport::rho_before`, `rho_after`); two passes over every
    /// node that the refinement itself does not need (the nodes left at ρ
    /// = 0 are found either way).
    pub measure: bool,
    /// Stop after this stage (the explorer's player shows the mesh stage by
    /// stage; `None`, the default, runs them all). The mesh of a stage
    /// before the last repair need not keep the bounds.
    pub until: Option<Stage>,
}

/// The stages of `stable_refine`, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    Ruppert,
    SlackPoints,
    Smoothing,
    CappedSmoothing,
    Repair,
    BoundedSmoothing,
    FinalRepair,
    Polish,
}

impl Stage {
    pub const ALL: [Stage; 8] = [
        Stage::Ruppert,
        Stage::SlackPoints,
        Stage::Smoothing,
        Stage::CappedSmoothing,
        Stage::Repair,
        Stage::BoundedSmoothing,
        Stage::FinalRepair,
        Stage::Polish,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Stage::Ruppert => "ruppert",
            Stage::SlackPoints => "slack points",
            Stage::Smoothing => "smoothing",
            Stage::CappedSmoothing => "capped smoothing",
            Stage::Repair => "repair",
            Stage::BoundedSmoothing => "bounded smoothing",
            Stage::FinalRepair => "final repair",
            Stage::Polish => "polish",
        }
    }

    /// What the stage does, in a sentence (the player's status line).
    pub fn what(self) -> &'static str {
        match self {
            Stage::Ruppert => "Ruppert's refinement with the requested bounds",
            Stage::SlackPoints => {
                "points at the centroids of evenly spaced triangles bring a tight mesh's mean area to 93 % of the bound"
            }
            Stage::Smoothing => {
                "a seeded offset breaks the grid's cocircular ties, then over-relaxed Lloyd sweeps, bounds not enforced"
            }
            Stage::CappedSmoothing => {
                "sweeps near the triangles over the area cap move each target to the nearest point under it"
            }
            Stage::Repair => "Ruppert's loop splits what the smoothing made encroached, skinny or too large",
            Stage::BoundedSmoothing => {
                "sweeps near the repair's points, each move kept only when its star keeps the bounds"
            }
            Stage::FinalRepair => "Ruppert's loop once more: every bound decided exactly on the final points",
            Stage::Polish => {
                "the least stable nodes moved to the centre of gravity of their free region when the minimum of rho/l certainly rises"
            }
        }
    }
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
            sweeps: 14,
            relaxation: 1.8,
            capped_sweeps: 20,
            bounded_sweeps: 10,
            relocate: Method::Cg,
            polish_rounds: 5,
            polish_share: 0.2,
            polish_below: 0.44,
            move_input: false,
            measure: true,
            until: None,
        }
    }
}

/// The default options without the report's measurements
/// (`StableOptions::measure`): what benchmarks and studies time.
pub fn unmeasured() -> StableOptions {
    StableOptions {
        measure: false,
        ..StableOptions::default()
    }
}

/// What the stable refinement did, stage by stage.
#[derive(Clone, Debug, Default)]
pub struct StableReport {
    /// Vertices after Ruppert (stage 1).
    pub ruppert_vertices: usize,
    /// Points inserted before the smoothing to bring the mean area under
    /// `slack::SLACK_MEAN` of the bound (0 unless Ruppert's mesh is tight).
    pub slack_points: usize,
    pub smoothing: SmoothReport,
    /// The capped sweeps of stage 2.
    pub capped: SmoothReport,
    /// The squeeze after them (`slack::squeeze`).
    pub squeeze: SmoothReport,
    pub bounded: SmoothReport,
    /// Steiner points the repair passes added (stages 3 and 4).
    pub repair_points: usize,
    pub polish: super::polish::PolishReport,
    /// The free Steiner points after Ruppert and their radii (lower ends).
    pub ruppert_free: Vec<u32>,
    pub rho_before: Vec<f64>,
    /// The free Steiner points of the result and their radii (lower ends;
    /// both empty unless `StableOptions::measure`).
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
    let d = t.dcel();
    t.is_vertex(v)
        && d.outgoing(v)
            .all(|e| d.dest(e) != GHOST && !t.is_constrained(e))
}

/// The Steiner points inside segments (they can slide along them), in
/// increasing order: of the points Ruppert put on segments
/// (`RuppertResult::on_segment`), those still inside one.
fn on_segments(r: &RuppertResult) -> Vec<u32> {
    let t = &r.triangulation;
    r.on_segment
        .keys()
        .copied()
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

/// `free` (free points of a mesh before Ruppert's loop inserted the points
/// numbered `first` and above, which deletes none) with the new ones off
/// the boundary appended: a point off the boundary stays off it, since
/// insertions only split segments at their new points and the hull's
/// vertices are all on segments.
fn grown(t: &Triangulation, free: &[u32], first: u32) -> Vec<u32> {
    let mut out = free.to_vec();
    out.extend((first..t.num_points() as u32).filter(|&v| off_boundary(t, v)));
    out
}

/// By vertex: off the boundary, from `free` (those of the Steiner points,
/// or every free point with `move_input`) and a test of each input point.
fn off_boundary_flags(r: &RuppertResult, free: &[u32]) -> Vec<bool> {
    let t = &r.triangulation;
    let mut off = vec![false; t.num_points()];
    for &v in free {
        off[v as usize] = true;
    }
    for v in 0..r.input_points as u32 {
        off[v as usize] = off_boundary(t, v);
    }
    off
}

fn lower_radii(radii: &Radii, vs: &[u32]) -> Vec<f64> {
    vs.iter()
        .map(|&v| radii.of(v).map(|r| r.0[0]).unwrap_or(0.0))
        .collect()
}

/// The number of vertices of the domain's triangles (`Mesh::vertex_count`
/// without the mesh).
fn domain_vertices(t: &Triangulation) -> usize {
    let mut used = vec![false; t.num_points()];
    for f in t.domain_faces() {
        for v in t.face_vertices(f) {
            used[v as usize] = true;
        }
    }
    used.iter().filter(|&&u| u).count()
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
) -> Result<(RuppertResult, SmoothReport), RefineError> {
    let Smoothing {
        smoother,
        sweeps,
        move_input,
        slide,
    } = run;
    let bounds = Bounds::new(opts.bound.clone(), opts.max_area.as_ref());
    let mut r = ruppert(points, segments, holes, opts, |p| {
        progress("ruppert", p.steiner, p.points)
    })?;
    let free = free_steiner(&r, move_input);
    let sliding = if slide { on_segments(&r) } else { Vec::new() };
    jitter(&mut r.triangulation, &free, JITTER, JITTER_SEED);
    let rep = smooth(
        &mut r.triangulation,
        &free,
        &sliding,
        Sweeps::plain(smoother, sweeps),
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
) -> Result<(RuppertResult, StableReport), RefineError> {
    let bounds = Bounds::new(opts.bound.clone(), opts.max_area.as_ref());
    let mut clock = std::time::Instant::now();
    let mut lap = |rep: &mut StableReport, stage: &'static str| {
        rep.stage_seconds
            .push((stage, clock.elapsed().as_secs_f64()));
        clock = std::time::Instant::now();
    };
    let mut r = ruppert_with(
        points,
        segments,
        holes,
        opts.clone(),
        Finish::Nothing,
        |p| progress("ruppert", p.steiner, p.points),
    )?;
    let mut rep = StableReport {
        ruppert_vertices: domain_vertices(&r.triangulation),
        ruppert_free: free_steiner(&r, so.move_input),
        ..Default::default()
    };
    lap(&mut rep, "ruppert");
    // The player's stop (`StableOptions::until`): the mesh as it is.
    macro_rules! stop_after {
        ($stage:expr) => {
            if so.until == Some($stage) {
                refresh(&mut r);
                return Ok((r, rep));
            }
        };
    }
    stop_after!(Stage::Ruppert);
    if so.measure {
        rep.rho_before = lower_radii(&stability_radii(&r.triangulation), &rep.ruppert_free);
    }
    // Stage 2: slack points, free smoothing, capped smoothing.
    let mut free = rep.ruppert_free.clone();
    let max_area = bounds.max_area_f64();
    let mut tight = false;
    if let Some(m) = max_area {
        let slack = slack_points(&mut r.triangulation, m, rep.ruppert_vertices)?;
        rep.slack_points = slack.points.len();
        r.steiner_points += slack.points.len();
        tight = slack.whole_mesh && !slack.points.is_empty();
        free.extend(slack.points);
    }
    stop_after!(Stage::SlackPoints);
    let (sweeps, capped, share) = effort(&so, tight, free.len());
    jitter(&mut r.triangulation, &free, JITTER, JITTER_SEED);
    rep.smoothing = smooth(
        &mut r.triangulation,
        &free,
        &[],
        Sweeps {
            smoother: so.smoother,
            count: sweeps,
            relaxation: so.relaxation,
            area_cap: None,
        },
        None,
        |k, n| progress(so.smoother.name(), k, n),
    );
    lap(&mut rep, "smoothing");
    stop_after!(Stage::Smoothing);
    if let Some(m) = max_area {
        let cap = SMOOTHING_CAP * m;
        let over = over_cap(&r.triangulation, &free, cap);
        let plan = Sweeps {
            area_cap: Some(cap),
            ..Sweeps::plain(so.smoother, capped)
        };
        rep.capped = smooth(&mut r.triangulation, &over, &[], plan, None, |k, n| {
            progress("capped smoothing", k, n)
        });
        rep.squeeze = squeeze(&mut r.triangulation, &free, cap, m, so.smoother, |k, n| {
            progress("squeeze", k, n)
        });
    }
    lap(&mut rep, "capped smoothing");
    stop_after!(Stage::CappedSmoothing);
    // Stage 3: repair.
    let before = r.steiner_points;
    let before_points = r.triangulation.num_points() as u32;
    r = resume_in_place(r, opts.clone(), Finish::Nothing, |p| {
        progress("repair", p.steiner, p.points)
    })?;
    lap(&mut rep, "repair");
    stop_after!(Stage::Repair);
    // Stage 4: bounded smoothing near the repair's points, then Ruppert's
    // loop on the final points.
    let free = if opts.chew {
        free_steiner(&r, so.move_input)
    } else {
        grown(&r.triangulation, &free, before_points)
    };
    let near = near_new_points(&r.triangulation, &free, before_points);
    rep.bounded = smooth(
        &mut r.triangulation,
        &near,
        &[],
        Sweeps::plain(so.smoother, so.bounded_sweeps),
        Some(&bounds),
        |k, n| progress("bounded smoothing", k, n),
    );
    lap(&mut rep, "bounded smoothing");
    stop_after!(Stage::BoundedSmoothing);
    let before_points = r.triangulation.num_points() as u32;
    let chew = opts.chew;
    r = resume_in_place(r, opts, Finish::BelowBound, |p| {
        progress("repair", p.steiner, p.points)
    })?;
    rep.repair_points = r.steiner_points - before;
    lap(&mut rep, "repair");
    stop_after!(Stage::FinalRepair);
    // Stage 5: polish.
    let free = if chew {
        free_steiner(&r, so.move_input)
    } else {
        grown(&r.triangulation, &free, before_points)
    };
    let on_segments = on_segments(&r);
    let off = off_boundary_flags(&r, &free);
    let (polish, kept) = super::polish::polish(
        &mut r.triangulation,
        &free,
        &on_segments,
        &bounds,
        &StableOptions {
            polish_share: share,
            ..so
        },
        off.clone(),
        |k, n| progress("polish", k, n),
    );
    rep.polish = polish;
    lap(&mut rep, "polish");
    refresh(&mut r);
    if so.measure {
        rep.vertices = free_steiner(&r, so.move_input);
        rep.rho_after = lower_radii(&stability_radii(&r.triangulation), &rep.vertices);
    }
    rep.zero = zero_radius_nodes(&r, &kept, &off);
    lap(&mut rep, "report");
    Ok((r, rep))
}

/// How many rings of neighbours around the repair's points the bounded
/// smoothing visits: elsewhere the free smoothing has done its work, and
/// on the study's domains its sweeps there moved the quantiles of ρ/ℓ by
/// under 0.01 after the polish.
const REPAIR_RINGS: usize = 3;

/// The vertices of `free` (kept in their order) within `REPAIR_RINGS`
/// edges of a point numbered `first` or above (the repair's).
fn near_new_points(t: &Triangulation, free: &[u32], first: u32) -> Vec<u32> {
    let new = (first..t.num_points() as u32).filter(|&v| t.is_vertex(v));
    within_rings(t, new, REPAIR_RINGS, free)
}

/// Nodes off the boundary whose stability radius is certainly 0 (the upper
/// end of its enclosure is 0), with the reason no stage moved them.
/// `kept`: certified enclosures of ρ/ℓ by vertex where known (the
/// polish's); the others are computed.
fn zero_radius_nodes(
    r: &RuppertResult,
    kept: &[Option<[f64; 2]>],
    off: &[bool],
) -> Vec<(u32, &'static str)> {
    let t = &r.triangulation;
    let upper = |v: u32| match kept.get(v as usize).copied().flatten() {
        Some([_, hi]) => Some(hi),
        None => stability_radius_bounds(t, v).map(|([_, hi], _)| hi),
    };
    (0..t.num_points() as u32)
        .filter(|&v| off[v as usize])
        .filter(|&v| upper(v) == Some(0.0))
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
