//! The Voronoi diagram of a point set, read off its Delaunay triangulation
//! (the thesis's Figure 2.5): exact vertices, exact edge directions.
//!
//! Every Delaunay triangle's circumcentre is a Voronoi vertex; the
//! circumcentres of cocircular triangles coincide exactly and are merged,
//! so a vertex of degree > 3 (an integer grid's) is one vertex, not a
//! cluster of nearly equal ones. An interior Delaunay edge a–b between two
//! triangles gives the Voronoi edge between their circumcentres (none when
//! they are the same point); a hull edge a → b (the outside on its right)
//! gives the ray from its triangle's circumcentre in the outward normal
//! direction (b − a) rotated clockwise: (b_y − a_y, a_x − b_x).

use super::dcel::GHOST;
use super::Triangulation;
use crate::geom::construct::circumcircle;
use crate::geom::Point;
use rug::Rational;
use std::collections::{BTreeMap, HashMap};

/// One edge of the diagram, between the cells of `sites` (input indices).
#[derive(Clone, Debug, PartialEq)]
pub enum VoronoiEdge {
    /// The segment between two vertices (indices into `vertices`).
    Segment {
        from: usize,
        to: usize,
        sites: [u32; 2],
    },
    /// The ray from a vertex in an exact direction (unnormalised).
    Ray {
        from: usize,
        direction: [Rational; 2],
        sites: [u32; 2],
    },
}

#[derive(Clone, Debug, Default)]
pub struct Voronoi {
    /// Distinct exact circumcentres.
    pub vertices: Vec<Point>,
    pub edges: Vec<VoronoiEdge>,
}

impl Voronoi {
    /// The diagram of the triangulation's (non-duplicate) points. For a
    /// constrained triangulation it is the dual of the mesh, not a true
    /// Voronoi diagram.
    pub fn of(t: &Triangulation) -> Voronoi {
        let pts = t.points();
        let mut index: BTreeMap<(Rational, Rational), usize> = BTreeMap::new();
        let mut vertices = Vec::new();
        let mut of_triangle: HashMap<[u32; 3], usize> = HashMap::new();
        let tris: Vec<[u32; 3]> = t.triangles().collect();
        for tri in &tris {
            let [a, b, c] = tri.map(|v| pts.point(v));
            let Some((centre, _)) = circumcircle(&a, &b, &c) else {
                continue; // a triangulation has no flat triangle
            };
            let key = (centre.x.clone(), centre.y.clone());
            let k = *index.entry(key).or_insert_with(|| {
                vertices.push(centre);
                vertices.len() - 1
            });
            of_triangle.insert(canonical(*tri), k);
        }
        let mut edges = Vec::new();
        for tri in &tris {
            let Some(&from) = of_triangle.get(&canonical(*tri)) else {
                continue;
            };
            for i in 0..3 {
                let (a, b) = (tri[i], tri[(i + 1) % 3]);
                match t.apex(b, a) {
                    Some(c) if c != GHOST => {
                        if a > b {
                            continue; // the other triangle emits it
                        }
                        let Some(&to) = of_triangle.get(&canonical([b, a, c])) else {
                            continue;
                        };
                        if to != from {
                            edges.push(VoronoiEdge::Segment {
                                from,
                                to,
                                sites: [a, b],
                            });
                        }
                    }
                    _ => {
                        let (pa, pb) = (pts.point(a), pts.point(b));
                        let direction =
                            [Rational::from(&pb.y - &pa.y), Rational::from(&pa.x - &pb.x)];
                        edges.push(VoronoiEdge::Ray {
                            from,
                            direction,
                            sites: [a, b],
                        });
                    }
                }
            }
        }
        Voronoi { vertices, edges }
    }
}

fn canonical(t: [u32; 3]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&i| t[i]).unwrap_or(0);
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::PointSet;

    fn grid(n: i64) -> Triangulation {
        let pts: Vec<[f64; 2]> = (0..n)
            .flat_map(|i| (0..n).map(move |j| [i as f64, j as f64]))
            .collect();
        Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap()
    }

    #[test]
    fn a_grid_has_one_vertex_per_cell() {
        // 4×4 integer points: 3×3 unit squares, each split into two
        // cocircular triangles whose circumcentres coincide exactly.
        let v = Voronoi::of(&grid(4));
        assert_eq!(v.vertices.len(), 9);
        let mut centres: Vec<[f64; 2]> = v.vertices.iter().map(|p| p.approx()).collect();
        centres.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert_eq!(centres[0], [0.5, 0.5]);
        assert_eq!(centres[8], [2.5, 2.5]);
        // Between the 9 cell centres: 12 grid-adjacent segments; no
        // zero-length edge; 12 hull edges, one ray each.
        let segments = v
            .edges
            .iter()
            .filter(|e| matches!(e, VoronoiEdge::Segment { .. }))
            .count();
        let rays = v
            .edges
            .iter()
            .filter(|e| matches!(e, VoronoiEdge::Ray { .. }))
            .count();
        assert_eq!((segments, rays), (12, 12));
    }

    #[test]
    fn rays_point_outwards() {
        let pts = [[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]];
        let t = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
        let v = Voronoi::of(&t);
        assert_eq!(v.vertices, vec![Point::from_f64(2.0, 2.0).unwrap()]);
        let mut dirs: Vec<[f64; 2]> = v
            .edges
            .iter()
            .map(|e| match e {
                VoronoiEdge::Ray { direction, .. } => {
                    [direction[0].to_f64(), direction[1].to_f64()]
                }
                _ => panic!("a triangle's diagram has rays only"),
            })
            .collect();
        dirs.sort_by(|a, b| a.partial_cmp(b).unwrap());
        // Outward normals of the edges x = 0, y = 0 and x + y = 4.
        assert_eq!(dirs, vec![[-4.0, 0.0], [0.0, -4.0], [4.0, 4.0]]);
    }
}
