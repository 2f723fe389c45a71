//! `sadr study refinement`: how stable the meshes of each refinement
//! method are, on the same domains and bounds.
//!
//! Per domain, area bound and method: vertices, triangles, the smallest
//! angle, the largest area over the bound, the time, and ρ/ℓ (the
//! stability radius over the shortest edge, `refine::measure`) of the
//! nodes off the boundary and, separately, on it: minimum, 1 %, 5 %,
//! median and the share at ρ = 0 (certified). Methods: sadr's `ruppert`,
//! `lloyd`, `odt` and `stable`, and, when CGAL is installed, CGAL Mesh_2
//! without and with 100 Lloyd iterations (`tests/cgal/mesh_lloyd.cpp`,
//! built on demand into the cache), and Triangle where PyPI's `triangle` is
//! installed (`scripts/peers/triangle_mesh.py`). `--svg DIR` draws a histogram of
//! log₁₀(ρ/ℓ) per domain and bound.

use super::CliError;
use crate::geom::Point;
use crate::io::output::OutputSet;
use crate::io::svg_histogram::{histogram_svg, Series};
use crate::refine::iterative::Steiner;
use crate::refine::measure::{boundary_flags, stability_of_mesh, Spread};
use crate::refine::quality::quality;
use crate::refine::ruppert::{ruppert, RuppertOptions};
use crate::refine::smooth::Smoother;
use crate::refine::stable::{smooth_refine, stable_refine, unmeasured, Smoothing};
use crate::refine::AngleBound;
use clap::{Args as ClapArgs, ValueEnum};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum MethodArg {
    Ruppert,
    Lloyd,
    Odt,
    Stable,
    /// CGAL Mesh_2 (edge bound √(2A), shape bound 0.125).
    Cgal,
    /// CGAL Mesh_2, then 100 Lloyd iterations (lloyd_optimize_mesh_2).
    CgalLloyd,
    /// Shewchuk's Triangle (PyPI `triangle`), `pq<angle>a<area>`.
    Triangle,
}

impl MethodArg {
    fn name(self) -> &'static str {
        match self {
            MethodArg::Ruppert => "sadr ruppert",
            MethodArg::Lloyd => "sadr lloyd",
            MethodArg::Odt => "sadr odt",
            MethodArg::Stable => "sadr stable",
            MethodArg::Cgal => "CGAL Mesh_2",
            MethodArg::CgalLloyd => "CGAL Mesh_2 + Lloyd",
            MethodArg::Triangle => "Triangle",
        }
    }
}

#[derive(ClapArgs, Debug)]
pub struct RefinementArgs {
    /// Triangle .poly domains.
    #[arg(required = true)]
    pub domains: Vec<String>,
    /// Area bounds (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "1e-3,1e-4")]
    pub max_area: Vec<f64>,
    #[arg(long, default_value_t = 30.0)]
    pub min_angle: f64,
    /// Methods (comma-separated); the CGAL ones and Triangle are skipped, with a note, where they are not installed.
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "ruppert,lloyd,odt,stable,cgal,cgal-lloyd,triangle"
    )]
    pub methods: Vec<MethodArg>,
    /// Smoothing sweeps of sadr lloyd/odt and Lloyd iterations of CGAL.
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub iterations: u32,
    /// Write one histogram of log10(ρ/ℓ) per domain and bound into DIR.
    #[arg(long, value_name = "DIR")]
    pub svg: Option<String>,
    #[arg(long)]
    pub json: bool,
}

/// One method on one domain and bound.
struct Row {
    domain: String,
    max_area: f64,
    method: MethodArg,
    vertices: usize,
    triangles: usize,
    min_angle: f64,
    /// Largest triangle area over the bound.
    area_ratio: f64,
    seconds: f64,
    interior: Spread,
    boundary: Spread,
    values: Vec<f64>,
}

/// A finished mesh (all points, the domain's triangles), its boundary
/// flags and the time it took.
struct Meshed {
    mesh: crate::refine::Mesh,
    on_boundary: Vec<bool>,
    seconds: f64,
}

pub fn run(a: RefinementArgs) -> Result<(), CliError> {
    let bound = AngleBound::new(a.min_angle).ok_or_else(|| {
        CliError::new(format!(
            "--min-angle must be in (0, 90) degrees, got {}",
            a.min_angle
        ))
    })?;
    if let Some(&m) = a.max_area.iter().find(|m| !(m.is_finite() && **m > 0.0)) {
        return Err(CliError::new(format!(
            "--max-area must be a finite positive area, got {m} (leave it out for no area bound)"
        )));
    }
    let cgal_wanted = a
        .methods
        .iter()
        .any(|m| matches!(m, MethodArg::Cgal | MethodArg::CgalLloyd));
    let cgal = if cgal_wanted {
        cgal_program()
    } else {
        Err(String::new())
    };
    if let (true, Err(why)) = (cgal_wanted, &cgal) {
        eprintln!("sadr: note: the CGAL methods are skipped: {why}");
    }
    if let Some(dir) = &a.svg {
        // Before any work: a directory that cannot be made fails at once.
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::new(format!("cannot create {dir}: {e}")))?;
    }
    let triangle_wanted = a.methods.contains(&MethodArg::Triangle);
    let triangle_ok = triangle_wanted && triangle_available();
    if triangle_wanted && !triangle_ok {
        eprintln!("sadr: note: Triangle is skipped: python3 with the `triangle` package (pip install triangle) is not installed");
    }
    let mut rows = Vec::new();
    let runs = (a.domains.len() * a.max_area.len() * a.methods.len()) as u64;
    let bar = super::progress::bar("study refinement", runs, "runs");
    let terminal = !bar.is_hidden();
    for domain in &a.domains {
        let pslg = crate::io::triangle::read_poly(domain)?;
        for &area_bound in &a.max_area {
            let max_area = rug::Rational::from_f64(area_bound)
                .ok_or_else(|| CliError::new("--max-area must be finite"))?;
            let opts = RuppertOptions {
                bound: bound.clone(),
                max_area: Some(max_area),
                mode: Steiner::Rounded,
                budget: 50_000_000,
                convex_hull: false,
                chew: false,
            };
            for &method in &a.methods {
                let run = format!("{domain}, area {area_bound:e}, {}", method.name());
                if terminal {
                    bar.set_message(format!("study refinement: {run}"));
                } else if !super::progress::quiet() {
                    eprintln!("study refinement: {run}");
                }
                bar.inc(1);
                let meshed = match method {
                    MethodArg::Cgal | MethodArg::CgalLloyd => match &cgal {
                        Ok(bin) => {
                            let it = if method == MethodArg::Cgal {
                                0
                            } else {
                                a.iterations
                            };
                            run_cgal(bin, Path::new(domain), area_bound, it)?
                        }
                        Err(_) => continue,
                    },
                    MethodArg::Triangle if !triangle_ok => continue,
                    MethodArg::Triangle => run_triangle(&pslg, area_bound, a.min_angle)?,
                    _ => run_sadr(method, &pslg, opts.clone(), a.iterations as usize)?,
                };
                rows.push(measure(domain, area_bound, method, meshed, &bound)?);
            }
        }
    }
    bar.finish_and_clear();
    let mut out = OutputSet::new();
    if let Some(dir) = &a.svg {
        let mut k = 0;
        while k < rows.len() {
            let same = rows[k..]
                .iter()
                .take_while(|r| r.domain == rows[k].domain && r.max_area == rows[k].max_area)
                .count();
            let group = &rows[k..k + same];
            let logs: Vec<Vec<f64>> = group
                .iter()
                .map(|r| r.values.iter().map(|&v| v.max(1e-300).log10()).collect())
                .collect();
            let series: Vec<Series> = group
                .iter()
                .zip(&logs)
                .map(|(r, l)| Series {
                    name: r.method.name(),
                    values: l,
                })
                .collect();
            let stem = Path::new(&group[0].domain)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "domain".into());
            let title = format!(
                "{stem}, area ≤ {:e}, {}°: nodes off the boundary",
                group[0].max_area, a.min_angle
            );
            out.add(
                PathBuf::from(dir).join(format!("{stem}-{:e}.svg", group[0].max_area)),
                histogram_svg(
                    &title,
                    "log10(ρ/ℓ)  (below -4 and ρ = 0 drawn at the left end)",
                    &series,
                    -4.0,
                    0.0,
                    64,
                ),
            );
            k += same;
        }
    }
    if a.json {
        let spread = super::refine::spread_json;
        let v: Vec<_> = rows
            .iter()
            .map(|r| {
                json!({"domain": r.domain, "max_area": r.max_area, "min_angle_bound": a.min_angle, "method": r.method.name(),
                    "vertices": r.vertices, "triangles": r.triangles, "min_angle_deg": r.min_angle,
                    "max_area_ratio": r.area_ratio, "seconds": r.seconds,
                    "rho_over_l_interior": spread(&r.interior), "rho_over_l_boundary": spread(&r.boundary)})
            })
            .collect();
        println!("{}", serde_json::Value::Array(v));
    } else {
        print!("{}", markdown(&rows, a.min_angle));
    }
    out.commit()?;
    Ok(())
}

/// A baseline smoother run on the Steiner points.
fn baseline(smoother: Smoother, sweeps: usize) -> Smoothing {
    Smoothing {
        smoother,
        sweeps,
        move_input: false,
        slide: false,
    }
}

fn run_sadr(
    method: MethodArg,
    pslg: &crate::io::triangle::Pslg,
    opts: RuppertOptions,
    sweeps: usize,
) -> Result<Meshed, CliError> {
    let (p, s, h) = (pslg.points.clone(), &pslg.segments[..], &pslg.holes[..]);
    let quiet = |_: &str, _: usize, _: usize| {};
    let start = Instant::now();
    let r = match method {
        MethodArg::Ruppert => ruppert(p, s, h, opts, |_| {}),
        MethodArg::Lloyd => {
            smooth_refine(p, s, h, opts, baseline(Smoother::Lloyd, sweeps), quiet).map(|r| r.0)
        }
        MethodArg::Odt => {
            smooth_refine(p, s, h, opts, baseline(Smoother::Odt, sweeps), quiet).map(|r| r.0)
        }
        _ => stable_refine(p, s, h, opts, unmeasured(), quiet).map(|r| r.0),
    }
    .map_err(CliError::from)?;
    let seconds = start.elapsed().as_secs_f64();
    Ok(Meshed {
        on_boundary: boundary_flags(&r.triangulation),
        mesh: r.mesh,
        seconds,
    })
}

fn measure(
    domain: &str,
    max_area: f64,
    method: MethodArg,
    m: Meshed,
    bound: &AngleBound,
) -> Result<Row, CliError> {
    let st = stability_of_mesh(&m.mesh, &m.on_boundary).map_err(CliError::from)?;
    let approx: Vec<[f64; 2]> = m.mesh.points.iter().map(|p| p.approx()).collect();
    let q = quality(&m.mesh.points, &approx, &m.mesh.triangles, bound);
    Ok(Row {
        domain: domain.to_string(),
        max_area,
        method,
        vertices: m.mesh.vertex_count(),
        triangles: q.triangles,
        min_angle: q.min_angle_deg,
        area_ratio: q.max_area / max_area,
        seconds: m.seconds,
        interior: st.interior,
        boundary: st.boundary,
        values: st.interior_values.into_iter().map(|x| x.1).collect(),
    })
}

fn markdown(rows: &[Row], min_angle: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Minimum angle {min_angle}°; ρ/ℓ of the nodes off the boundary (and on it).\n"
    );
    let _ = writeln!(s, "| domain | max area | method | vertices | triangles | min angle | max area / bound | time s | ρ = 0 | ρ/ℓ min | 1 % | 5 % | median | boundary: ρ = 0 | median |");
    let _ = writeln!(
        s,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for r in rows {
        let name = Path::new(&r.domain)
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "| {name} | {:e} | {} | {} | {} | {:.2}° | {:.3} | {:.2} | {:.1} % | {:.2e} | {:.4} | {:.4} | {:.3} | {:.1} % | {:.3} |",
            r.max_area,
            r.method.name(),
            r.vertices,
            r.triangles,
            r.min_angle,
            r.area_ratio,
            r.seconds,
            100.0 * r.interior.zero_share(),
            r.interior.min,
            r.interior.p1,
            r.interior.p5,
            r.interior.median,
            100.0 * r.boundary.zero_share(),
            r.boundary.median
        );
    }
    s
}

/// The CGAL program's source, compiled into the cache on first use.
const CGAL_SOURCE: &str = include_str!("../../tests/cgal/mesh_lloyd.cpp");

/// The CGAL Mesh_2 + Lloyd program, built with g++ into
/// `$XDG_CACHE_HOME/sadr` (or `~/.cache/sadr`, else the temporary
/// directory) under a name carrying a hash of its source.
fn cgal_program() -> Result<PathBuf, String> {
    if !Path::new("/usr/include/CGAL/lloyd_optimize_mesh_2.h").exists() {
        return Err(
            "CGAL's headers are not installed (Debian: libcgal-dev; `make deps-cgal`)".into(),
        );
    }
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .unwrap_or_else(std::env::temp_dir)
        .join("sadr");
    let hash = CGAL_SOURCE.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    });
    let bin = base.join(format!("cgal-mesh-lloyd-{hash:016x}"));
    if bin.exists() {
        return Ok(bin);
    }
    std::fs::create_dir_all(&base).map_err(|e| format!("{}: {e}", base.display()))?;
    let src = base.join(format!("mesh_lloyd-{hash:016x}.cpp"));
    std::fs::write(&src, CGAL_SOURCE).map_err(|e| format!("{}: {e}", src.display()))?;
    let tmp = bin.with_extension(format!("building{}", std::process::id()));
    eprintln!("study refinement: building the CGAL program (about 20 s, once)");
    let status = std::process::Command::new("g++")
        .args(["-O2", "-std=c++17"])
        .arg(&src)
        .arg("-o")
        .arg(&tmp)
        .args(["-lgmp", "-lmpfr"])
        .status()
        .map_err(|e| format!("g++ could not be run: {e}"))?;
    if !status.success() {
        let _ = std::fs::remove_file(&tmp);
        return Err(format!("g++ failed on {}", src.display()));
    }
    std::fs::rename(&tmp, &bin).map_err(|e| format!("{}: {e}", bin.display()))?;
    Ok(bin)
}

/// Runs the CGAL program; its exact vertices, domain triangles and the
/// vertices on constraints.
fn run_cgal(bin: &Path, domain: &Path, area: f64, iterations: u32) -> Result<Meshed, CliError> {
    let out = std::process::Command::new(bin)
        .arg(domain)
        .arg(format!("{area:e}"))
        .arg(iterations.to_string())
        .output()
        .map_err(|e| CliError::new(format!("running {}: {e}", bin.display())))?;
    if !out.status.success() {
        return Err(CliError::new(format!(
            "CGAL on {}: {}",
            domain.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    let bad = || CliError::new(format!("CGAL on {}: malformed output", domain.display()));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).map_err(|_| bad())?;
    let (points, triangles) = parse_mesh(&v).ok_or_else(bad)?;
    let on_boundary = v["on_constraint"]
        .as_array()
        .ok_or_else(bad)?
        .iter()
        .map(|b| b.as_bool())
        .collect::<Option<Vec<bool>>>()
        .ok_or_else(bad)?;
    if on_boundary.len() != points.len() {
        return Err(bad());
    }
    let seconds =
        v["seconds_mesh"].as_f64().unwrap_or(0.0) + v["seconds_lloyd"].as_f64().unwrap_or(0.0);
    Ok(Meshed {
        mesh: crate::refine::Mesh { points, triangles },
        on_boundary,
        seconds,
    })
}

/// The Triangle peer's script (`scripts/peers/triangle_mesh.py`).
const TRIANGLE_SCRIPT: &str = include_str!("../../scripts/peers/triangle_mesh.py");

fn triangle_available() -> bool {
    std::process::Command::new("python3")
        .args(["-c", "import triangle, numpy"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Triangle on the domain (coordinates rounded to doubles, as Triangle
/// reads them); its exact output points, triangles made counter-clockwise
/// (exact orientation), boundary flags from its output segments.
fn run_triangle(
    pslg: &crate::io::triangle::Pslg,
    area: f64,
    angle: f64,
) -> Result<Meshed, CliError> {
    use std::io::Write;
    let input = json!({
        "vertices": pslg.points.iter().map(|p| p.approx()).collect::<Vec<_>>(),
        "segments": pslg.segments,
        "holes": pslg.holes.iter().map(|p| p.approx()).collect::<Vec<_>>(),
        "area": area,
        "angle": angle,
    });
    let mut child = std::process::Command::new("python3")
        .args(["-c", TRIANGLE_SCRIPT])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| CliError::new(format!("running python3: {e}")))?;
    if let Some(mut stdin) = child.stdin.take() {
        stdin
            .write_all(input.to_string().as_bytes())
            .map_err(|e| CliError::new(format!("Triangle's input: {e}")))?;
    }
    let out = child
        .wait_with_output()
        .map_err(|e| CliError::new(format!("running Triangle: {e}")))?;
    if !out.status.success() {
        return Err(CliError::new(format!(
            "Triangle: {}",
            String::from_utf8_lossy(&out.stderr)
                .lines()
                .last()
                .unwrap_or("failed")
        )));
    }
    let bad = || CliError::new("Triangle: malformed output");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).map_err(|_| bad())?;
    let (points, triangles) = parse_mesh(&v).ok_or_else(bad)?;
    let triangles = triangles
        .into_iter()
        .map(|[a, b, c]| {
            let o = crate::geom::predicates::orient_rational(
                &points[a as usize],
                &points[b as usize],
                &points[c as usize],
            );
            if o < 0 {
                [a, c, b]
            } else {
                [a, b, c]
            }
        })
        .collect();
    let mut on_boundary = vec![false; points.len()];
    for s in v["segments"].as_array().ok_or_else(bad)? {
        for k in 0..2 {
            let i = s[k]
                .as_u64()
                .filter(|&i| (i as usize) < points.len())
                .ok_or_else(bad)?;
            on_boundary[i as usize] = true;
        }
    }
    Ok(Meshed {
        mesh: crate::refine::Mesh { points, triangles },
        on_boundary,
        seconds: v["seconds"].as_f64().unwrap_or(0.0),
    })
}

/// Exact vertices (rational strings) and triangles (indices) of a peer's JSON.
fn parse_mesh(v: &serde_json::Value) -> Option<(Vec<Point>, Vec<[u32; 3]>)> {
    let q = |x: &serde_json::Value| -> Option<rug::Rational> {
        crate::exact::parse_rational(x.as_str()?).ok()
    };
    let points = v["vertices"]
        .as_array()?
        .iter()
        .map(|p| Some(Point::new(q(&p[0])?, q(&p[1])?)))
        .collect::<Option<Vec<Point>>>()?;
    let n = points.len() as u64;
    let triangles = v["triangles"]
        .as_array()?
        .iter()
        .map(|t| {
            let i = |k: usize| t[k].as_u64().filter(|&x| x < n).map(|x| x as u32);
            Some([i(0)?, i(1)?, i(2)?])
        })
        .collect::<Option<Vec<[u32; 3]>>>()?;
    Some((points, triangles))
}
