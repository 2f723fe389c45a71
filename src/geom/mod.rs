//! Geometry: exact points with their f64 shadows, and the filtered
//! predicates that decide everything. Nothing here knows about a mesh.

pub mod construct;
pub mod gcircle;
pub mod point;
pub mod predicates;

pub use point::{Point, PointError, PointSet};
