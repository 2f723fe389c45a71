//! `sadr study stability`: the thesis's stability claims measured on
//! seeded random point sets, over interior nodes and, separately, nodes
//! next to the hull (hull nodes are outside both groups, as in the thesis).
//!
//! Per node: a reflex link vertex; the thesis's lateral region differs from
//! the exact one / has no interior; the feasible set is disconnected; P's
//! component is star-shaped from P; the certified centroid lies outside R;
//! ρ(CG) < ρ(P) and ρ(LEC) < ρ(P), both certified (interval below
//! interval); and, over every relocation with a target, the share of
//! neighbours whose ρ certainly falls.

use super::bench::uniform_points;
use super::CliError;
use crate::geom::PointSet;
use crate::mesh::Triangulation;
use crate::stability::certificate::{check_local, Claim};
use crate::stability::relocate::{neighbour_changes, relocate, Method, Options, Relocation};
use crate::stability::shape::star_shaped;
use crate::stability::thesis::compare_lateral;
use crate::stability::{free_region, NodeKind, RegionKind};
use clap::Args as ClapArgs;
use serde_json::{json, Value};
use std::fmt::Write as _;

#[derive(ClapArgs, Debug)]
pub struct StabilityArgs {
    #[command(flatten)]
    pub set: super::study::SetsArgs,
    /// Sample points on the longest boundary piece for the largest empty circle (the
    /// others at the same spacing).
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: u32,
    #[arg(long)]
    pub json: bool,
}

/// Counts of one group of nodes.
#[derive(Clone, Copy, Debug, Default)]
pub struct Group {
    pub nodes: usize,
    pub reflex: usize,
    pub thesis_differs: usize,
    pub thesis_empty: usize,
    pub thesis_excludes_p: usize,
    pub disconnected: usize,
    pub star: usize,
    pub cg_outside: usize,
    pub cg_improves: usize,
    pub rho_cg_below: usize,
    pub lec_improves: usize,
    pub rho_lec_below: usize,
    pub neighbours: usize,
    pub neighbours_down: usize,
    /// Targets whose claim the exact checker verified, and those it rejected.
    pub checked: usize,
    pub check_failed: usize,
}

impl Group {
    fn merge(&mut self, o: &Group) {
        let (a, b) = (self.fields_mut(), o.fields());
        for (x, y) in a.into_iter().zip(b) {
            *x += y;
        }
    }

    fn fields(&self) -> [usize; 16] {
        [
            self.nodes,
            self.reflex,
            self.thesis_differs,
            self.thesis_empty,
            self.thesis_excludes_p,
            self.disconnected,
            self.star,
            self.cg_outside,
            self.cg_improves,
            self.rho_cg_below,
            self.lec_improves,
            self.rho_lec_below,
            self.neighbours,
            self.neighbours_down,
            self.checked,
            self.check_failed,
        ]
    }

    fn fields_mut(&mut self) -> [&mut usize; 16] {
        [
            &mut self.nodes,
            &mut self.reflex,
            &mut self.thesis_differs,
            &mut self.thesis_empty,
            &mut self.thesis_excludes_p,
            &mut self.disconnected,
            &mut self.star,
            &mut self.cg_outside,
            &mut self.cg_improves,
            &mut self.rho_cg_below,
            &mut self.lec_improves,
            &mut self.rho_lec_below,
            &mut self.neighbours,
            &mut self.neighbours_down,
            &mut self.checked,
            &mut self.check_failed,
        ]
    }

    fn share(a: usize, n: usize) -> f64 {
        if n == 0 {
            0.0
        } else {
            a as f64 / n as f64
        }
    }

    pub fn json(&self) -> Value {
        let s = |a| Group::share(a, self.nodes);
        json!({
            "nodes": self.nodes,
            "reflex_link": s(self.reflex),
            "thesis_lateral_differs": s(self.thesis_differs),
            "thesis_lateral_empty": s(self.thesis_empty),
            "thesis_lateral_excludes_p": s(self.thesis_excludes_p),
            "disconnected": s(self.disconnected),
            "star_shaped": s(self.star),
            "cg_outside": s(self.cg_outside),
            "cg_improves": s(self.cg_improves),
            "rho_cg_below_p": s(self.rho_cg_below),
            "lec_improves": s(self.lec_improves),
            "rho_lec_below_p": s(self.rho_lec_below),
            "neighbour_rho_falls": Group::share(self.neighbours_down, self.neighbours),
            "neighbours": self.neighbours,
            "certificates_checked": self.checked,
            "certificates_failed": self.check_failed,
        })
    }
}

/// Adds the effect of one relocation: improvement, ρ below P's, neighbours,
/// and the exact checker's verdict on its claim.
fn tally(t: &Triangulation, r: &Relocation, c: &mut Group, cg: bool, g: &mut (usize, usize)) {
    let (improves, below) = if cg {
        (&mut c.cg_improves, &mut c.rho_cg_below)
    } else {
        (&mut c.lec_improves, &mut c.rho_lec_below)
    };
    *improves += usize::from(r.improves);
    if let Some(claim) = Claim::of(r) {
        c.checked += 1;
        c.check_failed += usize::from(!check_local(t, &claim).holds());
    }
    if let Some(after) = &r.rho_after {
        *below += usize::from(after.below(&r.rho_before));
        let ch = neighbour_changes(t, r);
        g.0 += ch.len();
        g.1 += ch.iter().filter(|c| c.after.below(&c.before)).count();
    }
}

/// The two groups (interior, next to the hull) of one triangulation.
pub fn study_set(t: &Triangulation, samples: usize) -> [Group; 2] {
    let mut groups = [Group::default(); 2];
    let opts = Options {
        samples,
        ..Options::default()
    };
    for v in (0..t.num_points() as u32).filter(|&v| t.is_vertex(v)) {
        let Some(fr) = free_region(t, v, RegionKind::Free) else {
            continue;
        };
        let c = match fr.kind {
            NodeKind::Interior => &mut groups[0],
            NodeKind::HullAdjacent => &mut groups[1],
            NodeKind::Hull => continue,
        };
        c.nodes += 1;
        if let Some(l) = compare_lateral(t, v) {
            c.reflex += usize::from(l.reflex);
            c.thesis_differs += usize::from(l.differs);
            c.thesis_empty += usize::from(l.empty);
            c.thesis_excludes_p += usize::from(l.excludes_p);
        }
        c.disconnected += usize::from(fr.components > 1);
        c.star += usize::from(star_shaped(&fr, &t.points().point(v)));
        let mut nb = (0, 0);
        if let Some(cg) = relocate(t, v, Method::Cg, &opts) {
            c.cg_outside += usize::from(cg.proposed.is_some() && !cg.inside);
            tally(t, &cg, c, true, &mut nb);
        }
        if let Some(lec) = relocate(t, v, Method::Lec, &opts) {
            tally(t, &lec, c, false, &mut nb);
        }
        c.neighbours += nb.0;
        c.neighbours_down += nb.1;
    }
    groups
}

pub fn run(a: StabilityArgs) -> Result<(), CliError> {
    use rayon::prelude::*;
    if a.set.points < 3 {
        return Err(CliError::new("--points must be at least 3"));
    }
    let bar = super::progress::bar("study stability", a.set.sets as u64, "sets");
    if bar.is_hidden() && !super::progress::quiet() {
        eprintln!(
            "study stability: {} sets of {} points",
            a.set.sets, a.set.points
        );
    }
    let per_set: Vec<Result<[Group; 2], CliError>> = (0..a.set.sets)
        .into_par_iter()
        .map(|set| {
            let pts = uniform_points(a.set.points, a.set.seed.wrapping_add(set as u64));
            let t = Triangulation::new(PointSet::from_f64(&pts)?)?;
            let g = study_set(&t, a.samples as usize);
            bar.inc(1);
            Ok(g)
        })
        .collect();
    bar.finish_and_clear();
    let mut groups = [Group::default(); 2];
    for g in per_set {
        let g = g?;
        groups[0].merge(&g[0]);
        groups[1].merge(&g[1]);
    }
    if a.json {
        println!(
            "{}",
            json!({"sets": a.set.sets, "points": a.set.points, "seed": a.set.seed, "samples": a.samples,
                   "groups": {"interior": groups[0].json(), "hull_adjacent": groups[1].json()}})
        );
    } else {
        print!("{}", markdown(&a, &groups));
    }
    Ok(())
}

fn markdown(a: &StabilityArgs, groups: &[Group; 2]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "`sadr study stability --sets {} --points {} --seed {} --samples {}`\n",
        a.set.sets, a.set.points, a.set.seed, a.samples
    );
    let _ = writeln!(
        s,
        "| measured (share of nodes) | interior | next to the hull |\n|---|---|---|"
    );
    type Row = (&'static str, fn(&Group) -> (usize, usize));
    let rows: [Row; 14] = [
        ("nodes", |g| (g.nodes, 0)),
        ("reflex link vertex", |g| (g.reflex, g.nodes)),
        ("thesis LR differs from the exact LR", |g| {
            (g.thesis_differs, g.nodes)
        }),
        ("thesis LR excludes P", |g| (g.thesis_excludes_p, g.nodes)),
        ("thesis LR has no interior", |g| (g.thesis_empty, g.nodes)),
        ("feasible set disconnected", |g| (g.disconnected, g.nodes)),
        ("P's component star-shaped from P", |g| (g.star, g.nodes)),
        ("centroid outside R", |g| (g.cg_outside, g.nodes)),
        ("ρ(CG) > ρ(P), certified", |g| (g.cg_improves, g.nodes)),
        ("ρ(CG) < ρ(P), certified", |g| (g.rho_cg_below, g.nodes)),
        ("ρ(LEC) > ρ(P), certified", |g| (g.lec_improves, g.nodes)),
        ("ρ(LEC) < ρ(P), certified", |g| (g.rho_lec_below, g.nodes)),
        (
            "neighbours whose ρ falls (of all moved nodes' neighbours)",
            |g| (g.neighbours_down, g.neighbours),
        ),
        (
            "certificates rejected by the exact checker (of all targets)",
            |g| (g.check_failed, g.checked),
        ),
    ];
    for (name, f) in rows {
        let cell = |g: &Group| {
            let (a, n) = f(g);
            if n == 0 {
                a.to_string()
            } else {
                format!("{a} ({:.1} %)", 100.0 * Group::share(a, n))
            }
        };
        let _ = writeln!(
            s,
            "| {name} | {} | {} |",
            cell(&groups[0]),
            cell(&groups[1])
        );
    }
    s
}
