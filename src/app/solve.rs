//! Running the solver on a case folder (`sphysics run`, `sphysics case`, `sphysics demo`, the
//! legacy `SPHysics_2D` / `SPHysics_3D`): the run with its progress, then a summary line.

use super::cpu::{cpu_seconds, set_threads};
use super::progress::{reporter, Style};
use crate::case::parse::FbType;
use crate::error::{Error, Location, Result};
use crate::io::Dim;
use crate::solver::health::Limits;
use crate::solver::run::{run_with, Fixes, RunOptions, RunSummary};
use std::path::{Path, PathBuf};

/// The embedded default case: SPHysics 3D test case 5 (`legacy_inputs/Case5_3D.txt`).
pub const DEMO_CASE: &str = include_str!("../../legacy_inputs/Case5_3D.txt");

/// How to run a case folder.
#[derive(Debug, Clone)]
pub struct Solve {
    /// The case folder.
    pub dir: PathBuf,
    /// Worker threads (all cores when `None`).
    pub threads: Option<usize>,
    /// Override of INDAT's tmax.
    pub tmax: Option<f64>,
    /// `--fix` names.
    pub fixes: Vec<String>,
    /// ParaView output folder, relative to the case folder.
    pub vtu: Option<PathBuf>,
    /// How progress is shown.
    pub style: Style,
    /// Continue from the folder's CHECKPOINT.
    pub resume: bool,
    /// The health check's thresholds (`None`: off).
    pub health: Option<Limits>,
}

impl Solve {
    /// The folder `dir` run with every default: all cores, INDAT's tmax, no fix, no ParaView
    /// files, progress on the terminal or one line per frame, the default health check.
    pub fn new(dir: &Path) -> Self {
        Self {
            dir: dir.to_path_buf(),
            threads: None,
            tmax: None,
            fixes: Vec::new(),
            vtu: None,
            style: Style::Auto,
            resume: false,
            health: Some(Limits::default()),
        }
    }
}

/// The quirk fixes of `--fix` names.
pub fn parse_fixes(names: &[String]) -> Result<Fixes> {
    let mut f = Fixes::default();
    for name in names {
        f.set(name).map_err(|m| Error::Unsupported {
            location: Location::new("--fix", 0),
            message: m,
        })?;
    }
    Ok(f)
}

/// Runs the case; prints the summary on stderr.
pub fn solve(o: &Solve) -> Result<RunSummary> {
    let fixes = parse_fixes(&o.fixes)?;
    set_threads(o.threads);
    let cpu0 = cpu_seconds();
    let mut rep = reporter(o.style);
    let s = run_with(
        &RunOptions {
            dir: o.dir.clone(),
            tmax: o.tmax,
            fixes,
            vtu: o.vtu.as_ref().map(|v| o.dir.join(v)),
            resume: o.resume,
            health: o.health,
            ..Default::default()
        },
        rep.as_mut(),
    )?;
    let cpu = cpu_seconds() - cpu0;
    if o.style != Style::Quiet {
        eprintln!(
            "done: {} steps, t = {:.6} s, {} particles, {} lost; wall {:.2} s, CPU {:.2} s, \
             {:.3} µs CPU per particle-step; neighbour lists built {} times in {} force \
             evaluations",
            s.steps,
            s.time,
            s.np,
            s.lost,
            s.wall_s,
            cpu,
            1e6 * cpu / (s.np as f64 * s.steps.max(1) as f64),
            s.list_builds,
            s.evaluations
        );
        eprintln!(
            "outputs (PART_nnnn, DT, ENERGY, RESTART, EPART) are in {}",
            o.dir.display()
        );
    }
    Ok(s)
}

/// The main job on the embedded default case: SPHysics 3D test case 5 generated into
/// `output` and run to `tmax`.
pub fn demo(output: &Path, tmax: f64, threads: Option<usize>) -> Result<RunSummary> {
    std::fs::create_dir_all(output).map_err(|e| Error::io(output, e))?;
    let case = output.join("Case5_3D.txt");
    std::fs::write(&case, DEMO_CASE).map_err(|e| Error::io(&case, e))?;
    super::generate::generate(Dim::Three, Some(&case), output, FbType::Auto)?;
    solve(&Solve {
        threads,
        tmax: Some(tmax),
        ..Solve::new(output)
    })
}

/// The legacy `SPHysics_2D` / `SPHysics_3D`: runs the case in the current folder with the
/// Fortran's stdout; returns the process exit code.
pub fn legacy() -> i32 {
    let o = Solve {
        style: Style::Legacy,
        ..Solve::new(Path::new("."))
    };
    match solve(&o) {
        Ok(_) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            exit_code(&e)
        }
    }
}

/// The exit code of a failed command: 4 for a run stopped by its health check (or for too
/// many particles lost at once), 1 for any other error.
pub fn exit_code(e: &crate::Error) -> i32 {
    match e {
        crate::Error::Unstable { .. } => 4,
        _ => 1,
    }
}
