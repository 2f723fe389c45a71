//! Certified relocation: move nodes to the centre of gravity (CG) and to
//! the largest empty circle (LEC) of their free regions, then re-verify
//! each move with the exact checker, as an outside party would from the
//! certificate alone. `cargo run --release --example relocate_and_check [N]`.
use sadr::prelude::*;

fn main() -> Result<()> {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(60);
    let t = Triangulation::new(PointSet::from_f64(&uniform_points(n, 5))?)?;
    let opts = RelocateOptions::default();
    let (mut moved, mut held) = (0, 0);
    for v in 0..n as u32 {
        for method in [Method::Cg, Method::Lec] {
            let Some(r) = relocate(&t, v, method, &opts) else {
                continue;
            };
            let (Some(target), Some(after)) = (&r.target, &r.rho_after) else {
                continue;
            };
            let certificate = Certificate::of(&t, &r).expect("a target");
            let report = check(&certificate);
            moved += 1;
            held += usize::from(report.holds());
            println!(
                "node {v} {method:?}: to ({:.6}, {:.6}), ρ {:.4e} → {:.4e}, improves: {}, checker: {}",
                target.approx()[0],
                target.approx()[1],
                r.rho_before.lo.to_f64(),
                after.lo.to_f64(),
                r.improves,
                if report.holds() { "holds" } else { "FAILS" }
            );
        }
    }
    println!("{held} of {moved} certificates hold");
    Ok(())
}
