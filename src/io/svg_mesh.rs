//! SVG panels of refined meshes side by side, vertices shaded by a value
//! (the stability radius): pictures only, from the f64 approximations.

use super::svg::{escape, Viewport};
use std::fmt::Write as _;

/// One panel: a title, points, triangles (over the points), and an
/// optional value per listed vertex (drawn dark red for the smallest
/// values, pale for the largest, on one scale for all panels).
pub struct Panel<'a> {
    pub title: &'a str,
    pub points: &'a [[f64; 2]],
    pub triangles: &'a [[u32; 3]],
    pub values: &'a [(u32, f64)],
}

fn panel_body(p: &Panel, view: &Viewport, dx: f64, sorted: &[f64]) -> String {
    let mut path = String::new();
    for t in p.triangles {
        let q = t.map(|v| view.map(p.points[v as usize]));
        let _ = write!(
            path,
            "M{:.2} {:.2}L{:.2} {:.2}L{:.2} {:.2}Z",
            q[0].0 + dx,
            q[0].1,
            q[1].0 + dx,
            q[1].1,
            q[2].0 + dx,
            q[2].1
        );
    }
    let mut s = format!("<path d=\"{path}\" fill=\"#eef3fb\" stroke=\"#3a5a8c\" stroke-width=\"0.5\" stroke-linejoin=\"round\"/>\n");
    let rank = |x: f64| sorted.partition_point(|&y| y < x) as f64 / sorted.len().max(1) as f64;
    for &(v, x) in p.values {
        let (cx, cy) = view.map(p.points[v as usize]);
        let r = rank(x);
        let shade = (80.0 + 170.0 * r) as u8;
        let _ = writeln!(s, "<circle cx=\"{:.2}\" cy=\"{cy:.2}\" r=\"2.2\" fill=\"rgb(200,{shade},{shade})\" stroke=\"#611\" stroke-width=\"0.3\"/>", cx + dx);
    }
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"18\" font-family=\"sans-serif\" font-size=\"14\">{}</text>",
        dx + 10.0,
        escape(p.title)
    );
    s
}

/// The panels in a row, at one scale.
pub fn side_by_side(panels: &[Panel], size: f64) -> String {
    let all: Vec<[f64; 2]> = panels
        .iter()
        .flat_map(|p| p.points.iter().copied())
        .collect();
    let view = Viewport::fit(&all, size);
    // One shading scale for all panels: the rank among all their values.
    let mut sorted: Vec<f64> = panels
        .iter()
        .flat_map(|p| p.values.iter().map(|v| v.1))
        .collect();
    sorted.sort_by(f64::total_cmp);
    let mut body = String::new();
    for (k, p) in panels.iter().enumerate() {
        body.push_str(&panel_body(p, &view, k as f64 * view.width, &sorted));
    }
    let w = view.width * panels.len() as f64;
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.2} {h:.2}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{body}<text x=\"10\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"11\">vertices: free Steiner points, darker = less stable (smaller stability radius)</text>\n</svg>\n",
        h = view.height + 20.0,
        y = view.height + 12.0
    )
}
