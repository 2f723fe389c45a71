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
    /// Ruppert, then each free Steiner point relocated in its free region (certified LEC or CG) when that raises its stability radius and keeps the bounds.
    Stable,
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
    /// Refinement rounds.
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u32).range(0..=12))]
    pub iterations: u32,
    #[arg(long, value_enum, default_value = "interior")]
    pub cc_variant: CcArg,
    /// Keep Steiner points exact (default: rounded to the nearest f64; predicates stay exact).
    #[arg(long)]
    pub exact: bool,
    /// Ruppert: the largest triangle area allowed.
    #[arg(long)]
    pub max_area: Option<f64>,
    /// Ruppert: at most this many Steiner points.
    #[arg(long, default_value_t = 50_000_000)]
    pub budget: usize,
    /// Stable: how Steiner points are relocated.
    #[arg(long, value_enum, default_value = "lec")]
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
    match a.algorithm {
        Algorithm::Ruppert | Algorithm::Chew | Algorithm::Stable => run_ruppert(a, bound),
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
    let progress = |r: &IterationStats| {
        if r.iteration > 0 {
            eprintln!(
                "refine: iteration {} of {}: {} points, {} triangles",
                r.iteration, a.iterations, r.points, r.triangles
            );
        }
    };
    let iterations = a.iterations as usize;
    let (mesh, rows) = if a.algorithm == Algorithm::Quad {
        refine_quad(points, iterations, &bound, mode, progress)
    } else {
        refine_insert(points, iterations, &bound, cc, mode, progress)
    }
    .map_err(CliError::new)?;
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
    if a.min_angle > 34.0 {
        eprintln!("sadr: warning: Ruppert's algorithm is only guaranteed to terminate for minimum angles up to about 20.7°, and rarely does above 34°; the Steiner budget ({}) ends the run", a.budget);
    }
    let max_area = match a.max_area {
        Some(m) if m > 0.0 && m.is_finite() => Some(
            rug::Rational::from_f64(m).ok_or_else(|| CliError::new("--max-area must be finite"))?,
        ),
        Some(m) => {
            return Err(CliError::new(format!(
                "--max-area must be positive, got {m}"
            )))
        }
        None => None,
    };
    let mut domain = load_domain(&a.input)?;
    if a.split_intersections {
        let extra = crate::geom::segments::crossing_points(&domain.points, &domain.segments);
        domain.points.extend(extra);
    }
    let n_input = domain.points.len();
    let opts = RuppertOptions {
        bound: bound.clone(),
        max_area,
        mode: if a.exact {
            Steiner::Exact
        } else {
            Steiner::Rounded
        },
        budget: a.budget,
        convex_hull: a.convex_hull,
        chew: a.algorithm == Algorithm::Chew,
    };
    let (r, stable) = if a.algorithm == Algorithm::Stable {
        let method = match a.relocate {
            RelocateArg::Cg => crate::stability::relocate::Method::Cg,
            RelocateArg::Lec => crate::stability::relocate::Method::Lec,
        };
        let (r, rep) = crate::refine::stable::stable_refine(
            domain.points,
            &domain.segments,
            &domain.holes,
            opts,
            method,
            |k, n| eprintln!("refine: relocating Steiner point {k} of {n}"),
        )
        .map_err(CliError::new)?;
        (r, Some(rep))
    } else {
        let r = ruppert(
            domain.points,
            &domain.segments,
            &domain.holes,
            opts,
            |s, n| eprintln!("refine: {s} Steiner points, {n} points"),
        )
        .map_err(CliError::new)?;
        (r, None)
    };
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
    if a.json {
        let stats = |v: &[f64]| {
            let [min, median, mean] = crate::refine::stable::summary(v);
            json!({"min": min, "median": median, "mean": mean})
        };
        let stability = stable.as_ref().map(|s| json!({"candidates": s.candidates, "moved": s.moved, "refused_quality": s.refused_quality, "rho_before": stats(&s.rho_before), "rho_after": stats(&s.rho_after)}));
        println!(
            "{}",
            json!({
                "algorithm": if stable.is_some() { "stable" } else if a.algorithm == Algorithm::Chew { "chew" } else { "ruppert" },
                "stability": stability,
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
                "min_angle_histogram": q.min_angle_histogram,
                "needles": q.needles,
                "caps": q.caps,
                "max_aspect_ratio": q.max_aspect_ratio,
                "exact": a.exact,
            })
        );
    } else {
        if let Some(s) = &stable {
            let ([b0, _, b2], [a0, _, a2]) = (
                crate::refine::stable::summary(&s.rho_before),
                crate::refine::stable::summary(&s.rho_after),
            );
            println!("stable: {} of {} free Steiner points moved ({} refused for quality); stability radius min {b0:.3e} -> {a0:.3e}, mean {b2:.3e} -> {a2:.3e}", s.moved, s.candidates, s.refused_quality);
        }
        let name = if a.algorithm == Algorithm::Chew {
            "chew"
        } else {
            "ruppert"
        };
        println!("{name}: {used} vertices ({} Steiner), {} triangles; minimum angle {:.3}°, largest area {:.4e}; {} below the bound {:?}", r.steiner_points, q.triangles, q.min_angle_deg, q.max_area, r.below_bound, r.below_bound_reasons);
    }
    Ok(())
}
