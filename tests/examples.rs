//! The user examples in `examples/`, run as a user would (cargo builds
//! them with the tests), their printed values checked against the library.

mod common;

use common::*;
use sadr::prelude::*;
use std::path::PathBuf;
use std::process::Command;

/// Runs `target/<profile>/examples/NAME ARGS` and returns its stdout.
fn run(name: &str, args: &[&str]) -> String {
    let exe = std::env::current_exe().expect("test binary");
    let dir = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target/<profile>");
    let bin = dir.join("examples").join(name);
    assert!(
        bin.exists(),
        "{} is not built (cargo test builds the examples)",
        bin.display()
    );
    let o = Command::new(&bin).args(args).output().expect("runs");
    assert!(
        o.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).expect("utf-8")
}

fn tmp(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("examples");
    std::fs::create_dir_all(&d).expect("dir");
    d.join(name)
}

#[test]
fn triangulate_prints_triangles_repeats_and_ties() {
    let out = run("triangulate", &[]);
    assert!(out.starts_with("6 points, 4 triangles\n"), "{out}");
    assert!(
        out.contains("point 5 repeats point 2\n") && out.contains("unique: true"),
        "{out}"
    );
    let square = tmp("square.txt");
    std::fs::write(&square, "0 0\n2 0\n2 2\n0 2\n").expect("write");
    let out = run("triangulate", &[square.to_str().unwrap()]);
    assert!(
        out.contains("unique: false (cocircular edges [[0, 2]])"),
        "{out}"
    );
}

#[test]
fn free_region_prints_the_exact_vertices() {
    let pts = tmp("tie.txt");
    std::fs::write(
        &pts,
        "0 0\n2 0\n2 2\n0 2\n9 1\n12 -1\n12 3\n15 1\n8 -4\n8 6\n",
    )
    .expect("write");
    let out = run("free_region", &[pts.to_str().unwrap(), "6"]);
    let t = Triangulation::new(point_set(
        &read_points(pts.to_str().unwrap(), Format::Auto, ParseMode::Exact)
            .unwrap()
            .points,
    ))
    .unwrap();
    let fr = free_region(&t, 6, RegionKind::Free).unwrap();
    for (k, v) in fr.vertices.iter().enumerate() {
        assert!(
            out.contains(&format!("vertex {k}: x = {}, y = {}", v.x, v.y)),
            "{out}"
        );
    }
    assert!(
        out.contains("stability radius in [1.16247638743819"),
        "{out}"
    );
}

#[test]
fn stability_map_draws_every_node() {
    let svg = tmp("map.svg");
    let out = run("stability_map", &["100", svg.to_str().unwrap()]);
    let text = std::fs::read_to_string(&svg).expect("written");
    assert_eq!(text.matches("<circle").count(), 100);
    let t = Triangulation::new(PointSet::from_f64(&uniform_points(100, 3)).unwrap()).unwrap();
    let r = stability_radii(&t);
    let min = (0..100)
        .map(|v| r.of(v).unwrap().0[0])
        .fold(f64::INFINITY, f64::min);
    assert!(
        out.starts_with(&format!("100 nodes; ρ min {min:.3e}")),
        "{out}"
    );
}

#[test]
fn relocate_and_check_every_certificate_holds() {
    let out = run("relocate_and_check", &["40"]);
    let last = out.lines().last().expect("summary");
    let n: Vec<usize> = last.split(' ').filter_map(|w| w.parse().ok()).collect();
    assert!(n.len() == 2 && n[0] == n[1] && n[0] > 20, "{last}");
    assert!(!out.contains("FAILS"));
}

#[test]
fn refine_domain_leaves_no_stable_node_at_rho_zero() {
    let out = run("refine_domain", &["1e-2"]);
    let stable = out
        .lines()
        .find(|l| l.starts_with("stable:"))
        .expect("stable line");
    assert!(stable.contains("0 below 30°; 0 of "), "{out}");
    let corners = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)];
    let half =
        |(x, y): (i64, i64)| Point::new(rug::Rational::from((x, 2)), rug::Rational::from((y, 2)));
    let r = Refinement::ruppert()
        .min_angle(30.0)
        .max_area(1e-2)
        .run(&Pslg::polygon(corners.map(half).to_vec()))
        .unwrap();
    assert!(
        out.starts_with(&format!(
            "ruppert: {} vertices, {} triangles",
            r.mesh.points.len(),
            r.mesh.triangles.len()
        )),
        "{out}"
    );
}

#[test]
fn verify_a_claim_decides_every_comparison() {
    let out = run("verify_a_claim", &["2", "60"]);
    let lec = out
        .lines()
        .find(|l| l.starts_with("Lec:"))
        .expect("LEC line");
    assert!(lec.contains("certainly less stable 0"), "{out}");
    let nums: Vec<usize> = lec
        .split([' ', ';', ','])
        .filter_map(|w| w.parse().ok())
        .collect();
    assert!(
        nums[0] > 30 && nums[1] + nums[2] + nums[3] <= nums[0],
        "{lec}"
    );
}
