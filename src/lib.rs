//! sadr: an exact-arithmetic kernel for stability-aware Delaunay refinement.
//!
//! A node of a Delaunay triangulation is *stable* when moving it a little
//! does not change who is connected to whom. Its *free region* is the set of
//! positions it can take without changing the connectivity; its *stability
//! radius* ρ is the distance to that region's boundary. sadr computes both
//! exactly (vertices as one-root numbers a + b√d, areas and radii as
//! certified intervals), moves nodes to the centre of gravity (CG) or the
//! largest empty circle (LEC) of their region with a certificate an exact
//! checker re-verifies, and refines meshes so that they are stable.
//!
//! From "I have points" to "here is a certified relocation", with
//! [`prelude`]:
//!
//! ```
//! use sadr::prelude::*;
//!
//! // Points: exact rationals (f64 pairs work too: PointSet::from_f64).
//! let pts = [("0", "0"), ("4", "0"), ("4", "4"), ("0", "4"), ("1", "3/2")];
//! let points: Vec<Point> = pts.iter().map(|(x, y)| Point::parse(x, y)).collect::<Result<_, _>>()?;
//! let t = Triangulation::new(PointSet::from_points(points)?)?;
//! assert_eq!(t.triangles().count(), 4);
//!
//! // The free region of node 4: exact vertices, a certified area.
//! let fr = free_region(&t, 4, RegionKind::Free).ok_or(Error::NotAVertex(4))?;
//! assert!(fr.bounded && !fr.p_on_boundary);
//! let area = fr.area_to(50); // an interval at most 2^-50 wide relatively
//! assert!(area.lo > 0.0 && area.is_tight(50));
//!
//! // Its stability radius, tight to 2^-50.
//! let (rho, on_boundary) = stability_radius(&t, 4, 50).ok_or(Error::NotAVertex(4))?;
//! assert!(!on_boundary && rho.lo > 0.0);
//!
//! // Move it to the centre of gravity of its region, certified.
//! let r = relocate(&t, 4, Method::Cg, &RelocateOptions::default()).ok_or(Error::NotAVertex(4))?;
//! assert!(r.inside && r.improves);
//! let certificate = Certificate::of(&t, &r).expect("a target");
//! assert!(check(&certificate).holds()); // exact arithmetic only, re-triangulated
//! # Ok::<(), sadr::Error>(())
//! ```
//!
//! Layers, bottom up (see ARCHITECTURE.md):
//! - [`exact`]: rationals, the f64 error filter, signs;
//! - [`geom`]: exact points with f64 shadows, filtered predicates;
//! - [`mesh`]: half-edge topology and Delaunay triangulation;
//! - [`io`]: input and output formats;
//! - [`stability`]: free regions, radii, relocation, certificates;
//! - [`refine`]: Ruppert, Chew, the stable refinement, the thesis's CG/CC/quad;
//! - [`cli`]: the `sadr` command line.

pub mod cli;
pub mod corpus;
pub mod error;
pub mod exact;
pub mod geom;
pub mod io;
pub mod mesh;
pub mod prelude;
pub mod refine;
pub mod serve;
pub mod stability;

pub use error::{Error, Result};
