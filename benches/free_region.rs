//! Free regions of every node of 10⁴ uniform points against the
//! triangulation of the same points, in one run: the ordered boundary
//! with exact symbolic vertices (what `bench free-region` measures) and
//! the full region of 10³ nodes (exact coefficients, vertices, MPFR area,
//! what `free-region --json` prints). `cargo bench --bench free_region`.

use criterion::{criterion_group, criterion_main, Criterion};
use sadr::cli::bench::uniform_points;
use sadr::prelude::*;
use sadr::stability::fast_region::FastRegion;
use sadr::stability::free_region::free_region_boundary;

fn free_regions(c: &mut Criterion) {
    let pts = uniform_points(10_000, 1);
    let t = Triangulation::new(PointSet::from_f64(&pts).expect("finite")).expect("triangulation");
    let mut g = c.benchmark_group("free_region_10k");
    g.sample_size(10);
    g.bench_function("triangulation", |b| {
        b.iter(|| Triangulation::new(PointSet::from_f64(&pts).expect("finite")))
    });
    g.bench_function("boundary_every_node", |b| {
        let mut w = FastRegion::default();
        b.iter(|| {
            (0..pts.len() as u32)
                .filter(|&v| free_region_boundary(&t, v, &mut w).is_some())
                .count()
        })
    });
    g.bench_function("full_region_1000_nodes", |b| {
        b.iter(|| {
            (0..1000u32)
                .filter_map(|v| free_region(&t, v, RegionKind::Free))
                .map(|fr| fr.area_to(50).hi.to_f64())
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(benches, free_regions);
criterion_main!(benches);
