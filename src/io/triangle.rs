//! Triangle's file formats (Shewchuk's Triangle, `-p` family).
//!
//! `.node`: first line `<#vertices> <dimension=2> <#attributes> <#markers 0|1>`,
//! then `<vertex#> <x> <y> [attributes...] [marker]`. `#` starts a comment.
//! Vertices are numbered consecutively from 0 or from 1; sadr reads either
//! and writes back in the same base (base 1 when the input had none, as
//! Triangle does). Coordinates are written exactly: finite decimals where
//! they exist (every f64 has one, so Triangle reads the same double),
//! `p/q` otherwise (which only sadr reads).
//!
//! `.ele`: `<#triangles> <nodes per triangle=3> <#attributes>`, then
//! `<triangle#> <v0> <v1> <v2>` counter-clockwise.

use super::input::{coordinate, PointInput};
use super::output::format_decimal_or_fraction;
use super::IoError;
use crate::geom::Point;
use std::fmt::Write as _;

/// The data lines of a Triangle file: (1-based line number, fields).
fn records(text: &str) -> impl Iterator<Item = (usize, Vec<&str>)> {
    text.lines().enumerate().filter_map(|(i, raw)| {
        let line = raw.split('#').next().unwrap_or("");
        let fields: Vec<&str> = line.split_whitespace().collect();
        (!fields.is_empty()).then_some((i + 1, fields))
    })
}

fn count(source: &str, line: usize, what: &str, text: &str) -> Result<usize, IoError> {
    text.parse::<usize>().map_err(|_| {
        IoError::at(
            source,
            line,
            format!("{what} must be a non-negative integer, found '{text}'"),
        )
    })
}

/// Parses the vertex block of a `.node` (or `.poly`) file starting at the
/// header record; returns the points, the base and the records consumed.
pub fn parse_vertex_block<'a>(
    source: &str,
    recs: &mut impl Iterator<Item = (usize, Vec<&'a str>)>,
) -> Result<(Vec<Point>, Option<u32>), IoError> {
    let (line, header) = recs
        .next()
        .ok_or_else(|| IoError::new(format!("{source}: empty file")))?;
    if header.len() < 2 {
        return Err(IoError::at(
            source,
            line,
            "header must be '<#vertices> <dimension> [<#attributes> [<#markers>]]'",
        ));
    }
    let n = count(source, line, "the number of vertices", header[0])?;
    let dim = count(source, line, "the dimension", header[1])?;
    if dim != 2 {
        return Err(IoError::at(
            source,
            line,
            format!("dimension must be 2, found {dim}"),
        ));
    }
    let attributes = header
        .get(2)
        .map(|a| count(source, line, "the number of attributes", a))
        .transpose()?
        .unwrap_or(0);
    let markers = header
        .get(3)
        .map(|m| count(source, line, "the number of boundary markers", m))
        .transpose()?
        .unwrap_or(0);
    if markers > 1 {
        return Err(IoError::at(
            source,
            line,
            "the number of boundary markers must be 0 or 1",
        ));
    }
    let mut points = Vec::with_capacity(n.min(1 << 24));
    let mut base = None;
    for k in 0..n {
        let (line, f) = recs.next().ok_or_else(|| {
            IoError::new(format!(
                "{source}: the header announces {n} vertices but the file ends after {k}"
            ))
        })?;
        if f.len() < 3 || f.len() > 3 + attributes + markers {
            return Err(IoError::at(source, line, format!("expected '<vertex#> <x> <y>' with {attributes} attribute(s) and {markers} marker(s)")));
        }
        let number = f[0].parse::<u64>().map_err(|_| {
            IoError::at(
                source,
                line,
                format!("vertex number '{}' is not an integer", f[0]),
            )
        })?;
        let b = *base.get_or_insert(number);
        if b > 1 {
            return Err(IoError::at(
                source,
                line,
                "vertices must be numbered from 0 or from 1",
            ));
        }
        if number != b + k as u64 {
            return Err(IoError::at(
                source,
                line,
                format!(
                    "vertex number {number} out of sequence (expected {})",
                    b + k as u64
                ),
            ));
        }
        points.push(Point::new(
            coordinate(source, line, f[1])?,
            coordinate(source, line, f[2])?,
        ));
    }
    Ok((points, base.map(|b| b as u32)))
}

/// Parses a whole `.node` file.
pub fn parse_node(source: &str, text: &str) -> Result<PointInput, IoError> {
    let mut recs = records(text);
    let (points, base) = parse_vertex_block(source, &mut recs)?;
    if let Some((line, _)) = recs.next() {
        return Err(IoError::at(
            source,
            line,
            "unexpected data after the last vertex",
        ));
    }
    Ok(PointInput {
        points,
        node_base: Some(base.unwrap_or(1)),
    })
}

/// A `.node` file of `points`, numbered from `base`.
pub fn write_node(points: &[Point], base: u32) -> String {
    let mut s = String::with_capacity(points.len() * 40);
    let _ = writeln!(s, "# written by sadr; coordinates are exact");
    let _ = writeln!(s, "{} 2 0 0", points.len());
    for (i, p) in points.iter().enumerate() {
        let _ = writeln!(
            s,
            "{} {} {}",
            i as u64 + u64::from(base),
            format_decimal_or_fraction(&p.x),
            format_decimal_or_fraction(&p.y)
        );
    }
    s
}

/// An `.ele` file of counter-clockwise triangles (0-based ids), numbered from `base`.
pub fn write_ele(triangles: &[[u32; 3]], base: u32) -> String {
    let mut s = String::with_capacity(triangles.len() * 32);
    let _ = writeln!(s, "{} 3 0", triangles.len());
    for (i, t) in triangles.iter().enumerate() {
        let _ = writeln!(
            s,
            "{} {} {} {}",
            i as u64 + u64::from(base),
            t[0] + base,
            t[1] + base,
            t[2] + base
        );
    }
    s
}

/// Parses an `.ele` file against `n` vertices numbered from `base`;
/// returns 0-based triangles.
pub fn parse_ele(source: &str, text: &str, n: usize, base: u32) -> Result<Vec<[u32; 3]>, IoError> {
    let mut recs = records(text);
    let (line, header) = recs
        .next()
        .ok_or_else(|| IoError::new(format!("{source}: empty file")))?;
    let m = count(source, line, "the number of triangles", header[0])?;
    if header.get(1).is_some_and(|&k| k != "3") {
        return Err(IoError::at(
            source,
            line,
            "only 3-node triangles are supported",
        ));
    }
    let mut tris = Vec::with_capacity(m.min(1 << 24));
    for k in 0..m {
        let (line, f) = recs.next().ok_or_else(|| {
            IoError::new(format!(
                "{source}: the header announces {m} triangles but the file ends after {k}"
            ))
        })?;
        if f.len() < 4 {
            return Err(IoError::at(
                source,
                line,
                "expected '<triangle#> <v0> <v1> <v2>'",
            ));
        }
        let mut t = [0u32; 3];
        for j in 0..3 {
            let v = f[1 + j]
                .parse::<u64>()
                .ok()
                .filter(|&v| v >= u64::from(base) && v - u64::from(base) < n as u64);
            t[j] = v.map(|v| (v - u64::from(base)) as u32).ok_or_else(|| {
                IoError::at(
                    source,
                    line,
                    format!("vertex '{}' does not exist", f[1 + j]),
                )
            })?;
        }
        tris.push(t);
    }
    Ok(tris)
}

/// A planar straight-line graph: Triangle's `.poly`.
#[derive(Clone, Debug, PartialEq)]
pub struct Pslg {
    pub points: Vec<Point>,
    /// Segments as 0-based point indices.
    pub segments: Vec<(u32, u32)>,
    pub holes: Vec<Point>,
    pub base: u32,
}

impl Pslg {
    /// The closed polygon through `points` in order (segments i → i+1 and
    /// last → first), no holes, numbered from 0.
    pub fn polygon(points: Vec<Point>) -> Pslg {
        let n = points.len() as u32;
        Pslg {
            segments: (0..n).map(|i| (i, (i + 1) % n)).collect(),
            points,
            holes: Vec::new(),
            base: 0,
        }
    }

    /// Adds a closed polygonal hole: its boundary as segments, and `inside`,
    /// a point strictly inside it, as the hole's seed.
    pub fn with_hole(mut self, boundary: Vec<Point>, inside: Point) -> Pslg {
        let (first, n) = (self.points.len() as u32, boundary.len() as u32);
        self.segments
            .extend((0..n).map(|i| (first + i, first + (i + 1) % n)));
        self.points.extend(boundary);
        self.holes.push(inside);
        self
    }
}

/// Parses a `.poly` file with its vertices inline: the `.node` block, then
/// `<#segments> <#markers 0|1>` and `<segment#> <v0> <v1> [marker]`, then
/// `<#holes>` and `<hole#> <x> <y>`; regional attributes after are ignored.
pub fn parse_poly(source: &str, text: &str) -> Result<Pslg, IoError> {
    parse_poly_with(source, text, None)
}

/// Reads a `.poly` file; when it declares no vertices, they are read from
/// the `.node` file of the same name, as Triangle does.
pub fn read_poly(path: &str) -> Result<Pslg, IoError> {
    let text = super::input::read_source(path)?;
    let first = records(&text)
        .next()
        .map(|(_, f)| f.first().map(|s| s.to_string()));
    if first.flatten().as_deref() == Some("0") {
        let node = format!("{}.node", path.strip_suffix(".poly").unwrap_or(path));
        let nodes = parse_node(&node, &super::input::read_source(&node)?)?;
        return parse_poly_with(
            path,
            &text,
            Some((nodes.points, nodes.node_base.unwrap_or(1))),
        );
    }
    parse_poly(path, &text)
}

/// `.poly` parsing with the vertices given from a `.node` file when the
/// `.poly` declares none.
fn parse_poly_with(
    source: &str,
    text: &str,
    nodes: Option<(Vec<Point>, u32)>,
) -> Result<Pslg, IoError> {
    let mut recs = records(text);
    let (mut points, mut base) = parse_vertex_block(source, &mut recs)?;
    if points.is_empty() {
        let Some((p, b)) = nodes else {
            return Err(IoError::new(format!(
                "{source}: the .poly declares no vertices and no .node file was given"
            )));
        };
        points = p;
        base = Some(b);
    }
    let base = base.unwrap_or(1);
    let n = points.len() as u64;
    let (line, header) = recs
        .next()
        .ok_or_else(|| IoError::new(format!("{source}: the segment header is missing")))?;
    let m = count(source, line, "the number of segments", header[0])?;
    let mut segments = Vec::with_capacity(m.min(1 << 24));
    for k in 0..m {
        let (line, f) = recs.next().ok_or_else(|| {
            IoError::new(format!(
                "{source}: the header announces {m} segments but the file ends after {k}"
            ))
        })?;
        if f.len() < 3 {
            return Err(IoError::at(
                source,
                line,
                "expected '<segment#> <v0> <v1> [marker]'",
            ));
        }
        let v = |t: &str| {
            t.parse::<u64>()
                .ok()
                .filter(|&v| v >= u64::from(base) && v - u64::from(base) < n)
                .map(|v| (v - u64::from(base)) as u32)
                .ok_or_else(|| IoError::at(source, line, format!("vertex '{t}' does not exist")))
        };
        segments.push((v(f[1])?, v(f[2])?));
    }
    let mut holes = Vec::new();
    if let Some((line, header)) = recs.next() {
        let h = count(source, line, "the number of holes", header[0])?;
        for k in 0..h {
            let (line, f) = recs.next().ok_or_else(|| {
                IoError::new(format!(
                    "{source}: the header announces {h} holes but the file ends after {k}"
                ))
            })?;
            if f.len() < 3 {
                return Err(IoError::at(source, line, "expected '<hole#> <x> <y>'"));
            }
            holes.push(Point::new(
                coordinate(source, line, f[1])?,
                coordinate(source, line, f[2])?,
            ));
        }
    }
    Ok(Pslg {
        points,
        segments,
        holes,
        base,
    })
}

/// A `.poly` file (vertices inline), numbered from `base`.
pub fn write_poly(points: &[Point], segments: &[(u32, u32)], holes: &[Point], base: u32) -> String {
    let mut s = write_node(points, base);
    let _ = writeln!(s, "{} 0", segments.len());
    for (i, (a, b)) in segments.iter().enumerate() {
        let _ = writeln!(
            s,
            "{} {} {}",
            i as u64 + u64::from(base),
            a + base,
            b + base
        );
    }
    let _ = writeln!(s, "{}", holes.len());
    for (i, h) in holes.iter().enumerate() {
        let _ = writeln!(
            s,
            "{} {} {}",
            i as u64 + u64::from(base),
            format_decimal_or_fraction(&h.x),
            format_decimal_or_fraction(&h.y)
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::format_rational;

    #[test]
    fn node_round_trip_keeps_base_and_values() {
        let text = "# comment\n3 2 1 1\n1 0.1 0 5 1\n2 1/3 2\n3 -1e-3 4 # end\n";
        let p = parse_node("a.node", text).unwrap();
        assert_eq!(p.node_base, Some(1));
        assert_eq!(format_rational(&p.points[1].x), "1/3");
        let back = parse_node("b.node", &write_node(&p.points, 1)).unwrap();
        assert_eq!(back.points, p.points);
        assert_eq!(back.node_base, Some(1));
    }

    #[test]
    fn node_errors() {
        for (text, needle) in [
            ("", "empty"),
            ("2 3 0 0\n0 0 0\n1 1 1\n", "dimension"),
            ("3 2\n0 0 0\n1 1 1\n", "ends after 2"),
            ("2 2\n0 0 0\n2 1 1\n", "out of sequence"),
            ("2 2\n5 0 0\n6 1 1\n", "numbered from 0 or from 1"),
            ("2 2\n0 0 x\n1 1 1\n", "not a number"),
            ("1 2\n0 0 0\n1 1 1\n", "unexpected data"),
        ] {
            let e = parse_node("t.node", text).unwrap_err();
            assert!(e.message.contains(needle), "{text:?}: {}", e.message);
        }
    }

    #[test]
    fn poly_round_trip_and_errors() {
        let text = "4 2 0 1\n1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n4 1\n1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n1\n1 0.5 0.5\n";
        let p = parse_poly("a.poly", text).unwrap();
        assert_eq!(p.segments, vec![(0, 1), (1, 2), (2, 3), (3, 0)]);
        assert_eq!(p.holes.len(), 1);
        assert_eq!(format_rational(&p.holes[0].x), "1/2");
        let back = parse_poly("b.poly", &write_poly(&p.points, &p.segments, &p.holes, 1)).unwrap();
        assert_eq!(back, p);
        for (text, needle) in [
            ("0 2 0 0\n0 0\n0\n", "no .node file"),
            ("2 2\n0 0 0\n1 1 1\n", "segment header"),
            ("2 2\n0 0 0\n1 1 1\n1 0\n0 0 5\n", "does not exist"),
            ("2 2\n0 0 0\n1 1 1\n2 0\n0 0 1\n", "ends after 1"),
        ] {
            let e = parse_poly("t.poly", text).unwrap_err();
            assert!(e.message.contains(needle), "{text:?}: {}", e.message);
        }
    }

    #[test]
    fn ele_round_trip() {
        let tris = vec![[0, 1, 2], [2, 1, 3]];
        assert_eq!(parse_ele("e", &write_ele(&tris, 1), 4, 1).unwrap(), tris);
        assert!(parse_ele("e", "1 3 0\n1 1 2 9\n", 4, 1).is_err());
    }
}
