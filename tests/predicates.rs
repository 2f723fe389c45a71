//! The filtered predicates against direct exact evaluation on adversarial
//! inputs: near-collinear and near-cocircular points a few ulps off, grids
//! (exact zeros), huge and tiny magnitudes, non-dyadic rationals.

mod common;

use common::*;
use proptest::prelude::*;
use rug::Rational;
use sadr::exact::Sign;
use sadr::geom::predicates::{incircle_dyadic, orient_dyadic};
use sadr::geom::{Point, PointSet};

/// orient and incircle straight from the definitions, in rug rationals.
fn orient_rat(a: &Point, b: &Point, c: &Point) -> Sign {
    let v = Rational::from(&b.x - &a.x) * Rational::from(&c.y - &a.y)
        - Rational::from(&b.y - &a.y) * Rational::from(&c.x - &a.x);
    Sign::of_ordering(v.cmp0())
}

fn incircle_rat(a: &Point, b: &Point, c: &Point, d: &Point) -> Sign {
    let row = |p: &Point| {
        let x = Rational::from(&p.x - &d.x);
        let y = Rational::from(&p.y - &d.y);
        let l = Rational::from(x.square_ref()) + Rational::from(y.square_ref());
        (x, y, l)
    };
    let (ax, ay, al) = row(a);
    let (bx, by, bl) = row(b);
    let (cx, cy, cl) = row(c);
    let m = |p: &Rational, q: &Rational, r: &Rational, s: &Rational| {
        Rational::from(p * q) - Rational::from(r * s)
    };
    let v = al * m(&bx, &cy, &cx, &by) + bl * m(&cx, &ay, &ax, &cy) + cl * m(&ax, &by, &bx, &ay);
    Sign::of_ordering(v.cmp0())
}

/// Checks every predicate on every ordered choice of the points.
fn check_all(points: &[Point]) {
    let set = PointSet::from_points(points.to_vec()).expect("valid");
    let n = points.len() as u32;
    // The fixed-width integer predicates, where the points are f64s.
    let f = |i: u32| {
        let p = &points[i as usize];
        let a = p.approx();
        (Point::from_f64(a[0], a[1]).as_ref() == Some(p)).then_some(a)
    };
    for a in 0..n {
        for b in 0..n {
            for c in 0..n {
                let expected = orient_rat(
                    &points[a as usize],
                    &points[b as usize],
                    &points[c as usize],
                );
                assert_eq!(
                    set.orient(a, b, c),
                    expected,
                    "orient {a} {b} {c} of {points:?}"
                );
                assert_eq!(set.orient_reference(a, b, c), expected);
                if let (Some(x), Some(y), Some(z)) = (f(a), f(b), f(c)) {
                    if let Some(sign) = orient_dyadic(x, y, z) {
                        assert_eq!(sign, expected, "orient_dyadic {a} {b} {c}");
                    }
                }
                for d in 0..n {
                    let expected = incircle_rat(
                        &points[a as usize],
                        &points[b as usize],
                        &points[c as usize],
                        &points[d as usize],
                    );
                    assert_eq!(
                        set.incircle(a, b, c, d),
                        expected,
                        "incircle {a} {b} {c} {d} of {points:?}"
                    );
                    assert_eq!(set.incircle_reference(a, b, c, d), expected);
                    if let (Some(x), Some(y), Some(z), Some(w)) = (f(a), f(b), f(c), f(d)) {
                        if let Some(sign) = incircle_dyadic(x, y, z, w) {
                            assert_eq!(sign, expected, "incircle_dyadic {a} {b} {c} {d}");
                        }
                    }
                }
            }
        }
    }
}

fn ulps(x: f64, k: i64) -> f64 {
    let mut v = x;
    for _ in 0..k.abs() {
        v = if k > 0 { v.next_up() } else { v.next_down() };
    }
    v
}

#[test]
fn non_dyadic_rationals() {
    let pts: Vec<Point> = [
        ("1/3", "2/3"),
        ("1/10", "3/10"),
        ("0.7", "0.9"),
        ("1/3", "1/3"),
        ("2/3", "1"),
        ("1/10", "1/10"),
    ]
    .iter()
    .map(|(x, y)| Point::new(q(x), q(y)))
    .collect();
    check_all(&pts);
    // Exactly collinear and exactly cocircular rationals that no f64 can show.
    let line: Vec<Point> = [("1/3", "1/7"), ("2/3", "2/7"), ("1", "3/7"), ("0", "1/2")]
        .iter()
        .map(|(x, y)| Point::new(q(x), q(y)))
        .collect();
    check_all(&line);
    check_all(&cocircular(5));
}

#[test]
fn the_regression_that_caught_a_dropped_duplicate() {
    // From the duplicates_69 fixture: points with denominators up to 9.
    check_all(&rationals(9, 21, 9));
}

#[test]
fn grids_have_exact_zeros() {
    let pts: Vec<Point> = (0..3)
        .flat_map(|x| (0..3).map(move |y| f64_point(x as f64, y as f64)))
        .collect();
    check_all(&pts[..6]);
    check_all(&grid_subset(5, 6, 3));
}

#[test]
fn huge_and_tiny_magnitudes() {
    for scale in [
        1e300,
        1e-300,
        1e-310,
        1e200,
        2f64.powi(-180),
        2f64.powi(181),
    ] {
        let pts: Vec<Point> = [
            (0.0, 0.0),
            (1.0, 0.0),
            (1.0, 1.0),
            (0.0, 1.0),
            (0.5, 0.5),
            (3.0, 1.0 / 3.0),
        ]
        .iter()
        .map(|&(x, y)| f64_point(x * scale, y * scale))
        .collect();
        check_all(&pts);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// c a few ulps off the line through a and b.
    #[test]
    fn near_collinear(ax in -1e3f64..1e3, ay in -1e3f64..1e3, bx in -1e3f64..1e3, by in -1e3f64..1e3,
                      t in -2.0f64..3.0, kx in -3i64..4, ky in -3i64..4, scale_exp in -250i32..250) {
        let s = 2f64.powi(scale_exp);
        let c = (ax + t * (bx - ax), ay + t * (by - ay));
        let pts = vec![f64_point(ax * s, ay * s), f64_point(bx * s, by * s), f64_point(ulps(c.0, kx) * s, ulps(c.1, ky) * s)];
        check_all(&pts);
    }

    /// d a few ulps off the circle through a, b, c (all on the unit circle).
    #[test]
    fn near_cocircular(t in proptest::array::uniform4(0.0f64..std::f64::consts::TAU), k in -2i64..3,
                       cx in -10.0f64..10.0, scale_exp in -200i32..200) {
        let s = 2f64.powi(scale_exp);
        let pts: Vec<Point> = t.iter().enumerate().map(|(i, &a)| {
            let (x, y) = (cx + a.cos(), a.sin());
            let (x, y) = if i == 3 { (ulps(x, k), ulps(y, -k)) } else { (x, y) };
            f64_point(x * s, y * s)
        }).collect();
        check_all(&pts);
    }

    /// Rationals with small denominators: exact collinearities and
    /// cocircularities are frequent, and none is an f64.
    #[test]
    fn small_rationals(v in proptest::collection::vec((0i64..12, 1u32..7, 0i64..12, 1u32..7), 5)) {
        let pts: Vec<Point> = v.iter().map(|&(a, b, c, d)| Point::new(Rational::from((a, b)), Rational::from((c, d)))).collect();
        check_all(&pts);
    }

    /// Mixed: f64 points and rationals in one predicate call.
    #[test]
    fn mixed_f64_and_rational(xs in proptest::collection::vec(-8i32..8, 6)) {
        let mut pts: Vec<Point> = xs[..3].chunks(1).map(|c| f64_point(c[0] as f64 * 0.5, (c[0] * c[0]) as f64 * 0.25)).collect();
        pts.extend(xs[3..].iter().map(|&x| Point::new(Rational::from((x, 3)), Rational::from((x * x, 9)))));
        check_all(&pts);
    }
}

#[test]
fn dyadic_predicates_decide_near_degenerate_inputs() {
    let p = |x: f64, y: f64| Point::from_f64(x, y).expect("finite");
    // c one ulp above, on, and below the line through a and b.
    let (a, b) = ([0.1, 0.1], [0.7, 0.7]);
    for (c, want) in [
        ([0.3, 0.3f64.next_up()], Sign::Positive),
        ([0.3, 0.3], Sign::Zero),
        ([0.3, 0.3f64.next_down()], Sign::Negative),
    ] {
        let expected = orient_rat(&p(a[0], a[1]), &p(b[0], b[1]), &p(c[0], c[1]));
        assert_eq!(expected, want);
        assert_eq!(orient_dyadic(a, b, c), Some(want));
    }
    // The unit circle through three of its points, and a fourth on it,
    // just inside and just outside.
    let (a, b, c) = ([1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]);
    for (d, want) in [
        ([0.0, -1.0], Sign::Zero),
        ([0.0, 1f64.next_down()], Sign::Positive),
        ([0.0, -(1f64.next_up())], Sign::Negative),
    ] {
        assert_eq!(incircle_dyadic(a, b, c, d), Some(want));
    }
    // Beyond 512 bits: left to the caller's other path.
    assert_eq!(incircle_dyadic([1e-300, 0.0], b, c, [1e300, 0.0]), None);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The machine-integer constraint minors (i128, 256-bit products) equal
    /// the big-integer ones over the whole range |X|, |Y| < 2^62.
    #[test]
    fn machine_integer_minors_equal_big_integer_ones(
        v in proptest::array::uniform6(-(1i64 << 62) + 1..(1i64 << 62)),
        small in proptest::array::uniform6(-1000i64..1000),
        mix in any::<bool>(),
    ) {
        use rug::Integer;
        use sadr::geom::gcircle::{incircle_coefficients, small_incircle_minors};
        use sadr::geom::predicates::small_lifted_det;
        // Large coordinates, or nearly coincident ones (differences small).
        let v = if mix { std::array::from_fn(|k| v[k % 2] / 2 + small[k]) } else { v };
        let (m2, m0, m1, m3) = small_incircle_minors(v);
        let [a, bx, by, c] = incircle_coefficients(v.map(Integer::from), 0);
        prop_assert_eq!(-Integer::from(m2), a);
        prop_assert_eq!(-m0.to_integer(), bx);
        prop_assert_eq!(m1.to_integer(), by);
        prop_assert_eq!(small_lifted_det(v).to_integer(), c);
        prop_assert_eq!(m3.to_integer(), small_lifted_det(v).to_integer());
    }

    /// 256-bit integers round to the nearest f64 (ties to even), as MPFR does.
    #[test]
    fn wide_integers_round_correctly_to_f64(a in any::<i128>(), b in any::<i128>()) {
        use sadr::exact::wide::Wide;
        let (a, b) = (a.max(i128::MIN + 1), b.max(i128::MIN + 1));
        let w = Wide::<4>::product(a, b);
        let exact = rug::Integer::from(a) * rug::Integer::from(b);
        prop_assert_eq!(w.to_integer(), exact.clone());
        let (m, e) = w.to_f64_exp();
        let want = rug::Float::with_val(53, &exact).to_f64_exp();
        if exact == 0 {
            prop_assert_eq!((m, e), (0.0, 0));
        } else {
            prop_assert_eq!((m, e), (want.0, want.1));
        }
    }
}
