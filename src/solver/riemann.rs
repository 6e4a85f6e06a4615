//! Riemann-solver pair terms (docs/solver/riemann.md): the non-conservative formulation after
//! Parshikov, in which a fluid–fluid pair's pressure sum and velocities are replaced by the
//! star state of a one-dimensional Riemann problem along the line of centres, optionally
//! with a MUSCL reconstruction of the two states from the previous force evaluation's
//! gradients through the β-minmod limiter. SPHysics: `iRiemannSolver` = 2,
//! `approx_RiemannSolver_NonConservative_2D`, `limiter_betaMinMod_2D`, and the
//! `celij/self_BC_Monaghan_Riemann` pair routines (repulsive walls only: with dynamic
//! boundaries SPHysics compiles the ordinary pair routines, so the option has no effect).
//! And the conservative formulation after Vila: the HLLC solution of the same problem
//! sampled on the interface moving with the pair's mean velocity gives the mass and
//! momentum fluxes between the pair ([`hllc`]). SPHysics: `iRiemannSolver` = 1,
//! `approx_RiemannSolver_Conservative_2D`.

use super::boundary::Model;

/// Repulsive walls with the Parshikov (non-conservative) Riemann solver in fluid–fluid pairs.
/// SPHysics: `iBC` = 1, `iRiemannSolver` = 2.
pub struct Parshikov;

impl Model for Parshikov {
    const REPULSIVE: bool = true;
    const PARSHIKOV: bool = true;
}

/// Repulsive walls with the Vila (conservative) Riemann solver in fluid–fluid pairs: the
/// pass gives mass, volume and momentum rates of the conserved variables
/// (docs/solver/riemann.md §3). SPHysics: `iBC` = 1, `iRiemannSolver` = 1.
pub struct Vila;

impl Model for Vila {
    const REPULSIVE: bool = true;
    const VILA: bool = true;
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
    let (u, p, _) = star_rho(l, r, k);
    (u, p)
}

/// [`star`] with the star density ρ* of the Tait estimate (0 for the acoustic one, which
/// has none).
#[inline(always)]
fn star_rho(l: Side, r: Side, k: &RiemannConsts) -> (f64, f64, f64) {
    if k.tait {
        let g1 = f64::from(k.gamma - 1);
        let u = 0.5 * (l.u + r.u) + (l.c - r.c) / g1;
        let c = (0.5 * (l.c + r.c) + 0.25 * g1 * (l.u - r.u)).max(0.0);
        let rho = k.rho0 * (c / k.cs0).cbrt();
        (u, k.b * ((rho / k.rho0).powi(k.gamma) - 1.0), rho)
    } else {
        let (zl, zr) = (l.rho * l.c, r.rho * r.c);
        let z = zl + zr;
        if z <= 0.0 {
            return (0.5 * (l.u + r.u), 0.5 * (l.p + r.p), 0.0);
        }
        (
            (zl * l.u + zr * r.u + l.p - r.p) / z,
            (zr * l.p + zl * r.p - zl * zr * (r.u - l.u)) / z,
            0.0,
        )
    }
}

/// What the HLLC solution holds on the interface: density, velocity along the line,
/// pressure, and whether the state is the left side's (its tangential velocity is then
/// particle a's, else b's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// ρ_A.
    pub rho: f64,
    /// The velocity along the line from a to b.
    pub u: f64,
    /// p_A.
    pub p: f64,
    /// The left (a) side's state.
    pub left: bool,
}

/// The HLLC solution of the problem between `l` and `r` sampled at x/t = `xi` (the
/// interface's own velocity along the line): the star state (u*, P*, ρ*) of [`star`], the
/// wave speeds S_L = u_L − c_L q_L, S_R = u_R + c_R q_R with q_K = 1 for a rarefaction and
/// √(ρ*/ρ_K · (P* − P_K)/((ρ* − ρ_K) c_K²)) for a shock (Tait; 1 for the acoustic estimate),
/// and the star densities ρ_K (S_K − u_K)/(S_K − u*) (guide eqs. 1.45–1.48;
/// docs/solver/riemann.md §3). Seen from b (sides and velocities mirrored) it is the same
/// state, so the pair's fluxes cancel.
#[inline(always)]
pub fn hllc(l: Side, r: Side, xi: f64, k: &RiemannConsts) -> Sample {
    let (us, ps, rs) = star_rho(l, r, k);
    let q = |s: &Side| {
        if ps <= s.p || rs <= s.rho || s.c <= 0.0 {
            1.0
        } else {
            (rs / s.rho * (ps - s.p) / ((rs - s.rho) * s.c * s.c)).sqrt()
        }
    };
    let sl = l.u - l.c * q(&l);
    let sr = r.u + r.c * q(&r);
    let star_side = |s: &Side, sk: f64| {
        let den = sk - us;
        if den == 0.0 {
            s.rho
        } else {
            s.rho * (sk - s.u) / den
        }
    };
    if xi <= sl {
        Sample {
            rho: l.rho,
            u: l.u,
            p: l.p,
            left: true,
        }
    } else if xi <= us {
        Sample {
            rho: star_side(&l, sl),
            u: us,
            p: ps,
            left: true,
        }
    } else if xi < sr {
        Sample {
            rho: star_side(&r, sr),
            u: us,
            p: ps,
            left: false,
        }
    } else {
        Sample {
            rho: r.rho,
            u: r.u,
            p: r.p,
            left: false,
        }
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
    fn hllc_is_the_same_state_seen_from_either_side() {
        let k = tait();
        let (a, b) = (side(1002.0, 0.3, &k), side(1000.5, -0.1, &k));
        let xi = 0.5 * (a.u + b.u);
        let s = hllc(a, b, xi, &k);
        let mirror = |x: Side| Side { u: -x.u, ..x };
        let t = hllc(mirror(b), mirror(a), -xi, &k);
        assert!(s.left != t.left, "{s:?} {t:?}");
        assert!(
            (s.rho - t.rho).abs() < 1e-9 && (s.u + t.u).abs() < 1e-12,
            "{s:?} {t:?}"
        );
        assert!((s.p - t.p).abs() < 1e-6, "{s:?} {t:?}");
        // Subsonic: the interface lies in the star region, denser than either side when
        // the two approach.
        assert!(s.rho > a.rho.max(b.rho) && s.u == star(a, b, &k).0, "{s:?}");
    }

    #[test]
    fn hllc_of_equal_states_carries_no_mass_through_the_moving_interface() {
        let k = tait();
        let a = side(1001.0, 0.25, &k);
        let s = hllc(a, a, a.u, &k);
        assert!(
            (s.u - a.u).abs() < 1e-12 && (s.rho - a.rho).abs() < 1e-9,
            "{s:?}"
        );
        // Supersonic interface speed: the upwind state itself.
        let t = hllc(a, side(1000.0, 0.0, &k), -1e3, &k);
        assert_eq!((t.rho, t.u, t.left), (a.rho, a.u, true));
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
