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
