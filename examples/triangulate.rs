//! The exact Delaunay triangulation of a point set: its triangles, hull,
//! a node's neighbours, the repeated points and whether it is unique.
//! `cargo run --release --example triangulate [POINTS]` (a `.node`, JSON or
//! `x y` file; without one, six built-in points with a repeat).
use sadr::mesh::dcel::GHOST;
use sadr::prelude::*;

fn main() -> Result<()> {
    let points = match std::env::args().nth(1) {
        Some(path) => read_points(&path, Format::Auto, ParseMode::Exact)?.points,
        None => [
            ("0", "0"),
            ("2", "0"),
            ("2", "2"),
            ("0", "2"),
            ("1/2", "1"),
            ("2", "2"),
        ]
        .iter()
        .map(|(x, y)| Point::parse(x, y))
        .collect::<std::result::Result<_, _>>()?,
    };
    let t = Triangulation::new(PointSet::from_points(points)?)?;
    println!(
        "{} points, {} triangles",
        t.num_points(),
        t.triangles().count()
    );
    for [a, b, c] in t.canonical_triangles() {
        println!("triangle {a} {b} {c}");
    }
    println!("hull {:?}", t.hull());
    let around: Vec<String> = t
        .neighbours(0)
        .iter()
        .map(|&v| {
            if v == GHOST {
                "outside".into()
            } else {
                v.to_string()
            }
        })
        .collect();
    println!("neighbours of 0 (counter-clockwise): {}", around.join(" "));
    for (kept, repeat) in t.duplicates() {
        println!("point {repeat} repeats point {kept}");
    }
    let ties = t.cocircular_edges();
    println!("unique: {} (cocircular edges {ties:?})", ties.is_empty());
    Ok(())
}
