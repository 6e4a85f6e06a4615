//! `sphysics info`: a summary and cross-check of a case folder ([`sphysics::app::info`]).

use std::path::PathBuf;

/// `sphysics info` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Case folders or single legacy files (INDAT, IPART, PART_nnnn, DT, ...), read
    /// together as one case (e.g. a generator folder and a solver-output folder).
    #[arg(default_value = ".")]
    paths: Vec<PathBuf>,
    /// Also exit non-zero (code 3) when files disagree with each other.
    #[arg(long)]
    strict: bool,
}

/// Prints the summary; 3 with `--strict` when files disagree.
pub fn run(a: Args) -> sphysics::Result<i32> {
    use sphysics::app::info;
    let s = info::summarize_all(&a.paths)?;
    for w in &s.warnings {
        eprintln!("{w}");
    }
    print!("{}", info::render(&s));
    if a.strict {
        if let Some(e) = info::strict_error(&s) {
            eprintln!("error: {e}");
            return Ok(3);
        }
    }
    Ok(0)
}
