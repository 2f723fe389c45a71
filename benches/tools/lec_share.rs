//! Share of interior nodes whose LEC takes the float-first path, and the
//! time of each path: `lec_share N`.
use sadr::cli::bench::{interior_nodes, uniform_points};
use sadr::geom::PointSet;
use sadr::mesh::Triangulation;
use sadr::stability::relocate::{relocate_exact, relocate_float_first, Method, Options};
use std::time::Instant;

fn main() {
    let n: usize = std::env::args()
        .filter(|a| a != "--bench")
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let t = Triangulation::new(PointSet::from_f64(&uniform_points(n, 1)).expect("p")).expect("t");
    let nodes = interior_nodes(&t);
    let opts = Options::default();
    let (mut fast, mut tf, mut slow, mut ts) = (0, 0.0, 0, 0.0);
    for &v in &nodes {
        let s = Instant::now();
        if relocate_float_first(&t, v, Method::Lec, &opts).is_some() {
            fast += 1;
            tf += s.elapsed().as_secs_f64();
        } else {
            let _ = relocate_exact(&t, v, Method::Lec, &opts);
            slow += 1;
            ts += s.elapsed().as_secs_f64();
        }
    }
    println!(
        "{} interior nodes: float-first {fast} ({:.1} us each), exact {slow} ({:.1} us each); {:.1} us per node",
        nodes.len(),
        tf / fast.max(1) as f64 * 1e6,
        ts / slow.max(1) as f64 * 1e6,
        (tf + ts) / nodes.len() as f64 * 1e6
    );
}
