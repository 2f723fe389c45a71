//! Certified relocation of 500 interior nodes of 5000 uniform points, CG
//! and LEC, and the exact checker of their claims, in one run (each a
//! multiple of the other: the checker is what a user re-runs).
//! `cargo bench --bench relocation`.

use criterion::{criterion_group, criterion_main, Criterion};
use sadr::cli::bench::{interior_nodes, uniform_points};
use sadr::prelude::*;
use sadr::stability::certificate::{check_local, Claim};

fn relocation(c: &mut Criterion) {
    let pts = uniform_points(5000, 1);
    let t = Triangulation::new(PointSet::from_f64(&pts).expect("finite")).expect("triangulation");
    let nodes: Vec<u32> = interior_nodes(&t).into_iter().take(500).collect();
    let opts = RelocateOptions::default();
    let mut g = c.benchmark_group("relocation_500");
    g.sample_size(10);
    for (name, method) in [("cg", Method::Cg), ("lec", Method::Lec)] {
        g.bench_function(name, |b| {
            b.iter(|| {
                nodes
                    .iter()
                    .filter_map(|&v| relocate(&t, v, method, &opts))
                    .count()
            })
        });
    }
    let claims: Vec<Claim> = nodes
        .iter()
        .filter_map(|&v| relocate(&t, v, Method::Cg, &opts).and_then(Claim::from_relocation))
        .collect();
    g.bench_function("check_cg_claims", |b| {
        b.iter(|| claims.iter().filter(|c| check_local(&t, c).holds()).count())
    });
    g.finish();
}

criterion_group!(benches, relocation);
criterion_main!(benches);
