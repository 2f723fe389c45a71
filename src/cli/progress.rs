//! Progress of long commands on standard error: a bar (done of total, the
//! rate and the time left) when standard error is a terminal, one line per
//! phase otherwise (logs stay short), nothing with `--quiet`.
//! Standard output, where the results go, is never touched.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};

static QUIET: AtomicBool = AtomicBool::new(false);

/// `--quiet` (a global flag of the command line).
pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

pub fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

/// A command's phases, one after the other: `update(phase, done, total)`
/// starts a phase when its name changes (finishing the last one) and
/// moves its bar.
pub struct Phases {
    command: &'static str,
    current: Option<(String, ProgressBar)>,
    terminal: bool,
}

impl Phases {
    /// The phases of `command`.
    pub fn new(command: &'static str) -> Phases {
        Phases {
            command,
            current: None,
            terminal: std::io::stderr().is_terminal(),
        }
    }

    /// `done` of `total` `unit`s (total 0 when unknown: a spinner and a
    /// count) in `phase`.
    pub fn update(&mut self, phase: &str, done: u64, total: u64, unit: &str) {
        if quiet() {
            return;
        }
        if self.current.as_ref().is_none_or(|(p, _)| p != phase) {
            self.finish();
            let bar = if self.terminal {
                bar(&format!("{}: {phase}", self.command), total, unit)
            } else {
                let of = if total > 0 {
                    format!(" ({total} {unit})")
                } else {
                    String::new()
                };
                eprintln!("{}: {phase}{of}", self.command);
                ProgressBar::hidden()
            };
            self.current = Some((phase.to_string(), bar));
        }
        if let Some((_, b)) = &self.current {
            if total > 0 {
                b.set_length(total);
            }
            b.set_position(done);
        }
    }

    /// The current phase's bar, to move from other threads (`None` when
    /// nothing is drawn: no terminal, `--quiet`, no phase).
    pub fn shared_bar(&self) -> Option<ProgressBar> {
        match &self.current {
            Some((_, b)) if self.terminal && !quiet() => Some(b.clone()),
            _ => None,
        }
    }

    /// A line about the run (above the bar on a terminal), unless quiet.
    pub fn note(&mut self, line: &str) {
        if quiet() {
            return;
        }
        match &self.current {
            Some((_, b)) if self.terminal => b.println(format!("{}: {line}", self.command)),
            _ => eprintln!("{}: {line}", self.command),
        }
    }

    /// Clears the last bar (a finished command leaves no bar behind).
    pub fn finish(&mut self) {
        if let Some((_, b)) = self.current.take() {
            b.finish_and_clear();
        }
    }
}

impl Drop for Phases {
    fn drop(&mut self) {
        self.finish();
    }
}

/// Inputs from this many points on make `triangulate` and `stability`
/// announce their phases (they run for seconds from about 10⁶ points on;
/// smaller runs stay silent on standard error).
pub const LARGE_INPUT: usize = 100_000;

/// A bar for `total` items (a spinner with a count when 0), or a hidden
/// one when standard error is no terminal or `--quiet` is given.
pub fn bar(what: &str, total: u64, unit: &str) -> ProgressBar {
    if quiet() || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let (b, template) = if total > 0 {
        (
            ProgressBar::new(total),
            format!("{{msg}} [{{bar:40}}] {{pos}}/{{len}} {unit}, {{per_sec}}, {{eta}} left"),
        )
    } else {
        (
            ProgressBar::new_spinner(),
            format!("{{msg}} {{spinner}} {{pos}} {unit}, {{per_sec}}"),
        )
    };
    b.set_style(
        ProgressStyle::with_template(&template)
            .expect("a valid template")
            .progress_chars("=> "),
    );
    b.set_message(what.to_string());
    b
}
