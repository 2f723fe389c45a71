//! Float-first construction of a bounded open set {q : g_i(q) > 0}, one
//! curve at a time: the fast path in front of the exact construction of
//! [`super::region`].
//!
//! The region starts as one disc and is clipped by each further curve g:
//! 1. every boundary piece (an open arc of curve c from vertex u to vertex
//!    w, travelled with the region on its left) is cut where g crosses it;
//!    the sign of g on each sub-piece is the sign at an end that is not on
//!    g, else the sign of ∇g·t_c there (t_c the travel tangent of c), and
//!    it flips at every crossing (two distinct curves cross transversally
//!    at a simple root); sub-pieces with g > 0 stay;
//! 2. the "events" of g (its crossings with the boundary, and the boundary
//!    vertices it passes through) are sorted along g; the part of g after
//!    an event lies inside the old region iff its tangent t_g points into
//!    the region there: left of t_c at a crossing (∇g·t_c < 0), inside the
//!    sector counter-clockwise from the outgoing to the reversed incoming
//!    tangent at a vertex; those parts of g become new pieces;
//! 3. every vertex must then have one incoming and one outgoing piece.
//!
//! Vertices stay symbolic: a known input point, or root r of a named pair
//! of curves (in the order [`ApproxCircle::meet`] and
//! `GCircle::intersect` share). Every decision is an [`Ef`] sign, exact
//! when decided, or the caller's exact sign at a known input point. When a
//! decision is beyond the filter, or the configuration is one this fast
//! path does not handle (tangency, three curves through a computed point,
//! a vertex on two passes of the boundary, a curve that meets the
//! boundary nowhere but might lie inside the region), the construction
//! returns `None` and the caller falls back to the exact construction.
//!
//! A curve whose points all lie outside a certified bounding box of the
//! region is redundant (the box, convex, is on one side of the curve, and
//! the reference point, inside the region, is on the positive side): it is
//! skipped in O(1), which with curves applied nearest first is the common
//! case. `proofs/free-region.md`, section "Float-first construction".

use super::approx::apart;
use super::gcircle::{ApproxCircle, ApproxMeet};
use crate::exact::filter::U;
use crate::exact::{Ef, Sign};
use arrayvec::ArrayVec;
use std::hint::select_unpredictable;

/// A curve for clipping, in coordinates where the reference point (the
/// node P) is the origin.
#[derive(Clone, Copy, Debug)]
pub struct ClipCurve {
    pub g: ApproxCircle,
    /// Exact sign of the |q|² coefficient: `Negative` a disc, `Positive`
    /// the complement of a disc, `Zero` a half-plane.
    pub shape: Sign,
    /// Input points the curve passes through (by definition, not by test).
    pub known: [u32; 3],
    pub nknown: u8,
    /// Whether the fields below are set (always for a line).
    placed: bool,
    /// Centre and squared radius of a circle, enclosed; the centre's box
    /// [x_lo, x_hi, y_lo, y_hi] and r²'s bounds for box tests.
    centre: [Ef; 2],
    r2: Ef,
    cbox: [f64; 4],
    r2b: [f64; 2],
    /// The circle's box [x_lo, y_lo, x_hi, y_hi] (centre ∓ r, rounded
    /// outwards): the extreme points an arc box may need.
    ext: [f64; 4],
    /// [`ClipCurve::distance_estimate`] of a circle.
    distance: f64,
}

impl ClipCurve {
    /// `None` when the filter cannot place the centre of a circle.
    pub fn new(g: ApproxCircle, shape: Sign, known: &[u32]) -> Option<ClipCurve> {
        let mut c = ClipCurve::unplaced(g, shape, known);
        c.place()?;
        Some(c)
    }

    /// The curve without its centre and radius, for a constraint that is
    /// evaluated but never clipped with (`place` adds them).
    pub fn unplaced(mut g: ApproxCircle, shape: Sign, known: &[u32]) -> ClipCurve {
        if shape == Sign::Zero {
            // The exact sign of α is 0: α is 0, whatever its enclosure says.
            g.a = Ef::exact(0.0);
        }
        let mut ids = [u32::MAX; 3];
        ids[..known.len()].copy_from_slice(known);
        let zero = Ef::exact(0.0);
        ClipCurve {
            g,
            shape,
            known: ids,
            nknown: known.len() as u8,
            placed: shape == Sign::Zero,
            centre: [zero; 2],
            r2: zero,
            cbox: [0.0; 4],
            r2b: [0.0; 2],
            ext: [0.0; 4],
            distance: 0.0,
        }
    }

    /// Encloses a circle's centre and squared radius, and their boxes;
    /// `None` when the filter cannot (or cannot show r² > 0).
    ///
    /// The circle's box needs only an upper bound of r, in plain f64: with
    /// r² ≤ h = `r2b[1]`, √h is rounded once (correctly rounded: within a
    /// relative u), so √h·(1 + 2u) ≥ r once its own product's rounding is
    /// covered; each side of the box is then the centre's box moved out by
    /// it, rounded outwards by `down` and `up` (a relative 4u, plus the
    /// underflow floor).
    ///
    /// Always inlined (with `centre_and_radius2`) into the placement loop:
    /// out of line, one curve's division and square roots could not
    /// overlap the next curve's (inlined against out of line: median pair
    /// ratio 0.97, `scripts/bench-pair.sh`).
    #[inline(always)]
    pub fn place(&mut self) -> Option<()> {
        if self.placed {
            return Some(());
        }
        let (centre, r2) = self.g.centre_and_radius2()?;
        let ((xl, xh), (yl, yh), (rl, rh)) = (bounds(centre[0]), bounds(centre[1]), bounds(r2));
        self.cbox = [xl, xh, yl, yh];
        self.r2b = [rl, rh];
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN must fail too
        if !(self.r2b[0] > 0.0 && self.r2b[1].is_finite()) {
            return None;
        }
        let r = self.r2b[1].sqrt() * (1.0 + 2.0 * U);
        let [xl, xh, yl, yh] = self.cbox;
        self.ext = [down(xl - r), down(yl - r), up(xh + r), up(yh + r)];
        let m2 = centre[0].v * centre[0].v + centre[1].v * centre[1].v;
        self.distance = (m2.sqrt() - r).abs();
        (self.centre, self.r2, self.placed) = (centre, r2, true);
        Some(())
    }

    /// An estimate of the distance from the origin to the curve (an order
    /// only, never a decision): | |m| - r | for a circle (r the upper bound
    /// of the box, whose square root `place` takes anyway), |g(0)|/|∇g| for
    /// a line.
    pub fn distance_estimate(&self) -> f64 {
        debug_assert!(self.placed);
        if self.shape == Sign::Zero {
            return self.g.c.v.abs() / self.g.bx.v.hypot(self.g.by.v);
        }
        self.distance
    }

    /// The enclosed centre and squared radius of a circle (`None` for a line).
    pub fn circle(&self) -> Option<([Ef; 2], Ef)> {
        match (self.shape, self.placed) {
            (Sign::Zero, _) => None,
            (_, true) => Some((self.centre, self.r2)),
            (_, false) => self.g.centre_and_radius2(),
        }
    }

    /// Whether the curve passes through input point `id` by definition.
    /// Unused slots hold `u32::MAX`, never an input point's index; three
    /// comparisons, no loop (an early exit here is a branch mispredicted
    /// about as often as taken).
    #[inline]
    pub fn knows(&self, id: u32) -> bool {
        let k = &self.known;
        (id != u32::MAX) & ((k[0] == id) | (k[1] == id) | (k[2] == id))
    }

    pub fn known_ids(&self) -> &[u32] {
        &self.known[..self.nknown as usize]
    }

    /// Travel tangent at z: ∇g turned clockwise, (∂g/∂y, -∂g/∂x), so that
    /// g > 0 lies on its left.
    fn tangent(&self, z: &[Ef; 2]) -> [Ef; 2] {
        let two_a = self.g.a.twice();
        let gx = two_a * z[0] + self.g.bx;
        let gy = two_a * z[1] + self.g.by;
        [gy, -gx]
    }

    /// Whether z lies strictly between u and w along the direction of
    /// travel (the three points on the curve, u ≠ w); `None` if undecided.
    /// Always inlined: small, and called per candidate crossing.
    #[inline(always)]
    fn between(&self, u: &[Ef; 2], z: &[Ef; 2], w: &[Ef; 2]) -> Option<bool> {
        if self.shape == Sign::Zero {
            let t = self.tangent(u);
            let key = |p: &[Ef; 2]| p[0] * t[0] + p[1] * t[1];
            let (ku, kz, kw) = (key(u), key(z), key(w));
            return Some(positive(kz - ku)? && positive(kw - kz)?);
        }
        // The chord u → w cuts the circle in two arcs: the one travelled
        // counter-clockwise from u to w lies to the right of the chord, so
        // for z on the circle (≠ u, w) the test is the sign of
        // (w - u) × (z - u): negative for a disc (travelled counter-
        // clockwise), positive for a complement (clockwise). No centre, so
        // no loss for a nearly straight circle.
        let turn = cross(&[w[0] - u[0], w[1] - u[1]], &[z[0] - u[0], z[1] - u[1]]);
        let right = positive(-turn)?;
        Some(if self.shape == Sign::Negative {
            right
        } else {
            !right
        })
    }

    /// Whether the curve certainly misses the closed box (`sign_off`).
    fn misses(&self, b: &[f64; 4]) -> bool {
        self.sign_off(b).is_some()
    }

    /// The sign of g on the closed box when the curve certainly misses it:
    /// a line with the whole box strictly on one side (the sign of g at
    /// the box's midpoint); a circle whose centre is farther from the box
    /// than the radius (g = a(|q - m|² - r²) has the sign of a, which is
    /// the shape's) or whose disc holds the whole box (the opposite sign).
    /// Bounds are rounded outwards at every step. Always inlined into its
    /// two callers in `Clipper::clip`, which run it per clip and per piece.
    #[inline(always)]
    fn sign_off(&self, b: &[f64; 4]) -> Option<Sign> {
        debug_assert!(self.placed);
        if self.shape == Sign::Zero {
            // g = β·q + γ varies over the box by at most |β_x|h_x + |β_y|h_y
            // round any point m of it (h: the largest offsets from m), so
            // it keeps one sign there when |g(m)| is larger. m is any f64
            // point (the computed midpoint); each offset is rounded up by
            // a relative 4u, the sum by 8u, |g(m)|'s lower end down by 2u.
            let (bx, by, c) = (self.g.bx, self.g.by, self.g.c);
            let (mx, my) = (0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
            let up = 1.0 + 4.0 * U;
            let (hx, hy) = (
                (mx - b[0]).max(b[2] - mx) * up,
                (my - b[1]).max(b[3] - my) * up,
            );
            let at = bx * Ef::exact(mx) + by * Ef::exact(my) + c;
            let spread = ((bx.v.abs() + bx.e) * hx + (by.v.abs() + by.e) * hy) * (1.0 + 8.0 * U);
            let off = (at.v.abs() - at.radius()) * (1.0 - 2.0 * U) > spread + ETA_BOX;
            let sign = select_unpredictable(at.v > 0.0, Sign::Positive, Sign::Negative);
            return off.then_some(sign);
        }
        // Every quantity below is a sum of non-negative terms, each one
        // rounding of an exact difference of f64 numbers squared: within a
        // relative 4u of its value, so a factor (1 ∓ 2^-40) bounds it.
        let [xl, xh, yl, yh] = self.cbox;
        // Plain selects, no branches: which side wins depends on the data
        // (a mispredicted branch costs more than both sides). A distance
        // of interval [cl, ch] to [lo, hi] is the larger of lo - ch and
        // cl - hi when one is positive (at most one is), else 0.
        let max = |x: f64, y: f64| if x > y { x } else { y };
        let near = |cl: f64, ch: f64, lo: f64, hi: f64| max(max(lo - ch, cl - hi), 0.0);
        let far = |cl: f64, ch: f64, lo: f64, hi: f64| max(ch - lo, hi - cl);
        let (nx, ny) = (near(xl, xh, b[0], b[2]), near(yl, yh, b[1], b[3]));
        let near2 = (nx * nx + ny * ny) * (1.0 - SLACK);
        let (fx, fy) = (far(xl, xh, b[0], b[2]), far(yl, yh, b[1], b[3]));
        let far2 = (fx * fx + fy * fy) * (1.0 + SLACK) + ETA_BOX;
        let (outside, inside) = (near2 > self.r2b[1], far2 < self.r2b[0]);
        let sign = select_unpredictable(outside, self.shape, self.shape.negate());
        (outside | inside).then_some(sign)
    }
}

/// Relative slack of the box tests (far above their few roundings).
const SLACK: f64 = 1.0 / (1u64 << 40) as f64;
/// Absolute slack for underflowing squares.
const ETA_BOX: f64 = 1e-300;

/// Certified lower and upper bounds of x at once: v ∓ w with one width
/// w = radius + 4u|v| + η (`Ef::radius`). Each bound is one rounded
/// addition, within u|v| + u·w of v ∓ w; w's two roundings lose at most a
/// relative 2u of it. So v - w, rounded, is at most v - w(1 - u) + u|v|
/// ≤ v - radius(1 - 3u) - 2u|v|, and the radius's own margin (a relative
/// 2^-20 over the filter's bound, `proofs/filter.md`) covers the 3u; η
/// covers an underflowing 4u|v|. Two operations per bound after the
/// shared width, where rounding each bound outwards apart (`down`, `up`)
/// takes five.
#[inline]
fn bounds(x: Ef) -> (f64, f64) {
    let w = x.radius() + x.v.abs() * (4.0 * U) + ETA_BOX;
    (x.v - w, x.v + w)
}

/// t, the rounded result of one addition or subtraction, moved down past
/// its exact value: a relative 4u covers that rounding and this one's.
fn down(t: f64) -> f64 {
    t - t.abs() * (4.0 * U) - ETA_BOX
}

/// t moved up past its exact value (as `down`).
fn up(t: f64) -> f64 {
    t + t.abs() * (4.0 * U) + ETA_BOX
}

fn positive(x: Ef) -> Option<bool> {
    match x.sign()? {
        Sign::Positive => Some(true),
        Sign::Negative => Some(false),
        Sign::Zero => None,
    }
}

fn cross(a: &[Ef; 2], b: &[Ef; 2]) -> Ef {
    a[0] * b[1] - a[1] * b[0]
}

fn dot(a: &[Ef; 2], b: &[Ef; 2]) -> Ef {
    a[0] * b[0] + a[1] * b[1]
}

/// Whether direction z, and whether direction -z, lies strictly inside the
/// open counter-clockwise sector from direction a to direction b, given
/// az = [a × z > 0] and zb = [z × b > 0] (both decided non-zero: z along
/// neither); `None` if undecided or if a and b point the same way. For -z
/// both crosses change sign: one set of products serves both.
fn ccw_sector_both(a: &[Ef; 2], b: &[Ef; 2], az: bool, zb: bool) -> Option<(bool, bool)> {
    match cross(a, b).sign()? {
        Sign::Positive => Some((az && zb, !az && !zb)),
        Sign::Negative => Some((az || zb, !az || !zb)),
        // Opposite directions: the sector is the half-plane left of a.
        Sign::Zero => positive(-dot(a, b))
            .filter(|&opposite| opposite)
            .map(|_| (az, !az)),
    }
}

/// A sign as two flags, set only when the filter decides it (as
/// [`Ef::sign`], an exact zero counting as undecided): for combining signs
/// with bitwise operations instead of branches.
#[derive(Clone, Copy)]
struct Decided {
    pos: bool,
    neg: bool,
}

impl Decided {
    #[inline]
    fn of(x: Ef) -> Decided {
        let t = x.radius();
        Decided {
            pos: x.v > t,
            neg: -x.v > t,
        }
    }

    fn known(self) -> bool {
        self.pos | self.neg
    }

    fn not(self) -> Decided {
        Decided {
            pos: self.neg,
            neg: self.pos,
        }
    }
}

/// What a vertex is, exactly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VertexKey {
    /// An input point.
    Known(u32),
    /// Root `root` of `ApproxCircle::meet(curves[first], curves[second])`
    /// (and of `GCircle::intersect` in the same order).
    Meet { first: u32, second: u32, root: u8 },
}

#[derive(Clone, Copy, Debug)]
pub struct ClipVertex {
    pub key: VertexKey,
    /// Enclosed coordinates, relative to the reference point.
    pub z: [Ef; 2],
    /// Its certified box [x_lo, y_lo, x_hi, y_hi].
    bbox: [f64; 4],
}

/// An open arc of `curve` from vertex `from` to vertex `to`, travelled
/// with the region on its left.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipPiece {
    pub curve: u32,
    pub from: u32,
    pub to: u32,
    /// A certified box around the arc.
    pub bbox: [f64; 4],
}

/// The union of the pieces' certified boxes, [x_min, y_min, x_max, y_max]:
/// a box around the curve they make up (and around the region a cycle of
/// them bounds).
pub fn pieces_box(pieces: &[ClipPiece]) -> [f64; 4] {
    pieces.iter().fold(EMPTY_BOX, |b, p| union(b, &p.bbox))
}

/// The union of two boxes [x_min, y_min, x_max, y_max], by plain
/// comparisons (not f64::min, which also handles NaN): the clipper's
/// boxes are finite (vertex boxes checked at `add_vertex`, arc boxes at
/// `arc_box`).
fn union(a: [f64; 4], b: &[f64; 4]) -> [f64; 4] {
    let (lo, hi) = (
        |x: f64, y: f64| if y < x { y } else { x },
        |x: f64, y: f64| if y > x { y } else { x },
    );
    [
        lo(a[0], b[0]),
        lo(a[1], b[1]),
        hi(a[2], b[2]),
        hi(a[3], b[3]),
    ]
}

/// Whether all four bounds of a box are finite (NaN, ±inf and inf - inf
/// all fail; an overflowing difference fails too, harmlessly).
fn finite(b: &[f64; 4]) -> bool {
    ((b[2] - b[0]) + (b[3] - b[1])).is_finite()
}

/// What the caller knows exactly about its input points.
pub trait KnownPoints {
    /// Input point `id` relative to the reference point, enclosed.
    fn point(&self, id: u32) -> [Ef; 2];
    /// The exact sign of curve `c` at input point `id`.
    fn sign(&self, c: usize, id: u32) -> Sign;
}

/// The result: every boundary cycle, counter-clockwise round its
/// component when the region has no holes. The cycles lie end to end in
/// one list (cycle k is `pieces[ends[k - 1]..ends[k]]`), so that a region
/// written over an old one reuses its storage (`clip_region_into`).
#[derive(Clone, Debug, Default)]
pub struct ClipRegion {
    pub vertices: Vec<ClipVertex>,
    pieces: Vec<ClipPiece>,
    ends: Vec<u32>,
}

/// Capacities of the clipper's working storage, which lives on the stack
/// (no allocation per node): vertices, boundary pieces, applied curves.
/// Past them the fast path steps aside (`None`).
const VMAX: usize = 64;
const PMAX: usize = 48;
const AMAX: usize = 96;

struct Clipper<'a, K: KnownPoints> {
    curves: &'a [ClipCurve],
    known: &'a K,
    vertices: ArrayVec<ClipVertex, VMAX>,
    /// The boundary pieces are `bufs[live]`; a clip fills the other buffer
    /// and then makes it live (no copy).
    bufs: [ArrayVec<ClipPiece, PMAX>; 2],
    live: usize,
    /// Per vertex on the boundary: the piece arriving and the piece
    /// leaving (`relink`; other vertices' entries are stale).
    inc: [u32; VMAX],
    out: [u32; VMAX],
    bbox: [f64; 4],
    /// The box of the pieces kept so far by the clip in progress.
    next_box: [f64; 4],
    applied: ArrayVec<u32, AMAX>,
    /// Scratch: signs of the clipping curve at the vertices, its events;
    /// at a vertex on it, its sign along the arriving and leaving pieces.
    signs: [Sign; VMAX],
    along: [[Sign; 2]; VMAX],
    events: ArrayVec<Event, VMAX>,
}

const NONE: u32 = u32::MAX;

/// The box of nothing, [x_min, y_min, x_max, y_max]: every union grows it.
const EMPTY_BOX: [f64; 4] = [
    f64::INFINITY,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NEG_INFINITY,
];

/// Up to two common points of two curves, or crossings of a curve with a
/// piece: vertex key and point.
struct Crossings {
    at: [(VertexKey, [Ef; 2]); 2],
    n: usize,
}

impl Default for Crossings {
    fn default() -> Crossings {
        let none = (VertexKey::Known(u32::MAX), [Ef::exact(0.0); 2]);
        Crossings {
            at: [none; 2],
            n: 0,
        }
    }
}

/// One event of the clipping curve: a boundary vertex on it, or a crossing.
#[derive(Clone, Copy)]
struct Event {
    vertex: u32,
    inside_before: bool,
    inside_after: bool,
}

/// The region {g_i > 0 for every i in `order`}, starting from the disc
/// `order[0]` (three known points, `Negative` shape); every curve must be
/// certainly positive at the origin (the caller checks). `None` when the
/// fast path cannot decide (see the module documentation).
pub fn clip_region<K: KnownPoints>(
    curves: &[ClipCurve],
    order: &[usize],
    known: &K,
) -> Option<ClipRegion> {
    let mut out = ClipRegion::default();
    clip_region_into(curves, order, known, &mut out)?;
    Some(out)
}

/// [`clip_region`] written over `out`, whose storage it reuses; on `None`
/// its contents are unspecified. Always inlined into its one hot caller (the
/// float-first free region): out of line it costs 2 % more instructions.
#[inline(always)]
pub fn clip_region_into<K: KnownPoints>(
    curves: &[ClipCurve],
    order: &[usize],
    known: &K,
    out: &mut ClipRegion,
) -> Option<()> {
    let (&first, rest) = order.split_first()?;
    let mut c = Clipper::new(curves, known);
    c.start(first)?;
    // Scratch for the clips, made once (each write precedes its read).
    let (mut common, mut xs) = (Crossings::default(), Crossings::default());
    for &g in rest {
        c.clip(g, &mut common, &mut xs)?;
    }
    c.finish(out)
}

impl<'a, K: KnownPoints> Clipper<'a, K> {
    /// An empty clipper over these curves.
    fn new(curves: &'a [ClipCurve], known: &'a K) -> Self {
        Clipper {
            curves,
            known,
            vertices: ArrayVec::new(),
            bufs: [ArrayVec::new(), ArrayVec::new()],
            live: 0,
            inc: [NONE; VMAX],
            out: [NONE; VMAX],
            bbox: [0.0; 4],
            next_box: EMPTY_BOX,
            applied: ArrayVec::new(),
            signs: [Sign::Zero; VMAX],
            along: [[Sign::Zero; 2]; VMAX],
            events: ArrayVec::new(),
        }
    }

    /// `None` past the capacity.
    fn add_vertex(&mut self, key: VertexKey, z: [Ef; 2]) -> Option<u32> {
        let ((xl, xh), (yl, yh)) = (bounds(z[0]), bounds(z[1]));
        let bbox = [xl, yl, xh, yh];
        if !finite(&bbox) {
            return None;
        }
        self.vertices.try_push(ClipVertex { key, z, bbox }).ok()?;
        Some((self.vertices.len() - 1) as u32)
    }

    /// The boundary pieces.
    fn pieces(&self) -> &[ClipPiece] {
        &self.bufs[self.live]
    }

    /// The disc of curve `i`, cut at its three known points in travel order.
    fn start(&mut self, i: usize) -> Option<()> {
        let cur = &self.curves[i];
        if cur.shape != Sign::Negative || cur.nknown != 3 {
            return None;
        }
        let ids = cur.known;
        let pts = ids.map(|id| self.known.point(id));
        let order = if cur.between(&pts[0], &pts[1], &pts[2])? {
            [0, 1, 2]
        } else {
            [0, 2, 1]
        };
        let mut vs = [0u32; 3];
        for (v, k) in vs.iter_mut().zip(order) {
            *v = self.add_vertex(VertexKey::Known(ids[k]), pts[k])?;
        }
        for k in 0..3 {
            let (from, to) = (vs[k], vs[(k + 1) % 3]);
            let bbox = self.arc_box(i, from, to)?;
            self.bufs[self.live].push(ClipPiece {
                curve: i as u32,
                from,
                to,
                bbox,
            });
        }
        self.applied.try_push(i as u32).ok()?;
        self.relink()?;
        self.bbox = pieces_box(self.pieces());
        Some(())
    }

    /// Rebuilds the incoming / outgoing maps of the boundary's vertices
    /// (entries of other vertices are stale, and never read); `None` when
    /// some vertex has two of either (a pinch) or a piece dangles. The
    /// vertices on the boundary as starts and as ends are two sets of bits
    /// (VMAX = 64): a repeat is a bit already set, and no piece dangles
    /// iff the two sets are equal. One pass, no branch on the data.
    fn relink(&mut self) -> Option<()> {
        const _: () = assert!(VMAX <= 64);
        let (mut starts, mut ends, mut repeat) = (0u64, 0u64, 0u64);
        for (k, p) in self.bufs[self.live].iter().enumerate() {
            let (f, t) = (p.from as usize, p.to as usize);
            self.out[f] = k as u32;
            self.inc[t] = k as u32;
            let (bf, bt) = (1u64 << f, 1u64 << t);
            repeat |= (starts & bf) | (ends & bt);
            starts |= bf;
            ends |= bt;
        }
        (repeat == 0 && starts == ends).then_some(())
    }

    /// The sign of curve g at vertex v: zero for a known point the curve
    /// passes through, else non-zero (a zero elsewhere is degenerate).
    fn vertex_sign(&self, g: usize, v: u32) -> Option<Sign> {
        let vx = &self.vertices[v as usize];
        let cur = &self.curves[g];
        if let VertexKey::Known(id) = vx.key {
            if cur.knows(id) {
                return Some(Sign::Zero);
            }
            let s = cur
                .g
                .sign_at(&vx.z)
                .unwrap_or_else(|| self.known.sign(g, id));
            return (s != Sign::Zero).then_some(s);
        }
        cur.g.sign_at(&vx.z).filter(|&s| s != Sign::Zero)
    }

    /// The common points of curves g and c, with their vertex keys (roots
    /// numbered as by `meet(g, c)`). A known point on both is one of them
    /// by definition; two such points are both (two different curves meet
    /// in at most two points, and cross at each), and one leaves the other
    /// to `meet_again` (no square root). `None` when undecided.
    fn common_points(&self, g: usize, c: usize, out: &mut Crossings) -> Option<()> {
        let (gc, cc) = (&self.curves[g], &self.curves[c]);
        let meet = |r: u8| VertexKey::Meet {
            first: g as u32,
            second: c as u32,
            root: r,
        };
        // The known points on both, compacted without branches (at most
        // two for different curves).
        let (mut shared, mut ns) = ([0u32; 3], 0);
        for id in gc.known {
            shared[ns] = id;
            ns += cc.knows(id) as usize;
        }
        if ns > 2 {
            return None;
        }
        let known = |id: u32| (VertexKey::Known(id), self.known.point(id));
        out.n = 0;
        match ns {
            0 => match gc.g.meet(&cc.g) {
                ApproxMeet::Disjoint => {}
                ApproxMeet::Unknown => return None,
                ApproxMeet::Points(pts, n) => {
                    out.at = [(meet(0), pts[0]), (meet(1), pts[1])];
                    out.n = n;
                }
            },
            1 => {
                let k = known(shared[0]);
                out.at[0] = k;
                if gc.shape == Sign::Zero && cc.shape == Sign::Zero {
                    // Two different lines through k meet only there.
                    out.n = 1;
                    return gc.g.differs_from(&cc.g).then_some(());
                }
                let (z, r) = gc.g.meet_again(&cc.g, &k.1)?;
                out.at[1] = (meet(r), z);
                out.n = 2;
            }
            _ => {
                let (k1, k2) = (known(shared[0]), known(shared[1]));
                if !(apart(&k1.1, &k2.1) && gc.g.differs_from(&cc.g)) {
                    return None;
                }
                out.at = [k1, k2];
                out.n = 2;
            }
        }
        Some(())
    }

    /// The interior crossings of curve g with piece p (at most two), in
    /// travel order, into `out` (filled in place: a struct this size, built
    /// and returned for every piece, stalls on its own stores); `common`
    /// is scratch; g does not certainly miss the piece's box (`sign_off`).
    /// `odd`: whether g's sign just after the piece's start
    /// differs from its sign just before its end (the parity of the
    /// crossings, which the caller checks against them). `on_g`: whether
    /// each end is on g, i.e. g's sign there is zero: an input point g
    /// passes through (`vertex_sign`), and so an input point on both
    /// curves (a piece's curve passes through every input point that ends
    /// it: such a vertex is made only where both curves pass, and pieces
    /// end only at their curve's vertices).
    ///
    /// An end of the piece that is an input point on both curves is one of
    /// their at most two common points (two distinct curves; the same one
    /// twice has a zero tangent sign there, which the caller has refused):
    /// so the piece has at most one interior crossing, none when both ends
    /// are such points, and then the parity alone tells whether it has one
    /// (no common points computed when it has none).
    fn crossings(
        &self,
        g: usize,
        p: &ClipPiece,
        odd: bool,
        on_g: (bool, bool),
        common: &mut Crossings,
        out: &mut Crossings,
    ) -> Option<()> {
        let c = p.curve as usize;
        out.n = 0;
        let cc = &self.curves[c];
        let (gc, u, w) = (
            &self.curves[g],
            &self.vertices[p.from as usize],
            &self.vertices[p.to as usize],
        );
        debug_assert!({
            let shared = |v: &ClipVertex| match v.key {
                VertexKey::Known(id) => gc.knows(id) & cc.knows(id),
                VertexKey::Meet { .. } => false,
            };
            (shared(u), shared(w)) == on_g
        });
        let (at_from, at_to) = on_g;
        if (at_from & at_to) | ((at_from | at_to) & !odd) {
            return Some(());
        }
        self.common_points(g, c, common)?;
        // With one end on g (so at_from ≠ at_to here) and odd parity, the
        // piece has exactly one interior crossing, and the common point
        // that is not that end is the only candidate: it is the crossing.
        let sure = at_from | at_to;
        for &(key, z) in &common.at[..common.n] {
            if key == u.key || key == w.key {
                continue; // an end of the piece, on g: seen as a vertex event
            }
            // Outside the piece's box, certainly not on the piece.
            let (b, (xl, xh), (yl, yh)) = (&p.bbox, bounds(z[0]), bounds(z[1]));
            if !sure & ((xh < b[0]) | (yh < b[1]) | (xl > b[2]) | (yl > b[3])) {
                continue;
            }
            if !apart(&z, &u.z) || !apart(&z, &w.z) {
                return None;
            }
            debug_assert!(!sure || cc.between(&u.z, &z, &w.z) != Some(false));
            if sure || cc.between(&u.z, &z, &w.z)? {
                out.at[out.n] = (key, z);
                out.n += 1;
            }
        }
        if out.n == 2 && !cc.between(&u.z, &out.at[0].1, &out.at[1].1)? {
            out.at.swap(0, 1);
        }
        Some(())
    }

    /// Whether the tangent of g at boundary vertex v (on g) points into the
    /// region backwards and forwards: (inside before, inside after); and
    /// the signs of ∇g·t_c there for the pieces arriving and leaving (the
    /// sign of g along each near v). With t_g = (∂_y g, -∂_x g) the
    /// gradient is (-t_g,y, t_g,x), so ∇g·t_c = t_g × t_c: the sector test's
    /// crosses d_out × t_g and t_g × (-d_in) are those signs, negated.
    fn points_inside(&self, g: usize, v: u32) -> Option<(bool, bool, Sign, Sign)> {
        let z = &self.vertices[v as usize].z;
        let (pin, pout) = (
            &self.pieces()[self.inc[v as usize] as usize],
            &self.pieces()[self.out[v as usize] as usize],
        );
        let d_out = self.curves[pout.curve as usize].tangent(z);
        let t = self.curves[g].tangent(z);
        let along = |crossed: bool| {
            if crossed {
                Sign::Negative
            } else {
                Sign::Positive
            }
        };
        if pin.curve == pout.curve {
            // A vertex inside one curve's run: the half-plane left of it.
            let after = positive(cross(&d_out, &t))?;
            return Some((!after, after, along(after), along(after)));
        }
        let d_in = self.curves[pin.curve as usize].tangent(z);
        let back = [-d_in[0], -d_in[1]];
        let (az, zb) = (positive(cross(&d_out, &t))?, positive(cross(&t, &back))?);
        let (after, before) = ccw_sector_both(&d_out, &back, az, zb)?;
        Some((before, after, along(zb), along(az)))
    }

    /// Clips the region by curve g; `common` and `xs` are scratch.
    fn clip(&mut self, g: usize, common: &mut Crossings, xs: &mut Crossings) -> Option<()> {
        let cur = &self.curves[g];
        if cur.misses(&self.bbox) {
            return Some(()); // positive on the whole box
        }
        // The pieces whose boxes g misses, with its sign on each: the sign
        // at both ends too (a piece's box holds its ends' boxes).
        let (old, new) = (self.live, 1 - self.live);
        let mut off = [None; PMAX];
        for (o, p) in off.iter_mut().zip(&self.bufs[old]) {
            *o = cur.sign_off(&p.bbox);
        }
        // Signs of g at the boundary vertices (each starts one piece, and
        // ends the piece `inc` names): from a missed box, else evaluated;
        // a vertex on g is an event.
        self.events.clear();
        for k in 0..self.bufs[old].len() {
            let from = self.bufs[old][k].from;
            let s = match off[k].or(off[self.inc[from as usize] as usize]) {
                Some(s) => s,
                None => self.vertex_sign(g, from)?,
            };
            self.signs[from as usize] = s;
            if s == Sign::Zero {
                let (inside_before, inside_after, d_in, d_out) = self.points_inside(g, from)?;
                self.along[from as usize] = [d_in, d_out];
                self.events
                    .try_push(Event {
                        vertex: from,
                        inside_before,
                        inside_after,
                    })
                    .ok()?;
            }
        }
        self.bufs[new].clear();
        self.next_box = EMPTY_BOX;
        for (k, &missed) in off.iter().enumerate().take(self.bufs[old].len()) {
            let p = self.bufs[old][k];
            if let Some(sign) = missed {
                // g keeps one sign on the piece's box: no crossing, and
                // the piece stays whole or goes.
                if sign == Sign::Positive {
                    self.keep(p.curve, p.from, p.to, p.bbox)?;
                }
                continue;
            }
            let c = p.curve as usize;
            let (su, sw) = (self.signs[p.from as usize], self.signs[p.to as usize]);
            // At an end on g, the sign of ∇g·t_c (`points_inside`).
            // (Both read, then picked: a select, not a branch.)
            let (after_u, before_w) = (
                self.along[p.from as usize][1],
                self.along[p.to as usize][0].negate(),
            );
            let mut s = if su == Sign::Zero { after_u } else { su };
            let end = if sw == Sign::Zero { before_w } else { sw };
            let on_g = (su == Sign::Zero, sw == Sign::Zero);
            self.crossings(g, &p, s != end, on_g, common, xs)?;
            if (xs.n % 2 == 1) != (s != end) {
                return None;
            }
            let mut at = p.from;
            for &(key, z) in &xs.at[..xs.n] {
                let x = self.add_vertex(key, z)?;
                if s == Sign::Positive {
                    // A cut piece gets its own (tighter) box.
                    let bbox = self.arc_box(c, at, x)?;
                    self.keep(p.curve, at, x, bbox)?;
                }
                // g beyond the crossing points into the region iff moving
                // along c decreases g there (then g > 0 lies left of t_c).
                let inside_after = s == Sign::Positive;
                self.events
                    .try_push(Event {
                        vertex: x,
                        inside_before: !inside_after,
                        inside_after,
                    })
                    .ok()?;
                s = s.negate();
                at = x;
            }
            if s == Sign::Positive {
                let bbox = if at == p.from {
                    p.bbox
                } else {
                    self.arc_box(c, at, p.to)?
                };
                self.keep(p.curve, at, p.to, bbox)?;
            }
        }
        if self.events.is_empty() && !self.outside(g) {
            return None;
        }
        sort_along(&self.curves[g], &self.vertices, &mut self.events)?;
        let events = &self.events;
        let m = events.len();
        if cur.shape == Sign::Zero
            && m > 0
            && (events[0].inside_before || events[m - 1].inside_after)
        {
            return None; // the region is bounded
        }
        let links = if cur.shape == Sign::Zero {
            m.saturating_sub(1)
        } else {
            m
        };
        if m == 1 && events[0].inside_after {
            return None;
        }
        for i in 0..links {
            let (e, f) = (self.events[i], self.events[(i + 1) % m]);
            if e.inside_after != f.inside_before {
                return None;
            }
            if e.inside_after {
                let bbox = self.arc_box(g, e.vertex, f.vertex)?;
                self.keep(g as u32, e.vertex, f.vertex, bbox)?;
            }
        }
        if self.bufs[new].is_empty() {
            return None; // the origin is inside, so the region is not empty
        }
        self.live = new;
        self.applied.try_push(g as u32).ok()?;
        self.relink()?;
        self.bbox = self.next_box;
        Some(())
    }

    /// Adds a piece to the boundary being built (the buffer not live) and
    /// grows its box; `None` past the capacity.
    fn keep(&mut self, curve: u32, from: u32, to: u32, bbox: [f64; 4]) -> Option<()> {
        self.next_box = union(self.next_box, &bbox);
        self.bufs[1 - self.live]
            .try_push(ClipPiece {
                curve,
                from,
                to,
                bbox,
            })
            .ok()
    }

    /// Whether curve g, which meets the boundary nowhere, certainly has a
    /// point outside the region (then it has none inside: it is connected):
    /// a known point of it outside the box, or where an applied constraint
    /// fails (on its curve, by definition or by an exact sign).
    fn outside(&self, g: usize) -> bool {
        let cur = &self.curves[g];
        let excluded = |id: u32, h: usize, k: &[Ef; 2]| {
            let hc = &self.curves[h];
            hc.knows(id)
                || hc.g.sign_at(k).unwrap_or_else(|| self.known.sign(h, id)) != Sign::Positive
        };
        cur.known_ids().iter().any(|&id| {
            let k = self.known.point(id);
            let (b, (xl, xh), (yl, yh)) = (&self.bbox, bounds(k[0]), bounds(k[1]));
            xh < b[0]
                || xl > b[2]
                || yh < b[1]
                || yl > b[3]
                || self.applied.iter().any(|&h| excluded(id, h as usize, &k))
        })
    }

    /// A certified box around the arc of curve c from vertex u to vertex
    /// w: the box of its ends grown to every extreme point of the circle
    /// (centre ± r along an axis) that the arc may pass (an undecided test
    /// counts as a pass).
    fn arc_box(&self, c: usize, u: u32, w: u32) -> Option<[f64; 4]> {
        let cur = &self.curves[c];
        let mut b = union(
            self.vertices[u as usize].bbox,
            &self.vertices[w as usize].bbox,
        );
        if cur.shape == Sign::Zero {
            return finite(&b).then_some(b);
        }
        let rel = |v: u32| {
            let z = &self.vertices[v as usize].z;
            [z[0] - cur.centre[0], z[1] - cur.centre[1]]
        };
        // Counter-clockwise round the centre from s to e.
        let (s, e) = if cur.shape == Sign::Negative {
            (rel(u), rel(w))
        } else {
            (rel(w), rel(u))
        };
        // The extreme point in direction ±x or ±y is on the arc iff that
        // axis lies in the counter-clockwise sector from s to e; with an
        // axis for z, the crosses of `ccw_sector_both` are coordinates:
        // s × (1, 0) = -s_y, (1, 0) × e = e_y, s × (0, 1) = s_x, ...
        let (sx, sy, ex, ey) = (
            Decided::of(s[0]),
            Decided::of(s[1]),
            Decided::of(e[0]),
            Decided::of(e[1]),
        );
        let turn = Decided::of(cross(&s, &e));
        // `ccw_sector_both` for the sector from s to e: with turn > 0 both
        // crosses positive, with turn < 0 either; anything undecided counts
        // as a pass. Bitwise, not short-circuit: no data-dependent branch.
        let passes = |az: Decided, zb: Decided| {
            let decided = az.known() & zb.known() & turn.known();
            !decided | (turn.pos & az.pos & zb.pos) | (turn.neg & (az.pos | zb.pos))
        };
        // The exact arc reaches the extreme point, which bounds its ends
        // too: it replaces that side of the box.
        let pick = |pass: bool, ext: f64, end: f64| select_unpredictable(pass, ext, end);
        b[2] = pick(passes(sy.not(), ey), cur.ext[2], b[2]); // +x
        b[3] = pick(passes(sx, ex.not()), cur.ext[3], b[3]); // +y
        b[0] = pick(passes(sy, ey.not()), cur.ext[0], b[0]); // -x
        b[1] = pick(passes(sx.not(), ex), cur.ext[1], b[1]); // -y
        finite(&b).then_some(b)
    }

    /// The cycles of the final boundary, written over `out`, and a check
    /// that its used vertices are pairwise distinct.
    fn finish(&self, out: &mut ClipRegion) -> Option<()> {
        let pieces = self.pieces();
        let z = |p: &ClipPiece| &self.vertices[p.from as usize].z;
        for (i, p) in pieces.iter().enumerate() {
            if pieces[i + 1..].iter().any(|q| !apart(z(p), z(q))) {
                return None;
            }
        }
        out.vertices.clear();
        out.vertices.extend_from_slice(&self.vertices);
        out.pieces.clear();
        out.ends.clear();
        let mut done = [false; PMAX];
        for s in 0..pieces.len() {
            if done[s] {
                continue;
            }
            let mut k = s;
            while !done[k] {
                done[k] = true;
                out.pieces.push(pieces[k]);
                k = self.out[pieces[k].to as usize] as usize;
            }
            if k != s {
                return None;
            }
            out.ends.push(out.pieces.len() as u32);
        }
        Some(())
    }
}

/// Sorts events along curve `cur` (cyclically from the first for a circle).
fn sort_along(cur: &ClipCurve, vertices: &[ClipVertex], events: &mut [Event]) -> Option<()> {
    let z = |e: &Event| vertices[e.vertex as usize].z;
    if events.len() < 2 {
        return Some(());
    }
    if cur.shape == Sign::Zero {
        let t = cur.tangent(&z(&events[0]));
        let key = |e: &Event| dot(&z(e), &t);
        for i in 1..events.len() {
            let mut j = i;
            while j > 0 && !positive(key(&events[j]) - key(&events[j - 1]))? {
                events.swap(j, j - 1);
                j -= 1;
            }
        }
        return Some(());
    }
    let origin = z(&events[0]);
    for i in 2..events.len() {
        let mut j = i;
        while j > 1 && cur.between(&origin, &z(&events[j]), &z(&events[j - 1]))? {
            events.swap(j, j - 1);
            j -= 1;
        }
    }
    // Distinct events: every adjacent pair must be told apart.
    for i in 1..events.len() {
        if !apart(&z(&events[i]), &z(&events[i - 1])) {
            return None;
        }
    }
    Some(())
}

impl ClipRegion {
    /// How many cycles.
    pub fn cycle_count(&self) -> usize {
        self.ends.len()
    }

    /// Cycle k's pieces, in travel order.
    pub fn cycle(&self, k: usize) -> &[ClipPiece] {
        let start = if k == 0 { 0 } else { self.ends[k - 1] as usize };
        &self.pieces[start..self.ends[k] as usize]
    }

    /// Every cycle's pieces, in order.
    pub fn cycles(&self) -> impl Iterator<Item = &[ClipPiece]> {
        (0..self.cycle_count()).map(|k| self.cycle(k))
    }

    /// The cycle around the origin, for a region that holds the origin
    /// (every curve positive there): the only cycle whose box may hold it,
    /// else by the parity of the crossings of the ray from the origin
    /// along +x; `None` if undecided. Each cycle bounds one component,
    /// which lies in the box of its boundary (a bounded set lies in the
    /// convex hull of its boundary), and the origin lies in exactly one
    /// component: so when every other cycle's box certainly misses the
    /// origin, that one is its cycle, with no ray cast (at the 4 % of the
    /// nodes of random sets whose region has several cycles, the boxes
    /// settle all but a few: `the_cycle_whose_box_alone_holds_p_is_the_one_round_p`).
    pub fn cycle_around_origin(&self, curves: &[ClipCurve]) -> Option<usize> {
        if self.cycle_count() == 1 {
            return Some(0);
        }
        let mut holders = self
            .cycles()
            .map(pieces_box)
            .enumerate()
            .filter(|(_, b)| b[0] <= 0.0 && b[1] <= 0.0 && b[2] >= 0.0 && b[3] >= 0.0);
        match (holders.next(), holders.next()) {
            (Some((k, _)), None) => Some(k),
            _ => self.cycle_around(curves, &[Ef::exact(0.0); 2]),
        }
    }

    /// The cycle around point z (not on any curve), by the parity of the
    /// crossings of the ray from z along +x; `None` if undecided or if z
    /// is in no cycle.
    pub fn cycle_around(&self, curves: &[ClipCurve], z: &[Ef; 2]) -> Option<usize> {
        if self.cycle_count() == 1 {
            return Some(0);
        }
        // The line y = z_y: g = y - z_y.
        let ray = ApproxCircle {
            a: Ef::exact(0.0),
            bx: Ef::exact(0.0),
            by: Ef::exact(1.0),
            c: -z[1],
        };
        let mut found = None;
        for (k, cyc) in self.cycles().enumerate() {
            let mut odd = false;
            for p in cyc {
                let (u, w) = (
                    &self.vertices[p.from as usize].z,
                    &self.vertices[p.to as usize].z,
                );
                // The ray must avoid the vertices.
                if (u[1] - z[1]).sign()? == Sign::Zero {
                    return None;
                }
                let cur = &curves[p.curve as usize];
                let (pts, n) = match cur.g.meet(&ray) {
                    ApproxMeet::Disjoint => continue,
                    ApproxMeet::Unknown => return None,
                    ApproxMeet::Points(pts, n) => (pts, n),
                };
                if n < 2 && cur.shape != Sign::Zero {
                    return None; // tangent
                }
                for q in &pts[..n] {
                    if positive(q[0] - z[0])? && cur.between(u, q, w)? {
                        odd = !odd;
                    }
                }
            }
            if odd {
                if found.is_some() {
                    return None;
                }
                found = Some(k);
            }
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(p: [f64; 2]) -> [Ef; 2] {
        [Ef::exact(p[0]), Ef::exact(p[1])]
    }

    /// The shared-width bounds enclose [v - e, v + e] exactly (rationals),
    /// at every scale down to subnormal values and widths, and with e = 0.
    #[test]
    fn bounds_enclose_every_value_within_the_error() {
        use crate::mesh::order::SplitMix64;
        use rug::Rational;
        let mut rng = SplitMix64(41);
        let r = |x: f64| Rational::from_f64(x).unwrap();
        for n in 0..20000 {
            let scale = [1e-310, 1e-200, 1e-8, 1.0, 1e8, 1e200][n % 6];
            let v = (rng.next_f64() - 0.5) * scale;
            let e = match n % 4 {
                0 => 0.0,
                1 => v.abs() * 1e-16 * rng.next_f64(),
                2 => v.abs() * rng.next_f64(),
                _ => scale * 1e-3 * rng.next_f64(),
            };
            let (lo, hi) = bounds(Ef { v, e });
            assert!(r(lo) <= r(v) - r(e), "{v:e} {e:e}: lower {lo:e}");
            assert!(r(hi) >= r(v) + r(e), "{v:e} {e:e}: upper {hi:e}");
            assert!(lo < v || v == 0.0 && lo <= 0.0, "{v:e}: {lo:e}");
        }
    }

    /// A line said to miss a box has its four corners strictly on one side
    /// (exact signs); one well clear of a box is said to miss it.
    #[test]
    fn a_line_misses_a_box_only_when_every_corner_is_on_one_side() {
        use crate::geom::gcircle::GCircle;
        use crate::geom::Point;
        use crate::mesh::order::SplitMix64;
        let mut rng = SplitMix64(11);
        let (mut missed, mut clear) = (0, 0);
        for n in 0..3000 {
            let scale = [1e-7, 1.0, 3e4][n % 3];
            let mut q = || [rng.next_f64() * scale, rng.next_f64() * scale];
            let (p, r, c1, c2) = (q(), q(), q(), q());
            let Some(g) = GCircle::orient_of_f64([p, r]) else {
                continue;
            };
            let line = ClipCurve::new(ApproxCircle::of(&g), Sign::Zero, &[]).unwrap();
            let b = [
                c1[0].min(c2[0]),
                c1[1].min(c2[1]),
                c1[0].max(c2[0]),
                c1[1].max(c2[1]),
            ];
            let sign = |x: f64, y: f64| g.sign_at(&Point::from_f64(x, y).unwrap());
            let corners = [
                sign(b[0], b[1]),
                sign(b[2], b[1]),
                sign(b[2], b[3]),
                sign(b[0], b[3]),
            ];
            let one_side = corners.iter().all(|&s| s == corners[0] && s != Sign::Zero);
            if let Some(s) = line.sign_off(&b) {
                assert!(one_side && s == corners[0], "line {n}: {s:?} {corners:?}");
                missed += 1;
            }
            // Clear of the box by more than a millionth of its size.
            let gap = |x: f64, y: f64| (r[0] - p[0]) * (y - p[1]) - (r[1] - p[1]) * (x - p[0]);
            let vals = [
                gap(b[0], b[1]),
                gap(b[2], b[1]),
                gap(b[2], b[3]),
                gap(b[0], b[3]),
            ];
            let tiny = 1e-6 * scale * scale;
            if vals.iter().all(|&v| v > tiny) || vals.iter().all(|&v| v < -tiny) {
                assert!(line.misses(&b), "line {n}: {vals:?}");
                clear += 1;
            }
        }
        assert!(missed > 500 && clear > 500, "{missed} {clear}");
    }

    /// `ccw_sector_both` for direction z, with the crosses computed.
    fn ccw_between_both(a: &[Ef; 2], z: &[Ef; 2], b: &[Ef; 2]) -> Option<(bool, bool)> {
        let (az, zb) = (positive(cross(a, z))?, positive(cross(z, b))?);
        ccw_sector_both(a, b, az, zb)
    }

    #[test]
    fn a_circle_off_a_box_has_its_sign_on_the_whole_box() {
        use crate::geom::gcircle::GCircle;
        use crate::geom::Point;
        use crate::mesh::order::SplitMix64;
        let mut rng = SplitMix64(13);
        let (mut outside, mut inside) = (0, 0);
        for n in 0..3000 {
            let mut q = || [rng.next_f64(), rng.next_f64()];
            let (p1, p2, p3, c1, c2) = (q(), q(), q(), q(), q());
            let Some(g) = GCircle::incircle_of_f64([p1, p2, p3]) else {
                continue;
            };
            let approx = ApproxCircle::of(&g);
            let shape = Sign::of_ordering(g.a.cmp0());
            let Some(c) = ClipCurve::new(approx, shape, &[]) else {
                continue;
            };
            let w = 0.05 * (n % 7) as f64;
            let b = [c1[0], c1[1], c1[0] + w, c1[1] + w * c2[0]];
            let Some(s) = c.sign_off(&b) else {
                continue;
            };
            // A 5 × 5 grid of the box, corners included, has that sign.
            for i in 0..5 {
                for j in 0..5 {
                    let x = b[0] + (b[2] - b[0]) * i as f64 / 4.0;
                    let y = b[1] + (b[3] - b[1]) * j as f64 / 4.0;
                    let at = g.sign_at(&Point::from_f64(x, y).unwrap());
                    assert_eq!(at, s, "circle {n} at ({x}, {y})");
                }
            }
            if s == shape {
                outside += 1;
            } else {
                inside += 1;
            }
        }
        assert!(outside > 300 && inside > 300, "{outside} {inside}");
    }

    /// Arc boxes hold their arcs, and reach out to an extreme point of
    /// the circle (centre ± r along an axis) exactly when the arc passes
    /// it (arcs within a hair of an extreme point left out of the count).
    #[test]
    fn arc_boxes_hold_their_arcs_and_only_the_extremes_they_pass() {
        use crate::geom::gcircle::GCircle;
        use crate::mesh::order::SplitMix64;
        use std::f64::consts::{PI, TAU};
        struct Nothing;
        impl KnownPoints for Nothing {
            fn point(&self, _: u32) -> [Ef; 2] {
                [Ef::exact(0.0); 2]
            }
            fn sign(&self, _: usize, _: u32) -> Sign {
                Sign::Zero
            }
        }
        let mut rng = SplitMix64(17);
        let (mut passed, mut avoided) = (0, 0);
        for n in 0..3000 {
            let mut q = || [rng.next_f64(), rng.next_f64()];
            let (p1, p2, p3) = (q(), q(), q());
            let (t1, t2) = (TAU * rng.next_f64(), TAU * rng.next_f64());
            let Some(g) = GCircle::incircle_of_f64([p1, p2, p3]) else {
                continue;
            };
            let shape = Sign::of_ordering(g.a.cmp0());
            let Some(c) = ClipCurve::new(ApproxCircle::of(&g), shape, &[]) else {
                continue;
            };
            let (m, r2) = c.circle().unwrap();
            let r = r2.v.sqrt();
            let on = |t: f64| [m[0].v + r * t.cos(), m[1].v + r * t.sin()];
            let curves = [c];
            let mut k = Clipper::new(&curves, &Nothing);
            let u = k.add_vertex(VertexKey::Known(0), at(on(t1))).unwrap();
            let w = k.add_vertex(VertexKey::Known(1), at(on(t2))).unwrap();
            let b = k.arc_box(0, u, w).unwrap();
            // The arc from u to w: counter-clockwise round a disc, clockwise
            // round a complement.
            let (from, to) = if shape == Sign::Negative {
                (t1, t2)
            } else {
                (t2, t1)
            };
            let sweep = (to - from).rem_euclid(TAU);
            let slack = 1e-12 * (1.0 + r);
            for i in 0..=64 {
                let z = on(from + sweep * i as f64 / 64.0);
                let inside = b[0] - slack <= z[0]
                    && z[0] <= b[2] + slack
                    && b[1] - slack <= z[1]
                    && z[1] <= b[3] + slack;
                assert!(inside, "arc {n}: {z:?} outside {b:?}");
            }
            // Box sides [x_lo, y_lo, x_hi, y_hi] and the angles of their
            // extreme points.
            for (side, angle) in [(0, PI), (1, 1.5 * PI), (2, 0.0), (3, 0.5 * PI)] {
                let ahead = (angle - from).rem_euclid(TAU);
                let hair = 1e-6;
                if hair < ahead && ahead < sweep - hair {
                    assert_eq!(b[side], curves[0].ext[side], "arc {n} passes side {side}");
                    passed += 1;
                } else if sweep + hair < ahead && ahead < TAU - hair {
                    assert_ne!(b[side], curves[0].ext[side], "arc {n} avoids side {side}");
                    avoided += 1;
                }
            }
        }
        assert!(passed > 2000 && avoided > 2000, "{passed} {avoided}");
    }

    #[test]
    fn sectors_are_decided_strictly() {
        let (e, n, nw, sw) = (
            at([1.0, 0.0]),
            at([0.0, 1.0]),
            at([-1.0, 1.0]),
            at([-1.0, -1.0]),
        );
        let neg = |z: [Ef; 2]| [-z[0], -z[1]];
        let ne = at([1.0, 1.0]);
        // (z inside, -z inside)
        assert_eq!(ccw_between_both(&e, &ne, &nw), Some((true, false)));
        assert_eq!(ccw_between_both(&e, &sw, &nw), Some((false, true)));
        assert_eq!(ccw_between_both(&e, &neg(nw), &n), Some((false, false)));
        assert_eq!(ccw_between_both(&n, &sw, &e), Some((true, false))); // a reflex sector
        assert_eq!(ccw_between_both(&nw, &e, &n), Some((true, true)));
        assert_eq!(ccw_between_both(&n, &e, &nw), Some((false, false)));
        // On an edge of the sector: undecided, never a guess.
        assert_eq!(ccw_between_both(&e, &e, &n), None);
        assert_eq!(ccw_between_both(&e, &ne, &e), None);
    }
}
