//! sadr's Delaunay triangulations and circumcircles against CGAL's, exactly.
//!
//! `tests/fixtures/cgal/dt/*.json` were written by `tests/cgal/dt.cpp`
//! (CGAL 5.5, rational kernel) on the cases of `common::cases()`; they are
//! committed so this test needs no CGAL. `make fixtures` regenerates them.
//! The live test builds the generator and compares on fresh random inputs
//! whenever CGAL is installed (CI installs it and sets SADR_REQUIRE_CGAL=1).

mod common;

use common::*;
use sadr::exact::parse_rational;
use sadr::geom::construct::circumcircle;
use sadr::geom::Point;
use sadr::mesh::delaunay::rotate_min_first;
use sadr::mesh::Triangulation;
use serde_json::Value;
use std::path::PathBuf;

fn fixture_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/cgal/dt")
}

fn rat(v: &Value) -> rug::Rational {
    parse_rational(v.as_str().expect("string")).expect("rational")
}

fn triangles(v: &Value) -> Vec<[u32; 3]> {
    let mut t: Vec<[u32; 3]> = v
        .as_array()
        .expect("triangles")
        .iter()
        .map(|t| {
            let a = t.as_array().expect("triple");
            rotate_min_first([0, 1, 2].map(|k| a[k].as_u64().expect("index") as u32))
        })
        .collect();
    t.sort_unstable();
    t
}

/// Compares sadr with a CGAL output on the same points; returns the kind.
fn compare(name: &str, points: &[Point], cgal: &Value) -> &'static str {
    let t = Triangulation::new(point_set(points)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let ours = t.canonical_triangles();
    let theirs = triangles(&cgal["triangles"]);
    let generic = is_generic(&t);
    if generic {
        assert_eq!(ours, theirs, "{name}: triangles differ from CGAL's");
    } else {
        // Cocircular points: several Delaunay triangulations exist. CGAL's
        // must be one (checked exactly) with the same number of triangles.
        assert_eq!(ours.len(), theirs.len(), "{name}: triangle count differs");
        let theirs_t = Triangulation::from_triangles(point_set(points), &theirs)
            .unwrap_or_else(|e| panic!("{name}: CGAL's mesh: {e}"));
        theirs_t
            .check_delaunay()
            .unwrap_or_else(|e| panic!("{name}: CGAL's mesh is not Delaunay for sadr: {e}"));
        assert_eq!(
            t.hull().len(),
            theirs_t.hull().len(),
            "{name}: hull differs"
        );
    }
    t.check_delaunay().unwrap_or_else(|e| panic!("{name}: {e}"));
    let circles = cgal["circumcircles"].as_array().expect("circumcircles");
    assert_eq!(circles.len(), theirs.len());
    for c in circles {
        let tri: Vec<usize> = c["triangle"]
            .as_array()
            .expect("triangle")
            .iter()
            .map(|v| v.as_u64().expect("index") as usize)
            .collect();
        let (centre, r2) = circumcircle(&points[tri[0]], &points[tri[1]], &points[tri[2]])
            .expect("non-degenerate");
        assert_eq!(
            centre.x,
            rat(&c["center"][0]),
            "{name}: circumcentre x of {tri:?}"
        );
        assert_eq!(
            centre.y,
            rat(&c["center"][1]),
            "{name}: circumcentre y of {tri:?}"
        );
        assert_eq!(
            r2,
            rat(&c["squared_radius"]),
            "{name}: squared radius of {tri:?}"
        );
    }
    if generic {
        "generic"
    } else {
        "degenerate"
    }
}

fn regenerate() {
    let bin = cgal_dt().expect("regenerating fixtures needs CGAL (make deps-cgal)");
    std::fs::create_dir_all(fixture_dir()).expect("fixture dir");
    for (name, points) in cases() {
        let mut out = run_cgal(&bin, &points);
        let kind = compare(&name, &points, &out);
        let obj = out.as_object_mut().expect("object");
        obj.insert("name".into(), Value::String(name.clone()));
        obj.insert("kind".into(), Value::String(kind.into()));
        obj.insert("points".into(), points_json(&points));
        let text = serde_json::to_string(&out).expect("json");
        std::fs::write(fixture_dir().join(format!("{name}.json")), text + "\n")
            .expect("write fixture");
        eprintln!("wrote fixture {name} ({kind})");
    }
}

#[test]
fn fixtures_agree_exactly_with_cgal() {
    if std::env::var("SADR_REGENERATE_FIXTURES").is_ok_and(|v| v == "1") {
        regenerate();
    }
    let mut kinds = std::collections::BTreeMap::new();
    let cases = cases();
    assert!(cases.len() >= 20);
    for (name, points) in &cases {
        let path = fixture_dir().join(format!("{name}.json"));
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|_| panic!("missing fixture {} (make fixtures)", path.display()));
        let fx: Value = serde_json::from_str(&text).expect("fixture JSON");
        // The committed input must be the case as generated today.
        let stored: Vec<Point> = fx["points"]
            .as_array()
            .expect("points")
            .iter()
            .map(|p| Point::new(rat(&p[0]), rat(&p[1])))
            .collect();
        assert_eq!(
            &stored, points,
            "{name}: fixture input differs from the generator"
        );
        // It is a case of the committed corpus, and CGAL's triangles are a
        // correct answer to it (the corpus's exact Delaunay checker).
        let case_path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("corpus/cases/cgal-fixtures")
            .join(format!("{}.json", name.replace('_', "-")));
        let case: Value = serde_json::from_str(
            &std::fs::read_to_string(&case_path)
                .unwrap_or_else(|_| panic!("{name}: no corpus case {}", case_path.display())),
        )
        .expect("case JSON");
        let in_corpus = sadr::corpus::verify::parse_points(&case["points"], name).expect("points");
        assert_eq!(
            &in_corpus, points,
            "{name}: the corpus case has other points"
        );
        sadr::corpus::verify::check_delaunay(points, &triangles(&fx["triangles"]))
            .unwrap_or_else(|e| panic!("{name}: CGAL's triangles fail the corpus checker: {e}"));
        let kind = compare(name, points, &fx);
        assert_eq!(fx["kind"].as_str(), Some(kind), "{name}: kind");
        *kinds.entry(kind).or_insert(0) += 1;
    }
    assert!(
        kinds.get("generic").copied().unwrap_or(0) >= 12,
        "{kinds:?}"
    );
    assert!(
        kinds.get("degenerate").copied().unwrap_or(0) >= 3,
        "{kinds:?}"
    );
}

#[test]
fn live_differential_against_cgal() {
    let Some(bin) = cgal_dt() else {
        assert!(
            !cgal_required(),
            "SADR_REQUIRE_CGAL=1 but CGAL (libcgal-dev) is not installed"
        );
        eprintln!("CGAL not installed: live differential test skipped");
        return;
    };
    let seed = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos() as u64)
        .unwrap_or(1);
    eprintln!("live CGAL differential run, seed {seed}");
    let fresh = [
        ("uniform", uniform(3000, seed, 1.0, 0.0)),
        ("rationals", rationals(500, seed ^ 1, 1000)),
        ("grid", grid_subset(20, 250, seed ^ 2)),
        ("decimals", decimals(800, seed ^ 3)),
        ("offset", uniform(500, seed ^ 4, 1e-6, 1e8)),
    ];
    for (name, points) in fresh {
        let cgal = run_cgal(&bin, &points);
        compare(&format!("{name} (seed {seed})"), &points, &cgal);
    }
}
