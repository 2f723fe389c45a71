//! Times the certified stability radius of every node against the
//! triangulation, in one process: `radius_time N [ROUNDS]`.
use sadr::cli::bench::uniform_points;
use sadr::geom::PointSet;
use sadr::mesh::Triangulation;
use sadr::stability::radius::stability_radius_bounds;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(100_000);
    let rounds: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(3);
    let pts = uniform_points(n, 1);
    let (mut tri, mut rad, mut copy, mut rad_local, mut whole) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    );
    for _ in 0..rounds {
        let s = Instant::now();
        let t =
            Triangulation::new(PointSet::from_f64(&pts).expect("points")).expect("triangulation");
        tri = tri.min(s.elapsed().as_secs_f64());
        let s = Instant::now();
        let order = t.vertices_by_locality();
        let on = order
            .iter()
            .filter(|&&v| stability_radius_bounds(&t, v).is_some_and(|r| r.1))
            .count();
        rad = rad.min(s.elapsed().as_secs_f64());
        assert_eq!(on, 0);
        let s = Instant::now();
        let (local, _) = t.in_memory_order();
        copy = copy.min(s.elapsed().as_secs_f64());
        let s = Instant::now();
        let on = (0..n as u32)
            .filter(|&v| stability_radius_bounds(&local, v).is_some_and(|r| r.1))
            .count();
        rad_local = rad_local.min(s.elapsed().as_secs_f64());
        assert_eq!(on, 0);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .expect("pool");
        let s = Instant::now();
        let all = pool.install(|| sadr::stability::radius::stability_radii(&t));
        whole = whole.min(s.elapsed().as_secs_f64());
        assert_eq!(all.len(), n);
    }
    println!(
        "n {n}: triangulation {:.3} us/node, stability radii {:.3} us/node; copy in memory order {:.3}, radii over it {:.3}; stability_radii on one thread {:.3} (best of {rounds})",
        tri / n as f64 * 1e6,
        rad / n as f64 * 1e6,
        copy / n as f64 * 1e6,
        rad_local / n as f64 * 1e6,
        whole / n as f64 * 1e6
    );
}
