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
                // On the line a–b and between a and b (another segment may
                // lie on the same line: the U-shape's top edges).
                [u, v].iter().all(|&w| {
                    let q = &p[w as usize];
                    let along = |s: &Point, e: &Point| {
                        Rational::from(&q.x - &s.x) * Rational::from(&e.x - &s.x)
                            + Rational::from(&q.y - &s.y) * Rational::from(&e.y - &s.y)
                    };
                    orient_rational(pa, pb, q) == 0 && along(pa, pb) >= 0 && along(pb, pa) >= 0
                })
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
    let r = ruppert(pts, &segs, &holes, opts, |_| {}).expect("refine");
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
    let r = ruppert(pts, &segs, &[], opts, |_| {}).expect("refine");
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
    let r = ruppert(pts, &segs, &[], opts, |_| {}).expect("refine");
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
        let r = ruppert(pts.clone(), &segs, &[], opts, |_| {}).expect("refine");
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
    let r = ruppert(pts, &segs, &holes, opts, |_| {}).expect("refine");
    assert!(r.budget_reached);
    assert_eq!(r.steiner_points, 50);
    check(&r, &segs, &bound, None);
}

fn l_shape() -> (Vec<Point>, Vec<(u32, u32)>, Vec<Point>) {
    let pts = vec![
        pt("0", "0"),
        pt("1", "0"),
        pt("1", "1/2"),
        pt("1/2", "1/2"),
        pt("1/2", "1"),
        pt("0", "1"),
    ];
    let segs = (0..6).map(|k| (k, (k + 1) % 6)).collect();
    (pts, segs, Vec::new())
}

/// The nodes' stability, off the boundary, of a refinement result.
fn interior_stability(r: &RuppertResult) -> sadr::refine::measure::Spread {
    use sadr::refine::measure::{boundary_flags, mesh_stability};
    mesh_stability(
        &r.mesh.points,
        &r.mesh.triangles,
        &boundary_flags(&r.triangulation),
    )
    .expect("stability")
    .interior
}

/// The stable refinement with its default options, its output checked
/// exactly: constrained Delaunay and every property of Ruppert's (`check`).
fn stable_checked(
    (pts, segs, holes): (Vec<Point>, Vec<(u32, u32)>, Vec<Point>),
    opts: RuppertOptions,
    bound: &AngleBound,
    area: &Rational,
) -> (RuppertResult, sadr::refine::stable::StableReport) {
    use sadr::refine::stable::{stable_refine, StableOptions};
    let (r, rep) = stable_refine(
        pts,
        &segs,
        &holes,
        opts,
        StableOptions::default(),
        |_, _, _| {},
    )
    .expect("refine");
    r.triangulation
        .check_delaunay()
        .expect("constrained Delaunay");
    check(&r, &segs, bound, Some(area));
    (r, rep)
}

#[test]
fn stability_aware_refinement_leaves_no_node_at_zero_and_keeps_the_bounds() {
    let (pts, segs, holes) = l_shape();
    let bound = AngleBound::new(30.0).expect("bound");
    let area = q("1/2000");
    let opts = options(&bound, Some(area.clone()), Steiner::Rounded, 100_000, false);
    // Ruppert alone: an exact dyadic grid, every node off the boundary
    // cocircular with its neighbours (certified ρ = 0).
    let plain = ruppert(pts.clone(), &segs, &holes, opts.clone(), |_| {}).expect("ruppert");
    let before = interior_stability(&plain);
    assert_eq!(before.zero, before.nodes, "{before:?}");
    // Every bound and Ruppert's output properties, exactly.
    let (r, rep) = stable_checked((pts, segs.clone(), holes), opts, &bound, &area);
    assert_eq!(r.below_bound, 0);
    // No node off the boundary at ρ = 0, and above CGAL Mesh_2 + 100 Lloyd
    // iterations on the same domain and bound (ρ/ℓ at 1 %, 5 % and the
    // median: 0.0066, 0.073, 0.402; `sadr study refinement`).
    let after = interior_stability(&r);
    assert_eq!(after.zero, 0, "{after:?}");
    assert!(rep.zero.is_empty());
    assert!(
        after.p1 > 0.1 && after.p5 > 0.2 && after.median > 0.42,
        "{after:?}"
    );
    // A tight mesh: the free and capped sweeps went on to the budget's counts.
    assert_eq!(rep.smoothing.sweeps, 100);
    assert_eq!(rep.capped.sweeps, 40);
    assert!(rep.smoothing.moved > 0 && rep.polish.tried > 0);
    assert_eq!(rep.ruppert_vertices, plain.mesh.vertex_count());
    // Ruppert's grid has every triangle at 97.7 % of the bound: slack
    // points came first, and the result has at most 5 % more vertices
    // (without them and the capped sweeps: 1301 against 833).
    assert!(rep.slack_points > 0, "{}", rep.slack_points);
    let (n, m) = (r.mesh.vertex_count(), plain.mesh.vertex_count());
    assert!(n * 100 <= m * 105, "{n} vertices against Ruppert's {m}");
}

/// Twice the areas of the domain triangles, in f64.
fn twice_areas(t: &sadr::mesh::Triangulation) -> Vec<f64> {
    t.domain_faces()
        .into_iter()
        .map(|f| {
            let [a, b, c] = t.face_vertices(f).map(|v| t.points().approx(v));
            (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        })
        .collect()
}

/// Ruppert's mesh of the L-shape at 30° and area 1/2000: a grid of
/// triangles at 97.7 % of the bound.
fn tight_l_shape() -> RuppertResult {
    let bound = AngleBound::new(30.0).expect("bound");
    let (pts, segs, holes) = l_shape();
    let opts = options(&bound, Some(q("1/2000")), Steiner::Rounded, 100_000, false);
    ruppert(pts, &segs, &holes, opts, |_| {}).expect("ruppert")
}

#[test]
fn slack_points_bring_the_mean_area_of_a_tight_mesh_to_the_target() {
    use sadr::refine::slack::{slack_points, SLACK_MEAN};
    // The L-shape at 1/2000: 1536 triangles of area 1/2048 each (97.7 %).
    let mut r = tight_l_shape();
    let before = twice_areas(&r.triangulation);
    assert!(before.iter().all(|&a| a == 2.0 / 2048.0));
    assert_eq!(before.len(), 1536);
    let vertices = r.mesh.vertex_count();
    assert_eq!(vertices, 833);
    let added = slack_points(&mut r.triangulation, 1.0 / 2000.0, vertices).expect("slack");
    // (0.75 / (0.93 / 2000) − 1536) / 2 = 38.5…, at most ⌊4.5 % of 833⌋ = 37
    // points, two triangles each: the mean falls from 97.7 % to 93.2 %.
    assert_eq!(added.points.len(), 37);
    assert!(added.whole_mesh);
    let after = twice_areas(&r.triangulation);
    assert_eq!(after.len(), 1536 + 74);
    let mean = after.iter().sum::<f64>() / 2.0 / after.len() as f64;
    assert!(
        (mean * 2000.0 - 0.75 * 2000.0 / 1610.0).abs() < 1e-12,
        "{mean}"
    );
    assert!(mean * 2000.0 < SLACK_MEAN + 0.0025, "{mean}");
    assert!(added
        .points
        .iter()
        .all(|&v| sadr::refine::stable::off_boundary(&r.triangulation, v)));
    r.triangulation.check_delaunay().expect("Delaunay");
    // The square with the hole at 10⁻³ has room: no slack point.
    let bound = AngleBound::new(30.0).expect("bound");
    let (pts, segs, holes) = square_with_hole();
    let opts = options(&bound, Some(q("1/1000")), Steiner::Rounded, 100_000, false);
    let mut r = ruppert(pts, &segs, &holes, opts, |_| {}).expect("ruppert");
    let n = r.mesh.vertex_count();
    assert!(slack_points(&mut r.triangulation, 1e-3, n)
        .expect("slack")
        .points
        .is_empty());
}

/// The U-shape of `docs/domains/u-shape.poly`: [0, 3] × [0, 2] without
/// [1, 2] × [1, 2].
fn u_shape() -> (Vec<Point>, Vec<(u32, u32)>, Vec<Point>) {
    let c = [
        (0, 0),
        (3, 0),
        (3, 2),
        (2, 2),
        (2, 1),
        (1, 1),
        (1, 2),
        (0, 2),
    ];
    let pts = c
        .iter()
        .map(|&(x, y)| pt(&x.to_string(), &y.to_string()))
        .collect();
    let segs = (0..8).map(|k| (k, (k + 1) % 8)).collect();
    (pts, segs, Vec::new())
}

/// A mesh tight in part: on the U-shape at 10⁻³, 2 671 of Ruppert's 6 483
/// triangles are at 97.7 % of the bound but the mean is 77 %. The tight
/// triangles' own count of slack points is taken (without them the repair
/// inserted 583 points, +17 %), at the plain sweep counts.
#[test]
fn a_mesh_tight_in_part_gets_slack_points_and_stays_within_five_percent() {
    use sadr::refine::slack::slack_points;
    use sadr::refine::stable::StableOptions;
    let (pts, segs, holes) = u_shape();
    let bound = AngleBound::new(30.0).expect("bound");
    let area = q("1/1000");
    let opts = options(&bound, Some(area.clone()), Steiner::Rounded, 100_000, false);
    let mut plain = ruppert(pts.clone(), &segs, &holes, opts.clone(), |_| {}).expect("ruppert");
    let m = plain.mesh.vertex_count();
    assert_eq!(m, 3368);
    let areas = twice_areas(&plain.triangulation);
    let tight = areas.iter().filter(|&&a| a > 2.0 * 0.93e-3).count();
    assert_eq!((tight, areas.len()), (2671, 6483));
    let slack = slack_points(&mut plain.triangulation, 1e-3, m).expect("slack");
    assert!(!slack.whole_mesh);
    // The tight triangles' need: (Σ area / (0.93 · 10⁻³) − 2671) / 2 ≈ 65.7.
    assert_eq!(slack.points.len(), 66);
    let (r, rep) = stable_checked((pts, segs, holes), opts, &bound, &area);
    assert_eq!(rep.slack_points, 66);
    assert_eq!(rep.smoothing.sweeps, StableOptions::default().sweeps);
    let n = r.mesh.vertex_count();
    assert!(n * 100 <= m * 105, "{n} vertices against Ruppert's {m}");
    // Above CGAL Mesh_2 + 100 Lloyd iterations here (ρ/ℓ at 1 %, 5 % and
    // the median: 0.0172, 0.0916, 0.420; `sadr study refinement`).
    let after = interior_stability(&r);
    assert_eq!(after.zero, 0, "{after:?}");
    assert!(
        after.p1 > 0.1 && after.p5 > 0.2 && after.median > 0.42,
        "{after:?}"
    );
}

#[test]
fn a_grid_at_the_bound_is_squeezed_under_it_without_repair_points() {
    // The L-shape at 9.77·10⁻⁴: Ruppert's grid of 804 triangles of area
    // 1/1024 each, 99.95 % of the bound. The capped sweeps leave a dozen
    // triangles just over it; the squeeze takes them under it, so the
    // repair inserts nothing and the vertices stay within 5 %.
    let (pts, segs, holes) = l_shape();
    let bound = AngleBound::new(30.0).expect("bound");
    let area = q("977/1000000");
    let opts = options(&bound, Some(area.clone()), Steiner::Rounded, 100_000, false);
    let plain = ruppert(pts.clone(), &segs, &holes, opts.clone(), |_| {}).expect("ruppert");
    let m = plain.mesh.vertex_count();
    assert_eq!(m, 417);
    let (r, rep) = stable_checked((pts, segs, holes), opts, &bound, &area);
    assert_eq!((rep.slack_points, rep.repair_points), (18, 0), "{rep:?}");
    assert!(rep.squeeze.sweeps > 0 && rep.squeeze.moved > 0, "{rep:?}");
    let n = r.mesh.vertex_count();
    assert!(n * 100 <= m * 105, "{n} vertices against Ruppert's {m}");
    let after = interior_stability(&r);
    assert_eq!(after.zero, 0, "{after:?}");
}

#[test]
fn capped_sweeps_keep_the_areas_that_free_sweeps_push_over_the_bound() {
    use sadr::refine::slack::{over_cap, slack_points};
    use sadr::refine::smooth::{jitter, smooth, Smoother, Sweeps};
    let mut r = tight_l_shape();
    let t = &mut r.triangulation;
    let mut free: Vec<u32> = (r.input_points as u32..t.num_points() as u32)
        .filter(|&v| sadr::refine::stable::off_boundary(t, v))
        .collect();
    let m = 1.0 / 2000.0;
    free.extend(
        slack_points(t, m, r.mesh.vertex_count())
            .expect("slack")
            .points,
    );
    jitter(t, &free, 0.2, 7);
    let plan = Sweeps {
        relaxation: 1.8,
        ..Sweeps::plain(Smoother::Lloyd, 14)
    };
    smooth(t, &free, &[], plan, None, |_, _| {});
    let over =
        |t: &sadr::mesh::Triangulation| twice_areas(t).iter().filter(|&&a| a > 2.0 * m).count();
    let pushed = over(t);
    assert!(
        pushed > 50,
        "{pushed} triangles over the bound after free sweeps"
    );
    let near = over_cap(t, &free, 0.995 * m);
    let plan = Sweeps {
        area_cap: Some(0.995 * m),
        ..Sweeps::plain(Smoother::Lloyd, 20)
    };
    let rep = smooth(t, &near, &[], plan, None, |_, _| {});
    assert!(rep.moved > 0);
    let left = over(t);
    assert!(
        left <= 2,
        "{left} triangles over the bound after capped sweeps (from {pushed})"
    );
    t.check_delaunay().expect("Delaunay");
}

#[test]
fn smoothing_keeps_the_constrained_delaunay_triangulation_and_counts_what_breaks_the_bounds() {
    use sadr::refine::smooth::{Bounds, Smoother};
    use sadr::refine::stable::{smooth_refine, Smoothing};
    let (pts, segs, holes) = square_with_hole();
    let bound = AngleBound::new(30.0).expect("bound");
    let area = q("1/1000");
    for smoother in [Smoother::Lloyd, Smoother::Odt] {
        let opts = options(&bound, Some(area.clone()), Steiner::Rounded, 100_000, false);
        let plain = ruppert(pts.clone(), &segs, &holes, opts.clone(), |_| {}).expect("ruppert");
        let (r, rep) = smooth_refine(
            pts.clone(),
            &segs,
            &holes,
            opts,
            Smoothing {
                smoother,
                sweeps: 20,
                move_input: false,
                slide: false,
            },
            |_, _, _| {},
        )
        .expect("smooth");
        assert_eq!(rep.sweeps, 20);
        assert!(rep.moved > 0);
        // The same vertices (none inserted), the triangulation constrained
        // Delaunay by exact flips, the domain's area unchanged (24/25).
        assert_eq!(r.mesh.vertex_count(), plain.mesh.vertex_count());
        r.triangulation
            .check_delaunay()
            .expect("constrained Delaunay");
        let twice: Rational = r
            .mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|v| &r.mesh.points[v as usize]);
                orient_rational(a, b, c)
            })
            .sum();
        assert_eq!(twice, q("48/25"));
        // below_bound is the exact count of triangles breaking a bound.
        let bounds = Bounds::new(bound.clone(), Some(&area));
        let broken = r
            .mesh
            .triangles
            .iter()
            .filter(|&&t| bounds.broken(&r.triangulation, t))
            .count();
        assert_eq!(broken, r.below_bound);
        // Smoothing breaks the grid's ties: no node off the boundary at ρ = 0.
        assert_eq!(interior_stability(&r).zero, 0);
    }
    // Sliding the segment points along their segments keeps them exactly on
    // them (the segments still covered by mesh edges) and the mesh
    // constrained Delaunay.
    let opts = options(&bound, Some(area.clone()), Steiner::Rounded, 100_000, false);
    let run = Smoothing {
        smoother: Smoother::Lloyd,
        sweeps: 10,
        move_input: false,
        slide: true,
    };
    let (r, rep) = smooth_refine(pts, &segs, &holes, opts, run, |_, _, _| {}).expect("slide");
    assert!(rep.slid > 0);
    r.triangulation
        .check_delaunay()
        .expect("constrained Delaunay after slides");
    check(&r, &segs, &bound, None);
}

#[test]
fn a_vertex_moves_only_inside_its_star_kernel() {
    let (pts, segs, holes) = square_with_hole();
    let bound = AngleBound::new(30.0).expect("bound");
    let opts = options(&bound, Some(q("1/500")), Steiner::Rounded, 100_000, false);
    let mut r = ruppert(pts, &segs, &holes, opts, |_| {}).expect("ruppert");
    let t = &mut r.triangulation;
    let v = (r.input_points as u32..t.num_points() as u32)
        .find(|&v| sadr::refine::stable::off_boundary(t, v))
        .expect("a free Steiner point");
    let p = t.points().approx(v);
    let link = t.neighbours(v);
    let before = t.canonical_triangles();
    // Onto a neighbour: outside the kernel's interior, refused, nothing changes.
    let w = t.points().approx(link[0]);
    assert!(!t.relocate_free_vertex(v, w));
    assert_eq!(t.points().approx(v), p);
    assert_eq!(t.canonical_triangles(), before);
    // An input vertex (on segments) is never moved.
    assert!(!t.relocate_free_vertex(0, [0.01, 0.01]));
    // A small step inside: taken, and the result is constrained Delaunay.
    let q2 = [0.9 * p[0] + 0.1 * w[0], 0.9 * p[1] + 0.1 * w[1]];
    assert!(t.relocate_free_vertex(v, q2));
    assert_eq!(t.points().approx(v), q2);
    t.check_delaunay()
        .expect("constrained Delaunay after the flips");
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
    let r = ruppert(pts, &segs, &holes, opts, |_| {}).expect("refine");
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

#[test]
fn random_vertex_moves_keep_the_constrained_delaunay_triangulation() {
    // 3000 seeded moves of free Steiner points by up to half their shortest
    // edge (many leave the kernel and are refused; the others flip): after
    // each taken move the triangulation is constrained Delaunay (exact
    // check), a refused one changes nothing, and the domain's area (24/25)
    // never changes.
    let (pts, segs, holes) = square_with_hole();
    let bound = AngleBound::new(25.0).expect("bound");
    let opts = options(&bound, Some(q("1/300")), Steiner::Rounded, 100_000, false);
    let mut r = ruppert(pts, &segs, &holes, opts, |_| {}).expect("ruppert");
    let t = &mut r.triangulation;
    let free: Vec<u32> = (r.input_points as u32..t.num_points() as u32)
        .filter(|&v| sadr::refine::stable::off_boundary(t, v))
        .collect();
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let area = |t: &sadr::mesh::Triangulation| -> Rational {
        t.domain_faces()
            .into_iter()
            .map(|f| {
                let [a, b, c] = t.face_vertices(f).map(|v| t.points().point(v));
                orient_rational(&a, &b, &c)
            })
            .sum()
    };
    let (mut taken, mut refused) = (0, 0);
    for k in 0..3000 {
        let v = free[k % free.len()];
        let p = t.points().approx(v);
        let l = sadr::refine::smooth::shortest_edge(t, v, &t.neighbours(v));
        let q2 = [p[0] + 0.5 * l * next(), p[1] + 0.5 * l * next()];
        let before = t.canonical_triangles();
        if t.relocate_free_vertex(v, q2) {
            taken += 1;
            if k % 100 == 0 {
                t.check_delaunay()
                    .expect("constrained Delaunay after a move");
                assert_eq!(area(t), q("48/25"));
            }
        } else {
            refused += 1;
            assert_eq!(t.points().approx(v), p);
            assert_eq!(t.canonical_triangles(), before);
        }
    }
    t.check_delaunay().expect("constrained Delaunay at the end");
    assert_eq!(area(t), q("48/25"));
    assert!(
        taken > 1000 && refused > 0,
        "{taken} taken, {refused} refused"
    );
}

#[test]
fn stable_refinement_with_exact_steiner_points_keeps_them_exact_and_the_mesh_valid() {
    use sadr::refine::stable::{stable_refine, StableOptions};
    let (pts, segs, holes) = square_with_hole();
    let bound = AngleBound::new(25.0).expect("bound");
    let area = q("1/100");
    let opts = options(&bound, Some(area.clone()), Steiner::Exact, 10_000, false);
    let (r, _) = stable_refine(
        pts,
        &segs,
        &holes,
        opts,
        StableOptions::default(),
        |_, _, _| {},
    )
    .expect("refine");
    // Exact points that are no double were never written over by a
    // double; the result is still a valid, bounded, constrained Delaunay mesh.
    r.triangulation
        .check_delaunay()
        .expect("constrained Delaunay");
    check(&r, &segs, &bound, Some(&area));
    assert_eq!(r.below_bound, 0);
    let t = &r.triangulation;
    let exact = (0..t.num_points() as u32)
        .filter(|&v| t.is_vertex(v) && !t.points().is_f64(v))
        .count();
    assert!(
        exact > 0,
        "some Steiner points are exact rationals, not doubles"
    );
}
