use sadr::geom::PointSet;
use sadr::mesh::order::SplitMix64;
use sadr::mesh::Triangulation;
use sadr::stability::fast_region::fast_free_region;
use sadr::stability::free_region::free_region_exact;
use sadr::stability::{free_region, RegionKind};
use std::time::Instant;
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100);
    let seed: u64 = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    let mut rng = SplitMix64(seed);
    let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let t = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
    let (mut fast_ok, mut closed, mut bad) = (0, 0, 0);
    let mut tf = f64::INFINITY;
    let passes: usize = std::env::var("PASSES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    for _ in 0..passes {
        let s = Instant::now();
        for p in 0..n as u32 {
            let _ = fast_free_region(&t, p);
        }
        tf = tf.min(s.elapsed().as_secs_f64());
    }
    if std::env::var("ONLY_TIME").is_ok() {
        println!("fast {:.2} us/node", tf / n as f64 * 1e6);
        return;
    }
    for p in 0..n as u32 {
        let nb = sadr::stability::neighbourhood(&t, p).unwrap();
        if nb.closed {
            closed += 1;
        }
        let Some(_f) = fast_free_region(&t, p) else {
            continue;
        };
        fast_ok += 1;
        let a = free_region(&t, p, RegionKind::Free).unwrap();
        let b = free_region_exact(&t, p, RegionKind::Free).unwrap();
        let same_b = a.boundary == b.boundary;
        let same_v = a.vertices.len() == b.vertices.len()
            && a.vertices.iter().zip(&b.vertices).all(|(x, y)| x.same(y));
        if a.components != b.components || !same_b || !same_v {
            bad += 1;
            if bad < 5 {
                println!(
                    "node {p}: comps {} vs {}; boundary {:?}\n vs {:?}",
                    a.components, b.components, a.boundary, b.boundary
                );
            }
        }
    }
    println!(
        "n {n} closed {closed} fast {fast_ok} mismatches {bad}; fast {:.2} us/node",
        tf / n as f64 * 1e6
    );
}
#[allow(dead_code)]
fn dump() {}
