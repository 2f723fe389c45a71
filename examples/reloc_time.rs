//! Times a certified relocation (with its claim) against the checker, in
//! one process, best of ROUNDS: `reloc_time N [ROUNDS] [cg|lec]`. GMP's limbs go
//! to mimalloc as in the `sadr` binary; `SADR_SYSTEM_ALLOC=1` keeps glibc's.
use sadr::cli::bench::{interior_nodes, uniform_points};
use sadr::geom::PointSet;
use sadr::mesh::Triangulation;
use sadr::stability::certificate::{check_local, Claim};
use sadr::stability::relocate::{relocate, Method, Options};
use std::time::Instant;

#[global_allocator]
static GLOBAL: sadr::exact::alloc::Allocator = sadr::exact::alloc::Allocator;

fn main() {
    // SAFETY: before any big number exists.
    if std::env::var_os("SADR_SYSTEM_ALLOC").is_none() {
        unsafe { sadr::exact::alloc::use_mimalloc_for_gmp() };
    }
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let rounds: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(3);
    let method = match args.next().as_deref() {
        Some("lec") => Method::Lec,
        _ => Method::Cg,
    };
    let pts = uniform_points(n, 1);
    let t = Triangulation::new(PointSet::from_f64(&pts).expect("points")).expect("triangulation");
    let nodes = interior_nodes(&t);
    let opts = Options::default();
    let (mut reloc, mut check) = (f64::INFINITY, f64::INFINITY);
    let mut claims = Vec::new();
    for _ in 0..rounds {
        let s = Instant::now();
        claims = nodes
            .iter()
            .filter_map(|&v| relocate(&t, v, method, &opts).and_then(Claim::from_relocation))
            .collect::<Vec<Claim>>();
        reloc = reloc.min(s.elapsed().as_secs_f64() / nodes.len() as f64);
        let s = Instant::now();
        let held = claims.iter().filter(|c| check_local(&t, c).holds()).count();
        check = check.min(s.elapsed().as_secs_f64() / claims.len() as f64);
        assert_eq!(held, claims.len());
    }
    println!(
        "n {n}: relocation + claim {:.2} us/node, checker {:.2} us/claim ({} claims, best of {rounds})",
        reloc * 1e6,
        check * 1e6,
        claims.len()
    );
}
