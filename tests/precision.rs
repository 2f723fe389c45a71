//! The precision contract of printed intervals (`stability::precision`):
//! every [lo, hi] that `stability`, `free-region` and `relocate` print is
//! at most 2^-50 of its value wide (2^-50 of the input's scale for values
//! near 0), and `--precision BITS` gives BITS, as decimal strings when an
//! f64 pair cannot carry them. Checked on random doubles, near-cocircular
//! points and inputs scaled by 2^-1000 and 2^1000.

use rug::{Float, Rational};
use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn sadr(args: &[&str]) -> Value {
    let o = Command::new(env!("CARGO_BIN_EXE_sadr"))
        .args(args)
        .output()
        .expect("run sadr");
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("JSON")
}

/// Points as exact text lines, `x y` each a reduced fraction.
fn write_points(name: &str, pts: &[(Rational, Rational)]) -> String {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("precision");
    std::fs::create_dir_all(&dir).expect("dir");
    let path = dir.join(name);
    let text: String = pts.iter().map(|(x, y)| format!("{x} {y}\n")).collect();
    std::fs::write(&path, text).expect("write");
    path.to_string_lossy().into_owned()
}

fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

type Case = (&'static str, Vec<(Rational, Rational)>, Rational);

/// The cases: name, points, and the input's scale (largest |coordinate|).
fn cases() -> Vec<Case> {
    let mut s = 7u64;
    let random: Vec<(Rational, Rational)> = (0..150)
        .map(|_| {
            let (x, y) = (splitmix(&mut s), splitmix(&mut s));
            (
                Rational::from_f64(x).unwrap(),
                Rational::from_f64(y).unwrap(),
            )
        })
        .collect();
    // A 6 × 6 grid moved by at most 10^-9: every quadruple nearly
    // cocircular, radii near 10^-9 of the spacing.
    let near: Vec<(Rational, Rational)> = (0..36)
        .map(|k| {
            let e =
                |u: f64| Rational::from(((u - 0.5) * 2e3) as i64) / Rational::from(10i64.pow(12));
            let (dx, dy) = (e(splitmix(&mut s)), e(splitmix(&mut s)));
            (Rational::from(k % 6) + dx, Rational::from(k / 6) + dy)
        })
        .collect();
    let scaled = |f: &Rational| -> Vec<(Rational, Rational)> {
        random[..60]
            .iter()
            .map(|(x, y)| (Rational::from(x * f), Rational::from(y * f)))
            .collect()
    };
    let tiny = Rational::from((1, rug::Integer::from(1) << 1000u32));
    let huge = Rational::from(rug::Integer::from(1) << 1000u32);
    vec![
        ("random", random.clone(), Rational::from(1)),
        ("near-cocircular", near, Rational::from(6)),
        ("scaled-down", scaled(&tiny), tiny.clone()),
        ("scaled-up", scaled(&huge), huge.clone()),
    ]
}

/// An end as printed: a JSON number (read exactly) or a decimal string.
fn end(v: &Value) -> Float {
    match v {
        Value::String(s) => Float::with_val(4000, Float::parse(s).expect("decimal")),
        _ => Float::with_val(4000, v.as_f64().expect("number")),
    }
}

/// The printed pair of `key` in `row` that claims the most precision: the
/// decimal one when given, else the f64 pair.
fn printed(row: &Value, key: &str) -> Option<[Float; 2]> {
    let pair = row.get(format!("{key}_decimal")).or_else(|| row.get(key))?;
    let a = pair.as_array()?;
    Some([end(&a[0]), end(&a[1])])
}

/// hi − lo ≤ 2^-bits · max(|lo|, |hi|, floor), and lo ≤ hi.
fn assert_tight(what: &str, [lo, hi]: [Float; 2], bits: u32, floor: &Rational) {
    assert!(lo <= hi, "{what}: [{lo}, {hi}]");
    let mag = Float::with_val(4000, lo.clone().abs().max(&hi.clone().abs()));
    let mut allowed = Float::with_val(4000, floor).max(&mag);
    allowed >>= bits;
    let width = Float::with_val(4000, &hi - &lo);
    assert!(
        width <= allowed,
        "{what}: [{lo:e}, {hi:e}] is wider than 2^-{bits}"
    );
}

#[test]
fn every_printed_radius_and_area_is_tight() {
    for (name, pts, scale) in cases() {
        let input = write_points(&format!("{name}.txt"), &pts);
        let rows = sadr(&["stability", &input, "--json"]);
        let rows = rows.as_array().expect("rows");
        assert_eq!(rows.len(), pts.len(), "{name}");
        for r in rows {
            let what = format!("{name}: node {}", r["node"]);
            assert_tight(
                &what,
                printed(r, "stability_radius").expect("radius"),
                50,
                &scale,
            );
        }
        // Beyond f64: decimal ends, tight to the bits asked for, inside the
        // f64 pair where one is printed.
        let deep = sadr(&["stability", &input, "--json", "--precision", "150"]);
        for r in deep.as_array().expect("rows") {
            let what = format!("{name}: node {} at 150 bits", r["node"]);
            let [lo, hi] = printed(r, "stability_radius").expect("radius");
            assert!(r.get("stability_radius_decimal").is_some(), "{what}");
            if let Some([flo, fhi]) = r["stability_radius"]
                .as_array()
                .map(|a| [end(&a[0]), end(&a[1])])
            {
                assert!(
                    flo <= lo && hi <= fhi,
                    "{what}: decimals outside the f64 pair"
                );
            }
            assert_tight(&what, [lo, hi], 150, &Rational::new());
        }
        for node in ["0", "7", "20"] {
            let fr = sadr(&["free-region", &input, "--node", node, "--json"]);
            let what = format!("{name}: free-region {node}");
            assert_tight(&what, printed(&fr, "stability_radius").unwrap(), 50, &scale);
            if let Some(area) = printed(&fr, "area") {
                let floor = Rational::from(scale.square_ref());
                assert_tight(&format!("{what} area"), area, 50, &floor);
            }
            for method in ["cg", "lec"] {
                let r = sadr(&[
                    "relocate", &input, "--node", node, "--method", method, "--json",
                ]);
                let what = format!("{name}: relocate {node} {method}");
                let before = printed(&r, "stability_radius_before").unwrap();
                assert_tight(&format!("{what} before"), before, 50, &scale);
                if let Some(after) = printed(&r, "stability_radius_after") {
                    assert_tight(&format!("{what} after"), after, 50, &scale);
                }
            }
        }
    }
}
