//! One node as the page shows it: its free region R, LR, RR and the
//! thesis's LR with every cycle's exact pieces (as circles and lines to
//! draw), the constraints, the certified stability radius; and a drag: is
//! the triangulation of the moved set the same, and which constraints does
//! the new position break.

use super::layers::{mesh_json, Wanted};
use super::scene::{Frame, Scene};
use super::ApiError;
use crate::exact::Sign;
use crate::geom::region::CycleKind;
use crate::geom::Point;
use crate::io::region_json::{free_region_json, interval, on_segment_json};
use crate::mesh::Triangulation;
use crate::stability::constraints::{lateral_triangles, neighbourhood, radial_triangles};
use crate::stability::relocate::in_component;
use crate::stability::slide::on_segment;
use crate::stability::thesis::{compare_lateral, reflex_link_vertices};
use crate::stability::{free_region, FreeRegion, RegionKind};
use serde_json::{json, Value};
use std::collections::VecDeque;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// Checks that `node` is a vertex of `t` (not out of range, not a merged
/// duplicate).
pub fn vertex_arg(t: &Triangulation, body: &Value) -> Result<u32, ApiError> {
    let node = body
        .get("node")
        .and_then(Value::as_u64)
        .ok_or_else(|| ApiError::bad("the request has no \"node\" (a point index)"))?;
    t.vertex_named(node).map_err(ApiError::bad)
}

/// Every cycle of the region as pieces to draw: a circle {"circle": [cx,
/// cy, r], "ccw"} or a line {"line": [px, py, dx, dy]} from one vertex to
/// the next (null: at infinity). The region lies to the left of each piece.
fn cycles_json(fr: &FreeRegion, frame: &Frame) -> Value {
    let at = |k: Option<usize>| k.map(|k| frame.map_root(fr.region.vertices[k].point()));
    let cycles: Vec<Value> = fr
        .region
        .cycles
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let pieces: Vec<Value> = c
                .pieces
                .iter()
                .filter_map(|p| {
                    let g = &fr.curves[p.curve?].g;
                    let mut piece = match (g.center(), g.radius2()) {
                        (Some(c), Some(r2)) => {
                            let [x, y] = frame.map(&c);
                            json!({"circle": [x, y, crate::exact::to_f64_nearest(&r2).max(0.0).sqrt()], "ccw": g.a < 0})
                        }
                        _ => {
                            let q = frame.map(&g.line_point());
                            json!({"line": [q[0], q[1], g.by.to_f64(), -g.bx.to_f64()]})
                        }
                    };
                    piece["from"] = json!(at(p.from));
                    piece["to"] = json!(at(p.to));
                    Some(piece)
                })
                .collect();
            let kind = match c.kind {
                CycleKind::Outer => "outer",
                CycleKind::Hole => "hole",
                _ => "unbounded",
            };
            json!({"kind": kind, "of_p": fr.cycle == Some(k), "pieces": pieces})
        })
        .collect();
    json!(cycles)
}

/// The node view: kind, radius, constraints, and R, LR, RR, the thesis's
/// LR with their cycles; a node on a domain's segments gets its free
/// interval instead.
pub fn node_view(t: &Triangulation, v: u32, frame: &Frame) -> Result<Value, ApiError> {
    if let Some(s) = on_segment(t, v) {
        let mut out = on_segment_json(v, &s, crate::stability::precision::DEFAULT_BITS);
        out["on_segment"] = json!(true);
        return Ok(out);
    }
    let fr = free_region(t, v, RegionKind::Free).ok_or_else(|| ApiError::bad("not a vertex"))?;
    let mut out = free_region_json(t, &fr, crate::stability::precision::DEFAULT_BITS);
    out["cycles"] = cycles_json(&fr, frame);
    out["xy"] = json!(frame.map(&t.points().point(v)));
    let mut regions = serde_json::Map::new();
    for kind in [
        RegionKind::Lateral,
        RegionKind::Radial,
        RegionKind::ThesisLateral,
    ] {
        if let Some(r) = free_region(t, v, kind) {
            regions.insert(
                kind.name().to_string(),
                json!({
                    "cycles": cycles_json(&r, frame),
                    "components": r.components,
                    "p_on_boundary": r.p_on_boundary,
                    "area": if r.bounded || r.boundary.is_empty() { interval(r.area()) } else { Value::Null },
                }),
            );
        }
    }
    out["regions"] = Value::Object(regions);
    if let Some(nb) = neighbourhood(t, v) {
        let discs = |tris: &[[u32; 3]]| -> Vec<[f64; 3]> {
            tris.iter()
                .filter_map(|tr| {
                    let p = tr.map(|w| t.points().point(w));
                    let (c, r2) = crate::geom::construct::circumcircle(&p[0], &p[1], &p[2])?;
                    let [x, y] = frame.map(&c);
                    Some([x, y, crate::exact::to_f64_nearest(&r2).sqrt()])
                })
                .collect()
        };
        out["radial_discs"] = json!(discs(&radial_triangles(t, &nb)));
        out["lateral_discs"] = json!(discs(&lateral_triangles(&nb)));
    }
    if let Some(c) = compare_lateral(t, v) {
        out["thesis"] = json!({
            "reflex": c.reflex, "differs": c.differs, "excludes_p": c.excludes_p, "empty": c.empty,
            "reflex_link_vertices": reflex_link_vertices(t, v),
        });
    }
    out["area"] = if fr.bounded || fr.boundary.is_empty() {
        interval(fr.area())
    } else {
        Value::Null
    };
    Ok(out)
}

/// The triangles of a triangulation as a set: canonical rotation, sorted.
fn triangle_set(t: &Triangulation) -> Vec<[u32; 3]> {
    let mut tris: Vec<[u32; 3]> = t
        .shown_triangles()
        .into_iter()
        .map(crate::mesh::delaunay::rotate_min_first)
        .collect();
    tris.sort_unstable();
    tris
}

/// Node v of the scene moved to q: whether the triangulation keeps its
/// triangles (decided by triangulating the moved set exactly), which
/// constraints of v's free region q breaks (g(q) ≤ 0, exactly), whether q
/// is in P's component of R, and the moved mesh.
pub fn drag(
    scene: &Scene,
    t: &Triangulation,
    v: u32,
    q: Point,
    frame: &Frame,
) -> Result<Value, ApiError> {
    drag_with(
        scene,
        t,
        v,
        q,
        frame,
        free_region_off_segments(t, v).as_ref(),
    )
}

/// v's free region, `None` for a node on a segment (it slides instead).
fn free_region_off_segments(t: &Triangulation, v: u32) -> Option<FreeRegion> {
    on_segment(t, v)
        .is_none()
        .then(|| free_region(t, v, RegionKind::Free))
        .flatten()
}

/// [`drag`] with v's free region already built (`None`: v is on a segment).
fn drag_with(
    scene: &Scene,
    t: &Triangulation,
    v: u32,
    q: Point,
    frame: &Frame,
    fr: Option<&FreeRegion>,
) -> Result<Value, ApiError> {
    let mut moved = scene.clone();
    moved.points[v as usize] = q.clone();
    let after = moved.triangulate()?;
    let mut out = drag_answer(t, &triangle_set(t), &after, &q, fr);
    out["mesh"] = mesh_json(&after, moved.is_domain(), frame, &Wanted::default());
    out["scene"] = moved.to_json();
    Ok(out)
}

/// A move of v to q against the moved set's triangulation `after`
/// (`before`: the triangle set of `t`, v's place at the press): whether
/// the triangles are kept, which constraints of v's free region `fr` q
/// breaks, whether q is in P's component of R.
fn drag_answer(
    t: &Triangulation,
    before: &[[u32; 3]],
    after: &Triangulation,
    q: &Point,
    fr: Option<&FreeRegion>,
) -> Value {
    let same = after.duplicates() == t.duplicates() && triangle_set(after) == before;
    let mut out = json!({"same": same});
    if let Some(fr) = fr {
        let broken: Vec<Value> = fr
            .constraints
            .iter()
            .enumerate()
            .filter(|(_, c)| c.g.sign_at(q) != Sign::Positive)
            .map(|(k, c)| json!({"index": k, "type": c.ty.name(), "through": c.through}))
            .collect();
        out["broken"] = json!(broken);
        out["in_region"] = json!(in_component(fr, q));
    }
    out
}

/// A drag in progress: the scene at the press, its triangulation, its
/// triangle set and the dragged node's free region, kept so that each move
/// inside R costs only the exact test of the new position, and one outside
/// R the node's removal and insertion at it.
struct Drag {
    token: u64,
    scene: Scene,
    t: Triangulation,
    triangles: Vec<[u32; 3]>,
    v: u32,
    fr: Option<FreeRegion>,
}

/// The drags kept (the oldest is dropped beyond this).
const KEPT_DRAGS: usize = 16;

fn drags() -> &'static Mutex<VecDeque<Arc<Drag>>> {
    static DRAGS: std::sync::OnceLock<Mutex<VecDeque<Arc<Drag>>>> = std::sync::OnceLock::new();
    DRAGS.get_or_init(|| Mutex::new(VecDeque::new()))
}

/// Starts a drag of node v: {"token"}.
pub fn drag_start(scene: Scene, t: Triangulation, v: u32) -> Value {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    let token = NEXT.fetch_add(1, Ordering::Relaxed);
    let fr = free_region_off_segments(&t, v);
    let mut d = drags().lock().unwrap_or_else(|e| e.into_inner());
    if d.len() >= KEPT_DRAGS {
        d.pop_front();
    }
    // The certified stability radius at the press: within it of P the
    // triangulation certainly stays (the page draws such a move before the
    // answer, which still decides it).
    let rho = fr
        .as_ref()
        .map(|f| interval(&f.stability_radius_to(&t, crate::stability::precision::DEFAULT_BITS)));
    let triangles = triangle_set(&t);
    d.push_back(Arc::new(Drag {
        token,
        scene,
        t,
        triangles,
        v,
        fr,
    }));
    json!({"token": token, "rho": rho})
}

/// A move of a started drag to q. Inside P's component of R (decided
/// exactly) the triangulation is the one at the press
/// (`proofs/free-region.md`): {"same": true} and nothing else to redraw.
/// Elsewhere the press's triangulation with v removed and inserted again
/// at q (`Triangulation::with_vertex_moved`; the moved set triangulated
/// anew where that does not apply) is compared with the press's, and the
/// answer carries its mesh. Both give q as "moved" (exact strings): the
/// page's scene is the press's with node v there.
pub fn drag_move(token: u64, q: Point, frame: &Frame) -> Result<Value, ApiError> {
    let d = drags()
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .iter()
        .find(|d| d.token == token)
        .cloned()
        .ok_or_else(|| ApiError::bad(format!("no drag {token} (start it with drag_start)")))?;
    let exact = super::scene::exact_text;
    let moved = json!([exact(&q.x), exact(&q.y)]);
    if let Some(fr) = &d.fr {
        if in_component(fr, &q) {
            return Ok(
                json!({"same": true, "in_region": true, "broken": [], "moved": moved, "decided_by": "free region"}),
            );
        }
    }
    let after = match d.t.with_vertex_moved(d.v, q.clone()) {
        Some(after) => after,
        None => {
            let mut scene = d.scene.clone();
            scene.points[d.v as usize] = q.clone();
            scene.triangulate()?
        }
    };
    let mut out = drag_answer(&d.t, &d.triangles, &after, &q, d.fr.as_ref());
    out["mesh"] = mesh_json(&after, d.scene.is_domain(), frame, &Wanted::default());
    out["moved"] = moved;
    out["decided_by"] = json!("triangulation");
    Ok(out)
}
