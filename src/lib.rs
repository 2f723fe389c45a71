//! sadr: an exact-arithmetic kernel for stability-aware Delaunay refinement.
//!
//! Layers, bottom up (see ARCHITECTURE.md):
//! - [`exact`]: rationals, the f64 error filter, signs;
//! - [`geom`]: exact points with f64 shadows, filtered predicates;
//! - [`mesh`]: half-edge topology and Delaunay triangulation;
//! - [`io`]: input and output formats;
//! - [`cli`]: the `sadr` command line.

pub mod cli;
pub mod corpus;
pub mod exact;
pub mod geom;
pub mod io;
pub mod mesh;
pub mod refine;
pub mod serve;
pub mod stability;
