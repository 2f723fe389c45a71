//! A corpus re-checked from its files (`sadr corpus check`), not from how
//! it was generated: each file's SHA-256 against the manifest; the
//! triangles by the exact Delaunay checker (`verify::check_delaunay`);
//! the cocircular edges and the uniqueness claim by exact incircle tests
//! on those triangles; per node, the constraints rebuilt from the file's
//! triangles, the closed form's A and B recomputed exactly for the named
//! constraint, that constraint's distance no larger than any other's, and
//! the printed interval enclosing it and at most 2⁻¹⁰⁰ wide relatively;
//! every free-region vertex exactly on the constraints of its two pieces;
//! every relocation certificate by the certificate checker.

use super::reference::distance_form;
use super::verify::{check_delaunay, parse_points, parse_triangles, read_json, Malformed};
use super::{sha256, FORMAT};
use crate::exact::parse_rational;
use crate::geom::{Point, PointSet};
use crate::mesh::Triangulation;
use crate::stability::certificate::check as check_certificate;
use crate::stability::constraints::{constraints, neighbourhood};
use rug::Rational;
use serde_json::Value;

/// What a check found: cases, nodes checked, and the failures.
#[derive(Debug, Default)]
pub struct CheckReport {
    pub cases: usize,
    pub nodes: usize,
    pub vertices: usize,
    pub certificates: usize,
    pub failures: Vec<String>,
}

fn rat(v: &Value) -> Option<Rational> {
    parse_rational(v.as_str()?).ok()
}

/// A one-root number {"a", "b", "d"} = a + b√d.
fn oneroot(v: &Value) -> Option<[Rational; 3]> {
    Some([rat(&v["a"])?, rat(&v["b"])?, rat(&v["d"])?])
}

/// Whether α|q|² + β·q + γ (coefficients as in the file) vanishes exactly
/// at (a + b√d, c + e√d): it is R + S√d with R, S rational, so it vanishes
/// iff R = 0 and (S = 0 or d = 0).
fn vanishes(g: &[Rational; 4], x: &[Rational; 3], y: &[Rational; 3]) -> bool {
    if x[1] != 0 && y[1] != 0 && x[2] != y[2] {
        return false; // two different radicals: never a vertex of two of these curves
    }
    let d = if x[1] != 0 {
        x[2].clone()
    } else {
        y[2].clone()
    };
    let (a, b, c, e) = (&x[0], &x[1], &y[0], &y[1]);
    let [al, bx, by, ga] = g;
    let sq = |p: &Rational, q: &Rational| Rational::from(p * p) + Rational::from(q * q) * &d;
    let r = (sq(a, b) + sq(c, e)) * al + Rational::from(a * bx) + Rational::from(c * by) + ga;
    let s = (Rational::from(a * b) + Rational::from(c * e)) * al * 2u32
        + Rational::from(b * bx)
        + Rational::from(e * by);
    r == 0 && (s == 0 || d == 0)
}

/// A constraint's coefficients [α, βx, βy, γ] from its JSON.
fn coefficients(c: &Value) -> Option<[Rational; 4]> {
    Some([
        rat(&c["alpha"])?,
        rat(&c["beta"][0])?,
        rat(&c["beta"][1])?,
        rat(&c["gamma"])?,
    ])
}

fn check_node(
    t: &Triangulation,
    points: &[Point],
    n: &Value,
    rep: &mut CheckReport,
) -> Option<String> {
    let v = n["node"].as_u64()? as u32;
    if v as usize >= points.len() {
        return Some(format!(
            "node {v} is out of range ({} points)",
            points.len()
        ));
    }
    let Some(nb) = neighbourhood(t, v) else {
        return Some(format!("node {v} is no vertex of the file's triangles"));
    };
    let cs = constraints(t, &nb);
    let p = &points[v as usize];
    let f = &n["stability_radius_closed_form"];
    // The constraint named by its type and points (its index depends on
    // where the link's walk starts), else, where identical curves were
    // merged under another name, any constraint with the same A and B.
    let through: Vec<u32> = f["through"]
        .as_array()?
        .iter()
        .filter_map(|x| x.as_u64().map(|x| x as u32))
        .collect();
    let (fa, fb) = (rat(&f["A"]), rat(&f["B"]));
    let same = |a: &Rational, b: &Rational| Some(a) == fa.as_ref() && Some(b) == fb.as_ref();
    let named = cs
        .iter()
        .find(|c| c.ty.name() == f["type"] && c.through == through)
        .map(|c| distance_form(c, p));
    let (a, b, d) = match named {
        Some(form) => form,
        None => match cs
            .iter()
            .map(|c| distance_form(c, p))
            .find(|(a, b, _)| same(a, b))
        {
            Some(form) => form,
            None => {
                return Some(format!(
                    "node {v}: no constraint is the {} curve through {through:?}",
                    f["type"]
                ))
            }
        },
    };
    let k = f["constraint"].clone();
    if !same(&a, &b) {
        return Some(format!(
            "node {v}: A, B of constraint {k} are not those of the file"
        ));
    }
    if let Some(j) = cs.iter().position(|o| distance_form(o, p).2.hi < d.lo) {
        return Some(format!(
            "node {v}: constraint {j} is nearer than the closed form's {k}"
        ));
    }
    let dec = &n["stability_radius_decimal"];
    let (Some(lo), Some(hi)) = (rat(&dec[0]), rat(&dec[1])) else {
        return Some(format!(
            "node {v}: the decimal interval is not two exact strings"
        ));
    };
    let (dlo, dhi) = (d.lo.to_rational(), d.hi.to_rational());
    match (dlo, dhi) {
        (Some(dl), Some(dh)) if lo <= dh && dl <= hi => {}
        _ => {
            return Some(format!(
                "node {v}: the interval does not enclose the closed form"
            ))
        }
    }
    let width = Rational::from(&hi - &lo);
    let bound = Rational::from(hi.abs_ref()) / Rational::from(rug::Integer::from(1) << 100u32);
    if width > bound {
        return Some(format!(
            "node {v}: the radius interval is wider than 2^-100 relatively"
        ));
    }
    // The region's vertices on the curves of their two pieces.
    let fr = &n["free_region"];
    let listed = fr["constraints"].as_array();
    if let (Some(pieces), Some(verts), Some(listed)) =
        (fr["boundary"].as_array(), fr["vertices"].as_array(), listed)
    {
        let m = pieces.len();
        for (i, piece) in pieces.iter().enumerate() {
            let Some(to) = piece["to"].as_u64() else {
                continue;
            };
            let next = &pieces[(i + 1) % m];
            let (Some(vx), Some(vy)) = (
                verts.get(to as usize).and_then(|w| oneroot(&w["x"])),
                verts.get(to as usize).and_then(|w| oneroot(&w["y"])),
            ) else {
                return Some(format!("node {v}: vertex {to} is not two one-root numbers"));
            };
            for k in [&piece["constraint"], &next["constraint"]] {
                let Some(c) = k.as_u64().and_then(|k| listed.get(k as usize)) else {
                    continue;
                };
                let Some(g) = coefficients(c) else {
                    return Some(format!(
                        "node {v}: constraint {k} has no exact coefficients"
                    ));
                };
                if !vanishes(&g, &vx, &vy) {
                    return Some(format!(
                        "node {v}: vertex {to} is not on constraint {k} ({})",
                        c["type"]
                    ));
                }
            }
            rep.vertices += 1;
        }
    }
    rep.nodes += 1;
    None
}

/// Checks one case file against its manifest entry.
fn check_case(dir: &std::path::Path, e: &Value, rep: &mut CheckReport) -> Result<(), Malformed> {
    let file = e["file"]
        .as_str()
        .ok_or_else(|| Malformed("a manifest entry has no \"file\"".into()))?;
    let path = dir.join(file);
    let text = std::fs::read_to_string(&path)
        .map_err(|err| Malformed(format!("{}: {err}", path.display())))?;
    let id = e["id"].as_str().unwrap_or("?").to_string();
    let mut fail = |m: String| rep.failures.push(format!("{id}: {m}"));
    if e["sha256"].as_str() != Some(sha256(&text).as_str()) {
        fail("its SHA-256 is not the manifest's".into());
    }
    let case: Value =
        serde_json::from_str(&text).map_err(|err| Malformed(format!("{file}: not JSON: {err}")))?;
    if case["format"] != FORMAT || case["id"] != e["id"] || case["family"] != e["family"] {
        fail("its format, id or family is not the manifest's".into());
    }
    rep.cases += 1;
    if !case["error"].is_null() || case["segments"].is_array() {
        // A rejected input: it must indeed have no triangulation.
        if !case["error"].is_null() {
            let points = parse_points(&case["points"], &id)?;
            if super::reference::triangulate(&points).is_ok() {
                rep.failures.push(format!(
                    "{id}: marked as an error, yet it has a triangulation"
                ));
            }
        }
        return Ok(());
    }
    let points = parse_points(&case["points"], &id)?;
    let tris = parse_triangles(&case["triangles"], &id)?;
    if let Err(m) = check_delaunay(&points, &tris) {
        rep.failures.push(format!("{id}: {m}"));
        return Ok(());
    }
    let set = PointSet::from_points(points.clone()).map_err(|err| Malformed(err.to_string()))?;
    let t = match Triangulation::from_triangles(set, &tris) {
        Ok(t) => t,
        Err(m) => {
            rep.failures.push(format!("{id}: {m}"));
            return Ok(());
        }
    };
    let mut cocircular: Vec<Value> = t
        .cocircular_edges()
        .into_iter()
        .map(|e| serde_json::json!(e))
        .collect();
    cocircular.sort_by_key(|v| v.to_string());
    let mut listed = case["cocircular_edges"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    listed.sort_by_key(|v| v.to_string());
    if cocircular != listed {
        rep.failures.push(format!(
            "{id}: the cocircular edges are not those of the triangles"
        ));
    }
    if case["delaunay_unique"] != Value::Bool(cocircular.is_empty()) {
        rep.failures.push(format!(
            "{id}: \"delaunay_unique\" contradicts the cocircular edges"
        ));
    }
    for n in case["nodes"].as_array().into_iter().flatten() {
        if let Some(m) = check_node(&t, &points, n, rep) {
            rep.failures.push(format!("{id}: {m}"));
        }
    }
    for r in case["relocations"].as_array().into_iter().flatten() {
        let mut cert = r["certificate"].clone();
        if cert.is_null() {
            continue;
        }
        cert["points"] = case["points"].clone();
        match crate::io::relocate_json::parse_certificate(&cert.to_string()) {
            Ok(c) => {
                let report = check_certificate(&c);
                if !report.holds() {
                    rep.failures.push(format!(
                        "{id}: the certificate of node {} does not hold",
                        r["node"]
                    ));
                }
                rep.certificates += 1;
            }
            Err(m) => rep.failures.push(format!(
                "{id}: node {}: malformed certificate: {m}",
                r["node"]
            )),
        }
    }
    Ok(())
}

/// Checks the corpus in `dir`.
pub fn check(dir: &std::path::Path) -> Result<CheckReport, Malformed> {
    let manifest = read_json(&dir.join("manifest.json"))?;
    if manifest["format"] != FORMAT {
        return Err(Malformed(format!(
            "{}: the manifest's format is not {FORMAT}",
            dir.display()
        )));
    }
    let mut rep = CheckReport::default();
    for e in manifest["cases"].as_array().into_iter().flatten() {
        check_case(dir, e, &mut rep)?;
    }
    Ok(rep)
}
