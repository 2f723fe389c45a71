//! [`Error`]: the one error type of the library front ([`crate::prelude`]).
//! Each variant keeps the error of the layer it came from (its `source`),
//! so a caller can match on what went wrong and print one line for it.
#![warn(missing_docs)]

use std::fmt;

/// What can go wrong when using sadr as a library.
#[derive(Debug)]
pub enum Error {
    /// A coordinate is NaN, infinite or beyond the f64 range.
    Point(crate::geom::PointError),
    /// No triangulation exists (too few distinct points, all collinear).
    Triangulation(crate::mesh::TriangulationError),
    /// Reading or writing a file, or a malformed one.
    Io(crate::io::IoError),
    /// A number that is not one.
    Parse(crate::exact::ParseError),
    /// A domain that cannot be triangulated (crossing segments, a hole on
    /// a segment, an empty domain).
    Domain(crate::mesh::DomainError),
    /// A refinement that cannot run or had to stop (its domain, the size
    /// limit of exact Steiner points).
    Refine(crate::refine::RefineError),
    /// An option outside its range: `name` must be `expected`, got `value`.
    Option {
        /// What the option is ("minimum angle").
        name: &'static str,
        /// The range it must lie in ("in (0°, 90°)").
        expected: &'static str,
        /// What was given.
        value: f64,
    },
    /// A node that is not a vertex (out of range, or a duplicate's index).
    NotAVertex(u64),
    /// A node index that names no vertex, and why
    /// (`Triangulation::vertex_named`).
    Node(crate::mesh::NodeError),
    /// Triangles that make no triangulation, or a failed structural or
    /// Delaunay check (`Triangulation::from_triangles`, `check_delaunay`).
    Mesh(crate::mesh::MeshError),
    /// Triangles given as an answer that are not a Delaunay triangulation
    /// of their points (`corpus::verify::check_delaunay`).
    NotDelaunay(crate::corpus::verify::NotDelaunay),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Point(e) => e.fmt(f),
            Error::Triangulation(e) => e.fmt(f),
            Error::Io(e) => e.fmt(f),
            Error::Parse(e) => e.fmt(f),
            Error::Domain(e) => e.fmt(f),
            Error::Refine(e) => e.fmt(f),
            Error::Option {
                name,
                expected,
                value,
            } => write!(f, "the {name} must be {expected}, got {value}"),
            Error::NotAVertex(v) => write!(f, "node {v} is not a vertex of the triangulation"),
            Error::Node(e) => e.fmt(f),
            Error::Mesh(e) => e.fmt(f),
            Error::NotDelaunay(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Point(e) => Some(e),
            Error::Triangulation(e) => Some(e),
            Error::Io(e) => Some(e),
            Error::Parse(e) => Some(e),
            Error::Domain(e) => Some(e),
            Error::Refine(e) => Some(e),
            Error::Node(e) => Some(e),
            Error::Mesh(e) => Some(e),
            Error::NotDelaunay(e) => Some(e),
            Error::Option { .. } | Error::NotAVertex(_) => None,
        }
    }
}

impl From<crate::geom::PointError> for Error {
    fn from(e: crate::geom::PointError) -> Error {
        Error::Point(e)
    }
}

impl From<crate::mesh::TriangulationError> for Error {
    fn from(e: crate::mesh::TriangulationError) -> Error {
        Error::Triangulation(e)
    }
}

impl From<crate::io::IoError> for Error {
    fn from(e: crate::io::IoError) -> Error {
        Error::Io(e)
    }
}

impl From<crate::mesh::DomainError> for Error {
    fn from(e: crate::mesh::DomainError) -> Error {
        Error::Domain(e)
    }
}

impl From<crate::mesh::NodeError> for Error {
    fn from(e: crate::mesh::NodeError) -> Error {
        Error::Node(e)
    }
}

impl From<crate::mesh::MeshError> for Error {
    fn from(e: crate::mesh::MeshError) -> Error {
        Error::Mesh(e)
    }
}

impl From<crate::corpus::verify::NotDelaunay> for Error {
    fn from(e: crate::corpus::verify::NotDelaunay) -> Error {
        Error::NotDelaunay(e)
    }
}

impl From<crate::refine::RefineError> for Error {
    fn from(e: crate::refine::RefineError) -> Error {
        Error::Refine(e)
    }
}

impl From<crate::exact::ParseError> for Error {
    fn from(e: crate::exact::ParseError) -> Error {
        Error::Parse(e)
    }
}

/// `Result` with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
