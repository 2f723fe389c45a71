use sadr::cli::bench::uniform_points;
use sadr::geom::PointSet;
use sadr::mesh::Triangulation;
use sadr::stability::relocate::{relocate, Method, Options};
use sadr::stability::{free_region, RegionKind};
fn main() {
    for set in 0..20u64 {
        let t =
            Triangulation::new(PointSet::from_f64(&uniform_points(200, 1 + set)).unwrap()).unwrap();
        for v in 0..200u32 {
            let Some(r) = relocate(&t, v, Method::Lec, &Options::default()) else {
                continue;
            };
            let Some(a) = &r.rho_after else { continue };
            if a.to_f64_pair()[1] < r.rho_before.to_f64_pair()[0] {
                let fr = free_region(&t, v, RegionKind::Free).unwrap();
                let l = r.lec.as_ref().unwrap();
                let r64 = relocate(
                    &t,
                    v,
                    Method::Lec,
                    &Options {
                        samples: 64,
                        ..Options::default()
                    },
                )
                .unwrap();
                println!("set {set} node {v} kind {:?} bounded {} pieces {} before {:.4e} after {:.4e} samples {} U {:?} | s64 after {:?}",
                    r.kind, fr.bounded, fr.boundary.len(), r.rho_before.to_f64_pair()[0], a.to_f64_pair()[0], l.samples, l.optimum_upper.as_ref().map(|u| u.to_f64_pair()[1]), r64.rho_after.map(|x| x.to_f64_pair()[0]));
            }
        }
    }
}
