//! Formats: every written number reads back as the identical rational;
//! the DCEL text format round-trips and its reader checks every pointer.

mod common;

use common::*;
use proptest::prelude::*;
use rug::{Integer, Rational};
use sadr::exact::{format_rational, parse_rational};
use sadr::io::dcel_text::{read_dcel, write_dcel};
use sadr::io::output::format_decimal_or_fraction;
use sadr::mesh::Triangulation;

fn dcel_round_trip(points: Vec<sadr::geom::Point>) {
    let t = Triangulation::new(point_set(&points)).expect("triangulation");
    let text = write_dcel(&t);
    let back = read_dcel("t.dcel", &text).expect("reads back");
    assert_eq!(back.canonical_triangles(), t.canonical_triangles());
    for i in 0..points.len() as u32 {
        assert_eq!(back.points().point(i), points[i as usize]);
    }
    back.check_delaunay().expect("still Delaunay");
    assert_eq!(write_dcel(&back), text, "writing again gives the same file");
}

#[test]
fn dcel_round_trips() {
    dcel_round_trip(uniform(300, 1, 1.0, 0.0));
    dcel_round_trip(rationals(200, 2, 97));
    dcel_round_trip(grid_subset(10, 60, 3));
    dcel_round_trip(cocircular(12));
    let mut dups = rationals(30, 4, 5);
    dups.push(dups[3].clone());
    dcel_round_trip(dups);
}

#[test]
fn dcel_reader_checks_pointers() {
    let t = Triangulation::new(point_set(&uniform(20, 5, 1.0, 0.0))).expect("triangulation");
    let text = write_dcel(&t);
    let lines: Vec<&str> = text.lines().collect();
    let h0 = lines
        .iter()
        .position(|l| l.starts_with("h 0 "))
        .expect("h 0");
    let corrupt = |i: usize, new: &str| -> String {
        let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        l[i] = new.to_string();
        l.join("\n")
    };
    let f: Vec<&str> = lines[h0].split_whitespace().collect();
    for (bad, needle) in [
        (
            format!("h 0 {} {} {} {} {}", f[2], 1, f[4], f[5], f[6]),
            "twin",
        ),
        (
            format!("h 0 {} {} {} {} {}", f[2], f[3], f[4], f[6], f[6]),
            "next and prev",
        ),
        (
            format!("h 0 {} {} 999999 {} {}", f[2], f[3], f[5], f[6]),
            "face does not exist",
        ),
        (format!("h 0 {}", f[2]), "expected a 'h' record"),
        (
            format!("h 0 99999 {} {} {} {}", f[3], f[4], f[5], f[6]),
            "not an index below",
        ),
    ] {
        let e = read_dcel("t.dcel", &corrupt(h0, &bad))
            .map(|_| ())
            .unwrap_err();
        assert!(e.message.contains(needle), "{bad}: {}", e.message);
    }
    assert!(read_dcel("t.dcel", "sadr-dcel 2\n").is_err());
    assert!(read_dcel("t.dcel", "").is_err());
    // Moving a vertex so that a triangle turns clockwise is caught exactly.
    let v1 = lines
        .iter()
        .position(|l| l.starts_with("v 1 "))
        .expect("v 1");
    let moved = corrupt(v1, "v 1 100 100");
    assert!(read_dcel("t.dcel", &moved).is_err());
}

fn arb_rational() -> impl Strategy<Value = Rational> {
    (any::<i64>(), 1u64..u64::MAX, 0u32..4).prop_map(|(p, q, shape)| match shape {
        0 => Rational::from((p, q)),
        1 => Rational::from(p),
        2 => Rational::from_f64(f64::from_bits(q) % 1e300).unwrap_or_default(),
        _ => Rational::from((Integer::from(p) * Integer::from(q), Integer::from(q) << 70)),
    })
}

proptest! {
    #[test]
    fn rationals_print_and_parse_back_identically(r in arb_rational()) {
        prop_assert_eq!(parse_rational(&format_rational(&r)).unwrap(), r.clone());
        prop_assert_eq!(parse_rational(&format_decimal_or_fraction(&r)).unwrap(), r);
    }

    #[test]
    fn f64_values_are_exact_dyadics(bits in any::<u64>()) {
        let x = f64::from_bits(bits);
        prop_assume!(x.is_finite());
        let r = Rational::from_f64(x).unwrap();
        let text = format_decimal_or_fraction(&r);
        prop_assert!(!text.contains('/'));
        prop_assert_eq!(parse_rational(&text).unwrap(), r);
        // Triangle (and any correct strtod) reads the same double back.
        prop_assert_eq!(text.parse::<f64>().unwrap(), x);
    }
}

/// Whether meshio must be present (CI sets SADR_REQUIRE_MESHIO=1).
fn meshio_required() -> bool {
    std::env::var("SADR_REQUIRE_MESHIO").is_ok_and(|v| v == "1")
}

/// `stability --vtu --msh` on points with a duplicate, read back by an
/// independent reader (meshio, from PyPI): the same nodes (every input
/// point), the same triangles (1-based tags undone for Gmsh), and the
/// fields equal to the printed radii and kinds (a duplicate with its
/// vertex's values).
#[test]
fn vtu_and_msh_read_back_by_meshio() {
    use std::process::Command;
    let have = Command::new("python3")
        .args(["-c", "import meshio"])
        .status()
        .is_ok_and(|s| s.success());
    if !have {
        assert!(
            !meshio_required(),
            "meshio is required (SADR_REQUIRE_MESHIO=1) but python3 cannot import it"
        );
        eprintln!("skipped: python3 cannot import meshio (pip install meshio)");
        return;
    }
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("mesh_view");
    std::fs::create_dir_all(&dir).expect("dir");
    let mut pts = uniform(200, 61, 1.0, 0.0);
    pts.push(pts[17].clone());
    let text: String = pts
        .iter()
        .map(|p| format!("{} {}\n", format_rational(&p.x), format_rational(&p.y)))
        .collect();
    let input = dir.join("pts.txt");
    std::fs::write(&input, text).expect("write");
    let (vtu, msh) = (dir.join("m.vtu"), dir.join("m.msh"));
    let bin = env!("CARGO_BIN_EXE_sadr");
    let o = Command::new(bin)
        .args(["stability", input.to_str().unwrap(), "--json", "--vtu"])
        .arg(&vtu)
        .arg("--msh")
        .arg(&msh)
        .output()
        .expect("sadr runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let t = Triangulation::new(point_set(&pts)).expect("triangulation");
    let script = "import json, sys, meshio\n\
        out = {}\n\
        for f in sys.argv[1:]:\n\
        \x20   m = meshio.read(f)\n\
        \x20   out[f] = {'points': m.points.tolist(), 'triangles': m.cells_dict['triangle'].tolist(),\n\
        \x20             'fields': {k: [None if x != x else x for x in v.tolist()] for k, v in m.point_data.items() if not k.startswith('gmsh:')}}\n\
        print(json.dumps(out))\n";
    let r = Command::new("python3")
        .args(["-c", script])
        .arg(&vtu)
        .arg(&msh)
        .output()
        .expect("python3 runs");
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let read: serde_json::Value = serde_json::from_slice(&r.stdout).expect("json");
    let kinds = ["interior", "hull_adjacent", "hull"];
    for f in [&vtu, &msh] {
        let m = &read[f.to_str().unwrap()];
        let points = m["points"].as_array().expect("points");
        assert_eq!(
            points.len(),
            pts.len(),
            "{}: every input point a node",
            f.display()
        );
        for (p, q) in points.iter().zip(&pts) {
            assert_eq!(p[0].as_f64(), Some(q.approx()[0]));
            assert_eq!(p[1].as_f64(), Some(q.approx()[1]));
        }
        let mut tris: Vec<[u32; 3]> = m["triangles"]
            .as_array()
            .expect("triangles")
            .iter()
            .map(|t| {
                let v: Vec<u32> = t
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_u64().unwrap() as u32)
                    .collect();
                sadr::mesh::delaunay::rotate_min_first([v[0], v[1], v[2]])
            })
            .collect();
        tris.sort_unstable();
        assert_eq!(tris, t.canonical_triangles(), "{}", f.display());
        let fields = &m["fields"];
        for row in rows.as_array().expect("rows") {
            let v = row["node"].as_u64().unwrap() as usize;
            let rho = &row["stability_radius"];
            for (name, k) in [("stability_radius_lo", 0), ("stability_radius_hi", 1)] {
                assert_eq!(
                    fields[name][v].as_f64(),
                    rho[k].as_f64(),
                    "{} node {v} {name}",
                    f.display()
                );
            }
            let code = kinds.iter().position(|&k| row["kind"] == k).expect("kind");
            assert_eq!(fields["kind"][v].as_f64(), Some(code as f64));
        }
        // The duplicate (the last point) shows its vertex's values.
        for name in ["stability_radius_lo", "stability_radius_hi", "kind"] {
            assert_eq!(fields[name][pts.len() - 1], fields[name][17], "{name}");
        }
    }
}
