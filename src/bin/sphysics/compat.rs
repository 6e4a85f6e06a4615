//! `sphysics compat`: the compatibility suite ([`sphysics::app::compat`]).

use std::path::PathBuf;

/// `sphysics compat` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The fixtures folder (the Fortran's files).
    #[arg(default_value = "../shared/fixtures")]
    fixtures: PathBuf,
    /// Also run the short (0.3–1.05 s) runs: several minutes.
    #[arg(long)]
    full: bool,
    /// Only cases whose name contains this (repeatable), e.g. `--only Case1 --only K1`.
    #[arg(long)]
    only: Vec<String>,
    /// Markdown output.
    #[arg(short, long, default_value = "compat/RESULTS.md")]
    output: PathBuf,
    /// Tolerance file (default: compat/tolerances.toml as shipped).
    #[arg(long)]
    tolerances: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// Runs the suite; 3 when a row fails.
pub fn run(a: Args) -> sphysics::Result<i32> {
    sphysics::app::cpu::set_threads(a.threads);
    let ok = sphysics::app::compat::report(
        &a.fixtures,
        a.full,
        &a.only,
        &a.output,
        a.tolerances.as_deref(),
    )?;
    Ok(if ok { 0 } else { 3 })
}
