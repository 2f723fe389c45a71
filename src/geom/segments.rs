//! Proper crossings of input segments, computed exactly, so that a planar
//! straight-line graph with intersecting segments can be meshed on request
//! (each crossing becomes a vertex; the constrained triangulation then
//! splits both segments there, since the vertex lies exactly on both).
//!
//! Segments a–b and c–d cross properly when c and d are strictly on
//! opposite sides of a–b and a and b strictly on opposite sides of c–d;
//! the crossing is a + t(b - a) with t = o(c, d, a) / (o(c, d, a) -
//! o(c, d, b)) (o the orientation determinant), a rational. Contacts at
//! endpoints and collinear overlaps need no new vertex. O(m²) pairs: meant
//! for input graphs, not meshes.

use super::predicates::orient_rational;
use super::Point;
use rug::Rational;

/// The distinct proper crossing points of the segments (over `points`),
/// in a deterministic order, none equal to an input point.
pub fn crossing_points(points: &[Point], segments: &[(u32, u32)]) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::new();
    for (i, &(a, b)) in segments.iter().enumerate() {
        for &(c, d) in &segments[i + 1..] {
            let (pa, pb, pc, pd) = (
                &points[a as usize],
                &points[b as usize],
                &points[c as usize],
                &points[d as usize],
            );
            let (o1, o2) = (orient_rational(pa, pb, pc), orient_rational(pa, pb, pd));
            let (o3, o4) = (orient_rational(pc, pd, pa), orient_rational(pc, pd, pb));
            let opposite = |x: &Rational, y: &Rational| (*x > 0 && *y < 0) || (*x < 0 && *y > 0);
            if !(opposite(&o1, &o2) && opposite(&o3, &o4)) {
                continue;
            }
            let t: Rational = &o3 / Rational::from(&o3 - &o4);
            let p = Point::new(
                Rational::from(&pb.x - &pa.x) * &t + &pa.x,
                Rational::from(&pb.y - &pa.y) * &t + &pa.y,
            );
            if !out.contains(&p) && !points.contains(&p) {
                out.push(p);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64) -> Point {
        Point::new(Rational::from(x), Rational::from(y))
    }

    #[test]
    fn crossings_are_exact_and_distinct() {
        // An X, a segment through its centre too, and a touching T.
        let pts = vec![
            p(0, 0),
            p(2, 2),
            p(0, 2),
            p(2, 0),
            p(1, -1),
            p(1, 3),
            p(3, 0),
            p(3, 2),
        ];
        let segs = vec![(0, 1), (2, 3), (4, 5), (6, 7), (3, 6)];
        let c = crossing_points(&pts, &segs);
        assert_eq!(c, vec![p(1, 1)]);
        // Two segments crossing at a non-dyadic point.
        let pts = vec![p(0, 0), p(3, 1), p(1, 0), p(0, 1)];
        let c = crossing_points(&pts, &[(0, 1), (2, 3)]);
        assert_eq!(
            c,
            vec![Point::new(Rational::from((3, 4)), Rational::from((1, 4)))]
        );
    }
}
