//! The generator's stdout: each question's prompt and the answer echoed, like SPHysicsgen's
//! `CaseN.out`, with the generator's diagnostics where SPHysicsgen prints them.
//!
//! Everything is data:
//!
//! * [`PROMPTS`] — the prompt lines of each question id exactly as SPHysicsgen_2D prints them
//!   (copied from the 2D fixtures' `gen/*.out`), with a condition for the ids whose wording
//!   depends on an earlier answer (box or beach, viscosity kind, paddle type). An id missing
//!   from it (3D-only questions, branches no fixture takes) is prompted with [`question_text`].
//!   In 3D, the ids of [`DIM_SPECIFIC`] (whose 2D wording names x and z only) use it too.
//! * [`ECHOES`] — how each answer is echoed: list-directed, in the precision of the SPHysics
//!   variable (REAL(4), REAL(8), INTEGER, CHARACTER), on one or more lines, some with a label
//!   (` i_EoS           1`).
//! * [`NOTES`] — fixed lines printed after an answer under a condition.
//! * [`LOG_PLACES`] — before which question each kind of generator diagnostic goes; a line of
//!   an unknown kind goes with the next known line, and lines whose question never comes go at
//!   the end.

use super::questions::question_text;
use super::{AnswerValue, Case, Geometry};
use crate::fortran::ld_write::{self, Dialect};
use crate::io::Dim;

/// How one answer value is echoed (gfortran list-directed `write(*,*)`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Default INTEGER.
    I,
    /// REAL(4).
    R4,
    /// REAL(8).
    R8,
    /// CHARACTER of this declared length.
    S(usize),
}

/// One echoed line: a label (written as a CHARACTER item, "" for none) then values, one
/// [`Kind`] each; the last line's last kind repeats for any further values.
pub type EchoLine = (&'static str, &'static [Kind]);

/// When a [`PROMPTS`] row applies (the first row of an id whose condition holds wins).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum When {
    /// Always.
    Any,
    /// Geometry 1 (box).
    Box,
    /// Geometry 2 (beach).
    Beach,
    /// This viscosity kind (`i_viscos`).
    Viscosity(i32),
    /// The current wavemaker has this paddle type (`i_paddleType`).
    Paddle(i32),
    /// This time-stepping algorithm (`i_algorithm`).
    Algorithm(i32),
}

use Kind::{I, R4, R8};

const INT: &[EchoLine] = &[("", &[I])];
const REAL4: &[EchoLine] = &[("", &[R4])];
const REAL8: &[EchoLine] = &[("", &[R8])];

/// Prompt lines per question id (see the module doc). SPHysicsgen_2D's exact text, trailing
/// blanks included.
pub const PROMPTS: &[(&str, When, &[&str])] = &[
    (
        "restart",
        When::Any,
        &[
            " Choose Starting options:   Start new RUN = 0 ",
            "                        : Restart old RUN = 1 ",
            "      with CheckPointing:   Start new RUN = 2 ",
            "                        : Restart old RUN = 3 ",
        ],
    ),
    (
        "kernel",
        When::Any,
        &[
            " Choose KERNEL",
            " Gaussian        = 1",
            " Quadratic       = 2",
            " Cubic- Spline   = 3",
            " Quintic Wendland= 5",
        ],
    ),
    (
        "algorithm",
        When::Any,
        &[
            " Choose ALGORITHM",
            " Predictor- Corrector = 1",
            " Verlet               = 2",
            " Symplectic           = 3",
            " Beeman               = 4",
        ],
    ),
    ("ndt_verlet_perform", When::Any, &["  ndt_VerletPerform ? "]),
    (
        "density_filter",
        When::Any,
        &["  Use Density filter (0=no, 1=Shepard, 2=MLS) ??"],
    ),
    ("ndt_filter_perform", When::Any, &["  ndt_FilterPerform ? "]),
    (
        "kernel_correction",
        When::Any,
        &[
            "  Use kernel & gradient correction ??",
            "  0=no, 1= Kernel correction,                           2= Gradient kernel correction",
        ],
    ),
    (
        "viscosity",
        When::Any,
        &[
            " Kind of viscosity  ??",
            "  (1) Artificial (2) Laminar (3) Laminar +SPS",
        ],
    ),
    ("viscos_val", When::Viscosity(1), &[" Alpha  ??"]),
    ("viscos_val", When::Any, &[" Laminar Viscosity Nu  ??"]),
    ("vorticity", When::Any, &[" vorticity printing ? (1=yes)"]),
    (
        "eos",
        When::Any,
        &[
            "",
            "  Choose Equation of State (EoS)",
            "  1: Weakly Compressible Fluid (Taits equation)",
            "  2: Ideal Gas Equation",
            "  3: Weakly Compressible Fluid (Morris equation)",
            "  4: Incompressible Fluid (Poissons equation)",
        ],
    ),
    (
        "h_swl",
        When::Any,
        &["  Maximum Depth in the simulation, h_SWL"],
    ),
    (
        "coef_sound",
        When::Any,
        &["  Coefficient of Speed of sound ( 10 , 40 ) ??"],
    ),
    (
        "bc",
        When::Any,
        &[
            " Choose Boundary Type",
            " Monaghan & Kos (1999) = 1",
            " Dalrymple & Knio (2001) = 2",
        ],
    ),
    (
        "visc_wall",
        When::Any,
        &["  Enter wall viscosity value for Monaghan & Kos (1999) "],
    ),
    (
        "ndt_dbc_perform",
        When::Any,
        &[
            "  Use Hughes & Graham (2009) correction ?  ",
            "  ndt_DBCPerform ? (1 means no correction) ",
        ],
    ),
    (
        "geometry",
        When::Any,
        &[
            "  Geometry of the zone",
            "  (1) BOX ",
            "  (2) BEACH ",
            "  (3) EXTERNALLY FIXED GEOMETRY ",
        ],
    ),
    (
        "lattice",
        When::Any,
        &[" Fluid Particle Lattice Structure ??", "  (1) SC; (2) BCC"],
    ),
    (
        "box.dims",
        When::Box,
        &[
            "",
            " --- Generating 2-D Box ---",
            "",
            "  Box dimension LX,LZ?",
        ],
    ),
    (
        "box.dims",
        When::Beach,
        &[
            "",
            " --- Generating 2-D Beach ---",
            "",
            "  Box dimension LX,LZ?",
        ],
    ),
    ("box.spacing", When::Any, &["  Spacing dx,dz?"]),
    (
        "box.beta",
        When::Any,
        &["  Inclination of floor in X ( beta ) ?? "],
    ),
    (
        "periodicity",
        When::Any,
        &[
            "",
            "  Enter Periodicity Information:",
            "  Add Periodic Lateral boundaries",
            "  in X, Y, & Z-Directions ? (1=yes)",
            "",
            " i_periodicOBs",
        ],
    ),
    ("wall.add", When::Any, &["  Add wall inside the box (1=y)"]),
    (
        "obstacle.add",
        When::Box,
        &["  Add obstacle inside the box (1=y)"],
    ),
    (
        "obstacle.add",
        When::Beach,
        &["  Add obstacle inside the beach (1=y)"],
    ),
    (
        "obstacle.shape",
        When::Any,
        &[" Choose rectangular (1) or trapezoid (2) "],
    ),
    (
        "obstacle.start",
        When::Any,
        &["  Enter (x,z)-start  of trapezoid"],
    ),
    (
        "obstacle.top_start",
        When::Any,
        &["  Enter (x,z)-start  of trapezoid top"],
    ),
    (
        "obstacle.top_end",
        When::Any,
        &["  Enter (x,z)-finish of trapezoid top"],
    ),
    (
        "obstacle.end",
        When::Any,
        &["  Enter (x,z)-finish of trapezoid"],
    ),
    (
        "obstacle.another",
        When::Box,
        &["  Add another obstacle inside the box (1=y)"],
    ),
    (
        "obstacle.another",
        When::Beach,
        &["  Add another obstacle inside the beach (1=y)"],
    ),
    (
        "wavemaker.add",
        When::Any,
        &["  Add wavemaker inside the box (1=y)"],
    ),
    (
        "wavemaker.type",
        When::Any,
        &[
            "  Just in Y direction",
            "",
            " --- Generating Wavemaker ---",
            "",
            "  Enter Paddle Type  ??",
            "  1: Piston ",
            "  2: Piston-Flap (see Schafer et al. 1996)",
            "  3: Piston with prescribed motion",
        ],
    ),
    (
        "wavemaker.x_centre",
        When::Any,
        &[
            "  Wavemaker Centre position in X coordinates ??",
            "  (Generally X_PaddleCentre = 0.5*stroke)",
        ],
    ),
    (
        "wavemaker.swl",
        When::Paddle(3),
        &["  Enter paddle Still Water Level (SWL)"],
    ),
    (
        "wavemaker.swl",
        When::Any,
        &[
            "  Info Needed for piston-flap paddle ",
            "  Enter paddle Still Water Level (SWL)",
        ],
    ),
    (
        "wavemaker.flap_length",
        When::Any,
        &[
            "  Enter piston-flap flap_length",
            "  (distance under the bed of the pivot point",
        ],
    ),
    (
        "wavemaker.file",
        When::Any,
        &[
            "",
            "  Info Needed for piston-flap paddle ",
            "  Enter filename of prescribed motion",
            "  NOTE file format must be: time, x-position, u-velocity",
        ],
    ),
    (
        "wavemaker.z",
        When::Any,
        &[
            "  Start and end of the wavemaker in Z ??",
            "  ZZMin, ZZmax ??",
        ],
    ),
    (
        "wavemaker.t_start",
        When::Any,
        &["  Initial time of wavemaker ??", "  twavemaker ??"],
    ),
    (
        "wavemaker.nfreq",
        When::Any,
        &["  Number of frequencies  ?? "],
    ),
    (
        "wavemaker.stroke",
        When::Paddle(3),
        &["  Enter ZERO Wavemaker Stroke = 2*Amplitude   ?? "],
    ),
    (
        "wavemaker.stroke",
        When::Any,
        &["  Wavemaker Stroke = 2*Amplitude   ?? "],
    ),
    ("wavemaker.period", When::Any, &["  Period  ?? "]),
    ("wavemaker.phase", When::Any, &["  Phase  ?? "]),
    ("wavemaker.twinitial", When::Any, &["  twinitial  ?? "]),
    (
        "wavemaker.another",
        When::Beach,
        &["  Add another wavemaker For beach (1=y)"],
    ),
    ("gate.add", When::Box, &["  Add gate inside the box (1=y)"]),
    (
        "gate.add",
        When::Beach,
        &["  Add gate inside the beach (1=y)"],
    ),
    (
        "gate.x",
        When::Any,
        &[
            "  Just in Y direction",
            "  Gate position in X coordinates ??",
            "  X Wall ??",
        ],
    ),
    (
        "gate.z",
        When::Any,
        &["  Start and end of the gate in Z ??", "  ZZMin, ZZmax ??"],
    ),
    ("gate.v", When::Any, &["  GATE Velocity  ?? ", "  Vx,Vz??"]),
    (
        "gate.t",
        When::Any,
        &["  Initial time to start gate movement??", "  tgate ??"],
    ),
    (
        "gate.another",
        When::Box,
        &["  Add another gate inside the box (1=y)"],
    ),
    ("wedge.add", When::Any, &["  Add slidingWedge ?"]),
    (
        "body.add",
        When::Any,
        &["", "  Add Floating Bodies (1=yes) ?"],
    ),
    (
        "body.type",
        When::Any,
        &[
            "",
            "  Which type of Floating Object",
            "  (1) Square ",
            "  (2) Antifer",
            "  (3) Tetrapod (In 2-D a Tripod)",
        ],
    ),
    (
        "body.dims",
        When::Any,
        &[" Enter square cylinder X & Z Dimensions"],
    ),
    (
        "body.specific_weight",
        When::Any,
        &["", " Enter specific Weight"],
    ),
    (
        "body.corner",
        When::Any,
        &["", " Enter x,z of Bottom Left Corner"],
    ),
    (
        "body.cog_shift",
        When::Any,
        &[
            "",
            " Enter (x,z) shift of Centre of Gravity ",
            " for use in Parallel Axis Theorem ",
        ],
    ),
    (
        "body.velocity",
        When::Any,
        &["", " Enter initial U,W velocity of Object"],
    ),
    (
        "body.angle_omega",
        When::Any,
        &[
            "",
            " Enter initial Body Angle (deg) and Rotation Rate (Omega)",
        ],
    ),
    (
        "body.friction",
        When::Any,
        &["", " Enter coefficient of Friction"],
    ),
    (
        "body.another",
        When::Any,
        &["  Add another Floating Body (1=yes)"],
    ),
    (
        "initial",
        When::Any,
        &[
            " Initial conditions",
            " 1) Set of particles without grid",
            " 2) Fill a square shaped region ",
            " 3) Round shaped drop  ",
            "   Which Initial condition ??",
        ],
    ),
    (
        "fill.correct_pressure",
        When::Any,
        &["  Correct pressure at boundaries ?? (1=y)"],
    ),
    (
        "fill.x",
        When::Any,
        &["  Cube containing particles", "  XMin, Xmax ??"],
    ),
    ("fill.z", When::Any, &["  ZMin, Zmax ??"]),
    ("fill.another", When::Any, &["  Fill a new region ?? (1=y)"]),
    (
        "beach.flat_length",
        When::Any,
        &["  Length of the flat bed before beach ?? "],
    ),
    (
        "beach.slope",
        When::Any,
        &["  Slope (deg) of the inclined plane ( beta ) ?? "],
    ),
    (
        "beach.wavemaker",
        When::Any,
        &["  If wavemaker will be added, left wall is not needed"],
    ),
    (
        "beach.water_flat",
        When::Any,
        &["  Add water in the flat region ?? (1=y)"],
    ),
    (
        "beach.water_inclined",
        When::Any,
        &["  Add water in the inclined region ?? (1=y)"],
    ),
    (
        "solitary.add",
        When::Any,
        &["  Add a solitary wave ?? (1=y)"],
    ),
    ("tmax_out", When::Any, &["  please input the tmax and out:"]),
    ("trec_ini", When::Any, &["  initial recording time"]),
    (
        "detail",
        When::Any,
        &["  For detailed recording during RUN", "  step, start, end"],
    ),
    ("dt", When::Any, &[" input dt:, Variable time step (1=y)"]),
    ("cfl", When::Any, &[" CFL number (0.1 - 0.5)"]),
    (
        "h_coefficient",
        When::Any,
        &[
            "  h=coefficient*sqrt(dx*dx+dy*dy+dz*dz)",
            "  Coefficient ??",
        ],
    ),
    (
        "riemann",
        When::Any,
        &[
            "",
            "  Choose Riemann Solver",
            "  0: None ",
            "  1: Conservative (Vila 1999)",
            "  2: Non-Conservative (Parshikov et al. 2000)",
        ],
    ),
    ("tvd", When::Any, &["  Use TVD, slope limiter (beta_lim)?"]),
    (
        "compiler",
        When::Any,
        &[
            "",
            " Which compiler is desired? ",
            " Linux: 1 = gfortran, 2 = ifort",
            " Windows: 3 = ifort, 4 = Silverfrost FTN95",
        ],
    ),
    (
        "precision",
        When::Any,
        &[
            "",
            " Enter Desired Precision of XYZ variables",
            " 1 = Single Precision ",
            " 2 = Double Precision ",
        ],
    ),
];

/// Ids whose 2D prompt names only x and z (or says "2-D"): in 3D they are prompted with
/// [`question_text`].
pub const DIM_SPECIFIC: &[&str] = &[
    "box.dims",
    "box.spacing",
    "gate.v",
    "body.dims",
    "body.corner",
    "body.cog_shift",
    "body.velocity",
];

/// How each question's answer is echoed. The 2D fixtures fix every id they contain; the rest
/// (marked "not in a fixture") follow the nearest similar variable.
pub const ECHOES: &[(&str, &[EchoLine])] = &[
    ("restart", INT),
    ("kernel", INT),
    ("algorithm", INT),
    ("ndt_verlet_perform", INT),
    ("density_filter", INT),
    ("ndt_filter_perform", INT),
    ("kernel_correction", INT),
    ("viscosity", INT),
    ("viscos_val", REAL4),
    ("vorticity", INT),
    ("eos", &[("i_EoS", &[I])]),
    ("h_swl", REAL4),
    ("coef_sound", REAL4),
    ("te0", REAL4), // not in a fixture
    ("bc", INT),
    ("visc_wall", &[(" visc_wall = ", &[R4])]),
    ("ndt_dbc_perform", INT),
    ("geometry", INT),
    ("lattice", &[("Lattice Type = ", &[I])]),
    ("box.dims", REAL4),
    ("box.spacing", REAL8),
    ("box.beta", REAL4),
    ("box.tita", REAL4), // 3D only
    (
        "periodicity",
        &[
            ("X-Direction: ", &[I]),
            ("Y-Direction: ", &[I]),
            ("Z-Direction: ", &[I]),
        ],
    ),
    ("box.no_left_wall", INT), // 3D only
    ("wall.add", INT),
    ("wall.x", REAL8),      // not in a fixture
    ("wall.z", REAL8),      // not in a fixture
    ("wall.another", INT),  // not in a fixture
    ("wall_slot.add", INT), // 3D only
    ("wall_hole.add", INT), // 3D only
    ("obstacle.add", INT),
    ("obstacle.shape", &[("i_obstacleShape ", &[I])]),
    ("obstacle.kind", INT),    // not in a fixture
    ("obstacle.ndens", INT),   // not in a fixture
    ("obstacle.x", REAL8),     // not in a fixture
    ("obstacle.y", REAL8),     // 3D only
    ("obstacle.z", REAL8),     // not in a fixture
    ("obstacle.slope", REAL4), // not in a fixture
    ("obstacle.start", REAL4),
    ("obstacle.top_start", REAL4),
    ("obstacle.top_end", REAL4),
    ("obstacle.end", REAL4),
    ("obstacle.trap_y", REAL4), // 3D only
    ("obstacle.another", INT),
    ("wavemaker.add", INT),
    ("wavemaker.type", INT),
    ("wavemaker.x_centre", REAL4),
    ("wavemaker.swl", REAL4),
    ("wavemaker.flap_length", REAL4),
    ("wavemaker.file", &[(" paddle_fileName = ", &[Kind::S(40)])]),
    ("wavemaker.y", REAL8), // 3D only
    ("wavemaker.z", REAL8),
    ("wavemaker.t_start", REAL4),
    ("wavemaker.nfreq", INT),
    ("wavemaker.amplitude", REAL4), // not in a fixture
    ("wavemaker.stroke", REAL4),
    ("wavemaker.period", REAL4),
    ("wavemaker.phase", REAL4),
    ("wavemaker.twinitial", REAL4),
    ("wavemaker.another", INT),
    ("gate.add", INT),
    ("gate.x", REAL8),
    ("gate.y", REAL8), // 3D only
    ("gate.z", REAL8),
    ("gate.v", REAL4),
    ("gate.t", REAL4),
    ("gate.another", INT),
    ("body.add", INT),
    ("body.type", INT),
    ("body.dims", REAL4),
    ("body.antifer_dims", REAL4), // not in a fixture
    ("body.specific_weight", REAL4),
    ("body.corner", REAL4),
    ("body.cog_shift", REAL4),
    ("body.velocity", REAL4),
    ("body.angle_omega", REAL4),
    ("body.angle", REAL4), // 3D only
    ("body.omega", REAL4), // 3D only
    ("body.friction", REAL4),
    ("body.another", INT),
    ("initial", INT),
    ("set.count", INT),      // not in a fixture
    ("set.position", REAL8), // not in a fixture
    ("set.velocity", REAL4), // not in a fixture
    ("fill.correct_pressure", INT),
    ("fill.x", REAL8),
    ("fill.y", REAL8), // 3D only
    ("fill.z", REAL8),
    ("fill.another", INT),
    ("drop.centre", REAL8),   // not in a fixture
    ("drop.radius", REAL8),   // not in a fixture
    ("drop.velocity", REAL4), // not in a fixture
    ("beach.flat_length", REAL4),
    ("beach.slope", &[("beta_deg ", &[R4])]),
    ("beach.wavemaker", INT),
    ("wedge.add", INT),
    ("wedge.top", REAL4),             // not in a fixture
    ("wedge.specific_weight", REAL4), // not in a fixture
    ("wedge.size", REAL4),            // not in a fixture
    ("wedge.spacing", REAL8),         // not in a fixture
    ("beach.water_flat", INT),
    ("beach.water_inclined", INT),
    ("solitary.add", INT),
    ("solitary.x", REAL8),         // not in a fixture
    ("solitary.y", REAL8),         // not in a fixture
    ("solitary.zmin", REAL8),      // not in a fixture
    ("solitary.depth", REAL4),     // not in a fixture
    ("solitary.amplitude", REAL4), // not in a fixture
    ("solitary.x0", REAL4),        // not in a fixture
    ("tmax_out", REAL4),
    ("trec_ini", REAL4),
    ("detail", REAL4),
    ("dt", &[("", &[R4, I])]),
    ("cfl", REAL4),
    ("h_coefficient", REAL4),
    ("riemann", &[("iRiemannSolver ", &[I])]),
    ("tvd", &[("iTVD, beta_lim ", &[I, R4])]),
    ("compiler", INT),
    ("precision", INT),
    // sphysics-rs answers (the mixing-length SPS and the rough flume), echoed in REAL(8).
    ("shifting", REAL8),
    ("mixing", &[("", &[I, R8])]),
    ("flume.dims", REAL8),
    ("flume.spacing", REAL8),
    ("flume.slope", REAL8),
    ("flume.velocity", REAL8),
    ("flume.roughness", REAL8),
    ("flume.drag", &[("", &[R8, R8, I, I])]),
    ("flume.reference", REAL8),
];

/// Fixed lines SPHysicsgen prints right after an answer, under a condition.
pub const NOTES: &[(&str, When, &[&str])] = &[(
    "ndt_dbc_perform",
    When::Algorithm(2),
    &[" Hughes & Graham (2009) correction is not          avaliable for Verlet algorithm"],
)];

/// Where the generator's diagnostics go: a line starting with the prefix is printed just
/// before the first of the listed questions still to come (not before the previous
/// diagnostic's; strictly after it when the previous line is of the same kind).
pub const LOG_PLACES: &[(&str, &[&str])] = &[
    (" Left  wall", WALLS_DONE),
    (" Right wall", WALLS_DONE),
    (" Bottom boundary", WALLS_DONE),
    (" Inclined Plane", WALLS_DONE),
    (
        " No of B. Fixed Particles",
        &["wavemaker.add", "wavemaker.type", "gate.add"],
    ),
    (
        " nbfm",
        &["body.type", "body.dims", "initial", "beach.water_flat"],
    ),
    (" No of B. Particles", &["initial", "beach.water_flat"]),
    (
        " Last Particle",
        &[
            "fill.another",
            "beach.water_inclined",
            "solitary.add",
            "tmax_out",
        ],
    ),
    (" No of Particles", &["tmax_out"]),
];

/// The first question after the walls are built.
const WALLS_DONE: &[&str] = &["wall.add", "obstacle.add"];

/// One question as printed: its prompt lines and its echoed answer lines.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// The question id ([`super::Answer::question`]).
    pub question: &'static str,
    /// The prompt lines.
    pub prompt: Vec<String>,
    /// The echoed answer lines.
    pub answer: Vec<String>,
    /// Fixed lines printed after the answer ([`NOTES`]).
    pub notes: Vec<String>,
}

/// What the conditions of [`When`] look at.
struct Context {
    geometry: i32,
    viscosity: i32,
    algorithm: i32,
    paddle: i32,
}

impl Context {
    fn holds(&self, w: When) -> bool {
        match w {
            When::Any => true,
            When::Box => self.geometry == 1,
            When::Beach => self.geometry == 2,
            When::Viscosity(v) => self.viscosity == v,
            When::Paddle(p) => self.paddle == p,
            When::Algorithm(a) => self.algorithm == a,
        }
    }
}

/// The prompt lines of `question` in the `dim` flow under `ctx`.
fn prompt_lines(question: &str, dim: Dim, ctx: &Context) -> Vec<String> {
    let row = PROMPTS
        .iter()
        .find(|(id, w, _)| *id == question && ctx.holds(*w))
        .filter(|_| !(dim == Dim::Three && DIM_SPECIFIC.contains(&question)));
    match row {
        Some((_, _, lines)) => lines.iter().map(|s| s.to_string()).collect(),
        None => vec![format!(
            " {}",
            question_text(question, dim).unwrap_or(question)
        )],
    }
}

/// The echo lines of `values` for `question` (by value type for an id missing from
/// [`ECHOES`]).
fn echo_lines(question: &str, values: &[AnswerValue]) -> Vec<String> {
    let spec: &[EchoLine] = ECHOES
        .iter()
        .find(|(id, _)| *id == question)
        .map_or(&[("", &[])], |(_, s)| *s);
    let mut out = Vec::new();
    let mut vals = values.iter();
    for (k, (label, kinds)) in spec.iter().enumerate() {
        let last = k + 1 == spec.len();
        let mut line = if label.is_empty() {
            String::new()
        } else {
            format!(" {label}")
        };
        let mut n = 0;
        loop {
            if n >= kinds.len() && !last {
                break;
            }
            let Some(v) = vals.next() else { break };
            let kind = kinds.get(n).or(kinds.last()).copied();
            line.push_str(&item(v, kind, !label.is_empty()));
            n += 1;
        }
        out.push(line);
    }
    out
}

/// One list-directed item; `after_text` when it follows a CHARACTER item on the line (which
/// leaves no separating blank before another CHARACTER item).
fn item(v: &AnswerValue, kind: Option<Kind>, after_text: bool) -> String {
    let real = |x: f64| match kind {
        Some(R8) => ld_write::r8(x),
        _ => ld_write::r4(x as f32, Dialect::Modern),
    };
    match v {
        AnswerValue::Int(i) => match kind {
            Some(R4 | R8) => real(*i as f64),
            _ => ld_write::int(*i),
        },
        AnswerValue::Real(x) => match kind {
            Some(I) => ld_write::int(*x as i64),
            _ => real(*x),
        },
        AnswerValue::Str(s) => {
            let len = match kind {
                Some(Kind::S(len)) => len,
                _ => s.chars().count(),
            };
            let t = ld_write::string(s, len);
            if after_text {
                t[1..].to_string()
            } else {
                t
            }
        }
    }
}

/// Every answered question of `case` as SPHysicsgen prints it, in question order.
pub fn entries(case: &Case) -> Vec<Entry> {
    let mut ctx = Context {
        geometry: match case.geometry {
            Geometry::Box(_) => 1,
            Geometry::Beach(_) => 2,
            Geometry::External => 3,
            Geometry::Flume(_) => 4,
        },
        viscosity: case.viscosity,
        algorithm: case.algorithm,
        paddle: 0,
    };
    let mut out = Vec::new();
    for a in &case.transcript {
        if a.question == "wavemaker.type" {
            if let Some(AnswerValue::Int(t)) = a.values.first() {
                ctx.paddle = *t as i32;
            }
        }
        let notes = NOTES
            .iter()
            .filter(|(id, w, _)| *id == a.question && ctx.holds(*w))
            .flat_map(|(_, _, lines)| lines.iter().map(|s| s.to_string()))
            .collect();
        out.push(Entry {
            question: a.question,
            prompt: prompt_lines(a.question, case.dim, &ctx),
            answer: echo_lines(a.question, &a.values),
            notes,
        });
    }
    out
}

/// For each line of `log`, the index of the entry it is printed before (`entries.len()` for
/// the end); non-decreasing.
fn log_slots(entries: &[Entry], log: &[String]) -> Vec<usize> {
    let end = entries.len();
    // The LOG_PLACES row of each line.
    let kind: Vec<Option<usize>> = log
        .iter()
        .map(|l| LOG_PLACES.iter().position(|(p, _)| l.starts_with(p)))
        .collect();
    let mut slots = vec![None; log.len()];
    let (mut from, mut prev_kind) = (0, None);
    for (k, row) in kind.iter().enumerate() {
        if let Some(row) = *row {
            // A repeated kind (one line per fill region, …) belongs to a later question.
            if prev_kind == Some(row) && from < end {
                from += 1;
            }
            let ids = LOG_PLACES[row].1;
            let s = (from..end)
                .find(|&i| ids.contains(&entries[i].question))
                .unwrap_or(end);
            slots[k] = Some(s);
            from = s;
            prev_kind = Some(row);
        }
    }
    // A line of unknown kind goes with the next known line (progress lines come before the
    // summary line that ends their block), or at the end.
    let mut next = None;
    for k in (0..log.len()).rev() {
        if slots[k].is_none() {
            slots[k] = next;
        }
        next = slots[k];
    }
    slots.into_iter().map(|s| s.unwrap_or(end)).collect()
}

/// The transcript lines: prompts and echoed answers in question order, with the generator's
/// `log` lines placed per [`LOG_PLACES`].
pub fn render(case: &Case, log: &[String]) -> Vec<String> {
    let entries = entries(case);
    let slots = log_slots(&entries, log);
    let mut out = Vec::new();
    let mut next_log = 0;
    for (i, e) in entries.iter().enumerate() {
        while next_log < log.len() && slots[next_log] == i {
            out.push(log[next_log].clone());
            next_log += 1;
        }
        out.extend(e.prompt.iter().cloned());
        out.extend(e.answer.iter().cloned());
        out.extend(e.notes.iter().cloned());
    }
    out.extend(log[next_log..].iter().cloned());
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::questions::question_ids;

    #[test]
    fn every_question_has_an_echo_and_tables_name_known_ids() {
        for id in question_ids() {
            assert!(ECHOES.iter().any(|e| e.0 == id), "{id} has no echo");
        }
        let known: Vec<&str> = question_ids().collect();
        for id in PROMPTS
            .iter()
            .map(|p| p.0)
            .chain(ECHOES.iter().map(|e| e.0))
            .chain(NOTES.iter().map(|n| n.0))
            .chain(DIM_SPECIFIC.iter().copied())
            .chain(LOG_PLACES.iter().flat_map(|l| l.1.iter().copied()))
        {
            assert!(known.contains(&id), "unknown question id {id}");
        }
    }

    #[test]
    fn echo_formats() {
        use AnswerValue::{Int, Real, Str};
        assert_eq!(echo_lines("eos", &[Int(1)]), [" i_EoS           1"]);
        assert_eq!(
            echo_lines("lattice", &[Int(2)]),
            [" Lattice Type =            2"]
        );
        assert_eq!(
            echo_lines("dt", &[Real(1e-4), Int(1)]),
            ["   9.99999975E-05           1"]
        );
        assert_eq!(
            echo_lines("box.spacing", &[Real(0.03), Real(0.03)]),
            ["   2.9999999999999999E-002   2.9999999999999999E-002"]
        );
        assert_eq!(
            echo_lines("periodicity", &[Int(0), Int(1), Int(0)]),
            [
                " X-Direction:            0",
                " Y-Direction:            1",
                " Z-Direction:            0"
            ]
        );
        assert_eq!(
            echo_lines("wavemaker.file", &[Str("FocusWavePaddle.dat".into())]),
            ["  paddle_fileName = FocusWavePaddle.dat                     "]
        );
        // Unknown ids echo by value type.
        assert_eq!(echo_lines("nope", &[Int(3)]), ["           3"]);
    }
}
