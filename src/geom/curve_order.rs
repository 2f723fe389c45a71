//! Exact order on the constraint curves: points along a circle or a line,
//! directions around a vertex, and rational sample points strictly inside
//! an arc. Everything is decided with one-root arithmetic.
//!
//! - Along a circle with centre c: the angle of z - c in [0, 2π). The upper
//!   half (y > cy, or y = cy and x > cx) comes first, ordered by decreasing
//!   x; the lower half by increasing x. Only comparisons of one coordinate
//!   at a time are needed (two radicals at most).
//! - Along a line: the projection z·d on the direction of travel d.
//! - Directions at one vertex share its radicand, so angles compare by
//!   half-plane and the sign of a cross product (one radical).

use super::gcircle::GCircle;
use super::Point;
use crate::exact::oneroot::{OneRoot, RootPoint};
use crate::exact::Sign;
use rug::{Float, Rational};
use std::cmp::Ordering;

/// Angle order of points on the circle with centre `c` (both on it).
pub fn circle_cmp(c: &Point, p: &RootPoint, q: &RootPoint) -> Ordering {
    let upper = |z: &RootPoint| match z.y.cmp_rational(&c.y) {
        Ordering::Greater => true,
        Ordering::Less => false,
        Ordering::Equal => z.x.cmp_rational(&c.x) == Ordering::Greater,
    };
    match (upper(p), upper(q)) {
        (true, false) => Ordering::Less,
        (false, true) => Ordering::Greater,
        (true, true) => q.x.cmp_exact(&p.x),
        (false, false) => p.x.cmp_exact(&q.x),
    }
}

/// The direction of travel along a line constraint (g > 0 on the left).
pub fn line_direction(g: &GCircle) -> [Rational; 2] {
    [Rational::from(g.by.clone()), Rational::from(-g.bx.clone())]
}

/// Position along a line: z · d.
pub fn line_key(g: &GCircle, z: &RootPoint) -> OneRoot {
    let [dx, dy] = line_direction(g);
    z.x.scale(&dx).add(&z.y.scale(&dy))
}

/// Order of two points along a curve in the direction of travel (feasible
/// side on the left): counter-clockwise on a disc's circle, clockwise on a
/// complement's, along d on a line. On a circle the order is the cyclic
/// order cut at angle 0.
pub fn travel_cmp(g: &GCircle, p: &RootPoint, q: &RootPoint) -> Ordering {
    match g.center() {
        Some(c) => {
            let o = circle_cmp(&c, p, q);
            if g.a > 0 {
                o.reverse()
            } else {
                o
            }
        }
        None => line_key(g, p).cmp_exact(&line_key(g, q)),
    }
}

/// Whether z lies strictly inside the piece of curve g travelled from `u`
/// to `w` (`None` = infinity on a line; on a circle u = w = None is the
/// whole circle, and u = w a vertex is the circle minus that point).
pub fn strictly_between(
    g: &GCircle,
    u: Option<&RootPoint>,
    z: &RootPoint,
    w: Option<&RootPoint>,
) -> bool {
    if g.is_line() {
        let after_u = u.is_none_or(|u| travel_cmp(g, u, z) == Ordering::Less);
        let before_w = w.is_none_or(|w| travel_cmp(g, z, w) == Ordering::Less);
        return after_u && before_w;
    }
    match (u, w) {
        (Some(u), Some(w)) => {
            let uw = travel_cmp(g, u, w);
            let uz = travel_cmp(g, u, z);
            let zw = travel_cmp(g, z, w);
            match uw {
                Ordering::Less => uz == Ordering::Less && zw == Ordering::Less,
                Ordering::Greater => uz == Ordering::Less || zw == Ordering::Less,
                Ordering::Equal => uz != Ordering::Equal,
            }
        }
        _ => true,
    }
}

/// Half-plane and cross-product order of directions (angle in [0, 2π));
/// both vectors must share a radicand.
pub fn direction_cmp(a: &[OneRoot; 2], b: &[OneRoot; 2]) -> Ordering {
    let upper = |v: &[OneRoot; 2]| match v[1].sign() {
        Sign::Positive => true,
        Sign::Negative => false,
        Sign::Zero => v[0].sign() == Sign::Positive,
    };
    match (upper(a), upper(b)) {
        (true, false) => Ordering::Less,
        (false, true) => Ordering::Greater,
        _ => {
            let cross = a[0].mul(&b[1]).sub(&a[1].mul(&b[0]));
            match cross.sign() {
                Sign::Positive => Ordering::Less,
                Sign::Negative => Ordering::Greater,
                Sign::Zero => Ordering::Equal,
            }
        }
    }
}

/// Signed curvature of travel along g, as (sign, squared radius): +1/r on
/// a disc's circle (counter-clockwise), -1/r on a complement's, 0 on a line.
pub fn travel_curvature(g: &GCircle) -> (i32, Option<Rational>) {
    match g.a.cmp0() {
        Ordering::Less => (1, g.radius2()),
        Ordering::Greater => (-1, g.radius2()),
        Ordering::Equal => (0, None),
    }
}

/// Compares curvatures s1/r1 and s2/r2.
pub fn curvature_cmp(k1: &(i32, Option<Rational>), k2: &(i32, Option<Rational>)) -> Ordering {
    match k1.0.cmp(&k2.0) {
        Ordering::Equal => match (k1.0, &k1.1, &k2.1) {
            // 1/r1 < 1/r2 iff r1² > r2²; negated for negative curvature.
            (1, Some(a), Some(b)) => b.cmp(a),
            (-1, Some(a), Some(b)) => a.cmp(b),
            _ => Ordering::Equal,
        },
        o => o,
    }
}

pub fn cross_rat_vec(v: &[OneRoot; 2], m: &[Rational; 2]) -> Sign {
    // v × m = vx my - vy mx
    v[0].scale(&m[1]).sub(&v[1].scale(&m[0])).sign()
}

fn to_rational(f: &Float) -> Rational {
    f.to_rational().unwrap_or_default()
}

/// A rational direction strictly inside the wedge from `s` to `e`
/// (counter-clockwise, opening less than 2π... and at most π here): the
/// bisector of the unit vectors, computed at growing precision until an
/// exact check confirms it.
fn direction_between(s: &[OneRoot; 2], e: &[OneRoot; 2]) -> Option<[Rational; 2]> {
    // First in plain f64 (most arcs are wide), then at growing precision.
    let unit64 = |v: &[OneRoot; 2]| {
        let (x, y) = (v[0].to_f64_fast(), v[1].to_f64_fast());
        let n = x.hypot(y);
        [x / n, y / n]
    };
    let (us, ue) = (unit64(s), unit64(e));
    let (mx, my) = (us[0] + ue[0], us[1] + ue[1]);
    if mx.is_finite() && my.is_finite() && (mx != 0.0 || my != 0.0) {
        if let (Some(x), Some(y)) = (Rational::from_f64(mx), Rational::from_f64(my)) {
            let m = [x, y];
            if cross_rat_vec(s, &m) == Sign::Positive && cross_rat_vec(e, &m) == Sign::Negative {
                return Some(m);
            }
        }
    }
    for prec in [128u32, 256, 512, 1024, 4096] {
        let unit = |v: &[OneRoot; 2]| {
            let x = crate::exact::Interval::of_oneroot(&v[0], prec).lo;
            let y = crate::exact::Interval::of_oneroot(&v[1], prec).lo;
            let n = Float::with_val(prec, x.clone().square() + y.clone().square()).sqrt();
            [x / &n, y / &n]
        };
        let (us, ue) = (unit(s), unit(e));
        let mx = Float::with_val(prec, &us[0] + &ue[0]);
        let my = Float::with_val(prec, &us[1] + &ue[1]);
        // A wedge of exactly π (s = -e): the bisector is s turned left.
        let m = if mx.is_zero() && my.is_zero() {
            [to_rational(&-us[1].clone()), to_rational(&us[0])]
        } else {
            [to_rational(&mx), to_rational(&my)]
        };
        if cross_rat_vec(s, &m) == Sign::Positive && cross_rat_vec(e, &m) == Sign::Negative {
            return Some(m);
        }
    }
    None
}

/// A rational point strictly inside the piece of g from u to w (in the
/// direction of travel); `anchor` is a rational point on g.
///
/// On a circle the chord direction from the anchor p0 to a point z turns
/// monotonically through π as z goes once around (inscribed angles), so a
/// rational direction strictly between the chord directions to the ends
/// gives, as the second intersection of that chord with the circle, a
/// rational point strictly between them. The chord direction at p0 itself
/// is the tangent.
pub fn sample_point(
    g: &GCircle,
    anchor: &Point,
    u: Option<&RootPoint>,
    w: Option<&RootPoint>,
) -> Option<Point> {
    if g.is_line() {
        return sample_on_line(g, anchor, u, w);
    }
    let p0 = RootPoint::rational(anchor.x.clone(), anchor.y.clone());
    // Counter-clockwise arc (s, e).
    let (s, e) = if g.a < 0 { (u, w) } else { (w, u) };
    let (s, e) = match (s, e) {
        (Some(s), Some(e)) => (s, e),
        _ => return Some(anchor.clone()),
    };
    let ccw = |x: &RootPoint, y: &RootPoint| {
        let c = g.center().expect("circle");
        circle_cmp(&c, x, y)
    };
    // Is the anchor itself strictly inside the ccw arc (s, e)?
    let inside = match ccw(s, e) {
        Ordering::Less => ccw(s, &p0) == Ordering::Less && ccw(&p0, e) == Ordering::Less,
        Ordering::Greater => ccw(s, &p0) == Ordering::Less || ccw(&p0, e) == Ordering::Less,
        Ordering::Equal => !p0.same(s),
    };
    if inside {
        return Some(anchor.clone());
    }
    let c = g.center()?;
    // Tangent at p0 for counter-clockwise travel: the radius turned left.
    let tangent = [
        OneRoot::rational(Rational::from(&c.y - &anchor.y)),
        OneRoot::rational(Rational::from(&anchor.x - &c.x)),
    ];
    let ds = if s.same(&p0) {
        tangent.clone()
    } else {
        s.minus(anchor)
    };
    let de = if e.same(&p0) {
        [tangent[0].neg(), tangent[1].neg()]
    } else {
        e.minus(anchor)
    };
    let m = direction_between(&ds, &de)?;
    // g(p0 + λm) = a|m|²λ² + (2a p0·m + b·m)λ, the non-zero root.
    let m2 = Rational::from(m[0].square_ref()) + Rational::from(m[1].square_ref());
    let pm = Rational::from(&anchor.x * &m[0]) + Rational::from(&anchor.y * &m[1]);
    let bm = Rational::from(&m[0] * &g.bx) + Rational::from(&m[1] * &g.by);
    let lambda = -(pm * Rational::from(&g.a * 2u32) + bm) / (m2 * &g.a);
    Some(Point::new(
        Rational::from(&m[0] * &lambda) + &anchor.x,
        Rational::from(&m[1] * &lambda) + &anchor.y,
    ))
}

fn sample_on_line(
    g: &GCircle,
    anchor: &Point,
    u: Option<&RootPoint>,
    w: Option<&RootPoint>,
) -> Option<Point> {
    let [dx, dy] = line_direction(g);
    let d2 = Rational::from(dx.square_ref()) + Rational::from(dy.square_ref());
    // Parameter t of z = anchor + t d: t = (z - anchor)·d / |d|².
    let param = |z: &RootPoint| {
        let [vx, vy] = z.minus(anchor);
        vx.scale(&dx).add(&vy.scale(&dy)).scale(&(1 / d2.clone()))
    };
    let (tu, tw) = (u.map(param), w.map(param));
    let t = match (&tu, &tw) {
        (None, None) => Rational::new(),
        (Some(a), None) => Rational::from(a.to_f64().ceil() as i64) + 1u32,
        (None, Some(b)) => Rational::from(b.to_f64().floor() as i64) - 1u32,
        (Some(a), Some(b)) => midpoint_between(a, b)?,
    };
    let ok = tu
        .as_ref()
        .is_none_or(|a| a.cmp_rational(&t) == Ordering::Less)
        && tw
            .as_ref()
            .is_none_or(|b| b.cmp_rational(&t) == Ordering::Greater);
    if !ok {
        return None;
    }
    Some(Point::new(
        Rational::from(&dx * &t) + &anchor.x,
        Rational::from(&dy * &t) + &anchor.y,
    ))
}

/// A rational strictly between two one-root numbers a < b.
fn midpoint_between(a: &OneRoot, b: &OneRoot) -> Option<Rational> {
    for prec in [64u32, 256, 1024, 4096] {
        let x = crate::exact::Interval::of_oneroot(a, prec).hi;
        let y = crate::exact::Interval::of_oneroot(b, prec).lo;
        let m = to_rational(&Float::with_val(prec, &x + &y)) / 2u32;
        if a.cmp_rational(&m) == Ordering::Less && b.cmp_rational(&m) == Ordering::Greater {
            return Some(m);
        }
    }
    None
}
