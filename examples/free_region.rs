//! A node's free region, exactly: every vertex as a pair of one-root
//! numbers a + b√d, each boundary piece with the constraint it lies on,
//! the certified area and stability radius.
//! `cargo run --release --example free_region [POINTS NODE]` (default: a
//! node of 30 seeded uniform points).
use sadr::prelude::*;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (points, node) = match args.as_slice() {
        [path, node] => (
            read_points(path, Format::Auto, ParseMode::Exact)?.points,
            node.parse::<u32>().map_err(|_| ParseError {
                text: node.clone(),
                why: "a node is a point index",
            })?,
        ),
        _ => (
            uniform_points(30, 7)
                .iter()
                .filter_map(|&[x, y]| Point::from_f64(x, y))
                .collect(),
            12,
        ),
    };
    let t = Triangulation::new(PointSet::from_points(points)?)?;
    let fr = free_region(&t, node, RegionKind::Free).ok_or(Error::NotAVertex(node.into()))?;
    println!(
        "node {node} ({}): {} component(s), bounded: {}",
        fr.kind.name(),
        fr.components,
        fr.bounded
    );
    for (k, v) in fr.vertices.iter().enumerate() {
        let [x, y] = v.approx();
        println!("vertex {k}: x = {}, y = {}  (≈ {x:.6}, {y:.6})", v.x, v.y);
    }
    for piece in &fr.boundary {
        if let Some(c) = piece.constraint {
            let (ty, through) = (fr.constraints[c].ty.name(), &fr.constraints[c].through);
            let (from, to) = (piece.from, piece.to);
            println!("piece {from:?} → {to:?} on the {ty} constraint through {through:?}");
        }
    }
    // Certified intervals, each at most 2^-50 wide relatively.
    let mut certified = vec![("stability radius", fr.stability_radius_to(&t, 50))];
    if fr.bounded {
        certified.push(("area", fr.area_to(50)));
    }
    for (what, i) in certified {
        println!("{what} in [{:.17e}, {:.17e}]", i.lo.to_f64(), i.hi.to_f64());
    }
    Ok(())
}
