//! Stage hooks: the places in a time step where a scene's extra parts attach
//! (docs/ARCHITECTURE.md §4). A step is made of force evaluations and updates
//! (docs/solver/integrators.md); a hook runs
//!
//! * [`Hook::before_forces`]: at the start of each force evaluation, before the limits check
//!   and the neighbour lists;
//! * [`Hook::after_forces`]: after each force evaluation's pair pass, on the fresh rates —
//!   body forces such as the roughness drag ([`crate::rough::drag`]), the per-body force
//!   sums of floating bodies;
//! * [`Hook::after_update`]: after an update of the positions, at the points [`Update`]
//!   names — prescribed motion of gates, paddles and wedges at SPHysics' `movingObjects`
//!   calls, particle shifting ([`crate::solver::shifting`]) after the whole step.
//!
//! A case that uses no hook has an empty list: the step runs exactly the code it would run
//! without hooks. Hooks are called once per stage, never per particle pair.

use super::checkpoint::{Reader, Writer};
use super::shifting::{self, Shifting};
use super::step::Core;
use crate::error::Result;
use nalgebra::Vector3;

/// Where in a step an update hook runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Update {
    /// After the predictor's half step of the predictor–corrector and symplectic schemes,
    /// before the second force evaluation. SPHysics: `movingObjects(0)`.
    Predictor,
    /// After the integrator's final update of the step. SPHysics: `movingObjects(1)`.
    Corrector,
    /// After the whole step, its next time step decided.
    Step,
}

/// A part of a scene that acts on the particles at named stages of each step.
pub trait Hook<const D: usize>: Send {
    /// A name for logs.
    fn name(&self) -> &'static str;

    /// At the start of each force evaluation.
    fn before_forces(&mut self, _core: &mut Core<D>) -> Result<()> {
        Ok(())
    }

    /// After each force evaluation's pair pass (the rates are fresh in the state).
    fn after_forces(&mut self, _core: &mut Core<D>) {}

    /// After an update of the positions; `dt` is the step's time step as SPHysics' moving
    /// objects read it at that point (the new one at the predictor–corrector's end), and
    /// [`Core::time`] the time at the start of the step.
    fn after_update(&mut self, _core: &mut Core<D>, _at: Update, _dt: f64) -> Result<()> {
        Ok(())
    }

    /// The linear momentum the hook's objects carry outside the particle state, in three
    /// components (2D: x, 0, z): the floating bodies' Σ M U. None by default.
    fn momentum(&self) -> Option<Vector3<f64>> {
        None
    }

    /// Writes the state the hook keeps between steps into a checkpoint (none by default).
    fn save(&self, _w: &mut Writer) {}

    /// Reads what [`Hook::save`] wrote.
    fn load(&mut self, _r: &mut Reader) -> Result<()> {
        Ok(())
    }
}

/// The hooks of a run, in the order they are called.
#[derive(Default)]
pub struct Hooks<const D: usize> {
    list: Vec<Box<dyn Hook<D>>>,
}

impl<const D: usize> Hooks<D> {
    /// No hooks.
    pub fn new() -> Self {
        Self { list: Vec::new() }
    }

    /// Adds a hook after the others.
    pub fn push(&mut self, h: Box<dyn Hook<D>>) {
        self.list.push(h);
    }

    /// The hooks' names, in order.
    pub fn names(&self) -> Vec<&'static str> {
        self.list.iter().map(|h| h.name()).collect()
    }

    /// Calls every hook's [`Hook::before_forces`].
    pub fn before_forces(&mut self, core: &mut Core<D>) -> Result<()> {
        for h in &mut self.list {
            h.before_forces(core)?;
        }
        Ok(())
    }

    /// The sum of the hooks' [`Hook::momentum`].
    pub fn momentum(&self) -> Vector3<f64> {
        self.list.iter().filter_map(|h| h.momentum()).sum()
    }

    /// Calls every hook's [`Hook::after_forces`].
    pub fn after_forces(&mut self, core: &mut Core<D>) {
        for h in &mut self.list {
            h.after_forces(core);
        }
    }

    /// Writes every hook's state, in order (nothing for hooks without state, so a case
    /// without stateful hooks writes the checkpoint it wrote before hooks had state).
    pub fn save(&self, w: &mut Writer) {
        for h in &self.list {
            h.save(w);
        }
    }

    /// Reads what [`Hooks::save`] wrote, over the same hooks (the run's configuration makes
    /// the same list).
    pub fn load(&mut self, r: &mut Reader) -> Result<()> {
        for h in &mut self.list {
            h.load(r)?;
        }
        Ok(())
    }

    /// Calls every hook's [`Hook::after_update`].
    pub fn after_update(&mut self, core: &mut Core<D>, at: Update, dt: f64) -> Result<()> {
        for h in &mut self.list {
            h.after_update(core, at, dt)?;
        }
        Ok(())
    }
}

impl<const D: usize> Hook<D> for Shifting {
    fn name(&self) -> &'static str {
        "particle shifting"
    }

    /// After the whole step: limits, lists, the shifts of a step of length `dt`, then p and c
    /// of the fluid from the shifted densities.
    fn after_update(&mut self, core: &mut Core<D>, at: Update, dt: f64) -> Result<()> {
        if at != Update::Step {
            return Ok(());
        }
        core.check_limits()?;
        core.refresh_lists();
        let z = core
            .phys
            .shifts(&core.s, core.neighbours(), &core.domain.periodic, self, dt);
        shifting::apply(&mut core.s, &z);
        let r = core.fluid();
        core.eos.apply(&mut core.s, r);
        Ok(())
    }
}
