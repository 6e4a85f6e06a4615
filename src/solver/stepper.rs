//! One run's time step put together (docs/ARCHITECTURE.md §3): the integrator the
//! configuration names, the stage hooks it asks for, over the run's [`Core`].

use super::checkpoint::{Reader, Writer};
use super::hooks::{Hooks, Update};
use super::integrator::{
    Beeman, Conservative, Integrator, PredictorCorrector, Scheme, Symplectic, Verlet,
};
use super::step::Core;
use crate::error::Result;
use crate::io::options::{Algorithm, RiemannSolver};

/// The time integrator of a run, on `core`'s initial state.
pub fn integrator<const D: usize>(core: &Core<D>) -> Box<dyn Integrator<D>> {
    if core.cfg.riemann == RiemannSolver::Conservative {
        // The configuration admits the predictor-corrector and symplectic schemes only.
        let scheme = if core.cfg.algorithm == Algorithm::PredictorCorrector {
            Scheme::PredictorCorrector
        } else {
            Scheme::Symplectic
        };
        return Box::new(Conservative::new(core, scheme));
    }
    match core.cfg.algorithm {
        Algorithm::PredictorCorrector => Box::new(PredictorCorrector::new(core)),
        Algorithm::Verlet => Box::new(Verlet::new(core)),
        Algorithm::Symplectic => Box::new(Symplectic::new(core)),
        Algorithm::Beeman => Box::new(Beeman::new(core)),
    }
}

/// The stage hooks a run's configuration asks for, in calling order: the moving objects at
/// the end of each step in SPHysics' order (gate, paddle, wedge), the roughness drag after
/// each force evaluation, particle shifting after each step.
pub fn hooks<const D: usize>(core: &mut Core<D>) -> Hooks<D> {
    let mut hooks = Hooks::new();
    if let Some(f) = core.cfg.objects.floating.clone() {
        hooks.push(Box::new(super::objects::Floating::new(&f, core)));
    }
    let cfg = &core.cfg;
    let objects = &cfg.objects;
    if let Some(g) = &objects.gate {
        hooks.push(Box::new(super::objects::Gate::new(g, core)));
    }
    if let Some(p) = &objects.paddle {
        hooks.push(Box::new(super::objects::Paddle::new(p, core)));
    }
    if let Some(w) = &objects.wedge {
        hooks.push(Box::new(super::objects::Wedge::new(w, core)));
    }
    if let Some(r) = &cfg.rough {
        if let Some(drag) = r.drag {
            hooks.push(Box::new(crate::rough::drag::Drag::new(drag, r.block.width)));
        }
    }
    if let Some(sh) = cfg.shifting {
        hooks.push(Box::new(sh));
    }
    hooks
}

/// One run's time step: the integrator's stages over the [`Core`], with the hooks between
/// them.
pub struct Stepper<const D: usize> {
    /// What the stages work on.
    pub core: Core<D>,
    integrator: Box<dyn Integrator<D>>,
    hooks: Hooks<D>,
}

impl<const D: usize> Stepper<D> {
    /// The step of the run on `core`: its integrator and hooks.
    pub fn new(mut core: Core<D>) -> Self {
        // The hooks first: floating bodies set their particles' initial velocities, which the
        // integrator's saved state starts from.
        let hooks = hooks(&mut core);
        Self {
            integrator: integrator(&core),
            hooks,
            core,
        }
    }

    /// The integrator.
    pub fn integrator(&self) -> &dyn Integrator<D> {
        self.integrator.as_ref()
    }

    /// The linear momentum carried by the hooks' objects (floating bodies), three components.
    pub fn objects_momentum(&self) -> nalgebra::Vector3<f64> {
        self.hooks.momentum()
    }

    /// The hooks' names, in calling order.
    pub fn hook_names(&self) -> Vec<&'static str> {
        self.hooks.names()
    }

    /// Writes the core, the integrator's history and the hooks' state into a checkpoint.
    pub fn save(&self, w: &mut Writer) {
        self.core.save(w);
        w.str(self.integrator.name());
        self.integrator.save(w);
        self.hooks.save(w);
    }

    /// Reads what [`Stepper::save`] wrote, over a stepper set up for the same case.
    pub fn load(&mut self, r: &mut Reader) -> Result<()> {
        self.core.load(r)?;
        let name = r.str("integrator")?;
        if name != self.integrator.name() {
            return Err(r.error("integrator", self.integrator.name(), name));
        }
        let n = self.core.s.len();
        self.integrator.load(r, n)?;
        self.hooks.load(r)
    }

    /// One step of length `dt` from the time `time`: the integrator, then the hooks after
    /// the step. Returns the time step of the next step.
    pub fn step(&mut self, time: f64, dt: f64) -> Result<f64> {
        self.core.time = time;
        let next = self.integrator.step(&mut self.core, &mut self.hooks, dt)?;
        self.hooks.after_update(&mut self.core, Update::Step, dt)?;
        Ok(next)
    }
}
