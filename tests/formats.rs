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
