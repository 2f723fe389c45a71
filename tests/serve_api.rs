//! The explorer's JSON API over HTTP: status codes, limits, bad bodies,
//! concurrent requests, the loopback-only Host check, and `sadr serve` as a
//! command (prints its URL, stops on Ctrl-C).

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// One HTTP request: the status and the body.
fn http(addr: &str, method: &str, path: &str, host: &str, body: &[u8]) -> (u16, String) {
    let mut s = TcpStream::connect(addr).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(120))).unwrap();
    let head = format!(
        "{method} {path} HTTP/1.0\r\nHost: {host}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).unwrap();
    let _ = s.write_all(body);
    let mut out = Vec::new();
    let _ = s.read_to_end(&mut out);
    let text = String::from_utf8_lossy(&out).to_string();
    let status = text
        .split_whitespace()
        .nth(1)
        .and_then(|c| c.parse().ok())
        .unwrap_or(0);
    let body = text.split("\r\n\r\n").nth(1).unwrap_or("").to_string();
    (status, body)
}

struct Server {
    running: Option<sadr::serve::Running>,
    addr: String,
}

impl Server {
    fn start() -> Server {
        let running = sadr::serve::start(0, json!({"scene": null})).expect("server starts");
        let addr = running.addr.to_string();
        Server {
            running: Some(running),
            addr,
        }
    }
    /// A server whose requests may take at most `limit`.
    fn with_limit(limit: Duration) -> Server {
        let running =
            sadr::serve::start_with(0, json!({"scene": null}), limit).expect("server starts");
        let addr = running.addr.to_string();
        Server {
            running: Some(running),
            addr,
        }
    }
    fn post(&self, name: &str, body: &Value) -> (u16, Value) {
        let (status, text) = http(
            &self.addr,
            "POST",
            &format!("/api/{name}"),
            &self.addr,
            body.to_string().as_bytes(),
        );
        (
            status,
            serde_json::from_str(&text)
                .unwrap_or_else(|e| panic!("{name}: not JSON ({e}): {text}")),
        )
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(r) = self.running.take() {
            r.stop();
        }
    }
}

fn square_scene() -> Value {
    json!({"points": [[0, 0], [1, 0], [0, 1], [1, 1], ["1/2", "1/3"]]})
}

#[test]
fn the_page_and_its_files_are_served_from_the_binary() {
    let s = Server::start();
    let (status, page) = http(&s.addr, "GET", "/", &s.addr, b"");
    assert_eq!(status, 200);
    assert!(page.contains("<script src=\"/app.js\">") && page.contains("Table 4.2"));
    // Offline: no address outside the server.
    for path in ["/", "/app.js", "/app.css"] {
        let (st, text) = http(&s.addr, "GET", path, &s.addr, b"");
        assert_eq!(st, 200, "{path}");
        for outside in [
            "src=\"http",
            "href=\"http",
            "url(http",
            "fetch('http",
            "import ",
        ] {
            assert!(
                !text.contains(outside),
                "{path} loads from outside: {outside}"
            );
        }
    }
    let (st, v) = http(&s.addr, "GET", "/api/initial", &s.addr, b"");
    assert_eq!((st, v.as_str()), (200, r#"{"scene":null}"#));
    let (st, _) = http(&s.addr, "GET", "/nothing", &s.addr, b"");
    assert_eq!(st, 404);
}

#[test]
fn status_codes_and_error_bodies() {
    let s = Server::start();
    let (st, text) = http(&s.addr, "POST", "/api/mesh", &s.addr, b"{not json");
    assert_eq!(st, 400);
    assert!(text.contains("not JSON"), "{text}");
    let (st, v) = s.post("nosuch", &json!({}));
    assert_eq!(st, 404);
    assert!(v["error"].as_str().unwrap().contains("nosuch"));
    let (st, v) = s.post("mesh", &json!({"scene": {"points": [[0, 0], ["x", 1]]}}));
    assert_eq!(st, 400, "{v}");
    let (st, v) = s.post(
        "mesh",
        &json!({"scene": {"points": [[0, 0], [1, 1], [2, 2]]}}),
    );
    assert_eq!(st, 400, "collinear points: {v}");
    let (st, v) = s.post("node", &json!({"scene": square_scene(), "node": 9}));
    assert_eq!(st, 400);
    assert!(
        v["error"].as_str().unwrap().contains("does not exist"),
        "{v}"
    );
    // Impossible refinements are refused before they start.
    let (st, v) = s.post(
        "refine",
        &json!({"scene": square_scene(), "algorithm": "ruppert", "max_area": 1e-300}),
    );
    assert_eq!(st, 422, "{v}");
    let (st, v) = s.post(
        "refine",
        &json!({"scene": square_scene(), "algorithm": "ruppert", "min_angle": 60}),
    );
    assert_eq!(st, 422, "{v}");
    let (st, _) = s.post(
        "refine",
        &json!({"scene": square_scene(), "algorithm": "cg", "iterations": 9}),
    );
    assert_eq!(st, 422);
    // A body above the limit is refused from its Content-Length alone.
    let mut c = TcpStream::connect(&s.addr).unwrap();
    let head = format!(
        "POST /api/mesh HTTP/1.1\r\nHost: {}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        s.addr,
        sadr::serve::MAX_BODY + 1
    );
    c.write_all(head.as_bytes()).unwrap();
    let mut out = String::new();
    let _ = c.read_to_string(&mut out);
    assert!(out.starts_with("HTTP/1.1 413"), "{out}");
}

#[test]
fn only_loopback_names_are_answered() {
    let s = Server::start();
    let (st, _) = http(&s.addr, "GET", "/", "evil.example:80", b"");
    assert_eq!(st, 403);
    let port = s.addr.rsplit(':').next().unwrap();
    let (st, _) = http(&s.addr, "GET", "/", &format!("localhost:{port}"), b"");
    assert_eq!(st, 200);
}

#[test]
fn mesh_layers_are_the_kernels() {
    let s = Server::start();
    let (st, m) = s.post(
        "mesh",
        &json!({"scene": square_scene(), "layers": {"circumcircles": true, "encroached": true, "skinny": 20, "voronoi": true, "quad": true}}),
    );
    assert_eq!(st, 200, "{m}");
    let c = &m["counts"];
    assert_eq!(
        (c["points"].as_u64(), c["triangles"].as_u64()),
        (Some(5), Some(4))
    );
    assert_eq!(c["circumcircles"], 4);
    assert_eq!(c["quads"], 12);
    // (1/2, 1/3) is inside the diametral circle of the bottom edge only.
    assert_eq!(m["encroached"], json!([[0, 1]]));
    assert_eq!(c["voronoi_vertices"], 4);
    // An exact origin: coordinates relative to it, rounded once.
    let (_, m) = s.post("mesh", &json!({"scene": {"points": [["0.5", "0.5"], ["0.5000000000000000000001", "0.5"], ["0.5", "0.5000000000000000000001"]]}, "origin": ["0.5", "0.5"]}));
    assert_eq!(m["xy"][1], json!([1e-22, 0.0]));
    assert_eq!(m["origin"], json!(["0.5", "0.5"]));
}

#[test]
fn drag_inside_keeps_the_triangles_and_outside_names_the_constraint() {
    let s = Server::start();
    let (_, inside) = s.post(
        "drag",
        &json!({"scene": square_scene(), "node": 4, "to": ["0.5", "0.4"]}),
    );
    assert_eq!(inside["same"], true, "{inside}");
    assert_eq!(inside["in_region"], true);
    assert_eq!(inside["broken"], json!([]));
    // Beyond the top edge of the square: a hull constraint breaks.
    let (_, out) = s.post("drag", &json!({"scene": square_scene(), "node": 4, "to": {"origin": ["0.5", "1"], "offset": ["0", "0.25"]}}));
    assert_eq!(out["same"], false, "{out}");
    assert_eq!(out["in_region"], false);
    assert!(!out["broken"].as_array().unwrap().is_empty(), "{out}");
    assert_eq!(out["scene"]["points"][4], json!(["0.5", "1.25"]));
}

#[test]
fn edits_split_exactly() {
    let s = Server::start();
    let (_, r) = s.post(
        "edit",
        &json!({"scene": square_scene(), "op": "split_triangle_cg", "at": ["0.5", "0.1"]}),
    );
    // The triangle (0,0) (1,0) (1/2,1/3): centroid (1/2, 1/9).
    assert_eq!(r["scene"]["points"][5], json!(["0.5", "1/9"]));
    let (_, r) = s.post(
        "edit",
        &json!({"scene": square_scene(), "op": "split_segment", "at": ["0.5", "-0.01"]}),
    );
    assert_eq!(r["scene"]["points"][5], json!(["0.5", "0"]));
    let (_, r) = s.post(
        "edit",
        &json!({"scene": square_scene(), "op": "delete", "node": 0}),
    );
    assert_eq!(r["scene"]["points"].as_array().unwrap().len(), 4);
    // Refine triangle: the circumcentre of (0,0) (1,0) (1/2,1/3) lies below
    // the square, encroaching the bottom edge: the edge is split instead.
    let (_, r) = s.post(
        "edit",
        &json!({"scene": square_scene(), "op": "refine_triangle", "at": ["0.5", "0.1"]}),
    );
    assert_eq!(r["scene"]["points"][5], json!(["0.5", "0"]));
}

#[test]
fn relocation_certificate_checks_and_a_tampered_one_fails() {
    let s = Server::start();
    let (_, p) = s.post("preset", &json!({"name": "ten"}));
    let scene = &p["scene"];
    let (st, r) = s.post(
        "relocate",
        &json!({"scene": scene, "node": 9, "method": "cg"}),
    );
    assert_eq!(st, 200, "{r}");
    assert_eq!(r["moves"][0]["moved"], true);
    let cert = r["certificate"].clone();
    let (_, c) = s.post("check", &json!({"certificate": cert.to_string()}));
    assert_eq!(c["holds"], true, "{c}");
    let mut bad = cert.clone();
    bad["target"] = json!(["100", "100"]);
    let (_, c) = s.post("check", &json!({"certificate": bad.to_string()}));
    assert_eq!(c["holds"], false, "{c}");
    let (st, _) = s.post("check", &json!({"certificate": "{}"}));
    assert_eq!(st, 400);
}

#[test]
fn player_steps_are_prefixes_of_the_run() {
    let s = Server::start();
    let (_, p) = s.post("preset", &json!({"name": "ten"}));
    let scene = &p["scene"];
    let (_, full) = s.post(
        "refine",
        &json!({"scene": scene, "algorithm": "ruppert", "min_angle": 25}),
    );
    let total = full["steiner_points"].as_u64().unwrap();
    assert!(total >= 3, "{full}");
    let (_, two) = s.post(
        "refine",
        &json!({"scene": scene, "algorithm": "ruppert", "min_angle": 25, "step": 2}),
    );
    assert_eq!(two["step"], 2);
    assert_eq!(two["done"], false);
    let next = &two["next"];
    assert!(next["why"].as_str().unwrap().starts_with("split"), "{next}");
    // The next point is the third Steiner point of the whole run.
    let (_, three) = s.post(
        "refine",
        &json!({"scene": scene, "algorithm": "ruppert", "min_angle": 25, "step": 3}),
    );
    let third: Vec<f64> = three["scene"]["points"].as_array().unwrap()[12]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| {
            let s = v.as_str().unwrap();
            match s.split_once('/') {
                Some((a, b)) => a.parse::<f64>().unwrap() / b.parse::<f64>().unwrap(),
                None => s.parse().unwrap(),
            }
        })
        .collect();
    let np: Vec<f64> = next["point"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(third, np);
    let (_, last) = s.post(
        "refine",
        &json!({"scene": scene, "algorithm": "ruppert", "min_angle": 25, "step": total}),
    );
    assert_eq!(last["done"], true);
    assert_eq!(
        last["scene"]["points"].as_array().unwrap().len(),
        full["scene"]["points"].as_array().unwrap().len()
    );
}

#[test]
fn the_stable_player_goes_on_stage_by_stage_to_the_whole_run() {
    let s = Server::start();
    let request = |algorithm: &str, step: Option<u64>| {
        let mut b = json!({
            "scene": {"points": [[0, 0], [1, 0], [1, 1], [0, 1]], "segments": [[0, 1], [1, 2], [2, 3], [3, 0]]},
            "algorithm": algorithm, "min_angle": 30, "max_area": 0.01,
        });
        if let Some(k) = step {
            b["step"] = json!(k);
        }
        s.post("refine", &b).1
    };
    let inserted = request("ruppert", None)["steiner_points"].as_u64().unwrap();
    let whole = request("stable", None);
    // Ruppert's last insertion: not done, the next step is the first later stage.
    let last = request("stable", Some(inserted));
    assert_eq!(last["stage"], "ruppert", "{last}");
    assert_eq!(last["done"], false);
    assert_eq!(last["next"]["stage"], "slack points");
    let stages = [
        "slack points",
        "smoothing",
        "capped smoothing",
        "repair",
        "bounded smoothing",
        "final repair",
        "polish",
    ];
    let mut zero = Vec::new();
    for (j, name) in stages.iter().enumerate() {
        let k = inserted + j as u64 + 1;
        let r = request("stable", Some(k));
        assert_eq!(r["stage"], *name, "{r}");
        assert_eq!(r["step"], k);
        assert_eq!(r["done"], j + 1 == stages.len());
        assert_eq!(
            r["next"]["stage"],
            stages.get(j + 1).map_or(Value::Null, |n| json!(n))
        );
        zero.push(r["stability"]["zero"].as_u64().unwrap());
        if j + 1 == stages.len() {
            // The player's last step is the whole run's mesh.
            assert_eq!(r["scene"]["points"], whole["scene"]["points"]);
            assert_eq!(r["steiner_points"], whole["steiner_points"]);
            assert!(r["stability"]["median"].as_f64().unwrap() > 0.3, "{r}");
        }
    }
    // Ruppert's grid: nodes at rho = 0 before the smoothing, none after the polish.
    assert!(zero[0] > 0, "{zero:?}");
    assert_eq!(zero[stages.len() - 1], 0, "{zero:?}");
    // Steps past the end stay at the end.
    assert_eq!(request("stable", Some(inserted + 50))["stage"], "polish");
}

#[test]
fn a_request_past_the_time_limit_is_answered_with_an_error() {
    let s = Server::with_limit(Duration::from_millis(150));
    let (_, p) = s.post("preset", &json!({"name": "random", "n": 2000, "seed": 3}));
    let body =
        json!({"scene": p["scene"], "algorithm": "stable", "min_angle": 28, "max_area": 1.2e-5});
    let t = Instant::now();
    let (st, e) = s.post("refine", &body);
    assert_eq!(st, 503, "{e}");
    assert!(
        e["error"]
            .as_str()
            .unwrap()
            .contains("took more than 0.15 s"),
        "{e}"
    );
    assert!(t.elapsed() < Duration::from_secs(2), "{:?}", t.elapsed());
    // A quick call is still answered.
    let (st, _) = s.post("preset", &json!({"name": "five"}));
    assert_eq!(st, 200);
}

#[test]
fn concurrent_requests_are_answered_while_a_refinement_runs() {
    let s = Server::start();
    let (_, p) = s.post("preset", &json!({"name": "random", "n": 2000, "seed": 3}));
    let scene = p["scene"].clone();
    let addr = s.addr.clone();
    let long = std::thread::spawn(move || {
        let body =
            json!({"scene": scene, "algorithm": "stable", "min_angle": 28, "max_area": 2e-5});
        let t = Instant::now();
        let (st, _) = http(
            &addr,
            "POST",
            "/api/refine",
            &addr,
            body.to_string().as_bytes(),
        );
        (st, t.elapsed())
    });
    std::thread::sleep(Duration::from_millis(200));
    let t = Instant::now();
    let handles: Vec<_> = (0..6)
        .map(|_| {
            let addr = s.addr.clone();
            std::thread::spawn(move || {
                let body = json!({"scene": square_scene()});
                http(
                    &addr,
                    "POST",
                    "/api/mesh",
                    &addr,
                    body.to_string().as_bytes(),
                )
                .0
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), 200);
    }
    let small = t.elapsed();
    let (st, long_time) = long.join().unwrap();
    assert_eq!(st, 200);
    assert!(
        small < long_time,
        "small requests waited for the refinement ({small:?} vs {long_time:?})"
    );
}

#[test]
fn sadr_serve_prints_its_url_reads_its_input_and_stops_on_ctrl_c() {
    let dir = std::env::temp_dir().join(format!("sadr-serve-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("pts.txt");
    std::fs::write(&input, "0 0\n1 0\n0 1\n0.25 0.25\n").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_sadr"))
        .args(["serve", input.to_str().unwrap(), "--port", "0"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let url = line.trim();
    assert!(
        url.starts_with("http://127.0.0.1:") && url.ends_with('/'),
        "{url}"
    );
    let addr = url.trim_start_matches("http://").trim_end_matches('/');
    let (st, v) = http(addr, "GET", "/api/initial", addr, b"");
    assert_eq!(st, 200);
    let v: Value = serde_json::from_str(&v).unwrap();
    assert_eq!(v["scene"]["points"][3], json!(["0.25", "0.25"]));
    assert_eq!(v["name"], "pts.txt");
    unsafe_sigint(child.id());
    let status = child.wait().unwrap();
    assert!(status.success(), "{status:?}");
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    assert!(err.contains("stopped"), "{err}");
    // A bad input is an error before anything is served.
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "0 0\n1 nope\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sadr"))
        .args(["serve", bad.to_str().unwrap(), "--port", "0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.txt"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Sends SIGINT (Ctrl-C) with the `kill` command.
fn unsafe_sigint(pid: u32) {
    let st = Command::new("kill")
        .args(["-INT", &pid.to_string()])
        .status()
        .unwrap();
    assert!(st.success());
}

#[test]
fn a_started_drag_is_decided_by_the_free_region_inside_and_by_triangulation_outside() {
    let s = Server::start();
    let (st, d) = s.post("drag_start", &json!({"scene": square_scene(), "node": 4}));
    assert_eq!(st, 200, "{d}");
    let token = d["token"].clone();
    let (_, inside) = s.post("drag", &json!({"token": token, "to": ["0.5", "0.4"]}));
    assert_eq!(inside["same"], true, "{inside}");
    assert_eq!(inside["decided_by"], "free region");
    assert_eq!(inside["moved"], json!(["0.5", "0.4"]));
    assert!(inside.get("mesh").is_none());
    // The kernel's claim checked: the moved set's triangulation is the same.
    let (_, check) = s.post(
        "drag",
        &json!({"scene": square_scene(), "node": 4, "to": ["0.5", "0.4"]}),
    );
    assert_eq!(check["same"], true);
    let (_, out) = s.post("drag", &json!({"token": token, "to": ["0.5", "1.25"]}));
    assert_eq!(out["same"], false);
    assert_eq!(out["decided_by"], "triangulation");
    assert!(out["mesh"]["triangles"].is_array());
    assert_eq!(out["moved"], json!(["0.5", "1.25"]));
    // Outside R the kept triangulation with the node moved (removed and
    // inserted again) is the moved set's: the same mesh as a new one.
    let (_, p) = s.post("preset", &json!({"name": "random", "n": 300, "seed": 5}));
    let scene = &p["scene"];
    let (_, m) = s.post("mesh", &json!({"scene": scene}));
    let hull = m["hull"].as_array().unwrap();
    let node = (0..300u64).find(|v| !hull.contains(&json!(v))).unwrap();
    let (_, d) = s.post("drag_start", &json!({"scene": scene, "node": node}));
    // Its certified stability radius, the node view's.
    let (_, view) = s.post("node", &json!({"scene": scene, "node": node}));
    assert_eq!(d["rho"], view["stability_radius"], "{view}");
    assert!(d["rho"][0].as_f64().unwrap() > 0.0);
    let sorted = |m: &Value| {
        let mut t: Vec<Vec<u64>> = m["mesh"]["triangles"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| {
                let mut v: Vec<u64> = t
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_u64().unwrap())
                    .collect();
                let k = (0..3).min_by_key(|&k| v[k]).unwrap();
                v.rotate_left(k);
                v
            })
            .collect();
        t.sort();
        t
    };
    for to in [["0.3", "0.7"], ["0.91", "0.05"], ["1.5", "-0.25"]] {
        let (_, kept) = s.post("drag", &json!({"token": d["token"], "to": to}));
        let (_, fresh) = s.post("drag", &json!({"scene": scene, "node": node, "to": to}));
        assert_eq!(kept["decided_by"], "triangulation", "{kept}");
        assert_eq!(kept["same"], fresh["same"]);
        assert_eq!(kept["broken"], fresh["broken"]);
        assert_eq!(sorted(&kept), sorted(&fresh), "{to:?}");
        assert_eq!(kept["mesh"]["xy"], fresh["mesh"]["xy"]);
    }
    let (st, e) = s.post("drag", &json!({"token": 999_999_999, "to": ["0", "0"]}));
    assert_eq!(st, 400);
    assert!(e["error"].as_str().unwrap().contains("drag_start"), "{e}");
}

/// The feature presets select a node that has the feature: the pinch
/// preset's node has a pinch vertex and two components, the tangent
/// preset's an interior node whose boundary passes between two tangent
/// curves (computed again from the scene's points by the library).
#[test]
fn the_pinch_and_tangent_presets_select_a_node_with_the_feature() {
    use sadr::stability::shape::{pinch_vertices, tangent_joins};
    use sadr::stability::{free_region, RegionKind};
    let s = Server::start();
    for name in ["pinch", "tangent"] {
        let (st, p) = s.post("preset", &json!({"name": name}));
        assert_eq!(st, 200, "{p}");
        let points: Vec<sadr::geom::Point> = p["scene"]["points"]
            .as_array()
            .expect("points")
            .iter()
            .map(|q| {
                let r = |v: &Value| {
                    sadr::exact::parse_rational(v.as_str().expect("s")).expect("rational")
                };
                sadr::geom::Point::new(r(&q[0]), r(&q[1]))
            })
            .collect();
        let t = sadr::corpus::reference::triangulate(&points).expect("triangulates");
        let v = p["select"].as_u64().expect("a node") as u32;
        let f = free_region(&t, v, RegionKind::Free).expect("a region");
        assert!(!f.p_on_boundary, "{name}");
        if name == "pinch" {
            assert_eq!(pinch_vertices(&f).len(), 1);
            assert_eq!(f.components, 2);
        } else {
            assert_eq!(f.kind, sadr::stability::constraints::NodeKind::Interior);
            assert!(!tangent_joins(&f).is_empty());
        }
    }
}

#[test]
fn a_port_in_use_is_a_listen_error_naming_it() {
    let s = Server::start();
    let port = s.running.as_ref().expect("running").addr.port();
    let e = match sadr::serve::start(port, json!({"scene": null})) {
        Ok(_) => panic!("a second server on port {port} started"),
        Err(e) => e,
    };
    assert_eq!(e.port, port);
    assert_eq!(e.cause.kind(), std::io::ErrorKind::AddrInUse, "{e}");
    assert!(
        e.to_string()
            .starts_with(&format!("cannot listen on 127.0.0.1:{port}: ")),
        "{e}"
    );
}
