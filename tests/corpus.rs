//! The reference corpus (`sadr corpus`): the committed `corpus/` is what
//! `generate` writes, it passes its own check and fails it when corrupted,
//! answers agree or are named where they do not, the files follow their
//! schemas, and three implementations that do not use sadr's code are run
//! through `verify`: CGAL (exact), spade (floating point) and a Python
//! script on the standard library alone.

mod common;

use common::{cgal_dt, cgal_required, run_cgal};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn corpus() -> PathBuf {
    root().join("corpus")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sadr-corpus-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn sadr(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sadr"))
        .args(args)
        .output()
        .expect("run sadr")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn read(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).expect("read")).expect("JSON")
}

fn write(p: &Path, v: &Value) {
    std::fs::create_dir_all(p.parent().expect("parent")).expect("dir");
    std::fs::write(p, serde_json::to_string(v).expect("JSON") + "\n").expect("write");
}

/// Every file under `dir`, relative, sorted.
fn files(dir: &Path) -> Vec<PathBuf> {
    fn walk(d: &Path, base: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(d).expect("read dir") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                walk(&p, base, out);
            } else {
                out.push(p.strip_prefix(base).expect("prefix").to_path_buf());
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

fn copy_dir(from: &Path, to: &Path) {
    for f in files(from) {
        let dst = to.join(&f);
        std::fs::create_dir_all(dst.parent().expect("parent")).expect("dir");
        std::fs::copy(from.join(&f), dst).expect("copy");
    }
}

/// The manifest's entries (id, case file path).
fn entries(dir: &Path) -> Vec<(String, PathBuf)> {
    read(&dir.join("manifest.json"))["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .map(|e| {
            (
                e["id"].as_str().expect("id").to_string(),
                dir.join(e["file"].as_str().expect("file")),
            )
        })
        .collect()
}

/// Rewrites a case file and its SHA-256 in the manifest.
fn rewrite_case(dir: &Path, id: &str, edit: impl FnOnce(&mut Value)) {
    let (_, path) = entries(dir).into_iter().find(|e| e.0 == id).expect("case");
    let mut v = read(&path);
    edit(&mut v);
    let text = serde_json::to_string(&v).expect("JSON") + "\n";
    std::fs::write(&path, &text).expect("write");
    let mut m = read(&dir.join("manifest.json"));
    for e in m["cases"].as_array_mut().expect("cases") {
        if e["id"] == id {
            e["sha256"] = json!(sadr::corpus::sha256(&text));
        }
    }
    write(&dir.join("manifest.json"), &m);
}

/// `corpus verify --json` of `answers` against the committed corpus: its
/// output and its rows.
fn verify_json(answers: &Path) -> (Output, Vec<Value>) {
    let o = sadr(&[
        "corpus",
        "verify",
        corpus().to_str().expect("p"),
        answers.to_str().expect("p"),
        "--json",
    ]);
    let rows: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    (o, rows.as_array().expect("rows").clone())
}

/// `corpus verify` of `answers` against the committed corpus, as text.
fn verify_text(answers: &Path) -> Output {
    sadr(&[
        "corpus",
        "verify",
        corpus().to_str().expect("p"),
        answers.to_str().expect("p"),
    ])
}

/// The sum of `key` over the rows of `quantity` (all rows when `None`).
fn total(rows: &[Value], quantity: Option<&str>, key: &str) -> u64 {
    rows.iter()
        .filter(|r| quantity.is_none_or(|q| r["quantity"] == q))
        .map(|r| r[key].as_u64().expect("count"))
        .sum()
}

#[test]
fn the_committed_corpus_is_what_generate_writes() {
    let out = tmp("generate");
    let o = sadr(&[
        "corpus",
        "generate",
        "--out",
        out.to_str().expect("path"),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(files(&out), files(&corpus()), "the same files");
    for f in files(&out) {
        let (a, b) = (
            std::fs::read(out.join(&f)).expect("new"),
            std::fs::read(corpus().join(&f)).expect("committed"),
        );
        assert!(a == b, "{} differs from the committed corpus (regenerate it: sadr corpus generate --out corpus)", f.display());
    }
    let m = read(&corpus().join("manifest.json"));
    assert_eq!(m["format"], "sadr-corpus/1");
    let bytes: u64 = files(&corpus())
        .iter()
        .map(|f| std::fs::metadata(corpus().join(f)).expect("size").len())
        .sum();
    assert!(bytes < 5_000_000, "the small corpus is {bytes} bytes");
    // Every family has cases; every case answers nodes unless it has none.
    let families: Vec<&str> = m["families"]
        .as_array()
        .expect("families")
        .iter()
        .map(|f| f["name"].as_str().expect("name"))
        .collect();
    assert_eq!(families.len(), sadr::corpus::families::FAMILIES.len());
    let _ = std::fs::remove_dir_all(out);
}

#[test]
fn reference_answers_hold_known_values() {
    let case = |id: &str| {
        read(
            &entries(&corpus())
                .into_iter()
                .find(|e| e.0 == id)
                .expect("case")
                .1,
        )
    };
    // The integer grid: every interior node cocircular with its neighbours.
    let g = case("integer-grid/k5");
    assert_eq!(g["delaunay_unique"], false);
    for n in g["nodes"].as_array().expect("nodes") {
        if n["kind"] == "interior" {
            assert_eq!(n["p_on_boundary"], true, "{n}");
            assert_eq!(n["stability_radius"], json!([0.0, 0.0]), "{n}");
        }
    }
    // The wheel: its centre has degree 1000, the triangulation is unique.
    let w = case("stability/wheel-1000");
    assert_eq!(w["delaunay_unique"], true);
    let centre = w["points"].as_array().expect("points").len() - 1;
    let deg = w["triangles"]
        .as_array()
        .expect("triangles")
        .iter()
        .filter(|t| t.as_array().expect("t").contains(&json!(centre)))
        .count();
    assert_eq!(deg, 1000);
    // Scale sweep: ρ at 2^k is exactly 2^k times ρ at 2^0 (the closed
    // forms' A and B scale by 2^2k).
    let base = case("scale-sweep/e0");
    let up = case("scale-sweep/e100");
    for (a, b) in base["nodes"]
        .as_array()
        .expect("n")
        .iter()
        .zip(up["nodes"].as_array().expect("n"))
    {
        let r = |v: &Value| sadr::exact::parse_rational(v.as_str().expect("s")).expect("rational");
        let s = rug::Rational::from(rug::Integer::from(1) << 200u32);
        assert_eq!(
            r(&a["stability_radius_closed_form"]["A"]) * &s,
            r(&b["stability_radius_closed_form"]["A"])
        );
        assert_eq!(
            r(&a["stability_radius_closed_form"]["B"]) * s,
            r(&b["stability_radius_closed_form"]["B"])
        );
    }
    // An input without a triangle is an error case.
    assert!(case("degenerate/all-collinear")["error"].as_str().is_some());
}

/// The tags derived from the answers: a case carries `p-on-boundary`
/// (`empty-interior`, `pinch`, `tangent`) exactly when one of its
/// answered nodes is on its region's boundary (has a region without
/// interior, pinch vertices, tangent joins), and the manifest
/// lists the case file's tags; the integer grid has both, the uniform
/// doubles neither.
#[test]
fn cases_are_tagged_with_what_their_answers_contain() {
    let manifest = read(&corpus().join("manifest.json"));
    let listed: std::collections::HashMap<String, Value> = manifest["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .map(|c| (c["id"].as_str().expect("id").to_string(), c["tags"].clone()))
        .collect();
    let mut tagged = 0;
    for (id, path) in entries(&corpus()) {
        let c = read(&path);
        assert_eq!(listed[&id], c["tags"], "{id}: manifest and case file");
        let tags: Vec<&str> = c["tags"]
            .as_array()
            .expect("tags")
            .iter()
            .map(|t| t.as_str().expect("tag"))
            .collect();
        let nodes = c["nodes"].as_array().cloned().unwrap_or_default();
        let on = nodes.iter().any(|n| n["p_on_boundary"] == true);
        let empty = nodes.iter().any(|n| n["components"] == 0);
        let pinch = nodes.iter().any(|n| n.get("pinch_vertices").is_some());
        let tangent = nodes.iter().any(|n| n.get("tangent_joins").is_some());
        assert_eq!(tags.contains(&"p-on-boundary"), on, "{id}: {tags:?}");
        assert_eq!(tags.contains(&"empty-interior"), empty, "{id}: {tags:?}");
        assert_eq!(tags.contains(&"pinch"), pinch, "{id}: {tags:?}");
        assert_eq!(tags.contains(&"tangent"), tangent, "{id}: {tags:?}");
        tagged += usize::from(on);
    }
    assert!(tagged >= 10, "{tagged} cases with a node on its boundary");
    let tags_of = |id: &str| listed[id].as_array().expect("tags").clone();
    assert!(tags_of("integer-grid/k5").contains(&json!("p-on-boundary")));
    assert!(tags_of("integer-grid/k5").contains(&json!("empty-interior")));
    assert!(!tags_of("uniform-f64/n100-s1").contains(&json!("p-on-boundary")));
}

#[test]
fn the_committed_corpus_passes_its_check_and_a_corrupted_one_fails() {
    let o = sadr(&[
        "corpus",
        "check",
        corpus().to_str().expect("path"),
        "--json",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let rep: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(rep["failures"], json!([]));
    assert!(
        rep["nodes"].as_u64().expect("nodes") > 3000
            && rep["certificates"].as_u64().expect("c") > 10,
        "{rep}"
    );
    assert!(rep["region_vertices"].as_u64().expect("v") > 300, "{rep}");

    let bad = tmp("corrupted");
    copy_dir(&corpus(), &bad);
    let id = "uniform-f64/n100-s1";
    // A changed closed form.
    rewrite_case(&bad, id, |v| {
        v["nodes"][7]["stability_radius_closed_form"]["A"] = json!("1/3")
    });
    let o = sadr(&["corpus", "check", bad.to_str().expect("path")]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("A, B of constraint"), "{}", text(&o));
    // A flipped triangle.
    copy_dir(&corpus(), &bad);
    rewrite_case(&bad, id, |v| {
        let t = v["triangles"][0].clone();
        v["triangles"][0] = json!([t[0], t[2], t[1]]);
    });
    let o = sadr(&["corpus", "check", bad.to_str().expect("path")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("not positively oriented"), "{}", text(&o));
    // A file changed behind the manifest's back.
    copy_dir(&corpus(), &bad);
    let (_, path) = entries(&bad).into_iter().find(|e| e.0 == id).expect("case");
    let t = std::fs::read_to_string(&path)
        .expect("read")
        .replacen("\"interior\"", "\"hull\"", 1);
    std::fs::write(&path, t).expect("write");
    let o = sadr(&["corpus", "check", bad.to_str().expect("path")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("SHA-256"), "{}", text(&o));
    // Not a corpus at all: malformed, exit 2.
    let o = sadr(&[
        "corpus",
        "check",
        root().join("src").to_str().expect("path"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let _ = std::fs::remove_dir_all(bad);
}

#[test]
fn sadr_answers_agree_and_a_wrong_one_is_named() {
    let ans = tmp("answers");
    let o = sadr(&[
        "corpus",
        "answer",
        corpus().to_str().expect("p"),
        "--out",
        ans.to_str().expect("p"),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let (o, rows) = verify_json(&ans);
    assert!(o.status.success(), "{}", text(&o));
    assert!(total(&rows, None, "agree") > 25_000);
    assert_eq!(total(&rows, None, "disagree"), 0);
    // A radius off by one part in 10^12: outside the 40-digit reference,
    // inside a declared tolerance of 10^-9.
    let file = ans.join("kettner/k8.json");
    let mut a = read(&file);
    let k = a["nodes"]
        .as_array()
        .expect("nodes")
        .iter()
        .position(|n| n["stability_radius"][0] != "0")
        .expect("a node with ρ > 0");
    let r = a["nodes"][k]["stability_radius"][0]
        .as_str()
        .expect("s")
        .to_string();
    let v = sadr::exact::parse_rational(&r).expect("r")
        * rug::Rational::from((1_000_000_000_001u64, 1_000_000_000_000u64));
    a["nodes"][k]["stability_radius"] = json!(v.to_f64());
    let node = a["nodes"][k]["node"].clone();
    write(&file, &a);
    let o = verify_text(&ans);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains(&format!("kettner/k8: node {node}: stability_radius")),
        "{}",
        text(&o)
    );
    a["tolerance"] = json!({"relative": 1e-9});
    write(&file, &a);
    let o = verify_text(&ans);
    assert!(o.status.success(), "{}", text(&o));
    // The pinch node answered without its pinch: named, against 1.
    let pinch_file = ans.join("stability/integer-features-s1952.json");
    let mut p = read(&pinch_file);
    assert_eq!(p["nodes"][4]["pinch_vertices"], 1);
    assert_eq!(p["nodes"][0]["pinch_vertices"], 0);
    p["nodes"][4]["pinch_vertices"] = json!(0);
    write(&pinch_file, &p);
    let o = verify_text(&ans);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains("node 4: pinch_vertices 0 against the reference 1"),
        "{}",
        text(&o)
    );
    p["nodes"][4]["pinch_vertices"] = json!(1);
    write(&pinch_file, &p);
    // A wrong kind; then a file that is not JSON (malformed: exit 2).
    a["nodes"][k]["kind"] = json!("hull");
    write(&file, &a);
    let o = verify_text(&ans);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).contains(&format!("node {node}: kind \"hull\"")),
        "{}",
        text(&o)
    );
    std::fs::write(&file, "{ not json").expect("write");
    let o = verify_text(&ans);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let _ = std::fs::remove_dir_all(ans);
}

#[test]
fn case_answer_and_manifest_files_follow_their_schemas() {
    let schema = |name: &str| {
        let s = read(&root().join("schema").join(name));
        jsonschema::validator_for(&s).expect("a valid schema")
    };
    let (case, answer, manifest) = (
        schema("sadr-corpus-1.case.json"),
        schema("sadr-answers-1.json"),
        schema("sadr-corpus-1.manifest.json"),
    );
    let m = read(&corpus().join("manifest.json"));
    let first = manifest.iter_errors(&m).next().map(|e| e.to_string());
    assert!(first.is_none(), "{first:?}");
    for (id, path) in entries(&corpus()) {
        let v = read(&path);
        let first = case.iter_errors(&v).next().map(|e| e.to_string());
        assert!(first.is_none(), "{id}: {first:?}");
        let a = sadr::corpus::answer::answer(&v).expect("answer");
        let first = answer.iter_errors(&a).next().map(|e| e.to_string());
        assert!(first.is_none(), "{id}: answer: {first:?}");
    }
    // The schemas reject what they should.
    assert!(!case.is_valid(&json!({"format": "sadr-corpus/1", "id": "x/y", "family": "x", "tags": ["f64"], "description": "", "points": [[0.5, "1"]]})));
    assert!(!answer.is_valid(&json!({"format": "sadr-answers/2", "case": "x/y"})));
    // The copies written into the corpus are the repository's.
    for (rel, text) in sadr::corpus::SCHEMAS {
        assert_eq!(
            std::fs::read_to_string(corpus().join(rel)).expect("schema"),
            *text
        );
    }
}

/// Writes `implementation`'s triangles (or its error) as answer files.
fn write_triangle_answers(
    dir: &Path,
    implementation: &str,
    mut triangulate: impl FnMut(&Value) -> Option<Vec<[u32; 3]>>,
) {
    for (id, path) in entries(&corpus()) {
        let case = read(&path);
        if case["segments"].is_array() {
            continue;
        }
        let mut a =
            json!({"format": "sadr-answers/1", "case": id, "implementation": implementation});
        match triangulate(&case) {
            Some(t) if !t.is_empty() => a["triangles"] = json!(t),
            _ => a["error"] = json!("no triangulation"),
        }
        write(&dir.join(format!("{id}.json")), &a);
    }
}

fn case_points(case: &Value) -> Vec<sadr::geom::Point> {
    sadr::corpus::verify::parse_points(&case["points"], "case").expect("points")
}

#[test]
fn cgal_triangulations_of_every_case_agree() {
    let Some(bin) = cgal_dt() else {
        assert!(
            !cgal_required(),
            "SADR_REQUIRE_CGAL=1 but CGAL is not installed"
        );
        eprintln!("skipped: CGAL is not installed (make deps-cgal)");
        return;
    };
    let ans = tmp("cgal");
    write_triangle_answers(
        &ans,
        "CGAL Delaunay_triangulation_2 over Gmpq (tests/cgal/dt.cpp)",
        |case| {
            let out = run_cgal(&bin, &case_points(case));
            Some(
                sadr::corpus::verify::parse_triangles(&out["triangles"], "cgal")
                    .expect("triangles"),
            )
        },
    );
    let (o, rows) = verify_json(&ans);
    assert!(o.status.success(), "{}", text(&o));
    assert!(total(&rows, Some("triangles"), "agree") >= 38, "{rows:?}");
    let _ = std::fs::remove_dir_all(ans);
}

#[test]
fn spade_disagrees_only_where_the_input_is_not_made_of_doubles() {
    use spade::{DelaunayTriangulation, Point2, Triangulation};
    let ans = tmp("spade");
    write_triangle_answers(&ans, "spade (f64 coordinates)", |case| {
        let mut t: DelaunayTriangulation<Point2<f64>> = DelaunayTriangulation::new();
        let mut index = std::collections::HashMap::new();
        for (i, p) in case_points(case).iter().enumerate() {
            let [x, y] = p.approx();
            let h = t.insert(Point2::new(x, y)).ok()?;
            index.entry(h.index()).or_insert(i as u32);
        }
        Some(
            t.inner_faces()
                .map(|f| f.vertices().map(|v| index[&v.fix().index()]))
                .collect(),
        )
    });
    let (o, rows) = verify_json(&ans);
    eprintln!("{}", text(&o));
    let row = |family: &str, q: &str| {
        rows.iter()
            .find(|r| r["family"] == family && r["quantity"] == q)
            .cloned()
            .expect("row")
    };
    // Exact on doubles (its predicates are Shewchuk's): every double family agrees.
    for f in [
        "uniform-f64",
        "integer-grid",
        "kettner",
        "pythagorean",
        "scale-sweep",
    ] {
        assert_eq!(
            row(f, "triangles")["disagree"],
            0,
            "{f}: {}",
            row(f, "triangles")
        );
    }
    // On jittered grids whose offsets are below a double's resolution the
    // rounded points are a grid again, and spade's diagonals are not the
    // exact points' Delaunay ones.
    let j = row("jittered-grid", "triangles");
    assert!(j["disagree"].as_u64().expect("n") >= 1, "{j}");
    assert!(
        j["first_disagreement"]
            .as_str()
            .expect("s")
            .contains("k10-e52"),
        "{j}"
    );
    assert_eq!(o.status.code(), Some(1));
    let _ = std::fs::remove_dir_all(ans);
}

#[test]
fn a_python_script_on_the_standard_library_rechecks_the_corpus() {
    let script = root().join("tests/consumers/corpus_check.py");
    let o = Command::new("python3")
        .arg(&script)
        .arg(corpus())
        .output()
        .expect("python3");
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("0 failures"), "{}", text(&o));
    // Every answered node's radius, hull nodes included.
    let nodes = read(&corpus().join("manifest.json"))["nodes"].clone();
    assert!(
        text(&o).contains(&format!("{nodes} node radii re-checked")),
        "{}",
        text(&o)
    );
}

/// A constraint of a case file's free region: α|q|² + β·q + γ (> 0 holds).
struct Curve {
    alpha: rug::Rational,
    beta: [rug::Rational; 2],
    gamma: rug::Rational,
}

impl Curve {
    fn of(c: &Value) -> Curve {
        let r = |v: &Value| sadr::exact::parse_rational(v.as_str().expect("s")).expect("rational");
        Curve {
            alpha: r(&c["alpha"]),
            beta: [r(&c["beta"][0]), r(&c["beta"][1])],
            gamma: r(&c["gamma"]),
        }
    }

    fn holds_at(&self, x: &rug::Rational, y: &rug::Rational) -> bool {
        let q2 = rug::Rational::from(x * x) + rug::Rational::from(y * y);
        let v = rug::Rational::from(&self.alpha * &q2)
            + rug::Rational::from(&self.beta[0] * x)
            + rug::Rational::from(&self.beta[1] * y)
            + &self.gamma;
        v > 0
    }

    /// Centre and squared radius of a circle (α ≠ 0).
    fn circle(&self) -> Option<([rug::Rational; 2], rug::Rational)> {
        if self.alpha == 0 {
            return None;
        }
        let two_a = rug::Rational::from(&self.alpha * 2u32);
        let c = [
            -rug::Rational::from(&self.beta[0] / &two_a),
            -rug::Rational::from(&self.beta[1] / &two_a),
        ];
        let r2 = rug::Rational::from(&c[0] * &c[0]) + rug::Rational::from(&c[1] * &c[1])
            - rug::Rational::from(&self.gamma / &self.alpha);
        Some((c, r2))
    }

    /// Whether two curves (not both lines) touch: two circles with
    /// (d² − r₁² − r₂²)² = 4r₁²r₂² (d the distance of their centres), a
    /// circle and a line with (β·c + γ)² = r²|β|².
    fn tangent_to(&self, o: &Curve) -> bool {
        match (self.circle(), o.circle()) {
            (Some((c1, r1)), Some((c2, r2))) => {
                let dx = rug::Rational::from(&c1[0] - &c2[0]);
                let dy = rug::Rational::from(&c1[1] - &c2[1]);
                let d2 = dx.square() + dy.square();
                let s = d2 - &r1 - &r2;
                s.square() == rug::Rational::from(&r1 * &r2) * 4u32
            }
            (Some((c, r2)), None) | (None, Some((c, r2))) => {
                let l = if self.alpha == 0 { self } else { o };
                let v = rug::Rational::from(&l.beta[0] * &c[0])
                    + rug::Rational::from(&l.beta[1] * &c[1])
                    + &l.gamma;
                let n2 = rug::Rational::from(&l.beta[0] * &l.beta[0])
                    + rug::Rational::from(&l.beta[1] * &l.beta[1]);
                v.square() == r2 * n2
            }
            (None, None) => false,
        }
    }
}

/// The feasible arcs around z: on the circle of radius ε about z, the
/// number of maximal arcs where every constraint holds. Every curve's
/// crossings with that circle are found in floating point and sorted; the
/// sign pattern is constant between consecutive crossings, so one exact
/// test at each gap's middle (a dyadic point near the circle) decides
/// each arc, however thin (the cusps between tangent circles). An
/// ordinary corner of the region has one arc; a pinch, two or more. ε is
/// an eighth of the distance to the nearest other vertex, at most 2⁻¹⁰.
fn feasible_runs(curves: &[Curve], z: [f64; 2], eps: f64) -> usize {
    use std::f64::consts::TAU;
    let mut angles: Vec<f64> = (0..16).map(|k| TAU * k as f64 / 16.0).collect();
    for c in curves {
        let f = |r: &rug::Rational| r.to_f64();
        let (base, half) = match c.circle() {
            Some((m, r2)) => {
                let (dx, dy) = (f(&m[0]) - z[0], f(&m[1]) - z[1]);
                let d = dx.hypot(dy);
                let a = (d * d + eps * eps - f(&r2)) / (2.0 * d);
                (dy.atan2(dx), (a / eps).clamp(-1.0, 1.0).acos())
            }
            None => {
                let (bx, by) = (f(&c.beta[0]), f(&c.beta[1]));
                let n = bx.hypot(by);
                let s = (bx * z[0] + by * z[1] + f(&c.gamma)) / n;
                // The foot of z on the line is at -s·β/|β| from z.
                let foot = if s > 0.0 {
                    (-by).atan2(-bx)
                } else {
                    by.atan2(bx)
                };
                (foot, (s.abs() / eps).clamp(-1.0, 1.0).acos())
            }
        };
        angles.push((base + half).rem_euclid(TAU));
        angles.push((base - half).rem_euclid(TAU));
    }
    angles.sort_by(f64::total_cmp);
    let n = angles.len();
    let ok: Vec<bool> = (0..n)
        .map(|k| {
            let next = if k + 1 < n {
                angles[k + 1]
            } else {
                angles[0] + TAU
            };
            let t = (angles[k] + next) / 2.0;
            let x = rug::Rational::from_f64(z[0] + eps * t.cos()).expect("finite");
            let y = rug::Rational::from_f64(z[1] + eps * t.sin()).expect("finite");
            curves.iter().all(|c| c.holds_at(&x, &y))
        })
        .collect();
    (0..n).filter(|&k| ok[k] && !ok[(k + n - 1) % n]).count()
}

/// `pinch_vertices` and `tangent_joins` re-derived from a case file alone,
/// at every node that carries its whole free region: the tangent joins
/// from the constraints' coefficients (consecutive boundary pieces on two
/// tangent curves, by the circle formulas), the pinches from the sign of
/// every constraint on a small ring around each vertex. The searched
/// cases show each at the nodes their description names.
#[test]
fn pinch_vertices_and_tangent_joins_hold_in_the_files() {
    let (mut pinches, mut joins, mut nodes) = (0, 0, 0);
    for (id, path) in entries(&corpus()) {
        let c = read(&path);
        for n in c["nodes"].as_array().cloned().unwrap_or_default() {
            let Some(fr) = n.get("free_region") else {
                continue;
            };
            if n["components"] == 0 || n["p_on_boundary"] == true {
                continue;
            }
            nodes += 1;
            let curves: Vec<Curve> = fr["constraints"]
                .as_array()
                .expect("constraints")
                .iter()
                .map(Curve::of)
                .collect();
            let b = fr["boundary"].as_array().expect("boundary");
            let tangent = (0..b.len())
                .filter(|&i| {
                    let (p, q) = (&b[i], &b[(i + 1) % b.len()]);
                    let (Some(c1), Some(c2)) = (p["constraint"].as_u64(), q["constraint"].as_u64())
                    else {
                        return false;
                    };
                    c1 != c2 && curves[c1 as usize].tangent_to(&curves[c2 as usize])
                })
                .count() as u64;
            let count = |key: &str| n.get(key).map_or(0, |v| v.as_u64().expect("count"));
            assert_eq!(tangent, count("tangent_joins"), "{id} node {}", n["node"]);
            let zs: Vec<[f64; 2]> = fr["vertices"]
                .as_array()
                .expect("vertices")
                .iter()
                .map(|v| {
                    [
                        v["approx"][0].as_f64().expect("x"),
                        v["approx"][1].as_f64().expect("y"),
                    ]
                })
                .collect();
            let pinched = zs
                .iter()
                .filter(|z| {
                    let near = zs
                        .iter()
                        .map(|w| (w[0] - z[0]).hypot(w[1] - z[1]))
                        .filter(|&d| d > 0.0)
                        .fold(f64::INFINITY, f64::min);
                    feasible_runs(&curves, **z, (near / 8.0).min(2f64.powi(-10))) > 1
                })
                .count() as u64;
            assert_eq!(pinched, count("pinch_vertices"), "{id} node {}", n["node"]);
            pinches += pinched;
            joins += tangent;
        }
    }
    assert!(nodes > 100, "{nodes} nodes with their regions");
    assert!(
        pinches >= 1 && joins >= 2,
        "{pinches} pinches, {joins} tangent joins"
    );
    let named = |id: &str, feature: &str| {
        let e = entries(&corpus());
        let c = read(&e.iter().find(|e| e.0 == id).expect("case").1);
        let d = c["description"].as_str().expect("description").to_string();
        assert!(d.contains(feature), "{id}: {d}");
        c
    };
    let p = named(
        "stability/integer-features-s1952",
        "pinch-vertex at node(s) [4]",
    );
    assert_eq!(p["nodes"][4]["pinch_vertices"], 1);
    assert_eq!(p["nodes"][4]["components"], 2);
    let t = named(
        "stability/integer-features-s114",
        "tangent-constraints at node(s) [10]",
    );
    assert_eq!(t["nodes"][10]["kind"], "interior");
    assert_eq!(t["nodes"][10]["tangent_joins"], 2);
}

/// `generate --detail all`: every node carries its whole free region, and
/// every node off the hull and off its own boundary its CG and LEC
/// relocations with certificates, which `corpus check` re-checks.
#[test]
fn detail_all_gives_every_region_and_every_relocation() {
    let dir = tmp("detail-all");
    let out = dir.join("c");
    let o = sadr(&[
        "corpus",
        "generate",
        "--families",
        "uniform-f64",
        "--detail",
        "all",
        "--out",
        out.to_str().expect("p"),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let manifest = read(&out.join("manifest.json"));
    assert!(manifest["generator"]
        .as_str()
        .expect("generator")
        .contains("--detail all"));
    let (mut nodes, mut moved) = (0, 0);
    for (id, path) in entries(&out) {
        let c = read(&path);
        let ns = c["nodes"].as_array().expect("nodes");
        assert!(ns.iter().all(|n| n.get("free_region").is_some()), "{id}");
        let movable = ns
            .iter()
            .filter(|n| n["kind"] != "hull" && n["p_on_boundary"] == false)
            .count();
        let r = c["relocations"].as_array().expect("relocations");
        assert_eq!(r.len(), 2 * movable, "{id}");
        // A certificate wherever there is a target (a CG centroid outside
        // R has none).
        for m in r {
            let has_target = !m["target"].is_null();
            assert_eq!(m.get("certificate").is_some(), has_target, "{id}: {m}");
            assert_eq!(m["inside"], has_target, "{id}: {m}");
        }
        nodes += ns.len();
        moved += movable;
    }
    assert_eq!(nodes, 410);
    assert!(moved > 300, "{moved}");
    let o = sadr(&["corpus", "check", out.to_str().expect("p"), "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let _ = std::fs::remove_dir_all(dir);
}
