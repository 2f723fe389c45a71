//! The float-first free region against the exact one, and its time:
//! `fast_check N [SEED]` times `fast_free_region` on every node of N uniform
//! points (best of PASSES runs, default 3), then compares every node it
//! builds with the exact construction (components, ordered boundary, exact
//! vertices). With ONLY_TIME set it stops after the timing (for profilers:
//! PASSES=0 and PASSES=1 under callgrind give the instructions per node).
use sadr::geom::PointSet;
use sadr::mesh::order::SplitMix64;
use sadr::mesh::Triangulation;
use sadr::stability::fast_region::fast_free_region;
use sadr::stability::free_region::{free_region_exact, free_region_float_first};
use sadr::stability::{neighbourhood, RegionKind};
use std::time::Instant;

fn main() {
    let mut args = std::env::args().filter(|a| a != "--bench").skip(1);
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(100);
    let seed: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(7);
    let passes: usize = std::env::var("PASSES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let mut rng = SplitMix64(seed);
    let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let t = Triangulation::new(PointSet::from_f64(&pts).expect("points")).expect("triangulation");
    let order = t.vertices_by_locality();
    let mut best = f64::INFINITY;
    for _ in 0..passes {
        let s = Instant::now();
        let built = order
            .iter()
            .filter(|&&p| fast_free_region(&t, p).is_some())
            .count();
        best = best.min(s.elapsed().as_secs_f64());
        std::hint::black_box(built);
    }
    println!("float-first: {:.2} us per node", best / n as f64 * 1e6);
    if std::env::var("ONLY_TIME").is_ok() {
        return;
    }
    let (mut fast, mut closed, mut bad) = (0, 0, 0);
    for p in 0..n as u32 {
        if neighbourhood(&t, p).is_some_and(|nb| nb.closed) {
            closed += 1;
        }
        if fast_free_region(&t, p).is_none() {
            continue;
        }
        fast += 1;
        let Some(a) = free_region_float_first(&t, p) else {
            bad += 1;
            println!("node {p}: built float-first, but its constraints differ from the exact list");
            continue;
        };
        let b = free_region_exact(&t, p, RegionKind::Free).expect("vertex");
        let same = a.components == b.components
            && a.boundary == b.boundary
            && a.vertices.len() == b.vertices.len()
            && a.vertices.iter().zip(&b.vertices).all(|(x, y)| x.same(y));
        if !same {
            bad += 1;
            println!("node {p}: {:?}\n  vs exact {:?}", a.boundary, b.boundary);
        }
    }
    println!("{closed} closed-link nodes, {fast} built float-first, {bad} differ from the exact construction");
}
