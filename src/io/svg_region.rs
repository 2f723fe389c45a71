//! Pictures of a node's stability: the triangulation, radial triangles and
//! discs, lateral triangles and discs, RR, LR and the free region R, drawn
//! with true SVG arcs (the thesis's figures 3.3–3.7 and 4.14–4.16).
//! Coordinates are f64 approximations: pictures never decide anything.

use super::svg::{document, escape, mesh_layer, Viewport};
use crate::geom::gcircle::GCircle;
use crate::mesh::Triangulation;
use crate::stability::constraints::{lateral_triangles, neighbourhood, radial_triangles};
use crate::stability::{free_region, FreeRegion, RegionKind};
use std::fmt::Write as _;

fn circle_approx(g: &GCircle) -> Option<([f64; 2], f64)> {
    let c = g.center()?;
    let r2 = g.radius2()?;
    Some((
        [
            crate::exact::to_f64_nearest(&c.x),
            crate::exact::to_f64_nearest(&c.y),
        ],
        crate::exact::to_f64_nearest(&r2).max(0.0).sqrt(),
    ))
}

/// An SVG path for P's component of a region (arcs as SVG arcs; rays and
/// arcs at infinity clipped to a far box).
pub fn region_path(fr: &FreeRegion, view: &Viewport) -> String {
    let far = 4.0 * (view.width + view.height) / view.scale;
    let mut d = String::new();
    let vx = |v: usize| fr.vertices[v].approx();
    let mut started = false;
    for (k, piece) in fr.boundary.iter().enumerate() {
        let Some(ci) = piece.constraint else { continue };
        let g = &fr.constraints[ci].g;
        let from = piece.from.map(vx);
        let to = piece.to.map(vx);
        match circle_approx(g) {
            Some((c, r)) => {
                let (start, end) = match (from, to) {
                    (Some(a), Some(b)) => (a, b),
                    _ => ([c[0] + r, c[1]], [c[0] + r, c[1]]),
                };
                if !started {
                    let (x, y) = view.map(start);
                    let _ = write!(d, "M{x:.2} {y:.2}");
                    started = true;
                }
                let ccw = g.a < 0;
                let angle = |p: [f64; 2]| (p[1] - c[1]).atan2(p[0] - c[0]);
                let mut sweep = angle(end) - angle(start);
                if ccw && sweep <= 0.0 {
                    sweep += std::f64::consts::TAU;
                }
                if !ccw && sweep >= 0.0 {
                    sweep -= std::f64::consts::TAU;
                }
                let rs = r * view.scale;
                // y points down on screen: a counter-clockwise arc has sweep-flag 0.
                let flag = if ccw { 0 } else { 1 };
                if sweep.abs() >= std::f64::consts::TAU - 1e-12 {
                    let mid = [2.0 * c[0] - start[0], 2.0 * c[1] - start[1]];
                    let (mx, my) = view.map(mid);
                    let (ex, ey) = view.map(end);
                    let _ = write!(d, "A{rs:.2} {rs:.2} 0 0 {flag} {mx:.2} {my:.2}A{rs:.2} {rs:.2} 0 0 {flag} {ex:.2} {ey:.2}");
                } else {
                    let large = u8::from(sweep.abs() > std::f64::consts::PI);
                    let (ex, ey) = view.map(end);
                    let _ = write!(d, "A{rs:.2} {rs:.2} 0 {large} {flag} {ex:.2} {ey:.2}");
                }
            }
            None => {
                let dir = [g.by.to_f64(), -g.bx.to_f64()];
                let n = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
                let dir = [dir[0] / n, dir[1] / n];
                let start = from.unwrap_or_else(|| {
                    let b = to.unwrap_or([0.0, 0.0]);
                    [b[0] - far * dir[0], b[1] - far * dir[1]]
                });
                let end = to.unwrap_or([start[0] + far * dir[0], start[1] + far * dir[1]]);
                let (sx, sy) = view.map(start);
                let (ex, ey) = view.map(end);
                if !started || from.is_none() {
                    let _ = write!(d, "{}{sx:.2} {sy:.2}", if started { "L" } else { "M" });
                    started = true;
                }
                let _ = write!(d, "L{ex:.2} {ey:.2}");
            }
        }
        let _ = k;
    }
    if started {
        d.push('Z');
    }
    d
}

/// The whole picture for node `p`.
pub fn stability_svg(t: &Triangulation, p: u32) -> Option<String> {
    let nb = neighbourhood(t, p)?;
    let pts = t.points();
    let radial = radial_triangles(t, &nb);
    let lateral = lateral_triangles(&nb);
    // Frame: the node's neighbourhood and its radial triangles.
    let mut frame: Vec<[f64; 2]> = vec![pts.approx(p)];
    frame.extend(nb.link.iter().map(|&v| pts.approx(v)));
    frame.extend(radial.iter().flat_map(|t| t.iter().map(|&v| pts.approx(v))));
    let view = Viewport::fit(&frame, 760.0);
    let regions = [
        (
            RegionKind::Radial,
            "#f2b8b5",
            "0.35",
            "radial roaming region RR",
        ),
        (
            RegionKind::Lateral,
            "#b5cdf2",
            "0.45",
            "lateral roaming region LR",
        ),
        (
            RegionKind::Free,
            "#5fb36b",
            "0.75",
            "free region R = LR ∩ RR",
        ),
    ];
    let mut body = String::new();
    let _ = writeln!(body, "<defs><clipPath id=\"frame\"><rect width=\"{:.2}\" height=\"{:.2}\"/></clipPath></defs>\n<g clip-path=\"url(#frame)\">", view.width, view.height);
    body.push_str(&mesh_layer(t, &view));
    let tri_path = |tris: &[[u32; 3]]| {
        let mut s = String::new();
        for tr in tris {
            let c: Vec<(f64, f64)> = tr.iter().map(|&v| view.map(pts.approx(v))).collect();
            let _ = write!(
                s,
                "M{:.2} {:.2}L{:.2} {:.2}L{:.2} {:.2}Z",
                c[0].0, c[0].1, c[1].0, c[1].1, c[2].0, c[2].1
            );
        }
        s
    };
    let _ = writeln!(
        body,
        "<path d=\"{}\" fill=\"none\" stroke=\"#b22222\" stroke-width=\"2.2\"/>",
        tri_path(&radial)
    );
    let _ = writeln!(body, "<path d=\"{}\" fill=\"none\" stroke=\"#1f4fb2\" stroke-width=\"1.6\" stroke-dasharray=\"6 3\"/>", tri_path(&lateral));
    let fr_all = free_region(t, p, RegionKind::Free)?;
    for c in &fr_all.constraints {
        if let Some((centre, r)) = circle_approx(&c.g) {
            let (x, y) = view.map(centre);
            let colour = match c.ty {
                crate::stability::ConstraintType::Lateral => "#1f4fb2",
                _ => "#b22222",
            };
            let _ = writeln!(body, "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{:.2}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"0.7\" stroke-dasharray=\"3 3\"/>", r * view.scale);
        }
    }
    for (kind, colour, opacity, _) in regions {
        if let Some(fr) = free_region(t, p, kind) {
            let d = region_path(&fr, &view);
            let stroke = if kind == RegionKind::Free {
                "#1d5e27"
            } else {
                "none"
            };
            let _ = writeln!(body, "<path d=\"{d}\" fill=\"{colour}\" fill-opacity=\"{opacity}\" stroke=\"{stroke}\" stroke-width=\"1.5\" fill-rule=\"evenodd\"/>");
        }
    }
    let (px, py) = view.map(pts.approx(p));
    let _ = writeln!(
        body,
        "<circle cx=\"{px:.2}\" cy=\"{py:.2}\" r=\"4\" fill=\"#000\"/>\n</g>"
    );
    let rho = fr_all.stability_radius.to_f64_pair();
    let mut legend = vec![
        (
            "#b22222".to_string(),
            format!("radial triangles ({}) and radial circles", radial.len()),
        ),
        (
            "#1f4fb2".to_string(),
            format!("lateral triangles ({}) and lateral circles", lateral.len()),
        ),
    ];
    legend.extend(regions.iter().map(|r| (r.1.to_string(), r.3.to_string())));
    legend.push((
        "#000".to_string(),
        format!(
            "node {p} ({}), stability radius in [{:.3e}, {:.3e}]",
            nb.kind.name(),
            rho[0],
            rho[1]
        ),
    ));
    // The legend sits below the drawing.
    let legend_h = 16.0 * legend.len() as f64 + 16.0;
    let _ = writeln!(
        body,
        "<g font-family=\"sans-serif\" font-size=\"12\" transform=\"translate(0 {:.1})\">",
        view.height
    );
    for (k, (colour, text)) in legend.iter().enumerate() {
        let y = 18.0 + 16.0 * k as f64;
        let _ = writeln!(body, "<rect x=\"10\" y=\"{:.1}\" width=\"12\" height=\"12\" fill=\"{colour}\"/><text x=\"28\" y=\"{:.1}\">{}</text>", y - 10.0, y, escape(text));
    }
    let _ = writeln!(body, "</g>");
    let page = Viewport {
        height: view.height + legend_h,
        width: view.width.max(480.0),
        ..view
    };
    Some(document(
        &page,
        &format!("sadr: stability of node {p}"),
        &body,
    ))
}
