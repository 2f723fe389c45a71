//! Ruppert-style refinement of a benchmark domain (default: the unit square
//! with the hole [0.4, 0.6]²; or the L-shape) by sadr and by spade, in one
//! process each:
//! `cargo bench --bench refine_peers -- sadr|spade [MAX_AREA] [MIN_ANGLE] [square-hole|l-shape]`
//! prints {"peer", "seconds", "vertices", "triangles"} (triangles in the domain).

use spade::{
    AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation as _,
};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().filter(|a| a != "--bench").collect();
    let peer = args.get(1).map(String::as_str).unwrap_or("sadr");
    let area: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1.5e-6);
    let angle: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(30.0);
    let domain =
        sadr::cli::bench::bench_domain(args.get(4).map(String::as_str).unwrap_or("square-hole"))
            .expect("domain: square-hole or l-shape");
    let pslg = sadr::io::triangle::parse_poly("domain", domain).expect("poly");
    let start = Instant::now();
    let (vertices, triangles) = match peer {
        "sadr" => {
            use sadr::refine::{
                iterative::Steiner,
                ruppert::{ruppert, RuppertOptions},
                AngleBound,
            };
            let opts = RuppertOptions {
                bound: AngleBound::new(angle).expect("angle"),
                max_area: rug::Rational::from_f64(area),
                mode: Steiner::Rounded,
                budget: usize::MAX,
                convex_hull: false,
                chew: false,
            };
            let r =
                ruppert(pslg.points, &pslg.segments, &pslg.holes, opts, |_| {}).expect("refine");
            (r.mesh.points.len(), r.mesh.triangles.len())
        }
        "spade" => {
            let mut t = ConstrainedDelaunayTriangulation::<Point2<f64>>::new();
            let h: Vec<_> = pslg
                .points
                .iter()
                .map(|p| {
                    let [x, y] = p.approx();
                    t.insert(Point2::new(x, y)).expect("insert")
                })
                .collect();
            for &(a, b) in &pslg.segments {
                t.add_constraint(h[a as usize], h[b as usize]);
            }
            let params = RefinementParameters::<f64>::new()
                .with_angle_limit(AngleLimit::from_deg(angle))
                .with_max_allowed_area(area)
                .exclude_outer_faces(true)
                .with_max_additional_vertices(50_000_000);
            let result = t.refine(params);
            (
                t.num_vertices(),
                t.num_inner_faces() - result.excluded_faces.len(),
            )
        }
        other => {
            eprintln!("unknown peer {other}: sadr or spade");
            std::process::exit(2);
        }
    };
    let seconds = start.elapsed().as_secs_f64();
    println!("{{\"peer\": \"{peer}\", \"seconds\": {seconds:.4}, \"vertices\": {vertices}, \"triangles\": {triangles}}}");
}
