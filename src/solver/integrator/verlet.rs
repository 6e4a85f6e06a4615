//! Verlet (docs/solver/integrators.md §3). SPHysics: `i_algorithm` = 2.

use super::{evaluate, History, Integrator};
use crate::error::Result;
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::hooks::{Hooks, Update};
use crate::solver::step::Core;
use nalgebra::SVector;

/// The Verlet scheme: one force evaluation per step, the leapfrog update from step n − 1,
/// and an Euler step every `ndt_VerletPerform` steps to keep the two sequences together.
pub struct Verlet<const D: usize> {
    /// Positions at step n. SPHysics: `xo`.
    x_o: Vec<SVector<f64, D>>,
    /// Velocities at steps n and n − 1. SPHysics: `uo`, `um1`.
    v_o: Vec<SVector<f64, D>>,
    v_m1: Vec<SVector<f64, D>>,
    /// Densities at steps n and n − 1. SPHysics: `rhoo`, `rhom1`.
    rho_o: Vec<f64>,
    rho_m1: Vec<f64>,
    /// Thermal energies at steps n and n − 1. SPHysics: `TEo`, `TEm1`.
    te_o: Vec<f64>,
    te_m1: Vec<f64>,
    /// Steps since the last Euler step. SPHysics: `nstep_verlet`.
    count: i64,
}

impl<const D: usize> Verlet<D> {
    /// The scheme on `core`'s initial state (both history levels start at it, so the first
    /// update is u¹ = u⁰ + 2 dt F⁰, as in SPHysics).
    pub fn new(core: &Core<D>) -> Self {
        let s = &core.s;
        Self {
            x_o: s.x.clone(),
            v_o: s.v.clone(),
            v_m1: s.v.clone(),
            rho_o: s.rho.clone(),
            rho_m1: s.rho.clone(),
            te_o: s.te.clone(),
            te_m1: s.te.clone(),
            count: 0,
        }
    }
}

impl<const D: usize> History for Verlet<D> {
    fn forget(&mut self, a: usize) {
        self.v_o[a] = SVector::zeros();
        self.v_m1[a] = SVector::zeros();
    }
}

impl<const D: usize> Integrator<D> for Verlet<D> {
    fn name(&self) -> &'static str {
        "Verlet"
    }

    fn save(&self, w: &mut Writer) {
        w.vecs(&self.x_o);
        w.vecs(&self.v_o);
        w.vecs(&self.v_m1);
        for a in [&self.rho_o, &self.rho_m1, &self.te_o, &self.te_m1] {
            w.f64s(a);
        }
        w.i64(self.count);
    }

    fn load(&mut self, r: &mut Reader, n: usize) -> Result<()> {
        self.x_o = r.vecs("x_o", Some(n))?;
        self.v_o = r.vecs("v_o", Some(n))?;
        self.v_m1 = r.vecs("v_m1", Some(n))?;
        self.rho_o = r.f64s("rho_o", Some(n))?;
        self.rho_m1 = r.f64s("rho_m1", Some(n))?;
        self.te_o = r.f64s("te_o", Some(n))?;
        self.te_m1 = r.f64s("te_m1", Some(n))?;
        self.count = r.i64("Verlet counter")?;
        Ok(())
    }

    fn step(&mut self, core: &mut Core<D>, hooks: &mut Hooks<D>, dt: f64) -> Result<f64> {
        evaluate(core, hooks, self)?;
        let dt = if core.cfg.variable_dt { core.vts() } else { dt };
        let (nb, n, ns) = (core.s.nb, core.s.len(), core.nstart());
        for a in ns..n {
            let s = &core.s;
            self.v_m1[a] = self.v_o[a];
            self.x_o[a] = s.x[a];
            self.v_o[a] = s.v[a];
            self.rho_m1[a] = self.rho_o[a];
            self.rho_o[a] = s.rho[a];
            self.te_m1[a] = self.te_o[a];
            self.te_o[a] = s.te[a];
        }
        self.count += 1;
        let euler = self.count % core.cfg.verlet_every == 0;
        if euler {
            self.count = 0;
        }
        for a in nb..n {
            let xd = core.xdot(a);
            let ud = core.udot(a);
            core.s.x[a] = self.x_o[a] + xd * dt + 0.5 * ud * dt * dt;
            core.s.v[a] = if euler {
                self.v_o[a] + dt * ud
            } else {
                self.v_m1[a] + 2.0 * dt * ud
            };
        }
        let s = &mut core.s;
        for a in ns..n {
            let (r, t) = if euler {
                (
                    self.rho_o[a] + dt * s.rdot[a],
                    self.te_o[a] + dt * s.tedot[a],
                )
            } else {
                (
                    self.rho_m1[a] + 2.0 * dt * s.rdot[a],
                    self.te_m1[a] + 2.0 * dt * s.tedot[a],
                )
            };
            s.rho[a] = r;
            s.te[a] = t;
        }
        core.eos_all(ns..n);
        hooks.after_update(core, Update::Corrector, dt)?;
        Ok(dt)
    }
}
