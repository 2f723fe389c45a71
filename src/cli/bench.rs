//! `sadr bench`: timings on generated inputs, for comparisons within a run.

use super::CliError;
use crate::geom::PointSet;
use crate::mesh::Triangulation;
use crate::stability::fast_region::FastRegion;
use crate::stability::free_region::{free_region_boundary, Boundary};
use crate::stability::radius::stability_radii;
use crate::stability::{free_region, RegionKind};
use clap::{Args as ClapArgs, Subcommand};
use std::time::Instant;

#[derive(ClapArgs, Debug)]
pub struct Args {
    #[command(subcommand)]
    pub what: What,
}

#[derive(Subcommand, Debug)]
pub enum What {
    /// Delaunay triangulation of N uniform random points in the unit square (the triangulation alone is timed).
    Delaunay(SizeArgs),
    /// The free region of every node of the Delaunay triangulation of N uniform points as an ordered boundary with exact symbolic vertices (float-first, exact where it steps aside), and the stability radius alone (the triangulation is not timed); `--full` adds the full region as `free-region --json` prints it.
    FreeRegion(FreeRegionBench),
    /// Certified relocation (with its certificate) of every interior node of N uniform points, then the checker on each certificate.
    Relocate(RelocateBench),
    /// Refinement of the unit square with the hole [0.4, 0.6]² or another domain (minimum angle, maximum area); other methods than Ruppert are timed against Ruppert in the same run.
    Refine(RefineBench),
}

#[derive(ClapArgs, Debug)]
pub struct RefineBench {
    #[arg(long, default_value_t = 30.0)]
    pub min_angle: f64,
    #[arg(long, default_value_t = 1.5e-6)]
    pub max_area: f64,
    #[arg(long, value_enum, default_value = "ruppert")]
    pub algorithm: BenchAlgorithm,
    /// square-hole, l-shape, or a .poly file.
    #[arg(long, default_value = "square-hole")]
    pub domain: String,
    /// Runs of the method, each after a Ruppert run, and one Ruppert run
    /// more at the end: the fastest of each is compared (the host's speed
    /// drifts by tens of percent from one run to the next).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=20))]
    pub repeat: u32,
    /// Print {"seconds" (the fastest run), "runs", "vertices", "triangles", "min_angle_deg", ...; "ruppert_seconds" (the fastest Ruppert run), "ruppert_runs", "ratio" for the others; "stages" (seconds per stage of the fastest run) for stable}.
    #[arg(long)]
    pub json: bool,
}

/// The benchmark domain as a .poly text (read and parsed inside the timing).
pub const SQUARE_WITH_HOLE: &str = "8 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.4 0.4\n6 0.6 0.4\n7 0.6 0.6\n8 0.4 0.6\n8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n1\n1 0.5 0.5\n";

/// A second benchmark domain: the L-shaped hexagon (0,0), (2,0), (2,1),
/// (1,1), (1,2), (0,2) (one reflex corner).
pub const L_SHAPE: &str = "6 2 0 0\n1 0 0\n2 2 0\n3 2 1\n4 1 1\n5 1 2\n6 0 2\n6 0\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 6\n6 6 1\n0\n";

/// The benchmark domains by name.
pub fn bench_domain(name: &str) -> Option<&'static str> {
    match name {
        "square-hole" => Some(SQUARE_WITH_HOLE),
        "l-shape" => Some(L_SHAPE),
        _ => None,
    }
}

/// The seconds of each stage of a stable run (`StableReport::stage_seconds`).
type Stages = Vec<(&'static str, f64)>;

#[derive(Clone, Copy, Debug, clap::ValueEnum, PartialEq, Eq)]
pub enum BenchAlgorithm {
    Ruppert,
    Lloyd,
    Odt,
    Stable,
}

fn bench_refine(b: RefineBench) -> Result<(), CliError> {
    use crate::refine::iterative::Steiner;
    use crate::refine::ruppert::{ruppert, RuppertOptions};
    use crate::refine::smooth::Smoother;
    use crate::refine::stable::{smooth_refine, stable_refine, unmeasured, Smoothing};
    use crate::refine::AngleBound;
    let bound = AngleBound::new(b.min_angle)
        .ok_or_else(|| CliError::new("--min-angle must be in (0, 90)"))?;
    let max_area = rug::Rational::from_f64(b.max_area)
        .filter(|m| *m > 0)
        .ok_or_else(|| CliError::new("--max-area must be positive"))?;
    let text = match bench_domain(&b.domain) {
        Some(t) => t.to_string(),
        None => std::fs::read_to_string(&b.domain)
            .map_err(|e| CliError::new(format!("{}: {e}", b.domain)))?,
    };
    let opts = RuppertOptions {
        bound: bound.clone(),
        max_area: Some(max_area),
        mode: Steiner::Rounded,
        budget: usize::MAX,
        convex_hull: false,
        chew: false,
    };
    // One timed run: the .poly parsed inside the timing.
    let run =
        |alg: BenchAlgorithm| -> Result<(f64, crate::refine::ruppert::RuppertResult, Stages), CliError> {
            let start = Instant::now();
            let pslg = crate::io::triangle::parse_poly(&b.domain, &text)?;
            let (p, s, h, o) = (
                pslg.points,
                &pslg.segments[..],
                &pslg.holes[..],
                opts.clone(),
            );
            let quiet = |_: &str, _: usize, _: usize| {};
            let mut stages = Stages::new();
            let r = match alg {
                BenchAlgorithm::Ruppert => ruppert(p, s, h, o, |_| {}),
                BenchAlgorithm::Lloyd => smooth_refine(
                    p,
                    s,
                    h,
                    o,
                    Smoothing {
                        smoother: Smoother::Lloyd,
                        sweeps: 100,
                        move_input: false,
                        slide: false,
                    },
                    quiet,
                )
                .map(|r| r.0),
                BenchAlgorithm::Odt => smooth_refine(
                    p,
                    s,
                    h,
                    o,
                    Smoothing {
                        smoother: Smoother::Odt,
                        sweeps: 100,
                        move_input: false,
                        slide: false,
                    },
                    quiet,
                )
                .map(|r| r.0),
                BenchAlgorithm::Stable => {
                    stable_refine(p, s, h, o, unmeasured(), quiet).map(|(r, rep)| {
                        stages = rep.stage_seconds;
                        r
                    })
                }
            }
            .map_err(CliError::from)?;
            Ok((start.elapsed().as_secs_f64(), r, stages))
        };
    // Ruppert before each run of the method and once after the last, the
    // fastest of each as the ratio's terms (the first run also pays the
    // allocator's warm-up).
    let other = b.algorithm != BenchAlgorithm::Ruppert;
    let mut ruppert_runs = Vec::new();
    let mut runs = Vec::new();
    let mut last = None;
    let mut fastest_stages = Stages::new();
    // Progress between the timed runs only (outside every timing).
    let total = (b.repeat as usize * (1 + usize::from(other)) + usize::from(other)) as u64;
    let mut phases = super::progress::Phases::new("bench refine");
    let mut step = |done: usize| phases.update("runs", done as u64, total, "runs");
    step(0);
    for _ in 0..b.repeat {
        if other {
            ruppert_runs.push(run(BenchAlgorithm::Ruppert)?.0);
            step(ruppert_runs.len() + runs.len());
        }
        let (t, r, stages) = run(b.algorithm)?;
        if runs.iter().all(|&u| t < u) {
            fastest_stages = stages;
        }
        runs.push(t);
        last = Some(r);
        step(ruppert_runs.len() + runs.len());
    }
    if other {
        ruppert_runs.push(run(BenchAlgorithm::Ruppert)?.0);
    }
    drop(phases);
    let r = last.expect("at least one run");
    let seconds = runs.iter().copied().fold(f64::INFINITY, f64::min);
    let base = ruppert_runs.iter().copied().reduce(f64::min);
    let approx: Vec<[f64; 2]> = r.mesh.points.iter().map(|p| p.approx()).collect();
    let q = crate::refine::quality::quality(&r.mesh.points, &approx, &r.mesh.triangles, &bound);
    let vertices = r.mesh.vertex_count();
    let name = format!("{:?}", b.algorithm).to_lowercase();
    if b.json {
        let mut v = serde_json::json!({"algorithm": name, "seconds": seconds, "runs": runs, "vertices": vertices, "triangles": q.triangles, "min_angle_deg": q.min_angle_deg, "below_bound": r.below_bound});
        if let Some(t) = base {
            v["ruppert_seconds"] = serde_json::json!(t);
            v["ruppert_runs"] = serde_json::json!(ruppert_runs);
            v["ratio"] = serde_json::json!(seconds / t);
        }
        if !fastest_stages.is_empty() {
            v["stages"] = serde_json::json!(fastest_stages);
        }
        println!("{v}");
    } else {
        print!("refine ({name}): {vertices} vertices, {} triangles in {seconds:.3} s; minimum angle {:.3}°", q.triangles, q.min_angle_deg);
        match base {
            Some(t) => println!(
                "; Ruppert in the same run {t:.3} s (the fastest of a run before each and one after), ratio {:.2}",
                seconds / t
            ),
            None => println!(),
        }
    }
    Ok(())
}

#[derive(ClapArgs, Debug)]
pub struct RelocateBench {
    #[command(flatten)]
    pub size: SizeArgs,
    #[arg(long, value_enum, default_value = "cg")]
    pub method: super::relocate::MethodArg,
    /// Sample points on the longest boundary piece, the others at the same spacing (lec).
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: u32,
    /// Centroid boxes to 2^-BITS of the region's diameter (as `relocate --precision`; 40
    /// is what the relocation's own decisions need), radii always tightened to 2^-50 as
    /// `relocate` prints them.
    #[arg(long, value_name = "BITS", default_value_t = 40, value_parser = clap::value_parser!(u32).range(1..=crate::stability::precision::MAX_BITS as i64))]
    pub precision: u32,
    /// Worker threads (1 = single-threaded).
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
}

#[derive(ClapArgs, Debug)]
pub struct FreeRegionBench {
    #[command(flatten)]
    pub size: SizeArgs,
    /// Worker threads (1 = single-threaded).
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
    /// Also time the full free region (exact coefficients, materialised
    /// vertices, MPFR area), as `free-region --json` prints it.
    #[arg(long)]
    pub full: bool,
    /// Time the free regions this many times and report the fastest run
    /// (a shared host only ever adds time); every run is listed too.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=100))]
    pub repeat: u32,
}

#[derive(ClapArgs, Debug)]
pub struct SizeArgs {
    /// Number of points.
    #[arg(long, default_value_t = 1_000_000)]
    pub n: usize,
    /// Seed of the point generator.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print {"n": N, "seconds": s}.
    #[arg(long)]
    pub json: bool,
}

pub use crate::geom::uniform_points;

impl SizeArgs {
    /// About this many bytes per point at the peak of the benches (the
    /// Delaunay bench measures 107 at 10⁶ points; the free-region and
    /// relocation benches copy the triangulation).
    const BYTES_PER_POINT: f64 = 300.0;

    /// At least 3 points, and no more than the memory available can hold:
    /// a size that cannot fit is an error before anything is allocated
    /// (an allocation failure would abort the process).
    pub fn check(&self) -> Result<(), CliError> {
        if self.n < 3 {
            return Err(CliError::new("--n must be at least 3"));
        }
        let need = self.n as f64 * Self::BYTES_PER_POINT;
        if let Some(avail) = super::refine_limits::available_memory_bytes() {
            if need > avail {
                return Err(CliError::new(format!(
                    "--n {} needs about {:.1} GB, and {:.1} GB of memory is available",
                    self.n,
                    need / 1e9,
                    avail / 1e9
                )));
            }
        }
        Ok(())
    }
}

/// Peak resident memory of this process so far (VmHWM), in MB (10^6 bytes).
pub fn peak_rss_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0 / 1e6)
}

/// `f` applied to every vertex of a copy of `t` renumbered in memory order
/// (`Triangulation::in_memory_order`), on `threads` worker threads: the
/// results in that order, and the wall time, the copy's included. A star's
/// points are neighbours in the plane but, by input index, anywhere in
/// memory: read so, their coordinates are a cache miss each (about 30 % of
/// `fast_free_region`'s own time in perf's samples of `bench free-region`);
/// renumbered, the next star's points are mostly the last one's.
fn over_vertices<T: Send>(
    t: &Triangulation,
    threads: usize,
    f: impl Fn(&Triangulation, u32) -> T + Sync,
) -> Result<(Vec<T>, f64), CliError> {
    over_vertices_with(t, threads, || (), |_, t, v| f(t, v))
}

/// [`over_vertices`] with per-thread storage made by `init` and handed to
/// every call on that thread (rayon's `map_init`: once per work item split,
/// a few per thread).
fn over_vertices_with<W, T: Send>(
    t: &Triangulation,
    threads: usize,
    init: impl Fn() -> W + Sync,
    f: impl Fn(&mut W, &Triangulation, u32) -> T + Sync,
) -> Result<(Vec<T>, f64), CliError> {
    let pool = thread_pool(threads)?;
    let start = Instant::now();
    let (copy, _) = t.in_memory_order();
    // The copy's numbering is already its memory order (no sort, unlike
    // `vertices_by_locality`: 0.04 s at 10⁶), its vertices first.
    let nodes: Vec<u32> = (0..copy.points().len() as u32)
        .take_while(|&v| copy.is_vertex(v))
        .collect();
    let copied = start.elapsed().as_secs_f64();
    let (out, seconds) = over_with(&pool, &nodes, init, |w, &v| f(w, &copy, v));
    Ok((out, copied + seconds))
}

fn thread_pool(threads: usize) -> Result<rayon::ThreadPool, CliError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.max(1))
        .build()
        .map_err(|e| CliError::new(e.to_string()))
}

/// `f` applied to each item on the pool's threads; results and wall time.
fn over<I: Sync, T: Send>(
    pool: &rayon::ThreadPool,
    items: &[I],
    f: impl Fn(&I) -> T + Sync,
) -> (Vec<T>, f64) {
    over_with(pool, items, || (), |_, i| f(i))
}

/// [`over`] with per-thread storage (as [`over_vertices_with`]).
fn over_with<I: Sync, W, T: Send>(
    pool: &rayon::ThreadPool,
    items: &[I],
    init: impl Fn() -> W + Sync,
    f: impl Fn(&mut W, &I) -> T + Sync,
) -> (Vec<T>, f64) {
    use rayon::prelude::*;
    let start = Instant::now();
    let out = pool.install(|| items.par_iter().map_init(&init, &f).collect());
    (out, start.elapsed().as_secs_f64())
}

/// One node's free-region timing.
#[derive(Clone, Copy, Debug)]
pub struct NodeTiming {
    /// Number of neighbours (the ghost counted at a hull node).
    pub degree: usize,
    pub micros: f64,
    /// Built by the float-first construction (else the exact one).
    pub fast: bool,
    pub hull: bool,
}

/// Per-node timings of free regions (the ordered boundary with exact
/// symbolic vertices, `free_region_boundary`) of every vertex, in the
/// memory order of the copy it runs on (the same order on every call),
/// computed on `threads` threads; and the total wall time.
pub fn time_free_regions(
    t: &Triangulation,
    threads: usize,
) -> Result<(Vec<NodeTiming>, f64), CliError> {
    use crate::mesh::dcel::GHOST;
    over_vertices_with(t, threads, FastRegion::default, |w, t, v| {
        let s = Instant::now();
        let b = free_region_boundary(t, v, w);
        let micros = s.elapsed().as_secs_f64() * 1e6;
        let fast = matches!(b, Some(Boundary::Fast(_)));
        let nb = t.neighbours(v);
        NodeTiming {
            degree: if b.is_some() { nb.len() } else { 0 },
            micros,
            fast,
            hull: nb.contains(&GHOST),
        }
    })
}

/// Wall time of the ordered boundary of every node's free region
/// (`free_region_boundary`, as `time_free_regions` but without a clock
/// read per node: two cost 50 ns here), and whether each came from the
/// float-first path.
pub fn time_boundaries(t: &Triangulation, threads: usize) -> Result<(Vec<bool>, f64), CliError> {
    over_vertices_with(t, threads, FastRegion::default, |w, t, v| {
        matches!(free_region_boundary(t, v, w), Some(Boundary::Fast(_)))
    })
}

/// Wall time of the full free region (exact coefficients, materialised
/// vertices, MPFR area) of every node.
pub fn time_full_free_regions(t: &Triangulation, threads: usize) -> Result<f64, CliError> {
    over_vertices(t, threads, |t, v| {
        free_region(t, v, RegionKind::Free).is_some()
    })
    .map(|r| r.1)
}

/// Wall time of the stability radius of every node (`stability_radii`,
/// its copy of the triangulation in memory order included).
pub fn time_stability_radii(t: &Triangulation, threads: usize) -> Result<f64, CliError> {
    let pool = thread_pool(threads)?;
    let start = Instant::now();
    let radii = pool.install(|| stability_radii(t));
    let seconds = start.elapsed().as_secs_f64();
    std::hint::black_box(radii);
    Ok(seconds)
}

/// What tightening every node's printed ρ to the precision contract
/// costs (`stability::precision`): the wall time of the tight radii
/// less that of the certified ones they start from, over the same nodes
/// in the same harness.
pub fn time_tightening(t: &Triangulation, threads: usize) -> Result<f64, CliError> {
    use crate::stability::precision::{stability_radius, DEFAULT_BITS};
    use crate::stability::radius::stability_radius_of;
    let (_, plain) = over_vertices(t, threads, |t, v| stability_radius_of(t, v).is_some())?;
    let (_, tight) = over_vertices(t, threads, |t, v| {
        stability_radius(t, v, DEFAULT_BITS).is_some()
    })?;
    Ok((tight - plain).max(0.0))
}

/// The interior nodes (the thesis's internal ones) in the triangulation's
/// memory order, as `bench relocate` takes them.
pub fn interior_nodes(t: &Triangulation) -> Vec<u32> {
    use crate::stability::{neighbourhood, NodeKind};
    t.vertices_by_locality()
        .into_iter()
        .filter(|&v| neighbourhood(t, v).is_some_and(|nb| nb.kind == NodeKind::Interior))
        .collect()
}

/// Nodes per batch of `bench relocate`.
const BATCH: usize = 4096;

/// Relocation with its claim for every interior node, then the checker.
fn bench_relocate(b: RelocateBench) -> Result<(), CliError> {
    use crate::stability::certificate::{check_local, Claim};
    use crate::stability::precision::tighten_relocation;
    use crate::stability::relocate::{relocate, Options};
    let s = b.size;
    s.check()?;
    let t = Triangulation::new(PointSet::from_f64(&uniform_points(s.n, s.seed))?)?;
    // In the triangulation's memory order, as the free-region bench.
    let interior = interior_nodes(&t);
    let method = b.method.method();
    let opts = Options {
        samples: b.samples as usize,
        precision: b.precision,
    };
    // In batches, each batch's certificates checked before the next batch
    // is made (as a run that writes them out would): memory stays that of
    // one batch, not of every certificate at once (~6 KB each).
    let pool = thread_pool(b.threads)?;
    let (mut seconds, mut check_seconds, mut targets, mut held) = (0.0, 0.0, 0, 0);
    let (mut sample_points, mut tighten_seconds) = (0, 0.0);
    let mut phases = super::progress::Phases::new("bench relocate");
    for (k, batch) in interior.chunks(BATCH).enumerate() {
        // Between batches, outside every timing.
        phases.update(
            "relocations",
            (k * BATCH) as u64,
            interior.len() as u64,
            "nodes",
        );
        // Each relocation handed to its tightening without a copy.
        let (relocations, s) = over(&pool, batch, |&v| {
            std::sync::Mutex::new(relocate(&t, v, method, &opts))
        });
        let (_, tightening) = over(&pool, &relocations, |r| {
            if let Some(r) = r.lock().ok().as_deref_mut().and_then(Option::as_mut) {
                tighten_relocation(&t, r, crate::stability::precision::DEFAULT_BITS);
            }
        });
        let (claims, claiming) = over(&pool, &relocations, |r| {
            let r = r.lock().ok()?.take()?;
            let points = r.lec.as_ref().map_or(0, |l| l.samples);
            Some((Claim::from_relocation(r), points))
        });
        seconds += tightening + claiming;
        tighten_seconds += tightening;
        let claims: Vec<Claim> = claims
            .into_iter()
            .flatten()
            .filter_map(|(c, points)| {
                sample_points += points;
                c
            })
            .collect();
        let (h, c) = over(&pool, &claims, |claim| check_local(&t, claim).holds());
        seconds += s;
        check_seconds += c;
        targets += claims.len();
        held += h.iter().filter(|&&h| h).count();
    }
    drop(phases);
    let nodes = interior.len();
    let us = |sec: f64, m: usize| sec * 1e6 / m.max(1) as f64;
    if s.json {
        println!(
            "{{\"n\": {}, \"nodes\": {nodes}, \"method\": \"{}\", \"samples\": {}, \"sample_points_per_node\": {:.2}, \"threads\": {}, \"seconds\": {seconds:.6}, \"per_node_us\": {:.3}, \"targets\": {}, \"tightening\": {{\"seconds\": {tighten_seconds:.6}, \"share\": {:.4}}}, \"check\": {{\"seconds\": {check_seconds:.6}, \"per_node_us\": {:.3}, \"holds\": {held}}}}}",
            s.n,
            method.name(),
            b.samples,
            sample_points as f64 / nodes.max(1) as f64,
            b.threads,
            us(seconds, nodes),
            targets,
            tighten_seconds / seconds.max(f64::MIN_POSITIVE),
            us(check_seconds, targets)
        );
    } else {
        println!(
            "relocate ({}): {nodes} interior nodes in {seconds:.3} s ({:.1} us per node; {:.1} % of it tightening the radii to 2^-50), {} targets; checker {check_seconds:.3} s ({:.1} us per certificate), {held} hold",
            method.name(),
            us(seconds, nodes),
            100.0 * tighten_seconds / seconds.max(f64::MIN_POSITIVE),
            targets,
            us(check_seconds, targets)
        );
    }
    Ok(())
}

pub fn run(a: Args) -> Result<(), CliError> {
    match a.what {
        What::Relocate(b) => bench_relocate(b),
        What::Refine(b) => bench_refine(b),
        What::FreeRegion(b) => {
            let s = b.size;
            s.check()?;
            let pts = PointSet::from_f64(&uniform_points(s.n, s.seed))?;
            // The triangulation and the radii, each the best of three runs
            // taken in turn (the host is shared), before the free regions
            // churn the process's memory.
            let run = || -> Result<(Triangulation, f64, f64), CliError> {
                let start = Instant::now();
                let t = Triangulation::new(pts.clone())?;
                let tri = start.elapsed().as_secs_f64();
                let rho = time_stability_radii(&t, b.threads)?;
                Ok((t, tri, rho))
            };
            // One line (or bar) per phase, between the timings.
            let mut phases = super::progress::Phases::new("bench free-region");
            phases.update("triangulation and radii", 0, 3, "runs");
            let (mut t, mut tri_seconds, mut rho_seconds) = run()?;
            for k in 1..3 {
                phases.update("triangulation and radii", k, 3, "runs");
                let (again, tri, rho) = run()?;
                (t, tri_seconds, rho_seconds) = (again, tri_seconds.min(tri), rho_seconds.min(rho));
            }
            phases.update("free regions", 0, u64::from(b.repeat.max(1)), "runs");
            let (per, mut seconds) = time_boundaries(&t, b.threads)?;
            let mut runs = vec![seconds];
            for k in 1..b.repeat {
                phases.update("free regions", u64::from(k), u64::from(b.repeat), "runs");
                let (_, again) = time_boundaries(&t, b.threads)?;
                seconds = seconds.min(again);
                runs.push(again);
            }
            let nodes = per.len();
            let fast = per.iter().filter(|&&f| f).count() as f64 / nodes.max(1) as f64;
            let full = if b.full {
                phases.update("full free regions", 0, 0, "runs");
                Some(time_full_free_regions(&t, b.threads)?)
            } else {
                None
            };
            phases.update("tightening", 0, 0, "runs");
            let tightening = time_tightening(&t, b.threads)?;
            drop(phases);
            let share = tightening / (seconds + tightening).max(f64::MIN_POSITIVE);
            let us = |sec: f64| sec * 1e6 / nodes.max(1) as f64;
            if s.json {
                let full = full
                    .map(|f| {
                        format!(
                            ", \"full\": {{\"seconds\": {f:.6}, \"per_node_us\": {:.3}}}",
                            us(f)
                        )
                    })
                    .unwrap_or_default();
                let runs = runs
                    .iter()
                    .map(|&r| format!("{:.3}", us(r)))
                    .collect::<Vec<_>>()
                    .join(", ");
                println!(
                    "{{\"n\": {}, \"nodes\": {nodes}, \"threads\": {}, \"seconds\": {seconds:.6}, \"per_node_us\": {:.3}, \"runs_per_node_us\": [{runs}], \"float_first_share\": {fast:.6}, \"stability_radius\": {{\"seconds\": {rho_seconds:.6}, \"per_node_us\": {:.3}}}, \"triangulation\": {{\"seconds\": {tri_seconds:.6}, \"per_node_us\": {:.3}}}, \"tightening\": {{\"seconds\": {tightening:.6}, \"per_node_us\": {:.3}, \"share\": {share:.4}}}{full}}}",
                    s.n,
                    b.threads,
                    us(seconds),
                    us(rho_seconds),
                    us(tri_seconds),
                    us(tightening)
                );
            } else {
                println!(
                    "free regions: {nodes} nodes in {seconds:.3} s ({:.1} us per node, fastest of {} run(s), {} thread(s), {:.2} % by the float-first path); stability radii alone: {rho_seconds:.3} s ({:.2} us per node); the triangulation (single-threaded): {tri_seconds:.3} s ({:.2} us per node)",
                    us(seconds),
                    b.repeat,
                    b.threads,
                    100.0 * fast,
                    us(rho_seconds),
                    us(tri_seconds)
                );
                println!(
                    "tightening every printed radius to 2^-50: {tightening:.3} s ({:.2} us per node, {:.1} % of the free regions and it)",
                    us(tightening),
                    100.0 * share
                );
                if let Some(f) = full {
                    println!("full free regions (exact coefficients, vertices, MPFR area): {f:.3} s ({:.1} us per node)", us(f));
                }
            }
            Ok(())
        }
        What::Delaunay(s) => {
            s.check()?;
            let pts = PointSet::from_f64(&uniform_points(s.n, s.seed))?;
            let mut phases = super::progress::Phases::new("bench delaunay");
            phases.update("triangulation", 0, s.n as u64, "points");
            let start = Instant::now();
            let t = Triangulation::new(pts)?;
            let seconds = start.elapsed().as_secs_f64();
            drop(phases);
            let triangles = t.triangles().count();
            let rss = peak_rss_mb()
                .map(|m| format!("{m:.1}"))
                .unwrap_or_else(|| "null".into());
            if s.json {
                println!("{{\"n\": {}, \"seconds\": {seconds:.6}, \"triangles\": {triangles}, \"peak_rss_mb\": {rss}}}", s.n);
            } else {
                println!("delaunay: {} points, {triangles} triangles in {seconds:.3} s, peak memory {rss} MB", s.n);
            }
            Ok(())
        }
    }
}
