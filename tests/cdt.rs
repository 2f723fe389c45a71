//! Constrained Delaunay triangulations: segments present, every other
//! edge locally Delaunay (exactly), holes and the outside removed.

mod common;

use common::{grid_subset, q, uniform};
use rug::Rational;
use sadr::geom::predicates::orient_rational;
use sadr::geom::{Point, PointSet};
use sadr::io::triangle::parse_poly;
use sadr::mesh::{DomainError, Triangulation};

fn pt(x: &str, y: &str) -> Point {
    Point::new(q(x), q(y))
}

fn cdt(points: Vec<Point>, segments: &[(u32, u32)]) -> Result<Triangulation, DomainError> {
    Triangulation::constrained(PointSet::from_points(points).expect("points"), segments)
}

#[test]
fn square_with_a_square_hole() {
    let text = "8 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.4 0.4\n6 0.6 0.4\n7 0.6 0.6\n8 0.4 0.6\n8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n1\n1 0.5 0.5\n";
    let p = parse_poly("sq.poly", text).expect("poly");
    let mut t = cdt(p.points.clone(), &p.segments).expect("cdt");
    t.check_delaunay().expect("constrained Delaunay");
    for &(a, b) in &p.segments {
        assert!(t.half_edge(a, b).is_some(), "segment {a}-{b} is an edge");
    }
    let dom = t.domain(&p.holes, false);
    let tris = t.domain_triangles(&dom);
    // A polygon with one hole and 8 vertices: 8 + 2·1 - 2 = 8 triangles,
    // of total area exactly 1 - 0.2² = 24/25.
    assert_eq!(tris.len(), 8);
    let area: Rational = tris
        .iter()
        .map(|tr| {
            let [a, b, c] = tr.map(|v| t.points().point(v));
            orient_rational(&a, &b, &c)
        })
        .sum::<Rational>()
        / 2u32;
    assert_eq!(area, Rational::from((24, 25)));
    // Keeping the hull still removes the hole.
    let dom = t.domain(&p.holes, true);
    assert_eq!(t.domain_triangles(&dom).len(), 8);
    let dom = t.domain(&[], true);
    assert_eq!(t.domain_triangles(&dom).len(), 10);
}

#[test]
fn a_vertex_on_a_segment_splits_it() {
    let pts = vec![
        pt("0", "0"),
        pt("2", "0"),
        pt("1", "0"),
        pt("1", "1"),
        pt("1", "-1"),
        pt("3", "1"),
    ];
    let mut t = Triangulation::new(PointSet::from_points(pts).expect("p")).expect("dt");
    let pieces = t.insert_segment(0, 1).expect("segment");
    assert_eq!(pieces, vec![(0, 2), (2, 1)]);
    assert_eq!(t.constrained_edges(), vec![(0, 2), (1, 2)]);
    t.check_delaunay().expect("cdt");
}

#[test]
fn crossing_segments_are_an_error() {
    let pts = vec![
        pt("0", "0"),
        pt("2", "2"),
        pt("0", "2"),
        pt("2", "0"),
        pt("1", "3"),
    ];
    // Segment 1 (2-3) crosses the constrained edge 0-1: typed, with the
    // indices, and named in words.
    let e = cdt(pts, &[(0, 1), (2, 3)]).unwrap_err();
    let DomainError::Segment { segment: 1, cause } = &e else {
        panic!("{e:?}")
    };
    assert!(
        matches!(**cause, DomainError::SegmentsIntersect { a: 2, b: 3, .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("intersect"), "{e}");
}

/// Random segments among random points, kept when they cross none kept so
/// far (decided exactly); then every piece is an edge and the rest is
/// locally Delaunay.
fn random_case(points: Vec<Point>, seed: u64, tries: usize) {
    let n = points.len() as u32;
    let mut r = sadr::mesh::order::SplitMix64(seed);
    let orient = |a: &Point, b: &Point, c: &Point| {
        (Rational::from(&b.x - &a.x) * Rational::from(&c.y - &a.y)
            - Rational::from(&b.y - &a.y) * Rational::from(&c.x - &a.x))
        .cmp0()
    };
    let mut segs: Vec<(u32, u32)> = Vec::new();
    for _ in 0..tries {
        let (a, b) = (
            (r.next_u64() % n as u64) as u32,
            (r.next_u64() % n as u64) as u32,
        );
        if a == b || points[a as usize] == points[b as usize] {
            continue;
        }
        let (pa, pb) = (&points[a as usize], &points[b as usize]);
        let bad = segs.iter().any(|&(c, d)| {
            let (pc, pd) = (&points[c as usize], &points[d as usize]);
            let (o1, o2) = (orient(pa, pb, pc), orient(pa, pb, pd));
            let (o3, o4) = (orient(pc, pd, pa), orient(pc, pd, pb));
            // Any contact other than a shared endpoint, or collinear overlap: skip.
            let shared = [a, b].contains(&c) || [a, b].contains(&d);
            (o1 != o2 && o3 != o4 && !shared) || (o1.is_eq() && o2.is_eq())
        }) || points.iter().enumerate().any(|(k, p)| {
            // Keep segments free of other points (they would split anyway,
            // tested separately) to keep the crossing test simple.
            k as u32 != a && k as u32 != b && orient(pa, pb, p).is_eq()
        });
        if !bad {
            segs.push((a, b));
        }
    }
    let t = cdt(points, &segs).expect("cdt");
    t.check_delaunay().expect("constrained Delaunay");
    for &(a, b) in &segs {
        assert!(t.half_edge(a, b).is_some(), "segment {a}-{b}");
    }
    assert_eq!(t.constrained_edges().len(), segs.len());
}

#[test]
fn random_segments_uniform_points() {
    for seed in 0..5 {
        random_case(uniform(200, seed, 1.0, 0.0), seed + 100, 150);
    }
}

#[test]
fn random_segments_on_a_grid() {
    // Many cocircular quadruples and collinear triples.
    for seed in 0..3 {
        random_case(grid_subset(12, 90, seed), seed + 7, 120);
    }
}

/// The triangles as a set: each rotated to start at its least vertex, sorted.
fn triangle_set(t: &Triangulation) -> Vec<[u32; 3]> {
    let mut v: Vec<[u32; 3]> = t
        .triangles()
        .map(|[a, b, c]| {
            let k = [a, b, c].iter().enumerate().min_by_key(|p| p.1).unwrap().0;
            [[a, b, c][k], [a, b, c][(k + 1) % 3], [a, b, c][(k + 2) % 3]]
        })
        .collect();
    v.sort_unstable();
    v
}

#[test]
fn a_vertex_moved_by_removal_and_insertion_gives_the_new_triangulation() {
    for (seed, pts) in [
        (3u64, uniform(200, 22, 1.0, 0.0)),
        (4, grid_subset(10, 70, 5)),
    ] {
        let t = Triangulation::new(PointSet::from_points(pts.clone()).expect("p")).expect("dt");
        let mut r = sadr::mesh::order::SplitMix64(seed);
        let mut moved = 0;
        for _ in 0..60 {
            let v = (r.next_u64() % t.num_points() as u64) as u32;
            // Anywhere in [-0.25, 1.25]² in steps of 1/64: inside the hull or
            // out of it, onto grid points sometimes.
            let c = |r: &mut sadr::mesh::order::SplitMix64| {
                Rational::from((r.next_u64() % 97) as i64 - 16) / 64
            };
            let scale = if seed == 4 {
                Rational::from(9)
            } else {
                Rational::from(1)
            };
            let target = Point::new(c(&mut r) * &scale, c(&mut r) * &scale);
            let Some(after) = t.with_vertex_moved(v, target.clone()) else {
                // Only a hull vertex, a duplicate or a target on a point is refused.
                assert!(
                    t.hull().contains(&v) || !t.is_vertex(v) || pts.contains(&target),
                    "vertex {v}"
                );
                continue;
            };
            moved += 1;
            after.check_delaunay().expect("Delaunay after the move");
            let mut again = pts.clone();
            again[v as usize] = target;
            let fresh = Triangulation::new(PointSet::from_points(again).expect("p")).expect("dt");
            if seed == 3 {
                // No four cocircular points: the triangulation is unique.
                assert_eq!(triangle_set(&after), triangle_set(&fresh), "vertex {v}");
            } else {
                assert_eq!(after.triangles().count(), fresh.triangles().count());
            }
            assert_eq!(after.hull().len(), fresh.hull().len());
        }
        assert!(moved > 20, "{moved}");
    }
}

#[test]
fn removing_free_vertices_keeps_a_delaunay_triangulation() {
    for (seed, pts) in [
        (1u64, uniform(150, 21, 1.0, 0.0)),
        (2, grid_subset(10, 70, 3)),
    ] {
        let mut t = Triangulation::new(PointSet::from_points(pts).expect("p")).expect("dt");
        let mut r = sadr::mesh::order::SplitMix64(seed);
        let mut removed = 0;
        for _ in 0..40 {
            let v = (r.next_u64() % t.num_points() as u64) as u32;
            if !t.is_vertex(v) || t.hull().contains(&v) {
                continue;
            }
            assert!(t.remove_free_vertex(v), "vertex {v}");
            assert!(!t.is_vertex(v));
            removed += 1;
            t.check_delaunay().expect("Delaunay after removal");
        }
        assert!(removed > 10);
        let n = (0..t.num_points() as u32)
            .filter(|&v| t.is_vertex(v))
            .count();
        assert_eq!(t.triangles().count(), 2 * n - 2 - t.hull().len());
    }
}
