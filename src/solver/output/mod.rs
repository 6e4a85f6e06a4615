//! Outputs as observers of the run (docs/ARCHITECTURE.md §5): the main loop
//! ([`crate::solver::run`]) decides when SPHysics writes what (docs/formats.md §4) and tells
//! every [`Observer`] — the legacy files ([`legacy::LegacyFiles`]), ParaView files
//! ([`vtu::VtuFiles`]), the rough flume's force balance ([`crate::rough::balance`]) and a
//! person watching ([`Reporter`]). Observers read the run; they never change it, so a run
//! gives the same numbers with any set of observers.

pub mod legacy;
pub mod vtu;

use super::checkpoint::{Reader, Writer};
use super::clock::Clock;
use super::config::RunConfig;
use super::step::Core;
use crate::error::Result;
use crate::io::part::Particles;

/// What an observer sees of the run.
pub struct RunView<'a, const D: usize> {
    /// The particles, the configuration and the step's running figures.
    pub core: &'a Core<D>,
    /// Time, dt and step count.
    pub clock: &'a Clock,
    /// PART frames written so far, from the run's origin. SPHysics: `ngrab`.
    pub ngrab: i64,
    /// Steps taken by this run (a restart counts from 0).
    pub steps: u64,
}

/// A particle frame being written: its file name and the particles (the boundary densities
/// of summation walls synced to the positions).
pub struct Frame<'a> {
    /// `PART_nnnn`, `DETPART_nnnn` or `EPART`.
    pub name: &'a str,
    /// The particles in SPHysics order.
    pub particles: &'a Particles,
}

/// An observer of a run. Every method has a no-op default.
pub trait Observer<const D: usize> {
    /// Before the first step (after the initial state is set up).
    fn started(&mut self, _run: &RunView<D>) -> Result<()> {
        Ok(())
    }
    /// After each step (`dt` is the time step the step was integrated with).
    fn stepped(&mut self, _run: &RunView<D>, _dt: f64) -> Result<()> {
        Ok(())
    }
    /// A PART frame, after the step that crossed its output time.
    fn part(&mut self, _run: &RunView<D>, _frame: &Frame) -> Result<()> {
        Ok(())
    }
    /// An ENERGY row is due.
    fn energy(&mut self, _run: &RunView<D>) -> Result<()> {
        Ok(())
    }
    /// A DETPART frame.
    fn detail(&mut self, _run: &RunView<D>, _frame: &Frame) -> Result<()> {
        Ok(())
    }
    /// The end of the run: `frame` is EPART when the run reached tmax, `None` when it stopped
    /// at a step limit.
    fn finished(&mut self, _run: &RunView<D>, _frame: Option<&Frame>) -> Result<()> {
        Ok(())
    }
    /// The name of the observer's state in a checkpoint (`None`: it keeps none).
    fn state_name(&self) -> Option<&'static str> {
        None
    }
    /// Writes the observer's state (its files' lengths, running sums) into a checkpoint.
    fn save(&self, _w: &mut Writer) -> Result<()> {
        Ok(())
    }
    /// Reads what `save` wrote and puts its files back to their lengths then.
    fn load(&mut self, _r: &mut Reader) -> Result<()> {
        Ok(())
    }
}

/// What a person watching a run is told, whatever its dimension.
#[derive(Debug, Clone, Copy)]
pub struct Progress<'a> {
    /// What happened.
    pub event: Event<'a>,
    /// The run's configuration.
    pub cfg: &'a RunConfig,
    /// Simulated time (REAL(4), as written to DT).
    pub time: f32,
    /// The end time.
    pub tmax: f32,
    /// Steps from the run's origin. SPHysics: `itime`.
    pub itime: u64,
    /// Steps taken by this run.
    pub steps: u64,
    /// The next step's time step.
    pub dt: f32,
    /// Particles parked so far.
    pub lost: usize,
    /// Particles.
    pub np: usize,
}

/// The events of [`Progress`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Event<'a> {
    /// The run is set up and about to take its first step.
    Started,
    /// A step ended.
    Stepped,
    /// A frame file was written (`PART_nnnn`, `DETPART_nnnn`, `EPART`).
    Wrote(&'a str),
    /// The run ended.
    Finished,
}

/// Someone watching a run: a progress bar, a log, the legacy solver's lines.
pub trait Reporter {
    /// One event.
    fn report(&mut self, p: &Progress);
}

/// A reporter that says nothing.
#[derive(Debug, Default, Clone, Copy)]
pub struct Silent;

impl Reporter for Silent {
    fn report(&mut self, _p: &Progress) {}
}

/// A [`Reporter`] as an [`Observer`].
pub struct Reported<'r>(pub &'r mut dyn Reporter);

impl Reported<'_> {
    fn tell<const D: usize>(&mut self, run: &RunView<D>, event: Event) {
        let core = run.core;
        self.0.report(&Progress {
            event,
            cfg: &core.cfg,
            time: run.clock.now(),
            tmax: core.cfg.schedule.tmax,
            itime: run.clock.itime,
            steps: run.steps,
            dt: run.clock.dt,
            lost: core.domain.lost,
            np: core.s.len(),
        });
    }
}

impl<const D: usize> Observer<D> for Reported<'_> {
    fn started(&mut self, run: &RunView<D>) -> Result<()> {
        self.tell(run, Event::Started);
        Ok(())
    }
    fn stepped(&mut self, run: &RunView<D>, _dt: f64) -> Result<()> {
        self.tell(run, Event::Stepped);
        Ok(())
    }
    fn part(&mut self, run: &RunView<D>, frame: &Frame) -> Result<()> {
        self.tell(run, Event::Wrote(frame.name));
        Ok(())
    }
    fn detail(&mut self, run: &RunView<D>, frame: &Frame) -> Result<()> {
        self.tell(run, Event::Wrote(frame.name));
        Ok(())
    }
    fn finished(&mut self, run: &RunView<D>, frame: Option<&Frame>) -> Result<()> {
        if let Some(f) = frame {
            self.tell(run, Event::Wrote(f.name));
        }
        self.tell(run, Event::Finished);
        Ok(())
    }
}
