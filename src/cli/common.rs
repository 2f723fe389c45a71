//! Arguments and steps shared by the commands.

use super::CliError;
use crate::geom::PointSet;
use crate::io::input::{read_points, Format, ParseMode};
use clap::{Args as ClapArgs, ValueEnum};

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum FormatArg {
    Auto,
    Node,
    Json,
    Xy,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ParseArg {
    /// Coordinates are exactly what they spell (0.1 = 1/10).
    Exact,
    /// Coordinates are rounded to the nearest f64 first.
    F64,
}

/// The input point set of a command.
#[derive(ClapArgs, Debug, Clone)]
pub struct InputArgs {
    /// Input file: .node (Triangle), .json ({"points": [[x, y], ...]}) or text with 'x y' per line; '-' for stdin.
    pub input: String,
    /// Input format (default: from the file name; '{' on stdin means JSON).
    #[arg(long, value_enum, default_value = "auto")]
    pub format: FormatArg,
    /// How coordinates are read.
    #[arg(long, value_enum, default_value = "exact")]
    pub parse: ParseArg,
}

/// A loaded input: exact points in input order, and the `.node` base.
pub struct Loaded {
    pub points: PointSet,
    pub node_base: u32,
}

impl InputArgs {
    pub fn load(&self) -> Result<Loaded, CliError> {
        let format = match self.format {
            FormatArg::Auto => Format::Auto,
            FormatArg::Node => Format::Node,
            FormatArg::Json => Format::Json,
            FormatArg::Xy => Format::Xy,
        };
        let mode = match self.parse {
            ParseArg::Exact => ParseMode::Exact,
            ParseArg::F64 => ParseMode::F64,
        };
        let input = read_points(&self.input, format, mode)?;
        let node_base = input.node_base.unwrap_or(1);
        let points = PointSet::from_points(input.points)?;
        Ok(Loaded { points, node_base })
    }
}

/// `--vtu FILE` and `--msh FILE`: the mesh for viewers (ParaView, Gmsh),
/// with per-node fields (`io::mesh_view`).
#[derive(ClapArgs, Debug, Default)]
pub struct ViewArgs {
    /// Also write the mesh as a VTK XML unstructured grid (ParaView), with the per-node fields.
    #[arg(long, value_name = "FILE.vtu")]
    pub vtu: Option<String>,
    /// Also write the mesh as Gmsh .msh 4.1 ASCII, with the per-node fields as $NodeData.
    #[arg(long, value_name = "FILE.msh")]
    pub msh: Option<String>,
}

impl ViewArgs {
    /// Adds the files asked for to `out`: every input point a node, the
    /// given triangles, and `fields`.
    pub fn add_to(
        &self,
        out: &mut crate::io::output::OutputSet,
        nodes: &[[f64; 2]],
        triangles: &[[u32; 3]],
        fields: Vec<crate::io::mesh_view::NodeField>,
    ) {
        use crate::io::mesh_view::{write_msh, write_vtu, MeshView};
        let m = MeshView {
            nodes,
            triangles,
            fields,
        };
        if let Some(p) = &self.vtu {
            out.add(p, write_vtu(&m));
        }
        if let Some(p) = &self.msh {
            out.add(p, write_msh(&m));
        }
    }

    pub fn any(&self) -> bool {
        self.vtu.is_some() || self.msh.is_some()
    }
}

/// The triangles of a mesh as shown: its tracked domain's (a `.poly`
/// input), else all of them, canonical.
pub fn shown_triangles(t: &crate::mesh::Triangulation) -> Vec<[u32; 3]> {
    let faces = t.domain_faces();
    if faces.is_empty() {
        return t.canonical_triangles();
    }
    let mut tris: Vec<[u32; 3]> = faces
        .iter()
        .map(|&f| crate::mesh::delaunay::rotate_min_first(t.dcel().face_vertices(f)))
        .collect();
    tris.sort_unstable();
    tris
}
