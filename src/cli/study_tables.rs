//! `sadr study thesis-tables`: the structure of the thesis's Tables
//! 4.4-4.12. CC refinement (interior triangles, the thesis's "internal
//! elements") of a seeded 10-point set at minimum angles 5, 10, 15 and 30
//! over 8 iterations; CG refinement at 5, 10, 20 and 30 over 4 iterations;
//! Ruppert on a 6-triangle input (a hexagon fanned from its centre) at
//! 30° for decreasing area bounds.

use super::bench::uniform_points;
use super::CliError;
use crate::geom::Point;
use crate::refine::iterative::{refine_insert, CcVariant, IterationStats, Steiner};
use crate::refine::ruppert::{ruppert, RuppertOptions};
use crate::refine::AngleBound;
use clap::Args as ClapArgs;
use rug::Rational;
use serde_json::{json, Value};
use std::fmt::Write as _;

#[derive(ClapArgs, Debug)]
pub struct TablesArgs {
    /// Seed of the 10-point set (uniform in [0, 10]², one decimal).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[arg(long)]
    pub json: bool,
}

/// The seeded 10-point set: coordinates with one decimal in [0, 10).
pub fn ten_points(seed: u64) -> Vec<Point> {
    uniform_points(10, seed)
        .into_iter()
        .map(|[x, y]| {
            let d = |v: f64| Rational::from(((v * 100.0).floor() as i64, 10u32));
            Point::new(d(x), d(y))
        })
        .collect()
}

/// The 6-triangle input: a hexagon of radius 3 (vertices rounded to one
/// decimal) and its centre, the hexagon's sides as segments.
pub fn hexagon() -> (Vec<Point>, Vec<(u32, u32)>) {
    let q = |s: &str| crate::exact::parse_rational(s).unwrap_or_default();
    let mut pts: Vec<Point> = [
        ("3", "0"),
        ("1.5", "2.6"),
        ("-1.5", "2.6"),
        ("-3", "0"),
        ("-1.5", "-2.6"),
        ("1.5", "-2.6"),
    ]
    .iter()
    .map(|(x, y)| Point::new(q(x), q(y)))
    .collect();
    pts.push(Point::new(q("0"), q("0")));
    let segs = (0..6).map(|k| (k, (k + 1) % 6)).collect();
    (pts, segs)
}

fn rows_json(rows: &[IterationStats]) -> Value {
    Value::Array(rows.iter().map(|r| json!({"iteration": r.iteration, "points": r.points, "triangles": r.triangles, "skinny": r.skinny})).collect())
}

fn table(s: &mut String, title: &str, rows: &[IterationStats]) {
    let _ = writeln!(
        s,
        "{title}\n\n| iteration | points | triangles | skinny |\n|---|---|---|---|"
    );
    for r in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            r.iteration, r.points, r.triangles, r.skinny
        );
    }
    s.push('\n');
}

/// One refinement per minimum angle (CC when `cc` is given, else CG): the
/// Markdown tables appended to `md`, the JSON entries returned.
fn series(
    pts: &[Point],
    angles: &[f64],
    rounds: usize,
    cc: Option<CcVariant>,
    name: &str,
    md: &mut String,
) -> Result<Vec<Value>, CliError> {
    let mut out = Vec::new();
    for &angle in angles {
        let b = AngleBound::new(angle).ok_or_else(|| CliError::new("bad angle"))?;
        let (_, rows) = refine_insert(pts.to_vec(), rounds, &b, cc, Steiner::Rounded, |_| {})
            .map_err(CliError::from)?;
        table(
            md,
            &format!("{name} refinement, minimum angle {angle}"),
            &rows,
        );
        out.push(json!({"min_angle": angle, "rows": rows_json(&rows)}));
    }
    Ok(out)
}

pub fn run(a: TablesArgs) -> Result<(), CliError> {
    let pts = ten_points(a.seed);
    let mut md = String::new();
    let _ = writeln!(md, "`sadr study thesis-tables --seed {}`\n", a.seed);
    let cc = series(
        &pts,
        &[5.0, 10.0, 15.0, 30.0],
        8,
        Some(CcVariant::Interior),
        "CC",
        &mut md,
    )?;
    let cg = series(&pts, &[5.0, 10.0, 20.0, 30.0], 4, None, "CG", &mut md)?;
    let (hex, segs) = hexagon();
    let bound = AngleBound::new(30.0).ok_or_else(|| CliError::new("bad angle"))?;
    let mut rup = Vec::new();
    let _ = writeln!(md, "Ruppert's refinement of the 6-triangle hexagon\n\n| initial triangles | area bound | minimum angle | triangles | skinny |\n|---|---|---|---|---|");
    for area in ["8", "3.73", "2.7", "1.99", "1.05", "0.48"] {
        let max_area =
            crate::exact::parse_rational(area).map_err(|e| CliError::new(e.to_string()))?;
        let opts = RuppertOptions {
            bound: bound.clone(),
            max_area: Some(max_area),
            mode: Steiner::Rounded,
            budget: 1_000_000,
            convex_hull: false,
            chew: false,
        };
        let r = ruppert(hex.clone(), &segs, &[], opts, |_| {}).map_err(CliError::from)?;
        let _ = writeln!(
            md,
            "| 6 | {area} | 30 | {} | {} |",
            r.mesh.triangles.len(),
            r.below_bound
        );
        rup.push(json!({"max_area": area.parse::<f64>().unwrap_or(0.0), "min_angle": 30.0, "initial_triangles": 6, "triangles": r.mesh.triangles.len(), "skinny": r.below_bound}));
    }
    if a.json {
        println!(
            "{}",
            json!({"seed": a.seed, "cc": cc, "cg": cg, "ruppert": rup})
        );
    } else {
        print!("{md}");
    }
    Ok(())
}
