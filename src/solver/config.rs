//! The typed run configuration: every option and parameter of INDAT that a run uses, decoded
//! and checked once before the run starts (docs/solver/overview.md §2). The solver never reads
//! a raw INDAT code after this point: per-pair options become types in
//! [`crate::solver::dispatch`], per-step options are the enums held here.
//!
//! Every refusal (an option the solver does not simulate, a SPHysics quirk that makes a case
//! meaningless without its `--fix`) and every degenerate value is reported here, located at
//! the INDAT record that holds it.

use crate::error::{Error, Location, Result};
use crate::io::indat::{Indat, RoughChannel};
use crate::io::normals::Normals;
use crate::io::options::{
    Algorithm, Boundary, DensityFilter, Eos, Kernel, KernelCorrection, Lattice, RestartMode,
    RiemannSolver, Viscosity, WallDensity,
};
use crate::io::Dim;
use crate::rough::mixing::MixingLength;
use crate::rough::roughness::Roughness;
use crate::solver::objects::spec::Objects;
use crate::solver::shifting::Shifting;
use std::path::{Path, PathBuf};

/// Switches that fix SPHysics quirks (docs/solver/quirks.md). By default every quirk is
/// reproduced, because that is what users compare against. SPHysics: none (`--fix NAME`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Fixes {
    /// Accumulate `time` in f64 instead of REAL(4) (docs/solver/integrators.md §8).
    pub time_f64: bool,
    /// Beeman: keep dt_p/dt_c as state between steps, starting at 0 as the original does when
    /// built with `-fno-automatic`; without it the original never advances time and the run
    /// is refused (docs/solver/integrators.md §5).
    pub beeman: bool,
    /// Morris EoS: give it the sound speed √(γB/ρ0); without it p ≡ 0 and the run is refused
    /// (docs/solver/eos.md §2).
    pub morris_sound_speed: bool,
    /// Ideal gas: start the thermal energy at INDAT's TE0; SPHysics reads TE0 but starts every
    /// particle at 0, so p = c = 0 and the run is refused without the fix
    /// (docs/solver/eos.md §3).
    pub ideal_gas_te0: bool,
    /// Predictor–corrector and symplectic: advance `time` by the dt the step was integrated
    /// with, not by the new dt computed at its end (docs/solver/integrators.md §8).
    pub step_time: bool,
}

impl Fixes {
    /// The names `--fix` takes, `all` last.
    pub const NAMES: [&'static str; 6] = [
        "time-f64",
        "beeman",
        "morris-sound-speed",
        "ideal-gas-te0",
        "step-time",
        "all",
    ];

    /// Parses a `--fix` name.
    pub fn set(&mut self, name: &str) -> std::result::Result<(), String> {
        match name {
            "time-f64" => self.time_f64 = true,
            "beeman" => self.beeman = true,
            "morris-sound-speed" => self.morris_sound_speed = true,
            "ideal-gas-te0" => self.ideal_gas_te0 = true,
            "step-time" => self.step_time = true,
            "all" => {
                self.time_f64 = true;
                self.beeman = true;
                self.morris_sound_speed = true;
                self.ideal_gas_te0 = true;
                self.step_time = true;
            }
            _ => {
                return Err(format!(
                    "unknown fix '{name}' (known: {})",
                    Self::NAMES.join(", ")
                ))
            }
        }
        Ok(())
    }
}

/// The output schedule (docs/formats.md §4). SPHysics: `tmax`, `out`, `trec_ini`,
/// `dtrec_det`, `t_sta_det`, `t_end_det` (REAL(4), as the cadence depends on it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    /// End time. SPHysics: `tmax`.
    pub tmax: f32,
    /// PART interval. SPHysics: `out`.
    pub out: f32,
    /// Time of the first PART. SPHysics: `trec_ini`.
    pub trec_ini: f32,
    /// DETPART interval. SPHysics: `dtrec_det`.
    pub detail_every: f32,
    /// DETPART window start. SPHysics: `t_sta_det`.
    pub detail_start: f32,
    /// DETPART window end. SPHysics: `t_end_det`.
    pub detail_end: f32,
}

/// The rough-channel part of a run (docs/rough-channel.md §10): the block as read, and the
/// typed parts the solver uses.
#[derive(Debug, Clone, PartialEq)]
pub struct RoughConfig {
    /// The INDAT block.
    pub block: RoughChannel,
    /// The roughness drag layer (None for a smooth bed).
    pub drag: Option<Roughness>,
    /// The mixing lengths (with `i_viscos` = 4).
    pub mixing: Option<MixingLength>,
}

/// A run's configuration, parsed once from INDAT (and the `--fix` switches).
#[derive(Debug, Clone, PartialEq)]
pub struct RunConfig {
    /// The INDAT file, where errors about the configuration are located.
    pub file: PathBuf,
    /// The records as read (the particle kinds of the ParaView output come from them).
    pub indat: Indat,
    /// 2D or 3D.
    pub dim: Dim,
    /// Kernel. SPHysics: `i_kernel`.
    pub kernel: Kernel,
    /// Kernel correction. SPHysics: `i_kernelcorrection`.
    pub correction: KernelCorrection,
    /// Viscosity. SPHysics: `i_viscos`.
    pub viscosity: Viscosity,
    /// Equation of state. SPHysics: `i_EoS`.
    pub eos: Eos,
    /// Time integrator. SPHysics: `i_algorithm`.
    pub algorithm: Algorithm,
    /// Density filter. SPHysics: `i_densityFilter`.
    pub filter: DensityFilter,
    /// Filter every this many steps (0: never). SPHysics: `ndt_FilterPerform`.
    pub filter_every: u64,
    /// Boundary treatment. SPHysics: `iBC`.
    pub boundary: Boundary,
    /// How dynamic boundary particles get their density (the rough-channel block's
    /// `wall_density`; SPHysics' continuity otherwise).
    pub walls: WallDensity,
    /// DBC density update every this many steps (≥ 1). SPHysics: `ndt_DBCPerform`.
    pub dbc_every: i64,
    /// Verlet's Euler step every this many steps (≥ 1). SPHysics: `ndt_VerletPerform`.
    pub verlet_every: i64,
    /// Riemann solver. SPHysics: `iRiemannSolver`. It acts with repulsive walls only: with
    /// dynamic boundaries SPHysics compiles the ordinary pair routines (docs/solver/riemann.md).
    pub riemann: RiemannSolver,
    /// MUSCL reconstruction of the Riemann states. SPHysics: `iTVD`.
    pub tvd: bool,
    /// The slope limiter's β. SPHysics: `beta_lim`.
    pub beta_lim: f64,
    /// Initial lattice. SPHysics: `lattice`.
    pub lattice: Lattice,
    /// Restart mode. SPHysics: `i_restartRun`.
    pub restart: RestartMode,
    /// Periodic in x, y, z. SPHysics: `i_periodicOBs`.
    pub periodic: [bool; 3],
    /// Particle spacing (dx, dy, dz) (m). SPHysics: `dx0`, `dy0`, `dz0`.
    pub spacing: [f64; 3],
    /// Smoothing length (m). SPHysics: `h`.
    pub h: f64,
    /// 0.01 h². SPHysics: `eta2`.
    pub eta2: f64,
    /// Reference density. SPHysics: `rho0`.
    pub rho0: f64,
    /// EoS stiffness B (Pa). SPHysics: `B`.
    pub b: f64,
    /// EoS exponent. SPHysics: `gamma`.
    pub gamma: f64,
    /// XSPH ε. SPHysics: `eps`.
    pub eps: f64,
    /// α (artificial) or ν (laminar). SPHysics: `viscos_val`.
    pub viscos_val: f64,
    /// Initial thermal energy. SPHysics: `TE0`.
    pub te0: f64,
    /// Variable time step. SPHysics: `ivar_dt`.
    pub variable_dt: bool,
    /// Initial time step (REAL(4)). SPHysics: `dt`.
    pub dt: f32,
    /// CFL number. SPHysics: `CFL_number`.
    pub cfl: f64,
    /// The output schedule.
    pub schedule: Schedule,
    /// Write VORT files. SPHysics: `i_vort`.
    pub vorticity: bool,
    /// Particles. SPHysics: `np`.
    pub np: usize,
    /// Boundary particles. SPHysics: `nb`.
    pub nb: usize,
    /// Fixed boundary particles. SPHysics: `nbf`.
    pub nbf: usize,
    /// The rough-channel block's parts (None for legacy cases).
    pub rough: Option<RoughConfig>,
    /// Particle shifting after each step (None: off, as in SPHysics).
    pub shifting: Option<Shifting>,
    /// The quirk fixes.
    pub fixes: Fixes,
    /// Repulsive walls: `NORMALS.init` (its pointers) and the wall force's INDAT values
    /// (None for dynamic boundaries).
    pub repulsive: Option<RepulsiveConfig>,
    /// The prescribed moving objects (gate, paddle, wedge) of the boundary particles
    /// nbf+1..nb.
    pub objects: Objects,
}

/// What repulsive walls read: the pointers of `NORMALS.init` and INDAT's values.
#[derive(Debug, Clone, PartialEq)]
pub struct RepulsiveConfig {
    /// `NORMALS.init` as read.
    pub normals: Normals,
    /// Where it was read from.
    pub file: PathBuf,
    /// Still-water depth. SPHysics: `h_SWL`.
    pub h_swl: f64,
    /// Sound-speed coefficient (β = coef/10). SPHysics: `coef`.
    pub coef: f64,
    /// Wall viscosity. SPHysics: `visc_wall`.
    pub visc_wall: f64,
}

/// Refuses the values that can only give a run that hangs, never ends or fills its files with
/// NaN: any non-finite REAL record (the rough-channel block is checked when it is read), a time
/// step, end time or output interval ≤ 0, a CFL number ≤ 0 with the variable time step, and
/// a non-positive EoS stiffness, reference density or exponent, or a negative XSPH ε or
/// viscosity. Located at the record.
pub fn check_values(d: &Indat, file: &Path) -> Result<()> {
    let refuse = |rec: usize, expected: &str, found: String| {
        Err(Error::parse(
            Location::new(file, rec),
            format!("INDAT record {rec} ({})", Indat::NAMES[rec - 1]),
            expected,
            found,
        ))
    };
    for (rec, _, v) in d.real_records() {
        if !v.is_finite() {
            return refuse(rec, "a finite number", v.to_string());
        }
    }
    let positive = [
        (
            30,
            f64::from(d.dt),
            "a time step > 0 (time would not advance)",
        ),
        (31, f64::from(d.tmax), "an end time > 0"),
        (
            32,
            f64::from(d.out),
            "an output interval > 0 (a PART file every step otherwise)",
        ),
        (16, f64::from(d.rho0), "a reference density > 0"),
    ];
    for (rec, v, what) in positive {
        if v <= 0.0 {
            return refuse(rec, what, v.to_string());
        }
    }
    if d.ivar_dt == 1 && d.cfl_number <= 0.0 {
        return refuse(
            38,
            "a CFL number > 0 with the variable time step (dt = CFL · min(dt1, dt2))",
            d.cfl_number.to_string(),
        );
    }
    if matches!(d.i_eos, 1 | 3) {
        if d.b <= 0.0 {
            return refuse(12, "B > 0 (no pressure otherwise)", d.b.to_string());
        }
        if d.gamma < 1.0 {
            return refuse(13, "γ ≥ 1", d.gamma.to_string());
        }
    }
    if d.eps < 0.0 {
        return refuse(15, "an XSPH ε ≥ 0", d.eps.to_string());
    }
    if d.viscos_val < 0.0 {
        return refuse(17, "a viscosity value ≥ 0", d.viscos_val.to_string());
    }
    Ok(())
}

/// A located error about INDAT record `rec` (`name`).
fn bad(file: &Path, rec: usize, name: &str, v: i32, what: &str) -> Error {
    Error::parse(
        Location::new(file, rec),
        format!("INDAT record {rec} ({name})"),
        what.to_string(),
        v.to_string(),
    )
}

impl RunConfig {
    /// Decodes and checks `d` (read from `file`) with the quirk fixes `fixes`.
    pub fn from_indat(d: &Indat, file: &Path, fixes: Fixes) -> Result<Self> {
        let h = f64::from(d.h);
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error::parse(
                Location::new(file, 25),
                "INDAT record 25 (h)",
                "a positive smoothing length",
                d.h.to_string(),
            ));
        }
        check_values(d, file)?;
        // A smoothing length far from the spacing gives a neighbour grid of absurd size (or
        // particles with no neighbours): SPHysicsgen sets h ≈ 0.9–1.5 spacings.
        let dmax = d.dx.max(d.dy).max(d.dz);
        if dmax > 0.0 && !(0.25 * dmax..=10.0 * dmax).contains(&h) {
            return Err(Error::parse(
                Location::new(file, 25),
                "INDAT record 25 (h)",
                format!("a smoothing length of 0.25 to 10 particle spacings (spacing {dmax})"),
                d.h.to_string(),
            ));
        }
        let eos = match Eos::from_code(d.i_eos) {
            Some(Eos::Morris) if !fixes.morris_sound_speed => {
                return Err(Error::Unsupported {
                    location: Location::new(file, 10),
                    message: "the Morris EoS (i_EoS = 3) in SPHysics never sets its sound \
                              speed, so p ≡ 0 and the fluid free-falls; rerun with \
                              `--fix morris-sound-speed` to give it c0 = √(γB/ρ0)"
                        .into(),
                });
            }
            Some(Eos::IdealGas) if !fixes.ideal_gas_te0 => {
                return Err(Error::Unsupported {
                    location: Location::new(file, 39),
                    message: "SPHysics starts the ideal-gas thermal energy at 0 whatever \
                              TE0 says, so p = c = 0; rerun with `--fix ideal-gas-te0` to \
                              start it at TE0"
                        .into(),
                });
            }
            Some(e) => e,
            None => {
                return Err(Error::parse(
                    Location::new(file, 10),
                    "INDAT record 10 (i_EoS)",
                    "1 (Tait), 2 (ideal gas) or 3 (Morris)",
                    d.i_eos.to_string(),
                ))
            }
        };
        let algorithm = match Algorithm::from_code(d.i_algorithm) {
            Some(Algorithm::Beeman) if !fixes.beeman => {
                return Err(Error::Unsupported {
                    location: Location::new(file, 2),
                    message: "SPHysics' Beeman integrator (i_algorithm = 4) uses \
                              uninitialised time steps and never advances time; rerun \
                              with `--fix beeman` for the intended scheme"
                        .into(),
                });
            }
            Some(a) => a,
            None => {
                return Err(Error::parse(
                    Location::new(file, 2),
                    "INDAT record 2 (i_algorithm)",
                    "1, 2, 3 or 4",
                    d.i_algorithm.to_string(),
                ))
            }
        };
        let filter = DensityFilter::from_code(d.i_density_filter).ok_or_else(|| {
            Error::parse(
                Location::new(file, 3),
                "INDAT record 3 (i_densityFilter)",
                "0, 1 or 2",
                d.i_density_filter.to_string(),
            )
        })?;
        let boundary = Boundary::from_code(d.i_bc)
            .ok_or_else(|| bad(file, 5, "iBC", d.i_bc, "1 (repulsive) or 2 (dynamic)"))?;
        let dir = file.parent().unwrap_or_else(|| Path::new("."));
        let dim = if d.dim() == Dim::Three { 3 } else { 2 };
        let nb = d.nb.max(0) as usize;
        let nbf = d.nbf.max(0) as usize;
        let objects = Objects::read(dir, nb, nbf, dim)?;
        if objects.floating.is_some() && matches!(algorithm, Algorithm::Verlet | Algorithm::Beeman)
        {
            return Err(Error::Unsupported {
                location: Location::new(file, 2),
                message: format!(
                    "floating bodies are moved with the predictor-corrector (1) or symplectic \
                     (3) integrator; this case asks for i_algorithm = {}",
                    d.i_algorithm
                ),
            });
        }
        let repulsive = if boundary == Boundary::Repulsive {
            let nfile = dir.join("NORMALS.init");
            if !nfile.exists() {
                return Err(Error::Inconsistent {
                    location: Location::new(file, 5),
                    message: format!(
                        "repulsive walls (iBC = 1) need NORMALS.init beside INDAT in {}",
                        dir.display()
                    ),
                });
            }
            Some(RepulsiveConfig {
                normals: Normals::read(&nfile)?,
                file: nfile,
                h_swl: f64::from(d.h_swl),
                coef: f64::from(d.coef),
                visc_wall: f64::from(d.visc_wall),
            })
        } else {
            None
        };
        let riemann = RiemannSolver::from_code(d.i_riemann_solver).ok_or_else(|| {
            bad(
                file,
                41,
                "iRiemannSolver",
                d.i_riemann_solver,
                "0 (none), 1 (conservative) or 2 (non-conservative)",
            )
        })?;
        if riemann == RiemannSolver::Conservative {
            // SPHysics builds its conservative pair routines for repulsive walls only, and
            // its conservative steppers for the predictor-corrector and symplectic schemes.
            let why = if boundary != Boundary::Repulsive {
                Some("runs with repulsive walls (iBC = 1) only, as in SPHysics")
            } else if matches!(algorithm, Algorithm::Verlet | Algorithm::Beeman) {
                Some("integrates with the predictor-corrector (1) or symplectic (3) scheme only")
            } else {
                None
            };
            if let Some(why) = why {
                return Err(Error::Unsupported {
                    location: Location::new(file, 41),
                    message: format!("the conservative (Vila) Riemann solver {why}"),
                });
            }
        }
        let kernel = Kernel::from_code(d.i_kernel)
            .ok_or_else(|| bad(file, 1, "i_kernel", d.i_kernel, "1, 2, 3 or 5"))?;
        let correction = KernelCorrection::from_code(d.i_kernel_correction).ok_or_else(|| {
            bad(
                file,
                40,
                "i_kernelcorrection",
                d.i_kernel_correction,
                "0, 1 or 2",
            )
        })?;
        let viscosity = Viscosity::from_code(d.i_viscos)
            .ok_or_else(|| bad(file, 4, "i_viscos", d.i_viscos, "1, 2, 3 or 4"))?;
        let restart = RestartMode::from_code(d.i_restart_run).ok_or_else(|| {
            bad(
                file,
                37,
                "i_restartRun",
                d.i_restart_run,
                &RestartMode::expected(),
            )
        })?;
        let lattice = Lattice::from_code(d.lattice)
            .ok_or_else(|| bad(file, 9, "lattice", d.lattice, &Lattice::expected()))?;
        let block = d.rough_channel(file)?;
        let spacing = [d.dx, d.dy, d.dz];
        let rough = block.map(|r| RoughConfig {
            drag: Roughness::of(&r, d.dx),
            mixing: r.mixing_variant().map(|variant| MixingLength {
                depth: r.depth,
                width: r.width,
                kappa: r.kappa,
                variant,
            }),
            block: r,
        });
        if riemann == RiemannSolver::Conservative
            && matches!(
                viscosity,
                Viscosity::LaminarSps | Viscosity::MixingLengthSps
            )
        {
            return Err(Error::Unsupported {
                location: Location::new(file, 4),
                message: "the conservative (Vila) Riemann solver takes no SPS stress \
                          (i_viscos 3 or 4), as in SPHysics"
                    .into(),
            });
        }
        if viscosity == Viscosity::MixingLengthSps
            && rough.as_ref().and_then(|r| r.mixing).is_none()
        {
            return Err(Error::Inconsistent {
                location: Location::new(file, 4),
                message: "i_viscos = 4 (mixing-length SPS) needs the rough-channel block \
                          with a mixing-length distribution after the last record"
                    .into(),
            });
        }
        let shifting = block.and_then(|r| {
            (r.shift_a > 0.0).then_some(Shifting {
                a: r.shift_a,
                max_dx: r.shift_cap,
                dx: d.dx,
                correction: r.shift_correction(),
            })
        });
        Ok(Self {
            file: file.to_path_buf(),
            indat: d.clone(),
            dim: d.dim(),
            kernel,
            correction,
            viscosity,
            eos,
            algorithm,
            filter,
            filter_every: d.ndt_filter_perform.max(0) as u64,
            boundary,
            walls: block
                .and_then(|r| WallDensity::from_code(r.wall_density))
                .unwrap_or(WallDensity::Continuity),
            dbc_every: i64::from(d.ndt_dbc_perform.max(1)),
            verlet_every: i64::from(d.ndt_verlet_perform.max(1)),
            riemann,
            tvd: d.i_tvd == 1,
            beta_lim: f64::from(d.beta_lim),
            lattice,
            restart,
            periodic: [
                d.i_periodic_x == 1,
                d.i_periodic_y == 1,
                d.i_periodic_z == 1,
            ],
            spacing,
            h,
            eta2: 0.01 * h * h,
            rho0: f64::from(d.rho0),
            b: f64::from(d.b),
            gamma: f64::from(d.gamma),
            eps: f64::from(d.eps),
            viscos_val: f64::from(d.viscos_val),
            te0: f64::from(d.te0),
            variable_dt: d.ivar_dt == 1,
            dt: d.dt,
            cfl: f64::from(d.cfl_number),
            schedule: Schedule {
                tmax: d.tmax,
                out: d.out,
                trec_ini: d.trec_ini,
                detail_every: d.dtrec_det,
                detail_start: d.t_sta_det,
                detail_end: d.t_end_det,
            },
            vorticity: d.i_vort == 1,
            np: d.np.max(0) as usize,
            nb: d.nb.max(0) as usize,
            nbf: d.nbf.max(0) as usize,
            rough,
            shifting,
            fixes,
            repulsive,
            objects,
        })
    }

    /// Reads and decodes `dir/INDAT`.
    pub fn read(dir: &Path, fixes: Fixes) -> Result<Self> {
        let file = dir.join("INDAT");
        Self::from_indat(&Indat::read(&file)?, &file, fixes)
    }

    /// Whether boundary particles have a dynamic density (DBC): the range of particles whose
    /// density evolves starts at 0 then, at nb otherwise. SPHysics: `nstart`.
    pub fn dynamic_walls(&self) -> bool {
        self.boundary == Boundary::Dynamic
    }

    /// The reference sound speed √(γB/ρ0). SPHysics: `cs0`.
    pub fn cs0(&self) -> f64 {
        (self.gamma * self.b / self.rho0).sqrt()
    }

    /// The Tait exponent as an integer, rounded as SPHysics does. SPHysics: `i_gamma`.
    pub fn tait_gamma(&self) -> i32 {
        self.gamma.round() as i32
    }

    /// The SPS constants of the run ([`sps_constants`]).
    pub fn sps_constants(&self) -> (f64, f64) {
        sps_constants(self.spacing, self.dim)
    }
}

/// The SPS filter width's constants from SPHysics' Δl = √(dx² + dy² + dz²)/2 (2D:
/// √(dx² + dz²)/2): (Smag, Blin_const) = ((0.12 Δl)², (2/3)·0.0066·Δl²)
/// (docs/solver/viscosity.md §3). SPHysics: `Smag`, `Blin_const`.
pub fn sps_constants(spacing: [f64; 3], dim: Dim) -> (f64, f64) {
    let [dx, dy, dz] = spacing;
    let dl = if dim == Dim::Three {
        (dx * dx + dy * dy + dz * dz).sqrt() / 2.0
    } else {
        (dx * dx + dz * dz).sqrt() / 2.0
    };
    ((0.12 * dl).powi(2), 2.0 / 3.0 * 0.0066 * dl * dl)
}
