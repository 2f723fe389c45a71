//! Room under the area bound for the stable refinement's smoothing.
//!
//! The mean triangle area of a mesh is fixed by its vertex count: a
//! triangulation of a domain of area A with V vertices, B of them on the
//! boundary, has T = 2V − B − 2 + 2·holes triangles, so the mean is A/T
//! whatever the smoothing does. Where Ruppert's mesh is a grid close to
//! the area bound (on the L-shape at 10⁻³ each of its 768 triangles has
//! 97.7 % of it), no smoothing can make the triangles near-equilateral and
//! keep them all under the bound; the repair then inserts a point in
//! nearly every triangle the smoothing pushed over (two thirds more
//! vertices). `slack_points` inserts a few points first, where the mean is
//! above `SLACK_MEAN` of the bound, so that the mean falls to it, at most
//! `SLACK_SHARE` of the vertices; `over_cap` picks the vertices the capped
//! sweeps (`area_cap`) then visit, and `squeeze` takes the triangles those
//! sweeps leave over the cap under it.
//!
//! The same holds of a tight *part* of a mesh: on a U-shaped domain (the
//! rectangle [0, 3] × [0, 2] without [1, 2] × [1, 2]) at 10⁻³, 2 671 of
//! Ruppert's 6 483 triangles have 97.7 % of the bound and the mean is only
//! 77 %: counted over the whole mesh, no slack point goes in, and the
//! repair after the smoothing inserts 583 points (+17 %). So the count is
//! also taken over the tight triangles (those above `SLACK_MEAN`), when it
//! comes to `SLACK_GATE` of the vertices or
//! more, and the points go into tight triangles. Below the gate the tight
//! triangles are scattered among looser ones (0.1–0.8 % on the study's
//! curved and slanted domains), where the smoothing evens the areas out.

use super::smooth::{smooth, SmoothReport, Smoother, Sweeps};
use crate::exact::Sign;
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;

/// The mean triangle area, relative to the bound, that the slack points
/// bring a tight mesh down to.
pub const SLACK_MEAN: f64 = 0.93;

/// At most this share of the mesh's vertices is inserted as slack points
/// (the stable refinement's budget is 5 % more vertices than Ruppert's,
/// and the repair may add a few).
pub const SLACK_SHARE: f64 = 0.045;

/// The tight triangles' own count of slack points is used from this share
/// of the vertices on (see the module's documentation).
pub const SLACK_GATE: f64 = 0.01;

/// How many rings of neighbours around the triangles over the cap the
/// capped sweeps visit.
const CAP_RINGS: usize = 2;

/// Twice the area of domain face f, in f64 (a count, not a decision).
fn twice_area(t: &Triangulation, f: u32) -> f64 {
    let [a, b, c] = t.face_vertices(f).map(|v| t.points().approx(v));
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// How many points bring the mean area of triangles of total area `total`
/// to `SLACK_MEAN` of `max_area` (each point adds two triangles).
fn slack_need(total: f64, triangles: usize, max_area: f64) -> f64 {
    (total / (SLACK_MEAN * max_area) - triangles as f64) / 2.0
}

/// The slack points inserted, and whether the whole mesh was tight (its
/// mean area above `SLACK_MEAN` of the bound, not only a part of it).
#[derive(Clone, Debug, Default)]
pub struct Slack {
    /// The new vertices, each inside a triangle's interior (off the boundary).
    pub points: Vec<u32>,
    /// The mean area of the whole mesh was above `SLACK_MEAN` of the bound.
    pub whole_mesh: bool,
}

/// Inserts slack points into `t` (a mesh of `vertices` vertices under the
/// area bound `max_area`): the f64 centroids of evenly spaced tight domain
/// triangles (above `SLACK_MEAN` of the bound) in Hilbert order, as many
/// as bring the mean area of the mesh, or of its tight triangles when that
/// asks for `SLACK_GATE` of `vertices` or more, to `SLACK_MEAN` of the
/// bound, at most `SLACK_SHARE` of `vertices`.
pub fn slack_points(
    t: &mut Triangulation,
    max_area: f64,
    vertices: usize,
) -> Result<Slack, crate::mesh::DomainError> {
    let all = t.domain_faces();
    let areas: Vec<f64> = all.iter().map(|&f| twice_area(t, f) / 2.0).collect();
    let whole = slack_need(areas.iter().sum(), all.len(), max_area);
    let faces: Vec<u32> = all
        .iter()
        .zip(&areas)
        .filter(|(_, &a)| a > SLACK_MEAN * max_area)
        .map(|(&f, _)| f)
        .collect();
    let tight_area: f64 = areas.iter().filter(|&&a| a > SLACK_MEAN * max_area).sum();
    let tight = slack_need(tight_area, faces.len(), max_area);
    let need = if tight >= SLACK_GATE * vertices as f64 {
        whole.max(tight)
    } else {
        whole
    };
    let most = (SLACK_SHARE * vertices as f64)
        .floor()
        .min(faces.len() as f64);
    let count = need.ceil().clamp(0.0, most) as usize;
    let whole_mesh = whole > 0.0;
    if count == 0 {
        return Ok(Slack::default());
    }
    let centroid = |f: u32| {
        let [a, b, c] = t.face_vertices(f).map(|v| t.points().approx(v));
        [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0]
    };
    let centroids: Vec<[f64; 2]> = faces.iter().map(|&f| centroid(f)).collect();
    let ids: Vec<u32> = (0..faces.len() as u32).collect();
    let order = crate::mesh::order::hilbert_sorted(&centroids, &ids);
    let step = faces.len() as f64 / count as f64;
    let chosen: Vec<usize> = (0..count)
        .map(|k| order[((k as f64 + 0.5) * step) as usize] as usize)
        .collect();
    // Each point is kept only when it is strictly inside its triangle,
    // decided exactly on the rounded centroid: the chosen triangles'
    // interiors are disjoint and hold no vertex or segment, so a kept point
    // is in the domain, off every segment and no duplicate, whatever the
    // earlier insertions flipped (the triangle is the hint, not a premise).
    let corners: Vec<[u32; 3]> = chosen.iter().map(|&k| t.face_vertices(faces[k])).collect();
    let mut added = Vec::with_capacity(count);
    for (&k, &[a, b, c]) in chosen.iter().zip(&corners) {
        let [x, y] = centroids[k];
        let v = t.push_point_f64(x, y)?;
        let pts = t.points();
        let inside = [(a, b), (b, c), (c, a)]
            .iter()
            .all(|&(p, q)| pts.orient(p, q, v) == Sign::Positive);
        if !inside {
            t.pop_point();
            continue;
        }
        t.insert_point_near(v, faces[k]);
        added.push(v);
    }
    Ok(Slack {
        points: added,
        whole_mesh,
    })
}

/// The vertices of `free` (in their order) within `CAP_RINGS` edges of a
/// domain triangle whose area is above `cap` or of a vertex inside the
/// diametral circle of a subsegment opposite it (f64 tests: the vertices
/// whose capped targets differ from their plain ones).
pub fn over_cap(t: &Triangulation, free: &[u32], cap: f64) -> Vec<u32> {
    within_rings(t, over_cap_seeds(t, cap), CAP_RINGS, free)
}

/// The vertices of the domain triangles above `cap` in area and those
/// inside the diametral circle of a subsegment opposite them (f64 tests).
fn over_cap_seeds(t: &Triangulation, cap: f64) -> Vec<u32> {
    let pts = t.points();
    let mut seeds = Vec::new();
    for f in t.domain_faces() {
        let tri = t.face_vertices(f);
        if twice_area(t, f) > 2.0 * cap {
            seeds.extend(tri);
            continue;
        }
        for k in 0..3 {
            let (a, b, w) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
            if t.is_constrained_pair(a, b) {
                let [pa, pb, pw] = [a, b, w].map(|v| pts.approx(v));
                if (pa[0] - pw[0]) * (pb[0] - pw[0]) + (pa[1] - pw[1]) * (pb[1] - pw[1]) < 0.0 {
                    seeds.push(w);
                }
            }
        }
    }
    seeds
}

/// Sweeps of the squeeze at most.
pub const SQUEEZE_SWEEPS: usize = 20;

/// Takes the domain triangles left over the area bound `max_area` (f64)
/// under `cap` by moving their vertices as little as that takes: sweeps
/// over `over_cap`'s vertices of `free` whose target is the vertex itself,
/// moved to the nearest point under the cap (`area_cap::capped_offset`: a
/// vertex whose star is under it stays, one whose star cannot be brought
/// under it shrinks its largest triangle most), until no triangle is over
/// the bound and no vertex inside a diametral circle (what the repair
/// would insert a point for) or a sweep moves nothing, `SQUEEZE_SWEEPS`
/// at most.
///
/// Why: the capped sweeps aim at Lloyd's or ODT's target, so a triangle
/// whose vertices' targets lie beyond the cap stays pressed against it,
/// and where no single vertex can bring its star under the cap (two
/// opposite triangles of a star over it together) it stays over. On the
/// square, the L-shape and the rectangle at 9.77·10⁻⁴ (Ruppert's grids at
/// 99.95 % of the bound) the capped sweeps leave 12 to 19 triangles over
/// the bound by up to 0.5 % (one by 6 %); after the squeeze none is, and
/// the square and the L-shape need no repair point
/// (`a_grid_at_the_bound_is_squeezed_under_it_without_repair_points` in
/// `tests/ruppert.rs`; `sadr study refinement
/// docs/domains/{square,l-shape,rectangle}.poly --max-area 9.77e-4`). The
/// moves are targets: each is decided exactly (`smooth::step`) and the
/// bounds by the repair after.
pub fn squeeze(
    t: &mut Triangulation,
    free: &[u32],
    cap: f64,
    max_area: f64,
    smoother: Smoother,
    mut progress: impl FnMut(usize, usize),
) -> SmoothReport {
    let mut rep = SmoothReport::default();
    for k in 0..SQUEEZE_SWEEPS {
        if over_cap_seeds(t, max_area).is_empty() {
            break;
        }
        let over = over_cap(t, free, cap);
        // A relaxation of 0: the target is the vertex itself.
        let plan = Sweeps {
            smoother,
            count: 1,
            relaxation: 0.0,
            area_cap: Some(cap),
        };
        let one = smooth(t, &over, &[], plan, None, |_, _| {});
        rep.absorb(&one);
        rep.sweeps = k + 1;
        rep.last_step = one.last_step;
        progress(k + 1, SQUEEZE_SWEEPS);
        if one.moved == 0 {
            break; // what is left over, no move of these vertices mends
        }
    }
    rep
}

/// The vertices of `free` (in their order) within `rings` edges of one of
/// `seeds`.
pub fn within_rings(
    t: &Triangulation,
    seeds: impl IntoIterator<Item = u32>,
    rings: usize,
    free: &[u32],
) -> Vec<u32> {
    let mut near = vec![false; t.num_points()];
    let mut frontier = Vec::new();
    for v in seeds {
        if !near[v as usize] {
            near[v as usize] = true;
            frontier.push(v);
        }
    }
    for _ in 0..rings {
        let mut next = Vec::new();
        for &v in &frontier {
            for u in t.neighbours(v) {
                if u != GHOST && !near[u as usize] {
                    near[u as usize] = true;
                    next.push(u);
                }
            }
        }
        frontier = next;
    }
    free.iter().copied().filter(|&v| near[v as usize]).collect()
}
