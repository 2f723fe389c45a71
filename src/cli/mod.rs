//! The `sadr` command line. Each command is a module with an `Args`
//! struct (clap) and a `run` function; errors are one line on stderr and a
//! non-zero exit status, and no output file is written unless all are.

pub mod bench;
pub mod common;
pub mod corpus;
pub mod demo;
pub mod node;
pub mod progress;
pub mod refine;
pub mod refine_limits;
pub mod relocate;
pub mod serve;
pub mod study;
pub mod study_cost;
pub mod study_refinement;
pub mod study_stability;
pub mod study_tables;
pub mod triangulate;

use clap::{Parser, Subcommand};
use std::fmt;

#[derive(Parser, Debug)]
#[command(
    name = "sadr",
    version,
    about = "Exact Delaunay triangulations, free regions and stability-aware refinement",
    long_about = "sadr: an exact-arithmetic kernel for stability-aware Delaunay refinement.\n\n\
Every geometric decision is exact (filtered predicates over rationals); numbers that cannot be \
exact are printed as certified intervals. Coordinates are read exactly: 0.1 means 1/10, '1/3' \
is one third. Exact values in JSON are strings \"p/q\"; approximations sit under keys ending in \
_approx; point indices are the input order, 0-based.\n\n\
Inputs: Triangle .node files, JSON {\"points\": [[x, y], ...]}, or plain text with one 'x y' per \
line ('-' reads standard input); Triangle .poly domains for triangulate and refine."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// No progress on standard error (by default a bar on a terminal, else a line per phase).
    #[arg(long, global = true)]
    pub quiet: bool,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Delaunay triangulation of a point set (exact), or the constrained one of a .poly domain; JSON, Triangle .node/.ele/.poly, SVG or DCEL text.
    Triangulate(triangulate::Args),
    /// The free region of one node (or its lateral / radial roaming region): exact vertices, certified area and stability radius.
    FreeRegion(node::FreeRegionArgs),
    /// The certified stability radius of every node (O(k) per node, no region construction).
    Stability(node::StabilityArgs),
    /// An SVG of one node: radial and lateral triangles and discs, RR, LR and the free region.
    Render(node::RenderArgs),
    /// Moves a node to the centre of gravity or the largest empty circle of its free region, certified.
    Relocate(relocate::RelocateArgs),
    /// Re-verifies a relocation certificate with exact arithmetic only (exit 0 holds, 1 fails, 2 malformed).
    Check(relocate::CheckArgs),
    /// Refines a mesh: Ruppert, stability-aware Ruppert (stable), and the thesis's centroid (cg), circumcentre (cc) and quadrangulation (quad) refinements.
    Refine(refine::Args),
    /// Experiments on seeded random inputs: free-region cost, the thesis's lateral region, its stability claims, its tables.
    Study(study::Args),
    /// Benchmarks of the kernel on generated inputs (timings are for comparison within one run).
    Bench(bench::Args),
    /// Runs the main job on a built-in example and writes its outputs to a folder.
    Demo(demo::Args),
    /// The interactive explorer: a local web page (127.0.0.1 only) over the exact kernel; prints its URL.
    Serve(serve::Args),
    /// The reference corpus: generate it, answer it, verify another implementation's answers, re-check it.
    Corpus(corpus::Args),
}

/// A failed command: its one-line message and exit status.
#[derive(Debug)]
pub struct CliError {
    pub message: String,
    pub code: i32,
}

impl CliError {
    pub fn new(message: impl Into<String>) -> CliError {
        CliError {
            message: message.into(),
            code: 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

macro_rules! cli_error_from {
    ($($t:ty),*) => {$(
        impl From<$t> for CliError {
            fn from(e: $t) -> CliError {
                CliError::new(e.to_string())
            }
        }
    )*};
}
cli_error_from!(
    crate::io::IoError,
    crate::mesh::TriangulationError,
    crate::mesh::DomainError,
    crate::mesh::NodeError,
    crate::mesh::MeshError,
    crate::refine::RefineError,
    crate::Error,
    crate::geom::PointError,
    std::io::Error
);

pub fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Triangulate(a) => triangulate::run(a),
        Command::FreeRegion(a) => node::run_free_region(a),
        Command::Stability(a) => node::run_stability(a),
        Command::Render(a) => node::run_render(a),
        Command::Relocate(a) => relocate::run_relocate(a),
        Command::Check(a) => relocate::run_check(a),
        Command::Refine(a) => refine::run(a),
        Command::Study(a) => study::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Demo(a) => demo::run(a),
        Command::Corpus(a) => corpus::run(a),
        Command::Serve(a) => serve::run(a),
    }
}

/// The text of a panic's payload.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_default()
}

/// What `print!` panics with when standard output cannot be written (a
/// full disk, a closed pipe): an error of the user's environment, not ours.
const STDOUT_FAILED: &str = "failed printing to stdout: ";

/// Parses the arguments, runs, prints any error as one line; returns the
/// exit status.
pub fn main() -> i32 {
    std::panic::set_hook(Box::new(|info| {
        let msg = panic_text(info.payload());
        if msg.starts_with(STDOUT_FAILED) {
            return; // reported below as an error
        }
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!("sadr: internal error{place}: {msg} (please report this)");
    }));
    let cli = Cli::parse();
    progress::set_quiet(cli.quiet);
    let result = match std::panic::catch_unwind(|| run(cli)) {
        Ok(r) => r,
        Err(payload) => match panic_text(payload.as_ref()).strip_prefix(STDOUT_FAILED) {
            Some(why) => Err(CliError::new(format!(
                "cannot write to standard output: {why}"
            ))),
            None => return 101,
        },
    };
    // Standard output is buffered: a write error can first show at the
    // flush, which the exit would otherwise drop silently.
    let result = result.and_then(|()| {
        std::io::Write::flush(&mut std::io::stdout())
            .map_err(|e| CliError::new(format!("cannot write to standard output: {e}")))
    });
    match result {
        Ok(()) => 0,
        Err(e) => {
            let line = e.message.lines().next().unwrap_or("").to_string();
            eprintln!("sadr: error: {line}");
            e.code
        }
    }
}
