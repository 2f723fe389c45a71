//! The LEC's quality over the interior nodes of N uniform points:
//! `lec_quality N [SAMPLES]` prints the mean sample count, the geometric
//! means of ρ(LEC)/ρ(P) and of U/ρ(LEC) (how far the certified optimum
//! bound is above the clearance found), and how often ρ(LEC) ≥ ρ(P).
use sadr::cli::bench::{interior_nodes, uniform_points};
use sadr::geom::PointSet;
use sadr::mesh::Triangulation;
use sadr::stability::relocate::{relocate, Method, Options};

fn main() {
    let mut args = std::env::args().filter(|a| a != "--bench").skip(1);
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(5_000);
    let samples: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(16);
    let pts = uniform_points(n, 1);
    let t = Triangulation::new(PointSet::from_f64(&pts).expect("points")).expect("triangulation");
    let opts = Options {
        samples,
        ..Options::default()
    };
    let (mut m, mut smp, mut gain, mut gap, mut better) = (0usize, 0usize, 0.0f64, 0.0f64, 0usize);
    let mut wide = [0usize; 3];
    for v in interior_nodes(&t) {
        let Some(r) = relocate(&t, v, Method::Lec, &opts) else {
            continue;
        };
        let (Some(after), Some(lec)) = (r.rho_after.as_ref(), r.lec.as_ref()) else {
            continue;
        };
        let Some(u) = lec.optimum_upper.as_ref() else {
            continue;
        };
        let (b, a, u) = (
            r.rho_before.to_f64_pair()[1],
            after.to_f64_pair()[0],
            u.to_f64_pair()[1],
        );
        m += 1;
        smp += lec.samples;
        gain += (a / b).ln();
        gap += (u / a).ln();
        better += usize::from(a >= b);
        for (k, f) in [1.5, 2.0, 4.0].iter().enumerate() {
            wide[k] += usize::from(u > f * a);
        }
    }
    let k = m as f64;
    println!(
        "n {n} samples {samples}: {m} nodes, {:.1} samples/node, rho(LEC)/rho(P) {:.4}, U/rho(LEC) {:.4}, rho(LEC) >= rho(P) {:.4}, U/rho(LEC) above 1.5, 2, 4: {:?}",
        smp as f64 / k,
        (gain / k).exp(),
        (gap / k).exp(),
        better as f64 / k,
        wide
    );
}
