//! Exact constructions (new points and numbers from input points).

use super::Point;
use rug::Rational;

/// The circumcentre of the triangle (a, b, c) and its squared radius,
/// exactly. With u = b - a, v = c - a and D = 2 (u × v):
/// centre = a + ( v_y|u|² - u_y|v|², u_x|v|² - v_x|u|² ) / D,
/// which is equidistant from 0, u and v (solve |p|² = |p - u|² = |p - v|²).
/// Returns `None` for collinear points (D = 0).
pub fn circumcircle(a: &Point, b: &Point, c: &Point) -> Option<(Point, Rational)> {
    let (ux, uy) = (Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y));
    let (vx, vy) = (Rational::from(&c.x - &a.x), Rational::from(&c.y - &a.y));
    let d = Rational::from(&ux * &vy) - Rational::from(&uy * &vx);
    if d == 0 {
        return None;
    }
    let d = d * 2u32;
    let u2 = Rational::from(ux.square_ref()) + Rational::from(uy.square_ref());
    let v2 = Rational::from(vx.square_ref()) + Rational::from(vy.square_ref());
    let px = (Rational::from(&vy * &u2) - Rational::from(&uy * &v2)) / &d;
    let py = (Rational::from(&ux * &v2) - Rational::from(&vx * &u2)) / &d;
    let r2 = Rational::from(px.square_ref()) + Rational::from(py.square_ref());
    Some((Point::new(px + &a.x, py + &a.y), r2))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64) -> Point {
        Point::new(Rational::from(x), Rational::from(y))
    }

    #[test]
    fn right_triangle() {
        let (c, r2) = circumcircle(&p(0, 0), &p(2, 0), &p(0, 2)).unwrap();
        assert_eq!(c, p(1, 1));
        assert_eq!(r2, 2);
        assert!(circumcircle(&p(0, 0), &p(1, 1), &p(2, 2)).is_none());
    }

    #[test]
    fn rational_centre() {
        let (c, r2) = circumcircle(&p(0, 0), &p(3, 0), &p(1, 1)).unwrap();
        assert_eq!(
            c,
            Point::new(Rational::from((3, 2)), Rational::from((-1, 2)))
        );
        assert_eq!(r2, Rational::from((5, 2)));
    }
}
