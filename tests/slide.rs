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
