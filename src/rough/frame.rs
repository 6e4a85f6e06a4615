//! A saved frame of a rough-flume run evaluated as the solver's force pass evaluates it:
//! the velocity gradients and SPS stress of every particle, the force of the fluid on the bed
//! and the side walls and across horizontal cuts, split by pair term — what `sphysics stats`
//! needs beyond the frame's own columns (docs/rough-channel.md §6).

use super::balance::boundary_x_forces;
use crate::error::Result;
use crate::io::indat::Indat;
use crate::io::options::Viscosity;
use crate::io::part::Particles;
use crate::solver::config::{Fixes, RunConfig};
use crate::solver::dispatch;
use crate::solver::neighbours::{self, Neighbours};
use crate::solver::step::Core;
use crate::solver::State;
use nalgebra::SMatrix;
use rayon::prelude::*;
use std::path::Path;

/// A saved frame evaluated like the solver's force pass: its state, the velocity gradients
/// and SPS stress τ/ρ of every particle, for post-processing (`sphysics stats`).
#[derive(Debug, Clone)]
pub struct StressSnapshot<const D: usize> {
    /// The state (densities, pressures and velocities as saved).
    pub state: State<D>,
    /// ∂u_i/∂x_j per particle (zeros for boundary particles).
    pub grad: Vec<SMatrix<f64, D, D>>,
    /// τ/ρ per particle (zeros for boundary particles and without SPS).
    pub tau: Vec<SMatrix<f64, D, D>>,
    /// Distance from each fluid particle to its nearest fluid neighbour within 2h (infinite
    /// for boundary particles and for fluid with no fluid neighbour): on the initial lattice
    /// it is dx; much less means the particles have paired.
    pub nearest: Vec<f64>,
}

/// The case in `dir` (its INDAT `d`) set up on the particles of one saved frame, with
/// neighbour lists of radius 2h over all of them and the frame's velocity gradients and SPS
/// stress: the start of every post-processing evaluation of a frame
/// ([`SavedFrame::stress_snapshot`], [`SavedFrame::force_split`]), built once per frame.
pub struct SavedFrame<const D: usize> {
    core: Core<D>,
    nl: Neighbours,
    /// ∂u_i/∂x_j and τ/ρ per particle ([`crate::solver::dispatch::Physics::stress_field`]).
    grad: Vec<SMatrix<f64, D, D>>,
    tau: Vec<SMatrix<f64, D, D>>,
}

impl<const D: usize> SavedFrame<D> {
    /// Sets up the case in `dir` (INDAT `d`) on the particles `parts` (a PART frame).
    pub fn new(d: &Indat, dir: &Path, parts: &Particles) -> Result<Self> {
        let mut d = d.clone();
        d.np = parts.len() as i32;
        let cfg = RunConfig::from_indat(&d, &dir.join("INDAT"), Fixes::default())?;
        let core = Core::<D>::new(cfg, parts)?;
        let active = vec![true; core.s.len()];
        let per = &core.domain.periodic;
        let nl = neighbours::build(&core.s.x, &active, 2.0 * core.cfg.h, per, core.s.nb);
        let (grad, tau) = core.phys.stress_field(&core.s, &nl, per);
        Ok(Self {
            core,
            nl,
            grad,
            tau,
        })
    }

    /// [`stress_snapshot`] of this frame.
    pub fn stress_snapshot(&self) -> StressSnapshot<D> {
        let (s, nl, per) = (&self.core.s, &self.nl, &self.core.domain.periodic);
        let support2 = 4.0 * self.core.cfg.h * self.core.cfg.h;
        let nearest = (0..s.len())
            .into_par_iter()
            .map(|a| {
                let mut r2min = f64::INFINITY;
                if a >= s.nb {
                    nl.each_within(a, &s.x, per, support2, s.nb, |_, _, r2| {
                        r2min = r2min.min(r2);
                    });
                }
                r2min.sqrt()
            })
            .collect();
        StressSnapshot {
            state: s.clone(),
            grad: self.grad.clone(),
            tau: self.tau.clone(),
            nearest,
        }
    }

    /// [`frame_force_split`] of this frame.
    pub fn force_split(&self, cuts: &[f64]) -> Result<Option<(BoundaryForceSplit, Vec<CutForce>)>> {
        let (core, nl) = (&self.core, &self.nl);
        let Some(width) = core.cfg.rough.as_ref().map(|r| r.block.width) else {
            return Ok(None);
        };
        let dx = core.cfg.spacing[0];
        let per = &core.domain.periodic;
        let fluid = core.s.nb..core.s.len();
        // Per evaluation: the force on the bed and on the walls, then the force across each cut.
        let mut totals: [Vec<f64>; 3] = Default::default();
        for (i, t) in totals.iter_mut().enumerate() {
            let mut s = core.s.clone();
            // Pressure only and + laminar: the case rebuilt with those viscosities; the last
            // pass is the case's own physics with the frame's stress (the pass's lagged stress
            // is τ/ρ²; stress_field gives τ/ρ; the laminar passes ignore it).
            let rebuilt = if i < 2 {
                let mut ci = core.cfg.clone();
                ci.viscosity = Viscosity::Laminar;
                if i == 0 {
                    ci.viscos_val = 0.0;
                }
                Some(dispatch::physics::<D>(&ci))
            } else {
                s.tau = self.tau.iter().zip(&s.rho).map(|(t, r)| t / *r).collect();
                None
            };
            let phys = rebuilt.as_deref().unwrap_or(core.phys.as_ref());
            // Boundary particles exert no force on the fluid; the force on them from the fluid
            // (their acc) is unchanged and is weighed with their own masses (`core.s.m`).
            s.m[..s.nb].fill(0.0);
            phys.forces(&mut s, nl, per, &crate::solver::boundary::Walls::default());
            *t = boundary_x_forces(&s, &core.s.m, width, dx).to_vec();
            t.extend(cuts.iter().map(|&c| {
                fluid
                    .clone()
                    .filter(|&a| s.x[a][D - 1] < c)
                    .map(|a| s.m[a] * s.acc[a][0])
                    .sum::<f64>()
            }));
        }
        let term = |k: usize| {
            let [p, l, v] = [totals[0][k], totals[1][k], totals[2][k]];
            [p, l - p, v - l]
        };
        let cut_forces = cuts
            .iter()
            .enumerate()
            .map(|(k, &z)| CutForce {
                z,
                z_over_dx: z / dx,
                terms: term(k + 2),
                drive_above: fluid
                    .clone()
                    .filter(|&a| core.s.x[a][D - 1] >= z)
                    .map(|a| core.s.m[a] * core.g[0])
                    .sum(),
            })
            .collect();
        Ok(Some((
            BoundaryForceSplit {
                bed: term(0),
                wall: term(1),
            },
            cut_forces,
        )))
    }
}

/// Evaluates the velocity gradients and the SPS stress of the case in `dir` (its INDAT `d`)
/// on the particles `parts` (a PART frame), with the case's kernel, correction and viscosity.
pub fn stress_snapshot<const D: usize>(
    d: &Indat,
    dir: &Path,
    parts: &Particles,
) -> Result<StressSnapshot<D>> {
    Ok(SavedFrame::<D>::new(d, dir, parts)?.stress_snapshot())
}

/// The streamwise force of the fluid on the flume's bed and side walls in one saved frame,
/// split by pair term: pressure, laminar viscosity and SPS stress (N). Each part is one force
/// evaluation of the frame with the case's kernel and correction: pressure alone (viscosity
/// 0), plus the laminar term, plus the SPS stress built from the frame's velocity gradients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryForceSplit {
    /// Bed: [pressure, laminar, SPS].
    pub bed: [f64; 3],
    /// Side walls: [pressure, laminar, SPS].
    pub wall: [f64; 3],
}

/// Evaluates [`BoundaryForceSplit`] for the flume case in `dir` (INDAT `d`) on the frame
/// `parts`; `None` when the case is not a rough flume.
pub fn boundary_force_split<const D: usize>(
    d: &Indat,
    dir: &Path,
    parts: &Particles,
) -> Result<Option<BoundaryForceSplit>> {
    Ok(frame_force_split::<D>(d, dir, parts, &[])?.map(|(b, _)| b))
}

/// The force that the fluid above a horizontal cut puts on the fluid below it, by pair term,
/// beside the drive of the fluid above: in uniform flow the two are equal less the side
/// walls' share, and the SPS part alone is the modelled shear stress times the cut's area.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct CutForce {
    /// Height of the cut above the datum (m).
    pub z: f64,
    /// The same over dx.
    pub z_over_dx: f64,
    /// Pressure, laminar and SPS parts (N).
    pub terms: [f64; 3],
    /// Σ m g_x over the fluid above the cut (N).
    pub drive_above: f64,
}

/// The cuts halfway between a flume lattice's fluid layers of spacing `dx` over `depth`:
/// z = 1.5 dx, 2.5 dx, … below the top layer.
pub fn layer_cuts(depth: f64, dx: f64) -> Vec<f64> {
    let layers = (depth / dx).round().max(1.0) as usize;
    (1..layers).map(|j| (j as f64 + 0.5) * dx).collect()
}

/// The streamwise force of the fluid above each height in `cuts` on the fluid below it, in
/// one saved frame of a flume case, split by pair term as [`boundary_force_split`] splits the
/// force on the bed ([`CutForce`]). The pair forces are antisymmetric, so the sum of m a_x
/// over the fluid below a cut, with the boundary particles' masses set to zero, is what
/// crosses the cut: its SPS part is the modelled shear stress over the cut's area, the rest
/// the momentum the pressure and laminar pairs carry down. `None` when the case is not a
/// rough flume.
pub fn layer_force_split<const D: usize>(
    d: &Indat,
    dir: &Path,
    parts: &Particles,
    cuts: &[f64],
) -> Result<Option<Vec<CutForce>>> {
    Ok(frame_force_split::<D>(d, dir, parts, cuts)?.map(|(_, c)| c))
}

/// [`boundary_force_split`] and [`layer_force_split`] from one set of three force evaluations
/// of the frame: pressure only (viscosity 0), plus the laminar term, plus the case's own
/// viscosity with the SPS stress of the frame's velocity gradients. Each part of a pair term
/// is the difference of two consecutive evaluations.
pub fn frame_force_split<const D: usize>(
    d: &Indat,
    dir: &Path,
    parts: &Particles,
    cuts: &[f64],
) -> Result<Option<(BoundaryForceSplit, Vec<CutForce>)>> {
    SavedFrame::<D>::new(d, dir, parts)?.force_split(cuts)
}
