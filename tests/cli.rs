//! The command line as a user meets it: contracts of `--json`, files
//! written exactly, and bad input ending in one line and a non-zero exit
//! with nothing written.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn sadr(args: &[&str], stdin: Option<&str>) -> Output {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_sadr"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run sadr");
    let mut pipe = child.stdin.take().expect("stdin");
    if let Some(s) = stdin {
        pipe.write_all(s.as_bytes()).expect("write stdin");
    }
    drop(pipe);
    child.wait_with_output().expect("sadr output")
}

fn tmp(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("tmp dir");
    dir
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write input");
    p.to_string_lossy().into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn triangulate_json_contract() {
    let dir = tmp("json");
    let input = write(&dir, "sq.txt", "0 0\n2 0\n2 2\n0 2\n1 1\n0 0\n");
    let o = sadr(&["triangulate", &input, "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o),
        "{\"vertices\": 6, \"triangles\": [[0, 1, 4], [0, 4, 3], [1, 2, 4], [2, 3, 4]], \"duplicates\": [[0, 5]], \"hull\": [2, 3, 0, 1], \"delaunay_unique\": true, \"cocircular_edges\": []}\n"
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_eq!(v["vertices"], 6);
    // Without the centre the square's two diagonals are both Delaunay.
    let input = write(&dir, "sq4.txt", "0 0\n2 0\n2 2\n0 2\n");
    let o = sadr(&["triangulate", &input, "--json"], None);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_eq!(v["delaunay_unique"], false);
    assert_eq!(v["cocircular_edges"], serde_json::json!([[0, 2]]));
}

#[test]
fn stdin_json_and_exact_numbers() {
    // 0.1 as a JSON number is exactly 1/10: the three points are collinear
    // in exact arithmetic (y = 3x), though not in f64.
    let text = r#"{"points": [[0.1, 0.3], [0.2, 0.6], [0.3, 0.9]]}"#;
    let o = sadr(&["triangulate", "-", "--json"], Some(text));
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("collinear"), "{}", stderr(&o));
    // Rounded to f64 they are not collinear.
    let o = sadr(
        &["triangulate", "-", "--json", "--parse", "f64"],
        Some(text),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("\"triangles\": [["), "{}", stdout(&o));
}

#[test]
fn node_output_round_trips_exactly_and_keeps_the_base() {
    let dir = tmp("node");
    let input = write(
        &dir,
        "in.node",
        "5 2 0 0\n0 0 0\n1 1/3 0\n2 0.1 1\n3 1 1\n4 1/7 2/7\n",
    );
    let prefix = dir.join("out").to_string_lossy().into_owned();
    let o = sadr(&["triangulate", &input, "-o", &prefix], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let node = std::fs::read_to_string(format!("{prefix}.node")).expect("node written");
    assert!(
        node.contains("\n0 0 0\n")
            && node.contains("\n1 1/3 0\n")
            && node.contains("\n2 0.1 1\n")
            && node.contains("\n4 1/7 2/7\n"),
        "{node}"
    );
    let ele = std::fs::read_to_string(format!("{prefix}.ele")).expect("ele written");
    assert!(ele.starts_with("4 3 0\n0 "), "{ele}");
    // Reading the output gives the same triangulation.
    let a = sadr(&["triangulate", &input, "--json"], None);
    let b = sadr(&["triangulate", &format!("{prefix}.node"), "--json"], None);
    assert_eq!(stdout(&a), stdout(&b));
    // An input without numbering is written from 1, as Triangle does.
    let xy = write(&dir, "in.txt", "0 0\n1 0\n0 1\n");
    let o = sadr(&["triangulate", &xy, "-o", &prefix, "--parse", "f64"], None);
    assert!(o.status.success());
    let node = std::fs::read_to_string(format!("{prefix}.node")).expect("node");
    assert!(node.contains("\n1 0 0\n2 1 0\n3 0 1\n"), "{node}");
}

#[test]
fn f64_parsing_is_written_exactly() {
    let dir = tmp("f64");
    let xy = write(&dir, "in.txt", "0.1 0\n1 0\n0 1\n");
    let prefix = dir.join("o").to_string_lossy().into_owned();
    assert!(
        sadr(&["triangulate", &xy, "-o", &prefix, "--parse", "f64"], None)
            .status
            .success()
    );
    let node = std::fs::read_to_string(format!("{prefix}.node")).expect("node");
    assert!(
        node.contains("1 0.1000000000000000055511151231257827021181583404541015625 0"),
        "{node}"
    );
}

#[test]
fn svg_and_dcel_outputs() {
    let dir = tmp("svg");
    let xy = write(&dir, "in.txt", "0 0\n3 0\n0 3\n1 1\n2 2.5\n");
    let svg = dir.join("m.svg").to_string_lossy().into_owned();
    let dcel = dir.join("m.dcel").to_string_lossy().into_owned();
    let o = sadr(&["triangulate", &xy, "--svg", &svg, "--dcel", &dcel], None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o),
        "5 points, 4 triangles, 4 hull vertices, 0 duplicates\n"
    );
    let s = std::fs::read_to_string(&svg).expect("svg");
    assert!(s.starts_with("<svg") && s.matches("<circle").count() == 5);
    let d = std::fs::read_to_string(&dcel).expect("dcel");
    assert!(d.starts_with("sadr-dcel 1\nvertices 5\n"));
    assert!(
        d.contains("\nv 4 2 2.5\n") || d.contains("\nv 4 2 5/2\n"),
        "{d}"
    );
}

/// Bad input: exit status 1, one line on stderr that says what is wrong,
/// no panic, no output file.
fn rejects(name: &str, file: &str, text: &str, needle: &str) {
    let dir = tmp(&format!("bad-{name}"));
    let input = write(&dir, file, text);
    let prefix = dir.join("out").to_string_lossy().into_owned();
    let svg = dir.join("out.svg").to_string_lossy().into_owned();
    let o = sadr(
        &[
            "triangulate",
            &input,
            "-o",
            &prefix,
            "--svg",
            &svg,
            "--json",
        ],
        None,
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{name}: {err}");
    assert_eq!(err.lines().count(), 1, "{name}: {err}");
    assert!(
        err.starts_with("sadr: error: ") && err.contains(needle),
        "{name}: {err}"
    );
    assert!(
        !err.contains("internal error") && !err.contains("panicked"),
        "{name}: {err}"
    );
    assert!(stdout(&o).is_empty(), "{name}");
    let left: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(left.len(), 1, "{name}: files left behind: {left:?}");
}

#[test]
fn bad_inputs_fail_cleanly() {
    rejects("nan", "a.txt", "0 0\nnan 1\n1 1\n", "NaN");
    rejects("inf", "a.txt", "0 0\n1 inf\n1 1\n", "infinity");
    rejects("huge", "a.txt", "0 0\n1 1e400\n1 1\n", "f64 range");
    rejects("empty", "a.txt", "", "no points");
    rejects("comments", "a.txt", "# nothing\n\n", "no points");
    rejects("one", "a.txt", "1 2\n", "at least 3 distinct points, got 1");
    rejects("two", "a.txt", "1 2\n3 4\n", "got 2");
    rejects("dups", "a.txt", "1 2\n1 2\n1 2\n1.0 2.00\n", "got 1");
    rejects(
        "collinear",
        "a.txt",
        "0 0\n1 1\n2 2\n1/2 1/2\n",
        "collinear",
    );
    rejects("malformed", "a.txt", "0 0\n1 1\n2 x\n", "a.txt:3:");
    rejects("fields", "a.txt", "0 0\n1 1 1\n", "a.txt:2:");
    rejects("zero-den", "a.txt", "0 0\n1/0 1\n2 3\n", "zero denominator");
    rejects("poly", "a.poly", "0 2 0 0\n", "a.node");
    rejects("ele", "a.ele", "1 3 0\n", "not .ele");
    rejects("json", "a.json", "{\"points\": [[0, 0], [1]]}", "points[1]");
    rejects(
        "json-syntax",
        "a.json",
        "{\"points\": [[0, 0]",
        "malformed JSON",
    );
    rejects(
        "json-type",
        "a.json",
        "{\"points\": [[0, true], [1, 1], [2, 0]]}",
        "neither a number nor a string",
    );
    rejects(
        "node-count",
        "a.node",
        "4 2 0 0\n1 0 0\n2 1 0\n3 0 1\n",
        "ends after 3",
    );
    rejects("node-dim", "a.node", "3 3 0 0\n1 0 0 0\n", "dimension");
    rejects("binary", "a.txt", "\u{0}\u{1}\u{2}", "a.txt:1:");
}

#[test]
fn invalid_utf8_and_missing_files() {
    let dir = tmp("files");
    let p = dir.join("bin.txt");
    std::fs::write(&p, [0xff, 0xfe, 0x00]).expect("write");
    let o = sadr(&["triangulate", &p.to_string_lossy()], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("not a text file"));
    let o = sadr(&["triangulate", "/nonexistent/x.txt"], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot read /nonexistent/x.txt"));
    // An output folder that does not exist: error, nothing written.
    let xy = write(&dir, "ok.txt", "0 0\n1 0\n0 1\n");
    let o = sadr(&["triangulate", &xy, "-o", "/nonexistent/dir/out"], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot write"));
}

#[test]
fn bench_delaunay_json() {
    let o = sadr(
        &["bench", "delaunay", "--n", "2000", "--seed", "3", "--json"],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["n"], 2000);
    assert!(v["seconds"].as_f64().expect("seconds") > 0.0);
    // 2000 uniform points: T = 2n - h - 2 with a hull of a few dozen.
    let t = v["triangles"].as_u64().expect("triangles");
    assert!(t > 3900 && t < 3998, "{t}");
}

#[test]
fn demo_runs_and_checks_itself() {
    let dir = tmp("demo");
    let out = dir.join("d").to_string_lossy().into_owned();
    let o = sadr(&["demo", "--out", &out], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("points            24"));
    assert!(text.contains("triangles         40"));
    assert!(text.contains("duplicates        [[6, 22]]"));
    assert!(text.contains("DCEL round trip   identical"));
    let serve = format!(
        "sadr serve {} --open",
        Path::new(&out).join("demo.node").display()
    );
    assert!(text.contains(&serve), "the demo names the explorer: {text}");
    for f in [
        "demo.node",
        "demo.ele",
        "demo.svg",
        "demo.dcel",
        "demo.json",
    ] {
        assert!(Path::new(&out).join(f).exists(), "{f}");
    }
}

#[test]
fn help_lists_the_commands() {
    let o = sadr(&["--help"], None);
    assert!(o.status.success());
    let h = stdout(&o);
    for c in ["triangulate", "bench", "demo", "serve"] {
        assert!(h.contains(c), "{c} missing from --help");
    }
}

#[test]
fn free_region_of_the_square_centre() {
    let dir = tmp("free-region");
    let input = write(&dir, "sq.txt", "0 0\n2 0\n2 2\n0 2\n1 1\n");
    let o = sadr(&["free-region", &input, "--node", "4", "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["node"], 4);
    assert_eq!(v["kind"], "hull_adjacent");
    assert_eq!(v["bounded"], true);
    assert_eq!(v["components"], 1);
    assert_eq!(v["p_on_boundary"], false);
    // The four lateral circles are one circle (merged); the region is the
    // open square: its corners exactly, area exactly 4, radius exactly 1.
    assert_eq!(v["area"], serde_json::json!([4.0, 4.0]));
    assert_eq!(v["stability_radius"], serde_json::json!([1.0, 1.0]));
    let corners: Vec<(String, String)> = v["vertices"]
        .as_array()
        .expect("vertices")
        .iter()
        .map(|p| {
            assert_eq!(p["x"]["b"], "0");
            (
                p["x"]["a"].as_str().expect("x").to_string(),
                p["y"]["a"].as_str().expect("y").to_string(),
            )
        })
        .collect();
    assert_eq!(corners.len(), 4);
    for c in [("0", "0"), ("2", "0"), ("2", "2"), ("0", "2")] {
        assert!(
            corners.contains(&(c.0.to_string(), c.1.to_string())),
            "{corners:?}"
        );
    }
    let cs = v["constraints"].as_array().expect("constraints");
    assert_eq!(cs.len(), 5);
    assert_eq!(cs[0]["type"], "lateral");
    assert_eq!(cs[0]["shape"], "disc");
    assert_eq!(cs[0]["alpha"], "-1");
    assert_eq!(cs[0]["beta"], serde_json::json!(["2", "2"]));
    assert_eq!(cs[0]["gamma"], "0");
    assert_eq!(cs[1]["type"], "hull_edge");
    assert_eq!(cs[1]["shape"], "halfplane");
    assert_eq!(v["boundary"].as_array().expect("boundary").len(), 4);
}

#[test]
fn stability_lists_every_node() {
    let dir = tmp("stability");
    let input = write(&dir, "sq.txt", "0 0\n2 0\n2 2\n0 2\n1 1\n1 1\n");
    let o = sadr(&["stability", &input, "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let rows = v.as_array().expect("array");
    assert_eq!(rows.len(), 5, "the dropped duplicate has no entry");
    assert_eq!(rows[4]["node"], 4);
    assert_eq!(rows[4]["stability_radius"], serde_json::json!([1.0, 1.0]));
    // A corner can move along the diagonal until it meets the circle
    // through the other three... it is collinear on nothing: positive radius.
    let lo = rows[0]["stability_radius"][0].as_f64().expect("lo");
    assert!(lo > 0.0 && rows[0]["kind"] == "hull");
}

#[test]
fn node_errors_and_render() {
    let dir = tmp("render");
    let input = write(&dir, "sq.txt", "0 0\n2 0\n2 2\n0 2\n1 1\n1 1\n");
    let o = sadr(&["free-region", &input, "--node", "9", "--json"], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("node 9 does not exist: the input has 6 points"),
        "{}",
        stderr(&o)
    );
    let o = sadr(&["free-region", &input, "--node", "5", "--json"], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("node 5 is a duplicate of point 4"),
        "{}",
        stderr(&o)
    );
    let svg = dir.join("n.svg").to_string_lossy().into_owned();
    let o = sadr(&["render", &input, "--node", "4", "-o", &svg], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = std::fs::read_to_string(&svg).expect("svg");
    assert!(
        s.contains("free region R = LR ∩ RR")
            && s.contains("lateral roaming region LR")
            && s.contains("radial roaming region RR")
    );
    assert!(
        s.as_bytes()
            .windows(2)
            .any(|w| w[0] == b'A' && w[1].is_ascii_digit()),
        "arcs are SVG arcs"
    );
    let o = sadr(
        &[
            "render",
            &input,
            "--node",
            "7",
            "-o",
            &dir.join("m.svg").to_string_lossy(),
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(!dir.join("m.svg").exists());
}

#[test]
fn study_lateral_counts_reflex_nodes() {
    let o = sadr(
        &[
            "study", "lateral", "--sets", "2", "--points", "60", "--json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    for g in ["interior", "hull_adjacent"] {
        let grp = &v["groups"][g];
        // The thesis's region differs exactly where a link vertex is reflex.
        assert_eq!(grp["reflex_link"], grp["thesis_lateral_differs"], "{g}");
        assert_eq!(grp["reflex_link"], grp["thesis_lateral_empty"], "{g}");
        assert_eq!(grp["differs_without_reflex"], 0);
    }
    assert!(v["groups"]["interior"]["nodes"].as_u64().expect("nodes") > 40);
}

#[test]
fn bench_free_region_json() {
    let o = sadr(&["bench", "free-region", "--n", "200", "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["n"], 200);
    assert_eq!(v["nodes"], 200);
    assert!(v["per_node_us"].as_f64().expect("us") > 0.0);
    assert!(v["stability_radius"]["per_node_us"].as_f64().expect("us") > 0.0);
    assert_eq!(v["runs_per_node_us"].as_array().expect("runs").len(), 1);
    // --repeat: every run listed, the fastest reported.
    let o = sadr(
        &[
            "bench",
            "free-region",
            "--n",
            "200",
            "--repeat",
            "3",
            "--json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let runs: Vec<f64> = v["runs_per_node_us"]
        .as_array()
        .expect("runs")
        .iter()
        .map(|r| r.as_f64().expect("us"))
        .collect();
    assert_eq!(runs.len(), 3);
    let fastest = runs.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!((v["per_node_us"].as_f64().expect("us") - fastest).abs() < 1e-9);
    let o = sadr(
        &["bench", "free-region", "--n", "200", "--repeat", "0"],
        None,
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// `study cost`: every node of every size timed (the fastest of the
/// repeats), counted by degree, and the report written out.
#[test]
fn study_cost_times_every_node() {
    let dir = tmp("study_cost");
    let prefix = dir.join("cost").to_string_lossy().into_owned();
    let args = [
        "study", "cost", "--sizes", "200,400", "--repeat", "2", "--json", "--out", &prefix,
    ];
    let o = sadr(&args, None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["repeat"], 2);
    let sizes = v["sizes"].as_array().expect("sizes");
    assert_eq!(sizes.len(), 2);
    for (s, n) in sizes.iter().zip([200, 400]) {
        assert_eq!(s["n"], n);
        assert_eq!(s["nodes"], n);
        assert!(s["per_node_us"].as_f64().expect("us") > 0.0);
    }
    let by_degree: u64 = v["degrees"]
        .as_array()
        .expect("degrees")
        .iter()
        .map(|d| d["nodes"].as_u64().expect("nodes"))
        .sum();
    assert_eq!(by_degree, 600);
    let md = std::fs::read_to_string(format!("{prefix}.md")).expect("table");
    assert!(
        md.contains("--repeat 2") && md.contains("| 400 | 400 |"),
        "{md}"
    );
    assert!(std::fs::read_to_string(format!("{prefix}.svg"))
        .expect("plot")
        .starts_with("<svg"));
}

#[test]
fn bench_relocate_json() {
    let mut lec_points = Vec::new();
    for (method, samples) in [("cg", "16"), ("lec", "4"), ("lec", "16")] {
        let args = [
            "bench",
            "relocate",
            "--n",
            "300",
            "--method",
            method,
            "--samples",
            samples,
            "--json",
        ];
        let o = sadr(&args, None);
        assert!(o.status.success(), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
        assert_eq!(v["n"], 300);
        assert_eq!(v["method"], method);
        let nodes = v["nodes"].as_u64().expect("nodes");
        assert!(nodes > 200 && nodes < 300, "{nodes} interior nodes");
        // Every certificate made holds.
        assert_eq!(v["targets"], v["check"]["holds"]);
        assert!(v["targets"].as_u64().expect("targets") * 10 > nodes * 9);
        let points = v["sample_points_per_node"].as_f64().expect("points");
        if method == "lec" {
            assert_eq!(v["samples"], samples.parse::<u64>().expect("count"));
            lec_points.push(points);
        } else {
            assert_eq!(points, 0.0);
        }
    }
    // S on the longest piece, fewer on the others: at least S per node, and
    // fewer points from a smaller S, though the thin regions get four
    // times as many until U ≤ 2 ρ.
    assert!(
        4.0 <= lec_points[0] && lec_points[0] < lec_points[1],
        "{lec_points:?}"
    );
    assert!(lec_points[1] < 16.0 * 8.0, "{lec_points:?}");
    let o = sadr(&["bench", "relocate", "--n", "300", "--samples", "0"], None);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--samples"), "{}", stderr(&o));
}

#[test]
fn relocate_and_check_contracts() {
    let dir = tmp("relocate");
    let input = write(&dir, "sq.txt", "0 0\n2 0\n2 2\n0 2\n1 1\n3 1\n");
    let cert = dir.join("c.json").to_string_lossy().into_owned();
    let o = sadr(
        &[
            "relocate",
            &input,
            "--node",
            "4",
            "--method",
            "lec",
            "--json",
            "--certificate",
            &cert,
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    for key in [
        "node",
        "method",
        "centroid",
        "inside",
        "target",
        "target_approx",
        "stability_radius_before",
        "stability_radius_after",
        "neighbours_rho_down",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["method"], "lec");
    assert_eq!(v["inside"], true);
    let target = v["target"].as_array().expect("target");
    assert!(target.iter().all(|c| c
        .as_str()
        .is_some_and(|s| s.parse::<rug::Rational>().is_ok())));
    let ok = sadr(&["check", &cert], None);
    assert_eq!(ok.status.code(), Some(0), "{}", stdout(&ok));
    // Tampered: the target moved to a far point.
    let text = std::fs::read_to_string(&cert).expect("certificate");
    let mut c: serde_json::Value = serde_json::from_str(&text).expect("json");
    c["target"] = serde_json::json!(["7", "7"]);
    let bad = write(&dir, "bad.json", &c.to_string());
    let o = sadr(&["check", &bad], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("does not hold"), "{}", stderr(&o));
    // The clearance as exact strings is read too (and still checked).
    let mut c: serde_json::Value = serde_json::from_str(&text).expect("json");
    let lo = c["clearance"][0].as_f64().expect("lo");
    let hi = c["clearance"][1].as_f64().expect("hi");
    let exact = |x: f64| rug::Rational::from_f64(x).expect("finite").to_string();
    c["clearance"] = serde_json::json!([exact(lo), exact(hi)]);
    let strings = write(&dir, "strings.json", &c.to_string());
    let o = sadr(&["check", &strings], None);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    c["clearance"] = serde_json::json!([exact(hi * 2.0), exact(hi * 3.0)]);
    let wrong = write(&dir, "wrong.json", &c.to_string());
    assert_eq!(sadr(&["check", &wrong], None).status.code(), Some(1));
    c["clearance"] = serde_json::json!(["1/x", exact(hi)]);
    let garbage = write(&dir, "garbage.json", &c.to_string());
    let o = sadr(&["check", &garbage], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("clearance"), "{}", stderr(&o));
    // Malformed: exit 2.
    let broken = write(
        &dir,
        "broken.json",
        "{\"format\": \"sadr-certificate/1\", \"points\": 3}",
    );
    assert_eq!(sadr(&["check", &broken], None).status.code(), Some(2));
    assert_eq!(
        sadr(&["check", &dir.join("none.json").to_string_lossy()], None)
            .status
            .code(),
        Some(2)
    );
    // cg: the centroid box as [[xlo, xhi], [ylo, yhi]].
    let o = sadr(
        &[
            "relocate", &input, "--node", "4", "--method", "cg", "--json",
        ],
        None,
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let b = v["centroid"].as_array().expect("box");
    assert_eq!(b.len(), 2);
    assert!(b[0][0].as_f64() <= b[0][1].as_f64());
    // Unknown node: a clear error.
    let o = sadr(&["relocate", &input, "--node", "99"], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("does not exist"));
}

#[test]
fn study_stability_json_contract() {
    let o = sadr(
        &[
            "study",
            "stability",
            "--sets",
            "2",
            "--points",
            "40",
            "--seed",
            "5",
            "--json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("study stability: 2 sets of 40 points"),
        "progress on stderr: {}",
        stderr(&o)
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["sets"], 2);
    assert_eq!(v["points"], 40);
    assert_eq!(v["seed"], 5);
    for g in ["interior", "hull_adjacent"] {
        let grp = &v["groups"][g];
        assert!(grp["nodes"].as_u64().expect("nodes") > 0);
        for k in [
            "reflex_link",
            "thesis_lateral_differs",
            "thesis_lateral_empty",
            "disconnected",
            "star_shaped",
            "cg_outside",
            "rho_cg_below_p",
            "rho_lec_below_p",
            "neighbour_rho_falls",
        ] {
            let x = grp[k].as_f64().unwrap_or(-1.0);
            assert!((0.0..=1.0).contains(&x), "{g}.{k} = {x}");
        }
        // The thesis's lateral region differs exactly where a link vertex is reflex.
        assert_eq!(grp["reflex_link"], grp["thesis_lateral_differs"]);
    }
}

#[test]
fn refine_json_and_outputs() {
    let dir = tmp("refine");
    let input = write(&dir, "p.txt", "0 0\n4 0\n4 3\n0 3\n1 1\n3 2\n2 0.5\n");
    let prefix = dir.join("out").to_string_lossy().into_owned();
    let o = sadr(
        &[
            "refine",
            &input,
            "--algorithm",
            "cg",
            "--min-angle",
            "20",
            "--iterations",
            "2",
            "--exact",
            "-o",
            &prefix,
            "--json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    for k in [
        "vertices",
        "triangles",
        "min_angle_deg",
        "max_area",
        "steiner_points",
        "below_bound",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    let rows = v["iterations"].as_array().expect("table");
    assert_eq!(rows.len(), 3);
    // Each CG round adds one point per triangle.
    let p = |k: usize, f: &str| rows[k][f].as_u64().expect("count");
    assert_eq!(p(1, "points"), p(0, "points") + p(0, "triangles"));
    assert_eq!(v["steiner_points"].as_u64(), Some(p(2, "points") - 7));
    let node = std::fs::read_to_string(format!("{prefix}.node")).expect("node written");
    assert!(node.contains('/'), "exact thirds are written as fractions");
    assert!(std::fs::metadata(format!("{prefix}.ele")).is_ok());
    let o = sadr(
        &["refine", &input, "--algorithm", "cc", "--min-angle", "95"],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--min-angle"));
}

#[test]
fn poly_input_gives_the_constrained_triangulation_of_the_domain() {
    let dir = tmp("poly");
    let text = "8 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.4 0.4\n6 0.6 0.4\n7 0.6 0.6\n8 0.4 0.6\n8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n1\n1 0.5 0.5\n";
    let input = write(&dir, "sq.poly", text);
    let prefix = dir.join("m").to_string_lossy().into_owned();
    let o = sadr(&["triangulate", &input, "--json", "-o", &prefix], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["triangles"].as_array().expect("tris").len(), 8);
    assert_eq!(v["segments"].as_array().expect("segs").len(), 8);
    let poly = std::fs::read_to_string(format!("{prefix}.poly")).expect("poly written");
    assert!(poly.contains("8 0\n"), "{poly}");
    // Vertices in a separate .node file, as Triangle reads them.
    write(
        &dir,
        "split.node",
        "8 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.4 0.4\n6 0.6 0.4\n7 0.6 0.6\n8 0.4 0.6\n",
    );
    let split = write(
        &dir,
        "split.poly",
        "0 2 0 0\n8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n1\n1 0.5 0.5\n",
    );
    let o = sadr(&["triangulate", &split, "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let w: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(w["triangles"], v["triangles"]);
    // Crossing segments: a clear error, nothing written.
    let bad = write(
        &dir,
        "x.poly",
        "4 2\n1 0 0\n2 2 2\n3 0 2\n4 2 0\n2 0\n1 1 2\n2 3 4\n0\n",
    );
    let p2 = dir.join("bad").to_string_lossy().into_owned();
    let o = sadr(&["triangulate", &bad, "-o", &p2], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("intersect"), "{}", stderr(&o));
    assert!(std::fs::metadata(format!("{p2}.ele")).is_err());
    // On request, the crossing (1, 1) becomes a vertex and splits both;
    // the segments enclose nothing, so the domain is the hull.
    let o = sadr(
        &["triangulate", &bad, "--split-intersections", "--json"],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("the domain is empty: no triangle is enclosed by the segments"));
    let o = sadr(
        &[
            "triangulate",
            &bad,
            "--split-intersections",
            "--convex-hull",
            "--json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["vertices"], 5);
    assert_eq!(v["segments"].as_array().expect("segments").len(), 4);
}

#[test]
fn thesis_tables_json_contract() {
    let o = sadr(&["study", "thesis-tables", "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let cc = v["cc"].as_array().expect("cc");
    assert_eq!(cc.len(), 4);
    assert_eq!(cc[0]["rows"].as_array().expect("rows").len(), 9);
    let cg = v["cg"].as_array().expect("cg");
    let rows = cg[0]["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 5);
    // CG: one point per triangle per round, three triangles per triangle.
    for w in rows.windows(2) {
        let f = |r: &serde_json::Value, k: &str| r[k].as_u64().expect("count");
        assert_eq!(
            f(&w[1], "points"),
            f(&w[0], "points") + f(&w[0], "triangles")
        );
        assert_eq!(f(&w[1], "triangles"), 3 * f(&w[0], "triangles"));
    }
    let rup = v["ruppert"].as_array().expect("ruppert");
    assert_eq!(rup.len(), 6);
    assert!(rup
        .iter()
        .all(|r| r["initial_triangles"] == 6 && r["skinny"] == 0));
}

#[test]
fn study_refinement_measures_every_method_against_cgal() {
    let dir = tmp("study-refinement");
    let poly = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/domains/l-shape.poly");
    let poly = poly.to_string_lossy().into_owned();
    let svg = dir.join("svg").to_string_lossy().into_owned();
    let cgal = std::path::Path::new("/usr/include/CGAL/lloyd_optimize_mesh_2.h").exists();
    if !cgal && std::env::var("SADR_REQUIRE_CGAL").is_ok_and(|v| v == "1") {
        panic!("SADR_REQUIRE_CGAL=1 but CGAL is not installed");
    }
    let methods = if cgal {
        "ruppert,stable,cgal-lloyd"
    } else {
        "ruppert,stable"
    };
    let o = sadr(
        &[
            "study",
            "refinement",
            &poly,
            "--max-area",
            "2e-3",
            "--methods",
            methods,
            "--json",
            "--svg",
            &svg,
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let rows = v.as_array().expect("rows");
    assert_eq!(rows.len(), if cgal { 3 } else { 2 });
    let interior = |k: usize, key: &str| rows[k]["rho_over_l_interior"][key].as_f64().expect(key);
    // Ruppert on the L-shape: an exact grid, every node off the boundary at ρ = 0.
    assert_eq!(rows[0]["method"], "sadr ruppert");
    assert_eq!(interior(0, "rho_zero_share"), 1.0);
    // Stable: none at ρ = 0, every bound kept (area ratio at most 1, angle at least 30°).
    assert_eq!(rows[1]["method"], "sadr stable");
    assert_eq!(interior(1, "rho_zero"), 0.0);
    assert!(interior(1, "p5") > 0.05);
    assert!(rows[1]["max_area_ratio"].as_f64().expect("ratio") <= 1.0);
    assert!(rows[1]["min_angle_deg"].as_f64().expect("angle") >= 30.0);
    // Boundary nodes slide along their segment: a positive median.
    assert!(
        rows[1]["rho_over_l_boundary"]["median"]
            .as_f64()
            .expect("median")
            > 0.0
    );
    if cgal {
        assert_eq!(rows[2]["method"], "CGAL Mesh_2 + Lloyd");
        assert_eq!(interior(2, "rho_zero"), 0.0);
        assert!(rows[2]["vertices"].as_u64().expect("vertices") > 100);
    }
    let histogram = std::fs::read_to_string(dir.join("svg/l-shape-2e-3.svg")).expect("svg written");
    assert!(histogram.starts_with("<svg") && histogram.contains("sadr stable"));
}

#[test]
fn stability_on_a_poly_mesh_gives_boundary_nodes_their_free_interval() {
    // The square (0,2)² with (1,0) on its bottom side and (1,1) inside:
    // (1,0) slides along the side while the triangles to (1,1) stay
    // oriented and Delaunay, for x in (0, 2): P + t·(2,0), -1/2 < t < 1/2,
    // ρ = 1. The corners cannot move.
    let dir = tmp("poly-stability");
    let poly = write(
        &dir,
        "sq.poly",
        "6 2 0 0\n0 0 0\n1 2 0\n2 2 2\n3 0 2\n4 1 0\n5 1 1\n5 0\n0 0 4\n1 4 1\n2 1 2\n3 2 3\n4 3 0\n0\n",
    );
    let o = sadr(&["stability", &poly, "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let rows = v.as_array().expect("rows");
    assert_eq!(rows.len(), 6);
    for row in &rows[..4] {
        assert_eq!(row["kind"], "corner");
        assert_eq!(row["stability_radius"], serde_json::json!([0.0, 0.0]));
    }
    let p = &rows[4];
    assert_eq!(p["kind"], "segment");
    let r = |key: &str, k: usize| p[key][k].as_f64().expect("number");
    assert!(r("stability_radius", 0) <= 1.0 && 1.0 <= r("stability_radius", 1));
    assert!(r("stability_radius", 1) - r("stability_radius", 0) < 1e-15);
    assert!(r("t_plus", 0) <= 0.5 && 0.5 <= r("t_plus", 1));
    assert!(r("t_minus", 0) <= -0.5 && -0.5 <= r("t_minus", 1));
    assert_eq!(rows[5]["kind"], "hull_adjacent");
    let o = sadr(&["free-region", &poly, "--node", "4", "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let f: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(f["segment"], serde_json::json!([1, 0]));
}

#[test]
fn a_given_mesh_is_smoothed_only_with_move_input_points() {
    let dir = tmp("given-mesh");
    let key = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/domains/key.poly");
    let prefix = dir.join("mesh").to_string_lossy().into_owned();
    let o = sadr(
        &[
            "refine",
            &key.to_string_lossy(),
            "--algorithm",
            "ruppert",
            "--min-angle",
            "30",
            "--max-area",
            "2e-3",
            "-o",
            &prefix,
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let mesh = format!("{prefix}.poly");
    let run = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec![
            "refine",
            &mesh,
            "--algorithm",
            "lloyd",
            "--iterations",
            "10",
            "--min-angle",
            "30",
            "--max-area",
            "2e-3",
            "--json",
        ];
        args.extend_from_slice(extra);
        let o = sadr(&args, None);
        assert!(o.status.success(), "{}", stderr(&o));
        serde_json::from_str(&stdout(&o)).expect("json")
    };
    // The mesh meets the bounds: Ruppert adds nothing, and its points are all input points.
    let fixed = run(&[]);
    assert_eq!(fixed["steiner_points"], 0);
    assert_eq!(fixed["smoothing"]["moved"], 0);
    let moved = run(&["--move-input-points"]);
    assert_eq!(moved["steiner_points"], 0);
    assert_eq!(moved["vertices"], fixed["vertices"]);
    assert!(moved["smoothing"]["moved"].as_u64().expect("moves") > 0);
    let median = |v: &serde_json::Value| {
        v["rho_over_l"]["interior"]["median"]
            .as_f64()
            .expect("median")
    };
    assert!(
        median(&moved) > median(&fixed),
        "{} vs {}",
        median(&moved),
        median(&fixed)
    );
}

#[test]
fn a_byte_order_mark_is_skipped_and_a_full_device_is_an_error() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tmp("bom-full");
    let pts = dir.join("bom.txt");
    std::fs::write(&pts, "\u{feff}0 0\n1 0\n0 1\n").expect("write");
    let pts = pts.to_string_lossy().into_owned();
    let o = sadr(&["triangulate", &pts, "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["vertices"], 3);
    // A device is written in place, never replaced by a renamed file; a
    // write error (ENOSPC on /dev/full) ends with one line and exit 1.
    let full = Path::new("/dev/full");
    if std::fs::metadata(full).is_ok_and(|m| m.file_type().is_char_device()) {
        let o = sadr(&["triangulate", &pts, "--svg", "/dev/full"], None);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(
            stderr(&o).contains("cannot write /dev/full"),
            "{}",
            stderr(&o)
        );
        assert!(std::fs::metadata(full)
            .expect("still there")
            .file_type()
            .is_char_device());
        let o = sadr(&["triangulate", &pts, "--svg", "/dev/null"], None);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(std::fs::metadata("/dev/null")
            .expect("null")
            .file_type()
            .is_char_device());
    }
}

#[test]
fn a_bench_size_beyond_memory_is_an_error_not_an_abort() {
    let o = sadr(&["bench", "delaunay", "--n", "100000000000"], None);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.starts_with("sadr: error: --n 100000000000 needs about") && e.contains("GB"),
        "{e}"
    );
}

#[test]
fn refinements_that_cannot_end_are_refused_before_they_start() {
    let l = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/domains/l-shape.poly");
    // No triangulation has every angle at 60°: refused unless bounded.
    let o = sadr(
        &["refine", l, "--algorithm", "ruppert", "--min-angle", "60"],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--min-angle 60° is above 34°"));
    // Bounded by --budget: it stops there, says so, and the JSON says why.
    let o = sadr(
        &[
            "refine",
            l,
            "--algorithm",
            "ruppert",
            "--min-angle",
            "60",
            "--budget",
            "500",
            "--json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(v["stopped"], "budget");
    assert_eq!(v["steiner_points"], 500);
    assert!(String::from_utf8_lossy(&o.stderr).contains("stopped at the Steiner budget (500)"));
    // An area bound whose mesh cannot fit: refused with the estimate.
    let o = sadr(
        &[
            "refine",
            l,
            "--algorithm",
            "ruppert",
            "--max-area",
            "1e-300",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("would need about 7.50e299 points"));
    let o = sadr(
        &[
            "refine",
            l,
            "--algorithm",
            "stable",
            "--max-area",
            "1e-4",
            "--budget",
            "100",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("the --budget is 100"));
    // A budget larger than memory: refused before any allocation.
    let o = sadr(
        &[
            "refine",
            l,
            "--algorithm",
            "ruppert",
            "--budget",
            "100000000000000",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("GB are available"));
    // A normal run still has no stop.
    let o = sadr(
        &[
            "refine",
            l,
            "--algorithm",
            "ruppert",
            "--max-area",
            "1e-3",
            "--json",
        ],
        None,
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(v["stopped"], serde_json::Value::Null);
}

/// Runs sadr with RAYON_NUM_THREADS set.
fn sadr_threads(args: &[&str], threads: usize) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sadr"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads.to_string())
        .output()
        .expect("run sadr")
}

#[test]
fn outputs_are_the_same_bytes_whatever_the_number_of_threads() {
    let dir = tmp("threads");
    let mut rng = 0x5AD2u64;
    let mut next = || {
        rng = rng
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    let text: String = (0..400)
        .map(|_| format!("{} {}\n", next(), next()))
        .collect();
    let pts = write(&dir, "pts.txt", &text);
    let poly = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/domains/key.poly");
    let runs: Vec<Vec<&str>> = vec![
        vec!["triangulate", &pts, "--json"],
        vec!["stability", &pts, "--json"],
        vec!["free-region", &pts, "--node", "17", "--json"],
        vec![
            "relocate", &pts, "--node", "17", "--method", "lec", "--json",
        ],
        vec![
            "study",
            "stability",
            "--sets",
            "2",
            "--points",
            "60",
            "--json",
        ],
        vec!["study", "thesis-tables"],
    ];
    for args in &runs {
        let (one, two) = (sadr_threads(args, 1), sadr_threads(args, 2));
        assert!(
            one.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&one.stderr)
        );
        assert!(
            one.stdout == two.stdout,
            "{args:?}: the output differs between 1 and 2 threads"
        );
    }
    // Refinement and the corpus: the files written.
    let files = |threads: usize| -> Vec<Vec<u8>> {
        let out = dir.join(format!("t{threads}"));
        let prefix = out.join("mesh");
        std::fs::create_dir_all(&out).expect("dir");
        let o = sadr_threads(
            &[
                "refine",
                poly,
                "--algorithm",
                "stable",
                "--min-angle",
                "30",
                // 1.2·10⁵ vertices: the smoothing's sweeps, the polish's
                // first round and its 1.5·10³ slides run as two runs at
                // once (`refine::apart`).
                "--max-area",
                "5e-6",
                "-o",
                prefix.to_str().expect("p"),
            ],
            threads,
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let c = out.join("corpus");
        let o = sadr_threads(
            &[
                "corpus",
                "generate",
                "--out",
                c.to_str().expect("p"),
                "--families",
                "uniform-f64,stability",
                "--quiet",
            ],
            threads,
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        [
            "mesh.node",
            "mesh.ele",
            "corpus/manifest.json",
            "corpus/cases/uniform-f64/n300-s1.json",
        ]
        .iter()
        .map(|f| std::fs::read(out.join(f)).expect("written"))
        .collect()
    };
    assert!(
        files(1) == files(2),
        "refine or corpus files differ between 1 and 2 threads"
    );
}

#[test]
fn standard_output_that_cannot_be_written_is_an_error_not_a_panic() {
    let dir = tmp("stdout-full");
    let pts = write(&dir, "pts.txt", "0 0\n1 0\n0 1\n1 1\n0.5 0.25\n");
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let o = Command::new(env!("CARGO_BIN_EXE_sadr"))
        .args(["triangulate", &pts, "--json"])
        .stdout(full)
        .stderr(Stdio::piped())
        .output()
        .expect("run sadr");
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with("sadr: error: cannot write to standard output: No space left on device"),
        "{err}"
    );
    assert!(!err.contains("internal error"), "{err}");
}

#[test]
fn options_an_algorithm_does_not_use_are_refused() {
    let dir = tmp("iterative-area");
    let pts = write(&dir, "pts.txt", "0 0\n1 0\n0 1\n1 1\n0.5 0.25\n");
    let o = sadr(
        &["refine", &pts, "--algorithm", "cg", "--max-area", "0.1"],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--max-area and --budget apply to ruppert"));
}

#[test]
fn relocate_refuses_a_domain() {
    let l = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/domains/l-shape.poly");
    let o = sadr(&["relocate", l, "--node", "0", "--json"], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("relocate takes a point set"));
    assert!(o.stdout.is_empty());
}

#[test]
fn triangulate_writes_the_voronoi_diagram() {
    let dir = tmp("voronoi");
    let input = dir.join("grid.txt");
    // A 3 x 3 integer grid: 4 cells, each with two cocircular triangles
    // whose circumcentres coincide: 4 Voronoi vertices, exactly.
    std::fs::write(&input, "0 0\n1 0\n2 0\n0 1\n1 1\n2 1\n0 2\n1 2\n2 2\n").unwrap();
    let json_path = dir.join("v.json");
    let svg_path = dir.join("v.svg");
    for p in [&json_path, &svg_path] {
        let o = sadr(
            &[
                "triangulate",
                input.to_str().unwrap(),
                "--voronoi",
                p.to_str().unwrap(),
            ],
            None,
        );
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
    let mut xs: Vec<(String, String)> = v["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            (
                p["x"].as_str().unwrap().to_string(),
                p["y"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    xs.sort();
    let half = |a: &str, b: &str| (a.to_string(), b.to_string());
    assert_eq!(
        xs,
        vec![
            half("1/2", "1/2"),
            half("1/2", "3/2"),
            half("3/2", "1/2"),
            half("3/2", "3/2")
        ]
    );
    let edges = v["edges"].as_array().unwrap();
    assert_eq!(edges.iter().filter(|e| e.get("to").is_some()).count(), 4);
    assert_eq!(
        edges
            .iter()
            .filter(|e| e.get("direction").is_some())
            .count(),
        8
    );
    assert!(std::fs::read_to_string(&svg_path)
        .unwrap()
        .starts_with("<svg"));
    let o = sadr(
        &[
            "triangulate",
            input.to_str().unwrap(),
            "--voronoi",
            dir.join("v.txt").to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains(".svg or .json"));
}

#[test]
fn an_empty_domain_and_a_hole_point_on_a_segment_are_errors() {
    let dir = tmp("empty-domain");
    let square = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n";
    let emptied = write(&dir, "emptied.poly", &format!("{square}1\n1 0.5 0.5\n"));
    let on_segment = write(&dir, "on-segment.poly", &format!("{square}1\n1 1/2 0\n"));
    let at_corner = write(&dir, "at-corner.poly", &format!("{square}1\n1 1 1\n"));
    let out = dir.join("out").to_string_lossy().to_string();
    for (file, says) in [
        (
            &emptied,
            "the domain is empty: the hole point removes every triangle",
        ),
        (&on_segment, "hole 1 at (0.5, 0) lies on a segment"),
        (&at_corner, "hole 1 at (1, 1) lies on a segment"),
    ] {
        for args in [
            vec!["triangulate", file.as_str(), "-o", &out],
            vec![
                "refine",
                file.as_str(),
                "--algorithm",
                "ruppert",
                "-o",
                &out,
            ],
            vec!["refine", file.as_str(), "--algorithm", "stable", "-o", &out],
        ] {
            let o = sadr(&args, None);
            assert_eq!(o.status.code(), Some(1), "{args:?}");
            assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
            assert!(!dir.join("out.node").exists(), "{args:?} wrote a file");
        }
    }
    // A hole point strictly inside a hole still works.
    let framed = write(
        &dir,
        "framed.poly",
        "8 2 0 0\n1 0 0\n2 3 0\n3 3 3\n4 0 3\n5 1 1\n6 2 1\n7 2 2\n8 1 2\n8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n1\n1 1.5 1.5\n",
    );
    let o = sadr(&["triangulate", &framed, "--json"], None);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    assert_eq!(v["triangles"].as_array().map(|t| t.len()), Some(8));
    // An infinite area bound is named as such.
    let o = sadr(
        &[
            "refine",
            &framed,
            "--algorithm",
            "ruppert",
            "--max-area",
            "inf",
            "-o",
            &out,
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--max-area must be a finite positive area, got inf"));
}

#[test]
fn long_runs_report_one_line_per_phase_or_nothing_when_quiet() {
    let key = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/domains/key.poly");
    let dir = tmp("progress");
    let out = dir.join("m").to_string_lossy().to_string();
    let args = [
        "refine",
        key,
        "--algorithm",
        "stable",
        "--max-area",
        "1e-3",
        "-o",
        &out,
    ];
    // Standard error is a pipe here: one line per phase, no bar.
    let o = sadr(&args, None);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    let phases: Vec<&str> = err.lines().filter(|l| l.starts_with("refine: ")).collect();
    assert_eq!(
        phases
            .iter()
            .map(|l| l.split(" (").next().unwrap())
            .collect::<Vec<_>>(),
        [
            "refine: ruppert",
            "refine: lloyd",
            "refine: capped smoothing",
            "refine: repair",
            "refine: bounded smoothing",
            "refine: repair",
            "refine: polish"
        ],
        "{err}"
    );
    assert!(phases[1].ends_with("(14 steps)"), "{err}");
    assert!(!err.contains('\r'), "no bar drawn on a pipe");
    let mut quiet = args.to_vec();
    quiet.push("--quiet");
    let o = sadr(&quiet, None);
    assert!(o.status.success());
    assert!(
        stderr(&o).lines().all(|l| !l.starts_with("refine: ")),
        "{}",
        stderr(&o)
    );
    // --quiet is global: accepted after any command.
    let o = sadr(
        &[
            "study",
            "stability",
            "--sets",
            "1",
            "--points",
            "50",
            "--quiet",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("study stability:"), "{}", stderr(&o));
}

/// Ruppert with exact Steiner points reports the coordinates' size each
/// time it has doubled (from 1 MB), with the largest point and the limit;
/// `--quiet` keeps it silent.
#[test]
fn exact_ruppert_reports_the_coordinates_size_as_it_grows() {
    let key = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/domains/key.poly");
    let dir = tmp("exact-size");
    let out = dir.join("m").to_string_lossy().to_string();
    let args = [
        "refine",
        key,
        "--algorithm",
        "ruppert",
        "--exact",
        "--min-angle",
        "30",
        "--max-area",
        "3e-4",
        "-o",
        &out,
    ];
    let o = sadr(&args, None);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    let sizes: Vec<(f64, u64, u64)> = err
        .lines()
        .filter_map(|l| l.strip_prefix("refine: exact coordinates "))
        .map(|l| {
            let mb: f64 = l.split(' ').next().unwrap().parse().unwrap();
            let after: u64 = l
                .split("after ")
                .nth(1)
                .unwrap()
                .split(' ')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            let largest: u64 = l
                .split("largest point ")
                .nth(1)
                .unwrap()
                .split(' ')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            assert!(l.ends_with("the limit is 256 MB)"), "{l}");
            (mb, after, largest)
        })
        .collect();
    assert!(sizes.len() >= 3, "{err}");
    for (k, w) in sizes.windows(2).enumerate() {
        // Each line at the next doubling, later in the run, never smaller.
        assert!(
            w[1].0 >= 2.0 * w[0].0 * 0.99 && w[1].1 > w[0].1 && w[1].2 >= w[0].2,
            "line {k}: {err}"
        );
    }
    assert!((1.0..2.0).contains(&sizes[0].0), "{err}");
    let mut quiet = args.to_vec();
    quiet.push("--quiet");
    let o = sadr(&quiet, None);
    assert!(o.status.success());
    assert!(!stderr(&o).contains("exact coordinates"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(dir);
}

/// `stability` and `triangulate` announce their phases on a large input
/// (from `LARGE_INPUT` points) and stay silent below it; every `bench`
/// announces its phases (outside its timings); `--quiet` silences both.
#[test]
fn large_inputs_and_benchmarks_announce_their_phases() {
    let dir = tmp("phases");
    let big = dir.join("big.txt");
    let n = 100_000;
    let mut rng = sadr::mesh::order::SplitMix64(7);
    let text: String = (0..n)
        .map(|_| format!("{:?} {:?}\n", rng.next_f64(), rng.next_f64()))
        .collect();
    std::fs::write(&big, text).unwrap();
    let big = big.to_string_lossy().to_string();
    let out = dir.join("t").to_string_lossy().to_string();
    let o = sadr(&["stability", &big, "--json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), format!("stability: radii ({n} nodes)\n"));
    let o = sadr(&["triangulate", &big, "-o", &out], None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stderr(&o),
        format!("triangulate: triangulation ({n} points)\ntriangulate: output\n")
    );
    let o = sadr(&["stability", &big, "--json", "--quiet"], None);
    assert_eq!(stderr(&o), "");
    // Below the threshold: nothing on standard error.
    let small = dir.join("small.txt");
    std::fs::write(&small, "0 0\n1 0\n0 1\n1 1\n0.5 0.4\n").unwrap();
    let o = sadr(&["stability", small.to_str().unwrap()], None);
    assert!(o.status.success());
    assert_eq!(stderr(&o), "");
    let o = sadr(
        &["bench", "free-region", "--n", "2000", "--repeat", "2"],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stderr(&o),
        "bench free-region: triangulation and radii (3 runs)\nbench free-region: free regions (2 runs)\nbench free-region: tightening\n"
    );
    let o = sadr(&["bench", "relocate", "--n", "300", "--quiet"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
    let _ = std::fs::remove_dir_all(dir);
}
