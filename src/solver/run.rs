//! The main loop of SPHysics (docs/solver/overview.md §3): restart, the steps, and when each
//! output is due (docs/formats.md §4, §5). What a step does is [`Stepper`]'s; what is
//! written is the observers' ([`crate::solver::output`]).

use super::clock::Clock;
pub use super::config::Fixes;
use super::config::RunConfig;
use super::health::{self, Limits};
use super::output::legacy::{LegacyFiles, Start};
use super::output::vtu::VtuFiles;
use super::output::{Frame, Observer, Reported, Reporter, RunView, Silent};
use super::resume::{self, Counters};
use super::step::Core;
use super::stepper::Stepper;
use crate::error::{Error, Location, Result};
use crate::io::indat::Indat;
use crate::io::kinds::Kinds;
use crate::io::options::{DensityFilter, RestartMode};
use crate::io::part::Particles;
use crate::io::restart::Restart;
use crate::io::Dim;
use std::path::{Path, PathBuf};

/// How to run a case.
#[derive(Debug, Clone)]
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
    /// Continue from the folder's CHECKPOINT instead of starting (`--resume`).
    pub resume: bool,
    /// The health check's thresholds; `None` switches it off (benchmarks of its cost).
    pub health: Option<Limits>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            dir: PathBuf::new(),
            tmax: None,
            vtu: None,
            max_steps: None,
            fixes: Fixes::default(),
            no_output: false,
            resume: false,
            health: Some(Limits::default()),
        }
    }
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
    /// Wall-clock seconds spent in the health check (within `wall_s`).
    pub health_s: f64,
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
        if !(t > 0.0 && t.is_finite() && t <= f64::from(f32::MAX)) {
            return Err(Error::parse(
                Location::new("--tmax", 0),
                "end time",
                "a finite time > 0",
                t.to_string(),
            ));
        }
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
fn origin(cfg: &RunConfig, dir: &Path) -> Result<(Clock, i64, Option<String>)> {
    let double = cfg.fixes.time_f64;
    if cfg.restart != RestartMode::New {
        let path = dir.join("RESTART");
        let r = Restart::read(&path)?;
        if r.itime > 0 {
            let bad = |what: &str, expected: &str, found: String| {
                Err(Error::parse(Location::new(&path, 1), what, expected, found))
            };
            if !(r.time.is_finite() && r.time >= 0.0) {
                return bad("time", "a finite time ≥ 0", r.time.to_string());
            }
            if !(r.dt.is_finite() && r.dt > 0.0) {
                return bad("dt", "a finite time step > 0", r.dt.to_string());
            }
            if !(0..=9999).contains(&r.ngrab) {
                return bad("ngrab", "a PART number 0 to 9999", r.ngrab.to_string());
            }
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

/// An error of a step with the time and step it happened at.
fn at_step(e: Error, clock: &Clock, dir: &Path) -> Error {
    match e {
        Error::Unstable { message, .. } => Error::Unstable {
            location: Location::new(dir, 0),
            message: format!(
                "at t = {} s, step {}: {message}",
                clock.now(),
                clock.itime + 1
            ),
        },
        other => other,
    }
}

/// The failed health check as the run's error, after writing the state that failed it as
/// UNSTABLE_PART for a post-mortem (the last good state is the last PART file and the
/// CHECKPOINT written with it).
fn unstable<const D: usize>(
    d: health::Diagnosis,
    stepper: &mut Stepper<D>,
    clock: &Clock,
    c: &Counters,
    opts: &RunOptions,
) -> Error {
    let dir = &opts.dir;
    let mut keep = String::new();
    if !opts.no_output {
        let p = frame_of(stepper);
        if p.write(&dir.join("UNSTABLE_PART")).is_ok() {
            keep = "; the state that failed the check is in UNSTABLE_PART".into();
        }
        if c.ngrab > 0 {
            keep = format!(
                "; the last good state is PART_{:04} with its CHECKPOINT{keep}",
                c.ngrab
            );
        }
    }
    Error::Unstable {
        location: Location::new(dir, 0),
        message: format!(
            "at t = {} s, step {}: {}; likely cause: {}{keep} (thresholds: --health-density, \
             --health-dt, --health-lost; --keep-going goes on)",
            clock.now(),
            clock.itime,
            d.what,
            d.cause
        ),
    }
}

fn run_dim<const D: usize>(
    cfg: RunConfig,
    opts: &RunOptions,
    reporter: &mut dyn Reporter,
) -> Result<RunSummary> {
    let dir = &opts.dir;
    let (restart_clock, restart_ngrab, from_part) = if opts.resume {
        (Clock::new(cfg.dt, cfg.fixes.time_f64), 0, None)
    } else {
        origin(&cfg, dir)?
    };
    let initial = dir.join(from_part.as_deref().unwrap_or("IPART"));
    let dim = if D == 3 { Dim::Three } else { Dim::Two };
    let parts = Particles::read(&initial, Some(dim))?;
    // Coincident fluid particles are refused; coincident boundary particles are not, since
    // SPHysicsgen's 3D walls share their edge rows (docs/solver/health.md §1).
    let fluid = if from_part.is_none() {
        cfg.nb..cfg.np
    } else {
        0..0
    };
    parts.check_start(&initial, Some(fluid))?;
    let start = if opts.resume {
        Start::Resume
    } else if from_part.is_some()
        && matches!(
            cfg.restart,
            RestartMode::Restart | RestartMode::RestartCheckpointed
        )
    {
        Start::Restart(restart_clock.now())
    } else {
        Start::New
    };
    let mut stepper = Stepper::new(Core::<D>::new(cfg, &parts)?);

    let mut observers: Vec<Box<dyn Observer<D> + '_>> = Vec::new();
    if !opts.no_output {
        observers.push(Box::new(LegacyFiles::open(dir, start)?));
        if let Some(v) = &opts.vtu {
            let kinds = Kinds::read_with(dir, &stepper.core.cfg.indat)?;
            observers.push(Box::new(VtuFiles::new(v.clone(), kinds)?));
        }
        let append = start != Start::New;
        if let Some(f) = crate::rough::balance::FlumeForces::open(&stepper.core, dir, append)? {
            observers.push(Box::new(f));
        }
    }
    observers.push(Box::new(Reported(reporter)));
    let (mut clock, mut c) = if opts.resume {
        resume::load(dir, &mut stepper, &mut observers)?
    } else {
        let c = Counters {
            ngrab: restart_ngrab,
            ..Default::default()
        };
        (restart_clock, c)
    };
    let np = stepper.core.s.len();
    tell(&mut observers, |o| {
        o.started(&view(&stepper, &clock, c.ngrab, c.steps))
    })?;

    let sch = stepper.core.cfg.schedule;
    let (filter, filter_every) = (stepper.core.cfg.filter, stepper.core.cfg.filter_every);
    let step_time = stepper.core.cfg.fixes.step_time;
    let started = std::time::Instant::now();
    let mut health_s = 0.0;
    let steps0 = c.steps;
    let mut warned = false;
    loop {
        let now = clock.now();
        if now >= sch.tmax || opts.max_steps.is_some_and(|m| c.steps - steps0 >= m) {
            break;
        }
        stepper.core.facts.visc_dt = 0.0;
        // Decided from the time at the start of the step (docs/solver/overview.md §3).
        let ipoute = (now - sch.trec_ini) - sch.out * c.ngrab as f32 >= sch.out;
        let used = clock.dt;
        let t_before = clock.seconds();
        let next = match stepper.step(t_before, f64::from(used)) {
            Ok(n) => n as f32,
            Err(e) => return Err(at_step(e, &clock, dir)),
        };
        c.steps += 1;
        // SPHysics advances time by the NEW dt unless `step-time` is on.
        let by = if step_time {
            stepper.integrator().step_time(used, next)
        } else {
            next
        };
        clock.tick(next, by);
        if let Some(limits) = &opts.health {
            let t_after = clock.seconds();
            let checked = std::time::Instant::now();
            let verdict =
                health::check(&stepper.core, limits, clock.itime, next, t_before, t_after);
            health_s += checked.elapsed().as_secs_f64();
            if let Some(d) = verdict {
                if !limits.keep_going {
                    return Err(unstable(d, &mut stepper, &clock, &c, opts));
                }
                if !warned {
                    warned = true;
                    eprintln!(
                        "warning: at t = {} s, step {}: {}; likely cause: {} (going on: \
                         --keep-going)",
                        clock.now(),
                        clock.itime,
                        d.what,
                        d.cause
                    );
                }
            }
        }
        tell(&mut observers, |o| {
            o.stepped(&view(&stepper, &clock, c.ngrab, c.steps), f64::from(used))
        })?;
        let tnow = clock.now();
        if ipoute {
            c.ngrab += 1;
            let name = format!("PART_{:04}", c.ngrab);
            let p = frame_of(&mut stepper);
            let frame = Frame {
                name: &name,
                particles: &p,
            };
            tell(&mut observers, |o| {
                o.part(&view(&stepper, &clock, c.ngrab, c.steps), &frame)
            })?;
        }
        if filter != DensityFilter::None && filter_every > 0 && clock.itime % filter_every == 0 {
            stepper.core.density_filter();
        }
        if c.grab_e > sch.out || tnow == sch.trec_ini {
            tell(&mut observers, |o| {
                o.energy(&view(&stepper, &clock, c.ngrab, c.steps))
            })?;
            c.grab_e = 0.0;
        } else {
            c.grab_e += clock.dt;
        }
        c.tdetail += clock.dt;
        if sch.detail_start <= tnow && tnow <= sch.detail_end && c.tdetail >= sch.detail_every {
            c.tdetail = 0.0;
            c.ngrab_det += 1;
            let name = format!("DETPART_{:04}", c.ngrab_det);
            let p = frame_of(&mut stepper);
            let frame = Frame {
                name: &name,
                particles: &p,
            };
            tell(&mut observers, |o| {
                o.detail(&view(&stepper, &clock, c.ngrab, c.steps), &frame)
            })?;
        }
        // The checkpoint of an output step, at the end of its iteration: a resume starts the
        // next iteration exactly as this run does.
        if ipoute && !opts.no_output {
            resume::write(dir, &stepper, &clock, &c, &observers)?;
        }
    }
    let finished = opts.max_steps.is_none_or(|m| c.steps - steps0 < m);
    let end = finished.then(|| frame_of(&mut stepper));
    let frame = end.as_ref().map(|p| Frame {
        name: "EPART",
        particles: p,
    });
    tell(&mut observers, |o| {
        o.finished(&view(&stepper, &clock, c.ngrab, c.steps), frame.as_ref())
    })?;
    let f = stepper.core.facts;
    Ok(RunSummary {
        np,
        steps: c.steps - steps0,
        time: clock.seconds(),
        lost: stepper.core.domain.lost,
        wall_s: started.elapsed().as_secs_f64(),
        mean_neighbours: f.interactions as f64 / (f.evaluations.max(1) as f64 * np as f64),
        interactions: f.interactions,
        evaluations: f.evaluations,
        list_builds: f.list_builds,
        health_s,
    })
}
