//! Checking one of the thesis's claims (§3.7, Algorithms 2 and 3):
//! "relocating a node to the centre of gravity (or the largest empty
//! circle) of its free region makes it more stable". On a few seeded sets,
//! every interior node is relocated both ways and the stability radii
//! before and after are compared as certified intervals: "more stable"
//! and "less stable" are decided, never estimated.
//! `cargo run --release --example verify_a_claim [SETS] [POINTS]`.
use sadr::prelude::*;

fn main() -> Result<()> {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (sets, n) = (
        args.first().copied().unwrap_or(3),
        args.get(1).copied().unwrap_or(100),
    );
    let opts = RelocateOptions::default();
    for method in [Method::Cg, Method::Lec] {
        let (mut nodes, mut better, mut worse, mut refused) = (0, 0, 0, 0);
        for seed in 1..=sets as u64 {
            let t = Triangulation::new(PointSet::from_f64(&uniform_points(n, seed))?)?;
            for v in 0..n as u32 {
                let interior = sadr::stability::neighbourhood(&t, v)
                    .is_some_and(|nb| nb.kind == NodeKind::Interior);
                let Some(r) = interior.then(|| relocate(&t, v, method, &opts)).flatten() else {
                    continue;
                };
                nodes += 1;
                match &r.rho_after {
                    Some(after) if r.rho_before.below(after) => better += 1,
                    Some(after) if after.below(&r.rho_before) => worse += 1,
                    Some(_) => {}
                    None => refused += 1, // no target inside the region
                }
            }
        }
        println!("{method:?}: {nodes} interior nodes; certainly more stable {better}, certainly less stable {worse}, no target {refused}");
    }
    Ok(())
}
