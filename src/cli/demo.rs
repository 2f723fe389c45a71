//! `sadr demo`: the main job on a built-in example. It grows with the
//! kernel; today it triangulates a point set exactly, writes every output
//! format, reads the DCEL back and checks the result is identical and
//! Delaunay, then computes the free region of every node (JSON), draws the
//! least and the most stable node, prints their stability radii, relocates
//! the least stable interior nodes by CG and LEC with certificates, and
//! re-checks the certificates from the written files, and refines a
//! built-in domain by Ruppert, by Lloyd smoothing and by stability-aware
//! refinement.

use super::triangulate::{outputs, triangulation_json};
use super::CliError;
use crate::geom::PointSet;
use crate::io::dcel_text;
use crate::io::input::{parse_xy, PointInput};
use crate::io::region_json::free_region_json;
use crate::io::relocate_json::{certificate_json, parse_certificate};
use crate::io::svg_region::stability_svg;
use crate::mesh::Triangulation;
use crate::refine::measure::Spread;
use crate::stability::certificate::{check, Certificate};
use crate::stability::relocate::{relocate, Method, Options};
use crate::stability::{free_region, NodeKind, RegionKind};
use clap::Args as ClapArgs;
use std::path::Path;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Folder for the outputs (created if missing).
    #[arg(long, default_value = "sadr-demo")]
    pub out: String,
}

/// The built-in example: 24 points with decimal coordinates (exact as
/// written), a cocircular quadruple (0,0), (4,0), (4,4), (0,4) and a
/// duplicate, to show that degenerate input is handled exactly.
pub const EXAMPLE: &str = "\
# sadr built-in example (x y per line; decimals are exact)
0 0
4 0
4 4
0 4
2 2
1.1 0.7
2.9 0.35
3.3 1.6
0.4 2.3
1.7 3.1
3.05 3.3
2.45 1.15
0.9 1.45
1.55 2.35
3.6 2.55
2.2 3.65
0.35 3.5
3.75 0.45
1.2 0.7
2.6 2.7
0.1 1.0
1/3 2/3
2.9 0.35
3.85 3.85
";

pub fn example() -> PointInput {
    parse_xy("built-in example", EXAMPLE).unwrap_or(PointInput {
        points: Vec::new(),
        node_base: None,
    })
}

pub fn run(a: Args) -> Result<(), CliError> {
    let input = example();
    let n = input.points.len();
    let t = Triangulation::new(PointSet::from_points(input.points)?)?;
    std::fs::create_dir_all(&a.out)
        .map_err(|e| CliError::new(format!("cannot create {}: {e}", a.out)))?;
    let dir = Path::new(&a.out);
    let path = |name: &str| dir.join(name).to_string_lossy().into_owned();
    let mut out = outputs(
        &t,
        1,
        Some(&path("demo")),
        Some(&path("demo.svg")),
        Some(&path("demo.dcel")),
    );
    out.add(path("demo.json"), triangulation_json(&t));
    // Free regions of every node.
    let regions: Vec<_> = (0..n as u32)
        .filter(|&v| t.is_vertex(v))
        .filter_map(|v| free_region(&t, v, RegionKind::Free))
        .collect();
    let doc = serde_json::Value::Array(
        regions
            .iter()
            .map(|fr| free_region_json(&t, fr, crate::stability::precision::DEFAULT_BITS))
            .collect(),
    );
    out.add(path("free_regions.json"), format!("{doc}\n"));
    let by_rho = |fr: &&crate::stability::FreeRegion| fr.stability_radius.to_f64_pair()[1];
    let least = regions
        .iter()
        .filter(|fr| !fr.p_on_boundary)
        .min_by(|a, b| by_rho(a).total_cmp(&by_rho(b)));
    let most = regions
        .iter()
        .max_by(|a, b| by_rho(a).total_cmp(&by_rho(b)));
    for (name, fr) in [("least_stable.svg", least), ("most_stable.svg", most)] {
        if let Some(svg) = fr.and_then(|fr| stability_svg(&t, fr.node)) {
            out.add(path(name), svg);
        }
    }
    // Relocate the least stable interior nodes by CG and by LEC, with certificates.
    let mut interior: Vec<_> = regions
        .iter()
        .filter(|fr| fr.kind == NodeKind::Interior)
        .collect();
    interior.sort_by(|a, b| by_rho(a).total_cmp(&by_rho(b)));
    let mut moves = Vec::new();
    for fr in interior.iter().take(3) {
        for method in [Method::Cg, Method::Lec] {
            let Some(r) = relocate(&t, fr.node, method, &Options::default()) else {
                continue;
            };
            let cert = Certificate::of(&t, &r).map(|c| {
                let file = path(&format!("certificate_{}_{}.json", fr.node, method.name()));
                out.add(&file, format!("{:#}\n", certificate_json(&c)));
                file
            });
            moves.push((r, cert));
        }
    }
    // Refinement of a built-in domain by Ruppert and by stability-aware
    // refinement, side by side.
    let refinement = refine_domain()?;
    out.add(path("refinement.svg"), refinement.svg.clone());
    let written: Vec<String> = out.paths().map(|p| p.display().to_string()).collect();
    out.commit()?;
    // Re-check every written certificate from its file, as `sadr check` does.
    let rechecked: Vec<Option<bool>> = moves
        .iter()
        .map(|(_, file)| {
            let file = file.as_ref()?;
            let text = std::fs::read_to_string(file).ok()?;
            Some(
                parse_certificate(&text)
                    .map(|c| check(&c).holds())
                    .unwrap_or(false),
            )
        })
        .collect();

    let dcel_path = path("demo.dcel");
    let text = std::fs::read_to_string(&dcel_path)?;
    let back = dcel_text::read_dcel(&dcel_path, &text)?;
    let same_mesh = back.canonical_triangles() == t.canonical_triangles();
    let same_points = (0..n as u32).all(|i| back.points().point(i) == t.points().point(i));
    let delaunay = t.check_delaunay();

    println!("sadr demo: exact Delaunay triangulation of the built-in example");
    println!("  points            {n}");
    println!("  triangles         {}", t.triangles().count());
    println!("  hull vertices     {} ({:?})", t.hull().len(), t.hull());
    println!(
        "  duplicates        {:?}  [kept, dropped]",
        t.duplicates()
            .iter()
            .map(|&(k, d)| [k, d])
            .collect::<Vec<_>>()
    );
    println!(
        "  Delaunay (exact)  {}",
        if delaunay.is_ok() {
            "yes".to_string()
        } else {
            format!("NO: {delaunay:?}")
        }
    );
    println!(
        "  DCEL round trip   {}",
        if same_mesh && same_points {
            "identical"
        } else {
            "DIFFERENT"
        }
    );
    println!("  free regions      {} nodes: {} interior, {} next to the hull, {} on the hull; {} with a disconnected feasible set",
        regions.len(),
        regions.iter().filter(|r| r.kind.name() == "interior").count(),
        regions.iter().filter(|r| r.kind.name() == "hull_adjacent").count(),
        regions.iter().filter(|r| r.kind.name() == "hull").count(),
        regions.iter().filter(|r| r.components > 1).count());
    println!();
    println!(
        "  {:>4}  {:<14} {:>26}  ",
        "node", "kind", "stability radius (certified)"
    );
    let mut sorted: Vec<_> = regions.iter().collect();
    sorted.sort_by(|a, b| by_rho(a).total_cmp(&by_rho(b)));
    for fr in &sorted {
        let [lo, hi] = fr.stability_radius.to_f64_pair();
        let tag = if Some(fr.node) == least.map(|l| l.node) {
            "least stable"
        } else if Some(fr.node) == most.map(|m| m.node) {
            "most stable"
        } else if fr.p_on_boundary {
            "on its region's boundary"
        } else {
            ""
        };
        println!(
            "  {:>4}  {:<14} [{lo:.6e}, {hi:.6e}]  {tag}",
            fr.node,
            fr.kind.name()
        );
    }
    println!();
    println!("  relocations of the least stable interior nodes (certificates re-checked from their files):");
    println!(
        "  {:>4}  {:<6} {:>30} {:>30}  ",
        "node", "method", "stability radius before", "after"
    );
    for ((r, _), ok) in moves.iter().zip(&rechecked) {
        let pair = |i: &crate::exact::Interval| {
            let [lo, hi] = i.to_f64_pair();
            format!("[{lo:.6e}, {hi:.6e}]")
        };
        let after = r
            .rho_after
            .as_ref()
            .map(pair)
            .unwrap_or_else(|| "no target".into());
        let note = match (ok, r.improves) {
            (Some(true), true) => "more stable; certificate holds".to_string(),
            (Some(true), false) => {
                format!("certificate holds; {}", r.reason.as_deref().unwrap_or(""))
            }
            (Some(false), _) => "CERTIFICATE FAILS".to_string(),
            (None, _) => r.reason.clone().unwrap_or_default(),
        };
        println!(
            "  {:>4}  {:<6} {:>30} {:>30}  {note}",
            r.node,
            r.method.name(),
            pair(&r.rho_before),
            after
        );
    }
    println!();
    println!("  refinement of the unit square with the hole [0.4, 0.6]² (30°, area ≤ 1/1000); nodes off the boundary, ρ/ℓ (ℓ their shortest edge):");
    println!(
        "  {:<27} {:>8} {:>9} {:>10} {:>7} {:>9} {:>9} {:>9}",
        "method", "vertices", "triangles", "min angle", "ρ = 0", "1 %", "5 %", "median"
    );
    for (name, v, t, angle, sp) in &refinement.rows {
        println!(
            "  {:<27} {:>8} {:>9} {:>9.3}° {:>6.1}% {:>9.4} {:>9.4} {:>9.4}",
            name,
            v,
            t,
            angle,
            100.0 * sp.zero_share(),
            sp.p1,
            sp.p5,
            sp.median
        );
    }
    println!();
    for w in &written {
        println!("  wrote             {w}");
    }
    println!(
        "\n  explore it:       sadr serve {} --open",
        path("demo.node")
    );
    if delaunay.is_err() || !same_mesh || !same_points || rechecked.contains(&Some(false)) {
        return Err(CliError::new("the demo's self-check failed"));
    }
    Ok(())
}

/// The demo's refinement: Ruppert, Lloyd smoothing and stability-aware
/// refinement of the square with a hole, side by side, coloured by ρ/ℓ.
struct Refinement {
    svg: String,
    /// (method, vertices, triangles, min angle, nodes off the boundary: ρ/ℓ).
    rows: Vec<(&'static str, usize, usize, f64, Spread)>,
}

fn refine_domain() -> Result<Refinement, CliError> {
    use crate::io::svg_mesh::{side_by_side, Panel};
    use crate::refine::iterative::Steiner;
    use crate::refine::measure::{boundary_flags, stability_of_mesh};
    use crate::refine::quality::quality;
    use crate::refine::ruppert::{ruppert, RuppertOptions};
    use crate::refine::smooth::Smoother;
    use crate::refine::stable::{smooth_refine, stable_refine, Smoothing, StableOptions};
    use crate::refine::AngleBound;
    let pslg = crate::io::triangle::parse_poly("demo domain", super::bench::SQUARE_WITH_HOLE)?;
    let bound = AngleBound::new(30.0).ok_or_else(|| CliError::new("bound"))?;
    let opts = RuppertOptions {
        bound: bound.clone(),
        max_area: Some(rug::Rational::from((1, 1000))),
        mode: Steiner::Rounded,
        budget: 100_000,
        convex_hull: false,
        chew: false,
    };
    let (p, s, h) = (&pslg.points, &pslg.segments[..], &pslg.holes[..]);
    let none = |_: &str, _: usize, _: usize| {};
    let meshes = [
        ("Ruppert", ruppert(p.clone(), s, h, opts.clone(), |_| {})),
        (
            "Ruppert + 100 Lloyd sweeps",
            smooth_refine(
                p.clone(),
                s,
                h,
                opts.clone(),
                Smoothing {
                    smoother: Smoother::Lloyd,
                    sweeps: 100,
                    move_input: false,
                    slide: false,
                },
                none,
            )
            .map(|r| r.0),
        ),
        (
            "stable",
            stable_refine(
                p.clone(),
                s,
                h,
                opts.clone(),
                StableOptions::default(),
                none,
            )
            .map(|r| r.0),
        ),
    ];
    let mut rows = Vec::new();
    let mut drawn = Vec::new();
    for (name, r) in meshes {
        let r = r.map_err(CliError::from)?;
        let m = &r.mesh;
        let approx: Vec<[f64; 2]> = m.points.iter().map(|p| p.approx()).collect();
        let q = quality(&m.points, &approx, &m.triangles, &bound);
        let st = stability_of_mesh(m, &boundary_flags(&r.triangulation)).map_err(CliError::from)?;
        rows.push((
            name,
            m.vertex_count(),
            q.triangles,
            q.min_angle_deg,
            st.interior.clone(),
        ));
        drawn.push((name, approx, m.triangles.clone(), st.interior_values));
    }
    let panels: Vec<Panel> = drawn
        .iter()
        .map(|(title, points, triangles, values)| Panel {
            title,
            points,
            triangles,
            values,
        })
        .collect();
    Ok(Refinement {
        svg: side_by_side(&panels, 600.0),
        rows,
    })
}
