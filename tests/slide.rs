//! A boundary node's free interval along its segment (`stability::slide`),
//! against intervals worked out by hand.

mod common;

use common::q;
use sadr::geom::Point;
use sadr::stability::slide::slide;

fn pt(x: &str, y: &str) -> Point {
    Point::new(q(x), q(y))
}

/// P on the segment a = (-1, 0), b = (1, 0), under the apex c = (0, 1):
/// triangles (P, b, c) and (P, c, a). Sliding P to (x, 0) keeps both
/// oriented for -1 < x < 1, and the spoke P–c Delaunay until P reaches
/// the circle through a, b, c (the unit circle), at the same two points.
fn interval_for(px: &str) -> sadr::stability::slide::Slide {
    let points = [pt("-1", "0"), pt(px, "0"), pt("1", "0"), pt("0", "1")];
    let (a, p, b, c) = (0u32, 1u32, 2u32, 3u32);
    let star = [[p, b, c], [p, c, a]];
    let across = |u: u32, v: u32| match (u, v) {
        (3, 1) => Some(b), // c → P: the triangle (P, b, c)
        (1, 3) => Some(a), // P → c: the triangle (P, c, a)
        _ => None,
    };
    slide(|v| points[v as usize].clone(), p, (a, b), &star, across)
}

fn close(i: &sadr::exact::Interval, x: f64) -> bool {
    let (lo, hi) = (i.lo.to_f64(), i.hi.to_f64());
    lo <= x && x <= hi && hi - lo < 1e-60
}

#[test]
fn a_centred_node_slides_to_either_end_and_stays() {
    let s = interval_for("0");
    assert!(!s.on_boundary);
    // q = P + t(b - a) = (2t, 0): the interval is -1/2 < t < 1/2, ρ = 1.
    assert!(close(&s.t_minus, -0.5) && close(&s.t_plus, 0.5), "{s:?}");
    assert!(close(&s.radius, 1.0), "{s:?}");
    assert_eq!(s.middle(), None, "already in the middle");
}

#[test]
fn an_off_centre_node_is_sent_to_the_middle() {
    let s = interval_for("1/4");
    // (1/4 + 2t, 0) inside (-1, 1): -5/8 < t < 3/8, ρ = 2 · 3/8 = 3/4.
    assert!(
        close(&s.t_minus, -0.625) && close(&s.t_plus, 0.375),
        "{s:?}"
    );
    assert!(close(&s.radius, 0.75), "{s:?}");
    assert_eq!(s.middle(), Some(q("-1/8")));
}

#[test]
fn a_node_on_the_circle_cannot_slide() {
    // P at b's circle already: a degenerate star (P = (1, 0) coincides
    // with no vertex, but the triangle (P, b, c) is flat): ρ = 0.
    let points = [pt("-1", "0"), pt("1", "0"), pt("1", "0"), pt("0", "1")];
    let star = [[1u32, 2, 3], [1, 3, 0]];
    let s = slide(
        |v| points[v as usize].clone(),
        1,
        (0, 2),
        &star,
        |_, _| None,
    );
    assert!(s.on_boundary);
    assert_eq!(s.radius.hi.to_f64(), 0.0);
}

/// The filtered interval (`slide_in_filtered`) against the exact one
/// (`slide_in`) on every Steiner point inside a segment of a smoothed mesh
/// (the stable refinement of a disc-like octagon, whose boundary points
/// are not on axis-parallel lines): both enclose the same ends, so they
/// overlap, and the filter decides nearly all of them with enclosures
/// within 10⁻⁹ relative.
#[test]
fn the_filtered_interval_encloses_the_exact_one() {
    use sadr::prelude::*;
    use sadr::stability::slide::{segment_ends, slide_in, slide_in_filtered};
    let octagon = [
        ("3", "0"),
        ("7", "0"),
        ("10", "3"),
        ("10", "7"),
        ("7", "10"),
        ("3", "10"),
        ("0", "7"),
        ("0", "3"),
    ];
    let points = octagon
        .iter()
        .map(|(x, y)| Point::parse(x, y).expect("point"))
        .collect();
    let domain = Pslg::polygon(points);
    let r = Refinement::stable()
        .min_angle(30.0)
        .max_area(0.5)
        .run(&domain)
        .expect("refine");
    let t = &r.triangulation;
    let overlap =
        |a: &sadr::exact::Interval, b: &sadr::exact::Interval| a.lo <= b.hi && b.lo <= a.hi;
    let (mut nodes, mut filtered) = (0, 0);
    for v in 8..t.num_points() as u32 {
        let Some(ends) = t.is_vertex(v).then(|| segment_ends(t, v)).flatten() else {
            continue;
        };
        nodes += 1;
        let exact = slide_in(t, v, ends, false);
        let fast = slide_in_filtered(t, v, ends, false);
        assert_eq!(exact.on_boundary, fast.on_boundary, "node {v}");
        for (e, f) in [
            (&exact.t_minus, &fast.t_minus),
            (&exact.t_plus, &fast.t_plus),
            (&exact.radius, &fast.radius),
        ] {
            assert!(overlap(e, f), "node {v}: exact {e:?}, filtered {f:?}");
            let width = (f.hi.to_f64() - f.lo.to_f64()).abs();
            assert!(
                width <= 1e-9 * f.hi.to_f64().abs().max(1e-300),
                "node {v}: {f:?}"
            );
        }
        let w = fast.radius.hi.to_f64() - fast.radius.lo.to_f64();
        filtered += usize::from(w > 1e-40 * fast.radius.hi.to_f64());
    }
    assert!(nodes >= 20, "{nodes} boundary Steiner points");
    assert!(10 * filtered >= 9 * nodes, "{filtered} of {nodes} filtered");
}
