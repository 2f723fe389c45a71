//! The thesis's iterative refinements (§4.2), each reporting, per
//! iteration, the number of points, triangles and skinny triangles:
//!
//! - CG: insert the centroid of every triangle, re-triangulate (Delaunay);
//! - CC: insert circumcentres that lie strictly inside the convex hull (the
//!   domain), re-triangulate. The thesis does not say which triangles; the
//!   variants are `All` (every triangle), `Interior` (triangles with no
//!   vertex on the hull: the thesis's Fig. 4.11 "internal elements") and
//!   `Skinny` (triangles with an angle below the bound);
//! - quadrangulation: each triangle becomes three quadrilaterals through
//!   its centroid g and edge midpoints, each split by its diagonal from the
//!   original vertex to g: the 6 triangles (a, m_ab, g), (a, g, m_ca), ...
//!   per triangle (6k from k). The result is a triangulation with these
//!   triangles, not a Delaunay one (that is the method).
//!
//! Midpoints and centroids of exact points are exact; with rounding they
//! and circumcentres are rounded to the nearest f64 (`Steiner::Rounded`).

use super::error::{RefineError, SizeLimitAt};
use super::quality::AngleBound;
use crate::exact::to_f64_nearest;
use crate::geom::construct::circumcircle;
use crate::geom::predicates::orient_rational;
use crate::geom::{Point, PointSet};
use crate::mesh::Triangulation;
use rug::Rational;
use std::collections::HashMap;

/// How Steiner points are stored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Steiner {
    /// Exact rationals (sizes grow with every iteration).
    Exact,
    /// Rounded to the nearest f64 (predicates stay exact on them).
    Rounded,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CcVariant {
    All,
    Interior,
    Skinny,
}

/// Points, counter-clockwise triangles over them.
#[derive(Clone, Debug)]
pub struct Mesh {
    pub points: Vec<Point>,
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    pub fn of(t: &Triangulation) -> Mesh {
        Mesh {
            points: (0..t.num_points() as u32)
                .map(|i| t.points().point(i))
                .collect(),
            triangles: t.triangles().collect(),
        }
    }

    /// The mesh without the points no triangle and no segment uses (points
    /// deleted by Chew's algorithm, merged duplicates), except the first
    /// `keep` (the input's); the segments renumbered alike.
    pub fn compacted(&self, keep: usize, segments: &[(u32, u32)]) -> (Mesh, Vec<(u32, u32)>) {
        let mut used = vec![false; self.points.len()];
        used.iter_mut().take(keep).for_each(|u| *u = true);
        for &v in self
            .triangles
            .iter()
            .flatten()
            .chain(segments.iter().flat_map(|s| [&s.0, &s.1]))
        {
            used[v as usize] = true;
        }
        let mut map = vec![u32::MAX; self.points.len()];
        let mut points = Vec::new();
        for (v, p) in self.points.iter().enumerate() {
            if used[v] {
                map[v] = points.len() as u32;
                points.push(p.clone());
            }
        }
        let triangles = self
            .triangles
            .iter()
            .map(|t| t.map(|v| map[v as usize]))
            .collect();
        let segs = segments
            .iter()
            .map(|&(a, b)| (map[a as usize], map[b as usize]))
            .collect();
        (Mesh { points, triangles }, segs)
    }

    /// The points some triangle uses (merged duplicates and deleted points
    /// are not vertices).
    pub fn vertex_count(&self) -> usize {
        let mut used = vec![false; self.points.len()];
        for &v in self.triangles.iter().flatten() {
            used[v as usize] = true;
        }
        used.iter().filter(|&&u| u).count()
    }

    pub fn skinny(&self, bound: &AngleBound) -> usize {
        self.triangles
            .iter()
            .filter(|t| bound.skinny(t.map(|v| &self.points[v as usize])))
            .count()
    }
}

/// One row of a refinement table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IterationStats {
    pub iteration: usize,
    pub points: usize,
    pub triangles: usize,
    pub skinny: usize,
    /// The coordinates' total size: bits of every numerator and denominator.
    pub bits: u64,
    /// The largest coordinate's size (numerator and denominator) in bits.
    pub largest_bits: u64,
}

/// Exact Steiner points are refused beyond this total size of coordinates
/// (2^31 bits, 256 MiB): each CC round triples the bits of a circumcentre,
/// so a run that would need more ends with a message, not an exhausted
/// memory.
pub const EXACT_LIMIT_BITS: u64 = 1 << 31;

/// The size of a point's coordinates in bits (numerators and denominators).
pub fn point_bits(p: &Point) -> u64 {
    let b = |q: &Rational| {
        u64::from(q.numer().significant_bits()) + u64::from(q.denom().significant_bits())
    };
    b(&p.x) + b(&p.y)
}

fn round_too_large(round: usize, limit: u64) -> RefineError {
    RefineError::ExactSizeLimit {
        limit_bits: limit,
        at: SizeLimitAt::Round(round),
    }
}

fn stats(iteration: usize, m: &Mesh, bound: &AngleBound) -> IterationStats {
    let (bits, largest_bits) = m
        .points
        .iter()
        .map(point_bits)
        .fold((0, 0), |(sum, most), b| (sum + b, most.max(b)));
    IterationStats {
        iteration,
        points: m.vertex_count(),
        triangles: m.triangles.len(),
        skinny: m.skinny(bound),
        bits,
        largest_bits,
    }
}

pub fn steiner(p: Point, mode: Steiner) -> Point {
    match mode {
        Steiner::Exact => p,
        Steiner::Rounded => Point::new(
            Rational::from_f64(to_f64_nearest(&p.x)).unwrap_or(p.x),
            Rational::from_f64(to_f64_nearest(&p.y)).unwrap_or(p.y),
        ),
    }
}

pub fn centroid(t: [&Point; 3]) -> Point {
    let x = Rational::from(&t[0].x + &t[1].x) + &t[2].x;
    let y = Rational::from(&t[0].y + &t[1].y) + &t[2].y;
    Point::new(x / 3u32, y / 3u32)
}

pub fn midpoint(a: &Point, b: &Point) -> Point {
    Point::new(
        Rational::from(&a.x + &b.x) / 2u32,
        Rational::from(&a.y + &b.y) / 2u32,
    )
}

fn delaunay(points: Vec<Point>) -> Result<Triangulation, RefineError> {
    Ok(Triangulation::new(PointSet::from_points(points)?)?)
}

/// Whether q is strictly inside the convex polygon `hull` (counter-clockwise).
pub fn inside_hull(hull: &[Point], q: &Point) -> bool {
    let n = hull.len();
    (0..n).all(|k| orient_rational(&hull[k], &hull[(k + 1) % n], q) > 0)
}

/// CG or CC refinement of the Delaunay triangulation of `points`:
/// `iterations` rounds, with the table (row 0 = the input).
pub fn refine_insert(
    points: Vec<Point>,
    iterations: usize,
    bound: &AngleBound,
    cc: Option<CcVariant>,
    mode: Steiner,
    progress: impl FnMut(&IterationStats),
) -> Result<(Mesh, Vec<IterationStats>), RefineError> {
    refine_insert_within(
        points,
        iterations,
        bound,
        cc,
        mode,
        EXACT_LIMIT_BITS,
        progress,
    )
}

/// [`refine_insert`] with exact coordinates limited to `limit` bits in all.
fn refine_insert_within(
    points: Vec<Point>,
    iterations: usize,
    bound: &AngleBound,
    cc: Option<CcVariant>,
    mode: Steiner,
    limit: u64,
    mut progress: impl FnMut(&IterationStats),
) -> Result<(Mesh, Vec<IterationStats>), RefineError> {
    let mut t = delaunay(points)?;
    let mut mesh = Mesh::of(&t);
    let mut rows = vec![stats(0, &mesh, bound)];
    progress(&rows[0]);
    for it in 1..=iterations {
        let hull_ids = t.hull();
        let hull: Vec<Point> = hull_ids.iter().map(|&v| t.points().point(v)).collect();
        let mut on_hull = vec![false; t.num_points()];
        for &v in &hull_ids {
            on_hull[v as usize] = true;
        }
        let mut new = Vec::new();
        let mut bits = rows.last().map_or(0, |r| r.bits);
        for tri in &mesh.triangles {
            let p = tri.map(|v| &mesh.points[v as usize]);
            let q = match cc {
                None => Some(centroid(p)),
                Some(variant) => {
                    let wanted = match variant {
                        CcVariant::All => true,
                        CcVariant::Interior => tri.iter().all(|&v| !on_hull[v as usize]),
                        CcVariant::Skinny => bound.skinny(p),
                    };
                    if wanted {
                        circumcircle(p[0], p[1], p[2])
                            .map(|c| c.0)
                            .filter(|c| inside_hull(&hull, c))
                    } else {
                        None
                    }
                }
            };
            if let Some(q) = q {
                let q = steiner(q, mode);
                if mode == Steiner::Exact {
                    bits += point_bits(&q);
                    if bits > limit {
                        return Err(round_too_large(it, limit));
                    }
                }
                new.push(q);
            }
        }
        let mut pts = mesh.points.clone();
        pts.extend(new);
        t = delaunay(pts)?;
        mesh = Mesh::of(&t);
        let row = stats(it, &mesh, bound);
        progress(&row);
        rows.push(row);
    }
    Ok((mesh, rows))
}

/// Quadrangulation refinement of the Delaunay triangulation of `points`.
pub fn refine_quad(
    points: Vec<Point>,
    iterations: usize,
    bound: &AngleBound,
    mode: Steiner,
    mut progress: impl FnMut(&IterationStats),
) -> Result<(Mesh, Vec<IterationStats>), RefineError> {
    let mut mesh = Mesh::of(&delaunay(points)?);
    let mut rows = vec![stats(0, &mesh, bound)];
    progress(&rows[0]);
    for it in 1..=iterations {
        // A round makes 3.5 points per triangle (centroid, half of each
        // edge's midpoint), each about as large as the largest point: a
        // centroid has at most two bits more, given 8 bits of margin.
        let last = rows.last().map_or((0, 0), |r| (r.bits, r.largest_bits));
        let estimate = last.0 as f64 + 3.5 * mesh.triangles.len() as f64 * (last.1 + 8) as f64;
        if mode == Steiner::Exact && estimate > EXACT_LIMIT_BITS as f64 {
            return Err(round_too_large(it, EXACT_LIMIT_BITS));
        }
        mesh = quadrangulate(&mesh, mode);
        let row = stats(it, &mesh, bound);
        progress(&row);
        rows.push(row);
    }
    Ok((mesh, rows))
}

/// One round: 6 triangles per triangle (shared edge midpoints created once).
pub fn quadrangulate(m: &Mesh, mode: Steiner) -> Mesh {
    let mut points = m.points.clone();
    let mut mids: HashMap<(u32, u32), u32> = HashMap::new();
    let mut mid = |a: u32, b: u32, points: &mut Vec<Point>| -> u32 {
        let key = (a.min(b), a.max(b));
        *mids.entry(key).or_insert_with(|| {
            points.push(midpoint(&points[a as usize], &points[b as usize]));
            points.len() as u32 - 1
        })
    };
    let mut triangles = Vec::with_capacity(6 * m.triangles.len());
    for &[a, b, c] in &m.triangles {
        let (mab, mbc, mca) = (
            mid(a, b, &mut points),
            mid(b, c, &mut points),
            mid(c, a, &mut points),
        );
        let exact = centroid([a, b, c].map(|v| &points[v as usize]));
        let fan = |g: u32| {
            [
                [a, mab, g],
                [a, g, mca],
                [b, mbc, g],
                [b, g, mab],
                [c, mca, g],
                [c, g, mbc],
            ]
        };
        // A rounded centroid must keep the six triangles counter-clockwise
        // (it can only fail for triangles a few ulps wide): else exact.
        points.push(steiner(exact.clone(), mode));
        let g = points.len() as u32 - 1;
        let ccw = |t: &[u32; 3], pts: &[Point]| {
            orient_rational(
                &pts[t[0] as usize],
                &pts[t[1] as usize],
                &pts[t[2] as usize],
            ) > 0
        };
        if mode == Steiner::Rounded && !fan(g).iter().all(|t| ccw(t, &points)) {
            points[g as usize] = exact;
        }
        triangles.extend(fan(g));
    }
    Mesh { points, triangles }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<Point> {
        [(0, 0), (7, 1), (6, 9), (-1, 5), (2, 3)]
            .iter()
            .map(|&(x, y)| Point::new(Rational::from(x) / 3u32, Rational::from(y) / 7u32))
            .collect()
    }

    #[test]
    fn exact_rounds_report_their_size_and_stop_at_the_limit() {
        let bound = AngleBound::new(20.0).expect("bound");
        let cc = Some(CcVariant::All);
        let (_, rows) =
            refine_insert(square(), 2, &bound, cc, Steiner::Exact, |_| {}).expect("refine");
        // Each round's circumcentres are larger than the last round's points.
        assert!(rows[0].bits > 0 && rows[1].largest_bits > rows[0].largest_bits);
        assert!(rows[2].largest_bits > rows[1].largest_bits && rows[2].bits > rows[1].bits);
        let limit = rows[1].bits + 1;
        let e = refine_insert_within(square(), 3, &bound, cc, Steiner::Exact, limit, |_| {})
            .expect_err("over the limit");
        assert_eq!(
            e,
            RefineError::ExactSizeLimit {
                limit_bits: limit,
                at: SizeLimitAt::Round(2)
            }
        );
        let message = e.to_string();
        assert!(
            message.contains("in round 2") && message.contains("leave out --exact"),
            "{message}"
        );
        // Rounded points are not limited (their size is bounded).
        let (_, rounded) =
            refine_insert_within(square(), 3, &bound, cc, Steiner::Rounded, limit, |_| {})
                .expect("rounded");
        assert!(rounded[3].largest_bits <= 2 * 2 * 1100);
    }
}
