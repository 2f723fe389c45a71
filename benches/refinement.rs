//! Refinement of the unit square with the hole [0.4, 0.6]² at 30° and
//! area 10⁻³ (`docs/domains/square-hole.poly`), in one run: Ruppert, Chew,
//! Ruppert + 20 Lloyd sweeps and the stability-aware refinement, each a
//! multiple of Ruppert's time. `cargo bench --bench refinement`.

use criterion::{criterion_group, criterion_main, Criterion};
use sadr::prelude::*;

fn refinement(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/domains/square-hole.poly");
    let domain = read_poly(path).expect("the domain");
    let mut g = c.benchmark_group("refinement_square_hole_1e-3");
    g.sample_size(10);
    for (name, r) in [
        ("ruppert", Refinement::ruppert()),
        ("chew", Refinement::chew()),
        ("lloyd_20", Refinement::lloyd(20)),
        ("stable", Refinement::stable()),
    ] {
        let r = r.min_angle(30.0).max_area(1e-3);
        g.bench_function(name, |b| {
            b.iter(|| r.run(&domain).expect("refines").mesh.triangles.len())
        });
    }
    g.finish();
}

criterion_group!(benches, refinement);
criterion_main!(benches);
