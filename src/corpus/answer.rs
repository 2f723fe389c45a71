//! sadr's own answers in the answer format (`sadr corpus answer`): the
//! example other implementations follow, computed afresh from each case's
//! points (and segments), not copied from its references.

use super::verify::{parse_points, Malformed};
use super::{reference, Case, ANSWER_FORMAT};
use serde_json::{json, Value};

/// The case a case file describes (its input only).
pub fn case_of(file: &Value) -> Result<Case, Malformed> {
    let id = file["id"]
        .as_str()
        .ok_or_else(|| Malformed("a case without \"id\"".into()))?;
    let family = super::families::FAMILIES
        .iter()
        .find(|f| Some(f.name) == file["family"].as_str())
        .map_or("unknown", |f| f.name);
    let index = |x: &Value| x.as_u64().and_then(|v| u32::try_from(v).ok());
    let segments = match file["segments"].as_array() {
        None => Vec::new(),
        Some(a) => a
            .iter()
            .map(|e| Some((index(&e[0])?, index(&e[1])?)))
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| Malformed(format!("{id}: \"segments\" is not a list of index pairs")))?,
    };
    let holes = match &file["holes"] {
        Value::Null => Vec::new(),
        h => parse_points(h, id)?,
    };
    Ok(Case {
        id: id.to_string(),
        family,
        tags: Vec::new(),
        description: String::new(),
        points: parse_points(&file["points"], id)?,
        segments,
        holes,
        detail: false,
        relocated: 0,
        nodes: file["nodes"].is_array(),
    })
}

/// sadr's answer file for one case file.
pub fn answer(file: &Value) -> Result<Value, Malformed> {
    let case = case_of(file)?;
    let (r, _) = reference::case_json(&case);
    let mut out = json!({
        "format": ANSWER_FORMAT,
        "case": case.id,
        "implementation": format!("sadr {}", env!("CARGO_PKG_VERSION")),
    });
    if !r["error"].is_null() {
        out["error"] = r["error"].clone();
        return Ok(out);
    }
    out["triangles"] = r["triangles"].clone();
    if let Some(nodes) = r["nodes"].as_array() {
        let keys = [
            "node",
            "kind",
            "components",
            "p_on_boundary",
            "bounded",
            "region_vertices",
        ];
        out["nodes"] = nodes
            .iter()
            .map(|n| {
                let mut a = json!({});
                for k in keys {
                    a[k] = n[k].clone();
                }
                for k in ["pinch_vertices", "tangent_joins"] {
                    a[k] = n.get(k).cloned().unwrap_or(json!(0));
                }
                a["stability_radius"] = n["stability_radius_decimal"].clone();
                a["area"] = n["area_decimal"].clone();
                let f = &n["stability_radius_closed_form"];
                a["stability_radius_closed_form"] = json!({"A": f["A"], "B": f["B"]});
                a
            })
            .collect();
    }
    Ok(out)
}
