//! The free interval of a node on the domain's boundary.
//!
//! A node P inside a straight piece of the boundary (its two boundary
//! edges P–a and P–b collinear, P between a and b) can only slide along
//! the piece: q(t) = P + t·d with d = b − a. The mesh keeps its
//! connectivity while, for every triangle (P, x, y) of P's star
//! (counter-clockwise, domain triangles only),
//!
//! - it stays positively oriented: orient(q, x, y) > 0;
//! - its edge x–y, where another domain triangle (y, x, w) lies across,
//!   stays locally Delaunay: incircle(q, x, y, w) < 0;
//! - its spoke P–x, where the triangle (x, P, z) lies across, stays
//!   locally Delaunay: incircle(q, x, y, z) < 0.
//!
//! Boundary edges are segments (constrained: no Delaunay condition). Each
//! left-hand side is a polynomial in t of degree at most 2 (the
//! determinants are affine in (q, |q|²)), found exactly from its values at
//! t = −1, 0, 1: f(t) = A t² + B t + C with C = f(0), A = (f(1) + f(−1))/2
//! − C, B = (f(1) − f(−1))/2. The free interval is the component of
//! {t : every f > 0} that holds 0; its ends are roots of these quadratics,
//! t = (−B ± √(B² − 4AC)) / 2A: one-root numbers, the exact ends of the
//! free interval. Which roots exist, and their signs, are decided exactly
//! from A, B, C (with C > 0: the roots' product C/A and sum −B/A tell);
//! only their values are enclosed, at 256 bits by the cancellation-free
//! formula q = −(B + sgn(B)√D)/2, roots q/A and C/q (each a handful of
//! correctly rounded operations, relative error below 2⁻²⁴⁸, covered by the
//! factor 1 ± 2⁻²⁴⁰). The stability radius is |d| · min(t₊, −t₋): the
//! distance from P to the nearer end.

use crate::exact::{Ef, Interval, Sign};
use crate::geom::predicates::{incircle_rational, orient_rational};
use crate::geom::Point;
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use rug::float::Round;
use rug::{Float, Rational};

const PREC: u32 = 256;

/// P's free interval on its boundary piece.
#[derive(Clone, Debug)]
pub struct Slide {
    /// The two boundary neighbours a, b (P slides along b − a).
    pub ends: (u32, u32),
    /// Enclosures of the interval's ends as parameters of P + t(b − a):
    /// t₋ ≤ 0 ≤ t₊.
    pub t_minus: Interval,
    pub t_plus: Interval,
    /// The stability radius: the distance to the nearer end.
    pub radius: Interval,
    /// P is on the interval's boundary (some condition already holds with
    /// equality): ρ = 0.
    pub on_boundary: bool,
}

/// A condition f(q(t)) > 0 as its exact quadratic [A, B, C].
fn quadratic(f: impl Fn(&Point) -> Rational, p: &Point, d: [&Rational; 2]) -> [Rational; 3] {
    let at = |s: i32| {
        Point::new(
            Rational::from(d[0] * s) + &p.x,
            Rational::from(d[1] * s) + &p.y,
        )
    };
    let (fm, f0, f1) = (f(&at(-1)), f(p), f(&at(1)));
    let a = (Rational::from(&f1 + &fm) / 2u32) - &f0;
    let b = Rational::from(&f1 - &fm) / 2u32;
    [a, b, f0]
}

fn float(x: &Rational) -> Float {
    Float::with_val(PREC, x)
}

/// Widens x by the relative factor 1 ± 2⁻²⁴⁰.
fn widened(x: Float) -> Interval {
    let e = Float::with_val(PREC, Float::i_exp(1, -240));
    let m = Float::with_val(PREC, x.abs_ref()) * &e;
    Interval {
        lo: Float::with_val(PREC, &x - &m),
        hi: Float::with_val(PREC, &x + &m),
    }
}

/// The nearest root above 0 and below 0 of A t² + B t + C (C > 0), as
/// enclosures; signs and existence decided exactly.
fn nearest_roots(q: &[Rational; 3]) -> (Option<Interval>, Option<Interval>) {
    let [a, b, c] = q;
    if *a == 0 {
        if *b == 0 {
            return (None, None);
        }
        let r = widened(float(&(-c.clone() / b)));
        return if *b < 0 {
            (Some(r), None)
        } else {
            (None, Some(r))
        };
    }
    let disc = Rational::from(b.square_ref()) - Rational::from(a * c) * 4u32;
    if disc < 0 {
        return (None, None);
    }
    let sqrt = float(&disc).sqrt();
    // qq = −(B + sgn(B)√D)/2, no cancellation; roots qq/A and C/qq.
    let qq = if *b >= 0 {
        -(float(b) + sqrt) / 2u32
    } else {
        (sqrt - float(b)) / 2u32
    };
    let r1 = widened(Float::with_val(PREC, &qq / &float(a)));
    let r2 = widened(Float::with_val(PREC, &float(c) / &qq));
    // The sign of qq is −sgn(B) (sgn(0) taken as +): r1 has sign −sgn(B)·sgn(A),
    // r2 sign sgn(C)·(−sgn(B)) = −sgn(B).
    let b_pos = *b >= 0;
    let r1_pos = b_pos != (*a > 0);
    let r2_pos = !b_pos;
    let mut pos: Option<Interval> = None;
    let mut neg: Option<Interval> = None;
    for (r, positive) in [(r1, r1_pos), (r2, r2_pos)] {
        let slot = if positive { &mut pos } else { &mut neg };
        *slot = Some(match slot.take() {
            None => r,
            Some(o) => {
                if positive {
                    min_interval(o, r)
                } else {
                    max_interval(o, r)
                }
            }
        });
    }
    (pos, neg)
}

/// An enclosure of the smaller of two enclosed values.
fn min_interval(x: Interval, y: Interval) -> Interval {
    Interval {
        lo: if x.lo < y.lo { x.lo } else { y.lo },
        hi: if x.hi < y.hi { x.hi } else { y.hi },
    }
}

fn max_interval(x: Interval, y: Interval) -> Interval {
    Interval {
        lo: if x.lo > y.lo { x.lo } else { y.lo },
        hi: if x.hi > y.hi { x.hi } else { y.hi },
    }
}

fn zero() -> Interval {
    Interval {
        lo: Float::with_val(PREC, 0),
        hi: Float::with_val(PREC, 0),
    }
}

/// The free interval of node `p` sliding along b − a (`ends` = (a, b)),
/// the points given by `pt`, its star as its counter-clockwise triangles
/// `star` (each starting at p), `across(u, v)` the apex of the triangle on
/// the left of u → v, if any.
pub fn slide(
    pt: impl Fn(u32) -> Point,
    p: u32,
    ends: (u32, u32),
    star: &[[u32; 3]],
    across: impl Fn(u32, u32) -> Option<u32>,
) -> Slide {
    let (a, b) = (pt(ends.0), pt(ends.1));
    let d = [Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y)];
    let dd = [&d[0], &d[1]];
    let pp = &pt(p);
    let mut conditions: Vec<[Rational; 3]> = Vec::new();
    for &[_, x, y] in star {
        let (px, py) = (&pt(x), &pt(y));
        conditions.push(quadratic(|q| orient_rational(q, px, py), pp, dd));
        if let Some(w) = across(y, x) {
            let pw = &pt(w);
            conditions.push(quadratic(|q| -incircle_rational(q, px, py, pw), pp, dd));
        }
        if let Some(z) = across(x, p) {
            let pz = &pt(z);
            conditions.push(quadratic(|q| -incircle_rational(q, px, py, pz), pp, dd));
        }
    }
    if conditions.iter().any(|c| c[2] <= 0) {
        return on_its_boundary(ends);
    }
    let len =
        float(&(Rational::from(d[0].square_ref()) + Rational::from(d[1].square_ref()))).sqrt();
    assemble(ends, conditions.iter().map(nearest_roots), widened(len))
}

/// The free interval from each condition's nearest roots above and below
/// 0 (enclosed) and |b − a| (enclosed), every condition holding at P.
fn assemble(
    ends: (u32, u32),
    roots: impl Iterator<Item = (Option<Interval>, Option<Interval>)>,
    len: Interval,
) -> Slide {
    let (mut plus, mut minus): (Option<Interval>, Option<Interval>) = (None, None);
    for (pos, neg) in roots {
        if let Some(r) = pos {
            plus = Some(match plus {
                None => r,
                Some(o) => min_interval(o, r),
            });
        }
        if let Some(r) = neg {
            minus = Some(match minus {
                None => r,
                Some(o) => max_interval(o, r),
            });
        }
    }
    // The orientation conditions of the two triangles at P's boundary
    // edges bound the interval on both sides (P stays between a and b).
    let plus = plus.unwrap_or_else(zero);
    let minus = minus.unwrap_or_else(zero);
    let neg_minus = Interval {
        lo: Float::with_val(PREC, -&minus.hi),
        hi: Float::with_val(PREC, -&minus.lo),
    };
    let nearer = min_interval(plus.clone(), neg_minus);
    let radius = Interval {
        lo: Float::with_val_round(PREC, &nearer.lo * &len.lo, Round::Down).0,
        hi: Float::with_val_round(PREC, &nearer.hi * &len.hi, Round::Up).0,
    };
    Slide {
        ends,
        t_minus: minus,
        t_plus: plus,
        radius,
        on_boundary: false,
    }
}

/// The conditions' quadratics in running-error arithmetic from the points'
/// enclosures,
/// from their coefficients in closed form (coordinates relative to P, q
/// = t·d): an orientation (q, x, y) is u × w − t (u − w) × d with u = x −
/// P, w = y − P (A = 0 exactly); an incircle (q, x, y, z) translated by z,
/// with m = P − z, X = x − z, Y = y − z and the cofactors M_x = X_y|Y|² −
/// |X|²Y_y, M_y = |X|²Y_x − X_x|Y|², M_l = X × Y of the first row, is
/// (m + t d)·M + |m + t d|² M_l: A = |d|² M_l, B = d·M + 2(m·d) M_l, C =
/// m·M + |m|² M_l (negated: the condition is −incircle > 0).
fn filtered_conditions(
    pt: impl Fn(u32) -> [Ef; 2],
    p: u32,
    ends: (u32, u32),
    star: &[[u32; 3]],
    across: impl Fn(u32, u32) -> Option<u32>,
) -> ([Ef; 2], Vec<([Ef; 3], Condition)>) {
    let ef = &pt;
    let sub = |a: [Ef; 2], b: [Ef; 2]| [a[0] - b[0], a[1] - b[1]];
    let cross = |a: [Ef; 2], b: [Ef; 2]| a[0] * b[1] - a[1] * b[0];
    let dot = |a: [Ef; 2], b: [Ef; 2]| a[0] * b[0] + a[1] * b[1];
    let (a, b, pp) = (ef(ends.0), ef(ends.1), ef(p));
    let d = sub(b, a);
    let dd = dot(d, d);
    let incircle = |x: u32, y: u32, z: u32| {
        let pz = ef(z);
        let (m, xx, yy) = (sub(pp, pz), sub(ef(x), pz), sub(ef(y), pz));
        let (lx, ly) = (dot(xx, xx), dot(yy, yy));
        let mm = [xx[1] * ly - lx * yy[1], lx * yy[0] - xx[0] * ly];
        let ml = cross(xx, yy);
        let md = dot(m, d);
        [
            -(dd * ml),
            -(dot(d, mm) + (md * ml).twice()),
            -(dot(m, mm) + dot(m, m) * ml),
        ]
    };
    let mut out = Vec::with_capacity(3 * star.len());
    for &[_, x, y] in star {
        let (u, w) = (sub(ef(x), pp), sub(ef(y), pp));
        let orient = [Ef::exact(0.0), -cross(sub(u, w), d), cross(u, w)];
        out.push((orient, Condition::Orient(x, y)));
        for z in [across(y, x), across(x, p)].into_iter().flatten() {
            out.push((incircle(x, y, z), Condition::Incircle(x, y, z)));
        }
    }
    (d, out)
}

/// The nearest roots above and below 0 of A t² + B t + C (C certainly
/// positive) from enclosed coefficients, when every sign they turn on
/// (A, unless it is exactly 0; B unless A < 0; the discriminant) is
/// certain; else `None`. The same case analysis as `nearest_roots`.
fn filtered_roots(q: &[Ef; 3]) -> Option<(Option<Interval>, Option<Interval>)> {
    let [a, b, c] = *q;
    let enclosed = |x: Ef| Interval::of_ef(x, PREC);
    if a.v == 0.0 && a.e == 0.0 {
        let r = || c.div(b).map(|x| enclosed(-x));
        return Some(match b.sign()? {
            Sign::Zero => (None, None),
            Sign::Negative => (Some(r()?), None),
            Sign::Positive => (None, Some(r()?)),
        });
    }
    let a_sign = a.sign()?;
    let disc = b.square() - (a * c).twice().twice();
    let Some(b_sign) = b.sign() else {
        // B undecided, so small against √D when A < 0 (then D > -4AC > 0
        // and the roots, of product C/A < 0, lie on both sides of 0):
        // (-B ∓ √D)/2A cancels nothing.
        if a_sign != Sign::Negative {
            return None;
        }
        let (root, two_a) = (disc.sqrt()?, a.twice());
        let pos = (-b - root).div(two_a)?;
        let neg = (root - b).div(two_a)?;
        return Some((Some(enclosed(pos)), Some(enclosed(neg))));
    };
    match disc.sign()? {
        Sign::Negative => return Some((None, None)),
        Sign::Zero => return None,
        Sign::Positive => {}
    }
    let (a_pos, b_pos) = (a_sign == Sign::Positive, b_sign != Sign::Negative);
    if a_sign == Sign::Zero || b_sign == Sign::Zero {
        return None;
    }
    let root = disc.sqrt()?;
    let half = Ef::exact(0.5);
    let qq = if b_pos {
        -((b + root) * half)
    } else {
        (root - b) * half
    };
    let r1 = enclosed(qq.div(a)?);
    let r2 = enclosed(c.div(qq)?);
    let (r1_pos, r2_pos) = (b_pos != a_pos, !b_pos);
    let (mut pos, mut neg): (Option<Interval>, Option<Interval>) = (None, None);
    for (r, positive) in [(r1, r1_pos), (r2, r2_pos)] {
        let slot = if positive { &mut pos } else { &mut neg };
        *slot = Some(match slot.take() {
            None => r,
            Some(o) if positive => min_interval(o, r),
            Some(o) => max_interval(o, r),
        });
    }
    Some((pos, neg))
}

/// `slide` in running-error arithmetic from enclosures of the points,
/// when every sign it turns on is certain; a condition's sign at P that
/// the filter leaves open comes from `exact_at_p` (zero or negative: P is
/// on the interval's boundary, ρ = 0). Else `None`, and the caller takes
/// the exact path. The ends' enclosures are as wide as the filter's
/// bounds (10⁻¹² to 10⁻¹⁰ relative on refined meshes), not 2⁻²⁴⁰: for a
/// test, not for printing.
pub fn slide_filtered(
    pt: impl Fn(u32) -> [Ef; 2],
    p: u32,
    ends: (u32, u32),
    star: &[[u32; 3]],
    across: impl Fn(u32, u32) -> Option<u32>,
    exact_at_p: impl Fn(Condition) -> Sign,
) -> Option<Slide> {
    let (d, conditions) = filtered_conditions(pt, p, ends, star, across);
    let mut roots = Vec::with_capacity(conditions.len());
    for (c, cond) in &conditions {
        let sign = c[2].sign().unwrap_or_else(|| exact_at_p(*cond));
        match sign {
            Sign::Positive if c[2].sign().is_some() => roots.push(filtered_roots(c)?),
            // Certainly positive but too close to 0 for the filter's roots.
            Sign::Positive => return None,
            _ => return Some(on_its_boundary(ends)),
        }
    }
    let len = (d[0].square() + d[1].square()).sqrt()?;
    Some(assemble(
        ends,
        roots.into_iter(),
        Interval::of_ef(len, PREC),
    ))
}

/// A condition of the free interval, by the points its predicate reads
/// with q: orient(q, x, y) > 0, or incircle(q, x, y, z) < 0.
#[derive(Clone, Copy, Debug)]
pub enum Condition {
    Orient(u32, u32),
    Incircle(u32, u32, u32),
}

/// P on its interval's boundary: ρ = 0.
fn on_its_boundary(ends: (u32, u32)) -> Slide {
    Slide {
        ends,
        t_minus: zero(),
        t_plus: zero(),
        radius: zero(),
        on_boundary: true,
    }
}

impl Slide {
    /// A short rational parameter strictly inside the free interval, near
    /// its middle: the f64 midpoint of the enclosures' inner ends, kept only
    /// when it lies strictly between them (then t₋ < t < t₊ exactly, as the
    /// enclosures hold the true ends); `None` when the interval is empty or
    /// too narrow for that, or the midpoint is 0 (P is there already).
    pub fn middle(&self) -> Option<Rational> {
        if self.on_boundary {
            return None;
        }
        let (lo, hi) = (&self.t_minus.hi, &self.t_plus.lo);
        if lo >= hi {
            return None;
        }
        let m = Float::with_val(PREC, lo + hi) / 2u32;
        let m = m.to_f64();
        let mf = Float::with_val(PREC, m);
        (m != 0.0 && mf > *lo && mf < *hi)
            .then(|| Rational::from_f64(m))
            .flatten()
    }
}

/// A vertex inside a straight piece of the segments: its two segment
/// neighbours (a, b), collinear with it (exact), so that it can slide
/// along b − a; `None` for a corner or a vertex on no segment.
pub fn segment_ends(t: &Triangulation, v: u32) -> Option<(u32, u32)> {
    let on: Vec<u32> = t
        .neighbours(v)
        .into_iter()
        .filter(|&w| w != GHOST && t.is_constrained_pair(v, w))
        .collect();
    let &[a, b] = &on[..] else { return None };
    (t.points().orient(a, v, b) == Sign::Zero).then_some((a, b))
}

/// v's star as counter-clockwise triangles starting at v, over the
/// domain's triangles (`domain_only`) or every real one.
fn star_of(t: &Triangulation, v: u32, domain_only: bool) -> Vec<[u32; 3]> {
    t.faces_around(v)
        .into_iter()
        .filter(|&f| !domain_only || t.in_domain(f))
        .map(|f| {
            let [a, b, c] = t.face_vertices(f);
            if a == v {
                [a, b, c]
            } else if b == v {
                [b, c, a]
            } else {
                [c, a, b]
            }
        })
        .collect()
}

/// The apex of the triangle on the left of u → w, when it is real and (with
/// `domain_only`) in the domain.
fn apex_across(t: &Triangulation, u: u32, w: u32, domain_only: bool) -> Option<u32> {
    let e = t.half_edge(u, w)?;
    let f = crate::mesh::dcel::face(e);
    let x = t.apex(u, w)?;
    (x != GHOST && (!domain_only || t.in_domain(f))).then_some(x)
}

/// v's free interval along b − a (`ends` from [`segment_ends`]) in the
/// triangulation: over the domain's triangles around v (`domain_only`: the
/// mesh's own connectivity), or over every real triangle around it (the
/// whole triangulation stays valid).
pub fn slide_in(t: &Triangulation, v: u32, ends: (u32, u32), domain_only: bool) -> Slide {
    let star = star_of(t, v, domain_only);
    let across = |u: u32, w: u32| apex_across(t, u, w, domain_only);
    slide(|u| t.points().point(u), v, ends, &star, across)
}

/// `slide_in` by the filter first (`slide_filtered` on the points' f64
/// enclosures), the exact path when it cannot decide.
pub fn slide_in_filtered(t: &Triangulation, v: u32, ends: (u32, u32), domain_only: bool) -> Slide {
    let star = star_of(t, v, domain_only);
    let across = |u: u32, w: u32| apex_across(t, u, w, domain_only);
    let pts = t.points();
    // The sign of a condition at q = P is a predicate on the points.
    let exact = |c: Condition| match c {
        Condition::Orient(x, y) => pts.orient(v, x, y),
        Condition::Incircle(x, y, z) => pts.incircle(v, x, y, z).negate(),
    };
    slide_filtered(|u| pts.ef(u), v, ends, &star, across, exact)
        .unwrap_or_else(|| slide(|u| pts.point(u), v, ends, &star, across))
}

/// A node of a mesh on its segments: inside a straight piece (its free
/// interval along it), or a corner (it cannot move: ρ = 0).
pub enum OnSegment {
    Piece((u32, u32), Box<Slide>),
    Corner,
}

/// Whether v lies on a segment of the mesh, and how it may move there;
/// `None` for a node on no segment.
pub fn on_segment(t: &Triangulation, v: u32) -> Option<OnSegment> {
    let nb = t.neighbours(v);
    if !nb
        .iter()
        .any(|&w| w != crate::mesh::dcel::GHOST && t.is_constrained_pair(v, w))
    {
        return None;
    }
    Some(match segment_ends(t, v) {
        Some(ends) => OnSegment::Piece(ends, Box::new(slide_in(t, v, ends, true))),
        None => OnSegment::Corner,
    })
}
