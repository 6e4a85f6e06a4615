//! `INDAT`: the run parameters SPHysicsgen writes and SPHysics reads (guide §3.2.1.3,
//! docs/formats.md §2). 47 list-directed records, one value each (records 22–24 are `es13.7`);
//! the real 3D file has six more REAL(8) records, which are read and written back unchanged.

use crate::error::{Error, Location, Result};
use crate::fortran::fixed;
use crate::fortran::ld_read::{LdReader, Warning};
use crate::fortran::ld_write::{self, Dialect};
use crate::io::options::{MixingVariant, ShiftCorrection};
use crate::io::Dim;
use std::path::Path;

macro_rules! indat {
    ($( $n:literal $field:ident : $kind:ident = $doc:literal ; )*) => {
        /// The 47 documented INDAT records, by their SPHysics names, plus any further records.
        #[derive(Debug, Clone, PartialEq, Default)]
        pub struct Indat {
            $(
                #[doc = concat!("Record ", stringify!($n), ": ", $doc, " SPHysics: `", stringify!($field), "`.")]
                pub $field: indat!(@ty $kind),
            )*
            /// Records after the 47th (the 3D file has six REAL(8) values of undocumented
            /// meaning): kept as value and exact text so they are written back unchanged.
            pub extra: Vec<ExtraRecord>,
            /// The gfortran generation whose layout the REAL(4) records follow.
            pub dialect: Dialect,
        }

        impl Indat {
            fn read_records(r: &mut LdReader) -> Result<Self> {
                $( let $field = indat!(@read r, $kind, concat!("INDAT record ", stringify!($n), " (", stringify!($field), ")")); )*
                Ok(Indat { $($field,)* extra: Vec::new(), dialect: Dialect::Modern })
            }

            /// The file text, as SPHysicsgen writes it.
            pub fn to_text(&self) -> String {
                let mut s = String::with_capacity(47 * 18);
                $( indat!(@write s, self, $kind, $field); s.push('\n'); )*
                for e in &self.extra {
                    s.push_str(&e.text);
                    s.push('\n');
                }
                s
            }

            /// Names of the 47 records, in file order (record k is at index k−1).
            pub const NAMES: [&'static str; 47] = [$(stringify!($field),)*];

            /// The REAL records (REAL(4) and `es13.7`) as (record number, name, value).
            #[allow(clippy::vec_init_then_push)] // pushes generated per record by the macro
            pub fn real_records(&self) -> Vec<(usize, &'static str, f64)> {
                let mut v = Vec::new();
                $( indat!(@real v, self, $n, $kind, $field); )*
                v
            }
        }
    };
    (@ty int) => { i32 };
    (@ty r4) => { f32 };
    (@ty es) => { f64 };
    (@read $r:ident, int, $name:expr) => { $r.int($name)? as i32 };
    (@read $r:ident, r4, $name:expr) => { $r.r4($name)? };
    (@read $r:ident, es, $name:expr) => { $r.r8($name)? };
    (@write $s:ident, $self:ident, int, $f:ident) => { $s.push_str(&ld_write::int(i64::from($self.$f))) };
    (@write $s:ident, $self:ident, r4, $f:ident) => { $s.push_str(&ld_write::r4($self.$f, $self.dialect)) };
    (@write $s:ident, $self:ident, es, $f:ident) => { $s.push_str(&fixed::es($self.$f, 13, 7)) };
    (@real $v:ident, $self:ident, $n:literal, int, $f:ident) => {};
    (@real $v:ident, $self:ident, $n:literal, r4, $f:ident) => { $v.push(($n, stringify!($f), f64::from($self.$f))) };
    (@real $v:ident, $self:ident, $n:literal, es, $f:ident) => { $v.push(($n, stringify!($f), $self.$f)) };
}

indat! {
    1 i_kernel: int = "kernel (1 Gaussian, 2 quadratic, 3 cubic spline, 5 Wendland).";
    2 i_algorithm: int = "time stepping (1 predictor-corrector, 2 Verlet, 3 symplectic, 4 Beeman).";
    3 i_density_filter: int = "density filter (0 none, 1 Shepard, 2 MLS).";
    4 i_viscos: int = "viscosity (1 artificial, 2 laminar, 3 laminar + SPS).";
    5 i_bc: int = "boundary conditions (1 repulsive, 2 dynamic).";
    6 i_periodic_x: int = "periodic in x (1 = yes). `i_periodicOBs(1)`.";
    7 i_periodic_y: int = "periodic in y (1 = yes). `i_periodicOBs(2)`.";
    8 i_periodic_z: int = "periodic in z (1 = yes). `i_periodicOBs(3)`.";
    9 lattice: int = "initial lattice (1 SC, 2 BCC).";
    10 i_eos: int = "equation of state (1 Tait, 2 ideal gas, 3 Morris).";
    11 h_swl: r4 = "still-water depth used for B (m).";
    12 b: r4 = "EoS stiffness B (Pa).";
    13 gamma: r4 = "EoS exponent.";
    14 coef: r4 = "sound-speed coefficient.";
    15 eps: r4 = "XSPH epsilon.";
    16 rho0: r4 = "reference density.";
    17 viscos_val: r4 = "alpha (artificial) or kinematic viscosity.";
    18 visc_wall: r4 = "wall viscosity for repulsive walls.";
    19 vlx: r4 = "domain extent in x.";
    20 vly: r4 = "domain extent in y (0 in 2D).";
    21 vlz: r4 = "domain extent in z.";
    22 dx: es = "particle spacing in x (es13.7).";
    23 dy: es = "particle spacing in y (es13.7, 0 in 2D).";
    24 dz: es = "particle spacing in z (es13.7).";
    25 h: r4 = "smoothing length.";
    26 np: int = "total number of particles.";
    27 nb: int = "number of boundary particles.";
    28 nbf: int = "number of fixed boundary particles.";
    29 ivar_dt: int = "variable time step (1 = yes).";
    30 dt: r4 = "initial time step.";
    31 tmax: r4 = "end time.";
    32 out: r4 = "PART output interval.";
    33 trec_ini: r4 = "time of the first output.";
    34 dtrec_det: r4 = "DETPART interval.";
    35 t_sta_det: r4 = "DETPART window start.";
    36 t_end_det: r4 = "DETPART window end.";
    37 i_restart_run: int = "restart mode (0 new, 1 restart, 2 new + checkpoint, 3 restart + checkpoint). `i_restartRun`.";
    38 cfl_number: r4 = "CFL number. `CFL_number`.";
    39 te0: r4 = "initial thermal energy (ideal gas). `TE0`.";
    40 i_kernel_correction: int = "kernel correction (0 none, 1 KC, 2 KGC). `i_kernelcorrection`.";
    41 i_riemann_solver: int = "Riemann solver (0 none, 1 conservative, 2 non-conservative). `iRiemannSolver`.";
    42 i_tvd: int = "TVD slope limiter (1 = yes). `iTVD`.";
    43 beta_lim: r4 = "slope-limiter beta.";
    44 i_vort: int = "vorticity output (1 = yes).";
    45 ndt_verlet_perform: int = "Euler step every n Verlet steps. `ndt_VerletPerform`.";
    46 ndt_filter_perform: int = "density filter every n steps. `ndt_FilterPerform`.";
    47 ndt_dbc_perform: int = "DBC correction every n steps. `ndt_DBCPerform`.";
}

/// One INDAT record beyond the 47 documented ones.
#[derive(Debug, Clone, PartialEq)]
pub struct ExtraRecord {
    /// The value (REAL(8) in the 3D file).
    pub value: f64,
    /// The record's exact text.
    pub text: String,
}

impl Indat {
    /// Parses INDAT text; errors name the record by number and SPHysics name.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        Self::parse_with_warnings(file, text).map(|(d, _)| d)
    }

    /// Parses INDAT text and also returns the warnings of the list-directed reads (blank
    /// lines skipped, reads continued onto the next line).
    pub fn parse_with_warnings(file: &Path, text: &str) -> Result<(Self, Vec<Warning>)> {
        let mut r = LdReader::new(file, text);
        let mut d = Self::read_records(&mut r)?;
        // Layout dialect from record 11 (h_SWL, REAL(4)).
        d.dialect = Dialect::detect_r4_record(r.line_text(11)).unwrap_or_default();
        while let Some((line, raw)) = r.raw_record() {
            if raw.trim().is_empty() {
                continue;
            }
            let mut one = LdReader::new(file, &raw);
            let value = one
                .r8(&format!("INDAT record {line}"))
                .map_err(|e| match e {
                    Error::Parse(mut p) => {
                        p.location.line = line;
                        Error::Parse(p)
                    }
                    other => other,
                })?;
            d.extra.push(ExtraRecord { value, text: raw });
        }
        d.check(file)?;
        d.rough_channel(file)?;
        Ok((d, r.take_warnings()))
    }

    /// Reads and parses an INDAT file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }

    /// The dimension of the case: 3D when `dy` or `vly` is non-zero (both are 0 in 2D).
    pub fn dim(&self) -> Dim {
        if self.dy != 0.0 || self.vly != 0.0 {
            Dim::Three
        } else {
            Dim::Two
        }
    }

    fn check(&self, file: &Path) -> Result<()> {
        let rec = |n: usize| Location::new(file, n);
        let bad = |n: usize, expected: &str, found: String| {
            Err(Error::parse(
                rec(n),
                format!("INDAT record {n} ({})", Self::NAMES[n - 1]),
                expected,
                found,
            ))
        };
        if self.np < 0 {
            return bad(26, "np ≥ 0", self.np.to_string());
        }
        if self.nb < 0 || self.nb > self.np {
            return bad(
                27,
                "0 ≤ nb ≤ np",
                format!("nb = {} with np = {}", self.nb, self.np),
            );
        }
        if self.nbf < 0 || self.nbf > self.nb {
            return bad(
                28,
                "0 ≤ nbf ≤ nb",
                format!("nbf = {} with nb = {}", self.nbf, self.nb),
            );
        }
        if ![1, 2, 3, 5].contains(&self.i_kernel) {
            return bad(1, "a kernel code 1, 2, 3 or 5", self.i_kernel.to_string());
        }
        Ok(())
    }
}

/// First record of the rough-channel block that sphysics-rs appends to INDAT (after the six
/// records SPHysicsgen_3D writes, or after record 47 in 2D): the year of Gabreil et al.
pub const ROUGH_BLOCK_TAG: f64 = 2022.0;

/// The rough-channel block appended to INDAT for a case with the mixing-length SPS
/// (`i_viscos` = 4) or the rough flume geometry (docs/rough-channel.md §10). Legacy files do
/// not have it and read as before; SPHysics has no equivalent. Axes are ours: x streamwise,
/// y lateral (side walls at y = 0 and y = `width`), z vertical (numerical bed at z = 0).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RoughChannel {
    /// Gravity vector (m/s²), tilted by the bed slope in a flume. SPHysics: `g` (a scalar).
    pub gravity: [f64; 3],
    /// Bed slope S0 (tan θ).
    pub slope: f64,
    /// Depth H above the numerical bed (m): the mixing-length depth.
    pub depth: f64,
    /// Channel width B (m); 0 = no side walls (2D).
    pub width: f64,
    /// Mixing-length distribution: 0 none (the case's `i_viscos` is not 4), 1 directional,
    /// 2 isotropic (A1), 3 anisotropic (A2), 4 bed only (A3).
    pub mixing: i32,
    /// Von Kármán's κ.
    pub kappa: f64,
    /// Roughness sphere diameter D (m); 0 = no roughness drag.
    pub diameter: f64,
    /// Crest height h_d above the numerical bed (m).
    pub h_d: f64,
    /// Drag coefficient C_d (0 = no drag).
    pub c_d: f64,
    /// Bed/wall ratio k of the division lines.
    pub k: f64,
    /// Drag variant: 0 the default, 1 full speed (B1), 2 resolved spheres (B2), 3 no wall
    /// drag (B3).
    pub drag: i32,
    /// Experimental datum above the numerical bed, y0 (m): ŷ = (z − y0)/(H − y0).
    pub datum: f64,
    /// Measured bulk velocity Ū (m/s), 0 if unknown.
    pub u_bulk: f64,
    /// Measured shear velocity u* (m/s), 0 if unknown.
    pub u_star: f64,
    /// Nikuradse roughness k_s of the log-law fit (m), 0 if unknown.
    pub k_s: f64,
    /// Drag sampling: 0 a_f at the particle, 1 a_f averaged over the particle's layer, 2 that
    /// average with the first layer's drag at the cap's own velocity
    /// (docs/rough-channel.md §4.2).
    pub sampling: i32,
    /// Density of the dynamic boundary particles: 0 continuity clamped at ρ0 (SPHysics' DBC),
    /// 1 the continuity equation's exact integral over the fluid neighbours' positions
    /// ([`crate::io::options::WallDensity`]). Blocks written before it existed (18
    /// records after the tag) read as 0.
    pub wall_density: i32,
    /// Particle shifting coefficient A (docs/solver/shifting.md); 0 = off. Blocks written
    /// before it existed (18 or 19 records after the tag) read as 0.
    pub shift_a: f64,
    /// Cap on one step's shift, as a fraction of dx (0 when shifting is off).
    pub shift_cap: f64,
    /// The shifted particles' velocity correction: 0 first-order Taylor, 1 the
    /// momentum-conserving pair exchange ([`ShiftCorrection`]). Blocks
    /// written before it existed (18 to 21 records after the tag) read as 0.
    pub shift_correction: i32,
}

impl RoughChannel {
    /// Number of records in the block, the tag included.
    pub const RECORDS: usize = 23;
    /// Number of records in a block written before `wall_density` existed.
    pub const RECORDS_V1: usize = 19;
    /// Number of records in a block written before the shifting records existed.
    pub const RECORDS_V2: usize = 20;
    /// Number of records in a block written before `shift_correction` existed.
    pub const RECORDS_V3: usize = 22;
    /// Record names, in file order after the tag.
    pub const NAMES: [&'static str; 22] = [
        "gx",
        "gy",
        "gz",
        "slope",
        "depth",
        "width",
        "mixing",
        "kappa",
        "diameter",
        "h_d",
        "c_d",
        "k",
        "drag",
        "datum",
        "u_bulk",
        "u_star",
        "k_s",
        "sampling",
        "wall_density",
        "shift_a",
        "shift_cap",
        "shift_correction",
    ];

    fn values(&self) -> [f64; Self::RECORDS] {
        let g = self.gravity;
        [
            ROUGH_BLOCK_TAG,
            g[0],
            g[1],
            g[2],
            self.slope,
            self.depth,
            self.width,
            f64::from(self.mixing),
            self.kappa,
            self.diameter,
            self.h_d,
            self.c_d,
            self.k,
            f64::from(self.drag),
            self.datum,
            self.u_bulk,
            self.u_star,
            self.k_s,
            f64::from(self.sampling),
            f64::from(self.wall_density),
            self.shift_a,
            self.shift_cap,
            f64::from(self.shift_correction),
        ]
    }

    /// The block as INDAT records (REAL(8), list-directed, like SPHysicsgen_3D's six).
    pub fn records(&self) -> Vec<ExtraRecord> {
        self.values()
            .iter()
            .map(|&v| ExtraRecord {
                value: v,
                text: ld_write::r8(v),
            })
            .collect()
    }

    /// The mixing-length distribution `mixing` selects, `None` for 0 (no mixing length).
    pub fn mixing_variant(&self) -> Option<MixingVariant> {
        MixingVariant::from_code(self.mixing)
    }

    /// τ_b = ρ0 g (H − h_d) S0, the bed-shear scale (Pa).
    pub fn tau_b(&self, rho0: f64) -> f64 {
        rho0 * self.g() * (self.depth - self.h_d) * self.slope
    }

    /// The velocity correction `shift_correction` selects (0, the Taylor form, for any code the
    /// reader did not accept).
    pub fn shift_correction(&self) -> ShiftCorrection {
        ShiftCorrection::from_code(self.shift_correction).unwrap_or_default()
    }

    /// |g| (m/s²).
    pub fn g(&self) -> f64 {
        (self.gravity[0].powi(2) + self.gravity[1].powi(2) + self.gravity[2].powi(2)).sqrt()
    }
}

impl Indat {
    /// How many records after the 47th SPHysicsgen itself writes: six in 3D, none in 2D.
    pub fn legacy_extra(&self) -> usize {
        if self.dim() == Dim::Three {
            6
        } else {
            0
        }
    }

    /// The rough-channel block, if the file has one (`file` names it in errors).
    pub fn rough_channel(&self, file: &Path) -> Result<Option<RoughChannel>> {
        let first = self.legacy_extra();
        if self.extra.len() <= first {
            return Ok(None);
        }
        let rec0 = 47 + first + 1;
        let rest = &self.extra[first..];
        let bad = |k: usize, expected: String, found: String| -> Error {
            Error::parse(
                Location::new(file, rec0 + k),
                format!(
                    "INDAT record {} (rough-channel block{})",
                    rec0 + k,
                    if k == 0 {
                        String::new()
                    } else {
                        format!(", {}", RoughChannel::NAMES[k - 1])
                    }
                ),
                expected,
                found,
            )
        };
        if rest[0].value != ROUGH_BLOCK_TAG {
            return Err(bad(
                0,
                format!("the block tag {ROUGH_BLOCK_TAG} or the end of the file"),
                rest[0].text.trim().to_string(),
            ));
        }
        if ![
            RoughChannel::RECORDS,
            RoughChannel::RECORDS_V3,
            RoughChannel::RECORDS_V2,
            RoughChannel::RECORDS_V1,
        ]
        .contains(&rest.len())
        {
            let k = rest.len().min(RoughChannel::RECORDS);
            return Err(bad(
                k.min(RoughChannel::RECORDS - 1),
                format!(
                    "{} (or, written before shift_correction, {}; before shifting, {}; before \
                     wall_density, {}) records in the block",
                    RoughChannel::RECORDS,
                    RoughChannel::RECORDS_V3,
                    RoughChannel::RECORDS_V2,
                    RoughChannel::RECORDS_V1
                ),
                format!("{}", rest.len()),
            ));
        }
        let v: Vec<f64> = rest.iter().map(|e| e.value).collect();
        let int = |k: usize, allowed: std::ops::RangeInclusive<i32>| -> Result<i32> {
            let x = v[k];
            if x.fract() != 0.0 || !allowed.contains(&(x as i32)) {
                return Err(bad(
                    k,
                    format!("an integer {}..{}", allowed.start(), allowed.end()),
                    rest[k].text.trim().to_string(),
                ));
            }
            Ok(x as i32)
        };
        let r = RoughChannel {
            gravity: [v[1], v[2], v[3]],
            slope: v[4],
            depth: v[5],
            width: v[6],
            mixing: int(7, 0..=4)?,
            kappa: v[8],
            diameter: v[9],
            h_d: v[10],
            c_d: v[11],
            k: v[12],
            drag: int(13, 0..=3)?,
            datum: v[14],
            u_bulk: v[15],
            u_star: v[16],
            k_s: v[17],
            sampling: int(18, 0..=2)?,
            wall_density: if v.len() > 19 { int(19, 0..=1)? } else { 0 },
            shift_a: v.get(20).copied().unwrap_or(0.0),
            shift_cap: v.get(21).copied().unwrap_or(0.0),
            shift_correction: if v.len() > 22 { int(22, 0..=1)? } else { 0 },
        };
        for (k, x) in v.iter().enumerate() {
            if !x.is_finite() {
                return Err(bad(
                    k,
                    "a finite number".into(),
                    rest[k].text.trim().to_string(),
                ));
            }
        }
        if r.mixing > 0 && r.depth <= 0.0 {
            return Err(bad(5, "a positive depth H".into(), r.depth.to_string()));
        }
        if r.width < 0.0 {
            return Err(bad(6, "a width B ≥ 0".into(), r.width.to_string()));
        }
        if r.c_d > 0.0 && r.diameter > 0.0 {
            if !(r.h_d > 0.0 && r.h_d < r.diameter) {
                return Err(bad(10, "0 < h_d < D".into(), r.h_d.to_string()));
            }
            if r.k <= 0.0 {
                return Err(bad(12, "a ratio k > 0".into(), r.k.to_string()));
            }
        }
        if r.shift_a < 0.0 {
            return Err(bad(
                20,
                "A ≥ 0 (0 = no shifting)".into(),
                r.shift_a.to_string(),
            ));
        }
        if r.shift_a > 0.0 && !(r.shift_cap > 0.0 && r.shift_cap <= 0.5) {
            return Err(bad(
                21,
                "0 < cap ≤ 0.5 with shifting on".into(),
                r.shift_cap.to_string(),
            ));
        }
        Ok(Some(r))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_record_is_named() {
        let text = "5\n1\nx\n";
        let e = Indat::parse(Path::new("INDAT"), text)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "INDAT:3:1: INDAT record 3 (i_density_filter): expected an integer, found 'x'"
        );
    }
}
