//! JSON of free regions and stability radii (the `free-region` and
//! `stability` contracts): exact values as "p/q" strings, one-root numbers
//! as {"a", "b", "d"} meaning a + b√d, certified values as [lo, hi].

use crate::exact::{format_rational, Interval, OneRoot};
use crate::geom::gcircle::GCircle;
use crate::mesh::Triangulation;
use crate::stability::constraints::{lateral_triangles, neighbourhood, radial_triangles};
use crate::stability::slide::OnSegment;
use crate::stability::FreeRegion;
use serde_json::{json, Value};

/// A certified interval as [lo, hi] (rounded outward to f64), or null when infinite.
pub fn interval(i: &Interval) -> Value {
    let [lo, hi] = i.to_f64_pair();
    if lo.is_finite() && hi.is_finite() {
        json!([lo, hi])
    } else {
        Value::Null
    }
}

pub fn oneroot(v: &OneRoot) -> Value {
    json!({"a": format_rational(&v.a), "b": format_rational(&v.b), "d": v.d.to_string()})
}

/// A constraint g > 0: its type, the input points its curve passes through,
/// its exact integer coefficients and its shape.
pub fn constraint_json(ty: &str, through: &[u32], g: &GCircle) -> Value {
    let g = &g.primitive();
    json!({
        "type": ty,
        "through": through,
        "alpha": g.a.to_string(),
        "beta": [g.bx.to_string(), g.by.to_string()],
        "gamma": g.c.to_string(),
        "shape": g.shape().name(),
    })
}

pub fn free_region_json(t: &Triangulation, fr: &FreeRegion) -> Value {
    let nb = neighbourhood(t, fr.node);
    let constraints: Vec<Value> = fr
        .constraints
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let mut v = constraint_json(c.ty.name(), &c.through, &c.g);
            v["index"] = json!(k);
            v["in_region"] = json!(fr.used.contains(&k));
            v["merged"] = json!(c.merged.iter().map(|m| m.name()).collect::<Vec<_>>());
            v
        })
        .collect();
    let boundary: Vec<Value> = fr
        .boundary
        .iter()
        .map(|b| json!({"constraint": b.constraint, "from": b.from, "to": b.to}))
        .collect();
    let vertices: Vec<Value> = fr
        .vertices
        .iter()
        .map(|v| json!({"x": oneroot(&v.x), "y": oneroot(&v.y), "approx": v.approx()}))
        .collect();
    json!({
        "node": fr.node,
        "kind": fr.kind.name(),
        "region": fr.which.name(),
        "bounded": fr.bounded,
        "components": fr.components,
        "p_on_boundary": fr.p_on_boundary,
        "constraints_hold_as": "alpha*(x^2+y^2) + beta[0]*x + beta[1]*y + gamma > 0",
        "constraints": constraints,
        "boundary": boundary,
        "vertices": vertices,
        "area": if fr.bounded || fr.boundary.is_empty() { interval(fr.area()) } else { Value::Null },
        "stability_radius": interval(&fr.stability_radius),
        "radial_triangles": nb.as_ref().map(|nb| radial_triangles(t, nb)).unwrap_or_default(),
        "lateral_triangles": nb.as_ref().map(lateral_triangles).unwrap_or_default(),
    })
}

/// The JSON of a node on a mesh's segments (`free-region` and `stability`
/// on a `.poly`).
pub fn on_segment_json(v: u32, s: &OnSegment) -> Value {
    match s {
        OnSegment::Piece((a, b), sl) => json!({
            "node": v, "kind": "segment", "segment": [a, b],
            "t_minus": interval(&sl.t_minus), "t_plus": interval(&sl.t_plus),
            "stability_radius": interval(&sl.radius), "p_on_boundary": sl.on_boundary,
        }),
        OnSegment::Corner => json!({
            "node": v, "kind": "corner", "stability_radius": [0.0, 0.0], "p_on_boundary": true,
        }),
    }
}
