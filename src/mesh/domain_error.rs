//! [`DomainError`]: why a constrained Delaunay triangulation of segments,
//! or the domain they enclose, cannot be built. Each variant carries the
//! indices a caller needs to point at the input; `Display` is the one-line
//! message the command line prints.

#![warn(missing_docs)]

use super::TriangulationError;
use crate::geom::PointError;
use std::fmt;

/// What is wrong with a planar straight-line graph or its domain.
#[derive(Clone, Debug, PartialEq)]
pub enum DomainError {
    /// The points have no triangulation at all.
    Triangulation(TriangulationError),
    /// A point cannot be added (not finite).
    Point(PointError),
    /// Segment `segment` (0-based) names a point index beyond the points.
    MissingEnd {
        /// The segment's index.
        segment: usize,
    },
    /// Segment `segment` has both ends at point `point` (after duplicates
    /// are merged).
    DegenerateSegment {
        /// The segment's index.
        segment: usize,
        /// The point both ends are.
        point: u32,
    },
    /// Inserting segment `segment` failed for `cause`.
    Segment {
        /// The segment's index.
        segment: usize,
        /// Why its insertion failed.
        cause: Box<DomainError>,
    },
    /// A segment from `a` to `b` that does not join two distinct vertices.
    NotTwoVertices {
        /// One end (a point index).
        a: u32,
        /// The other end.
        b: u32,
    },
    /// No triangle at `a` opens towards `b` (the segment starts outside the
    /// triangulation).
    NoTriangleTowards {
        /// The vertex the walk starts from.
        a: u32,
        /// The vertex it walks towards.
        b: u32,
    },
    /// Segment a–b crosses the constrained edge u–v.
    SegmentsIntersect {
        /// One end of the segment being inserted.
        a: u32,
        /// Its other end.
        b: u32,
        /// One end of the constrained edge it crosses.
        u: u32,
        /// That edge's other end.
        v: u32,
    },
    /// Segment a–b leaves the convex hull.
    LeavesHull {
        /// One end of the segment.
        a: u32,
        /// Its other end.
        b: u32,
    },
    /// Hole point `hole` (0-based), at `at`, lies on a segment: which side
    /// it removes would be arbitrary.
    HoleOnSegment {
        /// The hole point's index.
        hole: usize,
        /// Where it is (display).
        at: [f64; 2],
    },
    /// No triangle is left in the domain; `holes` hole points were given.
    EmptyDomain {
        /// How many hole points were given.
        holes: usize,
    },
}

impl fmt::Display for DomainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DomainError::Triangulation(e) => e.fmt(f),
            DomainError::Point(e) => e.fmt(f),
            DomainError::MissingEnd { segment } => {
                write!(f, "segment {segment} names a vertex that does not exist")
            }
            DomainError::DegenerateSegment { segment, point } => {
                write!(f, "segment {segment} has both ends at point {point}")
            }
            DomainError::Segment { segment, cause } => write!(f, "segment {segment}: {cause}"),
            DomainError::NotTwoVertices { a, b } => {
                write!(f, "segment {a}-{b} does not join two distinct vertices")
            }
            DomainError::NoTriangleTowards { a, b } => {
                write!(f, "segment {a}-{b}: no triangle at {a} towards {b}")
            }
            DomainError::SegmentsIntersect { a, b, u, v } => {
                write!(f, "segments {a}-{b} and {u}-{v} intersect")
            }
            DomainError::LeavesHull { a, b } => {
                write!(f, "segment {a}-{b} leaves the convex hull")
            }
            DomainError::HoleOnSegment { hole, at } => write!(
                f,
                "hole {} at ({}, {}) lies on a segment: a hole point must be strictly inside the hole it removes",
                hole + 1,
                at[0],
                at[1]
            ),
            DomainError::EmptyDomain { holes: 0 } => f.write_str(
                "the domain is empty: no triangle is enclosed by the segments (--convex-hull meshes the whole hull)",
            ),
            DomainError::EmptyDomain { holes: 1 } => f.write_str(
                "the domain is empty: the hole point removes every triangle (each removes what segments enclose around it; is one outside its hole?)",
            ),
            DomainError::EmptyDomain { holes } => write!(
                f,
                "the domain is empty: the {holes} hole points remove every triangle (each removes what segments enclose around it; is one outside its hole?)"
            ),
        }
    }
}

impl std::error::Error for DomainError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            DomainError::Triangulation(e) => Some(e),
            DomainError::Point(e) => Some(e),
            DomainError::Segment { cause, .. } => Some(cause.as_ref()),
            _ => None,
        }
    }
}

impl From<TriangulationError> for DomainError {
    fn from(e: TriangulationError) -> DomainError {
        DomainError::Triangulation(e)
    }
}

impl From<PointError> for DomainError {
    fn from(e: PointError) -> DomainError {
        DomainError::Point(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_what_is_wrong() {
        let crossing = DomainError::Segment {
            segment: 3,
            cause: Box::new(DomainError::SegmentsIntersect {
                a: 1,
                b: 2,
                u: 4,
                v: 5,
            }),
        };
        assert_eq!(
            crossing.to_string(),
            "segment 3: segments 1-2 and 4-5 intersect"
        );
        assert!(std::error::Error::source(&crossing).is_some());
        assert_eq!(
            DomainError::EmptyDomain { holes: 2 }.to_string(),
            "the domain is empty: the 2 hole points remove every triangle (each removes what segments enclose around it; is one outside its hole?)"
        );
        assert_eq!(
            DomainError::HoleOnSegment {
                hole: 0,
                at: [0.5, 0.0]
            }
            .to_string(),
            "hole 1 at (0.5, 0) lies on a segment: a hole point must be strictly inside the hole it removes"
        );
    }
}
