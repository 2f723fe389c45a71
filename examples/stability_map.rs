//! A stability map: the Delaunay triangulation of N seeded uniform points
//! with every node drawn as a dot coloured by its certified stability
//! radius ρ relative to the largest (dark red: ρ near 0, the node cannot
//! move; light: the most room), written as SVG.
//! `cargo run --release --example stability_map [N] [OUT.svg]`.
use sadr::prelude::*;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|s| s.parse().ok()).unwrap_or(400);
    let out = args
        .get(1)
        .cloned()
        .unwrap_or_else(|| "stability_map.svg".into());
    let pts = uniform_points(n, 3);
    let t = Triangulation::new(PointSet::from_f64(&pts)?)?;
    let radii = stability_radii(&t);
    // Each node's certified lower bound, and the largest of them.
    let lo: Vec<f64> = (0..n as u32)
        .map(|v| radii.of(v).map_or(0.0, |(r, _)| r[0]))
        .collect();
    let max = lo.iter().copied().fold(0.0, f64::max);
    let s = |p: [f64; 2]| (10.0 + 580.0 * p[0], 590.0 - 580.0 * p[1]);
    let mut svg = String::from("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"600\">\n<rect width=\"600\" height=\"600\" fill=\"white\"/>\n");
    for [a, b, c] in t.triangles() {
        let [(ax, ay), (bx, by), (cx, cy)] = [a, b, c].map(|v| s(pts[v as usize]));
        svg += &format!("<path d=\"M{ax:.1} {ay:.1}L{bx:.1} {by:.1}L{cx:.1} {cy:.1}Z\" fill=\"none\" stroke=\"#999\" stroke-width=\"0.5\"/>\n");
    }
    for (v, &r) in lo.iter().enumerate() {
        let (x, y) = s(pts[v]);
        let f = (r / max).sqrt(); // spread the small radii
        let (g, b) = ((40.0 + 200.0 * f) as u8, (20.0 + 120.0 * f) as u8);
        svg += &format!("<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3.5\" fill=\"rgb(200,{g},{b})\"><title>node {v}: ρ ≥ {r:.3e}</title></circle>\n");
    }
    svg += "</svg>\n";
    std::fs::write(&out, svg).map_err(|e| sadr::io::IoError::new(format!("{out}: {e}")))?;
    let mut sorted = lo.clone();
    sorted.sort_by(f64::total_cmp);
    println!(
        "{n} nodes; ρ min {:.3e}, median {:.3e}, max {max:.3e}; wrote {out}",
        sorted[0],
        sorted[n / 2]
    );
    Ok(())
}
