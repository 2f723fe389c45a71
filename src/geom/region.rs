//! The open set {q : g_i(q) > 0 for every i} of a finite family of
//! generalized circles, as exact curvilinear cycles: the free region of a
//! Delaunay node, its lateral and radial roaming regions, and any other
//! intersection of discs, disc complements and half-planes.
//!
//! Construction (every step exact):
//! 1. vertices: the pairwise intersection points of the curves at which
//!    every constraint holds in the closed sense (g ≥ 0), merged when
//!    equal, each with the list of curves through it;
//! 2. pieces: each curve is cut at its vertices; a piece between
//!    consecutive vertices lies on the boundary iff every other constraint
//!    is strictly positive at one rational point strictly inside it (no
//!    sign can change between consecutive vertices: a change would be a
//!    further vertex);
//! 3. cycles: pieces are chained head to tail, the region kept on the left;
//!    at a vertex with several choices the next piece is the first one
//!    clockwise from the reversed incoming direction (tangent angle, then
//!    curvature); pieces that run to infinity are chained counter-clockwise
//!    along the circle at infinity;
//! 4. components: bounded cycles with positive area are outer boundaries,
//!    with negative area holes; a point is located by ray parity.

#![warn(missing_docs)]

use super::approx::{apart, ef_point};
use super::curve_order::{
    curvature_cmp, direction_cmp, line_direction, sample_point, strictly_between, travel_cmp,
    travel_curvature,
};
use super::gcircle::{ApproxCircle, ApproxMeet, GCircle};
use super::Point;
use crate::exact::oneroot::{OneRoot, RootPoint};
use crate::exact::{Ef, Interval, Sign};
use rug::Rational;
use std::cmp::Ordering;
use std::sync::OnceLock;

/// A constraint curve with a rational point on it (sample points are
/// constructed from it) and the rational points known to lie on it (the
/// input points it was built through: handled symbolically).
#[derive(Clone, Debug)]
pub struct Curve {
    /// The curve g = 0 (a circle or a line), its side g > 0 the region's.
    pub g: GCircle,
    /// A rational point on it.
    pub anchor: Point,
    /// Rational points known to be on it.
    pub known: Vec<Point>,
}

/// A vertex of the region. Its exact coordinates are computed only when a
/// decision or the output needs them: a vertex on exactly two curves whose
/// every other sign the filter certified is kept as "root `r` of curves
/// (g1, g2)" until then.
#[derive(Debug)]
pub struct Vertex {
    exact: OnceLock<RootPoint>,
    lazy: Option<(GCircle, GCircle, usize)>,
    /// Curves through the vertex (g = 0 there), ascending.
    pub curves: Vec<usize>,
    /// f64 coordinates with error bounds (for filtered comparisons).
    pub approx: [Ef; 2],
}

impl Clone for Vertex {
    fn clone(&self) -> Vertex {
        Vertex {
            exact: self.exact.clone(),
            lazy: self.lazy.clone(),
            curves: self.curves.clone(),
            approx: self.approx,
        }
    }
}

impl Vertex {
    /// A vertex whose exact coordinates are known.
    pub fn exact(point: RootPoint, curves: Vec<usize>, approx: [Ef; 2]) -> Vertex {
        Vertex {
            exact: OnceLock::from(point),
            lazy: None,
            curves,
            approx,
        }
    }

    /// A vertex kept as root `root` of the curves g1 = g2 = 0 until its
    /// exact coordinates are needed.
    pub fn lazy(
        g1: &GCircle,
        g2: &GCircle,
        root: usize,
        curves: Vec<usize>,
        approx: [Ef; 2],
    ) -> Vertex {
        Vertex {
            exact: OnceLock::new(),
            lazy: Some((g1.clone(), g2.clone(), root)),
            curves,
            approx,
        }
    }

    /// The exact point (a + b√d coordinates), computed on first use.
    pub fn point(&self) -> &RootPoint {
        self.exact.get_or_init(|| {
            let (g1, g2, r) = self.lazy.as_ref().expect("a vertex is exact or lazy");
            g1.intersect_root(g2, *r).expect("the filter saw this root")
        })
    }

    /// Whether the exact coordinates have been computed.
    pub fn is_materialised(&self) -> bool {
        self.exact.get().is_some()
    }
}

/// The f64 shadow of an exact one-root point (rounded within 2u).
fn ef_of_root(z: &RootPoint) -> [Ef; 2] {
    let [x, y] = z.approx();
    [Ef::rounded(x), Ef::rounded(y)]
}

fn ord_of(s: Sign) -> Ordering {
    match s {
        Sign::Negative => Ordering::Less,
        Sign::Zero => Ordering::Equal,
        Sign::Positive => Ordering::Greater,
    }
}

/// `travel_cmp` on approximate points: `None` when the filter cannot tell
/// (or the points may coincide).
fn approx_travel_cmp(g: &GCircle, ag: &ApproxCircle, a: &[Ef; 2], b: &[Ef; 2]) -> Option<Ordering> {
    if g.is_line() {
        let (dx, dy) = (ag.by, -ag.bx);
        let key = |v: &[Ef; 2]| v[0] * dx + v[1] * dy;
        let s = (key(a) - key(b)).sign()?;
        return (s != Sign::Zero).then(|| ord_of(s));
    }
    let two_a = ag.a.twice();
    let cy = (-ag.by).div(two_a)?;
    let upper = |v: &[Ef; 2]| -> Option<bool> {
        match (v[1] - cy).sign()? {
            Sign::Positive => Some(true),
            Sign::Negative => Some(false),
            Sign::Zero => None,
        }
    };
    let (ua, ub) = (upper(a)?, upper(b)?);
    let ccw = match (ua, ub) {
        (true, false) => Ordering::Less,
        (false, true) => Ordering::Greater,
        _ => {
            let s = (a[0] - b[0]).sign()?;
            if s == Sign::Zero {
                return None;
            }
            if ua {
                ord_of(s).reverse()
            } else {
                ord_of(s)
            }
        }
    };
    Some(if g.a > 0 { ccw.reverse() } else { ccw })
}

/// `strictly_between` on approximate points; `None` when undecided.
fn approx_strictly_between(
    g: &GCircle,
    ag: &ApproxCircle,
    u: Option<&[Ef; 2]>,
    z: &[Ef; 2],
    w: Option<&[Ef; 2]>,
) -> Option<bool> {
    let lt = |a: &[Ef; 2], b: &[Ef; 2]| approx_travel_cmp(g, ag, a, b).map(|o| o == Ordering::Less);
    if g.is_line() {
        let after_u = match u {
            Some(u) => lt(u, z)?,
            None => true,
        };
        let before_w = match w {
            Some(w) => lt(z, w)?,
            None => true,
        };
        return Some(after_u && before_w);
    }
    match (u, w) {
        (Some(u), Some(w)) => {
            let (uz, zw) = (lt(u, z)?, lt(z, w)?);
            Some(match approx_travel_cmp(g, ag, u, w)? {
                Ordering::Less => uz && zw,
                Ordering::Greater => uz || zw,
                Ordering::Equal => return None,
            })
        }
        _ => Some(true),
    }
}

/// Order of two vertices along a curve (as `travel_cmp`), decided by the
/// f64 filter when it can and exactly otherwise.
fn vertex_cmp(g: &GCircle, ag: &ApproxCircle, a: &Vertex, b: &Vertex) -> Ordering {
    approx_travel_cmp(g, ag, &a.approx, &b.approx)
        .unwrap_or_else(|| travel_cmp(g, a.point(), b.point()))
}

/// A rational point strictly inside a piece, found with filtered decisions
/// (the exact construction of `curve_order::sample_point` when they fail).
fn piece_sample(
    cur: &Curve,
    ag: &ApproxCircle,
    vertices: &[Vertex],
    from: Option<usize>,
    to: Option<usize>,
) -> Option<Point> {
    filtered_sample(cur, ag, vertices, from, to).or_else(|| {
        sample_point(
            &cur.g,
            &cur.anchor,
            from.map(|v| vertices[v].point()),
            to.map(|v| vertices[v].point()),
        )
    })
}

fn filtered_sample(
    cur: &Curve,
    ag: &ApproxCircle,
    vertices: &[Vertex],
    from: Option<usize>,
    to: Option<usize>,
) -> Option<Point> {
    let g = &cur.g;
    let p0 = &cur.anchor;
    let pa = ef_point(p0);
    let exact_f64 = |m: f64| rug::Rational::from_f64(m);
    if g.is_line() {
        let (dx, dy) = (g.by.to_f64(), -g.bx.to_f64());
        let (edx, edy) = (Ef::of_integer(&g.by), -Ef::of_integer(&g.bx));
        let d2 = edx.square() + edy.square();
        let param = |v: usize| {
            ((vertices[v].approx[0] - pa[0]) * edx + (vertices[v].approx[1] - pa[1]) * edy).div(d2)
        };
        let (tu, tw) = (from.map(param), to.map(param));
        let t = match (tu, tw) {
            (None, None) => 0.0,
            (Some(a), None) => a?.v.ceil() + 1.0,
            (None, Some(b)) => b?.v.floor() - 1.0,
            (Some(a), Some(b)) => 0.5 * (a?.v + b?.v),
        };
        let te = Ef::exact(t);
        let ok_u = tu.is_none_or(|a| a.is_some_and(|a| (te - a).sign() == Some(Sign::Positive)));
        let ok_w = tw.is_none_or(|b| b.is_some_and(|b| (b - te).sign() == Some(Sign::Positive)));
        if !ok_u || !ok_w || !t.is_finite() {
            return None;
        }
        let t = exact_f64(t)?;
        let _ = (dx, dy);
        let (rx, ry) = (
            rug::Rational::from(g.by.clone()),
            rug::Rational::from(-g.bx.clone()),
        );
        return Some(Point::new(rx * &t + &p0.x, ry * t + &p0.y));
    }
    // Counter-clockwise arc (s, e).
    let (s, e) = if g.a < 0 { (from, to) } else { (to, from) };
    let (Some(s), Some(e)) = (s, e) else {
        return Some(p0.clone());
    };
    let (sa, ea) = (&vertices[s].approx, &vertices[e].approx);
    // The filter needs a rational point of the circle certainly apart from
    // both ends: the anchor or another known point (pieces often end at
    // the anchor, which is a link vertex).
    let (p0, pa) = std::iter::once(p0)
        .chain(cur.known.iter())
        .map(|k| (k, ef_point(k)))
        .find(|(_, ka)| apart(sa, ka) && apart(ea, ka))?;
    // Counter-clockwise order: the travel order, reversed on a complement.
    let lt = |a: &[Ef; 2], b: &[Ef; 2]| {
        approx_travel_cmp(g, ag, a, b)
            .map(|o| (if g.a < 0 { o } else { o.reverse() }) == Ordering::Less)
    };
    let inside = if s == e {
        true
    } else {
        let (sp, pe) = (lt(sa, &pa)?, lt(&pa, ea)?);
        if lt(sa, ea)? {
            sp && pe
        } else {
            sp || pe
        }
    };
    if inside {
        return Some(p0.clone());
    }
    // Chord directions from p0 to the ends; a rational direction between.
    let ds = [sa[0] - pa[0], sa[1] - pa[1]];
    let de = [ea[0] - pa[0], ea[1] - pa[1]];
    let unit = |v: &[Ef; 2]| {
        let n = v[0].v.hypot(v[1].v);
        [v[0].v / n, v[1].v / n]
    };
    let (us, ue) = (unit(&ds), unit(&de));
    let (mx, my) = (us[0] + ue[0], us[1] + ue[1]);
    let m = [Ef::exact(mx), Ef::exact(my)];
    let cross = |a: &[Ef; 2], b: &[Ef; 2]| a[0] * b[1] - a[1] * b[0];
    if cross(&ds, &m).sign() != Some(Sign::Positive)
        || cross(&de, &m).sign() != Some(Sign::Negative)
    {
        return None;
    }
    let m = [exact_f64(mx)?, exact_f64(my)?];
    // g(p0 + λm) = a|m|²λ² + (2a p0·m + b·m)λ: the non-zero root.
    let m2 = rug::Rational::from(m[0].square_ref()) + rug::Rational::from(m[1].square_ref());
    let pm = rug::Rational::from(&p0.x * &m[0]) + rug::Rational::from(&p0.y * &m[1]);
    let bm = rug::Rational::from(&m[0] * &g.bx) + rug::Rational::from(&m[1] * &g.by);
    let lambda = -(pm * rug::Rational::from(&g.a * 2u32) + bm) / (m2 * &g.a);
    Some(Point::new(
        rug::Rational::from(&m[0] * &lambda) + &p0.x,
        rug::Rational::from(&m[1] * &lambda) + &p0.y,
    ))
}

/// A boundary piece: along `curve` from vertex `from` to vertex `to`
/// (`None` = at infinity on a line; both `None` on a circle = the whole
/// circle), or, with `curve` `None`, counter-clockwise along the circle at
/// infinity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Piece {
    /// The curve (`None`: the circle at infinity).
    pub curve: Option<usize>,
    /// Its first vertex (`None`: at infinity).
    pub from: Option<usize>,
    /// Its last vertex (`None`: at infinity).
    pub to: Option<usize>,
}

/// What a boundary cycle bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CycleKind {
    /// Bounded, counter-clockwise: the outer boundary of a component.
    Outer,
    /// Bounded, clockwise: a hole.
    Hole,
    /// Through infinity: the boundary of an unbounded component.
    Unbounded,
}

/// A closed boundary cycle of the region.
#[derive(Clone, Debug)]
pub struct Cycle {
    /// Its pieces, in order, the region on their left.
    pub pieces: Vec<Piece>,
    /// Outer, a hole, or through infinity.
    pub kind: CycleKind,
    /// Signed area (bounded cycles).
    pub area: Option<Interval>,
}

/// The open set where every curve's g > 0: its vertices and boundary cycles.
#[derive(Clone, Debug)]
pub struct Region {
    /// The vertices of the boundary.
    pub vertices: Vec<Vertex>,
    /// The boundary cycles.
    pub cycles: Vec<Cycle>,
    /// Two constraints on one curve with opposite sides: no interior at all.
    pub opposed: bool,
}

/// Where a point is found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Located {
    /// In the component bounded by this outer or unbounded cycle.
    Cycle(usize),
    /// In the unbounded component that has holes only (no outer cycle).
    Plane,
    /// Not in the region.
    Outside,
}

impl Region {
    /// The region of the given curves (which must be pairwise distinct).
    pub fn new(curves: &[Curve]) -> Region {
        let n = curves.len();
        let opposed = (0..n).any(|i| (i + 1..n).any(|j| curves[i].g == curves[j].g.negated()));
        if opposed {
            return Region {
                vertices: Vec::new(),
                cycles: Vec::new(),
                opposed,
            };
        }
        let vertices = find_vertices(curves);
        let pieces = boundary_pieces(curves, &vertices);
        let cycles = chain(curves, &vertices, pieces);
        Region {
            vertices,
            cycles,
            opposed,
        }
    }

    /// Number of connected components of the open set: one per outer or
    /// unbounded cycle, plus one unbounded component bounded by holes only
    /// when some hole lies in no other cycle (a rational point strictly
    /// inside one of the hole's pieces is located by ray parity).
    pub fn count_components(&self, curves: &[Curve]) -> usize {
        let outer = self
            .cycles
            .iter()
            .filter(|c| c.kind != CycleKind::Hole)
            .count();
        let free_hole = self
            .cycles
            .iter()
            .filter(|c| c.kind == CycleKind::Hole)
            .any(|h| {
                let Some(z) = h.pieces.iter().find_map(|pc| {
                    let i = pc.curve?;
                    sample_point(
                        &curves[i].g,
                        &curves[i].anchor,
                        pc.from.map(|v| self.vertices[v].point()),
                        pc.to.map(|v| self.vertices[v].point()),
                    )
                }) else {
                    return false;
                };
                let dir = ray_direction(&z, &self.vertices);
                !self.cycles.iter().any(|c| {
                    c.kind != CycleKind::Hole && ray_parity(curves, &self.vertices, c, &z, &dir)
                })
            });
        outer + usize::from(free_hole)
    }

    /// The component containing the rational point p, which must satisfy
    /// every constraint strictly (use [`Region::touching`] otherwise).
    pub fn locate(&self, curves: &[Curve], p: &Point) -> Located {
        if curves.iter().any(|c| c.g.sign_at(p) != Sign::Positive) {
            return Located::Outside;
        }
        self.innermost(curves, p)
    }

    /// The innermost outer or unbounded cycle around p (by ray parity),
    /// for a rational point p on no curve of the cycles it is tested against.
    fn innermost(&self, curves: &[Curve], p: &Point) -> Located {
        let dir = ray_direction(p, &self.vertices);
        let mut best: Option<(usize, Option<Interval>)> = None;
        for (k, cyc) in self.cycles.iter().enumerate() {
            if cyc.kind == CycleKind::Hole || !ray_parity(curves, &self.vertices, cyc, p, &dir) {
                continue;
            }
            // Innermost: the smallest bounded area wins over larger and unbounded ones.
            let better = match (&best, &cyc.area) {
                (None, _) => true,
                (Some((_, None)), Some(_)) => true,
                (Some((_, Some(b))), Some(a)) => a.hi < b.lo,
                _ => false,
            };
            if better {
                best = Some((k, cyc.area.clone()));
            }
        }
        match best {
            Some((k, _)) => Located::Cycle(k),
            None => Located::Plane,
        }
    }

    /// The holes of the component bounded by cycle k: hole cycles whose
    /// innermost surrounding cycle is k (a rational point strictly inside
    /// one of the hole's pieces is on no other cycle).
    pub fn holes_of(&self, curves: &[Curve], k: usize) -> Vec<usize> {
        (0..self.cycles.len())
            .filter(|&h| self.cycles[h].kind == CycleKind::Hole)
            .filter(|&h| {
                self.cycles[h]
                    .pieces
                    .iter()
                    .find_map(|pc| {
                        let i = pc.curve?;
                        sample_point(
                            &curves[i].g,
                            &curves[i].anchor,
                            pc.from.map(|v| self.vertices[v].point()),
                            pc.to.map(|v| self.vertices[v].point()),
                        )
                    })
                    .is_some_and(|z| self.innermost(curves, &z) == Located::Cycle(k))
            })
            .collect()
    }

    /// The first cycle whose closure contains p (p on its boundary).
    pub fn touching(&self, curves: &[Curve], p: &Point) -> Option<usize> {
        let rp = RootPoint::rational(p.x.clone(), p.y.clone());
        self.cycles.iter().position(|cyc| {
            cyc.pieces.iter().any(|pc| {
                let Some(i) = pc.curve else { return false };
                let at = |v: Option<usize>| v.is_some_and(|v| self.vertices[v].point().same(&rp));
                if at(pc.from) || at(pc.to) {
                    return true;
                }
                curves[i].g.sign_at(p) == Sign::Zero
                    && strictly_between(
                        &curves[i].g,
                        pc.from.map(|v| self.vertices[v].point()),
                        &rp,
                        pc.to.map(|v| self.vertices[v].point()),
                    )
            })
        })
    }
}

/// The sign of constraint k at a rational point: zero when the point is
/// known to lie on it, else the f64 filter, else exact.
fn sign_at_point(
    curves: &[Curve],
    approx: &[ApproxCircle],
    k: usize,
    p: &Point,
    pa: &[Ef; 2],
) -> Sign {
    if curves[k].known.contains(p) {
        return Sign::Zero;
    }
    approx[k]
        .eval(pa)
        .sign()
        .unwrap_or_else(|| curves[k].g.sign_at(p))
}

/// Known points shared by curves i and j.
fn shared<'a>(curves: &'a [Curve], i: usize, j: usize) -> impl Iterator<Item = &'a Point> + 'a {
    curves[i]
        .known
        .iter()
        .filter(move |p| curves[j].known.contains(p))
}

/// What the filter decided about one approximate intersection point.
enum RootVerdict {
    /// A known point (decided separately) or certainly infeasible.
    Skip,
    /// Possibly a vertex; per constraint, the sign if the filter knows it,
    /// and the approximate point.
    Check(Vec<Option<Sign>>, [Ef; 2]),
}

/// The filter's verdicts on the intersections of curves i and j, in the
/// order [`GCircle::intersect`] returns them (the same formulas), or `None`
/// when it cannot tell and everything must be exact.
fn filter_pair(
    curves: &[Curve],
    approx: &[ApproxCircle],
    i: usize,
    j: usize,
) -> Option<Vec<RootVerdict>> {
    // Two distinct generalized circles meet in at most two points: through
    // two shared known points, those are all (and were decided already).
    if shared(curves, i, j).nth(1).is_some() {
        return Some(Vec::new());
    }
    let pts = match approx[i].meet(&approx[j]) {
        ApproxMeet::Disjoint => return Some(Vec::new()),
        ApproxMeet::Unknown => return None,
        ApproxMeet::Points(pts, n) => pts[..n].to_vec(),
    };
    let known: Vec<[Ef; 2]> = shared(curves, i, j).map(ef_point).collect();
    let near: Vec<bool> = pts
        .iter()
        .map(|z| known.iter().any(|k| !apart(z, k)))
        .collect();
    // A root that cannot be told apart from a shared known point is that
    // point only when the other root certainly is not (two distinct roots,
    // one of them the shared point); otherwise be exact.
    let identified = match (pts.len(), known.len()) {
        (_, 0) => true,
        (2, 1) => near[0] != near[1],
        _ => false,
    };
    if !identified {
        return None;
    }
    Some(
        pts.iter()
            .zip(&near)
            .map(|(z, &is_known)| {
                if is_known {
                    return RootVerdict::Skip;
                }
                let signs: Vec<Option<Sign>> = approx
                    .iter()
                    .enumerate()
                    .map(|(k, c)| {
                        if k == i || k == j {
                            Some(Sign::Zero)
                        } else {
                            c.eval(z).sign()
                        }
                    })
                    .collect();
                if signs.contains(&Some(Sign::Negative)) {
                    RootVerdict::Skip
                } else {
                    RootVerdict::Check(signs, *z)
                }
            })
            .collect(),
    )
}

/// Step 1: vertices satisfying every constraint (closed): the known points
/// (decided once each, symbolically and by the filter), then the other
/// pairwise intersections (the filter discards most, and decides most signs
/// of the rest; only what it cannot tell is computed exactly).
fn find_vertices(curves: &[Curve]) -> Vec<Vertex> {
    let approx: Vec<ApproxCircle> = curves.iter().map(|c| ApproxCircle::of(&c.g)).collect();
    let mut out: Vec<Vertex> = Vec::new();
    let mut known: Vec<&Point> = Vec::new();
    for c in curves {
        for p in &c.known {
            if !known.contains(&p) {
                known.push(p);
            }
        }
    }
    for p in &known {
        let pa = ef_point(p);
        let mut on = Vec::new();
        let mut feasible = true;
        for k in 0..curves.len() {
            match sign_at_point(curves, &approx, k, p, &pa) {
                Sign::Negative => {
                    feasible = false;
                    break;
                }
                Sign::Zero => on.push(k),
                Sign::Positive => {}
            }
        }
        if feasible && on.len() >= 2 {
            out.push(Vertex::exact(
                RootPoint::rational(p.x.clone(), p.y.clone()),
                on,
                pa,
            ));
        }
    }
    let known_roots: Vec<RootPoint> = known
        .iter()
        .map(|p| RootPoint::rational(p.x.clone(), p.y.clone()))
        .collect();
    for i in 0..curves.len() {
        for j in i + 1..curves.len() {
            let verdicts = filter_pair(curves, &approx, i, j);
            if verdicts
                .as_ref()
                .is_some_and(|v| v.iter().all(|r| matches!(r, RootVerdict::Skip)))
            {
                continue;
            }
            // Roots on exactly these two curves with every other sign
            // certified positive: kept lazily, no exact arithmetic.
            let mut all_lazy = false;
            if let Some(v) = &verdicts {
                all_lazy = v.iter().all(|r| match r {
                    RootVerdict::Skip => true,
                    RootVerdict::Check(signs, _) => signs
                        .iter()
                        .enumerate()
                        .all(|(k, sg)| k == i || k == j || *sg == Some(Sign::Positive)),
                });
                if all_lazy {
                    for (r, verdict) in v.iter().enumerate() {
                        if let RootVerdict::Check(_, z) = verdict {
                            out.push(Vertex::lazy(&curves[i].g, &curves[j].g, r, vec![i, j], *z));
                        }
                    }
                    continue;
                }
            }
            let _ = all_lazy;
            for (r, z) in curves[i].g.intersect(&curves[j].g).into_iter().enumerate() {
                let filtered: Option<&Vec<Option<Sign>>> = match verdicts.as_ref().map(|v| v.get(r))
                {
                    Some(Some(RootVerdict::Skip)) => continue,
                    Some(Some(RootVerdict::Check(signs, _))) => Some(signs),
                    _ => None,
                };
                // Known points were decided above.
                if z.is_rational() && known_roots.iter().any(|k| k.same(&z)) {
                    continue;
                }
                // Already found from another pair through this point.
                if out
                    .iter()
                    .any(|v| v.curves.contains(&i) && v.curves.contains(&j) && v.point().same(&z))
                {
                    continue;
                }
                let mut on = Vec::new();
                let mut feasible = true;
                for (k, c) in curves.iter().enumerate() {
                    let s = if k == i || k == j {
                        Sign::Zero
                    } else {
                        filtered
                            .and_then(|f| f[k])
                            .unwrap_or_else(|| c.g.sign_at_root(&z))
                    };
                    match s {
                        Sign::Negative => {
                            feasible = false;
                            break;
                        }
                        Sign::Zero => on.push(k),
                        Sign::Positive => {}
                    }
                }
                if feasible {
                    let approx = ef_of_root(&z);
                    out.push(Vertex::exact(z, on, approx));
                }
            }
        }
    }
    out
}

/// Step 2: the pieces of every curve that bound the open set.
fn boundary_pieces(curves: &[Curve], vertices: &[Vertex]) -> Vec<Piece> {
    let approx: Vec<ApproxCircle> = curves.iter().map(|c| ApproxCircle::of(&c.g)).collect();
    let mut pieces = Vec::new();
    for (i, cur) in curves.iter().enumerate() {
        let g = &cur.g;
        let mut on: Vec<usize> = (0..vertices.len())
            .filter(|&v| vertices[v].curves.contains(&i))
            .collect();
        on.sort_by(|&a, &b| vertex_cmp(g, &approx[i], &vertices[a], &vertices[b]));
        let mut cand: Vec<(Option<usize>, Option<usize>)> = Vec::new();
        if g.is_line() {
            let mut prev = None;
            for &v in &on {
                cand.push((prev, Some(v)));
                prev = Some(v);
            }
            cand.push((prev, None));
        } else if on.is_empty() {
            cand.push((None, None));
        } else {
            for k in 0..on.len() {
                cand.push((Some(on[k]), Some(on[(k + 1) % on.len()])));
            }
        }
        for (from, to) in cand {
            let Some(s) = piece_sample(cur, &approx[i], vertices, from, to) else {
                continue;
            };
            let sa = ef_point(&s);
            if curves.iter().enumerate().all(|(k, c)| {
                k == i
                    || approx[k]
                        .eval(&sa)
                        .sign()
                        .unwrap_or_else(|| c.g.sign_at(&s))
                        == Sign::Positive
            }) {
                pieces.push(Piece {
                    curve: Some(i),
                    from,
                    to,
                });
            }
        }
    }
    pieces
}

/// Direction of a piece at its start (outgoing) or, reversed, at its end,
/// with the curvature of travel in that direction.
fn piece_key(
    curves: &[Curve],
    vertices: &[Vertex],
    p: &Piece,
    at_end: bool,
) -> ([OneRoot; 2], (i32, Option<Rational>)) {
    let i = p.curve.expect("finite piece");
    let v = if at_end { p.to } else { p.from }.expect("vertex end");
    let g = &curves[i].g;
    let d = g.travel_direction_at(vertices[v].point());
    let (s, r) = travel_curvature(g);
    if at_end {
        ([d[0].neg(), d[1].neg()], (-s, r))
    } else {
        (d, (s, r))
    }
}

/// A piece's leaving direction and curvature at a vertex (its order key).
type PieceKey = ([OneRoot; 2], (i32, Option<Rational>));

fn key_cmp(
    a: &([OneRoot; 2], (i32, Option<Rational>)),
    b: &([OneRoot; 2], (i32, Option<Rational>)),
) -> Ordering {
    direction_cmp(&a.0, &b.0).then_with(|| curvature_cmp(&a.1, &b.1))
}

/// Step 3: chain pieces into cycles, and classify them.
fn chain(curves: &[Curve], vertices: &[Vertex], pieces: Vec<Piece>) -> Vec<Cycle> {
    let n = pieces.len();
    let mut next: Vec<Option<usize>> = vec![None; n];
    let mut infinity_after: Vec<bool> = vec![false; n];
    for (k, p) in pieces.iter().enumerate() {
        if p.from.is_none() && p.to.is_none() && !curves[p.curve.unwrap_or(0)].g.is_line() {
            next[k] = Some(k); // a whole circle
            continue;
        }
        let Some(v) = p.to else { continue };
        let outs: Vec<usize> = (0..n).filter(|&o| pieces[o].from == Some(v)).collect();
        next[k] = match outs.len() {
            0 => None,
            1 => Some(outs[0]),
            _ => {
                // First outgoing clockwise from the reversed incoming direction.
                let kin = piece_key(curves, vertices, p, true);
                let mut keyed: Vec<(usize, PieceKey)> = outs
                    .iter()
                    .map(|&o| (o, piece_key(curves, vertices, &pieces[o], false)))
                    .collect();
                keyed.sort_by(|a, b| key_cmp(&a.1, &b.1));
                let below = keyed
                    .iter()
                    .rev()
                    .find(|(_, k)| key_cmp(k, &kin) == Ordering::Less);
                below.or(keyed.last()).map(|(o, _)| *o)
            }
        };
    }
    // Ends at infinity: position angle(d) for an end, angle(-d) for a start.
    let dir_of = |p: &Piece, start: bool| -> [OneRoot; 2] {
        let [dx, dy] = line_direction(&curves[p.curve.unwrap_or(0)].g);
        let s = if start {
            Rational::from(-1)
        } else {
            Rational::from(1)
        };
        [OneRoot::rational(dx * &s), OneRoot::rational(dy * s)]
    };
    let ends: Vec<usize> = (0..n)
        .filter(|&k| pieces[k].to.is_none() && curves[pieces[k].curve.unwrap_or(0)].g.is_line())
        .collect();
    let mut starts: Vec<usize> = (0..n)
        .filter(|&k| pieces[k].from.is_none() && curves[pieces[k].curve.unwrap_or(0)].g.is_line())
        .collect();
    starts.sort_by(|&a, &b| direction_cmp(&dir_of(&pieces[a], true), &dir_of(&pieces[b], true)));
    for &e in &ends {
        let pos = dir_of(&pieces[e], false);
        let after = starts
            .iter()
            .find(|&&s| direction_cmp(&dir_of(&pieces[s], true), &pos) != Ordering::Less);
        if let Some(&s) = after.or(starts.first()) {
            next[e] = Some(s);
            infinity_after[e] = true;
        }
    }
    let mut used = vec![false; n];
    let mut cycles = Vec::new();
    for start in 0..n {
        if used[start] {
            continue;
        }
        let mut cyc = Vec::new();
        let mut k = start;
        let mut unbounded = false;
        loop {
            used[k] = true;
            cyc.push(pieces[k]);
            if infinity_after[k] {
                cyc.push(Piece {
                    curve: None,
                    from: None,
                    to: None,
                });
                unbounded = true;
            }
            match next[k] {
                Some(nk) if nk == start => break,
                Some(nk) if !used[nk] => k = nk,
                _ => break,
            }
        }
        let area = if unbounded {
            None
        } else {
            Some(super::region_area::cycle_area(curves, vertices, &cyc))
        };
        let kind = match &area {
            None => CycleKind::Unbounded,
            Some(a) if a.hi < 0 => CycleKind::Hole,
            Some(_) => CycleKind::Outer,
        };
        cycles.push(Cycle {
            pieces: cyc,
            kind,
            area,
        });
    }
    cycles
}

/// A rational ray direction from p that passes through no vertex.
fn ray_direction(p: &Point, vertices: &[Vertex]) -> [Rational; 2] {
    for k in 0..1000i64 {
        let dir = [Rational::from(7 + k), Rational::from((2 * k + 1, 3))];
        let (pa, da) = (
            ef_point(p),
            [Ef::rounded(dir[0].to_f64()), Ef::rounded(dir[1].to_f64())],
        );
        let hits = vertices.iter().any(|v| {
            let c = (v.approx[0] - pa[0]) * da[1] - (v.approx[1] - pa[1]) * da[0];
            if c.sign().is_some_and(|s| s != Sign::Zero) {
                return false;
            }
            let [vx, vy] = v.point().minus(p);
            vx.scale(&dir[1]).sub(&vy.scale(&dir[0])).sign() == Sign::Zero
        });
        if !hits {
            return dir;
        }
    }
    [Rational::from(1), Rational::new()]
}

/// Whether the ray p + t dir (t > 0) crosses the cycle an odd number of
/// times (the ray avoids every vertex; tangencies do not cross). Each piece
/// is decided by the filter when it can, exactly otherwise.
fn ray_parity(
    curves: &[Curve],
    vertices: &[Vertex],
    cyc: &Cycle,
    p: &Point,
    dir: &[Rational; 2],
) -> bool {
    let Some(line) = GCircle::line_through(p, dir) else {
        return false;
    };
    let aline = ApproxCircle::of(&line);
    let pa = ef_point(p);
    let da = [Ef::rounded(dir[0].to_f64()), Ef::rounded(dir[1].to_f64())];
    let mut crossings = 0usize;
    for (k, pc) in cyc.pieces.iter().enumerate() {
        let Some(i) = pc.curve else {
            crossings += usize::from(infinity_arc_contains(curves, cyc, k, dir));
            continue;
        };
        let g = &curves[i].g;
        let ag = ApproxCircle::of(g);
        let filtered = (|| -> Option<usize> {
            let pts = match ag.meet(&aline) {
                ApproxMeet::Disjoint => return Some(0),
                ApproxMeet::Unknown => return None,
                ApproxMeet::Points(pts, n) => pts[..n].to_vec(),
            };
            let mut n = 0;
            for z in &pts {
                let forward = ((z[0] - pa[0]) * da[0] + (z[1] - pa[1]) * da[1]).sign()?;
                if forward == Sign::Zero {
                    return None;
                }
                let on = approx_strictly_between(
                    g,
                    &ag,
                    pc.from.map(|v| &vertices[v].approx),
                    z,
                    pc.to.map(|v| &vertices[v].approx),
                )?;
                n += usize::from(forward == Sign::Positive && on);
            }
            Some(n)
        })();
        crossings +=
            filtered.unwrap_or_else(|| exact_crossings(curves, vertices, pc, i, &line, p, dir));
    }
    crossings % 2 == 1
}

/// Exact crossings of the ray with one piece.
fn exact_crossings(
    curves: &[Curve],
    vertices: &[Vertex],
    pc: &Piece,
    i: usize,
    line: &GCircle,
    p: &Point,
    dir: &[Rational; 2],
) -> usize {
    let g = &curves[i].g;
    let pts = g.intersect(line);
    if pts.len() == 1 && !g.is_line() {
        return 0; // tangent
    }
    let at = |v: Option<usize>| v.map(|v| vertices[v].point());
    pts.iter()
        .filter(|z| {
            let [vx, vy] = z.minus(p);
            vx.scale(&dir[0]).add(&vy.scale(&dir[1])).sign() == Sign::Positive
                && strictly_between(g, at(pc.from), z, at(pc.to))
        })
        .count()
}

/// Whether direction `dir` lies on the arc at infinity `cyc.pieces[k]`,
/// which runs counter-clockwise from the end direction of the piece before
/// it to the start position of the piece after it.
fn infinity_arc_contains(curves: &[Curve], cyc: &Cycle, k: usize, dir: &[Rational; 2]) -> bool {
    let m = cyc.pieces.len();
    let (before, after) = (&cyc.pieces[(k + m - 1) % m], &cyc.pieces[(k + 1) % m]);
    let (Some(bi), Some(ai)) = (before.curve, after.curve) else {
        return false;
    };
    let lined = |i: usize, sgn: i32| -> [OneRoot; 2] {
        let [dx, dy] = line_direction(&curves[i].g);
        let s = Rational::from(sgn);
        [OneRoot::rational(dx * &s), OneRoot::rational(dy * s)]
    };
    let (e, s) = (lined(bi, 1), lined(ai, -1));
    let r = [
        OneRoot::rational(dir[0].clone()),
        OneRoot::rational(dir[1].clone()),
    ];
    match direction_cmp(&e, &s) {
        Ordering::Less => {
            direction_cmp(&e, &r) == Ordering::Less && direction_cmp(&r, &s) == Ordering::Less
        }
        Ordering::Greater => {
            direction_cmp(&e, &r) == Ordering::Less || direction_cmp(&r, &s) == Ordering::Less
        }
        Ordering::Equal => false,
    }
}
