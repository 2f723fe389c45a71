//! The precision contract of what sadr prints: every certified interval
//! has relative width at most 2^-bits (`DEFAULT_BITS` = 50 unless the
//! user asks for another with `--precision`), however the fast passes
//! decided.
//!
//! The fast passes enclose ρ in f64 with running-error bounds, accepted
//! when 2^-24 wide relatively (`star_radius::NARROW`): enough for every
//! decision, not for a reader comparing with a double-precision code.
//! Tightening ρ(P) = min_i d_i, d_i the distance from P to constraint
//! curve i, needs only the curves that can attain the minimum: with each
//! d_i enclosed in [l_i, h_i] and H = min_i h_i, a curve with l_i > H is
//! farther than the minimum and can be dropped. The rest (one, or a few
//! at a tie) are rebuilt exactly (integer coefficients seen from P,
//! `radius::tight_source_distance`, when the filter decided every sign;
//! else primitive exact constraints, `radius::distance_to_curve_at`) and
//! their distances evaluated in MPFR at bits + 32 (at least 160 on the
//! exact path) with outward rounding: |s − t| / (√s + √t) is one
//! exact rational over a sum of two correctly rounded square roots, so
//! its relative width is a few units of 2^-(bits + 32) and the printed
//! f64 pair, rounded outward, is within two ulps (2^-51 relatively).

use super::constraints::{constraints_of, neighbourhood, sources, Source};
use super::radius::{
    constraint_enclosures, distance_to_curve_at, source_enclosure, source_enclosure_and_sign,
    stability_radius_at, star_enclosures, tight_source_distance,
};
use super::relocate::{NeighbourChange, Relocation};
use super::Constraint;
use crate::exact::interval::PREC;
use crate::exact::Interval;
use crate::geom::Point;
use crate::mesh::Triangulation;

/// Relative bits of every printed interval unless `--precision` says otherwise.
pub const DEFAULT_BITS: u32 = 50;

/// The largest `--precision` accepted (MPFR works at bits + 32; a segment
/// node's free interval is enclosed to 2^-240, `stability::slide`).
pub const MAX_BITS: u32 = 230;

/// The MPFR precision that makes a result tight to `bits`.
pub fn working_precision(bits: u32) -> u32 {
    (bits + 32).max(PREC)
}

/// ρ(P) of vertex v tight to `bits` relative bits, and whether P is on the
/// boundary of its free region (then ρ = [0, 0] exactly); `None` when v is
/// no vertex.
pub fn stability_radius(t: &Triangulation, v: u32, bits: u32) -> Option<(Interval, bool)> {
    if let Some(rho) = tight_by_star(t, v, bits) {
        return Some((rho, false));
    }
    let nb = neighbourhood(t, v)?;
    let srcs = sources(t, &nb);
    if let Some(rho) = tight_by_filter(t, v, &srcs, bits) {
        return Some((rho, false));
    }
    let (rho, on) = super::radius::stability_radius_of(t, v)?;
    if on || rho.is_tight(bits) {
        return Some((rho, on));
    }
    let p = t.points().point(v);
    let prec = working_precision(bits);
    // The sources that can attain the minimum, by their f64 enclosures;
    // all of them when any enclosure is beyond the filter.
    let enclosed: Option<Vec<[f64; 2]>> = srcs.iter().map(|s| source_enclosure(t, v, s)).collect();
    let candidates: Vec<Source> = match enclosed {
        Some(e) => {
            let h = e.iter().map(|[_, h]| *h).fold(f64::INFINITY, f64::min);
            srcs.into_iter()
                .zip(e)
                .filter(|(_, [l, _])| *l <= h)
                .map(|(s, _)| s)
                .collect()
        }
        None => {
            let (cs, _) = constraints_of(t, &srcs);
            return Some(stability_radius_at(&cs, &p, prec));
        }
    };
    let (cs, _) = constraints_of(t, &candidates);
    Some(stability_radius_at(&cs, &p, prec))
}

/// ρ(P) tight to `bits` for a node certainly off its boundary: every
/// source's f64 enclosure (certified, each constraint certainly positive
/// at P by the filter, else `None`), then the sources that can attain the
/// minimum evaluated from integer coefficients seen from P
/// (`radius::tight_source_distance`: fixed-width for doubles) at
/// bits + 32: no primitive form, no gcd, no exact sign (the filter decided
/// them). `None` sends the caller to the exact path.
fn tight_by_filter(t: &Triangulation, v: u32, srcs: &[Source], bits: u32) -> Option<Interval> {
    let mut enclosed = Vec::with_capacity(srcs.len());
    for s in srcs {
        let (d, holds) = source_enclosure_and_sign(t, v, s)?;
        if !holds {
            return None;
        }
        enclosed.push(d);
    }
    tightest(t, v, &enclosed, |i| srcs[i].through.clone(), bits)
}

/// [`tight_by_filter`] for a closed star of doubles, its enclosures from
/// the star's static bounds (`radius::star_enclosures`, no allocation).
fn tight_by_star(t: &Triangulation, v: u32, bits: u32) -> Option<Interval> {
    let e = star_enclosures(t, v, 0.0)?;
    let k = e.star.k;
    tightest(t, v, &e.enclosures[..3 * k], |i| e.through(i), bits)
}

/// The minimum over the curves whose enclosure can attain it (lower end at
/// most the least upper end) of their tight distance from v, at bits + 32;
/// `None` when one is beyond `tight_source_distance` or the result is not
/// tight.
fn tightest(
    t: &Triangulation,
    v: u32,
    enclosed: &[[f64; 2]],
    through: impl Fn(usize) -> Vec<u32>,
    bits: u32,
) -> Option<Interval> {
    let h = enclosed
        .iter()
        .map(|[_, h]| *h)
        .fold(f64::INFINITY, f64::min);
    let mut rho: Option<Interval> = None;
    for (i, [l, _]) in enclosed.iter().enumerate() {
        if *l <= h {
            let d = tight_source_distance(t, v, &through(i), bits + 32)?;
            rho = Some(match rho {
                Some(r) => r.min(&d),
                None => d,
            });
        }
    }
    rho.filter(|r| r.is_tight(bits))
}

/// A relocation's radii tight to `bits`: ρ before (the node's), ρ after
/// (the target's distance to the same constraint curves, which do not
/// depend on the node's position), and `improves` decided again on them.
pub fn tighten_relocation(t: &Triangulation, r: &mut Relocation, bits: u32) {
    if let Some((rho, _)) = stability_radius(t, r.node, bits) {
        r.rho_before = rho;
    }
    if let (Some(after), Some(q)) = (&r.rho_after, &r.target) {
        if !after.is_tight(bits) {
            r.rho_after = Some(radius_at_point(&r.constraints, q, bits));
        }
    }
    if let Some(after) = &r.rho_after {
        r.improves = r.rho_before.below(after);
    }
}

/// The distance from q to the nearest curve of `constraints`, tight to
/// `bits`: only the curves whose f64 enclosure can attain the minimum are
/// evaluated in MPFR, at bits + 32 and with no exact sign (the enclosures
/// exist only when the filter certified every constraint at q); all of
/// them, signs decided exactly, when the filter cannot tell.
fn radius_at_point(constraints: &[Constraint], q: &Point, bits: u32) -> Interval {
    let Some(e) = constraint_enclosures(constraints, q) else {
        return stability_radius_at(constraints, q, working_precision(bits)).0;
    };
    let h = e.iter().map(|[_, h]| *h).fold(f64::INFINITY, f64::min);
    constraints
        .iter()
        .zip(&e)
        .filter(|(_, [l, _])| *l <= h)
        .map(|(c, _)| distance_to_curve_at(&c.g, q, bits + 32))
        .reduce(|a, b| a.min(&b))
        .unwrap_or_else(|| Interval::infinite(bits + 32))
}

/// `relocate::neighbour_changes` with both radii of each neighbour tight
/// to `bits`.
pub fn neighbour_changes(t: &Triangulation, r: &Relocation, bits: u32) -> Vec<NeighbourChange> {
    let mut changes = super::relocate::neighbour_changes(t, r);
    if changes
        .iter()
        .all(|c| c.before.is_tight(bits) && c.after.is_tight(bits))
    {
        return changes;
    }
    let moved = r
        .target
        .as_ref()
        .and_then(|q| t.with_moved_point(r.node, q.clone()).ok());
    for c in &mut changes {
        if let Some((rho, _)) = stability_radius(t, c.node, bits) {
            c.before = rho;
        }
        if let Some((rho, _)) = moved
            .as_ref()
            .and_then(|m| stability_radius(m, c.node, bits))
        {
            c.after = rho;
        }
    }
    changes
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::PointSet;
    use crate::mesh::order::SplitMix64;

    #[test]
    fn tightened_radii_are_narrow_and_inside_the_fast_ones() {
        let mut rng = SplitMix64(11);
        let pts: Vec<[f64; 2]> = (0..300).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
        let t = Triangulation::new(PointSet::from_f64(&pts).unwrap()).unwrap();
        for v in 0..300 {
            let (fast, _) = super::super::radius::stability_radius_of(&t, v).unwrap();
            for bits in [50, 120, 400] {
                let (tight, on) = stability_radius(&t, v, bits).unwrap();
                assert!(!on);
                assert!(tight.is_tight(bits), "node {v} at {bits} bits");
                assert!(tight.lo <= fast.hi && tight.hi >= fast.lo, "node {v}");
                let [lo, hi] = tight.to_f64_pair();
                assert!(
                    Interval::of_f64_bounds(lo, hi).is_tight(50),
                    "node {v}: {lo} {hi}"
                );
            }
        }
    }
}
