//! `sadr demo`: the main job on a built-in example. It grows with the
//! kernel; today it triangulates a point set exactly, writes every output
//! format, reads the DCEL back and checks the result is identical and
//! Delaunay.

use super::triangulate::{outputs, triangulation_json};
use super::CliError;
use crate::geom::PointSet;
use crate::io::dcel_text;
use crate::io::input::{parse_xy, PointInput};
use crate::mesh::Triangulation;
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
    let written: Vec<String> = out.paths().map(|p| p.display().to_string()).collect();
    out.commit()?;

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
    for w in &written {
        println!("  wrote             {w}");
    }
    if delaunay.is_err() || !same_mesh || !same_points {
        return Err(CliError::new("the demo's self-check failed"));
    }
    Ok(())
}
