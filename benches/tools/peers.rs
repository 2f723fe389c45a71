//! One Delaunay run of one implementation on N uniform points, in its own
//! process, so that peak memory (VmHWM) is that implementation's alone.
//! `cargo bench --bench peers -- sadr|spade|delaunator|cdt N [SEED]`
//! (`scripts/bench-peers.sh` runs it through `scripts/tool-path.sh`)
//! (`dump N FILE` writes the points as raw little-endian f64 pairs for
//! peers in other languages)
//! prints {"peer", "n", "seconds", "triangles", "peak_rss_mb"}; the
//! points are generated the same way for every peer, and generating them is
//! not timed, but it is in the peak memory (for all alike).

use sadr::cli::bench::{peak_rss_mb, uniform_points};
use sadr::geom::PointSet;
use sadr::mesh::Triangulation;
use spade::Triangulation as _;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().filter(|a| a != "--bench").collect();
    let peer = args.get(1).map(String::as_str).unwrap_or("sadr");
    let n: usize = args
        .get(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
    let pts = uniform_points(n, seed);
    if peer == "dump" {
        let path = args.get(3).expect("dump N FILE");
        let bytes: Vec<u8> = pts
            .iter()
            .flat_map(|p| [p[0].to_le_bytes(), p[1].to_le_bytes()])
            .flatten()
            .collect();
        std::fs::write(path, bytes).expect("write points");
        return;
    }
    let start = Instant::now();
    let triangles = match peer {
        "sadr" => Triangulation::new(PointSet::from_f64(&pts).expect("finite"))
            .expect("sadr")
            .triangles()
            .count(),
        "spade" => {
            let v: Vec<spade::Point2<f64>> =
                pts.iter().map(|p| spade::Point2::new(p[0], p[1])).collect();
            spade::DelaunayTriangulation::<spade::Point2<f64>>::bulk_load(v)
                .expect("spade")
                .num_inner_faces()
        }
        "delaunator" => {
            let v: Vec<delaunator::Point> = pts
                .iter()
                .map(|p| delaunator::Point { x: p[0], y: p[1] })
                .collect();
            delaunator::triangulate(&v).triangles.len() / 3
        }
        "cdt" => {
            let v: Vec<(f64, f64)> = pts.iter().map(|p| (p[0], p[1])).collect();
            cdt::triangulate_points(&v).expect("cdt").len()
        }
        other => {
            eprintln!("unknown peer {other}: sadr, spade or delaunator");
            std::process::exit(2);
        }
    };
    let seconds = start.elapsed().as_secs_f64();
    println!(
        "{{\"peer\": \"{peer}\", \"n\": {n}, \"seconds\": {seconds:.4}, \"triangles\": {triangles}, \"peak_rss_mb\": {:.1}}}",
        peak_rss_mb().unwrap_or(f64::NAN)
    );
}
