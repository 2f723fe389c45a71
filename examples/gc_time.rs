//! Micro-timing of exact constraint coefficients from f64 points.
use sadr::geom::gcircle::GCircle;
use sadr::mesh::order::SplitMix64;
use std::time::Instant;
fn main() {
    let mut rng = SplitMix64(3);
    let pts: Vec<[f64; 2]> = (0..3000)
        .map(|_| [rng.next_f64(), rng.next_f64()])
        .collect();
    let s = Instant::now();
    let mut bits = 0u64;
    for r in 0..100_000 {
        let i = r % 1000;
        let g = GCircle::incircle_of_f64([pts[i], pts[i + 1000], pts[i + 2000]]).unwrap();
        bits += g.c.significant_bits() as u64;
    }
    println!(
        "incircle_of_f64: {:.3} us ({bits})",
        s.elapsed().as_secs_f64() * 1e6 / 1e5
    );
}
