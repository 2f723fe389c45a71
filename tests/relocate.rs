//! Certified relocation: centroid enclosures against closed forms, targets
//! decided exactly and re-checked by re-triangulation, LEC clearances
//! against their bounds, certificates and tampering.

mod common;

use common::{q, uniform};
use rug::Rational;
use sadr::exact::Interval;
use sadr::geom::boundary_samples::{
    arc_length, cycle_samples, piece_lengths, samples_per_piece, spacing_bound,
};
use sadr::geom::gcircle::GCircle;
use sadr::geom::region::{Curve, Region};
use sadr::geom::region_area::cycle_moments;
use sadr::geom::{Point, PointSet};
use sadr::io::relocate_json::{certificate_json, parse_certificate};
use sadr::mesh::Triangulation;
use sadr::stability::certificate::{check, check_local, Certificate};
use sadr::stability::relocate::{
    in_component, neighbour_changes, relocate, relocate_exact, relocate_float_first, Method,
    Options,
};
use sadr::stability::{free_region, RegionKind};

fn pt(x: &str, y: &str) -> Point {
    Point::new(q(x), q(y))
}

fn contains(i: &Interval, r: &Rational) -> bool {
    i.lo <= *r && i.hi >= *r
}

fn tri(points: Vec<Point>) -> Triangulation {
    Triangulation::new(PointSet::from_points(points).expect("points")).expect("triangulation")
}

/// The disc x² + y² < r² with centre (cx, cy): g = -(|q - c|² - r²).
fn disc(cx: i64, cy: i64, r: i64) -> Curve {
    let g = GCircle::new(
        (-1).into(),
        (2 * cx).into(),
        (2 * cy).into(),
        (r * r - cx * cx - cy * cy).into(),
    )
    .expect("circle");
    Curve {
        g,
        anchor: Point::new(Rational::from(cx + r), Rational::from(cy)),
        known: Vec::new(),
    }
}

#[test]
fn moments_of_a_disc_and_a_half_disc() {
    // Disc of radius 3 about (5, -2): area 9π, centroid (5, -2).
    let curves = vec![disc(5, -2, 3)];
    let region = Region::new(&curves);
    assert_eq!(region.cycles.len(), 1);
    let o = pt("0", "0");
    let [a, mx, my] = cycle_moments(
        &curves,
        &region.vertices,
        &region.cycles[0].pieces,
        &o,
        true,
        128,
    )
    .expect("bounded");
    let cx = mx.div(&a).expect("area > 0");
    let cy = my.div(&a).expect("area > 0");
    assert!(contains(&cx, &Rational::from(5)) && contains(&cy, &Rational::from(-2)));
    assert!(cx.width() < 1e-30 && cy.width() < 1e-30);
    // Upper half of the unit-radius-2 disc about the origin: y > 0 cuts it.
    let half = vec![
        disc(0, 0, 2),
        Curve {
            g: GCircle::new(0.into(), 0.into(), 1.into(), 0.into()).expect("line"),
            anchor: pt("0", "0"),
            known: Vec::new(),
        },
    ];
    let region = Region::new(&half);
    let k = region
        .cycles
        .iter()
        .position(|c| c.area.as_ref().is_some_and(|a| a.lo > 0))
        .expect("outer");
    let [a, mx, my] = cycle_moments(
        &half,
        &region.vertices,
        &region.cycles[k].pieces,
        &o,
        true,
        128,
    )
    .expect("bounded");
    // Area 2π, ȳ = 4r/(3π) = 8/(3π), x̄ = 0.
    let pi = std::f64::consts::PI;
    let [alo, ahi] = a.to_f64_pair();
    assert!(alo <= 2.0 * pi && 2.0 * pi <= ahi && ahi - alo < 1e-14);
    let cy = my.div(&a).expect("area").to_f64_pair();
    assert!(
        cy[0] <= 8.0 / (3.0 * pi) + 1e-15 && cy[1] >= 8.0 / (3.0 * pi) - 1e-15,
        "{cy:?}"
    );
    assert!(contains(&mx.div(&a).expect("area"), &Rational::new()));
}

/// The centre of a square: its free region is the open square, the
/// centroid is P itself, and no method may call P's own position an improvement.
#[test]
fn square_centre_stays_and_is_no_improvement() {
    let t = tri(vec![
        pt("0", "0"),
        pt("2", "0"),
        pt("2", "2"),
        pt("0", "2"),
        pt("1", "1"),
    ]);
    let opts = Options::default();
    let cg = relocate(&t, 4, Method::Cg, &opts).expect("vertex");
    let c = cg.centroid.as_ref().expect("centroid");
    assert!(contains(&c[0], &Rational::from(1)) && contains(&c[1], &Rational::from(1)));
    assert_eq!(cg.target, Some(pt("1", "1")));
    assert!(cg.inside && !cg.improves);
    assert_eq!(
        cg.rho_after.as_ref().map(|r| r.to_f64_pair()),
        Some([1.0, 1.0])
    );
    // The samples are symmetric, so the polygon centroid is exactly (1, 1).
    let poly = relocate(&t, 4, Method::CgPolygon, &opts).expect("vertex");
    assert_eq!(poly.target, Some(pt("1", "1")));
    let lec = relocate(&t, 4, Method::Lec, &opts).expect("vertex");
    let l = lec.lec.as_ref().expect("lec detail");
    assert_eq!(l.samples, 4 * 16);
    assert!(!lec.improves, "ρ = 1 is the best possible here");
    let best = l.optimum_upper.as_ref().expect("bounded").to_f64_pair()[1];
    assert!(best >= 1.0, "the optimum 1 is below the upper bound {best}");
}

fn random_set(n: usize, seed: u64) -> Triangulation {
    tri(uniform(n, seed, 1.0, 0.0))
}

#[test]
fn centroid_boxes_are_narrow_and_decided_exactly() {
    let t = random_set(120, 11);
    let opts = Options::default();
    let (mut inside, mut outside) = (0, 0);
    for v in 0..120u32 {
        let r = relocate(&t, v, Method::Cg, &opts).expect("vertex");
        let fr = free_region(&t, v, RegionKind::Free).expect("vertex");
        let Some([x, y]) = &r.centroid else { continue };
        // Width at most 2^-40 of the diameter (at most 2 here: the unit square).
        assert!(x.width() <= 2f64.powi(-39) && y.width() <= 2f64.powi(-39));
        let p = r.proposed.as_ref().expect("proposed");
        assert!(contains(x, &p.x) && contains(y, &p.y));
        if fr.bounded {
            assert_eq!(r.inside, in_component(&fr, p));
        }
        if r.inside {
            inside += 1;
            // The target keeps the triangulation: recompute it.
            assert_eq!(
                tri(t.moved_input(v, p)).canonical_triangles(),
                t.canonical_triangles(),
                "node {v}"
            );
            assert_eq!(
                r.improves,
                r.rho_before.below(r.rho_after.as_ref().expect("rho"))
            );
        } else {
            outside += 1;
            assert!(r.target.is_none() && r.reason.is_some());
            // Outside, exactly: some constraint fails or another component.
            let violated = r
                .constraints
                .iter()
                .any(|c| c.g.sign_at(p) != sadr::exact::Sign::Positive);
            assert!(violated || fr.components > 1, "node {v}");
        }
    }
    assert!(inside > 100, "{inside} inside");
    let _ = outside;
}

/// Both certified, so they must overlap.
fn overlap(a: &Interval, b: &Interval) -> bool {
    a.lo <= b.hi && b.lo <= a.hi
}

#[test]
fn float_first_cg_agrees_with_the_exact_path() {
    let opts = Options::default();
    let mut fast = 0;
    // The unit square; far from the origin at a small scale, where no f64
    // box can be 2^-40 of the region wide (ulp(10³) ≫ 10⁻¹⁶), so the box is
    // kept about P and the target is P plus a short offset (not an f64);
    // and a large scale (wider integers).
    for (n, seed, scale, offset) in [
        (400, 3, 1.0, 0.0),
        (300, 8, 1.0, 0.0),
        (250, 21, 1.0, 0.0),
        (200, 4, 1e-3, 1e3),
        (200, 6, 1e6, -5e5),
    ] {
        let t = tri(uniform(n, seed, scale, offset));
        let (before, mut wide_targets) = (fast, 0);
        for v in 0..n as u32 {
            let Some(f) = relocate_float_first(&t, v, Method::Cg, &opts) else {
                continue;
            };
            let q = f.proposed.as_ref().expect("proposed");
            if Point::from_f64(q.approx()[0], q.approx()[1]).as_ref() != Some(q) {
                wide_targets += 1;
            }
            fast += 1;
            let e = relocate_exact(&t, v, Method::Cg, &opts).expect("vertex");
            let ([fx, fy], [ex, ey]) = (f.centroid.clone().unwrap(), e.centroid.clone().unwrap());
            assert!(
                overlap(&fx, &ex) && overlap(&fy, &ey),
                "node {v}: centroid boxes"
            );
            let tol = 2f64.powi(-39) * scale;
            assert!(fx.width() <= tol && fy.width() <= tol, "node {v}");
            assert!(overlap(&f.rho_before, &e.rho_before), "node {v}");
            // The same constraints, one for one: positive multiples of the
            // exact path's primitive ones, equal once made primitive.
            assert_eq!(f.constraints.len(), e.constraints.len());
            for (a, b) in f.constraints.iter().zip(&e.constraints) {
                assert_eq!((a.ty, &a.through), (b.ty, &b.through), "node {v}");
                assert_eq!(a.g.primitive(), b.g, "node {v}");
                let raw = [a.g.a.clone(), a.g.bx.clone(), a.g.by.clone(), a.g.c.clone()];
                assert!(b.g.is_positive_multiple(&raw), "node {v}");
            }
            let fr = free_region(&t, v, RegionKind::Free).expect("vertex");
            let q = f.proposed.as_ref().expect("proposed");
            assert!(contains(&fx, &q.x) && contains(&fy, &q.y));
            // Its own exact decision, by the exact region.
            assert_eq!(f.inside, in_component(&fr, q), "node {v}");
            if f.inside {
                // Its certificate holds, f64 target or not.
                let claim = sadr::stability::certificate::Claim::of(&f).expect("claim");
                assert!(check_local(&t, &claim).holds(), "set {seed} node {v}");
                let (rho, _) = sadr::stability::stability_radius(&fr.constraints, q);
                assert!(overlap(f.rho_after.as_ref().unwrap(), &rho), "node {v}");
                assert_eq!(f.target.as_ref(), Some(q));
                assert_eq!(
                    f.improves,
                    f.rho_before.below(f.rho_after.as_ref().unwrap())
                );
            } else {
                assert!(f.target.is_none() && f.reason.is_some());
            }
        }
        let share = (fast - before) as f64 / n as f64;
        assert!(share > 0.85, "set {seed}: {share} float-first");
        if offset == 0.0 || scale > 1.0 {
            assert!(
                wide_targets * 20 < fast - before,
                "set {seed}: {wide_targets}"
            );
        } else {
            assert_eq!(wide_targets, fast - before, "set {seed}");
        }
        // Whichever path runs, the box is as narrow as asked.
        for v in (0..n as u32).step_by(7) {
            let r = relocate(&t, v, Method::Cg, &opts).expect("vertex");
            if let Some([x, y]) = &r.centroid {
                let tol = 2f64.powi(-39) * scale;
                assert!(x.width() <= tol && y.width() <= tol, "set {seed} node {v}");
            }
        }
    }
    assert!(fast > 1000, "{fast} float-first relocations");
}

#[test]
fn float_first_lec_agrees_with_the_exact_path() {
    use sadr::stability::fast_lec::fast_lec;
    use sadr::stability::fast_region::fast_free_region;
    let opts = Options::default();
    let (mut fast, mut ratio, mut sampled, mut closed) = (0, (0.0, 0), 0, 0);
    for (n, seed, scale, offset) in [
        (300, 3, 1.0, 0.0),
        (200, 8, 1.0, 0.0),
        (150, 4, 1e-3, 1e3),
        (150, 6, 1e6, -5e5),
    ] {
        let t = tri(uniform(n, seed, scale, offset));
        let (before, closed_before) = (fast, closed);
        for v in 0..n as u32 {
            closed += fast_free_region(&t, v).is_some() as usize;
            let Some(f) = relocate_float_first(&t, v, Method::Lec, &opts) else {
                continue;
            };
            fast += 1;
            let e = relocate_exact(&t, v, Method::Lec, &opts).expect("vertex");
            let fr = free_region(&t, v, RegionKind::Free).expect("vertex");
            // Inside by construction, decided exactly by the exact region.
            let q = f.target.as_ref().expect("target");
            assert!(f.inside && in_component(&fr, q), "set {seed} node {v}");
            let (rho, _) = sadr::stability::stability_radius(&fr.constraints, q);
            let (fa, ea) = (f.rho_after.as_ref().unwrap(), e.rho_after.as_ref().unwrap());
            assert!(overlap(fa, &rho), "node {v}");
            // Both bound the same optimum.
            let (fl, el) = (f.lec.as_ref().unwrap(), e.lec.as_ref().unwrap());
            let (fu, eu) = (
                fl.optimum_upper.as_ref().unwrap(),
                el.optimum_upper.as_ref().unwrap(),
            );
            assert!(fa.lo <= eu.hi && ea.lo <= fu.hi, "set {seed} node {v}");
            if offset == 0.0 {
                // Unit square (far from the origin the exact path's f64
                // circumcentres, absolute, lose digits the relative ones keep).
                ratio.0 += fa.to_f64_pair()[0] / ea.to_f64_pair()[0];
                ratio.1 += 1;
            }
            let claim = sadr::stability::certificate::Claim::of(&f).expect("claim");
            assert!(check_local(&t, &claim).holds(), "set {seed} node {v}");
            if v % 5 != 0 {
                continue;
            }
            // Every sample within e of a constraint curve (exactly), every
            // vertex of the exact region within the spacing bound of one.
            let ffr = fast_free_region(&t, v).expect("fast region");
            let l = fast_lec(&t, v, &ffr, &f.constraints, opts.samples).expect("fast lec");
            let p = t.points().point(v);
            let abs: Vec<Point> = l
                .samples
                .iter()
                .map(|s| {
                    let d = Point::from_f64(s[0], s[1]).expect("f64");
                    Point::new(Rational::from(&p.x + &d.x), Rational::from(&p.y + &d.y))
                })
                .collect();
            for s in &abs {
                let (d, _) = sadr::stability::stability_radius(&fr.constraints, s);
                assert!(d.lo <= l.sample_error, "set {seed} node {v}: {:?}", d);
            }
            let h = l.detail.spacing.as_ref().unwrap().to_f64_pair()[1];
            for z in &fr.vertices {
                let [x, y] = z.approx();
                let dmin = abs
                    .iter()
                    .map(|s| (s.approx()[0] - x).hypot(s.approx()[1] - y))
                    .fold(f64::INFINITY, f64::min);
                assert!(dmin <= h * (1.0 + 1e-9), "node {v}: {dmin} > {h}");
            }
            assert_eq!(l.decided.target, *q);
            sampled += 1;
        }
        // Every node with a float-first region, but for the odd undecided sign.
        let share = (fast - before) as f64 / (closed - closed_before) as f64;
        assert!(share > 0.97, "set {seed}: {share} float-first");
    }
    // The same search on samples of the same arcs: about the same circles.
    let mean = ratio.0 / ratio.1 as f64;
    assert!((0.97..1.03).contains(&mean), "mean clearance ratio {mean}");
    assert!(
        fast > 600 && sampled > 100,
        "{fast} float-first, {sampled} sampled"
    );
}

/// Every LEC target's bound U on the optimum is within twice its certified
/// clearance: where 4 samples on the longest piece leave it wider, the
/// schedule takes four times as many.
#[test]
fn thin_regions_get_more_samples_until_u_is_within_twice_the_clearance() {
    let t = random_set(200, 41);
    let opts = Options {
        samples: 4,
        ..Options::default()
    };
    let (mut checked, mut retried) = (0, 0);
    for v in 0..200u32 {
        let r = relocate(&t, v, Method::Lec, &opts).expect("vertex");
        let (Some(c), Some(l)) = (&r.rho_after, &r.lec) else {
            continue;
        };
        let Some(u) = &l.optimum_upper else { continue };
        let (lo, hi) = (c.to_f64_pair()[0], u.to_f64_pair()[1]);
        assert!(
            hi <= 2.0 * lo * (1.0 + 1e-5),
            "node {v}: U {hi}, clearance {lo}"
        );
        checked += 1;
        // A first attempt has at most 4 per piece (one more on a circle).
        let pieces = free_region(&t, v, RegionKind::Free)
            .expect("vertex")
            .boundary
            .len();
        retried += usize::from(l.samples > 4 * pieces + 1);
    }
    assert!(
        checked > 100 && retried > 0,
        "{checked} nodes, {retried} retried"
    );
}

#[test]
fn samples_spread_evenly_by_length() {
    // s on the longest piece, ⌈(s + 1) L / L_max⌉ - 1 on the others.
    assert_eq!(
        samples_per_piece(&[1.0, 0.5, 0.01, 0.0, 0.999], 1.0, 16),
        vec![16, 8, 0, 0, 16]
    );
    // Lengths from the component: a longest piece elsewhere (a hole's).
    assert_eq!(samples_per_piece(&[1.0, 2.0], 4.0, 7), vec![1, 3]);
    // No length known: every piece gets s.
    assert_eq!(samples_per_piece(&[0.0, 0.0], 0.0, 5), vec![5, 5]);
    // Arc lengths: a quarter circle of radius 2 either way round.
    let c = Some(([1.0, 1.0], 2.0));
    let (u, w) = ([3.0, 1.0], [1.0, 3.0]);
    let quarter = std::f64::consts::FRAC_PI_2 * 2.0;
    assert!((arc_length(c, true, u, w, false) - quarter).abs() < 1e-12);
    assert!((arc_length(c, false, u, w, false) - 3.0 * quarter).abs() < 1e-12);
    assert_eq!(arc_length(None, true, u, w, false), 8f64.sqrt());
}

#[test]
fn polygon_centroid_converges_to_the_certified_one() {
    let t = random_set(60, 5);
    for v in [3u32, 17, 29] {
        let exact = relocate(&t, v, Method::Cg, &Options::default()).expect("vertex");
        let [x, y] = exact.centroid.as_ref().expect("centroid");
        let poly = relocate(
            &t,
            v,
            Method::CgPolygon,
            &Options {
                samples: 48,
                precision: 40,
            },
        )
        .expect("vertex");
        let p = poly.centroid.as_ref().expect("polygon centroid");
        let d = (p[0].to_f64_pair()[0] - x.to_f64_pair()[0])
            .hypot(p[1].to_f64_pair()[0] - y.to_f64_pair()[0]);
        let rho = exact.rho_before.to_f64_pair()[1];
        // Chords of 48 steps per arc: the polygon loses O(1/48²) of each cap.
        assert!(d < 0.05 * rho.max(1e-3), "node {v}: {d} vs ρ {rho}");
    }
}

#[test]
fn lec_clearance_is_bracketed_and_exact() {
    let t = random_set(80, 23);
    let opts = Options {
        samples: 12,
        precision: 40,
    };
    for v in 0..80u32 {
        let r = relocate(&t, v, Method::Lec, &opts).expect("vertex");
        let (Some(l), Some(c)) = (&r.lec, &r.rho_after) else {
            continue;
        };
        // The sample distance can only overstate the clearance to the arcs
        // (the centre moved by at most c·2^-20 when shortened).
        assert!(
            c.lo <= l.sample_clearance.hi.clone() * (1.0 + 1e-5),
            "node {v}"
        );
        if let Some(u) = &l.optimum_upper {
            assert!(
                c.lo <= u.hi,
                "node {v}: clearance above the optimum's bound"
            );
        }
        assert!(r.inside, "node {v}: LEC targets are inside by construction");
        let fr = free_region(&t, v, RegionKind::Free).expect("vertex");
        let q = r.target.as_ref().expect("target");
        if fr.bounded {
            assert!(in_component(&fr, q));
        }
        // Every vertex of the region, and every chord midpoint's nearest
        // arc point, is within the spacing bound of a sample.
        if let (Some(k), true) = (fr.cycle, fr.bounded) {
            let pieces = &fr.region.cycles[k].pieces;
            let lengths = piece_lengths(&fr.curves, &fr.region.vertices, pieces);
            let longest = lengths.iter().copied().fold(0.0, f64::max);
            let counts = samples_per_piece(&lengths, longest, 12);
            assert_eq!(
                counts.iter().max(),
                Some(&12),
                "node {v}: the longest piece has 12"
            );
            let smp = cycle_samples(&fr.curves, &fr.region.vertices, pieces, &counts);
            let h = spacing_bound(&fr.curves, &fr.region.vertices, pieces, &smp)
                .expect("bounded")
                .to_f64_pair()[1];
            let flat: Vec<[f64; 2]> = smp.iter().flatten().map(|p| p.approx()).collect();
            for z in &fr.vertices {
                let [x, y] = z.approx();
                let d = flat
                    .iter()
                    .map(|s| (s[0] - x).hypot(s[1] - y))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    d <= h * (1.0 + 1e-9),
                    "node {v}: vertex {d} from the samples, bound {h}"
                );
            }
            for s in smp.iter().flatten() {
                assert!(fr
                    .constraints
                    .iter()
                    .all(|c| c.g.sign_at(s) != sadr::exact::Sign::Negative));
                assert!(
                    fr.constraints
                        .iter()
                        .any(|c| c.g.sign_at(s) == sadr::exact::Sign::Zero),
                    "samples are exactly on the boundary"
                );
            }
        }
    }
}

#[test]
fn certificates_hold_and_tampering_fails() {
    let t = random_set(50, 9);
    let opts = Options::default();
    let mut checked = 0;
    for v in [4u32, 12, 30] {
        let r = relocate(&t, v, Method::Lec, &opts).expect("vertex");
        let cert = Certificate::of(&t, &r).expect("target");
        let report = check(&cert);
        assert!(report.holds(), "{:?}", report.checks);
        assert_eq!(report.checks.len(), 6);
        // JSON round trip is exact.
        // JSON round trip is exact (constraints printed primitive: the
        // float-first relocation lists positive multiples).
        let back = parse_certificate(&certificate_json(&cert).to_string()).expect("parses");
        let mut primitive = cert.clone();
        for k in &mut primitive.claim.constraints {
            k.g = k.g.primitive();
        }
        assert_eq!(back, primitive);
        let fails = |c: &Certificate, name: &str| {
            let rep = check(c);
            assert!(!rep.holds());
            assert!(
                rep.checks.iter().any(|k| k.name == name && !k.holds),
                "{name}: {:?}",
                rep.checks
            );
        };
        // Target moved onto a neighbour's circle side: far outside R.
        let mut moved = cert.clone();
        let w = t
            .neighbours(v)
            .into_iter()
            .find(|&w| w != sadr::mesh::dcel::GHOST)
            .expect("neighbour");
        let pw = t.points().point(w);
        moved.claim.target = Point::new(
            Rational::from(&pw.x * 2u32) - &cert.claim.target.x,
            Rational::from(&pw.y * 2u32) - &cert.claim.target.y,
        );
        fails(&moved, "strict");
        // A constraint dropped.
        let mut dropped = cert.clone();
        dropped.claim.constraints.remove(0);
        fails(&dropped, "constraints");
        // Clearance inflated: lo above the true radius.
        let mut inflated = cert.clone();
        inflated.claim.clearance = [
            Rational::from(&cert.claim.clearance[1] * 2u32),
            Rational::from(&cert.claim.clearance[1] * 3u32),
        ];
        fails(&inflated, "clearance");
        // Clearance hi below the truth.
        let mut low = cert.clone();
        low.claim.clearance = [
            Rational::new(),
            Rational::from(&cert.claim.clearance[0] / 2u32),
        ];
        fails(&low, "clearance");
        // The local part agrees with the full check.
        assert!(check_local(&t, &cert.claim).holds());
        checked += 1;
    }
    assert_eq!(checked, 3);
}

/// A node with a duplicate (points 1 and 10 are one vertex): its copy moves
/// with it, in the relocation and in the checker's re-triangulation.
#[test]
fn a_node_with_a_duplicate_is_relocated_with_its_copy() {
    let points = common::rationals(16, 798280, 50);
    let t = tri(points.clone());
    assert_eq!(t.duplicates(), &[(1, 10)]);
    for method in [Method::Cg, Method::Lec] {
        let r = relocate(&t, 1, method, &Options::default()).expect("vertex");
        let q = r.target.clone().expect("a target");
        let cert = Certificate::of(&t, &r).expect("target");
        let report = check(&cert);
        assert!(report.holds(), "{:?}", report.checks);
        assert_eq!(report.checks.len(), 6);
        // Moving point 1 alone would leave a vertex behind at its old place.
        let mut alone = points.clone();
        alone[1] = q.clone();
        assert_ne!(tri(alone).canonical_triangles(), t.canonical_triangles());
        let moved = t.with_moved_point(1, q.clone()).expect("point");
        assert_eq!(
            (moved.points().point(1), moved.points().point(10)),
            (q.clone(), q)
        );
    }
}

fn grid_points(xy: &[(i32, i32)]) -> Vec<Point> {
    xy.iter()
        .map(|&(x, y)| common::f64_point(x as f64, y as f64))
        .collect()
}

/// Integer points with the cocircular rectangle (1,4), (4,4), (4,5), (1,5)
/// far from node 2: its diagonal is a tie, and the moved set's fresh
/// triangulation breaks it the other way. The kept triangles are still a
/// Delaunay triangulation of the moved set, and the checker says so
/// (found by a randomised run of 28,598 certificates).
#[test]
fn a_tie_elsewhere_does_not_fail_the_retriangulation() {
    let t = tri(grid_points(&[
        (3, 2),
        (2, 2),
        (6, 2),
        (4, 5),
        (6, 0),
        (0, 2),
        (4, 0),
        (0, 2),
        (4, 1),
        (3, 1),
        (6, 0),
        (0, 3),
        (1, 4),
        (1, 5),
        (3, 2),
        (6, 2),
        (3, 0),
        (1, 0),
        (6, 0),
        (5, 2),
        (5, 0),
        (5, 3),
        (1, 1),
        (0, 4),
        (0, 0),
        (2, 1),
        (4, 4),
        (5, 4),
        (6, 5),
        (1, 5),
        (3, 1),
        (4, 1),
        (3, 2),
    ]));
    let r = relocate(&t, 2, Method::Cg, &Options::default()).expect("vertex");
    let cert = Certificate::of(&t, &r).expect("a target");
    let moved = tri(t.moved_input(2, &cert.claim.target));
    assert_ne!(
        moved.canonical_triangles(),
        t.canonical_triangles(),
        "the tie breaks the other way"
    );
    let report = check(&cert);
    assert!(report.holds(), "{:?}", report.checks);
    let re = report
        .checks
        .iter()
        .find(|c| c.name == "retriangulation")
        .expect("check 5");
    assert!(re.detail.contains("not unique"), "{}", re.detail);
    // A target that breaks P's own star still fails it.
    let mut far = cert.clone();
    far.claim.target = common::f64_point(0.5, 4.5);
    assert!(!check(&far).holds());
}

/// Cocircular points give two sources on one curve, the same side: the
/// relocation lists the constraint twice, the checker's recomputation
/// merges them, and the two lists are the same set.
#[test]
fn a_constraint_listed_twice_is_one_constraint() {
    let t = tri(grid_points(&[
        (2, 4),
        (1, 6),
        (1, 2),
        (2, 3),
        (4, 2),
        (1, 6),
        (0, 3),
        (4, 5),
        (5, 5),
        (5, 3),
        (2, 5),
        (0, 5),
        (4, 1),
        (0, 4),
        (1, 3),
        (4, 1),
        (3, 6),
        (1, 2),
        (5, 0),
        (0, 6),
        (1, 2),
        (2, 2),
        (1, 2),
        (6, 2),
        (1, 1),
        (3, 0),
        (3, 3),
        (5, 0),
        (1, 0),
        (5, 4),
        (1, 1),
        (4, 0),
        (1, 1),
        (1, 1),
        (2, 4),
    ]));
    let r = relocate(&t, 4, Method::Cg, &Options::default()).expect("vertex");
    let cert = Certificate::of(&t, &r).expect("a target");
    let mut listed: Vec<GCircle> = cert
        .claim
        .constraints
        .iter()
        .map(|c| c.g.primitive())
        .collect();
    let n = listed.len();
    listed.sort_by_key(|g| format!("{g:?}"));
    listed.dedup();
    assert!(listed.len() < n, "some constraint is listed twice");
    let report = check(&cert);
    assert!(report.holds(), "{:?}", report.checks);
    // Dropping one copy keeps the set; dropping both loses a constraint.
    let twice = cert.claim.constraints.iter().position(|c| {
        cert.claim
            .constraints
            .iter()
            .filter(|d| d.g.primitive() == c.g.primitive())
            .count()
            > 1
    });
    let k = twice.expect("a repeated constraint");
    let mut one = cert.clone();
    one.claim.constraints.remove(k);
    assert!(check(&one).holds());
    let g = cert.claim.constraints[k].g.primitive();
    let mut none = cert.clone();
    none.claim.constraints.retain(|c| c.g.primitive() != g);
    assert!(!check(&none).holds());
}

#[test]
fn neighbours_keep_the_connectivity_and_report_their_radii() {
    let t = random_set(70, 31);
    let r = relocate(&t, 10, Method::Cg, &Options::default()).expect("vertex");
    let q = r.target.clone().expect("target");
    let changes = neighbour_changes(&t, &r);
    let deg = t
        .neighbours(10)
        .into_iter()
        .filter(|&w| w != sadr::mesh::dcel::GHOST)
        .count();
    assert_eq!(changes.len(), deg);
    let moved = t.with_moved_point(10, q).expect("point");
    moved.check_delaunay().expect("still Delaunay");
    for c in &changes {
        let after = sadr::stability::radius::stability_radius_of(&moved, c.node)
            .expect("vertex")
            .0;
        assert_eq!(after.to_f64_pair(), c.after.to_f64_pair());
    }
}

#[test]
fn the_checker_takes_any_order_and_rejects_lookalikes() {
    use sadr::mesh::order::SplitMix64;
    use sadr::stability::certificate::Claim;
    let mut rng = SplitMix64(5);
    let pts: Vec<[f64; 2]> = (0..400).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let t = Triangulation::new(PointSet::from_f64(&pts).expect("points")).expect("triangulation");
    let opts = Options::default();
    let mut checked = 0;
    for v in (0..400u32).step_by(37) {
        let r = relocate(&t, v, Method::Cg, &opts).expect("vertex");
        let Some(claim) = Claim::of(&r) else { continue };
        let failed = |c: &Claim| {
            let rep = check_local(&t, c);
            rep.checks.iter().find(|k| !k.holds).map(|k| k.name)
        };
        // As written (in the order of the sources), and in any other order.
        assert_eq!(failed(&claim), None, "node {v}");
        let mut reversed = claim.clone();
        reversed.constraints.reverse();
        assert_eq!(failed(&reversed), None, "node {v}");
        // Listed out of order, a constraint's points are not trusted to
        // name its curve (and may not even be points): the coefficients as
        // given decide, without reading them.
        let mut misnamed = reversed.clone();
        misnamed.constraints[0].through = vec![u32::MAX, 7];
        assert_eq!(failed(&misnamed), None, "node {v}");
        let mut inflated = misnamed.clone();
        inflated.clearance[0] = Rational::from(&claim.clearance[1] * 2u32);
        assert_eq!(failed(&inflated), Some("clearance"), "node {v}");
        // One constraint listed twice in place of another.
        let mut twice = claim.clone();
        twice.constraints[1] = twice.constraints[0].clone();
        assert_eq!(failed(&twice), Some("constraints"), "node {v}");
        // One constraint's other side.
        let mut flipped = claim.clone();
        flipped.constraints[2].g = flipped.constraints[2].g.negated();
        assert_eq!(failed(&flipped), Some("constraints"), "node {v}");
        // The clearance above the truth: the quick path refuses,
        // the exact comparison on the listed constraints names it.
        let mut above = claim.clone();
        above.clearance[0] = Rational::from(&claim.clearance[1] * 2u32);
        assert_eq!(failed(&above), Some("clearance"), "node {v}");
        checked += 1;
    }
    assert!(checked >= 8, "{checked}");
}

mod randomised {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(150))]

        /// Integer points (cocircular quadruples, collinear runs and
        /// repeats galore): every certificate CG and LEC make holds under
        /// the full check (re-triangulation included).
        #[test]
        fn every_certificate_of_a_degenerate_set_holds(
            v in proptest::collection::vec((0i32..7, 0i32..7), 6..30)
        ) {
            let pts: Vec<Point> = v.iter().map(|&(x, y)| common::f64_point(x as f64, y as f64)).collect();
            let Ok(t) = Triangulation::new(PointSet::from_points(pts.clone()).expect("points")) else {
                return Ok(()); // all collinear
            };
            for node in 0..pts.len() as u32 {
                if !t.is_vertex(node) {
                    continue;
                }
                for method in [Method::Cg, Method::Lec] {
                    let r = relocate(&t, node, method, &Options::default()).expect("vertex");
                    if let Some(cert) = Certificate::of(&t, &r) {
                        let report = check(&cert);
                        prop_assert!(report.holds(), "node {} {:?}: {:?}", node, method, report.checks);
                    }
                }
            }
        }
    }
}

/// U against a brute-force optimum on a few dozen nodes: the clearance
/// (distance to the nearest constraint curve, `common::independent`) is
/// maximised over a 100×100 grid on the region's vertex box widened by a
/// quarter on each side and then by a pattern search in 16 directions
/// from the twenty best points, in f64; the winners
/// are then decided exactly (every constraint strictly positive, in P's
/// component) and their clearance computed in 300-bit MPFR. None may
/// exceed LEC's bound U on the optimum, and the best must come within 1 %
/// of the LEC target's certified clearance (else the search would be too
/// weak to test U).
#[test]
fn lec_bound_holds_against_a_brute_force_optimum() {
    use common::independent::{constraints, nearest, BITS};
    use rug::Float;
    let mut checked = 0;
    for seed in [51u64, 52] {
        let t = random_set(60, seed);
        for v in 0..60u32 {
            let r = relocate(&t, v, Method::Lec, &Options::default()).expect("vertex");
            let (Some(l), Some(after)) = (&r.lec, &r.rho_after) else {
                continue;
            };
            let Some(u) = &l.optimum_upper else { continue };
            let fr = free_region(&t, v, RegionKind::Free).expect("vertex");
            let cs = constraints(&t, v);
            let ap: Vec<_> = cs.iter().map(|c| c.approx()).collect();
            let clearance = |z: [f64; 2]| -> f64 {
                if ap.iter().all(|a| a.positive(z)) {
                    ap.iter()
                        .map(|a| a.distance(z))
                        .fold(f64::INFINITY, f64::min)
                } else {
                    -1.0
                }
            };
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for z in fr.vertices.iter().map(|z| z.approx()) {
                for k in 0..2 {
                    lo[k] = lo[k].min(z[k]);
                    hi[k] = hi[k].max(z[k]);
                }
            }
            let w = [hi[0] - lo[0], hi[1] - lo[1]];
            let n = 100;
            let h = [1.5 * w[0] / n as f64, 1.5 * w[1] / n as f64];
            let mut grid: Vec<(f64, [f64; 2])> = (0..=n * n + 2 * n)
                .map(|i| {
                    let (a, b) = ((i % (n + 1)) as f64, (i / (n + 1)) as f64);
                    let z = [lo[0] - w[0] / 4.0 + a * h[0], lo[1] - w[1] / 4.0 + b * h[1]];
                    (clearance(z), z)
                })
                .filter(|(c, _)| *c > 0.0)
                .collect();
            grid.sort_by(|a, b| b.0.total_cmp(&a.0));
            let mut best = Float::with_val(BITS, 0);
            let moves: Vec<[f64; 2]> = (0..16)
                .map(|k| (k as f64 * std::f64::consts::PI / 8.0).sin_cos())
                .map(|(y, x)| [x, y])
                .collect();
            for &(mut c, mut z) in grid.iter().take(20) {
                let mut s = h;
                // At most 4000 moves: a ridge walked at a tiny step could
                // otherwise take for ever.
                for _ in 0..4000 {
                    if s[0] <= w[0] * 1e-13 {
                        break;
                    }
                    let step = moves
                        .iter()
                        .map(|m| [z[0] + m[0] * s[0], z[1] + m[1] * s[1]])
                        .map(|y| (clearance(y), y))
                        .max_by(|a, b| a.0.total_cmp(&b.0))
                        .expect("moves");
                    if step.0 > c {
                        (c, z) = step;
                        s = [(s[0] * 2.0).min(h[0]), (s[1] * 2.0).min(h[1])];
                    } else {
                        s = [s[0] / 2.0, s[1] / 2.0];
                    }
                }
                let zq = Point::from_f64(z[0], z[1]).expect("finite");
                if cs.iter().all(|k| k.value(&zq) > 0) && in_component(&fr, &zq) {
                    let (_, d, _) = nearest(&cs, &zq);
                    best = best.max(&d);
                }
            }
            assert!(
                best <= u.hi,
                "node {v}: a point of clearance {best} beats the bound U = {}",
                u.hi
            );
            assert!(
                best >= after.lo.clone() * 0.99,
                "node {v}: the search found {best}, below LEC's {}",
                after.lo
            );
            checked += 1;
        }
    }
    assert!(checked >= 100, "{checked} nodes");
}

/// The polish's target (`fast_cg::approximate_centroid`, plain f64 from the
/// float-first region) against the certified centroid box of the CG
/// relocation: on every node of 2000 uniform points whose region the
/// float-first path builds, the approximate centroid lies within 10⁻⁹ of
/// the region's extent of the box (a wrong moment formula, a sign error on
/// a complement's segment, would put it far off).
#[test]
fn the_approximate_centroid_lies_in_the_certified_box() {
    use sadr::stability::fast_cg::approximate_centroid;
    use sadr::stability::fast_region::fast_free_region;
    let t = tri(uniform(2000, 17, 1.0, 0.0));
    let mut compared = 0;
    for v in 0..t.num_points() as u32 {
        let Some(fr) = fast_free_region(&t, v) else {
            continue;
        };
        let Some(c) = approximate_centroid(&fr) else {
            continue;
        };
        let Some(rel) = relocate(&t, v, Method::Cg, &Options::default()) else {
            continue;
        };
        let Some(bx) = rel.centroid else { continue };
        let p = t.points().approx(v);
        // The region's extent about P: its cycle's farthest vertex.
        let size = fr
            .region
            .cycle(fr.cycle)
            .iter()
            .map(|pc| {
                let z = &fr.region.vertices[pc.from as usize].z;
                z[0].v.abs().max(z[1].v.abs())
            })
            .fold(0.0, f64::max);
        for k in 0..2 {
            let (lo, hi) = (bx[k].lo.to_f64() - p[k], bx[k].hi.to_f64() - p[k]);
            let slack = 1e-9 * size;
            assert!(
                lo - slack <= c[k] && c[k] <= hi + slack,
                "node {v}: {:?} outside [{lo}, {hi}]",
                c
            );
        }
        compared += 1;
    }
    assert!(compared >= 1900, "{compared} nodes compared");
}
