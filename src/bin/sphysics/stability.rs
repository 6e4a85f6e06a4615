//! `sphysics stability`: stability at the extremes, measured ([`sphysics::app::stability`]).

use std::path::PathBuf;

/// `sphysics stability` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Steps of the long run of the tank at rest.
    #[arg(long, default_value_t = 1_000_000)]
    long: u64,
    /// Markdown output; the stability map is written beside it (`.svg`).
    #[arg(short, long, default_value = "compat/STABILITY.md")]
    output: PathBuf,
    /// Only the runs whose case or family contains this (repeatable), e.g. `--only tank`.
    #[arg(long)]
    only: Vec<String>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// Runs the study and prints the report.
pub fn run(a: Args) -> sphysics::Result<i32> {
    sphysics::app::cpu::set_threads(a.threads);
    let work = std::env::temp_dir().join(format!("sphysics_stability_{}", std::process::id()));
    let md = sphysics::app::stability::study(&work, &a.output, a.long, &a.only)?;
    let _ = std::fs::remove_dir_all(&work);
    print!("{md}");
    Ok(0)
}
