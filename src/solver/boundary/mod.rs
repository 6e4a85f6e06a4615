//! Boundary-particle density of the dynamic boundaries (DBC, docs/solver/boundaries.md §1
//! and §6). SPHysics integrates a boundary particle's density by the continuity equation and
//! clamps it at ρ0 at every stage. For a fixed boundary particle the exact integral is a
//! function of its fluid neighbours' positions, but the time integral drifts off it: the
//! fluid moves with its XSPH velocity while the continuity sum uses the SPH velocity, and the
//! clamp cuts every fall below ρ0. Under a long uniform flow the drift accumulates bed
//! particle by bed particle, and the drifted, patchy bed pressure pushes on the fluid as a
//! form roughness (measured on the rough flume: docs/rough-channel.md §10).
//! [`WallDensity::Summation`] uses the exact integral instead, which has no memory to drift:
//! ρ_a(t) = ρ_a(t0) + Σ_f m_f W_af(t) − Σ_f m_f W_af(t0) over its fluid neighbours, t0 the
//! run's start (a restart starts a new t0 from its frame, which continues the same function
//! unless a boundary particle is clamped in that frame), clamped at ρ0 without memory; set
//! before every force evaluation and every output ([`fluid_sums`]).

pub mod contact;
pub mod repulsive;

use super::kernel::Kernel;
use super::neighbours::{Neighbours, Periodic};
use super::State;
use rayon::prelude::*;

pub use crate::io::options::WallDensity;
pub use repulsive::{WallConsts, Walls};

/// The boundary model as a type parameter of the force pass (a per-pair option): what a pair
/// of a fluid and a boundary particle computes. SPHysics: `iBC`.
pub trait Model: Send + Sync + 'static {
    /// Fluid–wall pairs get the repulsive force and the wall viscosity only, and boundary
    /// particles get no rates (docs/solver/pair-terms.md §1).
    const REPULSIVE: bool;
    /// Fluid–fluid pairs use the Parshikov Riemann star state ([`crate::solver::riemann`]).
    const PARSHIKOV: bool = false;
    /// Fluid–fluid pairs exchange the Vila (conservative) Riemann fluxes: the pass gives the
    /// mass rate d(ωρ)/dt in `rdot` and the volume rate dω/dt in `wdot`
    /// ([`crate::solver::riemann::hllc`]).
    const VILA: bool = false;
    /// Either Riemann formulation (the pass keeps gradients for the MUSCL reconstruction).
    const RIEMANN: bool = Self::PARSHIKOV || Self::VILA;
}

/// Dynamic boundary particles (DBC): full SPH particles in the pair sweep. SPHysics: `iBC` = 2.
pub struct Dynamic;

impl Model for Dynamic {
    const REPULSIVE: bool = false;
}

/// Repulsive-force walls ([`repulsive`]). SPHysics: `iBC` = 1.
pub struct Repulsive;

impl Model for Repulsive {
    const REPULSIVE: bool = true;
}

/// Σ_f m_f W(|x_a − x_f|) over the active fluid neighbours f of every boundary particle a
/// (`0..nb`), the fixed part of a boundary particle's continuity integral. Gather form, one
/// boundary particle at a time (independent of the thread count).
pub fn fluid_sums<K: Kernel, const D: usize>(
    s: &State<D>,
    nl: &Neighbours,
    k: &K,
    per: &Periodic<D>,
) -> Vec<f64> {
    let nb = s.nb;
    (0..nb)
        .into_par_iter()
        .map(|a| {
            let mut sum = 0.0;
            nl.each_within(a, &s.x, per, k.support2(), nb, |b, _, r2| {
                if s.iflag[b] == 1 {
                    sum += s.m[b] * k.w(r2.sqrt());
                }
            });
            sum
        })
        .collect()
}

/// Sets ρ_a = max(`offset`_a + `sums`_a, `rho0`) and the volume m/ρ of every boundary
/// particle ([`WallDensity::Summation`]); pressure and sound speed are left to the caller's
/// EoS. `offset`_a = ρ_a(t0) − sums_a(t0).
pub fn set_summation<const D: usize>(s: &mut State<D>, sums: &[f64], offset: &[f64], rho0: f64) {
    for (a, (sum, off)) in sums.iter().zip(offset).enumerate() {
        let r = (off + sum).max(rho0);
        s.rho[a] = r;
        s.vol[a] = s.m[a] / r;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::kernel::Wendland;
    use crate::solver::neighbours;
    use nalgebra::SVector;

    #[test]
    fn summation_follows_the_fluid_positions_and_the_clamp_keeps_no_memory() {
        // A periodic 6 x 6 block: two boundary layers (z = 0, −dx) and one out of the
        // fluid's reach (−4 dx) under 4 fluid layers, with densities that are not a
        // summation of anything (the offsets must carry them).
        let (dx, n) = (0.005, 6usize);
        let rho0 = 1000.0;
        let mut x = Vec::new();
        for &z in &[0.0, -dx, -4.0 * dx, dx, 2.0 * dx, 3.0 * dx, 4.0 * dx] {
            for i in 0..n {
                for j in 0..n {
                    x.push(SVector::<f64, 3>::new(i as f64 * dx, j as f64 * dx, z));
                }
            }
        }
        let nb = 3 * n * n;
        let rho: Vec<f64> = (0..x.len())
            .map(|a| rho0 + 1.0 + 0.01 * (a % 7) as f64)
            .collect();
        let m = vec![rho0 * dx * dx * dx; x.len()];
        let v = vec![SVector::zeros(); x.len()];
        let mut s = State::new(nb, nb, x, v, rho.clone(), m);
        let per = Periodic {
            length: [n as f64 * dx, n as f64 * dx, 0.0],
            min: [-0.5 * dx, -0.5 * dx, 0.0],
        };
        let h = 1.5 * dx;
        let k = Wendland::new(h, 3);
        let list = |s: &State<3>| neighbours::build(&s.x, &vec![true; s.len()], 2.5 * h, &per, nb);
        let sums0 = fluid_sums(&s, &list(&s), &k, &per);
        let offset: Vec<f64> = (0..nb).map(|a| rho[a] - sums0[a]).collect();
        set_summation(&mut s, &sums0, &offset, rho0);
        assert!(
            (0..nb).all(|a| (s.rho[a] - rho[a]).abs() < 1e-9),
            "t0 unchanged"
        );
        // One fluid particle of the first layer moves 0.3 dx down: each boundary particle
        // gains exactly m (W(r') − W(r)) from it.
        let f = nb + 2 * n + 3;
        let old = s.x[f];
        s.x[f][2] -= 0.3 * dx;
        let sums = fluid_sums(&s, &list(&s), &k, &per);
        set_summation(&mut s, &sums, &offset, rho0);
        for (a, &rho_a) in rho.iter().enumerate().take(nb) {
            let w = |p: SVector<f64, 3>| {
                let d = per.delta(&s.x[a], &p);
                let r = d.norm();
                if r < 2.0 * h {
                    k.w(r)
                } else {
                    0.0
                }
            };
            let want = rho_a + s.m[f] * (w(s.x[f]) - w(old));
            assert!(
                (s.rho[a] - want).abs() < 1e-9,
                "particle {a}: {} vs {want}",
                s.rho[a]
            );
            assert!((s.vol[a] - s.m[a] / s.rho[a]).abs() < 1e-15);
            if s.x[a][2] < -3.0 * dx {
                assert_eq!(s.rho[a], rho_a.max(rho0), "out of reach");
            }
        }
        assert!(
            s.rho[2 * n + 3] > rho[2 * n + 3] + 1.0,
            "the bed particle below gains"
        );
        // The first fluid layer leaves (parked): the bed falls below ρ0 and is clamped; it
        // comes back and the bed returns to its t0 density — the clamp leaves no memory,
        // unlike a clamped continuity integral, which would keep the rise.
        let layer = nb..nb + n * n;
        for a in layer.clone() {
            s.iflag[a] = 0;
        }
        let sums = fluid_sums(&s, &list(&s), &k, &per);
        set_summation(&mut s, &sums, &offset, rho0);
        assert!(s.rho[..n * n].iter().all(|&r| r == rho0), "clamped");
        for a in layer {
            s.iflag[a] = 1;
        }
        s.x[f] = old;
        let sums = fluid_sums(&s, &list(&s), &k, &per);
        set_summation(&mut s, &sums, &offset, rho0);
        assert!(
            (0..nb).all(|a| (s.rho[a] - rho[a]).abs() < 1e-9),
            "back to t0"
        );
    }
}
