//! Equations of state (docs/solver/eos.md). SPHysics: `i_EoS` and its `EoS_*` routines.

use super::State;

/// Pressure and sound speed from density (and thermal energy).
pub trait Eos: Copy + Send + Sync + 'static {
    /// (p, c) for density `rho` and thermal energy `te`.
    fn pc(&self, rho: f64, te: f64) -> (f64, f64);
}

/// Tait: p = B((ρ/ρ0)^γ − 1) with integer γ, c = c0 (ρ/ρ0)^3. SPHysics: `i_EoS` = 1.
#[derive(Debug, Clone, Copy)]
pub struct Tait {
    /// SPHysics: `B`.
    pub b: f64,
    /// SPHysics: `rho0`.
    pub rho0: f64,
    /// SPHysics: `i_gamma` = nint(gamma).
    pub gamma: i32,
    /// SPHysics: `cs0` = √(γB/ρ0).
    pub cs0: f64,
}

impl Eos for Tait {
    #[inline(always)]
    fn pc(&self, rho: f64, _te: f64) -> (f64, f64) {
        let q = rho / self.rho0;
        (self.b * (q.powi(self.gamma) - 1.0), self.cs0 * q * q * q)
    }
}

/// Morris: p = c0²(ρ − ρ0), c = c0. SPHysics: `i_EoS` = 3 (the original leaves c0 = 0, so
/// p ≡ 0: the `morris-sound-speed` fix gives it c0 = √(γB/ρ0)).
#[derive(Debug, Clone, Copy)]
pub struct Morris {
    /// SPHysics: `cs0`.
    pub cs0: f64,
    /// SPHysics: `rho0`.
    pub rho0: f64,
}

impl Eos for Morris {
    #[inline(always)]
    fn pc(&self, rho: f64, _te: f64) -> (f64, f64) {
        (self.cs0 * self.cs0 * (rho - self.rho0), self.cs0)
    }
}

/// Ideal gas: p = ρ(γ − 1)e, c = √(γp/ρ). SPHysics: `i_EoS` = 2.
#[derive(Debug, Clone, Copy)]
pub struct IdealGas {
    /// SPHysics: `gamma` (1.4).
    pub gamma: f64,
}

impl Eos for IdealGas {
    #[inline(always)]
    fn pc(&self, rho: f64, te: f64) -> (f64, f64) {
        let p = rho * (self.gamma - 1.0) * te;
        let c = if rho > 0.0 && p > 0.0 {
            (self.gamma * p / rho).sqrt()
        } else {
            0.0
        };
        (p, c)
    }
}

/// The equation of state of a run, matched once per particle pass. SPHysics: `i_EoS`.
#[derive(Debug, Clone, Copy)]
pub enum EosModel {
    /// Tait.
    Tait(Tait),
    /// Morris (with the `morris-sound-speed` fix).
    Morris(Morris),
    /// Ideal gas (with the `ideal-gas-te0` fix).
    IdealGas(IdealGas),
}

impl EosModel {
    /// The model of a run: c0 = √(γB/ρ0), the Tait exponent rounded as SPHysics does.
    pub fn of(cfg: &crate::solver::config::RunConfig) -> Self {
        let cs0 = cfg.cs0();
        match cfg.eos {
            crate::io::options::Eos::Tait => Self::Tait(Tait {
                b: cfg.b,
                rho0: cfg.rho0,
                gamma: cfg.tait_gamma(),
                cs0,
            }),
            crate::io::options::Eos::Morris => Self::Morris(Morris {
                cs0,
                rho0: cfg.rho0,
            }),
            crate::io::options::Eos::IdealGas => Self::IdealGas(IdealGas { gamma: cfg.gamma }),
        }
    }

    /// Sets p and c of the particles in `range` from their density and thermal energy.
    pub fn apply<const D: usize>(&self, s: &mut State<D>, range: std::ops::Range<usize>) {
        fn go<E: Eos, const D: usize>(e: &E, s: &mut State<D>, r: std::ops::Range<usize>) {
            for a in r {
                let (p, c) = e.pc(s.rho[a], s.te[a]);
                s.p[a] = p;
                s.c[a] = c;
            }
        }
        match self {
            Self::Tait(e) => go(e, s, range),
            Self::Morris(e) => go(e, s, range),
            Self::IdealGas(e) => go(e, s, range),
        }
    }
}
