//! Reading point sets: format detection, the plain `x y` reader and the
//! JSON reader. Triangle's `.node` lives in `triangle.rs`.

use super::{triangle, IoError};
use crate::exact::{parse_rational, to_f64_nearest};
use crate::geom::Point;
use rug::Rational;
use std::io::Read;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Decide from the file name, or from the first character for stdin.
    Auto,
    /// Triangle's `.node`.
    Node,
    /// `{"points": [["x", "y"], ...]}`.
    Json,
    /// One `x y` pair per line.
    Xy,
}

/// How coordinates are read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParseMode {
    /// Exactly as written (`0.1` is 1/10).
    Exact,
    /// Rounded to the nearest f64, as most geometry programs read them.
    F64,
}

/// Points read from a source, in input order.
#[derive(Clone, Debug)]
pub struct PointInput {
    pub points: Vec<Point>,
    /// The first vertex number of a `.node` file (0 or 1), if the input had one.
    pub node_base: Option<u32>,
}

/// Reads the whole source: a path, or `-` for standard input. A UTF-8
/// byte-order mark at the start (what many Windows editors write) is
/// dropped.
pub fn read_source(path: &str) -> Result<String, IoError> {
    let text = if path == "-" {
        let mut s = String::new();
        std::io::stdin()
            .read_to_string(&mut s)
            .map_err(|e| IoError::new(format!("cannot read standard input: {e}")))?;
        s
    } else {
        let bytes =
            std::fs::read(path).map_err(|e| IoError::new(format!("cannot read {path}: {e}")))?;
        String::from_utf8(bytes)
            .map_err(|_| IoError::new(format!("{path}: not a text file (invalid UTF-8)")))?
    };
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

/// The format a source is in, from its name or (stdin) its first character.
pub fn detect(path: &str, text: &str, format: Format) -> Result<Format, IoError> {
    if format != Format::Auto {
        return Ok(format);
    }
    let lower = path.to_ascii_lowercase();
    if lower.ends_with(".node") {
        return Ok(Format::Node);
    }
    if lower.ends_with(".json") {
        return Ok(Format::Json);
    }
    if lower.ends_with(".poly") || lower.ends_with(".ele") {
        return Err(IoError::new(format!(
            "{path}: this command reads point sets (.node, .json or x y text), not {}",
            &lower[lower.rfind('.').unwrap_or(0)..]
        )));
    }
    if path == "-" && text.trim_start().starts_with('{') {
        return Ok(Format::Json);
    }
    Ok(Format::Xy)
}

/// Reads a point set from a path (or `-`).
pub fn read_points(path: &str, format: Format, mode: ParseMode) -> Result<PointInput, IoError> {
    let text = read_source(path)?;
    parse_points(path, &text, format, mode)
}

/// Parses a point set already in memory; `source` names it in errors.
pub fn parse_points(
    source: &str,
    text: &str,
    format: Format,
    mode: ParseMode,
) -> Result<PointInput, IoError> {
    let input = match detect(source, text, format)? {
        Format::Node => triangle::parse_node(source, text)?,
        Format::Json => parse_json(source, text)?,
        Format::Xy | Format::Auto => parse_xy(source, text)?,
    };
    if input.points.is_empty() {
        return Err(IoError::new(format!("{source}: no points")));
    }
    Ok(match mode {
        ParseMode::Exact => input,
        ParseMode::F64 => PointInput {
            points: input.points.into_iter().map(round_point).collect(),
            ..input
        },
    })
}

fn round_point(p: Point) -> Point {
    let r = |q: &Rational| Rational::from_f64(to_f64_nearest(q)).unwrap_or_else(|| q.clone());
    Point::new(r(&p.x), r(&p.y))
}

/// Parses a coordinate, with the source position in the error.
pub fn coordinate(source: &str, line: usize, text: &str) -> Result<Rational, IoError> {
    let r = parse_rational(text).map_err(|e| IoError::at(source, line, e))?;
    if !to_f64_nearest(&r).is_finite() {
        return Err(IoError::at(
            source,
            line,
            format!("coordinate {text} is beyond the f64 range"),
        ));
    }
    Ok(r)
}

/// One `x y` (or `x,y`) per line; blank lines and `#` comments are skipped.
pub fn parse_xy(source: &str, text: &str) -> Result<PointInput, IoError> {
    let mut points = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|f| !f.is_empty())
            .collect();
        if fields.len() != 2 {
            return Err(IoError::at(
                source,
                i + 1,
                format!(
                    "expected two coordinates 'x y', found {} fields",
                    fields.len()
                ),
            ));
        }
        points.push(Point::new(
            coordinate(source, i + 1, fields[0])?,
            coordinate(source, i + 1, fields[1])?,
        ));
    }
    Ok(PointInput {
        points,
        node_base: None,
    })
}

/// `{"points": [[x, y], ...]}` with each coordinate a JSON number (read
/// from its exact decimal text) or a string such as `"1/3"`.
pub fn parse_json(source: &str, text: &str) -> Result<PointInput, IoError> {
    let value: serde_json::Value = serde_json::from_str(text)
        .map_err(|e| IoError::new(format!("{source}: malformed JSON: {e}")))?;
    let list = value
        .get("points")
        .and_then(|p| p.as_array())
        .ok_or_else(|| {
            IoError::new(format!(
                "{source}: expected an object with a \"points\" array"
            ))
        })?;
    let mut points = Vec::with_capacity(list.len());
    for (i, item) in list.iter().enumerate() {
        let pair = item
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or_else(|| IoError::new(format!("{source}: points[{i}] is not a pair [x, y]")))?;
        let mut xy = Vec::with_capacity(2);
        for c in pair {
            xy.push(
                json_rational(c)
                    .map_err(|why| IoError::new(format!("{source}: points[{i}]: {why}")))?,
            );
        }
        let y = xy.pop().unwrap_or_default();
        let x = xy.pop().unwrap_or_default();
        points.push(Point::new(x, y));
    }
    Ok(PointInput {
        points,
        node_base: None,
    })
}

/// A JSON number (its exact text) or string as a rational.
pub fn json_rational(v: &serde_json::Value) -> Result<Rational, IoError> {
    let text = match v {
        serde_json::Value::Number(n) => n.as_str().to_string(),
        serde_json::Value::String(s) => s.clone(),
        _ => {
            return Err(IoError::new(format!(
                "coordinate {v} is neither a number nor a string"
            )))
        }
    };
    let r = parse_rational(&text).map_err(|e| IoError::new(e.to_string()))?;
    if !to_f64_nearest(&r).is_finite() {
        return Err(IoError::new(format!(
            "coordinate {text} is beyond the f64 range"
        )));
    }
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::format_rational;

    #[test]
    fn json_numbers_are_read_from_their_text() {
        let p = parse_json("t", r#"{"points": [[0.1, "1/3"], [1e-3, -2]]}"#).unwrap();
        assert_eq!(format_rational(&p.points[0].x), "1/10");
        assert_eq!(format_rational(&p.points[0].y), "1/3");
        assert_eq!(format_rational(&p.points[1].x), "1/1000");
        assert_eq!(format_rational(&p.points[1].y), "-2");
    }

    #[test]
    fn xy_errors_name_the_line() {
        let e = parse_xy("f.txt", "0 0\n1 1\n2\n").unwrap_err();
        assert!(e.message.starts_with("f.txt:3:"), "{}", e.message);
        let e = parse_xy("f.txt", "0 0\nnan 1\n").unwrap_err();
        assert!(e.message.contains("NaN"), "{}", e.message);
    }

    #[test]
    fn f64_mode_rounds() {
        let p = parse_points("-", "0.1 0.5\n", Format::Xy, ParseMode::F64).unwrap();
        assert_eq!(p.points[0].x, Rational::from_f64(0.1).unwrap());
        assert_eq!(format_rational(&p.points[0].y), "1/2");
    }
}
