//! `sadr free-region`, `sadr stability` and `sadr render`: a node's free
//! region, every node's stability radius, and the picture of a node.

use super::common::InputArgs;
use super::CliError;
use crate::io::mesh_view::{kind_code, NodeField};
use crate::io::output::OutputSet;
use crate::io::region_json::on_segment_json;
use crate::io::region_json::{free_region_json, interval_text, put_interval};
use crate::io::svg_region::stability_svg;
use crate::mesh::Triangulation;
use crate::stability::constraints::neighbourhood;
use crate::stability::precision;
use crate::stability::slide::{on_segment, OnSegment};
use crate::stability::{free_region, RegionKind};
use clap::{Args as ClapArgs, ValueEnum};
use serde_json::json;

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum RegionArg {
    /// R = LR ∩ RR: every constraint.
    Free,
    /// LR: lateral constraints (true orientation).
    Lateral,
    /// RR: radial and hull-edge constraints.
    Radial,
    /// The thesis's LR: intersection of the lateral triangles' discs.
    ThesisLateral,
    /// The thesis's R: its LR ∩ RR.
    ThesisFree,
}

impl RegionArg {
    fn kind(self) -> RegionKind {
        match self {
            RegionArg::Free => RegionKind::Free,
            RegionArg::Lateral => RegionKind::Lateral,
            RegionArg::Radial => RegionKind::Radial,
            RegionArg::ThesisLateral => RegionKind::ThesisLateral,
            RegionArg::ThesisFree => RegionKind::ThesisFree,
        }
    }
}

#[derive(ClapArgs, Debug)]
pub struct FreeRegionArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The node (input index, 0-based).
    #[arg(long)]
    pub node: u64,
    /// Which region.
    #[arg(long, value_enum, default_value = "free")]
    pub region: RegionArg,
    /// Print the region as JSON (exact vertices, constraints, certified area and stability radius).
    #[arg(long)]
    pub json: bool,
    /// Relative precision of every printed interval: width at most 2^-BITS times the value
    /// (above 50, the ends are also printed as decimal strings, `<key>_decimal` in JSON).
    #[arg(long, value_name = "BITS", default_value_t = crate::stability::precision::DEFAULT_BITS, value_parser = clap::value_parser!(u32).range(1..=crate::stability::precision::MAX_BITS as i64))]
    pub precision: u32,
}

#[derive(ClapArgs, Debug)]
pub struct StabilityArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// Print [{"node", "kind", "stability_radius": [lo, hi]}, ...].
    #[arg(long)]
    pub json: bool,
    /// The mesh with the fields stability_radius_lo, stability_radius_hi (the printed
    /// interval's ends, as f64 rounded outwards) and kind (0 interior, 1 hull_adjacent,
    /// 2 hull, 3 segment, 4 corner).
    #[command(flatten)]
    pub view: super::common::ViewArgs,
    /// Relative precision of every printed interval: width at most 2^-BITS times the value
    /// (above 50, the ends are also printed as decimal strings, `<key>_decimal` in JSON).
    #[arg(long, value_name = "BITS", default_value_t = crate::stability::precision::DEFAULT_BITS, value_parser = clap::value_parser!(u32).range(1..=crate::stability::precision::MAX_BITS as i64))]
    pub precision: u32,
}

#[derive(ClapArgs, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The node to draw.
    #[arg(long)]
    pub node: u64,
    /// The SVG file to write.
    #[arg(short = 'o', long = "output", value_name = "FILE.svg")]
    pub output: String,
}

/// Loads and triangulates the input: a point set's Delaunay triangulation,
/// or a `.poly` mesh's constrained Delaunay triangulation with its domain
/// (holes removed; the convex hull when it has no segments).
pub fn triangulate(input: &InputArgs) -> Result<Triangulation, CliError> {
    if input.input.ends_with(".poly") {
        let p = crate::io::triangle::read_poly(&input.input)?;
        let set = crate::geom::PointSet::from_points(p.points)?;
        return Triangulation::of_domain(set, &p.segments, &p.holes).map_err(CliError::from);
    }
    let loaded = input.load()?;
    Ok(Triangulation::new(loaded.points)?)
}

/// Checks that `node` names a vertex of `t`.
pub fn check_node(t: &Triangulation, node: u64) -> Result<u32, CliError> {
    Ok(t.vertex_named(node)?)
}

pub fn run_free_region(a: FreeRegionArgs) -> Result<(), CliError> {
    let t = triangulate(&a.input)?;
    let v = check_node(&t, a.node)?;
    if let Some(s) = on_segment(&t, v) {
        if a.json {
            println!("{}", on_segment_json(v, &s, a.precision));
        } else {
            match &s {
                OnSegment::Piece((pa, pb), sl) => {
                    let ([m0, m1], [p0, p1], [lo, hi]) = (
                        interval_text(&sl.t_minus, a.precision),
                        interval_text(&sl.t_plus, a.precision),
                        interval_text(&sl.radius, a.precision),
                    );
                    println!("node {v} (on the segment {pa}-{pb}): free interval P + t(b - a) for t in ([{m0}, {m1}], [{p0}, {p1}]), stability radius in [{lo}, {hi}]");
                }
                OnSegment::Corner => println!(
                    "node {v} (a corner of the segments): it cannot move, stability radius 0"
                ),
            }
        }
        return Ok(());
    }
    let fr = free_region(&t, v, a.region.kind()).ok_or_else(|| CliError::new("not a vertex"))?;
    if a.json {
        println!("{}", free_region_json(&t, &fr, a.precision));
    } else {
        let [lo, hi] = interval_text(&fr.stability_radius_to(&t, a.precision), a.precision);
        println!(
            "node {v} ({}): {} region, {} component(s), {} boundary pieces, {} vertices, {}{}stability radius in [{lo}, {hi}]",
            fr.kind.name(),
            fr.which.name(),
            fr.components,
            fr.boundary.len(),
            fr.vertices.len(),
            if fr.bounded { "" } else { "unbounded, " },
            if fr.p_on_boundary { "node on the boundary, " } else { "" },
        );
    }
    Ok(())
}

pub fn run_stability(a: StabilityArgs) -> Result<(), CliError> {
    use rayon::prelude::*;
    enum Row {
        Node(&'static str, crate::exact::Interval, bool),
        Segment(OnSegment),
    }
    let t = triangulate(&a.input)?;
    let poly = a.input.input.ends_with(".poly");
    // Every node on the rayon pool (the tightening of what is printed is
    // most of the work), collected in node order, the order printed: the
    // same bytes on any number of threads.
    let nodes: Vec<u32> = (0..t.num_points() as u32)
        .filter(|&v| t.is_vertex(v))
        .collect();
    // A large input: a bar on a terminal (moved every 1024 nodes), else
    // one line.
    let mut phases = super::progress::Phases::new("stability");
    if nodes.len() >= super::progress::LARGE_INPUT {
        phases.update("radii", 0, nodes.len() as u64, "nodes");
    }
    let bar = phases.shared_bar();
    let all: Vec<(u32, Row)> = nodes
        .par_iter()
        .filter_map(|&v| {
            if let Some(b) = bar.as_ref().filter(|_| v % 1024 == 0) {
                b.inc(1024);
            }
            if poly {
                if let Some(s) = on_segment(&t, v) {
                    return Some((v, Row::Segment(s)));
                }
            }
            let nb = neighbourhood(&t, v)?;
            let (rho, on) = precision::stability_radius(&t, v, a.precision)?;
            Some((v, Row::Node(nb.kind.name(), rho, on)))
        })
        .collect();
    drop(phases);
    if a.view.any() {
        let mut fields = [f64::NAN; 3].map(|v| vec![v; t.num_points()]);
        for (v, row) in &all {
            let (k, [lo, hi]) = match row {
                Row::Node(k, r, _) => (*k, r.to_f64_pair()),
                Row::Segment(OnSegment::Piece(_, sl)) => ("segment", sl.radius.to_f64_pair()),
                Row::Segment(OnSegment::Corner) => ("corner", [0.0, 0.0]),
            };
            for (f, x) in fields.iter_mut().zip([lo, hi, kind_code(k)]) {
                f[*v as usize] = x;
            }
        }
        // A duplicate shows the values of the vertex it repeats.
        for &(kept, dup) in t.duplicates() {
            for f in fields.iter_mut() {
                f[dup as usize] = f[kept as usize];
            }
        }
        let [lo, hi, kind] = fields;
        let named = |name: &str, values| NodeField {
            name: name.into(),
            values,
        };
        let mut out = OutputSet::new();
        a.view.add_to(
            &mut out,
            t.points().approx_all(),
            &super::common::shown_triangles(&t),
            vec![
                named("stability_radius_lo", lo),
                named("stability_radius_hi", hi),
                named("kind", kind),
            ],
        );
        out.commit()?;
    }
    if a.json {
        let out: Vec<serde_json::Value> = all
            .iter()
            .map(|(v, row)| match row {
                Row::Node(k, r, b) => {
                    let mut row = json!({"node": v, "kind": k, "p_on_boundary": b});
                    put_interval(&mut row, "stability_radius", r, a.precision);
                    row
                }
                Row::Segment(s) => on_segment_json(*v, s, a.precision),
            })
            .collect();
        println!("{}", serde_json::Value::Array(out));
    } else {
        println!(
            "{:>6}  {:<14} {:>24} {:>24}",
            "node", "kind", "radius lo", "radius hi"
        );
        for (v, row) in &all {
            let (k, [lo, hi]) = match row {
                Row::Node(k, r, _) => (*k, interval_text(r, a.precision)),
                Row::Segment(OnSegment::Piece(_, sl)) => {
                    ("segment", interval_text(&sl.radius, a.precision))
                }
                Row::Segment(OnSegment::Corner) => ("corner", ["0".to_string(), "0".to_string()]),
            };
            println!("{v:>6}  {k:<14} {lo:>24} {hi:>24}");
        }
    }
    Ok(())
}

pub fn run_render(a: RenderArgs) -> Result<(), CliError> {
    let t = triangulate(&a.input)?;
    let v = check_node(&t, a.node)?;
    let svg = stability_svg(&t, v).ok_or_else(|| CliError::new("not a vertex"))?;
    let mut out = OutputSet::new();
    out.add(&a.output, svg);
    out.commit()?;
    Ok(())
}
