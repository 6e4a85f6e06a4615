//! Riemann-solver pair terms (docs/solver/riemann.md): the non-conservative formulation after
//! Parshikov, in which a fluid–fluid pair's pressure sum and velocities are replaced by the
//! star state of a one-dimensional Riemann problem along the line of centres, optionally
//! with a MUSCL reconstruction of the two states from the previous force evaluation's
//! gradients through the β-minmod limiter. SPHysics: `iRiemannSolver` = 2,
//! `approx_RiemannSolver_NonConservative_2D`, `limiter_betaMinMod_2D`, and the
//! `celij/self_BC_Monaghan_Riemann` pair routines (repulsive walls only: with dynamic
//! boundaries SPHysics compiles the ordinary pair routines, so the option has no effect).

use super::boundary::Model;

/// Repulsive walls with the Parshikov (non-conservative) Riemann solver in fluid–fluid pairs.
/// SPHysics: `iBC` = 1, `iRiemannSolver` = 2.
pub struct Parshikov;

impl Model for Parshikov {
    const REPULSIVE: bool = true;
    const PARSHIKOV: bool = true;
}

/// The constants of the Riemann star state, from INDAT. SPHysics: `B`, `rho0`, `gamma`,
/// `cs0`, `iTVD`, `beta_lim`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RiemannConsts {
    /// Tait stiffness B (Pa). SPHysics: `B`.
    pub b: f64,
    /// Reference density. SPHysics: `rho0`.
    pub rho0: f64,
    /// Tait exponent (integer, as the EoS rounds it). SPHysics: `i_gamma`.
    pub gamma: i32,
    /// Reference sound speed. SPHysics: `cs0`.
    pub cs0: f64,
    /// MUSCL reconstruction with the limiter. SPHysics: `iTVD`.
    pub tvd: bool,
    /// The limiter's β (1 = minmod, 2 = superbee). SPHysics: `beta_lim`.
    pub beta: f64,
    /// The Tait two-rarefaction star state (true) or the acoustic one (Morris, ideal gas).
    pub tait: bool,
}

/// One side of a pair's Riemann problem: density, velocity along the line of centres,
/// pressure and sound speed.
#[derive(Debug, Clone, Copy)]
pub struct Side {
    /// Density.
    pub rho: f64,
    /// Velocity along the line from a to b.
    pub u: f64,
    /// Pressure.
    pub p: f64,
    /// Sound speed.
    pub c: f64,
}

/// The β-minmod limited half-jump of a reconstruction from the two one-sided half-jumps
/// `da` = ½ ∇φ_a·(x_b − x_a) and `db` = ½ ∇φ_b·(x_b − x_a) (both measured from a towards b),
/// capped at half the jump `jump` = φ_b − φ_a so that the reconstructed states
/// φ_L = φ_a + Δ and φ_R = φ_b − Δ stay between the particle values (guide eqs. 1.49–1.51).
#[inline(always)]
pub fn limited(da: f64, db: f64, beta: f64, jump: f64) -> f64 {
    let l = if db > 0.0 {
        0.0f64.max((beta * da).min(db)).max(da.min(beta * db))
    } else if db < 0.0 {
        0.0f64.min((beta * da).max(db)).min(da.max(beta * db))
    } else {
        0.0
    };
    let cap = 0.5 * jump.abs();
    l.clamp(-cap, cap)
}

/// The star state (u*, P*) of the Riemann problem between the left state `l` (particle a)
/// and the right state `r` (particle b) (docs/solver/riemann.md §1).
#[inline(always)]
pub fn star(l: Side, r: Side, k: &RiemannConsts) -> (f64, f64) {
    if k.tait {
        let g1 = f64::from(k.gamma - 1);
        let u = 0.5 * (l.u + r.u) + (l.c - r.c) / g1;
        let c = (0.5 * (l.c + r.c) + 0.25 * g1 * (l.u - r.u)).max(0.0);
        let rho = k.rho0 * (c / k.cs0).cbrt();
        (u, k.b * ((rho / k.rho0).powi(k.gamma) - 1.0))
    } else {
        let (zl, zr) = (l.rho * l.c, r.rho * r.c);
        let z = zl + zr;
        if z <= 0.0 {
            return (0.5 * (l.u + r.u), 0.5 * (l.p + r.p));
        }
        (
            (zl * l.u + zr * r.u + l.p - r.p) / z,
            (zr * l.p + zl * r.p - zl * zr * (r.u - l.u)) / z,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tait() -> RiemannConsts {
        let (b, rho0, gamma) = (630642.875, 1000.0, 7);
        RiemannConsts {
            b,
            rho0,
            gamma,
            cs0: (7.0 * b / rho0).sqrt(),
            tvd: true,
            beta: 1.3,
            tait: true,
        }
    }

    fn side(rho: f64, u: f64, k: &RiemannConsts) -> Side {
        let q = rho / k.rho0;
        Side {
            rho,
            u,
            p: k.b * (q.powi(k.gamma) - 1.0),
            c: k.cs0 * q * q * q,
        }
    }

    #[test]
    fn equal_states_give_their_own_velocity_and_pressure() {
        let k = tait();
        let s = side(1003.0, 0.2, &k);
        let (u, p) = star(s, s, &k);
        assert!((u - 0.2).abs() < 1e-12, "{u}");
        assert!(
            (p - s.p).abs() < 1e-6 * s.p.abs().max(1.0),
            "{p} vs {}",
            s.p
        );
    }

    #[test]
    fn approaching_states_raise_the_pressure_and_receding_ones_lower_it() {
        let k = tait();
        let (a, b) = (side(1000.0, 0.5, &k), side(1000.0, -0.5, &k));
        let (u, p) = star(a, b, &k);
        assert!(u.abs() < 1e-12 && p > 0.0, "{u} {p}");
        let (_, q) = star(b, a, &k);
        assert!(q < 0.0, "{q}");
        // Symmetric in the exchange of sides with the velocities reversed.
        let (u2, p2) = star(side(1001.0, 0.1, &k), side(1000.0, 0.0, &k), &k);
        let (u3, p3) = star(side(1000.0, 0.0, &k), side(1001.0, -0.1, &k), &k);
        assert!(
            (u2 + u3).abs() < 1e-12 && (p2 - p3).abs() < 1e-9,
            "{u2} {u3} {p2} {p3}"
        );
    }

    #[test]
    fn the_limiter_keeps_reconstructions_between_the_particle_values() {
        // Same-sign slopes: the β-minmod value, within half the jump.
        assert_eq!(limited(0.1, 0.2, 1.0, 1.0), 0.1);
        assert!((limited(0.1, 0.2, 1.5, 1.0) - 0.15).abs() < 1e-15);
        // Opposite signs: no reconstruction.
        assert_eq!(limited(-0.1, 0.2, 1.3, 1.0), 0.0);
        assert_eq!(limited(0.1, -0.2, 1.3, 1.0), 0.0);
        // Capped at half the jump.
        assert_eq!(limited(0.4, 0.5, 1.0, 0.2), 0.1);
    }
}
