use sadr::geom::PointSet;
use sadr::mesh::order::SplitMix64;
use sadr::mesh::Triangulation;
use sadr::stability::{free_region, RegionKind};
use std::time::Instant;
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100);
    let mut rng = SplitMix64(7);
    let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let t = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
    let start = Instant::now();
    let mut stats = std::collections::BTreeMap::new();
    for p in 0..n as u32 {
        let fr = free_region(&t, p, RegionKind::Free).unwrap();
        *stats
            .entry((
                fr.kind.name(),
                fr.components,
                fr.bounded,
                fr.boundary.len().min(20),
            ))
            .or_insert(0) += 1;
        if p < 3 {
            println!(
                "node {p} kind {} comps {} bounded {} pieces {} verts {} area {:?} rho {:?}",
                fr.kind.name(),
                fr.components,
                fr.bounded,
                fr.boundary.len(),
                fr.vertices.len(),
                fr.area().to_f64_pair(),
                fr.stability_radius.to_f64_pair()
            );
            for b in &fr.boundary {
                println!(
                    "   {:?} {}",
                    b,
                    b.constraint
                        .map(|c| fr.constraints[c].ty.name())
                        .unwrap_or("inf")
                );
            }
        }
    }
    println!("{:?}", stats);
    println!(
        "{:.1} us/node",
        start.elapsed().as_secs_f64() * 1e6 / n as f64
    );
}
