//! Delaunay triangulation: sadr (exact predicates) against spade's bulk
//! load and delaunator (both f64, benchmark peers only) on the same points.
//! `cargo bench --bench delaunay`; for 1e6 points and peak memory per
//! process use `scripts/bench-peers.sh`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use sadr::cli::bench::uniform_points;
use sadr::geom::PointSet;
use sadr::mesh::Triangulation;
use spade::Triangulation as _;

fn delaunay(c: &mut Criterion) {
    let mut g = c.benchmark_group("delaunay");
    g.sample_size(10);
    for &n in &[10_000usize, 100_000, 1_000_000] {
        let pts = uniform_points(n, 1);
        g.bench_with_input(BenchmarkId::new("sadr", n), &pts, |b, pts| {
            b.iter(|| {
                Triangulation::new(PointSet::from_f64(pts).expect("finite")).expect("triangulation")
            })
        });
        g.bench_with_input(BenchmarkId::new("spade_bulk_load", n), &pts, |b, pts| {
            b.iter(|| {
                let v: Vec<spade::Point2<f64>> =
                    pts.iter().map(|p| spade::Point2::new(p[0], p[1])).collect();
                spade::DelaunayTriangulation::<spade::Point2<f64>>::bulk_load(v).expect("spade")
            })
        });
        g.bench_with_input(BenchmarkId::new("delaunator", n), &pts, |b, pts| {
            b.iter(|| {
                let v: Vec<delaunator::Point> = pts
                    .iter()
                    .map(|p| delaunator::Point { x: p[0], y: p[1] })
                    .collect();
                delaunator::triangulate(&v)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, delaunay);
criterion_main!(benches);
