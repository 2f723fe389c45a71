//! Free regions, checked independently of how they are built: points just
//! inside every boundary piece keep the Delaunay triangulation when the
//! node moves there, points just outside change it (recomputed from
//! scratch); the stability radius is a distance to the boundary; special
//! nodes (hull, degenerate) behave as the proofs say.

mod common;

use common::*;
use proptest::prelude::*;
use rug::Rational;
use sadr::exact::{RootPoint, Sign};
use sadr::geom::curve_order::sample_point;
use sadr::geom::{Point, PointSet};
use sadr::mesh::Triangulation;
use sadr::stability::{free_region, FreeRegion, RegionKind};

/// Whether moving `node` (and its duplicates, the same vertex) to `to`
/// keeps the triangulation: recomputed from scratch it has the same
/// triangles, or, where cocircular points elsewhere leave a tie that the
/// fresh one breaks the other way, the kept triangles with the node moved
/// are still Delaunay (every edge locally Delaunay, the hull convex).
fn keeps(t: &Triangulation, node: u32, to: &Point) -> bool {
    let fresh = PointSet::from_points(t.moved_input(node, to))
        .ok()
        .and_then(|s| Triangulation::new(s).ok());
    match fresh {
        None => false,
        Some(m) if m.canonical_triangles() == t.canonical_triangles() => true,
        Some(_) => t
            .with_moved_point(node, to.clone())
            .is_ok_and(|k| k.check_delaunay().is_ok()),
    }
}

/// For every finite boundary piece of P's component: a rational point z
/// strictly inside it, and z ± ε∇g(z) with ε shrunk until, exactly, the
/// inner point satisfies every constraint and the outer one violates only
/// the piece's. Returns (inner, outer) pairs.
fn probes(t: &Triangulation, fr: &FreeRegion) -> Vec<(Point, Point)> {
    let mut out = Vec::new();
    for piece in &fr.boundary {
        let Some(ci) = piece.constraint else { continue };
        let c = &fr.constraints[ci];
        let anchor = t.points().point(c.through[0]);
        let at = |v: Option<usize>| v.map(|v| &fr.vertices[v]);
        let mut z =
            sample_point(&c.g, &anchor, at(piece.from), at(piece.to)).expect("sample point");
        // Another curve may touch the piece there (a tangent line or circle
        // of a degenerate input): then no probe pair exists at z; halve the
        // piece towards its start until no other curve passes through z.
        for _ in 0..60 {
            let touched = fr.used.iter().any(|&k| {
                fr.constraints[k].g != c.g && fr.constraints[k].g.sign_at(&z) == Sign::Zero
            });
            if !touched {
                break;
            }
            let end = RootPoint::rational(z.x.clone(), z.y.clone());
            z = sample_point(&c.g, &anchor, at(piece.from), Some(&end)).expect("sample point");
        }
        assert_eq!(c.g.sign_at(&z), Sign::Zero);
        let two_a = Rational::from(&c.g.a * 2u32);
        let n = [
            Rational::from(&z.x * &two_a) + &c.g.bx,
            Rational::from(&z.y * &two_a) + &c.g.by,
        ];
        let norm = n[0].clone().abs() + n[1].clone().abs();
        let mut eps = Rational::from((1, 1000)) / norm;
        let mut found = None;
        for _ in 0..200 {
            let q = |s: i32| {
                Point::new(
                    Rational::from(&n[0] * &eps) * s + &z.x,
                    Rational::from(&n[1] * &eps) * s + &z.y,
                )
            };
            let (qi, qo) = (q(1), q(-1));
            let inner_ok = fr
                .used
                .iter()
                .all(|&k| fr.constraints[k].g.sign_at(&qi) == Sign::Positive);
            let outer_ok = fr.used.iter().all(|&k| {
                let s = fr.constraints[k].g.sign_at(&qo);
                if fr.constraints[k].g == c.g {
                    s == Sign::Negative
                } else {
                    s == Sign::Positive
                }
            });
            if inner_ok && outer_ok {
                found = Some((qi, qo));
                break;
            }
            eps /= 4u32;
        }
        out.push(found.expect("probe points exist next to a boundary piece"));
    }
    out
}

fn check_node(t: &Triangulation, node: u32) -> usize {
    let fr = free_region(t, node, RegionKind::Free).expect("vertex");
    if fr.p_on_boundary {
        assert_eq!(fr.stability_radius.to_f64_pair(), [0.0, 0.0]);
        return 0;
    }
    assert!(
        !fr.boundary.is_empty(),
        "node {node}: P strictly inside but no boundary"
    );
    assert!(fr.components >= 1);
    let pr = probes(t, &fr);
    for (qi, qo) in &pr {
        assert!(
            keeps(t, node, qi),
            "node {node}: moving inside changed the triangulation"
        );
        assert!(
            !keeps(t, node, qo),
            "node {node}: moving outside kept the triangulation"
        );
    }
    // ρ is at most the distance to any vertex of the boundary, and positive.
    let rho = fr.stability_radius.to_f64_pair();
    assert!(rho[0] > 0.0 && rho[0] <= rho[1]);
    let p = t.points().approx(node);
    for v in &fr.vertices {
        let a = v.approx();
        let d = ((a[0] - p[0]).powi(2) + (a[1] - p[1]).powi(2)).sqrt();
        assert!(
            rho[0] <= d * (1.0 + 1e-9),
            "node {node}: rho {rho:?} > vertex distance {d}"
        );
    }
    if fr.bounded {
        let area = fr.area().to_f64_pair();
        let disc = std::f64::consts::PI * rho[0] * rho[0];
        assert!(
            area[1] >= disc * (1.0 - 1e-9),
            "node {node}: area {area:?} smaller than the disc of radius rho"
        );
    }
    pr.len()
}

fn check_set(points: Vec<Point>, nodes: usize) -> usize {
    let t = Triangulation::new(point_set(&points)).expect("triangulation");
    let mut probes = 0;
    for node in (0..points.len() as u32).take(nodes) {
        if t.is_vertex(node) {
            probes += check_node(&t, node);
        }
    }
    probes
}

#[test]
fn uniform_points_every_node() {
    let n = check_set(uniform(40, 11, 1.0, 0.0), 40);
    assert!(n > 100, "{n} probes");
}

/// Points 1 and 10 of this set are both (4, 7/3): one vertex. Its free
/// region is where the vertex, both copies, can go (moving point 1 alone
/// would leave point 10 behind as a new vertex). Found by the proptest below.
#[test]
fn a_node_with_a_duplicate_moves_with_its_copy() {
    let points = rationals(16, 798280, 50);
    assert_eq!(points[1], points[10]);
    let t = Triangulation::new(point_set(&points)).expect("triangulation");
    assert_eq!(t.duplicates(), &[(1, 10)]);
    let moved = t.moved_input(1, &Point::new(Rational::from((7, 2)), Rational::from(2)));
    assert_eq!(moved[1], moved[10]);
    assert_eq!(check_node(&t, 1), 7, "seven boundary pieces, each probed");
}

#[test]
fn rational_points() {
    check_set(rationals(30, 12, 1000), 30);
    check_set(decimals(30, 13), 30);
}

#[test]
fn triangle_nodes_have_half_plane_regions() {
    let pts = vec![
        f64_point(0.0, 0.0),
        f64_point(4.0, 0.0),
        f64_point(1.0, 3.0),
    ];
    let t = Triangulation::new(point_set(&pts)).expect("triangulation");
    for v in 0..3 {
        let fr = free_region(&t, v, RegionKind::Free).expect("vertex");
        assert_eq!(fr.kind.name(), "hull");
        assert!(!fr.bounded);
        assert_eq!(fr.components, 1);
        // One line: the opposite edge (orientation, convexity merged into it).
        let lines: Vec<_> = fr
            .boundary
            .iter()
            .filter(|b| b.constraint.is_some())
            .collect();
        assert_eq!(lines.len(), 1, "{:?}", fr.boundary);
        assert!(
            fr.boundary.iter().any(|b| b.constraint.is_none()),
            "the circle at infinity closes the cycle"
        );
    }
}

#[test]
fn cocircular_neighbourhood_puts_p_on_the_boundary() {
    // P = (0,0) is cocircular with its neighbours (2,0), (2,2), (0,2):
    // whichever diagonal the square gets, a lateral or a radial circle
    // passes through P.
    let pts = vec![
        f64_point(0.0, 0.0),
        f64_point(2.0, 0.0),
        f64_point(2.0, 2.0),
        f64_point(0.0, 2.0),
        f64_point(-2.0, 1.0),
        f64_point(1.0, -2.0),
        f64_point(-2.0, -2.0),
        f64_point(-1.0, 3.0),
        f64_point(3.0, -1.0),
    ];
    let t = Triangulation::new(point_set(&pts)).expect("triangulation");
    let fr = free_region(&t, 0, RegionKind::Free).expect("vertex");
    assert_ne!(fr.kind.name(), "hull");
    assert!(fr.p_on_boundary);
    assert_eq!(fr.stability_radius.to_f64_pair(), [0.0, 0.0]);
    // The closure of a component still contains P, and probes around its
    // pieces behave: every other node is checked as usual.
    assert!(
        fr.components >= 1 && !fr.boundary.is_empty(),
        "{:?}",
        fr.boundary
    );
    for v in 1..pts.len() as u32 {
        let other = free_region(&t, v, RegionKind::Free).expect("vertex");
        if !other.p_on_boundary {
            assert!(other.stability_radius.to_f64_pair()[0] > 0.0);
        }
    }
}

#[test]
fn thesis_lateral_region_differs_at_reflex_link_vertices() {
    let pts = uniform(300, 21, 1.0, 0.0);
    let t = Triangulation::new(point_set(&pts)).expect("triangulation");
    let (mut reflex, mut empty_at_reflex, mut interior) = (0, 0, 0);
    for v in 0..300u32 {
        let exact = free_region(&t, v, RegionKind::Lateral).expect("vertex");
        if exact.kind.name() != "interior" {
            continue;
        }
        interior += 1;
        let has_reflex = exact.used.iter().any(|&k| exact.constraints[k].g.a > 0);
        let thesis = free_region(&t, v, RegionKind::ThesisLateral).expect("vertex");
        if has_reflex {
            reflex += 1;
            // P is strictly outside every reflex triple's circle, so the
            // intersection of discs does not contain P.
            assert!(
                thesis.p_on_boundary || thesis.boundary.is_empty(),
                "node {v}"
            );
            empty_at_reflex += 1;
        } else {
            assert_eq!(
                thesis.boundary.len(),
                exact.boundary.len(),
                "node {v}: convex link, same region"
            );
        }
    }
    assert!(
        interior > 150 && reflex > 20 && empty_at_reflex == reflex,
        "{interior} {reflex}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn random_small_sets(seed in 0u64..1_000_000, n in 8usize..30) {
        check_set(uniform(n, seed, 1.0, 0.0), 6);
    }

    /// Small integer points: cocircular and collinear subsets, repeats.
    #[test]
    fn integer_grid_sets(v in proptest::collection::vec((0i32..7, 0i32..7), 6..30)) {
        let pts: Vec<Point> = v.iter().map(|&(x, y)| f64_point(x as f64, y as f64)).collect();
        if Triangulation::new(point_set(&pts)).is_ok() {
            check_set(pts.clone(), pts.len());
        }
    }

    #[test]
    fn random_rational_sets(seed in 0u64..1_000_000) {
        check_set(rationals(16, seed, 50), 5);
    }
}

#[test]
fn fast_stability_radius_agrees_with_the_exact_one() {
    use sadr::stability::constraints::{constraints, neighbourhood};
    use sadr::stability::radius::{stability_radius, stability_radius_fast};
    for points in [
        uniform(400, 31, 1.0, 0.0),
        rationals(200, 32, 1000),
        uniform(200, 33, 1e-3, 1e6),
    ] {
        let t = Triangulation::new(point_set(&points)).expect("triangulation");
        let mut fast = 0;
        for v in 0..points.len() as u32 {
            let nb = neighbourhood(&t, v).expect("vertex");
            let (exact, on) = stability_radius(&constraints(&t, &nb), &t.points().point(v));
            let [elo, ehi] = exact.to_f64_pair();
            if let Some(([lo, hi], fon)) = stability_radius_fast(&t, v) {
                fast += 1;
                assert!(!on && !fon);
                // Both enclose the same number.
                assert!(
                    lo <= ehi && elo <= hi,
                    "node {v}: fast [{lo}, {hi}] vs exact [{elo}, {ehi}]"
                );
                assert!(
                    hi - lo <= 1e-6 * hi + 1e-15,
                    "node {v}: fast interval too wide: [{lo}, {hi}]"
                );
            }
        }
        assert!(
            fast * 10 >= points.len() * 9,
            "fast path used for {fast} of {} nodes",
            points.len()
        );
    }
}

/// The static-bound star path near degeneracy: an integer grid (every
/// interior node on the boundary of its region, cocircular squares) and the
/// same grid jittered by multiples of 2^-40 (nearly cocircular). Wherever
/// the fast path answers, it encloses the exact ρ; where P is on the
/// boundary it declines.
#[test]
fn fast_stability_radius_near_cocircular_points() {
    use sadr::mesh::order::SplitMix64;
    use sadr::stability::constraints::{constraints, neighbourhood};
    use sadr::stability::radius::{stability_radius, stability_radius_fast};
    let mut rng = SplitMix64(41);
    for jitter in [0.0, 1.0 / (1u64 << 40) as f64] {
        let mut points = Vec::new();
        for i in 0..12 {
            for j in 0..12 {
                let (dx, dy) = (rng.next_f64() - 0.5, rng.next_f64() - 0.5);
                points.push(
                    Point::from_f64(
                        i as f64 + jitter * (dx * 64.0).round(),
                        j as f64 + jitter * (dy * 64.0).round(),
                    )
                    .unwrap(),
                );
            }
        }
        let t = Triangulation::new(point_set(&points)).expect("triangulation");
        let (mut answered, mut on_boundary) = (0, 0);
        for v in 0..points.len() as u32 {
            let nb = neighbourhood(&t, v).expect("vertex");
            let (exact, on) = stability_radius(&constraints(&t, &nb), &t.points().point(v));
            let [elo, ehi] = exact.to_f64_pair();
            on_boundary += on as usize;
            if let Some(([lo, hi], fon)) = stability_radius_fast(&t, v) {
                answered += 1;
                assert!(!on && !fon, "node {v}: on the boundary, yet answered");
                assert!(
                    lo <= ehi && elo <= hi,
                    "node {v}: [{lo}, {hi}] vs [{elo}, {ehi}]"
                );
            }
        }
        if jitter == 0.0 {
            // Every node of a grid has a cocircular neighbourhood.
            assert_eq!((answered, on_boundary), (0, 144));
        } else {
            assert!(
                answered > 0 && on_boundary < 144,
                "{answered} {on_boundary}"
            );
        }
    }
}

/// ρ of every node at once (`stability_radii`: the edge pass, the per-node
/// path where it declines) against each node's exact ρ: the same
/// on-boundary flag, overlapping enclosures, at most 10⁻⁶ wide; `None`
/// exactly for points that are no vertex. Returns how many nodes are on
/// their region's boundary.
fn check_radii_at_once(name: &str, points: &[Point]) -> usize {
    use sadr::stability::constraints::{constraints, neighbourhood};
    use sadr::stability::radius::{stability_radii, stability_radius};
    let t = Triangulation::new(point_set(points)).expect("triangulation");
    let radii = stability_radii(&t);
    let mut on_boundary = 0;
    for v in 0..points.len() as u32 {
        if !t.is_vertex(v) {
            assert_eq!(radii.of(v), None, "{name}: {v} is no vertex");
            continue;
        }
        let nb = neighbourhood(&t, v).expect("vertex");
        let (exact, on) = stability_radius(&constraints(&t, &nb), &t.points().point(v));
        let [elo, ehi] = exact.to_f64_pair();
        let ([lo, hi], fon) = radii.of(v).expect("a radius");
        assert_eq!(on, fon, "{name} node {v}");
        on_boundary += on as usize;
        assert!(
            lo <= ehi && elo <= hi,
            "{name} node {v}: [{lo}, {hi}] vs [{elo}, {ehi}]"
        );
        assert!(hi - lo <= 1e-6 * hi, "{name} node {v}: [{lo}, {hi}]");
    }
    on_boundary
}

/// Uniform points, small rationals (not f64: per node), an integer grid
/// (every node on its boundary) and a set with repeated points.
#[test]
fn all_radii_at_once_agree_with_each_node() {
    let grid: Vec<Point> = (0..64)
        .map(|k| Point::from_f64((k % 8) as f64, (k / 8) as f64).unwrap())
        .collect();
    assert_eq!(check_radii_at_once("grid", &grid), 64);
    let mut repeated = uniform(120, 52, 1.0, 0.0);
    repeated.extend(repeated[..10].to_vec());
    for (name, points) in [
        ("uniform", uniform(500, 51, 1.0, 0.0)),
        ("rationals", rationals(150, 53, 1000)),
        ("repeated", repeated),
    ] {
        assert_eq!(check_radii_at_once(name, &points), 0, "{name}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Small integer points (cocircular and collinear subsets, repeats)
    /// and the same jittered by multiples of 2^-30 (nearly so).
    #[test]
    fn radii_at_once_on_integer_sets(
        v in proptest::collection::vec((0i32..9, 0i32..9, -8i32..8, -8i32..8), 8..60),
        jitter in proptest::bool::ANY,
    ) {
        let e = if jitter { 1.0 / (1u64 << 30) as f64 } else { 0.0 };
        let pts: Vec<Point> = v
            .iter()
            .map(|&(x, y, dx, dy)| f64_point(x as f64 + e * dx as f64, y as f64 + e * dy as f64))
            .collect();
        if Triangulation::new(point_set(&pts)).is_ok() {
            check_radii_at_once("integers", &pts);
        }
    }
}

/// The float-first construction (`geom::clip`) and the exact one
/// (`geom::region`) give the same region: same component count, the same
/// boundary pieces in the same order, the same vertices as exact one-root
/// points, overlapping areas. Also on rational inputs (rounded f64 shadows)
/// and on degenerate ones, where the float-first path must step aside.
#[test]
fn float_first_equals_exact() {
    let mut sets: Vec<Vec<Point>> = (0..8).map(|s| uniform(300, 100 + s, 1.0, 0.0)).collect();
    sets.push(uniform(300, 7, 1e-3, 12345.0));
    sets.push(rationals(200, 9, 1000));
    sets.push(decimals(200, 10));
    sets.push(jittered_grid(12, 3));
    let (mut fast, mut closed) = (0, 0);
    for points in sets {
        let (f, c) = compare_float_first(&points);
        (fast, closed) = (fast + f, closed + c);
    }
    // The fast path decides nearly every closed-link node of these sets.
    assert!(fast * 100 >= closed * 95, "{fast} of {closed}");
}

/// `free_region_boundary` over one reused storage: the float-first region
/// wherever that path decides (the same as one built afresh), else the
/// exact one (every hull node among them), for every node.
#[test]
fn the_boundary_is_float_first_where_that_decides_and_exact_elsewhere() {
    use sadr::stability::fast_region::{fast_free_region, FastRegion};
    use sadr::stability::free_region::{free_region_boundary, free_region_exact, Boundary};
    let points = uniform(400, 21, 1.0, 0.0);
    let t = Triangulation::new(point_set(&points)).expect("triangulation");
    let on_hull = t.hull();
    let mut storage = FastRegion::default();
    let (mut fast, mut exact, mut hull) = (0, 0, 0);
    for p in 0..points.len() as u32 {
        let fresh = fast_free_region(&t, p);
        match free_region_boundary(&t, p, &mut storage).expect("a vertex") {
            Boundary::Fast(f) => {
                let fresh = fresh.expect("the float-first path decides");
                assert_eq!(f.sources, fresh.sources, "node {p}");
                assert!(f.region.cycles().eq(fresh.region.cycles()), "node {p}");
                fast += 1;
            }
            Boundary::Exact(r) => {
                assert!(fresh.is_none(), "node {p}");
                let b = free_region_exact(&t, p, RegionKind::Free).expect("vertex");
                assert_eq!(r.boundary, b.boundary, "node {p}");
                hull += usize::from(on_hull.contains(&p));
                exact += 1;
            }
        }
    }
    assert!(
        fast > 350 && hull == on_hull.len() && exact >= hull,
        "{fast} {exact} {hull}"
    );
}

/// Every node the float-first path builds, against the exact construction;
/// (nodes built float-first, nodes with a closed link).
fn compare_float_first(points: &[Point]) -> (usize, usize) {
    use sadr::stability::fast_region::fast_free_region;
    use sadr::stability::free_region::free_region_exact;
    let t = Triangulation::new(point_set(points)).expect("triangulation");
    let mut fast = 0;
    for p in 0..points.len() as u32 {
        if !t.is_vertex(p) {
            continue;
        }
        let Some(f) = fast_free_region(&t, p) else {
            continue;
        };
        fast += 1;
        let a = sadr::stability::free_region::free_region_float_first(&t, p)
            .expect("a float-first region matches the exact constraint list");
        let b = free_region_exact(&t, p, RegionKind::Free).expect("vertex");
        assert_eq!(a.components, b.components, "node {p}");
        assert_eq!(a.components, f.region.cycle_count(), "node {p}");
        assert_eq!(a.boundary, b.boundary, "node {p}");
        assert_eq!(a.vertices.len(), b.vertices.len(), "node {p}");
        for (x, y) in a.vertices.iter().zip(&b.vertices) {
            assert!(x.same(y), "node {p}: {x:?} vs {y:?}");
        }
        assert!(
            a.area().lo <= b.area().hi && b.area().lo <= a.area().hi,
            "node {p}"
        );
        assert!(!a.p_on_boundary && a.bounded);
    }
    let closed = (0..points.len() as u32)
        .filter(|&p| sadr::stability::neighbourhood(&t, p).is_some_and(|nb| nb.closed))
        .count();
    (fast, closed)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Near-degenerate sets, where the float-first path's certified bounds
    /// are tested hardest: small integer points (cocircular and collinear
    /// subsets) moved by multiples of 2^-k, k from 20 to 50.
    #[test]
    fn float_first_equals_exact_near_cocircular_points(
        v in proptest::collection::vec((0i32..8, 0i32..8, -8i32..8, -8i32..8), 12..50),
        k in 20i32..50,
    ) {
        let e = 2f64.powi(-k);
        let pts: Vec<Point> = v
            .iter()
            .map(|&(x, y, dx, dy)| f64_point(x as f64 + e * dx as f64, y as f64 + e * dy as f64))
            .collect();
        if Triangulation::new(point_set(&pts)).is_ok() {
            compare_float_first(&pts);
        }
    }
}

/// Four cocircular link points give two lateral sources with the same
/// curve and side; the exact list merges them. The float-first path, which clips with only one of them here,
/// names the boundary as the exact list does (a case proptest found).
#[test]
fn float_first_names_merged_constraints_as_the_exact_list() {
    use sadr::stability::constraints::{constraints, ConstraintType};
    use sadr::stability::fast_region::fast_free_region;
    let e = 2f64.powi(-20);
    let v = [
        (2, 1, 0, 0),
        (1, 3, 1, 3),
        (0, 3, -7, 7),
        (2, 3, 6, 7),
        (1, 3, -2, 3),
        (1, 3, 0, 0),
        (0, 0, 0, 0),
        (0, 1, 0, 0),
        (0, 4, 0, 0),
    ];
    let points: Vec<Point> = v
        .iter()
        .map(|&(x, y, dx, dy)| f64_point(x as f64 + e * dx as f64, y as f64 + e * dy as f64))
        .collect();
    let t = Triangulation::new(point_set(&points)).expect("triangulation");
    let p = 5;
    let f = fast_free_region(&t, p).expect("the float-first path builds node 5");
    let nb = sadr::stability::neighbourhood(&t, p).expect("vertex");
    let all = constraints(&t, &nb);
    assert_eq!((f.sources.len(), all.len()), (17, 16));
    // 3, 1, 4 and 2 are cocircular: the laterals at 1 and at 4 are one
    // curve and side, merged into the first.
    assert!(f
        .sources
        .iter()
        .any(|s| s.ty == ConstraintType::Lateral && s.through() == [1, 4, 2]));
    assert!(all
        .iter()
        .all(|c| !(c.ty == ConstraintType::Lateral && c.through == [1, 4, 2])));
    assert!(all.iter().any(|c| c.ty == ConstraintType::Lateral
        && c.through == [3, 1, 4]
        && c.merged == [ConstraintType::Lateral]));
    compare_float_first(&points);
}

#[test]
fn float_first_steps_aside_on_degenerate_neighbourhoods() {
    use sadr::stability::fast_region::fast_free_region;
    // Cocircular points: P on the boundary of its region.
    let points = cocircular(12);
    let t = Triangulation::new(point_set(&points)).expect("triangulation");
    for p in 0..points.len() as u32 {
        assert!(fast_free_region(&t, p).is_none(), "node {p}");
    }
    // Hull nodes are left to the exact construction.
    let points = uniform(50, 5, 1.0, 0.0);
    let t = Triangulation::new(point_set(&points)).expect("triangulation");
    for p in 0..50u32 {
        if sadr::stability::neighbourhood(&t, p).is_some_and(|nb| !nb.closed) {
            assert!(fast_free_region(&t, p).is_none(), "node {p}");
        }
    }
}

#[test]
fn all_radii_in_memory_order_are_each_nodes_radius() {
    use sadr::stability::radius::{stability_radii, stability_radius_bounds};
    let t = Triangulation::new(PointSet::from_points(uniform(400, 29, 1.0, 0.0)).expect("p"))
        .expect("t");
    let all = stability_radii(&t);
    assert_eq!(all.len(), 400);
    let mut some = 0;
    for v in 0..400u32 {
        // Two computations (edge pass, per node) of one number.
        let (([lo, hi], on), ([l, h], o)) =
            (all.of(v).unwrap(), stability_radius_bounds(&t, v).unwrap());
        assert!(
            on == o && lo <= h && l <= hi,
            "node {v}: [{lo}, {hi}] vs [{l}, {h}]"
        );
        some += all.of(v).is_some() as usize;
    }
    assert_eq!(all.of(400), None);
    assert_eq!(some, 400);
}

/// ρ against an independent computation at every node of uniform,
/// rational, decimal, offset and jittered-grid sets (hull nodes included):
/// the constraints listed again from the table of `DESIGN.md`, their
/// distances in 300-bit MPFR (`common::independent`), the minimum inside
/// sadr's printed interval (tight to 2^-50) and in `free-region`'s; then
/// probes at distance ρ(1 ± 10⁻⁹) towards the nearest curve point: inside,
/// the triangulation is kept, outside it changes. A ρ too small, too large,
/// or taken from a wrong or missing curve fails here.
#[test]
fn radius_matches_an_independent_minimum_distance() {
    use common::independent::{constraints, nearest, step, BITS};
    use rug::Float;
    use sadr::stability::precision::{stability_radius, DEFAULT_BITS};
    let sets = [
        uniform(150, 41, 1.0, 0.0),
        rationals(80, 42, 1000),
        decimals(80, 43),
        uniform(80, 44, 1e-3, 1e6),
        jittered_grid(8, 45),
    ];
    let (mut nodes, mut hull) = (0, 0);
    for points in sets {
        let t = Triangulation::new(point_set(&points)).expect("triangulation");
        for v in 0..points.len() as u32 {
            if !t.is_vertex(v) {
                continue;
            }
            let cs = constraints(&t, v);
            let p = t.points().point(v);
            if cs.iter().any(|c| c.value(&p) <= 0) {
                // P on its boundary: ρ = [0, 0] exactly.
                let (rho, on) = stability_radius(&t, v, DEFAULT_BITS).expect("vertex");
                assert!(on && rho.to_f64_pair() == [0.0, 0.0], "node {v}");
                continue;
            }
            let (i, d, u) = nearest(&cs, &p);
            let slack = Float::with_val(BITS, 1) >> 250u32;
            let (dlo, dhi) = (
                d.clone() * (Float::with_val(BITS, 1) - &slack),
                d.clone() * (Float::with_val(BITS, 1) + &slack),
            );
            let (rho, on) = stability_radius(&t, v, DEFAULT_BITS).expect("vertex");
            assert!(!on, "node {v}: every constraint holds at P");
            let fr = free_region(&t, v, RegionKind::Free).expect("vertex");
            for (what, r) in [
                ("stability", rho),
                ("free-region", fr.stability_radius_to(&t, DEFAULT_BITS)),
            ] {
                assert!(
                    r.lo <= dhi && dlo <= r.hi,
                    "node {v}: {what} ρ [{}, {}] misses the independent {d} ({})",
                    r.lo,
                    r.hi,
                    cs[i].name
                );
                assert!(r.is_tight(DEFAULT_BITS), "node {v}: {what} ρ not tight");
            }
            let ratio = |s: f64| d.clone() * Float::with_val(BITS, s);
            let inner = step(&p, &u, &ratio(1.0 - 1e-9));
            let outer = step(&p, &u, &ratio(1.0 + 1e-9));
            assert!(
                keeps(&t, v, &inner),
                "node {v}: moving {d}·(1 - 1e-9) towards the nearest {} changed the triangulation",
                cs[i].name
            );
            assert!(
                !keeps(&t, v, &outer),
                "node {v}: moving {d}·(1 + 1e-9) across the nearest {} kept the triangulation",
                cs[i].name
            );
            nodes += 1;
            hull += usize::from(t.neighbours(v).contains(&sadr::mesh::dcel::GHOST));
        }
    }
    assert!(
        nodes > 400 && hull > 40,
        "{nodes} nodes, {hull} on the hull"
    );
}

/// A cocircular square away from P (`proofs/free-region.md`, "Ties away
/// from P"): node 6 is strictly inside its region, q = (12, 5/2) is in R,
/// and T moved there is still a Delaunay triangulation, but not the only
/// one: the square's two diagonals both are.
#[test]
fn a_tie_away_from_p_leaves_p_inside_and_the_triangulation_not_unique() {
    let pts: Vec<Point> = [
        (0, 0),
        (2, 0),
        (2, 2),
        (0, 2),
        (9, 1),
        (12, -1),
        (12, 3),
        (15, 1),
        (8, -4),
        (8, 6),
    ]
    .iter()
    .map(|&(x, y)| Point::new(Rational::from(x), Rational::from(y)))
    .collect();
    let t = Triangulation::new(point_set(&pts)).expect("triangulation");
    assert_eq!(
        t.cocircular_edges().len(),
        1,
        "one tie: the square's diagonal"
    );
    let fr = free_region(&t, 6, RegionKind::Free).expect("vertex");
    assert!(!fr.p_on_boundary);
    let rho = fr.stability_radius_to(&t, 50).to_f64_pair();
    assert!((rho[0] - 0.11624763874381927).abs() < 1e-15, "{rho:?}");
    let q = Point::new(Rational::from(12), Rational::from((5, 2)));
    assert!(fr
        .used
        .iter()
        .all(|&k| fr.constraints[k].g.sign_at(&q) == Sign::Positive));
    let moved = t.with_moved_point(6, q.clone()).expect("valid move");
    assert!(
        moved.check_delaunay().is_ok(),
        "T stays a Delaunay triangulation"
    );
    assert_eq!(moved.cocircular_edges().len(), 1, "and the tie stays");
    assert!(keeps(&t, 6, &q));
}
