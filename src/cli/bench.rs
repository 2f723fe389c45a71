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

/// Peak resident memory of this process so far (VmHWM), in MB (10^6 bytes).
pub fn peak_rss_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0 / 1e6)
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
            let rss = peak_rss_mb()
                .map(|m| format!("{m:.1}"))
                .unwrap_or_else(|| "null".into());
            if s.json {
                println!("{{\"n\": {}, \"seconds\": {seconds:.6}, \"triangles\": {triangles}, \"peak_rss_mb\": {rss}}}", s.n);
            } else {
                println!("delaunay: {} points, {triangles} triangles in {seconds:.3} s, peak memory {rss} MB", s.n);
            }
            Ok(())
        }
    }
}
