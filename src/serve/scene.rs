//! What the page holds and sends with every request: exact points (as
//! strings or JSON numbers, read exactly), segments and holes. The server
//! keeps no state between requests; a scene is small next to the work done
//! on it.

use super::ApiError;
use crate::exact::to_f64_nearest;
use crate::geom::{Point, PointSet};
use crate::io::input::json_rational;
use crate::io::output::format_decimal_or_fraction;
use crate::mesh::Triangulation;
use rug::Rational;
use serde_json::{json, Value};

/// The largest scene a request may carry.
pub const MAX_POINTS: usize = 200_000;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    pub points: Vec<Point>,
    /// Segments as 0-based point indices (a `.poly` domain's).
    pub segments: Vec<(u32, u32)>,
    pub holes: Vec<Point>,
}

fn point_of(v: &Value, what: &str) -> Result<Point, ApiError> {
    let pair = v
        .as_array()
        .filter(|a| a.len() == 2)
        .ok_or_else(|| ApiError::bad(format!("{what} must be [x, y], got {v}")))?;
    let c = |k: usize| json_rational(&pair[k]).map_err(|e| ApiError::bad(format!("{what}: {e}")));
    Ok(Point::new(c(0)?, c(1)?))
}

fn points_of(v: Option<&Value>, what: &str) -> Result<Vec<Point>, ApiError> {
    let Some(v) = v else {
        return Ok(Vec::new());
    };
    let a = v
        .as_array()
        .ok_or_else(|| ApiError::bad(format!("\"{what}\" must be an array of [x, y]")))?;
    if a.len() > MAX_POINTS {
        return Err(ApiError::too_large(format!(
            "{} {what}: the explorer takes at most {MAX_POINTS}",
            a.len()
        )));
    }
    a.iter()
        .enumerate()
        .map(|(i, p)| point_of(p, &format!("{what}[{i}]")))
        .collect()
}

impl Scene {
    /// The scene under `key` of a request body.
    pub fn from_request(body: &Value, key: &str) -> Result<Scene, ApiError> {
        let s = body
            .get(key)
            .ok_or_else(|| ApiError::bad(format!("the request has no \"{key}\"")))?;
        let points = points_of(s.get("points"), "points")?;
        let holes = points_of(s.get("holes"), "holes")?;
        let mut segments = Vec::new();
        if let Some(v) = s.get("segments") {
            let a = v
                .as_array()
                .ok_or_else(|| ApiError::bad("\"segments\" must be an array of [a, b]"))?;
            for (k, seg) in a.iter().enumerate() {
                let ends: Option<Vec<u32>> =
                    seg.as_array().filter(|e| e.len() == 2).and_then(|e| {
                        e.iter()
                            .map(|x| {
                                x.as_u64()
                                    .filter(|&i| (i as usize) < points.len())
                                    .map(|i| i as u32)
                            })
                            .collect()
                    });
                let ends = ends.ok_or_else(|| {
                    ApiError::bad(format!(
                        "segments[{k}] must be two point indices below {}, got {seg}",
                        points.len()
                    ))
                })?;
                segments.push((ends[0], ends[1]));
            }
        }
        Ok(Scene {
            points,
            segments,
            holes,
        })
    }

    /// The scene as the page keeps it: exact coordinates as decimal or
    /// "p/q" strings, whichever is shorter (a double's exact decimal has
    /// up to 767 digits; as a fraction over its power of two, about 35).
    pub fn to_json(&self) -> Value {
        let p = |p: &Point| json!([exact_text(&p.x), exact_text(&p.y)]);
        json!({
            "points": self.points.iter().map(p).collect::<Vec<_>>(),
            "segments": self.segments.iter().map(|&(a, b)| [a, b]).collect::<Vec<_>>(),
            "holes": self.holes.iter().map(p).collect::<Vec<_>>(),
        })
    }

    pub fn is_domain(&self) -> bool {
        !self.segments.is_empty()
    }

    /// The Delaunay triangulation of the points, or the constrained one of
    /// the domain when there are segments.
    pub fn triangulate(&self) -> Result<Triangulation, ApiError> {
        let set =
            PointSet::from_points(self.points.clone()).map_err(|e| ApiError::bad(e.to_string()))?;
        if self.is_domain() {
            Triangulation::of_domain(set, &self.segments, &self.holes).map_err(ApiError::bad)
        } else {
            Triangulation::new(set).map_err(|e| ApiError::bad(e.to_string()))
        }
    }
}

/// A rational as the shorter of its decimal and its "p/q" (both exact).
pub fn exact_text(r: &Rational) -> String {
    let decimal = format_decimal_or_fraction(r);
    if decimal.len() <= 24 {
        return decimal;
    }
    let fraction = crate::exact::format_rational(r);
    if fraction.len() < decimal.len() {
        fraction
    } else {
        decimal
    }
}

/// An exact point from the page: [x, y] as strings or numbers.
pub fn point_arg(body: &Value, key: &str) -> Result<Point, ApiError> {
    let v = body
        .get(key)
        .ok_or_else(|| ApiError::bad(format!("the request has no \"{key}\"")))?;
    point_of(v, key)
}

/// Coordinates relative to `origin`, rounded to f64 once: the page draws
/// x − origin, so a view zoomed far into a cluster a few ulps wide still
/// separates its points.
pub struct Frame {
    origin: Option<Point>,
}

impl Frame {
    /// The request's "origin": [x, y], or {"origin": [x, y], "offset":
    /// [dx, dy]} (a new origin at an exact offset from the old: the page
    /// re-centres its view without rounding), or none.
    pub fn from_request(body: &Value) -> Result<Frame, ApiError> {
        Ok(Frame {
            origin: match body.get("origin") {
                None | Some(Value::Null) => None,
                Some(v) if v.is_object() => {
                    let o = point_of(v.get("origin").unwrap_or(&Value::Null), "origin.origin")?;
                    let d = point_of(v.get("offset").unwrap_or(&Value::Null), "origin.offset")?;
                    Some(Point::new(o.x + d.x, o.y + d.y))
                }
                Some(v) => Some(point_of(v, "origin")?),
            },
        })
    }

    /// The origin as the page keeps it (exact strings), or null.
    pub fn origin_json(&self) -> Value {
        match &self.origin {
            None => Value::Null,
            Some(o) => json!([exact_text(&o.x), exact_text(&o.y)]),
        }
    }

    pub fn map(&self, p: &Point) -> [f64; 2] {
        match &self.origin {
            None => p.approx(),
            Some(o) => [
                to_f64_nearest(&Rational::from(&p.x - &o.x)),
                to_f64_nearest(&Rational::from(&p.y - &o.y)),
            ],
        }
    }

    /// A one-root point (a free region's vertex) relative to the origin.
    pub fn map_root(&self, p: &crate::exact::RootPoint) -> [f64; 2] {
        match &self.origin {
            None => p.approx(),
            Some(o) => {
                let [x, y] = p.minus(o);
                [x.to_f64(), y.to_f64()]
            }
        }
    }

    /// The approximation of every point of a triangulation.
    pub fn all(&self, t: &Triangulation) -> Vec<[f64; 2]> {
        let pts = t.points();
        match &self.origin {
            None => pts.approx_all().to_vec(),
            Some(_) => (0..pts.len() as u32)
                .map(|i| self.map(&pts.point(i)))
                .collect(),
        }
    }
}
