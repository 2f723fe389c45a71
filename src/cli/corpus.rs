//! `sadr corpus`: generate the reference corpus, answer it, verify another
//! implementation's answers, re-check a corpus (`src/corpus/`).

use super::CliError;
use crate::corpus::{self, answer, check, reference, verify, Scale};
use crate::io::output::OutputSet;
use clap::{Args as ClapArgs, Subcommand, ValueEnum};
use rayon::prelude::*;
use serde_json::Value;
use std::path::{Path, PathBuf};

#[derive(ClapArgs, Debug)]
pub struct Args {
    #[command(subcommand)]
    pub command: CorpusCommand,
}

#[derive(Subcommand, Debug)]
pub enum CorpusCommand {
    /// Writes the corpus: manifest.json and `cases/<family>/<case>.json` (byte-identical for the same options).
    Generate(GenerateArgs),
    /// Writes sadr's own answers, computed from each case's input, in the answer format (`<OUT>/<family>/<case>.json`).
    Answer(AnswerArgs),
    /// Checks another implementation's answers against the corpus; a table per family and quantity (exit 0 all agree, 1 one disagrees, 2 malformed).
    Verify(VerifyArgs),
    /// Re-checks a corpus from its files: SHA-256s, Delaunay triangles, closed forms, region vertices, certificates (exit 0 holds, 1 fails, 2 malformed).
    Check(CheckArgs),
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum ScaleArg {
    Small,
    Full,
}

#[derive(ClapArgs, Debug)]
pub struct GenerateArgs {
    /// The folder to write (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Only these families (comma-separated; default all).
    #[arg(long, value_delimiter = ',')]
    pub families: Vec<String>,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[arg(long, value_enum, default_value = "small")]
    pub scale: ScaleArg,
    /// How much each case file carries beyond the per-node answers: `small`,
    /// whole free regions for cases of at most 20 points and the CG and LEC
    /// relocations of their 3 least stable nodes off the hull; `all`, whole
    /// free regions at every node and the relocations of every node off the
    /// hull (large: about 12 kB a node).
    #[arg(long, value_enum, default_value = "small")]
    pub detail: DetailArg,
}

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum DetailArg {
    Small,
    All,
}

#[derive(ClapArgs, Debug)]
pub struct AnswerArgs {
    /// A corpus folder (with manifest.json).
    pub dir: PathBuf,
    /// The folder of answer files to write.
    #[arg(long)]
    pub out: PathBuf,
}

#[derive(ClapArgs, Debug)]
pub struct VerifyArgs {
    /// A corpus folder (with manifest.json).
    pub dir: PathBuf,
    /// A folder of answer files, `<family>/<case>.json`.
    pub answers: PathBuf,
    #[arg(long)]
    pub json: bool,
}

#[derive(ClapArgs, Debug)]
pub struct CheckArgs {
    /// A corpus folder (with manifest.json).
    pub dir: PathBuf,
    #[arg(long)]
    pub json: bool,
}

fn malformed(m: verify::Malformed) -> CliError {
    CliError {
        code: 2,
        message: m.0,
    }
}

/// Writes every file (directories created first), all or none.
fn write_all(root: &Path, files: Vec<(String, String)>) -> Result<(), CliError> {
    let mut out = OutputSet::new();
    for (rel, text) in files {
        let path = root.join(rel);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .map_err(|e| CliError::new(format!("cannot create {}: {e}", parent.display())))?;
        }
        out.add(path, text);
    }
    Ok(out.commit()?)
}

fn generate(a: GenerateArgs) -> Result<(), CliError> {
    let scale = match a.scale {
        ScaleArg::Small => Scale::Small,
        ScaleArg::Full => Scale::Full,
    };
    let mut cases = corpus::cases(&a.families, scale, a.seed).map_err(CliError::new)?;
    let mut generator = format!(
        "sadr corpus generate --scale {} --seed {}",
        scale.name(),
        a.seed
    );
    if a.detail == DetailArg::All {
        generator.push_str(" --detail all");
        for c in cases.iter_mut() {
            c.detail = c.nodes;
            c.relocated = usize::MAX;
        }
    }
    if !a.families.is_empty() {
        generator.push_str(&format!(" --families {}", a.families.join(",")));
    }
    if !super::progress::quiet() {
        eprintln!("corpus: {} cases from {} families", cases.len(), {
            let mut f: Vec<&str> = cases.iter().map(|c| c.family).collect();
            f.dedup();
            f.len()
        });
    }
    let bar = super::progress::bar("corpus generate", cases.len() as u64, "cases");
    // Largest first, so the parallel pool ends together.
    let mut order: Vec<usize> = (0..cases.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(cases[i].points.len()));
    let mut made: Vec<(usize, String, usize, Value)> = order
        .par_iter()
        .map(|&i| {
            let (v, n) = reference::case_json(&cases[i]);
            bar.inc(1);
            (i, corpus::file_text(&v), n, v["tags"].clone())
        })
        .collect();
    bar.finish_and_clear();
    made.sort_by_key(|m| m.0);
    let texts: Vec<String> = made.iter().map(|m| m.1.clone()).collect();
    let nodes: Vec<usize> = made.iter().map(|m| m.2).collect();
    let tags: Vec<Value> = made.iter().map(|m| m.3.clone()).collect();
    let manifest = corpus::manifest(&generator, &cases, &texts, &nodes, &tags);
    let bytes: usize = texts.iter().map(String::len).sum();
    let mut files: Vec<(String, String)> = cases.iter().map(|c| c.file()).zip(texts).collect();
    files.push(("manifest.json".into(), corpus::file_text(&manifest)));
    files.extend(
        corpus::SCHEMAS
            .iter()
            .map(|(p, t)| (p.to_string(), t.to_string())),
    );
    write_all(&a.out, files)?;
    println!(
        "corpus: {} cases, {} nodes answered, {:.1} MB in {}",
        cases.len(),
        nodes.iter().sum::<usize>(),
        bytes as f64 / 1e6,
        a.out.display()
    );
    Ok(())
}

fn answer_all(a: AnswerArgs) -> Result<(), CliError> {
    let manifest = verify::read_json(&a.dir.join("manifest.json")).map_err(malformed)?;
    let entries = manifest["cases"].as_array().cloned().unwrap_or_default();
    let answers: Vec<(String, String)> = entries
        .par_iter()
        .map(|e| {
            let file = e["file"].as_str().unwrap_or_default();
            let id = e["id"].as_str().unwrap_or_default();
            let case = verify::read_json(&a.dir.join(file))?;
            Ok((
                format!("{id}.json"),
                corpus::file_text(&answer::answer(&case)?),
            ))
        })
        .collect::<Result<_, verify::Malformed>>()
        .map_err(malformed)?;
    let n = answers.len();
    write_all(&a.out, answers)?;
    println!("corpus answer: {n} answer files in {}", a.out.display());
    Ok(())
}

fn verify_all(a: VerifyArgs) -> Result<(), CliError> {
    let table = verify::verify(&a.dir, &a.answers).map_err(malformed)?;
    if a.json {
        println!("{}", verify::table_json(&table));
    } else {
        print!("{}", verify::table_text(&table));
    }
    if verify::all_agree(&table) {
        Ok(())
    } else {
        Err(CliError::new("some answers disagree with the reference"))
    }
}

fn check_all(a: CheckArgs) -> Result<(), CliError> {
    let rep = check::check(&a.dir).map_err(malformed)?;
    if a.json {
        println!(
            "{}",
            serde_json::json!({"cases": rep.cases, "nodes": rep.nodes, "region_vertices": rep.vertices,
                "certificates": rep.certificates, "failures": rep.failures})
        );
    } else {
        println!(
            "corpus check: {} cases, {} nodes, {} region vertices, {} certificates; {} failures",
            rep.cases,
            rep.nodes,
            rep.vertices,
            rep.certificates,
            rep.failures.len()
        );
        for f in rep.failures.iter().take(20) {
            println!("  {f}");
        }
    }
    if rep.failures.is_empty() {
        Ok(())
    } else {
        Err(CliError::new(format!(
            "{} checks failed",
            rep.failures.len()
        )))
    }
}

pub fn run(a: Args) -> Result<(), CliError> {
    match a.command {
        CorpusCommand::Generate(g) => generate(g),
        CorpusCommand::Answer(x) => answer_all(x),
        CorpusCommand::Verify(v) => verify_all(v),
        CorpusCommand::Check(c) => check_all(c),
    }
}
