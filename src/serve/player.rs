//! Refinement for the page: a whole run (Ruppert, Chew, stability-aware,
//! the thesis's CG, CC and quadrangulation), or one step of Ruppert's or
//! Chew's loop for the player. A step is the run with a Steiner budget of
//! k (the loop is deterministic, so the run with budget k is the first k
//! insertions of the full run); the step's "next" is what the run with
//! budget k + 1 inserts, and why: the midpoint of an encroached segment,
//! or the circumcentre of a skinny or too large triangle (decided exactly
//! against the mesh of step k). The stability-aware refinement's player
//! goes on after Ruppert's last insertion with its later stages, one whole
//! stage a step (`stable::Stage`), and reports how stable each stage's
//! mesh is (ρ/ℓ of the nodes off the boundary, certified).

use super::layers::{encroached, segments, skinny};
use super::scene::Scene;
use super::ApiError;
use crate::geom::construct::circumcircle;
use crate::geom::predicates::orient_rational;
use crate::geom::Point;
use crate::refine::iterative::{refine_insert, refine_quad, steiner, CcVariant, Steiner};
use crate::refine::measure::{boundary_flags, stability_of_mesh};
use crate::refine::quality::quality;
use crate::refine::ruppert::{ruppert, RuppertOptions, RuppertResult};
use crate::refine::stable::{stable_refine, StableOptions, Stage};
use crate::refine::AngleBound;
use rug::Rational;
use serde_json::{json, Value};

/// The most Steiner points one request may add.
pub const MAX_STEINER: usize = 100_000;
/// The most rounds of the thesis's CG, CC and quadrangulation refinements.
pub const MAX_ROUNDS: usize = 6;

struct Request {
    algorithm: String,
    bound: AngleBound,
    max_area: Option<f64>,
}

fn request(body: &Value) -> Result<Request, ApiError> {
    let algorithm = body
        .get("algorithm")
        .and_then(Value::as_str)
        .unwrap_or("ruppert")
        .to_string();
    let min_angle = body
        .get("min_angle")
        .and_then(Value::as_f64)
        .unwrap_or(20.0);
    let bound = AngleBound::new(min_angle).ok_or_else(|| {
        ApiError::bad(format!(
            "the minimum angle must be in (0, 90) degrees, got {min_angle}"
        ))
    })?;
    let max_area = match body.get("max_area") {
        None | Some(Value::Null) => None,
        Some(v) => match v.as_f64() {
            Some(m) if m > 0.0 && m.is_finite() => Some(m),
            _ => {
                return Err(ApiError::bad(format!(
                    "the maximum area must be a positive number, got {v}"
                )))
            }
        },
    };
    if min_angle > crate::cli::refine_limits::MAX_MIN_ANGLE
        && !matches!(algorithm.as_str(), "cg" | "cc" | "quad")
    {
        return Err(ApiError::refused(format!(
            "a minimum angle of {min_angle}° is above {}°: Ruppert's refinement does not end there in practice",
            crate::cli::refine_limits::MAX_MIN_ANGLE
        )));
    }
    Ok(Request {
        algorithm,
        bound,
        max_area,
    })
}

fn options(
    scene: &Scene,
    r: &Request,
    budget: usize,
    chew: bool,
) -> Result<RuppertOptions, ApiError> {
    if let Some(m) = r.max_area {
        let pslg = crate::io::triangle::Pslg {
            points: scene.points.clone(),
            segments: scene.segments.clone(),
            holes: scene.holes.clone(),
            base: 0,
        };
        if let Some(area) = crate::cli::refine_limits::domain_area(&pslg, false) {
            let estimate = area / m;
            if estimate > MAX_STEINER as f64 {
                return Err(ApiError::refused(format!(
                    "a maximum area of {m:e} would need about {estimate:.2e} points; the explorer adds at most {MAX_STEINER} (use `sadr refine` for larger meshes)"
                )));
            }
        }
    }
    Ok(RuppertOptions {
        bound: r.bound.clone(),
        max_area: r.max_area.and_then(Rational::from_f64),
        mode: Steiner::Rounded,
        budget,
        convex_hull: false,
        chew,
    })
}

fn run_ruppert(scene: &Scene, opts: RuppertOptions) -> Result<RuppertResult, ApiError> {
    ruppert(
        scene.points.clone(),
        &scene.segments,
        &scene.holes,
        opts,
        |_| {},
    )
    .map_err(ApiError::bad)
}

/// The scene of a refined mesh (its segments: the subsegments).
fn scene_of(r: &RuppertResult, holes: &[Point]) -> Scene {
    let (mesh, segs) = r.mesh.compacted(r.input_points, &r.segments);
    Scene {
        points: mesh.points,
        segments: segs,
        holes: holes.to_vec(),
    }
}

fn quality_json(points: &[Point], triangles: &[[u32; 3]], bound: &AngleBound) -> Value {
    let approx: Vec<[f64; 2]> = points.iter().map(|p| p.approx()).collect();
    let q = quality(points, &approx, triangles, bound);
    json!({
        "triangles": q.triangles, "min_angle_deg": q.min_angle_deg, "max_angle_deg": q.max_angle_deg,
        "max_area": q.max_area, "skinny": q.skinny, "min_angle_histogram": q.min_angle_histogram,
    })
}

/// Why Ruppert's loop inserts `p` into the mesh of `before`.
fn reason(before: &RuppertResult, p: &Point, bound: &AngleBound) -> Value {
    let t = &before.triangulation;
    let pts = t.points();
    // A point on a segment splits it (midpoints of doubles are doubles:
    // the rounded midpoint is the exact one): encroached by a vertex, or by
    // the circumcentre of a triangle that Ruppert's rule then rejected.
    let segs = segments(t, true);
    let by_vertex = encroached(t, &segs);
    for (a, b) in segs {
        let (pa, pb) = (pts.point(a), pts.point(b));
        let between = |u: &rug::Rational, v: &rug::Rational, w: &rug::Rational| {
            (u < w && w < v) || (v < w && w < u)
        };
        let inside = between(&pa.x, &pb.x, &p.x) || (pa.x == pb.x && between(&pa.y, &pb.y, &p.y));
        if orient_rational(&pa, &pb, p) == 0 && inside {
            let why = if by_vertex.contains(&(a, b)) {
                "split a segment encroached by a vertex"
            } else {
                "split a segment encroached by a triangle's circumcentre"
            };
            return json!({"why": why, "segment": [a, b]});
        }
    }
    let tris = t.shown_triangles();
    let bad = skinny(t, &tris, bound);
    for (k, tr) in tris.iter().enumerate() {
        let c = tr.map(|v| pts.point(v));
        let Some((centre, _)) = circumcircle(&c[0], &c[1], &c[2]) else {
            continue;
        };
        // Steiner points are rounded to the nearest doubles.
        if steiner(centre, Steiner::Rounded) == *p {
            let why = if bad.contains(&k) {
                "split a skinny triangle"
            } else {
                "split a triangle larger than the area bound"
            };
            return json!({"why": why, "triangle": tr});
        }
    }
    json!({"why": "split a triangle (its circumcentre encroached a segment: the segment was split instead)"})
}

/// One step of the player: the mesh after `step` Steiner points and the
/// next insertion.
fn step(scene: &Scene, r: &Request, k: usize, chew: bool) -> Result<Value, ApiError> {
    let k = k.min(MAX_STEINER);
    let now = run_ruppert(scene, options(scene, r, k, chew)?)?;
    let next = run_ruppert(scene, options(scene, r, k + 1, chew)?)?;
    let done = next.steiner_points == now.steiner_points;
    let next_json = if done {
        Value::Null
    } else {
        let p = next
            .mesh
            .points
            .last()
            .cloned()
            .ok_or_else(|| ApiError::bad("the next step inserts no point"))?;
        let mut n = reason(&now, &p, &r.bound);
        n["point"] = json!(p.approx());
        n
    };
    let s = scene_of(&now, &scene.holes);
    Ok(json!({
        "scene": s.to_json(),
        "step": now.steiner_points,
        "done": done,
        "next": next_json,
        "quality": quality_json(&now.mesh.points, &now.mesh.triangles, &r.bound),
        "below_bound": now.below_bound,
    }))
}

/// The next stage of the stable refinement after `stage` (as the player's
/// "next").
fn next_stage(stage: Stage) -> Value {
    let at = Stage::ALL
        .iter()
        .position(|&x| x == stage)
        .map_or(0, |k| k + 1);
    match Stage::ALL.get(at) {
        Some(n) => {
            json!({"why": format!("stage: {}", n.name()), "stage": n.name(), "what": n.what()})
        }
        None => Value::Null,
    }
}

/// One step of the stable refinement's player: step k up to Ruppert's
/// number of insertions is Ruppert's step k; step k beyond it is the mesh
/// after the (k − that number)-th later stage, the last one at the polish.
fn stable_step(scene: &Scene, r: &Request, k: usize) -> Result<Value, ApiError> {
    let full = run_ruppert(scene, options(scene, r, MAX_STEINER, false)?)?;
    let inserted = full.steiner_points;
    if k <= inserted {
        let mut v = step(scene, r, k, false)?;
        v["stage"] = json!(Stage::Ruppert.name());
        if k == inserted {
            v["done"] = json!(false);
            v["next"] = next_stage(Stage::Ruppert);
        }
        return Ok(v);
    }
    let at = (k - inserted).min(Stage::ALL.len() - 1);
    let stage = Stage::ALL[at];
    let so = StableOptions {
        until: Some(stage),
        measure: false,
        ..StableOptions::default()
    };
    let (res, _) = stable_refine(
        scene.points.clone(),
        &scene.segments,
        &scene.holes,
        options(scene, r, MAX_STEINER, false)?,
        so,
        |_, _, _| {},
    )
    .map_err(ApiError::bad)?;
    let st =
        stability_of_mesh(&res.mesh, &boundary_flags(&res.triangulation)).map_err(ApiError::bad)?;
    let s = scene_of(&res, &scene.holes);
    let tris = s.triangulate()?.shown_triangles();
    let i = &st.interior;
    Ok(json!({
        "scene": s.to_json(),
        "step": inserted + at,
        "steiner_points": res.steiner_points,
        "stage": stage.name(),
        "what": stage.what(),
        "done": stage == Stage::Polish,
        "next": next_stage(stage),
        "quality": quality_json(&s.points, &tris, &r.bound),
        "stability": {"nodes": i.nodes, "zero": i.zero, "min": i.min, "p1": i.p1, "p5": i.p5, "median": i.median},
    }))
}

/// A refinement request: {"scene", "algorithm", "min_angle", "max_area",
/// "step" (ruppert, chew), "iterations" and "cc_variant" (cg, cc, quad)}.
pub fn refine(scene: &Scene, body: &Value) -> Result<Value, ApiError> {
    let r = request(body)?;
    if scene.points.len() < 3 {
        return Err(ApiError::bad("refinement needs at least 3 points"));
    }
    let chew = r.algorithm == "chew";
    if let Some(k) = body.get("step").and_then(Value::as_u64) {
        if !matches!(r.algorithm.as_str(), "ruppert" | "chew" | "stable") {
            return Err(ApiError::bad(
                "step by step is for ruppert, chew and stable",
            ));
        }
        if r.algorithm == "stable" {
            return stable_step(scene, &r, k as usize);
        }
        return step(scene, &r, k as usize, chew);
    }
    let (new_scene, extra) = match r.algorithm.as_str() {
        "ruppert" | "chew" => {
            let res = run_ruppert(scene, options(scene, &r, MAX_STEINER, chew)?)?;
            let extra = json!({"stopped": if res.budget_reached { "budget" } else { "done" }, "below_bound": res.below_bound});
            (scene_of(&res, &scene.holes), extra)
        }
        "stable" => {
            let opts = options(scene, &r, MAX_STEINER, false)?;
            let (res, rep) = stable_refine(
                scene.points.clone(),
                &scene.segments,
                &scene.holes,
                opts,
                StableOptions::default(),
                |_, _, _| {},
            )
            .map_err(ApiError::bad)?;
            let extra = json!({"stopped": if res.budget_reached { "budget" } else { "done" }, "below_bound": res.below_bound, "relocated": rep.polish.moved});
            (scene_of(&res, &scene.holes), extra)
        }
        "cg" | "cc" | "quad" => {
            if scene.is_domain() {
                return Err(ApiError::bad(
                    "cg, cc and quad refine a point set's triangulation, not a domain",
                ));
            }
            let rounds = body.get("iterations").and_then(Value::as_u64).unwrap_or(1) as usize;
            if rounds > MAX_ROUNDS {
                return Err(ApiError::refused(format!(
                    "at most {MAX_ROUNDS} rounds (each multiplies the points), got {rounds}"
                )));
            }
            let estimate = scene.points.len() as f64 * 6f64.powi(rounds as i32);
            if estimate > MAX_STEINER as f64 * 2.0 {
                return Err(ApiError::refused(format!(
                    "{rounds} rounds on {} points would make about {estimate:.0} points; the explorer takes at most {MAX_STEINER}",
                    scene.points.len()
                )));
            }
            let variant = match body
                .get("cc_variant")
                .and_then(Value::as_str)
                .unwrap_or("interior")
            {
                "all" => CcVariant::All,
                "interior" => CcVariant::Interior,
                "skinny" => CcVariant::Skinny,
                v => {
                    return Err(ApiError::bad(format!(
                        "cc_variant must be all, interior or skinny, got {v}"
                    )))
                }
            };
            let (mesh, rows) = match r.algorithm.as_str() {
                "quad" => refine_quad(
                    scene.points.clone(),
                    rounds,
                    &r.bound,
                    Steiner::Rounded,
                    |_| {},
                ),
                "cc" => refine_insert(
                    scene.points.clone(),
                    rounds,
                    &r.bound,
                    Some(variant),
                    Steiner::Rounded,
                    |_| {},
                ),
                _ => refine_insert(
                    scene.points.clone(),
                    rounds,
                    &r.bound,
                    None,
                    Steiner::Rounded,
                    |_| {},
                ),
            }
            .map_err(ApiError::bad)?;
            let table: Vec<Value> = rows
                .iter()
                .map(|r| json!({"iteration": r.iteration, "points": r.points, "triangles": r.triangles, "skinny": r.skinny}))
                .collect();
            (
                Scene {
                    points: mesh.points,
                    segments: Vec::new(),
                    holes: Vec::new(),
                },
                json!({"iterations": table}),
            )
        }
        a => {
            return Err(ApiError::bad(format!(
                "unknown algorithm {a}: ruppert, chew, stable, cg, cc or quad"
            )))
        }
    };
    let t = new_scene.triangulate()?;
    let tris = t.shown_triangles();
    let mut out = json!({
        "scene": new_scene.to_json(),
        "steiner_points": new_scene.points.len().saturating_sub(scene.points.len()),
        "quality": quality_json(&new_scene.points, &tris, &r.bound),
    });
    if let (Value::Object(o), Value::Object(e)) = (&mut out, extra) {
        o.extend(e);
    }
    Ok(out)
}
