//! [`Refinement`]: one builder for the refinements of a domain (a `.poly`
//! graph: points, segments, holes) — Ruppert, Chew's second algorithm, the
//! stability-aware refinement, Ruppert followed by Lloyd or ODT smoothing —
//! and for the thesis's refinements of a point set (CG, CC, quad). The
//! command line's `refine` runs the same functions.
//!
//! ```
//! use sadr::prelude::*;
//! let corners = [(0, 0), (1, 0), (1, 1), (0, 1)].map(|(x, y)| Point::from_integers(x, y));
//! let square = Pslg::polygon(corners.to_vec());
//! let r = Refinement::ruppert().min_angle(25.0).max_area(0.05).run(&square)?;
//! assert!(r.mesh.triangles.len() >= 20); // every triangle's area ≤ 0.05
//! assert_eq!(r.below_bound, 0); // every angle ≥ 25°
//! # Ok::<(), sadr::Error>(())
//! ```
#![warn(missing_docs)]

use super::iterative::{refine_insert, refine_quad, CcVariant, Mesh, Steiner};
use super::quality::AngleBound;
use super::ruppert::{ruppert, RuppertOptions, RuppertResult};
use super::smooth::Smoother;
use super::stable::{smooth_refine, stable_refine, Smoothing, StableOptions};
use crate::error::Error;
use crate::geom::Point;
use crate::io::triangle::Pslg;
use rug::Rational;

/// Which refinement.
#[derive(Clone, Copy, Debug)]
pub enum Algorithm {
    /// Ruppert's Delaunay refinement (off-centre-free, concentric shells).
    Ruppert,
    /// Chew's second algorithm (subsegments split by Chew's rule).
    Chew,
    /// The stability-aware refinement (`refine::stable`): Ruppert, then
    /// smoothing, bounded smoothing and certified relocations, so that no
    /// node off the boundary keeps ρ = 0.
    Stable(StableOptions),
    /// Ruppert followed by this many sweeps of a smoother (Lloyd or ODT),
    /// exact flips after each.
    Smoothed(Smoother, usize),
}

/// A refinement of a domain, built up and then run ([`Refinement::run`]).
#[derive(Clone, Debug)]
pub struct Refinement {
    algorithm: Algorithm,
    min_angle: f64,
    max_area: Option<f64>,
    exact: bool,
    budget: usize,
    convex_hull: bool,
}

impl Refinement {
    fn with(algorithm: Algorithm) -> Refinement {
        Refinement {
            algorithm,
            min_angle: 20.0,
            max_area: None,
            exact: false,
            budget: 5_000_000,
            convex_hull: false,
        }
    }

    /// Ruppert's refinement (minimum angle 20° unless set).
    pub fn ruppert() -> Refinement {
        Refinement::with(Algorithm::Ruppert)
    }

    /// Chew's second algorithm.
    pub fn chew() -> Refinement {
        Refinement::with(Algorithm::Chew)
    }

    /// The stability-aware refinement with its default schedule.
    pub fn stable() -> Refinement {
        Refinement::with(Algorithm::Stable(StableOptions::default()))
    }

    /// The stability-aware refinement with a chosen schedule.
    pub fn stable_with(options: StableOptions) -> Refinement {
        Refinement::with(Algorithm::Stable(options))
    }

    /// Ruppert, then `sweeps` sweeps of Lloyd smoothing.
    pub fn lloyd(sweeps: usize) -> Refinement {
        Refinement::with(Algorithm::Smoothed(Smoother::Lloyd, sweeps))
    }

    /// Ruppert, then `sweeps` sweeps of ODT smoothing.
    pub fn odt(sweeps: usize) -> Refinement {
        Refinement::with(Algorithm::Smoothed(Smoother::Odt, sweeps))
    }

    /// The smallest angle every triangle must reach, in degrees (0 < θ < 90;
    /// Ruppert ends in practice up to about 33°).
    pub fn min_angle(mut self, degrees: f64) -> Refinement {
        self.min_angle = degrees;
        self
    }

    /// Triangles with a larger area are split (the bound is the exact
    /// rational value of this double).
    pub fn max_area(mut self, area: f64) -> Refinement {
        self.max_area = Some(area);
        self
    }

    /// Exact rational Steiner points (else each is rounded to the nearest
    /// f64 point; every predicate stays exact either way).
    pub fn exact(mut self, exact: bool) -> Refinement {
        self.exact = exact;
        self
    }

    /// At most this many Steiner points (default 5·10⁶): the run stops
    /// there and reports `budget_reached`.
    pub fn budget(mut self, points: usize) -> Refinement {
        self.budget = points;
        self
    }

    /// Mesh the whole convex hull (holes still removed).
    pub fn convex_hull(mut self, keep: bool) -> Refinement {
        self.convex_hull = keep;
        self
    }

    /// Refines the domain. The result's mesh lists the input points first;
    /// its triangles are the domain's, counter-clockwise.
    pub fn run(&self, domain: &Pslg) -> Result<RuppertResult, Error> {
        let bound = AngleBound::new(self.min_angle).ok_or(Error::Option {
            name: "minimum angle",
            expected: "in (0°, 90°)",
            value: self.min_angle,
        })?;
        let max_area = match self.max_area {
            None => None,
            Some(a) if a > 0.0 && a.is_finite() => Rational::from_f64(a),
            Some(a) => {
                return Err(Error::Option {
                    name: "area bound",
                    expected: "finite and positive",
                    value: a,
                })
            }
        };
        let opts = RuppertOptions {
            bound,
            max_area,
            mode: if self.exact {
                Steiner::Exact
            } else {
                Steiner::Rounded
            },
            budget: self.budget,
            convex_hull: self.convex_hull,
            chew: matches!(self.algorithm, Algorithm::Chew),
        };
        let (p, s, h) = (domain.points.clone(), &domain.segments, &domain.holes);
        let r = match self.algorithm {
            Algorithm::Ruppert | Algorithm::Chew => ruppert(p, s, h, opts, |_| {}),
            Algorithm::Stable(so) => stable_refine(p, s, h, opts, so, |_, _, _| {}).map(|r| r.0),
            Algorithm::Smoothed(smoother, sweeps) => {
                let run = Smoothing {
                    smoother,
                    sweeps,
                    move_input: false,
                    slide: false,
                };
                smooth_refine(p, s, h, opts, run, |_, _, _| {}).map(|r| r.0)
            }
        };
        r.map_err(Error::Refine)
    }
}

/// The thesis's refinements of a point set (no segments): `iterations`
/// rounds, each inserting the centroid (CG) or the circumcentre (CC) of
/// every triangle with an angle below `min_angle`, or quadrangulating
/// (quad: edge midpoints and centroids); the Delaunay triangulation of the
/// result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PointRefinement {
    /// The centroid of every skinny triangle (the thesis's CG refinement).
    Centroid,
    /// The circumcentres of these triangles (the thesis's CC refinement;
    /// `refine --cc-variant`).
    Circumcentre(CcVariant),
    /// Edge midpoints and triangle centroids (the thesis's quadrangulation).
    Quad,
}

impl PointRefinement {
    /// Runs it on `points` (exact Steiner points when `exact`).
    pub fn run(
        self,
        points: Vec<Point>,
        min_angle: f64,
        iterations: usize,
        exact: bool,
    ) -> Result<Mesh, Error> {
        let bound = AngleBound::new(min_angle).ok_or(Error::Option {
            name: "minimum angle",
            expected: "in (0°, 90°)",
            value: min_angle,
        })?;
        let mode = if exact {
            Steiner::Exact
        } else {
            Steiner::Rounded
        };
        let r = match self {
            PointRefinement::Quad => refine_quad(points, iterations, &bound, mode, |_| {}),
            PointRefinement::Centroid => {
                refine_insert(points, iterations, &bound, None, mode, |_| {})
            }
            PointRefinement::Circumcentre(v) => {
                refine_insert(points, iterations, &bound, Some(v), mode, |_| {})
            }
        };
        r.map(|(mesh, _)| mesh).map_err(Error::Refine)
    }
}
