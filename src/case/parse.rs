//! The Case-file question flow: SPHysicsgen_2D / SPHysicsgen_3D answers → [`Case`].
//!
//! [`parse_case`] walks exactly the question flow of `../shared/reference/FORMATS.md` §8.2 (2D)
//! or §8.3 (3D). Each question is **one** gfortran list-directed `read(*,*)` statement
//! ([`LdReader::read`]): it starts on the next line, takes as many values as the question has
//! variables (continuing onto the next line, with a warning, when a line has too few) and
//! discards the rest of the line as a comment. A null value (empty field, `/`) keeps the
//! documented default, 0. Every answer is recorded in [`Case::transcript`] under a stable
//! question id, and every check SPHysicsgen makes is made here, as a located [`Error`] that
//! quotes the question.
//!
//! # Question ids
//!
//! In read order; "if …" = only under that condition, "loop (…)" = repeated while the last
//! "another?" answer is 1. Ids are the same in 2D and 3D (a 3D answer simply has more values);
//! "3D:" marks questions only 3D asks. [`question_text`] gives each one's wording.
//!
//! * Header: `restart`, `kernel`, `algorithm`, if Verlet `ndt_verlet_perform`,
//!   `density_filter`, if filter > 0 `ndt_filter_perform`, `kernel_correction`, `viscosity`,
//!   `viscos_val`, `vorticity`, `eos`, `h_swl`, if EoS 1 or 3 `coef_sound`, if EoS 2 `te0`,
//!   `bc`, if BC 1 `visc_wall`, if BC 2 `ndt_dbc_perform`, `geometry`, if geometry ≠ 3
//!   `lattice`.
//! * Box (geometry 1): `box.dims`, `box.spacing`, `box.beta`, 3D: `box.tita`, `periodicity`,
//!   3D: `box.no_left_wall`; 2D: `wall.add`, loop (`wall.x`, `wall.z`, `wall.another`);
//!   3D: `wall.add`, `wall_slot.add`, `wall_hole.add` (each must be 0); OBSTACLES;
//!   `wavemaker.add`, loop (WAVEMAKER, `wavemaker.another`); GATES; BODIES; `initial`, then
//!   for 1 `set.count`, count times (`set.position`, `set.velocity`);
//!   for 2 `fill.correct_pressure`, loop (FILL, `fill.another`);
//!   for 3 `drop.centre`, `drop.radius`, `drop.velocity`.
//! * Beach (geometry 2): `box.dims`, `box.spacing`, `beach.flat_length`, `beach.slope`,
//!   `periodicity`, `beach.wavemaker`, OBSTACLES, if `beach.wavemaker` is 1 loop (WAVEMAKER,
//!   `wavemaker.another`), GATES, `wedge.add`, if 1 (`wedge.top`, `wedge.specific_weight`,
//!   `wedge.size`, if BC 1 `wedge.spacing`); BODIES; `beach.water_flat`, if 1 FILL;
//!   `beach.water_inclined`, if 1 FILL; `solitary.add`, if 1 (`solitary.x`, `solitary.y`,
//!   `solitary.zmin`, `solitary.depth`, `solitary.amplitude`, `solitary.x0`).
//! * External (geometry 3, 2D only): no questions.
//! * FILL: `fill.x`, 3D: `fill.y`, `fill.z`.
//! * OBSTACLES: `obstacle.add`, loop (`obstacle.shape`, SHAPE, `obstacle.another`); rectangle:
//!   `obstacle.kind`, `obstacle.ndens`, `obstacle.x`, 3D: `obstacle.y`, `obstacle.z`,
//!   `obstacle.slope`; trapezoid: `obstacle.start`, `obstacle.top_start`, `obstacle.top_end`,
//!   `obstacle.end`, 3D: `obstacle.trap_y`.
//! * WAVEMAKER: `wavemaker.type`, `wavemaker.x_centre`, if type 2 (`wavemaker.swl`,
//!   `wavemaker.flap_length`), if type 3 (`wavemaker.file`, `wavemaker.swl`), 3D:
//!   `wavemaker.y`, `wavemaker.z`, `wavemaker.t_start`, `wavemaker.nfreq`, nfreq times
//!   (`wavemaker.amplitude` for type 1 or `wavemaker.stroke` for types 2 and 3,
//!   `wavemaker.period`, `wavemaker.phase`, `wavemaker.twinitial`).
//! * GATES: `gate.add`, loop (`gate.x`, 3D: `gate.y`, `gate.z`, `gate.v`, `gate.t`,
//!   `gate.another`).
//! * BODIES: `body.add`, loop (`body.type` (2D always; 3D per [`FbType`]), `body.dims`
//!   (square) or `body.antifer_dims` (2D antifer), `body.specific_weight`, `body.corner`, `body.cog_shift`, `body.velocity`, 2D:
//!   `body.angle_omega`, 3D: `body.angle`, `body.omega`, `body.friction`, `body.another`).
//! * Tail: `tmax_out`, `trec_ini`, `detail`, `dt`, `cfl`, `h_coefficient`, `riemann`, if
//!   riemann > 0 `tvd`, `compiler`, `precision`.
//!
//! # Extending the flow
//!
//! Each block is a small method of the private `Parser`; a code list (`KERNELS`, `VISCOSITIES`,
//! …) says which answers are valid. A new answer value that asks more questions adds its code
//! to the list and a branch calling a new block method; a trailing block reached only from new
//! answers goes into `Parser::trailing_blocks`, which legacy files never enter.

use super::{
    Answer, AnswerValue, BeachGeometry, BodySpec, BoxGeometry, Case, FrequencySpec, GateSpec,
    Geometry, Initial, ObstacleSpec, PaddleSpec, Region, SolitarySpec, WallSpec, WedgeSpec,
};
use crate::error::{Error, Location, Result};
use crate::fortran::ld_read::{Item, Kind, LdReader, Value, Warning};
use crate::fortran::numbers::{parse_f64, parse_int};
use crate::io::Dim;
use std::path::{Path, PathBuf};

/// Whether the 3D floating-body block starts with a "Type of Floating Object" question
/// (FORMATS.md §8.3 note N1: unresolved). 2D always asks it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FbType {
    /// A body block whose first line holds exactly one integer value starts with the type
    /// answer; otherwise it starts with the dimensions (which always hold three values).
    #[default]
    Auto,
    /// Every 3D body block starts with the type answer.
    Yes,
    /// No 3D body block has a type answer (type 1, square, as in the guide's table 6).
    No,
}

/// How to read a case file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ParseOptions {
    /// Which generator's questions to follow: SPHysicsgen_2D or SPHysicsgen_3D.
    pub dim: Dim,
    /// The 3D floating-body type question (ignored in 2D).
    pub fbtype: FbType,
}

/// Parses the text of a case file (`file` names it in errors and is where relative paddle file
/// names are looked up first).
pub fn parse_case(file: &Path, text: &str, opts: &ParseOptions) -> Result<Case> {
    check_characters(file, text.as_bytes())?;
    Parser::new(file, text, opts).run()
}

impl Case {
    /// Reads and parses a case file (UTF-8 text; NUL and other binary bytes are refused with a
    /// located error).
    pub fn read(path: &Path, opts: &ParseOptions) -> Result<Case> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        let not_utf8 = std::str::from_utf8(&bytes).err().map(|e| e.valid_up_to());
        let control = first_control(&bytes);
        if let Some(pos) = not_utf8.filter(|&p| control.is_none_or(|c| p < c)) {
            let found = format!("byte 0x{:02x} (not UTF-8)", bytes[pos]);
            return Err(binary_error(path, &bytes, pos, found));
        }
        check_characters(path, &bytes)?;
        let text = String::from_utf8(bytes).map_err(|e| {
            let pos = e.utf8_error().valid_up_to();
            let found = format!("byte 0x{:02x} (not UTF-8)", e.as_bytes()[pos]);
            binary_error(path, e.as_bytes(), pos, found)
        })?;
        parse_case(path, &text, opts)
    }
}

/// Position of the first NUL or control byte other than tab, LF, CR and form feed.
fn first_control(bytes: &[u8]) -> Option<usize> {
    bytes
        .iter()
        .position(|&b| b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0c))
}

/// Refuses NUL and control bytes other than tab, LF, CR and form feed.
fn check_characters(path: &Path, bytes: &[u8]) -> Result<()> {
    match first_control(bytes) {
        Some(pos) => {
            let found = match bytes[pos] {
                0 => "byte 0x00 (NUL)".to_string(),
                b => format!("control byte 0x{b:02x}"),
            };
            Err(binary_error(path, bytes, pos, found))
        }
        None => Ok(()),
    }
}

fn binary_error(path: &Path, bytes: &[u8], pos: usize, found: String) -> Error {
    let line = bytes[..pos].iter().filter(|&&b| b == b'\n').count() + 1;
    let line_start = bytes[..pos]
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1);
    Error::parse(
        Location::new(path, line).with_column(pos - line_start + 1),
        "file content",
        "UTF-8 text (a case file is text; comments may hold any UTF-8)",
        found,
    )
}

// ---------------------------------------------------------------------------------------------
// Valid codes (one list per menu; a new code is added here and handled in its block).

/// `i_restartRun` (not checked by SPHysicsgen: other values only warn).
const RESTARTS: &[i32] = &[0, 1, 2, 3];
/// `i_kernel`.
const KERNELS: &[i32] = &[1, 2, 3, 5];
/// `i_algorithm`.
const ALGORITHMS: &[i32] = &[1, 2, 3, 4];
/// `i_densityFilter`.
const FILTERS: &[i32] = &[0, 1, 2];
/// `i_densityFilter` in 3D: 10, 11, 12 (the filter 0, 1, 2 with particle shifting after each
/// step, rough flume only) and 20, 21, 22 (the same with the momentum-conserving velocity
/// correction) are ours; the case stores the filter with [`Case::shifting`].
const FILTERS_3D: &[i32] = &[0, 1, 2, 10, 11, 12, 20, 21, 22];
/// `i_kernelcorrection`.
const CORRECTIONS: &[i32] = &[0, 1, 2];
/// `i_viscos` (4, the mixing-length SPS, is ours).
const VISCOSITIES: &[i32] = &[1, 2, 3, 4];
/// Mixing-length distributions (viscosity 4).
const MIXINGS: &[i32] = &[1, 2, 3, 4];
/// Roughness-drag variants (flume).
const DRAGS: &[i32] = &[0, 1, 2, 3];
/// `i_EoS`.
const EOS: &[i32] = &[1, 2, 3];
/// `iBC`.
const BCS: &[i32] = &[1, 2];
/// `iBC` in 3D: 3 (dynamic boundaries whose density is the continuity equation's exact
/// integral, rough flume only) is ours; the case stores it as 2 with [`Case::wall_density`] = 1.
/// 12 and 13 (ours, rough flume only) are 2 and 3 with every dynamic boundary particle at the
/// fluid's mass instead of SPHysicsgen's half ([`Case::wall_mass`] = 1).
const BCS_3D: &[i32] = &[1, 2, 3, 12, 13];
/// `i_geometry` in SPHysicsgen_2D.
const GEOMETRIES: &[i32] = &[1, 2, 3];
/// `i_geometry` in SPHysicsgen_3D (4, the rough flume, is ours).
const GEOMETRIES_3D: &[i32] = &[1, 2, 3, 4];
/// `lattice`.
const LATTICES: &[i32] = &[1, 2];
/// Obstacle shape.
const SHAPES: &[i32] = &[1, 2];
/// Kind of rectangular obstacle.
const OBSTACLE_KINDS: &[i32] = &[1, 2];
/// `i_paddleType`.
const PADDLE_TYPES: &[i32] = &[1, 2, 3];
/// Floating-body type.
const BODY_TYPES: &[i32] = &[1, 2];
/// Initial condition.
const INITIALS: &[i32] = &[1, 2, 3];
/// `iRiemannSolver` (not checked by SPHysicsgen: other values only warn).
const RIEMANNS: &[i32] = &[0, 1, 2];
/// Precision of x, y, z.
const PRECISIONS: &[i32] = &[1, 2];

// ---------------------------------------------------------------------------------------------
// The questions as SPHysicsgen words them (from the guide's tables and the shipped case files).

const Q_RESTART: &str = "Choose starting options (0 new, 1 restart, 2 new with checkpointing, \
                         3 restart with checkpointing)";
const Q_KERNEL: &str = "Kind of kernel (1 Gaussian, 2 Quadratic, 3 Cubic spline, 5 Wendland)";
const Q_ALGORITHM: &str =
    "Time-stepping algorithm (1 Predictor-corrector, 2 Verlet, 3 Symplectic, 4 Beeman)";
const Q_VERLET: &str = "ndt_VerletPerform (Verlet: steps between Euler steps)";
const Q_FILTER: &str = "Density filter (0 None, 1 Shepard, 2 MLS)";
const Q_FILTER_3D: &str = "Density filter (0 None, 1 Shepard, 2 MLS; + 10: with particle \
                           shifting, + 20: shifting with the momentum-conserving velocity \
                           correction; rough flume only)";
const Q_SHIFTING: &str = "Particle shifting: coefficient A (Lind et al. 2012: 2), cap per step \
                          (fraction of dx)";
const Q_FILTER_NDT: &str = "ndt_FilterPerform (steps between density filter applications)";
const Q_CORRECTION: &str =
    "Kernel correction (0 None, 1 Kernel correction, 2 Gradient kernel correction)";
const Q_VISCOSITY: &str = "Kind of viscosity (1 Artificial, 2 Laminar, 3 Laminar+SPS)";
const Q_VISCOS_VAL: &str =
    "Viscosity value (alpha if artificial viscosity, else kinematic viscosity)";
const Q_VORTICITY: &str = "Vorticity printing (1 yes)";
const Q_EOS: &str = "Equation of state (1 Tait, 2 Ideal gas, 3 Morris)";
const Q_H_SWL: &str = "Maximum depth (h_SWL) to calculate B";
const Q_COEF: &str = "Coefficient of speed of sound (recommended 10-40)";
const Q_TE0: &str = "Initial thermal energy TE0 (ideal gas)";
const Q_BC: &str = "Boundary conditions (1 Repulsive force, 2 Dalrymple)";
const Q_VISC_WALL: &str = "Wall viscosity value for repulsive force BC";
const Q_DBC: &str = "ndt_DBCPerform (1 means no correction)";
const Q_GEOMETRY: &str = "Geometry of the zone (1 BOX, 2 BEACH, 3 COMPLEX GEOMETRY)";
const Q_LATTICE: &str = "Initial fluid particle structure (1 SC, 2 BCC)";
const Q_DIMS: [&str; 2] = ["Box dimension LX,LZ", "Box dimension LX,LY,LZ"];
const Q_SPACING: [&str; 2] = ["Spacing dx,dz", "Spacing dx,dy,dz"];
const Q_BETA: &str = "Inclination of floor in X (beta)";
const Q_TITA: &str = "Inclination of floor in Y (tita)";
const Q_PERIODIC: &str = "Periodic lateral boundaries in X, Y and Z directions (1 yes)";
const Q_NO_LEFT_WALL: &str = "If wavemaker will be added, left wall is not needed (1 yes)";
const Q_WALL_ADD: &str = "Add wall (1 yes)";
const Q_WALL_X: &str = "Wall position in X (Xwall)";
const Q_WALL_Z: &str = "Wall height (Zwall)";
const Q_WALL_ANOTHER: &str = "Add another wall (1 yes)";
const Q_WALL_SLOT: &str = "Add wall with slot (1 yes)";
const Q_WALL_HOLE: &str = "Add wall with round hole (1 yes)";
const Q_OBST_ADD: &str = "Add obstacle (1 yes)";
const Q_OBST_SHAPE: &str = "Choose obstacle (1 rectangular, 2 trapezoid)";
const Q_OBST_KIND: &str = "Kind of obstacle (1 Solid, 2 With solid walls)";
const Q_OBST_NDENS: &str = "Density of points ndens (dx_new = dx_old/ndens)";
const Q_OBST_X: &str = "Obstacle XMin, XMax";
const Q_OBST_Y: &str = "Obstacle YMin, YMax";
const Q_OBST_Z: &str = "Obstacle ZMin, ZMax";
const Q_OBST_SLOPE: &str = "Obstacle inclination (beta, degrees)";
const Q_TRAP_START: &str = "(x,z)-start of trapezoid";
const Q_TRAP_TOP_START: &str = "(x,z)-start of trapezoid top";
const Q_TRAP_TOP_END: &str = "(x,z)-finish of trapezoid top";
const Q_TRAP_END: &str = "(x,z)-finish of trapezoid";
const Q_TRAP_Y: &str = "YYMin, YYmax of trapezoid";
const Q_OBST_ANOTHER: &str = "Add another obstacle (1 yes)";
const Q_WM_ADD: &str = "Add wavemaker (1 yes)";
const Q_WM_TYPE: &str = "Paddle type (1 Piston, 2 Piston-flap, 3 Piston with prescribed motion)";
const Q_WM_X: &str = "X_PaddleCentre";
const Q_WM_SWL: &str = "paddle_SWL";
const Q_WM_FLAP: &str = "flap_length (distance of pivot point under bed)";
const Q_WM_FILE: &str = "Filename of prescribed motion";
const Q_WM_Y: &str = "YYMin, YYmax of the wavemaker";
const Q_WM_Z: &str = "ZZMin, ZZmax of the wavemaker";
const Q_WM_T: &str = "Initial time of wavemaker (twavemaker)";
const Q_WM_NFREQ: &str = "Number of frequencies";
const Q_WM_AMPLITUDE: &str = "Wavemaker amplitude";
const Q_WM_STROKE: &str = "Wavemaker stroke (2*amplitude)";
const Q_WM_PERIOD: &str = "Period";
const Q_WM_PHASE: &str = "Phase";
const Q_WM_TWINITIAL: &str = "twinitial";
const Q_WM_ANOTHER: &str = "Add another wavemaker (1 yes)";
const Q_GATE_ADD: &str = "Add gate (1 yes)";
const Q_GATE_X: &str = "Gate position in X (Xgate)";
const Q_GATE_Y: &str = "Gate YMin, YMax";
const Q_GATE_Z: &str = "Gate height ZMin, ZMax";
const Q_GATE_V: [&str; 2] = [
    "Gate velocity VXgate, VZgate",
    "Gate velocity VXgate, VYgate, VZgate",
];
const Q_GATE_T: &str = "Gate start time (tgate)";
const Q_GATE_ANOTHER: &str = "Add new gate (1 yes)";
const Q_WEDGE_ADD: &str = "Add sliding Raichlen wedge (1 yes)";
const Q_WEDGE_TOP: &str = "Block-top elevation above SWL";
const Q_WEDGE_SW: &str = "Wedge specific weight";
const Q_WEDGE_SIZE: &str = "block_length, block_height, block_width";
const Q_WEDGE_D: [&str; 2] = ["Block dxW, dzW", "Block dxW, dyW, dzW"];
const Q_BODY_ADD: &str = "Add floating body (1 yes)";
const Q_BODY_TYPE: &str = "Type of floating object (1 Square, 2 Antifer)";
const Q_BODY_DIMS: [&str; 2] = [
    "Floating body X & Z dimensions",
    "Floating body X, Y & Z dimensions",
];
const Q_BODY_ANTIFER: &str = "Antifer bottom, top, height";
const Q_BODY_SW: &str = "Floating body specific weight";
const Q_BODY_CORNER: [&str; 2] = [
    "x,z of bottom left corner of the floating body",
    "x,y,z of bottom left corner of the floating body",
];
const Q_BODY_COG: [&str; 2] = [
    "(x,z) shift of centre of gravity",
    "(x,y,z) shift of centre of gravity",
];
const Q_BODY_VEL: [&str; 2] = [
    "Initial U,W velocity of the floating body",
    "Initial U,V,W velocity of the floating body",
];
const Q_BODY_ANGLE_OMEGA: &str = "Initial body angle and rotation rate (omega)";
const Q_BODY_ANGLE: &str = "Initial body angle in X, Y, Z directions";
const Q_BODY_OMEGA: &str = "Initial rotation rate (omega) in X, Y, Z directions";
const Q_BODY_FRICTION: &str = "Coefficient of friction";
const Q_BODY_ANOTHER: &str = "Add another floating body (1 yes)";
const Q_INITIAL: &str = "Initial conditions (1 set particles, 2 fill regions, 3 drop)";
const Q_SET_COUNT: &str = "Number of particles";
const Q_SET_POS: [&str; 2] = ["Particle position x,z", "Particle position x,y,z"];
const Q_SET_VEL: [&str; 2] = ["Particle velocity u,w", "Particle velocity u,v,w"];
const Q_FILL_CORRECT: &str = "Correct pressure at boundaries (1 yes)";
const Q_FILL_X: &str = "Cube containing particles: XMin, XMax";
const Q_FILL_Y: &str = "Cube containing particles: YMin, YMax";
const Q_FILL_Z: &str = "Cube containing particles: ZMin, ZMax";
const Q_FILL_ANOTHER: &str = "Fill a new region (1 yes)";
const Q_DROP_CENTRE: [&str; 2] = ["Drop centre Xc,Zc", "Drop centre Xc,Yc,Zc"];
const Q_DROP_RADIUS: &str = "Drop radius";
const Q_DROP_VEL: [&str; 2] = ["Drop velocity u,w", "Drop velocity u,v,w"];
const Q_FLAT_LENGTH: &str = "Length of flat domain";
const Q_BEACH_SLOPE: &str = "Slope (deg) of the inclined plane (beta)";
const Q_BEACH_WM: &str = "If wavemaker will be added, left panel is not needed (1 yes)";
const Q_WATER_FLAT: &str = "Add water in the flat region (1 yes)";
const Q_WATER_INCLINED: &str = "Add water in the inclined region (1 yes)";
const Q_SOL_ADD: &str = "Add a solitary wave (1 yes)";
const Q_SOL_X: &str = "Solitary wave XMin, XMax";
const Q_SOL_Y: &str = "Solitary wave YMin, YMax";
const Q_SOL_ZMIN: &str = "Solitary wave ZMin";
const Q_SOL_DEPTH: &str = "Solitary wave still-water depth";
const Q_SOL_AMPLITUDE: &str = "Solitary wave amplitude";
const Q_SOL_X0: &str = "Solitary wave crest position x0";
const Q_TMAX_OUT: &str = "Input the tmax and out";
const Q_TREC_INI: &str = "Initial time of outputting general data (trec_ini)";
const Q_DETAIL: &str = "Detailed recording: out_detail, start, end";
const Q_DT: &str = "Input dt, i_var_dt";
const Q_CFL: &str = "CFL number (0.1-0.5)";
const Q_H_COEF: [&str; 2] = [
    "h=coefficient*sqrt(dx*dx+dz*dz): coefficient",
    "h=coefficient*sqrt(dx*dx+dy*dy+dz*dz): coefficient",
];
const Q_RIEMANN: &str = "Use of Riemann solver (0 None, 1 Conservative (Vila), \
                         2 Non-conservative (Parshikov))";
const Q_TVD: &str = "Use TVD, slope limiter (iTVD, beta_lim)";
const Q_COMPILER: &str =
    "Which compiler is desired (1 gfortran, 2 ifort, 3 win_ifort/CVF, 4 Silverfrost FTN95)";
const Q_PRECISION: &str = "Precision of XYZ variables (1 Single, 2 Double)";
const Q_MIXING: &str = "Mixing-length SPS: distribution (1 directional, 2 isotropic, \
                        3 anisotropic, 4 bed only), kappa (0 = 0.40)";
const Q_FLUME_DIMS: &str = "Rough flume: periodic length L, width B, depth H";
const Q_FLUME_DX: &str = "Rough flume: particle spacing dx";
const Q_FLUME_SLOPE: &str = "Rough flume: bed slope S0";
const Q_FLUME_VELOCITY: &str =
    "Rough flume: initial bulk velocity and power-law exponent m (U = Umax (z/H)^(1/m); \
     0 = developed start)";
const Q_FLUME_ROUGHNESS: &str =
    "Rough flume: roughness sphere diameter D and crest height h_d (0 0 = smooth bed)";
const Q_FLUME_DRAG: &str = "Rough flume: drag coefficient Cd, bed/wall ratio k (0 = default), \
                            drag variant (0 default, 1 full speed, 2 resolved, 3 no wall drag), \
                            sampling (0 at the particle, 1 layer average, 2 layer average with the \
                            first layer at the cap's own velocity)";
const Q_FLUME_REFERENCE: &str = "Rough flume: measured datum y0, bulk velocity, shear \
                                 velocity u*, roughness ks (0 = unknown)";

/// Every question: stable id, 2D wording, 3D wording (in flow order).
const QUESTIONS: &[(&str, &str, &str)] = &[
    ("restart", Q_RESTART, Q_RESTART),
    ("kernel", Q_KERNEL, Q_KERNEL),
    ("algorithm", Q_ALGORITHM, Q_ALGORITHM),
    ("ndt_verlet_perform", Q_VERLET, Q_VERLET),
    ("density_filter", Q_FILTER, Q_FILTER_3D),
    ("ndt_filter_perform", Q_FILTER_NDT, Q_FILTER_NDT),
    ("shifting", Q_SHIFTING, Q_SHIFTING),
    ("kernel_correction", Q_CORRECTION, Q_CORRECTION),
    ("viscosity", Q_VISCOSITY, Q_VISCOSITY),
    ("viscos_val", Q_VISCOS_VAL, Q_VISCOS_VAL),
    ("vorticity", Q_VORTICITY, Q_VORTICITY),
    ("eos", Q_EOS, Q_EOS),
    ("h_swl", Q_H_SWL, Q_H_SWL),
    ("coef_sound", Q_COEF, Q_COEF),
    ("te0", Q_TE0, Q_TE0),
    ("bc", Q_BC, Q_BC),
    ("visc_wall", Q_VISC_WALL, Q_VISC_WALL),
    ("ndt_dbc_perform", Q_DBC, Q_DBC),
    ("geometry", Q_GEOMETRY, Q_GEOMETRY),
    ("lattice", Q_LATTICE, Q_LATTICE),
    ("box.dims", Q_DIMS[0], Q_DIMS[1]),
    ("box.spacing", Q_SPACING[0], Q_SPACING[1]),
    ("box.beta", Q_BETA, Q_BETA),
    ("box.tita", Q_TITA, Q_TITA),
    ("periodicity", Q_PERIODIC, Q_PERIODIC),
    ("box.no_left_wall", Q_NO_LEFT_WALL, Q_NO_LEFT_WALL),
    ("wall.add", Q_WALL_ADD, Q_WALL_ADD),
    ("wall.x", Q_WALL_X, Q_WALL_X),
    ("wall.z", Q_WALL_Z, Q_WALL_Z),
    ("wall.another", Q_WALL_ANOTHER, Q_WALL_ANOTHER),
    ("wall_slot.add", Q_WALL_SLOT, Q_WALL_SLOT),
    ("wall_hole.add", Q_WALL_HOLE, Q_WALL_HOLE),
    ("obstacle.add", Q_OBST_ADD, Q_OBST_ADD),
    ("obstacle.shape", Q_OBST_SHAPE, Q_OBST_SHAPE),
    ("obstacle.kind", Q_OBST_KIND, Q_OBST_KIND),
    ("obstacle.ndens", Q_OBST_NDENS, Q_OBST_NDENS),
    ("obstacle.x", Q_OBST_X, Q_OBST_X),
    ("obstacle.y", Q_OBST_Y, Q_OBST_Y),
    ("obstacle.z", Q_OBST_Z, Q_OBST_Z),
    ("obstacle.slope", Q_OBST_SLOPE, Q_OBST_SLOPE),
    ("obstacle.start", Q_TRAP_START, Q_TRAP_START),
    ("obstacle.top_start", Q_TRAP_TOP_START, Q_TRAP_TOP_START),
    ("obstacle.top_end", Q_TRAP_TOP_END, Q_TRAP_TOP_END),
    ("obstacle.end", Q_TRAP_END, Q_TRAP_END),
    ("obstacle.trap_y", Q_TRAP_Y, Q_TRAP_Y),
    ("obstacle.another", Q_OBST_ANOTHER, Q_OBST_ANOTHER),
    ("wavemaker.add", Q_WM_ADD, Q_WM_ADD),
    ("wavemaker.type", Q_WM_TYPE, Q_WM_TYPE),
    ("wavemaker.x_centre", Q_WM_X, Q_WM_X),
    ("wavemaker.swl", Q_WM_SWL, Q_WM_SWL),
    ("wavemaker.flap_length", Q_WM_FLAP, Q_WM_FLAP),
    ("wavemaker.file", Q_WM_FILE, Q_WM_FILE),
    ("wavemaker.y", Q_WM_Y, Q_WM_Y),
    ("wavemaker.z", Q_WM_Z, Q_WM_Z),
    ("wavemaker.t_start", Q_WM_T, Q_WM_T),
    ("wavemaker.nfreq", Q_WM_NFREQ, Q_WM_NFREQ),
    ("wavemaker.amplitude", Q_WM_AMPLITUDE, Q_WM_AMPLITUDE),
    ("wavemaker.stroke", Q_WM_STROKE, Q_WM_STROKE),
    ("wavemaker.period", Q_WM_PERIOD, Q_WM_PERIOD),
    ("wavemaker.phase", Q_WM_PHASE, Q_WM_PHASE),
    ("wavemaker.twinitial", Q_WM_TWINITIAL, Q_WM_TWINITIAL),
    ("wavemaker.another", Q_WM_ANOTHER, Q_WM_ANOTHER),
    ("gate.add", Q_GATE_ADD, Q_GATE_ADD),
    ("gate.x", Q_GATE_X, Q_GATE_X),
    ("gate.y", Q_GATE_Y, Q_GATE_Y),
    ("gate.z", Q_GATE_Z, Q_GATE_Z),
    ("gate.v", Q_GATE_V[0], Q_GATE_V[1]),
    ("gate.t", Q_GATE_T, Q_GATE_T),
    ("gate.another", Q_GATE_ANOTHER, Q_GATE_ANOTHER),
    ("body.add", Q_BODY_ADD, Q_BODY_ADD),
    ("body.type", Q_BODY_TYPE, Q_BODY_TYPE),
    ("body.dims", Q_BODY_DIMS[0], Q_BODY_DIMS[1]),
    ("body.antifer_dims", Q_BODY_ANTIFER, Q_BODY_ANTIFER),
    ("body.specific_weight", Q_BODY_SW, Q_BODY_SW),
    ("body.corner", Q_BODY_CORNER[0], Q_BODY_CORNER[1]),
    ("body.cog_shift", Q_BODY_COG[0], Q_BODY_COG[1]),
    ("body.velocity", Q_BODY_VEL[0], Q_BODY_VEL[1]),
    ("body.angle_omega", Q_BODY_ANGLE_OMEGA, Q_BODY_ANGLE_OMEGA),
    ("body.angle", Q_BODY_ANGLE, Q_BODY_ANGLE),
    ("body.omega", Q_BODY_OMEGA, Q_BODY_OMEGA),
    ("body.friction", Q_BODY_FRICTION, Q_BODY_FRICTION),
    ("body.another", Q_BODY_ANOTHER, Q_BODY_ANOTHER),
    ("initial", Q_INITIAL, Q_INITIAL),
    ("set.count", Q_SET_COUNT, Q_SET_COUNT),
    ("set.position", Q_SET_POS[0], Q_SET_POS[1]),
    ("set.velocity", Q_SET_VEL[0], Q_SET_VEL[1]),
    ("fill.correct_pressure", Q_FILL_CORRECT, Q_FILL_CORRECT),
    ("fill.x", Q_FILL_X, Q_FILL_X),
    ("fill.y", Q_FILL_Y, Q_FILL_Y),
    ("fill.z", Q_FILL_Z, Q_FILL_Z),
    ("fill.another", Q_FILL_ANOTHER, Q_FILL_ANOTHER),
    ("drop.centre", Q_DROP_CENTRE[0], Q_DROP_CENTRE[1]),
    ("drop.radius", Q_DROP_RADIUS, Q_DROP_RADIUS),
    ("drop.velocity", Q_DROP_VEL[0], Q_DROP_VEL[1]),
    ("beach.flat_length", Q_FLAT_LENGTH, Q_FLAT_LENGTH),
    ("beach.slope", Q_BEACH_SLOPE, Q_BEACH_SLOPE),
    ("beach.wavemaker", Q_BEACH_WM, Q_BEACH_WM),
    ("wedge.add", Q_WEDGE_ADD, Q_WEDGE_ADD),
    ("wedge.top", Q_WEDGE_TOP, Q_WEDGE_TOP),
    ("wedge.specific_weight", Q_WEDGE_SW, Q_WEDGE_SW),
    ("wedge.size", Q_WEDGE_SIZE, Q_WEDGE_SIZE),
    ("wedge.spacing", Q_WEDGE_D[0], Q_WEDGE_D[1]),
    ("beach.water_flat", Q_WATER_FLAT, Q_WATER_FLAT),
    ("beach.water_inclined", Q_WATER_INCLINED, Q_WATER_INCLINED),
    ("solitary.add", Q_SOL_ADD, Q_SOL_ADD),
    ("solitary.x", Q_SOL_X, Q_SOL_X),
    ("solitary.y", Q_SOL_Y, Q_SOL_Y),
    ("solitary.zmin", Q_SOL_ZMIN, Q_SOL_ZMIN),
    ("solitary.depth", Q_SOL_DEPTH, Q_SOL_DEPTH),
    ("solitary.amplitude", Q_SOL_AMPLITUDE, Q_SOL_AMPLITUDE),
    ("solitary.x0", Q_SOL_X0, Q_SOL_X0),
    ("tmax_out", Q_TMAX_OUT, Q_TMAX_OUT),
    ("trec_ini", Q_TREC_INI, Q_TREC_INI),
    ("detail", Q_DETAIL, Q_DETAIL),
    ("dt", Q_DT, Q_DT),
    ("cfl", Q_CFL, Q_CFL),
    ("h_coefficient", Q_H_COEF[0], Q_H_COEF[1]),
    ("riemann", Q_RIEMANN, Q_RIEMANN),
    ("tvd", Q_TVD, Q_TVD),
    ("compiler", Q_COMPILER, Q_COMPILER),
    ("precision", Q_PRECISION, Q_PRECISION),
    ("mixing", Q_MIXING, Q_MIXING),
    ("flume.dims", Q_FLUME_DIMS, Q_FLUME_DIMS),
    ("flume.spacing", Q_FLUME_DX, Q_FLUME_DX),
    ("flume.slope", Q_FLUME_SLOPE, Q_FLUME_SLOPE),
    ("flume.velocity", Q_FLUME_VELOCITY, Q_FLUME_VELOCITY),
    ("flume.roughness", Q_FLUME_ROUGHNESS, Q_FLUME_ROUGHNESS),
    ("flume.drag", Q_FLUME_DRAG, Q_FLUME_DRAG),
    ("flume.reference", Q_FLUME_REFERENCE, Q_FLUME_REFERENCE),
];

/// The wording of question `id` (an [`Answer::question`]) in the `dim` flow, or None for an
/// unknown id. The same text names the question in every error about its answer.
pub fn question_text(id: &str, dim: Dim) -> Option<&'static str> {
    QUESTIONS
        .iter()
        .find(|q| q.0 == id)
        .map(|q| if dim == Dim::Three { q.2 } else { q.1 })
}

/// Every question id, in flow order (2D and 3D together).
pub fn question_ids() -> impl Iterator<Item = &'static str> {
    QUESTIONS.iter().map(|q| q.0)
}

// ---------------------------------------------------------------------------------------------

/// One answer: the items read (each knows its line and column).
struct Ans {
    items: Vec<Item>,
}

impl Ans {
    fn int(&self, k: usize) -> i32 {
        // The reader only accepts values that fit a default INTEGER.
        self.items[k].int_or(0) as i32
    }

    fn real(&self, k: usize) -> f64 {
        self.items[k].real_or(0.0)
    }
}

/// An INTEGER answer: its value, location, and whether the file gave a null value.
struct Code {
    value: i32,
    loc: Location,
    line: usize,
    null: bool,
}

impl Code {
    /// The answer as found in the file, for messages.
    fn found(&self) -> String {
        if self.null {
            "a null value (empty field or '/'), which keeps the default 0".to_string()
        } else {
            self.value.to_string()
        }
    }
}

struct Parser<'o> {
    rd: LdReader,
    opts: &'o ParseOptions,
    /// Folder of the case file ("" for a bare file name).
    dir: PathBuf,
    transcript: Vec<Answer>,
    warnings: Vec<Warning>,
}

impl<'o> Parser<'o> {
    fn new(file: &Path, text: &str, opts: &'o ParseOptions) -> Self {
        Self {
            rd: LdReader::new(file, text),
            opts,
            dir: file.parent().map(Path::to_path_buf).unwrap_or_default(),
            transcript: Vec::new(),
            warnings: Vec::new(),
        }
    }

    fn three(&self) -> bool {
        self.opts.dim == Dim::Three
    }

    /// The wording of question `id` in this flow (the id itself if it is missing from
    /// `QUESTIONS`, which the tests rule out).
    fn text(&self, id: &'static str) -> &'static str {
        question_text(id, self.opts.dim).unwrap_or(id)
    }

    fn loc(&self, it: &Item) -> Location {
        self.rd.loc(it.line, Some(it.column))
    }

    /// The error for answer `it`: `field` names the question, then what was expected and found.
    fn reject(
        &self,
        it: &Item,
        field: impl Into<String>,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Error {
        Error::parse(self.loc(it), field, expected, found)
    }

    /// The line of the last answer to question `id` (0 if none).
    fn line_of(&self, id: &str) -> usize {
        self.transcript
            .iter()
            .rev()
            .find(|a| a.question == id)
            .map_or(0, |a| a.line)
    }

    fn warn(&mut self, location: Location, message: String) {
        self.warnings.push(Warning { location, message });
    }

    // --- one read statement -------------------------------------------------------------------

    /// Asks question `id`: one list-directed read of `vars`, recorded in the transcript.
    fn ask(&mut self, id: &'static str, vars: &[(&str, Kind)]) -> Result<Ans> {
        let text = self.text(id);
        let names: Vec<String> = if vars.len() == 1 {
            vec![text.to_string()]
        } else {
            vars.iter().map(|(v, _)| format!("{text} [{v}]")).collect()
        };
        let fields: Vec<(&str, Kind)> = names
            .iter()
            .zip(vars)
            .map(|(n, &(_, k))| (n.as_str(), k))
            .collect();
        let result = self.rd.read(&fields);
        let mut warnings = self.rd.take_warnings();
        if vars.len() > 1 {
            // The reader lists every variable by its field name; name them once instead.
            let full = names.join(", ");
            let short = vars.iter().map(|v| v.0).collect::<Vec<_>>().join(", ");
            for w in &mut warnings {
                w.message = w
                    .message
                    .replace(&format!("({full})"), &format!("{text} ({short})"));
            }
            if let Err(Error::Parse(p)) = &result {
                let mut p = p.clone();
                for (n, v) in names.iter().zip(vars) {
                    p.expected = p.expected.replace(n.as_str(), v.0);
                }
                self.warnings.extend(warnings);
                return Err(Error::Parse(p));
            }
        }
        self.warnings.extend(warnings);
        let items = result?;
        let values = items
            .iter()
            .zip(vars)
            .map(|(it, &(_, k))| match k {
                Kind::Int => AnswerValue::Int(it.int_or(0)),
                Kind::Real => AnswerValue::Real(it.real_or(0.0)),
                Kind::Str => AnswerValue::Str(it.str_or("")),
            })
            .collect();
        let line = items.first().map_or(self.rd.line(), |it| it.line);
        self.transcript.push(Answer {
            question: id,
            line,
            values,
        });
        Ok(Ans { items })
    }

    /// One INTEGER.
    fn int(&mut self, id: &'static str) -> Result<Code> {
        let a = self.ask(id, &[("", Kind::Int)])?;
        Ok(Code {
            value: a.int(0),
            loc: self.loc(&a.items[0]),
            line: a.items[0].line,
            null: a.items[0].value.is_none(),
        })
    }

    /// One REAL.
    fn real(&mut self, id: &'static str) -> Result<f64> {
        Ok(self.ask(id, &[("", Kind::Real)])?.real(0))
    }

    /// N REALs named `names`.
    fn reals<const N: usize>(&mut self, id: &'static str, names: [&str; N]) -> Result<[f64; N]> {
        let vars: Vec<(&str, Kind)> = names.iter().map(|n| (*n, Kind::Real)).collect();
        let a = self.ask(id, &vars)?;
        Ok(std::array::from_fn(|k| a.real(k)))
    }

    /// An (x, y, z) answer: 3 values in 3D, (x, z) in 2D with y = 0.
    fn xyz(&mut self, id: &'static str, names: [&str; 3]) -> Result<[f64; 3]> {
        if self.three() {
            self.reals(id, names)
        } else {
            let [x, z] = self.reals(id, [names[0], names[2]])?;
            Ok([x, 0.0, z])
        }
    }

    /// A (min, max) pair.
    fn pair(&mut self, id: &'static str, names: [&str; 2]) -> Result<[f64; 2]> {
        self.reals(id, names)
    }

    /// A menu answer that must be one of `allowed` (`what` names the menu in the message).
    fn code(&mut self, id: &'static str, allowed: &[i32], what: &str) -> Result<Code> {
        let c = self.int(id)?;
        if !allowed.contains(&c.value) {
            return Err(Error::parse(
                c.loc.clone(),
                self.text(id),
                format!(
                    "{} (SPHysicsgen stops on any other {what})",
                    list_codes(allowed)
                ),
                c.found(),
            ));
        }
        Ok(c)
    }

    /// A yes/no answer: only 1 means yes (as in SPHysicsgen's `if (answer == 1)`); any value
    /// other than 0 and 1 is taken as no, with a warning.
    fn yes(&mut self, id: &'static str) -> Result<bool> {
        let c = self.int(id)?;
        self.warn_if_not_yes_no(id, &c);
        Ok(c.value == 1)
    }

    /// Warns when a yes/no answer is neither 0 nor 1.
    fn warn_if_not_yes_no(&mut self, id: &'static str, c: &Code) {
        if c.value != 0 && c.value != 1 {
            let text = self.text(id);
            self.warn(
                c.loc.clone(),
                format!(
                    "{text}: answer {} is taken as no (only 1 means yes)",
                    c.value
                ),
            );
        }
    }

    // --- the whole flow -----------------------------------------------------------------------

    fn run(mut self) -> Result<Case> {
        let mut c = Case {
            dim: self.opts.dim,
            restart: 0,
            kernel: 0,
            algorithm: 0,
            ndt_verlet_perform: 0,
            density_filter: 0,
            ndt_filter_perform: 0,
            shifting: None,
            kernel_correction: 0,
            viscosity: 0,
            viscos_val: 0.0,
            mixing: None,
            vorticity: 0,
            eos: 0,
            h_swl: 0.0,
            coef_sound: 0.0,
            te0: 0.0,
            bc: 0,
            wall_density: 0,
            wall_mass: 0,
            visc_wall: 0.0,
            ndt_dbc_perform: 0,
            lattice: 0,
            geometry: Geometry::External,
            tmax: 0.0,
            out: 0.0,
            trec_ini: 0.0,
            dtrec_det: 0.0,
            t_sta_det: 0.0,
            t_end_det: 0.0,
            dt: 0.0,
            ivar_dt: 0,
            cfl: 0.0,
            h_coefficient: 0.0,
            riemann: 0,
            itvd: 0,
            beta_lim: 0.0,
            compiler: 0,
            precision: 0,
            transcript: Vec::new(),
            warnings: Vec::new(),
            source: self.rd.file().to_path_buf(),
        };
        self.header(&mut c)?;
        let geometry = self.geometry_choice(&mut c)?;
        if c.shifting.is_some() && geometry != 4 {
            return Err(Error::parse(
                Location::new(self.rd.file(), self.line_of("density_filter")),
                Q_FILTER_3D,
                "0, 1 or 2 (10-12 and 20-22, particle shifting, need the rough flume: geometry 4)",
                format!(
                    "{} with geometry {geometry}",
                    c.density_filter + 10 * (c.shifting.map_or(0, |s| s.correction) + 1)
                ),
            ));
        }
        if (c.wall_density == 1 || c.wall_mass == 1) && geometry != 4 {
            return Err(Error::parse(
                Location::new(self.rd.file(), self.line_of("bc")),
                Q_BC,
                "1 or 2 (3, dynamic boundaries whose density follows the fluid positions, \
                 and 12 and 13, dynamic boundaries at the fluid's mass, need the rough flume: \
                 geometry 4)",
                format!(
                    "{} with geometry {geometry}",
                    c.bc + c.wall_density + 10 * c.wall_mass
                ),
            ));
        }
        c.geometry = match geometry {
            1 => Geometry::Box(self.box_geometry(&c)?),
            2 => Geometry::Beach(self.beach_geometry(&c)?),
            4 => Geometry::Flume(self.flume_geometry(&c)?),
            _ => Geometry::External,
        };
        self.run_control(&mut c)?;
        self.riemann(&mut c)?;
        self.build(&mut c)?;
        self.trailing_blocks(&mut c)?;
        self.unread_lines();
        c.transcript = std::mem::take(&mut self.transcript);
        c.warnings = std::mem::take(&mut self.warnings);
        Ok(c)
    }

    /// restart … ndt_DBCPerform.
    fn header(&mut self, c: &mut Case) -> Result<()> {
        let r = self.int("restart")?;
        if !RESTARTS.contains(&r.value) {
            self.warn(
                r.loc,
                format!(
                    "{Q_RESTART}: answer {} is not one of 0, 1, 2, 3 (SPHysicsgen does not check it)",
                    r.value
                ),
            );
        }
        c.restart = r.value;
        c.kernel = self.code("kernel", KERNELS, "kernel")?.value;
        c.algorithm = self.code("algorithm", ALGORITHMS, "algorithm")?.value;
        if c.algorithm == 2 {
            c.ndt_verlet_perform = self.int("ndt_verlet_perform")?.value;
        }
        let filters = if self.three() { FILTERS_3D } else { FILTERS };
        c.density_filter = self.code("density_filter", filters, "filter")?.value;
        let shifting = c.density_filter >= 10;
        let correction = c.density_filter / 10 - 1;
        c.density_filter %= 10;
        if c.density_filter > 0 {
            c.ndt_filter_perform = self.int("ndt_filter_perform")?.value;
        }
        if shifting {
            c.shifting = Some(self.shifting(correction)?);
        }
        c.kernel_correction = self
            .code("kernel_correction", CORRECTIONS, "kernel correction")?
            .value;
        self.viscosity(c)?;
        c.vorticity = self.int("vorticity")?.value;
        c.eos = self.code("eos", EOS, "equation of state")?.value;
        c.h_swl = self.real("h_swl")?;
        match c.eos {
            2 => c.te0 = self.real("te0")?,
            _ => c.coef_sound = self.real("coef_sound")?,
        }
        self.boundary_conditions(c)
    }

    /// viscosity, viscos_val.
    fn viscosity(&mut self, c: &mut Case) -> Result<()> {
        c.viscosity = self.code("viscosity", VISCOSITIES, "viscosity")?.value;
        c.viscos_val = self.real("viscos_val")?;
        if c.viscosity == 4 {
            c.mixing = Some(self.mixing()?);
        }
        Ok(())
    }

    /// shifting (density filter answer + 10 or + 20 only): A and the cap; `correction` is the
    /// answer's (0 for + 10, 1 for + 20).
    fn shifting(&mut self, correction: i32) -> Result<super::ShiftSpec> {
        let a = self.ask("shifting", &[("A", Kind::Real), ("cap", Kind::Real)])?;
        let (coef, cap) = (a.real(0), a.real(1));
        if !(coef > 0.0 && coef.is_finite()) {
            return Err(self.reject(
                &a.items[0],
                format!("{Q_SHIFTING} [A]"),
                "A > 0",
                coef.to_string(),
            ));
        }
        if !(cap > 0.0 && cap <= 0.5) {
            return Err(self.reject(
                &a.items[1],
                format!("{Q_SHIFTING} [cap]"),
                "0 < cap ≤ 0.5",
                cap.to_string(),
            ));
        }
        Ok(super::ShiftSpec {
            a: coef,
            cap,
            correction,
        })
    }

    /// mixing (viscosity 4 only): distribution and κ.
    fn mixing(&mut self) -> Result<super::MixingSpec> {
        let a = self.ask("mixing", &[("variant", Kind::Int), ("kappa", Kind::Real)])?;
        let variant = a.int(0);
        if !MIXINGS.contains(&variant) {
            return Err(self.reject(
                &a.items[0],
                format!("{Q_MIXING} [variant]"),
                list_codes(MIXINGS),
                variant.to_string(),
            ));
        }
        let kappa = a.real(1);
        if !(0.0..1.0).contains(&kappa) {
            return Err(self.reject(
                &a.items[1],
                format!("{Q_MIXING} [kappa]"),
                "0 ≤ kappa < 1 (0 means 0.40)",
                kappa.to_string(),
            ));
        }
        Ok(super::MixingSpec {
            variant,
            kappa: if kappa == 0.0 {
                crate::solver::rough::KAPPA
            } else {
                kappa
            },
        })
    }

    /// ROUGH FLUME (geometry 4, 3D only): dims, spacing, slope, velocity, roughness, drag,
    /// reference.
    fn flume_geometry(&mut self, c: &Case) -> Result<super::FlumeGeometry> {
        let positive = |p: &Self, it: &Item, what: String, v: f64| -> Result<()> {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(Error::parse(
                    p.loc(it),
                    what,
                    "a positive value",
                    v.to_string(),
                ))
            }
        };
        let a = self.ask(
            "flume.dims",
            &[("L", Kind::Real), ("B", Kind::Real), ("H", Kind::Real)],
        )?;
        let l = [a.real(0), a.real(1), a.real(2)];
        for (k, n) in ["L", "B", "H"].iter().enumerate() {
            positive(self, &a.items[k], format!("{Q_FLUME_DIMS} [{n}]"), l[k])?;
        }
        let a = self.ask("flume.spacing", &[("dx", Kind::Real)])?;
        let dx = a.real(0);
        positive(self, &a.items[0], Q_FLUME_DX.to_string(), dx)?;
        let cells = (l[0] / dx) * (l[1] / dx + 4.0) * (l[2] / dx + 4.0);
        if cells > crate::gen::MAX_PARTICLES {
            return Err(self.reject(
                &a.items[0],
                Q_FLUME_DX,
                format!(
                    "a spacing giving fewer than {:e} particles",
                    crate::gen::MAX_PARTICLES
                ),
                format!("{dx} (about {cells:.3e} particles)"),
            ));
        }
        for (k, n) in ["L", "B", "H"].iter().enumerate() {
            if l[k] < 3.0 * dx {
                return Err(self.reject(
                    &a.items[0],
                    Q_FLUME_DX,
                    format!("at most {n}/3 = {} (three particles across)", l[k] / 3.0),
                    dx.to_string(),
                ));
            }
        }
        let a = self.ask("flume.slope", &[("S0", Kind::Real)])?;
        let slope = a.real(0);
        if slope.is_nan() || slope.abs() >= 1.0 {
            return Err(self.reject(&a.items[0], Q_FLUME_SLOPE, "|S0| < 1", slope.to_string()));
        }
        let a = self.ask("flume.velocity", &[("U", Kind::Real), ("m", Kind::Real)])?;
        let (u_bulk, m) = (a.real(0), a.real(1));
        if !u_bulk.is_finite() {
            return Err(self.reject(
                &a.items[0],
                format!("{Q_FLUME_VELOCITY} [U]"),
                "a finite velocity",
                u_bulk.to_string(),
            ));
        }
        // m = 0 selects the developed start: the one-column model's steady profile, which
        // exists only for a flow driven down a positive slope.
        if !(m >= 0.0 && m.is_finite()) {
            return Err(self.reject(
                &a.items[1],
                format!("{Q_FLUME_VELOCITY} [m]"),
                "m > 0 (the power law) or 0 (the developed start)",
                m.to_string(),
            ));
        }
        if m == 0.0 && slope <= 0.0 {
            return Err(self.reject(
                &a.items[1],
                format!("{Q_FLUME_VELOCITY} [m]"),
                "m > 0 when S0 ≤ 0 (the developed start, m = 0, needs a positive slope)",
                format!("0 with S0 = {slope}"),
            ));
        }
        let a = self.ask("flume.roughness", &[("D", Kind::Real), ("h_d", Kind::Real)])?;
        let (diameter, h_d) = (a.real(0), a.real(1));
        let roughness = if diameter == 0.0 && h_d == 0.0 {
            None
        } else {
            positive(
                self,
                &a.items[0],
                format!("{Q_FLUME_ROUGHNESS} [D]"),
                diameter,
            )?;
            if !(h_d > 0.0 && h_d < diameter && h_d < l[2]) {
                return Err(self.reject(
                    &a.items[1],
                    format!("{Q_FLUME_ROUGHNESS} [h_d]"),
                    format!("0 < h_d < D = {diameter} and h_d < H = {}", l[2]),
                    h_d.to_string(),
                ));
            }
            let a = self.ask(
                "flume.drag",
                &[
                    ("Cd", Kind::Real),
                    ("k", Kind::Real),
                    ("variant", Kind::Int),
                    ("sampling", Kind::Int),
                ],
            )?;
            let sampling = a.int(3);
            if !(0..=2).contains(&sampling) {
                return Err(self.reject(
                    &a.items[3],
                    format!("{Q_FLUME_DRAG} [sampling]"),
                    "0, 1 or 2",
                    sampling.to_string(),
                ));
            }
            let c_d = a.real(0);
            if !(c_d >= 0.0 && c_d.is_finite()) {
                return Err(self.reject(
                    &a.items[0],
                    format!("{Q_FLUME_DRAG} [Cd]"),
                    "Cd ≥ 0",
                    c_d.to_string(),
                ));
            }
            let variant = a.int(2);
            if !DRAGS.contains(&variant) {
                return Err(self.reject(
                    &a.items[2],
                    format!("{Q_FLUME_DRAG} [variant]"),
                    list_codes(DRAGS),
                    variant.to_string(),
                ));
            }
            Some(super::RoughnessSpec {
                diameter,
                h_d,
                c_d,
                k: a.real(1),
                variant,
                sampling,
            })
        };
        let r = self.reals("flume.reference", ["y0", "U", "u*", "ks"])?;
        if c.lattice != 1 {
            return Err(Error::parse(
                Location::new(self.rd.file(), self.line_of("lattice")),
                Q_LATTICE,
                "1 (SC) with the rough flume",
                c.lattice.to_string(),
            ));
        }
        if c.bc != 2 {
            return Err(Error::parse(
                Location::new(self.rd.file(), self.line_of("bc")),
                Q_BC,
                "2, 3, 12 or 13 (dynamic boundaries) with the rough flume",
                c.bc.to_string(),
            ));
        }
        Ok(super::FlumeGeometry {
            l,
            dx,
            slope,
            u_bulk,
            m,
            roughness,
            reference: super::FlumeReference {
                datum: r[0],
                u_bulk: r[1],
                u_star: r[2],
                k_s: r[3],
            },
        })
    }

    /// bc, visc_wall | ndt_DBCPerform.
    fn boundary_conditions(&mut self, c: &mut Case) -> Result<()> {
        let codes = if self.three() { BCS_3D } else { BCS };
        c.bc = self.code("bc", codes, "boundary condition")?.value;
        if c.bc >= 12 {
            c.bc -= 10;
            c.wall_mass = 1;
        }
        if c.bc == 3 {
            c.bc = 2;
            c.wall_density = 1;
        }
        if c.bc == 1 {
            c.visc_wall = self.real("visc_wall")?;
            return Ok(());
        }
        let d = self.int("ndt_dbc_perform")?;
        c.ndt_dbc_perform = if d.value == 0 { 1 } else { d.value };
        if c.algorithm == 2 && c.ndt_dbc_perform != 1 {
            return Err(Error::parse(
                d.loc,
                Q_DBC,
                format!(
                    "1 (or 0, which means 1) with the Verlet algorithm (line {}) (SPHysicsgen \
                     stops: Verlet needs the DBC correction every step)",
                    self.line_of("algorithm")
                ),
                d.value.to_string(),
            ));
        }
        Ok(())
    }

    /// geometry, lattice. Returns the geometry code.
    fn geometry_choice(&mut self, c: &mut Case) -> Result<i32> {
        let codes = if self.three() {
            GEOMETRIES_3D
        } else {
            GEOMETRIES
        };
        let g = self.code("geometry", codes, "geometry")?;
        if g.value == 3 && self.three() {
            return Err(Error::Unsupported {
                location: g.loc,
                message: format!(
                    "{Q_GEOMETRY}: 3 (external geometry from INI_POS_VEL) in 3D: the guide says \
                     it only works in 2D and the 3D behaviour is unverified (FORMATS.md N20)"
                ),
            });
        }
        if g.value != 3 {
            c.lattice = self.code("lattice", LATTICES, "lattice")?.value;
        }
        Ok(g.value)
    }

    /// LX, (LY,) LZ and dx, (dy,) dz.
    fn extent_and_spacing(&mut self) -> Result<([f64; 3], [f64; 3])> {
        let l = self.xyz("box.dims", ["LX", "LY", "LZ"])?;
        let d = self.xyz("box.spacing", ["dx", "dy", "dz"])?;
        Ok((l, d))
    }

    /// The three periodicity flags, each 0 or 1. Returns them with their items.
    fn periodicity(&mut self) -> Result<([i32; 3], Vec<Item>)> {
        let a = self.ask(
            "periodicity",
            &[("X", Kind::Int), ("Y", Kind::Int), ("Z", Kind::Int)],
        )?;
        for (k, axis) in ["X", "Y", "Z"].iter().enumerate() {
            let v = a.int(k);
            if v != 0 && v != 1 {
                return Err(self.reject(
                    &a.items[k],
                    format!("{Q_PERIODIC} [{axis}]"),
                    "0 or 1",
                    v.to_string(),
                ));
            }
        }
        Ok(([a.int(0), a.int(1), a.int(2)], a.items))
    }

    /// BOX (geometry 1).
    fn box_geometry(&mut self, c: &Case) -> Result<BoxGeometry> {
        let (l, d) = self.extent_and_spacing()?;
        let beta_deg = self.real("box.beta")?;
        let tita_deg = if self.three() {
            self.real("box.tita")?
        } else {
            0.0
        };
        let (periodic, _) = self.periodicity()?;
        let no_left_wall = if self.three() {
            self.int("box.no_left_wall")?.value
        } else {
            0
        };
        let walls = self.walls()?;
        let obstacles = self.obstacles(c)?;
        let wavemakers = if self.yes("wavemaker.add")? {
            self.wavemakers()?
        } else {
            Vec::new()
        };
        let gates = self.gates()?;
        let bodies = self.bodies()?;
        let initial = self.initial()?;
        Ok(BoxGeometry {
            l,
            d,
            beta_deg,
            tita_deg,
            periodic,
            no_left_wall,
            walls,
            obstacles,
            wavemakers,
            gates,
            bodies,
            initial,
        })
    }

    /// 2D: `addWall loop{ Xwall ; Zwall ; addWall }`. 3D: the three wall questions, whose
    /// blocks are unknown (N11), must be answered 0.
    fn walls(&mut self) -> Result<Vec<WallSpec>> {
        let mut walls = Vec::new();
        if self.three() {
            for id in ["wall.add", "wall_slot.add", "wall_hole.add"] {
                let text = self.text(id);
                let a = self.int(id)?;
                if a.value == 1 {
                    return Err(Error::Unsupported {
                        location: a.loc,
                        message: format!(
                            "{text}: 1 in 3D: the questions of the 3D wall blocks are not \
                             documented (FORMATS.md N11), so this branch is unverified; answer 0"
                        ),
                    });
                }
                self.warn_if_not_yes_no(id, &a);
            }
            return Ok(walls);
        }
        let mut more = self.yes("wall.add")?;
        while more {
            let x = self.real("wall.x")?;
            let z = self.real("wall.z")?;
            walls.push(WallSpec { x, z });
            more = self.yes("wall.another")?;
        }
        Ok(walls)
    }

    /// `addObstacle loop{ shape ; SHAPE ; addObstacle }`.
    fn obstacles(&mut self, c: &Case) -> Result<Vec<ObstacleSpec>> {
        let mut out = Vec::new();
        let mut more = self.yes("obstacle.add")?;
        while more {
            let shape = self.code("obstacle.shape", SHAPES, "obstacle shape")?;
            out.push(match shape.value {
                1 => self.rectangle(c)?,
                _ => self.trapezoid()?,
            });
            more = self.yes("obstacle.another")?;
        }
        Ok(out)
    }

    fn rectangle(&mut self, c: &Case) -> Result<ObstacleSpec> {
        let kind = self.code("obstacle.kind", OBSTACLE_KINDS, "kind of obstacle")?;
        if kind.value == 1 && c.bc == 1 {
            return Err(Error::parse(
                kind.loc,
                Q_OBST_KIND,
                format!(
                    "2 with repulsive boundary conditions (line {}) (SPHysicsgen stops: a solid \
                     obstacle needs dynamic boundary conditions, BC 2)",
                    self.line_of("bc")
                ),
                "1",
            ));
        }
        let ndens = self.int("obstacle.ndens")?.value;
        let x = self.pair("obstacle.x", ["XMin", "XMax"])?;
        let y = if self.three() {
            self.pair("obstacle.y", ["YMin", "YMax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("obstacle.z", ["ZMin", "ZMax"])?;
        let slope_deg = self.real("obstacle.slope")?;
        Ok(ObstacleSpec::Rect {
            kind: kind.value,
            ndens,
            min: [x[0], y[0], z[0]],
            max: [x[1], y[1], z[1]],
            slope_deg,
        })
    }

    fn trapezoid(&mut self) -> Result<ObstacleSpec> {
        let mut points = [[0.0; 2]; 4];
        for (k, id) in [
            "obstacle.start",
            "obstacle.top_start",
            "obstacle.top_end",
            "obstacle.end",
        ]
        .into_iter()
        .enumerate()
        {
            points[k] = self.pair(id, ["x", "z"])?;
        }
        let y = if self.three() {
            self.pair("obstacle.trap_y", ["YYMin", "YYmax"])?
        } else {
            [0.0; 2]
        };
        Ok(ObstacleSpec::Trapezoid { points, y })
    }

    /// `loop{ WAVEMAKER ; anotherWavemaker }` (entered after a yes).
    fn wavemakers(&mut self) -> Result<Vec<PaddleSpec>> {
        let mut out = Vec::new();
        loop {
            out.push(self.wavemaker()?);
            if !self.yes("wavemaker.another")? {
                return Ok(out);
            }
        }
    }

    fn wavemaker(&mut self) -> Result<PaddleSpec> {
        let paddle_type = self
            .code("wavemaker.type", PADDLE_TYPES, "paddle type")?
            .value;
        let x_centre = self.real("wavemaker.x_centre")?;
        let (mut paddle_swl, mut flap_length) = (0.0, 0.0);
        let (mut file_name, mut file_path) = (None, None);
        match paddle_type {
            2 => {
                paddle_swl = self.real("wavemaker.swl")?;
                flap_length = self.real("wavemaker.flap_length")?;
            }
            3 => {
                let (name, path) = self.paddle_file()?;
                file_name = Some(name);
                file_path = Some(path);
                paddle_swl = self.real("wavemaker.swl")?;
            }
            _ => {}
        }
        let y = if self.three() {
            self.pair("wavemaker.y", ["YYMin", "YYmax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("wavemaker.z", ["ZZMin", "ZZmax"])?;
        let twavemaker = self.real("wavemaker.t_start")?;
        let nfreq = self.int("wavemaker.nfreq")?.value;
        let mut frequencies = Vec::new();
        for _ in 0..nfreq.max(0) {
            let amplitude_or_stroke = if paddle_type == 1 {
                self.real("wavemaker.amplitude")?
            } else {
                self.real("wavemaker.stroke")?
            };
            let period = self.real("wavemaker.period")?;
            let phase = self.real("wavemaker.phase")?;
            let twinitial = self.real("wavemaker.twinitial")?;
            frequencies.push(FrequencySpec {
                amplitude_or_stroke,
                period,
                phase,
                twinitial,
            });
        }
        Ok(PaddleSpec {
            paddle_type,
            x_centre,
            paddle_swl,
            flap_length,
            file_name,
            file_path,
            y,
            z,
            twavemaker,
            frequencies,
        })
    }

    /// The prescribed-motion file name (`paddle_fileName`), resolved against the case folder,
    /// then the current folder. SPHysicsgen opens the file right away (N23), so it must exist.
    fn paddle_file(&mut self) -> Result<(String, PathBuf)> {
        let a = self.ask("wavemaker.file", &[(Q_WM_FILE, Kind::Str)])?;
        let it = &a.items[0];
        let loc = self.loc(it);
        let name = match &it.value {
            Some(Value::Str(s)) if !s.is_empty() => s.clone(),
            Some(Value::Str(_)) => {
                return Err(Error::parse(
                    loc,
                    Q_WM_FILE,
                    "a file name",
                    "an empty name ''",
                ))
            }
            _ => {
                return Err(Error::parse(
                    loc,
                    Q_WM_FILE,
                    "a file name",
                    "a null value (empty field or '/')",
                ))
            }
        };
        let in_dir = self.dir.join(&name);
        if in_dir.is_file() {
            return Ok((name, in_dir));
        }
        let here = PathBuf::from(&name);
        if here.is_file() {
            return Ok((name, here));
        }
        let looked = if self.dir.as_os_str().is_empty() || Path::new(&name).is_absolute() {
            "looked in the current folder".to_string()
        } else {
            format!("looked in {} and in the current folder", self.dir.display())
        };
        // An undelimited name stops at a blank, comma or '/': say so when that cut it short.
        let line = self.rd.line_text(it.line);
        let quoted = line[it.column - 1..].starts_with(['\'', '"']);
        let next = line[it.column - 1..]
            .get(name.len()..)
            .and_then(|s| s.chars().next());
        let hint = match next {
            Some(ch @ ('/' | ',')) if !quoted => format!(
                "; an unquoted name ends at the first blank, comma or '/' (here the '{ch}'), \
                 so quote it"
            ),
            _ => String::new(),
        };
        Err(Error::parse(
            loc,
            Q_WM_FILE,
            format!(
                "the name of an existing file (SPHysicsgen opens it and reads its first line; \
                 {looked}){hint}"
            ),
            format!("'{name}'"),
        ))
    }

    /// `addGate loop{ Xgate ; (Ymin,Ymax ;) Zmin,Zmax ; V ; tgate ; addGate }`.
    fn gates(&mut self) -> Result<Vec<GateSpec>> {
        let mut out = Vec::new();
        let mut more = self.yes("gate.add")?;
        while more {
            let x = self.real("gate.x")?;
            let y = if self.three() {
                self.pair("gate.y", ["Ymin", "Ymax"])?
            } else {
                [0.0; 2]
            };
            let z = self.pair("gate.z", ["Zmin", "Zmax"])?;
            let v = self.xyz("gate.v", ["VXgate", "VYgate", "VZgate"])?;
            let tgate = self.real("gate.t")?;
            out.push(GateSpec { x, y, z, v, tgate });
            more = self.yes("gate.another")?;
        }
        Ok(out)
    }

    /// `addBody loop{ [type] ; dims ; … ; friction ; addBody }`.
    fn bodies(&mut self) -> Result<Vec<BodySpec>> {
        let mut out = Vec::new();
        let mut more = self.yes("body.add")?;
        while more {
            out.push(self.body()?);
            more = self.yes("body.another")?;
        }
        Ok(out)
    }

    /// Whether this 3D body block starts with the type question (N1).
    fn body_has_type_line(&self) -> bool {
        match self.opts.fbtype {
            FbType::Yes => true,
            FbType::No => false,
            FbType::Auto => {
                if self.rd.at_eof() {
                    return false;
                }
                let mut n = self.rd.next_line_number();
                while self.rd.line_text(n).trim().is_empty() {
                    n += 1;
                }
                is_single_integer_line(self.rd.line_text(n))
            }
        }
    }

    fn body(&mut self) -> Result<BodySpec> {
        let body_type = if !self.three() {
            self.code("body.type", BODY_TYPES, "floating body type")?
                .value
        } else if self.body_has_type_line() {
            let t = self.int("body.type")?;
            if t.value >= 2 {
                return Err(Error::Unsupported {
                    location: t.loc,
                    message: format!(
                        "{Q_BODY_TYPE}: {} in 3D: only square bodies (type 1) are verified in \
                         3D (FORMATS.md N1)",
                        t.value
                    ),
                });
            }
            if t.value != 1 {
                return Err(Error::parse(
                    t.loc.clone(),
                    Q_BODY_TYPE,
                    "1 (SPHysicsgen stops on any other floating body type)",
                    t.found(),
                ));
            }
            1
        } else {
            1
        };
        let dims = if body_type == 2 {
            self.reals("body.antifer_dims", ["bottom", "top", "height"])?
        } else {
            self.xyz("body.dims", ["Xdim", "Ydim", "Zdim"])?
        };
        let specific_weight = self.real("body.specific_weight")?;
        let corner = self.xyz("body.corner", ["xBL", "yBL", "zBL"])?;
        let cog_shift = self.xyz("body.cog_shift", ["dxCofG", "dyCofG", "dzCofG"])?;
        let velocity = self.xyz("body.velocity", ["U", "V", "W"])?;
        let (angle_deg, omega) = if self.three() {
            let a = self.reals("body.angle", ["angleX", "angleY", "angleZ"])?;
            let o = self.reals("body.omega", ["omegaX", "omegaY", "omegaZ"])?;
            (a, o)
        } else {
            let [a, o] = self.reals("body.angle_omega", ["angle", "omega"])?;
            ([0.0, a, 0.0], [0.0, o, 0.0])
        };
        let friction = self.real("body.friction")?;
        Ok(BodySpec {
            body_type,
            dims,
            specific_weight,
            corner,
            cog_shift,
            velocity,
            angle_deg,
            omega,
            friction,
        })
    }

    /// The box's initial condition.
    fn initial(&mut self) -> Result<Initial> {
        let ic = self.code("initial", INITIALS, "initial condition")?;
        Ok(match ic.value {
            1 => {
                let n = self.int("set.count")?.value;
                let mut particles = Vec::new();
                for _ in 0..n.max(0) {
                    let p = self.xyz("set.position", ["x", "y", "z"])?;
                    let v = self.xyz("set.velocity", ["u", "v", "w"])?;
                    particles.push((p, v));
                }
                Initial::Set(particles)
            }
            2 => {
                let correct_pressure = self.int("fill.correct_pressure")?.value;
                let mut regions = vec![self.fill()?];
                while self.yes("fill.another")? {
                    regions.push(self.fill()?);
                }
                Initial::Fill {
                    correct_pressure,
                    regions,
                }
            }
            _ => {
                let centre = self.xyz("drop.centre", ["Xc", "Yc", "Zc"])?;
                let radius = self.real("drop.radius")?;
                let velocity = self.xyz("drop.velocity", ["u", "v", "w"])?;
                Initial::Drop {
                    centre,
                    radius,
                    velocity,
                }
            }
        })
    }

    /// FILL: XMin,XMax ; (YMin,YMax ;) ZMin,ZMax.
    fn fill(&mut self) -> Result<Region> {
        let x = self.pair("fill.x", ["XMin", "XMax"])?;
        let y = if self.three() {
            self.pair("fill.y", ["YMin", "YMax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("fill.z", ["ZMin", "ZMax"])?;
        Ok(Region {
            min: [x[0], y[0], z[0]],
            max: [x[1], y[1], z[1]],
        })
    }

    /// BEACH (geometry 2).
    fn beach_geometry(&mut self, c: &Case) -> Result<BeachGeometry> {
        let (l, d) = self.extent_and_spacing()?;
        let flat_length = self.real("beach.flat_length")?;
        let slope_deg = self.real("beach.slope")?;
        let (periodic, items) = self.periodicity()?;
        if !self.three() {
            if let Some(k) = [0, 2].into_iter().find(|&k| periodic[k] == 1) {
                let axis = ["X", "Y", "Z"][k];
                return Err(self.reject(
                    &items[k],
                    format!("{Q_PERIODIC} [{axis}]"),
                    format!(
                        "0 with the beach geometry (line {}) (SPHysicsgen stops: a beach cannot \
                         be periodic in X or Z)",
                        self.line_of("geometry")
                    ),
                    "1",
                ));
            }
        }
        let wm = self.int("beach.wavemaker")?;
        let wavemaker_added = wm.value;
        self.warn_if_not_yes_no("beach.wavemaker", &wm);
        let obstacles = self.obstacles(c)?;
        let wavemakers = if wavemaker_added == 1 {
            self.wavemakers()?
        } else {
            Vec::new()
        };
        let gates = self.gates()?;
        let wedge = self.wedge(c, d, wavemaker_added == 1, wm.line)?;
        let bodies = self.bodies()?;
        let water_flat = if self.yes("beach.water_flat")? {
            Some(self.fill()?)
        } else {
            None
        };
        let water_inclined = if self.yes("beach.water_inclined")? {
            Some(self.fill()?)
        } else {
            None
        };
        let solitary = self.solitary()?;
        Ok(BeachGeometry {
            l,
            d,
            flat_length,
            slope_deg,
            periodic,
            wavemaker_added,
            obstacles,
            wavemakers,
            gates,
            wedge,
            bodies,
            water_flat,
            water_inclined,
            solitary,
        })
    }

    /// `addWedge [==1] top ; specific weight ; L,H,W ; [BC 1] dxW,(dyW,)dzW`.
    fn wedge(
        &mut self,
        c: &Case,
        d: [f64; 3],
        with_wavemaker: bool,
        wavemaker_line: usize,
    ) -> Result<Option<WedgeSpec>> {
        let add = self.int("wedge.add")?;
        if add.value != 1 {
            self.warn_if_not_yes_no("wedge.add", &add);
            return Ok(None);
        }
        if with_wavemaker {
            return Err(Error::parse(
                add.loc,
                Q_WEDGE_ADD,
                format!(
                    "0, because a wavemaker is added (line {wavemaker_line}) (SPHysicsgen stops: \
                     the sliding wedge cannot be combined with a wavemaker)"
                ),
                "1",
            ));
        }
        let top_above_swl = self.real("wedge.top")?;
        let specific_weight = self.real("wedge.specific_weight")?;
        let size = self.reals(
            "wedge.size",
            ["block_length", "block_height", "block_width"],
        )?;
        let d = if c.bc == 1 {
            self.xyz("wedge.spacing", ["dxW", "dyW", "dzW"])?
        } else {
            d
        };
        Ok(Some(WedgeSpec {
            top_above_swl,
            specific_weight,
            size,
            d,
        }))
    }

    /// `solitaryWave [==1] Xmin,Xmax ; Ymin,Ymax ; Zmin ; depth ; amplitude ; x0`.
    fn solitary(&mut self) -> Result<Option<SolitarySpec>> {
        if !self.yes("solitary.add")? {
            return Ok(None);
        }
        let x = self.pair("solitary.x", ["Xmin", "Xmax"])?;
        let y = self.pair("solitary.y", ["Ymin", "Ymax"])?;
        let zmin = self.real("solitary.zmin")?;
        let depth = self.real("solitary.depth")?;
        let amplitude = self.real("solitary.amplitude")?;
        let x0 = self.real("solitary.x0")?;
        Ok(Some(SolitarySpec {
            x,
            y,
            zmin,
            depth,
            amplitude,
            x0,
        }))
    }

    /// tmax, out … h_coefficient.
    fn run_control(&mut self, c: &mut Case) -> Result<()> {
        [c.tmax, c.out] = self.reals("tmax_out", ["tmax", "out"])?;
        c.trec_ini = self.real("trec_ini")?;
        [c.dtrec_det, c.t_sta_det, c.t_end_det] =
            self.reals("detail", ["dtrec_det", "t_sta_det", "t_end_det"])?;
        let a = self.ask("dt", &[("dt", Kind::Real), ("ivar_dt", Kind::Int)])?;
        c.dt = a.real(0);
        c.ivar_dt = a.int(1);
        c.cfl = self.real("cfl")?;
        c.h_coefficient = self.real("h_coefficient")?;
        Ok(())
    }

    /// riemann, [riemann > 0] iTVD, beta_lim.
    fn riemann(&mut self, c: &mut Case) -> Result<()> {
        let r = self.int("riemann")?;
        c.riemann = r.value;
        if !RIEMANNS.contains(&r.value) {
            self.warn(
                r.loc.clone(),
                format!(
                    "{Q_RIEMANN}: answer {} is not one of 0, 1, 2 (SPHysicsgen does not check it)",
                    r.value
                ),
            );
        }
        if r.value <= 0 {
            return Ok(());
        }
        if c.viscosity == 1 {
            return Err(Error::parse(
                r.loc,
                Q_RIEMANN,
                format!(
                    "0 with artificial viscosity (line {}) (SPHysicsgen stops: Riemann solvers \
                     need laminar or SPS viscosity)",
                    self.line_of("viscosity")
                ),
                r.value.to_string(),
            ));
        }
        if c.density_filter != 0 {
            self.warn(
                r.loc,
                format!(
                    "the density filter ({}) is switched off because a Riemann solver is used, \
                     as SPHysicsgen does",
                    c.density_filter
                ),
            );
            c.density_filter = 0;
        }
        let a = self.ask("tvd", &[("iTVD", Kind::Int), ("beta_lim", Kind::Real)])?;
        c.itvd = a.int(0);
        c.beta_lim = a.real(1);
        Ok(())
    }

    /// compiler, precision.
    fn build(&mut self, c: &mut Case) -> Result<()> {
        c.compiler = self.int("compiler")?.value;
        c.precision = self.code("precision", PRECISIONS, "precision")?.value;
        Ok(())
    }

    /// Blocks after the precision answer, reached only from answers no legacy file gives.
    /// SPHysics v2.2 has none.
    fn trailing_blocks(&mut self, _c: &mut Case) -> Result<()> {
        Ok(())
    }

    /// gfortran ignores whatever follows the last answer; warn about the first such line.
    fn unread_lines(&mut self) {
        if self.rd.at_eof() {
            return;
        }
        let mut n = self.rd.next_line_number();
        while self.rd.line_text(n).trim().is_empty() {
            n += 1;
        }
        let text: String = self.rd.line_text(n).trim().chars().take(60).collect();
        let loc = self.rd.loc(n, None);
        self.warn(
            loc,
            format!(
                "unread line after the last question ({Q_PRECISION}): '{text}' (gfortran \
                 ignores it)"
            ),
        );
    }
}

/// "1, 2, 3 or 5".
fn list_codes(codes: &[i32]) -> String {
    let s: Vec<String> = codes.iter().map(i32::to_string).collect();
    match s.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => s.join(""),
    }
}

/// The FbType::Auto rule: the first token is an integer and is not followed by another value.
fn is_single_integer_line(line: &str) -> bool {
    let mut toks = line.split([' ', '\t', ',']).filter(|t| !t.is_empty());
    let Some(first) = toks.next() else {
        return false;
    };
    if parse_int(first).is_none() {
        return false;
    }
    match toks.next() {
        None => true,
        Some(t) => parse_f64(t).is_none() && !t.contains('*'),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every id the parser asks is in `QUESTIONS` (so every message has its wording).
    #[test]
    fn every_asked_id_has_a_wording() {
        let src = include_str!("parse.rs");
        let src = &src[..src.find("\n#[cfg(test)]\nmod tests").unwrap()];
        let mut asked = Vec::new();
        for helper in [
            ".int(", ".real(", ".yes(", ".code(", ".reals(", ".pair(", ".xyz(", ".ask(",
        ] {
            for (at, _) in src.match_indices(helper) {
                let rest = src[at + helper.len()..].trim_start();
                if let Some(lit) = rest.strip_prefix('"') {
                    asked.push(&lit[..lit.find('"').unwrap()]);
                }
            }
        }
        // Ids passed through arrays (the 3D wall questions, the trapezoid points).
        for id in [
            "wall_slot.add",
            "wall_hole.add",
            "obstacle.start",
            "obstacle.top_start",
            "obstacle.top_end",
            "obstacle.end",
        ] {
            asked.push(id);
        }
        assert!(asked.len() > 100, "{}", asked.len());
        for id in &asked {
            assert!(question_text(id, Dim::Two).is_some(), "{id}");
        }
        for id in question_ids() {
            assert!(asked.contains(&id), "{id} is never asked");
        }
    }

    #[test]
    fn auto_body_type_rule() {
        assert!(is_single_integer_line(
            "1                    Type of Floating Object"
        ));
        assert!(is_single_integer_line("1"));
        assert!(is_single_integer_line("1, (1) Square"));
        assert!(!is_single_integer_line(
            "0.06, 0.06, 0.06     Enter X, Y & Z"
        ));
        assert!(!is_single_integer_line("1 1 1   dims as integers"));
        assert!(!is_single_integer_line("1.0   one real"));
        assert!(!is_single_integer_line("3*0.06"));
        assert!(!is_single_integer_line("   "));
    }

    #[test]
    fn code_lists() {
        assert_eq!(list_codes(&[1, 2, 3, 5]), "1, 2, 3 or 5");
        assert_eq!(list_codes(&[1, 2]), "1 or 2");
        assert_eq!(list_codes(&[1]), "1");
    }
}
