//! The transcript's data, nothing but tables (the rendering that reads them is [`super`]):
//! SPHysicsgen_2D's prompt lines per question id, how each answer is echoed, the fixed notes
//! after some answers, and where the generator's diagnostics go.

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

/// Prompt lines per question id (see [`super`]). SPHysicsgen_2D's exact text, trailing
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
/// [`question_text`](crate::case::questions::question_text).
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
