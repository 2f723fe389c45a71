//! How stable a mesh is: the stability radius ρ of every node divided by
//! the length ℓ of its shortest edge (a scale-free number), summarised
//! separately for the nodes off the domain's boundary and on it.
//!
//! ρ is taken in the exact Delaunay triangulation of the mesh's vertices,
//! as `sadr stability` computes it from the mesh's `.node` file: the same
//! number for sadr's meshes and any other mesher's. A conforming mesh
//! (every segment a Delaunay edge, as Ruppert's and Mesh_2's are) is that
//! triangulation inside its domain. A node counts as ρ = 0 only when the
//! upper end of its certified enclosure is 0 (the node is certainly on the
//! boundary of its free region); the quantiles are of the lower ends (so
//! they never overstate).

use crate::geom::{Point, PointSet};
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use crate::stability::radius::stability_radii;

/// ρ/ℓ over a set of nodes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Spread {
    pub nodes: usize,
    /// Nodes whose ρ is certainly 0.
    pub zero: usize,
    pub min: f64,
    pub p1: f64,
    pub p5: f64,
    pub median: f64,
}

impl Spread {
    /// The spread of some values (lower ends of ρ/ℓ) with `zero` certain zeros.
    pub fn of(values: &[f64], zero: usize) -> Spread {
        let mut w = values.to_vec();
        w.sort_by(f64::total_cmp);
        let at = |q: f64| {
            if w.is_empty() {
                return 0.0;
            }
            w[((w.len() - 1) as f64 * q).round() as usize]
        };
        Spread {
            nodes: w.len(),
            zero,
            min: w.first().copied().unwrap_or(0.0),
            p1: at(0.01),
            p5: at(0.05),
            median: at(0.5),
        }
    }

    /// The share of nodes at ρ = 0.
    pub fn zero_share(&self) -> f64 {
        self.zero as f64 / self.nodes.max(1) as f64
    }
}

/// The stability of a mesh's nodes.
#[derive(Clone, Debug, Default)]
pub struct MeshStability {
    pub interior: Spread,
    pub boundary: Spread,
    /// ρ/ℓ (lower ends) of the nodes off the boundary, by node index.
    pub interior_values: Vec<(u32, f64)>,
}

/// The stability of the nodes `points` (exact), `on_boundary[i]` telling
/// which lie on the domain's boundary (a segment or the hull).
pub fn mesh_stability(points: &[Point], on_boundary: &[bool]) -> Result<MeshStability, String> {
    let set = PointSet::from_points(points.to_vec()).map_err(|e| e.to_string())?;
    let t = Triangulation::new(set).map_err(|e| e.to_string())?;
    let radii = stability_radii(&t);
    let mut interior = Vec::new();
    let mut boundary = Vec::new();
    let (mut zi, mut zb) = (0, 0);
    for v in 0..points.len() as u32 {
        let Some(([lo, hi], _)) = radii.of(v) else {
            continue; // a duplicate
        };
        let l = shortest_dt_edge(&t, v);
        let value = if l > 0.0 { lo / l } else { 0.0 };
        if on_boundary.get(v as usize).copied().unwrap_or(false) {
            boundary.push(value);
            zb += usize::from(hi == 0.0);
        } else {
            interior.push((v, value));
            zi += usize::from(hi == 0.0);
        }
    }
    let values: Vec<f64> = interior.iter().map(|x| x.1).collect();
    Ok(MeshStability {
        interior: Spread::of(&values, zi),
        boundary: Spread::of(&boundary, zb),
        interior_values: interior,
    })
}

fn shortest_dt_edge(t: &Triangulation, v: u32) -> f64 {
    let p = t.points().approx(v);
    t.neighbours(v)
        .into_iter()
        .filter(|&u| u != GHOST)
        .map(|u| {
            let a = t.points().approx(u);
            (a[0] - p[0]).hypot(a[1] - p[1])
        })
        .fold(f64::INFINITY, f64::min)
}

/// Which vertices of a refined mesh lie on its boundary: on a segment
/// (an end of a constrained edge) or on the convex hull.
pub fn boundary_flags(t: &Triangulation) -> Vec<bool> {
    let mut on = vec![false; t.num_points()];
    for (a, b) in t.constrained_edges() {
        on[a as usize] = true;
        on[b as usize] = true;
    }
    for v in t.hull() {
        on[v as usize] = true;
    }
    on
}
