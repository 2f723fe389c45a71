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

use super::error::RefineError;
use crate::geom::{Point, PointSet};
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use crate::stability::radius::stability_radii;
use crate::stability::slide::slide;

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
    /// Nodes inside a straight piece of the boundary: ρ of their free
    /// interval along it (`stability::slide`), over ℓ.
    pub boundary: Spread,
    /// Boundary nodes that cannot slide (corners: their two boundary
    /// edges are not collinear), left out of `boundary`.
    pub corners: usize,
    /// ρ/ℓ (lower ends) of the nodes off the boundary, by node index.
    pub interior_values: Vec<(u32, f64)>,
}

/// The stability of a mesh (`refine::Mesh`, triangles counter-clockwise)
/// whose points the triangles may not all use (Chew's deleted points):
/// the used ones renumbered from 0, then [`mesh_stability`].
pub fn stability_of_mesh(
    mesh: &super::Mesh,
    on_boundary: &[bool],
) -> Result<MeshStability, RefineError> {
    let mut renamed = vec![u32::MAX; mesh.points.len()];
    let (mut points, mut flags) = (Vec::new(), Vec::new());
    for &v in mesh.triangles.iter().flatten() {
        if renamed[v as usize] == u32::MAX {
            renamed[v as usize] = points.len() as u32;
            points.push(mesh.points[v as usize].clone());
            flags.push(on_boundary.get(v as usize).copied().unwrap_or(false));
        }
    }
    let triangles: Vec<[u32; 3]> = mesh
        .triangles
        .iter()
        .map(|t| t.map(|v| renamed[v as usize]))
        .collect();
    mesh_stability(&points, &triangles, &flags)
}

/// The stability of a mesh: its nodes `points` (exact), its domain's
/// triangles (counter-clockwise), and which nodes lie on the domain's
/// boundary (a segment or the hull). Nodes off the boundary: ρ in the
/// Delaunay triangulation of all the nodes; nodes on it: ρ of their free
/// interval along their boundary piece, in the mesh (`stability::slide`).
pub fn mesh_stability(
    points: &[Point],
    triangles: &[[u32; 3]],
    on_boundary: &[bool],
) -> Result<MeshStability, RefineError> {
    let t = Triangulation::new(PointSet::from_points(points.to_vec())?)?;
    let radii = stability_radii(&t);
    let mut interior = Vec::new();
    let mut zi = 0;
    for v in 0..points.len() as u32 {
        if on_boundary.get(v as usize).copied().unwrap_or(false) {
            continue;
        }
        let Some(([lo, hi], _)) = radii.of(v) else {
            continue; // a duplicate
        };
        let l = shortest_dt_edge(&t, v);
        interior.push((v, if l > 0.0 { lo / l } else { 0.0 }));
        zi += usize::from(hi == 0.0);
    }
    let (boundary, zb, corners) = boundary_slides(points, triangles, on_boundary);
    let values: Vec<f64> = interior.iter().map(|x| x.1).collect();
    Ok(MeshStability {
        interior: Spread::of(&values, zi),
        boundary: Spread::of(&boundary, zb),
        corners,
        interior_values: interior,
    })
}

/// ρ/ℓ (lower ends) of the boundary nodes that can slide, how many of them
/// are certainly at ρ = 0, and how many boundary nodes are corners.
fn boundary_slides(
    points: &[Point],
    triangles: &[[u32; 3]],
    on_boundary: &[bool],
) -> (Vec<f64>, usize, usize) {
    use crate::geom::predicates::orient_rational;
    use std::collections::HashMap;
    let mut apex: HashMap<(u32, u32), u32> = HashMap::with_capacity(3 * triangles.len());
    let mut star: Vec<Vec<[u32; 3]>> = vec![Vec::new(); points.len()];
    for &[a, b, c] in triangles {
        apex.insert((a, b), c);
        apex.insert((b, c), a);
        apex.insert((c, a), b);
        star[a as usize].push([a, b, c]);
        star[b as usize].push([b, c, a]);
        star[c as usize].push([c, a, b]);
    }
    let across = |u: u32, v: u32| apex.get(&(u, v)).copied();
    let (mut values, mut zero, mut corners) = (Vec::new(), 0, 0);
    for v in 0..points.len() as u32 {
        if !on_boundary.get(v as usize).copied().unwrap_or(false) || star[v as usize].is_empty() {
            continue;
        }
        // Boundary edges at v: v → x with no triangle on the other side,
        // and y → v likewise.
        let s = &star[v as usize];
        let out: Vec<u32> = s
            .iter()
            .map(|t| t[1])
            .filter(|&x| across(x, v).is_none())
            .collect();
        let inn: Vec<u32> = s
            .iter()
            .map(|t| t[2])
            .filter(|&y| across(v, y).is_none())
            .collect();
        let (&[x], &[y]) = (&out[..], &inn[..]) else {
            corners += 1;
            continue;
        };
        let (pv, px, py) = (
            &points[v as usize],
            &points[x as usize],
            &points[y as usize],
        );
        let between = {
            let dot = (rug::Rational::from(&px.x - &pv.x) * rug::Rational::from(&py.x - &pv.x))
                + (rug::Rational::from(&px.y - &pv.y) * rug::Rational::from(&py.y - &pv.y));
            dot < 0
        };
        if orient_rational(py, pv, px) != 0 || !between {
            corners += 1;
            continue;
        }
        let sl = slide(|u| points[u as usize].clone(), v, (y, x), s, across);
        let l = s
            .iter()
            .flat_map(|t| [t[1], t[2]])
            .map(|u| {
                let (a, b) = (points[u as usize].approx(), pv.approx());
                (a[0] - b[0]).hypot(a[1] - b[1])
            })
            .fold(f64::INFINITY, f64::min);
        let lo = sl.radius.lo.to_f64_round(rug::float::Round::Down);
        values.push(if l > 0.0 { lo / l } else { 0.0 });
        zero += usize::from(sl.on_boundary || sl.radius.hi == 0);
    }
    (values, zero, corners)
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
