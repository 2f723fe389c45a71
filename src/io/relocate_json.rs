//! JSON of relocations and certificates (the `relocate` and `check`
//! contracts). A certificate is
//! `{"format": "sadr-certificate/1", "points": [["p/q","p/q"], ...],
//! "node": I, "target": ["p/q","p/q"], "constraints": [...],
//! "clearance": [lo, hi]}`, constraints as in `free-region --json`.

use super::region_json::{constraint_json, interval, put_interval};
use super::IoError;
use crate::exact::{format_rational, parse_rational, Interval};
use crate::geom::gcircle::GCircle;
use crate::geom::Point;
use crate::stability::certificate::{CertConstraint, Certificate, Claim};
use crate::stability::relocate::{NeighbourChange, Relocation};
use rug::{Integer, Rational};
use serde_json::{json, Value};

pub const FORMAT: &str = "sadr-certificate/1";

fn point(p: &Point) -> Value {
    json!([format_rational(&p.x), format_rational(&p.y)])
}

fn boxed(b: &[Interval; 2]) -> Value {
    json!([interval(&b[0]), interval(&b[1])])
}

/// The relocation as JSON, its radii printed to `bits` (`put_interval`).
pub fn relocation_json(r: &Relocation, neighbours: &[NeighbourChange], bits: u32) -> Value {
    let down: Vec<Value> = neighbours
        .iter()
        .filter(|n| n.after.below(&n.before))
        .map(|n| {
            let mut row = json!({"node": n.node});
            put_interval(&mut row, "before", &n.before, bits);
            put_interval(&mut row, "after", &n.after, bits);
            row
        })
        .collect();
    let mut v = json!({
        "node": r.node,
        "kind": r.kind.name(),
        "method": r.method.name(),
        "centroid": r.centroid.as_ref().map(boxed),
        "proposed": r.proposed.as_ref().map(point),
        "inside": r.inside,
        "target": r.target.as_ref().map(point),
        "target_approx": r.target.as_ref().map(|p| p.approx()),
        "improves": r.improves,
        "reason": r.reason,

        "clip_box": r.clip_box.as_ref().map(|b| b.iter().map(format_rational).collect::<Vec<_>>()),
        "neighbours_rho_down": down,
        "neighbours": neighbours.len(),
    });
    if let Some(c) = r
        .centroid
        .as_ref()
        .filter(|_| bits > crate::stability::precision::DEFAULT_BITS)
    {
        let digits = super::region_json::decimal_digits(bits);
        v["centroid_decimal"] = json!([c[0].to_decimal_pair(digits), c[1].to_decimal_pair(digits)]);
    }
    put_interval(&mut v, "stability_radius_before", &r.rho_before, bits);
    match &r.rho_after {
        Some(after) => put_interval(&mut v, "stability_radius_after", after, bits),
        None => v["stability_radius_after"] = Value::Null,
    }
    if let Some(l) = &r.lec {
        v["lec"] = json!({
            "samples": l.samples,
            "voronoi_vertices": l.voronoi_vertices,
            "candidates_examined": l.candidates,
            "sample_clearance": interval(&l.sample_clearance),
            "clearance": r.rho_after.as_ref().map(interval),
            "sample_spacing": l.spacing.as_ref().map(|h| interval(h)[1].clone()),
            "optimum_clearance": match (&r.rho_after, &l.optimum_upper) {
                (Some(c), Some(u)) => json!([c.to_f64_pair()[0], u.to_f64_pair()[1]]),
                _ => Value::Null,
            },
        });
    }
    v
}

pub fn certificate_json(c: &Certificate) -> Value {
    let f = |r: &Rational| r.to_f64();
    json!({
        "format": FORMAT,
        "points": c.points.iter().map(point).collect::<Vec<_>>(),
        "node": c.claim.node,
        "target": point(&c.claim.target),
        "constraints": c.claim.constraints.iter().map(|k| constraint_json(&k.ty, &k.through, &k.g)).collect::<Vec<_>>(),
        "clearance": [f(&c.claim.clearance[0]), f(&c.claim.clearance[1])],
    })
}

/// Reads a certificate; the error (its message) says what is malformed.
pub fn parse_certificate(text: &str) -> Result<Certificate, IoError> {
    let bad = |m: String| IoError::new(m);
    let v: Value = serde_json::from_str(text).map_err(|e| bad(format!("not JSON: {e}")))?;
    if v["format"] != FORMAT {
        return Err(bad(format!("\"format\" is not \"{FORMAT}\"")));
    }
    let rat = |x: &Value, what: &str| -> Result<Rational, IoError> {
        let s = x
            .as_str()
            .ok_or_else(|| bad(format!("{what} is not a string")))?;
        parse_rational(s).map_err(|e| bad(format!("{what}: {e}")))
    };
    let pt = |x: &Value, what: &str| -> Result<Point, IoError> {
        match x.as_array().map(|a| a.as_slice()) {
            Some([a, b]) => Ok(Point::new(rat(a, what)?, rat(b, what)?)),
            _ => Err(bad(format!("{what} is not a pair"))),
        }
    };
    let points = v["points"]
        .as_array()
        .ok_or_else(|| bad("\"points\" is not an array".into()))?
        .iter()
        .enumerate()
        .map(|(i, p)| pt(p, &format!("point {i}")))
        .collect::<Result<Vec<_>, _>>()?;
    let node = v["node"]
        .as_u64()
        .and_then(|n| u32::try_from(n).ok())
        .ok_or_else(|| bad("\"node\" is not an index".into()))?;
    let target = pt(&v["target"], "\"target\"")?;
    let int = |x: &Value, what: &str| -> Result<Integer, IoError> {
        x.as_str()
            .and_then(|s| s.parse::<Integer>().ok())
            .ok_or_else(|| bad(format!("{what} is not an integer string")))
    };
    let constraints = v["constraints"]
        .as_array()
        .ok_or_else(|| bad("\"constraints\" is not an array".into()))?
        .iter()
        .enumerate()
        .map(|(k, c)| -> Result<CertConstraint, IoError> {
            let what = format!("constraint {k}");
            let beta = c["beta"]
                .as_array()
                .filter(|b| b.len() == 2)
                .ok_or_else(|| bad(format!("{what}: \"beta\" is not a pair")))?;
            let g = GCircle::new(
                int(&c["alpha"], &what)?,
                int(&beta[0], &what)?,
                int(&beta[1], &what)?,
                int(&c["gamma"], &what)?,
            )
            .ok_or_else(|| bad(format!("{what} has all coefficients zero")))?;
            let through = c["through"]
                .as_array()
                .ok_or_else(|| bad(format!("{what}: \"through\" is not an array")))?
                .iter()
                .map(|i| {
                    i.as_u64()
                        .and_then(|n| u32::try_from(n).ok())
                        .ok_or_else(|| bad(format!("{what}: bad index")))
                })
                .collect::<Result<Vec<_>, _>>()?;
            Ok(CertConstraint {
                ty: c["type"].as_str().unwrap_or("").to_string().into(),
                through,
                g,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let clearance = match v["clearance"].as_array().map(|a| a.as_slice()) {
        Some([lo, hi]) => {
            // Numbers (what `relocate --certificate` writes) or exact strings.
            let f = |x: &Value| match x.as_str() {
                Some(_) => rat(x, "a \"clearance\" bound"),
                None => x.as_f64().and_then(Rational::from_f64).ok_or_else(|| {
                    bad("\"clearance\" bounds are not finite numbers or \"p/q\" strings".into())
                }),
            };
            [f(lo)?, f(hi)?]
        }
        _ => return Err(bad("\"clearance\" is not a pair [lo, hi]".into())),
    };
    Ok(Certificate {
        points,
        claim: Claim {
            node,
            target,
            constraints,
            clearance,
        },
    })
}
