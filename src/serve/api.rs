//! The JSON API: `POST /api/<name>` with a JSON body, answered with JSON
//! (`{"error": "..."}` and a 4xx status when the request cannot be done).
//! docs/explorer.md lists every call.

use super::layers::{edges, mesh_json, segment_near, segments, triangle_at, Wanted};
use super::node::{drag, drag_move, drag_start, node_view, vertex_arg};
use super::scene::{Frame, Scene, MAX_POINTS};
use super::ApiError;
use crate::corpus::families::{feature_example, FAMILIES};
use crate::corpus::Scale;
use crate::geom::construct::circumcircle;
use crate::geom::Point;
use crate::io::relocate_json::{certificate_json, parse_certificate};
use crate::mesh::order::SplitMix64;
use crate::mesh::Triangulation;
use crate::refine::iterative::{centroid, midpoint};
use crate::refine::smooth::shortest_edge;
use crate::stability::certificate::{check, Certificate};
use crate::stability::constraints::neighbourhood;
use crate::stability::radius::stability_radius_of;
use crate::stability::relocate::{relocate, Method, Options};
use crate::stability::slide::{on_segment, OnSegment};
use rug::Rational;
use serde_json::{json, Value};

/// The most nodes whose stability radius one request computes.
pub const MAX_STABILITY: usize = 50_000;
/// The most nodes one relocation request moves.
pub const MAX_RELOCATE: usize = 5_000;

pub fn handle(name: &str, body: &Value) -> Result<Value, ApiError> {
    match name {
        "parse" => parse(body),
        "preset" => preset(body),
        "mesh" => {
            let s = Scene::from_request(body, "scene")?;
            let t = s.triangulate()?;
            Ok(mesh_json(
                &t,
                s.is_domain(),
                &Frame::from_request(body)?,
                &Wanted::from_request(body)?,
            ))
        }
        "node" => {
            let s = Scene::from_request(body, "scene")?;
            let t = s.triangulate()?;
            let v = vertex_arg(&t, body)?;
            node_view(&t, v, &Frame::from_request(body)?)
        }
        "drag_start" => {
            let s = Scene::from_request(body, "scene")?;
            let t = s.triangulate()?;
            let v = vertex_arg(&t, body)?;
            Ok(drag_start(s, t, v))
        }
        "drag" if body.get("token").is_some() => {
            let token = body["token"]
                .as_u64()
                .ok_or_else(|| ApiError::bad("\"token\" must be a number"))?;
            drag_move(token, at_arg(body, "to")?, &Frame::from_request(body)?)
        }
        "drag" => {
            let s = Scene::from_request(body, "scene")?;
            let t = s.triangulate()?;
            let v = vertex_arg(&t, body)?;
            let q = at_arg(body, "to")?;
            drag(&s, &t, v, q, &Frame::from_request(body)?)
        }
        "stability" => stability(body),
        "relocate" => relocate_nodes(body),
        "check" => check_certificate(body),
        "refine" => super::player::refine(&Scene::from_request(body, "scene")?, body),
        "edit" => edit(body),
        "export" => export(body),
        _ => Err(ApiError::not_found(format!("no API call named {name}"))),
    }
}

/// A position from the page: [x, y] (exact strings or numbers), or
/// {"origin": [x, y], "offset": [dx, dy]}, the point origin + offset
/// computed exactly (a click in a view zoomed far in).
pub fn at_arg(body: &Value, key: &str) -> Result<Point, ApiError> {
    let v = body
        .get(key)
        .ok_or_else(|| ApiError::bad(format!("the request has no \"{key}\"")))?;
    if v.is_array() {
        return super::scene::point_arg(body, key);
    }
    let o = super::scene::point_arg(v, "origin")?;
    let d = super::scene::point_arg(v, "offset")?;
    Ok(Point::new(o.x + d.x, o.y + d.y))
}

fn text_field<'a>(v: &'a Value, key: &str) -> Result<&'a str, ApiError> {
    v.get(key)
        .and_then(Value::as_str)
        .ok_or_else(|| ApiError::bad(format!("\"{key}\" must be a string")))
}

/// Files opened on the page: {"files": [{"name", "text"}]}. A `.node` with
/// an `.ele` beside it: the `.ele`'s triangles are compared with the exact
/// Delaunay triangulation of the points.
fn parse(body: &Value) -> Result<Value, ApiError> {
    use crate::io::{dcel_text, input, triangle};
    let files = body
        .get("files")
        .and_then(Value::as_array)
        .ok_or_else(|| ApiError::bad("\"files\" must be an array of {\"name\", \"text\"}"))?;
    let mut scene = None;
    let mut view = Value::Null;
    let mut ele = None;
    let mut notes = Vec::new();
    let mut base = 1;
    for f in files {
        let name = text_field(f, "name")?;
        let text = text_field(f, "text")?.trim_start_matches('\u{feff}');
        let lower = name.to_ascii_lowercase();
        let bad = |e: crate::io::IoError| ApiError::bad(e.message);
        let s = if lower.ends_with(".ele") {
            ele = Some((name.to_string(), text.to_string()));
            continue;
        } else if lower.ends_with(".dcel") {
            let t = dcel_text::read_dcel(name, text).map_err(bad)?;
            notes.push(format!("{name}: a DCEL of {} triangles; the explorer shows the Delaunay triangulation of its points", t.triangles().count()));
            Scene {
                points: (0..t.num_points() as u32)
                    .map(|i| t.points().point(i))
                    .collect(),
                ..Scene::default()
            }
        } else if lower.ends_with(".poly") {
            let p = triangle::parse_poly(name, text).map_err(bad)?;
            Scene {
                points: p.points,
                segments: p.segments,
                holes: p.holes,
            }
        } else if lower.ends_with(".node") {
            let p = triangle::parse_node(name, text).map_err(bad)?;
            base = p.node_base.unwrap_or(1);
            Scene {
                points: p.points,
                ..Scene::default()
            }
        } else if text.trim_start().starts_with('{') {
            let v: Value = serde_json::from_str(text)
                .map_err(|e| ApiError::bad(format!("{name}: not JSON: {e}")))?;
            if v.get("scene").is_some() {
                view = v.get("view").cloned().unwrap_or(Value::Null);
                Scene::from_request(&v, "scene")?
            } else {
                Scene {
                    points: input::parse_json(name, text).map_err(bad)?.points,
                    ..Scene::default()
                }
            }
        } else {
            Scene {
                points: input::parse_xy(name, text).map_err(bad)?.points,
                ..Scene::default()
            }
        };
        if s.points.len() > MAX_POINTS {
            return Err(ApiError::too_large(format!(
                "{name}: {} points; the explorer takes at most {MAX_POINTS}",
                s.points.len()
            )));
        }
        scene = Some(s);
    }
    let scene = scene.ok_or_else(|| {
        ApiError::bad("no point file among the files (.node, .poly, .dcel, .json or x y text)")
    })?;
    if let Some((name, text)) = ele {
        let tris = triangle::parse_ele(&name, &text, scene.points.len(), base)
            .map_err(|e| ApiError::bad(e.message))?;
        let t = scene.triangulate()?;
        let canon = |v: Vec<[u32; 3]>| {
            let mut v: Vec<[u32; 3]> = v
                .into_iter()
                .map(crate::mesh::delaunay::rotate_min_first)
                .collect();
            v.sort_unstable();
            v
        };
        let same = canon(tris) == canon(t.shown_triangles());
        notes.push(format!(
            "{name}: {} the exact Delaunay triangulation of the points",
            if same { "is" } else { "is not" }
        ));
    }
    Ok(json!({"scene": scene.to_json(), "view": view, "notes": notes}))
}

fn rational_point(x: i64, y: i64, d: i64) -> Point {
    Point::new(Rational::from((x, d)), Rational::from((y, d)))
}

/// The thesis's buttons (5 and 10 points, random points) and the presets
/// that show what exactness buys; {"scene", "select"?: a node to show}.
fn preset(body: &Value) -> Result<Value, ApiError> {
    let name = text_field(body, "name")?;
    let from_family = |family: &str, id: &str| -> Result<Scene, ApiError> {
        let f = FAMILIES
            .iter()
            .find(|f| f.name == family)
            .ok_or_else(|| ApiError::bad("no such family"))?;
        let case = (f.make)(Scale::Small, 1)
            .into_iter()
            .find(|c| c.id == id)
            .ok_or_else(|| ApiError::bad(format!("no corpus case {id}")))?;
        Ok(Scene {
            points: case.points,
            segments: case.segments,
            holes: case.holes,
        })
    };
    let feature = |f: &str| -> Result<(Scene, Option<u32>), ApiError> {
        let (_, points, nodes) = feature_example(f, 1)
            .ok_or_else(|| ApiError::bad(format!("no example of {f} found")))?;
        Ok((
            Scene {
                points,
                ..Scene::default()
            },
            nodes.first().copied(),
        ))
    };
    let (scene, select) = match name {
        "five" => (
            Scene {
                points: [(0, 0), (8, 1), (3, 7), (9, 8), (4, 3)]
                    .iter()
                    .map(|&(x, y)| rational_point(x, y, 10))
                    .collect(),
                ..Scene::default()
            },
            Some(4),
        ),
        "ten" => (
            Scene {
                points: [
                    (0, 0),
                    (10, 1),
                    (20, 0),
                    (3, 9),
                    (12, 10),
                    (19, 8),
                    (6, 18),
                    (15, 19),
                    (1, 16),
                    (11, 5),
                ]
                .iter()
                .map(|&(x, y)| rational_point(x, y, 20))
                .collect(),
                ..Scene::default()
            },
            Some(9),
        ),
        "random" => {
            let n = body.get("n").and_then(Value::as_u64).unwrap_or(100) as usize;
            if !(3..=MAX_POINTS).contains(&n) {
                return Err(ApiError::bad(format!(
                    "random points: n must be in 3..={MAX_POINTS}, got {n}"
                )));
            }
            // Multiples of 10⁻⁶ in [0, 1): exact, and short to send and to
            // keep (a double's exact value takes about 35 characters).
            let mut rng = SplitMix64(body.get("seed").and_then(Value::as_u64).unwrap_or(1));
            let mut unit = || Rational::from((rng.next_u64() % 1_000_000, 1_000_000u64));
            (
                Scene {
                    points: (0..n).map(|_| Point::new(unit(), unit())).collect(),
                    ..Scene::default()
                },
                None,
            )
        }
        "tilted-grid" => (
            from_family("rotated-grid", "rotated-grid/k6-exact")?,
            Some(14),
        ),
        "integer-grid" => (from_family("integer-grid", "integer-grid/k5")?, Some(12)),
        "ulp-cluster" => (from_family("kettner", "kettner/k4")?, Some(5)),
        "reflex-link" => feature("reflex-link-vertex")?,
        "disconnected" => feature("disconnected-feasible-set")?,
        "centroid-outside" => feature("centroid-outside-region")?,
        "pinch" => feature("pinch-vertex")?,
        "tangent" => feature("tangent-constraints")?,
        _ => return Err(ApiError::bad(format!("no preset named {name}"))),
    };
    Ok(json!({"scene": scene.to_json(), "select": select}))
}

/// Every node's certified stability radius and ρ/ℓ (ℓ its shortest edge),
/// the least stable first in "least".
fn stability(body: &Value) -> Result<Value, ApiError> {
    let s = Scene::from_request(body, "scene")?;
    if s.points.len() > MAX_STABILITY {
        return Err(ApiError::too_large(format!(
            "{} points: stability radii for at most {MAX_STABILITY} at once",
            s.points.len()
        )));
    }
    let t = s.triangulate()?;
    let mut rows = Vec::new();
    for v in (0..t.num_points() as u32).filter(|&v| t.is_vertex(v)) {
        let (kind, rho) = match s.is_domain().then(|| on_segment(&t, v)).flatten() {
            Some(OnSegment::Piece(_, sl)) => ("segment", sl.radius.to_f64_pair()),
            Some(OnSegment::Corner) => ("corner", [0.0, 0.0]),
            None => {
                let Some(nb) = neighbourhood(&t, v) else {
                    continue;
                };
                let Some((r, _)) = stability_radius_of(&t, v) else {
                    continue;
                };
                (nb.kind.name(), r.to_f64_pair())
            }
        };
        let l = shortest_edge(
            &t,
            v,
            &t.neighbours(v)
                .into_iter()
                .filter(|&w| w != crate::mesh::dcel::GHOST)
                .collect::<Vec<_>>(),
        );
        rows.push(
            json!({"node": v, "kind": kind, "stability_radius": rho, "rho_over_l": rho[0] / l}),
        );
    }
    let mut order: Vec<usize> = (0..rows.len()).collect();
    order.sort_by(|&a, &b| {
        rows[a]["rho_over_l"]
            .as_f64()
            .unwrap_or(0.0)
            .total_cmp(&rows[b]["rho_over_l"].as_f64().unwrap_or(0.0))
    });
    let least: Vec<Value> = order.iter().take(10).map(|&k| rows[k].clone()).collect();
    Ok(json!({"nodes": rows, "least": least}))
}

/// Relocates nodes to the CG or LEC of their free regions, one after the
/// other (each move certified, so the triangulation never changes):
/// {"node": v} (with its certificate), {"nodes": "all"} (every interior
/// node) or {"least": k} (the k least stable by ρ/ℓ).
fn relocate_nodes(body: &Value) -> Result<Value, ApiError> {
    let s = Scene::from_request(body, "scene")?;
    if s.is_domain() {
        return Err(ApiError::bad(
            "relocation takes a point set; a domain's nodes move along their segments",
        ));
    }
    let mut t = s.triangulate()?;
    let method = match body.get("method").and_then(Value::as_str).unwrap_or("cg") {
        "cg" => Method::Cg,
        "lec" => Method::Lec,
        m => return Err(ApiError::bad(format!("method must be cg or lec, got {m}"))),
    };
    let interior: Vec<u32> = (0..t.num_points() as u32)
        .filter(|&v| {
            t.is_vertex(v)
                && neighbourhood(&t, v).is_some_and(|nb| {
                    nb.closed && nb.kind == crate::stability::constraints::NodeKind::Interior
                })
        })
        .collect();
    let single = body.get("node").is_some();
    let nodes: Vec<u32> = if single {
        vec![vertex_arg(&t, body)?]
    } else if body.get("nodes").and_then(Value::as_str) == Some("all") {
        interior.clone()
    } else if let Some(k) = body.get("least").and_then(Value::as_u64) {
        let mut ranked: Vec<(f64, u32)> = interior
            .iter()
            .filter_map(|&v| {
                let (r, _) = stability_radius_of(&t, v)?;
                let l = shortest_edge(&t, v, &t.neighbours(v));
                Some((r.to_f64_pair()[0] / l, v))
            })
            .collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        ranked.into_iter().take(k as usize).map(|x| x.1).collect()
    } else {
        return Err(ApiError::bad(
            "give \"node\", \"nodes\": \"all\" or \"least\": k",
        ));
    };
    if nodes.len() > MAX_RELOCATE {
        return Err(ApiError::too_large(format!(
            "{} nodes: at most {MAX_RELOCATE} relocations a request",
            nodes.len()
        )));
    }
    let mut moves = Vec::new();
    let mut certificate = Value::Null;
    for &v in &nodes {
        let Some(r) = relocate(&t, v, method, &Options::default()) else {
            continue;
        };
        let before = r.rho_before.to_f64_pair();
        let after = r.rho_after.as_ref().map(|i| i.to_f64_pair());
        if single {
            certificate = Certificate::of(&t, &r)
                .map(|c| certificate_json(&c))
                .unwrap_or(Value::Null);
        }
        let moved = match (&r.target, r.improves || single) {
            (Some(q), true) => {
                t.move_point(v, q.clone())
                    .map_err(|e| ApiError::bad(e.to_string()))?;
                true
            }
            _ => false,
        };
        moves.push(json!({"node": v, "moved": moved, "before": before, "after": after, "reason": r.reason}));
    }
    let scene = Scene {
        points: (0..t.num_points() as u32)
            .map(|i| t.points().point(i))
            .collect(),
        ..Scene::default()
    };
    Ok(
        json!({"scene": scene.to_json(), "moves": moves, "certificate": certificate, "method": method.name()}),
    )
}

fn check_certificate(body: &Value) -> Result<Value, ApiError> {
    let text = match body.get("certificate") {
        Some(Value::String(s)) => s.clone(),
        Some(v @ Value::Object(_)) => v.to_string(),
        _ => {
            return Err(ApiError::bad(
                "\"certificate\" must be the certificate file's text",
            ))
        }
    };
    let cert =
        parse_certificate(&text).map_err(|e| ApiError::bad(format!("not a certificate: {e}")))?;
    let report = check(&cert);
    let checks: Vec<Value> = report
        .checks
        .iter()
        .map(|c| json!({"name": c.name, "holds": c.holds, "detail": c.detail}))
        .collect();
    Ok(json!({"holds": report.holds(), "checks": checks}))
}

/// The thesis's editing modes: add, delete or move a vertex; split the
/// segment (edge) nearest a click at its midpoint; split the triangle
/// under a click at its circumcentre or its centroid; refine it by
/// Ruppert's rule (its circumcentre, or the midpoint of a segment that
/// circumcentre encroaches).
fn edit(body: &Value) -> Result<Value, ApiError> {
    let mut s = Scene::from_request(body, "scene")?;
    let op = text_field(body, "op")?;
    let new_point = |s: &mut Scene, p: Point| -> Result<(), ApiError> {
        if s.points.len() >= MAX_POINTS {
            return Err(ApiError::too_large(format!(
                "the explorer takes at most {MAX_POINTS} points"
            )));
        }
        s.points.push(p);
        Ok(())
    };
    match op {
        "add" => {
            let p = at_arg(body, "at")?;
            new_point(&mut s, p)?;
        }
        "delete" | "move" => {
            let n = s.points.len();
            let v = body
                .get("node")
                .and_then(Value::as_u64)
                .filter(|&v| (v as usize) < n)
                .ok_or_else(|| ApiError::bad(format!("\"node\" must be a point index below {n}")))?
                as u32;
            if op == "move" {
                s.points[v as usize] = at_arg(body, "to")?;
            } else {
                s.points.remove(v as usize);
                s.segments.retain(|&(a, b)| a != v && b != v);
                for e in s.segments.iter_mut() {
                    e.0 -= u32::from(e.0 > v);
                    e.1 -= u32::from(e.1 > v);
                }
            }
        }
        "split_segment" | "split_triangle" | "split_triangle_cg" | "refine_triangle" => {
            let q = at_arg(body, "at")?;
            let t = s.triangulate()?;
            let pts = t.points();
            match op {
                "split_segment" => {
                    let segs = if s.is_domain() {
                        segments(&t, true)
                    } else {
                        edges(&t)
                    };
                    let (a, b) = segment_near(&t, &segs, q.approx())
                        .ok_or_else(|| ApiError::bad("no segment to split"))?;
                    let m = midpoint(&pts.point(a), &pts.point(b));
                    split_segment(&mut s, a, b, m)?;
                }
                _ => {
                    let tr = triangle_at(&t, &q)
                        .ok_or_else(|| ApiError::bad("the click is on no triangle"))?;
                    let c = tr.map(|v| pts.point(v));
                    let cc = circumcircle(&c[0], &c[1], &c[2])
                        .map(|x| x.0)
                        .ok_or_else(|| ApiError::bad("a flat triangle"))?;
                    match op {
                        "split_triangle_cg" => new_point(&mut s, centroid([&c[0], &c[1], &c[2]]))?,
                        "split_triangle" => new_point(&mut s, cc)?,
                        _ => {
                            let segs = segments(&t, s.is_domain());
                            let hit = segs.iter().copied().find(|&(a, b)| {
                                let (pa, pb) = (pts.point(a), pts.point(b));
                                Rational::from(&pa.x - &cc.x) * Rational::from(&pb.x - &cc.x)
                                    + Rational::from(&pa.y - &cc.y) * Rational::from(&pb.y - &cc.y)
                                    < 0
                            });
                            match hit {
                                Some((a, b)) => {
                                    let m = midpoint(&pts.point(a), &pts.point(b));
                                    split_segment(&mut s, a, b, m)?;
                                }
                                None => new_point(&mut s, cc)?,
                            }
                        }
                    }
                }
            }
        }
        _ => return Err(ApiError::bad(format!("unknown edit {op}"))),
    }
    Ok(json!({"scene": s.to_json()}))
}

/// Adds m (on a–b) and, when a–b is a segment of the domain, replaces it by
/// its two halves.
fn split_segment(s: &mut Scene, a: u32, b: u32, m: Point) -> Result<(), ApiError> {
    let k = s.points.len() as u32;
    s.points.push(m);
    if let Some(i) = s
        .segments
        .iter()
        .position(|&(x, y)| (x, y) == (a, b) || (x, y) == (b, a))
    {
        s.segments[i] = (a, k);
        s.segments.push((k, b));
    }
    Ok(())
}

/// The scene as a file to download: {"name", "text"}.
fn export(body: &Value) -> Result<Value, ApiError> {
    use crate::io::{dcel_text, svg, triangle, voronoi_out};
    let s = Scene::from_request(body, "scene")?;
    let format = text_field(body, "format")?;
    let base = body.get("name").and_then(Value::as_str).unwrap_or("sadr");
    let tri = || -> Result<Triangulation, ApiError> { s.triangulate() };
    let text = match format {
        "node" => triangle::write_node(&s.points, 0),
        "poly" => triangle::write_poly(&s.points, &s.segments, &s.holes, 0),
        "ele" => triangle::write_ele(&tri()?.shown_triangles(), 0),
        "dcel" => {
            if s.is_domain() {
                return Err(ApiError::bad(
                    "the DCEL format holds a point set's triangulation; save a domain as .poly",
                ));
            }
            dcel_text::write_dcel(&tri()?)
        }
        "json" => format!(
            "{:#}\n",
            json!({"format": "sadr-explorer/1", "scene": s.to_json(), "view": body.get("view").cloned().unwrap_or(Value::Null)})
        ),
        "svg" => svg::triangulation_svg(&tri()?, "sadr explorer"),
        "voronoi.svg" => {
            let t = tri()?;
            voronoi_out::voronoi_svg(&t, &crate::mesh::voronoi::Voronoi::of(&t))
        }
        f => {
            return Err(ApiError::bad(format!(
                "unknown format {f}: node, ele, poly, dcel, json, svg, voronoi.svg"
            )))
        }
    };
    Ok(json!({"name": format!("{base}.{format}"), "text": text}))
}
