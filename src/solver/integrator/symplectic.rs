//! Symplectic (docs/solver/integrators.md §4). SPHysics: `i_algorithm` = 3.

use super::{evaluate, predictor, Integrator, Saved};
use crate::error::Result;
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::hooks::{Hooks, Update};
use crate::solver::step::Core;

/// The symplectic scheme: a half step, rates at n + ½, the density by its exact exponential
/// form ρ^{n+1} = ρ^n (2 − ε dt)/(2 + ε dt), v^{n+1} = v^n + dt · a(n + ½) and
/// x^{n+1} = x^n + dt/2 (v^n + v^{n+1}) (no XSPH in the final position).
pub struct Symplectic<const D: usize> {
    saved: Saved<D>,
    /// The predictor's time-step estimate. SPHysics: `ddt_p`.
    ddt_p: f64,
    /// The corrector's time-step estimate. SPHysics: `ddt_c`.
    ddt_c: f64,
}

impl<const D: usize> Symplectic<D> {
    /// The scheme on `core`'s initial state.
    pub fn new(core: &Core<D>) -> Self {
        let dt = f64::from(core.cfg.dt);
        Self {
            saved: Saved::of(core),
            ddt_p: dt,
            ddt_c: dt,
        }
    }
}

impl<const D: usize> Integrator<D> for Symplectic<D> {
    fn name(&self) -> &'static str {
        "symplectic"
    }

    fn step(&mut self, core: &mut Core<D>, hooks: &mut Hooks<D>, dt: f64) -> Result<f64> {
        let dt2 = 0.5 * dt;
        let ivar = core.cfg.variable_dt;
        let rho0 = core.cfg.rho0;
        let (nb, n) = (core.s.nb, core.s.len());
        let mut next_dt = dt;
        evaluate(core, hooks, &mut self.saved)?;
        if ivar {
            self.ddt_p = core.vts();
        }
        self.saved.save(core);
        let idbc = predictor(core, hooks, &self.saved, dt)?;
        evaluate(core, hooks, &mut self.saved)?;
        let o = &self.saved;
        let s = &mut core.s;
        for a in nb..n {
            let eps = -s.rdot[a] / s.rho[a];
            s.rho[a] = o.rho[a] * (2.0 - eps * dt) / (2.0 + eps * dt);
            s.te[a] += dt2 * s.tedot[a];
        }
        core.eos_all(nb..n);
        if idbc {
            let s = &mut core.s;
            for a in 0..nb {
                let eps = -s.rdot[a] / s.rho[a];
                s.rho[a] = (o.rho[a] * (2.0 - eps * dt) / (2.0 + eps * dt)).max(rho0);
                s.te[a] += dt2 * s.tedot[a];
            }
            core.eos_all(0..nb);
        }
        for a in nb..n {
            let ud = core.udot(a);
            let v_new = o.v[a] + dt * ud;
            core.s.x[a] = o.x[a] + dt2 * (o.v[a] + v_new);
            core.s.v[a] = v_new;
        }
        hooks.after_update(core, Update::Corrector, dt)?;
        if ivar {
            self.ddt_c = core.vts();
            next_dt = self.ddt_p.min(self.ddt_c);
        }
        Ok(next_dt)
    }

    fn save(&self, w: &mut Writer) {
        self.saved.write(w);
        w.f64(self.ddt_p);
        w.f64(self.ddt_c);
    }

    fn load(&mut self, r: &mut Reader, n: usize) -> Result<()> {
        self.saved.read(r, n)?;
        self.ddt_p = r.f64("ddt_p")?;
        self.ddt_c = r.f64("ddt_c")?;
        Ok(())
    }

    fn step_time(&self, used: f32, _next: f32) -> f32 {
        used
    }
}
