//! `sadr refine`: the thesis's iterative refinements (CG, CC,
//! quadrangulation) with their per-iteration tables, written in
//! Triangle's formats.

use super::common::InputArgs;
use super::CliError;
use crate::io::output::OutputSet;
use crate::io::triangle::{write_ele, write_node};
use crate::refine::iterative::{
    refine_insert, refine_quad, CcVariant, IterationStats, Mesh, Steiner,
};
use crate::refine::quality::quality;
use crate::refine::smooth::{SmoothReport, Smoother};
use crate::refine::stable::{
    smooth_refine, stable_refine, summary, Smoothing, StableOptions, StableReport,
};
use crate::refine::AngleBound;
use clap::{Args as ClapArgs, ValueEnum};
use serde_json::json;

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Algorithm {
    /// Insert the centroid of every triangle, re-triangulate (thesis §4.2).
    Cg,
    /// Insert circumcentres inside the domain (see --cc-variant), re-triangulate.
    Cc,
    /// Each triangle into 3 quadrilaterals through centroid and midpoints, each split by a diagonal (6 triangles).
    Quad,
    /// Ruppert's Delaunay refinement of the constrained triangulation (a .poly domain, or the convex hull of points).
    Ruppert,
    /// Chew's second algorithm: subsegments split only when a circumcentre lies beyond them, then the free points in their diametral circle deleted.
    Chew,
    /// Ruppert, then Lloyd smoothing (bounds not enforced; the triangles that break them are counted).
    Lloyd,
    /// Ruppert, then ODT smoothing (bounds not enforced; the triangles that break them are counted).
    Odt,
    /// Stability-aware: Ruppert, smoothing, Ruppert's repair, bounded smoothing, then certified relocations of the least stable nodes; every bound kept.
    Stable,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum SmootherArg {
    Lloyd,
    Odt,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum RelocateArg {
    Cg,
    Lec,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum CcArg {
    /// Every triangle whose circumcentre lies inside the convex hull.
    All,
    /// Triangles with no vertex on the hull (the thesis's "internal elements").
    Interior,
    /// Triangles with an angle below --min-angle.
    Skinny,
}

#[derive(ClapArgs, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: InputArgs,
    #[arg(long, value_enum)]
    pub algorithm: Algorithm,
    /// The minimum angle in degrees: triangles with a smaller angle are skinny.
    #[arg(long, default_value_t = 20.0)]
    pub min_angle: f64,
    /// Refinement rounds (cg, cc, quad: default 4, at most 12), smoothing sweeps (lloyd, odt: default 100; stable: default 14).
    #[arg(long, value_parser = clap::value_parser!(u32).range(0..=100_000))]
    pub iterations: Option<u32>,
    /// Stable: the smoother of its smoothing stages.
    #[arg(long, value_enum, default_value = "lloyd")]
    pub smoother: SmootherArg,
    /// Stable: rounds of certified relocation of the least stable nodes.
    #[arg(long, default_value_t = StableOptions::default().polish_rounds as u32, value_parser = clap::value_parser!(u32).range(0..=1000))]
    pub polish_rounds: u32,
    /// Stable: the over-relaxation ω of its free smoothing (1 = plain Lloyd or ODT steps).
    #[arg(long, default_value_t = StableOptions::default().relaxation)]
    pub relaxation: f64,
    /// Stable: sweeps of capped smoothing after the free smoothing (targets kept under 0.995 of the area bound, near the triangles above it).
    #[arg(long, default_value_t = StableOptions::default().capped_sweeps as u32, value_parser = clap::value_parser!(u32).range(0..=100_000))]
    pub capped_sweeps: u32,
    /// Stable: sweeps of bounded smoothing (every move keeps the angle and area bounds).
    #[arg(long, default_value_t = StableOptions::default().bounded_sweeps as u32, value_parser = clap::value_parser!(u32).range(0..=100_000))]
    pub bounded_sweeps: u32,
    /// Lloyd, odt, stable: move the input's points on no segment too, not only the Steiner points (to smooth a given mesh: pass its .poly; Ruppert adds nothing to a mesh that meets the bounds).
    #[arg(long)]
    pub move_input_points: bool,
    /// Lloyd, odt: Steiner points inside segments slide along them after each sweep (Lloyd on the segment); else they stay fixed.
    #[arg(long)]
    pub slide_boundary: bool,
    /// Stable: the share of the free nodes, least ρ/ℓ first, that each polish round visits.
    #[arg(long, default_value_t = StableOptions::default().polish_share)]
    pub polish_share: f64,
    /// Stable: the polish visits only nodes whose ρ/ℓ is below this (within the share).
    #[arg(long, default_value_t = StableOptions::default().polish_below)]
    pub polish_below: f64,
    #[arg(long, value_enum, default_value = "interior")]
    pub cc_variant: CcArg,
    /// Keep Steiner points exact (default: rounded to the nearest f64; predicates stay exact).
    #[arg(long)]
    pub exact: bool,
    /// Ruppert: the largest triangle area allowed.
    #[arg(long)]
    pub max_area: Option<f64>,
    /// Ruppert: at most this many Steiner points (default: what fits in the available memory, at most 50 million); the run stops there with a partial mesh ("stopped": "budget").
    #[arg(long)]
    pub budget: Option<usize>,
    /// Stable: how the polish relocates nodes (the centre of gravity of the free region, or its certified largest empty circle).
    #[arg(long, value_enum, default_value = "cg")]
    pub relocate: RelocateArg,
    /// Ruppert on a .poly: add the crossing points of intersecting segments as vertices (else crossings are an error).
    #[arg(long)]
    pub split_intersections: bool,
    /// Ruppert on a .poly: mesh the whole convex hull (holes still removed).
    #[arg(long)]
    pub convex_hull: bool,
    /// Write PREFIX.node and PREFIX.ele (and PREFIX.poly for Ruppert's segments).
    #[arg(short = 'o', long = "output", value_name = "PREFIX")]
    pub output: Option<String>,
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<(), CliError> {
    let bound = AngleBound::new(a.min_angle).ok_or_else(|| {
        CliError::new(format!(
            "--min-angle must be in (0, 90) degrees, got {}",
            a.min_angle
        ))
    })?;
    let iterative = matches!(a.algorithm, Algorithm::Cg | Algorithm::Cc | Algorithm::Quad);
    if iterative && (a.max_area.is_some() || a.budget.is_some()) {
        return Err(CliError::new(
            "--max-area and --budget apply to ruppert, chew, lloyd, odt and stable; cg, cc and quad run --iterations rounds",
        ));
    }
    match a.algorithm {
        Algorithm::Ruppert
        | Algorithm::Chew
        | Algorithm::Lloyd
        | Algorithm::Odt
        | Algorithm::Stable => run_ruppert(a, bound),
        Algorithm::Cg => run_iterative(a, bound, None),
        Algorithm::Cc => {
            let v = match a.cc_variant {
                CcArg::All => CcVariant::All,
                CcArg::Interior => CcVariant::Interior,
                CcArg::Skinny => CcVariant::Skinny,
            };
            run_iterative(a, bound, Some(v))
        }
        Algorithm::Quad => run_iterative(a, bound, None),
    }
}

/// CG (`cc` None, not quad), CC (`cc` Some) and quadrangulation.
fn run_iterative(a: Args, bound: AngleBound, cc: Option<CcVariant>) -> Result<(), CliError> {
    let loaded = a.input.load()?;
    let points: Vec<_> = (0..loaded.points.len() as u32)
        .map(|i| loaded.points.point(i))
        .collect();
    let n_input = points.len();
    let mode = if a.exact {
        Steiner::Exact
    } else {
        Steiner::Rounded
    };
    // One line per round (rounds are few and each can be long), with the
    // coordinates' size when they are exact.
    let progress = |r: &IterationStats| {
        if r.iteration > 0 && !super::progress::quiet() {
            let size = if a.exact {
                format!(
                    ", exact coordinates {:.1} MB (the largest point {} bits)",
                    r.bits as f64 / 8.0 / f64::from(1 << 20),
                    r.largest_bits
                )
            } else {
                String::new()
            };
            eprintln!(
                "refine: iteration {} of {}: {} points, {} triangles{size}",
                r.iteration,
                a.iterations.unwrap_or(4),
                r.points,
                r.triangles
            );
        }
    };
    let iterations = a.iterations.unwrap_or(4) as usize;
    if iterations > 12 {
        return Err(CliError::new(format!(
            "--iterations for {:?} must be at most 12 (each round multiplies the points), got {iterations}",
            a.algorithm
        )));
    }
    let (mesh, rows) = if a.algorithm == Algorithm::Quad {
        refine_quad(points, iterations, &bound, mode, progress)
    } else {
        refine_insert(points, iterations, &bound, cc, mode, progress)
    }
    .map_err(CliError::from)?;
    let approx: Vec<[f64; 2]> = mesh.points.iter().map(|p| p.approx()).collect();
    let q = quality(&mesh.points, &approx, &mesh.triangles, &bound);
    if let Some(prefix) = &a.output {
        write_mesh(prefix, &mesh)?;
    }
    let last = rows.last().copied();
    if a.json {
        let table: Vec<_> = rows.iter().map(|r| json!({"iteration": r.iteration, "points": r.points, "triangles": r.triangles, "skinny": r.skinny})).collect();
        println!(
            "{}",
            json!({
                "algorithm": format!("{:?}", a.algorithm).to_lowercase(),
                "min_angle": a.min_angle,
                "vertices": last.map(|r| r.points),
                "triangles": q.triangles,
                "steiner_points": mesh.points.len() - n_input,
                "min_angle_deg": q.min_angle_deg,
                "max_angle_deg": q.max_angle_deg,
                "max_area": q.max_area,
                "max_radius_edge": q.max_radius_edge,
                "below_bound": q.skinny,
                "below_bound_reasons": if q.skinny > 0 { json!({"the method inserts points without targeting the bound": q.skinny}) } else { json!({}) },
                "min_angle_histogram": q.min_angle_histogram,
                "needles": q.needles,
                "caps": q.caps,
                "max_aspect_ratio": q.max_aspect_ratio,
                "iterations": table,
                "exact": a.exact,
            })
        );
    } else {
        println!(
            "| iteration | points | triangles | skinny (< {}°) |\n|---|---|---|---|",
            a.min_angle
        );
        for r in &rows {
            println!(
                "| {} | {} | {} | {} |",
                r.iteration, r.points, r.triangles, r.skinny
            );
        }
        println!(
            "\nminimum angle {:.3}°, maximum angle {:.3}°, largest area {:.4e}",
            q.min_angle_deg, q.max_angle_deg, q.max_area
        );
    }
    Ok(())
}

/// PREFIX.node and PREFIX.ele, 0-based, exact, all or nothing.
pub fn write_mesh(prefix: &str, mesh: &Mesh) -> Result<(), CliError> {
    let mut out = OutputSet::new();
    out.add(format!("{prefix}.node"), write_node(&mesh.points, 0));
    out.add(format!("{prefix}.ele"), write_ele(&mesh.triangles, 0));
    out.commit()?;
    Ok(())
}

/// The domain of a refinement: a .poly graph, or the points alone.
pub fn load_domain(input: &InputArgs) -> Result<crate::io::triangle::Pslg, CliError> {
    if input.input.ends_with(".poly") {
        return Ok(crate::io::triangle::read_poly(&input.input)?);
    }
    let loaded = input.load()?;
    let points = (0..loaded.points.len() as u32)
        .map(|i| loaded.points.point(i))
        .collect();
    Ok(crate::io::triangle::Pslg {
        points,
        segments: Vec::new(),
        holes: Vec::new(),
        base: loaded.node_base,
    })
}

fn run_ruppert(a: Args, bound: AngleBound) -> Result<(), CliError> {
    use crate::refine::ruppert::{ruppert, RuppertOptions};
    let max_area = match a.max_area {
        Some(m) if m > 0.0 && m.is_finite() => Some(
            rug::Rational::from_f64(m).ok_or_else(|| CliError::new("--max-area must be finite"))?,
        ),
        Some(m) => {
            return Err(CliError::new(format!(
            "--max-area must be a finite positive area, got {m} (leave it out for no area bound)"
        )))
        }
        None => None,
    };
    if !(a.polish_share > 0.0 && a.polish_share <= 1.0) {
        return Err(CliError::new(format!(
            "--polish-share must be in (0, 1], got {}",
            a.polish_share
        )));
    }
    if !(a.relaxation > 0.0 && a.relaxation < 2.0) {
        return Err(CliError::new(format!(
            "--relaxation must be in (0, 2) (over-relaxation diverges at 2 and beyond), got {}",
            a.relaxation
        )));
    }
    if a.polish_below.is_nan() {
        return Err(CliError::new("--polish-below must be a number"));
    }
    let mut domain = load_domain(&a.input)?;
    if a.split_intersections {
        let extra = crate::geom::segments::crossing_points(&domain.points, &domain.segments);
        domain.points.extend(extra);
    }
    let n_input = domain.points.len();
    let area = super::refine_limits::domain_area(&domain, a.convex_hull);
    let budget = super::refine_limits::budget(a.min_angle, a.budget, area, a.max_area)?;
    if a.min_angle > super::refine_limits::MAX_MIN_ANGLE {
        eprintln!("sadr: warning: --min-angle {}° is above what Ruppert's refinement ends at in practice; the run stops at the Steiner budget ({budget})", a.min_angle);
    }
    let opts = RuppertOptions {
        bound: bound.clone(),
        max_area,
        mode: if a.exact {
            Steiner::Exact
        } else {
            Steiner::Rounded
        },
        budget,
        convex_hull: a.convex_hull,
        chew: a.algorithm == Algorithm::Chew,
    };
    let smoother = match a.smoother {
        SmootherArg::Lloyd => Smoother::Lloyd,
        SmootherArg::Odt => Smoother::Odt,
    };
    // Ruppert's stages count points against an estimate from the area
    // bound (when there is one: about 0.6 points per bound's area, as its
    // triangles fill 0.6 to 1 of the bound); the others their sweeps or rounds.
    let expected = match (area, a.max_area) {
        (Some(d), Some(m)) if m > 0.0 => (0.6 * d / m).min(budget as f64) as u64,
        _ => 0,
    };
    let phases = std::cell::RefCell::new(super::progress::Phases::new("refine"));
    let report = |stage: &str, k: usize, n: usize| {
        let mut phases = phases.borrow_mut();
        match stage {
            "ruppert" | "repair" => {
                phases.update(stage, n as u64, expected.max(n as u64), "points")
            }
            _ => phases.update(stage, k as u64, n as u64, "steps"),
        }
    };
    // Exact Steiner points: their size, each time it has doubled.
    let mut next_size = crate::refine::ruppert::FIRST_SIZE_REPORT_BITS;
    let mut sized = |p: &crate::refine::ruppert::Progress| {
        if p.exact_bits >= next_size {
            while p.exact_bits >= next_size {
                next_size *= 2;
            }
            phases.borrow_mut().note(&format!(
                "exact coordinates {:.1} MB after {} Steiner points (the largest point {} bits; the limit is {} MB)",
                p.exact_bits as f64 / 8.0 / f64::from(1 << 20),
                p.steiner,
                p.largest_bits,
                crate::refine::iterative::EXACT_LIMIT_BITS / 8 / (1 << 20)
            ));
        }
    };
    let mut stable = None;
    let mut smoothing = None;
    let r = match a.algorithm {
        Algorithm::Stable => {
            let so = StableOptions {
                smoother,
                sweeps: a
                    .iterations
                    .map_or(StableOptions::default().sweeps, |i| i as usize),
                relocate: match a.relocate {
                    RelocateArg::Cg => crate::stability::relocate::Method::Cg,
                    RelocateArg::Lec => crate::stability::relocate::Method::Lec,
                },
                polish_rounds: a.polish_rounds as usize,
                capped_sweeps: a.capped_sweeps as usize,
                bounded_sweeps: a.bounded_sweeps as usize,
                relaxation: a.relaxation,
                polish_share: a.polish_share,
                polish_below: a.polish_below,
                move_input: a.move_input_points,
                measure: true,
                until: None,
            };
            let (r, rep) = stable_refine(
                domain.points,
                &domain.segments,
                &domain.holes,
                opts,
                so,
                report,
            )
            .map_err(CliError::from)?;
            stable = Some(rep);
            r
        }
        Algorithm::Lloyd | Algorithm::Odt => {
            let which = if a.algorithm == Algorithm::Lloyd {
                Smoother::Lloyd
            } else {
                Smoother::Odt
            };
            let (r, rep) = smooth_refine(
                domain.points,
                &domain.segments,
                &domain.holes,
                opts,
                Smoothing {
                    smoother: which,
                    sweeps: a.iterations.unwrap_or(100) as usize,
                    move_input: a.move_input_points,
                    slide: a.slide_boundary,
                },
                report,
            )
            .map_err(CliError::from)?;
            smoothing = Some(rep);
            r
        }
        _ => ruppert(domain.points, &domain.segments, &domain.holes, opts, |p| {
            report("ruppert", p.steiner, p.points);
            sized(p);
        })
        .map_err(CliError::from)?,
    };
    drop(phases);
    let approx: Vec<[f64; 2]> = r.mesh.points.iter().map(|p| p.approx()).collect();
    let q = quality(&r.mesh.points, &approx, &r.mesh.triangles, &bound);
    if let Some(prefix) = &a.output {
        let (mesh, segments) = r.mesh.compacted(r.input_points, &r.segments);
        let mut out = OutputSet::new();
        out.add(format!("{prefix}.node"), write_node(&mesh.points, 0));
        out.add(format!("{prefix}.ele"), write_ele(&mesh.triangles, 0));
        out.add(
            format!("{prefix}.poly"),
            crate::io::triangle::write_poly(&mesh.points, &segments, &domain.holes, 0),
        );
        out.commit()?;
    }
    let used = r.mesh.vertex_count();
    let name = format!("{:?}", a.algorithm).to_lowercase();
    let measured = if a.json {
        let flags = crate::refine::measure::boundary_flags(&r.triangulation);
        Some(crate::refine::measure::stability_of_mesh(&r.mesh, &flags).map_err(CliError::from)?)
    } else {
        None
    };
    if a.json {
        let smooth_json = |s: &SmoothReport| json!({"sweeps": s.sweeps, "moved": s.moved, "outside_kernel": s.outside_kernel, "refused_bounds": s.refused_bounds, "skipped": s.skipped, "slid": s.slid, "last_step": s.last_step});
        let stability = stable.as_ref().map(|s| stable_json(s, &smooth_json));
        println!(
            "{}",
            json!({
                "algorithm": name,
                "stability": stability,
                "smoothing": smoothing.as_ref().map(smooth_json),
                "min_angle": a.min_angle,
                "vertices": used,
                "triangles": q.triangles,
                "steiner_points": r.steiner_points,
                "input_points": n_input,
                "min_angle_deg": q.min_angle_deg,
                "max_angle_deg": q.max_angle_deg,
                "max_area": q.max_area,
                "below_bound": r.below_bound,
                "below_bound_reasons": r.below_bound_reasons,
                "budget_reached": r.budget_reached,
                "stopped": if r.budget_reached { json!("budget") } else { serde_json::Value::Null },
                "min_angle_histogram": q.min_angle_histogram,
                "needles": q.needles,
                "caps": q.caps,
                "max_aspect_ratio": q.max_aspect_ratio,
                "exact": a.exact,
                "rho_over_l": measured.as_ref().map(|m| json!({
                    "interior": spread_json(&m.interior),
                    "boundary": spread_json(&m.boundary),
                    "corners": m.corners,
                })),
            })
        );
    } else {
        if let Some(s) = &stable {
            let ([b0, b1, _], [a0, a1, _]) = (summary(&s.rho_before), summary(&s.rho_after));
            println!(
                "stable: Ruppert {} vertices; {} slack points, {} smoothing sweeps, {} repair points, polish moved {} of {} tried; free Steiner points' stability radius min {b0:.3e} -> {a0:.3e}, median {b1:.3e} -> {a1:.3e}; {} nodes off the boundary at rho = 0",
                s.ruppert_vertices, s.slack_points, s.smoothing.sweeps, s.repair_points, s.polish.moved, s.polish.tried, s.zero.len()
            );
        }
        if let Some(s) = &smoothing {
            println!(
                "{name}: {} sweeps, {} moves, last step {:.3e} of the shortest edge",
                s.sweeps, s.moved, s.last_step
            );
        }
        println!("{name}: {used} vertices ({} Steiner), {} triangles; minimum angle {:.3}°, largest area {:.4e}; {} below the bound {:?}", r.steiner_points, q.triangles, q.min_angle_deg, q.max_area, r.below_bound, r.below_bound_reasons);
    }
    if r.budget_reached {
        eprintln!("sadr: warning: stopped at the Steiner budget ({budget}): the mesh is partial");
    }
    Ok(())
}

/// The stable refinement's report as JSON.
fn stable_json(
    s: &StableReport,
    smooth_json: &dyn Fn(&SmoothReport) -> serde_json::Value,
) -> serde_json::Value {
    let stats = |v: &[f64]| {
        let [min, median, mean] = summary(v);
        json!({"min": min, "median": median, "mean": mean})
    };
    json!({
        "ruppert_vertices": s.ruppert_vertices,
        "slack_points": s.slack_points,
        "smoothing": smooth_json(&s.smoothing),
        "capped_smoothing": smooth_json(&s.capped),
        "squeeze": smooth_json(&s.squeeze),
        "bounded_smoothing": smooth_json(&s.bounded),
        "repair_points": s.repair_points,
        "polish": {"rounds": s.polish.rounds, "tried": s.polish.tried, "moved": s.polish.moved, "refused_quality": s.polish.refused_quality, "capped": s.polish.capped, "outside_region": s.polish.outside_region, "refused_neighbours": s.polish.refused_neighbours, "seconds": s.polish.seconds, "unchanged": s.polish.unchanged, "slides_tried": s.polish.slides_tried, "slides": s.polish.slides},
        "rho_before": stats(&s.rho_before),
        "rho_after": stats(&s.rho_after),
        "zero_radius": s.zero.iter().map(|(v, why)| json!({"node": v, "why": why})).collect::<Vec<_>>(),
        "stage_seconds": s.stage_seconds.iter().map(|(k, t)| json!([k, t])).collect::<Vec<_>>(),
    })
}

/// ρ/ℓ quantiles as JSON.
pub fn spread_json(s: &crate::refine::measure::Spread) -> serde_json::Value {
    json!({"nodes": s.nodes, "rho_zero": s.zero, "rho_zero_share": s.zero_share(), "min": s.min, "p1": s.p1, "p5": s.p5, "median": s.median})
}
