//! BEACH (geometry 2): extent, spacing, flat length, slope, periodicity, the wavemaker flag,
//! the shared object blocks, the sliding wedge, the water regions and the solitary wave.

use crate::case::questions::{Q_PERIODIC, Q_WEDGE_ADD};
use crate::case::reader::Parser;
use crate::case::{BeachGeometry, Case, SolitarySpec, WedgeSpec};
use crate::error::{Error, Result};

impl Parser<'_> {
    /// BEACH (geometry 2).
    pub(super) fn beach_geometry(&mut self, c: &Case) -> Result<BeachGeometry> {
        let (l, d) = self.extent_and_spacing()?;
        let flat_length = self.real("beach.flat_length")?;
        let slope_deg = self.real("beach.slope")?;
        let (periodic, items) = self.periodicity()?;
        if !self.three() {
            if let Some(k) = [0, 2].into_iter().find(|&k| periodic[k] == 1) {
                let axis = ["X", "Y", "Z"][k];
                return Err(self.reject(
                    &items[k],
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
        let wm = self.int("beach.wavemaker")?;
        let wavemaker_added = wm.value;
        self.warn_if_not_yes_no("beach.wavemaker", &wm);
        let obstacles = self.obstacles(c)?;
        let wavemakers = if wavemaker_added == 1 {
            self.wavemakers()?
        } else {
            Vec::new()
        };
        let gates = self.gates()?;
        let wedge = self.wedge(c, d, wavemaker_added == 1, wm.line)?;
        let bodies = self.bodies()?;
        let water_flat = if self.yes("beach.water_flat")? {
            Some(self.fill()?)
        } else {
            None
        };
        let water_inclined = if self.yes("beach.water_inclined")? {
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
        let add = self.int("wedge.add")?;
        if add.value != 1 {
            self.warn_if_not_yes_no("wedge.add", &add);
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
        let top_above_swl = self.real("wedge.top")?;
        let specific_weight = self.real("wedge.specific_weight")?;
        let size = self.reals(
            "wedge.size",
            ["block_length", "block_height", "block_width"],
        )?;
        let d = if c.bc == 1 {
            self.xyz("wedge.spacing", ["dxW", "dyW", "dzW"])?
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
        if !self.yes("solitary.add")? {
            return Ok(None);
        }
        let x = self.pair("solitary.x", ["Xmin", "Xmax"])?;
        let y = self.pair("solitary.y", ["Ymin", "Ymax"])?;
        let zmin = self.real("solitary.zmin")?;
        let depth = self.real("solitary.depth")?;
        let amplitude = self.real("solitary.amplitude")?;
        let x0 = self.real("solitary.x0")?;
        Ok(Some(SolitarySpec {
            x,
            y,
            zmin,
            depth,
            amplitude,
            x0,
        }))
    }
}
