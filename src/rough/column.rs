//! The flume model reduced to one vertical column (the 1D check of docs/rough-channel.md §8): the
//! middle zone of a uniform, infinitely wide open channel, discretised on the particle
//! lattice. It gives the model's own steady profile and bulk velocity for a case (the
//! equilibrium a 3D run relaxes towards, less the side walls' share of the resistance) and the
//! transient from any initial profile, in milliseconds instead of hours.
//!
//! Layers j = 1..N at z_j = j dx (the fluid lattice), U_0 = 0 at the datum (the DBC bed's top
//! layer), no stress above the top layer. Between layers j and j + 1 the kinematic shear
//! stress is τ/ρ = (ν + l² |G|) G with G = (U_{j+1} − U_j)/dx and l = κ z √(1 − z/H) at the
//! interface (the middle-zone length of docs/rough-channel.md §3.2, where ½(l_x² + l_z²) = l_b²); each layer of
//! thickness dx is driven by g_x and slowed by the roughness drag ½ C_d a_f(z_j) U_j |U_j|,
//! with a_f sampled as the run samples it ([`Roughness::particle_density`]).
//!
//! SPHysics: none (sphysics-rs's flume diagnostics).

use super::roughness::Roughness;
use crate::io::indat::{Indat, RoughChannel};

/// One column of the flume model at the lattice spacing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Column {
    /// Lattice spacing dx (m).
    pub dx: f64,
    /// Fluid layers N (the top layer at z = N dx).
    pub layers: usize,
    /// Depth H in the free-surface damping F_s (m).
    pub depth: f64,
    /// Driving acceleration g sin θ (m/s²).
    pub drive: f64,
    /// Laminar kinematic viscosity ν (m²/s).
    pub nu: f64,
    /// κ of the mixing length.
    pub kappa: f64,
    /// The bed's roughness drag (None: a smooth bed, the DBC plane only).
    pub roughness: Option<Roughness>,
}

/// Where the resistance of a steady column goes.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// U_j of layers 1..N (m/s).
    pub u: Vec<f64>,
    /// Bulk velocity: the layers' mean, as `sphysics stats` averages the fluid (m/s).
    pub u_bulk: f64,
    /// Share of the drive the roughness drag carries (the rest is the stress on the datum).
    pub drag_share: f64,
}

impl Column {
    /// The column of a run's INDAT and its rough-channel block: the lattice spacing, the
    /// layers of the depth, the drive g_x of the tilted gravity, ν, κ and the roughness.
    pub fn of_run(d: &Indat, r: &RoughChannel) -> Self {
        let layers = (r.depth / d.dx).round().max(0.0) as usize;
        Self::of_channel(d.dx, layers, f64::from(d.viscos_val), r)
    }

    /// The column of a rough-channel block at spacing `dx` with `layers` fluid layers and
    /// laminar viscosity `nu` (the generator's developed start builds it before INDAT exists).
    pub fn of_channel(dx: f64, layers: usize, nu: f64, r: &RoughChannel) -> Self {
        Self {
            dx,
            layers,
            depth: r.depth,
            drive: r.gravity[0],
            nu,
            kappa: r.kappa,
            roughness: Roughness::of(r, dx),
        }
    }

    /// The same column with drag coefficient `c_d`.
    pub fn with_c_d(&self, c_d: f64) -> Self {
        Self {
            roughness: self.roughness.map(|r| Roughness { c_d, ..r }),
            ..*self
        }
    }

    /// The C_d whose steady bulk velocity is `u_bulk` (bisection over 0.01–20; `None` when
    /// the column has no roughness or the target is out of that range).
    pub fn c_d_for(&self, u_bulk: f64) -> Option<f64> {
        self.roughness?;
        let ub = |c: f64| self.with_c_d(c).steady().map(|e| e.u_bulk);
        let (mut lo, mut hi) = (0.01, 20.0);
        if ub(lo)? < u_bulk || ub(hi)? > u_bulk {
            return None;
        }
        for _ in 0..60 {
            let mid = (lo * hi).sqrt();
            if ub(mid)? > u_bulk {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some((lo * hi).sqrt())
    }

    /// Mixing length at height `z`: κ z √(1 − z/H), zero at and outside the bed and surface.
    pub fn length(&self, z: f64) -> f64 {
        if z <= 0.0 || z >= self.depth {
            return 0.0;
        }
        self.kappa * z * (1.0 - z / self.depth).sqrt()
    }

    /// Drag deceleration ½ C_d a_f U|U| of layer `j` (1-based) at speed `u`.
    pub fn drag(&self, j: usize, u: f64) -> f64 {
        self.roughness.map_or(0.0, |r| {
            0.5 * r.c_d * r.particle_density(j as f64 * self.dx) * u * u.abs()
        })
    }

    /// Kinematic stress at the interface above layer `j` (0 = the datum) for gradient `g`.
    fn stress(&self, j: usize, g: f64) -> f64 {
        let l = self.length((j as f64 + 0.5) * self.dx);
        (self.nu + l * l * g.abs()) * g
    }

    /// The gradient whose stress is `tau` at the interface above layer `j`: the positive root
    /// of (ν + l²|G|) G = τ, with the sign of τ.
    fn gradient(&self, j: usize, tau: f64) -> f64 {
        let l = self.length((j as f64 + 0.5) * self.dx);
        let a = tau.abs();
        let g = if l > 0.0 {
            2.0 * a / (self.nu + (self.nu * self.nu + 4.0 * l * l * a).sqrt())
        } else if self.nu > 0.0 {
            a / self.nu
        } else {
            0.0
        };
        g.copysign(tau)
    }

    /// U_0 obtained by integrating the steady balance down from a top-layer speed `top`:
    /// τ below layer j = Σ_{i ≥ j} dx (g_x − drag_i), then U_{j−1} = U_j − dx G(τ).
    fn shoot(&self, top: f64, u: &mut [f64]) -> f64 {
        let n = self.layers;
        u[n - 1] = top;
        let mut tau = 0.0;
        let mut below = top;
        for j in (1..=n).rev() {
            tau += self.dx * (self.drive - self.drag(j, u[j - 1]));
            below = u[j - 1] - self.dx * self.gradient(j - 1, tau);
            if j >= 2 {
                u[j - 2] = below;
            }
        }
        below
    }

    /// The steady profile with U_0 = 0 (bisection on the top layer's speed; U_0 grows with
    /// it). `None` when there is no layer or no drive.
    pub fn steady(&self) -> Option<Equilibrium> {
        if self.layers == 0 || self.drive <= 0.0 || self.dx <= 0.0 {
            return None;
        }
        let mut u = vec![0.0; self.layers];
        let (mut lo, mut hi) = (0.0, 1.0);
        while self.shoot(hi, &mut u) < 0.0 {
            hi *= 2.0;
            if hi > 1e3 {
                return None;
            }
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.shoot(mid, &mut u) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        self.shoot(0.5 * (lo + hi), &mut u);
        let drag: f64 = (1..=self.layers).map(|j| self.drag(j, u[j - 1])).sum();
        Some(Equilibrium {
            u_bulk: mean(&u),
            drag_share: drag / (self.drive * self.layers as f64),
            u,
        })
    }

    /// dU_j/dt of every layer: drive + stress divergence − drag.
    pub fn rates(&self, u: &[f64], out: &mut [f64]) {
        let n = u.len().min(self.layers);
        let mut below = self.stress(0, u[0] / self.dx);
        for j in 1..=n {
            let above = if j < n {
                self.stress(j, (u[j] - u[j - 1]) / self.dx)
            } else {
                0.0
            };
            out[j - 1] = self.drive + (above - below) / self.dx - self.drag(j, u[j - 1]);
            below = above;
        }
    }

    /// Largest stable explicit step for profile `u` (a quarter of dx²/(2 ν_eff), ν_eff the
    /// largest tangent viscosity ν + 2 l² |G|).
    fn stable_dt(&self, u: &[f64]) -> f64 {
        let mut nu_max = self.nu;
        let mut prev = 0.0;
        for (j, &uj) in u.iter().enumerate() {
            let l = self.length((j as f64 + 0.5) * self.dx);
            nu_max = nu_max.max(self.nu + 2.0 * l * l * ((uj - prev) / self.dx).abs());
            prev = uj;
        }
        0.125 * self.dx * self.dx / nu_max.max(1e-12)
    }

    /// Marches `u` (layers 1..N) to time `t_end` with explicit midpoint steps; calls
    /// `sample(t, u)` at t = 0 and every `every` seconds.
    pub fn march(
        &self,
        u: &mut [f64],
        t_end: f64,
        every: f64,
        mut sample: impl FnMut(f64, &[f64]),
    ) {
        let n = u.len();
        let (mut k1, mut mid) = (vec![0.0; n], vec![0.0; n]);
        let mut t = 0.0;
        let mut next = 0.0;
        while t < t_end - 1e-12 {
            if t >= next - 1e-12 {
                sample(t, u);
                next += every;
            }
            let dt = self.stable_dt(u).min(next - t).min(t_end - t).max(1e-9);
            self.rates(u, &mut k1);
            for j in 0..n {
                mid[j] = u[j] + 0.5 * dt * k1[j];
            }
            self.rates(&mid, &mut k1);
            for j in 0..n {
                u[j] += dt * k1[j];
            }
            t += dt;
        }
        sample(t, u);
    }

    /// Resistance of profile `u` as a share of the drive: (datum stress + Σ drag dx) / (g_x N dx).
    pub fn resistance(&self, u: &[f64]) -> f64 {
        let bed = self.stress(0, u[0] / self.dx);
        let drag: f64 = (1..=u.len()).map(|j| self.drag(j, u[j - 1])).sum::<f64>() * self.dx;
        (bed + drag) / (self.drive * u.len() as f64 * self.dx)
    }
}

/// Mean of a profile (the bulk velocity of equal layers).
pub fn mean(u: &[f64]) -> f64 {
    u.iter().sum::<f64>() / u.len().max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rough::roughness::DragVariant;

    fn condition(n: usize) -> Column {
        // Table 1 via docs/rough-channel.md §5.2 at the paper's dx.
        let (dx, h, s0, hd) = match n {
            1 => (0.0015, 0.044, 0.004, 0.008),
            2 => (0.0015, 0.054, 0.004, 0.008),
            3 => (0.0025, 0.072, 0.003, 0.006),
            _ => (0.0025, 0.102, 0.002, 0.006),
        };
        Column {
            dx,
            layers: (h / dx).round() as usize,
            depth: h,
            drive: 9.81 * f64::atan(s0).sin(),
            nu: 1e-6,
            kappa: 0.4,
            roughness: Some(Roughness {
                diameter: 0.025,
                h_d: hd,
                c_d: 0.45,
                k: 1.9,
                variant: DragVariant::default(),
                cell: dx,
                profile: false,
            }),
        }
    }

    #[test]
    fn steady_profile_balances_and_reproduces_the_spec_1d_check() {
        // docs/rough-channel.md §8: at C_d = 0.45 the column gives Ū ≈ 0.31 / 0.37 / 0.43 / 0.46 m/s, and the C_d
        // that gives Table 1's Ū (0.28 / 0.35 / 0.36 / 0.43) is 0.74 / 0.63 / 1.80 / 0.77. The
        // spec does not give its discretisation; ours lands within 0.01 m/s and 12 %.
        for (n, want, measured, cd) in [
            (1, 0.31, 0.28, 0.74),
            (2, 0.37, 0.35, 0.63),
            (3, 0.43, 0.36, 1.80),
            (4, 0.46, 0.43, 0.77),
        ] {
            let c = condition(n);
            let e = c.steady().unwrap();
            assert!(
                (e.u_bulk - want).abs() < 0.01,
                "cond {n}: {} vs {want}",
                e.u_bulk
            );
            let fit = c.c_d_for(measured).unwrap();
            assert!((fit / cd - 1.0).abs() < 0.12, "cond {n}: C_d {fit} vs {cd}");
            // The steady profile is a fixed point of the transient equations.
            let mut r = vec![0.0; c.layers];
            c.rates(&e.u, &mut r);
            let worst = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(
                worst < 1e-9 * c.drive.max(1.0),
                "cond {n}: residual {worst}"
            );
            assert!((c.resistance(&e.u) - 1.0).abs() < 1e-9);
            assert!(e.drag_share > 0.3 && e.drag_share < 1.0);
        }
    }

    #[test]
    fn more_drag_slows_the_column_and_the_transient_reaches_the_steady_state() {
        let c = condition(1);
        let slow = Column {
            roughness: c.roughness.map(|r| Roughness { c_d: 0.9, ..r }),
            ..c
        };
        let (a, b) = (c.steady().unwrap(), slow.steady().unwrap());
        assert!(b.u_bulk < a.u_bulk - 0.02);
        let cd = c.c_d_for(b.u_bulk).unwrap();
        assert!((cd - 0.9).abs() < 1e-6, "{cd}");
        // From rest the column spins up to the bisection's profile.
        let mut u = vec![0.0; c.layers];
        c.march(&mut u, 120.0, 10.0, |_, _| {});
        assert!(
            (mean(&u) - a.u_bulk).abs() < 1e-3 * a.u_bulk,
            "{} {}",
            mean(&u),
            a.u_bulk
        );
    }
}
