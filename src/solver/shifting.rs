//! Particle shifting (not in SPHysics; an sphysics-rs option for flows whose particles
//! order themselves into sliding layers or pairs). After each step every active fluid particle
//! moves by
//!
//! δr_a = −A h |u_a| dt ∇C_a,   ∇C_a = Σ_b V_b (1 + R (W_ab / W(dx))⁴) ∇_a W_ab,
//!
//! the velocity-scaled diffusion of Lind et al. (2012, J. Comput. Phys. 231, 1499) with its
//! anti-pairing term (R = 0.2), which moves particles from crowded towards sparse places. Its
//! velocity and density move with it to first order, u_a += (∇u)_a δr_a and ρ_a += ∇ρ_a · δr_a,
//! so that a shifted particle takes the flow's velocity at its new place instead of carrying
//! its own across the shear (which would act as a momentum diffusivity of order A h |u|).
//! Near a free surface, where the kernel sum is truncated (∇·r < D − 1/2), only the part of
//! δr tangential to the surface is kept, the normal being −Σ V_b ∇_a W_ab (the plain
//! concentration gradient, so the anti-pairing term still acts along the surface). |δr| is
//! capped at `max_dx` · dx.
//!
//! All sums are in gather form over each particle's own list, so the result does not depend
//! on the thread count. The boundary particles enter ∇C and ∇u (a wall is full of particles
//! at rest), not ∇ρ (a dynamic boundary's density is its own, not the fluid's).

use super::kernel::Kernel;
use super::neighbours::{Neighbours, Periodic};
use super::State;
use nalgebra::{SMatrix, SVector};
use rayon::prelude::*;

/// Anti-pairing weight R of Lind et al. (2012).
pub const ANTI_PAIRING: f64 = 0.2;

/// The shifting of a case: its coefficient and cap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shifting {
    /// A > 0 in δr = −A h |u| dt ∇C (Lind et al. 2012 use 2). A case without shifting has
    /// no `Shifting` at all (INDAT's `shift_a` = 0).
    pub a: f64,
    /// Cap on |δr| per step, as a fraction of dx.
    pub max_dx: f64,
    /// Lattice spacing dx (m): W(dx) of the anti-pairing term, and the cap's unit.
    pub dx: f64,
}

/// One particle's shift: position, velocity and density increments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shift<const D: usize> {
    /// δr (m).
    pub dr: SVector<f64, D>,
    /// (∇u) δr (m/s).
    pub du: SVector<f64, D>,
    /// ∇ρ · δr (kg/m³).
    pub drho: f64,
    /// ∇·r of the particle's kernel sum (D inside the fluid, less at a free surface).
    pub div_r: f64,
}

impl<const D: usize> Shift<D> {
    fn none() -> Self {
        Self {
            dr: SVector::zeros(),
            du: SVector::zeros(),
            drho: 0.0,
            div_r: 0.0,
        }
    }
}

/// The shifts of every particle for a step of length `dt` (zero for boundary and parked ones).
pub fn shifts<K: Kernel, const D: usize>(
    s: &State<D>,
    nl: &Neighbours,
    k: &K,
    per: &Periodic<D>,
    sh: &Shifting,
    dt: f64,
) -> Vec<Shift<D>> {
    let wdx = k.w(sh.dx);
    let cap = sh.max_dx * sh.dx;
    let coef = sh.a * k.h() * dt;
    let surface = D as f64 - 0.5;
    (0..s.len())
        .into_par_iter()
        .map(|a| {
            if a < s.nb || s.iflag[a] == 0 {
                return Shift::none();
            }
            let mut gc = SVector::<f64, D>::zeros();
            let mut normal = SVector::<f64, D>::zeros();
            let mut gu = SMatrix::<f64, D, D>::zeros();
            let mut grho = SVector::<f64, D>::zeros();
            let mut div_r = 0.0;
            nl.each_within(a, &s.x, per, k.support2(), 0, |b, d, r2| {
                let (w, f) = k.wf(r2.sqrt());
                let g = f * d;
                let vb = s.vol[b];
                let q = w / wdx;
                gc += vb * (1.0 + ANTI_PAIRING * q * q * q * q) * g;
                normal -= vb * g;
                div_r -= vb * f * r2;
                gu += vb * (s.v[b] - s.v[a]) * g.transpose();
                if b >= s.nb {
                    grho += vb * (s.rho[b] - s.rho[a]) * g;
                }
            });
            let mut dr = -coef * s.v[a].norm() * gc;
            if div_r < surface {
                let n2 = normal.norm_squared();
                if n2 > 0.0 {
                    dr -= (dr.dot(&normal) / n2) * normal;
                }
            }
            let len = dr.norm();
            if len > cap {
                dr *= cap / len;
            }
            Shift {
                dr,
                du: gu * dr,
                drho: grho.dot(&dr),
                div_r,
            }
        })
        .collect()
}

/// Applies the shifts: positions, velocities and densities (the caller updates P and c).
pub fn apply<const D: usize>(s: &mut State<D>, sh: &[Shift<D>]) {
    for (a, z) in sh.iter().enumerate().skip(s.nb) {
        s.x[a] += z.dr;
        s.v[a] += z.du;
        s.rho[a] += z.drho;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::kernel::Wendland;
    use crate::solver::neighbours;

    /// A cubic lattice of fluid particles with spacing dx, n per side, moving at `u`, with
    /// particle `moved` displaced by `off`.
    fn lattice(n: usize, dx: f64, u: [f64; 3], moved: usize, off: [f64; 3]) -> State<3> {
        let mut x = Vec::new();
        for i in 0..n {
            for j in 0..n {
                for l in 0..n {
                    x.push(SVector::<f64, 3>::new(i as f64, j as f64, l as f64) * dx);
                }
            }
        }
        x[moved] += SVector::<f64, 3>::from(off);
        let np = x.len();
        let v = vec![SVector::from(u); np];
        State::<3>::new(
            0,
            0,
            x,
            v,
            vec![1000.0; np],
            vec![1000.0 * dx * dx * dx; np],
        )
    }

    fn run(s: &State<3>, dx: f64) -> Vec<Shift<3>> {
        let h = 1.5 * dx;
        let k = Wendland::new(h, 3);
        let per = Periodic::none();
        let active = vec![true; s.len()];
        let nl = neighbours::build(&s.x, &active, 2.0 * h, &per, 0);
        let sh = Shifting {
            a: 2.0,
            max_dx: 0.1,
            dx,
        };
        shifts(s, &nl, &k, &per, &sh, 1e-4)
    }

    #[test]
    fn a_displaced_particle_is_pushed_back_and_the_lattice_stays() {
        let dx = 0.01;
        let n = 9;
        let centre = (4 * n + 4) * n + 4;
        let s = lattice(n, dx, [0.5, 0.0, 0.0], centre, [0.2 * dx, 0.0, 0.0]);
        let z = run(&s, dx);
        // The displaced particle moves back towards its site (−x), and not sideways.
        assert!(z[centre].dr[0] < 0.0, "{:?}", z[centre].dr);
        assert!(z[centre].dr[1].abs() < 1e-12 * dx && z[centre].dr[2].abs() < 1e-12 * dx);
        // Its interior neighbour two sites away on the other side moves less.
        let far = (6 * n + 4) * n + 4;
        assert!(z[far].dr.norm() < z[centre].dr.norm());
        // On an undisturbed interior site nothing moves; a uniform velocity is not changed.
        let s0 = lattice(n, dx, [0.5, 0.0, 0.0], centre, [0.0; 3]);
        let z0 = run(&s0, dx);
        assert!(z0[centre].dr.norm() < 1e-12 * dx);
        assert!(z0[centre].du.norm() < 1e-12);
        assert!((z0[centre].div_r - 3.0).abs() < 0.1, "{}", z0[centre].div_r);
    }

    #[test]
    fn at_rest_nothing_moves_and_a_surface_only_slides() {
        let dx = 0.01;
        let n = 9;
        let centre = (4 * n + 4) * n + 4;
        let s = lattice(n, dx, [0.0; 3], centre, [0.2 * dx, 0.0, 0.0]);
        assert!(run(&s, dx).iter().all(|z| z.dr.norm() == 0.0));
        // A top-face particle (z = (n−1) dx) of a moving block: the surface normal part is
        // removed, so it does not leave the fluid.
        let top = (4 * n + 4) * n + (n - 1);
        let s = lattice(n, dx, [0.5, 0.0, 0.0], top, [0.0; 3]);
        let z = run(&s, dx);
        assert!(z[top].div_r < 2.5);
        assert!(z[top].dr[2].abs() < 1e-12 * dx, "{:?}", z[top].dr);
    }

    #[test]
    fn a_shifted_particle_takes_the_local_shear_velocity() {
        // u = G z on the lattice: a particle shifted by δz gets δu = G δz.
        let dx = 0.01;
        let n = 9;
        let centre = (4 * n + 4) * n + 4;
        let mut s = lattice(n, dx, [0.0; 3], centre, [0.0, 0.0, 0.2 * dx]);
        let g = 3.0;
        for a in 0..s.len() {
            s.v[a] = SVector::<f64, 3>::new(0.3 + g * s.x[a][2], 0.0, 0.0);
        }
        let z = run(&s, dx);
        let c = z[centre];
        assert!(c.dr[2] < 0.0);
        let want = g * c.dr[2];
        assert!(
            (c.du[0] - want).abs() < 0.05 * want.abs(),
            "{} vs {want}",
            c.du[0]
        );
    }

    #[test]
    fn the_cap_holds() {
        let dx = 0.01;
        let n = 9;
        let centre = (4 * n + 4) * n + 4;
        let s = lattice(n, dx, [50.0, 0.0, 0.0], centre, [0.3 * dx, 0.0, 0.0]);
        let z = run(&s, dx);
        assert!(z.iter().all(|z| z.dr.norm() <= 0.1 * dx * (1.0 + 1e-12)));
        assert!((z[centre].dr.norm() - 0.1 * dx).abs() < 1e-12 * dx);
    }
}
