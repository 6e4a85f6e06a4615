//! ROUGH FLUME (geometry 4, 3D only; a sphysics-rs extension, `docs/case-files.md §5`):
//! dims, spacing, slope, velocity, roughness, drag, reference, and the checks that tie them
//! to the header's lattice and boundary answers.

use crate::case::questions::*;
use crate::case::reader::{list_codes, Parser};
use crate::case::{Case, FlumeGeometry, FlumeReference, RoughnessSpec};
use crate::error::{Error, Location, Result};
use crate::fortran::ld_read::{Item, Kind};

impl Parser<'_> {
    /// ROUGH FLUME (geometry 4, 3D only): dims, spacing, slope, velocity, roughness, drag,
    /// reference.
    pub(super) fn flume_geometry(&mut self, c: &Case) -> Result<FlumeGeometry> {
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
        if cells > crate::case::MAX_PARTICLES {
            return Err(self.reject(
                &a.items[0],
                Q_FLUME_DX,
                format!(
                    "a spacing giving fewer than {:e} particles",
                    crate::case::MAX_PARTICLES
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
            Some(RoughnessSpec {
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
        Ok(FlumeGeometry {
            l,
            dx,
            slope,
            u_bulk,
            m,
            roughness,
            reference: FlumeReference {
                datum: r[0],
                u_bulk: r[1],
                u_star: r[2],
                k_s: r[3],
            },
        })
    }
}
