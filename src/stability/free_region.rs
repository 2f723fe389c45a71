//! Free regions of Delaunay nodes as exact curvilinear regions.
//!
//! R(P) = LR ∩ RR is the open set where every constraint of P holds
//! (`constraints.rs`); LR uses the lateral constraints, RR the radial and
//! hull-edge ones. The thesis intersects lateral *discs*; that variant
//! (every lateral circle taken as a disc, collinear triples skipped) is
//! computed too, for comparison. The region is built by
//! `geom::region::Region`; this module picks P's component and describes it.

#![warn(missing_docs)]

use super::constraints::{
    constraints, constraints_of, curves, neighbourhood, sources, Constraint, ConstraintType,
    NodeKind,
};
use super::fast_region::{fast_free_region, fast_free_region_into, FastRegion};
use super::radius::stability_radius;
use crate::exact::interval::PREC;
use crate::exact::{Interval, RootPoint};
use crate::geom::clip::VertexKey;
use crate::geom::region::{Curve, Cycle, CycleKind, Located, Piece, Region, Vertex};
use crate::geom::region_area::cycle_area;
use crate::geom::Point;
use crate::mesh::Triangulation;
use std::sync::OnceLock;

/// Which region of a node: its free region or one of its parts, as sadr
/// defines them or as the thesis does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RegionKind {
    /// R(P): every constraint.
    Free,
    /// LR(P): the lateral constraints (with their true orientation).
    Lateral,
    /// RR(P): the radial and hull-edge constraints.
    Radial,
    /// The thesis's LR: the intersection of the lateral triangles' discs.
    ThesisLateral,
    /// The thesis's R: thesis LR ∩ RR.
    ThesisFree,
}

impl RegionKind {
    /// The name the command line and the JSON use.
    pub fn name(self) -> &'static str {
        match self {
            RegionKind::Free => "free",
            RegionKind::Lateral => "lateral",
            RegionKind::Radial => "radial",
            RegionKind::ThesisLateral => "thesis-lateral",
            RegionKind::ThesisFree => "thesis-free",
        }
    }
}

/// A boundary piece of P's component: along constraint `constraint`
/// (index into `FreeRegion::constraints`; `None` = the circle at infinity)
/// from vertex `from` to vertex `to` (indices into `vertices`; `None` = at
/// infinity, or both `None` for a whole circle).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BoundaryPiece {
    /// The constraint it runs along (`None`: the circle at infinity).
    pub constraint: Option<usize>,
    /// Its first vertex (`None`: at infinity).
    pub from: Option<usize>,
    /// Its last vertex (`None`: at infinity).
    pub to: Option<usize>,
}

/// The free region of a node (or one of its parts, `which`), exactly: its
/// constraint curves, the arrangement they cut, P's component with its
/// boundary and exact vertices, its certified area and stability radius.
#[derive(Clone, Debug)]
pub struct FreeRegion {
    /// The node (its input index).
    pub node: u32,
    /// Where the node is: interior, next to the hull or on it.
    pub kind: NodeKind,
    /// Which region this is.
    pub which: RegionKind,
    /// Every constraint of the node (the region uses `used` of them).
    pub constraints: Vec<Constraint>,
    /// The indices of `constraints` that bound this region.
    pub used: Vec<usize>,
    /// The region's curves: those of `used`, then any clip-box lines.
    pub curves: Vec<Curve>,
    /// The arrangement of `curves`: its vertices, edges and cycles.
    pub region: Region,
    /// P's cycle in `region` (or, P on the boundary, one whose closure has P).
    pub cycle: Option<usize>,
    /// Open components of the whole feasible set.
    pub components: usize,
    /// P lies on the region's boundary (then ρ = 0 exactly).
    pub p_on_boundary: bool,
    /// P's component (or, P on the boundary, one whose closure has P) is bounded.
    pub bounded: bool,
    /// P's component, counter-clockwise, consecutive pieces on one curve merged.
    pub boundary: Vec<BoundaryPiece>,
    /// The boundary's vertices, exact (coordinates a + b√d).
    pub vertices: Vec<RootPoint>,
    /// The area of P's component (see [`FreeRegion::area`]).
    area: OnceLock<Interval>,
    /// The certified distance from P to the region's boundary.
    pub stability_radius: Interval,
}

impl FreeRegion {
    /// The stability radius tight to `bits` relative bits
    /// (`stability::precision`): for R from the node's whole constraint
    /// set, else (LR, RR) from the region's own.
    pub fn stability_radius_to(&self, t: &Triangulation, bits: u32) -> Interval {
        if self.stability_radius.is_tight(bits) {
            return self.stability_radius.clone();
        }
        if self.which == RegionKind::Free {
            if let Some((rho, _)) = super::precision::stability_radius(t, self.node, bits) {
                return rho;
            }
        }
        let family: Vec<Constraint> = self
            .used
            .iter()
            .map(|&k| self.constraints[k].clone())
            .collect();
        let p = t.points().point(self.node);
        let prec = super::precision::working_precision(bits);
        super::radius::stability_radius_at(&family, &p, prec).0
    }

    /// [`FreeRegion::area`] tight to `bits` relative bits
    /// (`stability::precision`).
    pub fn area_to(&self, bits: u32) -> Interval {
        match self.cycle {
            Some(_) if self.area().is_tight(bits) => self.area().clone(),
            Some(k) => crate::geom::region_area::cycle_area_to(
                &self.curves,
                &self.region.vertices,
                &self.region.cycles[k].pieces,
                bits,
            ),
            None => Interval::zero(),
        }
    }

    /// The area of P's component (or of the one whose closure has P),
    /// certified: infinite when unbounded, zero when there is none;
    /// computed (Green's theorem in MPFR) on first use.
    pub fn area(&self) -> &Interval {
        self.area.get_or_init(|| match self.cycle {
            Some(k) => cycle_area(
                &self.curves,
                &self.region.vertices,
                &self.region.cycles[k].pieces,
            ),
            None => Interval::zero(),
        })
    }
}

/// The free region (or one of its parts) of vertex `p`; `None` if p is not
/// a vertex of the triangulation.
pub fn free_region(t: &Triangulation, p: u32, which: RegionKind) -> Option<FreeRegion> {
    free_region_within(t, p, which, Vec::new())
}

/// The region cut by extra curves (a clip box: lines with the box on their
/// left), which belong to no constraint: their boundary pieces have
/// `constraint` `None` and the stability radius ignores them.
pub fn free_region_within(
    t: &Triangulation,
    p: u32,
    which: RegionKind,
    clip: Vec<Curve>,
) -> Option<FreeRegion> {
    if which == RegionKind::Free && clip.is_empty() {
        if let Some(fr) = free_region_float_first(t, p) {
            return Some(fr);
        }
    }
    exact_free_region_within(t, p, which, clip)
}

/// P's free region as an ordered boundary with exact (symbolic) vertices
/// ([`free_region_boundary`]): the float-first construction when it
/// decides everything, else the exact one. This is what `sadr bench
/// free-region` measures; the full [`FreeRegion`] adds the exact
/// constraint coefficients, materialised one-root vertices and the MPFR
/// area.
#[derive(Debug)]
pub enum Boundary<'w> {
    /// Written over the caller's storage.
    Fast(&'w FastRegion),
    /// Built by the exact construction (the float-first one stepped aside).
    Exact(Box<FreeRegion>),
}

/// The ordered boundary of P's free region, the float-first one written
/// over `fast`, whose storage it reuses (a default `FastRegion` to start
/// with: a loop over many nodes then allocates nothing per node once
/// warm); `None` if p is not a vertex.
pub fn free_region_boundary<'w>(
    t: &Triangulation,
    p: u32,
    fast: &'w mut FastRegion,
) -> Option<Boundary<'w>> {
    if fast_free_region_into(t, p, fast).is_some() {
        return Some(Boundary::Fast(fast));
    }
    let exact = free_region_exact(t, p, RegionKind::Free)?;
    Some(Boundary::Exact(Box::new(exact)))
}

/// The free region built by the float-first construction alone; `None`
/// where it steps aside.
pub fn free_region_float_first(t: &Triangulation, p: u32) -> Option<FreeRegion> {
    fast_free_region(t, p).and_then(|f| from_fast(t, p, &f))
}

/// The free region (or one of its parts) built by the exact construction
/// alone, never the float-first one (for tests that compare the two).
pub fn free_region_exact(t: &Triangulation, p: u32, which: RegionKind) -> Option<FreeRegion> {
    exact_free_region_within(t, p, which, Vec::new())
}

fn exact_free_region_within(
    t: &Triangulation,
    p: u32,
    which: RegionKind,
    clip: Vec<Curve>,
) -> Option<FreeRegion> {
    let nb = neighbourhood(t, p)?;
    let all = constraints(t, &nb);
    let (used, family): (Vec<usize>, Vec<Constraint>) = select(&all, which).into_iter().unzip();
    let refs: Vec<&Constraint> = family.iter().collect();
    let mut cur = curves(t, &refs);
    cur.extend(clip);
    let region = Region::new(&cur);
    let point = t.points().point(p);
    let (rho, on_boundary) = match which {
        RegionKind::Free => super::radius::stability_radius_of(t, p)?,
        _ => stability_radius(&family, &point),
    };
    let components = region.count_components(&cur);
    let cycle = if on_boundary {
        region
            .touching(&cur, &point)
            .map(Located::Cycle)
            .unwrap_or(Located::Outside)
    } else {
        region.locate(&cur, &point)
    };
    let mut fr = FreeRegion {
        node: p,
        kind: nb.kind,
        which,
        constraints: all,
        used: used.clone(),
        curves: Vec::new(),
        cycle: None,
        components,
        p_on_boundary: on_boundary,
        bounded: false,
        boundary: Vec::new(),
        vertices: Vec::new(),
        area: OnceLock::new(),
        stability_radius: rho,
        region,
    };
    match cycle {
        Located::Cycle(k) => {
            fr.cycle = Some(k);
            let cyc = &fr.region.cycles[k];
            fr.bounded = cyc.kind != CycleKind::Unbounded;
            let _ = fr
                .area
                .set(cyc.area.clone().unwrap_or_else(|| Interval::infinite(PREC)));
            let (pieces, verts) = describe(&fr.region, &cyc.pieces, &used);
            fr.boundary = pieces;
            fr.vertices = verts;
        }
        Located::Plane => {
            fr.bounded = false;
            let _ = fr.area.set(Interval::infinite(PREC));
        }
        Located::Outside => {
            let _ = fr.area.set(Interval::zero());
        }
    }
    fr.curves = cur;
    Some(fr)
}

/// The free region from the float-first construction: exact constraints
/// and curves, vertices exact (known points) or lazy (roots of a named
/// pair), one outer cycle per component; `None` when the exact constraint
/// list differs from the sources (identical constraints merged).
fn from_fast(t: &Triangulation, p: u32, fast: &FastRegion) -> Option<FreeRegion> {
    let nb = neighbourhood(t, p)?;
    // The exact sources in order, with the fast path's among them (it
    // drops repeats of three points at degree 3, which merge anyway).
    let srcs = sources(t, &nb);
    let (all, of_source) = constraints_of(t, &srcs);
    // Fast curve i is exact constraint map[i]: itself, or the one it was
    // merged into (four cocircular points: the same curve and side through
    // two triples, which the fast path leaves apart when it never compares
    // them; the same set either way, named as the exact list names it).
    let mut map = Vec::with_capacity(fast.sources.len());
    let mut j = 0;
    for s in &fast.sources {
        while j < srcs.len() && !(srcs[j].ty == s.ty && srcs[j].through == s.through()) {
            j += 1;
        }
        map.push((*of_source.get(j)?)?);
        j += 1;
    }
    let mut hit = vec![false; all.len()];
    map.iter().for_each(|&m| hit[m] = true);
    if hit.contains(&false) {
        return None;
    }
    let refs: Vec<&Constraint> = all.iter().collect();
    let cur = curves(t, &refs);
    let pts = t.points();
    let pv = pts.ef(p);
    let mut index = vec![usize::MAX; fast.region.vertices.len()];
    let mut vertices: Vec<Vertex> = Vec::new();
    for pc in fast.region.cycles().flatten() {
        let v = pc.from as usize;
        if index[v] != usize::MAX {
            continue;
        }
        index[v] = vertices.len();
        let fv = &fast.region.vertices[v];
        let approx = [fv.z[0] + pv[0], fv.z[1] + pv[1]];
        vertices.push(match fv.key {
            VertexKey::Known(id) => {
                let q = pts.point(id);
                let mut on: Vec<usize> = (0..fast.curves.len())
                    .filter(|&i| fast.curves[i].knows(id))
                    .map(|i| map[i])
                    .collect();
                on.sort_unstable();
                on.dedup();
                Vertex::exact(RootPoint::rational(q.x, q.y), on, approx)
            }
            VertexKey::Meet {
                first,
                second,
                root,
            } => {
                let (i, j) = (map[first as usize], map[second as usize]);
                Vertex::lazy(
                    &cur[i].g,
                    &cur[j].g,
                    root as usize,
                    vec![i.min(j), i.max(j)],
                    approx,
                )
            }
        });
    }
    let cycles: Vec<Cycle> = fast
        .region
        .cycles()
        .map(|cyc| {
            let pieces: Vec<Piece> = cyc
                .iter()
                .map(|pc| Piece {
                    curve: Some(map[pc.curve as usize]),
                    from: Some(index[pc.from as usize]),
                    to: Some(index[pc.to as usize]),
                })
                .collect();
            // Outer, as the float-first construction proves; the area of
            // P's cycle is computed when asked for.
            Cycle {
                pieces,
                kind: CycleKind::Outer,
                area: None,
            }
        })
        .collect();
    let (rho, on_boundary) = super::radius::stability_radius_of(t, p)?;
    if on_boundary {
        return None;
    }
    let region = Region {
        vertices,
        cycles,
        opposed: false,
    };
    let k = fast.cycle;
    let used: Vec<usize> = (0..all.len()).collect();
    let (boundary, verts) = describe(&region, &region.cycles[k].pieces, &used);
    Some(FreeRegion {
        node: p,
        kind: nb.kind,
        which: RegionKind::Free,
        constraints: all,
        used,
        curves: cur,
        cycle: Some(k),
        components: region.cycles.len(),
        p_on_boundary: false,
        bounded: true,
        boundary,
        vertices: verts,
        area: OnceLock::new(),
        stability_radius: rho,
        region,
    })
}

/// The constraints of a region family, with their indices among all; the
/// thesis's variant replaces each lateral complement by its disc.
fn select(all: &[Constraint], which: RegionKind) -> Vec<(usize, Constraint)> {
    let lateral = |c: &Constraint| c.ty == ConstraintType::Lateral;
    let radial = |c: &Constraint| matches!(c.ty, ConstraintType::Radial | ConstraintType::HullEdge);
    let thesis = |c: &Constraint| -> Option<Constraint> {
        if c.g.is_line() {
            return None;
        }
        let mut d = c.clone();
        if d.g.a > 0 {
            d.g = d.g.negated();
        }
        Some(d)
    };
    all.iter()
        .enumerate()
        .filter_map(|(i, c)| match which {
            RegionKind::Free => Some((i, c.clone())),
            RegionKind::Lateral => lateral(c).then(|| (i, c.clone())),
            RegionKind::Radial => radial(c).then(|| (i, c.clone())),
            RegionKind::ThesisLateral => {
                (if lateral(c) { thesis(c) } else { None }).map(|d| (i, d))
            }
            RegionKind::ThesisFree => {
                if lateral(c) {
                    thesis(c).map(|d| (i, d))
                } else {
                    radial(c).then(|| (i, c.clone()))
                }
            }
        })
        .collect()
}

/// Merges consecutive pieces on one curve and numbers the vertices.
fn describe(
    region: &Region,
    pieces: &[Piece],
    used: &[usize],
) -> (Vec<BoundaryPiece>, Vec<RootPoint>) {
    let mut merged: Vec<Piece> = Vec::new();
    for p in pieces {
        if let Some(last) = merged.last_mut() {
            if last.curve.is_some() && last.curve == p.curve && last.to == p.from {
                last.to = p.to;
                continue;
            }
        }
        merged.push(*p);
    }
    // The cycle may start in the middle of a run on one curve.
    if merged.len() > 1 {
        let (first, last) = (merged[0], merged[merged.len() - 1]);
        if first.curve.is_some() && first.curve == last.curve && last.to == first.from {
            merged[0].from = last.from;
            merged.pop();
        }
    }
    // Start at the lexicographically least rotation of the constraint
    // sequence, so that every construction prints the same boundary.
    let m = merged.len();
    let seq: Vec<Option<usize>> = merged.iter().map(|p| p.curve).collect();
    let key = |s: usize| -> Vec<Option<usize>> { (0..m).map(|i| seq[(s + i) % m]).collect() };
    if let Some(best) = (0..m).min_by_key(|&s| key(s)) {
        merged.rotate_left(best);
    }
    if merged.len() == 1 && merged[0].from.is_some() && merged[0].from == merged[0].to {
        // One curve all round: a whole circle.
        merged[0].from = None;
        merged[0].to = None;
    }
    let mut ids: Vec<usize> = Vec::new();
    let mut id_of = |v: Option<usize>| -> Option<usize> {
        let v = v?;
        Some(ids.iter().position(|&x| x == v).unwrap_or_else(|| {
            ids.push(v);
            ids.len() - 1
        }))
    };
    let out: Vec<BoundaryPiece> = merged
        .iter()
        .map(|p| {
            let from = id_of(p.from);
            let to = id_of(p.to);
            BoundaryPiece {
                constraint: p.curve.and_then(|c| used.get(c).copied()),
                from,
                to,
            }
        })
        .collect();
    let verts = ids
        .iter()
        .map(|&v| region.vertices[v].point().clone())
        .collect();
    (out, verts)
}

/// P as an exact point (for callers).
pub fn node_point(t: &Triangulation, p: u32) -> Point {
    t.points().point(p)
}
