//! What a case's moving objects are, as read from the files beside INDAT (the gate,
//! wavemaker, Tsunami_Landslide.txt and Floating_Bodies.txt files and the motion files they
//! name): data for the run's configuration, without behaviour (docs/solver/moving-objects.md).
//! The hooks that move the particles are [`super::Gate`], [`super::Paddle`], [`super::Wedge`].

use crate::error::{Error, Location, Result};
use crate::io::floating::FloatingBodies;
use crate::io::gate::{Gate as GateFile, GateBlock};
use crate::io::paddle::PaddleMotion;
use crate::io::tsunami::TsunamiLandslide;
use crate::io::wavemaker::{Paddle as PaddleFile, Wavemaker};
use crate::io::wedge::WedgeMotion;
use std::f64::consts::PI;
use std::ops::Range;
use std::path::Path;

/// The prescribed moving objects of a case (empty when nbf = nb).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Objects {
    /// The gate (the first block of `gate`). SPHysics: `iopt_gate`.
    pub gate: Option<GateSpec>,
    /// The paddle (the first paddle of `wavemaker`). SPHysics: `iopt_wavemaker`.
    pub paddle: Option<PaddleSpec>,
    /// The sliding wedge. SPHysics: `iopt_RaichlenWedge`.
    pub wedge: Option<WedgeSpec>,
    /// The floating bodies. SPHysics: `iopt_FloatingBodies`.
    pub floating: Option<FloatingSpec>,
}

/// A 1-based SPHysics particle range `ini..=end` as 0-based indices, checked against the
/// moving boundary particles nbf+1..nb.
fn moving_range(
    file: &Path,
    what: &str,
    ini: i32,
    end: i32,
    nb: usize,
    nbf: usize,
) -> Result<Range<usize>> {
    if ini < 1 || end < ini || end as usize > nb || (ini as usize) <= nbf {
        return Err(Error::parse(
            Location::new(file, 2),
            format!("{what} particle range"),
            format!("moving boundary particles within {}..={nb}", nbf + 1),
            format!("{ini}..={end}"),
        ));
    }
    Ok(ini as usize - 1..end as usize)
}

impl Objects {
    /// The objects of the case in `dir` whose boundary particles nbf+1..nb move (`dim` = 2 or
    /// 3). Every moving boundary particle must belong to an object the solver moves: floating
    /// bodies are refused (not simulated yet).
    pub fn read(dir: &Path, nb: usize, nbf: usize, dim: usize) -> Result<Self> {
        let mut out = Self::default();
        if nbf >= nb {
            return Ok(out);
        }
        let fb = dir.join("Floating_Bodies.txt");
        if fb.exists() {
            let f = FloatingBodies::read(&fb)?;
            if f.iopt_floating_bodies == 1 && (f.nbfm as usize) < nb {
                out.floating = Some(FloatingSpec::of(f, &fb, nb, nbf, dim)?);
            }
        }
        let gfile = dir.join("gate");
        if gfile.exists() {
            let g = GateFile::read(&gfile)?;
            if let Some(b) = g.blocks.first().filter(|_| g.iopt_gate == 1) {
                out.gate = Some(GateSpec::of(b, &gfile, nb, nbf, dim)?);
            }
        }
        let wfile = dir.join("wavemaker");
        if wfile.exists() {
            let w = Wavemaker::read(&wfile)?;
            if let Some(p) = w.paddles.first().filter(|_| w.iopt_wavemaker == 1) {
                out.paddle = Some(PaddleSpec::of(p, &wfile, dir, nb, nbf)?);
            }
        }
        let tfile = dir.join("Tsunami_Landslide.txt");
        if tfile.exists() {
            let t = TsunamiLandslide::read(&tfile)?;
            if let (1, Some(slope)) = (t.iopt_raichlen_wedge, t.bslope) {
                out.wedge = Some(WedgeSpec::read(dir, f64::from(slope), nb, nbf)?);
            }
        }
        let covered = |a: usize| {
            out.wedge.is_some()
                || out.floating.as_ref().is_some_and(|f| f.first() <= a)
                || out.gate.as_ref().is_some_and(|g| g.range.contains(&a))
                || out.paddle.as_ref().is_some_and(|p| p.range.contains(&a))
        };
        if let Some(a) = (nbf..nb).find(|&a| !covered(a)) {
            return Err(Error::Inconsistent {
                location: Location::new(dir.join("INDAT"), 28),
                message: format!(
                    "boundary particle {} is a moving one (nbf = {nbf} < nb = {nb}) but no \
                     gate, paddle, wedge or floating body moves it",
                    a + 1
                ),
            });
        }
        Ok(out)
    }

    /// Whether the case has any prescribed moving object (floating bodies are not
    /// prescribed). SPHysics: `iopt_movingObject`.
    pub fn any(&self) -> bool {
        self.gate.is_some() || self.paddle.is_some() || self.wedge.is_some()
    }
}

/// A gate as the `gate` file gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct GateSpec {
    /// The gate's boundary particles (0-based). SPHysics: `ngate_ini..ngate_end`.
    pub range: Range<usize>,
    /// Velocity (x, y, z; y = 0 in 2D) (m/s). SPHysics: `VXgate, VYgate, VZgate`.
    pub velocity: [f64; 3],
    /// Start of the motion (s). SPHysics: `tgate`.
    pub start: f64,
}

impl GateSpec {
    /// The gate of block `b` of the file `file`, for `dim` = 2 or 3.
    pub fn of(b: &GateBlock, file: &Path, nb: usize, nbf: usize, dim: usize) -> Result<Self> {
        let range = moving_range(file, "gate", b.ngate_ini, b.ngate_end, nb, nbf)?;
        let v: Vec<f64> = b.velocity.iter().map(|&x| f64::from(x)).collect();
        let velocity = match (dim, v.len()) {
            (2, 2) => [v[0], 0.0, v[1]],
            (3, 3) => [v[0], v[1], v[2]],
            _ => {
                return Err(Error::parse(
                    Location::new(file, 4),
                    "gate velocity",
                    format!("{dim} components in a {dim}D case"),
                    v.len().to_string(),
                ))
            }
        };
        Ok(Self {
            range,
            velocity,
            start: f64::from(b.tgate),
        })
    }
}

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

/// The file of the measured wedge trajectory, read from the run folder.
pub const TRAJECTORY: &str = "Benchmark_4_run30.txt";

/// A wedge: its trajectory (m) and the beach slope.
#[derive(Debug, Clone, PartialEq)]
pub struct WedgeSpec {
    /// Times (s). SPHysics: `RBtime`.
    pub t: Vec<f64>,
    /// Displacements along x (m; the file's cm × 0.01). SPHysics: `RBxpos`.
    pub x: Vec<f64>,
    /// tan of the beach angle. SPHysics: `bslope`.
    pub slope: f64,
    /// The wedge's particles: every moving boundary particle.
    pub range: Range<usize>,
}

impl WedgeSpec {
    /// The wedge of the case in `dir`, on the beach of slope `slope`.
    pub fn read(dir: &Path, slope: f64, nb: usize, nbf: usize) -> Result<Self> {
        let path = dir.join(TRAJECTORY);
        if !path.exists() {
            return Err(Error::parse(
                Location::new(dir.join("Tsunami_Landslide.txt"), 1),
                "sliding wedge trajectory",
                format!("{TRAJECTORY} in the run folder {}", dir.display()),
                "no such file".to_string(),
            ));
        }
        let m = WedgeMotion::read(&path)?;
        Ok(Self {
            x: m.x_cm.iter().map(|&c| c * f64::from(0.01f32)).collect(),
            t: m.t,
            slope,
            range: nbf..nb,
        })
    }
}

/// One floating body as Floating_Bodies.txt gives it, in three components whatever the
/// dimension: a 2D case's (x, z) is (x, 0, z) and its rotation rate Ω is the y component, as
/// SPHysics' solver reads it (`bigOmegaY`).
#[derive(Debug, Clone, PartialEq)]
pub struct BodySpec {
    /// The body's boundary particles (0-based). SPHysics: `nb_FB` of this and the previous body.
    pub range: Range<usize>,
    /// SPHysics: `bigMass`.
    pub mass: f64,
    /// Principal moments of inertia about the body's axes (2D: I_yy thrice). SPHysics:
    /// `bigInertiaYY`, ...
    pub inertia: [f64; 3],
    /// Centre of gravity. SPHysics: `Box_XC`, `Box_YC`, `Box_ZC`.
    pub centre: [f64; 3],
    /// SPHysics: `bigU`, `bigV`, `bigW`.
    pub velocity: [f64; 3],
    /// SPHysics: `bigOmegaX`, `bigOmegaY`, `bigOmegaZ`.
    pub omega: [f64; 3],
    /// Coulomb friction coefficient against the walls it touches (repulsive walls).
    /// SPHysics: `friction_coeff`.
    pub friction: f64,
}

/// The floating bodies of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct FloatingSpec {
    /// The bodies, in file order (their particles consecutive from nbfm + 1 to nb).
    pub bodies: Vec<BodySpec>,
    /// The file as read: Floating_Bodies.RESTART is this with the bodies' current state.
    pub file: FloatingBodies,
}

impl FloatingSpec {
    /// The bodies of `f` (read from `file`), checked against the boundary particles: the
    /// bodies' particles run from nbfm + 1 to nb, after every other moving particle.
    pub fn of(f: FloatingBodies, file: &Path, nb: usize, nbf: usize, dim: usize) -> Result<Self> {
        let per_block = if dim == 3 { 11 } else { 10 };
        let mut start = f.nbfm.max(0) as usize;
        if start < nbf || f.bodies.is_empty() {
            return Err(Error::parse(
                Location::new(file, 2),
                "nbfm",
                format!("at least nbf = {nbf}, with one body or more after it"),
                format!("{} with {} bodies", f.nbfm, f.bodies.len()),
            ));
        }
        let mut bodies = Vec::new();
        for (i, b) in f.bodies.iter().enumerate() {
            let end = b.nb_fb.max(0) as usize;
            let line = 2 + (i + 1) * per_block;
            let last = i + 1 == f.bodies.len();
            if end <= start || end > nb || (last && end != nb) {
                return Err(Error::parse(
                    Location::new(file, line),
                    format!("nb_FB of body {}", i + 1),
                    format!(
                        "greater than {start}{}",
                        if last {
                            format!(" and equal to nb = {nb}")
                        } else {
                            format!(", at most nb = {nb}")
                        }
                    ),
                    end.to_string(),
                ));
            }
            if !(b.friction >= 0.0 && b.friction.is_finite()) {
                return Err(Error::parse(
                    Location::new(file, line - if dim == 3 { 4 } else { 3 }),
                    format!("friction coefficient of body {}", i + 1),
                    "a finite value ≥ 0",
                    b.friction.to_string(),
                ));
            }
            if b.mass <= 0.0 || b.inertia.iter().any(|&i| i <= 0.0) {
                return Err(Error::parse(
                    Location::new(file, line - per_block + 2),
                    format!("mass and inertia of body {}", i + 1),
                    "positive values",
                    format!("{} and {:?}", b.mass, b.inertia),
                ));
            }
            let lift = |v: &[f64]| -> [f64; 3] {
                if dim == 3 {
                    [v[0], v[1], v[2]]
                } else {
                    [v[0], 0.0, v[1]]
                }
            };
            let c: Vec<f64> = b.centre.iter().map(|r| r.value).collect();
            let u: Vec<f64> = b.velocity.iter().map(|&x| f64::from(x)).collect();
            let om: Vec<f64> = b.omega.iter().map(|&x| f64::from(x)).collect();
            let inertia = if dim == 3 {
                [0, 1, 2].map(|k| f64::from(b.inertia[k]))
            } else {
                [f64::from(b.inertia[0]); 3]
            };
            bodies.push(BodySpec {
                range: start..end,
                mass: f64::from(b.mass),
                inertia,
                centre: lift(&c),
                velocity: lift(&u),
                omega: if dim == 3 {
                    [om[0], om[1], om[2]]
                } else {
                    [0.0, om[0], 0.0]
                },
                friction: f64::from(b.friction),
            });
            start = end;
        }
        Ok(Self { bodies, file: f })
    }

    /// The first floating particle (0-based nbfm).
    pub fn first(&self) -> usize {
        self.bodies[0].range.start
    }
}
