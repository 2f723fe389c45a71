//! The float-first free region of a node whose link is closed: its
//! constraints as f64 curves with certified coefficients (coordinates
//! relative to P), clipped nearest first by `geom::clip`, vertices kept
//! symbolic. `None` whenever the fast path cannot decide; then
//! `free_region` builds the region exactly.
//!
//! Why one cycle per component, and no holes: every constraint curve
//! passes through a link vertex, and so does the closed set {g ≤ 0} it
//! excludes. R lies in the kernel of the link polygon (the orientation
//! constraints), so the polygon's boundary and outside are excluded, and
//! they are connected; each excluded set, connected and touching the
//! polygon's boundary, joins them. So the complement of R is connected:
//! R is bounded and each component is simply connected, with one outer
//! boundary cycle (a pinch, where that cycle touches itself, is left to
//! the exact construction). `proofs/free-region.md`.

use super::constraints::{
    closed_star, raw_coefficients, ClosedStar, Constraint, ConstraintType, MAX_STAR,
};
use crate::exact::{Ef, Sign};
use crate::geom::clip::{clip_region_into, ClipCurve, ClipRegion, KnownPoints};
use crate::geom::gcircle::{ApproxCircle, GCircle};
use crate::mesh::Triangulation;
use arrayvec::ArrayVec;

/// A constraint's source, compactly: its type and the input points its
/// curve passes through (as in `constraints::Source`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Src {
    pub ty: ConstraintType,
    pub ids: [u32; 3],
    pub n: u8,
}

impl Src {
    pub fn through(&self) -> &[u32] {
        &self.ids[..self.n as usize]
    }
}

/// P's free region, built in f64 with certified decisions. A default
/// (empty) one is storage for [`fast_free_region_into`], which writes each
/// node's region over the last one's: no allocation per node once warm.
#[derive(Clone, Debug, Default)]
pub struct FastRegion {
    /// The distinct constraints in the order of `constraints::sources`.
    pub sources: Vec<Src>,
    pub curves: Vec<ClipCurve>,
    pub region: ClipRegion,
    /// P's cycle in `region`.
    pub cycle: usize,
}

/// Exact knowledge of the input points, relative to P.
struct Star<'a> {
    t: &'a Triangulation,
    sources: &'a [Src],
    origin: [Ef; 2],
}

impl KnownPoints for Star<'_> {
    fn point(&self, id: u32) -> [Ef; 2] {
        let q = self.t.points().ef(id);
        [q[0] - self.origin[0], q[1] - self.origin[1]]
    }

    fn sign(&self, c: usize, id: u32) -> Sign {
        let pts = self.t.points();
        let src = &self.sources[c];
        match (src.ty, src.through()) {
            (ConstraintType::Radial, &[a, b, d]) => pts.incircle(a, b, d, id).negate(),
            (_, &[a, b, d]) => pts.incircle(a, b, d, id),
            (_, &[a, b]) => pts.orient(a, b, id),
            _ => Sign::Zero,
        }
    }
}

/// The sources of a node with a closed link, in the order of
/// `constraints::sources`, from one walk round the star (`closed_star`):
/// lateral (x_{j-1}, x_j, x_{j+1}); radial (x_{j+1}, x_j, w_j) across the
/// limit edge x_j x_{j+1} (w_j: dest of next of the twin of the edge), or
/// hull edge (x_j, x_{j+1}) when w_j is the ghost; orientation (x_j, x_{j+1}).
fn star_sources(t: &Triangulation, v: u32, out: &mut Vec<Src>) -> Option<usize> {
    use crate::mesh::dcel::GHOST;
    let ClosedStar { k, link, far } = closed_star(t, v)?;
    // Cyclic neighbours of index j without a division.
    let after = |j: usize| if j + 1 == k { 0 } else { j + 1 };
    let before = |j: usize| if j == 0 { k - 1 } else { j - 1 };
    let src = |ty, ids: [u32; 3], n| Src { ty, ids, n };
    for j in 0..k {
        let ids = [link[before(j)], link[j], link[after(j)]];
        out.push(src(ConstraintType::Lateral, ids, 3));
    }
    for j in 0..k {
        let (x, xn, w) = (link[j], link[after(j)], far[j]);
        // Past three neighbours, a radial source repeats a lateral one
        // exactly when its far vertex is the link vertex before x_j or
        // after x_{j+1} (the same three points, the same side: `distinct`);
        // a hull edge repeats the orientation of its limit edge; no other
        // two sources share three points or two.
        if k > 3 && (w == link[before(j)] || w == link[after(after(j))]) {
            continue;
        }
        out.push(if w == GHOST {
            src(ConstraintType::HullEdge, [x, xn, 0], 2)
        } else {
            src(ConstraintType::Radial, [xn, x, w], 3)
        });
    }
    for j in 0..k {
        // A hull limit edge's orientation is its hull-edge half-plane.
        if far[j] != GHOST {
            out.push(src(
                ConstraintType::Orientation,
                [link[j], link[(j + 1) % k], 0],
                2,
            ));
        }
    }
    Some(k)
}

/// g(q) = incircle(p1, p2, p3, q) in coordinates relative to P, from the
/// points relative to p1 (d2, d3) and p1 relative to P (d1). With p1 at
/// the origin the lifted 4×4 determinant (rows x, y, x²+y², 1; expanded
/// along q's row as in `GCircle::incircle_of`) has a = -(d2 × d3),
/// bx = l2·d3y - d2y·l3, by = d2x·l3 - l2·d3x and c = 0 (l = |d|²); then
/// q'' = q - d1 gives b - 2a·d1 and c = a|d1|² - b·d1.
fn circle_through(d1: [Ef; 2], d2: [Ef; 2], d3: [Ef; 2]) -> ApproxCircle {
    let (l2, l3) = (
        d2[0].square() + d2[1].square(),
        d3[0].square() + d3[1].square(),
    );
    let a = -(d2[0] * d3[1] - d2[1] * d3[0]);
    let bx = l2 * d3[1] - d2[1] * l3;
    let by = d2[0] * l3 - l2 * d3[0];
    let two_a = a.twice();
    ApproxCircle {
        a,
        bx: bx - two_a * d1[0],
        by: by - two_a * d1[1],
        c: a * (d1[0].square() + d1[1].square()) - (bx * d1[0] + by * d1[1]),
    }
}

/// 16u, the relative bound of the tame constructions below. Rounding
/// counts add through products (θ_k·θ_j = θ_{k+j}, one more for the
/// product itself) and take the larger count plus one through a sum: the
/// differences are θ_1, a cross product or |d|² θ_4, so a is at θ_4; b -
/// 2a·d1 at θ_8 (l2·d3y: θ_4+θ_1+1 = θ_6, θ_7 after the difference, θ_8
/// after the shift); c = a|d1|² - b·d1 at θ_11 (a|d1|²: θ_9, b_x·d1_x:
/// θ_9, their sum θ_10, the difference θ_11); a line's γ at θ_4 and β at
/// θ_1. The perm, computed by the same tree on absolute values of the
/// computed terms, has no cancellation: it is the exact perm times
/// (1 + θ_11). So the error is at most γ_11/(1 - γ_11) ≈ 11.01u times the
/// computed perm, inside 16u (`proofs/free-region.md`, "The static
/// bound").
const STATIC_REL: f64 = 16.0 * crate::exact::filter::U;

/// A value within [`STATIC_REL`] of its computed perm.
fn within_static_bound(v: f64, perm: f64) -> Ef {
    Ef {
        v,
        e: STATIC_REL * perm,
    }
}

/// `circle_through` for exact f64 points P, p1, p2, p3, in plain f64 with
/// static error bounds (Higham §3.1, as in `star_radius`): the same
/// formulas on d1 = p1 - P, d2 = p2 - p1, d3 = p3 - p1 (each one rounding,
/// the first level), so each coefficient is within γ_n perm of its exact
/// value, perm the same formula on absolute values with every sign +, at
/// n ≤ 11 roundings (a: 4, b: 8, c: 11); [`STATIC_REL`] = 16u covers
/// γ_11 and the perm's own rounding (derived there). `None` when a coordinate difference lies
/// outside [2^-100, 2^100] (and is not 0), where under- or overflow could
/// break the model; then the running-error version serves. Inside that
/// range every non-zero perm is at least 2^-400 while an underflowing
/// operation errs by at most 2^-1074: far inside the factor 2.
fn circle_through_f64(
    p: [f64; 2],
    p1: [f64; 2],
    p2: [f64; 2],
    p3: [f64; 2],
) -> Option<ApproxCircle> {
    const LO: f64 = 1.0 / (1u128 << 100) as f64;
    let d = |u: [f64; 2], w: [f64; 2]| [w[0] - u[0], w[1] - u[1]];
    // |x| in [LO, 1/LO] or x = 0, on the bits of |x| (positive doubles
    // order as their bits), all six at once: no branch per coordinate.
    let (lo, hi) = (LO.to_bits(), (1.0 / LO).to_bits());
    let fits = |x: f64| {
        let b = x.to_bits() & !(1u64 << 63);
        (b == 0) | (b.wrapping_sub(lo) <= hi - lo)
    };
    let [d1, d2, d3] = [d(p, p1), d(p1, p2), d(p1, p3)];
    let coords = [d1[0], d1[1], d2[0], d2[1], d3[0], d3[1]];
    coords
        .iter()
        .fold(true, |ok, &x| ok & fits(x))
        .then(|| circle_through_tame(p, p1, p2, p3))
}

/// [`circle_through_f64`] without its range check, for points known to be
/// tame (`PointSet::all_tame`): their differences are 0 or in
/// [2^-100, 2^100] by construction.
fn circle_through_tame(p: [f64; 2], p1: [f64; 2], p2: [f64; 2], p3: [f64; 2]) -> ApproxCircle {
    let d = |u: [f64; 2], w: [f64; 2]| [w[0] - u[0], w[1] - u[1]];
    let (d1, d2, d3) = (d(p, p1), d(p1, p2), d(p1, p3));
    let (l2, l3) = (d2[0] * d2[0] + d2[1] * d2[1], d3[0] * d3[0] + d3[1] * d3[1]);
    let (a0, a1) = (d2[0] * d3[1], d2[1] * d3[0]);
    let a = -(a0 - a1);
    let bx = l2 * d3[1] - d2[1] * l3;
    let by = d2[0] * l3 - l2 * d3[0];
    let two_a = 2.0 * a;
    let l1 = d1[0] * d1[0] + d1[1] * d1[1];
    let c = a * l1 - (bx * d1[0] + by * d1[1]);
    // The perms.
    let (x1, y1) = (d1[0].abs(), d1[1].abs());
    let pa = a0.abs() + a1.abs();
    let pbx = l2 * d3[1].abs() + d2[1].abs() * l3;
    let pby = d2[0].abs() * l3 + l2 * d3[0].abs();
    let ef = within_static_bound;
    ApproxCircle {
        a: ef(a, pa),
        bx: ef(bx - two_a * d1[0], pbx + 2.0 * pa * x1),
        by: ef(by - two_a * d1[1], pby + 2.0 * pa * y1),
        c: ef(c, pa * l1 + pbx * x1 + pby * y1),
    }
}

/// `line_through` for tame points P, p1, p2 (as [`circle_through_tame`]),
/// in plain f64 with static bounds: d1 = p1 - P and dir = p2 - p1 each
/// rounded once, so β = (-dir_y, dir_x) is within u|β| of its exact value
/// and γ = dir_y d1_x - dir_x d1_y, at θ_4, within γ_4 of the perm
/// |dir_y d1_x| + |dir_x d1_y| (computed from the computed terms, within
/// [`STATIC_REL`] as there).
fn line_through_tame(p: [f64; 2], p1: [f64; 2], p2: [f64; 2]) -> ApproxCircle {
    let (d1, dir) = ([p1[0] - p[0], p1[1] - p[1]], [p2[0] - p1[0], p2[1] - p1[1]]);
    let (t0, t1) = (dir[1] * d1[0], dir[0] * d1[1]);
    let ef = within_static_bound;
    ApproxCircle {
        a: Ef::exact(0.0),
        bx: ef(-dir[1], dir[1].abs()),
        by: ef(dir[0], dir[0].abs()),
        c: ef(t0 - t1, t0.abs() + t1.abs()),
    }
}

/// g(q) = orient(p1, p2, q) = (p2 - p1) × (q - p1), relative to P.
fn line_through(d1: [Ef; 2], dir: [Ef; 2]) -> ApproxCircle {
    ApproxCircle {
        a: Ef::exact(0.0),
        bx: -dir[1],
        by: dir[0],
        c: dir[1] * d1[0] - dir[0] * d1[1],
    }
}

/// The sources with repeated constraints dropped (the first kept, as in
/// `constraints::constraints`): a circle source is σ·incircle(a, b, c, q)
/// with σ = -1 for a radial one, and permuting the points multiplies it
/// by the sign of the permutation; so two sources through the same three
/// points are the same constraint when σ·sign(perm) agrees, and opposite
/// ones (no interior: `None`) when it does not. A radial triangle whose far
/// vertex is a link vertex repeats a lateral constraint this way.
fn distinct(srcs: &mut Vec<Src>) -> Option<()> {
    let key = |s: &Src| -> ([u32; 3], i32) {
        let mut ids = s.ids;
        let n = s.n as usize;
        let mut parity = 1;
        for i in 0..n {
            for j in 0..n - 1 - i {
                if ids[j] > ids[j + 1] {
                    ids.swap(j, j + 1);
                    parity = -parity;
                }
            }
        }
        let sigma = if s.ty == ConstraintType::Radial {
            -1
        } else {
            1
        };
        (ids, sigma * parity)
    };
    let mut keys = [([0u32; 3], 0i32); 3 * MAX_STAR];
    let mut n = 0;
    let mut fail = false;
    srcs.retain(|s| {
        let k = key(s);
        match keys[..n].iter().find(|o| o.0 == k.0) {
            Some(o) => {
                fail |= o.1 != k.1;
                false
            }
            None => {
                keys[n] = k;
                n += 1;
                true
            }
        }
    });
    (!fail).then_some(())
}

impl FastRegion {
    /// The node's constraints from these sources, for an interior node
    /// none of whose sources was dropped as a repeat (so nothing is merged
    /// and they are `constraints::constraints` one for one) and whose
    /// points are all f64: coefficients a positive multiple of the
    /// primitive ones, free of common powers of two but not of odd
    /// factors (the odd gcd is a fifth of a relocation's cost, and nothing
    /// downstream compares curves: the checker takes positive multiples,
    /// output makes them primitive). `None` otherwise.
    pub fn raw_constraints(&self, t: &Triangulation, degree: usize) -> Option<Vec<Constraint>> {
        let pts = t.points();
        if self.sources.len() != 3 * degree {
            return None;
        }
        self.sources
            .iter()
            .map(|src| {
                let th = src.through();
                let (p, n) = pts.f64_points(th)?;
                let [a, bx, by, c] = raw_coefficients(src.ty, &p[..n])?;
                if [&a, &bx, &by, &c].iter().all(|x| x.is_zero()) {
                    return None;
                }
                Some(Constraint {
                    ty: src.ty,
                    through: th.to_vec(),
                    g: GCircle { a, bx, by, c },
                    merged: Vec::new(),
                })
            })
            .collect()
    }
}

/// Which sources P's component of the others already satisfies, so that
/// the clipping leaves them out (they stay in the list and are checked at
/// P). Proofs: `proofs/free-region.md`, "Redundant constraints of the
/// float-first construction".
///
/// - *Dominated laterals.* At a limit edge x_j x_{j+1} whose ends are both
///   convex, the two lateral discs through x_j and x_{j+1} have nested
///   caps on P's side of the edge (their arcs meet only at the ends), and
///   x_{j-1}, on the first one's arc, lies inside the second disc iff
///   incircle(x_j, x_{j+1}, x_{j+2}, x_{j-1}) > 0: the disc with the
///   larger cap holds wherever the other and the edge's half-plane hold.
///   Every lateral that loses so somewhere is left out, unless every one
///   does (losses all the way round the link): from a loser, following
///   losses goes one way along the link and ends at one that loses
///   nowhere, kept, and each holds where the next one does.
///   That incircle is the second lateral's g at x_{j-1} (g is a positive
///   multiple of incircle(x_j, x_{j+1}, x_{j+2}, q), `Star::sign`): its
///   filtered sign, the exact predicate only when the filter cannot tell.
/// - *Reflex laterals.* The lateral of a reflex x_j is a disc complement,
///   and so is the radial of each of its limit edges; both circles pass
///   through the edge's ends. The lateral's third point there (x_{j-1} on
///   x_j x_{j+1}, x_{j+1} on x_{j-1} x_j) lies across the edge, and not
///   inside the radial circle, whose triangle is Delaunay (on it, the two
///   are one constraint). So on P's side of the edge the radial's excluded
///   cap holds the lateral's, and the lateral is left out whenever either
///   of its edges has a radial: no predicate at all (unless a radial was
///   dropped there as the repeat of a lateral, which then stands for it
///   and stays).
/// - *Implied orientations.* orient(x_j, x_{j+1}, q) > 0 when x_j or
///   x_{j+1} is convex: on the line x_j x_{j+1} a point is inside the
///   radial disc (open segment), on a lateral circle (an end) or outside
///   every circle through both ends (beyond them).
fn redundant(star: &Star, curves: &[ClipCurve], k: usize) -> [bool; 3 * MAX_STAR] {
    let srcs = star.sources;
    let mut out = [false; 3 * MAX_STAR];
    // Lateral j is source j, through (x_{j-1}, x_j, x_{j+1}), unless a
    // repeat was dropped (k = 3).
    let laterals_first = k > 3 && srcs[..k].iter().all(|s| s.ty == ConstraintType::Lateral);
    // Whether link vertex j is convex, when lateral j is source j.
    let convex = |j: usize| curves[j].shape == Sign::Negative;
    if laterals_first {
        // beaten[j]: the laterals j loses to, at its two edges.
        let mut beaten = [[usize::MAX; 2]; MAX_STAR];
        for j in 0..k {
            let jn = (j + 1) % k;
            if !(convex(j) && convex(jn)) {
                continue;
            }
            let prev = srcs[j].ids[0];
            let inside = curves[jn].g.sign_at(&star.point(prev));
            match inside.unwrap_or_else(|| star.sign(jn, prev)) {
                Sign::Positive => beaten[jn][0] = j,
                Sign::Negative => beaten[j][1] = jn,
                Sign::Zero => {}
            }
        }
        let loses = |j: usize| beaten[j] != [usize::MAX; 2];
        if !(0..k).all(loses) {
            for (j, o) in out.iter_mut().enumerate().take(k) {
                *o = loses(j);
            }
        }
        // Reflex laterals. The radial or hull-edge sources follow the
        // laterals in edge order (one pointer walks the link): `radial`
        // has bit j when limit edge j has a radial source, `repeat` when
        // it has neither (its radial dropped as the repeat of a lateral
        // there, which then stands for it and stays).
        let (mut radial, mut repeat) = (0u64, 0u64);
        let mut j = 0;
        for s in &srcs[k..] {
            let x = match s.ty {
                ConstraintType::Radial => s.ids[1],
                ConstraintType::HullEdge => s.ids[0],
                _ => break, // the orientations follow
            };
            while j < k && srcs[j].ids[1] != x {
                repeat |= 1 << j;
                j += 1;
            }
            if j == k {
                break; // not a link edge: cannot happen; every lateral pinned
            }
            radial |= u64::from(s.ty == ConstraintType::Radial) << j;
            j += 1;
        }
        if j < k {
            repeat |= u64::MAX << j; // (bits past k are never read)
        }
        // Lateral j lies on limit edges j - 1 and j: bits j - 1 and j, the
        // first cyclically.
        let both = |m: u64, j: usize| (m >> j) | (m >> (if j == 0 { k - 1 } else { j - 1 }));
        for (j, o) in out.iter_mut().enumerate().take(k) {
            *o |= !convex(j) & (both(radial, j) & !both(repeat, j) & 1 == 1);
        }
        // Lateral j is centred on link vertex x_j = srcs[j].ids[1], and the
        // orientation sources follow the link edges x_j x_{j+1} in order:
        // one pointer walks the link, no search per source.
        let mut j = 0;
        for (i, s) in srcs.iter().enumerate().skip(k) {
            if s.ty != ConstraintType::Orientation {
                continue;
            }
            while j < k && srcs[j].ids[1] != s.ids[0] {
                j += 1;
            }
            if j == k {
                break; // not a link edge: cannot happen, and never wrong
            }
            out[i] = convex(j) | convex(if j + 1 == k { 0 } else { j + 1 });
        }
    } else {
        // Convexity by vertex: whether a lateral centred on it is a disc.
        let convex = |v: u32| {
            srcs.iter().zip(curves).any(|(s, c)| {
                s.ty == ConstraintType::Lateral && s.ids[1] == v && c.shape == Sign::Negative
            })
        };
        for (i, s) in srcs.iter().enumerate() {
            if s.ty == ConstraintType::Orientation && (convex(s.ids[0]) || convex(s.ids[1])) {
                out[i] = true;
            }
        }
    }
    out
}

/// Sorts a short slice (a handful of keys per node), by insertion.
fn insertion_sort(keys: &mut [u64]) {
    for i in 1..keys.len() {
        let key = keys[i];
        let mut j = i;
        while j > 0 && keys[j - 1] > key {
            keys[j] = keys[j - 1];
            j -= 1;
        }
        keys[j] = key;
    }
}

/// The fast free region of node p; `None` for hull nodes, degenerate
/// neighbourhoods (P on the boundary, collinear lateral triples, repeated
/// curves) and whatever the filter cannot decide.
pub fn fast_free_region(t: &Triangulation, p: u32) -> Option<FastRegion> {
    let mut out = FastRegion::default();
    fast_free_region_into(t, p, &mut out)?;
    Some(out)
}

/// [`fast_free_region`] written over `out`, whose storage it reuses; on
/// `None` its contents are unspecified (partly this node's). Never inlined:
/// one call per node, and profiles see it whole.
#[inline(never)]
pub fn fast_free_region_into(t: &Triangulation, p: u32, out: &mut FastRegion) -> Option<()> {
    let FastRegion {
        sources: srcs,
        curves,
        region,
        cycle,
    } = out;
    srcs.clear();
    curves.clear();
    let k = star_sources(t, p, srcs)?;
    if k == 3 {
        distinct(srcs)?;
    }
    let pts = t.points();
    let star = Star {
        t,
        sources: srcs,
        origin: pts.ef(p),
    };
    let diff = |a: u32, b: u32| {
        let (pa, pb) = (pts.ef(a), pts.ef(b));
        [pb[0] - pa[0], pb[1] - pa[1]]
    };
    // Tame points need no range check per circle (`circle_through_tame`).
    let tame = pts.all_tame();
    for (i, src) in srcs.iter().enumerate() {
        let th = src.through();
        let curve = match (src.ty, th) {
            (ty, &[a, b, c]) => {
                let q = |i| pts.approx(i);
                let g = if tame {
                    Some(circle_through_tame(q(p), q(a), q(b), q(c)))
                } else if [p, a, b, c].iter().all(|&i| pts.is_f64(i)) {
                    circle_through_f64(q(p), q(a), q(b), q(c))
                } else {
                    None
                };
                let g = g.unwrap_or_else(|| circle_through(star.point(a), diff(a, b), diff(a, c)));
                // a = -orient(a, b, c): the filter's sign, else exact.
                let turn =
                    g.a.sign()
                        .map(Sign::negate)
                        .unwrap_or_else(|| pts.orient(a, b, c));
                if turn == Sign::Zero {
                    return None; // a lateral half-plane: left to the exact path
                }
                // A disc when the triple turns left.
                if ty == ConstraintType::Radial {
                    ClipCurve::unplaced(g.negated(), turn, th)
                } else {
                    ClipCurve::unplaced(g, turn.negate(), th)
                }
            }
            (_, &[a, b]) => {
                let g = if tame {
                    line_through_tame(pts.approx(p), pts.approx(a), pts.approx(b))
                } else {
                    line_through(star.point(a), diff(a, b))
                };
                ClipCurve::unplaced(g, Sign::Zero, th)
            }
            _ => return None,
        };
        // Strictly positive at P (the origin), else P is on the boundary.
        let at_p = curve.g.c.sign().unwrap_or_else(|| star.sign(i, p));
        if at_p != Sign::Positive {
            return None;
        }
        curves.push(curve);
    }
    // The constraints left out of the clipping (`redundant`) get no centre
    // or radius. The others are clipped discs first, then the rest (disc
    // complements and half-planes), each group nearest first (an estimate
    // of the distance: an order only, never a decision), so starting from
    // the nearest disc: the discs' intersection is convex and the rest
    // carve it (about 4 % fewer instructions than one nearest-first order;
    // with the losing laterals left out, the nearest disc is a better start
    // than the smallest; callgrind on `bench free-region --n 20000`).
    let left_out = redundant(&star, curves, k);
    // Keys packed in a u64: the distance's bits (a non-negative f64 orders
    // as its bits, and its sign bit is free: set for the rest, so that they
    // follow the discs; the low 7 bits give way to the index, an order
    // only). One short insertion sort (8 keys per node on average) in place
    // of two library sorts: 0.13 k instructions fewer per node by callgrind,
    // about 3 % less time (`scripts/bench-pair.sh`). At most 3 · MAX_STAR
    // curves (`star_sources`), so the keys fit; past that the fast path
    // would step aside, not panic.
    const N: usize = 3 * MAX_STAR;
    const _: () = assert!(N <= 128);
    let mut keys: ArrayVec<u64, N> = ArrayVec::new();
    let mut discs = 0;
    for (i, c) in curves.iter_mut().enumerate() {
        if !left_out[i] {
            c.place()?;
            let disc = c.shape == Sign::Negative;
            let bits = c.distance_estimate().to_bits() & !0x7f;
            keys.try_push(bits | u64::from(!disc) << 63 | i as u64)
                .ok()?;
            discs += disc as usize;
        }
    }
    insertion_sort(&mut keys);
    let mut order: ArrayVec<usize, N> = keys.iter().map(|&key| (key & 0x7f) as usize).collect();
    let order = &mut order[..];
    // The start needs three known points (every lateral has them).
    let first = (0..discs).find(|&k| curves[order[k]].nknown == 3)?;
    order[..=first].rotate_right(1);
    clip_region_into(curves, order, &star, region)?;
    *cycle = region.cycle_around_origin(curves)?;
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::order::SplitMix64;
    use rug::Rational;

    /// n uniform points of the unit square (seeded) and their triangulation.
    fn uniform(seed: u64, n: usize) -> (Vec<[f64; 2]>, Triangulation) {
        use crate::geom::PointSet;
        let mut rng = SplitMix64(seed);
        let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
        let t = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
        (pts, t)
    }

    /// The static bounds of `circle_through_f64` enclose the exact
    /// coefficients (the same formulas in rationals), for well-shaped,
    /// nearly collinear and far-away triples.
    #[test]
    fn static_circle_coefficients_enclose_the_exact_ones() {
        let mut rng = SplitMix64(3);
        for n in 0..2000 {
            let scale = [1e-6, 1.0, 1e6][n % 3];
            let mut q = || [rng.next_f64() * scale, rng.next_f64() * scale];
            let (p, p1, p2) = (q(), q(), q());
            let p3 = if n % 2 == 0 {
                q()
            } else {
                // Nearly on the line p1 p2.
                let t = 0.37;
                [
                    p1[0] + t * (p2[0] - p1[0]),
                    p1[1] + t * (p2[1] - p1[1]) * (1.0 + 1e-12),
                ]
            };
            let g = circle_through_f64(p, p1, p2, p3).expect("in range");
            let r = |x: f64| Rational::from_f64(x).unwrap();
            let d = |u: [f64; 2], w: [f64; 2]| [r(w[0]) - r(u[0]), r(w[1]) - r(u[1])];
            let (d1, d2, d3) = (d(p, p1), d(p1, p2), d(p1, p3));
            let sq =
                |v: &[Rational; 2]| Rational::from(&v[0] * &v[0]) + Rational::from(&v[1] * &v[1]);
            let (l1, l2, l3) = (sq(&d1), sq(&d2), sq(&d3));
            let a = -(Rational::from(&d2[0] * &d3[1]) - Rational::from(&d2[1] * &d3[0]));
            let bx = Rational::from(&l2 * &d3[1]) - Rational::from(&d2[1] * &l3);
            let by = Rational::from(&d2[0] * &l3) - Rational::from(&l2 * &d3[0]);
            let c = Rational::from(&a * &l1)
                - (Rational::from(&bx * &d1[0]) + Rational::from(&by * &d1[1]));
            let two_a = Rational::from(&a * 2u32);
            let big_bx = bx - Rational::from(&two_a * &d1[0]);
            let big_by = by - Rational::from(&two_a * &d1[1]);
            for (name, approx, exact) in [
                ("a", g.a, &a),
                ("bx", g.bx, &big_bx),
                ("by", g.by, &big_by),
                ("c", g.c, &c),
            ] {
                let err = (r(approx.v) - exact).abs();
                assert!(
                    err <= r(approx.e),
                    "case {n}, {name}: {approx:?} vs {exact}"
                );
            }
        }
        // Out of the model's range: left to the running-error version.
        assert!(circle_through_f64([0.0; 2], [1e-200, 0.0], [0.0, 1.0], [1.0, 1.0]).is_none());
    }

    /// The static bounds of `line_through_tame` enclose the exact
    /// coefficients of orient(p1, p2, P + z), for lines at every scale,
    /// through P or nearly, and nearly degenerate ones.
    #[test]
    fn static_line_coefficients_enclose_the_exact_ones() {
        let mut rng = SplitMix64(4);
        let mut decided = [0; 2];
        for n in 0..3000 {
            let scale = [1e-6, 1.0, 1e6][n % 3];
            let mut q = || [rng.next_f64() * scale, rng.next_f64() * scale];
            let (mut p, p1, mut p2) = (q(), q(), q());
            match n % 4 {
                // P nearly on the line.
                1 => p = [0.5 * (p1[0] + p2[0]), 0.5 * (p1[1] + p2[1]) * (1.0 + 1e-15)],
                // A short segment.
                2 => p2 = [p1[0] * (1.0 + 1e-12), p1[1]],
                _ => {}
            }
            let g = line_through_tame(p, p1, p2);
            let r = |x: f64| Rational::from_f64(x).unwrap();
            let (d1, dir) = (
                [r(p1[0]) - r(p[0]), r(p1[1]) - r(p[1])],
                [r(p2[0]) - r(p1[0]), r(p2[1]) - r(p1[1])],
            );
            let c = Rational::from(&dir[1] * &d1[0]) - Rational::from(&dir[0] * &d1[1]);
            let bx = Rational::from(-&dir[1]);
            for (name, approx, exact) in [
                ("a", g.a, &Rational::new()),
                ("bx", g.bx, &bx),
                ("by", g.by, &dir[0]),
                ("c", g.c, &c),
            ] {
                let err = (r(approx.v) - exact).abs();
                assert!(
                    err <= r(approx.e),
                    "case {n}, {name}: {approx:?} vs {exact}"
                );
            }
            decided[usize::from(n % 4 == 1)] += usize::from(g.c.sign().is_some());
        }
        // Every sign at P is decided but some of those within 1e-15 of the
        // line.
        assert!(decided[0] == 2250 && decided[1] > 100, "{decided:?}");
    }

    /// The unchecked circles of a tame point set are the checked ones: the
    /// same nodes with one wild point added far away (so every circle is
    /// range-checked) get the same coefficients, bit for bit.
    #[test]
    fn tame_sets_skip_only_the_range_check() {
        use crate::geom::PointSet;
        let mut rng = SplitMix64(12);
        let mut pts: Vec<[f64; 2]> = (0..300).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
        let tame = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
        pts.push([1e-30, 1e6]); // 1e-30 < 2^-48: wild, and far from the rest
        let wild = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
        assert!(tame.points().all_tame() && !wild.points().all_tame());
        let mut same = 0;
        for p in 0..300 {
            let (Some(a), Some(b)) = (fast_free_region(&tame, p), fast_free_region(&wild, p))
            else {
                continue;
            };
            let bits = |c: &ClipCurve| {
                [c.g.a, c.g.bx, c.g.by, c.g.c].map(|e| (e.v.to_bits(), e.e.to_bits()))
            };
            // The same circle source (the far point may change the star,
            // and where its walk starts) has the same curve. (Lines have
            // a static version of their own, used only for tame sets:
            // `static_line_coefficients_enclose_the_exact_ones`.)
            for (s, x) in a.sources.iter().zip(&a.curves) {
                if s.n != 3 {
                    continue;
                }
                if let Some(i) = b.sources.iter().position(|t| t == s) {
                    assert_eq!(bits(x), bits(&b.curves[i]), "node {p}");
                    same += 1;
                }
            }
        }
        assert!(same > 2500, "{same}");
    }

    /// What `redundant` leaves out of the clipping never bounds the exact
    /// region (built from every constraint), and every rule fires often.
    #[test]
    fn left_out_constraints_never_bound_the_exact_region() {
        use crate::stability::free_region::free_region_exact;
        use crate::stability::RegionKind;
        let (pts, t) = uniform(8, 500);
        let (mut laterals, mut orientations, mut nodes) = (0, 0, 0);
        let mut reflex = 0;
        for p in 0..pts.len() as u32 {
            let Some(f) = fast_free_region(&t, p) else {
                continue;
            };
            let k = t.neighbours(p).len();
            let star = Star {
                t: &t,
                sources: &f.sources,
                origin: t.points().ef(p),
            };
            let left_out = redundant(&star, &f.curves, k);
            let exact = free_region_exact(&t, p, RegionKind::Free).unwrap();
            for piece in &exact.boundary {
                let c = &exact.constraints[piece.constraint.expect("a constraint")];
                let i = f
                    .sources
                    .iter()
                    .position(|s| s.ty == c.ty && s.through() == &c.through[..]);
                if k > 3 {
                    let i = i.expect("every constraint has its source");
                    assert!(
                        !left_out[i],
                        "node {p}: {:?} bounds the region",
                        f.sources[i]
                    );
                }
            }
            for (s, &out) in f.sources.iter().zip(&left_out) {
                laterals += usize::from(out && s.ty == ConstraintType::Lateral);
                orientations += usize::from(out && s.ty == ConstraintType::Orientation);
            }
            reflex += (0..k.min(f.curves.len()))
                .filter(|&j| left_out[j] && f.curves[j].shape == Sign::Positive)
                .count();
            nodes += 1;
        }
        assert!(nodes > 400, "{nodes}");
        assert!(
            laterals > nodes && orientations > 5 * nodes,
            "{laterals} {orientations}"
        );
        // About one reflex lateral in two nodes (256 of 481 here).
        assert!(4 * reflex > nodes && reflex < laterals, "{reflex}");
    }

    /// A region written over storage that held other nodes' regions (or a
    /// failed attempt) is the region built from scratch: the same sources,
    /// curves, vertices and cycles.
    #[test]
    fn regions_written_over_old_ones_equal_fresh_ones() {
        let (pts, t) = uniform(11, 300);
        let mut reused = FastRegion::default();
        let (mut fast, mut failed) = (0, 0);
        // Every node twice, in an order that mixes degrees and failures.
        for step in 0..2 * pts.len() as u32 {
            let p = (step * 97) % pts.len() as u32;
            let fresh = fast_free_region(&t, p);
            let ok = fast_free_region_into(&t, p, &mut reused);
            assert_eq!(ok.is_some(), fresh.is_some(), "node {p}");
            let Some(f) = fresh else {
                failed += 1;
                continue;
            };
            fast += 1;
            assert_eq!(reused.sources, f.sources);
            assert_eq!(reused.cycle, f.cycle);
            assert_eq!(format!("{:?}", reused.curves), format!("{:?}", f.curves));
            let keys = |r: &ClipRegion| r.vertices.iter().map(|v| v.key).collect::<Vec<_>>();
            assert_eq!(keys(&reused.region), keys(&f.region));
            assert_eq!(reused.region.cycle_count(), f.region.cycle_count());
            assert!(reused.region.cycles().eq(f.region.cycles()));
        }
        // Hull nodes and their like fail; almost all others succeed.
        assert!(failed > 0 && fast > 500, "{fast} {failed}");
    }

    /// P's cycle found by the cycles' boxes is the one the ray from P
    /// finds, at nodes whose region has several cycles.
    #[test]
    fn the_cycle_whose_box_alone_holds_p_is_the_one_round_p() {
        let (pts, t) = uniform(5, 2000);
        let (mut several, mut by_box) = (0, 0);
        for p in 0..pts.len() as u32 {
            let Some(f) = fast_free_region(&t, p) else {
                continue;
            };
            let r = &f.region;
            if r.cycle_count() < 2 {
                continue;
            }
            several += 1;
            let ray = r.cycle_around(&f.curves, &[Ef::exact(0.0); 2]);
            assert_eq!(Some(f.cycle), ray, "node {p}");
            let boxes = r.cycles().map(crate::geom::clip::pieces_box);
            let holders =
                boxes.filter(|b| b[0] <= 0.0 && b[1] <= 0.0 && b[2] >= 0.0 && b[3] >= 0.0);
            by_box += usize::from(holders.count() == 1);
        }
        // 85 of 2000 nodes have several cycles; the boxes settle all 85.
        assert!(several > 50 && 2 * by_box > several, "{several} {by_box}");
    }
}
