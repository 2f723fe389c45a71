//! Stage 5 of the stable refinement (`stable::stable_refine`): rounds of
//! certified relocations of the least stable nodes, then slides of the
//! Steiner points on segments.
//!
//! A round visits the nodes off the boundary of least ρ/ℓ (ℓ the shortest
//! edge at the node): the share `StableOptions::polish_share` of them,
//! and of those only the ones below `polish_below`, in Hilbert order
//! (Gauss–Seidel). Each is relocated inside its own free region (CG or
//! certified LEC), so the connectivity and with it the constrained
//! Delaunay property are kept, and the move is kept only when its star
//! keeps the bounds (exact) and the minimum of ρ/ℓ over the node and every
//! node whose constraints it enters (`touched_by`) certainly rises: the
//! lower end of the minimum after exceeds the upper end of the minimum
//! before. Then every Steiner point inside a segment slides to the middle
//! of its free interval (`stability::slide`) on the same conditions.
//!
//! **What is computed once.** ρ/ℓ of node u depends only on the positions
//! of `closed_star_nodes(u)` (its link, its far vertices, u itself), and
//! that relation is symmetric; so a kept move of v changes the values of
//! exactly the nodes of `touched_by(v)`, which the acceptance test has just
//! computed. `ScaledRadii` keeps every node's certified enclosure from the
//! all-node radii of the first round on, replaced by those fresh values
//! after each kept move: the "before" side of a test and the order of every
//! round are read, not recomputed. The "after" side is computed node by
//! node, the nodes of least value first, and the test stops at the first
//! node whose lower end does not exceed the minimum before (a refusal).

use super::apart::{apart, APART_FROM};
use super::area_cap::capped_offset;
use super::smooth::{shortest_edge_at, Bounds};
use super::stable::StableOptions;
use crate::geom::Point;
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use crate::stability::fast_cg::approximate_centroid;
use crate::stability::fast_region::{fast_free_region_into, FastRegion};
use crate::stability::radius::{stability_radii, stability_radius_bounds};
use crate::stability::relocate::{relocate, Method, Options};
use crate::stability::slide::{segment_ends, slide_in_filtered, Slide};
use rug::Rational;

/// What the polish did.
#[derive(Clone, Debug, Default)]
pub struct PolishReport {
    pub rounds: usize,
    /// Nodes visited, over all rounds.
    pub tried: usize,
    /// Relocations kept.
    pub moved: usize,
    /// Targets refused because a triangle would break the bounds.
    pub refused_quality: usize,
    /// Targets whose star broke the bounds taken nearer under the area
    /// cap instead (`capped_move`).
    pub capped: usize,
    /// Targets outside the node's free region (an approximate centroid
    /// past a thin region's edge): the exact test refused the move.
    pub outside_region: usize,
    /// Targets refused because the local minimum of ρ/ℓ would not surely rise.
    pub refused_neighbours: usize,
    /// Visits skipped: the node's last try was refused and nothing that
    /// decides it has moved since (`Freshness`).
    pub unchanged: usize,
    /// Boundary Steiner points slid along their segment (visits, moves).
    pub slides_tried: usize,
    pub slides: usize,
    /// Wall seconds of the relocations and of the slides (display).
    pub seconds: [f64; 2],
}

impl PolishReport {
    /// Adds the counts of another run's visits.
    fn absorb(&mut self, o: &PolishReport) {
        self.tried += o.tried;
        self.moved += o.moved;
        self.refused_quality += o.refused_quality;
        self.capped += o.capped;
        self.outside_region += o.outside_region;
        self.refused_neighbours += o.refused_neighbours;
        self.unchanged += o.unchanged;
        self.slides_tried += o.slides_tried;
        self.slides += o.slides;
    }
}

/// Certified bounds on ρ/ℓ from certified bounds [lo, hi] on ρ and ℓ
/// computed in f64 (every operation of ℓ — two differences, two squares, a
/// sum, a square root — and the quotient within a relative 2⁻⁵² of its
/// exact value, so the factors 1 ± 2⁻⁴⁸ cover them).
fn over_length(lo: f64, hi: f64, l: f64) -> Option<[f64; 2]> {
    const M: f64 = 1.0 / (1u64 << 48) as f64;
    (l > 0.0 && l.is_finite()).then(|| [lo / l * (1.0 - M), hi / l * (1.0 + M)])
}

/// Certified bounds on ρ/ℓ at node v off the boundary.
fn scaled_radius(t: &Triangulation, v: u32) -> Option<[f64; 2]> {
    let ([lo, hi], _) = stability_radius_bounds(t, v)?;
    over_length(lo, hi, shortest_edge_at(t, v))
}

/// v, its link and the far vertex across each limit edge: the nodes whose
/// constraints involve v (the constraints are symmetric in this: u is in
/// v's set iff v is in u's). From the half-edges: for each spoke v → x, x
/// and the apex across the link edge that follows it in its face.
fn closed_star_nodes(t: &Triangulation, v: u32) -> Vec<u32> {
    let mut out = Vec::with_capacity(16);
    for_closed_star(t, v, |u| out.push(u));
    out.sort_unstable();
    out.dedup();
    out
}

/// Calls `f` on each node of `closed_star_nodes(t, v)`, some more than
/// once, without allocating.
fn for_closed_star(t: &Triangulation, v: u32, mut f: impl FnMut(u32)) {
    use crate::mesh::dcel::{face, next};
    let d = t.dcel();
    f(v);
    for e in d.outgoing(v) {
        let x = d.dest(e);
        if x != GHOST {
            f(x);
        }
        if !d.is_ghost_face(face(e)) {
            let w = d.dest(next(d.twin(next(e))));
            if w != GHOST {
                f(w);
            }
        }
    }
}

/// The nodes off the boundary (`off`, by vertex) whose constraints involve v.
fn touched_by(t: &Triangulation, v: u32, off: &[bool]) -> Vec<u32> {
    let mut out = closed_star_nodes(t, v);
    out.retain(|&u| off[u as usize]);
    out
}

/// When each node's polish outcome last may have changed, and when it was
/// last tried in vain. A try depends only on the positions of the closed
/// stars of the nodes whose constraints involve it (its relocation on its
/// own closed star, the acceptance on their radii), so after a move of z
/// only the nodes within two such steps of z can decide differently; the
/// others' refusals stand and they are not tried again.
#[derive(Clone)]
struct Freshness {
    changed: Vec<u64>,
    refused: Vec<u64>,
    clock: u64,
}

impl Freshness {
    fn new(n: usize) -> Freshness {
        Freshness {
            changed: vec![1; n],
            refused: vec![0; n],
            clock: 1,
        }
    }

    /// Whether v's last try was refused and nothing near it moved since.
    fn stale(&self, v: u32) -> bool {
        self.refused[v as usize] > self.changed[v as usize]
    }

    fn refused(&mut self, v: u32) {
        self.clock += 1;
        self.refused[v as usize] = self.clock;
    }

    /// Takes in what another run from the same state wrote: every clock
    /// only rises, so the later of the two values is the one written.
    fn absorb(&mut self, other: &Freshness) {
        for (c, o) in self.changed.iter_mut().zip(&other.changed) {
            *c = (*c).max(*o);
        }
        for (r, o) in self.refused.iter_mut().zip(&other.refused) {
            *r = (*r).max(*o);
        }
        self.clock = self.clock.max(other.clock);
    }

    fn moved(&mut self, t: &Triangulation, z: u32) {
        self.clock += 1;
        let (changed, clock) = (&mut self.changed, self.clock);
        for_closed_star(t, z, |u| {
            for_closed_star(t, u, |w| {
                if let Some(c) = changed.get_mut(w as usize) {
                    *c = clock;
                }
            })
        });
    }
}

/// Certified enclosures of ρ/ℓ of the nodes off the boundary, each kept
/// until a kept move of a node of its closed star replaces it (see the
/// module's documentation); and of the sliding Steiner points' own ρ/ℓ
/// along their segment, each kept until a node of its closed star moves.
#[derive(Clone)]
struct ScaledRadii {
    /// By vertex: off the boundary. The polish keeps the connectivity, so
    /// this never changes while it runs.
    off: Vec<bool>,
    known: Vec<Option<[f64; 2]>>,
    slid: Vec<Option<[f64; 2]>>,
    slider: Vec<bool>,
    /// The vertices whose `known` or `slid` slot was written since the log
    /// was last cleared (a run's writes, `refine::apart`).
    written: Vec<u32>,
}

impl ScaledRadii {
    /// Every node of `nodes` from the all-node radii; `sliders` known as
    /// they are computed.
    fn new(t: &Triangulation, nodes: &[u32], sliders: &[u32], off: Vec<bool>) -> ScaledRadii {
        use rayon::prelude::*;
        let radii = stability_radii(t);
        let scaled: Vec<Option<[f64; 2]>> = nodes
            .par_iter()
            .map(|&v| {
                radii
                    .of(v)
                    .and_then(|([lo, hi], _)| over_length(lo, hi, shortest_edge_at(t, v)))
            })
            .collect();
        let mut known = vec![None; t.num_points()];
        for (&v, s) in nodes.iter().zip(scaled) {
            known[v as usize] = s;
        }
        let mut slider = vec![false; t.num_points()];
        for &v in sliders {
            slider[v as usize] = true;
        }
        ScaledRadii {
            off,
            known,
            slid: vec![None; t.num_points()],
            slider,
            written: Vec::new(),
        }
    }

    /// After a kept move of z: the slides whose interval involves z are
    /// no longer known.
    fn moved(&mut self, t: &Triangulation, z: u32) {
        for w in closed_star_nodes(t, z) {
            if self.slider.get(w as usize) == Some(&true) {
                self.slid[w as usize] = None;
                self.written.push(w);
            }
        }
    }

    /// u's enclosure, computed now when none is kept.
    fn get(&mut self, t: &Triangulation, u: u32) -> Option<[f64; 2]> {
        if self.known[u as usize].is_none() {
            self.known[u as usize] = scaled_radius(t, u);
            self.written.push(u);
        }
        self.known[u as usize]
    }

    /// The minimum over `nodes` of the upper ends: what a move must beat.
    fn upper_minimum(&mut self, t: &Triangulation, nodes: &[u32]) -> Option<f64> {
        let mut m = f64::INFINITY;
        for &u in nodes {
            m = m.min(self.get(t, u)?[1]);
        }
        Some(m)
    }

    /// Whether every node of `nodes` now has a lower end above `floor`
    /// (nodes of least kept value first, stopping at the first that has
    /// not); when so, the fresh enclosures replace the kept ones.
    fn all_above(&mut self, t: &Triangulation, nodes: &[u32], floor: f64) -> bool {
        let mut order: Vec<(f64, u32)> = nodes
            .iter()
            .map(|&u| (self.known[u as usize].map_or(0.0, |r| r[0]), u))
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut fresh = Vec::with_capacity(order.len());
        for &(_, u) in &order {
            match scaled_radius(t, u) {
                Some(r) if r[0] > floor => fresh.push((u, r)),
                _ => return false,
            }
        }
        for (u, r) in fresh {
            self.known[u as usize] = Some(r);
            self.written.push(u);
        }
        true
    }
}

/// The point P + m(b − a) of the segment line, its
/// coordinates rounded to the nearest doubles when that point is still
/// exactly on the line a–b and its parameter still strictly inside the free
/// interval (an axis-parallel segment with f64 coordinates always allows
/// it; f64 points keep the fast predicates); else the exact rational point.
fn slide_target(t: &Triangulation, v: u32, ends: (u32, u32), sl: &Slide, m: &Rational) -> Point {
    use crate::exact::to_f64_nearest;
    let (p, a, b) = (
        t.points().point(v),
        t.points().point(ends.0),
        t.points().point(ends.1),
    );
    let d = [Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y)];
    let q = Point::new(
        Rational::from(&d[0] * m) + &p.x,
        Rational::from(&d[1] * m) + &p.y,
    );
    let rounded = Rational::from_f64(to_f64_nearest(&q.x))
        .zip(Rational::from_f64(to_f64_nearest(&q.y)))
        .map(|(x, y)| Point::new(x, y));
    if let Some(r) = rounded {
        let on_line = crate::geom::predicates::orient_rational(&a, &b, &r) == 0;
        // Its parameter along d, from the larger component of d.
        let k = usize::from(d[1].clone().abs() > d[0].clone().abs());
        let (rc, pc) = if k == 0 { (&r.x, &p.x) } else { (&r.y, &p.y) };
        let m2 = Rational::from(rc - pc) / &d[k];
        if on_line && sl.t_minus.hi < m2 && sl.t_plus.lo > m2 {
            return r;
        }
    }
    q
}

/// v's free interval along its segment in the whole triangulation (every
/// real triangle around v, in the domain or not, must stay valid), and
/// certified bounds on its ρ/ℓ.
fn slide_of(t: &Triangulation, v: u32, ends: (u32, u32)) -> (Slide, Option<[f64; 2]>) {
    let sl = slide_in_filtered(t, v, ends, false);
    let lo = sl.radius.lo.to_f64_round(rug::float::Round::Down);
    let hi = sl.radius.hi.to_f64_round(rug::float::Round::Up);
    let scaled = over_length(lo, hi, shortest_edge_at(t, v));
    (sl, scaled)
}

/// Slides boundary Steiner point v to the middle of its free interval when
/// its star keeps the bounds and the minimum of ρ/ℓ over v and the nodes
/// off the boundary whose constraints contain it certainly rises.
fn slide_to_middle(
    t: &mut Triangulation,
    v: u32,
    bounds: &Bounds,
    kept: &mut ScaledRadii,
    rep: &mut PolishReport,
) -> bool {
    let Some(ends) = segment_ends(t, v) else {
        return false;
    };
    rep.slides_tried += 1;
    let (sl, Some(own)) = slide_of(t, v, ends) else {
        return false;
    };
    kept.slid[v as usize] = Some(own);
    kept.written.push(v);
    let Some(m) = sl.middle() else { return false };
    let q = slide_target(t, v, ends, &sl, &m);
    let p = t.points().point(v);
    let nodes = touched_by(t, v, &kept.off);
    let Some(others) = kept.upper_minimum(t, &nodes) else {
        return false;
    };
    let before = own[1].min(others);
    if t.move_point(v, q).is_err() {
        return false;
    }
    if !bounds.star_kept(t, v) {
        rep.refused_quality += 1;
        t.move_point(v, p).expect("the old position was a point");
        return false;
    }
    let own_after = slide_of(t, v, ends).1;
    if own_after.is_some_and(|o| o[0] > before) && kept.all_above(t, &nodes, before) {
        rep.slides += 1;
        kept.moved(t, v);
        kept.slid[v as usize] = own_after;
        kept.written.push(v);
        true
    } else {
        rep.refused_neighbours += 1;
        t.move_point(v, p).expect("the old position was a point");
        false
    }
}

/// The area cap of a polish target whose star broke the bounds, relative
/// to the bound (a margin for the f64 target's rounding).
const POLISH_CAP: f64 = 0.999;

/// A target q whose star broke the bounds, moved towards v's position
/// until the star's areas are under `POLISH_CAP` of the bound
/// (`area_cap::capped_offset`), then halved at most twice until the exact
/// tests keep the connectivity and the bounds. Returns whether v moved
/// (else it is where it was). Where the mesh is tight against the area
/// bound, the free region's centroid is often past it: this keeps the
/// direction's gain that fits.
fn capped_move(t: &mut Triangulation, v: u32, q: &Point, bounds: &Bounds) -> bool {
    let Some(m) = bounds.max_area_f64() else {
        return false;
    };
    let p = t.points().approx(v);
    let old = t.points().point(v);
    let link = t.neighbours(v);
    let offset = [q.x.to_f64() - p[0], q.y.to_f64() - p[1]];
    let Some(d) = capped_offset(t, v, &link, offset, POLISH_CAP * m) else {
        return false;
    };
    let mut f = 1.0;
    for _ in 0..3 {
        if let Some(q) = Point::from_f64(p[0] + f * d[0], p[1] + f * d[1]) {
            if t.move_keeping_connectivity(v, q) {
                if bounds.star_kept(t, v) {
                    return true;
                }
                t.move_point(v, old.clone())
                    .expect("the old position was a point");
            }
        }
        f *= 0.5;
    }
    false
}

/// Where the polish tries to move v. For the CG: the centroid of v's
/// float-first free region in plain f64 (`fast_cg::approximate_centroid`),
/// rounded to a double point: a target only, since the move is kept only
/// when the exact tests keep the connectivity (v inside its free region)
/// and the certified radii rise. Where the float-first region steps aside,
/// and for the LEC, the certified relocation's target (`relocate`).
fn target(
    t: &Triangulation,
    v: u32,
    method: Method,
    ropts: &Options,
    region: &mut FastRegion,
) -> Option<Point> {
    if method == Method::Cg && t.points().is_f64(v) {
        let c = fast_free_region_into(t, v, region).and_then(|()| approximate_centroid(region));
        if let Some(c) = c {
            let p = t.points().approx(v);
            return Point::from_f64(p[0] + c[0], p[1] + c[1]);
        }
    }
    let rel = relocate(t, v, method, ropts)?;
    rel.improves.then_some(rel.target?)
}

/// What every visit of a polish run reads: the bounds and how a target is
/// found.
struct Goal<'a> {
    bounds: &'a Bounds,
    method: Method,
    ropts: Options,
    /// Sliders whose own ρ/ℓ is certainly at least this are not slid.
    below: f64,
}

/// What a polish visit does to its node.
#[derive(Clone, Copy)]
enum Visit {
    /// A certified relocation inside its free region.
    Relocation,
    /// A slide of a Steiner point along its segment (`slide_to_middle`).
    Slide,
}

impl Goal<'_> {
    /// Visits `visits` in order on t (Gauss–Seidel; see the module's
    /// documentation); returns the vertices it moved.
    fn visit_all(
        &self,
        kind: Visit,
        t: &mut Triangulation,
        visits: &[u32],
        kept: &mut ScaledRadii,
        fresh: &mut Freshness,
        rep: &mut PolishReport,
    ) -> Vec<u32> {
        let mut region = FastRegion::default();
        let mut moved = Vec::new();
        for &v in visits {
            let high = matches!(kind, Visit::Slide)
                && kept.slid[v as usize].is_some_and(|r| r[0] >= self.below);
            if high || fresh.stale(v) {
                rep.unchanged += 1;
                continue;
            }
            fresh.refused(v); // until a move is kept
            let done = match kind {
                Visit::Relocation => self.relocate(t, v, kept, rep, &mut region),
                Visit::Slide => slide_to_middle(t, v, self.bounds, kept, rep),
            };
            if done {
                fresh.moved(t, v);
                moved.push(v);
            }
        }
        moved
    }

    /// Relocates v when that keeps the bounds and certainly raises the
    /// minimum of ρ/ℓ over the nodes it touches; whether it moved.
    fn relocate(
        &self,
        t: &mut Triangulation,
        v: u32,
        kept: &mut ScaledRadii,
        rep: &mut PolishReport,
        region: &mut FastRegion,
    ) -> bool {
        rep.tried += 1;
        let Some(q) = target(t, v, self.method, &self.ropts, region) else {
            return false;
        };
        let nodes = touched_by(t, v, &kept.off);
        let Some(before) = kept.upper_minimum(t, &nodes) else {
            return false;
        };
        let old = t.points().point(v);
        if !t.move_keeping_connectivity(v, q.clone()) {
            rep.outside_region += 1;
            return false;
        }
        if !self.bounds.star_kept(t, v) {
            t.move_point(v, old.clone())
                .expect("the old position was a point");
            if !capped_move(t, v, &q, self.bounds) {
                rep.refused_quality += 1;
                return false;
            }
            rep.capped += 1;
        }
        if kept.all_above(t, &nodes, before) {
            rep.moved += 1;
            kept.moved(t, v);
            true
        } else {
            rep.refused_neighbours += 1;
            t.move_point(v, old).expect("the old position was a point");
            false
        }
    }

    /// `visit_all(kind, visits)` as two runs at once when there are `from` visits
    /// or more (`refine::apart`): the polish keeps the connectivity, so
    /// the merge is the moved positions, the kept radii the other run
    /// wrote and its freshness; then the band, in order.
    #[allow(clippy::too_many_arguments)]
    fn in_two_runs(
        &self,
        kind: Visit,
        from: usize,
        t: &mut Triangulation,
        visits: &[u32],
        kept: &mut ScaledRadii,
        fresh: &mut Freshness,
        rep: &mut PolishReport,
    ) {
        kept.written.clear();
        if visits.len() < from {
            self.visit_all(kind, t, visits, kept, fresh, rep);
            return;
        }
        let split = apart(t, visits, REACH);
        let (mut tb, mut kb, mut fb) = (t.clone(), kept.clone(), fresh.clone());
        let mut rb = PolishReport::default();
        let (_, moved_b) = rayon::join(
            || self.visit_all(kind, t, &split.first, kept, fresh, rep),
            || self.visit_all(kind, &mut tb, &split.second, &mut kb, &mut fb, &mut rb),
        );
        for v in moved_b {
            t.move_point(v, tb.points().point(v))
                .expect("a point of the other run");
        }
        for &u in &kb.written {
            kept.known[u as usize] = kb.known[u as usize];
            kept.slid[u as usize] = kb.slid[u as usize];
        }
        fresh.absorb(&fb);
        rep.absorb(&rb);
        self.visit_all(kind, t, &split.band, kept, fresh, rep);
    }
}

/// How far a polish visit reaches, in edges: it reads positions within
/// four edges of its node (the closed stars of the nodes whose constraints
/// involve it) and writes within four (the freshness of the nodes two such
/// steps away), see the module's documentation.
const REACH: usize = 4;

/// From this many sliders on, the slides run as two runs at once too (a
/// slide, with its exact free interval, costs about five relocations; it
/// reaches as far, `REACH`).
const SLIDES_APART_FROM: usize = 1_000;

/// Stage 5 (see the module's documentation). `free` are the movable nodes
/// off the boundary, `boundary` the Steiner points on it, `off` by vertex
/// whether it is off the boundary (the polish keeps the connectivity, so
/// this holds throughout). Returns what it
/// did and, by vertex, the certified enclosure of ρ/ℓ it holds for each
/// node of `free` (and for the nodes off the boundary it read): those of
/// the polished mesh.
pub fn polish(
    t: &mut Triangulation,
    free: &[u32],
    boundary: &[u32],
    bounds: &Bounds,
    so: &StableOptions,
    off: Vec<bool>,
    progress: impl FnMut(usize, usize),
) -> (PolishReport, Vec<Option<[f64; 2]>>) {
    let mut kept = ScaledRadii::new(t, free, boundary, off);
    let rep = polish_with(t, free, boundary, bounds, so, &mut kept, progress);
    (rep, kept.known)
}

/// `polish` with the kept radii given (a test reads them afterwards).
fn polish_with(
    t: &mut Triangulation,
    free: &[u32],
    boundary: &[u32],
    bounds: &Bounds,
    so: &StableOptions,
    kept: &mut ScaledRadii,
    mut progress: impl FnMut(usize, usize),
) -> PolishReport {
    let mut rep = PolishReport::default();
    let goal = Goal {
        bounds,
        method: so.relocate,
        ropts: Options::default(),
        below: so.polish_below,
    };
    let mut fresh = Freshness::new(t.num_points());
    // Sliders to be split into two runs in Hilbert order (each run then
    // one stretch of the boundary).
    let sliders = if boundary.len() >= SLIDES_APART_FROM {
        crate::mesh::order::hilbert_sorted(t.points().approx_all(), boundary)
    } else {
        boundary.to_vec()
    };
    progress(0, so.polish_rounds); // the stage has begun
    for round in 0..so.polish_rounds {
        let clock = std::time::Instant::now();
        let mut order: Vec<(f64, u32)> = free
            .iter()
            .filter(|&&v| t.points().is_f64(v))
            .filter_map(|&v| kept.get(t, v).map(|[lo, _]| (lo, v)))
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        let below = order.partition_point(|x| x.0 < so.polish_below);
        if 2 * below <= order.len() {
            // At least half the nodes are certainly at `polish_below` or
            // above: the median has reached the goal.
            break;
        }
        let take = ((order.len() as f64 * so.polish_share).ceil() as usize).min(below);
        // The least stable share, visited in Hilbert order (near stars one
        // after the other; least first read a random star per visit).
        let chosen: Vec<u32> = order[..take].iter().map(|x| x.1).collect();
        let chosen = crate::mesh::order::hilbert_sorted(t.points().approx_all(), &chosen);
        goal.in_two_runs(
            Visit::Relocation,
            APART_FROM,
            t,
            &chosen,
            kept,
            &mut fresh,
            &mut rep,
        );
        rep.seconds[0] += clock.elapsed().as_secs_f64();
        let clock = std::time::Instant::now();
        goal.in_two_runs(
            Visit::Slide,
            SLIDES_APART_FROM,
            t,
            &sliders,
            kept,
            &mut fresh,
            &mut rep,
        );
        rep.seconds[1] += clock.elapsed().as_secs_f64();
        rep.rounds = round + 1;
        progress(round + 1, so.polish_rounds);
    }
    rep
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::refine::ruppert::{resume, ruppert, RuppertOptions};
    use crate::refine::smooth::{jitter, smooth, Smoother, Sweeps};
    use crate::refine::stable::off_boundary;
    use crate::refine::{AngleBound, Steiner};

    /// After a polish, every kept enclosure of ρ/ℓ still encloses the value
    /// computed afresh, and both are narrow: a kept move replaced exactly
    /// the values it changed (a value left stale by a neighbour's move would
    /// lie outside the fresh enclosure).
    #[test]
    fn kept_radii_are_those_of_the_polished_mesh() {
        let q = |s: &str| s.parse::<Rational>().expect("rational");
        let p = |x: &str, y: &str| Point::new(q(x), q(y));
        let points = vec![p("0", "0"), p("1", "0"), p("1", "1"), p("0", "1")];
        let segments = [(0, 1), (1, 2), (2, 3), (3, 0)];
        let bound = AngleBound::new(30.0).expect("bound");
        let opts = RuppertOptions {
            bound: bound.clone(),
            max_area: Some(q("1/500")),
            mode: Steiner::Rounded,
            budget: 100_000,
            convex_hull: false,
            chew: false,
        };
        let mut r = ruppert(points, &segments, &[], opts.clone(), |_| {}).expect("ruppert");
        let free = |t: &Triangulation| -> Vec<u32> {
            (4..t.num_points() as u32)
                .filter(|&v| off_boundary(t, v))
                .collect()
        };
        // The stable refinement's stages before the polish.
        let moving = free(&r.triangulation);
        jitter(&mut r.triangulation, &moving, 0.2, 7);
        let plan = Sweeps::plain(Smoother::Lloyd, 10);
        smooth(&mut r.triangulation, &moving, &[], plan, None, |_, _| {});
        let mut r = resume(r, opts.clone(), |_| {}).expect("repair");
        let t = &mut r.triangulation;
        let free = free(t);
        let boundary: Vec<u32> = (4..t.num_points() as u32)
            .filter(|&v| t.is_vertex(v) && segment_ends(t, v).is_some())
            .collect();
        let bounds = Bounds::new(bound, opts.max_area.as_ref());
        let so = StableOptions::default();
        let off = (0..t.num_points() as u32)
            .map(|v| off_boundary(t, v))
            .collect();
        let mut kept = ScaledRadii::new(t, &free, &boundary, off);
        let rep = polish_with(t, &free, &boundary, &bounds, &so, &mut kept, |_, _| {});
        assert!(rep.moved > 20, "{rep:?}");
        for &v in &free {
            let k = kept.known[v as usize].expect("kept");
            let f = scaled_radius(t, v).expect("fresh");
            assert!(
                k[0] <= f[1] && f[0] <= k[1],
                "node {v}: kept {k:?}, fresh {f:?}"
            );
            assert!(k[1] - k[0] <= 1e-6 * k[1], "node {v}: {k:?}");
        }
    }
}
