//! Stability radii against the triangulation of the same 10⁵ uniform
//! points, in one run: every node's f64 enclosure at once
//! (`stability_radii`, what `bench free-region` reports as radii) and the
//! printed radius tight to 2⁻⁵⁰ for 10⁴ nodes (what `stability` prints).
//! `cargo bench --bench radii`.

use criterion::{criterion_group, criterion_main, Criterion};
use sadr::cli::bench::uniform_points;
use sadr::prelude::*;

fn radii(c: &mut Criterion) {
    let pts = uniform_points(100_000, 1);
    let t = Triangulation::new(PointSet::from_f64(&pts).expect("finite")).expect("triangulation");
    let mut g = c.benchmark_group("radii_100k");
    g.sample_size(10);
    g.bench_function("triangulation", |b| {
        b.iter(|| Triangulation::new(PointSet::from_f64(&pts).expect("finite")))
    });
    g.bench_function("stability_radii_every_node", |b| {
        b.iter(|| stability_radii(&t).len())
    });
    g.bench_function("tight_radius_10000_nodes", |b| {
        b.iter(|| {
            (0..10_000u32)
                .filter_map(|v| stability_radius(&t, v, 50))
                .count()
        })
    });
    g.finish();
}

criterion_group!(benches, radii);
criterion_main!(benches);
