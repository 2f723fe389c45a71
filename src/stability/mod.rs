//! Stability of Delaunay nodes (the thesis's chapter 3, made exact).
//!
//! - [`constraints`]: a node's neighbourhood, its `radial_triangles` and
//!   `lateral_triangles`, and the constraints (generalized circles) that keep
//!   the triangulation's combinatorics when the node moves;
//! - [`free_region`](mod@free_region): the free region R = LR ∩ RR (and LR, RR, the thesis's
//!   lateral-disc variant) as exact curvilinear regions;
//! - [`radius`]: the certified stability radius, O(k) per node.

pub mod constraints;
mod edge_radii;
pub mod fast_cg;
pub mod fast_cycle;
pub mod fast_lec;
pub mod fast_region;
pub mod free_region;
mod lec;
pub mod precision;
pub mod radius;
mod star_radius;

pub use constraints::{neighbourhood, Constraint, ConstraintType, Neighbourhood, NodeKind};
pub use free_region::{free_region, FreeRegion, RegionKind};
pub use radius::stability_radius;
pub mod certificate;
pub mod relocate;
pub mod shape;
pub mod slide;
pub mod thesis;
