//! `INDAT`: the run parameters SPHysicsgen writes and SPHysics reads (guide §3.2.1.3,
//! FORMATS.md §5.3). 47 list-directed records, one value each (records 22–24 are `es13.7`);
//! the real 3D file has six more REAL(8) records, which are read and written back unchanged.

use crate::error::{Error, Location, Result};
use crate::fortran::fixed;
use crate::fortran::ld_read::{LdReader, Warning};
use crate::fortran::ld_write::{self, Dialect};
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
        Ok((d, r.take_warnings()))
    }

    /// Reads and parses an INDAT file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        std::fs::write(path, self.to_text()).map_err(|e| Error::io(path, e))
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
