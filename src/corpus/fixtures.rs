//! The inputs of the CGAL fixtures (`tests/fixtures/cgal/`): one source
//! for the fixture tests (`tests/common::cases`) and the corpus's
//! `cgal-fixtures` family, so the committed CGAL outputs are answers to
//! corpus cases.

use crate::geom::Point;
use crate::mesh::order::SplitMix64;
use rug::Rational;

fn f64_point(x: f64, y: f64) -> Point {
    Point::from_f64(x, y).expect("finite")
}

pub fn uniform(n: usize, seed: u64, scale: f64, offset: f64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    (0..n)
        .map(|_| f64_point(offset + scale * r.next_f64(), offset + scale * r.next_f64()))
        .collect()
}

/// A random subset of the k x k integer grid (many cocircular quadruples).
pub fn grid_subset(k: i64, n: usize, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    let mut cells: Vec<(i64, i64)> = (0..k).flat_map(|x| (0..k).map(move |y| (x, y))).collect();
    for i in (1..cells.len()).rev() {
        let j = (r.next_u64() % (i as u64 + 1)) as usize;
        cells.swap(i, j);
    }
    cells.truncate(n);
    cells
        .into_iter()
        .map(|(x, y)| Point::new(Rational::from(x), Rational::from(y)))
        .collect()
}

/// Random non-dyadic rationals a/b, b <= den.
pub fn rationals(n: usize, seed: u64, den: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    let mut one = || {
        let b = 1 + r.next_u64() % den;
        let a = r.next_u64() % (4 * b + 1);
        Rational::from((a, b))
    };
    (0..n).map(|_| Point::new(one(), one())).collect()
}

/// Three-digit decimals in [0, 10): exact 1/1000 multiples, not f64.
pub fn decimals(n: usize, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    (0..n)
        .map(|_| {
            Point::new(
                Rational::from((r.next_u64() % 10000, 1000u32)),
                Rational::from((r.next_u64() % 10000, 1000u32)),
            )
        })
        .collect()
}

/// The integer grid jittered by small random non-dyadic rationals.
pub fn jittered_grid(k: i64, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    let mut pts = Vec::new();
    for x in 0..k {
        for y in 0..k {
            let jx = Rational::from(((r.next_u64() % 201) as i64 - 100, 337u32));
            let jy = Rational::from(((r.next_u64() % 201) as i64 - 100, 337u32));
            pts.push(Point::new(Rational::from(x) + jx, Rational::from(y) + jy));
        }
    }
    pts
}

/// Rational points on the unit circle ((1-t²)/(1+t²), 2t/(1+t²)), plus its centre.
pub fn cocircular(n: usize) -> Vec<Point> {
    let mut pts = vec![Point::new(Rational::new(), Rational::new())];
    for i in 0..n {
        let t = Rational::from((2 * i as i64 - n as i64, 7u32));
        let d = Rational::from(t.square_ref()) + 1u32;
        let x = (Rational::from(1u32) - Rational::from(t.square_ref())) / &d;
        let y = Rational::from(&t * 2u32) / d;
        pts.push(Point::new(x, y));
    }
    pts
}

/// Points on three lines through rational points.
pub fn lines(n: usize, seed: u64) -> Vec<Point> {
    let mut r = SplitMix64(seed);
    (0..n)
        .map(|i| {
            let t = Rational::from((r.next_u64() % 1000, 97u32));
            match i % 3 {
                0 => Point::new(t.clone(), Rational::from(&t / 3u32) + 1u32),
                1 => Point::new(Rational::from(5u32) - &t, t),
                _ => Point::new(Rational::from((1, 2)), t),
            }
        })
        .collect()
}

/// The fixture cases: name and points.
pub fn fixture_cases() -> Vec<(String, Vec<Point>)> {
    let mut c: Vec<(String, Vec<Point>)> = Vec::new();
    for (n, seed) in [(50, 1), (200, 2), (500, 3), (1000, 4)] {
        c.push((
            format!("uniform_f64_{n}_s{seed}"),
            uniform(n, seed, 1.0, 0.0),
        ));
    }
    c.push(("offset_f64_400".into(), uniform(400, 5, 1e-3, 1e6)));
    c.push(("huge_f64_300".into(), uniform(300, 6, 1e300, 0.0)));
    c.push(("tiny_f64_300".into(), uniform(300, 7, 1e-300, 0.0)));
    for (k, n, seed) in [(12, 40, 8), (12, 80, 9), (16, 150, 10), (6, 36, 11)] {
        c.push((format!("grid{k}_{n}_s{seed}"), grid_subset(k, n, seed)));
    }
    c.push(("jittered_grid_15".into(), jittered_grid(15, 12)));
    for (n, seed, den) in [(100, 13, 1000), (300, 14, 50), (800, 15, 100000)] {
        c.push((format!("rationals_{n}_d{den}"), rationals(n, seed, den)));
    }
    c.push(("decimals_300".into(), decimals(300, 16)));
    c.push(("decimals_1000".into(), decimals(1000, 17)));
    c.push(("cocircular_24".into(), cocircular(24)));
    c.push(("lines_120".into(), lines(120, 18)));
    let mut mixed = uniform(150, 19, 4.0, 0.0);
    mixed.extend(rationals(150, 20, 30));
    c.push(("mixed_300".into(), mixed));
    let mut dups = rationals(60, 21, 9);
    dups.extend(dups.clone().into_iter().step_by(7));
    c.push(("duplicates_69".into(), dups));
    c.push((
        "square_4".into(),
        vec![
            f64_point(0.0, 0.0),
            f64_point(1.0, 0.0),
            f64_point(1.0, 1.0),
            f64_point(0.0, 1.0),
        ],
    ));
    c
}
