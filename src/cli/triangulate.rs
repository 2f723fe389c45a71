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
    /// Also write the Voronoi diagram (exact vertices and ray directions): FILE.svg draws it over the triangulation, FILE.json lists it ({"vertices": [{"x", "y"}], "edges": [{"sites", "from", "to" | "direction"}]}).
    #[arg(long, value_name = "FILE.svg|FILE.json")]
    pub voronoi: Option<String>,
    #[command(flatten)]
    pub view: super::common::ViewArgs,
    /// For a .poly input: keep every triangle of the convex hull (holes are still removed).
    #[arg(long)]
    pub convex_hull: bool,
    /// For a .poly input: add the crossing points of intersecting segments as vertices (else crossings are an error).
    #[arg(long)]
    pub split_intersections: bool,
}

/// The `--json` document of a triangulation, with the exact tie report:
/// `delaunay_unique` and the `cocircular_edges` where another Delaunay
/// triangulation flips.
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
    let ties = t.cocircular_edges();
    let _ = write!(
        s,
        "], \"delaunay_unique\": {}, \"cocircular_edges\": [",
        ties.is_empty()
    );
    for (i, [x, y]) in ties.iter().enumerate() {
        let _ = write!(s, "{}[{x}, {y}]", if i == 0 { "" } else { ", " });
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

/// The Voronoi file's text, by the path's extension.
fn voronoi_file(t: &Triangulation, path: &str) -> Result<String, CliError> {
    let v = crate::mesh::voronoi::Voronoi::of(t);
    if path.ends_with(".svg") {
        Ok(crate::io::voronoi_out::voronoi_svg(t, &v))
    } else if path.ends_with(".json") {
        Ok(format!("{}\n", crate::io::voronoi_out::voronoi_json(&v)))
    } else {
        Err(CliError::new(format!(
            "--voronoi {path}: the file must end in .svg or .json"
        )))
    }
}

pub fn run(a: Args) -> Result<(), CliError> {
    if a.input.input.ends_with(".poly") {
        return run_poly(a);
    }
    let loaded = a.input.load()?;
    let large = loaded.points.len() >= super::progress::LARGE_INPUT;
    let mut phases = super::progress::Phases::new("triangulate");
    if large {
        phases.update("triangulation", 0, loaded.points.len() as u64, "points");
    }
    let t = Triangulation::new(loaded.points)?;
    if large {
        phases.update("output", 0, 0, "files");
    }
    let mut out = outputs(
        &t,
        loaded.node_base,
        a.output.as_deref(),
        a.svg.as_deref(),
        a.dcel.as_deref(),
    );
    if let Some(path) = &a.voronoi {
        out.add(path, voronoi_file(&t, path)?);
    }
    a.view.add_to(
        &mut out,
        t.points().approx_all(),
        &t.canonical_triangles(),
        Vec::new(),
    );
    out.commit()?;
    drop(phases);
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

/// A `.poly` input: the constrained Delaunay triangulation of the graph,
/// with the outside and the holes removed (Triangle's `-p`), or kept up to
/// the convex hull with `--convex-hull`.
fn run_poly(a: Args) -> Result<(), CliError> {
    let path = &a.input.input;
    let mut pslg = triangle::read_poly(path)?;
    if a.split_intersections {
        let extra = crate::geom::segments::crossing_points(&pslg.points, &pslg.segments);
        pslg.points.extend(extra);
    }
    if a.svg.is_some() || a.dcel.is_some() || a.voronoi.is_some() {
        return Err(CliError::new(
            "--svg, --dcel and --voronoi are not available for a .poly input (use -o for .node/.ele/.poly)",
        ));
    }
    let points = crate::geom::PointSet::from_points(pslg.points.clone())?;
    let mut t = Triangulation::constrained(points, &pslg.segments)
        .map_err(|e| CliError::new(format!("{path}: {e}")))?;
    let domain = t
        .checked_domain(&pslg.holes, a.convex_hull)
        .map_err(|e| CliError::new(format!("{path}: {e}")))?;
    let mut tris: Vec<[u32; 3]> = t
        .domain_triangles(&domain)
        .into_iter()
        .map(crate::mesh::delaunay::rotate_min_first)
        .collect();
    tris.sort_unstable();
    let segments = t.constrained_edges();
    let mut out = OutputSet::new();
    if let Some(prefix) = &a.output {
        out.add(
            format!("{prefix}.node"),
            triangle::write_node(&pslg.points, pslg.base),
        );
        out.add(
            format!("{prefix}.ele"),
            triangle::write_ele(&tris, pslg.base),
        );
        out.add(
            format!("{prefix}.poly"),
            triangle::write_poly(&pslg.points, &segments, &pslg.holes, pslg.base),
        );
    }
    a.view
        .add_to(&mut out, t.points().approx_all(), &tris, Vec::new());
    out.commit()?;
    if a.json {
        let j = serde_json::json!({"vertices": t.num_points(), "triangles": tris, "segments": segments, "holes": pslg.holes.len(), "duplicates": t.duplicates()});
        println!("{j}");
    } else {
        println!("{} points, {} segments (as {} constrained edges), {} holes: {} triangles in the domain", t.num_points(), pslg.segments.len(), segments.len(), pslg.holes.len(), tris.len());
    }
    Ok(())
}
