//! The corpus's families: deterministic generators of inputs, each case a
//! point set (and, for constrained cases, segments and holes) with exact
//! rational coordinates. Every generator takes the seed and the scale and
//! nothing else, so a corpus regenerates byte for byte.

use super::reference::SearchSpace;
use super::{Case, Scale};
use crate::geom::Point;
use crate::mesh::order::SplitMix64;
use rug::{Integer, Rational};

/// A family: its name (the `family` of its cases), what it exercises, and
/// its generator.
pub struct Family {
    pub name: &'static str,
    pub description: &'static str,
    pub make: fn(Scale, u64) -> Vec<Case>,
}

/// Every family, in the manifest's order.
pub const FAMILIES: &[Family] = &[
    Family {
        name: "uniform-f64",
        description: "uniform doubles in the unit square (53 random bits per coordinate)",
        make: uniform_f64,
    },
    Family {
        name: "small-rationals",
        description: "coordinates p/q with 1 <= q <= 12, 0 <= p <= q (distinct points)",
        make: small_rationals,
    },
    Family {
        name: "integer-grid",
        description: "k x k integer grids: every interior node cocircular with its neighbours (rho = 0), the triangulation not unique",
        make: integer_grid,
    },
    Family {
        name: "jittered-grid",
        description: "integer grids with every coordinate moved by a random multiple of 2^-k, |offset| <= 2^-k",
        make: jittered_grid,
    },
    Family {
        name: "rotated-grid",
        description: "integer grids rotated by the rational rotation (3/5, 4/5), exact, and the same rounded to doubles",
        make: rotated_grid,
    },
    Family {
        name: "kettner",
        description: "points (1/2 + i 2^-53, 1/2 + j 2^-53) with the far points (12, 12) and (24, 24) (Kettner et al.'s classroom example)",
        make: kettner,
    },
    Family {
        name: "pythagorean",
        description: "the 108 integer points of x^2 + y^2 = 1105^2 scaled by 2^k, exact and with one-ulp offsets",
        make: pythagorean,
    },
    Family {
        name: "degenerate",
        description: "all cocircular, collinear with one apex, duplicates, clusters a few ulps apart, and inputs that have no triangulation",
        make: degenerate,
    },
    Family {
        name: "scale-sweep",
        description: "one set of 30 doubles scaled by 2^k, k from -1000 to 1000: every answer scales exactly",
        make: scale_sweep,
    },
    Family {
        name: "stability",
        description: "nodes with reflex link vertices, disconnected feasible sets, centroids outside R, P on the boundary; high-degree wheels",
        make: stability,
    },
    Family {
        name: "cgal-fixtures",
        description: "the inputs of the committed CGAL fixtures (tests/fixtures/cgal/dt: CGAL's exact triangles and circumcircles); Delaunay answers only",
        make: cgal_fixtures,
    },
    Family {
        name: "constrained",
        description: "Triangle .poly domains: holes, small input angles (5 and 1 degrees), segments meeting at one vertex",
        make: constrained,
    },
];

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

fn pt(x: Rational, y: Rational) -> Point {
    Point::new(x, y)
}

/// 2^k exactly, for any sign of k.
fn pow2(k: i32) -> Rational {
    let p = Rational::from(Integer::from(1) << k.unsigned_abs());
    if k >= 0 {
        p
    } else {
        p.recip()
    }
}

/// The rational point ((1 - t²)/(1 + t²), 2t/(1 + t²)) of the unit circle.
fn on_unit_circle(t: Rational) -> Point {
    let t2 = Rational::from(t.square_ref());
    let d = Rational::from(&t2 + 1u32);
    pt(
        (Rational::from(1) - &t2) / &d,
        Rational::from(&t * 2u32) / d,
    )
}

fn dyadic(x: f64) -> Rational {
    Rational::from_f64(x).expect("finite")
}

/// A case; its first tag says whether every coordinate is a double ("f64")
/// or not ("rational").
fn case(
    family: &'static str,
    name: String,
    tags: &[&'static str],
    description: String,
    points: Vec<Point>,
) -> Case {
    let doubles = points
        .iter()
        .all(|p| super::as_f64(&p.x).is_some() && super::as_f64(&p.y).is_some());
    let mut all = vec![if doubles { "f64" } else { "rational" }];
    all.extend_from_slice(tags);
    Case {
        id: format!("{family}/{name}"),
        family,
        tags: all,
        description,
        detail: points.len() <= super::reference::DETAIL_POINTS,
        relocated: super::reference::RELOCATED,
        nodes: true,
        points,
        segments: Vec::new(),
        holes: Vec::new(),
    }
}

fn uniform(n: usize, seed: u64) -> Vec<Point> {
    let mut rng = SplitMix64(seed);
    (0..n)
        .map(|_| {
            let x = rng.next_f64();
            pt(dyadic(x), dyadic(rng.next_f64()))
        })
        .collect()
}

fn uniform_f64(scale: Scale, seed: u64) -> Vec<Case> {
    let mut sizes = vec![(10, 1), (100, 1), (300, 1)];
    if scale == Scale::Full {
        sizes.extend([(10, 2), (100, 2), (1000, 2)]);
        sizes.extend((1..=85).map(|s| (10_000, s)));
    }
    sizes
        .into_iter()
        .map(|(n, s)| {
            case(
                "uniform-f64",
                format!("n{n}-s{s}"),
                &["random"],
                format!("{n} uniform doubles in [0, 1)^2, seed {seed}:{s}"),
                uniform(n, seed.wrapping_mul(1_000_003).wrapping_add(s)),
            )
        })
        .collect()
}

fn small_rationals(scale: Scale, seed: u64) -> Vec<Case> {
    let sizes: &[usize] = if scale == Scale::Full {
        &[20, 200, 2000]
    } else {
        &[20, 100]
    };
    sizes
        .iter()
        .map(|&n| {
            let mut rng = SplitMix64(seed ^ 0x5AD1 ^ n as u64);
            let mut seen = std::collections::BTreeSet::new();
            let mut points = Vec::new();
            while points.len() < n {
                let mut r = || {
                    let d = 1 + (rng.next_u64() % 12) as i64;
                    q((rng.next_u64() % (d as u64 + 1)) as i64, d)
                };
                let (x, y) = (r(), r());
                if seen.insert((x.clone(), y.clone())) {
                    points.push(pt(x, y));
                }
                if seen.len() > 20_000 {
                    break;
                }
            }
            case(
                "small-rationals",
                format!("n{n}"),
                &["cocircular"],
                format!("{n} distinct points with coordinates p/q, q <= 12"),
                points,
            )
        })
        .collect()
}

fn grid(k: i64) -> Vec<Point> {
    (0..k)
        .flat_map(|j| (0..k).map(move |i| pt(q(i, 1), q(j, 1))))
        .collect()
}

fn integer_grid(scale: Scale, _seed: u64) -> Vec<Case> {
    let sizes: &[i64] = if scale == Scale::Full {
        &[3, 5, 10, 100, 300]
    } else {
        &[3, 5, 10]
    };
    sizes
        .iter()
        .map(|&k| {
            case(
                "integer-grid",
                format!("k{k}"),
                &["cocircular", "degenerate", "not-unique"],
                format!("the {k} x {k} integer grid"),
                grid(k),
            )
        })
        .collect()
}

fn jittered_grid(scale: Scale, seed: u64) -> Vec<Case> {
    let k: i64 = if scale == Scale::Full { 100 } else { 10 };
    [10u32, 30, 52]
        .iter()
        .map(|&e| {
            let mut rng = SplitMix64(seed ^ (u64::from(e) << 32));
            let unit = pow2(-(e as i32));
            let mut off = || {
                // A multiple of 2^-(e+8) in [-2^-e, 2^-e].
                let m = (rng.next_u64() % 513) as i64 - 256;
                &unit * q(m, 256)
            };
            let points = grid(k)
                .into_iter()
                .map(|p| {
                    let dx = off();
                    pt(p.x + dx, p.y + off())
                })
                .collect();
            let tags: &[&'static str] = &["near-degenerate"];
            case(
                "jittered-grid",
                format!("k{k}-e{e}"),
                tags,
                format!(
                    "the {k} x {k} grid, each coordinate moved by a multiple of 2^-{} up to 2^-{e}",
                    e + 8
                ),
                points,
            )
        })
        .collect()
}

fn rotated_grid(scale: Scale, _seed: u64) -> Vec<Case> {
    let sizes: &[i64] = if scale == Scale::Full {
        &[6, 12, 100]
    } else {
        &[6, 12]
    };
    let mut out = Vec::new();
    for &k in sizes {
        let exact: Vec<Point> = grid(k)
            .into_iter()
            .map(|p| {
                let x = (&p.x * q(3, 5)) - (&p.y * q(4, 5));
                let y = (&p.x * q(4, 5)) + (&p.y * q(3, 5));
                pt(x, y)
            })
            .collect();
        let rounded: Vec<Point> = exact
            .iter()
            .map(|p| pt(dyadic(p.x.to_f64()), dyadic(p.y.to_f64())))
            .collect();
        out.push(case(
            "rotated-grid",
            format!("k{k}-exact"),
            &["cocircular", "degenerate", "not-unique", "tilted"],
            format!("the {k} x {k} grid rotated by (3/5, 4/5), exact: still cocircular"),
            exact,
        ));
        out.push(case(
            "rotated-grid",
            format!("k{k}-rounded"),
            &["near-degenerate", "tilted"],
            format!("the {k} x {k} grid rotated by (3/5, 4/5), coordinates rounded to the nearest doubles"),
            rounded,
        ));
    }
    out
}

fn kettner(scale: Scale, _seed: u64) -> Vec<Case> {
    let sizes: &[i64] = if scale == Scale::Full {
        &[4, 8, 32]
    } else {
        &[4, 8]
    };
    sizes
        .iter()
        .map(|&k| {
            let u = pow2(-53);
            let mut points: Vec<Point> = (0..k)
                .flat_map(|j| {
                    let u = u.clone();
                    (0..k).map(move |i| {
                        pt(
                            q(1, 2) + Rational::from(&u * i),
                            q(1, 2) + Rational::from(&u * j),
                        )
                    })
                })
                .collect();
            points.push(pt(q(12, 1), q(12, 1)));
            points.push(pt(q(24, 1), q(24, 1)));
            case(
                "kettner",
                format!("k{k}"),
                &["near-degenerate", "collinear"],
                format!(
                    "(1/2 + i 2^-53, 1/2 + j 2^-53), 0 <= i, j < {k}, with (12, 12) and (24, 24)"
                ),
                points,
            )
        })
        .collect()
}

/// The integer points of x² + y² = r².
fn lattice_circle(r: i64) -> Vec<(i64, i64)> {
    let mut out = Vec::new();
    for x in -r..=r {
        let y2 = r * r - x * x;
        let y = (y2 as f64).sqrt().round() as i64;
        if y * y == y2 {
            out.push((x, y));
            if y != 0 {
                out.push((x, -y));
            }
        }
    }
    // Counter-clockwise from the positive x-axis (exact: by quadrant, then
    // by cross product).
    out.sort_by(|a, b| {
        let half = |p: &(i64, i64)| (p.1 < 0 || (p.1 == 0 && p.0 < 0)) as u8;
        half(a)
            .cmp(&half(b))
            .then_with(|| 0.cmp(&(a.0 * b.1 - a.1 * b.0)))
    });
    out
}

fn pythagorean(scale: Scale, seed: u64) -> Vec<Case> {
    let circle = lattice_circle(1105);
    let exps: &[i32] = if scale == Scale::Full {
        &[-40, -20, 0, 20, 40]
    } else {
        &[0, 20]
    };
    let mut out = Vec::new();
    for &k in exps {
        let s = pow2(k);
        let exact: Vec<Point> = circle
            .iter()
            .map(|&(x, y)| pt(Rational::from(&s * x), Rational::from(&s * y)))
            .collect();
        let mut rng = SplitMix64(seed ^ 0x1105 ^ (k as u64));
        let nudged: Vec<Point> = exact
            .iter()
            .map(|p| {
                let x = p.x.to_f64();
                let x = match rng.next_u64() % 3 {
                    0 => f64::from_bits(x.to_bits() + 1),
                    1 if x != 0.0 => f64::from_bits(x.to_bits() - 1),
                    _ => x,
                };
                pt(dyadic(x), p.y.clone())
            })
            .collect();
        out.push(case(
            "pythagorean",
            format!("r1105-e{k}"),
            &["cocircular", "degenerate", "not-unique"],
            format!(
                "the {} integer points of x^2 + y^2 = 1105^2, times 2^{k}",
                circle.len()
            ),
            exact,
        ));
        out.push(case(
            "pythagorean",
            format!("r1105-e{k}-ulp"),
            &["near-degenerate"],
            "the same, each x moved by -1, 0 or +1 ulp (seeded)".to_string(),
            nudged,
        ));
    }
    out
}

fn degenerate(_scale: Scale, seed: u64) -> Vec<Case> {
    let mut out = Vec::new();
    for n in [8i64, 16] {
        let points = (0..n)
            .map(|k| on_unit_circle(q(2 * k - n + 1, n + 1)))
            .collect();
        out.push(case(
            "degenerate",
            format!("cocircular-{n}"),
            &["cocircular", "degenerate", "not-unique", "hull"],
            format!("{n} rational points of the unit circle"),
            points,
        ));
    }
    let mut line: Vec<Point> = (0..12).map(|i| pt(q(i, 1), q(i, 2))).collect();
    line.push(pt(q(3, 1), q(5, 1)));
    out.push(case(
        "degenerate",
        "collinear-apex".into(),
        &["collinear", "degenerate", "hull"],
        "12 points on y = x/2 and one apex above them".into(),
        line,
    ));
    let mut dup = uniform(40, seed ^ 0xD0B1);
    for i in 0..10 {
        dup.push(dup[i * 3].clone());
    }
    out.push(case(
        "degenerate",
        "duplicates".into(),
        &["duplicates"],
        "40 uniform doubles, then 10 of them again".into(),
        dup,
    ));
    let mut cl = Vec::new();
    for c in [0.25f64, 0.5, 0.75] {
        for i in 0..6u64 {
            let x = f64::from_bits(c.to_bits() + i);
            let y = f64::from_bits((1.0 - c).to_bits() + (i * 7) % 5);
            cl.push(pt(dyadic(x), dyadic(y)));
        }
    }
    out.push(case(
        "degenerate",
        "clusters-ulp".into(),
        &["near-degenerate", "clusters"],
        "three clusters of 6 points a few ulps apart".into(),
        cl,
    ));
    out.push(case(
        "degenerate",
        "all-collinear".into(),
        &["collinear", "rejected"],
        "5 points on one line: no triangle, an error".into(),
        (0..5).map(|i| pt(q(i, 1), q(2 * i, 1))).collect(),
    ));
    out.push(case(
        "degenerate",
        "two-distinct".into(),
        &["duplicates", "rejected"],
        "two distinct points (one repeated): an error".into(),
        vec![
            pt(q(0, 1), q(0, 1)),
            pt(q(1, 1), q(0, 1)),
            pt(q(0, 1), q(0, 1)),
        ],
    ));
    out
}

fn scale_sweep(scale: Scale, seed: u64) -> Vec<Case> {
    let base = uniform(30, seed ^ 0x5CA1E);
    let exps: &[i32] = if scale == Scale::Full {
        &[
            -1000, -700, -500, -300, -100, -10, 0, 10, 100, 300, 500, 700, 1000,
        ]
    } else {
        &[-1000, -100, 0, 100, 1000]
    };
    exps.iter()
        .map(|&k| {
            let s = pow2(k);
            let points = base
                .iter()
                .map(|p| pt(Rational::from(&p.x * &s), Rational::from(&p.y * &s)))
                .collect();
            let mut c = case(
                "scale-sweep",
                format!("e{k}"),
                &["scaled"],
                format!("30 uniform doubles times 2^{k}"),
                points,
            );
            // The scaled copies' regions are e0's, scaled: listed once, and
            // without relocations (the other detailed cases have them; the
            // corpus stays under 5 MB).
            c.detail = k == 0;
            c.relocated = 0;
            c
        })
        .collect()
}

fn wheel(k: i64) -> Vec<Point> {
    // The rim: rational points of the unit circle t ↦ ((1 - t²)/(1 + t²),
    // 2t/(1 + t²)) at t = u/(1 - u²), u = (2j - k)/k (increasing in u, so the
    // points run counter-clockwise all round; j = 0 is (-1, 0)). Exact, no
    // trigonometry: the same on every platform. The centre, off (0, 0), last.
    let mut rim = vec![pt(q(-1, 1), q(0, 1))];
    for j in 1..k {
        let u = q(2 * j - k, k);
        let t = &u / (Rational::from(1) - Rational::from(u.square_ref()));
        rim.push(on_unit_circle(t));
    }
    rim.push(pt(q(1, 1000), q(1, 997)));
    rim
}

/// `n` distinct points of the integer grid {0, …, m − 1}², n in 8..=15
/// and m in 6..=10 drawn from the seed too.
fn small_integers(seed: u64) -> Vec<Point> {
    let mut rng = SplitMix64(seed);
    let n = 8 + (rng.next_u64() % 8) as usize;
    let m = 6 + rng.next_u64() % 5;
    let mut taken = std::collections::HashSet::new();
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let (x, y) = (rng.next_u64() % m, rng.next_u64() % m);
        if taken.insert((x, y)) {
            out.push(Point::from_integers(x as i64, y as i64));
        }
    }
    out
}

/// The first set of the feature's search space (search seeds 0, 1, …
/// mixed into `seed`) in which some node has `feature` (one of
/// `reference::FEATURES`): the search seed, the points, those nodes.
pub fn feature_example(feature: &str, seed: u64) -> Option<(u64, Vec<Point>, Vec<u32>)> {
    let space = super::reference::FEATURES
        .iter()
        .find(|f| f.0 == feature)
        .map_or(SearchSpace::Uniform, |f| f.2);
    (0..4000u64).find_map(|s| {
        let pts = match space {
            SearchSpace::Uniform => uniform(14, seed ^ (s << 20) ^ 0x57AB),
            SearchSpace::SmallIntegers => small_integers(seed ^ (s << 20) ^ 0x1A77),
        };
        let nodes = super::reference::feature_nodes(&pts, feature);
        (!nodes.is_empty()).then_some((s, pts, nodes))
    })
}

/// A feature found: its name, its tag, the nodes that have it.
type Found = (&'static str, &'static str, Vec<u32>);

fn stability(scale: Scale, seed: u64) -> Vec<Case> {
    let mut out = Vec::new();
    let degrees: &[i64] = if scale == Scale::Full {
        &[10, 30, 100, 300, 1000]
    } else {
        &[10, 100, 1000]
    };
    for &k in degrees {
        out.push(case(
            "stability",
            format!("wheel-{k}"),
            &["high-degree", "hull"],
            format!(
                "a wheel: {k} rational points of the unit circle and a centre node of degree {k}"
            ),
            wheel(k),
        ));
    }
    // Small random sets in which a node shows each feature: for each, a
    // set found for an earlier feature that shows it too, else the first
    // seed whose set has it (so the case is fixed).
    let mut found: Vec<(SearchSpace, u64, Vec<Point>, Vec<Found>)> = Vec::new();
    for &(feature, tag, space) in super::reference::FEATURES {
        // A set already found that shows the feature too carries it.
        let shown = found.iter_mut().filter(|f| f.0 == space).find_map(|f| {
            let nodes = super::reference::feature_nodes(&f.2, feature);
            (!nodes.is_empty()).then_some((f, nodes))
        });
        if let Some((f, nodes)) = shown {
            f.3.push((feature, tag, nodes));
        } else if let Some((s, pts, nodes)) = feature_example(feature, seed) {
            found.push((space, s, pts, vec![(feature, tag, nodes)]));
        }
    }
    for (space, s, points, features) in found {
        let tags: Vec<&'static str> = features.iter().map(|f| f.1).collect();
        let what: Vec<String> = features
            .iter()
            .map(|(f, _, nodes)| format!("{f} at node(s) {nodes:?}"))
            .collect();
        let (id, set) = match space {
            SearchSpace::Uniform => (format!("features-s{s}"), "14 uniform doubles".to_string()),
            SearchSpace::SmallIntegers => (
                format!("integer-features-s{s}"),
                format!("{} points of a small integer grid", points.len()),
            ),
        };
        out.push(case(
            "stability",
            id,
            &tags,
            format!("{set} (search seed {s}): {}", what.join("; ")),
            points,
        ));
    }
    out
}

fn cgal_fixtures(_scale: Scale, _seed: u64) -> Vec<Case> {
    super::fixtures::fixture_cases()
        .into_iter()
        .map(|(name, points)| {
            let mut c = case(
                "cgal-fixtures",
                name.replace('_', "-"),
                &["cgal"],
                format!("the input of tests/fixtures/cgal/dt/{name}.json"),
                points,
            );
            c.detail = false;
            c.nodes = false;
            c
        })
        .collect()
}

fn poly_case(
    name: &str,
    tags: &[&'static str],
    description: &str,
    points: Vec<Point>,
    segments: Vec<(u32, u32)>,
    holes: Vec<Point>,
) -> Case {
    let mut c = case("constrained", name.into(), tags, description.into(), points);
    c.segments = segments;
    c.holes = holes;
    c
}

fn ring(n: u32, first: u32) -> Vec<(u32, u32)> {
    (0..n).map(|i| (first + i, first + (i + 1) % n)).collect()
}

fn constrained(_scale: Scale, _seed: u64) -> Vec<Case> {
    let mut out = Vec::new();
    let square_hole = vec![
        pt(q(0, 1), q(0, 1)),
        pt(q(1, 1), q(0, 1)),
        pt(q(1, 1), q(1, 1)),
        pt(q(0, 1), q(1, 1)),
        pt(q(2, 5), q(2, 5)),
        pt(q(3, 5), q(2, 5)),
        pt(q(3, 5), q(3, 5)),
        pt(q(2, 5), q(3, 5)),
    ];
    let mut segs = ring(4, 0);
    segs.extend(ring(4, 4));
    out.push(poly_case(
        "square-hole",
        &["hole"],
        "the unit square with the hole [2/5, 3/5]^2",
        square_hole,
        segs,
        vec![pt(q(1, 2), q(1, 2))],
    ));
    // Small input angles: a thin wedge at the origin, its tip angle the
    // direction (1, tan θ) rounded to a short rational.
    for (deg, slope) in [(5, q(35, 400)), (1, q(7, 401))] {
        let pts = vec![
            pt(q(0, 1), q(0, 1)),
            pt(q(1, 1), q(0, 1)),
            pt(q(1, 1), slope.clone()),
            pt(q(1, 2), q(-1, 4)),
        ];
        out.push(poly_case(
            &format!("angle-{deg}deg"),
            &["small-angle"],
            &format!("two segments from the origin at about {deg} degrees (slope {slope}) inside a quadrilateral"),
            pts,
            vec![(0, 1), (0, 2), (1, 2), (0, 3), (3, 1)],
            Vec::new(),
        ));
    }
    // Segments meeting at one vertex: a fan of 8 spokes inside a square.
    let mut pts = vec![pt(q(0, 1), q(0, 1))];
    let rim = [
        (4, 0),
        (4, 4),
        (0, 4),
        (-4, 4),
        (-4, 0),
        (-4, -4),
        (0, -4),
        (4, -4),
    ];
    for (x, y) in rim {
        pts.push(pt(q(x, 1), q(y, 1)));
    }
    let mut segs: Vec<(u32, u32)> = (1..=8).map(|i| (0, i)).collect();
    segs.extend(ring(8, 1));
    out.push(poly_case(
        "fan-8",
        &["one-vertex"],
        "eight segments meeting at the origin, and the square through their ends",
        pts,
        segs,
        Vec::new(),
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lattice_circle_has_its_108_points_counter_clockwise() {
        let c = lattice_circle(1105);
        assert_eq!(c.len(), 108);
        assert!(c.iter().all(|&(x, y)| x * x + y * y == 1105 * 1105));
        assert_eq!(c[0], (1105, 0));
        for w in c.windows(2) {
            assert!(w[0].0 * w[1].1 - w[0].1 * w[1].0 > 0, "{w:?}");
        }
    }
}
