//! Mesh refinement (the thesis's chapters 2 and 4).
//!
//! - [`quality`]: the exact "skinny" test against a minimum angle, and the
//!   quality measures that are only displayed (angles, radius-edge ratio,
//!   the thesis's aspect ratio);
//! - [`iterative`]: the thesis's iterative refinements: centroid (CG),
//!   circumcentre (CC) and quadrangulation;
//! - [`ruppert`], [`stable`], [`smooth`], [`polish`]: Ruppert and Chew, the
//!   stability-aware refinement and its stages ([`apart`]: their long
//!   passes as two runs at once);
//! - [`builder`]: [`Refinement`] and [`PointRefinement`], the front to all
//!   of them.
//!
//! Steiner points are exact rationals with `exact`, else rounded to the
//! nearest f64 (every predicate stays exact on the rounded points).

pub mod apart;
pub mod area_cap;
pub mod builder;
pub mod error;
pub mod iterative;
pub mod measure;
pub mod polish;
pub mod quality;
pub mod ruppert;
pub mod slack;
pub mod smooth;
pub mod stable;

pub use builder::{Algorithm, PointRefinement, Refinement};
pub use error::{RefineError, SizeLimitAt};
pub use iterative::{CcVariant, Mesh, Steiner};
pub use quality::AngleBound;
