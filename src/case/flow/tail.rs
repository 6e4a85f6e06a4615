//! The tail every case ends with: run control (tmax … h coefficient), the Riemann solver,
//! compiler and precision, the blocks after them, and the check for unread lines.

use crate::case::questions::{PRECISIONS, Q_PRECISION, Q_RIEMANN, RIEMANNS};
use crate::case::reader::Parser;
use crate::case::Case;
use crate::error::{Error, Result};
use crate::fortran::ld_read::Kind;

impl Parser<'_> {
    /// tmax, out … h_coefficient.
    /// tmax, out … h_coefficient. A time, interval, time step, CFL number or h coefficient
    /// of 0 or less can only give a run that never starts, never ends or writes without end:
    /// refused.
    pub(super) fn run_control(&mut self, c: &mut Case) -> Result<()> {
        let a = self.ask("tmax_out", &[("tmax", Kind::Real), ("out", Kind::Real)])?;
        [c.tmax, c.out] = [a.real(0), a.real(1)];
        self.require_positive(&a, 0, "tmax_out", "tmax", "the run's end time")?;
        self.require_positive(&a, 1, "tmax_out", "out", "a PART file every step otherwise")?;
        c.trec_ini = self.real("trec_ini")?;
        [c.dtrec_det, c.t_sta_det, c.t_end_det] =
            self.reals("detail", ["dtrec_det", "t_sta_det", "t_end_det"])?;
        let a = self.ask("dt", &[("dt", Kind::Real), ("ivar_dt", Kind::Int)])?;
        c.dt = a.real(0);
        c.ivar_dt = a.int(1);
        self.require_positive(&a, 0, "dt", "dt", "time would not advance")?;
        let a = self.ask("cfl", &[("", Kind::Real)])?;
        c.cfl = a.real(0);
        if c.ivar_dt == 1 {
            self.require_positive(&a, 0, "cfl", "", "the variable time step is CFL times it")?;
        }
        let a = self.ask("h_coefficient", &[("", Kind::Real)])?;
        c.h_coefficient = a.real(0);
        self.require_positive(&a, 0, "h_coefficient", "", "h is it times the spacing")?;
        Ok(())
    }

    /// riemann, \[riemann > 0\] iTVD, beta_lim.
    pub(super) fn riemann(&mut self, c: &mut Case) -> Result<()> {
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
    pub(super) fn build(&mut self, c: &mut Case) -> Result<()> {
        c.compiler = self.int("compiler")?.value;
        c.precision = self.code("precision", PRECISIONS, "precision")?.value;
        Ok(())
    }

    /// Blocks after the precision answer, reached only from answers no legacy file gives.
    /// SPHysics v2.2 has none.
    pub(super) fn trailing_blocks(&mut self, _c: &mut Case) -> Result<()> {
        Ok(())
    }

    /// gfortran ignores whatever follows the last answer; warn about the first such line.
    pub(super) fn unread_lines(&mut self) {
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
