//! The library front: `use sadr::prelude::*;` brings what a user needs, from
//! points to certified relocations and refined meshes. Everything here is
//! exact or certified, as each item's documentation says; the modules
//! behind it (`exact`, `geom`, `mesh`, `stability`, `refine`, `io`) stay
//! public for research code that needs their internals, but are not the
//! stable surface.
//!
//! | task | items |
//! |---|---|
//! | read points | [`uniform_points`] (seeded), [`read_points`] (a path: `.node`, JSON, `x y` text), [`parse_points`], [`Point::parse`], [`PointSet::from_f64`], [`PointSet::from_points`] |
//! | triangulate | [`Triangulation::new`] (exact Delaunay), [`Triangulation::of_domain`] (constrained, a `.poly` domain), then `triangles`, `neighbours`, `hull`, `locate`, `duplicates`, `cocircular_edges` |
//! | free regions | [`free_region()`] → [`FreeRegion`] (exact one-root vertices, certified `area_to`) |
//! | stability radius | [`stability_radius`] (one node, tight to 2^-bits), [`stability_radii`] (every node at once, f64 enclosures) |
//! | relocation | [`relocate`] with [`Method::Cg`] or [`Method::Lec`] → [`Relocation`]; [`Certificate::of`], [`check`] |
//! | refinement | [`Refinement`] (Ruppert, Chew, stable, Lloyd, ODT) on a [`Pslg`]; [`PointRefinement`] (CG, CC, quad) |
//! | formats | [`read_poly`], [`parse_poly`], [`write_node`], [`write_ele`], [`write_poly`], [`read_dcel`], [`write_dcel`], [`triangulation_svg`], [`write_vtu`], [`write_msh`] |
//! | errors | [`Error`], [`Result`] |
#![warn(missing_docs)]

pub use crate::error::{Error, Result};
pub use crate::exact::{Interval, ParseError, RootPoint, Sign};
pub use crate::geom::{uniform_points, Point, PointError, PointSet};
pub use crate::io::dcel_text::{read_dcel, write_dcel};
pub use crate::io::input::{parse_points, read_points, Format, ParseMode, PointInput};
pub use crate::io::mesh_view::{write_msh, write_vtu, MeshView, NodeField};
pub use crate::io::svg::triangulation_svg;
pub use crate::io::triangle::{parse_poly, read_poly, write_ele, write_node, write_poly, Pslg};
pub use crate::mesh::{
    DomainError, Location, MeshError, NodeError, Triangulation, TriangulationError,
};
pub use crate::refine::{
    Algorithm as RefineAlgorithm, CcVariant, Mesh, PointRefinement, RefineError, Refinement,
    SizeLimitAt,
};
pub use crate::stability::certificate::{check, Certificate, CheckReport};
pub use crate::stability::precision::stability_radius;
pub use crate::stability::radius::{stability_radii, Radii};
pub use crate::stability::relocate::{relocate, Method, Options as RelocateOptions, Relocation};
pub use crate::stability::{free_region, FreeRegion, NodeKind, RegionKind};
