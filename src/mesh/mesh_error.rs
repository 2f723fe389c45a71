//! [`MeshError`]: why triangles do not make a triangulation sadr can
//! use (a mesh read from a file, `Triangulation::from_triangles`), or what
//! a structural or Delaunay check found (`Dcel::validate`,
//! `Triangulation::check_delaunay`). Each variant names the triangle,
//! edge, half-edge or vertex at fault; `Display` is the one-line message
//! the command line prints.

#![warn(missing_docs)]

use std::fmt;

/// The first fault found in a mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MeshError {
    /// Triangle `index` (0-based) names a vertex beyond the points or the
    /// same vertex twice.
    BadTriangle {
        /// The triangle's index.
        index: usize,
    },
    /// The edge a → b belongs to two triangles in the same direction (they
    /// overlap or are not consistently oriented).
    EdgeTwice {
        /// The edge's origin.
        a: u32,
        /// Its destination.
        b: u32,
    },
    /// Vertex `vertex` starts two boundary edges (the mesh is pinched there).
    PinchedBoundary {
        /// The vertex.
        vertex: u32,
    },
    /// Every edge has a triangle on both sides.
    NoBoundary,
    /// No boundary edge leaves vertex `vertex`, which one ends at.
    OpenBoundary {
        /// The vertex.
        vertex: u32,
    },
    /// The boundary is more than one cycle (holes, or several components).
    SeveralBoundaries,
    /// Half-edge `half_edge` has no twin.
    NoTwin {
        /// The half-edge.
        half_edge: u32,
    },
    /// The twin of the twin of `half_edge` is another half-edge.
    TwinOfTwin {
        /// The half-edge.
        half_edge: u32,
    },
    /// `half_edge` and its twin do not join the same two vertices.
    TwinEnds {
        /// The half-edge.
        half_edge: u32,
    },
    /// The half-edge stored for `vertex` does not leave it.
    OutEdge {
        /// The vertex.
        vertex: u32,
    },
    /// A given triangle is not counter-clockwise (exact orientation).
    ClockwiseTriangle {
        /// Its vertices, as given.
        triangle: [u32; 3],
    },
    /// A face of the triangulation is not counter-clockwise.
    ClockwiseFace {
        /// Its vertices.
        face: [u32; 3],
    },
    /// The triangles do not cover the convex hull of their points.
    NotConvex,
    /// The edge a–b is not locally Delaunay (exact incircle test).
    NotDelaunay {
        /// One end of the edge.
        a: u32,
        /// Its other end.
        b: u32,
    },
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshError::BadTriangle { index } => {
                write!(f, "triangle {index} has an invalid or repeated vertex")
            }
            MeshError::EdgeTwice { a, b } => {
                write!(f, "edge {a}-{b} is used twice in the same direction")
            }
            MeshError::PinchedBoundary { vertex } => {
                write!(f, "vertex {vertex} is on the boundary twice (pinched mesh)")
            }
            MeshError::NoBoundary => write!(f, "the mesh has no boundary"),
            MeshError::OpenBoundary { vertex } => {
                write!(f, "the boundary is not closed at vertex {vertex}")
            }
            MeshError::SeveralBoundaries => write!(
                f,
                "the boundary has several cycles (holes or several components)"
            ),
            MeshError::NoTwin { half_edge } => write!(f, "half-edge {half_edge} has no twin"),
            MeshError::TwinOfTwin { half_edge } => {
                write!(f, "twin of twin of {half_edge} is not {half_edge}")
            }
            MeshError::TwinEnds { half_edge } => write!(
                f,
                "half-edge {half_edge} and its twin do not share endpoints"
            ),
            MeshError::OutEdge { vertex } => {
                write!(f, "vertex {vertex}'s half-edge does not leave it")
            }
            MeshError::ClockwiseTriangle {
                triangle: [a, b, c],
            } => {
                write!(f, "triangle ({a}, {b}, {c}) is not counter-clockwise")
            }
            MeshError::ClockwiseFace { face: [a, b, c] } => {
                write!(f, "face ({a}, {b}, {c}) is not counter-clockwise")
            }
            MeshError::NotConvex => write!(
                f,
                "the boundary is not convex: the triangles do not cover the convex hull"
            ),
            MeshError::NotDelaunay { a, b } => write!(f, "edge {a}-{b} is not locally Delaunay"),
        }
    }
}

impl std::error::Error for MeshError {}
