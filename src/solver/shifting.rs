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
//! That first-order correction ([`Correction::Taylor`]) does not conserve momentum: the
//! velocity a shifted particle gains is nobody's loss. [`Correction::Pairwise`] writes it as an
//! exchange between pairs instead,
//!
//! m_a δu_a = Σ_b ½ (m_a V_b + m_b V_a) (u_b − u_a) ∇_a W_ab · (δr_a − δr_b),
//!
//! over the fluid neighbours b only: antisymmetric in (a, b), so shifting leaves the fluid's
//! momentum unchanged to round-off. A particle shifted alone gets about the Taylor increment and
//! the neighbours it moved towards give it up. The walls take no part (the Taylor form's wall
//! terms slow a particle shifted towards a wall at rest, a wall friction that no force
//! diagnostic sees: on a jittered coarse flume most of the Taylor form's momentum change).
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
pub use crate::io::options::ShiftCorrection as Correction;
use nalgebra::{SMatrix, SVector};
use rayon::prelude::*;

/// Anti-pairing weight R of Lind et al. (2012).
pub const ANTI_PAIRING: f64 = 0.2;

/// The shifting of a case: its coefficient and cap. A stage hook after each step
/// ([`crate::solver::hooks`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shifting {
    /// A > 0 in δr = −A h |u| dt ∇C (Lind et al. 2012 use 2). A case without shifting has
    /// no `Shifting` at all (INDAT's `shift_a` = 0).
    pub a: f64,
    /// Cap on |δr| per step, as a fraction of dx.
    pub max_dx: f64,
    /// Lattice spacing dx (m): W(dx) of the anti-pairing term, and the cap's unit.
    pub dx: f64,
    /// How a shifted particle's velocity follows it.
    pub correction: Correction,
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

/// What the shifting passes read of a neighbour, packed into one 64-byte record in 3D (a
/// cache line) instead of one load per attribute array.
#[derive(Clone, Copy)]
#[repr(align(64))]
struct Near<const D: usize> {
    x: SVector<f64, D>,
    v: SVector<f64, D>,
    rho: f64,
    vol: f64,
}

/// The second pass's record: position, velocity, volume, mass and the first pass's δr.
#[derive(Clone, Copy)]
struct NearShift<const D: usize> {
    x: SVector<f64, D>,
    v: SVector<f64, D>,
    dr: SVector<f64, D>,
    vol: f64,
    m: f64,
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
    let taylor = sh.correction == Correction::Taylor;
    let near: Vec<Near<D>> = (0..s.len())
        .into_par_iter()
        .map(|a| Near {
            x: s.x[a],
            v: s.v[a],
            rho: s.rho[a],
            vol: s.vol[a],
        })
        .collect();
    let mut z: Vec<Shift<D>> = (0..s.len())
        .into_par_iter()
        .map(|a| {
            if a < s.nb || s.iflag[a] == 0 {
                return Shift::none();
            }
            let pa = near[a];
            let mut gc = SVector::<f64, D>::zeros();
            let mut normal = SVector::<f64, D>::zeros();
            let mut gu = SMatrix::<f64, D, D>::zeros();
            let mut grho = SVector::<f64, D>::zeros();
            let mut div_r = 0.0;
            nl.each_near(
                a,
                &near,
                |q| &q.x,
                per,
                k.support2(),
                0,
                |b, q, d, r2| {
                    let (w, f) = k.wf(r2.sqrt());
                    let g = f * d;
                    let vb = q.vol;
                    let qw = w / wdx;
                    gc += vb * (1.0 + ANTI_PAIRING * qw * qw * qw * qw) * g;
                    normal -= vb * g;
                    div_r -= vb * f * r2;
                    if taylor {
                        gu += vb * (q.v - pa.v) * g.transpose();
                    }
                    if b >= s.nb {
                        grho += vb * (q.rho - pa.rho) * g;
                    }
                },
            );
            let mut dr = -coef * pa.v.norm() * gc;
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
        .collect();
    if !taylor {
        let near: Vec<NearShift<D>> = (0..s.len())
            .into_par_iter()
            .map(|a| NearShift {
                x: s.x[a],
                v: s.v[a],
                dr: z[a].dr,
                vol: s.vol[a],
                m: s.m[a],
            })
            .collect();
        let du: Vec<SVector<f64, D>> = (0..s.len())
            .into_par_iter()
            .map(|a| {
                let mut du = SVector::<f64, D>::zeros();
                if a < s.nb || s.iflag[a] == 0 {
                    return du;
                }
                let pa = near[a];
                let (ma, va) = (pa.m, pa.vol);
                nl.each_near(
                    a,
                    &near,
                    |q| &q.x,
                    per,
                    k.support2(),
                    s.nb,
                    |_, q, d, r2| {
                        let (_, f) = k.wf(r2.sqrt());
                        let rel = pa.dr - q.dr;
                        let w = 0.5 * (ma * q.vol + q.m * va) * f * d.dot(&rel);
                        du += w * (q.v - pa.v);
                    },
                );
                du / ma
            })
            .collect();
        for (z, du) in z.iter_mut().zip(du) {
            z.du = du;
        }
    }
    z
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
        run_with(s, dx, Correction::Taylor)
    }

    fn run_with(s: &State<3>, dx: f64, correction: Correction) -> Vec<Shift<3>> {
        let h = 1.5 * dx;
        let k = Wendland::new(h, 3);
        let per = Periodic::none();
        let active = vec![true; s.len()];
        let nl = neighbours::build(&s.x, &active, 2.0 * h, &per, 0);
        let sh = Shifting {
            a: 2.0,
            max_dx: 0.1,
            dx,
            correction,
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

    /// The 9³ lattice of spacing `dx` in the shear u = (0.3 + g z, 0, 0), its centre particle
    /// raised by 0.2 dx; returns the state and the centre's index.
    fn sheared(dx: f64, g: f64) -> (State<3>, usize) {
        let n = 9;
        let centre = (4 * n + 4) * n + 4;
        let mut s = lattice(n, dx, [0.0; 3], centre, [0.0, 0.0, 0.2 * dx]);
        for a in 0..s.len() {
            s.v[a] = SVector::<f64, 3>::new(0.3 + g * s.x[a][2], 0.0, 0.0);
        }
        (s, centre)
    }

    #[test]
    fn a_shifted_particle_takes_the_local_shear_velocity() {
        // u = G z on the lattice: a particle shifted by δz gets δu = G δz.
        let dx = 0.01;
        let g = 3.0;
        let (s, centre) = sheared(dx, g);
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

    /// A disordered lattice in shear, u = (0.3 + G z + small noise): the fluid's momentum
    /// change Σ m δu, relative to Σ m |δu|.
    fn momentum_change(correction: Correction) -> (f64, Vec<Shift<3>>, State<3>) {
        let dx = 0.01;
        let n = 9;
        let mut s = lattice(n, dx, [0.0; 3], 0, [0.0; 3]);
        // Deterministic pseudo-random offsets up to 0.25 dx and velocity noise.
        let mut uniform = crate::test_rng::uniform(12345);
        let mut rnd = || uniform() - 0.5;
        for a in 0..s.len() {
            let off = SVector::<f64, 3>::new(rnd(), rnd(), rnd()) * 0.5 * dx;
            s.x[a] += off;
            s.v[a] =
                SVector::<f64, 3>::new(0.3 + 3.0 * s.x[a][2] + 0.05 * rnd(), 0.02 * rnd(), 0.0);
        }
        let z = run_with(&s, dx, correction);
        let mut sum = SVector::<f64, 3>::zeros();
        let mut mag = 0.0;
        for (a, z) in z.iter().enumerate() {
            sum += s.m[a] * z.du;
            mag += s.m[a] * z.du.norm();
        }
        (sum.norm() / mag, z, s)
    }

    #[test]
    fn the_pairwise_correction_conserves_momentum_and_the_taylor_one_does_not() {
        let (taylor, zt, _) = momentum_change(Correction::Taylor);
        let (pairwise, zp, s) = momentum_change(Correction::Pairwise);
        eprintln!("relative momentum change: Taylor {taylor}, pairwise {pairwise}");
        assert!(taylor > 1e-3, "Taylor relative momentum change {taylor}");
        assert!(
            pairwise < 1e-12,
            "pairwise relative momentum change {pairwise}"
        );
        // Same shifts, same densities; only the velocity increments differ.
        for (a, b) in zt.iter().zip(&zp) {
            assert_eq!((a.dr, a.drho), (b.dr, b.drho));
        }
        // And the pairwise increments are of the Taylor ones' size, not zero.
        let norm = |z: &[Shift<3>]| z.iter().map(|z| z.du.norm()).sum::<f64>();
        let ratio = norm(&zp) / norm(&zt);
        assert!(ratio > 0.3 && ratio < 3.0, "{ratio}");
        assert_eq!(s.nb, 0);
    }

    #[test]
    fn a_lone_shift_gets_the_taylor_increment_from_the_pairwise_form() {
        // On an ordered lattice in shear one displaced particle shifts most (its neighbours
        // less): its pairwise increment is the Taylor one within 25 %, and its neighbours give
        // the momentum up.
        let dx = 0.01;
        let (s, centre) = sheared(dx, 3.0);
        let zt = run_with(&s, dx, Correction::Taylor);
        let zp = run_with(&s, dx, Correction::Pairwise);
        let (t, p) = (zt[centre].du[0], zp[centre].du[0]);
        eprintln!("lone shift: Taylor {t}, pairwise {p}");
        assert!(
            t < 0.0 && (p - t).abs() < 0.25 * t.abs(),
            "pairwise {p} vs Taylor {t}"
        );
        let others: f64 = (0..s.len())
            .filter(|&a| a != centre)
            .map(|a| s.m[a] * zp[a].du[0])
            .sum();
        assert!(
            (others + s.m[centre] * p).abs() < 1e-12 * s.m[centre] * p.abs(),
            "{others}"
        );
    }

    #[test]
    fn shift_correction_codes() {
        assert_eq!(Correction::from_code(0), Some(Correction::Taylor));
        assert_eq!(Correction::from_code(1), Some(Correction::Pairwise));
        assert_eq!(Correction::from_code(2), None);
    }
}
