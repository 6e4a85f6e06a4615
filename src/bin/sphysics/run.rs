//! `sphysics run`: SPHYSICS_2D/3D on a case folder ([`sphysics::app::solve`]).

use sphysics::app::progress::Style;
use sphysics::app::solve::{solve, Solve};
use std::path::{Path, PathBuf};

/// Options shared by the commands that run the solver.
#[derive(Debug, clap::Args)]
pub struct SolverArgs {
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Override INDAT's end time tmax (s).
    #[arg(long)]
    pub tmax: Option<f64>,
    /// Fix an SPHysics quirk (repeatable): time-f64, beeman, morris-sound-speed, ideal-gas-te0,
    /// step-time, all.
    #[arg(long = "fix")]
    pub fixes: Vec<String>,
    /// Also write every frame as ParaView `.vtu` (with a `run.pvd` time series) into this
    /// folder, relative to the case folder (`--vtu` alone: `vtu`).
    #[arg(long, value_name = "DIR", num_args = 0..=1, default_missing_value = "vtu")]
    pub vtu: Option<PathBuf>,
}

impl SolverArgs {
    /// Runs the case folder `dir` with these options.
    pub fn solve(self, dir: &Path) -> sphysics::Result<i32> {
        solve(&Solve {
            dir: dir.to_path_buf(),
            threads: self.threads,
            tmax: self.tmax,
            fixes: self.fixes,
            vtu: self.vtu,
            style: Style::Auto,
        })?;
        Ok(0)
    }
}

/// `sphysics run` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The case folder.
    #[arg(default_value = ".")]
    dir: PathBuf,
    /// Solver options.
    #[command(flatten)]
    solver: SolverArgs,
}

/// Runs the case.
pub fn run(a: Args) -> sphysics::Result<i32> {
    a.solver.solve(&a.dir)
}
