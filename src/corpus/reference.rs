//! A case file: the input and sadr's reference answers.
//!
//! **Delaunay.** The triangles of sadr's exact Delaunay triangulation,
//! canonical (each ccw from its smallest index, sorted), the hull, the
//! duplicates, and the *cocircular edges*: interior edges whose two
//! triangles have the same circumcircle (incircle = 0, exact). The
//! Delaunay subdivision is unique; a Delaunay triangulation differs from
//! another only by the diagonals inside its cocircular cells, and an edge
//! whose two triangles are not cocircular separates two cells, so it is in
//! every Delaunay triangulation. Hence the triangulation is unique iff
//! there is no cocircular edge, and the edges every Delaunay
//! triangulation has are the others.
//!
//! **Per node** (each vertex): kind, components, `p_on_boundary`,
//! `bounded`, the number of vertices of P's component, its area, and the
//! stability radius ρ. ρ is the distance from P to the nearest constraint
//! curve over *all* the node's constraints (`DESIGN.md` §2: a disc of that
//! radius around P meets no curve, so it lies in R; the nearest point of
//! the nearest curve is reached first, so it is on ∂R). Each curve's
//! distance is |√A − √B| with rationals A, B: a circle of centre c and
//! squared radius r² gives A = |P − c|², B = r²; a line g = β·q + γ gives
//! A = g(P)²/|β|², B = 0. The closed form names the constraint of least
//! distance (and any other whose enclosure meets it), and the decimal
//! interval is that distance enclosed at 160 bits, printed to 40
//! significant digits rounded outward.

use super::{points_f64_json, points_json, Case, FORMAT};
use crate::exact::{format_rational, Interval};
use crate::geom::{Point, PointSet};
use crate::io::region_json::{free_region_json, interval};
use crate::io::relocate_json::{certificate_json, relocation_json};
use crate::mesh::delaunay::rotate_min_first;
use crate::mesh::Triangulation;
use crate::stability::certificate::Certificate;
use crate::stability::constraints::{Constraint, NodeKind};
use crate::stability::relocate::{relocate, Method, Options};
use crate::stability::shape::{pinch_vertices, tangent_joins};
use crate::stability::{free_region, RegionKind};
use rug::{Integer, Rational};
use serde_json::{json, Value};

/// Cases up to this many points carry each node's whole free region and
/// the relocations of their least stable interior nodes.
pub const DETAIL_POINTS: usize = 20;
/// Relocated nodes per detailed case (the least stable nodes off the hull).
pub const RELOCATED: usize = 3;
/// Significant decimal digits of the printed tight intervals.
pub const DIGITS: usize = 40;

/// Where the `stability` family searches for a feature.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SearchSpace {
    /// 14 uniform doubles in the unit square.
    Uniform,
    /// 8 to 15 distinct points of a small integer grid (6×6 to 10×10),
    /// where exact coincidences (tangencies, pinches) are common.
    SmallIntegers,
}

/// The features the `stability` family searches for, their tags and
/// where it searches. The last two are sought at nodes off their region's
/// boundary (P inside: ρ > 0), where they are not a side effect of a
/// cocircular neighbourhood; tangent constraints at interior nodes (the
/// thesis's own), where the lateral and radial circles alone meet.
pub const FEATURES: &[(&str, &str, SearchSpace)] = &[
    ("reflex-link-vertex", "reflex", SearchSpace::Uniform),
    (
        "disconnected-feasible-set",
        "disconnected",
        SearchSpace::Uniform,
    ),
    (
        "centroid-outside-region",
        "centroid-outside",
        SearchSpace::Uniform,
    ),
    ("unbounded-region", "unbounded", SearchSpace::Uniform),
    ("pinch-vertex", "pinch", SearchSpace::SmallIntegers),
    ("tangent-constraints", "tangent", SearchSpace::SmallIntegers),
];

/// The Delaunay triangulation of a case's points, or why there is none.
pub fn triangulate(points: &[Point]) -> Result<Triangulation, crate::Error> {
    let set = PointSet::from_points(points.to_vec())?;
    Ok(Triangulation::new(set)?)
}

/// The nodes of the Delaunay triangulation of `points` that have `feature`.
pub fn feature_nodes(points: &[Point], feature: &str) -> Vec<u32> {
    let Ok(t) = triangulate(points) else {
        return Vec::new();
    };
    (0..t.num_points() as u32)
        .filter(|&v| t.is_vertex(v))
        .filter(|&v| match feature {
            "reflex-link-vertex" => reflex_link(&t, v),
            "disconnected-feasible-set" => {
                free_region(&t, v, RegionKind::Free).is_some_and(|f| f.components > 1)
            }
            "unbounded-region" => free_region(&t, v, RegionKind::Free).is_some_and(|f| !f.bounded),
            "centroid-outside-region" => relocate(&t, v, Method::Cg, &Options::default())
                .is_some_and(|r| r.proposed.is_some() && !r.inside),
            "pinch-vertex" => free_region(&t, v, RegionKind::Free)
                .is_some_and(|f| !f.p_on_boundary && !pinch_vertices(&f).is_empty()),
            "tangent-constraints" => free_region(&t, v, RegionKind::Free).is_some_and(|f| {
                f.kind == NodeKind::Interior && !f.p_on_boundary && !tangent_joins(&f).is_empty()
            }),
            _ => false,
        })
        .collect()
}

/// Whether interior node v has a reflex vertex in its link.
fn reflex_link(t: &Triangulation, v: u32) -> bool {
    !crate::stability::thesis::reflex_link_vertices(t, v).is_empty()
}

/// x rounded to `DIGITS` significant decimal digits, down or up, as
/// `"<integer>e<exponent>"` (exact: rationals throughout).
pub fn round_decimal(x: &Rational, up: bool) -> String {
    if *x == 0 {
        return "0".into();
    }
    let ten = |k: i64| -> Rational {
        let p = Rational::from(Integer::from(Integer::u_pow_u(10, k.unsigned_abs() as u32)));
        if k >= 0 {
            p
        } else {
            p.recip()
        }
    };
    let a = Rational::from(x.abs_ref());
    let bits = a.numer().significant_bits() as i64 - a.denom().significant_bits() as i64;
    let mut e = (bits as f64 * std::f64::consts::LOG10_2).floor() as i64;
    while ten(e) > a {
        e -= 1;
    }
    while ten(e + 1) <= a {
        e += 1;
    }
    let shift = DIGITS as i64 - 1 - e;
    let y = x * ten(shift);
    let m = if up { y.ceil() } else { y.floor() };
    format!("{}e{}", m.numer(), -shift)
}

/// Outward-rounded decimals of an interval: [lo, hi] as strings.
pub fn decimal(i: &Interval) -> Value {
    match (i.lo.to_rational(), i.hi.to_rational()) {
        (Some(lo), Some(hi)) => json!([round_decimal(&lo, false), round_decimal(&hi, true)]),
        _ => Value::Null,
    }
}

/// A curve's distance from p as |√A − √B|: (A, B) exactly, and the
/// distance enclosed.
pub fn distance_form(c: &Constraint, p: &Point) -> (Rational, Rational, Interval) {
    let g = &c.g;
    let d = crate::stability::radius::distance_to_curve(g, p);
    match (g.center(), g.radius2()) {
        (Some(m), Some(r2)) => {
            let s = Rational::from(&p.x - &m.x).square() + Rational::from(&p.y - &m.y).square();
            (s, r2, d)
        }
        _ => {
            let v = g.value_at(p);
            let n2 = Integer::from(g.bx.square_ref()) + Integer::from(g.by.square_ref());
            (v.square() / Rational::from(n2), Rational::new(), d)
        }
    }
}

/// ρ in closed form over `constraints` and its tight enclosure.
///
/// Only the constraints that can attain the minimum get their closed form
/// and 160-bit enclosure: those whose certified f64 enclosure
/// (`radius::constraint_enclosures`) starts at or below the least upper
/// end, or every constraint when the filter cannot tell. A constraint left
/// out is certainly farther than the nearest by at least a double's
/// spacing (its f64 lower end is above that upper end), far more than the
/// 160-bit enclosures' width, so it is neither the nearest nor a tie, and
/// the answer is the one the whole family gives.
fn closed_form(constraints: &[Constraint], p: &Point) -> Option<(Value, Interval)> {
    let candidates: Vec<usize> =
        match crate::stability::radius::constraint_enclosures(constraints, p) {
            Some(e) => {
                let least_hi = e.iter().map(|b| b[1]).fold(f64::INFINITY, f64::min);
                (0..e.len()).filter(|&k| e[k][0] <= least_hi).collect()
            }
            None => (0..constraints.len()).collect(),
        };
    let forms: Vec<(usize, (Rational, Rational, Interval))> = candidates
        .iter()
        .map(|&k| (k, distance_form(&constraints[k], p)))
        .collect();
    let (best, (a, b, d)) = forms
        .iter()
        .min_by(|x, y| x.1 .2.lo.total_cmp(&y.1 .2.lo))?;
    let ties: Vec<usize> = forms
        .iter()
        .filter(|&(k, f)| k != best && f.2.lo <= d.hi)
        .map(|(k, _)| *k)
        .collect();
    let c = &constraints[*best];
    let form = json!({
        "constraint": best,
        "type": c.ty.name(),
        "through": c.through,
        "A": format_rational(a),
        "B": format_rational(b),
        "also_within_interval": ties,
    });
    // The enclosure of the minimum over every curve (equal to d unless a
    // tie's enclosure reaches below it).
    let rho = forms.iter().fold(d.clone(), |m, f| m.min(&f.1 .2));
    Some((form, rho))
}

/// One node's reference answers.
fn node_json(t: &Triangulation, v: u32, detail: bool) -> Option<Value> {
    let fr = free_region(t, v, RegionKind::Free)?;
    let p = t.points().point(v);
    let (form, rho) = closed_form(&fr.constraints, &p)?;
    let area = fr.area();
    let finite = fr.bounded || fr.boundary.is_empty();
    let mut n = json!({
        "node": v,
        "kind": fr.kind.name(),
        "bounded": fr.bounded,
        "components": fr.components,
        "p_on_boundary": fr.p_on_boundary,
        "region_vertices": fr.vertices.len(),
        "constraints": fr.constraints.len(),
        "stability_radius": interval(&rho),
        "stability_radius_decimal": decimal(&rho),
        "stability_radius_closed_form": form,
        "area": if finite { interval(area) } else { Value::Null },
        "area_decimal": if finite { decimal(area) } else { Value::Null },
    });
    // Present only when there are some (absent means none), so that the
    // common case costs no bytes.
    let pinches = pinch_vertices(&fr).len();
    if pinches > 0 {
        n["pinch_vertices"] = json!(pinches);
    }
    let joins = tangent_joins(&fr).len();
    if joins > 0 {
        n["tangent_joins"] = json!(joins);
    }
    if detail {
        n["free_region"] = free_region_json(t, &fr, crate::stability::precision::DEFAULT_BITS);
    }
    Some(n)
}

/// The relocations (CG and LEC) of the `count` least stable nodes off the
/// hull and off their own boundary, each with its certificate (the case's
/// points left out).
fn relocations(t: &Triangulation, nodes: &[Value], count: usize) -> Vec<Value> {
    let mut interior: Vec<(f64, u32)> = nodes
        .iter()
        .filter(|n| n["kind"] != NodeKind::Hull.name() && n["p_on_boundary"] == false)
        .filter_map(|n| {
            Some((
                n["stability_radius"][0].as_f64()?,
                n["node"].as_u64()? as u32,
            ))
        })
        .collect();
    interior.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut out = Vec::new();
    for &(_, v) in interior.iter().take(count) {
        for m in [Method::Cg, Method::Lec] {
            let Some(r) = relocate(t, v, m, &Options::default()) else {
                continue;
            };
            let mut j = relocation_json(&r, &[], crate::stability::precision::DEFAULT_BITS);
            if let Some(c) = Certificate::of(t, &r) {
                let mut cj = certificate_json(&c);
                if let Some(o) = cj.as_object_mut() {
                    o.remove("points");
                }
                j["certificate"] = cj;
            }
            out.push(j);
        }
    }
    out
}

/// The canonical triangles, hull, duplicates and cocircular edges.
fn delaunay_json(t: &Triangulation, out: &mut Value) {
    let cocircular = t.cocircular_edges();
    out["triangles"] = json!(t.canonical_triangles());
    out["hull"] = json!(t.hull());
    out["duplicates"] = json!(t.duplicates());
    out["delaunay_unique"] = json!(cocircular.is_empty());
    out["cocircular_edges"] = json!(cocircular);
}

/// The case file of `case`, and how many nodes it answers.
pub fn case_json(case: &Case) -> (Value, usize) {
    let mut out = json!({
        "format": FORMAT,
        "id": case.id,
        "family": case.family,
        "tags": case.tags,
        "description": case.description,
        "points": points_json(&case.points),
    });
    if let Some(f) = points_f64_json(&case.points) {
        out["points_f64"] = f;
    }
    if case.constrained() {
        out["segments"] = json!(case.segments);
        out["holes"] = points_json(&case.holes);
        return match constrained_triangles(case) {
            Ok(tris) => {
                out["triangles"] = json!(tris);
                (out, 0)
            }
            Err(e) => {
                out["error"] = json!(e);
                (out, 0)
            }
        };
    }
    let t = match triangulate(&case.points) {
        Ok(t) => t,
        Err(e) => {
            out["error"] = json!(e.to_string());
            return (out, 0);
        }
    };
    delaunay_json(&t, &mut out);
    if !case.nodes {
        return (out, 0);
    }
    let detail = case.detail;
    let nodes: Vec<Value> = (0..t.num_points() as u32)
        .filter(|&v| t.is_vertex(v))
        .filter_map(|v| node_json(&t, v, detail))
        .collect();
    if detail {
        out["relocations"] = json!(relocations(&t, &nodes, case.relocated));
    }
    let answered = nodes.len();
    let mut tags = case.tags.clone();
    for tag in answered_tags(&nodes) {
        if !tags.contains(&tag) {
            tags.push(tag);
        }
    }
    out["tags"] = json!(tags);
    out["nodes"] = json!(nodes);
    (out, answered)
}

/// The tags that the node answers show (`ANSWERED_TAGS`), each once, in
/// that order: a case is tagged with what its computed answers contain,
/// not only with what its generator aimed at.
fn answered_tags(nodes: &[Value]) -> Vec<&'static str> {
    ANSWERED_TAGS
        .iter()
        .filter(|(_, has)| nodes.iter().any(has))
        .map(|&(tag, _)| tag)
        .collect()
}

/// A tag and the node answers that earn it.
type AnsweredTag = (&'static str, fn(&Value) -> bool);

/// The tags derived from the node answers: `p-on-boundary`, some node lies
/// on its own free region's boundary (ρ = 0); `empty-interior`, some
/// node's free region has no interior (no component); `pinch`, some
/// node's component has a pinch vertex; `tangent`, some node's boundary
/// passes between two tangent constraint curves
/// (`stability::shape::{pinch_vertices, tangent_joins}`).
pub const ANSWERED_TAGS: &[AnsweredTag] = &[
    ("p-on-boundary", |n| n["p_on_boundary"] == true),
    ("empty-interior", |n| n["components"] == 0),
    ("pinch", |n| n.get("pinch_vertices").is_some()),
    ("tangent", |n| n.get("tangent_joins").is_some()),
];

/// The domain triangles of a constrained case's exact constrained
/// Delaunay triangulation, canonical.
pub fn constrained_triangles(case: &Case) -> Result<Vec<[u32; 3]>, String> {
    let set = PointSet::from_points(case.points.clone()).map_err(|e| e.to_string())?;
    let mut t = Triangulation::constrained(set, &case.segments).map_err(|e| e.to_string())?;
    let domain = t.domain(&case.holes, false);
    let mut tris: Vec<[u32; 3]> = t
        .domain_triangles(&domain)
        .into_iter()
        .map(rotate_min_first)
        .collect();
    tris.sort_unstable();
    Ok(tris)
}
