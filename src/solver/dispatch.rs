//! The one place where a case's options become concrete types (SPHysicsgen's "compile only
//! the chosen files", done with generics): kernel × kernel correction × viscosity → one
//! monomorphised force pass behind a [`Physics`] object called once per pass
//! (docs/ARCHITECTURE.md §2).

use super::boundary::{self, Dynamic, Model, Repulsive, Walls};
use super::config::RunConfig;
use super::correction::{Correction, Kc, Kgc, NoCorrection};
use super::filter;
use super::forces::{self, Gathered, PassConsts};
use super::kernel::{CubicSpline, Gaussian, Kernel, Quadratic, Wendland};
use super::neighbours::{Neighbours, Periodic};
use super::riemann::{Parshikov, Vila};
use super::shifting::{self, Shift, Shifting};
use super::viscosity::{Artificial, Laminar, LaminarMixingSps, LaminarSps, Viscosity};
use super::State;
use crate::io::options::{self, Kernel as KernelKind, KernelCorrection};
use nalgebra::{SMatrix, SVector};
use std::marker::PhantomData;

/// The per-pass physics of a case: force evaluation and density filters.
pub trait Physics<const D: usize>: Send + Sync {
    /// One force evaluation (KGC pre-pass included); returns `visc_dt` and the number of
    /// directed pair interactions.
    fn forces(
        &self,
        s: &mut State<D>,
        nl: &Neighbours,
        per: &Periodic<D>,
        walls: &Walls<D>,
    ) -> (f64, u64);
    /// The force each boundary particle in `range` gets back from its fluid neighbours
    /// through the repulsive wall force and the wall viscosity (the reaction to what the force
    /// pass gives the fluid): the forces on floating bodies with repulsive walls
    /// ([`forces::wall_reactions`]).
    fn wall_reactions(
        &self,
        s: &State<D>,
        nl: &Neighbours,
        per: &Periodic<D>,
        walls: &Walls<D>,
        range: std::ops::Range<usize>,
    ) -> Vec<SVector<f64, D>>;
    /// The contact accelerations of the floating particles (`bodies`: each body's particles and
    /// friction coefficient, from the first body's start to nb) from the boundary particles
    /// they touch
    /// ([`boundary::contact::contacts`]).
    fn contacts(
        &self,
        s: &mut State<D>,
        per: &Periodic<D>,
        walls: &Walls<D>,
        bodies: &[(std::ops::Range<usize>, f64)],
    ) -> Vec<SVector<f64, D>>;
    /// Shepard filter.
    fn shepard(&self, s: &mut State<D>, nl: &Neighbours, per: &Periodic<D>);
    /// MLS filter.
    fn mls(&self, s: &mut State<D>, nl: &Neighbours, per: &Periodic<D>);
    /// Σ_f m W over the fluid neighbours of every boundary particle
    /// ([`crate::solver::boundary::fluid_sums`]).
    fn wall_sums(&self, s: &State<D>, nl: &Neighbours, per: &Periodic<D>) -> Vec<f64>;
    /// Fluid vorticity, 1 (2D) or 3 (3D) components per particle.
    fn vorticity(&self, s: &State<D>, nl: &Neighbours, per: &Periodic<D>) -> Vec<f64>;
    /// Velocity gradients (∂u_i/∂x_j) and SPS stress τ/ρ of every particle from the current
    /// state (zeros for boundary particles; τ is zero for a viscosity without SPS).
    #[allow(clippy::type_complexity)]
    fn stress_field(
        &self,
        s: &State<D>,
        nl: &Neighbours,
        per: &Periodic<D>,
    ) -> (Vec<SMatrix<f64, D, D>>, Vec<SMatrix<f64, D, D>>);
    /// The particle shifts of a step of length `dt` ([`crate::solver::shifting::shifts`]).
    fn shifts(
        &self,
        s: &State<D>,
        nl: &Neighbours,
        per: &Periodic<D>,
        sh: &Shifting,
        dt: f64,
    ) -> Vec<Shift<D>>;
    /// W(0).
    fn w0(&self) -> f64;
    /// A name for logs: kernel / correction / viscosity.
    fn describe(&self) -> String;
}

struct Concrete<K, C, V, B> {
    k: K,
    visc: V,
    pc: PassConsts,
    eta2: f64,
    names: [&'static str; 4],
    _c: PhantomData<(C, B)>,
}

impl<K: Kernel, C: Correction<D>, V: Viscosity<D> + Gathered<D>, B: Model, const D: usize>
    Physics<D> for Concrete<K, C, V, B>
{
    fn forces(
        &self,
        s: &mut State<D>,
        nl: &Neighbours,
        per: &Periodic<D>,
        walls: &Walls<D>,
    ) -> (f64, u64) {
        let kgc: Vec<SMatrix<f64, D, D>> = if C::CODE == 2 {
            forces::kgc_matrices(s, nl, &self.k, per)
        } else {
            Vec::new()
        };
        forces::pass::<K, C, V, B, D>(
            s, nl, &self.k, &self.visc, per, &kgc, &self.pc, self.eta2, walls,
        )
    }
    fn wall_reactions(
        &self,
        s: &State<D>,
        nl: &Neighbours,
        per: &Periodic<D>,
        walls: &Walls<D>,
        range: std::ops::Range<usize>,
    ) -> Vec<SVector<f64, D>> {
        forces::wall_reactions::<K, C, D>(s, nl, &self.k, per, walls, self.eta2, range)
    }
    fn contacts(
        &self,
        s: &mut State<D>,
        per: &Periodic<D>,
        walls: &Walls<D>,
        bodies: &[(std::ops::Range<usize>, f64)],
    ) -> Vec<SVector<f64, D>> {
        boundary::contact::contacts::<K, B, D>(s, &self.k, per, walls, bodies)
    }
    fn shepard(&self, s: &mut State<D>, nl: &Neighbours, per: &Periodic<D>) {
        filter::shepard(s, nl, &self.k, per);
    }
    fn mls(&self, s: &mut State<D>, nl: &Neighbours, per: &Periodic<D>) {
        filter::mls(s, nl, &self.k, per);
    }
    fn wall_sums(&self, s: &State<D>, nl: &Neighbours, per: &Periodic<D>) -> Vec<f64> {
        boundary::fluid_sums(s, nl, &self.k, per)
    }
    fn vorticity(&self, s: &State<D>, nl: &Neighbours, per: &Periodic<D>) -> Vec<f64> {
        forces::vorticity::<K, C, D>(s, nl, &self.k, per)
    }
    fn stress_field(
        &self,
        s: &State<D>,
        nl: &Neighbours,
        per: &Periodic<D>,
    ) -> (Vec<SMatrix<f64, D, D>>, Vec<SMatrix<f64, D, D>>) {
        let grad = forces::velocity_gradients::<K, C, D>(s, nl, &self.k, per);
        let tau = grad
            .iter()
            .enumerate()
            .map(|(a, g)| {
                if V::SPS && a >= s.nb {
                    self.visc.stress(g, &s.x[a], self.pc.smag, self.pc.blin)
                } else {
                    SMatrix::zeros()
                }
            })
            .collect();
        (grad, tau)
    }
    fn shifts(
        &self,
        s: &State<D>,
        nl: &Neighbours,
        per: &Periodic<D>,
        sh: &Shifting,
        dt: f64,
    ) -> Vec<Shift<D>> {
        shifting::shifts(s, nl, &self.k, per, sh, dt)
    }
    fn w0(&self) -> f64 {
        self.k.w0()
    }
    fn describe(&self) -> String {
        self.names.join(" / ")
    }
}

fn with_visc<K: Kernel, C: Correction<D>, B: Model, const D: usize>(
    cfg: &RunConfig,
    k: K,
    names: [&'static str; 3],
    pc: PassConsts,
) -> Box<dyn Physics<D>> {
    let h = cfg.h;
    let eta2 = cfg.eta2;
    let nu = cfg.viscos_val;
    let lam = Laminar { nu, eta2 };
    fn mk<K: Kernel, C: Correction<D>, V: Viscosity<D> + Gathered<D>, B: Model, const D: usize>(
        k: K,
        visc: V,
        pc: PassConsts,
        eta2: f64,
        names: [&'static str; 4],
    ) -> Box<dyn Physics<D>> {
        Box::new(Concrete::<K, C, V, B> {
            k,
            visc,
            pc,
            eta2,
            names,
            _c: PhantomData,
        })
    }
    let mixing = cfg.rough.as_ref().and_then(|r| r.mixing);
    match (cfg.viscosity, mixing) {
        (options::Viscosity::Artificial, _) => mk::<K, C, _, B, D>(
            k,
            Artificial { alpha: nu, h, eta2 },
            pc,
            eta2,
            [names[0], names[1], "artificial", names[2]],
        ),
        (options::Viscosity::Laminar, _) => {
            mk::<K, C, _, B, D>(k, lam, pc, eta2, [names[0], names[1], "laminar", names[2]])
        }
        (options::Viscosity::MixingLengthSps, Some(lengths)) => {
            let [dx, dy, dz] = cfg.spacing;
            let spacing2 = dx * dx + dy * dy + dz * dz;
            mk::<K, C, _, B, D>(
                k,
                LaminarMixingSps {
                    laminar: lam,
                    lengths,
                    z_bed: 0.0,
                    y_wall: 0.0,
                    // Δ = √(dx² + dy² + dz²)/3, C_I = 0.0066 (docs/rough-channel.md §3.3).
                    blin: 2.0 / 3.0 * 0.0066 * spacing2 / 9.0,
                },
                pc,
                eta2,
                [names[0], names[1], "laminar + mixing-length SPS", names[2]],
            )
        }
        // The configuration refuses the mixing-length SPS without its lengths.
        (options::Viscosity::LaminarSps | options::Viscosity::MixingLengthSps, _) => {
            mk::<K, C, _, B, D>(
                k,
                LaminarSps { laminar: lam },
                pc,
                eta2,
                [names[0], names[1], "laminar + SPS", names[2]],
            )
        }
    }
}

fn with_correction<K: Kernel, B: Model, const D: usize>(
    cfg: &RunConfig,
    k: K,
    names: [&'static str; 2],
    pc: PassConsts,
) -> Box<dyn Physics<D>> {
    let [name, walls] = names;
    match cfg.correction {
        KernelCorrection::None => {
            with_visc::<K, NoCorrection, B, D>(cfg, k, [name, "no correction", walls], pc)
        }
        KernelCorrection::Kc => with_visc::<K, Kc, B, D>(cfg, k, [name, "KC", walls], pc),
        KernelCorrection::Kgc => with_visc::<K, Kgc, B, D>(cfg, k, [name, "KGC", walls], pc),
    }
}

fn with_boundary<K: Kernel, const D: usize>(
    cfg: &RunConfig,
    k: K,
    name: &'static str,
    pc: PassConsts,
) -> Box<dyn Physics<D>> {
    match (cfg.boundary, cfg.riemann) {
        (options::Boundary::Repulsive, options::RiemannSolver::NonConservative) => {
            with_correction::<K, Parshikov, D>(
                cfg,
                k,
                [name, "repulsive walls + Parshikov Riemann solver"],
                pc,
            )
        }
        (options::Boundary::Repulsive, options::RiemannSolver::Conservative) => {
            with_correction::<K, Vila, D>(
                cfg,
                k,
                [name, "repulsive walls + Vila Riemann solver"],
                pc,
            )
        }
        (options::Boundary::Repulsive, _) => {
            with_correction::<K, Repulsive, D>(cfg, k, [name, "repulsive walls"], pc)
        }
        (options::Boundary::Dynamic, _) => {
            with_correction::<K, Dynamic, D>(cfg, k, [name, "dynamic boundaries"], pc)
        }
    }
}

/// The per-pair physics of a run: its kernel, boundary model, kernel correction and
/// viscosity as one monomorphised pass.
///
/// The passes are built by the two non-generic functions [`physics_2d`] and [`physics_3d`],
/// so they are compiled once, in this crate: a generic function would be instantiated again
/// in every crate that calls it (every test and example binary), with all of its hundreds
/// of pass types.
pub fn physics<const D: usize>(cfg: &RunConfig) -> Box<dyn Physics<D>> {
    let any: Box<dyn std::any::Any> = match D {
        2 => Box::new(physics_2d(cfg)),
        _ => Box::new(physics_3d(cfg)),
    };
    match any.downcast::<Box<dyn Physics<D>>>() {
        Ok(p) => *p,
        // D is 2 or 3 (`Dim`), so the box holds a Box<dyn Physics<D>>.
        Err(_) => unreachable!("the solver runs in 2 or 3 dimensions"),
    }
}

/// [`physics`] in 2D.
#[inline(never)]
pub fn physics_2d(cfg: &RunConfig) -> Box<dyn Physics<2>> {
    build::<2>(cfg)
}

/// [`physics`] in 3D.
#[inline(never)]
pub fn physics_3d(cfg: &RunConfig) -> Box<dyn Physics<3>> {
    build::<3>(cfg)
}

fn build<const D: usize>(cfg: &RunConfig) -> Box<dyn Physics<D>> {
    let h = cfg.h;
    let pc = PassConsts::of(cfg);
    match cfg.kernel {
        KernelKind::Gaussian => {
            with_boundary::<Gaussian, D>(cfg, Gaussian::new(h, D), "Gaussian", pc)
        }
        KernelKind::Quadratic => {
            with_boundary::<Quadratic, D>(cfg, Quadratic::new(h, D), "quadratic", pc)
        }
        KernelKind::CubicSpline => {
            with_boundary::<CubicSpline, D>(cfg, CubicSpline::new(h, D), "cubic spline", pc)
        }
        KernelKind::Wendland => {
            with_boundary::<Wendland, D>(cfg, Wendland::new(h, D), "Wendland", pc)
        }
    }
}
