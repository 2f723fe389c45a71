//! Ruppert on the unit square with the hole [0.4, 0.6]² (a development probe).
use sadr::geom::Point;
use sadr::refine::iterative::Steiner;
use sadr::refine::ruppert::{ruppert, RuppertOptions};
use sadr::refine::AngleBound;
use rug::Rational;
use std::time::Instant;
fn main() {
    let area: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1e-3);
    let q = |x: i64, d: u32| Rational::from((x, d));
    let pts = vec![
        Point::new(q(0, 1), q(0, 1)), Point::new(q(1, 1), q(0, 1)), Point::new(q(1, 1), q(1, 1)), Point::new(q(0, 1), q(1, 1)),
        Point::new(q(2, 5), q(2, 5)), Point::new(q(3, 5), q(2, 5)), Point::new(q(3, 5), q(3, 5)), Point::new(q(2, 5), q(3, 5)),
    ];
    let segs = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4)];
    let holes = [Point::new(q(1, 2), q(1, 2))];
    let opts = RuppertOptions { bound: AngleBound::new(30.0).unwrap(), max_area: Rational::from_f64(area), mode: Steiner::Rounded, budget: 10_000_000, convex_hull: false };
    let start = Instant::now();
    let r = ruppert(pts, &segs, &holes, opts, |s, n| eprintln!("{s} steiner, {n} points")).unwrap();
    let secs = start.elapsed().as_secs_f64();
    let approx: Vec<[f64; 2]> = r.mesh.points.iter().map(|p| p.approx()).collect();
    let qual = sadr::refine::quality::quality(&r.mesh.points, &approx, &r.mesh.triangles, &AngleBound::new(30.0).unwrap());
    println!("{secs:.3} s: {} points, {} triangles, {} steiner, min angle {:.3}, max area {:.3e}, below {} {:?}", r.mesh.points.len(), r.mesh.triangles.len(), r.steiner_points, qual.min_angle_deg, qual.max_area, r.below_bound, r.below_bound_reasons);
}
