//! The constants SPHysicsgen derives from the answers (ρ0, γ, B, the spacing, the mass
//! normalisation) and what they give each particle: the hydrostatic density and pressure and
//! the fluid mass, and the boundary particles' density, pressure and mass (SPHysicsgen
//! `p_boundaries` / `correct_p_boundaries`, `docs/generator.md §5`).

use super::fill::FilledRegion;
use super::{unsupported, Builder};
use crate::case::Case;
use crate::constants::G;
use crate::error::Result;
use crate::io::Dim;

/// Constants derived from the answers, as SPHysicsgen computes them.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Consts {
    pub dim: Dim,
    pub rho0: f32,
    pub gamma: f32,
    pub expont: f32,
    pub b: f32,
    pub d: [f64; 3],
    pub h_swl: f32,
    /// 1 (SC) or 0.5 (BCC). SPHysics: `vnorm_mass`.
    pub vnorm_mass: f32,
    pub bc: i32,
    /// The case's [`Case::wall_mass`]: 1 gives the fixed DBC particles the fluid's mass.
    pub wall_mass: i32,
    pub lattice: i32,
}

impl Consts {
    /// The constants of `case` (an error for the external geometry, whose spacing is in
    /// INI_POS_VEL).
    pub fn of(case: &Case) -> Result<Self> {
        let dim = case.dim;
        let (rho0, gamma) = if case.eos == 2 {
            (1.0f32, 1.4f32)
        } else {
            (1000.0f32, 7.0f32)
        };
        let coef = if case.eos == 2 {
            0.0f32
        } else {
            case.coef_sound as f32
        };
        let h_swl = case.h_swl as f32;
        let b = coef * coef * rho0 * G * h_swl / 7.0;
        let d = case
            .geometry
            .spacing()
            .ok_or_else(|| unsupported(case, "the external geometry (INI_POS_VEL)"))?;
        Ok(Consts {
            dim,
            rho0,
            gamma,
            expont: 1.0 / gamma,
            b,
            d,
            h_swl,
            vnorm_mass: if case.lattice == 2 { 0.5 } else { 1.0 },
            bc: case.bc,
            wall_mass: case.wall_mass,
            lattice: case.lattice,
        })
    }

    /// dx·dz (2D) or dx·dy·dz (3D), in f64.
    pub fn cell_volume(&self) -> f64 {
        match self.dim {
            Dim::Two => self.d[0] * self.d[2],
            Dim::Three => self.d[0] * self.d[1] * self.d[2],
        }
    }

    /// Hydrostatic fluid density below the level `zmax`. SPHysics: `pressure`.
    pub fn hydrostatic(&self, zmax: f64, z: f64) -> (f32, f32) {
        let t = f64::from(self.rho0 * G) * (zmax - z) / f64::from(self.b);
        let rho = (f64::from(self.rho0) * (1.0 + t).powf(f64::from(self.expont))) as f32;
        let q = rho / self.rho0;
        let q_gamma = if self.dim == Dim::Three {
            // The real SPHysicsgen_3D output was built by an older gfortran whose REAL(4)
            // power is exp(γ·log q) in single precision: it shows in one z level of the
            // case-5 IPART (p = 0.26119265E+04 at z = 0.03375, where a correctly rounded
            // power gives 0.26119216E+04).
            let lg = f64::from(q).ln() as f32;
            f64::from(self.gamma * lg).exp() as f32
        } else {
            q.powf(self.gamma)
        };
        let p = self.b * (q_gamma - 1.0);
        (rho, p)
    }

    /// Fluid mass for density `rho`: vnorm_mass·ρ·dx·dz (·dy in 3D).
    pub fn fluid_mass(&self, rho: f32) -> f32 {
        let mut m = f64::from(self.vnorm_mass * rho) * self.d[0];
        if self.dim == Dim::Three {
            m *= self.d[1];
        }
        (m * self.d[2]) as f32
    }
}

/// SPHysics `p_boundaries` / `correct_p_boundaries`: boundary density, pressure and mass.
pub(super) fn boundary_density(
    bld: &mut Builder,
    c: &Consts,
    nb: usize,
    nbfm: usize,
    correct: bool,
    last: Option<&FilledRegion>,
) {
    // SPHysicsgen stores dx·dz (dx·dy·dz) in a REAL(4) before multiplying (the 3D case-5
    // masses, 0.56953127E-02, show it).
    let vol = f64::from(c.cell_volume() as f32);
    for i in 0..nb {
        let mut rho = c.rho0;
        let mut p = 0.0f32;
        if correct {
            if let Some(r) = last {
                let x = bld.pos[i];
                let inside = (0..3).all(|a| {
                    (c.dim == Dim::Two && a == 1) || (x[a] >= r.min[a] && x[a] <= r.max[a])
                });
                if inside {
                    (rho, p) = c.hydrostatic(r.max[2], x[2]);
                }
            }
        }
        // SPHysicsgen halves the fixed DBC particles' mass; bc 12 and 13 of the rough flume
        // (Case::wall_mass) keep the fluid's.
        let factor = if c.bc == 2 && i < nbfm && c.wall_mass == 0 {
            0.5
        } else {
            1.0
        };
        bld.rho[i] = rho;
        bld.p[i] = p;
        bld.m[i] = (factor * f64::from(rho) * vol) as f32;
    }
}
