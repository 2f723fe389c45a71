//! [`RefineError`]: why a refinement cannot run or had to stop. `Display`
//! is the one-line message the command line prints.

#![warn(missing_docs)]

use crate::mesh::{DomainError, TriangulationError};
use std::fmt;

/// Where the exact-size limit was reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SizeLimitAt {
    /// Ruppert or Chew, after `inserted` Steiner points, the last one
    /// `largest_bits` in size.
    Steiner {
        /// Steiner points inserted so far.
        inserted: usize,
        /// Bits of the last one's coordinates.
        largest_bits: u64,
    },
    /// An iterative refinement (CG, CC, quadrangulation) in this round.
    Round(usize),
}

/// What stops a refinement.
#[derive(Clone, Debug, PartialEq)]
pub enum RefineError {
    /// The input graph or its domain (or a point added to it).
    Domain(DomainError),
    /// Exact Steiner points would need more than `limit_bits` bits of
    /// coordinates in all (`iterative::EXACT_LIMIT_BITS`).
    ExactSizeLimit {
        /// The limit, in bits of all coordinates.
        limit_bits: u64,
        /// Where it was reached.
        at: SizeLimitAt,
    },
    /// A segment's split point was not found at its place after its
    /// insertion (`found`: what the location said): an invariant of
    /// Ruppert's loop, reported rather than assumed.
    SplitPointLost {
        /// One end of the segment.
        a: u32,
        /// Its other end.
        b: u32,
        /// What the point location found instead.
        found: String,
    },
}

impl fmt::Display for RefineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RefineError::Domain(e) => e.fmt(f),
            RefineError::ExactSizeLimit { limit_bits, at } => {
                let (when, bound_it) = match at {
                    SizeLimitAt::Steiner {
                        inserted,
                        largest_bits,
                    } => (
                        format!(
                            "after {inserted} Steiner points (the largest now {largest_bits} bits)"
                        ),
                        "bound the run with --budget",
                    ),
                    SizeLimitAt::Round(r) => {
                        (format!("in round {r}"), "ask for fewer --iterations")
                    }
                };
                write!(
                    f,
                    "exact Steiner points would need more than the limit of {:.1} MB of coordinates {when}: leave out --exact (rounded Steiner points, exact predicates) or {bound_it}",
                    *limit_bits as f64 / 8.0 / f64::from(1 << 20)
                )
            }
            RefineError::SplitPointLost { a, b, found } => {
                write!(f, "the split point of {a}-{b} was found at {found}")
            }
        }
    }
}

impl std::error::Error for RefineError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RefineError::Domain(e) => Some(e),
            _ => None,
        }
    }
}

impl From<DomainError> for RefineError {
    fn from(e: DomainError) -> RefineError {
        RefineError::Domain(e)
    }
}

impl From<TriangulationError> for RefineError {
    fn from(e: TriangulationError) -> RefineError {
        RefineError::Domain(DomainError::Triangulation(e))
    }
}

impl From<crate::geom::PointError> for RefineError {
    fn from(e: crate::geom::PointError) -> RefineError {
        RefineError::Domain(DomainError::Point(e))
    }
}
