//! Viscosity models (docs/solver/viscosity.md), one type each; the force pass is generic over them.
//! SPHysics: `i_viscos` and `viscosity_*_2D.f`.

use nalgebra::{SMatrix, SVector};

/// What one pair (a, b) gives a viscosity model, seen from particle a.
#[derive(Debug, Clone, Copy)]
pub struct Pair<const D: usize> {
    /// v_a − v_b.
    pub dv: SVector<f64, D>,
    /// r_a − r_b.
    pub rab: SVector<f64, D>,
    /// |r_ab|².
    pub r2: f64,
    /// a's (corrected) kernel gradient.
    pub g: SVector<f64, D>,
    /// ρ_a, ρ_b.
    pub rho: [f64; 2],
    /// (c_a + c_b)/2.
    pub c_bar: f64,
    /// r_ab · v_ab.
    pub dot: f64,
    /// m_b.
    pub m_b: f64,
}

/// A viscosity model: a's acceleration from b and a's thermal-energy term (`term2`).
pub trait Viscosity<const D: usize>: Copy + Send + Sync + 'static {
    /// True when the model needs velocity gradients and the SPS stress.
    const SPS: bool;
    /// (acceleration of a, term2_a); `tau` holds τ/ρ² of a and b (the stored [`crate::solver::State::tau`]) (zero unless SPS).
    fn pair(&self, p: &Pair<D>, tau: [&SMatrix<f64, D, D>; 2]) -> (SVector<f64, D>, f64);
    /// The SPS stress τ/ρ of a fluid particle at `x` with velocity gradient `grad`
    /// (`grad[(i, j)]` = ∂u_i/∂x_j); SPHysics' Smagorinsky form with `smag` = (0.12 Δl)² and
    /// `blin` = (2/3)·0.0066·Δl² unless the model has its own. Only called when `SPS`.
    #[inline(always)]
    fn stress(
        &self,
        grad: &SMatrix<f64, D, D>,
        _x: &SVector<f64, D>,
        smag: f64,
        blin: f64,
    ) -> SMatrix<f64, D, D> {
        sps_stress(grad, smag, blin)
    }
}

/// Monaghan's artificial viscosity, no β term. SPHysics: `i_viscos` = 1, alpha = `viscos_val`.
#[derive(Debug, Clone, Copy)]
pub struct Artificial {
    /// SPHysics: `viscos_val` (alpha).
    pub alpha: f64,
    /// SPHysics: `h`.
    pub h: f64,
    /// SPHysics: `eta2` = 0.01 h².
    pub eta2: f64,
}

impl<const D: usize> Viscosity<D> for Artificial {
    const SPS: bool = false;
    #[inline(always)]
    fn pair(&self, p: &Pair<D>, _tau: [&SMatrix<f64, D, D>; 2]) -> (SVector<f64, D>, f64) {
        if p.dot > 0.0 {
            return (SVector::zeros(), 0.0);
        }
        let mu = self.h * p.dot / (p.r2 + self.eta2);
        let rho_bar = 0.5 * (p.rho[0] + p.rho[1]);
        let pi = -self.alpha * p.c_bar * mu / rho_bar;
        (-p.m_b * pi * p.g, 0.5 * pi * p.g.dot(&p.dv))
    }
}

/// Laminar viscosity (Lo & Shao 2002). SPHysics: `i_viscos` = 2, ν = `viscos_val`.
#[derive(Debug, Clone, Copy)]
pub struct Laminar {
    /// SPHysics: `viscos_val` (ν).
    pub nu: f64,
    /// SPHysics: `eta2`.
    pub eta2: f64,
}

impl Laminar {
    #[inline(always)]
    fn t<const D: usize>(&self, p: &Pair<D>) -> f64 {
        4.0 * self.nu / (p.rho[0] + p.rho[1]) * p.rab.dot(&p.g) / (p.r2 + self.eta2)
    }
}

impl<const D: usize> Viscosity<D> for Laminar {
    const SPS: bool = false;
    #[inline(always)]
    fn pair(&self, p: &Pair<D>, _tau: [&SMatrix<f64, D, D>; 2]) -> (SVector<f64, D>, f64) {
        let t = self.t(p);
        (p.m_b * t * p.dv, -0.5 * t * p.dv.norm_squared())
    }
}

/// Laminar + sub-particle-scale (Smagorinsky) stress, τ lagging one force evaluation.
/// SPHysics: `i_viscos` = 3.
#[derive(Debug, Clone, Copy)]
pub struct LaminarSps {
    /// The laminar part.
    pub laminar: Laminar,
}

impl<const D: usize> Viscosity<D> for LaminarSps {
    const SPS: bool = true;
    #[inline(always)]
    fn pair(&self, p: &Pair<D>, tau: [&SMatrix<f64, D, D>; 2]) -> (SVector<f64, D>, f64) {
        let t = self.laminar.t(p);
        let tc = tau[0] + tau[1];
        let tg = tc * p.g;
        (
            p.m_b * t * p.dv + p.m_b * tg,
            -0.5 * t * p.dv.norm_squared() - 0.5 * p.dv.dot(&tg),
        )
    }
}

/// Laminar + SPS with the direction-dependent mixing lengths of Gabreil et al. (2022)
/// (docs/rough-channel.md §3): each stress component (i, j) takes the eddy viscosity
/// ½(l_i² + l_j²)|S| instead of (C_s Δ)²|S|, the lengths set by the distances to the bed, the
/// side walls and the free surface ([`crate::rough::mixing::MixingLength`]). No SPHysics
/// equivalent (a new `i_viscos`).
#[derive(Debug, Clone, Copy)]
pub struct LaminarMixingSps {
    /// The laminar part.
    pub laminar: Laminar,
    /// The mixing-length distribution (depth, width, κ, variant).
    pub lengths: crate::rough::mixing::MixingLength,
    /// z of the numerical bed (the zero-velocity datum).
    pub z_bed: f64,
    /// y of the first side wall (3D; the second is at `y_wall + width`).
    pub y_wall: f64,
    /// (2/3)·C_I·Δ² with Δ = dx/√3 and C_I = 0.0066.
    pub blin: f64,
}

impl<const D: usize> Viscosity<D> for LaminarMixingSps {
    const SPS: bool = true;
    #[inline(always)]
    fn pair(&self, p: &Pair<D>, tau: [&SMatrix<f64, D, D>; 2]) -> (SVector<f64, D>, f64) {
        LaminarSps {
            laminar: self.laminar,
        }
        .pair(p, tau)
    }
    #[inline(always)]
    fn stress(
        &self,
        grad: &SMatrix<f64, D, D>,
        x: &SVector<f64, D>,
        _smag: f64,
        _blin: f64,
    ) -> SMatrix<f64, D, D> {
        // Our axes: x streamwise, y lateral (3D only), z = the last axis, vertical. In 2D there
        // are no side walls: the lateral distance is taken as the channel's half width.
        let z = x[D - 1] - self.z_bed;
        let y = if D == 3 {
            x[1] - self.y_wall
        } else {
            0.5 * self.lengths.width
        };
        let l3 = self.lengths.lengths(y, z);
        let mut l = [0.0; D];
        for (k, lk) in l.iter_mut().enumerate() {
            *lk = if D == 3 { l3[k] } else { l3[2 * k] };
        }
        mixing_stress(grad, &l, self.blin)
    }
}

/// The mixing-length SPS stress τ/ρ (docs/rough-channel.md §3.3 steps 2–5): two-strain
/// e_ij = ∂u_i/∂x_j + ∂u_j/∂x_i (e_ii = ∂u_i/∂x_i), |S|² = 2Σe_ii² + Σ_{i<j} e_ij²,
/// ν_ij = ½(l_i² + l_j²)|S|, τ_ij/ρ = ν_ij e_ij off the diagonal and
/// τ_ii/ρ = 2ν_ii e_ii − (2/3)ν̄ ∇·u − `blin`·|S|² on it, ν̄ the mean of the ν_ii.
pub fn mixing_stress<const D: usize>(
    grad: &SMatrix<f64, D, D>,
    l: &[f64; D],
    blin: f64,
) -> SMatrix<f64, D, D> {
    let e = grad + grad.transpose();
    let mut s2 = 0.0;
    for i in 0..D {
        s2 += 2.0 * grad[(i, i)] * grad[(i, i)];
        for j in i + 1..D {
            s2 += e[(i, j)] * e[(i, j)];
        }
    }
    let s = s2.sqrt();
    let div = grad.trace();
    let nu_bar = l.iter().map(|li| li * li * s).sum::<f64>() / D as f64;
    let mut t = SMatrix::<f64, D, D>::zeros();
    for i in 0..D {
        for j in 0..D {
            if i == j {
                t[(i, i)] =
                    2.0 * l[i] * l[i] * s * grad[(i, i)] - 2.0 / 3.0 * nu_bar * div - blin * s2;
            } else {
                t[(i, j)] = 0.5 * (l[i] * l[i] + l[j] * l[j]) * s * e[(i, j)];
            }
        }
    }
    t
}

/// The SPS stress τ/ρ from the velocity gradient (docs/solver/viscosity.md §3; 3D: guide §1.3.3).
/// `smag` = (0.12 Δl)², `blin` = (2/3)·0.0066·Δl².
pub fn sps_stress<const D: usize>(
    grad: &SMatrix<f64, D, D>,
    smag: f64,
    blin: f64,
) -> SMatrix<f64, D, D> {
    // grad[(i, j)] = ∂u_i/∂x_j; S = ½(grad + gradᵀ); 2 S:S.
    let s = 0.5 * (grad + grad.transpose());
    let s2 = 2.0 * s.component_mul(&s).sum();
    let nu_t = smag * s2.sqrt();
    let div = grad.trace();
    let k = 2.0 / 3.0 * nu_t * div + blin * s2;
    let mut t = 2.0 * nu_t * s;
    for i in 0..D {
        t[(i, i)] -= k;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_mixing_lengths_give_the_smagorinsky_stress() {
        // With l_i = 0.12 Δl in every direction the mixing-length form is SPHysics' SPS.
        let g = SMatrix::<f64, 3, 3>::new(0.3, 1.2, -0.4, 0.1, -0.2, 0.7, 0.5, -0.9, 0.05);
        let (dl, blin) = (0.01, 2.0 / 3.0 * 0.0066 * 1e-4);
        let l = [0.12 * dl; 3];
        let a = mixing_stress(&g, &l, blin);
        let b = sps_stress(&g, (0.12 * dl) * (0.12 * dl), blin);
        assert!((a - b).norm() < 1e-15 * b.norm().max(1.0), "{a} vs {b}");
    }

    #[test]
    fn shear_flow_stress_is_l_squared_times_the_shear_squared() {
        // u = (U(z), 0, 0): τ_xz/ρ = ½(l_x² + l_z²)(dU/dz)², other off-diagonals zero.
        let dudz = 3.0;
        let mut g = SMatrix::<f64, 3, 3>::zeros();
        g[(0, 2)] = dudz;
        let l = [0.002, 0.004, 0.003];
        let t = mixing_stress(&g, &l, 0.0);
        let want = 0.5 * (0.002f64.powi(2) + 0.003f64.powi(2)) * dudz * dudz;
        assert!((t[(0, 2)] - want).abs() < 1e-18 && (t[(2, 0)] - want).abs() < 1e-18);
        assert_eq!((t[(0, 1)], t[(1, 2)]), (0.0, 0.0));
        assert_eq!((t[(0, 0)], t[(1, 1)], t[(2, 2)]), (0.0, 0.0, 0.0));
    }
}
