//! Times the stages of a certified CG relocation: `reloc_time N`.
use sadr::geom::{Point, PointSet};
use sadr::mesh::order::SplitMix64;
use sadr::mesh::Triangulation;
use sadr::stability::certificate::{check_local, Claim};
use sadr::stability::constraints::constraints;
use sadr::stability::fast_region::fast_free_region;
use sadr::stability::free_region::{free_region, RegionKind};
use sadr::stability::relocate::{centroid_box, in_component, relocate, Method, Options};
use sadr::stability::{neighbourhood, NodeKind};
use std::time::Instant;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let mut rng = SplitMix64(1);
    let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let t = Triangulation::new(PointSet::from_f64(&pts).expect("points")).expect("triangulation");
    let nodes: Vec<u32> = t
        .vertices_by_locality()
        .into_iter()
        .filter(|&v| neighbourhood(&t, v).is_some_and(|nb| nb.kind == NodeKind::Interior))
        .collect();
    let m = nodes.len() as f64;
    fast_share(&t, &nodes);
    let time = |name: &str, f: &dyn Fn(u32) -> usize| {
        let s = Instant::now();
        let c: usize = nodes.iter().map(|&v| f(v)).sum();
        println!(
            "{name:>24}: {:8.2} us/node ({c})",
            s.elapsed().as_secs_f64() * 1e6 / m
        );
    };
    time("fast_free_region", &|v| {
        fast_free_region(&t, v).map_or(0, |f| f.curves.len())
    });
    time("constraints", &|v| {
        constraints(&t, &neighbourhood(&t, v).unwrap()).len()
    });
    time("free_region", &|v| {
        free_region(&t, v, RegionKind::Free).map_or(0, |f| f.vertices.len())
    });
    let frs: Vec<_> = nodes
        .iter()
        .map(|&v| free_region(&t, v, RegionKind::Free).unwrap())
        .collect();
    let s = Instant::now();
    let boxes: Vec<_> = nodes
        .iter()
        .zip(&frs)
        .map(|(&v, fr)| centroid_box(fr, &t.points().point(v), 40))
        .collect();
    println!(
        "{:>24}: {:8.2} us/node",
        "centroid_box",
        s.elapsed().as_secs_f64() * 1e6 / m
    );
    let s = Instant::now();
    let mut inside = 0;
    for (fr, b) in frs.iter().zip(&boxes) {
        if let Some([x, y]) = b {
            let q = Point::new(x.lo.to_rational().unwrap(), y.lo.to_rational().unwrap());
            if in_component(fr, &q) {
                inside += 1;
                let _ = sadr::stability::radius::stability_radius(&fr.constraints, &q);
            }
        }
    }
    println!(
        "{:>24}: {:8.2} us/node ({inside})",
        "inside+rho",
        s.elapsed().as_secs_f64() * 1e6 / m
    );
    let opts = Options::default();
    let s = Instant::now();
    let claims: Vec<Claim> = nodes
        .iter()
        .filter_map(|&v| relocate(&t, v, Method::Cg, &opts).and_then(|r| Claim::of(&r)))
        .collect();
    println!(
        "{:>24}: {:8.2} us/node",
        "relocate+claim",
        s.elapsed().as_secs_f64() * 1e6 / m
    );
    let s = Instant::now();
    let held = claims.iter().filter(|c| check_local(&t, c).holds()).count();
    println!(
        "{:>24}: {:8.2} us/claim ({held})",
        "check_local",
        s.elapsed().as_secs_f64() * 1e6 / claims.len() as f64
    );
}

#[allow(dead_code)]
fn fast_share(t: &Triangulation, nodes: &[u32]) {
    use sadr::stability::fast_cg::fast_cg;
    let opts = Options::default();
    let (mut a, mut b, mut c) = (0, 0, 0);
    for &v in nodes {
        if let Some(fr) = fast_free_region(t, v) {
            a += 1;
            let cs = constraints(t, &neighbourhood(t, v).unwrap());
            if fast_cg(t, v, &fr, &cs, opts.precision).is_some() {
                b += 1;
            }
            if sadr::stability::relocate::relocate_cg_float_first(t, v, &opts).is_some() {
                c += 1;
            }
        }
    }
    println!(
        "fast regions {a}, fast cg {b}, fast relocations {c} of {}",
        nodes.len()
    );
}
