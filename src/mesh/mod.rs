//! Meshes: half-edge topology (no positions), spatial order, and the
//! Delaunay triangulation that joins topology to the exact predicates;
//! a lean exact Delaunay of a few hundred doubles for the boundary samples.

pub mod dcel;
pub mod delaunay;
pub mod domain_error;
pub mod mesh_error;
pub mod order;
pub mod small_delaunay;
pub mod voronoi;

pub use delaunay::{Location, NodeError, Renumbering, Triangulation, TriangulationError};
pub use domain_error::DomainError;
pub use mesh_error::MeshError;
