//! The one question table of the Case-file grammar: every question's stable id, its wording
//! in the SPHysicsgen_2D and SPHysicsgen_3D flows, and the codes each menu accepts.
//!
//! The parser ([`super::parse`]) asks each question by id and names it by this wording in its
//! errors; the transcript ([`super::transcript`]) prompts with it wherever it has no
//! SPHysicsgen_2D prompt of its own. A new question adds its id and wording here (and its
//! echo in the transcript's tables); a new answer to a menu adds its code to the menu's list.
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
//!   (square) or `body.antifer_dims` (2D antifer), `body.specific_weight`, `body.corner`,
//!   `body.cog_shift`, `body.velocity`, 2D: `body.angle_omega`, 3D: `body.angle`,
//!   `body.omega`, `body.friction`, `body.another`).
//! * Tail: `tmax_out`, `trec_ini`, `detail`, `dt`, `cfl`, `h_coefficient`, `riemann`, if
//!   riemann > 0 `tvd`, `compiler`, `precision`.
//! * sphysics-rs extensions (`docs/case-files.md §5`): 3D, after `ndt_filter_perform`, if the
//!   filter answer is + 10 or + 20 `shifting`; after `viscos_val`, if viscosity 4 `mixing`;
//!   rough flume (geometry 4, 3D): `flume.dims`, `flume.spacing`, `flume.slope`,
//!   `flume.velocity`, `flume.roughness`, if D or h_d ≠ 0 `flume.drag`, `flume.reference`,
//!   then the tail.
//!
//! [`FbType`]: super::parse::FbType

use crate::io::options;
use crate::io::Dim;

// ---------------------------------------------------------------------------------------------
// Valid codes (one list per menu; a new code is added here and handled in its block). The
// menus that set an INDAT option accept that option's codes ([`crate::io::options`]).

/// `i_restartRun` (not checked by SPHysicsgen: other values only warn).
pub(super) const RESTARTS: &[i32] = options::RestartMode::CODES;
/// `i_kernel`.
pub(super) const KERNELS: &[i32] = options::Kernel::CODES;
/// `i_algorithm`.
pub(super) const ALGORITHMS: &[i32] = options::Algorithm::CODES;
/// `i_densityFilter`.
pub(super) const FILTERS: &[i32] = options::DensityFilter::CODES;
/// `i_densityFilter` in 3D: 10, 11, 12 (the filter 0, 1, 2 with particle shifting after each
/// step, rough flume only) and 20, 21, 22 (the same with the momentum-conserving velocity
/// correction) are ours; the case stores the filter with [`Case::shifting`].
///
/// [`Case::shifting`]: super::Case::shifting
pub(super) const FILTERS_3D: &[i32] = &[0, 1, 2, 10, 11, 12, 20, 21, 22];
/// `i_kernelcorrection`.
pub(super) const CORRECTIONS: &[i32] = options::KernelCorrection::CODES;
/// `i_viscos` (4, the mixing-length SPS, is ours).
pub(super) const VISCOSITIES: &[i32] = options::Viscosity::CODES;
/// Mixing-length distributions (viscosity 4).
pub(super) const MIXINGS: &[i32] = options::MixingVariant::CODES;
/// Roughness-drag variants (flume).
pub(super) const DRAGS: &[i32] = options::DragVariant::CODES;
/// `i_EoS`.
pub(super) const EOS: &[i32] = options::Eos::CODES;
/// `iBC`.
pub(super) const BCS: &[i32] = options::Boundary::CODES;
/// `iBC` in 3D: 3 (dynamic boundaries whose density is the continuity equation's exact
/// integral, rough flume only) is ours; the case stores it as 2 with
/// [`Case::wall_density`] = 1. 12 and 13 (ours, rough flume only) are 2 and 3 with every
/// dynamic boundary particle at the fluid's mass instead of SPHysicsgen's half
/// ([`Case::wall_mass`] = 1).
///
/// [`Case::wall_density`]: super::Case::wall_density
/// [`Case::wall_mass`]: super::Case::wall_mass
pub(super) const BCS_3D: &[i32] = &[1, 2, 3, 12, 13];
/// `i_geometry` in SPHysicsgen_2D.
pub(super) const GEOMETRIES: &[i32] = &[1, 2, 3];
/// `i_geometry` in SPHysicsgen_3D (4, the rough flume, is ours).
pub(super) const GEOMETRIES_3D: &[i32] = &[1, 2, 3, 4];
/// `lattice`.
pub(super) const LATTICES: &[i32] = options::Lattice::CODES;
/// Obstacle shape.
pub(super) const SHAPES: &[i32] = &[1, 2];
/// Kind of rectangular obstacle.
pub(super) const OBSTACLE_KINDS: &[i32] = &[1, 2];
/// `i_paddleType`.
pub(super) const PADDLE_TYPES: &[i32] = &[1, 2, 3];
/// Floating-body type.
pub(super) const BODY_TYPES: &[i32] = &[1, 2];
/// Initial condition.
pub(super) const INITIALS: &[i32] = &[1, 2, 3];
/// `iRiemannSolver` (not checked by SPHysicsgen: other values only warn).
pub(super) const RIEMANNS: &[i32] = options::RiemannSolver::CODES;
/// Precision of x, y, z.
pub(super) const PRECISIONS: &[i32] = &[1, 2];

// ---------------------------------------------------------------------------------------------
// The questions as SPHysicsgen words them (from the guide's tables and the shipped case files).

pub(super) const Q_RESTART: &str =
    "Choose starting options (0 new, 1 restart, 2 new with checkpointing, \
                         3 restart with checkpointing)";
pub(super) const Q_KERNEL: &str =
    "Kind of kernel (1 Gaussian, 2 Quadratic, 3 Cubic spline, 5 Wendland)";
pub(super) const Q_ALGORITHM: &str =
    "Time-stepping algorithm (1 Predictor-corrector, 2 Verlet, 3 Symplectic, 4 Beeman)";
pub(super) const Q_VERLET: &str = "ndt_VerletPerform (Verlet: steps between Euler steps)";
pub(super) const Q_FILTER: &str = "Density filter (0 None, 1 Shepard, 2 MLS)";
pub(super) const Q_FILTER_3D: &str =
    "Density filter (0 None, 1 Shepard, 2 MLS; + 10: with particle \
                           shifting, + 20: shifting with the momentum-conserving velocity \
                           correction; rough flume only)";
pub(super) const Q_SHIFTING: &str =
    "Particle shifting: coefficient A (Lind et al. 2012: 2), cap per step \
                          (fraction of dx)";
pub(super) const Q_FILTER_NDT: &str =
    "ndt_FilterPerform (steps between density filter applications)";
pub(super) const Q_CORRECTION: &str =
    "Kernel correction (0 None, 1 Kernel correction, 2 Gradient kernel correction)";
pub(super) const Q_VISCOSITY: &str = "Kind of viscosity (1 Artificial, 2 Laminar, 3 Laminar+SPS)";
pub(super) const Q_VISCOS_VAL: &str =
    "Viscosity value (alpha if artificial viscosity, else kinematic viscosity)";
pub(super) const Q_VORTICITY: &str = "Vorticity printing (1 yes)";
pub(super) const Q_EOS: &str = "Equation of state (1 Tait, 2 Ideal gas, 3 Morris)";
pub(super) const Q_H_SWL: &str = "Maximum depth (h_SWL) to calculate B";
pub(super) const Q_COEF: &str = "Coefficient of speed of sound (recommended 10-40)";
pub(super) const Q_TE0: &str = "Initial thermal energy TE0 (ideal gas)";
pub(super) const Q_BC: &str = "Boundary conditions (1 Repulsive force, 2 Dalrymple)";
pub(super) const Q_VISC_WALL: &str = "Wall viscosity value for repulsive force BC";
pub(super) const Q_DBC: &str = "ndt_DBCPerform (1 means no correction)";
pub(super) const Q_GEOMETRY: &str = "Geometry of the zone (1 BOX, 2 BEACH, 3 COMPLEX GEOMETRY)";
pub(super) const Q_LATTICE: &str = "Initial fluid particle structure (1 SC, 2 BCC)";
pub(super) const Q_DIMS: [&str; 2] = ["Box dimension LX,LZ", "Box dimension LX,LY,LZ"];
pub(super) const Q_SPACING: [&str; 2] = ["Spacing dx,dz", "Spacing dx,dy,dz"];
pub(super) const Q_BETA: &str = "Inclination of floor in X (beta)";
pub(super) const Q_TITA: &str = "Inclination of floor in Y (tita)";
pub(super) const Q_PERIODIC: &str = "Periodic lateral boundaries in X, Y and Z directions (1 yes)";
pub(super) const Q_NO_LEFT_WALL: &str =
    "If wavemaker will be added, left wall is not needed (1 yes)";
pub(super) const Q_WALL_ADD: &str = "Add wall (1 yes)";
pub(super) const Q_WALL_X: &str = "Wall position in X (Xwall)";
pub(super) const Q_WALL_Z: &str = "Wall height (Zwall)";
pub(super) const Q_WALL_ANOTHER: &str = "Add another wall (1 yes)";
pub(super) const Q_WALL_SLOT: &str = "Add wall with slot (1 yes)";
pub(super) const Q_WALL_HOLE: &str = "Add wall with round hole (1 yes)";
pub(super) const Q_OBST_ADD: &str = "Add obstacle (1 yes)";
pub(super) const Q_OBST_SHAPE: &str = "Choose obstacle (1 rectangular, 2 trapezoid)";
pub(super) const Q_OBST_KIND: &str = "Kind of obstacle (1 Solid, 2 With solid walls)";
pub(super) const Q_OBST_NDENS: &str = "Density of points ndens (dx_new = dx_old/ndens)";
pub(super) const Q_OBST_X: &str = "Obstacle XMin, XMax";
pub(super) const Q_OBST_Y: &str = "Obstacle YMin, YMax";
pub(super) const Q_OBST_Z: &str = "Obstacle ZMin, ZMax";
pub(super) const Q_OBST_SLOPE: &str = "Obstacle inclination (beta, degrees)";
pub(super) const Q_TRAP_START: &str = "(x,z)-start of trapezoid";
pub(super) const Q_TRAP_TOP_START: &str = "(x,z)-start of trapezoid top";
pub(super) const Q_TRAP_TOP_END: &str = "(x,z)-finish of trapezoid top";
pub(super) const Q_TRAP_END: &str = "(x,z)-finish of trapezoid";
pub(super) const Q_TRAP_Y: &str = "YYMin, YYmax of trapezoid";
pub(super) const Q_OBST_ANOTHER: &str = "Add another obstacle (1 yes)";
pub(super) const Q_WM_ADD: &str = "Add wavemaker (1 yes)";
pub(super) const Q_WM_TYPE: &str =
    "Paddle type (1 Piston, 2 Piston-flap, 3 Piston with prescribed motion)";
pub(super) const Q_WM_X: &str = "X_PaddleCentre";
pub(super) const Q_WM_SWL: &str = "paddle_SWL";
pub(super) const Q_WM_FLAP: &str = "flap_length (distance of pivot point under bed)";
pub(super) const Q_WM_FILE: &str = "Filename of prescribed motion";
pub(super) const Q_WM_Y: &str = "YYMin, YYmax of the wavemaker";
pub(super) const Q_WM_Z: &str = "ZZMin, ZZmax of the wavemaker";
pub(super) const Q_WM_T: &str = "Initial time of wavemaker (twavemaker)";
pub(super) const Q_WM_NFREQ: &str = "Number of frequencies";
pub(super) const Q_WM_AMPLITUDE: &str = "Wavemaker amplitude";
pub(super) const Q_WM_STROKE: &str = "Wavemaker stroke (2*amplitude)";
pub(super) const Q_WM_PERIOD: &str = "Period";
pub(super) const Q_WM_PHASE: &str = "Phase";
pub(super) const Q_WM_TWINITIAL: &str = "twinitial";
pub(super) const Q_WM_ANOTHER: &str = "Add another wavemaker (1 yes)";
pub(super) const Q_GATE_ADD: &str = "Add gate (1 yes)";
pub(super) const Q_GATE_X: &str = "Gate position in X (Xgate)";
pub(super) const Q_GATE_Y: &str = "Gate YMin, YMax";
pub(super) const Q_GATE_Z: &str = "Gate height ZMin, ZMax";
pub(super) const Q_GATE_V: [&str; 2] = [
    "Gate velocity VXgate, VZgate",
    "Gate velocity VXgate, VYgate, VZgate",
];
pub(super) const Q_GATE_T: &str = "Gate start time (tgate)";
pub(super) const Q_GATE_ANOTHER: &str = "Add new gate (1 yes)";
pub(super) const Q_WEDGE_ADD: &str = "Add sliding Raichlen wedge (1 yes)";
pub(super) const Q_WEDGE_TOP: &str = "Block-top elevation above SWL";
pub(super) const Q_WEDGE_SW: &str = "Wedge specific weight";
pub(super) const Q_WEDGE_SIZE: &str = "block_length, block_height, block_width";
pub(super) const Q_WEDGE_D: [&str; 2] = ["Block dxW, dzW", "Block dxW, dyW, dzW"];
pub(super) const Q_BODY_ADD: &str = "Add floating body (1 yes)";
pub(super) const Q_BODY_TYPE: &str = "Type of floating object (1 Square, 2 Antifer)";
pub(super) const Q_BODY_DIMS: [&str; 2] = [
    "Floating body X & Z dimensions",
    "Floating body X, Y & Z dimensions",
];
pub(super) const Q_BODY_ANTIFER: &str = "Antifer bottom, top, height";
pub(super) const Q_BODY_SW: &str = "Floating body specific weight";
pub(super) const Q_BODY_CORNER: [&str; 2] = [
    "x,z of bottom left corner of the floating body",
    "x,y,z of bottom left corner of the floating body",
];
pub(super) const Q_BODY_COG: [&str; 2] = [
    "(x,z) shift of centre of gravity",
    "(x,y,z) shift of centre of gravity",
];
pub(super) const Q_BODY_VEL: [&str; 2] = [
    "Initial U,W velocity of the floating body",
    "Initial U,V,W velocity of the floating body",
];
pub(super) const Q_BODY_ANGLE_OMEGA: &str = "Initial body angle and rotation rate (omega)";
pub(super) const Q_BODY_ANGLE: &str = "Initial body angle in X, Y, Z directions";
pub(super) const Q_BODY_OMEGA: &str = "Initial rotation rate (omega) in X, Y, Z directions";
pub(super) const Q_BODY_FRICTION: &str = "Coefficient of friction";
pub(super) const Q_BODY_ANOTHER: &str = "Add another floating body (1 yes)";
pub(super) const Q_INITIAL: &str = "Initial conditions (1 set particles, 2 fill regions, 3 drop)";
pub(super) const Q_SET_COUNT: &str = "Number of particles";
pub(super) const Q_SET_POS: [&str; 2] = ["Particle position x,z", "Particle position x,y,z"];
pub(super) const Q_SET_VEL: [&str; 2] = ["Particle velocity u,w", "Particle velocity u,v,w"];
pub(super) const Q_FILL_CORRECT: &str = "Correct pressure at boundaries (1 yes)";
pub(super) const Q_FILL_X: &str = "Cube containing particles: XMin, XMax";
pub(super) const Q_FILL_Y: &str = "Cube containing particles: YMin, YMax";
pub(super) const Q_FILL_Z: &str = "Cube containing particles: ZMin, ZMax";
pub(super) const Q_FILL_ANOTHER: &str = "Fill a new region (1 yes)";
pub(super) const Q_DROP_CENTRE: [&str; 2] = ["Drop centre Xc,Zc", "Drop centre Xc,Yc,Zc"];
pub(super) const Q_DROP_RADIUS: &str = "Drop radius";
pub(super) const Q_DROP_VEL: [&str; 2] = ["Drop velocity u,w", "Drop velocity u,v,w"];
pub(super) const Q_FLAT_LENGTH: &str = "Length of flat domain";
pub(super) const Q_BEACH_SLOPE: &str = "Slope (deg) of the inclined plane (beta)";
pub(super) const Q_BEACH_WM: &str = "If wavemaker will be added, left panel is not needed (1 yes)";
pub(super) const Q_WATER_FLAT: &str = "Add water in the flat region (1 yes)";
pub(super) const Q_WATER_INCLINED: &str = "Add water in the inclined region (1 yes)";
pub(super) const Q_SOL_ADD: &str = "Add a solitary wave (1 yes)";
pub(super) const Q_SOL_X: &str = "Solitary wave XMin, XMax";
pub(super) const Q_SOL_Y: &str = "Solitary wave YMin, YMax";
pub(super) const Q_SOL_ZMIN: &str = "Solitary wave ZMin";
pub(super) const Q_SOL_DEPTH: &str = "Solitary wave still-water depth";
pub(super) const Q_SOL_AMPLITUDE: &str = "Solitary wave amplitude";
pub(super) const Q_SOL_X0: &str = "Solitary wave crest position x0";
pub(super) const Q_TMAX_OUT: &str = "Input the tmax and out";
pub(super) const Q_TREC_INI: &str = "Initial time of outputting general data (trec_ini)";
pub(super) const Q_DETAIL: &str = "Detailed recording: out_detail, start, end";
pub(super) const Q_DT: &str = "Input dt, i_var_dt";
pub(super) const Q_CFL: &str = "CFL number (0.1-0.5)";
pub(super) const Q_H_COEF: [&str; 2] = [
    "h=coefficient*sqrt(dx*dx+dz*dz): coefficient",
    "h=coefficient*sqrt(dx*dx+dy*dy+dz*dz): coefficient",
];
pub(super) const Q_RIEMANN: &str = "Use of Riemann solver (0 None, 1 Conservative (Vila), \
                         2 Non-conservative (Parshikov))";
pub(super) const Q_TVD: &str = "Use TVD, slope limiter (iTVD, beta_lim)";
pub(super) const Q_COMPILER: &str =
    "Which compiler is desired (1 gfortran, 2 ifort, 3 win_ifort/CVF, 4 Silverfrost FTN95)";
pub(super) const Q_PRECISION: &str = "Precision of XYZ variables (1 Single, 2 Double)";
pub(super) const Q_MIXING: &str = "Mixing-length SPS: distribution (1 directional, 2 isotropic, \
                        3 anisotropic, 4 bed only), kappa (0 = 0.40)";
pub(super) const Q_FLUME_DIMS: &str = "Rough flume: periodic length L, width B, depth H";
pub(super) const Q_FLUME_DX: &str = "Rough flume: particle spacing dx";
pub(super) const Q_FLUME_SLOPE: &str = "Rough flume: bed slope S0";
pub(super) const Q_FLUME_VELOCITY: &str =
    "Rough flume: initial bulk velocity and power-law exponent m (U = Umax (z/H)^(1/m); \
     0 = developed start)";
pub(super) const Q_FLUME_ROUGHNESS: &str =
    "Rough flume: roughness sphere diameter D and crest height h_d (0 0 = smooth bed)";
pub(super) const Q_FLUME_DRAG: &str =
    "Rough flume: drag coefficient Cd, bed/wall ratio k (0 = default), \
                            drag variant (0 default, 1 full speed, 2 resolved, 3 no wall drag), \
                            sampling (0 at the particle, 1 layer average, 2 layer average with the \
                            first layer at the cap's own velocity)";
pub(super) const Q_FLUME_REFERENCE: &str = "Rough flume: measured datum y0, bulk velocity, shear \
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
///
/// [`Answer::question`]: super::Answer::question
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
