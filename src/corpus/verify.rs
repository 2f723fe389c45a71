//! Another implementation's answers against a corpus (`sadr corpus verify`).
//!
//! What "agree" means, per quantity (`docs/corpus.md`):
//! - `triangles` (unconstrained): the answer is *a* Delaunay triangulation
//!   of the points, decided exactly by [`check_delaunay`] — any of them
//!   where the triangulation is not unique; constrained: the same set of
//!   canonical triangles;
//! - `error`: the answer rejects the input exactly when the reference does;
//! - `kind`, `components`, `p_on_boundary`, `bounded`, `region_vertices`,
//!   `pinch_vertices`, `tangent_joins`: equal (the last two are absent
//!   from a reference node when 0);
//! - `stability_radius`, `area`: the answer (a number, a [lo, hi] pair or
//!   an exact string) widened by the answer file's tolerance meets the
//!   reference's tight decimal interval, compared exactly as rationals;
//! - `stability_radius_closed_form`: the same {A, B} (|√A − √B| is
//!   symmetric in them), as exact rationals.

use super::{ANSWER_FORMAT, FORMAT};
use crate::exact::{format_rational, parse_rational, Sign};
use crate::geom::{Point, PointSet};
use rayon::prelude::*;
use rug::Rational;
use serde_json::Value;
use std::collections::{BTreeMap, HashMap};

/// A malformed file (exit 2), apart from a disagreement (exit 1).
#[derive(Debug)]
pub struct Malformed(pub String);

/// The quantities compared, in the table's order.
pub const QUANTITIES: &[&str] = &[
    "error",
    "triangles",
    "kind",
    "components",
    "p_on_boundary",
    "bounded",
    "region_vertices",
    "pinch_vertices",
    "tangent_joins",
    "stability_radius",
    "stability_radius_closed_form",
    "area",
];

/// Counts of one family and quantity.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    pub agree: usize,
    pub disagree: usize,
    pub not_answered: usize,
    /// The first disagreement: case, where, reference, answer.
    pub first: Option<String>,
}

/// The table: (family, quantity) → tally.
pub type Table = BTreeMap<(String, &'static str), Tally>;

/// Reads a JSON file; a read or parse failure is malformed input.
pub fn read_json(path: &std::path::Path) -> Result<Value, Malformed> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Malformed(format!("{}: {e}", path.display())))?;
    serde_json::from_str(&text).map_err(|e| Malformed(format!("{}: not JSON: {e}", path.display())))
}

/// The points of a case or certificate file: [["x", "y"], ...] exact.
pub fn parse_points(v: &Value, what: &str) -> Result<Vec<Point>, Malformed> {
    let arr = v
        .as_array()
        .ok_or_else(|| Malformed(format!("{what}: \"points\" is not an array")))?;
    arr.iter()
        .enumerate()
        .map(|(i, p)| match p.as_array().map(|a| a.as_slice()) {
            Some([x, y]) => {
                let r = |c: &Value| {
                    c.as_str()
                        .and_then(|s| parse_rational(s).ok())
                        .ok_or_else(|| {
                            Malformed(format!("{what}: point {i} is not a pair of exact strings"))
                        })
                };
                Ok(Point::new(r(x)?, r(y)?))
            }
            _ => Err(Malformed(format!("{what}: point {i} is not a pair"))),
        })
        .collect()
}

/// Triangles [[a, b, c], ...] of indices.
pub fn parse_triangles(v: &Value, what: &str) -> Result<Vec<[u32; 3]>, Malformed> {
    let bad = || {
        Malformed(format!(
            "{what}: \"triangles\" is not a list of index triples"
        ))
    };
    v.as_array()
        .ok_or_else(bad)?
        .iter()
        .map(|t| {
            let a = t.as_array().filter(|a| a.len() == 3).ok_or_else(bad)?;
            let mut out = [0u32; 3];
            for (k, x) in a.iter().enumerate() {
                out[k] = x
                    .as_u64()
                    .and_then(|x| u32::try_from(x).ok())
                    .ok_or_else(bad)?;
            }
            Ok(out)
        })
        .collect()
}

/// Why triangles are not a Delaunay triangulation of their points
/// ([`check_delaunay`]); `Display` is the line `corpus verify` and
/// `corpus check` print.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NotDelaunay {
    /// A point is not finite in f64 (the points are no point set).
    Points(crate::geom::PointError),
    /// Triangle `index` names a point beyond the list.
    IndexOutOfRange {
        /// The triangle's index.
        index: usize,
        /// Its vertices, as given.
        triangle: [u32; 3],
    },
    /// Triangle `index` is clockwise or flat (exact orientation).
    NotPositive {
        /// The triangle's index.
        index: usize,
        /// Its vertices, as given.
        triangle: [u32; 3],
    },
    /// The directed edge a → b belongs to two triangles.
    EdgeTwice {
        /// The edge's origin.
        a: u32,
        /// Its destination.
        b: u32,
    },
    /// Point `point` lies right of the boundary edge a → b.
    OutsideHull {
        /// The boundary edge's origin.
        a: u32,
        /// Its destination.
        b: u32,
        /// The point right of it.
        point: u32,
    },
    /// No boundary edge leaves `vertex`, which one ends at.
    OpenBoundary {
        /// The vertex.
        vertex: u32,
    },
    /// The boundary edges make more than one cycle.
    SeveralBoundaries,
    /// There are no triangles.
    NoTriangles,
    /// Point `point` is no triangle's vertex.
    NotAVertex {
        /// The point's index.
        point: u32,
    },
    /// The edge a–b is not locally Delaunay: `w` is inside the circle
    /// through a, b and `z`.
    NotLocallyDelaunay {
        /// One end of the edge.
        a: u32,
        /// Its other end.
        b: u32,
        /// The apex of the triangle on the edge's left.
        z: u32,
        /// The apex on its right, inside the circle through a, b, z.
        w: u32,
    },
}

impl std::fmt::Display for NotDelaunay {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NotDelaunay::Points(e) => e.fmt(f),
            NotDelaunay::IndexOutOfRange { index, triangle } => {
                write!(f, "triangle {index} {triangle:?}: index out of range")
            }
            NotDelaunay::NotPositive { index, triangle } => {
                write!(
                    f,
                    "triangle {index} {triangle:?} is not positively oriented"
                )
            }
            NotDelaunay::EdgeTwice { a, b } => {
                write!(f, "edge {a}→{b} belongs to two triangles on one side")
            }
            NotDelaunay::OutsideHull { a, b, point } => write!(
                f,
                "boundary edge {a}→{b} has point {point} on its right: not the convex hull"
            ),
            NotDelaunay::OpenBoundary { vertex } => write!(f, "the boundary stops at {vertex}"),
            NotDelaunay::SeveralBoundaries => write!(f, "the boundary is not one cycle"),
            NotDelaunay::NoTriangles => write!(f, "no triangle"),
            NotDelaunay::NotAVertex { point } => write!(f, "point {point} is not a vertex"),
            NotDelaunay::NotLocallyDelaunay { a, b, z, w } => write!(
                f,
                "edge {a}–{b} is not locally Delaunay ({w} inside the circle of {a}, {b}, {z})"
            ),
        }
    }
}

impl std::error::Error for NotDelaunay {}

/// Whether `tris` is a Delaunay triangulation of `points`, decided
/// exactly: after mapping each index to the first point equal to it,
/// (1) every triangle is positively oriented; (2) no directed edge
/// repeats; (3) every edge without its reverse (the boundary) has every
/// point on or left of it, and (4) those edges form one closed cycle: a
/// convex polygon run once counter-clockwise, so with (1) every point of
/// the hull is covered exactly once; (5) every distinct point is a vertex;
/// (6) every interior edge is locally Delaunay (the opposite vertex not
/// inside the circumcircle).
pub fn check_delaunay(points: &[Point], tris: &[[u32; 3]]) -> Result<(), NotDelaunay> {
    let n = points.len();
    let set = PointSet::from_points(points.to_vec()).map_err(NotDelaunay::Points)?;
    // First index of each distinct point.
    let mut first: HashMap<(Rational, Rational), u32> = HashMap::new();
    let rep: Vec<u32> = points
        .iter()
        .enumerate()
        .map(|(i, p)| *first.entry((p.x.clone(), p.y.clone())).or_insert(i as u32))
        .collect();
    let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
    for (k, t) in tris.iter().enumerate() {
        if t.iter().any(|&v| v as usize >= n) {
            return Err(NotDelaunay::IndexOutOfRange {
                index: k,
                triangle: *t,
            });
        }
        let [a, b, c] = t.map(|v| rep[v as usize]);
        if set.orient(a, b, c) != Sign::Positive {
            return Err(NotDelaunay::NotPositive {
                index: k,
                triangle: *t,
            });
        }
        for (x, y, z) in [(a, b, c), (b, c, a), (c, a, b)] {
            if edges.insert((x, y), z).is_some() {
                return Err(NotDelaunay::EdgeTwice { a: x, b: y });
            }
        }
    }
    let boundary: HashMap<u32, u32> = edges
        .keys()
        .filter(|&&(x, y)| !edges.contains_key(&(y, x)))
        .map(|&(x, y)| (x, y))
        .collect();
    let distinct: Vec<u32> = {
        let mut d: Vec<u32> = rep.clone();
        d.sort_unstable();
        d.dedup();
        d
    };
    // In sorted order, so that the fault reported is the same on every run.
    let mut boundary_edges: Vec<(u32, u32)> = boundary.iter().map(|(&x, &y)| (x, y)).collect();
    boundary_edges.sort_unstable();
    for &(x, y) in &boundary_edges {
        if let Some(&p) = distinct
            .iter()
            .find(|&&p| set.orient(x, y, p) == Sign::Negative)
        {
            return Err(NotDelaunay::OutsideHull {
                a: x,
                b: y,
                point: p,
            });
        }
    }
    if let Some((&start, _)) = boundary.iter().min() {
        let (mut v, mut steps) = (start, 0usize);
        loop {
            v = *boundary
                .get(&v)
                .ok_or(NotDelaunay::OpenBoundary { vertex: v })?;
            steps += 1;
            if v == start || steps > boundary.len() {
                break;
            }
        }
        if steps != boundary.len() {
            return Err(NotDelaunay::SeveralBoundaries);
        }
    } else {
        return Err(NotDelaunay::NoTriangles);
    }
    let used: std::collections::HashSet<u32> = edges.keys().map(|e| e.0).collect();
    if let Some(p) = distinct.iter().find(|p| !used.contains(p)) {
        return Err(NotDelaunay::NotAVertex { point: *p });
    }
    let mut interior: Vec<((u32, u32), u32)> = edges.iter().map(|(&e, &z)| (e, z)).collect();
    interior.sort_unstable();
    for &((x, y), z) in &interior {
        if x < y {
            if let Some(&w) = edges.get(&(y, x)) {
                if set.incircle(x, y, z, w) == Sign::Positive {
                    return Err(NotDelaunay::NotLocallyDelaunay { a: x, b: y, z, w });
                }
            }
        }
    }
    Ok(())
}

/// An answer's value as an interval of rationals: a number, a [lo, hi]
/// pair of numbers or strings, or one exact string.
fn answer_interval(v: &Value) -> Option<[Rational; 2]> {
    let one = |x: &Value| -> Option<Rational> {
        match x {
            Value::String(s) => parse_rational(s).ok(),
            Value::Number(n) => parse_rational(&n.to_string()).ok(),
            _ => None,
        }
    };
    match v {
        Value::Array(a) if a.len() == 2 => Some([one(&a[0])?, one(&a[1])?]),
        Value::Array(_) => None,
        x => {
            let r = one(x)?;
            Some([r.clone(), r])
        }
    }
}

/// The tolerance an answer file declares: (relative, absolute).
fn tolerance(answer: &Value) -> Result<(Rational, Rational), Malformed> {
    let get = |k: &str| -> Result<Rational, Malformed> {
        match &answer["tolerance"][k] {
            Value::Null => Ok(Rational::new()),
            x => answer_interval(x)
                .map(|[a, _]| a.abs())
                .ok_or_else(|| Malformed(format!("tolerance.{k} is not a number"))),
        }
    };
    Ok((get("relative")?, get("absolute")?))
}

/// Whether the answer interval, widened, meets the reference's.
fn meets(reference: &[Rational; 2], answer: &[Rational; 2], tol: &(Rational, Rational)) -> bool {
    let scale = Rational::from(reference[1].abs_ref());
    let w = Rational::from(&tol.0 * &scale) + &tol.1;
    let lo = Rational::from(&answer[0] - &w);
    let hi = Rational::from(&answer[1] + &w);
    lo <= reference[1] && reference[0] <= hi
}

fn show(v: &Value) -> String {
    let s = v.to_string();
    if s.len() > 120 {
        format!("{}…", &s[..120])
    } else {
        s
    }
}

struct Cmp<'t> {
    table: &'t mut Table,
    family: String,
    case: String,
}

impl Cmp<'_> {
    fn record(&mut self, q: &'static str, outcome: Option<Result<(), String>>) {
        let t = self.table.entry((self.family.clone(), q)).or_default();
        match outcome {
            None => t.not_answered += 1,
            Some(Ok(())) => t.agree += 1,
            Some(Err(why)) => {
                t.disagree += 1;
                if t.first.is_none() {
                    t.first = Some(format!("{}: {why}", self.case));
                }
            }
        }
    }
}

/// Compares one answer file (or none) with one case file, into `table`.
pub fn compare(case: &Value, answer: Option<&Value>, table: &mut Table) -> Result<(), Malformed> {
    let id = case["id"].as_str().unwrap_or("?").to_string();
    if case["format"] != FORMAT {
        return Err(Malformed(format!(
            "{id}: the case's format is not {FORMAT}"
        )));
    }
    let mut cmp = Cmp {
        table,
        family: case["family"].as_str().unwrap_or("?").to_string(),
        case: id.clone(),
    };
    let Some(ans) = answer else {
        for &q in QUANTITIES {
            cmp.record(q, None);
        }
        return Ok(());
    };
    if ans["format"] != ANSWER_FORMAT {
        return Err(Malformed(format!(
            "{id}: the answer's format is not {ANSWER_FORMAT}"
        )));
    }
    if ans["case"] != case["id"] {
        return Err(Malformed(format!(
            "{id}: the answer is for case {}",
            ans["case"]
        )));
    }
    let tol = tolerance(ans)?;
    let ref_error = !case["error"].is_null();
    let ans_error = !ans["error"].is_null();
    let answered_any = ans_error || !ans["triangles"].is_null() || !ans["nodes"].is_null();
    cmp.record(
        "error",
        answered_any.then(|| match (ref_error, ans_error) {
            (true, false) => Err(format!(
                "the input has no triangulation ({}); the answer gives one",
                case["error"]
            )),
            (false, true) => Err(format!("the answer rejects the input: {}", ans["error"])),
            _ => Ok(()),
        }),
    );
    let triangles = match (&ans["triangles"], ref_error) {
        (Value::Null, _) | (_, true) => None,
        (t, false) => {
            let tris = parse_triangles(t, &id)?;
            Some(if case["segments"].is_array() {
                let mut mine: Vec<[u32; 3]> = tris
                    .into_iter()
                    .map(crate::mesh::delaunay::rotate_min_first)
                    .collect();
                mine.sort_unstable();
                let reference = parse_triangles(&case["triangles"], &id)?;
                if mine == reference {
                    Ok(())
                } else {
                    Err(format!(
                        "{} triangles, the reference {}; not the same set",
                        mine.len(),
                        reference.len()
                    ))
                }
            } else {
                let points = parse_points(&case["points"], &id)?;
                check_delaunay(&points, &tris).map_err(|e| e.to_string())
            })
        }
    };
    cmp.record("triangles", triangles);
    let by_node: HashMap<u64, &Value> = ans["nodes"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|n| Some((n["node"].as_u64()?, n)))
                .collect()
        })
        .unwrap_or_default();
    let empty = Vec::new();
    for r in case["nodes"].as_array().unwrap_or(&empty) {
        let a = r["node"].as_u64().and_then(|v| by_node.get(&v).copied());
        let at = format!("node {}", r["node"]);
        for q in [
            "kind",
            "components",
            "p_on_boundary",
            "bounded",
            "region_vertices",
            "pinch_vertices",
            "tangent_joins",
        ] {
            let reference = match (q, &r[q]) {
                ("pinch_vertices" | "tangent_joins", Value::Null) => Value::from(0),
                (_, v) => v.clone(),
            };
            let out = a.and_then(|a| match &a[q] {
                Value::Null => None,
                x if *x == reference => Some(Ok(())),
                x => Some(Err(format!(
                    "{at}: {q} {} against the reference {}",
                    show(x),
                    show(&reference)
                ))),
            });
            cmp.record(q, out);
        }
        for (q, dec) in [
            ("stability_radius", "stability_radius_decimal"),
            ("area", "area_decimal"),
        ] {
            let out = a.and_then(|a| match (&a[q], answer_interval(&r[dec])) {
                (Value::Null, _) => None,
                (x, Some(reference)) => Some(match answer_interval(x) {
                    Some(v) if meets(&reference, &v, &tol) => Ok(()),
                    Some(_) => Err(format!(
                        "{at}: {q} {} outside the reference {}",
                        show(x),
                        show(&r[dec])
                    )),
                    None => Err(format!(
                        "{at}: {q} {} is not a number, pair or exact string",
                        show(x)
                    )),
                }),
                (x, None) => Some(Err(format!(
                    "{at}: {q} {} where the reference has none (unbounded)",
                    show(x)
                ))),
            });
            cmp.record(q, out);
        }
        let out = a.and_then(|a| {
            let f = &a["stability_radius_closed_form"];
            if f.is_null() {
                return None;
            }
            let g = &r["stability_radius_closed_form"];
            let pair = |v: &Value| -> Option<[Rational; 2]> {
                let mut p = [
                    parse_rational(v["A"].as_str()?).ok()?,
                    parse_rational(v["B"].as_str()?).ok()?,
                ];
                p.sort();
                Some(p)
            };
            Some(match (pair(f), pair(g)) {
                (Some(x), Some(y)) if x == y => Ok(()),
                (Some(x), Some(y)) => Err(format!(
                    "{at}: {{A, B}} = {{{}, {}}} against the reference {{{}, {}}}",
                    format_rational(&x[0]),
                    format_rational(&x[1]),
                    format_rational(&y[0]),
                    format_rational(&y[1])
                )),
                _ => Err(format!("{at}: the closed form needs exact strings A and B")),
            })
        });
        cmp.record("stability_radius_closed_form", out);
    }
    Ok(())
}

/// Verifies every case of the corpus in `dir` against the answer files in
/// `answers` (`<answers>/<id>.json`; a missing file answers nothing).
pub fn verify(dir: &std::path::Path, answers: &std::path::Path) -> Result<Table, Malformed> {
    let manifest = read_json(&dir.join("manifest.json"))?;
    if manifest["format"] != FORMAT {
        return Err(Malformed(format!(
            "{}: the manifest's format is not {FORMAT}",
            dir.display()
        )));
    }
    let entries = manifest["cases"]
        .as_array()
        .ok_or_else(|| Malformed("the manifest has no \"cases\" list".into()))?;
    // Cases in parallel, each into its own table; merged in the manifest's
    // order, so the first disagreement and the first malformed file are
    // the same whatever the number of threads.
    let tables: Vec<Result<Table, Malformed>> = entries
        .par_iter()
        .map(|e| {
            let file = e["file"]
                .as_str()
                .ok_or_else(|| Malformed("a manifest entry has no \"file\"".into()))?;
            let id = e["id"].as_str().unwrap_or("?");
            let case = read_json(&dir.join(file))?;
            let path = answers.join(format!("{id}.json"));
            let answer = if path.exists() {
                Some(read_json(&path)?)
            } else {
                None
            };
            let mut table = Table::new();
            compare(&case, answer.as_ref(), &mut table)?;
            Ok(table)
        })
        .collect();
    let mut table = Table::new();
    for t in tables {
        for (key, tally) in t? {
            let into = table.entry(key).or_default();
            into.agree += tally.agree;
            into.disagree += tally.disagree;
            into.not_answered += tally.not_answered;
            if into.first.is_none() {
                into.first = tally.first;
            }
        }
    }
    Ok(table)
}

/// Whether every answered quantity agrees.
pub fn all_agree(table: &Table) -> bool {
    table.values().all(|t| t.disagree == 0)
}

/// The table as text: one row per family and quantity that has cases.
pub fn table_text(table: &Table) -> String {
    let mut s = String::from("family               quantity                       agree  disagree  not answered  first disagreement\n");
    for ((family, q), t) in table {
        s.push_str(&format!(
            "{family:<20} {q:<30} {:>5} {:>9} {:>13}  {}\n",
            t.agree,
            t.disagree,
            t.not_answered,
            t.first.as_deref().unwrap_or("")
        ));
    }
    s
}

/// The table as JSON rows.
pub fn table_json(table: &Table) -> Value {
    Value::Array(
        table
            .iter()
            .map(|((family, q), t)| {
                serde_json::json!({"family": family, "quantity": q, "agree": t.agree, "disagree": t.disagree,
                    "not_answered": t.not_answered, "first_disagreement": t.first})
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(xy: &[(i32, i32)]) -> Vec<Point> {
        xy.iter()
            .map(|&(x, y)| Point::new(Rational::from(x), Rational::from(y)))
            .collect()
    }

    /// Each kind of fault is named, with the triangle, edge or point at fault.
    #[test]
    fn the_checker_names_what_is_not_delaunay() {
        let square = points(&[(0, 0), (1, 0), (1, 1), (0, 1)]);
        assert_eq!(check_delaunay(&square, &[[0, 1, 2], [0, 2, 3]]), Ok(()));
        assert_eq!(
            check_delaunay(&square, &[[0, 2, 1], [0, 2, 3]]),
            Err(NotDelaunay::NotPositive {
                index: 0,
                triangle: [0, 2, 1]
            })
        );
        assert_eq!(
            check_delaunay(&square, &[[0, 1, 7]]),
            Err(NotDelaunay::IndexOutOfRange {
                index: 0,
                triangle: [0, 1, 7]
            })
        );
        assert_eq!(
            check_delaunay(&square, &[[0, 1, 2]]),
            Err(NotDelaunay::OutsideHull {
                a: 2,
                b: 0,
                point: 3
            })
        );
        assert_eq!(check_delaunay(&square, &[]), Err(NotDelaunay::NoTriangles));
        let with_centre = points(&[(0, 0), (2, 0), (2, 2), (0, 2), (1, 1)]);
        assert_eq!(
            check_delaunay(&with_centre, &[[0, 1, 2], [0, 2, 3]]),
            Err(NotDelaunay::NotAVertex { point: 4 })
        );
        // A kite split along its long diagonal: (2, 1) is inside the
        // circle through (0, 0), (2, −1), (4, 0).
        let kite = points(&[(0, 0), (2, -1), (4, 0), (2, 1)]);
        let e = check_delaunay(&kite, &[[0, 1, 2], [0, 2, 3]]).unwrap_err();
        assert!(
            matches!(e, NotDelaunay::NotLocallyDelaunay { a: 0, b: 2, .. }),
            "{e:?}"
        );
        assert_eq!(
            e.to_string(),
            "edge 0–2 is not locally Delaunay (1 inside the circle of 0, 2, 3)"
        );
    }
}
