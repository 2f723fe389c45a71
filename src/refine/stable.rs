//! Stability-aware refinement (new; the thesis's goal made a method):
//! Ruppert's refinement, then every free Steiner point (not on a segment)
//! is relocated inside its own free region, by the certified centroid or
//! the largest empty circle (`stability::relocate`), when the move
//! certainly raises its stability radius and every triangle around it
//! keeps the angle and area bounds (decided exactly on the moved point).
//!
//! A move keeps the connectivity (the target is in the free region, decided
//! exactly), so the mesh stays the constrained Delaunay triangulation it
//! was; the points are visited in insertion order, each on the current
//! mesh, so every move is certified against the positions before it.

use super::quality::AngleBound;
use super::ruppert::{ruppert, RuppertOptions, RuppertResult};
use crate::geom::predicates::orient_rational;
use crate::geom::Point;
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use crate::stability::radius::stability_radius_of;
use crate::stability::relocate::{relocate, Method, Options};
use rug::Rational;

/// What the relocation pass did.
#[derive(Clone, Debug, Default)]
pub struct StableReport {
    /// Free Steiner points considered.
    pub candidates: usize,
    /// Those points (the radii below are in this order).
    pub vertices: Vec<u32>,
    /// Points moved.
    pub moved: usize,
    /// Targets refused because a triangle would break the bounds.
    pub refused_quality: usize,
    /// Stability radii (lower ends, display) of the free Steiner points,
    /// after Ruppert and after the pass.
    pub rho_before: Vec<f64>,
    pub rho_after: Vec<f64>,
    /// The moved points and where Ruppert had put them.
    pub moved_from: Vec<(u32, Point)>,
}

/// [min, median, mean] of some radii (display); zeros when empty.
pub fn summary(v: &[f64]) -> [f64; 3] {
    let mut w = v.to_vec();
    w.sort_by(f64::total_cmp);
    let mean = w.iter().sum::<f64>() / w.len().max(1) as f64;
    [
        w.first().copied().unwrap_or(0.0),
        w.get(w.len() / 2).copied().unwrap_or(0.0),
        mean,
    ]
}

/// Whether the triangles around v, with v at q, keep the bounds.
fn star_keeps_bounds(
    t: &Triangulation,
    v: u32,
    q: &Point,
    bound: &AngleBound,
    twice_max: Option<&Rational>,
) -> bool {
    let pt = |u: u32| {
        if u == v {
            q.clone()
        } else {
            t.points().point(u)
        }
    };
    t.faces_around(v)
        .into_iter()
        .filter(|&f| t.in_domain(f))
        .all(|f| {
            let p = t.face_vertices(f).map(pt);
            !bound.skinny([&p[0], &p[1], &p[2]])
                && twice_max.is_none_or(|m| orient_rational(&p[0], &p[1], &p[2]) <= *m)
        })
}

/// Whether v is a free point: not on a constrained edge, not on the hull.
fn free(t: &Triangulation, v: u32) -> bool {
    let nb = t.neighbours(v);
    !nb.contains(&GHOST) && nb.iter().all(|&w| !t.is_constrained_pair(v, w))
}

fn radii(t: &Triangulation, vs: &[u32]) -> Vec<f64> {
    vs.iter()
        .map(|&v| {
            stability_radius_of(t, v)
                .map(|r| r.0.to_f64_pair()[0])
                .unwrap_or(0.0)
        })
        .collect()
}

/// Ruppert, then the relocation pass.
pub fn stable_refine(
    points: Vec<Point>,
    segments: &[(u32, u32)],
    holes: &[Point],
    opts: RuppertOptions,
    method: Method,
    mut progress: impl FnMut(usize, usize),
) -> Result<(RuppertResult, StableReport), String> {
    let bound = opts.bound.clone();
    let twice_max = opts.max_area.as_ref().map(|m| Rational::from(m * 2u32));
    let mut r = ruppert(points, segments, holes, opts, |_, _| {})?;
    let t = &mut r.triangulation;
    let steiner: Vec<u32> = (r.input_points as u32..t.num_points() as u32)
        .filter(|&v| t.is_vertex(v) && free(t, v))
        .collect();
    let mut rep = StableReport {
        candidates: steiner.len(),
        vertices: steiner.clone(),
        rho_before: radii(t, &steiner),
        ..Default::default()
    };
    let ropts = Options::default();
    for (k, &v) in steiner.iter().enumerate() {
        if k % 256 == 0 {
            progress(k, steiner.len());
        }
        let Some(rel) = relocate(t, v, method, &ropts) else {
            continue;
        };
        let (Some(q), true) = (rel.target, rel.improves) else {
            continue;
        };
        if !star_keeps_bounds(t, v, &q, &bound, twice_max.as_ref()) {
            rep.refused_quality += 1;
            continue;
        }
        rep.moved_from.push((v, t.points().point(v)));
        t.move_point(v, q).map_err(|e| e.to_string())?;
        rep.moved += 1;
    }
    rep.rho_after = radii(t, &steiner);
    // The mesh's points changed: refresh the copy the result carries.
    for &v in &steiner {
        r.mesh.points[v as usize] = r.triangulation.points().point(v);
    }
    Ok((r, rep))
}
