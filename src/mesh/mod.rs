//! Meshes: half-edge topology (no positions), spatial order, and the
//! Delaunay triangulation that joins topology to the exact predicates.

pub mod dcel;
pub mod delaunay;
pub mod order;

pub use delaunay::{Location, Renumbering, Triangulation, TriangulationError};
