//! Particle state: one Vec per attribute, boundary particles first (docs/solver/overview.md
//! §1).

use nalgebra::{SMatrix, SVector};

/// Particle state, one Vec per attribute, boundary particles first (`0..nb`), then fluid.
/// SPHysics' names after each field.
#[derive(Debug, Clone)]
pub struct State<const D: usize> {
    /// Number of boundary particles (SPHysics: `nb`).
    pub nb: usize,
    /// Number of fixed boundary particles (SPHysics: `nbf`).
    pub nbf: usize,
    /// Positions (SPHysics: `xp`, (`yp`,) `zp`); the last component is vertical.
    pub x: Vec<SVector<f64, D>>,
    /// Velocities (SPHysics: `up`, (`vp`,) `wp`).
    pub v: Vec<SVector<f64, D>>,
    /// Density (SPHysics: `rhop`).
    pub rho: Vec<f64>,
    /// Pressure (SPHysics: `p`).
    pub p: Vec<f64>,
    /// Sound speed (SPHysics: `cs`).
    pub c: Vec<f64>,
    /// Mass (SPHysics: `pm`).
    pub m: Vec<f64>,
    /// Volume m/ρ (SPHysics: `pVol`).
    pub vol: Vec<f64>,
    /// Thermal energy (SPHysics: `TEp`).
    pub te: Vec<f64>,
    /// 1 active, 0 parked after leaving the domain (SPHysics: `iflag`).
    pub iflag: Vec<u8>,
    /// Acceleration without gravity (pair sum) (SPHysics: `ax`, `az`), then with gravity (SPHysics: `udot`).
    pub acc: Vec<SVector<f64, D>>,
    /// Density rate (SPHysics: `rdot`); with the conservative Riemann solver the mass rate
    /// d(ωρ)/dt.
    pub rdot: Vec<f64>,
    /// Volume rate dω/dt (the conservative Riemann solver only; empty otherwise).
    /// SPHysics: dω/dt of guide eq. 1.44b.
    pub wdot: Vec<f64>,
    /// Thermal-energy rate (SPHysics: `TEdot`).
    pub tedot: Vec<f64>,
    /// XSPH correction ε Σ … (SPHysics: `xcor`, `zcor`).
    pub xcor: Vec<SVector<f64, D>>,
    /// SPS stress τ/ρ² of the last force evaluation (zeros unless SPS): the momentum term's
    /// form, [`crate::solver::viscosity::Viscosity::stress`] over ρ.
    pub tau: Vec<SMatrix<f64, D, D>>,
    /// Density gradient of the last force evaluation, kept for the next one's MUSCL
    /// reconstruction (Riemann solver with TVD only; empty otherwise). SPHysics: `drhodx_CSPHo`.
    pub grad_rho: Vec<SVector<f64, D>>,
    /// Velocity gradient ∂v_i/∂x_j of the last force evaluation, for the same (empty
    /// otherwise). SPHysics: `dudx_CSPHo`, ….
    pub grad_v: Vec<SMatrix<f64, D, D>>,
}

impl<const D: usize> State<D> {
    /// Number of particles (SPHysics: `np`).
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True without particles.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// A state with the given particles (boundary first: `nb` of them, the first `nbf` fixed),
    /// volumes m/ρ, and every other attribute zero; the one place that lists the fields.
    pub fn new(
        nb: usize,
        nbf: usize,
        x: Vec<SVector<f64, D>>,
        v: Vec<SVector<f64, D>>,
        rho: Vec<f64>,
        m: Vec<f64>,
    ) -> Self {
        let n = x.len();
        State {
            nb,
            nbf,
            vol: m.iter().zip(&rho).map(|(m, r)| m / r).collect(),
            p: vec![0.0; n],
            c: vec![0.0; n],
            te: vec![0.0; n],
            iflag: vec![1; n],
            acc: vec![SVector::zeros(); n],
            rdot: vec![0.0; n],
            wdot: Vec::new(),
            tedot: vec![0.0; n],
            xcor: vec![SVector::zeros(); n],
            tau: vec![SMatrix::zeros(); n],
            grad_rho: Vec::new(),
            grad_v: Vec::new(),
            x,
            v,
            rho,
            m,
        }
    }

    /// Gravity as a vector (0, …, −g).
    pub fn gravity(g: f64) -> SVector<f64, D> {
        let mut v = SVector::zeros();
        v[D - 1] = -g;
        v
    }
}
