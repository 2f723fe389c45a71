use sadr::geom::PointSet;
use sadr::mesh::order::SplitMix64;
use sadr::mesh::Triangulation;
use std::time::Instant;
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let mut rng = SplitMix64(1);
    let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let ps = PointSet::from_f64(&pts).unwrap();
    let ts = Instant::now();
    let o = sadr::mesh::order::brio_hilbert(ps.approx_all(), 0);
    println!("sort {:.3}s {}", ts.elapsed().as_secs_f64(), o.len());
    let t0 = Instant::now();
    let t = Triangulation::new(ps).unwrap();
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "n={n} tris={} hull={} time={dt:.3}s",
        t.triangles().count(),
        t.hull().len()
    );
    if n <= 200000 {
        println!("check: {:?}", t.check_delaunay());
    }
}
#[allow(dead_code)]
fn unused() {}
