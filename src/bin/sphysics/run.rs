//! `sphysics run`: SPHYSICS_2D/3D on a case folder ([`sphysics::app::solve`]).

use sphysics::app::progress::Style;
use sphysics::app::solve::{solve, Solve};
use sphysics::solver::health::Limits;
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
    /// Continue an interrupted run from its CHECKPOINT (written at every PART output) to the
    /// byte-identical result of an uninterrupted run.
    #[arg(long)]
    pub resume: bool,
    /// Health check: stop when a fluid density leaves ρ0 · (1 ± this).
    #[arg(long, value_name = "FRACTION", default_value_t = Limits::default().density)]
    pub health_density: f64,
    /// Health check: stop when the time step falls below this fraction of INDAT's dt.
    #[arg(long, value_name = "FRACTION", default_value_t = Limits::default().dt_floor)]
    pub health_dt: f64,
    /// Health check: stop when more than this fraction of the fluid has left the domain.
    #[arg(long, value_name = "FRACTION", default_value_t = Limits::default().lost)]
    pub health_lost: f64,
    /// Health check: report a failed check and go on instead of stopping.
    #[arg(long)]
    pub keep_going: bool,
}

impl SolverArgs {
    /// Runs the case folder `dir` with these options.
    pub fn solve(self, dir: &Path) -> sphysics::Result<i32> {
        let health = Limits {
            density: self.health_density,
            dt_floor: self.health_dt,
            lost: self.health_lost,
            keep_going: self.keep_going,
        };
        solve(&Solve {
            dir: dir.to_path_buf(),
            threads: self.threads,
            tmax: self.tmax,
            fixes: self.fixes,
            vtu: self.vtu,
            style: Style::Auto,
            resume: self.resume,
            health: Some(health),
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
