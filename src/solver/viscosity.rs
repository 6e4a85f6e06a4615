//! Viscosity models (ALGORITHMS.md §8), one type each; the force pass is generic over them.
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
    /// (acceleration of a, term2_a); `tau` holds τ/ρ of a and b (zero unless SPS).
    fn pair(&self, p: &Pair<D>, tau: [&SMatrix<f64, D, D>; 2]) -> (SVector<f64, D>, f64);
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

/// The SPS stress τ/ρ from the velocity gradient (ALGORITHMS.md §8.3; 3D: guide §1.3.3).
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
