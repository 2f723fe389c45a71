//! `sadr study`: experiments on seeded random inputs (`study cost` in
//! `study_cost.rs`, `stability`, `refinement` and `thesis-tables` in their
//! own modules; `lateral` here).

use super::bench::uniform_points;
use super::CliError;
use crate::geom::PointSet;
use crate::mesh::Triangulation;
use clap::{Args as ClapArgs, Subcommand};

#[derive(ClapArgs, Debug)]
pub struct Args {
    #[command(subcommand)]
    pub what: What,
}

#[derive(Subcommand, Debug)]
pub enum What {
    /// Free-region cost per node against degree, and total cost against N.
    Cost(super::study_cost::CostArgs),
    /// Where the thesis's lateral region (intersection of lateral discs) differs from the exact one.
    Lateral(LateralArgs),
    /// The thesis's stability claims: reflex links, thesis LR, disconnected and star-shaped regions, CG and LEC relocations.
    Stability(super::study_stability::StabilityArgs),
    /// How stable each refinement method's meshes are: ρ/ℓ off and on the boundary, per domain, area bound and method (with CGAL Mesh_2 and Mesh_2 + Lloyd where installed).
    Refinement(super::study_refinement::RefinementArgs),
    /// The structure of the thesis's Tables 4.4-4.12: CC and CG refinement of a seeded 10-point set, Ruppert on a 6-triangle input.
    ThesisTables(super::study_tables::TablesArgs),
}

/// Seeded random point sets: set k is `points` uniform points from seed `seed + k`.
#[derive(ClapArgs, Debug, Clone, Copy)]
pub struct SetsArgs {
    /// Number of point sets.
    #[arg(long, default_value_t = 10)]
    pub sets: usize,
    /// Points per set (uniform in the unit square).
    #[arg(long, default_value_t = 100)]
    pub points: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

#[derive(ClapArgs, Debug)]
pub struct LateralArgs {
    #[command(flatten)]
    pub sets: SetsArgs,
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<(), CliError> {
    match a.what {
        What::Cost(c) => super::study_cost::run(c),
        What::Lateral(l) => lateral(l),
        What::Stability(s) => super::study_stability::run(s),
        What::Refinement(r) => super::study_refinement::run(r),
        What::ThesisTables(t) => super::study_tables::run(t),
    }
}

#[derive(Default, Clone, Copy)]
struct LateralCounts {
    nodes: usize,
    reflex: usize,
    differs: usize,
    empty_at_p: usize,
    differs_without_reflex: usize,
}

/// Compares the exact lateral roaming region with the thesis's on every
/// interior and hull-adjacent node of seeded random sets.
fn lateral(l: LateralArgs) -> Result<(), CliError> {
    use crate::stability::thesis::compare_lateral;
    use crate::stability::NodeKind;
    let mut groups = [LateralCounts::default(); 2];
    for set in 0..l.sets.sets {
        let t = Triangulation::new(PointSet::from_f64(&uniform_points(
            l.sets.points,
            l.sets.seed.wrapping_add(set as u64),
        ))?)?;
        for v in (0..t.num_points() as u32).filter(|&v| t.is_vertex(v)) {
            let Some(cmp) = compare_lateral(&t, v) else {
                continue;
            };
            let g = match cmp.kind {
                NodeKind::Interior => 0,
                NodeKind::HullAdjacent => 1,
                NodeKind::Hull => continue,
            };
            let c = &mut groups[g];
            c.nodes += 1;
            c.reflex += usize::from(cmp.reflex);
            c.empty_at_p += usize::from(cmp.excludes_p);
            c.differs += usize::from(cmp.differs);
            c.differs_without_reflex += usize::from(cmp.differs && !cmp.reflex);
        }
    }
    let share = |a: usize, n: usize| if n == 0 { 0.0 } else { a as f64 / n as f64 };
    if l.json {
        let g = |c: &LateralCounts| {
            format!(
                "{{\"nodes\": {}, \"reflex_link\": {:.4}, \"thesis_lateral_differs\": {:.4}, \"thesis_lateral_empty\": {:.4}, \"differs_without_reflex\": {}}}",
                c.nodes,
                share(c.reflex, c.nodes),
                share(c.differs, c.nodes),
                share(c.empty_at_p, c.nodes),
                c.differs_without_reflex
            )
        };
        println!("{{\"sets\": {}, \"points\": {}, \"seed\": {}, \"groups\": {{\"interior\": {}, \"hull_adjacent\": {}}}}}", l.sets.sets, l.sets.points, l.sets.seed, g(&groups[0]), g(&groups[1]));
    } else {
        println!(
            "`sadr study lateral --sets {} --points {} --seed {}`\n",
            l.sets.sets, l.sets.points, l.sets.seed
        );
        println!("| nodes | count | reflex link vertex | thesis LR differs | thesis LR excludes P | differs with no reflex vertex |\n|---|---|---|---|---|---|");
        for (name, c) in [("interior", &groups[0]), ("next to the hull", &groups[1])] {
            println!(
                "| {name} | {} | {} ({:.1} %) | {} ({:.1} %) | {} ({:.1} %) | {} |",
                c.nodes,
                c.reflex,
                100.0 * share(c.reflex, c.nodes),
                c.differs,
                100.0 * share(c.differs, c.nodes),
                c.empty_at_p,
                100.0 * share(c.empty_at_p, c.nodes),
                c.differs_without_reflex
            );
        }
    }
    Ok(())
}
