//! Wavemaker paddles (docs/solver/moving-objects.md §3): a piston with one or several
//! frequencies, a piston-flap, or a motion tabulated in a file, moving the paddle's boundary
//! particles at the end of each step with the step-start time; with repulsive walls the
//! frames of the moving boundary particles are recomputed after each update.
//! SPHysics: `movingPaddle_2D`, the `wavemaker` file and its `paddle_fileName`.

use super::moving_range;
use crate::error::{Error, Location, Result};
use crate::io::paddle::PaddleMotion;
use crate::io::wavemaker::Paddle as PaddleFile;
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::hooks::{Hook, Update};
use crate::solver::step::Core;
use std::f64::consts::PI;
use std::ops::Range;
use std::path::Path;

/// One wave component of a piston. SPHysics: `A_wavemaker`, `Period`, `twinitial`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wave {
    /// Amplitude (m). SPHysics: `A_wavemaker`.
    pub amplitude: f64,
    /// Period (s). SPHysics: `Period`.
    pub period: f64,
    /// Start time of the component (s). SPHysics: `twinitial`.
    pub start: f64,
}

/// How a paddle moves. SPHysics: `i_paddleType`.
#[derive(Debug, Clone, PartialEq)]
pub enum Motion {
    /// Piston (type 1): x = x_ini + A sin(2πt/T) for one component; several components are
    /// blended in turn by tanh (index 0 an empty component, the last repeated at 100 tmax).
    Piston(Vec<Wave>),
    /// Piston-flap (type 2) hinged `flap_length` below the bed, centred at `centre`.
    Flap {
        /// SPHysics: `X_PaddleCentre`.
        centre: f64,
        /// SPHysics: `paddle_SWL`.
        swl: f64,
        /// SPHysics: `flap_length`.
        flap_length: f64,
        /// SPHysics: `stroke`.
        stroke: f64,
        /// 2π/T of the first component.
        omega: f64,
    },
    /// Tabulated motion (type 3): x and u interpolated in the table.
    Table(PaddleMotion),
}

/// A paddle as the `wavemaker` file gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct PaddleSpec {
    /// The paddle's boundary particles (0-based). SPHysics: `nwavemaker_ini..nwavemaker_end`.
    pub range: Range<usize>,
    /// Its motion.
    pub motion: Motion,
}

impl PaddleSpec {
    /// The paddle `p` of `file`; a tabulated motion is read from its file in `dir`.
    pub fn of(p: &PaddleFile, file: &Path, dir: &Path, nb: usize, nbf: usize) -> Result<Self> {
        let range = moving_range(
            file,
            "wavemaker",
            p.nwavemaker_ini,
            p.nwavemaker_end,
            nb,
            nbf,
        )?;
        let waves: Vec<Wave> = p
            .frequencies
            .iter()
            .map(|f| Wave {
                amplitude: f64::from(f.amplitude),
                period: f64::from(f.period),
                start: f64::from(f.twinitial),
            })
            .collect();
        let first = waves.first().copied();
        let motion = match (p.i_paddle_type, first) {
            (1, Some(_)) => Motion::Piston(waves),
            (2, Some(w)) if w.period > 0.0 => Motion::Flap {
                centre: f64::from(p.x_paddle_centre),
                swl: f64::from(p.paddle_swl),
                flap_length: f64::from(p.flap_length),
                stroke: f64::from(p.stroke),
                omega: 2.0 * PI / w.period,
            },
            (3, _) => {
                let name = p.paddle_file_name.trim();
                let path = dir.join(name);
                if !path.exists() {
                    return Err(Error::parse(
                        Location::new(file, 10),
                        "wavemaker paddle_fileName",
                        format!("a paddle motion file in the run folder {}", dir.display()),
                        name.to_string(),
                    ));
                }
                let m = PaddleMotion::read(&path)?;
                if m.t.is_empty() {
                    return Err(Error::parse(
                        Location::new(&path, 1),
                        "paddle motion",
                        "at least one row t x u",
                        "no rows".to_string(),
                    ));
                }
                Motion::Table(m)
            }
            (t, _) => {
                return Err(Error::parse(
                    Location::new(file, 2),
                    "wavemaker i_paddleType",
                    "1 (piston) or 2 (piston-flap) with a frequency of period > 0, or 3 (file)",
                    t.to_string(),
                ))
            }
        };
        Ok(Self { range, motion })
    }
}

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
                for k in self.range.clone() {
                    core.s.x[k][0] = self.x_ini[k - start] + a * (om * t).sin();
                    core.s.v[k][0] = om * a * (om * t).cos();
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
                for k in self.range.clone() {
                    let zf = 1.0 + (core.s.x[k][D - 1] - swl) / (swl + flap_length);
                    core.s.x[k][0] = centre + zf * 0.5 * stroke * (omega * t).cos();
                    core.s.v[k][0] = -omega * zf * 0.5 * stroke * (omega * t).sin();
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
