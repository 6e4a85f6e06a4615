//! `sphysics fuzz`: a seeded campaign of mutated legacy inputs ([`sphysics::app::fuzz`]).

use std::path::PathBuf;

/// `sphysics fuzz` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Inputs to try.
    #[arg(long, default_value_t = 1000)]
    inputs: u64,
    /// Seed of the mutations (the same seed gives the same campaign).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Seconds an input may take before it counts as a hang.
    #[arg(long, default_value_t = 10.0)]
    time_limit: f64,
    /// Scratch folder (default: a temporary one).
    #[arg(long)]
    work: Option<PathBuf>,
}

/// Runs the campaign and prints its figures; 3 when an input panicked, hung or was refused
/// without a location.
pub fn run(a: Args) -> sphysics::Result<i32> {
    let work = a.work.unwrap_or_else(|| {
        std::env::temp_dir().join(format!("sphysics_fuzz_{}", std::process::id()))
    });
    let limit = std::time::Duration::from_secs_f64(a.time_limit.max(0.0));
    let r = sphysics::app::fuzz::campaign(a.seed, a.inputs, limit, &work)?;
    let _ = std::fs::remove_dir_all(&work);
    for line in r.lines() {
        println!("{line}");
    }
    Ok(if r.panics + r.hangs + r.unlocated == 0 {
        0
    } else {
        3
    })
}
