//! The DCEL text format: a triangulation as the classical doubly connected
//! edge list (de Berg et al., and Table 2.1 of the thesis), one record per
//! line, exact coordinates. Specified in docs/formats.md:
//!
//! ```text
//! sadr-dcel 1
//! vertices <n>
//! v <id> <x> <y>                                  (n lines, ids 0..n-1)
//! halfedges <m>
//! h <id> <origin> <twin> <face> <next> <prev>     (m lines, ids 0..m-1)
//! faces <f>
//! f <id> <halfedge>                               (face 0 is the unbounded face)
//! ```
//!
//! Real faces are triangles with their half-edges counter-clockwise; the
//! unbounded face's half-edges run clockwise around the convex hull.
//! Vertices that are in no face (dropped duplicates) have no half-edge.

use super::input::coordinate;
use super::output::format_decimal_or_fraction;
use super::IoError;
use crate::geom::{Point, PointSet};
use crate::mesh::Triangulation;
use std::collections::HashMap;
use std::fmt::Write as _;

/// Writes the triangulation (its real faces in canonical order).
pub fn write_dcel(t: &Triangulation) -> String {
    let tris = t.canonical_triangles();
    let pts = t.points();
    let mut id: HashMap<(u32, u32), usize> = HashMap::with_capacity(tris.len() * 3);
    // Half-edge records: (origin, dest, face).
    let mut he: Vec<(u32, u32, usize)> = Vec::with_capacity(tris.len() * 3 + 16);
    for (f, tri) in tris.iter().enumerate() {
        for k in 0..3 {
            id.insert((tri[k], tri[(k + 1) % 3]), he.len());
            he.push((tri[k], tri[(k + 1) % 3], f + 1));
        }
    }
    let inner = he.len();
    let mut outer_from: HashMap<u32, usize> = HashMap::new();
    for k in 0..inner {
        let (a, b, _) = he[k];
        if let std::collections::hash_map::Entry::Vacant(e) = id.entry((b, a)) {
            outer_from.insert(b, he.len());
            e.insert(he.len());
            he.push((b, a, 0));
        }
    }
    let mut s = String::with_capacity(he.len() * 32 + pts.len() * 40);
    let _ = writeln!(s, "sadr-dcel 1");
    let _ = writeln!(s, "vertices {}", pts.len());
    for i in 0..pts.len() as u32 {
        let p = pts.point(i);
        let _ = writeln!(
            s,
            "v {i} {} {}",
            format_decimal_or_fraction(&p.x),
            format_decimal_or_fraction(&p.y)
        );
    }
    let _ = writeln!(s, "halfedges {}", he.len());
    let mut prev = vec![0usize; he.len()];
    let mut next = vec![0usize; he.len()];
    for (k, &(_, b, f)) in he.iter().enumerate() {
        next[k] = if f == 0 {
            outer_from[&b]
        } else {
            3 * (k / 3) + (k % 3 + 1) % 3
        };
        prev[next[k]] = k;
    }
    for (k, &(a, b, f)) in he.iter().enumerate() {
        let _ = writeln!(s, "h {k} {a} {} {f} {} {}", id[&(b, a)], next[k], prev[k]);
    }
    let _ = writeln!(s, "faces {}", tris.len() + 1);
    let _ = writeln!(s, "f 0 {}", if inner < he.len() { inner } else { 0 });
    for f in 0..tris.len() {
        let _ = writeln!(s, "f {} {}", f + 1, 3 * f);
    }
    s
}

type Records<'a> = Box<dyn Iterator<Item = (usize, Vec<&'a str>)> + 'a>;

struct Reader<'a> {
    source: &'a str,
    lines: Records<'a>,
}

impl<'a> Reader<'a> {
    fn record(&mut self, tag: &str, len: usize) -> Result<(usize, Vec<&'a str>), IoError> {
        let (line, f) = self.lines.next().ok_or_else(|| {
            IoError::new(format!(
                "{}: file ends where a '{tag}' record was expected",
                self.source
            ))
        })?;
        if f[0] != tag || f.len() != len {
            return Err(IoError::at(
                self.source,
                line,
                format!("expected a '{tag}' record with {} fields", len - 1),
            ));
        }
        Ok((line, f))
    }

    fn int(&self, line: usize, text: &str, below: usize) -> Result<usize, IoError> {
        text.parse::<usize>()
            .ok()
            .filter(|&v| v < below)
            .ok_or_else(|| {
                IoError::at(
                    self.source,
                    line,
                    format!("'{text}' is not an index below {below}"),
                )
            })
    }

    fn count(&mut self, tag: &str) -> Result<usize, IoError> {
        let (line, f) = self.record(tag, 2)?;
        self.int(line, f[1], 1 << 31)
    }
}

/// Reads a DCEL file; checks every pointer and that the faces form a
/// triangulation of the convex hull of the vertices.
pub fn read_dcel(source: &str, text: &str) -> Result<Triangulation, IoError> {
    let it: Records = Box::new(text.lines().enumerate().filter_map(|(i, raw)| {
        let f: Vec<&str> = raw
            .split('#')
            .next()
            .unwrap_or("")
            .split_whitespace()
            .collect();
        (!f.is_empty()).then_some((i + 1, f))
    }));
    let mut r = Reader { source, lines: it };
    let (line, magic) = r
        .lines
        .next()
        .ok_or_else(|| IoError::new(format!("{source}: empty file")))?;
    if magic != ["sadr-dcel", "1"] {
        return Err(IoError::at(
            source,
            line,
            "not a sadr DCEL file (expected 'sadr-dcel 1')",
        ));
    }
    let n = r.count("vertices")?;
    let mut points = Vec::with_capacity(n.min(1 << 24));
    for i in 0..n {
        let (line, f) = r.record("v", 4)?;
        if r.int(line, f[1], n)? != i {
            return Err(IoError::at(source, line, format!("vertex {i} expected")));
        }
        points.push(Point::new(
            coordinate(source, line, f[2])?,
            coordinate(source, line, f[3])?,
        ));
    }
    let m = r.count("halfedges")?;
    let mut he = Vec::with_capacity(m.min(1 << 26));
    for i in 0..m {
        let (line, f) = r.record("h", 7)?;
        if r.int(line, f[1], m)? != i {
            return Err(IoError::at(source, line, format!("half-edge {i} expected")));
        }
        let rec = [
            r.int(line, f[2], n)?,
            r.int(line, f[3], m)?,
            r.int(line, f[4], 1 << 31)?,
            r.int(line, f[5], m)?,
            r.int(line, f[6], m)?,
        ];
        he.push((line, rec));
    }
    let nf = r.count("faces")?;
    let mut faces = Vec::with_capacity(nf.min(1 << 25));
    for i in 0..nf {
        let (line, f) = r.record("f", 3)?;
        if r.int(line, f[1], nf)? != i {
            return Err(IoError::at(source, line, format!("face {i} expected")));
        }
        faces.push((line, r.int(line, f[2], m)?));
    }
    if let Some((line, _)) = r.lines.next() {
        return Err(IoError::at(source, line, "unexpected data after the faces"));
    }
    // Pointer consistency: twins are mutual and reversed, next/prev inverse,
    // next stays in the face and starts where the half-edge ends.
    for (k, &(line, [origin, twin, face, next, prev])) in he.iter().enumerate() {
        let bad = |why: &str| Err(IoError::at(source, line, format!("half-edge {k}: {why}")));
        if face >= nf {
            return bad("face does not exist");
        }
        if he[twin].1[1] != k || twin == k {
            return bad("twin is not mutual");
        }
        if he[next].1[4] != k || he[prev].1[3] != k {
            return bad("next and prev are not inverse");
        }
        if he[next].1[2] != face {
            return bad("next lies in another face");
        }
        if he[twin].1[0] != he[next].1[0] || he[he[twin].1[3]].1[0] != origin {
            return bad("twin does not run between the same vertices in reverse");
        }
    }
    let mut triangles = Vec::with_capacity(nf);
    for (fid, &(line, start)) in faces.iter().enumerate().skip(1) {
        let mut cycle = vec![start];
        while cycle.len() <= 3 {
            let nx = he[*cycle.last().unwrap_or(&start)].1[3];
            if nx == start {
                break;
            }
            cycle.push(nx);
        }
        if cycle.len() != 3 || he[start].1[2] != fid {
            return Err(IoError::at(
                source,
                line,
                format!("face {fid} is not a triangle of its own half-edges"),
            ));
        }
        triangles.push([
            he[cycle[0]].1[0] as u32,
            he[cycle[1]].1[0] as u32,
            he[cycle[2]].1[0] as u32,
        ]);
    }
    let pts = PointSet::from_points(points).map_err(|e| IoError::new(format!("{source}: {e}")))?;
    Triangulation::from_triangles(pts, &triangles)
        .map_err(|e| IoError::new(format!("{source}: {e}")))
}
