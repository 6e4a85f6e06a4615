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
//! In read order; `[..]` = only under that condition, `*` = repeated in a loop. Ids are the same
//! in 2D and 3D (a 3D answer simply has more values); `3D:` marks questions only 3D asks.
//!
//! * Header: `restart`, `kernel`, `algorithm`, [Verlet] `ndt_verlet_perform`,
//!   `density_filter`, [filter > 0] `ndt_filter_perform`, `kernel_correction`, `viscosity`,
//!   `viscos_val`, `vorticity`, `eos`, `h_swl`, [EoS 1, 3] `coef_sound`, [EoS 2] `te0`, `bc`,
//!   [BC 1] `visc_wall`, [BC 2] `ndt_dbc_perform`, `geometry`, [geometry ≠ 3] `lattice`.
//! * Box (geometry 1): `box.dims`, `box.spacing`, `box.beta`, 3D: `box.tita`, `periodicity`,
//!   3D: `box.no_left_wall`; 2D: `wall.add`, *(`wall.x`, `wall.z`, `wall.another`);
//!   3D: `wall.add`, `wall_slot.add`, `wall_hole.add` (each must be 0); OBSTACLES;
//!   `wavemaker.add`, *(WAVEMAKER, `wavemaker.another`); GATES; BODIES; `initial`, then
//!   [1] `set.count`, *(`set.position`, `set.velocity`);
//!   [2] `fill.correct_pressure`, *(FILL, `fill.another`);
//!   [3] `drop.centre`, `drop.radius`, `drop.velocity`.
//! * Beach (geometry 2): `box.dims`, `box.spacing`, `beach.flat_length`, `beach.slope`,
//!   `periodicity`, `beach.wavemaker`, OBSTACLES, [beach.wavemaker = 1] *(WAVEMAKER,
//!   `wavemaker.another`), GATES, `wedge.add`, [1] `wedge.top`, `wedge.specific_weight`,
//!   `wedge.size`, [BC 1] `wedge.spacing`; BODIES; `beach.water_flat`, [1] FILL;
//!   `beach.water_inclined`, [1] FILL; `solitary.add`, [1] `solitary.x`, `solitary.y`,
//!   `solitary.zmin`, `solitary.depth`, `solitary.amplitude`, `solitary.x0`.
//! * External (geometry 3, 2D only): no questions.
//! * FILL: `fill.x`, 3D: `fill.y`, `fill.z`.
//! * OBSTACLES: `obstacle.add`, *(`obstacle.shape`, SHAPE, `obstacle.another`); rectangle:
//!   `obstacle.kind`, `obstacle.ndens`, `obstacle.x`, 3D: `obstacle.y`, `obstacle.z`,
//!   `obstacle.slope`; trapezoid: `obstacle.start`, `obstacle.top_start`, `obstacle.top_end`,
//!   `obstacle.end`, 3D: `obstacle.trap_y`.
//! * WAVEMAKER: `wavemaker.type`, `wavemaker.x_centre`, [type 2] `wavemaker.swl`,
//!   `wavemaker.flap_length`, [type 3] `wavemaker.file`, `wavemaker.swl`; 3D: `wavemaker.y`,
//!   `wavemaker.z`, `wavemaker.t_start`, `wavemaker.nfreq`, *([type 1] `wavemaker.amplitude` |
//!   [types 2, 3] `wavemaker.stroke`, `wavemaker.period`, `wavemaker.phase`,
//!   `wavemaker.twinitial`).
//! * GATES: `gate.add`, *(`gate.x`, 3D: `gate.y`, `gate.z`, `gate.v`, `gate.t`, `gate.another`).
//! * BODIES: `body.add`, *(`body.type` (2D always; 3D per [`FbType`]), `body.dims`,
//!   `body.specific_weight`, `body.corner`, `body.cog_shift`, `body.velocity`, 2D:
//!   `body.angle_omega`, 3D: `body.angle`, `body.omega`, `body.friction`, `body.another`).
//! * Tail: `tmax_out`, `trec_ini`, `detail`, `dt`, `cfl`, `h_coefficient`, `riemann`,
//!   [riemann > 0] `tvd`, `compiler`, `precision`.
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
        check_characters(path, &bytes)?;
        let text = String::from_utf8(bytes).map_err(|e| {
            let pos = e.utf8_error().valid_up_to();
            let b = e.as_bytes()[pos];
            binary_error(
                path,
                e.as_bytes(),
                pos,
                format!("byte 0x{b:02x} (not UTF-8)"),
            )
        })?;
        parse_case(path, &text, opts)
    }
}

/// Refuses NUL and control bytes other than tab, LF, CR and form feed.
fn check_characters(path: &Path, bytes: &[u8]) -> Result<()> {
    match bytes
        .iter()
        .position(|&b| b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0c))
    {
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

/// `i_kernel`.
const KERNELS: &[i32] = &[1, 2, 3, 5];
/// `i_algorithm`.
const ALGORITHMS: &[i32] = &[1, 2, 3, 4];
/// `i_densityFilter`.
const FILTERS: &[i32] = &[0, 1, 2];
/// `i_kernelcorrection`.
const CORRECTIONS: &[i32] = &[0, 1, 2];
/// `i_viscos`.
const VISCOSITIES: &[i32] = &[1, 2, 3];
/// `i_EoS`.
const EOS: &[i32] = &[1, 2, 3];
/// `iBC`.
const BCS: &[i32] = &[1, 2];
/// `i_geometry`.
const GEOMETRIES: &[i32] = &[1, 2, 3];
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

// ---------------------------------------------------------------------------------------------

/// One answer: the items read and where the first one is.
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

    /// Picks the 2D or 3D wording.
    fn t(&self, texts: [&'static str; 2]) -> &'static str {
        texts[usize::from(self.three())]
    }

    fn loc(&self, it: &Item) -> Location {
        self.rd.loc(it.line, Some(it.column))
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

    /// Asks one question: one list-directed read of `vars`, recorded in the transcript.
    fn ask(&mut self, id: &'static str, text: &str, vars: &[(&str, Kind)]) -> Result<Ans> {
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

    fn int(&mut self, id: &'static str, text: &str) -> Result<Code> {
        let a = self.ask(id, text, &[(text, Kind::Int)])?;
        Ok(Code {
            value: a.int(0),
            loc: self.loc(&a.items[0]),
            line: a.items[0].line,
            null: a.items[0].value.is_none(),
        })
    }

    fn real(&mut self, id: &'static str, text: &str) -> Result<f64> {
        Ok(self.ask(id, text, &[(text, Kind::Real)])?.real(0))
    }

    fn reals<const N: usize>(
        &mut self,
        id: &'static str,
        text: &str,
        names: [&str; N],
    ) -> Result<[f64; N]> {
        let vars: Vec<(&str, Kind)> = names.iter().map(|n| (*n, Kind::Real)).collect();
        let a = self.ask(id, text, &vars)?;
        Ok(std::array::from_fn(|k| a.real(k)))
    }

    /// An (x, y, z) answer: 3 values in 3D, (x, z) in 2D with y = 0.
    fn xyz(
        &mut self,
        id: &'static str,
        texts: [&'static str; 2],
        names: [&str; 3],
    ) -> Result<[f64; 3]> {
        let text = self.t(texts);
        if self.three() {
            self.reals(id, text, names)
        } else {
            let [x, z] = self.reals(id, text, [names[0], names[2]])?;
            Ok([x, 0.0, z])
        }
    }

    /// A (min, max) pair.
    fn pair(&mut self, id: &'static str, text: &str, names: [&str; 2]) -> Result<[f64; 2]> {
        self.reals(id, text, names)
    }

    /// A menu answer that must be one of `allowed` (`what` names the menu in the message).
    fn code(&mut self, id: &'static str, text: &str, allowed: &[i32], what: &str) -> Result<Code> {
        let c = self.int(id, text)?;
        if !allowed.contains(&c.value) {
            return Err(Error::parse(
                c.loc.clone(),
                text,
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
    fn yes(&mut self, id: &'static str, text: &str) -> Result<bool> {
        let c = self.int(id, text)?;
        if c.value != 0 && c.value != 1 {
            self.warn(
                c.loc,
                format!(
                    "{text}: answer {} is taken as no (only 1 means yes)",
                    c.value
                ),
            );
        }
        Ok(c.value == 1)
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
            kernel_correction: 0,
            viscosity: 0,
            viscos_val: 0.0,
            vorticity: 0,
            eos: 0,
            h_swl: 0.0,
            coef_sound: 0.0,
            te0: 0.0,
            bc: 0,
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
        c.geometry = match geometry {
            1 => Geometry::Box(self.box_geometry(&c)?),
            2 => Geometry::Beach(self.beach_geometry(&c)?),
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
        let r = self.int("restart", Q_RESTART)?;
        if !(0..=3).contains(&r.value) {
            self.warn(
                r.loc,
                format!(
                    "{Q_RESTART}: answer {} is not one of 0, 1, 2, 3 (SPHysicsgen does not check it)",
                    r.value
                ),
            );
        }
        c.restart = r.value;
        c.kernel = self.code("kernel", Q_KERNEL, KERNELS, "kernel")?.value;
        c.algorithm = self
            .code("algorithm", Q_ALGORITHM, ALGORITHMS, "algorithm")?
            .value;
        if c.algorithm == 2 {
            c.ndt_verlet_perform = self.int("ndt_verlet_perform", Q_VERLET)?.value;
        }
        c.density_filter = self
            .code("density_filter", Q_FILTER, FILTERS, "filter")?
            .value;
        if c.density_filter > 0 {
            c.ndt_filter_perform = self.int("ndt_filter_perform", Q_FILTER_NDT)?.value;
        }
        c.kernel_correction = self
            .code(
                "kernel_correction",
                Q_CORRECTION,
                CORRECTIONS,
                "kernel correction",
            )?
            .value;
        self.viscosity(c)?;
        c.vorticity = self.int("vorticity", Q_VORTICITY)?.value;
        c.eos = self.code("eos", Q_EOS, EOS, "equation of state")?.value;
        c.h_swl = self.real("h_swl", Q_H_SWL)?;
        match c.eos {
            2 => c.te0 = self.real("te0", Q_TE0)?,
            _ => c.coef_sound = self.real("coef_sound", Q_COEF)?,
        }
        self.boundary_conditions(c)
    }

    /// viscosity, viscos_val.
    fn viscosity(&mut self, c: &mut Case) -> Result<()> {
        c.viscosity = self
            .code("viscosity", Q_VISCOSITY, VISCOSITIES, "viscosity")?
            .value;
        c.viscos_val = self.real("viscos_val", Q_VISCOS_VAL)?;
        Ok(())
    }

    /// bc, visc_wall | ndt_DBCPerform.
    fn boundary_conditions(&mut self, c: &mut Case) -> Result<()> {
        c.bc = self.code("bc", Q_BC, BCS, "boundary condition")?.value;
        if c.bc == 1 {
            c.visc_wall = self.real("visc_wall", Q_VISC_WALL)?;
            return Ok(());
        }
        let d = self.int("ndt_dbc_perform", Q_DBC)?;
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
        let g = self.code("geometry", Q_GEOMETRY, GEOMETRIES, "geometry")?;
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
            c.lattice = self.code("lattice", Q_LATTICE, LATTICES, "lattice")?.value;
        }
        Ok(g.value)
    }

    /// LX, (LY,) LZ and dx, (dy,) dz.
    fn extent_and_spacing(&mut self) -> Result<([f64; 3], [f64; 3])> {
        let l = self.xyz("box.dims", Q_DIMS, ["LX", "LY", "LZ"])?;
        let d = self.xyz("box.spacing", Q_SPACING, ["dx", "dy", "dz"])?;
        Ok((l, d))
    }

    /// The three periodicity flags, each 0 or 1. Returns them with their items.
    fn periodicity(&mut self) -> Result<([i32; 3], Vec<Item>)> {
        let a = self.ask(
            "periodicity",
            Q_PERIODIC,
            &[("X", Kind::Int), ("Y", Kind::Int), ("Z", Kind::Int)],
        )?;
        for (k, axis) in ["X", "Y", "Z"].iter().enumerate() {
            let v = a.int(k);
            if v != 0 && v != 1 {
                return Err(Error::parse(
                    self.loc(&a.items[k]),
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
        let beta_deg = self.real("box.beta", Q_BETA)?;
        let tita_deg = if self.three() {
            self.real("box.tita", Q_TITA)?
        } else {
            0.0
        };
        let (periodic, _) = self.periodicity()?;
        let no_left_wall = if self.three() {
            self.int("box.no_left_wall", Q_NO_LEFT_WALL)?.value
        } else {
            0
        };
        let walls = self.walls()?;
        let obstacles = self.obstacles(c)?;
        let wavemakers = if self.yes("wavemaker.add", Q_WM_ADD)? {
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
            for (id, text) in [
                ("wall.add", Q_WALL_ADD),
                ("wall_slot.add", Q_WALL_SLOT),
                ("wall_hole.add", Q_WALL_HOLE),
            ] {
                let a = self.int(id, text)?;
                if a.value == 1 {
                    return Err(Error::Unsupported {
                        location: a.loc,
                        message: format!(
                            "{text}: 1 in 3D: the questions of the 3D wall blocks are not \
                             documented (FORMATS.md N11), so this branch is unverified; answer 0"
                        ),
                    });
                }
                if a.value != 0 {
                    self.warn(
                        a.loc,
                        format!(
                            "{text}: answer {} is taken as no (only 1 means yes)",
                            a.value
                        ),
                    );
                }
            }
            return Ok(walls);
        }
        let mut more = self.yes("wall.add", Q_WALL_ADD)?;
        while more {
            let x = self.real("wall.x", Q_WALL_X)?;
            let z = self.real("wall.z", Q_WALL_Z)?;
            walls.push(WallSpec { x, z });
            more = self.yes("wall.another", Q_WALL_ANOTHER)?;
        }
        Ok(walls)
    }

    /// `addObstacle loop{ shape ; SHAPE ; addObstacle }`.
    fn obstacles(&mut self, c: &Case) -> Result<Vec<ObstacleSpec>> {
        let mut out = Vec::new();
        let mut more = self.yes("obstacle.add", Q_OBST_ADD)?;
        while more {
            let shape = self.code("obstacle.shape", Q_OBST_SHAPE, SHAPES, "obstacle shape")?;
            out.push(match shape.value {
                1 => self.rectangle(c)?,
                _ => self.trapezoid()?,
            });
            more = self.yes("obstacle.another", Q_OBST_ANOTHER)?;
        }
        Ok(out)
    }

    fn rectangle(&mut self, c: &Case) -> Result<ObstacleSpec> {
        let kind = self.code(
            "obstacle.kind",
            Q_OBST_KIND,
            OBSTACLE_KINDS,
            "kind of obstacle",
        )?;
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
        let ndens = self.int("obstacle.ndens", Q_OBST_NDENS)?.value;
        let x = self.pair("obstacle.x", Q_OBST_X, ["XMin", "XMax"])?;
        let y = if self.three() {
            self.pair("obstacle.y", Q_OBST_Y, ["YMin", "YMax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("obstacle.z", Q_OBST_Z, ["ZMin", "ZMax"])?;
        let slope_deg = self.real("obstacle.slope", Q_OBST_SLOPE)?;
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
        for (k, (id, text)) in [
            ("obstacle.start", Q_TRAP_START),
            ("obstacle.top_start", Q_TRAP_TOP_START),
            ("obstacle.top_end", Q_TRAP_TOP_END),
            ("obstacle.end", Q_TRAP_END),
        ]
        .into_iter()
        .enumerate()
        {
            points[k] = self.pair(id, text, ["x", "z"])?;
        }
        let y = if self.three() {
            self.pair("obstacle.trap_y", Q_TRAP_Y, ["YYMin", "YYmax"])?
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
            if !self.yes("wavemaker.another", Q_WM_ANOTHER)? {
                return Ok(out);
            }
        }
    }

    fn wavemaker(&mut self) -> Result<PaddleSpec> {
        let paddle_type = self
            .code("wavemaker.type", Q_WM_TYPE, PADDLE_TYPES, "paddle type")?
            .value;
        let x_centre = self.real("wavemaker.x_centre", Q_WM_X)?;
        let (mut paddle_swl, mut flap_length) = (0.0, 0.0);
        let (mut file_name, mut file_path) = (None, None);
        match paddle_type {
            2 => {
                paddle_swl = self.real("wavemaker.swl", Q_WM_SWL)?;
                flap_length = self.real("wavemaker.flap_length", Q_WM_FLAP)?;
            }
            3 => {
                let (name, path) = self.paddle_file()?;
                file_name = Some(name);
                file_path = Some(path);
                paddle_swl = self.real("wavemaker.swl", Q_WM_SWL)?;
            }
            _ => {}
        }
        let y = if self.three() {
            self.pair("wavemaker.y", Q_WM_Y, ["YYMin", "YYmax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("wavemaker.z", Q_WM_Z, ["ZZMin", "ZZmax"])?;
        let twavemaker = self.real("wavemaker.t_start", Q_WM_T)?;
        let nfreq = self.int("wavemaker.nfreq", Q_WM_NFREQ)?.value;
        let mut frequencies = Vec::new();
        for _ in 0..nfreq.max(0) {
            let amplitude_or_stroke = if paddle_type == 1 {
                self.real("wavemaker.amplitude", Q_WM_AMPLITUDE)?
            } else {
                self.real("wavemaker.stroke", Q_WM_STROKE)?
            };
            let period = self.real("wavemaker.period", Q_WM_PERIOD)?;
            let phase = self.real("wavemaker.phase", Q_WM_PHASE)?;
            let twinitial = self.real("wavemaker.twinitial", Q_WM_TWINITIAL)?;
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
        let a = self.ask("wavemaker.file", Q_WM_FILE, &[(Q_WM_FILE, Kind::Str)])?;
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
        let mut more = self.yes("gate.add", Q_GATE_ADD)?;
        while more {
            let x = self.real("gate.x", Q_GATE_X)?;
            let y = if self.three() {
                self.pair("gate.y", Q_GATE_Y, ["Ymin", "Ymax"])?
            } else {
                [0.0; 2]
            };
            let z = self.pair("gate.z", Q_GATE_Z, ["Zmin", "Zmax"])?;
            let v = self.xyz("gate.v", Q_GATE_V, ["VXgate", "VYgate", "VZgate"])?;
            let tgate = self.real("gate.t", Q_GATE_T)?;
            out.push(GateSpec { x, y, z, v, tgate });
            more = self.yes("gate.another", Q_GATE_ANOTHER)?;
        }
        Ok(out)
    }

    /// `addBody loop{ [type] ; dims ; … ; friction ; addBody }`.
    fn bodies(&mut self) -> Result<Vec<BodySpec>> {
        let mut out = Vec::new();
        let mut more = self.yes("body.add", Q_BODY_ADD)?;
        while more {
            out.push(self.body()?);
            more = self.yes("body.another", Q_BODY_ANOTHER)?;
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
            self.code("body.type", Q_BODY_TYPE, BODY_TYPES, "floating body type")?
                .value
        } else if self.body_has_type_line() {
            let t = self.int("body.type", Q_BODY_TYPE)?;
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
            self.reals("body.dims", Q_BODY_ANTIFER, ["bottom", "top", "height"])?
        } else {
            self.xyz("body.dims", Q_BODY_DIMS, ["Xdim", "Ydim", "Zdim"])?
        };
        let specific_weight = self.real("body.specific_weight", Q_BODY_SW)?;
        let corner = self.xyz("body.corner", Q_BODY_CORNER, ["xBL", "yBL", "zBL"])?;
        let cog_shift = self.xyz("body.cog_shift", Q_BODY_COG, ["dxCofG", "dyCofG", "dzCofG"])?;
        let velocity = self.xyz("body.velocity", Q_BODY_VEL, ["U", "V", "W"])?;
        let (angle_deg, omega) = if self.three() {
            let a = self.reals("body.angle", Q_BODY_ANGLE, ["angleX", "angleY", "angleZ"])?;
            let o = self.reals("body.omega", Q_BODY_OMEGA, ["omegaX", "omegaY", "omegaZ"])?;
            (a, o)
        } else {
            let [a, o] = self.reals("body.angle_omega", Q_BODY_ANGLE_OMEGA, ["angle", "omega"])?;
            ([0.0, a, 0.0], [0.0, o, 0.0])
        };
        let friction = self.real("body.friction", Q_BODY_FRICTION)?;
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
        let ic = self.code("initial", Q_INITIAL, INITIALS, "initial condition")?;
        Ok(match ic.value {
            1 => {
                let n = self.int("set.count", Q_SET_COUNT)?.value;
                let mut particles = Vec::new();
                for _ in 0..n.max(0) {
                    let p = self.xyz("set.position", Q_SET_POS, ["x", "y", "z"])?;
                    let v = self.xyz("set.velocity", Q_SET_VEL, ["u", "v", "w"])?;
                    particles.push((p, v));
                }
                Initial::Set(particles)
            }
            2 => {
                let correct_pressure = self.int("fill.correct_pressure", Q_FILL_CORRECT)?.value;
                let mut regions = vec![self.fill()?];
                while self.yes("fill.another", Q_FILL_ANOTHER)? {
                    regions.push(self.fill()?);
                }
                Initial::Fill {
                    correct_pressure,
                    regions,
                }
            }
            _ => {
                let centre = self.xyz("drop.centre", Q_DROP_CENTRE, ["Xc", "Yc", "Zc"])?;
                let radius = self.real("drop.radius", Q_DROP_RADIUS)?;
                let velocity = self.xyz("drop.velocity", Q_DROP_VEL, ["u", "v", "w"])?;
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
        let x = self.pair("fill.x", Q_FILL_X, ["XMin", "XMax"])?;
        let y = if self.three() {
            self.pair("fill.y", Q_FILL_Y, ["YMin", "YMax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("fill.z", Q_FILL_Z, ["ZMin", "ZMax"])?;
        Ok(Region {
            min: [x[0], y[0], z[0]],
            max: [x[1], y[1], z[1]],
        })
    }

    /// BEACH (geometry 2).
    fn beach_geometry(&mut self, c: &Case) -> Result<BeachGeometry> {
        let (l, d) = self.extent_and_spacing()?;
        let flat_length = self.real("beach.flat_length", Q_FLAT_LENGTH)?;
        let slope_deg = self.real("beach.slope", Q_BEACH_SLOPE)?;
        let (periodic, items) = self.periodicity()?;
        if !self.three() {
            if let Some(k) = [0, 2].into_iter().find(|&k| periodic[k] == 1) {
                let axis = ["X", "Y", "Z"][k];
                return Err(Error::parse(
                    self.loc(&items[k]),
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
        let wm = self.int("beach.wavemaker", Q_BEACH_WM)?;
        let wavemaker_added = wm.value;
        if wavemaker_added != 0 && wavemaker_added != 1 {
            self.warn(
                wm.loc.clone(),
                format!("{Q_BEACH_WM}: answer {wavemaker_added} is taken as no (only 1 means yes)"),
            );
        }
        let obstacles = self.obstacles(c)?;
        let wavemakers = if wavemaker_added == 1 {
            self.wavemakers()?
        } else {
            Vec::new()
        };
        let gates = self.gates()?;
        let wedge = self.wedge(c, d, wavemaker_added == 1, wm.line)?;
        let bodies = self.bodies()?;
        let water_flat = if self.yes("beach.water_flat", Q_WATER_FLAT)? {
            Some(self.fill()?)
        } else {
            None
        };
        let water_inclined = if self.yes("beach.water_inclined", Q_WATER_INCLINED)? {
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
        let add = self.int("wedge.add", Q_WEDGE_ADD)?;
        if add.value != 1 {
            if add.value != 0 {
                self.warn(
                    add.loc,
                    format!(
                        "{Q_WEDGE_ADD}: answer {} is taken as no (only 1 means yes)",
                        add.value
                    ),
                );
            }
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
        let top_above_swl = self.real("wedge.top", Q_WEDGE_TOP)?;
        let specific_weight = self.real("wedge.specific_weight", Q_WEDGE_SW)?;
        let size = self.reals(
            "wedge.size",
            Q_WEDGE_SIZE,
            ["block_length", "block_height", "block_width"],
        )?;
        let d = if c.bc == 1 {
            self.xyz("wedge.spacing", Q_WEDGE_D, ["dxW", "dyW", "dzW"])?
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
        if !self.yes("solitary.add", Q_SOL_ADD)? {
            return Ok(None);
        }
        let x = self.pair("solitary.x", Q_SOL_X, ["Xmin", "Xmax"])?;
        let y = self.pair("solitary.y", Q_SOL_Y, ["Ymin", "Ymax"])?;
        let zmin = self.real("solitary.zmin", Q_SOL_ZMIN)?;
        let depth = self.real("solitary.depth", Q_SOL_DEPTH)?;
        let amplitude = self.real("solitary.amplitude", Q_SOL_AMPLITUDE)?;
        let x0 = self.real("solitary.x0", Q_SOL_X0)?;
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
        [c.tmax, c.out] = self.reals("tmax_out", Q_TMAX_OUT, ["tmax", "out"])?;
        c.trec_ini = self.real("trec_ini", Q_TREC_INI)?;
        [c.dtrec_det, c.t_sta_det, c.t_end_det] =
            self.reals("detail", Q_DETAIL, ["dtrec_det", "t_sta_det", "t_end_det"])?;
        let a = self.ask("dt", Q_DT, &[("dt", Kind::Real), ("ivar_dt", Kind::Int)])?;
        c.dt = a.real(0);
        c.ivar_dt = a.int(1);
        c.cfl = self.real("cfl", Q_CFL)?;
        c.h_coefficient = self.real("h_coefficient", self.t(Q_H_COEF))?;
        Ok(())
    }

    /// riemann, [riemann > 0] iTVD, beta_lim.
    fn riemann(&mut self, c: &mut Case) -> Result<()> {
        let r = self.int("riemann", Q_RIEMANN)?;
        c.riemann = r.value;
        if !(0..=2).contains(&r.value) {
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
        let a = self.ask(
            "tvd",
            Q_TVD,
            &[("iTVD", Kind::Int), ("beta_lim", Kind::Real)],
        )?;
        c.itvd = a.int(0);
        c.beta_lim = a.real(1);
        Ok(())
    }

    /// compiler, precision.
    fn build(&mut self, c: &mut Case) -> Result<()> {
        c.compiler = self.int("compiler", Q_COMPILER)?.value;
        c.precision = self
            .code("precision", Q_PRECISION, PRECISIONS, "precision")?
            .value;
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
