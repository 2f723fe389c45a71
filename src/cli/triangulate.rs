//! `sadr triangulate`: the exact Delaunay triangulation of a point set.

use super::common::InputArgs;
use super::CliError;
use crate::io::output::OutputSet;
use crate::io::{dcel_text, svg, triangle};
use crate::mesh::Triangulation;
use clap::Args as ClapArgs;
use std::fmt::Write as _;

#[derive(ClapArgs, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: InputArgs,
    /// Print {"vertices": n, "triangles": [[i, j, k], ...], "duplicates": [[kept, dropped], ...], "hull": [...]} (ccw, input indices).
    #[arg(long)]
    pub json: bool,
    /// Write PREFIX.node and PREFIX.ele (Triangle's formats, exact coordinates).
    #[arg(short = 'o', long = "output", value_name = "PREFIX")]
    pub output: Option<String>,
    /// Also write an SVG picture.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<String>,
    /// Also write the mesh in the DCEL text format (docs/formats.md).
    #[arg(long, value_name = "FILE")]
    pub dcel: Option<String>,
}

/// The `--json` document of a triangulation.
pub fn triangulation_json(t: &Triangulation) -> String {
    let tris = t.canonical_triangles();
    let mut s = String::with_capacity(tris.len() * 24 + 64);
    let _ = write!(s, "{{\"vertices\": {}, \"triangles\": [", t.num_points());
    for (i, [a, b, c]) in tris.iter().enumerate() {
        let _ = write!(s, "{}[{a}, {b}, {c}]", if i == 0 { "" } else { ", " });
    }
    s.push_str("], \"duplicates\": [");
    for (i, (k, d)) in t.duplicates().iter().enumerate() {
        let _ = write!(s, "{}[{k}, {d}]", if i == 0 { "" } else { ", " });
    }
    s.push_str("], \"hull\": [");
    for (i, v) in t.hull().iter().enumerate() {
        let _ = write!(s, "{}{v}", if i == 0 { "" } else { ", " });
    }
    s.push_str("]}\n");
    s
}

/// The output files a triangulation is written to (not yet committed).
pub fn outputs(
    t: &Triangulation,
    base: u32,
    prefix: Option<&str>,
    svg_path: Option<&str>,
    dcel_path: Option<&str>,
) -> OutputSet {
    let mut out = OutputSet::new();
    if let Some(prefix) = prefix {
        let points: Vec<_> = (0..t.num_points() as u32)
            .map(|i| t.points().point(i))
            .collect();
        out.add(
            format!("{prefix}.node"),
            triangle::write_node(&points, base),
        );
        out.add(
            format!("{prefix}.ele"),
            triangle::write_ele(&t.canonical_triangles(), base),
        );
    }
    if let Some(path) = svg_path {
        out.add(
            path,
            svg::triangulation_svg(t, "sadr: Delaunay triangulation"),
        );
    }
    if let Some(path) = dcel_path {
        out.add(path, dcel_text::write_dcel(t));
    }
    out
}

pub fn run(a: Args) -> Result<(), CliError> {
    let loaded = a.input.load()?;
    let t = Triangulation::new(loaded.points)?;
    let out = outputs(
        &t,
        loaded.node_base,
        a.output.as_deref(),
        a.svg.as_deref(),
        a.dcel.as_deref(),
    );
    out.commit()?;
    if a.json {
        print!("{}", triangulation_json(&t));
    } else {
        println!(
            "{} points, {} triangles, {} hull vertices, {} duplicates",
            t.num_points(),
            t.triangles().count(),
            t.hull().len(),
            t.duplicates().len()
        );
    }
    Ok(())
}
