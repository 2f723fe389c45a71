//! `sadr bench`: timings on generated inputs, for comparisons within a run.

use super::CliError;
use crate::geom::PointSet;
use crate::mesh::order::SplitMix64;
use crate::mesh::Triangulation;
use clap::{Args as ClapArgs, Subcommand};
use std::time::Instant;

#[derive(ClapArgs, Debug)]
pub struct Args {
    #[command(subcommand)]
    pub what: What,
}

#[derive(Subcommand, Debug)]
pub enum What {
    /// Delaunay triangulation of N uniform random points in the unit square (the triangulation alone is timed).
    Delaunay(SizeArgs),
}

#[derive(ClapArgs, Debug)]
pub struct SizeArgs {
    /// Number of points.
    #[arg(long, default_value_t = 1_000_000)]
    pub n: usize,
    /// Seed of the point generator.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print {"n": N, "seconds": s}.
    #[arg(long)]
    pub json: bool,
}

/// N points uniform in [0, 1)², each coordinate a 53-bit dyadic (exact f64).
pub fn uniform_points(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = SplitMix64(seed);
    (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect()
}

pub fn run(a: Args) -> Result<(), CliError> {
    match a.what {
        What::Delaunay(s) => {
            if s.n < 3 {
                return Err(CliError::new("--n must be at least 3"));
            }
            let pts = PointSet::from_f64(&uniform_points(s.n, s.seed))?;
            let start = Instant::now();
            let t = Triangulation::new(pts)?;
            let seconds = start.elapsed().as_secs_f64();
            let triangles = t.triangles().count();
            if s.json {
                println!("{{\"n\": {}, \"seconds\": {seconds:.6}, \"triangles\": {triangles}}}", s.n);
            } else {
                println!("delaunay: {} points, {triangles} triangles in {seconds:.3} s", s.n);
            }
            Ok(())
        }
    }
}
