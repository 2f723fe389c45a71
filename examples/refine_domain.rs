//! Refining a domain: the L-shape (0,0) (1,0) (1,½) (½,½) (½,1) (0,1) at 30°
//! and area 10⁻³ by Ruppert and by the stability-aware refinement, and how
//! stable each mesh is: the share of nodes off the boundary whose
//! stability radius is exactly 0 (they cannot move without a flip).
//! `cargo run --release --example refine_domain [MAX_AREA]`.
use sadr::prelude::*;

fn main() -> Result<()> {
    let area: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1e-3);
    let corners = [
        ("0", "0"),
        ("1", "0"),
        ("1", "1/2"),
        ("1/2", "1/2"),
        ("1/2", "1"),
        ("0", "1"),
    ];
    let points = corners
        .iter()
        .map(|(x, y)| Point::parse(x, y))
        .collect::<std::result::Result<_, _>>()?;
    let domain = Pslg::polygon(points);
    for (name, r) in [
        ("ruppert", Refinement::ruppert()),
        ("stable", Refinement::stable()),
    ] {
        let result = r.min_angle(30.0).max_area(area).run(&domain)?;
        let t = &result.triangulation;
        // Nodes off the boundary: on no subsegment.
        let mut on_segment = vec![false; t.num_points()];
        for &(a, b) in &result.segments {
            on_segment[a as usize] = true;
            on_segment[b as usize] = true;
        }
        let free: Vec<u32> = (0..t.num_points() as u32)
            .filter(|&v| t.is_vertex(v) && !on_segment[v as usize])
            .collect();
        let zero = free
            .iter()
            .filter(|&&v| stability_radius(t, v, 50).is_some_and(|(_, on)| on))
            .count();
        println!(
            "{name}: {} vertices, {} triangles, {} below 30°; {zero} of {} free nodes at ρ = 0",
            result.mesh.points.len(),
            result.mesh.triangles.len(),
            result.below_bound,
            free.len()
        );
    }
    Ok(())
}
