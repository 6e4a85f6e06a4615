//! The time integrators (docs/solver/integrators.md §2–§5), one type each behind one trait.
//! Each owns the history it needs between stages and steps (saved states, previous rates,
//! its own time-step estimates); the step's stages — force evaluations, the time-step
//! estimate, the EoS, the DBC cadence — are [`Core`]'s, and the hooks run where SPHysics
//! calls its moving objects ([`Update`]). Chosen once per run by
//! [`crate::solver::stepper::integrator`], called once per step. SPHysics: `i_algorithm`.

mod beeman;
mod conservative;
mod predictor_corrector;
mod symplectic;
mod verlet;

pub use beeman::Beeman;
pub use conservative::{Conservative, Scheme};
pub use predictor_corrector::PredictorCorrector;
pub use symplectic::Symplectic;
pub use verlet::Verlet;

use super::checkpoint::{Reader, Writer};
use super::hooks::{Hooks, Update};
use super::step::Core;
use crate::error::Result;
use nalgebra::SVector;

/// One time integrator.
pub trait Integrator<const D: usize>: Send {
    /// A name for logs.
    fn name(&self) -> &'static str;

    /// One step of length `dt`; returns the time step of the next step.
    fn step(&mut self, core: &mut Core<D>, hooks: &mut Hooks<D>, dt: f64) -> Result<f64>;

    /// Writes the history into a checkpoint.
    fn save(&self, w: &mut Writer);

    /// Reads what [`Integrator::save`] wrote, for `n` particles.
    fn load(&mut self, r: &mut Reader, n: usize) -> Result<()>;

    /// With the `step-time` fix: how far a step advances the time, given the dt it was
    /// integrated with (`used`) and the next step's (`next`). SPHysics (and the default)
    /// advance by `next` (docs/solver/integrators.md §8).
    fn step_time(&self, _used: f32, next: f32) -> f32 {
        next
    }
}

/// The state at the start of a step, saved for the corrector (`x_o`, `v_o`, `rho_o`, `TE_o`
/// in SPHysics).
#[derive(Debug, Clone)]
pub struct Saved<const D: usize> {
    /// Positions.
    pub x: Vec<SVector<f64, D>>,
    /// Velocities.
    pub v: Vec<SVector<f64, D>>,
    /// Densities.
    pub rho: Vec<f64>,
    /// Thermal energies.
    pub te: Vec<f64>,
}

impl<const D: usize> Saved<D> {
    /// The history of a run starting from `core`'s state.
    pub fn of(core: &Core<D>) -> Self {
        Self {
            x: core.s.x.clone(),
            v: core.s.v.clone(),
            rho: core.s.rho.clone(),
            te: core.s.te.clone(),
        }
    }

    /// Saves x, v, ρ and TE of the particles whose density evolves.
    pub fn save(&mut self, core: &Core<D>) {
        let s = &core.s;
        for a in core.nstart()..s.len() {
            self.x[a] = s.x[a];
            self.v[a] = s.v[a];
            self.rho[a] = s.rho[a];
            self.te[a] = s.te[a];
        }
    }
}

/// What an integrator's history does when a particle is parked: its saved velocities are
/// zeroed with its velocity (docs/solver/boundaries.md §5).
pub trait History {
    /// Forgets the velocities of parked particle `a`.
    fn forget(&mut self, a: usize);
}

impl<const D: usize> Saved<D> {
    /// Writes the saved state into a checkpoint.
    pub fn write(&self, w: &mut Writer) {
        w.vecs(&self.x);
        w.vecs(&self.v);
        w.f64s(&self.rho);
        w.f64s(&self.te);
    }

    /// Reads what [`Saved::write`] wrote, for `n` particles.
    pub fn read(&mut self, r: &mut Reader, n: usize) -> Result<()> {
        self.x = r.vecs("saved x", Some(n))?;
        self.v = r.vecs("saved v", Some(n))?;
        self.rho = r.f64s("saved rho", Some(n))?;
        self.te = r.f64s("saved te", Some(n))?;
        Ok(())
    }
}

impl<const D: usize> History for Saved<D> {
    fn forget(&mut self, a: usize) {
        self.v[a] = SVector::zeros();
    }
}

/// A force evaluation with its stage hooks (before it, then after its pair pass), and the
/// history of the particles parked since the last one cleared.
pub fn evaluate<const D: usize>(
    core: &mut Core<D>,
    hooks: &mut Hooks<D>,
    history: &mut impl History,
) -> Result<()> {
    // Particles parked since the last evaluation (by a hook after the previous step) first.
    for a in core.take_parked() {
        history.forget(a);
    }
    hooks.before_forces(core)?;
    core.forces()?;
    hooks.after_forces(core);
    for a in core.take_parked() {
        history.forget(a);
    }
    Ok(())
}

/// The predictor's half step of the predictor–corrector and symplectic schemes
/// (docs/solver/integrators.md §2, §4): ρ, TE, then the boundary densities on DBC steps,
/// then x and v advanced by dt/2 from the saved state; the hooks after the predictor. Returns
/// whether this is a DBC step.
pub fn predictor<const D: usize>(
    core: &mut Core<D>,
    hooks: &mut Hooks<D>,
    saved: &Saved<D>,
    dt: f64,
) -> Result<bool> {
    let dt2 = 0.5 * dt;
    let (nb, n) = (core.s.nb, core.s.len());
    let rho0 = core.cfg.rho0;
    for a in nb..n {
        core.s.rho[a] = saved.rho[a] + dt2 * core.s.rdot[a];
        core.s.te[a] = saved.te[a] + dt2 * core.s.tedot[a];
    }
    core.eos_all(nb..n);
    let idbc = core.dbc_tick();
    if idbc {
        for a in 0..nb {
            core.s.rho[a] = (saved.rho[a] + dt2 * core.s.rdot[a]).max(rho0);
            core.s.te[a] = saved.te[a] + dt2 * core.s.tedot[a];
        }
        core.eos_all(0..nb);
    }
    for a in nb..n {
        let xd = core.xdot(a);
        let ud = core.udot(a);
        core.s.x[a] = saved.x[a] + dt2 * xd;
        core.s.v[a] = saved.v[a] + dt2 * ud;
    }
    hooks.after_update(core, Update::Predictor, dt)?;
    Ok(idbc)
}
