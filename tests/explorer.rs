//! The explorer in a real browser: headless Chromium driven through
//! chromedriver (WebDriver, `fantoccini`), clicking and dragging like a
//! user, and every count and number on the page compared with the kernel's
//! own answer (the library, or the `sadr` command).
//!
//! Needs Debian's `chromium` and `chromium-driver`. Without them the tests
//! skip with a message, unless `SADR_REQUIRE_BROWSER=1` (set by `.ci/run`)
//! makes their absence a failure. Screenshots of the main views are
//! written to `target/explorer-screenshots/` (or `$SADR_SCREENSHOTS`).
//!
//! `cargo test --release --test explorer -- --ignored --nocapture bench`
//! measures the drag feedback and the first paint (`docs/explorer.md`).

use fantoccini::actions::{InputSource, MouseActions, PointerAction, MOUSE_BUTTON_LEFT};
use fantoccini::{Client, ClientBuilder, Locator};
use serde_json::{json, Value};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// One browser at a time: the machine has two cores.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

fn driver_path() -> String {
    std::env::var("CHROMEDRIVER").unwrap_or_else(|_| CHROMEDRIVER.to_string())
}

/// Whether the browser tests can run here; panics when they must.
fn available() -> bool {
    let there =
        std::path::Path::new(CHROMIUM).exists() && std::path::Path::new(&driver_path()).exists();
    if !there {
        if std::env::var("SADR_REQUIRE_BROWSER").is_ok_and(|v| v == "1") {
            panic!("SADR_REQUIRE_BROWSER=1 but {CHROMIUM} or {} is missing (apt-get install chromium chromium-driver)", driver_path());
        }
        eprintln!(
            "skipped: no {CHROMIUM} and {} (apt-get install chromium chromium-driver)",
            driver_path()
        );
    }
    there
}

/// A press at (x, y), then `rest`.
fn press_at(x: f64, y: f64, rest: Vec<PointerAction>) -> Vec<PointerAction> {
    let mut v = vec![
        PointerAction::MoveTo {
            duration: None,
            x: x.round(),
            y: y.round(),
        },
        PointerAction::Down {
            button: MOUSE_BUTTON_LEFT,
        },
    ];
    v.extend(rest);
    v
}

/// A relative pointer move.
fn by(x: f64, y: f64) -> PointerAction {
    PointerAction::MoveBy {
        duration: None,
        x,
        y,
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// chromedriver on a loopback port, in a process group of its own with
/// the browser it starts: the whole group is killed on drop, also when a
/// test fails (killing chromedriver alone leaves Chromium running).
struct Driver(Child, PathBuf);

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = Command::new("kill")
            .args(["-KILL", "--", &format!("-{}", self.0.id())])
            .status();
        let _ = self.0.kill();
        let _ = self.0.wait();
        let _ = std::fs::remove_dir_all(&self.1);
    }
}

struct Page {
    c: Client,
    url: String,
    _server: sadr::serve::Running,
    _driver: Driver,
}

async fn open() -> Page {
    let server = sadr::serve::start(0, json!({"scene": null})).expect("server");
    let url = server.url();
    let port = free_port();
    use std::os::unix::process::CommandExt;
    let child = Command::new(driver_path())
        .arg(format!("--port={port}"))
        .process_group(0)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("chromedriver starts");
    let profile = std::env::temp_dir().join(format!("sadr-chromium-{}-{port}", std::process::id()));
    let driver = Driver(child, profile.clone());
    let caps: serde_json::Map<String, Value> = serde_json::from_value(json!({
        "goog:chromeOptions": {
            "binary": CHROMIUM,
            "args": ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--disable-quic", "--no-first-run", "--disable-background-networking",
                     "--disable-component-update", "--disable-sync", "--window-size=1400,900",
                     format!("--user-data-dir={}", profile.display())],
        }
    }))
    .unwrap();
    let started = Instant::now();
    let c = loop {
        let mut b = ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new());
        b.capabilities(caps.clone());
        match b.connect(&format!("http://127.0.0.1:{port}")).await {
            Ok(c) => break c,
            Err(e) if started.elapsed() < Duration::from_secs(30) => {
                let _ = e;
                tokio::time::sleep(Duration::from_millis(200)).await;
            }
            Err(e) => panic!("chromedriver does not answer: {e}"),
        }
    };
    c.set_window_size(1400, 900).await.unwrap();
    let page = Page {
        c,
        url,
        _server: server,
        _driver: driver,
    };
    page.goto("").await;
    page
}

impl Page {
    async fn goto(&self, hash: &str) {
        self.c.goto(&format!("{}{hash}", self.url)).await.unwrap();
        self.c
            .execute_async("const done = arguments[arguments.length - 1]; window.sadrReady.then(() => done(true));", vec![])
            .await
            .unwrap();
        self.idle().await;
    }

    /// Waits until no request is in flight (twice in a row, a frame apart).
    async fn idle(&self) {
        let started = Instant::now();
        let mut quiet = 0;
        while quiet < 2 {
            tokio::time::sleep(Duration::from_millis(40)).await;
            let idle = self
                .js("return window.sadrIdle ? window.sadrIdle() : false")
                .await;
            quiet = if idle == json!(true) { quiet + 1 } else { 0 };
            assert!(
                started.elapsed() < Duration::from_secs(120),
                "the page never became idle"
            );
        }
    }

    async fn js(&self, script: &str) -> Value {
        self.c
            .execute(script, vec![])
            .await
            .unwrap_or_else(|e| panic!("{script}: {e}"))
    }

    async fn count(&self, css: &str) -> usize {
        self.c.find_all(Locator::Css(css)).await.unwrap().len()
    }

    async fn click(&self, css: &str) {
        self.c
            .find(Locator::Css(css))
            .await
            .unwrap_or_else(|e| panic!("{css}: {e}"))
            .click()
            .await
            .unwrap();
        self.idle().await;
    }

    async fn text(&self, css: &str) -> String {
        self.c
            .find(Locator::Css(css))
            .await
            .unwrap_or_else(|e| panic!("{css}: {e}"))
            .text()
            .await
            .unwrap()
    }

    async fn set_value(&self, css: &str, value: &str) {
        let e = self.c.find(Locator::Css(css)).await.unwrap();
        e.clear().await.unwrap();
        e.send_keys(value).await.unwrap();
    }

    /// Chooses a file in a file input, as a user does, and waits.
    async fn upload(&self, css: &str, path: &std::path::Path) {
        let input = self.c.find(Locator::Css(css)).await.unwrap();
        input.send_keys(path.to_str().unwrap()).await.unwrap();
        self.idle().await;
    }

    async fn scene(&self) -> Value {
        self.js("return window.sadr.scene").await
    }

    /// The viewport position of a world point (relative to the view's origin).
    async fn screen_of(&self, xy: [f64; 2]) -> (f64, f64) {
        let v = self
            .c
            .execute(
                "const r = document.getElementById('stage').getBoundingClientRect(); const p = toScreen(arguments[0]); return [r.left + p[0], r.top + p[1]];",
                vec![json!(xy)],
            )
            .await
            .unwrap();
        (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
    }

    async fn node_screen(&self, v: usize) -> (f64, f64) {
        let xy = self.js(&format!("return window.sadr.mesh.xy[{v}]")).await;
        self.screen_of([xy[0].as_f64().unwrap(), xy[1].as_f64().unwrap()])
            .await
    }

    async fn mouse(&self, steps: Vec<PointerAction>) {
        let mut m = MouseActions::new("mouse".into());
        for s in steps {
            m = m.then(s);
        }
        self.c.perform_actions(m).await.unwrap();
    }

    async fn click_at(&self, (x, y): (f64, f64)) {
        self.mouse(press_at(
            x,
            y,
            vec![PointerAction::Up {
                button: MOUSE_BUTTON_LEFT,
            }],
        ))
        .await;
        self.idle().await;
    }

    async fn screenshot(&self, name: &str) {
        let dir = std::env::var("SADR_SCREENSHOTS")
            .map(PathBuf::from)
            .unwrap_or_else(|_| {
                PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/explorer-screenshots")
            });
        std::fs::create_dir_all(&dir).unwrap();
        let png = self.c.screenshot().await.unwrap();
        std::fs::write(dir.join(format!("{name}.png")), png).unwrap();
    }

    async fn preset(&self, name: &str) {
        self.c
            .find(Locator::Css("#preset"))
            .await
            .unwrap()
            .select_by_value(name)
            .await
            .unwrap();
        self.idle().await;
    }
}

/// Runs one browser test (skipped without a browser).
fn with_page<F, Fut>(f: F)
where
    F: FnOnce(Page) -> Fut,
    Fut: std::future::Future<Output = ()>,
{
    if !available() {
        return;
    }
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        let page = open().await;
        let client = page.c.clone();
        f(page).await;
        let _ = client.close().await;
    });
}

/// The scene's points as the kernel reads them.
fn points_of(scene: &Value) -> Vec<sadr::geom::Point> {
    scene["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let c = |k: usize| sadr::exact::parse_rational(p[k].as_str().unwrap()).unwrap();
            sadr::geom::Point::new(c(0), c(1))
        })
        .collect()
}

fn triangulation(scene: &Value) -> sadr::mesh::Triangulation {
    sadr::mesh::Triangulation::new(sadr::geom::PointSet::from_points(points_of(scene)).unwrap())
        .unwrap()
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sadr-explorer-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn sadr_json(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_sadr"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "sadr {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn write_scene(scene: &Value, name: &str) -> String {
    let path = temp(name);
    std::fs::write(&path, json!({"points": scene["points"]}).to_string()).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn clicks_add_points_and_the_triangulation_is_the_kernels() {
    with_page(|p| async move {
        for (x, y) in [
            (300.0, 300.0),
            (700.0, 320.0),
            (500.0, 650.0),
            (520.0, 420.0),
            (350.0, 600.0),
        ] {
            p.click_at((x, y)).await;
        }
        let scene = p.scene().await;
        assert_eq!(scene["points"].as_array().unwrap().len(), 5);
        let t = triangulation(&scene);
        assert_eq!(p.count("#triangles .tri").await, t.triangles().count());
        assert_eq!(p.count("#nodes circle").await, 5);
        // Undo removes the last point, redo brings it back.
        p.click("#undo").await;
        assert_eq!(p.scene().await["points"].as_array().unwrap().len(), 4);
        p.click("#redo").await;
        assert_eq!(p.scene().await["points"], scene["points"]);
        // The whole state is in the URL: a fresh page on it shows the same.
        let url: String = p
            .js("return location.href")
            .await
            .as_str()
            .unwrap()
            .to_string();
        let hash = &url[url.find('#').unwrap()..];
        p.goto(hash).await;
        assert_eq!(p.scene().await["points"], scene["points"]);
        assert_eq!(p.count("#triangles .tri").await, t.triangles().count());
    });
}

#[test]
fn every_check_box_draws_what_the_kernel_counts() {
    with_page(|p| async move {
        p.click("[data-preset=ten]").await;
        let scene = p.scene().await;
        let t = triangulation(&scene);
        let tris = t.triangles().count();
        assert_eq!(p.count("#triangles .tri").await, tris);
        p.click("#layer-circumcircles").await;
        assert_eq!(p.count("#circumcircles circle").await, tris);
        p.click("#layer-encroached").await;
        let segs = sadr::serve::layers::segments(&t, false);
        let enc = sadr::serve::layers::encroached(&t, &segs).len();
        assert_eq!(p.count("#encroached line").await, enc);
        p.click("#layer-skinny").await;
        let bound = sadr::refine::AngleBound::new(20.0).unwrap();
        let skinny = t
            .triangles()
            .filter(|tr| {
                let q = tr.map(|v| t.points().point(v));
                bound.skinny([&q[0], &q[1], &q[2]])
            })
            .count();
        assert!(skinny > 0);
        assert_eq!(p.count("#triangles .tri.skinny").await, skinny);
        p.click("#layer-voronoi").await;
        let vor = sadr::mesh::voronoi::Voronoi::of(&t);
        assert_eq!(p.count("#voronoi line").await, vor.edges.len());
        p.click("#layer-quad").await;
        assert_eq!(p.count("#quads path").await, 3 * tris);
        p.click("#layer-grid").await;
        assert!(p.count("#grid line").await > 4);
        p.screenshot("layers").await;
        // Delaunay triangulate off: no triangles drawn.
        p.click("#layer-triangles").await;
        assert_eq!(p.count("#triangles .tri").await, 0);
        p.click("#layer-triangles").await;
        // Refine quadrangulation: one round of the thesis's refinement; untick undoes it.
        p.click("#refine-quad").await;
        let (mesh, _) = sadr::refine::iterative::refine_quad(
            points_of(&scene),
            1,
            &bound,
            sadr::refine::iterative::Steiner::Rounded,
            |_| {},
        )
        .unwrap();
        assert_eq!(
            p.scene().await["points"].as_array().unwrap().len(),
            mesh.points.len()
        );
        p.click("#refine-quad").await;
        assert_eq!(p.scene().await["points"], scene["points"]);
        // The mode boxes: split triangle at CG adds the centroid of the clicked triangle.
        p.click("#mode-split_triangle_cg").await;
        assert_eq!(p.js("return window.sadr.mode").await, "split_triangle_cg");
        let tr = t.triangles().next().unwrap();
        let c: Vec<[f64; 2]> = tr.iter().map(|&v| t.points().approx(v)).collect();
        let g = [
            (c[0][0] + c[1][0] + c[2][0]) / 3.0,
            (c[0][1] + c[1][1] + c[2][1]) / 3.0,
        ];
        p.click_at(p.screen_of(g).await).await;
        let after = p.scene().await;
        let pts = points_of(&after);
        let q = tr.map(|v| t.points().point(v));
        assert_eq!(
            pts.last().unwrap(),
            &sadr::refine::iterative::centroid([&q[0], &q[1], &q[2]])
        );
        // Split segment: the hull edge nearest the click, at its exact midpoint.
        p.click("#mode-split_segment").await;
        let h = t.hull();
        let (a, b) = (t.points().point(h[0]), t.points().point(h[1]));
        let m = sadr::refine::iterative::midpoint(&a, &b);
        let n0 = p.scene().await["points"].as_array().unwrap().len();
        p.click_at(p.screen_of(m.approx()).await).await;
        let pts = points_of(&p.scene().await);
        assert_eq!(pts.len(), n0 + 1);
        assert_eq!(pts.last().unwrap(), &m);
        for mode in [
            "split_triangle",
            "refine_triangle",
            "edit",
            "draw",
            "split_segment",
        ] {
            p.click(&format!("#mode-{mode}")).await;
            assert_eq!(p.js("return window.sadr.mode").await, mode);
            assert_eq!(p.count(".mode:checked").await, 1);
        }
    });
}

#[test]
fn a_selected_node_shows_the_region_and_radius_of_free_region() {
    with_page(|p| async move {
        p.preset("reflex-link").await;
        let v = p
            .js("return window.sadr.selected")
            .await
            .as_u64()
            .expect("the preset selects a node") as usize;
        let scene = p.scene().await;
        let file = write_scene(&scene, "reflex.json");
        let cli = sadr_json(&["free-region", &file, "--node", &v.to_string(), "--json"]);
        let shown: usize = p.text("#node-vertices").await.parse().unwrap();
        assert_eq!(shown, cli["vertices"].as_array().unwrap().len());
        let rho = p.js("return window.sadr.nodeView.stability_radius").await;
        assert_eq!(rho, cli["stability_radius"]);
        assert!(p.text("#node-rho").await.starts_with('['));
        assert_eq!(
            p.count("#constraints tr").await,
            1 + cli["constraints"].as_array().unwrap().len()
        );
        // The reflex link vertex is circled and the thesis's LR drawn beside the true one.
        let reflex =
            sadr::stability::thesis::reflex_link_vertices(&triangulation(&scene), v as u32);
        assert!(!reflex.is_empty());
        assert_eq!(p.count("#node-view .reflex").await, reflex.len());
        let thesis = p.js("return window.sadr.nodeView.thesis").await;
        assert_eq!(thesis["differs"], true);
        let cycles = p
            .js("return window.sadr.nodeView.regions['thesis-lateral'].cycles.length")
            .await
            .as_u64()
            .unwrap();
        assert_eq!(p.count("#thesis-lr").await, usize::from(cycles > 0));
        assert!(p.text("#node-info").await.contains("differs"));
        assert_eq!(p.count("#region-p").await, 1);
        assert_eq!(p.count("#rho").await, 1);
        p.click("#layer-roaming").await;
        assert_eq!((p.count("#rr").await, p.count("#lr").await), (1, 1));
        assert_eq!(p.count("#node-view .disc-radial").await, 0);
        p.click("#layer-roaming").await;
        assert_eq!((p.count("#rr").await, p.count("#lr").await), (0, 0));
        let t = triangulation(&scene);
        let nb = sadr::stability::constraints::neighbourhood(&t, v as u32).unwrap();
        p.click("#layer-radial").await;
        let radial = sadr::stability::constraints::radial_triangles(&t, &nb).len();
        assert_eq!(
            (
                p.count("#rr").await,
                p.count("#node-view .disc-radial").await
            ),
            (1, radial)
        );
        p.click("#layer-lateral").await;
        let lateral = sadr::stability::constraints::lateral_triangles(&nb).len();
        assert_eq!(
            (
                p.count("#lr").await,
                p.count("#node-view .disc-lateral").await
            ),
            (1, lateral)
        );
        p.screenshot("node").await;
    });
}

#[test]
fn dragging_inside_the_region_keeps_the_triangles_and_leaving_it_names_the_constraint() {
    with_page(|p| async move {
        p.click("[data-preset=five]").await; // selects node 4
        p.click("#mode-edit").await;
        let rho = p
            .js("return window.sadr.nodeView.stability_radius[0] * window.sadr.view.scale")
            .await
            .as_f64()
            .unwrap();
        assert!(rho > 6.0, "the node's radius is {rho} px");
        let before = p
            .js("return JSON.stringify(window.sadr.mesh.triangles)")
            .await;
        let (x, y) = p.node_screen(4).await;
        let inside = (0.4 * rho).round();
        p.js("window.sadrTimings.preview = []").await;
        p.mouse(press_at(x, y, vec![by(inside, 0.0), by(1.0, 0.0)]))
            .await;
        p.idle().await;
        // Within the certified radius of the press the frame was drawn
        // before the kernel's answer (which then agreed).
        let previews = p.js("return window.sadrTimings.preview.length").await;
        assert!(previews.as_u64().unwrap() >= 1, "{previews}");
        assert_eq!(
            p.js("return document.getElementById('message').dataset.same")
                .await,
            "true"
        );
        assert_eq!(
            p.js("return JSON.stringify(window.sadr.mesh.triangles)")
                .await,
            before
        );
        p.screenshot("drag-inside").await;
        p.mouse(vec![PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        }])
        .await;
        p.idle().await;
        // The kernel agrees: the moved set has the same triangulation.
        let moved = p.scene().await;
        let t0 = triangulation(&moved);
        assert_eq!(t0.triangles().count(), 4);
        // Far away, past node 2: out of R.
        let (x, y) = p.node_screen(4).await;
        let (tx, ty) = p.node_screen(2).await;
        let (dx, dy) = (1.3 * (tx - x), 1.3 * (ty - y));
        p.mouse(press_at(
            x,
            y,
            vec![by(dx.round(), dy.round()), by(0.0, -1.0)],
        ))
        .await;
        p.idle().await;
        assert_eq!(
            p.js("return document.getElementById('message').dataset.same")
                .await,
            "false"
        );
        let msg = p.text("#message").await;
        assert!(msg.contains("constraint through"), "{msg}");
        assert!(p.count("#constraints tr.broken").await >= 1);
        p.screenshot("drag-outside").await;
        p.mouse(vec![PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        }])
        .await;
        p.idle().await;
        let after = triangulation(&p.scene().await);
        assert_ne!(after.canonical_triangles(), t0.canonical_triangles());
    });
}

#[test]
fn ruppert_dialog_matches_sadr_refine() {
    with_page(|p| async move {
        p.click("[data-preset=ten]").await;
        let scene = p.scene().await;
        let file = write_scene(&scene, "ten.json");
        p.click("#ruppert").await;
        p.set_value("#ruppert-angle", "25").await;
        p.set_value("#ruppert-area", "0.02").await;
        p.click("#ruppert-run").await;
        let cli = sadr_json(&[
            "refine",
            &file,
            "--algorithm",
            "ruppert",
            "--min-angle",
            "25",
            "--max-area",
            "0.02",
            "--json",
        ]);
        let after = p.scene().await;
        let n = after["points"].as_array().unwrap().len() as u64;
        assert_eq!(n, cli["vertices"].as_u64().unwrap(), "{cli}");
        assert_eq!(
            p.count("#triangles .tri").await as u64,
            cli["triangles"].as_u64().unwrap()
        );
        assert!(p.count("#histogram rect").await == 6);
    });
}

/// The player's Ruppert options at 25° (the tests' angle), rounded
/// Steiner points, with a Steiner budget.
fn player_options(budget: usize) -> sadr::refine::ruppert::RuppertOptions {
    sadr::refine::ruppert::RuppertOptions {
        bound: sadr::refine::AngleBound::new(25.0).unwrap(),
        max_area: None,
        mode: sadr::refine::iterative::Steiner::Rounded,
        budget,
        convex_hull: false,
        chew: false,
    }
}

/// The ten-point preset in the player at 25°: its points.
async fn player_on_ten_points(p: &Page) -> Vec<sadr::geom::Point> {
    p.click("[data-preset=ten]").await;
    p.set_value("#player-angle", "25").await;
    points_of(&p.scene().await)
}

#[test]
fn the_player_steps_through_ruppert() {
    with_page(|p| async move {
        let input = player_on_ten_points(&p).await;
        for _ in 0..3 {
            p.click("#player-step").await;
        }
        assert_eq!(p.text("#player-k").await, "3");
        assert_eq!(p.count("#next-point").await, 1);
        assert!(p.text("#player-status").await.contains("next: split"));
        let opts = player_options(3);
        let r = sadr::refine::ruppert::ruppert(input, &[], &[], opts, |_| {}).unwrap();
        assert_eq!(
            points_of(&p.scene().await),
            r.mesh.compacted(r.input_points, &r.segments).0.points
        );
        p.screenshot("player").await;
        p.click("#player-end").await;
        assert!(p.text("#player-status").await.contains("done"));
    });
}

#[test]
fn the_player_goes_on_through_the_stable_stages() {
    with_page(|p| async move {
        let input = player_on_ten_points(&p).await;
        p.click("#player-algorithm option[value=stable]").await;
        let opts = player_options(100_000);
        let r =
            sadr::refine::ruppert::ruppert(input.clone(), &[], &[], opts.clone(), |_| {}).unwrap();
        let inserted = r.steiner_points;
        for _ in 0..inserted + 2 {
            p.click("#player-step").await;
        }
        assert_eq!(p.text("#player-stage").await, "smoothing");
        assert_eq!(p.text("#player-k").await, (inserted + 2).to_string());
        assert!(p
            .text("#player-status")
            .await
            .contains("next: stage: capped smoothing"));
        assert_eq!(p.count("#next-point").await, 0);
        for _ in 0..5 {
            p.click("#player-step").await;
        }
        assert_eq!(p.text("#player-stage").await, "polish");
        assert!(p.text("#player-status").await.ends_with("done"));
        // The last stage is the kernel's whole stability-aware run.
        let (whole, _) = sadr::refine::stable::stable_refine(
            input,
            &[],
            &[],
            opts,
            sadr::refine::stable::StableOptions::default(),
            |_, _, _| {},
        )
        .unwrap();
        assert_eq!(
            points_of(&p.scene().await),
            whole
                .mesh
                .compacted(whole.input_points, &whole.segments)
                .0
                .points
        );
        let zero: usize = p.text("#player-zero").await.parse().unwrap();
        assert_eq!(zero, 0);
        p.screenshot("player-stable").await;
    });
}

#[test]
fn stability_colours_relocation_and_the_certificate_check() {
    with_page(|p| async move {
        p.click("[data-preset=ten]").await;
        p.click("#layer-stability").await;
        assert!(!p
            .js("return document.getElementById('legend').hidden")
            .await
            .as_bool()
            .unwrap());
        assert_eq!(p.count("#least a").await, 10);
        p.click("#least a").await; // the least stable node
        let v = p.js("return window.sadr.selected").await.as_u64().unwrap();
        let before = p.js("return window.sadr.nodeView.stability_radius").await;
        p.click("#relocate-cg").await;
        assert_eq!(p.text("#relocated").await, "1");
        let cert = p
            .js("return JSON.stringify(window.sadr.lastCertificate)")
            .await;
        let cert = sadr::io::relocate_json::parse_certificate(cert.as_str().unwrap()).unwrap();
        assert!(sadr::stability::certificate::check(&cert).holds());
        let after = p.js("return window.sadr.nodeView.stability_radius").await;
        assert!(
            after[0].as_f64().unwrap() > before[0].as_f64().unwrap(),
            "node {v}: {before} -> {after}"
        );
        // The certificate checked on the page, by file.
        let text = p
            .js("return JSON.stringify(window.sadr.lastCertificate)")
            .await;
        let path = temp("node.cert.json");
        std::fs::write(&path, text.as_str().unwrap()).unwrap();
        p.upload("#certificate", &path).await;
        assert_eq!(p.text("#check-holds").await, "certificate holds");
        p.screenshot("stability").await;
    });
}

#[test]
fn dcel_saved_and_read_back_and_a_bad_file_is_an_error_on_the_page() {
    with_page(|p| async move {
        p.click("[data-preset=ten]").await;
        let scene = p.scene().await;
        p.click("[data-save=dcel]").await;
        let dcel = p.js("return window.sadrLastDownload.text").await;
        let dcel = dcel.as_str().unwrap();
        let t = sadr::io::dcel_text::read_dcel("saved.dcel", dcel).unwrap();
        assert_eq!(
            t.canonical_triangles(),
            triangulation(&scene).canonical_triangles()
        );
        let path = temp("saved.dcel");
        std::fs::write(&path, dcel).unwrap();
        p.click("#clear").await;
        assert_eq!(p.scene().await["points"].as_array().unwrap().len(), 0);
        p.upload("#open", &path).await;
        let back = points_of(&p.scene().await);
        assert_eq!(back, points_of(&scene));
        // The whole state (scene and view) saved and opened again.
        p.js("window.sadr.view.scale *= 3; draw();").await;
        let view = p.js("return window.sadr.view").await;
        p.click("[data-save=json]").await;
        let state = p.js("return window.sadrLastDownload.text").await;
        let path = temp("state.json");
        std::fs::write(&path, state.as_str().unwrap()).unwrap();
        p.click("#clear").await;
        p.upload("#open", &path).await;
        assert_eq!(points_of(&p.scene().await), points_of(&scene));
        assert_eq!(p.js("return window.sadr.view").await, view);
        // A bad file: a clear message, and the page goes on working.
        let bad = temp("bad.txt");
        std::fs::write(&bad, "0 0\n1 one\n").unwrap();
        p.upload("#open", &bad).await;
        let msg = p.text("#message").await;
        assert!(msg.contains("bad.txt"), "{msg}");
        assert_eq!(
            p.js("return document.getElementById('message').className")
                .await,
            "error"
        );
        assert_eq!(points_of(&p.scene().await), points_of(&scene));
        p.click_at((200.0, 200.0)).await;
        assert_eq!(p.scene().await["points"].as_array().unwrap().len(), 11);
        // Too many random points: the kernel's limit, on the page.
        p.set_value("#random-n", "999999").await;
        p.click("#random").await;
        assert!(p.text("#message").await.contains("200000"));
    });
}

#[test]
fn zoom_far_into_points_two_to_the_minus_53_apart() {
    with_page(|p| async move {
        p.preset("ulp-cluster").await;
        // Zoom in around the cluster until its points are pixels apart:
        // the view's exact origin moves there, the drawing stays f64.
        let c = p.node_screen(0).await;
        for _ in 0..40 {
            p.c.execute(
                "const s = document.getElementById('canvas'); s.dispatchEvent(new WheelEvent('wheel', {deltaY: -1200, clientX: arguments[0], clientY: arguments[1], bubbles: true, cancelable: true}));",
                vec![json!(c.0), json!(c.1)],
            )
            .await
            .unwrap();
            p.idle().await;
        }
        let scale = p
            .js("return window.sadr.view.scale")
            .await
            .as_f64()
            .unwrap();
        assert!(scale > 1e15, "scale {scale}");
        let (a, b) = (p.node_screen(0).await, p.node_screen(1).await);
        let apart = (a.0 - b.0).hypot(a.1 - b.1);
        assert!(apart > 1.0, "points 2^-53 apart are {apart} px apart");
        assert!(p.js("return window.sadr.origin").await.is_array());
        p.screenshot("zoom").await;
    });
}

/// Drag feedback and first paint: `cargo test --release --test explorer --
/// --ignored --nocapture bench`. Prints one JSON line per measurement: the
/// median over the moves of a drag of the kernel's time, the request's
/// round trip, the time from the mouse event to the drawing done
/// ("drawn_ms") and to the next animation frame ("frame_ms");
/// "inside": the view zoomed so that the moves stay in R (ρ = 20 px),
/// "outside": so that every move leaves it (ρ = 0.5 px).
#[test]
#[ignore]
fn bench_explorer() {
    with_page(|p| async move {
        for n in [1000u64, 10_000] {
            // Seeded: the same points every run.
            p.js(&format!("return preset('random', {{n: {n}, seed: 7}})"))
                .await;
            p.idle().await;
            p.click("#mode-edit").await;
            // The most central node, and the view centred on it.
            let v = p
                .js("const xy = window.sadr.mesh.xy; let best = 0, d = 1e9; xy.forEach((q, k) => { const e = Math.hypot(q[0] - 0.5, q[1] - 0.5); if (e < d) { d = e; best = k; } }); return best;")
                .await
                .as_u64()
                .unwrap();
            for (case, px) in [("inside", 20.0), ("outside", 0.5)] {
                p.js(&format!("return selectNode({v})")).await;
                p.idle().await;
                p.js(&format!(
                    "const S = window.sadr; const q = S.mesh.xy[{v}]; S.view.cx = q[0]; S.view.cy = q[1]; S.view.scale = {px} / S.nodeView.stability_radius[0]; draw(); window.sadrTimings.drag = []; window.sadrTimings.preview = [];"
                ))
                .await;
                let (x, y) = p.node_screen(v as usize).await;
                // Towards the nearest neighbour (on screen, y down): past the
                // 3-pixel click threshold, then a pixel back and forth.
                let u = p
                    .js(&format!("const S = window.sadr, xy = S.mesh.xy, v = {v}; let w = null, d = Infinity; for (const t of S.mesh.triangles) if (t.includes(v)) for (const k of t) {{ const e = Math.hypot(xy[k][0] - xy[v][0], xy[k][1] - xy[v][1]); if (k !== v && e < d) {{ d = e; w = k; }} }} return [(xy[w][0] - xy[v][0]) / d, (xy[v][1] - xy[w][1]) / d];"))
                    .await;
                // Whole pixels: WebDriver does not keep fractions of a move.
                let (ux, uy) = (u[0].as_f64().unwrap(), u[1].as_f64().unwrap());
                let (sx, sy) = ((1.4 * ux).round(), (1.4 * uy).round());
                let mut steps = press_at(x, y, vec![by((5.0 * ux).round(), (5.0 * uy).round())]);
                for k in 0..40 {
                    let s = if k % 2 == 0 { 1.0 } else { -1.0 };
                    steps.push(by(s * sx, s * sy));
                    steps.push(PointerAction::Pause {
                        duration: Duration::from_millis(60),
                    });
                }
                p.mouse(steps).await;
                p.idle().await;
                let t = p.js("return window.sadrTimings.drag").await;
                let pre = p.js("return window.sadrTimings.preview").await;
                p.mouse(vec![PointerAction::Up {
                    button: MOUSE_BUTTON_LEFT,
                }])
                .await;
                p.idle().await;
                p.click("#undo").await;
                let rows = t.as_array().unwrap();
                let med_of = |rows: &[Value], key: &str| {
                    let mut v: Vec<f64> = rows.iter().filter_map(|r| r[key].as_f64()).collect();
                    v.sort_by(f64::total_cmp);
                    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
                };
                let med = |key: &str| med_of(rows, key);
                // Moves certainly within the certified radius, drawn before
                // the answer (`previewDrag`).
                let previews = pre.as_array().unwrap();
                let fast = rows.iter().filter(|r| r["fast"] == json!(true)).count();
                println!(
                    "{}",
                    json!({"measure": "drag", "case": case, "points": n, "moves": rows.len(), "decided_by_region": fast,
                           "server_ms": med("server_ms"), "fetch_ms": med("fetch_ms"), "drawn_ms": med("drawn_ms"), "frame_ms": med("total_ms"),
                           "previewed": previews.len(), "preview_drawn_ms": med_of(previews, "drawn_ms"), "preview_frame_ms": med_of(previews, "total_ms")})
                );
            }
            p.click("#mode-draw").await;
        }
        p.js("window.sadrTimings.paint = []").await;
        let t0 = Instant::now();
        p.js("return preset('random', {n: 100000, seed: 7})").await;
        p.idle().await;
        let wall = t0.elapsed().as_secs_f64() * 1e3;
        let paint = p.js("return window.sadrTimings.paint").await;
        let last = paint
            .as_array()
            .unwrap()
            .last()
            .cloned()
            .unwrap_or(Value::Null);
        println!(
            "{}",
            json!({"measure": "first_paint", "points": 100000, "page_ms": last["ms"], "server_ms": last["server_ms"], "webdriver_wall_ms": wall})
        );
    });
}
