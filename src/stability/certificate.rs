//! Relocation certificates and their independent checker.
//!
//! A certificate claims: moving node `node` of the point set to `target`
//! keeps the Delaunay triangulation's connectivity, because every listed
//! constraint holds strictly at the target, the list is the node's whole
//! constraint set, and the target's distance to the constraint curves (its
//! stability radius after the move) lies in `clearance`.
//!
//! The checker uses exact arithmetic only (rationals and integers; no
//! filter, no float):
//! 1. `node`: the node is a vertex of the Delaunay triangulation of the points;
//! 2. `constraints`: the listed constraints are exactly the node's
//!    constraints recomputed from that triangulation (none dropped, none
//!    added): when listed as `relocate` writes them (in the order of the
//!    node's sources, f64 points), each is checked to be a positive multiple
//!    of its source's coefficients, and no two alike (`listed_as_computed`,
//!    no gcd); otherwise the recomputed primitive constraints are compared
//!    with the listed ones as sets (a constraint listed twice, from two
//!    sources on one curve, is one constraint);
//! 3. `strict`: every constraint is strictly positive at the target (for
//!    constraints listed as computed and an f64 target, on each curve seen
//!    from the target, `seen_from`: the points translated to it exactly,
//!    smaller numbers; else W² g(q) from the listed coefficients);
//! 4. `star`: with the node moved, its triangles are counter-clockwise, every
//!    edge of its star is strictly locally Delaunay and, for a hull node,
//!    the hull stays strictly convex there (integer determinants: in
//!    fixed-width integers for f64 points, `orient_dyadic` /
//!    `incircle_dyadic`, else on homogeneous coordinates, `orient_exact`
//!    and `incircle_exact`; no filter, no float decides);
//! 5. `retriangulation` (full check only): the Delaunay triangulation of the
//!    moved set has the same triangles, or, where cocircular points make it
//!    not unique and a fresh one breaks a tie the other way, the kept
//!    triangles with the node moved are one of them (`check_delaunay`:
//!    every edge locally Delaunay, the hull convex);
//! 6. `clearance`: lo ≤ ρ(target) ≤ hi, decided exactly by squaring, in
//!    integers (no square root, no division; `DistanceForm`), on the same
//!    curves as 3. Where the quick form of 3 and 6 fails, both are redone
//!    on the listed constraints as given, which names the one that fails.

#![warn(missing_docs)]

use super::constraints::{
    constraints, neighbourhood, raw_coefficients, sources, Constraint, ConstraintType,
    Neighbourhood,
};
use super::relocate::Relocation;
use crate::exact::wide::Wide;
use crate::exact::Sign;
use crate::geom::gcircle::{small_seen_from, GCircle};
use crate::geom::point::Homogeneous;
use crate::geom::predicates::{incircle_dyadic, incircle_exact, orient_dyadic, orient_exact};
use crate::geom::{Point, PointSet};
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use rug::{Integer, Rational};
use std::borrow::Cow;
use std::cmp::Ordering;

/// A constraint as a certificate lists it.
#[derive(Clone, Debug, PartialEq)]
pub struct CertConstraint {
    /// Its type's name (`free-region --json`'s "type").
    pub ty: Cow<'static, str>,
    /// The points it is built through (indices into the certificate's points).
    pub through: Vec<u32>,
    /// Its exact curve g = 0 (g > 0 where it holds).
    pub g: GCircle,
}

/// What a certificate claims about one node of its point set.
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    /// The node moved (an index into the points).
    pub node: u32,
    /// Where it moves to, exactly.
    pub target: Point,
    /// Every constraint of the node, as the claim lists them.
    pub constraints: Vec<CertConstraint>,
    /// [lo, hi], exact (the f64 pair of the JSON, read exactly).
    pub clearance: [Rational; 2],
}

/// A point set and a claim about one of its nodes.
#[derive(Clone, Debug, PartialEq)]
pub struct Certificate {
    /// The point set, exactly.
    pub points: Vec<Point>,
    /// What is claimed about one of its nodes.
    pub claim: Claim,
}

impl Claim {
    /// The claim of a relocation with a target (`None` without one).
    pub fn of(r: &Relocation) -> Option<Claim> {
        let target = r.target.clone()?;
        let [lo, hi] = r.rho_after.as_ref()?.to_f64_pair();
        Some(Claim {
            node: r.node,
            target,
            constraints: r.constraints.iter().map(CertConstraint::of).collect(),
            clearance: [Rational::from_f64(lo)?, Rational::from_f64(hi)?],
        })
    }

    /// [`Claim::of`], taking the relocation apart instead of copying it.
    pub fn from_relocation(r: Relocation) -> Option<Claim> {
        let [lo, hi] = r.rho_after.as_ref()?.to_f64_pair();
        Some(Claim {
            node: r.node,
            target: r.target?,
            constraints: r
                .constraints
                .into_iter()
                .map(|c| CertConstraint {
                    ty: Cow::Borrowed(c.ty.name()),
                    through: c.through,
                    g: c.g,
                })
                .collect(),
            clearance: [Rational::from_f64(lo)?, Rational::from_f64(hi)?],
        })
    }
}

impl Certificate {
    /// The certificate of a relocation with a target (`None` without one).
    pub fn of(t: &Triangulation, r: &Relocation) -> Option<Certificate> {
        Some(Certificate {
            points: (0..t.num_points() as u32)
                .map(|i| t.points().point(i))
                .collect(),
            claim: Claim::of(r)?,
        })
    }
}

impl CertConstraint {
    /// The constraint as a certificate lists it.
    pub fn of(c: &Constraint) -> CertConstraint {
        CertConstraint {
            ty: Cow::Borrowed(c.ty.name()),
            through: c.through.clone(),
            g: c.g.clone(),
        }
    }
}

/// One verified claim.
#[derive(Clone, Debug)]
pub struct Check {
    /// Which check ("node", "retriangulation", "constraints", "strict", "star", "clearance").
    pub name: &'static str,
    /// Whether it holds, decided exactly.
    pub holds: bool,
    /// One line on what was found.
    pub detail: String,
}

/// Every check of a certificate, in order.
#[derive(Clone, Debug)]
pub struct CheckReport {
    /// The checks made.
    pub checks: Vec<Check>,
}

impl CheckReport {
    /// Whether every check holds (the certificate is verified).
    pub fn holds(&self) -> bool {
        self.checks.iter().all(|c| c.holds)
    }

    fn push(&mut self, name: &'static str, holds: bool, detail: impl Into<String>) {
        self.checks.push(Check {
            name,
            holds,
            detail: detail.into(),
        });
    }
}

/// The full check: triangulates the points, checks the claims, and
/// re-triangulates the moved set.
pub fn check(cert: &Certificate) -> CheckReport {
    let mut report = CheckReport { checks: Vec::new() };
    let t = match PointSet::from_points(cert.points.clone())
        .map_err(|e| e.to_string())
        .and_then(|s| Triangulation::new(s).map_err(|e| e.to_string()))
    {
        Ok(t) => t,
        Err(e) => {
            report.push(
                "node",
                false,
                format!("the points cannot be triangulated: {e}"),
            );
            return report;
        }
    };
    if t.num_points() != cert.points.len() {
        report.push("node", false, "the points cannot be triangulated");
        return report;
    }
    report = check_local(&t, &cert.claim);
    if !report.holds() {
        return report;
    }
    // The node's duplicates are the same vertex: they move with it.
    let moved = t.moved_input(cert.claim.node, &cert.claim.target);
    let fresh = PointSet::from_points(moved)
        .ok()
        .and_then(|s| Triangulation::new(s).ok());
    let (holds, detail) = match fresh {
        None => (false, "the moved set cannot be triangulated".to_string()),
        Some(m) if m.canonical_triangles() == t.canonical_triangles() => (
            true,
            "the Delaunay triangulation of the moved set has the same triangles".to_string(),
        ),
        // Cocircular points elsewhere make the Delaunay triangulation not
        // unique, and a fresh one may break the tie the other way: then the
        // kept connectivity must be one of them (every edge locally
        // Delaunay and the hull convex, the Delaunay lemma).
        Some(_) => match t
            .with_moved_point(cert.claim.node, cert.claim.target.clone())
            .map_err(|e| e.to_string())
            .and_then(|k| k.check_delaunay().map_err(|e| e.to_string()))
        {
            Ok(()) => (
                true,
                "the moved set's Delaunay triangulation is not unique (cocircular points); \
                 the kept triangles are one of them: every edge locally Delaunay, the hull convex"
                    .to_string(),
            ),
            Err(e) => (
                false,
                format!("the Delaunay triangulation of the moved set differs: {e}"),
            ),
        },
    };
    report.push("retriangulation", holds, detail);
    report
}

/// Checks 1-4 and 6 of a claim against `t`, the Delaunay triangulation of
/// the certificate's points (the part of the check that is local to the node).
pub fn check_local(t: &Triangulation, cert: &Claim) -> CheckReport {
    let mut report = CheckReport { checks: Vec::new() };
    let v = cert.node;
    let nb = if (v as usize) < t.num_points() && t.is_vertex(v) {
        neighbourhood(t, v)
    } else {
        None
    };
    let Some(nb) = nb else {
        report.push(
            "node",
            false,
            format!("{v} is not a vertex of the triangulation of the points"),
        );
        return report;
    };
    report.push(
        "node",
        true,
        format!("{v} is a vertex ({})", nb.kind.name()),
    );

    // Listed as `relocate` writes them: in the order of the sources, each a
    // positive multiple of its source's coefficients (no gcd needed), and
    // no two alike. Otherwise: recomputed, made primitive, compared as
    // sets.
    let aligned = listed_as_computed(t, &nb, &cert.constraints);
    let (same, missing, extra, recomputed) = if aligned {
        (true, 0, 0, cert.constraints.len())
    } else {
        let recomputed = constraints(t, &nb);
        let mut want: Vec<&GCircle> = recomputed.iter().map(|c| &c.g).collect();
        let listed: Vec<GCircle> = cert.constraints.iter().map(|c| c.g.primitive()).collect();
        let mut have: Vec<&GCircle> = listed.iter().collect();
        want.sort_by(|g, h| order(g, h));
        have.sort_by(|g, h| order(g, h));
        // A constraint listed twice (two sources on one curve, same side:
        // cocircular points) is still one constraint; the recomputed ones
        // are merged.
        have.dedup();
        let same = want.len() == have.len() && want.iter().zip(&have).all(|(g, h)| g == h);
        let missing = want.iter().filter(|g| !have.contains(g)).count();
        let extra = have.iter().filter(|g| !want.contains(g)).count();
        (same, missing, extra, want.len())
    };
    report.push(
        "constraints",
        same,
        if same {
            format!("the {recomputed} constraints are the node's")
        } else {
            format!("{missing} of the node's constraints missing, {extra} not the node's (of {} listed)", cert.constraints.len())
        },
    );

    // Listed as computed, so each listed `through` names its curve: the
    // curves seen from the target, with smaller numbers (`seen_from`),
    // decide when they can; otherwise (or when that fails, to name the
    // failing constraint) the listed coefficients as given.
    let quick = aligned
        .then(|| quick_strict_clearance(t, &cert.constraints, &cert.target, &cert.clearance))
        .flatten();
    let (failing, below, reached) = match quick {
        Some(()) => (None, None, true),
        None => strict_clearance(cert),
    };
    report.push(
        "strict",
        failing.is_none(),
        match failing {
            None => "every constraint holds strictly at the target".to_string(),
            Some(k) => format!(
                "constraint {k} ({}) does not hold strictly at the target",
                cert.constraints[k].ty
            ),
        },
    );

    let star = star_check(t, v, &cert.target);
    report.push(
        "star",
        star.is_ok(),
        star.err().map_or_else(
            || "the moved star is strictly Delaunay".to_string(),
            |e| e.to_string(),
        ),
    );

    let [lo, hi] = &cert.clearance;
    let ok = *lo >= 0 && lo <= hi && below.is_none() && reached;
    report.push(
        "clearance",
        ok,
        if ok {
            "lo <= stability radius of the target <= hi".to_string()
        } else if let Some(k) = below {
            format!("constraint {k} is nearer than the claimed lower bound")
        } else {
            "the claimed interval does not contain the stability radius".to_string()
        },
    );
    report
}

/// Checks 3 and 6 on the listed coefficients as given, at q = (X, Y)/W:
/// the first constraint not strictly positive at the target, the first
/// nearer than the claimed lower bound, and whether some constraint is
/// within the claimed upper bound.
fn strict_clearance(cert: &Claim) -> (Option<usize>, Option<usize>, bool) {
    let q = &Homogeneous::of(&cert.target);
    let values: Vec<Integer> = cert
        .constraints
        .iter()
        .map(|c| value_hom(&c.g, q))
        .collect();
    let failing = values.iter().position(|v| *v <= 0);
    let [lo, hi] = &cert.clearance;
    let forms: Vec<DistanceForm> = cert
        .constraints
        .iter()
        .zip(&values)
        .map(|(c, v)| DistanceForm::new(&c.g, q, v))
        .collect();
    (
        failing,
        forms.iter().position(|f| f.against(lo) == Ordering::Less),
        forms.iter().any(|f| f.against(hi) != Ordering::Greater),
    )
}

/// Orders constraints by their coefficients (for the set comparison).
fn order(g: &GCircle, h: &GCircle) -> Ordering {
    (&g.a, &g.bx, &g.by, &g.c).cmp(&(&h.a, &h.bx, &h.by, &h.c))
}

/// Whether the listed constraints are the node's in the order of its
/// sources (`constraints::sources`, f64 points): same type and points,
/// coefficients a positive multiple of the source's (exact, without the
/// gcd that makes them primitive), and no two listed vectors equal (a
/// repeated entry). Two sources on one curve (cocircular points) listed
/// with different multiples pass: the node's list would merge them, but
/// every curve of the node is still listed and checked, so the verdict is
/// the same. A `false` here decides nothing: the set comparison then
/// runs.
fn listed_as_computed(t: &Triangulation, nb: &Neighbourhood, listed: &[CertConstraint]) -> bool {
    let pts = t.points();
    let srcs = sources(t, nb);
    if srcs.len() != listed.len() {
        return false;
    }
    let aligned = srcs.iter().zip(listed).all(|(s, c)| {
        if s.ty.name() != c.ty || s.through != c.through {
            return false;
        }
        pts.f64_points(&s.through)
            .and_then(|(p, n)| raw_coefficients(s.ty, &p[..n]))
            .is_some_and(|h| c.g.is_positive_multiple(&h))
    });
    if !aligned {
        return false;
    }
    let mut gs: Vec<&GCircle> = listed.iter().map(|c| &c.g).collect();
    gs.sort_by(|g, h| order(g, h));
    gs.windows(2).all(|w| w[0] != w[1])
}

/// Checks 3 and 6 (strict at the target, clearance) on listed constraints
/// already matched to the node's sources (`listed_as_computed`: their
/// types and points are the node's), each seen from an f64 target;
/// `Some(())` only when both hold, `None` when they fail or this path
/// cannot run (then [`strict_clearance`] decides and names the failure).
fn quick_strict_clearance(
    t: &Triangulation,
    cs: &[CertConstraint],
    target: &Point,
    clearance: &[Rational; 2],
) -> Option<()> {
    let qf = target.approx();
    if Point::from_f64(qf[0], qf[1]).as_ref() != Some(target) {
        return None;
    }
    let origin = Homogeneous {
        x: Integer::new(),
        y: Integer::new(),
        w: Integer::from(1),
    };
    let [lo, hi] = clearance;
    // Every curve at least lo away; then some curve at most hi away, tried
    // from the one the lo test found nearest (an f64 ratio that only
    // orders the exact tests: usually one suffices).
    let mut near: Vec<(f64, DistanceForm, u32)> = Vec::with_capacity(cs.len());
    for c in cs {
        // g(q) > 0: the constant term; distances scale by 2^s.
        let (form, s) = match small_seen_from_target(t, c, qf) {
            Some((coef, s)) => (DistanceForm::at_origin(&coef)?, s),
            None => {
                let (g, s) = seen_from(t, c, qf)?;
                if g.c <= 0 {
                    return None;
                }
                (DistanceForm::new(&g, &origin, &g.c), s)
            }
        };
        let (o, ratio) = form.against_scored(&Rational::from(lo << s));
        if o == Ordering::Less {
            return None;
        }
        near.push((ratio, form, s));
    }
    near.sort_by(|a, b| a.0.total_cmp(&b.0));
    near.iter()
        .any(|(_, form, s)| form.against(&Rational::from(hi << *s)) != Ordering::Greater)
        .then_some(())
}

/// A listed constraint's points when they are f64 (at most three) and the
/// sign σ its curve takes (-1 for a radial one: g = -incircle).
fn f64_points(t: &Triangulation, c: &CertConstraint) -> Option<([[f64; 2]; 3], usize, bool)> {
    let (p, n) = t.points().f64_points(&c.through)?;
    Some((p, n, c.ty == ConstraintType::Radial.name()))
}

/// `seen_from` in machine integers (`gcircle::small_seen_from`), when the
/// points are f64 and near enough q.
fn small_seen_from_target(
    t: &Triangulation,
    c: &CertConstraint,
    q: [f64; 2],
) -> Option<([Wide<4>; 4], u32)> {
    let (p, n, radial) = f64_points(t, c)?;
    let (coef, s) = small_seen_from(&p[..n], q)?;
    Some((if radial { coef.map(|x| -x) } else { coef }, s))
}

/// A listed constraint seen from the f64 point q (`GCircle::seen_from_f64`:
/// exact coefficients of g(q + z/2^s), not primitive), negated for a
/// radial one; `None` when its points are not f64 or too wide.
fn seen_from(t: &Triangulation, c: &CertConstraint, q: [f64; 2]) -> Option<(GCircle, u32)> {
    let (p, n, radial) = f64_points(t, c)?;
    let (coef, s) = GCircle::seen_from_f64(&p[..n], q)?;
    let [a, bx, by, c0] = coef.map(|x| if radial { -x } else { x });
    Some((GCircle { a, bx, by, c: c0 }, s))
}

/// The comparison of the distance from q = (X, Y)/W to the curve g = 0
/// with radii r = n/d ≥ 0, exactly, in integers, given C = W² g(q)
/// (`value_hom`); what does not depend on r is computed once.
///
/// Line: dist² = g(q)²/|β|²: compare C² d² with n² |β|² W⁴. Circle with
/// centre m = -β/(2α), t = r_c² = |m|² - γ/α and s = |q - m|²: times
/// 4α²W²d² (positive), S = |2αX + βW|² d², T = (|β|² - 4αγ) W² d², and r²
/// becomes R = 4α²W²n². Expanding, S - T = 4αC d², so |S - T| needs no
/// subtraction of the large terms, and S > T iff αC > 0. dist = |√s - √t|
/// ≥ r ⟺ L := |S - T| - R ≥ 0 and L² ≥ 4R·min(S, T); with L = 4L',
/// L' = |αC| d² - α²W²n², the second is L'² ≥ α²W²n²·min(S, T) (kept as
/// min(S, T)/d², its factor d² applied at the comparison: a shift for an
/// f64 radius).
pub enum DistanceForm {
    /// g = 0 a line.
    Line {
        /// C² (C = W² g(q)).
        c2: Integer,
        /// |β|² W⁴.
        b2w4: Integer,
    },
    /// g = 0 a circle.
    Circle {
        /// |αC|.
        ac: Integer,
        /// α² W².
        a2w2: Integer,
        /// min(S, T)/d².
        small: Integer,
    },
}

impl DistanceForm {
    /// The form of the curve g seen from q, given C = W² g(q).
    pub fn new(g: &GCircle, q: &Homogeneous, c_val: &Integer) -> DistanceForm {
        let w = |x: Integer| times(x, &q.w);
        if g.a == 0 {
            let b2 = Integer::from(g.bx.square_ref()) + Integer::from(g.by.square_ref());
            return DistanceForm::Line {
                c2: Integer::from(c_val.square_ref()),
                b2w4: w(w(w(w(b2)))),
            };
        }
        let ac = Integer::from(&g.a * c_val);
        let small = if ac > 0 {
            let disc = Integer::from(g.bx.square_ref()) + Integer::from(g.by.square_ref())
                - Integer::from(&g.a * &g.c) * 4u32;
            w(w(disc))
        } else {
            let two_a = Integer::from(&g.a << 1);
            let ex = Integer::from(&two_a * &q.x) + w(g.bx.clone());
            let ey = Integer::from(&two_a * &q.y) + w(g.by.clone());
            Integer::from(ex.square_ref()) + Integer::from(ey.square_ref())
        };
        DistanceForm::Circle {
            ac: ac.abs(),
            a2w2: w(w(Integer::from(g.a.square_ref()))),
            small,
        }
    }

    /// `new` for q at the origin (X = Y = 0, W = 1, C = γ) from
    /// coefficients in 256-bit integers (`gcircle::small_seen_from`: α
    /// below 2^127, β below 2^189, γ below 2^252), the products in 512
    /// bits (below 2^382); `None` unless γ = g(0) > 0.
    pub fn at_origin(g: &[Wide<4>; 4]) -> Option<DistanceForm> {
        let [a, bx, by, c] = g.map(|x| x.widen::<8>());
        if c.sign() != Sign::Positive {
            return None;
        }
        let b2 = bx * bx + by * by;
        if a.sign() == Sign::Zero {
            return Some(DistanceForm::Line {
                c2: (c * c).to_integer(),
                b2w4: b2.to_integer(),
            });
        }
        let ac = a * c;
        let positive = ac.sign() == Sign::Positive;
        let small = if positive { b2 - (ac << 2) } else { b2 };
        Some(DistanceForm::Circle {
            ac: (if positive { ac } else { -ac }).to_integer(),
            a2w2: (a * a).to_integer(),
            small: small.to_integer(),
        })
    }

    /// The distance against r (Less: nearer than r).
    pub fn against(&self, r: &Rational) -> Ordering {
        self.against_scored(r).0
    }

    /// `against` with the ratio of the two sides compared, in f64 (≈ 1
    /// when the distance is near r; 0 when it is decided nearer early; NaN
    /// when a side is beyond f64): an order for trying curves, never a
    /// decision.
    pub fn against_scored(&self, r: &Rational) -> (Ordering, f64) {
        let n2 = Integer::from(r.numer().square_ref());
        // x d²: a shift when d is a power of two (an f64 bound).
        let d = r.denom();
        let times_d2 = |x: &Integer| -> Integer {
            if d.is_power_of_two() {
                Integer::from(x << (2 * (d.significant_bits() - 1)))
            } else {
                Integer::from(x * d) * d
            }
        };
        let scored = |x: Integer, y: Integer| (x.cmp(&y), x.to_f64() / y.to_f64());
        match self {
            DistanceForm::Line { c2, b2w4 } => scored(times_d2(c2), n2 * b2w4),
            DistanceForm::Circle { ac, a2w2, small } => {
                let rr = n2 * a2w2; // α²W²n² = R/4
                let l = times_d2(ac) - &rr;
                if l < 0 {
                    return (Ordering::Less, 0.0);
                }
                scored(Integer::from(l.square_ref()), times_d2(&(rr * small)))
            }
        }
    }
}

/// W² g(q) for q = (X, Y)/W: an integer with the sign of g(q).
fn value_hom(g: &GCircle, q: &Homogeneous) -> Integer {
    let lift = Integer::from(q.x.square_ref()) + Integer::from(q.y.square_ref());
    let lin = Integer::from(&g.bx * &q.x) + Integer::from(&g.by * &q.y);
    Integer::from(&g.a * &lift) + times(lin + times(g.c.clone(), &q.w), &q.w)
}

/// x·w: a shift when w is a power of two (the target is usually an f64).
fn times(x: Integer, w: &Integer) -> Integer {
    if w.is_power_of_two() {
        x << (w.significant_bits() - 1)
    } else {
        x * w
    }
}

/// What the moved star breaks (`star_check`); `Display` is the check's detail line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum StarFault {
    /// The triangle (v, a, b) is not counter-clockwise.
    Clockwise([u32; 3]),
    /// The edge (x, y) is not strictly locally Delaunay.
    NotDelaunay(u32, u32),
    /// The hull is not strictly convex at this vertex.
    NotConvex(u32),
}

impl std::fmt::Display for StarFault {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StarFault::Clockwise([v, a, b]) => write!(
                f,
                "triangle ({v}, {a}, {b}) is not counter-clockwise after the move"
            ),
            StarFault::NotDelaunay(x, y) => write!(
                f,
                "edge ({x}, {y}) is not strictly locally Delaunay after the move"
            ),
            StarFault::NotConvex(b) => {
                write!(f, "the hull is not strictly convex at {b} after the move")
            }
        }
    }
}

/// The star of v with v moved to q: triangles counter-clockwise, star
/// edges strictly locally Delaunay, hull strictly convex at v.
fn star_check(t: &Triangulation, v: u32, q: &Point) -> Result<(), StarFault> {
    let pts = t.points();
    // Each point's homogeneous form once (the star's points recur).
    let cache = std::cell::RefCell::new(vec![(v, Homogeneous::of(q))]);
    let pt = |u: u32| {
        let mut c = cache.borrow_mut();
        if let Some((_, h)) = c.iter().find(|(id, _)| *id == u) {
            return h.clone();
        }
        let h = pts.homogeneous(u);
        c.push((u, h.clone()));
        h
    };
    // f64 points (the target too, when it is one) go to the fixed-width
    // integer determinants; the rest, or what is too wide, to the
    // homogeneous ones. Both exact.
    let qf = q.approx();
    let qf = (Point::from_f64(qf[0], qf[1]).as_ref() == Some(q)).then_some(qf);
    let f = |u: u32| {
        if u == v {
            qf
        } else {
            pts.is_f64(u).then(|| pts.approx(u))
        }
    };
    let orient = |a: u32, b: u32, c: u32| {
        let quick = match (f(a), f(b), f(c)) {
            (Some(x), Some(y), Some(z)) => orient_dyadic(x, y, z),
            _ => None,
        };
        quick.unwrap_or_else(|| orient_exact(&pt(a), &pt(b), &pt(c)))
    };
    let incircle = |a: u32, b: u32, c: u32, d: u32| {
        let quick = match (f(a), f(b), f(c), f(d)) {
            (Some(x), Some(y), Some(z), Some(w)) => incircle_dyadic(x, y, z, w),
            _ => None,
        };
        quick.unwrap_or_else(|| incircle_exact(&pt(a), &pt(b), &pt(c), &pt(d)))
    };
    let link = t.neighbours(v);
    let k = link.len();
    let apex = |a: u32, b: u32| t.apex(a, b);
    for i in 0..k {
        let (a, b) = (link[i], link[(i + 1) % k]);
        if a == GHOST || b == GHOST {
            continue;
        }
        if orient(v, a, b) != Sign::Positive {
            return Err(StarFault::Clockwise([v, a, b]));
        }
        // The spoke (v, a) and the limit edge (a, b) of the triangle
        // (v, a, b), each with the apex across it; the spoke (b, v) is
        // the next triangle's (v, b), and local Delaunayhood of an edge is
        // the same test from either side.
        for (x, y, z) in [(v, a, b), (a, b, v)] {
            let Some(w) = apex(y, x) else { continue };
            if w == GHOST {
                continue;
            }
            if incircle(x, y, z, w) != Sign::Negative {
                return Err(StarFault::NotDelaunay(x, y));
            }
        }
    }
    if !link.contains(&GHOST) {
        return Ok(()); // not a hull vertex
    }
    let hull = t.hull();
    if let Some(i) = hull.iter().position(|&h| h == v) {
        let n = hull.len();
        for d in [n - 2, n - 1, 0] {
            let (a, b, c) = (
                hull[(i + d) % n],
                hull[(i + d + 1) % n],
                hull[(i + d + 2) % n],
            );
            if orient(a, b, c) != Sign::Positive {
                return Err(StarFault::NotConvex(b));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Float;

    /// The distance from q to g = 0 in 512-bit MPFR.
    fn distance(g: &GCircle, q: [f64; 2]) -> Float {
        let f = |i: &Integer| Float::with_val(512, i);
        let (qx, qy) = (Float::with_val(512, q[0]), Float::with_val(512, q[1]));
        if g.a == 0 {
            let v = f(&g.bx) * &qx + f(&g.by) * &qy + f(&g.c);
            let n = (f(&g.bx).square() + f(&g.by).square()).sqrt();
            return (v / n).abs();
        }
        let two_a = f(&g.a) * 2u32;
        let (mx, my) = (-f(&g.bx) / &two_a, -f(&g.by) / &two_a);
        let r = (Float::with_val(512, mx.clone().square() + my.clone().square())
            - f(&g.c) / f(&g.a))
        .sqrt();
        let s = (Float::with_val(512, &qx - &mx).square()
            + Float::with_val(512, &qy - &my).square())
        .sqrt();
        (s - r).abs()
    }

    #[test]
    fn distances_are_compared_exactly() {
        let pts = [
            [0.1, 0.2],
            [0.7, 0.25],
            [0.4, 0.9],
            [0.35, 0.4],
            [-0.2, 0.6],
        ];
        let mut checked = 0;
        for (i, j, k) in [(0, 1, 2), (1, 2, 4), (0, 2, 4), (2, 1, 0)] {
            let circle = GCircle::incircle_of_f64([pts[i], pts[j], pts[k]]).unwrap();
            let line = GCircle::orient_of_f64([pts[i], pts[j]]).unwrap();
            for g in [circle, line] {
                for q in [[0.3, 0.4], [0.5, 0.5000001], [1.5, -0.25], pts[3]] {
                    let h = Homogeneous::of_f64(q).unwrap();
                    let f = DistanceForm::new(&g, &h, &value_hom(&g, &h));
                    let d = distance(&g, q).to_f64();
                    // f64 neighbours of the true distance bracket it.
                    let (lo, hi) = (d.next_down().max(0.0), d.next_up());
                    let r = |x: f64| Rational::from_f64(x).unwrap();
                    assert_eq!(f.against(&r(lo)), Ordering::Greater);
                    assert_eq!(f.against(&r(hi)), Ordering::Less);
                    assert_eq!(f.against(&r(d * 2.0 + 1.0)), Ordering::Less);
                    // A non-dyadic radius just below and above.
                    let third = Rational::from((1, 3));
                    let want = distance(&g, q).partial_cmp(&third);
                    assert_eq!(Some(f.against(&third)), want);
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 32);
        // A point on the curve: distance 0.
        let g = GCircle::incircle_of_f64([pts[0], pts[1], pts[2]]).unwrap();
        let h = Homogeneous::of_f64(pts[0]).unwrap();
        let f = DistanceForm::new(&g, &h, &value_hom(&g, &h));
        assert_eq!(f.against(&Rational::new()), Ordering::Equal);
    }
}
