//! The Delaunay triangulation: exact validity on random, degenerate and
//! adversarial inputs; counts; determinism; duplicates; errors.

mod common;

use common::*;
use proptest::prelude::*;
use rug::Rational;
use sadr::exact::Sign;
use sadr::geom::{Point, PointSet};
use sadr::mesh::{Triangulation, TriangulationError};

/// Global emptiness, by brute force: no point strictly inside any
/// triangle's circumcircle; every distinct point is a vertex.
fn brute_force_delaunay(t: &Triangulation) {
    let pts = t.points();
    let n = pts.len() as u32;
    for [a, b, c] in t.triangles() {
        assert_eq!(pts.orient(a, b, c), Sign::Positive);
        for d in 0..n {
            assert_ne!(
                pts.incircle(a, b, c, d),
                Sign::Positive,
                "point {d} inside circle of ({a}, {b}, {c})"
            );
        }
    }
    let dropped: Vec<u32> = t.duplicates().iter().map(|d| d.1).collect();
    for v in 0..n {
        assert_eq!(t.is_vertex(v), !dropped.contains(&v), "vertex {v}");
    }
}

/// Euler for a triangulated convex polygon: T = 2V - H - 2 (H counts
/// collinear hull vertices too).
fn euler(t: &Triangulation) {
    let v = t.num_points() - t.duplicates().len();
    assert_eq!(t.triangles().count(), 2 * v - t.hull().len() - 2);
}

fn tri(points: Vec<Point>) -> Triangulation {
    let t =
        Triangulation::new(PointSet::from_points(points).expect("points")).expect("triangulation");
    t.check_delaunay().expect("locally Delaunay");
    euler(&t);
    t
}

#[test]
fn square_with_centre() {
    let pts = vec![
        f64_point(0.0, 0.0),
        f64_point(2.0, 0.0),
        f64_point(2.0, 2.0),
        f64_point(0.0, 2.0),
        f64_point(1.0, 1.0),
    ];
    let t = tri(pts);
    assert_eq!(
        t.canonical_triangles(),
        vec![[0, 1, 4], [0, 4, 3], [1, 2, 4], [2, 3, 4]]
    );
    assert_eq!(t.hull().len(), 4);
}

#[test]
fn random_sets_are_globally_delaunay() {
    for seed in 0..20 {
        brute_force_delaunay(&tri(uniform(60, seed, 1.0, 0.0)));
        brute_force_delaunay(&tri(rationals(50, seed, 7)));
        brute_force_delaunay(&tri(grid_subset(7, 30, seed)));
    }
}

#[test]
fn full_grid_is_degenerate_but_valid_and_deterministic() {
    let pts: Vec<Point> = (0..30)
        .flat_map(|x| (0..30).map(move |y| f64_point(x as f64, y as f64)))
        .collect();
    let t1 = tri(pts.clone());
    let t2 = tri(pts);
    assert_eq!(t1.canonical_triangles(), t2.canonical_triangles());
    assert_eq!(t1.triangles().count(), 2 * 29 * 29);
    assert_eq!(t1.hull().len(), 4 * 29);
}

#[test]
fn points_on_a_circle() {
    let t = tri(cocircular(40));
    brute_force_delaunay(&t);
    assert_eq!(t.hull().len(), 40);
}

#[test]
fn collinear_points_on_the_hull_and_inside() {
    // A long collinear run on the boundary, then points of that line beyond
    // both ends (inserted outside the hull, collinear with a hull edge).
    let mut pts: Vec<Point> = (0..20).map(|i| f64_point(i as f64, 0.0)).collect();
    pts.push(f64_point(5.0, 3.0));
    pts.push(f64_point(-7.0, 0.0));
    pts.push(f64_point(40.0, 0.0));
    pts.extend((0..10).map(|i| f64_point(2.5, i as f64 * 0.25)));
    let t = tri(pts);
    brute_force_delaunay(&t);
}

#[test]
fn duplicates_keep_the_smallest_index() {
    let pts = vec![
        f64_point(1.0, 1.0),
        f64_point(0.0, 0.0),
        f64_point(4.0, 0.0),
        f64_point(0.0, 4.0),
        f64_point(1.0, 1.0),
        f64_point(0.0, 0.0),
        Point::new(Rational::from(1), Rational::from((4, 4))),
        f64_point(3.0, 3.0),
    ];
    let t = tri(pts);
    assert_eq!(t.duplicates(), &[(0, 4), (1, 5), (0, 6)]);
    assert!(t
        .triangles()
        .all(|tr| !tr.contains(&4) && !tr.contains(&5) && !tr.contains(&6)));
    // The same when the duplicates come first in insertion order: the
    // insertion order is spatial, so vary the data until every group's
    // first-inserted point is not its smallest index.
    for seed in 0..10 {
        let mut p = rationals(40, seed, 5);
        let copies: Vec<Point> = p.iter().take(10).cloned().collect();
        p.splice(0..0, copies);
        let t = tri(p.clone());
        for &(kept, dropped) in t.duplicates() {
            assert!(kept < dropped);
            assert_eq!(p[kept as usize], p[dropped as usize]);
            assert!(t.is_vertex(kept) && !t.is_vertex(dropped));
        }
        brute_force_delaunay(&t);
    }
}

#[test]
fn errors() {
    let e = |pts: Vec<Point>| {
        Triangulation::new(PointSet::from_points(pts).expect("points")).unwrap_err()
    };
    assert_eq!(e(vec![]), TriangulationError::TooFewPoints { distinct: 0 });
    assert_eq!(
        e(vec![f64_point(1.0, 2.0)]),
        TriangulationError::TooFewPoints { distinct: 1 }
    );
    assert_eq!(
        e(vec![f64_point(1.0, 2.0); 5]),
        TriangulationError::TooFewPoints { distinct: 1 }
    );
    assert_eq!(
        e(vec![
            f64_point(1.0, 2.0),
            f64_point(3.0, 2.0),
            f64_point(1.0, 2.0)
        ]),
        TriangulationError::TooFewPoints { distinct: 2 }
    );
    let line: Vec<Point> = (0..10)
        .map(|i| Point::new(Rational::from((i, 3)), Rational::from((2 * i, 3))))
        .collect();
    assert_eq!(e(line), TriangulationError::AllCollinear);
}

#[test]
fn insertion_order_does_not_matter_on_generic_input() {
    let pts = rationals(300, 99, 100000);
    let t = tri(pts.clone());
    assert!(is_generic(&t));
    let mut rev = pts.clone();
    rev.reverse();
    let n = pts.len() as u32;
    let mapped: Vec<[u32; 3]> = {
        let r = tri(rev);
        let mut m: Vec<[u32; 3]> = r
            .triangles()
            .map(|tr| sadr::mesh::delaunay::rotate_min_first(tr.map(|v| n - 1 - v)))
            .collect();
        m.sort_unstable();
        m
    };
    assert_eq!(t.canonical_triangles(), mapped);
}

#[test]
fn extreme_magnitudes() {
    for scale in [1e300, 1e-300, 1e-320] {
        let pts: Vec<Point> = uniform(200, 3, 1.0, 0.0)
            .iter()
            .map(|p| {
                let a = p.approx();
                f64_point(a[0] * scale, a[1] * scale)
            })
            .collect();
        let t = tri(pts);
        brute_force_delaunay(&t);
    }
}

#[test]
fn near_degenerate_clusters() {
    // Points a few ulps apart around (1e6, 1e6): every predicate is hard.
    let mut pts = Vec::new();
    for i in 0..12 {
        for j in 0..12 {
            let mut x = 1e6f64;
            let mut y = 1e6f64;
            for _ in 0..i {
                x = x.next_up();
            }
            for _ in 0..(j * j % 7) {
                y = y.next_up();
            }
            pts.push(f64_point(x, y + j as f64 * 1e-9));
        }
    }
    brute_force_delaunay(&tri(pts));
}

#[test]
fn from_triangles_rejects_invalid_meshes() {
    let pts = PointSet::from_points(vec![
        f64_point(0.0, 0.0),
        f64_point(1.0, 0.0),
        f64_point(1.0, 1.0),
        f64_point(0.0, 1.0),
    ])
    .expect("points");
    assert!(Triangulation::from_triangles(pts.clone(), &[[0, 1, 2], [0, 2, 3]]).is_ok());
    use sadr::mesh::MeshError;
    let e = Triangulation::from_triangles(pts.clone(), &[[0, 2, 1], [0, 3, 2]]).unwrap_err();
    assert_eq!(
        e,
        MeshError::ClockwiseTriangle {
            triangle: [0, 2, 1]
        }
    );
    assert_eq!(e.to_string(), "triangle (0, 2, 1) is not counter-clockwise");
    assert!(Triangulation::from_triangles(pts.clone(), &[[0, 1, 2]]).is_ok());
    assert_eq!(
        Triangulation::from_triangles(pts.clone(), &[[0, 1, 2], [0, 1, 3]]).unwrap_err(),
        MeshError::EdgeTwice { a: 0, b: 1 }
    );
    assert_eq!(
        Triangulation::from_triangles(pts.clone(), &[[0, 1, 4]]).unwrap_err(),
        MeshError::BadTriangle { index: 0 }
    );
    let pts5 = PointSet::from_points(vec![
        f64_point(0.0, 0.0),
        f64_point(2.0, 0.0),
        f64_point(1.0, 0.5),
        f64_point(2.0, 2.0),
        f64_point(0.0, 2.0),
    ])
    .expect("points");
    // A non-convex boundary (vertex 2 reflex) is not a triangulation of the hull.
    let e = Triangulation::from_triangles(pts5, &[[0, 2, 4], [2, 3, 4], [2, 1, 3]]).unwrap_err();
    assert_eq!(e, MeshError::NotConvex);
    assert!(e.to_string().contains("convex"), "{e}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Small integer coordinates: collinear and cocircular subsets galore.
    #[test]
    fn small_integer_sets(v in proptest::collection::vec((0i32..6, 0i32..6), 3..40)) {
        let pts: Vec<Point> = v.iter().map(|&(x, y)| f64_point(x as f64, y as f64)).collect();
        match Triangulation::new(PointSet::from_points(pts).expect("points")) {
            Ok(t) => {
                t.check_delaunay().expect("locally Delaunay");
                euler(&t);
                brute_force_delaunay(&t);
            }
            Err(TriangulationError::AllCollinear) | Err(TriangulationError::TooFewPoints { .. }) => {}
        }
    }

    /// Rationals with small denominators.
    #[test]
    fn small_rational_sets(v in proptest::collection::vec((0i64..9, 1u32..4, 0i64..9, 1u32..4), 3..30)) {
        let pts: Vec<Point> = v.iter().map(|&(a, b, c, d)| Point::new(Rational::from((a, b)), Rational::from((c, d)))).collect();
        if let Ok(t) = Triangulation::new(PointSet::from_points(pts).expect("points")) {
            t.check_delaunay().expect("locally Delaunay");
            euler(&t);
            brute_force_delaunay(&t);
        }
    }
}

#[test]
fn the_copy_in_memory_order_is_the_same_triangulation() {
    // Duplicates included: they come last and keep their pairing.
    let mut pts = uniform(300, 17, 1.0, 0.0);
    pts.push(pts[5].clone());
    pts.push(pts[40].clone());
    let t = Triangulation::new(PointSet::from_points(pts).expect("points")).expect("t");
    let (local, ren) = t.in_memory_order();
    let order = ren.order.clone();
    for (k, &v) in order.iter().enumerate() {
        assert_eq!(ren.new_id[v as usize], k as u32);
    }
    assert_eq!(order.len(), t.num_points());
    let mut seen = order.clone();
    seen.sort_unstable();
    assert_eq!(seen, (0..t.num_points() as u32).collect::<Vec<_>>());
    for (k, &v) in order.iter().enumerate() {
        assert_eq!(local.points().point(k as u32), t.points().point(v));
        assert_eq!(local.is_vertex(k as u32), t.is_vertex(v));
    }
    // The last two are the dropped duplicates.
    assert!(!local.is_vertex(300) && !local.is_vertex(301));
    let back: Vec<[u32; 3]> = {
        let mut v: Vec<[u32; 3]> = local
            .triangles()
            .map(|f| sadr::mesh::delaunay::rotate_min_first(f.map(|x| order[x as usize])))
            .collect();
        v.sort_unstable();
        v
    };
    assert_eq!(back, t.canonical_triangles());
    local.check_delaunay().expect("still Delaunay");
    let dup: Vec<(u32, u32)> = local
        .duplicates()
        .iter()
        .map(|&(a, b)| (order[a as usize], order[b as usize]))
        .collect();
    assert_eq!(dup, t.duplicates());
    // Memory order: scanning the half-edges, new vertices appear as 0, 1, 2, ...
    let d = local.dcel();
    let mut next = 0u32;
    for e in 0..3 * d.face_slots() {
        let v = d.origin(e);
        if v == sadr::mesh::dcel::GHOST || v == sadr::mesh::dcel::NONE {
            continue;
        }
        assert!(v <= next, "vertex {v} before {next}");
        next = next.max(v + 1);
    }
    assert_eq!(next, 300);
}

/// `small_delaunay` (the boundary samples' triangulator) against the
/// general one: the same triangles on points in general position; on
/// nearly cocircular samples and on integer grids, either a declined
/// degeneracy or a triangulation with the general one's triangle count
/// whose every circumcircle is empty (exact `robust` predicates, by brute
/// force).
mod small {
    use super::*;
    use sadr::mesh::small_delaunay::small_delaunay;

    fn coord(p: [f64; 2]) -> robust::Coord<f64> {
        robust::Coord { x: p[0], y: p[1] }
    }

    fn canonical(mut t: Vec<[u32; 3]>) -> Vec<[u32; 3]> {
        for tri in &mut t {
            let k = (0..3).min_by_key(|&k| tri[k]).unwrap_or(0);
            *tri = [tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]];
        }
        t.sort_unstable();
        t
    }

    fn general(p: &[[f64; 2]]) -> Triangulation {
        Triangulation::new(PointSet::from_f64(p).expect("points")).expect("triangulation")
    }

    /// Counter-clockwise, empty circumcircles, as many as the general one.
    fn valid(p: &[[f64; 2]], tris: &[[u32; 3]]) {
        assert_eq!(tris.len(), general(p).triangles().count());
        for t in tris {
            let [a, b, c] = t.map(|v| coord(p[v as usize]));
            assert!(
                robust::orient2d(a, b, c) > 0.0,
                "{t:?} not counter-clockwise"
            );
            for (k, &q) in p.iter().enumerate() {
                if !t.contains(&(k as u32)) {
                    assert!(
                        robust::incircle(a, b, c, coord(q)) <= 0.0,
                        "{k} inside {t:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn same_triangles_as_the_general_triangulator() {
        for (n, seed) in [(3usize, 1u64), (4, 2), (10, 3), (50, 4), (300, 5)] {
            let p: Vec<[f64; 2]> = uniform(n, seed, 1.0, 0.0)
                .iter()
                .map(|q| q.approx())
                .collect();
            // Walks from the previous point, from a far one, from none.
            for near in [
                (0..n as u32)
                    .map(|k| k.saturating_sub(1))
                    .collect::<Vec<_>>(),
                vec![0; n],
                Vec::new(),
            ] {
                let tris = small_delaunay(&p, &near).expect("general position");
                assert_eq!(canonical(tris), general(&p).canonical_triangles(), "n {n}");
            }
        }
    }

    #[test]
    fn nearly_cocircular_samples() {
        // Three arcs of circles, 2^-24 off them: the samples' shape.
        let mut p = Vec::new();
        for (c, r, n) in [
            ([0.0, 0.0], 1.0, 40),
            ([1.5, 0.0], 1.2, 30),
            ([0.5, 2.0], 2.0, 25),
        ] {
            for k in 0..n {
                let phi = 0.1 + 2.5 * k as f64 / n as f64 + c[0];
                let j = 1.0 + 2f64.powi(-24) * ((k as f64 * 0.618_034).fract() - 0.5);
                p.push([c[0] + r * j * phi.cos(), c[1] + r * j * phi.sin()]);
            }
        }
        let tris = small_delaunay(&p, &[]).expect("no exact degeneracy");
        valid(&p, &tris);
        // Exactly on a circle (no jitter): cocircular ties, still Delaunay.
        let q: Vec<[f64; 2]> = (0..64)
            .map(|k| {
                let phi = k as f64 * std::f64::consts::TAU / 64.0;
                [phi.cos(), phi.sin()]
            })
            .collect();
        if let Some(tris) = small_delaunay(&q, &[]) {
            valid(&q, &tris);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        #[test]
        fn integer_grids(v in proptest::collection::vec((0i32..8, 0i32..8), 3..40)) {
            let p: Vec<[f64; 2]> = v.iter().map(|&(x, y)| [x as f64, y as f64]).collect();
            if let Some(tris) = small_delaunay(&p, &[]) {
                valid(&p, &tris);
            }
        }
    }
}
