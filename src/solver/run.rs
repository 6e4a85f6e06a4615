//! The main loop of SPHysics (docs/solver/overview.md §3): restart, the steps, and when each
//! output is due (docs/formats.md §4, §5). What a step does is [`Stepper`]'s; what is
//! written is the observers' ([`crate::solver::output`]).

use super::clock::Clock;
pub use super::config::Fixes;
use super::config::RunConfig;
use super::output::legacy::LegacyFiles;
use super::output::vtu::VtuFiles;
use super::output::{Frame, Observer, Reported, Reporter, RunView, Silent};
use super::step::Core;
use super::stepper::Stepper;
use crate::error::Result;
use crate::io::indat::Indat;
use crate::io::kinds::Kinds;
use crate::io::options::{DensityFilter, RestartMode};
use crate::io::part::Particles;
use crate::io::restart::Restart;
use crate::io::Dim;
use std::path::PathBuf;

/// How to run a case.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// The case folder (INDAT, IPART, ...; outputs are written there).
    pub dir: PathBuf,
    /// Override INDAT's tmax.
    pub tmax: Option<f64>,
    /// Also write each PART/DETPART/EPART as ParaView `.vtu` into this folder, with a `run.pvd`
    /// collection of the PART and EPART frames (from the f64 state, at the frame's time).
    pub vtu: Option<PathBuf>,
    /// Stop after this many steps (benchmarks); no EPART then unless the run ended.
    pub max_steps: Option<u64>,
    /// Quirk fixes.
    pub fixes: Fixes,
    /// Do not write output files (benchmarks).
    pub no_output: bool,
}

/// What a run did.
#[derive(Debug, Clone, Default)]
pub struct RunSummary {
    /// Particles.
    pub np: usize,
    /// Steps taken.
    pub steps: u64,
    /// Simulated time reached.
    pub time: f64,
    /// Particles parked after leaving the domain.
    pub lost: usize,
    /// Wall-clock seconds in the main loop.
    pub wall_s: f64,
    /// Mean neighbours (within 2h) per particle and force evaluation.
    pub mean_neighbours: f64,
    /// Pair interactions evaluated (gather form counts each pair from both sides).
    pub interactions: u64,
    /// Force evaluations (two per predictor-corrector or symplectic step).
    pub evaluations: u64,
    /// Neighbour-list builds: lists are reused until some particle has moved half the skin.
    pub list_builds: u64,
}

/// Runs the case in `opts.dir` as SPHYSICS_2D/3D does.
pub fn run(opts: &RunOptions) -> Result<RunSummary> {
    run_with(opts, &mut Silent)
}

/// [`run`], telling `reporter` how the run goes.
pub fn run_with(opts: &RunOptions, reporter: &mut dyn Reporter) -> Result<RunSummary> {
    let file = opts.dir.join("INDAT");
    let mut d = Indat::read(&file)?;
    if let Some(t) = opts.tmax {
        d.tmax = t as f32;
    }
    let cfg = RunConfig::from_indat(&d, &file, opts.fixes)?;
    match cfg.dim {
        Dim::Two => run_dim::<2>(cfg, opts, reporter),
        Dim::Three => run_dim::<3>(cfg, opts, reporter),
    }
}

/// Where a run starts: the clock, the PART count and the particle file, from RESTART in the
/// restart modes 1–3 when it records a step (docs/formats.md §5), else t = 0 from IPART.
fn origin(cfg: &RunConfig, dir: &std::path::Path) -> Result<(Clock, i64, Option<String>)> {
    let double = cfg.fixes.time_f64;
    if cfg.restart != RestartMode::New {
        let r = Restart::read(&dir.join("RESTART"))?;
        if r.itime > 0 {
            let name = format!("PART_{:04}", r.ngrab);
            return Ok((Clock::resume(&r, double), r.ngrab, Some(name)));
        }
    }
    Ok((Clock::new(cfg.dt, double), 0, None))
}

/// Every observer's `f`, in order.
fn tell<const D: usize>(
    observers: &mut [Box<dyn Observer<D> + '_>],
    mut f: impl FnMut(&mut dyn Observer<D>) -> Result<()>,
) -> Result<()> {
    for o in observers.iter_mut() {
        f(o.as_mut())?;
    }
    Ok(())
}

/// What the observers see.
fn view<'a, const D: usize>(
    stepper: &'a Stepper<D>,
    clock: &'a Clock,
    ngrab: i64,
    steps: u64,
) -> RunView<'a, D> {
    RunView {
        core: &stepper.core,
        clock,
        ngrab,
        steps,
    }
}

/// The current state as a frame for the observers, the summation walls' densities synced to
/// the positions first (whether or not anything is written, so that a run does not depend on
/// its outputs).
fn frame_of<const D: usize>(stepper: &mut Stepper<D>) -> Particles {
    stepper.core.sync_walls();
    stepper.core.particles()
}

fn run_dim<const D: usize>(
    cfg: RunConfig,
    opts: &RunOptions,
    reporter: &mut dyn Reporter,
) -> Result<RunSummary> {
    let dir = &opts.dir;
    let (mut clock, mut ngrab, from_part) = origin(&cfg, dir)?;
    let initial = dir.join(from_part.as_deref().unwrap_or("IPART"));
    let dim = if D == 3 { Dim::Three } else { Dim::Two };
    let parts = Particles::read(&initial, Some(dim))?;
    let append = from_part.is_some()
        && matches!(
            cfg.restart,
            RestartMode::Restart | RestartMode::RestartCheckpointed
        );
    let mut stepper = Stepper::new(Core::<D>::new(cfg, &parts)?);

    let mut observers: Vec<Box<dyn Observer<D> + '_>> = Vec::new();
    if !opts.no_output {
        observers.push(Box::new(LegacyFiles::open(dir, append)?));
        if let Some(v) = &opts.vtu {
            let kinds = Kinds::read_with(dir, &stepper.core.cfg.indat)?;
            observers.push(Box::new(VtuFiles::new(v.clone(), kinds)?));
        }
        if let Some(f) = crate::rough::balance::FlumeForces::open(&stepper.core, dir, append)? {
            observers.push(Box::new(f));
        }
    }
    observers.push(Box::new(Reported(reporter)));
    let np = stepper.core.s.len();
    tell(&mut observers, |o| {
        o.started(&view(&stepper, &clock, ngrab, 0))
    })?;

    let sch = stepper.core.cfg.schedule;
    let (filter, filter_every) = (stepper.core.cfg.filter, stepper.core.cfg.filter_every);
    let step_time = stepper.core.cfg.fixes.step_time;
    let mut grab_e: f32 = 0.0;
    let mut tdetail: f32 = 0.0;
    let mut ngrab_det = 0;
    let start = std::time::Instant::now();
    let mut steps = 0u64;
    loop {
        let now = clock.now();
        if now >= sch.tmax || opts.max_steps.is_some_and(|m| steps >= m) {
            break;
        }
        stepper.core.facts.visc_dt = 0.0;
        // Decided from the time at the start of the step (docs/solver/overview.md §3).
        let ipoute = (now - sch.trec_ini) - sch.out * ngrab as f32 >= sch.out;
        let used = clock.dt;
        let next = stepper.step(f64::from(used))? as f32;
        steps += 1;
        // SPHysics advances time by the NEW dt unless `step-time` is on.
        let by = if step_time {
            stepper.integrator().step_time(used, next)
        } else {
            next
        };
        clock.tick(next, by);
        tell(&mut observers, |o| {
            o.stepped(&view(&stepper, &clock, ngrab, steps), f64::from(used))
        })?;
        let tnow = clock.now();
        if ipoute {
            ngrab += 1;
            let name = format!("PART_{ngrab:04}");
            let p = frame_of(&mut stepper);
            let frame = Frame {
                name: &name,
                particles: &p,
            };
            tell(&mut observers, |o| {
                o.part(&view(&stepper, &clock, ngrab, steps), &frame)
            })?;
        }
        if filter != DensityFilter::None && filter_every > 0 && clock.itime % filter_every == 0 {
            stepper.core.density_filter();
        }
        if grab_e > sch.out || tnow == sch.trec_ini {
            tell(&mut observers, |o| {
                o.energy(&view(&stepper, &clock, ngrab, steps))
            })?;
            grab_e = 0.0;
        } else {
            grab_e += clock.dt;
        }
        tdetail += clock.dt;
        if sch.detail_start <= tnow && tnow <= sch.detail_end && tdetail >= sch.detail_every {
            tdetail = 0.0;
            ngrab_det += 1;
            let name = format!("DETPART_{ngrab_det:04}");
            let p = frame_of(&mut stepper);
            let frame = Frame {
                name: &name,
                particles: &p,
            };
            tell(&mut observers, |o| {
                o.detail(&view(&stepper, &clock, ngrab, steps), &frame)
            })?;
        }
    }
    let finished = opts.max_steps.is_none_or(|m| steps < m);
    let end = finished.then(|| frame_of(&mut stepper));
    let frame = end.as_ref().map(|p| Frame {
        name: "EPART",
        particles: p,
    });
    tell(&mut observers, |o| {
        o.finished(&view(&stepper, &clock, ngrab, steps), frame.as_ref())
    })?;
    let f = stepper.core.facts;
    Ok(RunSummary {
        np,
        steps,
        time: clock.seconds(),
        lost: stepper.core.domain.lost,
        wall_s: start.elapsed().as_secs_f64(),
        mean_neighbours: f.interactions as f64 / (f.evaluations.max(1) as f64 * np as f64),
        interactions: f.interactions,
        evaluations: f.evaluations,
        list_builds: f.list_builds,
    })
}
