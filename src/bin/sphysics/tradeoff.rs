//! `sphysics tradeoff`: the speed/accuracy study ([`sphysics::app::tradeoff`]).

use std::path::PathBuf;

/// `sphysics tradeoff` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The Case file (default: the embedded 2D test case 1).
    #[arg(long)]
    case: Option<PathBuf>,
    /// Which generator flow (2 or 3).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    dim: u8,
    /// End time of every run (s).
    #[arg(long, default_value_t = 0.5)]
    tmax: f64,
    /// PART interval (s).
    #[arg(long, default_value_t = 0.05)]
    out: f64,
    /// Resolutions; the last one is the reference (make it the finest). The other
    /// families run at the case file's own spacing.
    #[arg(long, value_delimiter = ',', default_values_t = [0.03, 0.06, 0.015])]
    dx: Vec<f64>,
    /// The bed probe: `x,y,z` (y ignored in 2D).
    #[arg(long, value_delimiter = ',', default_values_t = [0.5, 0.0, 0.1])]
    probe: Vec<f64>,
    /// Markdown output; the plot is written beside it (`.svg`).
    #[arg(short, long, default_value = "compat/TRADEOFF.md")]
    output: PathBuf,
    /// Track the front on the fluid particles that start at x < this (case 5: 0.45).
    #[arg(long)]
    front_from: Option<f64>,
    /// Only these families (resolution, kernel, integrator, filter, correction).
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// Runs the study and prints the report.
pub fn run(a: Args) -> sphysics::Result<i32> {
    use sphysics::app::tradeoff::{study, Study};
    let [x, y, z] = a.probe[..] else {
        return Err(sphysics::Error::Unsupported {
            location: sphysics::Location::new("--probe", 0),
            message: "--probe takes x,y,z".into(),
        });
    };
    sphysics::app::cpu::set_threads(a.threads);
    let md = study(&Study {
        case: a.case,
        dim: crate::dim_of(a.dim),
        tmax: a.tmax,
        out: a.out,
        dx: a.dx,
        probe: [x, y, z],
        front_from: a.front_from,
        only: a.only,
        output: a.output,
    })?;
    print!("{md}");
    Ok(0)
}
