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
