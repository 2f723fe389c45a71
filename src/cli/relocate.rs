//! `sadr relocate` (move a node to the centre of gravity or the largest
//! empty circle of its free region, with a certificate) and `sadr check`
//! (re-verify a certificate with exact arithmetic only).

use super::common::InputArgs;
use super::node::{check_node, triangulate};
use super::CliError;
use crate::io::output::OutputSet;
use crate::io::region_json::interval_text;
use crate::io::relocate_json::{certificate_json, parse_certificate, relocation_json};
use crate::mesh::Triangulation;
use crate::stability::certificate::{check, Certificate};
use crate::stability::precision;
use crate::stability::relocate::{relocate, Method, Options, Relocation};
use clap::{Args as ClapArgs, ValueEnum};
use serde_json::json;

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum MethodArg {
    /// Centroid of the exact region (certified box, shortest dyadic inside it).
    Cg,
    /// The thesis's centroid of the polygon of boundary samples (exact).
    CgPolygon,
    /// Largest empty circle of the boundary samples (Toussaint), certified clearance.
    Lec,
}

impl MethodArg {
    pub fn method(self) -> Method {
        match self {
            MethodArg::Cg => Method::Cg,
            MethodArg::CgPolygon => Method::CgPolygon,
            MethodArg::Lec => Method::Lec,
        }
    }
}

#[derive(ClapArgs, Debug)]
pub struct RelocateArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The node to move (input index, 0-based).
    #[arg(long)]
    pub node: u64,
    #[arg(long, value_enum, default_value = "cg")]
    pub method: MethodArg,
    /// Sample points per boundary piece (cg-polygon); on the longest piece, the others at
    /// the same spacing (lec: quadrupled, up to 4096, while no Voronoi vertex is inside).
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: u32,
    /// Relative precision of every printed interval: radii at most 2^-BITS times their value
    /// wide, the centroid box at most 2^-BITS times the region's diameter (above 50, the
    /// radii's ends are also printed as decimal strings, `<key>_decimal` in JSON).
    #[arg(long, value_name = "BITS", default_value_t = crate::stability::precision::DEFAULT_BITS, value_parser = clap::value_parser!(u32).range(1..=crate::stability::precision::MAX_BITS as i64))]
    pub precision: u32,
    /// When the method gives no point inside the region, try the largest empty circle instead.
    #[arg(long)]
    pub fallback_lec: bool,
    #[arg(long)]
    pub json: bool,
    /// Write the certificate of the move here (only when there is a target).
    #[arg(long, value_name = "FILE")]
    pub certificate: Option<String>,
}

#[derive(ClapArgs, Debug)]
pub struct CheckArgs {
    /// A certificate written by `sadr relocate --certificate`.
    pub certificate: String,
    /// Print the checks as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Relocates v; with `fallback_lec`, the LEC when the first method gives no target.
pub fn relocate_node(
    t: &Triangulation,
    v: u32,
    method: Method,
    opts: &Options,
    fallback_lec: bool,
) -> Result<Relocation, CliError> {
    let r = relocate(t, v, method, opts).ok_or_else(|| CliError::new("not a vertex"))?;
    if r.target.is_none() && fallback_lec && method != Method::Lec {
        return relocate(t, v, Method::Lec, opts).ok_or_else(|| CliError::new("not a vertex"));
    }
    Ok(r)
}

pub fn run_relocate(a: RelocateArgs) -> Result<(), CliError> {
    if a.input.input.ends_with(".poly") {
        // Relocation is defined for the nodes of a Delaunay triangulation of
        // points; a mesh's segment and corner nodes cannot take a CG or LEC
        // position (their free set is an interval of the segment, or none).
        return Err(CliError::new(format!(
            "{}: relocate takes a point set (.node, .json or x y text), not a .poly domain; for a mesh node, free-region and stability report its free interval along its segment",
            a.input.input
        )));
    }
    let t = triangulate(&a.input)?;
    let v = check_node(&t, a.node)?;
    let opts = Options {
        samples: a.samples as usize,
        precision: a.precision,
    };
    let mut r = relocate_node(&t, v, a.method.method(), &opts, a.fallback_lec)?;
    precision::tighten_relocation(&t, &mut r, a.precision);
    let changes = precision::neighbour_changes(&t, &r, a.precision);
    if let Some(path) = &a.certificate {
        match Certificate::of(&t, &r) {
            Some(c) => {
                let mut out = OutputSet::new();
                out.add(path, format!("{:#}\n", certificate_json(&c)));
                out.commit()?;
            }
            None => eprintln!(
                "sadr: no certificate written: {}",
                r.reason.as_deref().unwrap_or("no target")
            ),
        }
    }
    if a.json {
        println!("{}", relocation_json(&r, &changes, a.precision));
        return Ok(());
    }
    let pair = |i: &crate::exact::Interval| {
        let [lo, hi] = interval_text(i, a.precision);
        format!("[{lo}, {hi}]")
    };
    println!("node {v} ({}), method {}", r.kind.name(), r.method.name());
    if let Some(q) = &r.target {
        let [x, y] = q.approx();
        println!("  target ≈ ({x}, {y}), inside the free region (exact)");
    } else {
        println!("  no target: {}", r.reason.as_deref().unwrap_or("none"));
    }
    println!("  stability radius before {}", pair(&r.rho_before));
    if let Some(after) = &r.rho_after {
        println!(
            "  stability radius after  {}{}",
            pair(after),
            if r.improves {
                " (more stable)"
            } else {
                " (no improvement)"
            }
        );
    }
    let down = changes.iter().filter(|c| c.after.below(&c.before)).count();
    println!(
        "  neighbours less stable after the move: {down} of {}",
        changes.len()
    );
    Ok(())
}

pub fn run_check(a: CheckArgs) -> Result<(), CliError> {
    let malformed = |m: String| CliError {
        message: format!("{}: malformed certificate: {m}", a.certificate),
        code: 2,
    };
    let text = std::fs::read_to_string(&a.certificate).map_err(|e| malformed(e.to_string()))?;
    let cert = parse_certificate(&text).map_err(|e| malformed(e.to_string()))?;
    let report = check(&cert);
    if a.json {
        let checks: Vec<_> = report
            .checks
            .iter()
            .map(|c| json!({"check": c.name, "holds": c.holds, "detail": c.detail}))
            .collect();
        println!("{}", json!({"holds": report.holds(), "checks": checks}));
    } else {
        for c in &report.checks {
            println!(
                "{:<16} {}  {}",
                c.name,
                if c.holds { "ok  " } else { "FAIL" },
                c.detail
            );
        }
    }
    if report.holds() {
        Ok(())
    } else {
        let first = report
            .checks
            .iter()
            .find(|c| !c.holds)
            .map(|c| c.detail.clone())
            .unwrap_or_default();
        Err(CliError {
            message: format!("the certificate does not hold: {first}"),
            code: 1,
        })
    }
}
