//! The reference corpus (`sadr corpus`): inputs with exactly known answers
//! that other implementations are checked against. `docs/corpus.md`
//! specifies the files; `corpus/schema/` holds their JSON Schemas.
//!
//! - [`families`]: the deterministic generators of the cases;
//! - [`reference`](mod@reference): a case file — the input and sadr's reference answers
//!   (Delaunay triangles, uniqueness, per node kind, components, radius in
//!   closed form and as a tight interval, area, free region, relocations);
//! - [`verify`]: another implementation's answers against the references;
//! - [`check`]: a corpus re-checked from its files alone.
//!
//! Data flows one way: `families` → `Case` → `reference::case_json` →
//! `manifest` (with each file's SHA-256); `verify` and `check` read files.

pub mod answer;
pub mod check;
pub mod families;
pub mod fixtures;
pub mod reference;
pub mod verify;

use crate::exact::format_rational;
use crate::geom::Point;
use rug::Rational;
use serde_json::{json, Value};
use sha2::{Digest, Sha256};

/// The format of case files and of the manifest.
pub const FORMAT: &str = "sadr-corpus/1";
/// The format of answer files.
pub const ANSWER_FORMAT: &str = "sadr-answers/1";

/// The JSON Schemas of the manifest, the case files and the answer files
/// (`schema/` in the repository), written into every corpus folder.
pub const SCHEMAS: &[(&str, &str)] = &[
    (
        "schema/sadr-corpus-1.manifest.json",
        include_str!("../../schema/sadr-corpus-1.manifest.json"),
    ),
    (
        "schema/sadr-corpus-1.case.json",
        include_str!("../../schema/sadr-corpus-1.case.json"),
    ),
    (
        "schema/sadr-answers-1.json",
        include_str!("../../schema/sadr-answers-1.json"),
    ),
];

/// How large a corpus is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    /// Every family, a few cases each (the committed `corpus/`).
    Small,
    /// Every family at sizes up to 10⁴ points per case, over 10⁶ nodes.
    Full,
}

impl Scale {
    pub fn name(self) -> &'static str {
        match self {
            Scale::Small => "small",
            Scale::Full => "full",
        }
    }
}

/// One input of the corpus.
#[derive(Clone, Debug)]
pub struct Case {
    /// `family/name`; the case file is `cases/<id>.json`.
    pub id: String,
    pub family: &'static str,
    pub tags: Vec<&'static str>,
    pub description: String,
    pub points: Vec<Point>,
    /// A constrained case: its segments (point pairs) and hole seeds.
    pub segments: Vec<(u32, u32)>,
    pub holes: Vec<Point>,
    /// Whether the case file carries each node's whole free region and the
    /// relocations of its least stable nodes off the hull.
    pub detail: bool,
    /// How many of those nodes are relocated (`reference::RELOCATED`, or
    /// every one with `corpus generate --detail all`).
    pub relocated: usize,
    /// Whether the case file answers per node (not for `cgal-fixtures`,
    /// whose answers are CGAL's triangles).
    pub nodes: bool,
}

impl Case {
    pub fn constrained(&self) -> bool {
        !self.segments.is_empty()
    }

    /// Where the case's file lives inside the corpus folder.
    pub fn file(&self) -> String {
        format!("cases/{}.json", self.id)
    }
}

/// The value of r as a double, when r is exactly one.
pub fn as_f64(r: &Rational) -> Option<f64> {
    let x = r.to_f64();
    (x.is_finite() && Rational::from_f64(x).is_some_and(|back| back == *r)).then_some(x)
}

/// Points as exact strings [["x", "y"], ...].
pub fn points_json(points: &[Point]) -> Value {
    Value::Array(
        points
            .iter()
            .map(|p| json!([format_rational(&p.x), format_rational(&p.y)]))
            .collect(),
    )
}

/// When every coordinate is a double: their bit patterns (16 hexadecimal
/// digits, IEEE 754 binary64) and their shortest round-trip decimals.
pub fn points_f64_json(points: &[Point]) -> Option<Value> {
    let mut bits = Vec::with_capacity(points.len());
    let mut shortest = Vec::with_capacity(points.len());
    for p in points {
        let (x, y) = (as_f64(&p.x)?, as_f64(&p.y)?);
        bits.push(json!([
            format!("{:016x}", x.to_bits()),
            format!("{:016x}", y.to_bits())
        ]));
        shortest.push(json!([format!("{x:?}"), format!("{y:?}")]));
    }
    Some(json!({"bits": bits, "shortest": shortest}))
}

/// The text of a JSON file as the corpus writes it: compact, keys sorted
/// (serde_json's map is ordered), a final newline.
pub fn file_text(v: &Value) -> String {
    let mut s = serde_json::to_string(v).expect("JSON values print");
    s.push('\n');
    s
}

/// Lowercase hexadecimal SHA-256 of a file's bytes.
pub fn sha256(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

/// The cases of the named families (all when `names` is empty), in the
/// order of `families::FAMILIES`; an unknown name is an error.
pub fn cases(names: &[String], scale: Scale, seed: u64) -> Result<Vec<Case>, String> {
    for n in names {
        if !families::FAMILIES.iter().any(|f| f.name == n) {
            let known: Vec<&str> = families::FAMILIES.iter().map(|f| f.name).collect();
            return Err(format!(
                "unknown family '{n}' (known: {})",
                known.join(", ")
            ));
        }
    }
    Ok(families::FAMILIES
        .iter()
        .filter(|f| names.is_empty() || names.iter().any(|n| n == f.name))
        .flat_map(|f| (f.make)(scale, seed))
        .collect())
}

/// The manifest of a corpus: its format, how it was made, its families
/// and, per case, its file, SHA-256, tags (`tags`: those of its file) and
/// size.
pub fn manifest(
    generator: &str,
    cases: &[Case],
    texts: &[String],
    nodes: &[usize],
    tags: &[Value],
) -> Value {
    let families: Vec<Value> = families::FAMILIES
        .iter()
        .filter(|f| cases.iter().any(|c| c.family == f.name))
        .map(|f| {
            json!({
                "name": f.name,
                "description": f.description,
                "cases": cases.iter().filter(|c| c.family == f.name).count(),
            })
        })
        .collect();
    let entries: Vec<Value> = cases
        .iter()
        .zip(texts)
        .zip(nodes)
        .zip(tags)
        .map(|(((c, text), &n), tags)| {
            json!({
                "id": c.id,
                "family": c.family,
                "file": c.file(),
                "sha256": sha256(text),
                "bytes": text.len(),
                "tags": tags,
                "points": c.points.len(),
                "nodes_answered": n,
            })
        })
        .collect();
    json!({
        "format": FORMAT,
        "generator": generator,
        "sadr_version": env!("CARGO_PKG_VERSION"),
        "families": families,
        "cases": entries,
        "nodes": nodes.iter().sum::<usize>(),
    })
}
