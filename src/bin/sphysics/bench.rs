//! `sphysics bench`: a fixed number of solver steps without output ([`sphysics::app::bench`]).

use std::path::PathBuf;

/// `sphysics bench` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A case folder (INDAT, IPART) or a Case file (generated into a temporary folder).
    case: PathBuf,
    /// Steps to run.
    #[arg(long, default_value_t = 50)]
    steps: u64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Dimension of a Case file's question flow (2 or 3).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    dim: u8,
    /// Run without the health check (to measure what it costs).
    #[arg(long)]
    no_health: bool,
}

/// Runs the benchmark and prints its figures.
pub fn run(a: Args) -> sphysics::Result<i32> {
    let b = sphysics::app::bench::bench(
        &a.case,
        a.steps,
        a.threads,
        crate::dim_of(a.dim),
        !a.no_health,
    )?;
    for line in b.lines(&a.case) {
        println!("{line}");
    }
    Ok(0)
}
