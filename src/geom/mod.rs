//! Geometry: exact points with their f64 shadows, and the filtered
//! predicates that decide everything. Nothing here knows about a mesh.

pub mod approx;
pub mod boundary_samples;
pub mod clip;
pub mod construct;
pub mod curve_order;
pub mod gcircle;
pub mod point;
pub mod predicates;
pub mod region;
pub mod region_area;
pub mod segments;

pub use point::{Point, PointError, PointSet};

/// N points uniform in [0, 1)², each coordinate a 53-bit dyadic (an exact
/// f64), from a seed: the same points on every machine (SplitMix64).
pub fn uniform_points(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = crate::mesh::order::SplitMix64(seed);
    (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect()
}
