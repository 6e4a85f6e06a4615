//! Beeman (docs/solver/integrators.md §5). SPHysics: `i_algorithm` = 4, run only with the
//! `beeman` fix.

use super::{evaluate, Integrator, Saved};
use crate::error::Result;
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::hooks::{Hooks, Update};
use crate::solver::step::Core;
use nalgebra::SVector;

/// The Beeman predictor–corrector with the previous step's rates. The time step of a step is
/// min(dt_p, dt_c) of the previous one; both start at 0, as the original's lost locals do when
/// it is built with `-fno-automatic`, so the first step has dt = 0. The thermal energy
/// advances dt/2 per step from the same base twice, as in SPHysics.
pub struct Beeman<const D: usize> {
    saved: Saved<D>,
    /// Accelerations with gravity of the last two steps. SPHysics: `udoto`, `udotm1`.
    udot_o: Vec<SVector<f64, D>>,
    udot_m1: Vec<SVector<f64, D>>,
    /// Density rates of the last two steps. SPHysics: `rdoto`, `rdotm1`.
    rdot_o: Vec<f64>,
    rdot_m1: Vec<f64>,
    /// The predictor's and corrector's time-step estimates. SPHysics: `ddt_p`, `ddt_c`.
    ddt_p: f64,
    ddt_c: f64,
}

impl<const D: usize> Beeman<D> {
    /// The scheme on `core`'s initial state, the rate history zero.
    pub fn new(core: &Core<D>) -> Self {
        let n = core.s.len();
        Self {
            saved: Saved::of(core),
            udot_o: vec![SVector::zeros(); n],
            udot_m1: vec![SVector::zeros(); n],
            rdot_o: vec![0.0; n],
            rdot_m1: vec![0.0; n],
            ddt_p: 0.0,
            ddt_c: 0.0,
        }
    }
}

impl<const D: usize> Integrator<D> for Beeman<D> {
    fn name(&self) -> &'static str {
        "Beeman"
    }

    fn save(&self, w: &mut Writer) {
        self.saved.write(w);
        w.vecs(&self.udot_o);
        w.vecs(&self.udot_m1);
        w.f64s(&self.rdot_o);
        w.f64s(&self.rdot_m1);
        w.f64(self.ddt_p);
        w.f64(self.ddt_c);
    }

    fn load(&mut self, r: &mut Reader, n: usize) -> Result<()> {
        self.saved.read(r, n)?;
        self.udot_o = r.vecs("udot_o", Some(n))?;
        self.udot_m1 = r.vecs("udot_m1", Some(n))?;
        self.rdot_o = r.f64s("rdot_o", Some(n))?;
        self.rdot_m1 = r.f64s("rdot_m1", Some(n))?;
        self.ddt_p = r.f64("ddt_p")?;
        self.ddt_c = r.f64("ddt_c")?;
        Ok(())
    }

    fn step(&mut self, core: &mut Core<D>, hooks: &mut Hooks<D>, _dt: f64) -> Result<f64> {
        let dt = self.ddt_p.min(self.ddt_c);
        let dt2 = 0.5 * dt;
        let dt_sq = dt * dt;
        let ivar = core.cfg.variable_dt;
        let rho0 = core.cfg.rho0;
        let (nb, n) = (core.s.nb, core.s.len());
        for a in core.nstart()..n {
            self.udot_m1[a] = self.udot_o[a];
            self.rdot_m1[a] = self.rdot_o[a];
        }
        self.saved.save(core);
        evaluate(core, hooks, &mut self.saved)?;
        if ivar {
            self.ddt_p = core.vts();
        }
        let o = &self.saved;
        for a in nb..n {
            let xd = core.xdot(a);
            let ud = core.udot(a);
            let s = &mut core.s;
            s.x[a] =
                o.x[a] + xd * dt + (2.0 / 3.0) * ud * dt_sq - (1.0 / 6.0) * self.udot_m1[a] * dt_sq;
            s.v[a] = o.v[a] + 1.5 * ud * dt - 0.5 * self.udot_m1[a] * dt;
            self.udot_o[a] = ud;
            s.rho[a] = o.rho[a] + 1.5 * s.rdot[a] * dt - 0.5 * self.rdot_m1[a] * dt;
            self.rdot_o[a] = s.rdot[a];
            s.te[a] = o.te[a] + dt2 * s.tedot[a];
        }
        core.eos_all(nb..n);
        let idbc = core.dbc_tick();
        if idbc {
            let s = &mut core.s;
            for a in 0..nb {
                s.rho[a] = (o.rho[a] + 1.5 * s.rdot[a] * dt - 0.5 * self.rdot_m1[a] * dt).max(rho0);
                self.rdot_o[a] = s.rdot[a];
            }
            core.eos_all(0..nb);
        }
        evaluate(core, hooks, &mut self.saved)?;
        if ivar {
            self.ddt_c = core.vts();
        }
        let o = &self.saved;
        for a in nb..n {
            let xd = core.xdot(a);
            let ud = core.udot(a);
            let s = &mut core.s;
            s.x[a] = o.x[a] + dt * xd + ud * dt_sq / 6.0 + self.udot_o[a] * dt_sq / 3.0;
            s.v[a] = o.v[a] + (5.0 * ud + 8.0 * self.udot_o[a] - self.udot_m1[a]) * dt / 12.0;
            s.rho[a] =
                o.rho[a] + (5.0 * s.rdot[a] + 8.0 * self.rdot_o[a] - self.rdot_m1[a]) * dt / 12.0;
            s.te[a] = o.te[a] + dt2 * s.tedot[a];
        }
        core.eos_all(nb..n);
        if idbc {
            let s = &mut core.s;
            for a in 0..nb {
                s.rho[a] = (o.rho[a]
                    + (5.0 * s.rdot[a] + 8.0 * self.rdot_o[a] - self.rdot_m1[a]) * dt / 12.0)
                    .max(rho0);
            }
            core.eos_all(0..nb);
        }
        hooks.after_update(core, Update::Corrector, dt)?;
        Ok(dt)
    }
}
