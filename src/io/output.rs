//! Exact printing and all-or-nothing writing of output files.

use super::IoError;
use crate::exact::format_rational;
use rug::{Integer, Rational};
use std::path::{Path, PathBuf};

/// A rational as a finite decimal when it has one (denominator 2^a 5^b,
/// which includes every f64), else as `p/q`. Both forms read back exactly.
/// Triangle reads the decimal form as the same double.
pub fn format_decimal_or_fraction(r: &Rational) -> String {
    let den = r.denom();
    let twos = den.find_one(0).unwrap_or(0);
    let mut rest = Integer::from(den >> twos);
    let mut fives = 0u32;
    while rest.is_divisible_u(5) {
        rest /= 5;
        fives += 1;
    }
    if rest != 1 {
        return format_rational(r);
    }
    // r = p / (2^a 5^b) = p * 2^(k-a) * 5^(k-b) / 10^k with k = max(a, b).
    let k = twos.max(fives);
    let scaled =
        Integer::from(r.numer() << (k - twos)) * Integer::from(Integer::u_pow_u(5, k - fives));
    let negative = scaled < 0;
    let digits = Integer::from(scaled.abs_ref()).to_string();
    let k = k as usize;
    let text = if k == 0 {
        digits
    } else if digits.len() > k {
        let (int, frac) = digits.split_at(digits.len() - k);
        format!("{int}.{frac}")
    } else {
        format!("0.{}{}", "0".repeat(k - digits.len()), digits)
    };
    if negative {
        format!("-{text}")
    } else {
        text
    }
}

/// Files written together: each goes to a temporary file beside its target
/// and all are renamed into place only when every one was written, so a
/// failure never leaves a half-written output. A target that exists and is
/// not a regular file (a device such as /dev/null or /dev/full, a pipe) is
/// written in place instead, after the temporaries and before the renames
/// (renaming over it would replace the device by a file), and its write
/// errors are reported.
#[derive(Default)]
pub struct OutputSet {
    files: Vec<(PathBuf, Vec<u8>)>,
}

impl OutputSet {
    pub fn new() -> OutputSet {
        OutputSet::default()
    }

    pub fn add(&mut self, path: impl AsRef<Path>, contents: impl Into<Vec<u8>>) {
        self.files
            .push((path.as_ref().to_path_buf(), contents.into()));
    }

    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.iter().map(|(p, _)| p.as_path())
    }

    pub fn commit(self) -> Result<(), IoError> {
        let mut temps: Vec<(PathBuf, PathBuf)> = Vec::new();
        let cleanup = |temps: &[(PathBuf, PathBuf)]| {
            for (tmp, _) in temps {
                let _ = std::fs::remove_file(tmp);
            }
        };
        let special = |p: &Path| std::fs::metadata(p).is_ok_and(|m| !m.is_file() && !m.is_dir());
        for (path, contents) in &self.files {
            if special(path) {
                continue;
            }
            let name = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let tmp = path.with_file_name(format!(".{name}.sadr-tmp{}", std::process::id()));
            if let Err(e) = std::fs::write(&tmp, contents) {
                cleanup(&temps);
                let _ = std::fs::remove_file(&tmp);
                return Err(IoError::new(format!(
                    "cannot write {}: {e}",
                    path.display()
                )));
            }
            temps.push((tmp, path.clone()));
        }
        for (path, contents) in self.files.iter().filter(|(p, _)| special(p)) {
            let written = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .and_then(|mut f| {
                    use std::io::Write;
                    f.write_all(contents)?;
                    f.flush()
                });
            if let Err(e) = written {
                cleanup(&temps);
                return Err(IoError::new(format!(
                    "cannot write {}: {e}",
                    path.display()
                )));
            }
        }
        for (tmp, path) in &temps {
            if let Err(e) = std::fs::rename(tmp, path) {
                cleanup(&temps);
                return Err(IoError::new(format!(
                    "cannot write {}: {e}",
                    path.display()
                )));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::parse_rational;

    #[test]
    fn decimals_round_trip() {
        for s in [
            "0.1",
            "-3.25",
            "1/3",
            "7",
            "-1/7",
            "1e-20",
            "123456.000001",
            "-0.5",
        ] {
            let r = parse_rational(s).unwrap();
            let text = format_decimal_or_fraction(&r);
            assert_eq!(parse_rational(&text).unwrap(), r, "{s} -> {text}");
        }
        assert_eq!(
            format_decimal_or_fraction(&parse_rational("1/8").unwrap()),
            "0.125"
        );
        assert_eq!(
            format_decimal_or_fraction(&parse_rational("-1/40").unwrap()),
            "-0.025"
        );
        assert_eq!(
            format_decimal_or_fraction(&parse_rational("2/3").unwrap()),
            "2/3"
        );
        let tenth = Rational::from_f64(0.1).unwrap();
        assert_eq!(
            format_decimal_or_fraction(&tenth),
            "0.1000000000000000055511151231257827021181583404541015625"
        );
    }
}
