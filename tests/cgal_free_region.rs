//! Free-region vertices against CGAL's Boolean operations on circle
//! polygons (`tests/cgal/free_region.cpp`: Gps_circle_segment_traits_2,
//! constraints derived from CGAL's own triangulation), compared exactly:
//! one-root numbers by the sign of their difference, never as strings.
//! Fixtures in tests/fixtures/cgal/free_region/ (regenerate with
//! `make fixtures`); a live run on fresh inputs when CGAL is installed.

mod common;

use common::*;
use rug::Rational;
use sadr::exact::RootPoint;
use sadr::geom::region::{Located, Region};
use sadr::geom::Point;
use sadr::mesh::order::SplitMix64;
use sadr::mesh::Triangulation;
use sadr::stability::constraints::{constraints, curves, neighbourhood, ConstraintType};
use sadr::stability::{free_region, RegionKind};
use serde_json::Value;
use std::path::PathBuf;

fn fixture_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/cgal/free_region")
}

/// Points on the 2^-16 grid (short one-root numbers, as the notes advise).
fn grid16(n: usize, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    (0..n)
        .map(|_| {
            Point::new(
                Rational::from((r.next_u64() % 65536, 65536u32)),
                Rational::from((r.next_u64() % 65536, 65536u32)),
            )
        })
        .collect()
}

fn cases() -> Vec<(String, Vec<Point>)> {
    vec![
        ("grid16_1300_s1".into(), grid16(1300, 1)),
        ("rationals_200_d1000".into(), rationals(200, 2, 1000)),
    ]
}

fn run_cgal_free_region(points: &[Point]) -> Option<Value> {
    let bin = cgal_tool("free_region")?;
    use std::io::Write;
    let mut input = format!("{}\n", points.len());
    for p in points {
        input.push_str(&format!(
            "{} {}\n",
            sadr::exact::format_rational(&p.x),
            sadr::exact::format_rational(&p.y)
        ));
    }
    let mut child = std::process::Command::new(bin)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .ok()?;
    child.stdin.take()?.write_all(input.as_bytes()).ok()?;
    let out = child.wait_with_output().ok()?;
    assert!(out.status.success(), "CGAL free_region failed");
    serde_json::from_slice(&out.stdout).ok()
}

/// Compares every node of a CGAL output with sadr; returns nodes compared.
fn compare(name: &str, points: &[Point], cgal: &Value) -> usize {
    let t = Triangulation::new(point_set(points)).expect("triangulation");
    let nodes = cgal["nodes"].as_array().expect("nodes");
    for node in nodes {
        let v = node["node"].as_u64().expect("node") as u32;
        let theirs: Vec<RootPoint> = node["vertices"]
            .as_array()
            .expect("vertices")
            .iter()
            .map(|p| RootPoint {
                x: cgal_oneroot(&p[0]),
                y: cgal_oneroot(&p[1]),
            })
            .collect();
        // The same family as CGAL's: laterals and radials.
        let nb = neighbourhood(&t, v).expect("vertex");
        let all = constraints(&t, &nb);
        let fam: Vec<_> = all
            .iter()
            .filter(|c| matches!(c.ty, ConstraintType::Lateral | ConstraintType::Radial))
            .collect();
        let cur = curves(&t, &fam);
        let region = Region::new(&cur);
        let p = t.points().point(v);
        let Located::Cycle(k) = region.locate(&cur, &p) else {
            panic!("{name} node {v}: P not located")
        };
        let ours = face_vertices(&region, k);
        assert_eq!(
            ours.len(),
            theirs.len(),
            "{name} node {v}: {} vertices, CGAL {}",
            ours.len(),
            theirs.len()
        );
        for z in &theirs {
            assert!(
                ours.iter().any(|o| o.same(z)),
                "{name} node {v}: CGAL vertex {:?} not in sadr's region",
                z.approx()
            );
        }
        assert_eq!(
            region.count_components(&cur) as u64,
            node["components"].as_u64().expect("components"),
            "{name} node {v}: components"
        );
        // With every constraint (orientations too) P's component is the same.
        let fr = free_region(&t, v, RegionKind::Free).expect("vertex");
        assert_eq!(
            fr.vertices.len(),
            theirs.len(),
            "{name} node {v}: full free region"
        );
        for z in &theirs {
            assert!(
                fr.vertices.iter().any(|o| o.same(z)),
                "{name} node {v}: full region lacks a CGAL vertex"
            );
        }
    }
    nodes.len()
}

/// Vertices of a cycle where the supporting curve changes.
fn face_vertices(region: &Region, k: usize) -> Vec<RootPoint> {
    let pieces = &region.cycles[k].pieces;
    let m = pieces.len();
    (0..m)
        .filter(|&j| m == 1 || pieces[(j + m - 1) % m].curve != pieces[j].curve)
        .filter_map(|j| pieces[j].from.map(|v| region.vertices[v].point().clone()))
        .collect()
}

#[test]
fn free_region_fixtures_agree_exactly_with_cgal() {
    let regenerate = std::env::var("SADR_REGENERATE_FIXTURES").is_ok_and(|v| v == "1");
    let mut total = 0;
    for (name, points) in cases() {
        let path = fixture_dir().join(format!("{name}.json"));
        if regenerate {
            let mut out = run_cgal_free_region(&points).expect("regenerating needs CGAL");
            out["name"] = Value::String(name.clone());
            out["points"] = points_json(&points);
            std::fs::create_dir_all(fixture_dir()).expect("dir");
            std::fs::write(&path, serde_json::to_string(&out).expect("json") + "\n")
                .expect("write");
        }
        let fx: Value = serde_json::from_str(
            &std::fs::read_to_string(&path)
                .unwrap_or_else(|_| panic!("missing {}", path.display())),
        )
        .expect("json");
        let stored: Vec<Point> = fx["points"]
            .as_array()
            .expect("points")
            .iter()
            .map(|p| Point::new(q(p[0].as_str().expect("x")), q(p[1].as_str().expect("y"))))
            .collect();
        assert_eq!(
            stored, points,
            "{name}: fixture input differs from the generator"
        );
        total += compare(&name, &points, &fx);
    }
    assert!(total >= 1000, "only {total} nodes compared");
}

#[test]
fn live_free_regions_against_cgal() {
    if cgal_tool("free_region").is_none() {
        assert!(
            !cgal_required(),
            "SADR_REQUIRE_CGAL=1 but CGAL is not installed"
        );
        eprintln!("CGAL not installed: live free-region comparison skipped");
        return;
    }
    let seed = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos() as u64)
        .unwrap_or(3);
    eprintln!("live CGAL free-region run, seed {seed}");
    for points in [uniform(150, seed, 1.0, 0.0), rationals(120, seed ^ 5, 500)] {
        let cgal = run_cgal_free_region(&points).expect("CGAL output");
        compare(&format!("live seed {seed}"), &points, &cgal);
    }
}
