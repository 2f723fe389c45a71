//! SVG pictures of triangulations. Coordinates are the f64 approximations:
//! pictures are for people, never for decisions.

use crate::mesh::Triangulation;
use std::fmt::Write as _;

/// Maps the points' bounding box (with a margin) to a `size`-wide canvas,
/// y pointing up.
#[derive(Clone, Copy, Debug)]
pub struct Viewport {
    pub min: [f64; 2],
    pub scale: f64,
    pub width: f64,
    pub height: f64,
    pub margin: f64,
}

impl Viewport {
    pub fn fit(points: &[[f64; 2]], size: f64) -> Viewport {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        if !lo[0].is_finite() {
            lo = [0.0; 2];
            hi = [1.0; 2];
        }
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let span = if span > 0.0 && span.is_finite() {
            span
        } else {
            1.0
        };
        let margin = 0.05 * size;
        let scale = (size - 2.0 * margin) / span;
        Viewport {
            min: lo,
            scale,
            width: (hi[0] - lo[0]) * scale + 2.0 * margin,
            height: (hi[1] - lo[1]) * scale + 2.0 * margin,
            margin,
        }
    }

    #[inline]
    pub fn map(&self, p: [f64; 2]) -> (f64, f64) {
        (
            self.margin + (p[0] - self.min[0]) * self.scale,
            self.height - self.margin - (p[1] - self.min[1]) * self.scale,
        )
    }
}

/// An SVG document frame.
pub fn document(view: &Viewport, title: &str, body: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.2} {h:.2}\">\n<title>{title}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{body}</svg>\n",
        w = view.width,
        h = view.height,
        title = escape(title)
    )
}

pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The triangles as one path, the vertices as dots, labels when few.
pub fn mesh_layer(t: &Triangulation, view: &Viewport) -> String {
    let pts = t.points();
    let mut path = String::new();
    for [a, b, c] in t.triangles() {
        let (ax, ay) = view.map(pts.approx(a));
        let (bx, by) = view.map(pts.approx(b));
        let (cx, cy) = view.map(pts.approx(c));
        let _ = write!(path, "M{ax:.2} {ay:.2}L{bx:.2} {by:.2}L{cx:.2} {cy:.2}Z");
    }
    let mut s = format!("<path d=\"{path}\" fill=\"#eef3fb\" stroke=\"#3a5a8c\" stroke-width=\"0.8\" stroke-linejoin=\"round\"/>\n");
    let n = pts.len() as u32;
    let radius = if n > 2000 { 0.8 } else { 2.2 };
    let _ = writeln!(s, "<g fill=\"#1b2a41\">");
    for v in (0..n).filter(|&v| t.is_vertex(v)) {
        let (x, y) = view.map(pts.approx(v));
        let _ = writeln!(s, "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{radius}\"/>");
    }
    let _ = writeln!(s, "</g>");
    if n <= 200 {
        let _ = writeln!(
            s,
            "<g font-family=\"sans-serif\" font-size=\"9\" fill=\"#7a1f1f\">"
        );
        for v in (0..n).filter(|&v| t.is_vertex(v)) {
            let (x, y) = view.map(pts.approx(v));
            let _ = writeln!(
                s,
                "<text x=\"{:.2}\" y=\"{:.2}\">{v}</text>",
                x + 3.0,
                y - 3.0
            );
        }
        let _ = writeln!(s, "</g>");
    }
    s
}

/// A whole picture of a triangulation.
pub fn triangulation_svg(t: &Triangulation, title: &str) -> String {
    let view = Viewport::fit(t.points().approx_all(), 800.0);
    document(&view, title, &mesh_layer(t, &view))
}
