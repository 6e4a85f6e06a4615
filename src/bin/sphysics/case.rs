//! `sphysics case`: generate a Case file into a folder and run it.

use super::run::SolverArgs;
use sphysics::case::parse::FbType;
use std::path::PathBuf;

/// `sphysics case` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The Case file.
    case_file: PathBuf,
    /// Output folder.
    #[arg(short, long)]
    output: PathBuf,
    /// Which generator flow (2 or 3).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    dim: u8,
    /// Solver options.
    #[command(flatten)]
    solver: SolverArgs,
}

/// Generates and runs the case.
pub fn run(a: Args) -> sphysics::Result<i32> {
    sphysics::app::generate::generate(
        crate::dim_of(a.dim),
        Some(&a.case_file),
        &a.output,
        FbType::Auto,
    )?;
    a.solver.solve(&a.output)
}
