//! The question flow: which question SPHysicsgen asks when, from the header through the
//! geometry's blocks to the tail, as `impl Parser` blocks over the reader's machinery
//! ([`super::reader`]).
//!
//! * [`header`]: restart … lattice (the answers every case gives before its geometry);
//! * one file per geometry: [`box_geometry`] (geometry 1, whose extent, spacing and
//!   periodicity questions the beach asks too), [`beach`] (geometry 2), [`flume`] (geometry 4,
//!   the rough flume); the external geometry (3) asks nothing;
//! * the blocks box and beach share: [`objects`] (obstacles, wavemakers, gates, floating
//!   bodies) and [`initial`] (how the fluid is placed);
//! * [`tail`]: run control, Riemann solver, compiler and precision, and the unread-line check.
//!
//! # Extending the flow
//!
//! Each block is a small method of the private `Parser`; a code list of [`super::questions`]
//! (`KERNELS`, `VISCOSITIES`, …) says which answers are valid. A new answer value that asks
//! more questions adds its code to the list and a branch calling a new block method; a
//! trailing block reached only from new answers goes into `Parser::trailing_blocks` (in
//! [`tail`]), which legacy files never enter.

mod beach;
mod box_geometry;
mod flume;
mod header;
mod initial;
mod objects;
mod tail;

use super::questions::{Q_BC, Q_FILTER_3D};
use super::reader::Parser;
use super::{Case, Geometry};
use crate::error::{Error, Location, Result};

impl Parser<'_> {
    /// Walks the whole flow over the file and returns the case it describes.
    pub(super) fn run(mut self) -> Result<Case> {
        let mut c = Case {
            dim: self.opts.dim,
            restart: 0,
            kernel: 0,
            algorithm: 0,
            ndt_verlet_perform: 0,
            density_filter: 0,
            ndt_filter_perform: 0,
            shifting: None,
            kernel_correction: 0,
            viscosity: 0,
            viscos_val: 0.0,
            mixing: None,
            vorticity: 0,
            eos: 0,
            h_swl: 0.0,
            coef_sound: 0.0,
            te0: 0.0,
            bc: 0,
            wall_density: 0,
            wall_mass: 0,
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
        if c.shifting.is_some() && geometry != 4 {
            return Err(Error::parse(
                Location::new(self.rd.file(), self.line_of("density_filter")),
                Q_FILTER_3D,
                "0, 1 or 2 (10-12 and 20-22, particle shifting, need the rough flume: geometry 4)",
                format!(
                    "{} with geometry {geometry}",
                    c.density_filter + 10 * (c.shifting.map_or(0, |s| s.correction) + 1)
                ),
            ));
        }
        if (c.wall_density == 1 || c.wall_mass == 1) && geometry != 4 {
            return Err(Error::parse(
                Location::new(self.rd.file(), self.line_of("bc")),
                Q_BC,
                "1 or 2 (3, dynamic boundaries whose density follows the fluid positions, \
                 and 12 and 13, dynamic boundaries at the fluid's mass, need the rough flume: \
                 geometry 4)",
                format!(
                    "{} with geometry {geometry}",
                    c.bc + c.wall_density + 10 * c.wall_mass
                ),
            ));
        }
        c.geometry = match geometry {
            1 => Geometry::Box(self.box_geometry(&c)?),
            2 => Geometry::Beach(self.beach_geometry(&c)?),
            4 => Geometry::Flume(self.flume_geometry(&c)?),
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
}

#[cfg(test)]
mod tests {
    use crate::case::questions::{question_ids, question_text};
    use crate::io::Dim;

    /// Every id the parser asks is in the question table (so every message has its wording).
    #[test]
    fn every_asked_id_has_a_wording() {
        let mut asked = Vec::new();
        for src in [
            include_str!("mod.rs"),
            include_str!("header.rs"),
            include_str!("box_geometry.rs"),
            include_str!("beach.rs"),
            include_str!("flume.rs"),
            include_str!("objects.rs"),
            include_str!("initial.rs"),
            include_str!("tail.rs"),
        ] {
            let src = src
                .find("\n#[cfg(test)]\nmod tests")
                .map_or(src, |k| &src[..k]);
            for helper in [
                ".int(", ".real(", ".yes(", ".code(", ".reals(", ".pair(", ".xyz(", ".ask(",
            ] {
                for (at, _) in src.match_indices(helper) {
                    let rest = src[at + helper.len()..].trim_start();
                    if let Some(lit) = rest.strip_prefix('"') {
                        asked.push(&lit[..lit.find('"').unwrap()]);
                    }
                }
            }
        }
        // Ids passed through arrays (the 3D wall questions, the trapezoid points).
        for id in [
            "wall_slot.add",
            "wall_hole.add",
            "obstacle.start",
            "obstacle.top_start",
            "obstacle.top_end",
            "obstacle.end",
        ] {
            asked.push(id);
        }
        // Every flow file is read above.
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/case/flow");
        assert_eq!(std::fs::read_dir(dir).unwrap().count(), 8);
        assert!(asked.len() > 100, "{}", asked.len());
        for id in &asked {
            assert!(question_text(id, Dim::Two).is_some(), "{id}");
        }
        for id in question_ids() {
            assert!(asked.contains(&id), "{id} is never asked");
        }
    }
}
