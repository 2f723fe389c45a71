//! Triangle quality. The refinement decisions ("is this triangle skinny?")
//! are exact; the measures printed (angles in degrees, ratios) are f64.
//!
//! The angle α at vertex a of (a, b, c), with u = b - a, v = c - a, is
//! below θ < 90° iff it is acute and cos²α > cos²θ:
//! u·v > 0 and (u·v)² > cos²θ |u|²|v|². cos²θ is irrational for most θ:
//! it is replaced by a 256-bit rational c (`AngleBound::cos2`), so the
//! bound decided exactly is the angle θ' with cos²θ' = c, within 2⁻²⁵⁰ of
//! θ. The filter (`Ef`) decides first; rationals when it cannot.

use crate::exact::{to_f64_nearest, Ef, Sign};
use crate::geom::approx::ef_point;
use crate::geom::Point;
use rug::{Float, Rational};

#[derive(Clone, Debug)]
pub struct AngleBound {
    pub degrees: f64,
    pub cos2: Rational,
    cos2_ef: Ef,
}

impl AngleBound {
    /// The bound θ in degrees, 0 < θ < 90.
    pub fn new(degrees: f64) -> Option<AngleBound> {
        if !(degrees > 0.0 && degrees < 90.0) {
            return None;
        }
        let prec = 256;
        let rad = Float::with_val(
            prec,
            Float::with_val(prec, degrees) * Float::with_val(prec, rug::float::Constant::Pi),
        ) / 180u32;
        let cos2 = Float::with_val(prec, rad.cos_ref())
            .square()
            .to_rational()?;
        let cos2_ef = Ef::rounded(to_f64_nearest(&cos2));
        Some(AngleBound {
            degrees,
            cos2,
            cos2_ef,
        })
    }

    /// Whether the angle at a of the triangle (a, b, c) is below θ, exactly.
    pub fn angle_below(&self, a: &Point, b: &Point, c: &Point) -> bool {
        self.angle_below_filtered(ef_point(a), ef_point(b), ef_point(c))
            .unwrap_or_else(|| self.angle_below_exact(a, b, c))
    }

    /// The filter's answer from f64 enclosures of the corners, if it knows.
    pub fn angle_below_filtered(&self, ea: [Ef; 2], eb: [Ef; 2], ec: [Ef; 2]) -> Option<bool> {
        let u = [eb[0] - ea[0], eb[1] - ea[1]];
        let v = [ec[0] - ea[0], ec[1] - ea[1]];
        let dot = u[0] * v[0] + u[1] * v[1];
        let lhs = dot.square()
            - self.cos2_ef * (u[0].square() + u[1].square()) * (v[0].square() + v[1].square());
        match (dot.sign(), lhs.sign()) {
            (Some(Sign::Negative | Sign::Zero), _) => Some(false),
            (Some(Sign::Positive), Some(sl)) => Some(sl == Sign::Positive),
            _ => None,
        }
    }

    /// The same decision in rationals.
    pub fn angle_below_exact(&self, a: &Point, b: &Point, c: &Point) -> bool {
        let u = [Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y)];
        let v = [Rational::from(&c.x - &a.x), Rational::from(&c.y - &a.y)];
        let dot = Rational::from(&u[0] * &v[0]) + Rational::from(&u[1] * &v[1]);
        if dot <= 0 {
            return false;
        }
        let n = (Rational::from(u[0].square_ref()) + Rational::from(u[1].square_ref()))
            * (Rational::from(v[0].square_ref()) + Rational::from(v[1].square_ref()));
        dot.square() > n * &self.cos2
    }

    /// Whether some angle of the triangle is below θ.
    pub fn skinny(&self, t: [&Point; 3]) -> bool {
        (0..3).any(|k| self.angle_below(t[k], t[(k + 1) % 3], t[(k + 2) % 3]))
    }
}

/// The three angles of a triangle in degrees (display only).
pub fn angles_deg(t: [[f64; 2]; 3]) -> [f64; 3] {
    let ang = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]);
        (u[0] * v[1] - u[1] * v[0])
            .abs()
            .atan2(u[0] * v[0] + u[1] * v[1])
            .to_degrees()
    };
    [
        ang(t[0], t[1], t[2]),
        ang(t[1], t[2], t[0]),
        ang(t[2], t[0], t[1]),
    ]
}

/// Area of a counter-clockwise triangle (display only).
pub fn area(t: [[f64; 2]; 3]) -> f64 {
    0.5 * ((t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]))
}

/// Circumradius over shortest edge (display only): 1/(2 sin α_min).
pub fn radius_edge(t: [[f64; 2]; 3]) -> f64 {
    let m = angles_deg(t)
        .into_iter()
        .fold(f64::INFINITY, f64::min)
        .to_radians();
    1.0 / (2.0 * m.sin())
}

/// The thesis's aspect ratio: long over short side of the smallest
/// enclosing rectangle (which has a side along an edge of the triangle),
/// display only.
pub fn aspect_ratio(t: [[f64; 2]; 3]) -> f64 {
    let mut best: Option<(f64, f64)> = None;
    for k in 0..3 {
        let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
        let d = [b[0] - a[0], b[1] - a[1]];
        let len = d[0].hypot(d[1]);
        if len == 0.0 {
            continue;
        }
        let u = [d[0] / len, d[1] / len];
        let proj = |p: [f64; 2]| (p[0] - a[0]) * u[0] + (p[1] - a[1]) * u[1];
        let pc = proj(c);
        let width = len.max(pc) - 0.0f64.min(pc);
        let height = ((c[0] - a[0]) * u[1] - (c[1] - a[1]) * u[0]).abs();
        if best.is_none_or(|(w, h)| width * height < w * h) {
            best = Some((width, height));
        }
    }
    best.map(|(w, h)| w.max(h) / w.min(h))
        .unwrap_or(f64::INFINITY)
}

/// Summary of a mesh's quality.
#[derive(Clone, Debug, Default)]
pub struct Quality {
    pub triangles: usize,
    pub min_angle_deg: f64,
    pub max_angle_deg: f64,
    pub max_area: f64,
    pub max_radius_edge: f64,
    /// Triangles with an angle below the bound (decided exactly).
    pub skinny: usize,
    /// Skinny triangles with one angle below the bound (needles: one short
    /// edge) and with two (caps: the third angle near 180°), exactly.
    pub needles: usize,
    pub caps: usize,
    pub max_aspect_ratio: f64,
    /// Histogram of minimum angles in 10° bins: `[0,10)`, ..., `[50,60]`.
    pub min_angle_histogram: [usize; 6],
}

/// The quality of `triangles` over `points`.
pub fn quality(
    points: &[Point],
    approx: &[[f64; 2]],
    triangles: &[[u32; 3]],
    bound: &AngleBound,
) -> Quality {
    let mut q = Quality {
        triangles: triangles.len(),
        min_angle_deg: 180.0,
        ..Quality::default()
    };
    // The filter's enclosures, once per point.
    let ef: Vec<[Ef; 2]> = points.iter().map(ef_point).collect();
    for t in triangles {
        let f = t.map(|v| approx[v as usize]);
        let a = angles_deg(f);
        let lo = a.iter().cloned().fold(f64::INFINITY, f64::min);
        q.min_angle_deg = q.min_angle_deg.min(lo);
        q.max_angle_deg = q.max_angle_deg.max(a.iter().cloned().fold(0.0, f64::max));
        q.max_area = q.max_area.max(area(f));
        q.max_radius_edge = q.max_radius_edge.max(radius_edge(f));
        q.min_angle_histogram[((lo / 10.0) as usize).min(5)] += 1;
        let below = (0..3)
            .filter(|&k| {
                let (a, b, c) = (
                    t[k] as usize,
                    t[(k + 1) % 3] as usize,
                    t[(k + 2) % 3] as usize,
                );
                bound
                    .angle_below_filtered(ef[a], ef[b], ef[c])
                    .unwrap_or_else(|| bound.angle_below_exact(&points[a], &points[b], &points[c]))
            })
            .count();
        q.skinny += usize::from(below > 0);
        q.needles += usize::from(below == 1);
        q.caps += usize::from(below >= 2);
        q.max_aspect_ratio = q.max_aspect_ratio.max(aspect_ratio(f));
    }
    if triangles.is_empty() {
        q.min_angle_deg = 0.0;
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aspect_ratios() {
        // Right isosceles: the rectangle on a leg is 1 × 1.
        assert!((aspect_ratio([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]) - 1.0).abs() < 1e-12);
        // Equilateral: on any side, 1 × √3/2.
        let r = aspect_ratio([[0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]]);
        assert!((r - 2.0 / 3f64.sqrt()).abs() < 1e-12);
        // A cap: base 10, height 0.1: 100.
        assert!((aspect_ratio([[0.0, 0.0], [10.0, 0.0], [5.0, 0.1]]) - 100.0).abs() < 1e-9);
    }
}
