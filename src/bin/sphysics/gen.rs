//! `sphysics gen`: SPHysicsgen_2D/3D ([`sphysics::app::generate`]).

use clap::ValueEnum;
use sphysics::case::parse::FbType;
use std::path::PathBuf;

/// `sphysics gen` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Which generator's question flow to follow (SPHysicsgen_2D or SPHysicsgen_3D).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    dim: u8,
    /// The Case file; `-` or nothing reads standard input, like `SPHysicsgen_2D < Case1.txt`.
    case_file: Option<PathBuf>,
    /// Output folder (default: the current folder, like the original).
    #[arg(short, long, default_value = ".")]
    output: PathBuf,
    /// 3D only: whether floating-body blocks start with a type answer (auto, yes, no).
    #[arg(long, value_enum, default_value_t = FbTypeArg::Auto)]
    fbtype: FbTypeArg,
}

/// The 3D floating-body type question (docs/case-files.md §4, N1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum FbTypeArg {
    /// A body block whose first line holds one integer starts with the type answer.
    Auto,
    /// Every body block starts with the type answer.
    Yes,
    /// No body block has a type answer.
    No,
}

/// Generates the case.
pub fn run(a: Args) -> sphysics::Result<i32> {
    let fbtype = match a.fbtype {
        FbTypeArg::Auto => FbType::Auto,
        FbTypeArg::Yes => FbType::Yes,
        FbTypeArg::No => FbType::No,
    };
    sphysics::app::generate::generate(
        crate::dim_of(a.dim),
        a.case_file.as_deref(),
        &a.output,
        fbtype,
    )?;
    Ok(0)
}
