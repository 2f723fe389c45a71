//! Rational points on the boundary of a curvilinear region, in travel
//! order, and a certified bound on how far any boundary point is from the
//! nearest of them. The thesis approximates R by the polygon of such
//! points (its centre of gravity) and takes the largest empty circle of
//! them (Toussaint); both need points that are exactly on the arcs.
//!
//! The rule (deterministic): `s` points strictly inside each piece
//! (`Spread::EveryPiece`, the thesis's polygon) or inside the component's
//! longest piece with the others at about the same spacing
//! (`Spread::EvenSpacing`, by approximate length: the largest empty
//! circle), each at equal steps of the piece's parameter; a whole circle
//! gets one more.
//! - On a line the parameter is t in z = A + t d (A the anchor, d the
//!   line's direction): t_k = t_u + k (t_w - t_u) / (s + 1), rounded to a
//!   double, then kept only if exactly strictly between t_u and t_w.
//! - On a circle, from a rational point O on the circle outside the arc,
//!   the chord direction to a point z turns by half the central angle as z
//!   moves (inscribed angles), so equal steps in the direction angle are
//!   equal steps along the arc. The direction m (rounded to doubles) is
//!   kept only if exactly strictly inside the wedge of the arc's ends; the
//!   point is the second intersection of the line O + λm with the circle,
//!   λ = -(2a O·m + b·m) / (a |m|²): rational, and exactly on the circle.

use super::approx::{ef_point, sqrt_upper};
use super::curve_order::{cross_rat_vec, line_direction, sample_point};
use super::gcircle::GCircle;
use super::region::{Curve, Piece, Vertex};
use super::Point;
use crate::exact::{Ef, Interval, OneRoot, RootPoint, Sign};
use rug::Rational;
use std::cmp::Ordering;

/// The sample points of one piece, in the direction of travel (from `from`
/// to `to`). Empty for a piece that runs to infinity.
pub fn piece_samples(curve: &Curve, vertices: &[Vertex], piece: &Piece, s: usize) -> Vec<Point> {
    let (u, w) = (
        piece.from.map(|v| vertices[v].point()),
        piece.to.map(|v| vertices[v].point()),
    );
    if curve.g.is_line() {
        return match (u, w) {
            (Some(u), Some(w)) => line_samples(&curve.g, &curve.anchor, u, w, s),
            _ => Vec::new(),
        };
    }
    let mut pts = match (u, w) {
        (Some(u), Some(w)) => {
            // The counter-clockwise arc (a, e), and a rational point outside
            // it: inside the complementary piece, travelled from w to u.
            let (a, e) = if curve.g.a < 0 { (u, w) } else { (w, u) };
            let Some(o) = sample_point(&curve.g, &curve.anchor, Some(w), Some(u)) else {
                return Vec::new();
            };
            let o_root = RootPoint::rational(o.x.clone(), o.y.clone());
            if o_root.same(a) || o_root.same(e) {
                return Vec::new();
            }
            let (pu, pw) = (
                piece.from.map(|v| vertices[v].approx),
                piece.to.map(|v| vertices[v].approx),
            );
            let (aa, ea) = if curve.g.a < 0 { (pu, pw) } else { (pw, pu) };
            let oa = ef_point(&o);
            let rel = |z: Option<[Ef; 2]>| z.map(|z| [z[0] - oa[0], z[1] - oa[1]]);
            arc_samples(
                &curve.g,
                &o,
                (a.minus(&o), rel(aa)),
                (e.minus(&o), rel(ea)),
                s,
            )
        }
        _ => {
            // Whole circle: from the anchor, directions from the tangent
            // round through π; the anchor itself is a sample.
            let o = &curve.anchor;
            let c = curve.g.center().expect("a circle has a centre");
            let t = [
                OneRoot::rational(Rational::from(&c.y - &o.y)),
                OneRoot::rational(Rational::from(&o.x - &c.x)),
            ];
            let back = [t[0].neg(), t[1].neg()];
            let mut v = vec![o.clone()];
            v.extend(arc_samples(&curve.g, o, (t, None), (back, None), s));
            v
        }
    };
    if curve.g.a > 0 {
        pts.reverse(); // clockwise travel
    }
    pts
}

fn line_samples(g: &GCircle, anchor: &Point, u: &RootPoint, w: &RootPoint, s: usize) -> Vec<Point> {
    let [dx, dy] = line_direction(g);
    let d2 = Rational::from(dx.square_ref()) + Rational::from(dy.square_ref());
    let inv = 1 / d2;
    let param = |z: &RootPoint| {
        let [vx, vy] = z.minus(anchor);
        vx.scale(&dx).add(&vy.scale(&dy)).scale(&inv)
    };
    let (tu, tw) = (param(u), param(w));
    let (fu, fw) = (tu.to_f64(), tw.to_f64());
    let mut out = Vec::new();
    for k in 1..=s {
        let f = fu + (fw - fu) * k as f64 / (s + 1) as f64;
        let Some(t) = Rational::from_f64(f) else {
            continue;
        };
        let (lo, hi) = if tu.cmp_exact(&tw) == Ordering::Less {
            (&tu, &tw)
        } else {
            (&tw, &tu)
        };
        if lo.cmp_rational(&t) == Ordering::Less && hi.cmp_rational(&t) == Ordering::Greater {
            out.push(Point::new(
                Rational::from(&dx * &t) + &anchor.x,
                Rational::from(&dy * &t) + &anchor.y,
            ));
        }
    }
    out.dedup();
    out
}

/// One-root vector with an optional f64 enclosure (for the filter).
type Dir = ([OneRoot; 2], Option<[Ef; 2]>);

/// The sign of v × m: by the filter when it can tell, else exactly.
fn cross_sign(v: &Dir, m: &[Rational; 2], mf: [f64; 2]) -> Sign {
    if let Some(a) = v.1 {
        if let Some(s) = (a[0] * Ef::exact(mf[1]) - a[1] * Ef::exact(mf[0])).sign() {
            return s;
        }
    }
    cross_rat_vec(&v.0, m)
}

/// Points of the circle g seen from its point o in directions strictly
/// between ds and de (counter-clockwise, an opening of at most π), at
/// equal angular steps.
fn arc_samples(g: &GCircle, o: &Point, ds: Dir, de: Dir, s: usize) -> Vec<Point> {
    let ang = |v: &Dir| match v.1 {
        Some(a) => a[1].v.atan2(a[0].v),
        None => v.0[1].to_f64().atan2(v.0[0].to_f64()),
    };
    let (fs, fe) = (ang(&ds), ang(&de));
    let mut span = fe - fs;
    while span <= 0.0 {
        span += std::f64::consts::TAU;
    }
    let mut out: Vec<Point> = Vec::new();
    for k in 1..=s {
        let phi = fs + span * k as f64 / (s + 1) as f64;
        let mf = [phi.cos(), phi.sin()];
        let (Some(mx), Some(my)) = (Rational::from_f64(mf[0]), Rational::from_f64(mf[1])) else {
            continue;
        };
        let m = [mx, my];
        if cross_sign(&ds, &m, mf) != Sign::Positive || cross_sign(&de, &m, mf) != Sign::Negative {
            continue;
        }
        // g(o + λm) = a|m|²λ² + (2a o·m + b·m)λ (g(o) = 0): the non-zero root.
        let m2 = Rational::from(m[0].square_ref()) + Rational::from(m[1].square_ref());
        let om = Rational::from(&o.x * &m[0]) + Rational::from(&o.y * &m[1]);
        let bm = Rational::from(&m[0] * &g.bx) + Rational::from(&m[1] * &g.by);
        let lambda = -(om * Rational::from(&g.a * 2u32) + bm) / (m2 * &g.a);
        let z = Point::new(
            Rational::from(&m[0] * &lambda) + &o.x,
            Rational::from(&m[1] * &lambda) + &o.y,
        );
        if out.last() != Some(&z) {
            out.push(z);
        }
    }
    out
}

/// The samples of every piece of a cycle, per piece: `counts[i]` inside
/// piece i (`samples_per_piece`).
pub fn cycle_samples(
    curves: &[Curve],
    vertices: &[Vertex],
    pieces: &[Piece],
    counts: &[usize],
) -> Vec<Vec<Point>> {
    pieces
        .iter()
        .zip(counts)
        .map(|(pc, &s)| {
            pc.curve
                .map(|i| piece_samples(&curves[i], vertices, pc, s))
                .unwrap_or_default()
        })
        .collect()
}

/// The approximate length of every piece of a cycle (weights for
/// `samples_per_piece`): 0 for a piece that runs to infinity.
pub fn piece_lengths(curves: &[Curve], vertices: &[Vertex], pieces: &[Piece]) -> Vec<f64> {
    let at = |v: Option<usize>| v.map(|v| vertices[v].approx.map(|x| x.v));
    pieces
        .iter()
        .map(|pc| {
            let Some(curve) = pc.curve.map(|i| &curves[i]) else {
                return 0.0;
            };
            let circle = curve.g.center().map(|c| {
                let r2 = curve.g.radius2().unwrap_or_default();
                ([c.x.to_f64(), c.y.to_f64()], r2.to_f64().max(0.0).sqrt())
            });
            match (at(pc.from), at(pc.to)) {
                (Some(u), Some(w)) => arc_length(circle, curve.g.a < 0, u, w, false),
                (None, None) if circle.is_some() => {
                    arc_length(circle, true, [0.0; 2], [0.0; 2], true)
                }
                _ => 0.0,
            }
        })
        .collect()
}

/// The approximate length from u to w (not certified; 0 if not finite): on
/// a circle (centre, radius) the sweep times the radius (2πr for the whole
/// circle); on a line |w - u|.
pub fn arc_length(
    circle: Option<([f64; 2], f64)>,
    ccw: bool,
    u: [f64; 2],
    w: [f64; 2],
    whole: bool,
) -> f64 {
    let l = match circle {
        None => (w[0] - u[0]).hypot(w[1] - u[1]),
        Some((_, r)) if whole => std::f64::consts::TAU * r,
        Some((c, r)) => sweep(c, ccw, u, w).1 * r,
    };
    if l.is_finite() {
        l
    } else {
        0.0
    }
}

/// The direction angle of u about c, and the sweep in [0, 2π) from u to w
/// about c, counter-clockwise when `ccw`, else clockwise (plain f64: where
/// samples go, never a decision).
pub fn sweep(c: [f64; 2], ccw: bool, u: [f64; 2], w: [f64; 2]) -> (f64, f64) {
    let a0 = (u[1] - c[1]).atan2(u[0] - c[0]);
    let a1 = (w[1] - c[1]).atan2(w[0] - c[0]);
    let s = if ccw { a1 - a0 } else { a0 - a1 };
    (a0, s.rem_euclid(std::f64::consts::TAU))
}

/// An interval whose upper end h bounds the distance from any point of the cycle
/// to the nearest sample; `None` when a cycle has no sample or runs to
/// infinity.
///
/// The cycle is cut at its vertices and samples into sub-arcs. A point x
/// of a sub-arc (p, q) with sweep at most π is within |p - q| of p (chord
/// length grows with the sweep up to π); otherwise within the diameter 2r.
/// Between consecutive samples a and b (with vertices between them) a
/// point is within the sum of its run's sub-arc bounds of a (triangle
/// inequality), so h = the largest such sum.
pub fn spacing_bound(
    curves: &[Curve],
    vertices: &[Vertex],
    pieces: &[Piece],
    samples: &[Vec<Point>],
) -> Option<Interval> {
    // The cycle as a cyclic sequence of (sub-arc bound, the node it ends at is a sample).
    let mut steps: Vec<(f64, bool)> = Vec::new();
    for (pc, smp) in pieces.iter().zip(samples) {
        let g = &curves[pc.curve?].g;
        let mut nodes: Vec<([Ef; 2], bool)> = Vec::new();
        match (pc.from, pc.to) {
            (Some(u), Some(w)) => {
                nodes.push((vertices[u].approx, false));
                nodes.extend(smp.iter().map(|p| (ef_point(p), true)));
                nodes.push((vertices[w].approx, false));
            }
            (None, None) if !g.is_line() && !smp.is_empty() => {
                nodes.extend(smp.iter().map(|p| (ef_point(p), true)));
                nodes.push((ef_point(&smp[0]), true));
            }
            _ => return None,
        }
        // The node a piece starts at was the previous piece's end.
        for pair in nodes.windows(2) {
            steps.push((sub_arc_bound(g, &pair[0].0, &pair[1].0)?, pair[1].1));
        }
    }
    let worst = worst_run(&steps)?;
    let h = rug::Float::with_val(crate::exact::interval::PREC, worst);
    Some(Interval {
        lo: h.clone(),
        hi: h,
    })
}

/// How the samples are spread over the pieces of a component.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spread {
    /// `s` inside every piece: the thesis's polygon of points on each arc
    /// (`cg-polygon`).
    EveryPiece,
    /// `s` inside the longest piece, the others at about the same spacing
    /// (`samples_per_piece`): the largest empty circle, whose accuracy is
    /// the worst spacing, at about half the points of `EveryPiece`.
    EvenSpacing,
}

/// How many samples each piece gets: `s` on the longest (length
/// `longest`), the others at about the same spacing, ⌈(s + 1) L_i /
/// L_max⌉ - 1 (none on a piece shorter than the step: the runs across it
/// still count in the spacing bound). The lengths are approximate weights
/// (`piece_lengths`, `arc_length`); whatever the counts, the spacing bound
/// is certified.
pub fn samples_per_piece(lengths: &[f64], longest: f64, s: usize) -> Vec<usize> {
    lengths
        .iter()
        .map(|&l| {
            if l >= longest {
                return s;
            }
            let k = ((s + 1) as f64 * (l / longest)).ceil();
            if k.is_finite() && k >= 1.0 {
                (k as usize - 1).min(s)
            } else {
                0
            }
        })
        .collect()
}

/// Over a closed cycle cut into sub-arcs (each: its bound, and whether the
/// node it ends at is a sample), the largest sum of bounds from one
/// sample to the next: every point between them is within it of the
/// first (triangle inequality through the vertices between). `None`
/// without a sample.
pub fn worst_run(steps: &[(f64, bool)]) -> Option<f64> {
    let first = steps.iter().position(|s| s.1)?;
    let n = steps.len();
    let mut worst = 0.0f64;
    let mut run = 0.0f64;
    for k in 1..=n {
        let (b, is_sample) = steps[(first + k) % n];
        run = (run + b).next_up(); // rounded up: the sum stays an upper bound
        if is_sample {
            worst = worst.max(run);
            run = 0.0;
        }
    }
    Some(worst)
}

/// An upper bound on the distance from any point of the sub-arc (p, q) of
/// g to p (`arc_step_bound`).
fn sub_arc_bound(g: &GCircle, p: &[Ef; 2], q: &[Ef; 2]) -> Option<f64> {
    let circle = g.center().map(|c| {
        let r2 = crate::exact::to_f64_nearest(&g.radius2().unwrap_or_default());
        (ef_point(&c), Ef::rounded(r2))
    });
    // Travel is counter-clockwise on a disc's circle (a < 0).
    Some(arc_step_bound(circle, g.a < 0, p, q))
}

/// An upper bound on the distance from any point of the sub-arc from p to
/// q (both enclosed, on the curve) to p: the chord |p - q| on a line or if
/// the sweep is certainly below π (the chord grows with the sweep up to
/// π), else the diameter 2r. `circle`: the enclosed centre and r² (`None`
/// for a line); travel counter-clockwise when `ccw`, where the sweep is
/// below π iff (p - c) × (q - c) > 0, clockwise otherwise.
pub fn arc_step_bound(circle: Option<([Ef; 2], Ef)>, ccw: bool, p: &[Ef; 2], q: &[Ef; 2]) -> f64 {
    let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
    let chord = sqrt_upper(dx.square() + dy.square());
    let Some((c, r2)) = circle else {
        return chord;
    };
    let (ux, uy, wx, wy) = (p[0] - c[0], p[1] - c[1], q[0] - c[0], q[1] - c[1]);
    let want = if ccw { Sign::Positive } else { Sign::Negative };
    if (ux * wy - uy * wx).sign() == Some(want) {
        chord
    } else {
        (2.0 * sqrt_upper(r2)).next_up()
    }
}
