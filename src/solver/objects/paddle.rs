//! Wavemaker paddles (docs/solver/moving-objects.md §3): a piston with one or several
//! frequencies, a piston-flap, or a motion tabulated in a file, moving the paddle's boundary
//! particles at the end of each step with the step-start time; with repulsive walls the
//! frames of the moving boundary particles are recomputed after each update.
//! SPHysics: `movingPaddle_2D`, the `wavemaker` file and its `paddle_fileName`.

use super::spec::{Motion, PaddleSpec, Wave};
use crate::error::Result;
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::hooks::{Hook, Update};
use crate::solver::step::Core;
use std::f64::consts::PI;
use std::ops::Range;

/// The paddle of a run.
#[derive(Debug, Clone)]
pub struct Paddle {
    range: Range<usize>,
    motion: Motion,
    /// Rest x of each paddle particle. SPHysics: `xp_ini`.
    x_ini: Vec<f64>,
    /// The blended components of a multi-frequency piston (index 0 empty, the sentinel
    /// last), and the current one. SPHysics: `ind_wm`.
    waves: Vec<Wave>,
    ind: usize,
}

impl Paddle {
    /// The paddle `spec` over the run's initial state; `tmax` places the sentinel component.
    pub fn new<const D: usize>(spec: &PaddleSpec, core: &Core<D>) -> Self {
        let x_ini = spec.range.clone().map(|a| core.s.x[a][0]).collect();
        let mut waves = Vec::new();
        if let Motion::Piston(w) = &spec.motion {
            if w.len() > 1 {
                let last = w[w.len() - 1];
                waves.push(Wave {
                    amplitude: 0.0,
                    period: 0.0,
                    start: 0.0,
                });
                waves.extend_from_slice(w);
                waves.push(Wave {
                    start: 100.0 * f64::from(core.cfg.schedule.tmax),
                    ..last
                });
            }
        }
        Self {
            range: spec.range.clone(),
            motion: spec.motion.clone(),
            x_ini,
            waves,
            ind: 0,
        }
    }

    /// The displacement and velocity of a multi-frequency piston at `t`, advancing the
    /// current component at most once per call. SPHysics' formula divides by the empty
    /// component's zero period while it is current, which gives NaN; its terms are left out
    /// here (docs/solver/quirks.md).
    fn blend(&mut self, t: f64) -> (f64, f64) {
        let w = &self.waves;
        if self.ind + 2 < w.len() && t > 0.5 * (w[self.ind].start + w[self.ind + 1].start) {
            self.ind += 1;
        }
        let (i, j) = (self.ind, self.ind + 1);
        let th = (t - w[i].start).tanh();
        let term = |k: usize, weight: f64| {
            let c = w[k];
            if c.period == 0.0 {
                return (0.0, 0.0);
            }
            let arg = 2.0 * PI * (t - c.start) / c.period;
            (
                c.amplitude * weight * arg.sin(),
                c.amplitude / c.period * weight * arg.cos(),
            )
        };
        let (xa, ua) = term(i, 1.0 - th);
        let (xb, ub) = term(j, 1.0 + th);
        (0.5 * (xa + xb), 0.5 * 2.0 * PI * (ua + ub))
    }
}

impl<const D: usize> Hook<D> for Paddle {
    fn name(&self) -> &'static str {
        "paddle"
    }

    /// At the end of the step: the paddle's x and u at the step-start time, then the wall
    /// frames of the moving boundary particles (repulsive walls).
    fn after_update(&mut self, core: &mut Core<D>, at: Update, _dt: f64) -> Result<()> {
        if at != Update::Corrector {
            return Ok(());
        }
        let t = core.time;
        let start = self.range.start;
        match &self.motion {
            Motion::Piston(w) if w.len() == 1 => {
                let (a, om) = (w[0].amplitude, 2.0 * PI / w[0].period);
                let (x, u) = (a * (om * t).sin(), om * a * (om * t).cos());
                for k in self.range.clone() {
                    core.s.x[k][0] = self.x_ini[k - start] + x;
                    core.s.v[k][0] = u;
                }
            }
            Motion::Piston(_) => {
                let (x, u) = self.blend(t);
                for k in self.range.clone() {
                    core.s.x[k][0] = self.x_ini[k - start] + x;
                    core.s.v[k][0] = u;
                }
            }
            &Motion::Flap {
                centre,
                swl,
                flap_length,
                stroke,
                omega,
            } => {
                let (cos, sin) = ((omega * t).cos(), (omega * t).sin());
                for k in self.range.clone() {
                    let zf = 1.0 + (core.s.x[k][D - 1] - swl) / (swl + flap_length);
                    core.s.x[k][0] = centre + zf * 0.5 * stroke * cos;
                    core.s.v[k][0] = -omega * zf * 0.5 * stroke * sin;
                }
            }
            Motion::Table(m) => {
                // The row i with t_{i−1} < t ≤ t_i; before the first and after the last row
                // the paddle stays as it is.
                let i = m.t.partition_point(|&ti| ti < t);
                if i >= 1 && i < m.t.len() {
                    let f = (t - m.t[i - 1]) / (m.t[i] - m.t[i - 1]);
                    let x = m.x[i - 1] + f * (m.x[i] - m.x[i - 1]);
                    let u = m.u[i - 1] + f * (m.u[i] - m.u[i - 1]);
                    for k in self.range.clone() {
                        core.s.x[k][0] = x;
                        core.s.v[k][0] = u;
                    }
                }
            }
        }
        core.update_walls(core.s.nbf..core.s.nb);
        Ok(())
    }

    fn save(&self, w: &mut Writer) {
        w.usize(self.ind);
    }

    fn load(&mut self, r: &mut Reader) -> Result<()> {
        self.ind = r.usize("paddle component")?;
        Ok(())
    }
}
