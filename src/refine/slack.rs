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
//! sweeps (`area_cap`) then visit.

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

/// How many rings of neighbours around the triangles over the cap the
/// capped sweeps visit.
const CAP_RINGS: usize = 2;

/// Twice the area of domain face f, in f64 (a count, not a decision).
fn twice_area(t: &Triangulation, f: u32) -> f64 {
    let [a, b, c] = t.face_vertices(f).map(|v| t.points().approx(v));
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Inserts slack points into `t` (a mesh of `vertices` vertices under the
/// area bound `max_area`): the f64 centroids of evenly spaced domain
/// triangles in Hilbert order, as many as bring the mean area to
/// `SLACK_MEAN` of the bound (each point adds two triangles), at most
/// `SLACK_SHARE` of `vertices`. Returns the new vertices (off the
/// boundary: each is inside a triangle's interior).
pub fn slack_points(
    t: &mut Triangulation,
    max_area: f64,
    vertices: usize,
) -> Result<Vec<u32>, crate::mesh::DomainError> {
    let faces = t.domain_faces();
    let total: f64 = faces.iter().map(|&f| twice_area(t, f)).sum::<f64>() / 2.0;
    let need = (total / (SLACK_MEAN * max_area) - faces.len() as f64) / 2.0;
    let most = (SLACK_SHARE * vertices as f64).floor();
    let count = need.ceil().clamp(0.0, most) as usize;
    if count == 0 {
        return Ok(Vec::new());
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
    Ok(added)
}

/// The vertices of `free` (in their order) within `CAP_RINGS` edges of a
/// domain triangle whose area is above `cap` or of a vertex inside the
/// diametral circle of a subsegment opposite it (f64 tests: the vertices
/// whose capped targets differ from their plain ones).
pub fn over_cap(t: &Triangulation, free: &[u32], cap: f64) -> Vec<u32> {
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
    within_rings(t, seeds, CAP_RINGS, free)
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
