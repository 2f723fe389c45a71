//! What `refine` refuses before it starts: runs that cannot end well.
//!
//! - A minimum angle above what Ruppert's (and Chew's) refinement ends at
//!   in practice, unless the user bounds the run with `--budget`.
//! - An area bound whose mesh cannot fit: the output size is estimated
//!   from the domain's area before any refinement, and refused with the
//!   estimate when it exceeds the Steiner budget.
//! - A budget larger than the memory available can hold.
//!
//! These are resource decisions on estimates (floats are fine here: no
//! geometric predicate depends on them).

use super::CliError;
use crate::io::triangle::Pslg;

/// Above this minimum angle Ruppert's refinement does not end in practice
/// (it is guaranteed to end up to arcsin(1/(2√2)) ≈ 20.7°; runs end up to
/// about 34°, Shewchuk's observation, and `tests/ruppert.rs` refines at 30°).
pub const MAX_MIN_ANGLE: f64 = 34.0;

/// The default Steiner budget when memory is plentiful.
pub const DEFAULT_BUDGET: usize = 50_000_000;

/// Memory per point of a refinement, with margin: 413 MB at 496,848
/// vertices (`/usr/bin/time sadr refine docs/domains/square-hole.poly
/// --algorithm ruppert --min-angle 30 --max-area 1.5e-6 -o m`), 830 bytes.
pub const BYTES_PER_POINT: f64 = 1024.0;

/// The memory available to a new allocation (MemAvailable), in bytes.
pub fn available_memory_bytes() -> Option<f64> {
    let info = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = info.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// The area of the region to mesh (the domain's triangles of the input's
/// constrained Delaunay triangulation), in f64; `None` if it has none.
pub fn domain_area(d: &Pslg, convex_hull: bool) -> Option<f64> {
    let set = crate::geom::PointSet::from_points(d.points.clone()).ok()?;
    let mut t = crate::mesh::Triangulation::constrained(set, &d.segments).ok()?;
    let domain = t.domain(&d.holes, convex_hull || d.segments.is_empty());
    let area = t
        .domain_triangles(&domain)
        .iter()
        .map(|&[a, b, c]| {
            let [p, q, r] = [a, b, c].map(|v| t.points().approx(v));
            ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])).abs() / 2.0
        })
        .sum();
    Some(area)
}

/// The Steiner budget of a run, or why the run is refused.
pub fn budget(
    min_angle: f64,
    budget: Option<usize>,
    area: Option<f64>,
    max_area: Option<f64>,
) -> Result<usize, CliError> {
    let fits = available_memory_bytes().map(|m| (m / BYTES_PER_POINT) as usize);
    if min_angle > MAX_MIN_ANGLE && budget.is_none() {
        return Err(CliError::new(format!(
            "--min-angle {min_angle}° is above {MAX_MIN_ANGLE}°: Ruppert's refinement is guaranteed to end only up to about 20.7° and does not end in practice above {MAX_MIN_ANGLE}° (it adds points until memory runs out); give --budget N to try anyway (the run stops after N Steiner points with the partial mesh, \"stopped\": \"budget\")"
        )));
    }
    if let (Some(b), Some(f)) = (budget, fits) {
        if b > f {
            return Err(CliError::new(format!(
                "--budget {b} needs about {:.1} GB ({BYTES_PER_POINT} bytes a point); {:.1} GB are available",
                b as f64 * BYTES_PER_POINT / 1e9,
                f as f64 * BYTES_PER_POINT / 1e9
            )));
        }
    }
    let limit = budget.unwrap_or_else(|| fits.unwrap_or(DEFAULT_BUDGET).min(DEFAULT_BUDGET));
    if let (Some(area), Some(m)) = (area, max_area) {
        // About one point per max-area of domain (a Ruppert mesh's
        // triangles average about half the bound; two triangles a point).
        let estimate = area / m;
        if estimate > limit as f64 {
            let how = if budget.is_some() {
                "the --budget"
            } else {
                "what fits in memory (--budget sets it)"
            };
            return Err(CliError::new(format!(
                "--max-area {m:e} would need about {estimate:.2e} points (domain area {area:.4e} / max area); {how} is {limit}: raise --max-area"
            )));
        }
    }
    Ok(limit)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refusals_name_their_reason_and_the_estimate() {
        let e = budget(60.0, None, Some(1.0), Some(1e-3)).expect_err("60°");
        assert!(
            e.message.contains("--min-angle 60° is above 34°") && e.message.contains("--budget"),
            "{}",
            e.message
        );
        assert_eq!(
            budget(60.0, Some(1000), Some(1.0), Some(1e-3)).expect("bounded"),
            1000
        );
        let e = budget(30.0, None, Some(0.75), Some(1e-300)).expect_err("1e-300");
        assert!(e.message.contains("7.50e299 points"), "{}", e.message);
        let e = budget(30.0, Some(100), Some(1.0), Some(1e-3)).expect_err("budget");
        assert!(
            e.message.contains("1.00e3 points") && e.message.contains("the --budget is 100"),
            "{}",
            e.message
        );
        assert!(budget(30.0, None, Some(1.0), Some(1e-3)).is_ok());
        assert!(budget(30.0, Some(usize::MAX / 2), None, None).is_err());
    }
}
