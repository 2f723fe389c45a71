//! What the page draws over a triangulation, each decided exactly and sent
//! as f64 drawing coordinates: the triangles, the segments (a domain's, or
//! the hull's for a point set), the encroached segments, the skinny
//! triangles, the circumcircles, the Voronoi diagram and the thesis's
//! quadrangulation (its Figure 4.8).

use super::scene::Frame;
use crate::geom::construct::circumcircle;
use crate::geom::Point;
use crate::mesh::dcel::GHOST;
use crate::mesh::voronoi::Voronoi;
use crate::mesh::Triangulation;
use crate::refine::iterative::{centroid, midpoint};
use crate::refine::ruppert::encroaches;
use crate::refine::AngleBound;
use serde_json::{json, Value};

/// Which layers a request asks for.
#[derive(Default)]
pub struct Wanted {
    pub circumcircles: bool,
    pub encroached: bool,
    pub skinny: Option<AngleBound>,
    pub voronoi: bool,
    pub quad: bool,
}

impl Wanted {
    pub fn from_request(body: &Value) -> Result<Wanted, super::ApiError> {
        let l = body.get("layers").cloned().unwrap_or(Value::Null);
        let on = |k: &str| l.get(k).and_then(Value::as_bool).unwrap_or(false);
        let skinny = match l.get("skinny").and_then(Value::as_f64) {
            None => None,
            Some(d) => Some(AngleBound::new(d).ok_or_else(|| {
                super::ApiError::bad(format!(
                    "the skinny-triangle angle must be in (0, 90) degrees, got {d}"
                ))
            })?),
        };
        Ok(Wanted {
            circumcircles: on("circumcircles"),
            encroached: on("encroached"),
            skinny,
            voronoi: on("voronoi"),
            quad: on("quad"),
        })
    }
}

/// The segments a refinement protects: a domain's constrained edges, or
/// the hull edges of a point set (Ruppert's domain is then the hull).
pub fn segments(t: &Triangulation, domain: bool) -> Vec<(u32, u32)> {
    if domain {
        return t.constrained_edges();
    }
    let h = t.hull();
    (0..h.len()).map(|k| (h[k], h[(k + 1) % h.len()])).collect()
}

/// Segments with a vertex strictly inside their diametral circle (seen
/// from the triangles beside them, as Ruppert's algorithm checks).
pub fn encroached(t: &Triangulation, segs: &[(u32, u32)]) -> Vec<(u32, u32)> {
    segs.iter()
        .copied()
        .filter(|&(a, b)| {
            t.apexes(a, b)
                .into_iter()
                .any(|p| encroaches(t.points(), a, b, p))
        })
        .collect()
}

/// Indices (into `tris`) of the triangles with an angle below the bound.
pub fn skinny(t: &Triangulation, tris: &[[u32; 3]], bound: &AngleBound) -> Vec<usize> {
    let pts = t.points();
    tris.iter()
        .enumerate()
        .filter(|(_, tr)| {
            let p = tr.map(|v| pts.point(v));
            bound.skinny([&p[0], &p[1], &p[2]])
        })
        .map(|(k, _)| k)
        .collect()
}

fn corners(t: &Triangulation, tr: &[u32; 3]) -> [Point; 3] {
    tr.map(|v| t.points().point(v))
}

/// The mesh and the wanted layers as the page draws them.
pub fn mesh_json(t: &Triangulation, domain: bool, frame: &Frame, want: &Wanted) -> Value {
    let tris = t.shown_triangles();
    let segs = segments(t, domain);
    let n = t.num_points();
    let vertices = (0..n as u32).filter(|&v| t.is_vertex(v)).count();
    let mut out = json!({
        "xy": frame.all(t),
        "triangles": tris,
        "hull": t.hull(),
        "duplicates": t.duplicates().iter().map(|&(k, d)| [k, d]).collect::<Vec<_>>(),
        "segments": segs.iter().map(|&(a, b)| [a, b]).collect::<Vec<_>>(),
        "origin": frame.origin_json(),
        "counts": {"points": n, "vertices": vertices, "triangles": tris.len(), "segments": segs.len()},
    });
    if want.encroached {
        let e = encroached(t, &segs);
        out["counts"]["encroached"] = json!(e.len());
        out["encroached"] = json!(e.iter().map(|&(a, b)| [a, b]).collect::<Vec<_>>());
    }
    if let Some(b) = &want.skinny {
        let s = skinny(t, &tris, b);
        out["counts"]["skinny"] = json!(s.len());
        out["skinny"] = json!(s);
    }
    if want.circumcircles {
        let circles: Vec<[f64; 3]> = tris
            .iter()
            .filter_map(|tr| {
                let [a, b, c] = corners(t, tr);
                let (centre, r2) = circumcircle(&a, &b, &c)?;
                let [x, y] = frame.map(&centre);
                Some([x, y, crate::exact::to_f64_nearest(&r2).sqrt()])
            })
            .collect();
        out["counts"]["circumcircles"] = json!(circles.len());
        out["circumcircles"] = json!(circles);
    }
    if want.voronoi && !domain {
        let v = Voronoi::of(t);
        let far = {
            let b = bbox(&frame.all(t));
            4.0 * ((b[2] - b[0]).max(b[3] - b[1])).max(1e-300)
        };
        let at = |k: usize| frame.map(&v.vertices[k]);
        let lines: Vec<[f64; 4]> = v
            .edges
            .iter()
            .map(|e| match e {
                crate::mesh::voronoi::VoronoiEdge::Segment { from, to, .. } => {
                    let (a, b) = (at(*from), at(*to));
                    [a[0], a[1], b[0], b[1]]
                }
                crate::mesh::voronoi::VoronoiEdge::Ray {
                    from, direction, ..
                } => {
                    let a = at(*from);
                    let d = [direction[0].to_f64(), direction[1].to_f64()];
                    let l = d[0].hypot(d[1]).max(f64::MIN_POSITIVE);
                    [a[0], a[1], a[0] + far * d[0] / l, a[1] + far * d[1] / l]
                }
            })
            .collect();
        out["counts"]["voronoi_vertices"] = json!(v.vertices.len());
        out["counts"]["voronoi_edges"] = json!(lines.len());
        out["voronoi"] = json!({
            "vertices": v.vertices.iter().map(|p| frame.map(p)).collect::<Vec<_>>(),
            "edges": lines,
        });
    }
    if want.quad {
        // Each triangle into three quadrilaterals: corner, midpoint,
        // centroid, midpoint (exact points, drawn in f64).
        let quads: Vec<[[f64; 2]; 4]> = tris
            .iter()
            .flat_map(|tr| {
                let p = corners(t, tr);
                let g = centroid([&p[0], &p[1], &p[2]]);
                (0..3).map(move |k| {
                    let (a, b, c) = (&p[k], &p[(k + 1) % 3], &p[(k + 2) % 3]);
                    [a.clone(), midpoint(a, b), g.clone(), midpoint(c, a)]
                })
            })
            .map(|q| q.map(|p| frame.map(&p)))
            .collect();
        out["counts"]["quads"] = json!(quads.len());
        out["quads"] = json!(quads);
    }
    out
}

fn bbox(xy: &[[f64; 2]]) -> [f64; 4] {
    xy.iter().fold(
        [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ],
        |b, p| {
            [
                b[0].min(p[0]),
                b[1].min(p[1]),
                b[2].max(p[0]),
                b[3].max(p[1]),
            ]
        },
    )
}

/// The real triangle (of those shown) whose closure contains q, exactly.
pub fn triangle_at(t: &Triangulation, q: &Point) -> Option<[u32; 3]> {
    use crate::geom::predicates::orient_rational;
    t.shown_triangles().into_iter().find(|tr| {
        let p = corners(t, tr);
        (0..3).all(|k| orient_rational(&p[k], &p[(k + 1) % 3], q) >= 0)
    })
}

/// The segment (of `segs`) nearest to q, by f64 distance (a click: only a
/// choice of the user's, never a geometric decision).
pub fn segment_near(t: &Triangulation, segs: &[(u32, u32)], q: [f64; 2]) -> Option<(u32, u32)> {
    let d = |&(a, b): &(u32, u32)| {
        let (pa, pb) = (t.points().approx(a), t.points().approx(b));
        let (ux, uy) = (pb[0] - pa[0], pb[1] - pa[1]);
        let l2 = (ux * ux + uy * uy).max(f64::MIN_POSITIVE);
        let s = (((q[0] - pa[0]) * ux + (q[1] - pa[1]) * uy) / l2).clamp(0.0, 1.0);
        (q[0] - pa[0] - s * ux).hypot(q[1] - pa[1] - s * uy)
    };
    segs.iter().copied().min_by(|x, y| d(x).total_cmp(&d(y)))
}

/// The edges of a triangulation (each once), for "split segment" on a
/// point set without a domain.
pub fn edges(t: &Triangulation) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    for tr in t.triangles() {
        for k in 0..3 {
            let (a, b) = (tr[k], tr[(k + 1) % 3]);
            if a < b || t.apex(b, a) == Some(GHOST) {
                out.push((a, b));
            }
        }
    }
    out
}
