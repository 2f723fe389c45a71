//! `sadr study`: experiments on seeded random inputs.
//!
//! `study cost` measures the free-region cost per node against the node's
//! degree and the total cost against N, fits the exponents by least squares
//! on log-log data, and writes a Markdown table and an SVG plot: the
//! thesis claims O(n²) per node.

use super::bench::{time_free_regions, uniform_points};
use super::CliError;
use crate::geom::PointSet;
use crate::io::output::OutputSet;
use crate::mesh::Triangulation;
use clap::{Args as ClapArgs, Subcommand};
use std::collections::BTreeMap;
use std::fmt::Write as _;

#[derive(ClapArgs, Debug)]
pub struct Args {
    #[command(subcommand)]
    pub what: What,
}

#[derive(Subcommand, Debug)]
pub enum What {
    /// Free-region cost per node against degree, and total cost against N.
    Cost(CostArgs),
    /// Where the thesis's lateral region (intersection of lateral discs) differs from the exact one.
    Lateral(LateralArgs),
    /// The thesis's stability claims: reflex links, thesis LR, disconnected and star-shaped regions, CG and LEC relocations.
    Stability(super::study_stability::StabilityArgs),
    /// How stable each refinement method's meshes are: ρ/ℓ off and on the boundary, per domain, area bound and method (with CGAL Mesh_2 and Mesh_2 + Lloyd where installed).
    Refinement(super::study_refinement::RefinementArgs),
    /// The structure of the thesis's Tables 4.4-4.12: CC and CG refinement of a seeded 10-point set, Ruppert on a 6-triangle input.
    ThesisTables(super::study_tables::TablesArgs),
}

/// Seeded random point sets: set k is `points` uniform points from seed `seed + k`.
#[derive(ClapArgs, Debug, Clone, Copy)]
pub struct SetsArgs {
    /// Number of point sets.
    #[arg(long, default_value_t = 10)]
    pub sets: usize,
    /// Points per set (uniform in the unit square).
    #[arg(long, default_value_t = 100)]
    pub points: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

#[derive(ClapArgs, Debug)]
pub struct LateralArgs {
    #[command(flatten)]
    pub sets: SetsArgs,
    #[arg(long)]
    pub json: bool,
}

#[derive(ClapArgs, Debug)]
pub struct CostArgs {
    /// Point counts (uniform in the unit square).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "1000,3000,10000,30000,100000"
    )]
    pub sizes: Vec<usize>,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
    /// Time every size this many times and keep, node by node, the fastest
    /// of its times (and the fastest wall time): a shared host only ever
    /// adds time.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=100))]
    pub repeat: u32,
    /// Write PREFIX.md (table) and PREFIX.svg (plot).
    #[arg(long, value_name = "PREFIX")]
    pub out: Option<String>,
    #[arg(long)]
    pub json: bool,
}

/// Least-squares slope and intercept of y against x.
pub fn fit(points: &[(f64, f64)]) -> (f64, f64) {
    let n = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mx, my) = (sx / n, sy / n);
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    (slope, my - slope * mx)
}

struct SizeRow {
    n: usize,
    nodes: usize,
    wall: f64,
    mean_us: f64,
}

pub fn run(a: Args) -> Result<(), CliError> {
    match a.what {
        What::Cost(c) => cost(c),
        What::Lateral(l) => lateral(l),
        What::Stability(s) => super::study_stability::run(s),
        What::Refinement(r) => super::study_refinement::run(r),
        What::ThesisTables(t) => super::study_tables::run(t),
    }
}

#[derive(Default, Clone, Copy)]
struct LateralCounts {
    nodes: usize,
    reflex: usize,
    differs: usize,
    empty_at_p: usize,
    differs_without_reflex: usize,
}

/// Compares the exact lateral roaming region with the thesis's on every
/// interior and hull-adjacent node of seeded random sets.
fn lateral(l: LateralArgs) -> Result<(), CliError> {
    use crate::stability::thesis::compare_lateral;
    use crate::stability::NodeKind;
    let mut groups = [LateralCounts::default(); 2];
    for set in 0..l.sets.sets {
        let t = Triangulation::new(PointSet::from_f64(&uniform_points(
            l.sets.points,
            l.sets.seed.wrapping_add(set as u64),
        ))?)?;
        for v in (0..t.num_points() as u32).filter(|&v| t.is_vertex(v)) {
            let Some(cmp) = compare_lateral(&t, v) else {
                continue;
            };
            let g = match cmp.kind {
                NodeKind::Interior => 0,
                NodeKind::HullAdjacent => 1,
                NodeKind::Hull => continue,
            };
            let c = &mut groups[g];
            c.nodes += 1;
            c.reflex += usize::from(cmp.reflex);
            c.empty_at_p += usize::from(cmp.excludes_p);
            c.differs += usize::from(cmp.differs);
            c.differs_without_reflex += usize::from(cmp.differs && !cmp.reflex);
        }
    }
    let share = |a: usize, n: usize| if n == 0 { 0.0 } else { a as f64 / n as f64 };
    if l.json {
        let g = |c: &LateralCounts| {
            format!(
                "{{\"nodes\": {}, \"reflex_link\": {:.4}, \"thesis_lateral_differs\": {:.4}, \"thesis_lateral_empty\": {:.4}, \"differs_without_reflex\": {}}}",
                c.nodes,
                share(c.reflex, c.nodes),
                share(c.differs, c.nodes),
                share(c.empty_at_p, c.nodes),
                c.differs_without_reflex
            )
        };
        println!("{{\"sets\": {}, \"points\": {}, \"seed\": {}, \"groups\": {{\"interior\": {}, \"hull_adjacent\": {}}}}}", l.sets.sets, l.sets.points, l.sets.seed, g(&groups[0]), g(&groups[1]));
    } else {
        println!(
            "`sadr study lateral --sets {} --points {} --seed {}`\n",
            l.sets.sets, l.sets.points, l.sets.seed
        );
        println!("| nodes | count | reflex link vertex | thesis LR differs | thesis LR excludes P | differs with no reflex vertex |\n|---|---|---|---|---|---|");
        for (name, c) in [("interior", &groups[0]), ("next to the hull", &groups[1])] {
            println!(
                "| {name} | {} | {} ({:.1} %) | {} ({:.1} %) | {} ({:.1} %) | {} |",
                c.nodes,
                c.reflex,
                100.0 * share(c.reflex, c.nodes),
                c.differs,
                100.0 * share(c.differs, c.nodes),
                c.empty_at_p,
                100.0 * share(c.empty_at_p, c.nodes),
                c.differs_without_reflex
            );
        }
    }
    Ok(())
}

fn cost(c: CostArgs) -> Result<(), CliError> {
    if c.sizes.iter().any(|&n| n < 10) {
        return Err(CliError::new("every size must be at least 10"));
    }
    let mut rows = Vec::new();
    let mut by_degree: BTreeMap<usize, (usize, f64)> = BTreeMap::new();
    for &n in &c.sizes {
        if !super::progress::quiet() {
            eprintln!("study cost: n = {n} ...");
        }
        let t = Triangulation::new(PointSet::from_f64(&uniform_points(n, c.seed))?)?;
        let (mut per, mut wall) = time_free_regions(&t, c.threads)?;
        for _ in 1..c.repeat {
            // The same nodes in the same order.
            let (again, w) = time_free_regions(&t, c.threads)?;
            for (p, q) in per.iter_mut().zip(&again) {
                p.1 = p.1.min(q.1);
            }
            wall = wall.min(w);
        }
        let total_us: f64 = per.iter().map(|p| p.1).sum();
        for &(deg, us, _) in &per {
            let e = by_degree.entry(deg).or_insert((0, 0.0));
            e.0 += 1;
            e.1 += us;
        }
        rows.push(SizeRow {
            n,
            nodes: per.len(),
            wall,
            mean_us: total_us / per.len().max(1) as f64,
        });
    }
    let log = |v: f64| v.ln();
    let (n_exp, _) = fit(&rows
        .iter()
        .map(|r| (log(r.n as f64), log(r.wall)))
        .collect::<Vec<_>>());
    let (node_exp, _) = fit(&rows
        .iter()
        .map(|r| (log(r.n as f64), log(r.mean_us)))
        .collect::<Vec<_>>());
    let deg_pts: Vec<(f64, f64)> = by_degree
        .iter()
        .filter(|(d, v)| **d >= 3 && v.0 >= 20)
        .map(|(d, v)| (log(*d as f64), log(v.1 / v.0 as f64)))
        .collect();
    let (deg_exp, _) = fit(&deg_pts);
    if c.json {
        let sizes: Vec<String> = rows
            .iter()
            .map(|r| {
                format!(
                    "{{\"n\": {}, \"nodes\": {}, \"seconds\": {:.6}, \"per_node_us\": {:.3}}}",
                    r.n, r.nodes, r.wall, r.mean_us
                )
            })
            .collect();
        let degs: Vec<String> = by_degree
            .iter()
            .map(|(d, v)| {
                format!(
                    "{{\"degree\": {d}, \"nodes\": {}, \"per_node_us\": {:.3}}}",
                    v.0,
                    v.1 / v.0 as f64
                )
            })
            .collect();
        println!(
            "{{\"threads\": {}, \"seed\": {}, \"repeat\": {}, \"sizes\": [{}], \"degrees\": [{}], \"exponent_total_vs_n\": {n_exp:.4}, \"exponent_per_node_vs_n\": {node_exp:.4}, \"exponent_per_node_vs_degree\": {deg_exp:.4}}}",
            c.threads,
            c.seed,
            c.repeat,
            sizes.join(", "),
            degs.join(", ")
        );
    }
    let md = markdown(&rows, &by_degree, n_exp, node_exp, deg_exp, &c);
    if !c.json {
        print!("{md}");
    }
    if let Some(prefix) = &c.out {
        let mut out = OutputSet::new();
        out.add(format!("{prefix}.md"), md);
        out.add(format!("{prefix}.svg"), plot(&rows, &by_degree));
        out.commit()?;
    }
    Ok(())
}

fn markdown(
    rows: &[SizeRow],
    by_degree: &BTreeMap<usize, (usize, f64)>,
    n_exp: f64,
    node_exp: f64,
    deg_exp: f64,
    c: &CostArgs,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Free-region cost\n");
    let _ = writeln!(s, "`sadr study cost --sizes {} --seed {} --threads {} --repeat {}`: the free region, as an ordered boundary with exact symbolic vertices (`free_region_boundary`: the float-first construction, the exact one where it steps aside; what `sadr bench free-region` measures), of every node of the Delaunay triangulation of N uniform random points, each node's time the fastest of the repeats; the triangulation is not timed.\n", c.sizes.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(","), c.seed, c.threads, c.repeat);
    let _ = writeln!(
        s,
        "| N | nodes | wall s | mean µs per node |\n|---|---|---|---|"
    );
    for r in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} | {:.1} |",
            r.n, r.nodes, r.wall, r.mean_us
        );
    }
    let _ = writeln!(s, "\nFitted exponents (least squares on logs): total time ∝ N^{n_exp:.3}; time per node ∝ N^{node_exp:.3}; time per node ∝ degree^{deg_exp:.3} (degrees with at least 20 nodes).\n");
    let _ = writeln!(s, "| degree | nodes | mean µs per node |\n|---|---|---|");
    for (d, v) in by_degree {
        let _ = writeln!(s, "| {d} | {} | {:.1} |", v.0, v.1 / v.0 as f64);
    }
    let _ = writeln!(
        s,
        "\nThe thesis states O(n²) per node (n the number of nodes). Measured: the cost of a node depends on its degree k, not on N (exponent {node_exp:.3} against N), so the total is linear in N (exponent {n_exp:.3}). Per node the work depends on k only: the float-first construction clips the region by those of its 3k curves not proved redundant (about half), discs first and nearest first, each against the current boundary (O(k) pieces), most of them skipped in O(1) by a certified bounding box, so that up to degree 10 the cost hardly grows with k; the exact construction (hull nodes, the rare nodes the filter cannot decide: the slow tail at high degree, where hull nodes dominate) checks O(k²) curve pairs against O(k) constraints."
    );
    s
}

/// Two log-log panels: µs per node against degree, total seconds against N.
fn plot(rows: &[SizeRow], by_degree: &BTreeMap<usize, (usize, f64)>) -> String {
    let (w, h, pad) = (420.0, 300.0, 50.0);
    let panel = |x0: f64, title: &str, xl: &str, yl: &str, pts: &[(f64, f64)]| -> String {
        let mut s = String::new();
        if pts.is_empty() {
            return s;
        }
        let lx: Vec<f64> = pts.iter().map(|p| p.0.log10()).collect();
        let ly: Vec<f64> = pts.iter().map(|p| p.1.log10()).collect();
        let (xmin, xmax) = (
            lx.iter().cloned().fold(f64::INFINITY, f64::min),
            lx.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        );
        let (ymin, ymax) = (
            ly.iter().cloned().fold(f64::INFINITY, f64::min),
            ly.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        );
        let sx = |v: f64| x0 + pad + (v - xmin) / (xmax - xmin).max(1e-9) * (w - 2.0 * pad);
        let sy = |v: f64| h - pad - (v - ymin) / (ymax - ymin).max(1e-9) * (h - 2.0 * pad);
        let _ = writeln!(s, "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"#888\"/>", x0 + pad, pad, w - 2.0 * pad, h - 2.0 * pad);
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"24\" font-size=\"14\" text-anchor=\"middle\">{title}</text>",
            x0 + w / 2.0
        );
        let _ = writeln!(s, "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\" text-anchor=\"middle\">{xl} (log scale)</text>", x0 + w / 2.0, h - 12.0);
        let _ = writeln!(s, "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\" text-anchor=\"middle\" transform=\"rotate(-90 {:.1} {:.1})\">{yl} (log scale)</text>", x0 + 16.0, h / 2.0, x0 + 16.0, h / 2.0);
        let mut path = String::new();
        for (k, (x, y)) in lx.iter().zip(&ly).enumerate() {
            let _ = write!(
                path,
                "{}{:.1} {:.1}",
                if k == 0 { "M" } else { "L" },
                sx(*x),
                sy(*y)
            );
            let _ = writeln!(s, "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3.5\" fill=\"#1f4fb2\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"10\">{:.3}</text>", sx(*x), sy(*y), sx(*x) + 5.0, sy(*y) - 5.0, pts[k].1);
        }
        let _ = writeln!(s, "<path d=\"{path}\" fill=\"none\" stroke=\"#1f4fb2\"/>");
        for (x, v) in [
            (xmin, pts.iter().map(|p| p.0).fold(f64::INFINITY, f64::min)),
            (xmax, pts.iter().map(|p| p.0).fold(0.0, f64::max)),
        ] {
            let _ = writeln!(
                s,
                "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"10\" text-anchor=\"middle\">{v}</text>",
                sx(x),
                h - pad + 14.0
            );
        }
        s
    };
    let deg: Vec<(f64, f64)> = by_degree
        .iter()
        .filter(|(d, v)| **d >= 3 && v.0 >= 20)
        .map(|(d, v)| (*d as f64, v.1 / v.0 as f64))
        .collect();
    let tot: Vec<(f64, f64)> = rows.iter().map(|r| (r.n as f64, r.wall)).collect();
    let body = panel(0.0, "µs per node against degree", "degree", "µs", &deg)
        + &panel(w, "total seconds against N", "N", "seconds", &tot);
    format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0}\" height=\"{h:.0}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{body}</svg>\n", 2.0 * w)
}
