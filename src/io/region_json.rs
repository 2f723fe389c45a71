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

/// Significant decimal digits that carry `bits` relative bits, and two more.
pub fn decimal_digits(bits: u32) -> usize {
    (f64::from(bits) * std::f64::consts::LOG10_2).ceil() as usize + 2
}

/// Whether `i`'s ends need decimal strings to carry `bits` relative bits:
/// above `precision::DEFAULT_BITS` always, else when its outward f64 pair
/// cannot (an end beyond f64's range, or subnormal).
fn needs_decimals(i: &Interval, bits: u32) -> bool {
    if !(i.lo.is_finite() && i.hi.is_finite()) {
        return false;
    }
    let [lo, hi] = i.to_f64_pair();
    bits > crate::stability::precision::DEFAULT_BITS
        || !Interval::of_f64_bounds(lo, hi).is_tight(bits)
}

/// Sets `obj[key]` to the certified pair of `i` ([`interval`]) and, when
/// the pair cannot carry `bits` relative bits (`needs_decimals`),
/// `obj[key + "_decimal"]` to its ends as decimal strings, rounded
/// outward (`Interval::to_decimal_pair`).
pub fn put_interval(obj: &mut Value, key: &str, i: &Interval, bits: u32) {
    obj[key] = interval(i);
    if needs_decimals(i, bits) {
        obj[format!("{key}_decimal")] = json!(i.to_decimal_pair(decimal_digits(bits)));
    }
}

/// An interval for text output: its outward f64 ends, or (as
/// [`put_interval`]) its decimal ends when those cannot carry `bits`.
pub fn interval_text(i: &Interval, bits: u32) -> [String; 2] {
    if needs_decimals(i, bits) {
        return i.to_decimal_pair(decimal_digits(bits));
    }
    i.to_f64_pair().map(|x| format!("{x:e}"))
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

/// The free region as JSON, its area and stability radius tight to `bits`
/// relative bits (`stability::precision`).
pub fn free_region_json(t: &Triangulation, fr: &FreeRegion, bits: u32) -> Value {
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
    let mut out = json!({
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
        "radial_triangles": nb.as_ref().map(|nb| radial_triangles(t, nb)).unwrap_or_default(),
        "lateral_triangles": nb.as_ref().map(lateral_triangles).unwrap_or_default(),
    });
    if fr.bounded || fr.boundary.is_empty() {
        put_interval(&mut out, "area", &fr.area_to(bits), bits);
    } else {
        out["area"] = Value::Null;
    }
    put_interval(
        &mut out,
        "stability_radius",
        &fr.stability_radius_to(t, bits),
        bits,
    );
    out
}

/// The JSON of a node on a mesh's segments (`free-region` and `stability`
/// on a `.poly`).
/// Its intervals are enclosed to 2^-240 relatively (`stability::slide`),
/// printed to `bits` as [`put_interval`] does.
pub fn on_segment_json(v: u32, s: &OnSegment, bits: u32) -> Value {
    match s {
        OnSegment::Piece((a, b), sl) => {
            let mut out = json!({
                "node": v, "kind": "segment", "segment": [a, b], "p_on_boundary": sl.on_boundary,
            });
            put_interval(&mut out, "t_minus", &sl.t_minus, bits);
            put_interval(&mut out, "t_plus", &sl.t_plus, bits);
            put_interval(&mut out, "stability_radius", &sl.radius, bits);
            out
        }
        OnSegment::Corner => json!({
            "node": v, "kind": "corner", "stability_radius": [0.0, 0.0], "p_on_boundary": true,
        }),
    }
}
