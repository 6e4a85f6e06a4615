//! Predictor–corrector (docs/solver/integrators.md §2). SPHysics: `i_algorithm` = 1.

use super::{evaluate, predictor, Integrator, Saved};
use crate::error::Result;
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::hooks::{Hooks, Update};
use crate::solver::step::Core;

/// The predictor–corrector scheme: rates at n, a half step, rates at n + ½, then
/// y^{n+1} = y^n + dt · rate(n + ½) by extrapolation.
pub struct PredictorCorrector<const D: usize> {
    saved: Saved<D>,
    /// The predictor's time-step estimate. SPHysics: `ddt_p`.
    ddt_p: f64,
    /// The corrector's time-step estimate. SPHysics: `ddt_c`.
    ddt_c: f64,
}

impl<const D: usize> PredictorCorrector<D> {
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

impl<const D: usize> Integrator<D> for PredictorCorrector<D> {
    fn name(&self) -> &'static str {
        "predictor-corrector"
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
        if ivar {
            self.ddt_c = core.vts();
            next_dt = self.ddt_p.min(self.ddt_c);
        }
        let o = &self.saved;
        let s = &mut core.s;
        for a in nb..n {
            s.rho[a] = o.rho[a] + dt2 * s.rdot[a];
            s.te[a] = o.te[a] + dt2 * s.tedot[a];
        }
        if idbc {
            for a in 0..nb {
                s.rho[a] = (o.rho[a] + dt2 * s.rdot[a]).max(rho0);
                s.te[a] = o.te[a] + dt2 * s.tedot[a];
            }
        }
        for a in nb..n {
            let xd = core.xdot(a);
            let ud = core.udot(a);
            core.s.x[a] = o.x[a] + dt2 * xd;
            core.s.v[a] = o.v[a] + dt2 * ud;
        }
        let s = &mut core.s;
        for a in nb..n {
            s.rho[a] = 2.0 * s.rho[a] - o.rho[a];
            s.te[a] = 2.0 * s.te[a] - o.te[a];
        }
        core.eos_all(nb..n);
        if idbc {
            let s = &mut core.s;
            for a in 0..nb {
                s.rho[a] = (2.0 * s.rho[a] - o.rho[a]).max(rho0);
                s.te[a] = 2.0 * s.te[a] - o.te[a];
            }
            core.eos_all(0..nb);
        }
        let s = &mut core.s;
        for a in nb..n {
            s.x[a] = 2.0 * s.x[a] - o.x[a];
            s.v[a] = 2.0 * s.v[a] - o.v[a];
        }
        // SPHysics moves its objects with the dt just computed for the next step.
        hooks.after_update(core, Update::Corrector, f64::from(next_dt as f32))?;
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
