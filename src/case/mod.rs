//! SPHysics Case files: the answer streams fed to SPHysicsgen_2D / SPHysicsgen_3D.
//!
//! [`Case`] is the typed result of walking the generator's question flow
//! (`docs/case-files.md §2` for 2D, §3 for 3D) over a case file with Fortran list-directed
//! reads. Coordinates are always `[x, y, z]` (z vertical; y unused and 0 in 2D),
//! so the generator is one dimension-generic code.
//!
//! Reals are kept in f64; where SPHysicsgen stores a variable as REAL(4) the generator rounds
//! it (`as f32`) where that changes digits, and says so.

mod flow;
pub mod parse;
pub mod questions;
mod reader;
pub mod transcript;

use crate::fortran::ld_read::Warning;
use crate::io::Dim;
use std::path::PathBuf;

/// The most particles a case may ask the generator to place (SPHysicsgen's own limit is
/// 300,000; sphysics-rs allows far more, but refuses sizes that could only come from a typing
/// error), checked while the answers are read and again by the generator.
pub const MAX_PARTICLES: f64 = 2.0e8;

/// A whole case file.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// SPHysicsgen_2D or SPHysicsgen_3D question flow.
    pub dim: Dim,
    /// 0 new, 1 restart, 2 new + checkpointing, 3 restart + checkpointing. SPHysics:
    /// `i_restartRun`.
    pub restart: i32,
    /// 1 Gaussian, 2 quadratic, 3 cubic spline, 5 Wendland. SPHysics: `i_kernel`.
    pub kernel: i32,
    /// 1 predictor-corrector, 2 Verlet, 3 symplectic, 4 Beeman. SPHysics: `i_algorithm`.
    pub algorithm: i32,
    /// Euler step cadence (Verlet only, else 0). SPHysics: `ndt_VerletPerform`.
    pub ndt_verlet_perform: i32,
    /// 0 none, 1 Shepard, 2 MLS. SPHysics: `i_densityFilter`.
    pub density_filter: i32,
    /// Filter cadence (0 when no filter). SPHysics: `ndt_FilterPerform`.
    pub ndt_filter_perform: i32,
    /// Particle shifting after each step (docs/solver/shifting.md): the answer
    /// `density_filter` + 10 (Taylor velocity correction) or + 20 (momentum-conserving pair
    /// correction) of a 3D rough flume, then its coefficients. No SPHysics equivalent.
    pub shifting: Option<ShiftSpec>,
    /// 0 none, 1 KC, 2 KGC. SPHysics: `i_kernelcorrection`.
    pub kernel_correction: i32,
    /// 1 artificial, 2 laminar, 3 laminar + SPS. SPHysics: `i_viscos`.
    pub viscosity: i32,
    /// alpha (artificial) or kinematic viscosity. SPHysics: `viscos_val`.
    pub viscos_val: f64,
    /// The mixing-length answers (viscosity 4 only; no SPHysics equivalent).
    pub mixing: Option<MixingSpec>,
    /// Vorticity output (1 = yes). SPHysics: `i_vort`.
    pub vorticity: i32,
    /// 1 Tait, 2 ideal gas, 3 Morris. SPHysics: `i_EoS`.
    pub eos: i32,
    /// Still-water depth used for B. SPHysics: `h_SWL`.
    pub h_swl: f64,
    /// Sound-speed coefficient (EoS 1 and 3; 0 for the ideal gas). SPHysics: `coef`.
    pub coef_sound: f64,
    /// Initial thermal energy (EoS 2; 0 otherwise). SPHysics: `TE0`.
    pub te0: f64,
    /// 1 repulsive (Monaghan), 2 dynamic (Dalrymple). SPHysics: `iBC`.
    pub bc: i32,
    /// Wall viscosity (repulsive BC; 0 otherwise). SPHysics: `visc_wall`.
    pub visc_wall: f64,
    /// Density of the dynamic boundary particles: 0 continuity (SPHysics), 1 the continuity
    /// equation's exact integral ([`crate::io::options::WallDensity`]); the answer
    /// bc = 3 of a 3D rough flume, stored as `bc` = 2 with this 1. No SPHysics equivalent.
    pub wall_density: i32,
    /// Mass of the dynamic boundary particles: 0 SPHysicsgen's (half of ρ dx dy dz, ρ the
    /// particle's initial density, for the fixed DBC particles), 1 the whole ρ dx dy dz, the
    /// fluid's, so that a bed particle receives the same acceleration from a pair force as
    /// the fluid particle it pairs with; the answers bc = 12 and 13 of a 3D rough flume, stored
    /// as `bc` = 2 with this 1. Only IPART's masses show it. No SPHysics equivalent.
    pub wall_mass: i32,
    /// DBC correction cadence (an answer of 0 becomes 1; 0 for repulsive BC). SPHysics:
    /// `ndt_DBCPerform`.
    pub ndt_dbc_perform: i32,
    /// 1 SC, 2 BCC (0 for the external geometry, which reads it from INI_POS_VEL).
    /// SPHysics: `lattice`.
    pub lattice: i32,
    /// The container and everything in it.
    pub geometry: Geometry,
    /// End time. SPHysics: `tmax`.
    pub tmax: f64,
    /// PART interval. SPHysics: `out`.
    pub out: f64,
    /// Time of the first output. SPHysics: `trec_ini`.
    pub trec_ini: f64,
    /// DETPART interval. SPHysics: `dtrec_det`.
    pub dtrec_det: f64,
    /// DETPART window start. SPHysics: `t_sta_det`.
    pub t_sta_det: f64,
    /// DETPART window end. SPHysics: `t_end_det`.
    pub t_end_det: f64,
    /// Initial time step. SPHysics: `dt`.
    pub dt: f64,
    /// Variable time step (1 = yes). SPHysics: `ivar_dt`.
    pub ivar_dt: i32,
    /// CFL number. SPHysics: `CFL_number`.
    pub cfl: f64,
    /// h = coefficient·√(dx² + dy² + dz²). SPHysics: `coefficient`.
    pub h_coefficient: f64,
    /// 0 none, 1 conservative (Vila), 2 non-conservative (Parshikov). SPHysics:
    /// `iRiemannSolver`.
    pub riemann: i32,
    /// TVD slope limiter (1 = yes; Riemann only). SPHysics: `iTVD`.
    pub itvd: i32,
    /// Slope-limiter beta (Riemann only). SPHysics: `beta_lim`.
    pub beta_lim: f64,
    /// Compiler answer (accepted and recorded; nothing is compiled).
    pub compiler: i32,
    /// 1 single, 2 double precision positions. SPHysics: `kind_XZ` via `precision_kind`.
    pub precision: i32,
    /// Every question answered, in order, for the transcript.
    pub transcript: Vec<Answer>,
    /// Input that gfortran accepts silently but that is probably a mistake.
    pub warnings: Vec<Warning>,
    /// The case file (relative file names resolve against its folder first).
    pub source: PathBuf,
}

/// One answered question.
#[derive(Debug, Clone, PartialEq)]
pub struct Answer {
    /// Stable question identifier (e.g. `kernel`, `box.dims`).
    pub question: &'static str,
    /// 1-based line of the first value.
    pub line: usize,
    /// The values as read (numbers as f64, strings as text).
    pub values: Vec<AnswerValue>,
}

/// A value in an [`Answer`].
#[derive(Debug, Clone, PartialEq)]
pub enum AnswerValue {
    /// An INTEGER answer.
    Int(i64),
    /// A REAL answer.
    Real(f64),
    /// A CHARACTER answer.
    Str(String),
}

/// The container geometry. SPHysics: the `i_geometry` answer (1 box, 2 beach, 3 external).
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// A box (SPHysicsgen `box`).
    Box(BoxGeometry),
    /// A flat bottom followed by a slope (SPHysicsgen `beach`).
    Beach(BeachGeometry),
    /// Particles read from `INI_POS_VEL` (2D only).
    External,
    /// The periodic rough-bed flume of Gabreil et al. (2022) (geometry 4, 3D only; no
    /// SPHysics equivalent).
    Flume(FlumeGeometry),
}

/// The particle-shifting answers (density filter answer + 10, rough flume only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShiftSpec {
    /// Coefficient A of δr = −A h |u| dt ∇C (Lind et al. 2012: 2).
    pub a: f64,
    /// Cap on one step's |δr|, as a fraction of dx.
    pub cap: f64,
    /// Velocity correction: 0 first-order Taylor (filter answer + 10), 1 the
    /// momentum-conserving pair exchange (+ 20); INDAT's `shift_correction`.
    pub correction: i32,
}

/// The mixing-length SPS answers (`viscosity` = 4): `docs/rough-channel.md §3.2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MixingSpec {
    /// 1 directional (default), 2 isotropic (A1), 3 anisotropic (A2), 4 bed only (A3).
    pub variant: i32,
    /// Von Kármán's κ (an answer of 0 means 0.40).
    pub kappa: f64,
}

/// Answers of the rough flume geometry (geometry 4): a periodic open channel with a
/// dynamic-boundary bed at z = 0 and side walls at y = 0 and y = B, driven by gravity tilted by
/// the bed slope (`docs/rough-channel.md §5.3`; paper axes (x, y, z) = our (x, z, y)).
#[derive(Debug, Clone, PartialEq)]
pub struct FlumeGeometry {
    /// Periodic length L, width B, depth H above the numerical bed (m).
    pub l: [f64; 3],
    /// Lattice spacing dx = dy = dz (m).
    pub dx: f64,
    /// Bed slope S0 = tan θ.
    pub slope: f64,
    /// Initial bulk velocity Ū (m/s) of the power law U = U_max (z/H)^(1/m); with m = 0 the
    /// bulk velocity the developed profile is scaled to (0: the profile's own).
    pub u_bulk: f64,
    /// Power-law exponent m (U_max = Ū (m + 1)/m); 0 selects the developed start, the
    /// steady profile of the flume model reduced to one column ([`crate::rough::column`]).
    pub m: f64,
    /// The roughness layer (None when D or h_d is 0).
    pub roughness: Option<RoughnessSpec>,
    /// Measured values for the statistics (zeros when unknown).
    pub reference: FlumeReference,
}

/// The roughness-drag answers: `docs/rough-channel.md §4`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoughnessSpec {
    /// Sphere diameter D (m).
    pub diameter: f64,
    /// Crest height h_d above the numerical bed (m).
    pub h_d: f64,
    /// Drag coefficient C_d.
    pub c_d: f64,
    /// Bed/wall ratio k (an answer ≤ 0 means the default 1 + √(1 − 2H/B)).
    pub k: f64,
    /// 0 default, 1 full speed (B1), 2 resolved spheres (B2), 3 no wall drag (B3).
    pub variant: i32,
    /// 0 a_f sampled at the particle, 1 averaged over its layer (dx), 2 that average with the
    /// first layer at the cap's own velocity.
    pub sampling: i32,
}

/// Measured flume values used by `sphysics stats` (Table 1 of the paper).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlumeReference {
    /// Experimental datum y0 above the numerical bed (m).
    pub datum: f64,
    /// Bulk velocity Ū (m/s).
    pub u_bulk: f64,
    /// Shear velocity u* (m/s).
    pub u_star: f64,
    /// Log-law roughness k_s (m).
    pub k_s: f64,
}

/// Answers of the BOX geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxGeometry {
    /// LX, LY (0 in 2D), LZ. SPHysics: `vlx, vly, vlz`.
    pub l: [f64; 3],
    /// dx, dy (0 in 2D), dz. SPHysics: `dx, dy, dz`.
    pub d: [f64; 3],
    /// Floor inclination in x, degrees. SPHysics: `beta`.
    pub beta_deg: f64,
    /// Floor inclination in y, degrees (3D only). SPHysics: `tita`.
    pub tita_deg: f64,
    /// Periodic in x, y, z (0/1). SPHysics: `i_periodicOBs`.
    pub periodic: [i32; 3],
    /// 3D only: "if wavemaker will be added, left wall is not needed" (1 = no left wall).
    pub no_left_wall: i32,
    /// Interior walls (2D: Xwall, Zwall).
    pub walls: Vec<WallSpec>,
    /// Obstacles in answer order.
    pub obstacles: Vec<ObstacleSpec>,
    /// Wavemakers in answer order.
    pub wavemakers: Vec<PaddleSpec>,
    /// Gates in answer order.
    pub gates: Vec<GateSpec>,
    /// Floating bodies in answer order.
    pub bodies: Vec<BodySpec>,
    /// How the fluid is placed.
    pub initial: Initial,
}

/// Answers of the BEACH geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct BeachGeometry {
    /// LX, LY (0 in 2D), LZ.
    pub l: [f64; 3],
    /// dx, dy (0 in 2D), dz.
    pub d: [f64; 3],
    /// Length of the flat part. SPHysics: `vlx1`.
    pub flat_length: f64,
    /// Slope of the inclined part, degrees. SPHysics: `beta`.
    pub slope_deg: f64,
    /// Periodic in x, y, z (0/1).
    pub periodic: [i32; 3],
    /// 1 = a wavemaker replaces the left wall (and the paddles follow the obstacles).
    pub wavemaker_added: i32,
    /// Obstacles.
    pub obstacles: Vec<ObstacleSpec>,
    /// Wavemakers (only when `wavemaker_added` = 1).
    pub wavemakers: Vec<PaddleSpec>,
    /// Gates.
    pub gates: Vec<GateSpec>,
    /// The sliding (Raichlen) wedge.
    pub wedge: Option<WedgeSpec>,
    /// Floating bodies.
    pub bodies: Vec<BodySpec>,
    /// Water over the flat part.
    pub water_flat: Option<Region>,
    /// Water over the slope.
    pub water_inclined: Option<Region>,
    /// A solitary wave.
    pub solitary: Option<SolitarySpec>,
}

/// An interior wall (2D: `Xwall`, `Zwall`).
#[derive(Debug, Clone, PartialEq)]
pub struct WallSpec {
    /// Position of the wall in x. SPHysics: `Xwall`.
    pub x: f64,
    /// Height of the wall top. SPHysics: `Zwall`.
    pub z: f64,
}

/// An obstacle.
#[derive(Debug, Clone, PartialEq)]
pub enum ObstacleSpec {
    /// Rectangular obstacle.
    Rect {
        /// 1 solid, 2 with walls. SPHysics: kind of obstacle.
        kind: i32,
        /// Density multiplier: spacing dx/ndens. SPHysics: `ndens`.
        ndens: i32,
        /// XXmin, YYmin, ZZmin.
        min: [f64; 3],
        /// XXmax, YYmax, ZZmax.
        max: [f64; 3],
        /// Slope, degrees.
        slope_deg: f64,
    },
    /// Trapezoid: four (x, z) points; y extent in 3D.
    Trapezoid {
        /// start, top start, top end, end.
        points: [[f64; 2]; 4],
        /// YYmin, YYmax (3D only).
        y: [f64; 2],
    },
}

/// A wavemaker.
#[derive(Debug, Clone, PartialEq)]
pub struct PaddleSpec {
    /// 1 piston, 2 piston-flap, 3 prescribed motion. SPHysics: `i_paddleType`.
    pub paddle_type: i32,
    /// SPHysics: `X_PaddleCentre`.
    pub x_centre: f64,
    /// SPHysics: `paddle_SWL` (types 2 and 3).
    pub paddle_swl: f64,
    /// SPHysics: `flap_length` (type 2).
    pub flap_length: f64,
    /// Prescribed-motion file (type 3). SPHysics: `paddle_fileName`.
    pub file_name: Option<String>,
    /// The motion file resolved against the case folder, then the current folder.
    pub file_path: Option<PathBuf>,
    /// YYmin, YYmax (3D only).
    pub y: [f64; 2],
    /// ZZmin, ZZmax.
    pub z: [f64; 2],
    /// SPHysics: `twavemaker`.
    pub twavemaker: f64,
    /// One entry per frequency.
    pub frequencies: Vec<FrequencySpec>,
}

/// One paddle frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencySpec {
    /// Amplitude (type 1) or stroke (types 2, 3).
    pub amplitude_or_stroke: f64,
    /// SPHysics: `Period`.
    pub period: f64,
    /// SPHysics: `Phase`.
    pub phase: f64,
    /// SPHysics: `twinitial`.
    pub twinitial: f64,
}

/// A gate.
#[derive(Debug, Clone, PartialEq)]
pub struct GateSpec {
    /// SPHysics: `Xgate`.
    pub x: f64,
    /// Ymin, Ymax (3D only).
    pub y: [f64; 2],
    /// Zmin, Zmax.
    pub z: [f64; 2],
    /// VXgate, VYgate (3D only), VZgate.
    pub v: [f64; 3],
    /// SPHysics: `tgate`.
    pub tgate: f64,
}

/// A floating body.
#[derive(Debug, Clone, PartialEq)]
pub struct BodySpec {
    /// 1 square (box), 2 antifer. 3D files may omit the question (then 1).
    pub body_type: i32,
    /// Square: X, Y (3D), Z dimensions. Antifer: bottom, top, height in `dims[0..3]`.
    pub dims: [f64; 3],
    /// Specific weight (relative density).
    pub specific_weight: f64,
    /// Bottom-left corner x, y, z.
    pub corner: [f64; 3],
    /// Shift of the centre of gravity x, y, z.
    pub cog_shift: [f64; 3],
    /// Initial velocity U, V, W.
    pub velocity: [f64; 3],
    /// Initial angle(s), degrees: 2D uses `angle_deg[1]` (about y); 3D x, y, z.
    pub angle_deg: [f64; 3],
    /// Initial angular velocity: 2D uses `omega[1]`; 3D x, y, z.
    pub omega: [f64; 3],
    /// Friction coefficient.
    pub friction: f64,
}

/// How the fluid is placed in a box. SPHysics: the "Initial conditions" answer.
#[derive(Debug, Clone, PartialEq)]
pub enum Initial {
    /// 1: particles typed one by one (position, velocity).
    Set(Vec<([f64; 3], [f64; 3])>),
    /// 2: filled rectangular regions.
    Fill {
        /// Correct the boundary pressure (1 = yes). SPHysics: `i_correct_pb`.
        correct_pressure: i32,
        /// Regions in answer order.
        regions: Vec<Region>,
    },
    /// 3: a round drop.
    Drop {
        /// Centre x, y, z.
        centre: [f64; 3],
        /// Radius.
        radius: f64,
        /// Velocity of every drop particle.
        velocity: [f64; 3],
    },
}

/// A box-shaped fill region.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// XMin, YMin (3D), ZMin.
    pub min: [f64; 3],
    /// XMax, YMax (3D), ZMax.
    pub max: [f64; 3],
}

/// The Raichlen sliding wedge.
#[derive(Debug, Clone, PartialEq)]
pub struct WedgeSpec {
    /// Height of the block top above the still-water level.
    pub top_above_swl: f64,
    /// Specific weight.
    pub specific_weight: f64,
    /// Block length, height, width.
    pub size: [f64; 3],
    /// Wedge spacing dxW, dyW, dzW (repulsive BC only; else the fluid spacing).
    pub d: [f64; 3],
}

/// A solitary wave.
#[derive(Debug, Clone, PartialEq)]
pub struct SolitarySpec {
    /// Xmin, Xmax.
    pub x: [f64; 2],
    /// Ymin, Ymax (read even in 2D).
    pub y: [f64; 2],
    /// Zmin.
    pub zmin: f64,
    /// Still-water depth.
    pub depth: f64,
    /// Wave amplitude.
    pub amplitude: f64,
    /// Crest position.
    pub x0: f64,
}

impl Geometry {
    /// Particle spacing [dx, dy, dz] (None for the external geometry, whose spacing is in
    /// INI_POS_VEL).
    pub fn spacing(&self) -> Option<[f64; 3]> {
        match self {
            Geometry::Box(b) => Some(b.d),
            Geometry::Beach(b) => Some(b.d),
            Geometry::Flume(f) => Some([f.dx; 3]),
            Geometry::External => None,
        }
    }

    /// Container extent [LX, LY, LZ].
    pub fn extent(&self) -> Option<[f64; 3]> {
        match self {
            Geometry::Box(b) => Some(b.l),
            Geometry::Beach(b) => Some(b.l),
            Geometry::Flume(f) => Some(f.l),
            Geometry::External => None,
        }
    }
}

impl Region {
    /// The region's bounds as given.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        (self.min, self.max)
    }
}
