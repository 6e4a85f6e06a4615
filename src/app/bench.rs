//! `sphysics bench`: the solver on a case for a fixed number of steps without output, with its
//! cost per particle-step and per neighbour interaction.

use super::cpu::{cpu_seconds, set_threads};
use crate::error::Result;
use crate::io::Dim;
use crate::solver::run::{run, RunOptions};
use std::path::Path;

/// What a benchmark measured.
#[derive(Debug, Clone)]
pub struct Bench {
    /// The run's summary.
    pub run: crate::solver::run::RunSummary,
    /// CPU seconds of the run (all threads).
    pub cpu_s: f64,
    /// Worker threads.
    pub threads: usize,
}

impl Bench {
    /// The report lines `sphysics bench` prints.
    pub fn lines(&self, case: &Path) -> Vec<String> {
        let s = &self.run;
        let ps = s.np as f64 * s.steps.max(1) as f64;
        vec![
            format!("case: {}", case.display()),
            format!("particles: {}", s.np),
            format!("steps: {}", s.steps),
            format!("threads: {}", self.threads),
            format!("neighbours per particle: {:.1}", s.mean_neighbours),
            format!(
                "neighbour-list builds: {} in {} force evaluations",
                s.list_builds, s.evaluations
            ),
            format!("wall s: {:.3}", s.wall_s),
            format!("CPU s: {:.3}", self.cpu_s),
            format!("CPU us per particle-step: {:.3}", 1e6 * self.cpu_s / ps),
            format!("wall us per particle-step: {:.3}", 1e6 * s.wall_s / ps),
            format!(
                "CPU ns per neighbour interaction: {:.2}",
                1e9 * self.cpu_s / s.interactions.max(1) as f64
            ),
            format!(
                "health check: {:.2} us per step, {:.3} % of the main loop's wall time",
                1e6 * s.health_s / s.steps.max(1) as f64,
                100.0 * s.health_s / s.wall_s.max(f64::MIN_POSITIVE)
            ),
        ]
    }
}

/// Runs `steps` steps of the case folder or Case file `case` (generated into a temporary
/// folder with the question flow of `dim`) on `threads` threads, without output; `health`
/// switches the run's health check on (the default) or off, to measure its cost.
pub fn bench(
    case: &Path,
    steps: u64,
    threads: Option<usize>,
    dim: Dim,
    health: bool,
) -> Result<Bench> {
    let dir = if case.is_dir() {
        case.to_path_buf()
    } else {
        let d = std::env::temp_dir().join(format!("sphysics_bench_{}", std::process::id()));
        super::generate::generate_quietly(case, dim, &d)?;
        d
    };
    set_threads(threads);
    let cpu0 = cpu_seconds();
    let s = run(&RunOptions {
        dir,
        max_steps: Some(steps),
        no_output: true,
        health: health.then(Default::default),
        ..Default::default()
    })?;
    Ok(Bench {
        run: s,
        cpu_s: cpu_seconds() - cpu0,
        threads: rayon::current_num_threads(),
    })
}
