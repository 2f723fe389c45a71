//! Shared by the integration tests: deterministic point-set cases and the
//! CGAL reference generator (built on demand when CGAL is installed).
#![allow(dead_code)]

pub mod independent;

use rug::Rational;
use sadr::exact::{format_rational, parse_rational};
use sadr::geom::{Point, PointSet};
use sadr::mesh::Triangulation;
use std::path::PathBuf;
use std::process::{Command, Stdio};

pub fn f64_point(x: f64, y: f64) -> Point {
    Point::from_f64(x, y).expect("finite")
}

pub fn q(s: &str) -> Rational {
    parse_rational(s).expect("valid rational")
}

#[allow(unused_imports)] // each test crate uses some of them
pub use sadr::corpus::fixtures::{
    cocircular, decimals, grid_subset, jittered_grid, lines, rationals, uniform,
};

/// The fixture cases: name and points (`sadr::corpus::fixtures`, also the
/// corpus's `cgal-fixtures` family).
pub fn cases() -> Vec<(String, Vec<Point>)> {
    sadr::corpus::fixtures::fixture_cases()
}

/// Whether a triangulation is the unique Delaunay triangulation of its
/// points: no interior edge has its four points on one circle.
pub fn is_generic(t: &Triangulation) -> bool {
    let d = t.dcel();
    for [a, b, c] in t.triangles() {
        for (u, v) in [(a, b), (b, c), (c, a)] {
            let e = d
                .outgoing(u)
                .find(|&e| d.dest(e) == v)
                .expect("edge exists");
            let far = d.origin(sadr::mesh::dcel::prev(d.twin(e)));
            if far != sadr::mesh::dcel::GHOST
                && t.points().incircle(a, b, c, far) == sadr::exact::Sign::Zero
            {
                return false;
            }
        }
    }
    true
}

pub fn point_set(points: &[Point]) -> PointSet {
    PointSet::from_points(points.to_vec()).expect("valid points")
}

pub fn points_json(points: &[Point]) -> serde_json::Value {
    serde_json::Value::Array(
        points
            .iter()
            .map(|p| serde_json::json!([format_rational(&p.x), format_rational(&p.y)]))
            .collect(),
    )
}

/// The CGAL generator binary, built once per target dir; `None` when CGAL
/// or g++ is not installed.
pub fn cgal_dt() -> Option<PathBuf> {
    cgal_tool("dt")
}

/// A CGAL program `tests/cgal/NAME.cpp`, built once per target dir.
pub fn cgal_tool(name: &str) -> Option<PathBuf> {
    if !std::path::Path::new("/usr/include/CGAL/Delaunay_triangulation_2.h").exists() {
        return None;
    }
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("tests/cgal/{name}.cpp"));
    let bin = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("cgal-{name}"));
    let fresh = match (
        std::fs::metadata(&bin).and_then(|m| m.modified()),
        std::fs::metadata(&src).and_then(|m| m.modified()),
    ) {
        (Ok(b), Ok(s)) => b >= s,
        _ => false,
    };
    if !fresh {
        let tmp = bin.with_extension(format!("building{}", std::process::id()));
        let status = Command::new("g++")
            .args(["-O2", "-std=c++17"])
            .arg(&src)
            .arg("-o")
            .arg(&tmp)
            .args(["-lgmp", "-lmpfr"])
            .status()
            .ok()?;
        if !status.success() {
            panic!("building {} failed", src.display());
        }
        std::fs::rename(&tmp, &bin).ok()?;
    }
    Some(bin)
}

/// Parses CGAL's one-root number {"a", "b", "d"} (d rational, unsimplified)
/// into sadr's form a + (b/q)√(pq) with d = p/q.
pub fn cgal_oneroot(v: &serde_json::Value) -> sadr::exact::OneRoot {
    let r = |k: &str| q(v[k].as_str().expect("string"));
    let d = r("d");
    let (p, den) = d.into_numer_denom();
    let b = r("b") / Rational::from(den.clone());
    sadr::exact::OneRoot::new(r("a"), b, p * den)
}

/// Runs CGAL on the points; returns its JSON.
pub fn run_cgal(bin: &PathBuf, points: &[Point]) -> serde_json::Value {
    use std::io::Write;
    let mut input = format!("{}\n", points.len());
    for p in points {
        input.push_str(&format!(
            "{} {}\n",
            format_rational(&p.x),
            format_rational(&p.y)
        ));
    }
    let mut child = Command::new(bin)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("run CGAL generator");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(input.as_bytes())
        .expect("write to CGAL");
    let out = child.wait_with_output().expect("CGAL output");
    assert!(out.status.success(), "CGAL generator failed");
    serde_json::from_slice(&out.stdout).expect("CGAL JSON")
}

/// Whether CGAL must be present (CI sets SADR_REQUIRE_CGAL=1).
pub fn cgal_required() -> bool {
    std::env::var("SADR_REQUIRE_CGAL").is_ok_and(|v| v == "1")
}
