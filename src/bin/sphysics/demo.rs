//! `sphysics demo`: the main job on the embedded default case ([`sphysics::app::solve::demo`]).

use std::path::PathBuf;

/// `sphysics demo` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output folder.
    #[arg(short, long, default_value = "out/case5_3d")]
    output: PathBuf,
    /// End time (s); the guide's case runs to 2 s.
    #[arg(long, default_value_t = 0.1)]
    tmax: f64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// Generates and runs the demo case.
pub fn run(a: Args) -> sphysics::Result<i32> {
    sphysics::app::solve::demo(&a.output, a.tmax, a.threads)?;
    Ok(0)
}
