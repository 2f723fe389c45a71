//! Ruppert's refinement: every output checked exactly: angles at least
//! the bound (except reported exemptions), areas at most the bound, input
//! segments covered by mesh edges, the constrained Delaunay property.

mod common;

use common::q;
use rug::Rational;
use sadr::geom::predicates::{incircle_rational, orient_rational};
use sadr::geom::Point;
use sadr::refine::iterative::Steiner;
use sadr::refine::ruppert::{ruppert, RuppertOptions, RuppertResult};
use sadr::refine::AngleBound;
use std::collections::HashMap;

fn pt(x: &str, y: &str) -> Point {
    Point::new(q(x), q(y))
}

fn check(
    r: &RuppertResult,
    input_segments: &[(u32, u32)],
    bound: &AngleBound,
    max_area: Option<&Rational>,
) {
    let p = &r.mesh.points;
    let is_seg = |a: u32, b: u32| r.segments.contains(&(a.min(b), a.max(b)));
    let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
    for t in &r.mesh.triangles {
        let [a, b, c] = t.map(|v| &p[v as usize]);
        assert!(orient_rational(a, b, c) > 0, "counter-clockwise");
        if let Some(m) = max_area {
            assert!(
                orient_rational(a, b, c) <= Rational::from(m * 2u32),
                "area bound"
            );
        }
        for k in 0..3 {
            edges.insert((t[k], t[(k + 1) % 3]), t[(k + 2) % 3]);
        }
    }
    // Constrained Delaunay: across every non-segment edge, the far vertex is
    // not strictly inside the circle.
    for (&(a, b), &c) in &edges {
        if let Some(&d) = edges.get(&(b, a)) {
            if !is_seg(a, b) {
                assert!(
                    incircle_rational(
                        &p[a as usize],
                        &p[b as usize],
                        &p[c as usize],
                        &p[d as usize]
                    ) <= 0,
                    "edge {a}-{b} locally Delaunay"
                );
            }
        }
    }
    // Every input segment is a chain of subsegments from one end to the other.
    for &(a, b) in input_segments {
        let (pa, pb) = (&p[a as usize], &p[b as usize]);
        let on: Vec<&(u32, u32)> = r
            .segments
            .iter()
            .filter(|&&(u, v)| {
                orient_rational(pa, pb, &p[u as usize]) == 0
                    && orient_rational(pa, pb, &p[v as usize]) == 0
            })
            .collect();
        let len2 = |u: &Point, v: &Point| {
            Rational::from(&u.x - &v.x).square() + Rational::from(&u.y - &v.y).square()
        };
        // The pieces' lengths add up: Σ|piece| = |ab| (collinear pieces inside ab).
        let total: f64 = on
            .iter()
            .map(|&&(u, v)| len2(&p[u as usize], &p[v as usize]).to_f64().sqrt())
            .sum();
        assert!(
            (total - len2(pa, pb).to_f64().sqrt()).abs() < 1e-9,
            "segment {a}-{b} covered"
        );
        assert!(on
            .iter()
            .all(|&&(u, v)| edges.contains_key(&(u, v)) || edges.contains_key(&(v, u))));
    }
    // Angles: exactly at least the bound, except the reported triangles.
    let below = r
        .mesh
        .triangles
        .iter()
        .filter(|t| bound.skinny(t.map(|v| &p[v as usize])))
        .count();
    assert_eq!(below, r.below_bound);
}

fn options(
    bound: &AngleBound,
    max_area: Option<Rational>,
    mode: Steiner,
    budget: usize,
    chew: bool,
) -> RuppertOptions {
    RuppertOptions {
        bound: bound.clone(),
        max_area,
        mode,
        budget,
        convex_hull: false,
        chew,
    }
}

fn square_with_hole() -> (Vec<Point>, Vec<(u32, u32)>, Vec<Point>) {
    let pts = vec![
        pt("0", "0"),
        pt("1", "0"),
        pt("1", "1"),
        pt("0", "1"),
        pt("0.4", "0.4"),
        pt("0.6", "0.4"),
        pt("0.6", "0.6"),
        pt("0.4", "0.6"),
    ];
    let segs = vec![
        (0, 1),
        (1, 2),
        (2, 3),
        (3, 0),
        (4, 5),
        (5, 6),
        (6, 7),
        (7, 4),
    ];
    (pts, segs, vec![pt("0.5", "0.5")])
}

#[test]
fn square_with_a_hole_at_thirty_degrees() {
    let (pts, segs, holes) = square_with_hole();
    let bound = AngleBound::new(30.0).expect("bound");
    let area = q("1/500");
    let opts = options(
        &bound,
        Some(area.clone()),
        Steiner::Rounded,
        1_000_000,
        false,
    );
    let r = ruppert(pts, &segs, &holes, opts, |_, _| {}).expect("refine");
    assert_eq!(r.below_bound, 0);
    assert!(!r.budget_reached);
    check(&r, &segs, &bound, Some(&area));
    // No triangle in the hole: every centroid is outside [0.4, 0.6]².
    let p = &r.mesh.points;
    for t in &r.mesh.triangles {
        let cx: Rational = t.iter().map(|&v| p[v as usize].x.clone()).sum::<Rational>() / 3u32;
        let cy: Rational = t.iter().map(|&v| p[v as usize].y.clone()).sum::<Rational>() / 3u32;
        assert!(!(cx > q("0.4") && cx < q("0.6") && cy > q("0.4") && cy < q("0.6")));
    }
}

#[test]
fn exact_mode_keeps_segment_points_on_their_segments() {
    let pts = vec![pt("0", "0"), pt("3", "0"), pt("1/3", "2"), pt("2", "1/7")];
    let segs = vec![(0, 1), (1, 2), (2, 0)];
    let bound = AngleBound::new(25.0).expect("bound");
    let opts = options(&bound, None, Steiner::Exact, 10_000, false);
    let r = ruppert(pts, &segs, &[], opts, |_, _| {}).expect("refine");
    check(&r, &segs, &bound, None);
    assert_eq!(r.below_bound, 0);
    // The vertex (2, 1/7) is inside; every subsegment end is exactly on an input segment.
    let p = &r.mesh.points;
    for &(u, v) in &r.segments {
        for w in [u, v] {
            assert!(segs.iter().any(|&(a, b)| orient_rational(
                &p[a as usize],
                &p[b as usize],
                &p[w as usize]
            ) == 0));
        }
    }
}

#[test]
fn a_small_input_angle_terminates_and_is_reported() {
    // A wedge of about 5.7° at the origin.
    let pts = vec![pt("0", "0"), pt("10", "0"), pt("10", "1")];
    let segs = vec![(0, 1), (1, 2), (2, 0)];
    let bound = AngleBound::new(30.0).expect("bound");
    let opts = options(&bound, None, Steiner::Rounded, 20_000, false);
    let r = ruppert(pts, &segs, &[], opts, |_, _| {}).expect("refine");
    check(&r, &segs, &bound, None);
    assert!(r.below_bound >= 1);
    assert!(
        r.below_bound_reasons.contains_key("small input angle") || r.budget_reached,
        "{:?}",
        r.below_bound_reasons
    );
}

/// Two segments from an apex at 14° inside a square, at 28° and 30°: the
/// concentric shells about the apex alone did not stop the cascade (no end
/// after 20 s), with seditious edges exempt (Shewchuk's rule) it ends in a
/// few dozen Steiner points and only the input's angle stays below.
#[test]
fn a_small_angle_between_free_segments_terminates() {
    let pts = ["0 0", "10 0", "10 10", "0 10", "5 5", "9 5", "9 6"]
        .iter()
        .map(|s| {
            let (x, y) = s.split_once(' ').expect("pair");
            pt(x, y)
        })
        .collect::<Vec<_>>();
    let segs = vec![(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (4, 6)];
    for degrees in [28.0, 30.0] {
        let bound = AngleBound::new(degrees).expect("bound");
        let opts = options(&bound, None, Steiner::Rounded, 20_000, false);
        let r = ruppert(pts.clone(), &segs, &[], opts, |_, _| {}).expect("refine");
        check(&r, &segs, &bound, None);
        assert!(
            !r.budget_reached && r.steiner_points < 500,
            "{} Steiner points",
            r.steiner_points
        );
        assert!(r.below_bound >= 1);
        assert_eq!(
            r.below_bound_reasons.keys().copied().collect::<Vec<&str>>(),
            vec!["small input angle"],
            "{degrees}°"
        );
    }
}

#[test]
fn the_budget_ends_the_run() {
    let (pts, segs, holes) = square_with_hole();
    let bound = AngleBound::new(30.0).expect("bound");
    let opts = options(&bound, Some(q("1/10000")), Steiner::Rounded, 50, false);
    let r = ruppert(pts, &segs, &holes, opts, |_, _| {}).expect("refine");
    assert!(r.budget_reached);
    assert_eq!(r.steiner_points, 50);
    check(&r, &segs, &bound, None);
}

#[test]
fn stability_aware_refinement_raises_radii_and_keeps_the_bounds() {
    use sadr::refine::stable::stable_refine;
    use sadr::stability::relocate::Method;
    let (pts, segs, holes) = square_with_hole();
    let bound = AngleBound::new(25.0).expect("bound");
    let area = q("1/200");
    let opts = options(&bound, Some(area.clone()), Steiner::Rounded, 100_000, false);
    let (r, rep) = stable_refine(pts, &segs, &holes, opts, Method::Lec, |_, _| {}).expect("refine");
    assert!(rep.moved > 0 && rep.moved <= rep.candidates);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    assert!(
        mean(&rep.rho_after) > mean(&rep.rho_before),
        "{} vs {}",
        mean(&rep.rho_after),
        mean(&rep.rho_before)
    );
    // Every moved point was certified: the mesh is still constrained Delaunay,
    // with the same triangles, every bound kept.
    r.triangulation
        .check_delaunay()
        .expect("still constrained Delaunay");
    check(&r, &segs, &bound, Some(&area));
    assert_eq!(r.below_bound, 0);
}

#[test]
fn chews_second_algorithm_meets_the_bounds() {
    let (pts, segs, holes) = square_with_hole();
    let bound = AngleBound::new(30.0).expect("bound");
    let area = q("1/1000");
    let opts = options(
        &bound,
        Some(area.clone()),
        Steiner::Rounded,
        1_000_000,
        true,
    );
    let r = ruppert(pts, &segs, &holes, opts, |_, _| {}).expect("refine");
    assert_eq!(r.below_bound, 0);
    assert!(!r.budget_reached);
    check(&r, &segs, &bound, Some(&area));
    r.triangulation
        .check_delaunay()
        .expect("constrained Delaunay after deletions");
    // Deleted points are no longer vertices and no triangle uses them.
    let used: std::collections::HashSet<u32> = r.mesh.triangles.iter().flatten().copied().collect();
    for v in used {
        assert!(
            r.triangulation.is_vertex(v),
            "triangle vertex {v} was deleted"
        );
    }
}
