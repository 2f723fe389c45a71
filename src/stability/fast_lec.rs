//! The float-first largest-empty-circle relocation: Toussaint's search
//! (`lec`) over f64 samples of P's cycle of the float-first free region,
//! with no rational sample and no exact region.
//!
//! - Samples: `s` points strictly inside the longest piece of the precise
//!   cycle (`fast_cycle`), the others at about the same spacing
//!   (`boundary_samples::samples_per_piece`; four times as many while no
//!   Voronoi vertex is inside K, `lec::sample_schedule`), each at equal
//!   steps of its parameter (angle about the centre, or along the
//!   segment), one more on a whole circle, computed in plain f64; each is
//!   then within a certified e_k of its projection onto its curve (the
//!   filtered distance to the curve), and that projection lies on a
//!   constraint curve, so not in R. e = max e_k.
//! - Spacing: the cycle cut at its vertices and at the projections; each
//!   sub-arc bounded by its chord (sweep certainly below π) or the
//!   diameter, from the enclosures (`boundary_samples::arc_step_bound`),
//!   and the runs between samples summed (`worst_run`).
//! - Voronoi vertices inside K by the filter alone (an undecided one is
//!   counted as possibly in cl K: it only raises U), clearance lower
//!   bounds from the cycle's curves (∂K lies on them), the target near
//!   the best centre by `fast_cycle::propose`, decided by the filter.
//!
//! Anything undecided: `None`, and `relocate` takes the exact path.
//! `proofs/largest-empty-circle.md`, section "Float-first".

use super::constraints::Constraint;
use super::fast_cycle::{decide, propose, Decided, PreciseCycle};
use super::fast_region::FastRegion;
use super::lec::{
    detail, optimum_upper, sample_schedule, sample_triangulation, search, settled,
    voronoi_vertices, Candidate,
};
use super::relocate::LecDetail;
use crate::exact::{Ef, Interval, Sign};
use crate::geom::approx::{bounds, distance};
use crate::geom::boundary_samples::{
    arc_length, arc_step_bound, samples_per_piece, sweep, worst_run,
};
use crate::geom::clip::{pieces_box, ClipCurve};
use crate::mesh::Triangulation;
use rug::Rational;
use std::f64::consts::TAU;

/// What the float-first LEC found for P.
#[derive(Clone, Debug)]
pub struct FastLec {
    pub decided: Decided,
    pub detail: LecDetail,
    /// The samples S', relative to P, in travel order.
    pub samples: Vec<[f64; 2]>,
    /// e: every sample is within e of a point of a constraint curve.
    pub sample_error: f64,
}

/// The float-first LEC of node p with `s` samples on the longest piece
/// (more where no Voronoi vertex is inside K or U is above twice the
/// clearance: `sample_schedule`); `None` where it steps aside. `constraints` as for `PreciseCycle::new`.
pub fn fast_lec(
    t: &Triangulation,
    p: u32,
    fr: &FastRegion,
    constraints: &[Constraint],
    s: usize,
) -> Option<FastLec> {
    let cyc = PreciseCycle::new(t, p, fr, constraints)?;
    let mut best: Option<Box<FastLec>> = None;
    for s in sample_schedule(s) {
        match attempt(t, p, fr, &cyc, s) {
            Some(Attempt::Found(l, true)) => return Some(*l),
            Some(Attempt::Found(l, false)) => best = Some(l),
            Some(Attempt::NothingInside) => {}
            None => break,
        }
    }
    best.map(|l| *l)
}

enum Attempt {
    /// A target, and whether it is `settled`.
    Found(Box<FastLec>, bool),
    /// No Voronoi vertex of the samples is certainly inside K.
    NothingInside,
}

/// The float-first LEC with `s` samples on the longest piece.
fn attempt(
    t: &Triangulation,
    p: u32,
    fr: &FastRegion,
    cyc: &PreciseCycle,
    s: usize,
) -> Option<Attempt> {
    let origin = t.points().approx(p);
    let mut rounded: Vec<[f64; 2]> = Vec::with_capacity(cyc.pieces().len() * (s + 1));
    // The cycle as sub-arcs: (bound, ends at a sample).
    let mut steps: Vec<(f64, bool)> = Vec::with_capacity(rounded.capacity() + cyc.pieces().len());
    let mut e: f64 = 0.0;
    let lengths: Vec<f64> = cyc
        .pieces()
        .iter()
        .map(|pc| {
            let cc = cyc.curve(pc.curve)?;
            let (u, w) = (cyc.vertex(pc.from), cyc.vertex(pc.to));
            Some(piece_length(cc, &u, &w, pc.from == pc.to))
        })
        .collect::<Option<_>>()?;
    let longest = lengths.iter().copied().fold(0.0, f64::max);
    let counts = samples_per_piece(&lengths, longest, s);
    for (pc, &n) in cyc.pieces().iter().zip(&counts) {
        let cc = cyc.curve(pc.curve)?;
        let (u, w) = (cyc.vertex(pc.from), cyc.vertex(pc.to));
        let ccw = cc.shape == Sign::Negative;
        let first = rounded.len();
        piece_points(cc, &u, &w, pc.from == pc.to, n, &mut rounded);
        let circle = cc.circle();
        let radius = match circle {
            Some((c, r2)) => Some((c, r2.sqrt()?)),
            None => None,
        };
        let mut prev = u;
        for q in &rounded[first..] {
            let ek = off_curve(cc, radius, q)?;
            e = e.max(ek);
            // The projection, enclosed.
            let node = q.map(|v| Ef { v, e: ek });
            steps.push((arc_step_bound(circle, ccw, &prev, &node), true));
            prev = node;
        }
        steps.push((arc_step_bound(circle, ccw, &prev, &w), false));
    }
    // Every point of ∂K is within h of a projection, h + e of a sample.
    let h = (worst_run(&steps)? + e).next_up();
    let mesh = sample_triangulation(&rounded)?;
    let mut cands = voronoi_vertices(&mesh);
    // A certified box around ∂K, so around K.
    let kbox = pieces_box(cyc.pieces());
    let found = search(
        &mut cands,
        &mesh,
        e,
        false,
        |c| classify(fr, &kbox, c),
        |c| clearance_lower(cyc, c),
    );
    let Some((k, lo)) = found.best else {
        return Some(Attempt::NothingInside);
    };
    let cand = &cands[k];
    // δ = ρ 2^-21 (ρ the winner's clearance lower bound): the target lies
    // in a box at most 4δ wide about the centre's approximation (`propose`
    // on the half-width δ), which is within δ of the true centre, so
    // within 5δ per coordinate of it: in K (the open disc of radius ρ
    // about the centre is) with clearance at least ρ(1 - 5√2·2^-21), and
    // then decided by the filter all the same.
    let delta = lo * 2f64.powi(-21);
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
    if !(delta > 0.0 && cand.m[0].radius().max(cand.m[1].radius()) < delta) {
        return None;
    }
    let q = propose(origin, cand.m.map(|x| Ef { v: x.v, e: delta }), 4.0 * delta)?;
    let decided = decide(t, fr, origin, &q)?;
    let up = |x: f64| Interval::point(&Rational::from_f64(x).unwrap_or_default());
    let (hi, ei) = (up(h), up(e));
    let upper = optimum_upper(&hi, found.top, &ei);
    let done = settled(lo, Some(&upper));
    Some(Attempt::Found(
        Box::new(FastLec {
            decided,
            detail: detail(mesh.distinct, &cands, &found, Some(hi), Some(upper)),
            samples: rounded,
            sample_error: e,
        }),
        done,
    ))
}

/// The sample points of a piece from u to w, in travel order, in plain
/// f64 (how far they are from the curve is bounded by the caller): on a
/// segment u + k(w - u)/(s + 1); on a circle, the direction from the
/// centre turned from u's by k θ/(s + 1) (θ the sweep, counter-clockwise
/// on a disc's circle, clockwise on a complement's; 2π and s + 2 steps on
/// a whole circle), k = 1..s, by repeated rotation.
///
/// Each is then moved off the curve by a tiny, never repeating amount
/// (`JITTER`: across the segment, or along the radius): samples exactly
/// on one circle make every incircle test among them degenerate, which
/// costs the exact predicate its slowest stage; moved, four of them are
/// decided by its first filter (the determinant is about JITTER/Δφ of
/// its bound, Δφ the angular step), and the move is part of e.
fn piece_points(
    cc: &ClipCurve,
    u: &[Ef; 2],
    w: &[Ef; 2],
    whole: bool,
    s: usize,
    out: &mut Vec<[f64; 2]>,
) {
    let (u, w) = (u.map(|x| x.v), w.map(|x| x.v));
    let Some((c, r2)) = cc.circle() else {
        let n = (s + 1) as f64;
        let d = [w[0] - u[0], w[1] - u[1]];
        for k in 1..=s {
            let (t, j) = (k as f64 / n, jitter(out.len()));
            out.push([u[0] + t * d[0] - j * d[1], u[1] + t * d[1] + j * d[0]]);
        }
        return;
    };
    let (c, r) = ([c[0].v, c[1].v], r2.v.max(0.0).sqrt());
    let ccw = cc.shape == Sign::Negative;
    let (a0, sw) = sweep(c, ccw, u, w);
    let (span, steps) = if whole { (TAU, s + 2) } else { (sw, s + 1) };
    let step = if ccw { span } else { -span } / steps as f64;
    let (sn, cs) = step.sin_cos();
    let mut d = [a0.cos(), a0.sin()];
    for _ in 1..steps {
        d = [cs * d[0] - sn * d[1], sn * d[0] + cs * d[1]];
        let rk = r * (1.0 + jitter(out.len()));
        out.push([c[0] + rk * d[0], c[1] + rk * d[1]]);
    }
}

/// The approximate length of a piece from u to w (`arc_length`).
fn piece_length(cc: &ClipCurve, u: &[Ef; 2], w: &[Ef; 2], whole: bool) -> f64 {
    let circle = cc
        .circle()
        .map(|(c, r2)| ([c[0].v, c[1].v], r2.v.max(0.0).sqrt()));
    arc_length(
        circle,
        cc.shape == Sign::Negative,
        u.map(|x| x.v),
        w.map(|x| x.v),
        whole,
    )
}

/// The relative move of sample k off its curve.
const JITTER: f64 = 1.0 / (1u64 << 24) as f64;

/// JITTER·(frac(kφ) - ½), φ the golden ratio: no two samples of a cycle
/// moved alike, so no four on one circle.
fn jitter(k: usize) -> f64 {
    let f = (k as f64 * 0.618_033_988_749_894_8).fract();
    JITTER * (f - 0.5)
}

/// A certified bound on the distance from q to the curve: on a circle of
/// centre c and radius r (enclosed), | |q - c| - r |, with no division;
/// on a line, the filtered distance |g(q)| / |∇g|.
fn off_curve(cc: &ClipCurve, circle: Option<([Ef; 2], Ef)>, q: &[f64; 2]) -> Option<f64> {
    let q = q.map(Ef::exact);
    let d = match circle {
        Some((c, r)) => {
            let (dx, dy) = (q[0] - c[0], q[1] - c[1]);
            (dx.square() + dy.square()).sqrt()? - r
        }
        None => distance(&cc.g, &q)?,
    };
    Some((d.v.abs() + d.radius()).next_up())
}

/// Some(true): the centre is certainly in K (every constraint certainly
/// positive, P's cycle by ray parity); Some(false): certainly outside cl K
/// (outside K's box, or some constraint certainly negative); None
/// otherwise (counted as possibly in cl K).
fn classify(fr: &FastRegion, kbox: &[f64; 4], cand: &Candidate) -> Option<bool> {
    // The centre's box, rounded outwards.
    let ([x_lo, x_hi], [y_lo, y_hi]) = (bounds(cand.m[0]), bounds(cand.m[1]));
    if x_hi < kbox[0] || y_hi < kbox[1] || x_lo > kbox[2] || y_lo > kbox[3] {
        return Some(false);
    }
    let mut all_positive = true;
    for c in &fr.curves {
        match c.g.sign_at(&cand.m) {
            Some(Sign::Negative) => return Some(false),
            Some(Sign::Positive) => {}
            _ => all_positive = false,
        }
    }
    if !all_positive {
        return None;
    }
    (fr.region.cycle_around(&fr.curves, &cand.m)? == fr.cycle).then_some(true)
}

/// A certified lower bound on an inside centre's clearance: its filtered
/// distance to the cycle's curves (∂K lies on them); 0 where the filter
/// cannot bound one.
fn clearance_lower(cyc: &PreciseCycle, cand: &Candidate) -> f64 {
    let mut lo = f64::INFINITY;
    for cc in cyc.distinct_curves() {
        match distance(&cc.g, &cand.m) {
            Some(d) => lo = lo.min(bounds(d)[0]),
            None => return 0.0,
        }
    }
    lo
}
