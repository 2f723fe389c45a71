//! Fuzzing every input path in process: the three point formats, `.poly`,
//! DCEL text, relocation certificates and `corpus verify` answers, each
//! from a structure-aware generator (inputs that are nearly right) and
//! from byte mutations of valid inputs; and geometry: point sets with many
//! duplicates and cocircular points, their triangulations checked exactly
//! and their free regions against the exact construction.
//!
//! The contract: every input ends in `Ok` or an error of one line, never a
//! panic. A fixed number of cases per target runs in `make test`
//! (`SADR_FUZZ_CASES`, default 200); `make fuzz SECONDS=600` runs each
//! target for its share of the time (`SADR_FUZZ_SECONDS`) from a fresh seed
//! (`SADR_FUZZ_SEED`, printed). An input that fails is written to
//! `target/fuzz-failures/` with the seed; copied to
//! `tests/fuzz-regressions/<target>/<name>`, it is replayed by every run.

use rug::Rational;
use sadr::exact::format_rational;
use sadr::geom::{Point, PointSet};
use sadr::io::input::{parse_points, Format, ParseMode};
use sadr::mesh::Triangulation;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::time::{Duration, Instant};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
    fn chance(&mut self, p: f64) -> bool {
        ((self.next() >> 11) as f64 / (1u64 << 53) as f64) < p
    }
}

/// Numbers as users spell them, right and wrong.
const NUMBERS: &[&str] = &[
    "0",
    "1",
    "-1",
    "2",
    "0.5",
    ".5",
    "-.25",
    "1e-3",
    "6.02E23",
    "3/7",
    "-1.5/2.5",
    "1/0",
    "nan",
    "inf",
    "-inf",
    "1e400",
    "1e-400",
    "1e99999999",
    "0x10",
    "1,5",
    "",
    "--1",
    "1.2.3",
    "e5",
    "1e",
    "1e+",
    "9007199254740993",
    "0.1000000000000000055511151231257827021181583404541015625",
    "123456789012345678901234567890",
    "\u{feff}1",
    "１",
    "½",
];

fn number(r: &mut Rng) -> String {
    if r.chance(0.6) {
        // A plausible coordinate: small integers and halves collide and
        // make cocircular quadruples.
        let k = r.below(9) as i64 - 4;
        return if r.chance(0.5) {
            k.to_string()
        } else {
            format!("{k}/2")
        };
    }
    r.pick(NUMBERS).to_string()
}

/// Byte mutations of a valid input: flips, insertions, deletions, splices.
fn mutate(r: &mut Rng, text: &str) -> String {
    let mut b = text.as_bytes().to_vec();
    for _ in 0..1 + r.below(4) {
        let at = r.below(b.len() + 1);
        match r.below(5) {
            0 if at < b.len() => b[at] ^= 1 << r.below(8),
            1 => b.insert(at, *r.pick(b" \n\t,/.-e0123456789{}[]\"\xff\x00#")),
            2 if at < b.len() => {
                b.remove(at);
            }
            3 => {
                let from = r.below(b.len() + 1);
                let piece: Vec<u8> = b[from.min(at)..from.max(at)].to_vec();
                b.extend_from_slice(&piece);
            }
            _ => b.truncate(at),
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn xy_text(r: &mut Rng) -> String {
    let mut s = String::new();
    if r.chance(0.1) {
        s.push('\u{feff}');
    }
    for _ in 0..r.below(12) {
        match r.below(10) {
            0 => s.push_str("# a comment\n"),
            1 => s.push('\n'),
            2 => s.push_str(&format!("{}\n", number(r))),
            3 => s.push_str(&format!("{} {} {}\n", number(r), number(r), number(r))),
            4 => s.push_str(&format!("{},{}\n", number(r), number(r))),
            5 => s.push_str(&format!("{}\t{}\r\n", number(r), number(r))),
            _ => s.push_str(&format!("{} {}\n", number(r), number(r))),
        }
    }
    s
}

fn node_text(r: &mut Rng) -> String {
    let n = r.below(8);
    let attrs = r.below(3);
    let markers = r.below(2);
    let declared = if r.chance(0.8) { n } else { r.below(10) };
    let mut s = format!("{declared} 2 {attrs} {markers}\n");
    let base = r.below(2);
    for i in 0..n {
        let index = if r.chance(0.9) { i + base } else { r.below(10) };
        s.push_str(&format!("{index} {} {}", number(r), number(r)));
        for _ in 0..attrs + markers {
            s.push_str(&format!(" {}", number(r)));
        }
        s.push('\n');
    }
    s
}

fn json_text(r: &mut Rng) -> String {
    let value = |r: &mut Rng| -> String {
        match r.below(6) {
            0 => format!("\"{}\"", number(r)),
            1 => "null".to_string(),
            2 => "[1]".to_string(),
            3 => "{}".to_string(),
            _ => {
                let n = number(r);
                if n.parse::<f64>().is_ok() && !n.contains('/') && !n.is_empty() {
                    n
                } else {
                    format!("\"{n}\"")
                }
            }
        }
    };
    let pts: Vec<String> = (0..r.below(8))
        .map(|_| match r.below(8) {
            0 => format!("[{}]", value(r)),
            1 => format!("[{}, {}, {}]", value(r), value(r), value(r)),
            2 => value(r),
            _ => format!("[{}, {}]", value(r), value(r)),
        })
        .collect();
    let key = if r.chance(0.9) { "points" } else { "pts" };
    format!("{{\"{key}\": [{}]}}", pts.join(", "))
}

fn poly_text(r: &mut Rng) -> String {
    let n = 3 + r.below(6);
    let mut s = format!("{n} 2 0 {}\n", r.below(2));
    for i in 1..=n {
        s.push_str(&format!("{i} {} {}\n", number(r), number(r)));
    }
    let m = r.below(n + 2);
    s.push_str(&format!("{m} {}\n", r.below(2)));
    for k in 1..=m {
        let (a, b) = if r.chance(0.85) {
            (1 + (k - 1) % n, 1 + k % n)
        } else {
            (r.below(n + 2), r.below(n + 2))
        };
        s.push_str(&format!("{k} {a} {b}\n"));
    }
    let h = r.below(3);
    s.push_str(&format!("{h}\n"));
    for k in 1..=h {
        s.push_str(&format!("{k} {} {}\n", number(r), number(r)));
    }
    s
}

/// A small valid point set (often with duplicates and cocircular points).
fn small_points(r: &mut Rng) -> Vec<Point> {
    (0..4 + r.below(10))
        .map(|_| {
            let c = |r: &mut Rng| Rational::from((r.below(7) as i64 - 3, 1 + r.below(2) as u32));
            Point::new(c(r), c(r))
        })
        .collect()
}

fn points_text(pts: &[Point]) -> String {
    pts.iter()
        .map(|p| format!("{} {}\n", format_rational(&p.x), format_rational(&p.y)))
        .collect()
}

/// What each parsed point set goes through: the Delaunay triangulation and
/// every node's stability radius (small sets only).
fn use_points(pts: Vec<Point>) -> Result<(), String> {
    if pts.len() > 64 {
        return Ok(());
    }
    let Some(t) = delaunay(pts)? else {
        return Ok(());
    };
    for v in 0..t.num_points() as u32 {
        let _ = sadr::stability::radius::stability_radius_of(&t, v);
    }
    Ok(())
}

/// The Delaunay triangulation of the points, checked exactly; `None` when
/// they have none (too few distinct points, all collinear), which must be
/// said in one line.
fn delaunay(pts: Vec<Point>) -> Result<Option<Triangulation>, String> {
    let made = PointSet::from_points(pts)
        .map_err(|e| e.to_string())
        .and_then(|s| Triangulation::new(s).map_err(|e| e.to_string()));
    match made {
        Ok(t) => t
            .check_delaunay()
            .map(|()| Some(t))
            .map_err(|e| e.to_string()),
        Err(e) => one_line(&e).map(|()| None),
    }
}

fn point_target(format: Format) -> impl Fn(&str) -> Result<(), String> {
    move |text: &str| {
        for mode in [ParseMode::Exact, ParseMode::F64] {
            match parse_points("fuzz", text, format, mode) {
                Ok(input) => use_points(input.points)?,
                Err(e) => one_line(&e.to_string())?,
            }
        }
        Ok(())
    }
}

fn poly_target(text: &str) -> Result<(), String> {
    let pslg = match sadr::io::triangle::parse_poly("fuzz.poly", text) {
        Ok(p) => p,
        Err(e) => return one_line(&e.to_string()),
    };
    let Ok(set) = PointSet::from_points(pslg.points.clone()) else {
        return Ok(());
    };
    match Triangulation::of_domain(set, &pslg.segments, &pslg.holes) {
        Ok(t) => {
            let _ = t.shown_triangles();
            Ok(())
        }
        Err(e) => one_line(&e.to_string()),
    }
}

fn dcel_target(text: &str) -> Result<(), String> {
    match sadr::io::dcel_text::read_dcel("fuzz.dcel", text) {
        Ok(t) => t.check_delaunay().or(Ok(())),
        Err(e) => one_line(&e.to_string()),
    }
}

fn certificate_target(text: &str) -> Result<(), String> {
    match sadr::io::relocate_json::parse_certificate(text) {
        Ok(c) => {
            let _ = sadr::stability::certificate::check(&c);
            Ok(())
        }
        Err(e) => one_line(&e.to_string()),
    }
}

fn answer_target(case: &serde_json::Value) -> impl Fn(&str) -> Result<(), String> + '_ {
    move |text: &str| {
        let Ok(answer) = serde_json::from_str::<serde_json::Value>(text) else {
            return Ok(());
        };
        let mut table = Default::default();
        match sadr::corpus::verify::compare(case, Some(&answer), &mut table) {
            Ok(()) => Ok(()),
            Err(e) => one_line(&e.0),
        }
    }
}

fn one_line(message: &str) -> Result<(), String> {
    if message.is_empty() || message.contains('\n') {
        Err(format!("the error is not one line: {message:?}"))
    } else {
        Ok(())
    }
}

/// The cases each target runs and the time it may take.
struct Budget {
    cases: usize,
    time: Option<Duration>,
    seed: u64,
}

fn budget(targets: u32) -> Budget {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    let time = env("SADR_FUZZ_SECONDS").map(|s| Duration::from_secs(s) / targets);
    let seed = env("SADR_FUZZ_SEED").unwrap_or(if time.is_some() {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64)
    } else {
        20261224
    });
    Budget {
        cases: env("SADR_FUZZ_CASES").map_or(200, |c| c as usize),
        time,
        seed,
    }
}

fn regressions(target: &str) -> Vec<(String, String)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz-regressions")
        .join(target);
    let mut out: Vec<(String, String)> = std::fs::read_dir(&dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| {
            let bytes = std::fs::read(e.path()).expect("regression case");
            (
                e.file_name().to_string_lossy().into_owned(),
                String::from_utf8_lossy(&bytes).into_owned(),
            )
        })
        .collect();
    out.sort();
    out
}

/// Runs `check` on the target's regressions, then on generated inputs
/// until the budget is spent; returns how many ran.
fn fuzz(
    target: &str,
    b: &Budget,
    generate: impl Fn(&mut Rng) -> String,
    check: impl Fn(&str) -> Result<(), String>,
) -> usize {
    let run = |name: &str, text: &str| {
        let outcome = catch_unwind(AssertUnwindSafe(|| check(text)));
        let failure = match outcome {
            Ok(Ok(())) => return,
            Ok(Err(e)) => e,
            Err(p) => format!(
                "panicked: {}",
                p.downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default()
            ),
        };
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fuzz-failures");
        std::fs::create_dir_all(&dir).expect("failures dir");
        let path = dir.join(format!("{target}-{name}"));
        std::fs::write(&path, text).expect("write the failing input");
        panic!("{target} {name}: {failure}; input in {}", path.display());
    };
    for (name, text) in regressions(target) {
        run(&name, &text);
    }
    let mut r = Rng(b.seed
        ^ target
            .bytes()
            .fold(0u64, |h, c| h.wrapping_mul(31) + c as u64));
    let start = Instant::now();
    let mut n = 0;
    while n < b.cases || b.time.is_some_and(|t| start.elapsed() < t) {
        if b.time.is_some_and(|t| start.elapsed() >= t) && n >= 1 {
            break;
        }
        let text = generate(&mut r);
        run(&format!("seed{}-case{n}", b.seed), &text);
        n += 1;
    }
    n
}

/// Generated and mutated: `make` makes a structured input, mutated a
/// third of the time.
fn structured(make: impl Fn(&mut Rng) -> String) -> impl Fn(&mut Rng) -> String {
    move |r: &mut Rng| {
        let text = make(r);
        if r.chance(0.33) {
            mutate(r, &text)
        } else {
            text
        }
    }
}

#[test]
fn every_input_path_ends_in_a_value_or_a_one_line_error() {
    let b = budget(7);
    eprintln!("fuzz: seed {} (SADR_FUZZ_SEED replays it)", b.seed);
    let mut ran = vec![(
        "xy",
        fuzz("xy", &b, structured(xy_text), point_target(Format::Xy)),
    )];
    ran.push((
        "node",
        fuzz(
            "node",
            &b,
            structured(node_text),
            point_target(Format::Node),
        ),
    ));
    ran.push((
        "json",
        fuzz(
            "json",
            &b,
            structured(json_text),
            point_target(Format::Json),
        ),
    ));
    ran.push(("poly", fuzz("poly", &b, structured(poly_text), poly_target)));
    let dcel = |r: &mut Rng| {
        let pts = small_points(r);
        let text = PointSet::from_points(pts)
            .ok()
            .and_then(|s| Triangulation::new(s).ok())
            .map(|t| sadr::io::dcel_text::write_dcel(&t))
            .unwrap_or_default();
        mutate(r, &text)
    };
    ran.push(("dcel", fuzz("dcel", &b, dcel, dcel_target)));
    let certificate = |r: &mut Rng| {
        let pts = small_points(r);
        let text = PointSet::from_points(pts)
            .ok()
            .and_then(|s| Triangulation::new(s).ok())
            .and_then(|t| {
                let v = r.below(t.num_points()) as u32;
                let rel = sadr::stability::relocate::relocate(
                    &t,
                    v,
                    sadr::stability::relocate::Method::Cg,
                    &Default::default(),
                )?;
                let c = sadr::stability::certificate::Certificate::of(&t, &rel)?;
                Some(sadr::io::relocate_json::certificate_json(&c).to_string())
            })
            .unwrap_or_else(|| points_text(&small_points(r)));
        mutate(r, &text)
    };
    ran.push((
        "certificate",
        fuzz("certificate", &b, certificate, certificate_target),
    ));
    let case_path = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/cases/kettner/k4.json");
    let case: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(case_path).expect("case")).expect("JSON");
    let answer = sadr::corpus::answer::answer(&case)
        .expect("answer")
        .to_string();
    ran.push((
        "answer",
        fuzz(
            "answer",
            &b,
            |r: &mut Rng| mutate(r, &answer),
            answer_target(&case),
        ),
    ));
    for (target, n) in &ran {
        eprintln!("fuzz: {target}: {n} inputs");
        assert!(*n >= b.cases.min(1), "{target} ran nothing");
    }
}

#[test]
fn degenerate_point_sets_triangulate_exactly_and_their_regions_agree() {
    let b = budget(1);
    let check = |text: &str| -> Result<(), String> {
        let pts = parse_points("fuzz", text, Format::Xy, ParseMode::Exact)
            .map_err(|e| e.to_string())?
            .points;
        let Some(t) = delaunay(pts)? else {
            return Ok(());
        };
        for v in 0..t.num_points() as u32 {
            let (Some(fast), Some(exact)) = (
                sadr::stability::free_region(&t, v, sadr::stability::RegionKind::Free),
                sadr::stability::free_region::free_region_exact(
                    &t,
                    v,
                    sadr::stability::RegionKind::Free,
                ),
            ) else {
                continue;
            };
            if fast.p_on_boundary != exact.p_on_boundary
                || fast.boundary.len() != exact.boundary.len()
                || fast.stability_radius.below(&exact.stability_radius)
                || exact.stability_radius.below(&fast.stability_radius)
            {
                return Err(format!(
                    "node {v}: the float-first region is not the exact one"
                ));
            }
        }
        Ok(())
    };
    // Duplicates, integer grids (cocircular quadruples everywhere) and
    // rational points on one circle (3-4-5 multiples).
    let generate = |r: &mut Rng| {
        let mut pts = Vec::new();
        for _ in 0..3 + r.below(25) {
            pts.push(match r.below(3) {
                0 => {
                    let [a, c] = *r.pick(&[[3i64, 4], [4, 3], [5, 0], [0, 5]]);
                    let (sa, sc) = (
                        if r.chance(0.5) { -a } else { a },
                        if r.chance(0.5) { -c } else { c },
                    );
                    Point::new(Rational::from(sa), Rational::from(sc))
                }
                _ => Point::new(
                    Rational::from(r.below(5) as i64 - 2),
                    Rational::from(r.below(5) as i64 - 2),
                ),
            });
        }
        points_text(&pts)
    };
    let n = fuzz("geometry", &b, generate, check);
    eprintln!("fuzz: geometry: {n} point sets");
}
