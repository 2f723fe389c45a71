//! Relocates every node of a random set by each method and prints counts
//! and timings (a development probe; `sadr study stability` is the study).
use sadr::geom::PointSet;
use sadr::mesh::order::SplitMix64;
use sadr::mesh::Triangulation;
use sadr::stability::relocate::{relocate, Method, Options};
use std::time::Instant;
fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(100);
    let mut rng = SplitMix64(7);
    let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let t = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
    let opts = Options::default();
    for m in [Method::Cg, Method::CgPolygon, Method::Lec] {
        let start = Instant::now();
        let (mut inside, mut improves, mut total, mut clipped) = (0, 0, 0, 0);
        for p in 0..n as u32 {
            let r = relocate(&t, p, m, &opts).unwrap();
            total += 1;
            inside += usize::from(r.inside);
            improves += usize::from(r.improves);
            clipped += usize::from(r.clip_box.is_some());
            if p == 5 {
                println!("{:?} {:?} {:?} {:?} {:?}", r.centroid.as_ref().map(|c| [c[0].to_f64_pair(), c[1].to_f64_pair()]), r.rho_before.to_f64_pair(), r.rho_after.as_ref().map(|x| x.to_f64_pair()), r.reason, r.lec.as_ref().map(|l| (l.samples, l.candidates, l.sample_clearance.to_f64_pair(), l.optimum_upper.as_ref().map(|u| u.to_f64_pair()))));
            }
        }
        println!("{}: nodes {total} inside {inside} improves {improves} clipped {clipped}: {:.1} us/node", m.name(), start.elapsed().as_secs_f64() * 1e6 / total as f64);
    }
}
