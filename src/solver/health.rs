//! The run's health check (docs/solver/health.md): after every step, a scan of the particles
//! and the clock for what can only mean the run has gone wrong — a non-finite position,
//! velocity, density or pressure; a fluid density far from ρ0; a time step collapsed far below
//! the initial one, or a time that no longer advances; too many fluid particles lost. A failed
//! check names the time, step, particle, field and value and the likely cause; the main loop
//! stops the run (or, when asked, goes on and says so once).

use super::step::Core;
use crate::io::options::{Algorithm, Eos};

/// The thresholds of the health check. SPHysics: none (it runs on into NaN).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// A fluid density outside ρ0 · (1 ± this) fails (Tait and Morris only; the ideal gas is
    /// free to compress). `--health-density`.
    pub density: f64,
    /// A time step below this fraction of INDAT's initial dt fails. `--health-dt`.
    pub dt_floor: f64,
    /// More than this fraction of the fluid lost fails. `--health-lost`.
    pub lost: f64,
    /// Report a failed check and go on instead of stopping. `--keep-going`.
    pub keep_going: bool,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            density: 0.3,
            dt_floor: 1e-3,
            lost: 0.05,
            keep_going: false,
        }
    }
}

/// A failed check.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnosis {
    /// What failed, with the particle, field and value when there is one.
    pub what: String,
    /// The likely cause.
    pub cause: String,
}

/// A particle's kind by its index: fixed boundary, moving boundary, or fluid.
fn kind<const D: usize>(core: &Core<D>, a: usize) -> &'static str {
    if a < core.s.nbf {
        "fixed boundary"
    } else if a < core.s.nb {
        "moving boundary"
    } else {
        "fluid"
    }
}

/// A vector's components as "x, z" (2D) or "x, y, z" (3D).
fn components<const D: usize>(v: &nalgebra::SVector<f64, D>) -> String {
    v.iter()
        .map(|c| c.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Checks the state after step `itime`, of time step `dt`, that moved the time from `before`
/// to `after` (as the run keeps it: REAL(4) unless `time-f64`). Beeman's first step has
/// dt = 0 by design (docs/solver/integrators.md §5): its time checks start at the second.
pub fn check<const D: usize>(
    core: &Core<D>,
    limits: &Limits,
    itime: u64,
    dt: f32,
    before: f64,
    after: f64,
) -> Option<Diagnosis> {
    let s = &core.s;
    for a in 0..s.len() {
        let field = if !s.x[a].iter().all(|c| c.is_finite()) {
            Some(("position", components(&s.x[a])))
        } else if !s.v[a].iter().all(|c| c.is_finite()) {
            Some(("velocity", components(&s.v[a])))
        } else if !s.rho[a].is_finite() {
            Some(("density", s.rho[a].to_string()))
        } else if !s.p[a].is_finite() {
            Some(("pressure", s.p[a].to_string()))
        } else {
            None
        };
        if let Some((f, v)) = field {
            return Some(Diagnosis {
                what: format!(
                    "particle {} ({}) has a non-finite {f} ({v})",
                    a + 1,
                    kind(core, a)
                ),
                cause: cause(core, dt),
            });
        }
    }
    let cfg = &core.cfg;
    if cfg.eos != Eos::IdealGas {
        let (lo, hi) = (
            cfg.rho0 * (1.0 - limits.density),
            cfg.rho0 * (1.0 + limits.density),
        );
        for a in core.fluid() {
            let r = s.rho[a];
            if s.iflag[a] == 1 && !(lo..=hi).contains(&r) {
                return Some(Diagnosis {
                    what: format!(
                        "particle {} (fluid) has density {r:.6} outside ρ0 ± {:.0} % ({lo:.1} to {hi:.1})",
                        a + 1,
                        100.0 * limits.density
                    ),
                    cause: cause(core, dt),
                });
            }
        }
    }
    if core.cfg.algorithm == Algorithm::Beeman && itime <= 1 {
        return None;
    }
    // Also true when either time is NaN.
    if after.partial_cmp(&before) != Some(std::cmp::Ordering::Greater) {
        return Some(Diagnosis {
            what: format!("the time does not advance (t = {before} s, dt = {dt:e} s)"),
            cause: if dt > 0.0 {
                "dt is below the REAL(4) resolution of t, as SPHysics keeps the time: rerun \
                 with `--fix time-f64`"
                    .into()
            } else {
                "the time step is zero".into()
            },
        });
    }
    let floor = f64::from(cfg.dt) * limits.dt_floor;
    if f64::from(dt) < floor {
        return Some(Diagnosis {
            what: format!(
                "the time step collapsed to {dt:e} s, below {:e} of the initial {:e} s",
                limits.dt_floor, cfg.dt
            ),
            cause: cause(core, dt),
        });
    }
    let fluid = core.fluid().len();
    let lost = core.domain.lost;
    if fluid > 0 && lost as f64 > limits.lost * fluid as f64 {
        let (floor_n, side_n) = (core.domain.lost_floor, lost - core.domain.lost_floor);
        return Some(Diagnosis {
            what: format!(
                "{lost} of {fluid} fluid particles left the domain (more than {:.1} %){}",
                100.0 * limits.lost,
                core.domain
                    .last_lost
                    .map_or(String::new(), |(a, x, floor)| format!(
                        "; the last, particle {} (fluid), left through the {} at ({})",
                        a + 1,
                        if floor { "floor" } else { "side" },
                        x.iter()
                            .map(|c| format!("{c:.6}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
            ),
            cause: if floor_n >= side_n {
                format!(
                    "particles left through the floor ({floor_n} through the floor, {side_n} \
                     through the sides): {}",
                    cause(core, dt)
                )
            } else {
                format!(
                    "particles left through the sides ({side_n} through the sides, {floor_n} \
                     through the floor): a container too small for the flow, or {}",
                    cause(core, dt)
                )
            },
        });
    }
    None
}

/// The likely cause of a state gone wrong, from the case's settings: a sound speed too low
/// for the depth, a CFL number or fixed time step too large, else the state's own divergence.
pub fn cause<const D: usize>(core: &Core<D>, dt: f32) -> String {
    let cfg = &core.cfg;
    let d = &cfg.indat;
    let g = f64::from(crate::constants::G);
    let h_swl = f64::from(d.h_swl);
    let c0 = cfg.cs0();
    // 9.9 rather than 10: the recommended minimum coefficient itself, less REAL(4) rounding.
    if cfg.eos != Eos::IdealGas && h_swl > 0.0 && c0 < 9.9 * (g * h_swl).sqrt() {
        return format!(
            "the sound speed is too low for this depth: c0 = {c0:.3} m/s is below 10 √(g h_SWL) \
             = {:.3} m/s (coefficient of sound {:.3}; SPHysics recommends 10–40)",
            10.0 * (g * h_swl).sqrt(),
            c0 / (g * h_swl).sqrt()
        );
    }
    if cfg.variable_dt && cfg.cfl > 0.5 {
        // INDAT holds it in REAL(4): shown as written there (1.2, not 1.2000000476837158).
        return format!("the CFL number is too large ({} > 0.5)", cfg.cfl as f32);
    }
    let (dt1, dt2) = core.dt_limits();
    let limit = 0.5 * dt1.min(dt2);
    if !cfg.variable_dt && f64::from(dt) > limit {
        return format!(
            "the fixed time step {dt:e} s is above the stability limit (about {limit:.3e} s: \
             0.5 min(√(h/|a|), h/(c + h visc)))"
        );
    }
    "the state diverged: check the spacing, viscosity and boundaries of the case".into()
}
