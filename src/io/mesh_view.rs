//! Meshes for viewers: VTK XML unstructured grids (`.vtu`, ParaView,
//! VisIt) and Gmsh `.msh` version 4.1 ASCII, each with per-node fields
//! (a node's stability radius, its kind).
//!
//! These are display formats: coordinates and field values are the f64
//! nearest to the exact values (a certified interval is written as two
//! fields, its ends rounded outwards by the caller). The exact data stay in
//! Triangle files, JSON and the DCEL text format. Every input point is a
//! node, numbered as in the input (from 0 in VTK, from 1 in Gmsh, whose
//! tags start at 1); a duplicate is a node of no triangle, with the field
//! values of the vertex it repeats.
#![warn(missing_docs)]

use std::fmt::Write as _;

/// One per-node field: a name and one value per node (NaN where there is
/// none, written `nan`).
pub struct NodeField {
    /// The field's name in the file (VTK `Name`, Gmsh's string tag).
    pub name: String,
    /// One value per node, in node order.
    pub values: Vec<f64>,
}

/// A triangle mesh as viewers take it.
pub struct MeshView<'a> {
    /// Node coordinates (z = 0 is written).
    pub nodes: &'a [[f64; 2]],
    /// Counter-clockwise triangles, 0-based node indices.
    pub triangles: &'a [[u32; 3]],
    /// The per-node fields, written in this order.
    pub fields: Vec<NodeField>,
}

/// A value as text: the shortest decimal that reads back as the same f64,
/// `nan`, `inf` or `-inf` (what VTK's and Gmsh's readers parse).
fn num(s: &mut String, v: f64) {
    if v.is_nan() {
        s.push_str("nan");
    } else if v.is_infinite() {
        s.push_str(if v > 0.0 { "inf" } else { "-inf" });
    } else {
        let _ = write!(s, "{v:?}");
    }
}

/// The VTK XML unstructured grid (`.vtu`), ASCII: points, triangles (VTK
/// cell type 5) and every field as a `PointData` array of Float64.
pub fn write_vtu(m: &MeshView) -> String {
    let (n, t) = (m.nodes.len(), m.triangles.len());
    let mut s = String::with_capacity(64 * n + 32 * t + 512);
    s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n");
    let _ = writeln!(s, "<Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{t}\">");
    let scalars = m.fields.first().map(|f| f.name.as_str()).unwrap_or("");
    let _ = writeln!(s, "<PointData Scalars=\"{scalars}\">");
    for f in &m.fields {
        let _ = writeln!(
            s,
            "<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">",
            f.name
        );
        for &v in &f.values {
            num(&mut s, v);
            s.push('\n');
        }
        s.push_str("</DataArray>\n");
    }
    s.push_str("</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for p in m.nodes {
        num(&mut s, p[0]);
        s.push(' ');
        num(&mut s, p[1]);
        s.push_str(" 0\n");
    }
    s.push_str("</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for [a, b, c] in m.triangles {
        let _ = writeln!(s, "{a} {b} {c}");
    }
    s.push_str("</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for k in 1..=t {
        let _ = writeln!(s, "{}", 3 * k);
    }
    s.push_str("</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for _ in 0..t {
        s.push_str("5\n");
    }
    s.push_str("</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    s
}

/// Gmsh's `.msh` 4.1 ASCII: one surface entity (tag 1) holding every node
/// and every triangle (element type 2), tags from 1; each field a
/// `$NodeData` block (one component, time step 0).
pub fn write_msh(m: &MeshView) -> String {
    let (n, t) = (m.nodes.len(), m.triangles.len());
    let mut s = String::with_capacity(64 * n + 40 * t + 512);
    s.push_str("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
    // The bounding box of the one entity.
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in m.nodes {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    if n == 0 {
        (lo, hi) = ([0.0; 2], [0.0; 2]);
    }
    s.push_str("$Entities\n0 0 1 0\n1 ");
    for v in [lo[0], lo[1], 0.0, hi[0], hi[1], 0.0] {
        num(&mut s, v);
        s.push(' ');
    }
    s.push_str("0 0\n$EndEntities\n");
    let _ = writeln!(s, "$Nodes\n1 {n} 1 {n}\n2 1 0 {n}");
    for k in 1..=n {
        let _ = writeln!(s, "{k}");
    }
    for p in m.nodes {
        num(&mut s, p[0]);
        s.push(' ');
        num(&mut s, p[1]);
        s.push_str(" 0\n");
    }
    s.push_str("$EndNodes\n");
    let _ = writeln!(s, "$Elements\n1 {t} 1 {t}\n2 1 2 {t}");
    for (k, [a, b, c]) in m.triangles.iter().enumerate() {
        let _ = writeln!(s, "{} {} {} {}", k + 1, a + 1, b + 1, c + 1);
    }
    s.push_str("$EndElements\n");
    for f in &m.fields {
        let _ = writeln!(s, "$NodeData\n1\n\"{}\"\n1\n0.0\n3\n0\n1\n{n}", f.name);
        for (k, &v) in f.values.iter().enumerate() {
            let _ = write!(s, "{} ", k + 1);
            num(&mut s, v);
            s.push('\n');
        }
        s.push_str("$EndNodeData\n");
    }
    s
}

/// The codes of the `kind` field (a node's kind as `stability` names it).
pub const KINDS: [&str; 5] = ["interior", "hull_adjacent", "hull", "segment", "corner"];

/// A kind's code in [`KINDS`] (NaN for an unknown name).
pub fn kind_code(name: &str) -> f64 {
    KINDS
        .iter()
        .position(|&k| k == name)
        .map_or(f64::NAN, |i| i as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> (Vec<[f64; 2]>, Vec<[u32; 3]>) {
        (
            vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
            vec![[0, 1, 2], [0, 2, 3]],
        )
    }

    #[test]
    fn vtu_lists_points_cells_and_fields() {
        let (p, t) = square();
        let m = MeshView {
            nodes: &p,
            triangles: &t,
            fields: vec![NodeField {
                name: "rho".into(),
                values: vec![0.5, f64::NAN, 0.25, 1e-300],
            }],
        };
        let s = write_vtu(&m);
        assert!(s.contains("NumberOfPoints=\"4\" NumberOfCells=\"2\""));
        assert!(s.contains("0 1 2\n0 2 3\n"));
        assert!(s.contains("Name=\"offsets\" format=\"ascii\">\n3\n6\n</DataArray>"));
        assert!(s.contains("0.5\nnan\n0.25\n1e-300\n"));
    }

    #[test]
    fn msh_numbers_from_one() {
        let (p, t) = square();
        let m = MeshView {
            nodes: &p,
            triangles: &t,
            fields: vec![NodeField {
                name: "kind".into(),
                values: vec![2.0, 2.0, 2.0, 2.0],
            }],
        };
        let s = write_msh(&m);
        assert!(s.starts_with("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"));
        assert!(s.contains("$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0.0 0.0 0\n"));
        assert!(s.contains("$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n2 1 3 4\n$EndElements"));
        assert!(s.contains("$NodeData\n1\n\"kind\"\n1\n0.0\n3\n0\n1\n4\n1 2.0\n"));
    }
}
