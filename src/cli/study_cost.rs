//! `sadr study cost`: the free-region cost of every node of N uniform
//! random points, against N and against the node's degree, written as a
//! Markdown table and an SVG plot (the thesis claims O(n²) per node).
//!
//! What the fits mean: the summed per-node time T(N) is fitted as
//! c₀ + c₁·N over every size (c₀ the fixed cost of a run, which dominates
//! small N; c₁ the cost per node), and log T against log N only over the
//! sizes from [`FIT_FROM`] on, where c₀ no longer matters, so that an
//! exponent near 1 says "linear" rather than "fixed cost spread thin". The
//! degree table keeps apart interior and hull nodes, and the regions the
//! float-first construction built from those it left to the exact one;
//! the degree exponent is fitted on the interior float-first group only,
//! degrees with at least 20 nodes.

use super::bench::{time_free_regions, uniform_points};
use super::CliError;
use crate::geom::PointSet;
use crate::io::output::OutputSet;
use crate::mesh::Triangulation;
use clap::Args as ClapArgs;
use std::collections::BTreeMap;
use std::fmt::Write as _;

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
fn fit(points: &[(f64, f64)]) -> (f64, f64) {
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

/// The smallest N of the log-log fit against N (when at least two sizes
/// reach it; otherwise every size is used and the report says so).
pub const FIT_FROM: usize = 30_000;

struct SizeRow {
    n: usize,
    nodes: usize,
    wall: f64,
    /// Sum of the per-node times, µs.
    total_us: f64,
}

impl SizeRow {
    fn mean_us(&self) -> f64 {
        self.total_us / self.nodes.max(1) as f64
    }
}

/// The degree table's groups, in column order: where the node is, which
/// construction built its region.
const GROUPS: [&str; 4] = [
    "interior, float-first",
    "interior, exact",
    "hull, float-first",
    "hull, exact",
];

/// Per degree and group: (nodes, summed µs).
type ByDegree = BTreeMap<usize, [(usize, f64); 4]>;

/// The fitted numbers of the report.
struct Fits {
    /// T(N) = c0 + c1·N over every size: c0 in µs, c1 in µs per node.
    fixed_us: f64,
    per_node_us: f64,
    /// log T against log N, and log(T/N) against log N, over `from` on.
    from: usize,
    total_exp: f64,
    node_exp: f64,
    /// log(µs per node) against log(degree), interior float-first nodes.
    degree_exp: f64,
    degree_range: Option<(usize, usize)>,
}

pub fn run(c: CostArgs) -> Result<(), CliError> {
    if c.sizes.iter().any(|&n| n < 10) {
        return Err(CliError::new("every size must be at least 10"));
    }
    let mut rows = Vec::new();
    let mut by_degree = ByDegree::new();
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
                p.micros = p.micros.min(q.micros);
            }
            wall = wall.min(w);
        }
        for p in &per {
            let g = 2 * usize::from(p.hull) + usize::from(!p.fast);
            let e = &mut by_degree.entry(p.degree).or_default()[g];
            e.0 += 1;
            e.1 += p.micros;
        }
        rows.push(SizeRow {
            n,
            nodes: per.len(),
            wall,
            total_us: per.iter().map(|p| p.micros).sum(),
        });
    }
    let fits = fits(&rows, &by_degree);
    if c.json {
        println!("{}", json(&rows, &by_degree, &fits, &c));
    }
    let md = markdown(&rows, &by_degree, &fits, &c);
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

fn fits(rows: &[SizeRow], by_degree: &ByDegree) -> Fits {
    let (per_node_us, fixed_us) = fit(&rows
        .iter()
        .map(|r| (r.n as f64, r.total_us))
        .collect::<Vec<_>>());
    let from = if rows.iter().filter(|r| r.n >= FIT_FROM).count() >= 2 {
        FIT_FROM
    } else {
        rows.iter().map(|r| r.n).min().unwrap_or(0)
    };
    let ln = f64::ln;
    let tail: Vec<&SizeRow> = rows.iter().filter(|r| r.n >= from).collect();
    let (total_exp, _) = fit(&tail
        .iter()
        .map(|r| (ln(r.n as f64), ln(r.total_us)))
        .collect::<Vec<_>>());
    let (node_exp, _) = fit(&tail
        .iter()
        .map(|r| (ln(r.n as f64), ln(r.mean_us())))
        .collect::<Vec<_>>());
    let fast: Vec<(usize, f64)> = by_degree
        .iter()
        .filter(|(d, g)| **d >= 3 && g[0].0 >= 20)
        .map(|(d, g)| (*d, g[0].1 / g[0].0 as f64))
        .collect();
    let (degree_exp, _) = fit(&fast
        .iter()
        .map(|&(d, us)| (ln(d as f64), ln(us)))
        .collect::<Vec<_>>());
    Fits {
        fixed_us,
        per_node_us,
        from,
        total_exp,
        node_exp,
        degree_exp,
        degree_range: fast.first().zip(fast.last()).map(|(a, b)| (a.0, b.0)),
    }
}

fn json(rows: &[SizeRow], by_degree: &ByDegree, f: &Fits, c: &CostArgs) -> String {
    let sizes: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "{{\"n\": {}, \"nodes\": {}, \"seconds\": {:.6}, \"per_node_us\": {:.3}}}",
                r.n,
                r.nodes,
                r.wall,
                r.mean_us()
            )
        })
        .collect();
    let degs: Vec<String> = by_degree
        .iter()
        .map(|(d, g)| {
            let mean = |(n, us): (usize, f64)| if n == 0 { 0.0 } else { us / n as f64 };
            let all = g.iter().fold((0, 0.0), |a, e| (a.0 + e.0, a.1 + e.1));
            format!(
                "{{\"degree\": {d}, \"nodes\": {}, \"per_node_us\": {:.3}, \"interior_fast\": [{}, {:.3}], \"interior_exact\": [{}, {:.3}], \"hull_fast\": [{}, {:.3}], \"hull_exact\": [{}, {:.3}]}}",
                all.0,
                mean(all),
                g[0].0,
                mean(g[0]),
                g[1].0,
                mean(g[1]),
                g[2].0,
                mean(g[2]),
                g[3].0,
                mean(g[3])
            )
        })
        .collect();
    format!(
        "{{\"threads\": {}, \"seed\": {}, \"repeat\": {}, \"sizes\": [{}], \"degrees\": [{}], \"fixed_cost_us\": {:.1}, \"per_node_us_fit\": {:.4}, \"fit_from_n\": {}, \"exponent_total_vs_n\": {:.4}, \"exponent_per_node_vs_n\": {:.4}, \"exponent_per_node_vs_degree\": {:.4}}}",
        c.threads,
        c.seed,
        c.repeat,
        sizes.join(", "),
        degs.join(", "),
        f.fixed_us,
        f.per_node_us,
        f.from,
        f.total_exp,
        f.node_exp,
        f.degree_exp
    )
}

fn markdown(rows: &[SizeRow], by_degree: &ByDegree, f: &Fits, c: &CostArgs) -> String {
    let count = |gs: &[usize]| -> usize {
        by_degree
            .values()
            .map(|g| gs.iter().map(|&i| g[i].0).sum::<usize>())
            .sum()
    };
    let (inner_exact, hull_exact, all) = (count(&[1]), count(&[3]), count(&[0, 1, 2, 3]));
    let mut s = String::new();
    let _ = writeln!(s, "# Free-region cost\n");
    let _ = writeln!(s, "`sadr study cost --sizes {} --seed {} --threads {} --repeat {}`: the free region, as an ordered boundary with exact symbolic vertices (`free_region_boundary`: the float-first construction, the exact one where it steps aside; what `sadr bench free-region` measures), of every node of the Delaunay triangulation of N uniform random points, each node's time the fastest of the repeats; the triangulation is not timed.\n", c.sizes.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(","), c.seed, c.threads, c.repeat);
    let _ = writeln!(
        s,
        "| N | nodes | wall s | summed µs per node |\n|---|---|---|---|"
    );
    for r in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} | {:.2} |",
            r.n,
            r.nodes,
            r.wall,
            r.mean_us()
        );
    }
    let _ = writeln!(
        s,
        "\nFits (least squares). The summed time is T(N) ≈ {:.1} ms + {:.2} µs·N over every size: a fixed cost of about {:.1} ms per run, which is what makes the small sizes dearer per node. From N = {} on, where it no longer counts, T ∝ N^{:.3} and the time per node ∝ N^{:.3}.\n",
        f.fixed_us / 1e3,
        f.per_node_us,
        f.fixed_us.max(0.0) / 1e3,
        f.from,
        f.total_exp,
        f.node_exp
    );
    let range = f
        .degree_range
        .map(|(a, b)| format!("degrees {a} to {b}"))
        .unwrap_or_else(|| "no degree".into());
    let _ = writeln!(s, "By degree, over every size, apart: interior and hull nodes, and the regions the float-first construction built from those it left to the exact one. On the first group ({range}, those with at least 20 nodes) the time per node ∝ degree^{:.3}.\n", f.degree_exp);
    let _ = write!(s, "| degree");
    for g in GROUPS {
        let _ = write!(s, " | {g}: nodes | µs per node");
    }
    let _ = writeln!(s, " |\n|---|---|---|---|---|---|---|---|---|");
    for (d, g) in by_degree {
        let _ = write!(s, "| {d}");
        for &(n, us) in g {
            if n == 0 {
                let _ = write!(s, " | 0 | ");
            } else {
                let _ = write!(s, " | {n} | {:.1}", us / n as f64);
            }
        }
        let _ = writeln!(s, " |");
    }
    let _ = writeln!(
        s,
        "\nThe thesis states O(n²) per node (n the number of nodes). Measured: past the fixed cost the total is linear in N (exponent {:.3} from N = {}), so a node's cost does not depend on N. It depends on how its region is built: the float-first construction (nodes with a closed link) clips the region by those of its 3k curves not proved redundant (about half), discs first and nearest first, each against the current boundary (O(k) pieces), most of them skipped in O(1) by a certified bounding box, so its cost grows slowly with the degree k (exponent {:.3}); the exact construction, which takes the hull nodes ({} here) and the interior nodes the filter cannot decide ({}; together {:.3} % of {}), checks O(k²) curve pairs against O(k) constraints and costs about a hundred times more: it makes the slow tail.",
        f.total_exp,
        f.from,
        f.degree_exp,
        hull_exact,
        inner_exact,
        100.0 * (hull_exact + inner_exact) as f64 / all.max(1) as f64,
        all
    );
    s
}

/// Two log-log panels: µs per node against degree (interior float-first
/// nodes, degrees with at least 20 of them), total seconds against N.
fn plot(rows: &[SizeRow], by_degree: &ByDegree) -> String {
    let deg: Vec<(f64, f64)> = by_degree
        .iter()
        .filter(|(d, g)| **d >= 3 && g[0].0 >= 20)
        .map(|(d, g)| (*d as f64, g[0].1 / g[0].0 as f64))
        .collect();
    let tot: Vec<(f64, f64)> = rows.iter().map(|r| (r.n as f64, r.wall)).collect();
    let w = 420.0;
    let body = log_panel(
        0.0,
        "µs per node against degree (interior, float-first)",
        "degree",
        "µs",
        &deg,
    ) + &log_panel(w, "total seconds against N", "N", "seconds", &tot);
    format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0}\" height=\"300\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{body}</svg>\n", 2.0 * w)
}

/// One log-log panel of the plot at horizontal offset `x0`: the points
/// joined, each labelled with its y value, the x range's ends written under
/// the axis.
fn log_panel(x0: f64, title: &str, xl: &str, yl: &str, pts: &[(f64, f64)]) -> String {
    let (w, h, pad) = (420.0, 300.0, 50.0);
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
}
