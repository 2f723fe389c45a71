//! Certified areas of curvilinear cycles by Green's theorem:
//! area = ½ ∮ (x dy - y dx). A segment from u to w contributes
//! ux wy - uy wx; an arc of the circle with centre c and radius r swept
//! through the signed angle Δ from u to w contributes
//! cx (wy - uy) - cy (wx - ux) + r² Δ (substitute x = cx + r cos θ,
//! y = cy + r sin θ and integrate). Only Δ is transcendental: it is
//! enclosed with MPFR's correctly rounded atan2 at the corners of the
//! (cross, dot) box, after the exact position of w relative to u and its
//! antipode has fixed the branch.

use super::curve_order::circle_cmp;
use super::region::{Curve, Piece, Vertex};
use super::Point;
use crate::exact::interval::PREC;
use crate::exact::oneroot::RootPoint;
use crate::exact::{Interval, OneRoot};
use rug::float::Round;
use rug::{Float, Rational};
use std::cmp::Ordering;

/// Signed area of a bounded cycle (positive counter-clockwise).
pub fn cycle_area(curves: &[Curve], vertices: &[Vertex], pieces: &[Piece]) -> Interval {
    // 64 bits give an enclosure far narrower than the f64 pair reported;
    // more only when the branch of an angle needs it.
    let mut prec = 64;
    loop {
        if let Some([a, _, _]) = integrate(curves, vertices, pieces, None, false, prec) {
            return a;
        }
        prec *= 4;
        if prec > 40_000 {
            // Unreachable for distinct vertices; stay certified but wide.
            return Interval::unbounded(PREC);
        }
    }
}

/// [`cycle_area`] tight to `bits` relative bits (`stability::precision`):
/// when the enclosure from the vertices' f64 boxes is wider, the area is
/// integrated again from their exact coordinates at bits + 32 bits (more
/// when an angle's branch needs it).
pub fn cycle_area_to(
    curves: &[Curve],
    vertices: &[Vertex],
    pieces: &[Piece],
    bits: u32,
) -> Interval {
    let quick = cycle_area(curves, vertices, pieces);
    if quick.is_tight(bits) {
        return quick;
    }
    let mut prec = (bits + 32).max(PREC);
    while prec <= 40_000 {
        if let Some([a, _, _]) = integrate(curves, vertices, pieces, None, true, prec) {
            if a.is_tight(bits) {
                return a;
            }
        }
        prec *= 2;
    }
    quick
}

/// Area and first moments [A, Mx, My] of a bounded cycle about `origin`
/// (Mx = ∬ (x - ox) dA, My = ∬ (y - oy) dA), at working precision `prec`;
/// `None` when the cycle is unbounded or `prec` cannot fix an angle's
/// branch. With `exact` the vertices' exact coordinates are used (else
/// their f64 enclosures, which limits the width however high `prec` is).
pub fn cycle_moments(
    curves: &[Curve],
    vertices: &[Vertex],
    pieces: &[Piece],
    origin: &Point,
    exact: bool,
    prec: u32,
) -> Option<[Interval; 3]> {
    integrate(curves, vertices, pieces, Some(origin), exact, prec)
}

fn iv(v: &OneRoot, prec: u32) -> Interval {
    Interval::of_oneroot(v, prec)
}

fn ivr(r: &Rational, prec: u32) -> Interval {
    Interval::of_rational(r, prec)
}

/// Coordinates of a vertex as intervals: from its f64 enclosure while its
/// exact value has not been computed (unless `exact`), else from the exact value.
fn coords(v: &Vertex, exact: bool, prec: u32) -> [Interval; 2] {
    if exact || v.is_materialised() {
        let p = v.point();
        [iv(&p.x, prec), iv(&p.y, prec)]
    } else {
        [
            Interval::of_ef(v.approx[0], prec),
            Interval::of_ef(v.approx[1], prec),
        ]
    }
}

/// Green's theorem piece by piece, in coordinates relative to the origin
/// o (zero without moments): A = ½∮(x dy - y dx), Mx = ½∮x² dy,
/// My = -½∮y² dx.
///
/// Segment u → w (x = u + t(w - u)): A = ½(ux wy - uy wx),
/// Mx = (wy - uy)(ux² + ux wx + wx²)/6, My = -(wx - ux)(uy² + uy wy + wy²)/6.
///
/// Arc of centre c, radius r, signed sweep Δ from u to w; X = x - cx,
/// Y = y - cy, so dX = -Y dθ, dY = X dθ and ∫X dθ = [Y], ∫Y dθ = -[X],
/// ∫X² dθ = (r²Δ + [XY])/2, ∫Y² dθ = (r²Δ - [XY])/2,
/// ∫X³ dθ = r²[Y] - [Y³]/3, ∫Y³ dθ = -r²[X] + [X³]/3 ([f] = f(w) - f(u)):
///   A  = ½(cx [Y] - cy [X] + r²Δ),
///   Mx = ½(cx² [Y] + cx (r²Δ + [XY]) + r²[Y] - [Y³]/3),
///   My = ½(-cy² [X] + cy (r²Δ - [XY]) - r²[X] + [X³]/3).
/// Only Δ is transcendental. A whole circle is Δ = ±2π with u = w.
fn integrate(
    curves: &[Curve],
    vertices: &[Vertex],
    pieces: &[Piece],
    origin: Option<&Point>,
    exact: bool,
    prec: u32,
) -> Option<[Interval; 3]> {
    let moments = origin.is_some();
    let zero = || ivr(&Rational::new(), prec);
    let (ox, oy) = match origin {
        Some(o) => (ivr(&o.x, prec), ivr(&o.y, prec)),
        None => (zero(), zero()),
    };
    let at = |v: usize| {
        let [x, y] = coords(&vertices[v], exact, prec);
        [x.sub(&ox), y.sub(&oy)]
    };
    let k = |n: i32, d: u32| ivr(&Rational::from((n, d)), prec);
    let (mut a, mut mx, mut my) = (zero(), zero(), zero());
    for pc in pieces {
        let g = &curves[pc.curve?].g;
        match g.center() {
            None => {
                let ([ux, uy], [wx, wy]) = (at(pc.from?), at(pc.to?));
                a = a.add(&ux.mul(&wy).sub(&uy.mul(&wx)).mul(&k(1, 2)));
                if moments {
                    let qx = ux.mul(&ux).add(&ux.mul(&wx)).add(&wx.mul(&wx));
                    let qy = uy.mul(&uy).add(&uy.mul(&wy)).add(&wy.mul(&wy));
                    mx = mx.add(&wy.sub(&uy).mul(&qx).mul(&k(1, 6)));
                    my = my.sub(&wx.sub(&ux).mul(&qy).mul(&k(1, 6)));
                }
            }
            Some(c) => {
                let r2 = ivr(&g.radius2()?, prec);
                let (cx, cy) = (ivr(&c.x, prec).sub(&ox), ivr(&c.y, prec).sub(&oy));
                let (delta, ends) = match (pc.from, pc.to) {
                    (Some(u), Some(w)) => {
                        let d = if g.a < 0 {
                            sweep(&c, vertices, u, w, exact, prec)?
                        } else {
                            sweep(&c, vertices, w, u, exact, prec)?.neg()
                        };
                        (d, Some((at(u), at(w))))
                    }
                    _ => {
                        let full = Interval::pi(prec).mul(&k(2, 1));
                        (if g.a < 0 { full } else { full.neg() }, None)
                    }
                };
                let r2d = r2.mul(&delta);
                // [X], [Y], [XY], [X³], [Y³]; all zero for a whole circle.
                let [dx, dy, dxy, dx3, dy3] = match ends {
                    Some(([ux, uy], [wx, wy])) => {
                        let (xu, yu, xw, yw) = (ux.sub(&cx), uy.sub(&cy), wx.sub(&cx), wy.sub(&cy));
                        let cube = |v: &Interval| v.mul(v).mul(v);
                        [
                            xw.sub(&xu),
                            yw.sub(&yu),
                            xw.mul(&yw).sub(&xu.mul(&yu)),
                            cube(&xw).sub(&cube(&xu)),
                            cube(&yw).sub(&cube(&yu)),
                        ]
                    }
                    None => [zero(), zero(), zero(), zero(), zero()],
                };
                a = a.add(&cx.mul(&dy).sub(&cy.mul(&dx)).add(&r2d).mul(&k(1, 2)));
                if moments {
                    let tx = cx
                        .mul(&cx)
                        .mul(&dy)
                        .add(&cx.mul(&r2d.add(&dxy)))
                        .add(&r2.mul(&dy))
                        .sub(&dy3.mul(&k(1, 3)));
                    let ty = cy
                        .mul(&cy)
                        .mul(&dx)
                        .neg()
                        .add(&cy.mul(&r2d.sub(&dxy)))
                        .sub(&r2.mul(&dx))
                        .add(&dx3.mul(&k(1, 3)));
                    mx = mx.add(&tx.mul(&k(1, 2)));
                    my = my.add(&ty.mul(&k(1, 2)));
                }
            }
        }
    }
    Some([a, mx, my])
}

/// The counter-clockwise angle from vertex s to vertex e about c: 2π for
/// the same vertex (vertices are distinct points), the branch from the
/// certified sign of the cross product when the enclosures decide it, else
/// from the exact points (`ccw_sweep`).
fn sweep(
    c: &Point,
    vertices: &[Vertex],
    s: usize,
    e: usize,
    exact: bool,
    prec: u32,
) -> Option<Interval> {
    let pi = Interval::pi(prec);
    if s == e {
        return Some(pi.mul(&ivr(&Rational::from(2), prec)));
    }
    let ([sx, sy], [ex, ey]) = (
        coords(&vertices[s], exact, prec),
        coords(&vertices[e], exact, prec),
    );
    let (cx, cy) = (ivr(&c.x, prec), ivr(&c.y, prec));
    let (sx, sy, ex, ey) = (sx.sub(&cx), sy.sub(&cy), ex.sub(&cx), ey.sub(&cy));
    let cross = sx.mul(&ey).sub(&sy.mul(&ex));
    let dot = sx.mul(&ex).add(&sy.mul(&ey));
    if cross.lo > 0 {
        return Some(atan2_box(&cross, &dot, prec));
    }
    if cross.hi < 0 {
        return Some(atan2_box(&cross, &dot, prec).add(&pi.mul(&ivr(&Rational::from(2), prec))));
    }
    ccw_sweep(c, vertices[s].point(), vertices[e].point(), prec)
}

/// Whether z is strictly inside the counter-clockwise arc from s to e.
pub fn ccw_between(c: &Point, s: &RootPoint, z: &RootPoint, e: &RootPoint) -> bool {
    match circle_cmp(c, s, e) {
        Ordering::Less => {
            circle_cmp(c, s, z) == Ordering::Less && circle_cmp(c, z, e) == Ordering::Less
        }
        Ordering::Greater => {
            circle_cmp(c, s, z) == Ordering::Less || circle_cmp(c, z, e) == Ordering::Less
        }
        Ordering::Equal => circle_cmp(c, s, z) != Ordering::Equal,
    }
}

/// The antipode 2c - s of s on its circle about c (same radicand as s).
pub fn antipode(c: &Point, s: &RootPoint) -> RootPoint {
    let flip = |cv: &Rational, v: &OneRoot| OneRoot {
        a: Rational::from(cv * 2u32) - &v.a,
        b: Rational::from(-&v.b),
        d: v.d.clone(),
    };
    RootPoint {
        x: flip(&c.x, &s.x),
        y: flip(&c.y, &s.y),
    }
}

/// Whether the counter-clockwise sweep from s to e about c is below π.
pub fn ccw_sweep_below_pi(c: &Point, s: &RootPoint, e: &RootPoint) -> bool {
    !s.same(e) && ccw_between(c, s, e, &antipode(c, s))
}

/// The counter-clockwise angle from s to e about c, in (0, 2π]; `None`
/// when `prec` is too low to separate the (cross, dot) box from the branch.
pub fn ccw_sweep(c: &Point, s: &RootPoint, e: &RootPoint, prec: u32) -> Option<Interval> {
    let pi = Interval::pi(prec);
    if s.same(e) {
        return Some(pi.mul(&ivr(&Rational::from(2), prec)));
    }
    let anti = antipode(c, s);
    if e.same(&anti) {
        return Some(pi);
    }
    let upper = ccw_between(c, s, e, &anti); // sweep in (0, π): cross > 0
    let (sx, sy) = (
        iv(&s.x, prec).sub(&ivr(&c.x, prec)),
        iv(&s.y, prec).sub(&ivr(&c.y, prec)),
    );
    let (ex, ey) = (
        iv(&e.x, prec).sub(&ivr(&c.x, prec)),
        iv(&e.y, prec).sub(&ivr(&c.y, prec)),
    );
    let cross = sx.mul(&ey).sub(&sy.mul(&ex));
    let dot = sx.mul(&ex).add(&sy.mul(&ey));
    let separated = if upper { cross.lo > 0 } else { cross.hi < 0 };
    if !separated {
        return None;
    }
    let theta = atan2_box(&cross, &dot, prec);
    Some(if upper {
        theta
    } else {
        theta.add(&pi.mul(&ivr(&Rational::from(2), prec)))
    })
}

/// atan2 over a box that does not meet the line y = 0: atan2 is monotone
/// in each variable there, so its extremes are at the corners.
fn atan2_box(y: &Interval, x: &Interval, prec: u32) -> Interval {
    let corner = |yv: &Float, xv: &Float, r: Round| {
        let mut t = Float::with_val(prec, yv);
        t.atan2_round(xv, r);
        t
    };
    let ys = [&y.lo, &y.hi];
    let xs = [&x.lo, &x.hi];
    let mut lo: Option<Float> = None;
    let mut hi: Option<Float> = None;
    for yv in ys {
        for xv in xs {
            let l = corner(yv, xv, Round::Down);
            let h = corner(yv, xv, Round::Up);
            if lo.as_ref().is_none_or(|v| &l < v) {
                lo = Some(l);
            }
            if hi.as_ref().is_none_or(|v| &h > v) {
                hi = Some(h);
            }
        }
    }
    Interval {
        lo: lo.unwrap_or_else(|| Float::new(prec)),
        hi: hi.unwrap_or_else(|| Float::new(prec)),
    }
}
