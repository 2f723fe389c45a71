//! Toussaint's largest empty circle of a free region's boundary samples,
//! certified: the Delaunay triangulation of the samples (rounded to
//! doubles, exact predicates), its circumcentres (the Voronoi vertices),
//! largest first, the best certified clearance to the exact arcs among
//! those inside K (P's component), and an upper bound on the best
//! clearance any point of K has. The search (`search`) is shared by the
//! exact path (`largest_empty_circle`, rational samples on the exact
//! region) and the float-first one (`fast_lec`).
//! `proofs/largest-empty-circle.md`.

use super::free_region::FreeRegion;
use super::radius::stability_radius;
use super::relocate::{
    component_cycles, component_piece_samples, feasible_in_component, single_component, LecDetail,
};
use crate::exact::interval::PREC;
use crate::exact::{simplest_between, to_f64_nearest, Ef, Interval, Sign};
use crate::geom::approx as approx_geom;
use crate::geom::boundary_samples::{spacing_bound, Spread};
use crate::geom::construct::circumcircle;
use crate::geom::gcircle::ApproxCircle;
use crate::geom::{Point, PointSet};
use crate::mesh::small_delaunay::small_delaunay;
use crate::mesh::Triangulation;
use rug::Rational;

/// The most samples on the longest piece (`--samples` allows as many).
pub const MAX_SAMPLES: usize = 4096;

/// The sample counts to try, `s` first: when no Voronoi vertex of the
/// samples lies inside K, or the best is not `settled` (a region thin for
/// its length: triangles across it have their circumcentres outside or
/// near its ends), four times as many, up to `MAX_SAMPLES`.
pub fn sample_schedule(s: usize) -> impl Iterator<Item = usize> {
    std::iter::successors(Some(s.max(1)), |&k| {
        (k < MAX_SAMPLES).then(|| (4 * k).min(MAX_SAMPLES))
    })
}

/// How far above the clearance found the bound U on the optimum may be
/// before `sample_schedule` tries more samples.
pub const GAP: f64 = 2.0;

/// Whether a search with certified clearance `lo` and bound `upper` on
/// the optimum (`None`: a clipped region, no bound) is close enough:
/// U ≤ GAP·lo. A choice of effort, not a decision: every result is
/// certified, this only says whether a denser sampling is worth its cost.
pub fn settled(lo: f64, upper: Option<&Interval>) -> bool {
    upper.is_none_or(|u| u.to_f64_pair()[1] <= GAP * lo)
}

/// A Voronoi vertex of the rounded samples: bounds on its circumradius,
/// and its centre enclosed in f64 (rounded from the exact centre where
/// the filter could not bound it) once `search` takes it (`place`).
pub(super) struct Candidate {
    pub m: [Ef; 2],
    /// Bounds on the circumradius.
    pub r: [f64; 2],
    pub tri: [u32; 3],
    /// Whether `m` is set.
    placed: bool,
}

impl Candidate {
    /// Encloses the centre: m = a + (v_y|u|² - u_y|v|², u_x|v|² - v_x|u|²)
    /// / (2 u × v) by the filter (`approx::circumcentre`), else the exact
    /// circumcentre rounded. `None` if the triangle is degenerate.
    fn place(&mut self, mesh: &SampleMesh) -> Option<()> {
        if self.placed {
            return Some(());
        }
        let [a, b, c] = self.tri.map(|v| mesh.approx(v).map(Ef::exact));
        self.m = match approx_geom::circumcentre(a, b, c) {
            Some((m, _)) => m,
            None => {
                let (m, _) = mesh.circumcircle(self.tri)?;
                [
                    Ef::rounded(to_f64_nearest(&m.x)),
                    Ef::rounded(to_f64_nearest(&m.y)),
                ]
            }
        };
        self.placed = true;
        Some(())
    }
}

/// The exact Delaunay triangulation of the rounded samples: its vertices
/// are the samples in insertion order (not the order given), and its
/// triangles; a repeat is merged into its first copy.
pub(super) struct SampleMesh {
    pub points: Vec<[f64; 2]>,
    pub triangles: Vec<[u32; 3]>,
    /// The number of distinct samples.
    pub distinct: usize,
}

impl SampleMesh {
    fn approx(&self, v: u32) -> [f64; 2] {
        self.points[v as usize]
    }

    /// The exact circumcircle (centre, squared radius) of a triangle.
    fn circumcircle(&self, tri: [u32; 3]) -> Option<(Point, Rational)> {
        let [a, b, c] = tri.map(|v| {
            let [x, y] = self.points[v as usize];
            Point::from_f64(x, y)
        });
        circumcircle(&a?, &b?, &c?)
    }
}

/// The samples' `SampleMesh`; `None` when they do not span a triangle.
///
/// The samples come in travel order, nearly on a few circles. Inserted in
/// that order, each new one is cocircular enough with the last arc's to
/// conflict with most of its triangles (quadratic flips); in bit-reversed
/// order each one halves a gap between earlier ones and conflicts with
/// the few triangles at that gap, as a random order would, deterministically;
/// the walk to sample i starts at i with its lowest bit cleared, an earlier
/// and nearby one. `small_delaunay` triangulates them (two thirds of the
/// general triangulator's instructions), the general one where it declines
/// a degeneracy (a repeat, a sample on an edge).
pub(super) fn sample_triangulation(rounded: &[[f64; 2]]) -> Option<SampleMesh> {
    let n = rounded.len();
    let bits = usize::BITS - n.saturating_sub(1).leading_zeros();
    let order: Vec<usize> = (0..1usize << bits)
        .map(|i| {
            i.reverse_bits()
                .checked_shr(usize::BITS - bits)
                .unwrap_or(0)
        })
        .filter(|&i| i < n)
        .collect();
    let mut at = vec![0u32; n]; // where each sample is inserted
    for (k, &i) in order.iter().enumerate() {
        at[i] = k as u32;
    }
    let points: Vec<[f64; 2]> = order.iter().map(|&i| rounded[i]).collect();
    let near: Vec<u32> = order
        .iter()
        .map(|&i| if i == 0 { u32::MAX } else { at[i & (i - 1)] })
        .collect();
    if let Some(triangles) = small_delaunay(&points, &near) {
        return Some(SampleMesh {
            points,
            triangles,
            distinct: n,
        });
    }
    let dt = Triangulation::in_given_order(PointSet::from_f64(&points).ok()?, &near).ok()?;
    Some(SampleMesh {
        triangles: dt.triangles().collect(),
        distinct: n - dt.duplicates().len(),
        points,
    })
}

/// The Voronoi vertices of the samples (the circumcentres of `dt`'s
/// triangles) with their circumradii, centres not yet placed, in no order
/// (`search` takes them largest first).
///
/// The radius without the centre: r = |u||v||w| / (2|u × v|) for the sides
/// u = b - a, v = c - a, w = c - b (abc / 4·area), bounded in f64 with a
/// static error bound from the exact doubles (`approx::circumradius`);
/// exact where that declines.
pub(super) fn voronoi_vertices(mesh: &SampleMesh) -> Vec<Candidate> {
    let mut out: Vec<Candidate> = Vec::with_capacity(mesh.triangles.len());
    for &tri in &mesh.triangles {
        let [a, b, c] = tri.map(|v| mesh.approx(v));
        let r = match approx_geom::circumradius(a, b, c) {
            Some(r) => r,
            None => {
                let Some((_, r2)) = mesh.circumcircle(tri) else {
                    continue;
                };
                Interval::point(&r2).sqrt().to_f64_pair()
            }
        };
        out.push(Candidate {
            m: [Ef::exact(0.0); 2],
            r,
            tri,
            placed: false,
        });
    }
    out
}

/// What the search over the Voronoi vertices found.
pub(super) struct Found {
    /// The winner (index) and its certified clearance lower bound.
    pub best: Option<(usize, f64)>,
    /// The largest circumradius (upper bound) of a Voronoi vertex not
    /// certainly outside cl K: U's second term.
    pub top: f64,
    /// Voronoi vertices examined and found inside K.
    pub examined: usize,
}

/// Toussaint's choice over `cands`, taken largest circumradius first (from
/// a heap: the search usually stops after a few): `classify` says
/// Some(true) for a centre in K, Some(false) for one certainly outside
/// cl K, None otherwise; `clearance` gives a certified lower bound on an
/// inside centre's clearance. A clearance is at most the distance to the
/// samples plus e (they are not in R), so once r + e is below the best
/// clearance's lower end nothing later can win, and the first centre not
/// certainly outside cl K already gave `top` (not for a clipped region:
/// box samples may be in R; every centre is examined).
pub(super) fn search(
    cands: &mut [Candidate],
    mesh: &SampleMesh,
    e_hi: f64,
    clipped: bool,
    mut classify: impl FnMut(&Candidate) -> Option<bool>,
    mut clearance: impl FnMut(&Candidate) -> f64,
) -> Found {
    let mut found = Found {
        best: None,
        top: 0.0,
        examined: 0,
    };
    let mut top_seen = false;
    // Radii are non-negative: their bits order them.
    let mut heap: std::collections::BinaryHeap<(u64, u32)> = cands
        .iter()
        .enumerate()
        .map(|(k, c)| (c.r[1].to_bits(), k as u32))
        .collect();
    while let Some((_, k)) = heap.pop() {
        let (k, cand) = (k as usize, &mut cands[k as usize]);
        if !clipped
            && found
                .best
                .is_some_and(|b| (cand.r[1] + e_hi).next_up() < b.1)
        {
            break;
        }
        if cand.place(mesh).is_none() {
            continue; // degenerate: no Voronoi vertex
        }
        let cand = &*cand;
        let inside = match classify(cand) {
            Some(false) => continue,
            Some(true) => true,
            None => false,
        };
        if !top_seen {
            found.top = cand.r[1];
            top_seen = true;
        }
        if inside {
            found.examined += 1;
            let lo = clearance(cand);
            if found.best.is_none_or(|b| lo > b.1) {
                found.best = Some((k, lo));
            }
        }
    }
    found
}

/// U = max(h', top) + e (h' the spacing to the rounded samples).
pub(super) fn optimum_upper(spacing: &Interval, top: f64, e: &Interval) -> Interval {
    spacing
        .max(&Interval::point(
            &Rational::from_f64(top).unwrap_or_default(),
        ))
        .add(e)
}

/// The details of a search, for the output.
pub(super) fn detail(
    samples: usize,
    cands: &[Candidate],
    found: &Found,
    spacing: Option<Interval>,
    optimum_upper: Option<Interval>,
) -> LecDetail {
    let f = |x: f64| rug::Float::with_val(PREC, x);
    LecDetail {
        samples,
        voronoi_vertices: cands.len(),
        candidates: found.examined,
        sample_clearance: match found.best {
            Some((k, _)) => Interval {
                lo: f(cands[k].r[0]),
                hi: f(cands[k].r[1]),
            },
            None => Interval::infinite(PREC),
        },
        spacing,
        optimum_upper,
    }
}

/// Toussaint's largest empty circle of the boundary samples of the exact
/// region, the centre chosen by certified clearance to the exact arcs.
/// Returns a short rational point near the best centre, and the details.
///
/// The samples S are exact points of the arcs; the Voronoi diagram is
/// that of their nearest doubles S' (fast, still exact predicates), each
/// within e of its sample (e enclosed from the exact difference). Every
/// bound then carries e: dist(x, ∂K) ≤ dist(x, S) ≤ dist(x, S') + e.
pub(super) fn largest_empty_circle(
    fr: &FreeRegion,
    s: usize,
    clipped: bool,
) -> (Option<Point>, Option<LecDetail>) {
    let cycles = component_cycles(fr);
    // A clip box's sides are long and no constraint: spread evenly, they
    // would take the samples from the arcs.
    let spread = if clipped {
        Spread::EveryPiece
    } else {
        Spread::EvenSpacing
    };
    let per_cycle = component_piece_samples(fr, &cycles, s, spread);
    let exact: Vec<&Point> = per_cycle.iter().flatten().flatten().collect();
    let mut e2 = Rational::new();
    let mut rounded: Vec<[f64; 2]> = Vec::with_capacity(exact.len());
    for p in &exact {
        let r = [to_f64_nearest(&p.x), to_f64_nearest(&p.y)];
        let dx = Rational::from_f64(r[0]).unwrap_or_default() - &p.x;
        let dy = Rational::from_f64(r[1]).unwrap_or_default() - &p.y;
        let d2 = dx.square() + dy.square();
        if d2 > e2 {
            e2 = d2;
        }
        rounded.push(r);
    }
    let e = Interval::point(&e2).sqrt();
    let Some(mesh) = sample_triangulation(&rounded) else {
        return (None, None);
    };
    let spacing = if clipped {
        None
    } else {
        let mut h: Option<Interval> = Some(Interval::zero());
        for (&c, per) in cycles.iter().zip(&per_cycle) {
            let pieces = &fr.region.cycles[c].pieces;
            h = match (
                h,
                spacing_bound(&fr.curves, &fr.region.vertices, pieces, per),
            ) {
                (Some(a), Some(b)) => Some(a.max(&b)),
                _ => None,
            };
        }
        h.map(|h| h.add(&e)) // to the rounded samples
    };
    let approx: Vec<ApproxCircle> = fr
        .constraints
        .iter()
        .map(|c| ApproxCircle::of(&c.g))
        .collect();
    let mut cands = voronoi_vertices(&mesh);
    let found = search(
        &mut cands,
        &mesh,
        e.to_f64_pair()[1],
        clipped,
        |c| classify(fr, &approx, c, &mesh),
        |c| clearance_lower(fr, &approx, c),
    );
    let optimum_upper = spacing.as_ref().map(|h| optimum_upper(h, found.top, &e));
    let out = detail(mesh.distinct, &cands, &found, spacing, optimum_upper);
    let target = found
        .best
        .and_then(|(k, lo)| centre_point(&cands[k], lo, &mesh));
    (target, Some(out))
}

/// The exact centre of a candidate (computed when needed).
fn exact_centre(cand: &Candidate, mesh: &SampleMesh) -> Option<Point> {
    mesh.circumcircle(cand.tri).map(|x| x.0)
}

/// Some(true): the centre is in K; Some(false): certainly not in R's
/// closure; None: otherwise (on the boundary, in another component, or
/// beyond the filter and on the boundary). Exact where the filter is not.
fn classify(
    fr: &FreeRegion,
    approx: &[ApproxCircle],
    cand: &Candidate,
    mesh: &SampleMesh,
) -> Option<bool> {
    let mut exact: Option<Point> = None;
    let mut all_positive = true;
    for (k, ag) in approx.iter().enumerate() {
        let sg = match ag.sign_at(&cand.m) {
            Some(s) => s,
            None => {
                if exact.is_none() {
                    exact = exact_centre(cand, mesh);
                }
                exact.as_ref().map(|m| fr.constraints[k].g.sign_at(m))?
            }
        };
        match sg {
            Sign::Negative => return Some(false),
            Sign::Zero => all_positive = false,
            Sign::Positive => {}
        }
    }
    if !all_positive {
        return None;
    }
    if single_component(fr) {
        return Some(true);
    }
    let m = exact.or_else(|| exact_centre(cand, mesh))?;
    feasible_in_component(fr, &m).then_some(true)
}

/// A certified lower bound on the clearance of a candidate: the filtered
/// distances to every constraint curve, else the exact ones.
fn clearance_lower(fr: &FreeRegion, approx: &[ApproxCircle], cand: &Candidate) -> f64 {
    let mut lo = f64::INFINITY;
    for ag in approx {
        match approx_geom::distance(ag, &cand.m) {
            Some(d) => lo = lo.min(approx_geom::bounds(d)[0]),
            None => {
                let m = Point::new(
                    Rational::from_f64(cand.m[0].v).unwrap_or_default(),
                    Rational::from_f64(cand.m[1].v).unwrap_or_default(),
                );
                // The distance at the centre's approximation, less the
                // approximation's error (distance is 1-Lipschitz).
                let err = cand.m[0].radius().hypot(cand.m[1].radius()) * (1.0 + 1e-15);
                let exact = stability_radius(&fr.constraints, &m).0.to_f64_pair()[0];
                return (exact - err).next_down();
            }
        }
    }
    lo
}

/// A short rational point within ρ·2^-20 per coordinate of the true centre
/// (ρ > 0 its clearance's lower bound): still in K, whose disc of radius ρ
/// about the centre lies in K, and its clearance is at least ρ(1 - 2^-19.5).
/// (The enclosure of the centre is at most half of the tolerance; otherwise
/// the exact centre is used, and returned as it is when ρ is not positive.)
fn centre_point(cand: &Candidate, rho_lo: f64, mesh: &SampleMesh) -> Option<Point> {
    let delta = rho_lo * 2f64.powi(-21);
    let enc = cand.m[0].radius().max(cand.m[1].radius());
    let (centre, d) = if rho_lo > 0.0 && enc < delta {
        let mid = |k: usize| Rational::from_f64(cand.m[k].v).unwrap_or_default();
        (Point::new(mid(0), mid(1)), delta)
    } else {
        let m = exact_centre(cand, mesh)?;
        if rho_lo <= 0.0 {
            return Some(m);
        }
        (m, 2.0 * delta)
    };
    let d = Rational::from_f64(d).unwrap_or_default();
    let near = |v: &Rational| simplest_between(&Rational::from(v - &d), &Rational::from(v + &d));
    Some(Point::new(near(&centre.x), near(&centre.y)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_schedule_quadruples_up_to_the_limit() {
        let s: Vec<usize> = sample_schedule(16).collect();
        assert_eq!(s, vec![16, 64, 256, 1024, 4096]);
        assert_eq!(sample_schedule(3000).collect::<Vec<_>>(), vec![3000, 4096]);
        assert_eq!(sample_schedule(4096).collect::<Vec<_>>(), vec![4096]);
        assert_eq!(sample_schedule(0).next(), Some(1));
    }

    #[test]
    fn settled_within_a_factor_two() {
        let u = |x: f64| Interval::point(&Rational::from_f64(x).unwrap_or_default());
        assert!(settled(0.5, Some(&u(1.0))));
        assert!(!settled(0.49, Some(&u(1.0))));
        assert!(settled(0.0, None), "a clipped region has no bound to meet");
    }
}
