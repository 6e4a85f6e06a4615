//! The header: restart … ndt_DBCPerform, then geometry and lattice — the answers every case
//! gives before its geometry's blocks.

use crate::case::questions::*;
use crate::case::reader::{list_codes, Parser};
use crate::case::{Case, MixingSpec, ShiftSpec};
use crate::error::{Error, Result};
use crate::fortran::ld_read::Kind;

impl Parser<'_> {
    /// restart … ndt_DBCPerform.
    pub(super) fn header(&mut self, c: &mut Case) -> Result<()> {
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
        let a = self.ask("h_swl", &[("", Kind::Real)])?;
        c.h_swl = a.real(0);
        if c.eos != 2 {
            // B = coef² ρ0 g h_SWL / 7: no pressure without a depth and a sound speed.
            self.require_positive(&a, 0, "h_swl", "", "B is proportional to it")?;
        }
        match c.eos {
            2 => c.te0 = self.real("te0")?,
            _ => {
                let a = self.ask("coef_sound", &[("", Kind::Real)])?;
                c.coef_sound = a.real(0);
                self.require_positive(
                    &a,
                    0,
                    "coef_sound",
                    "",
                    "the sound speed is it times √(g h_SWL)",
                )?;
            }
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
    fn shifting(&mut self, correction: i32) -> Result<ShiftSpec> {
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
        Ok(ShiftSpec {
            a: coef,
            cap,
            correction,
        })
    }

    /// mixing (viscosity 4 only): distribution and κ.
    fn mixing(&mut self) -> Result<MixingSpec> {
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
        Ok(MixingSpec {
            variant,
            kappa: if kappa == 0.0 {
                crate::rough::mixing::KAPPA
            } else {
                kappa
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
    pub(super) fn geometry_choice(&mut self, c: &mut Case) -> Result<i32> {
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
                     it only works in 2D and the 3D behaviour is unverified (docs/case-files.md §4.4)"
                ),
            });
        }
        if g.value != 3 {
            c.lattice = self.code("lattice", LATTICES, "lattice")?.value;
        }
        Ok(g.value)
    }
}
