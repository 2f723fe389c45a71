//! The Voronoi diagram as JSON (exact vertices and ray directions) and as
//! an SVG picture over the triangulation (f64 drawing, rays clipped to the
//! picture).

use super::svg::{document, mesh_layer, Viewport};
use crate::exact::format_rational;
use crate::mesh::voronoi::{Voronoi, VoronoiEdge};
use crate::mesh::Triangulation;
use serde_json::{json, Value};
use std::fmt::Write as _;

/// {"vertices": [{"x", "y", "approx"}], "edges": [{"sites", "from", "to"} |
/// {"sites", "from", "direction"}]}: exact rationals as strings.
pub fn voronoi_json(v: &Voronoi) -> Value {
    let vertices: Vec<Value> = v
        .vertices
        .iter()
        .map(|p| json!({"x": format_rational(&p.x), "y": format_rational(&p.y), "approx": p.approx()}))
        .collect();
    let edges: Vec<Value> = v
        .edges
        .iter()
        .map(|e| match e {
            VoronoiEdge::Segment { from, to, sites } => {
                json!({"sites": sites, "from": from, "to": to})
            }
            VoronoiEdge::Ray {
                from,
                direction,
                sites,
            } => json!({
                "sites": sites, "from": from,
                "direction": [format_rational(&direction[0]), format_rational(&direction[1])],
            }),
        })
        .collect();
    json!({"vertices": vertices, "edges": edges})
}

/// The f64 end points of every edge, rays cut at length `far`.
pub fn edge_lines(v: &Voronoi, far: f64) -> Vec<[[f64; 2]; 2]> {
    let at = |k: usize| v.vertices[k].approx();
    v.edges
        .iter()
        .map(|e| match e {
            VoronoiEdge::Segment { from, to, .. } => [at(*from), at(*to)],
            VoronoiEdge::Ray {
                from, direction, ..
            } => {
                let a = at(*from);
                let d = [direction[0].to_f64(), direction[1].to_f64()];
                let n = d[0].hypot(d[1]).max(f64::MIN_POSITIVE);
                [a, [a[0] + far * d[0] / n, a[1] + far * d[1] / n]]
            }
        })
        .collect()
}

/// The triangulation with its Voronoi diagram over it.
pub fn voronoi_svg(t: &Triangulation, v: &Voronoi) -> String {
    let view = Viewport::fit(t.points().approx_all(), 800.0);
    let far = 2.0 * (view.width + view.height) / view.scale;
    let mut d = String::new();
    for [a, b] in edge_lines(v, far) {
        let ((ax, ay), (bx, by)) = (view.map(a), view.map(b));
        let _ = write!(d, "M{ax:.2} {ay:.2}L{bx:.2} {by:.2}");
    }
    let mut body = format!(
        "<defs><clipPath id=\"frame\"><rect width=\"{:.2}\" height=\"{:.2}\"/></clipPath></defs>\n<g clip-path=\"url(#frame)\">\n",
        view.width, view.height
    );
    body.push_str(&mesh_layer(t, &view));
    let _ = writeln!(
        body,
        "<path d=\"{d}\" fill=\"none\" stroke=\"#c0392b\" stroke-width=\"1.2\"/>"
    );
    let _ = writeln!(body, "<g fill=\"#c0392b\">");
    for p in &v.vertices {
        let (x, y) = view.map(p.approx());
        let _ = writeln!(body, "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"1.8\"/>");
    }
    body.push_str("</g>\n</g>\n");
    document(
        &view,
        "sadr: Voronoi diagram (red) over the Delaunay triangulation",
        &body,
    )
}
