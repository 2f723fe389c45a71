//! Shared by the integration tests: deterministic point-set cases and the
//! CGAL reference generator (built on demand when CGAL is installed).
#![allow(dead_code)]

use rug::Rational;
use sadr::exact::{format_rational, parse_rational};
use sadr::geom::{Point, PointSet};
use sadr::mesh::order::SplitMix64;
use sadr::mesh::Triangulation;
use std::path::PathBuf;
use std::process::{Command, Stdio};

pub fn f64_point(x: f64, y: f64) -> Point {
    Point::from_f64(x, y).expect("finite")
}

pub fn q(s: &str) -> Rational {
    parse_rational(s).expect("valid rational")
}

pub fn uniform(n: usize, seed: u64, scale: f64, offset: f64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    (0..n)
        .map(|_| f64_point(offset + scale * r.next_f64(), offset + scale * r.next_f64()))
        .collect()
}

/// A random subset of the k x k integer grid (many cocircular quadruples).
pub fn grid_subset(k: i64, n: usize, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    let mut cells: Vec<(i64, i64)> = (0..k).flat_map(|x| (0..k).map(move |y| (x, y))).collect();
    for i in (1..cells.len()).rev() {
        let j = (r.next_u64() % (i as u64 + 1)) as usize;
        cells.swap(i, j);
    }
    cells.truncate(n);
    cells
        .into_iter()
        .map(|(x, y)| Point::new(Rational::from(x), Rational::from(y)))
        .collect()
}

/// Random non-dyadic rationals a/b, b <= den.
pub fn rationals(n: usize, seed: u64, den: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    let mut one = || {
        let b = 1 + r.next_u64() % den;
        let a = r.next_u64() % (4 * b + 1);
        Rational::from((a, b))
    };
    (0..n).map(|_| Point::new(one(), one())).collect()
}

/// Three-digit decimals in [0, 10): exact 1/1000 multiples, not f64.
pub fn decimals(n: usize, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    (0..n)
        .map(|_| {
            Point::new(
                Rational::from((r.next_u64() % 10000, 1000u32)),
                Rational::from((r.next_u64() % 10000, 1000u32)),
            )
        })
        .collect()
}

/// The integer grid jittered by small random non-dyadic rationals.
pub fn jittered_grid(k: i64, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    let mut pts = Vec::new();
    for x in 0..k {
        for y in 0..k {
            let jx = Rational::from(((r.next_u64() % 201) as i64 - 100, 337u32));
            let jy = Rational::from(((r.next_u64() % 201) as i64 - 100, 337u32));
            pts.push(Point::new(Rational::from(x) + jx, Rational::from(y) + jy));
        }
    }
    pts
}

/// Rational points on the unit circle ((1-t²)/(1+t²), 2t/(1+t²)), plus its centre.
pub fn cocircular(n: usize) -> Vec<Point> {
    let mut pts = vec![Point::new(Rational::new(), Rational::new())];
    for i in 0..n {
        let t = Rational::from((2 * i as i64 - n as i64, 7u32));
        let d = Rational::from(t.square_ref()) + 1u32;
        let x = (Rational::from(1u32) - Rational::from(t.square_ref())) / &d;
        let y = Rational::from(&t * 2u32) / d;
        pts.push(Point::new(x, y));
    }
    pts
}

/// Points on three lines through rational points.
pub fn lines(n: usize, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    (0..n)
        .map(|i| {
            let t = Rational::from((r.next_u64() % 1000, 97u32));
            match i % 3 {
                0 => Point::new(t.clone(), Rational::from(&t / 3u32) + 1u32),
                1 => Point::new(Rational::from(5u32) - &t, t),
                _ => Point::new(Rational::from((1, 2)), t),
            }
        })
        .collect()
}

/// The fixture cases: name and points.
pub fn cases() -> Vec<(String, Vec<Point>)> {
    let mut c: Vec<(String, Vec<Point>)> = Vec::new();
    for (n, seed) in [(50, 1), (200, 2), (500, 3), (1000, 4)] {
        c.push((
            format!("uniform_f64_{n}_s{seed}"),
            uniform(n, seed, 1.0, 0.0),
        ));
    }
    c.push(("offset_f64_400".into(), uniform(400, 5, 1e-3, 1e6)));
    c.push(("huge_f64_300".into(), uniform(300, 6, 1e300, 0.0)));
    c.push(("tiny_f64_300".into(), uniform(300, 7, 1e-300, 0.0)));
    for (k, n, seed) in [(12, 40, 8), (12, 80, 9), (16, 150, 10), (6, 36, 11)] {
        c.push((format!("grid{k}_{n}_s{seed}"), grid_subset(k, n, seed)));
    }
    c.push(("jittered_grid_15".into(), jittered_grid(15, 12)));
    for (n, seed, den) in [(100, 13, 1000), (300, 14, 50), (800, 15, 100000)] {
        c.push((format!("rationals_{n}_d{den}"), rationals(n, seed, den)));
    }
    c.push(("decimals_300".into(), decimals(300, 16)));
    c.push(("decimals_1000".into(), decimals(1000, 17)));
    c.push(("cocircular_24".into(), cocircular(24)));
    c.push(("lines_120".into(), lines(120, 18)));
    let mut mixed = uniform(150, 19, 4.0, 0.0);
    mixed.extend(rationals(150, 20, 30));
    c.push(("mixed_300".into(), mixed));
    let mut dups = rationals(60, 21, 9);
    dups.extend(dups.clone().into_iter().step_by(7));
    c.push(("duplicates_69".into(), dups));
    c.push((
        "square_4".into(),
        vec![
            f64_point(0.0, 0.0),
            f64_point(1.0, 0.0),
            f64_point(1.0, 1.0),
            f64_point(0.0, 1.0),
        ],
    ));
    c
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
