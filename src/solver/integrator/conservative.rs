//! The steppers of the conservative (Vila) Riemann solver (docs/solver/riemann.md §3): the
//! predictor–corrector and symplectic patterns over the conserved variables of each fluid
//! particle — its volume ω, its mass ωρ and its momentum ωρv — with the density ρ = ωρ/ω and
//! the velocity v = ωρv/ωρ derived after each update. SPHysics:
//! `step_predictor_corrector_Conservative_2D`, `step_symplectic_Conservative_2D`, and
//! `correct_Conservative_2D` (the momentum rate ω·(flux sum) + ωρg).

use super::{evaluate, History, Integrator, Saved};
use crate::error::Result;
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::hooks::{Hooks, Update};
use crate::solver::step::Core;

/// Which pattern the conservative stepper follows. SPHysics: `i_algorithm` 1 or 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// Rates at n, a half step, rates at n + ½, y^{n+1} = 2 y^{n+½} − y^n.
    PredictorCorrector,
    /// Rates at n, a half step, rates at n + ½, y^{n+1} = y^n + dt·rate(n + ½),
    /// x^{n+1} = x^n + dt/2 (v^n + v^{n+1}).
    Symplectic,
}

/// The state at the start of a step: the positions, velocities and thermal energies of
/// [`Saved`], with the mass ωρ and the volume ω (the momentum is their ωρ·v).
#[derive(Debug, Clone)]
struct Held<const D: usize> {
    base: Saved<D>,
    m: Vec<f64>,
    w: Vec<f64>,
}

impl<const D: usize> Held<D> {
    fn of(core: &Core<D>) -> Self {
        Self {
            base: Saved::of(core),
            m: core.s.m.clone(),
            w: core.s.vol.clone(),
        }
    }

    /// Saves the fluid's state (the conservative solver runs with repulsive walls only, whose
    /// particles have no density to save: [`Saved::save`] covers the fluid).
    fn save(&mut self, core: &Core<D>) {
        self.base.save(core);
        for a in core.fluid() {
            self.m[a] = core.s.m[a];
            self.w[a] = core.s.vol[a];
        }
    }
}

impl<const D: usize> History for Held<D> {
    fn forget(&mut self, a: usize) {
        self.base.forget(a);
    }
}

/// Sets the fluid's conserved variables to y^n + f·rate from the current rates, and the
/// derived ρ, v, p and c; the positions are the caller's.
fn advance<const D: usize>(core: &mut Core<D>, o: &Held<D>, f: f64) {
    let gas = core.cfg.eos == crate::io::options::Eos::IdealGas;
    for a in core.fluid() {
        // d(ωρv)/dt = ωρ (pair acceleration + g), from the mass the rates were taken at.
        let rate = core.s.m[a] * core.udot(a);
        let s = &mut core.s;
        let m = o.m[a] + f * s.rdot[a];
        let w = o.w[a] + f * s.wdot[a];
        s.v[a] = (o.m[a] * o.base.v[a] + f * rate) / m;
        s.m[a] = m;
        s.vol[a] = w;
        s.rho[a] = m / w;
        s.te[a] = if gas {
            o.base.te[a] + f * s.tedot[a]
        } else {
            // Barotropic: no energy equation; the thermal energy is the (zero) total energy
            // less the kinetic, as the conservative build's ENERGY file reports it.
            -0.5 * s.v[a].norm_squared()
        };
    }
    let r = core.fluid();
    core.eos.apply(&mut core.s, r);
}

/// The conservative stepper of [`Scheme`].
pub struct Conservative<const D: usize> {
    scheme: Scheme,
    held: Held<D>,
    /// The predictor's time-step estimate. SPHysics: `ddt_p`.
    ddt_p: f64,
    /// The corrector's time-step estimate. SPHysics: `ddt_c`.
    ddt_c: f64,
}

impl<const D: usize> Conservative<D> {
    /// The stepper on `core`'s initial state.
    pub fn new(core: &Core<D>, scheme: Scheme) -> Self {
        let dt = f64::from(core.cfg.dt);
        Self {
            scheme,
            held: Held::of(core),
            ddt_p: dt,
            ddt_c: dt,
        }
    }
}

impl<const D: usize> Integrator<D> for Conservative<D> {
    fn name(&self) -> &'static str {
        match self.scheme {
            Scheme::PredictorCorrector => "conservative predictor-corrector",
            Scheme::Symplectic => "conservative symplectic",
        }
    }

    fn step(&mut self, core: &mut Core<D>, hooks: &mut Hooks<D>, dt: f64) -> Result<f64> {
        let dt2 = 0.5 * dt;
        let ivar = core.cfg.variable_dt;
        let mut next_dt = dt;
        evaluate(core, hooks, &mut self.held)?;
        if ivar {
            self.ddt_p = core.vts();
        }
        self.held.save(core);
        for a in core.fluid() {
            core.s.x[a] = self.held.base.x[a] + dt2 * core.xdot(a);
        }
        advance(core, &self.held, dt2);
        hooks.after_update(core, Update::Predictor, dt)?;
        evaluate(core, hooks, &mut self.held)?;
        let o = &self.held;
        match self.scheme {
            Scheme::PredictorCorrector => {
                if ivar {
                    self.ddt_c = core.vts();
                    next_dt = self.ddt_p.min(self.ddt_c);
                }
                for a in core.fluid() {
                    let x_half = o.base.x[a] + dt2 * core.xdot(a);
                    core.s.x[a] = 2.0 * x_half - o.base.x[a];
                }
                // y^{n+1} = 2 (y^n + dt/2 rate) − y^n = y^n + dt·rate.
                advance(core, o, dt);
                hooks.after_update(core, Update::Corrector, f64::from(next_dt as f32))?;
            }
            Scheme::Symplectic => {
                advance(core, o, dt);
                for a in core.fluid() {
                    core.s.x[a] = o.base.x[a] + dt2 * (o.base.v[a] + core.s.v[a]);
                }
                hooks.after_update(core, Update::Corrector, dt)?;
                if ivar {
                    self.ddt_c = core.vts();
                    next_dt = self.ddt_p.min(self.ddt_c);
                }
            }
        }
        Ok(next_dt)
    }

    fn save(&self, w: &mut Writer) {
        let h = &self.held;
        h.base.write(w);
        w.f64s(&h.m);
        w.f64s(&h.w);
        w.f64(self.ddt_p);
        w.f64(self.ddt_c);
    }

    fn load(&mut self, r: &mut Reader, n: usize) -> Result<()> {
        let h = &mut self.held;
        h.base.read(r, n)?;
        h.m = r.f64s("held mass", Some(n))?;
        h.w = r.f64s("held volume", Some(n))?;
        self.ddt_p = r.f64("ddt_p")?;
        self.ddt_c = r.f64("ddt_c")?;
        Ok(())
    }

    fn step_time(&self, used: f32, _next: f32) -> f32 {
        used
    }
}
