//! `sadr serve`: the local web explorer (`crate::serve`).

use super::CliError;
use crate::serve::api::handle;
use clap::Args as ClapArgs;
use serde_json::{json, Value};
use std::sync::atomic::Ordering;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// A file to open (.node, .poly, .dcel, .json or x y text); the only file the server reads.
    pub input: Option<String>,
    /// The port on 127.0.0.1 (0 picks a free one).
    #[arg(long, default_value_t = 8765)]
    pub port: u16,
    /// Open the page in the default browser (xdg-open).
    #[arg(long)]
    pub open: bool,
    /// The longest one request is waited for, in seconds: past it the page
    /// gets a 503 error (the computation ends in the background).
    #[arg(long, default_value_t = crate::serve::MAX_SECONDS)]
    pub max_seconds: f64,
}

/// The scene of the named input, read once at start.
fn initial(path: Option<&str>) -> Result<Value, CliError> {
    let Some(path) = path else {
        return Ok(json!({"scene": null}));
    };
    let text = crate::io::input::read_source(path)?;
    let name = std::path::Path::new(path)
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| path.to_string());
    let files = json!({"files": [{"name": name, "text": text}]});
    let mut v =
        handle("parse", &files).map_err(|e| CliError::new(format!("{path}: {}", e.message)))?;
    v["name"] = json!(name);
    Ok(v)
}

pub fn run(a: Args) -> Result<(), CliError> {
    let start = initial(a.input.as_deref())?;
    if !(a.max_seconds > 0.0 && a.max_seconds <= 86_400.0) {
        return Err(CliError::new(format!(
            "--max-seconds must be in (0, 86400], got {}",
            a.max_seconds
        )));
    }
    let limit = std::time::Duration::from_secs_f64(a.max_seconds);
    let running =
        crate::serve::start_with(a.port, start, limit).map_err(|e| CliError::new(e.to_string()))?;
    let url = running.url();
    println!("{url}");
    use std::io::Write as _;
    std::io::stdout().flush()?;
    let stop = running.stopper();
    ctrlc::set_handler(move || stop.store(true, Ordering::SeqCst))
        .map_err(|e| CliError::new(format!("cannot handle Ctrl-C: {e}")))?;
    if a.open {
        if let Err(e) = std::process::Command::new("xdg-open").arg(&url).spawn() {
            eprintln!("sadr: cannot open a browser ({e}); open {url}");
        }
    }
    running.wait();
    eprintln!("sadr serve: stopped");
    Ok(())
}
