//! Input and output formats. Every reader returns exact points in input
//! order; every writer prints exact values, so a written file read back
//! gives the identical rationals.
//!
//! - [`input`] detects formats and reads plain `x y` and JSON;
//! - [`triangle`] reads and writes Triangle's `.node` and `.ele`;
//! - [`dcel_text`] is the DCEL text format (docs/formats.md);
//! - [`mesh_view`] writes meshes for viewers (VTK `.vtu`, Gmsh `.msh`) with node fields;
//! - [`svg`] draws pictures; [`voronoi_out`] the Voronoi diagram as JSON and SVG;
//! - [`output`] prints exact numbers and writes files all-or-nothing.

pub mod dcel_text;
pub mod input;
pub mod mesh_view;
pub mod output;
pub mod region_json;
pub mod relocate_json;
pub mod svg;
pub mod svg_histogram;
pub mod svg_mesh;
pub mod svg_region;
pub mod triangle;
pub mod voronoi_out;

use std::fmt;

/// An input or output failure, with enough context for a one-line message.
#[derive(Debug)]
pub struct IoError {
    pub message: String,
}

impl IoError {
    pub fn new(message: impl Into<String>) -> IoError {
        IoError {
            message: message.into(),
        }
    }

    /// `source:line: message`.
    pub fn at(source: &str, line: usize, message: impl fmt::Display) -> IoError {
        IoError {
            message: format!("{source}:{line}: {message}"),
        }
    }
}

impl fmt::Display for IoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for IoError {}
