//! BOX (geometry 1): extent, spacing, floor inclination, periodicity, walls, then the shared
//! object blocks and the initial condition. The extent, spacing and periodicity questions
//! (ids `box.*`, `periodicity`) are the beach's too.

use crate::case::questions::Q_PERIODIC;
use crate::case::reader::Parser;
use crate::case::{BoxGeometry, Case, WallSpec};
use crate::error::{Error, Result};
use crate::fortran::ld_read::{Item, Kind};

impl Parser<'_> {
    /// LX, (LY,) LZ and dx, (dy,) dz.
    pub(super) fn extent_and_spacing(&mut self) -> Result<([f64; 3], [f64; 3])> {
        let l = self.xyz("box.dims", ["LX", "LY", "LZ"])?;
        let d = self.xyz("box.spacing", ["dx", "dy", "dz"])?;
        Ok((l, d))
    }

    /// The three periodicity flags, each 0 or 1. Returns them with their items.
    pub(super) fn periodicity(&mut self) -> Result<([i32; 3], Vec<Item>)> {
        let a = self.ask(
            "periodicity",
            &[("X", Kind::Int), ("Y", Kind::Int), ("Z", Kind::Int)],
        )?;
        for (k, axis) in ["X", "Y", "Z"].iter().enumerate() {
            let v = a.int(k);
            if v != 0 && v != 1 {
                return Err(self.reject(
                    &a.items[k],
                    format!("{Q_PERIODIC} [{axis}]"),
                    "0 or 1",
                    v.to_string(),
                ));
            }
        }
        Ok(([a.int(0), a.int(1), a.int(2)], a.items))
    }

    /// BOX (geometry 1).
    pub(super) fn box_geometry(&mut self, c: &Case) -> Result<BoxGeometry> {
        let (l, d) = self.extent_and_spacing()?;
        let beta_deg = self.real("box.beta")?;
        let tita_deg = if self.three() {
            self.real("box.tita")?
        } else {
            0.0
        };
        let (periodic, _) = self.periodicity()?;
        let no_left_wall = if self.three() {
            self.int("box.no_left_wall")?.value
        } else {
            0
        };
        let walls = self.walls()?;
        let obstacles = self.obstacles(c)?;
        let wavemakers = if self.yes("wavemaker.add")? {
            self.wavemakers()?
        } else {
            Vec::new()
        };
        let gates = self.gates()?;
        let bodies = self.bodies()?;
        let initial = self.initial()?;
        Ok(BoxGeometry {
            l,
            d,
            beta_deg,
            tita_deg,
            periodic,
            no_left_wall,
            walls,
            obstacles,
            wavemakers,
            gates,
            bodies,
            initial,
        })
    }

    /// 2D: `addWall loop{ Xwall ; Zwall ; addWall }`. 3D: the three wall questions, whose
    /// blocks are unknown (`docs/case-files.md §4`, N11), must be answered 0.
    fn walls(&mut self) -> Result<Vec<WallSpec>> {
        let mut walls = Vec::new();
        if self.three() {
            for id in ["wall.add", "wall_slot.add", "wall_hole.add"] {
                let text = self.text(id);
                let a = self.int(id)?;
                if a.value == 1 {
                    return Err(Error::Unsupported {
                        location: a.loc,
                        message: format!(
                            "{text}: 1 in 3D: the questions of the 3D wall blocks are not \
                             documented (docs/case-files.md §4.4), so this branch is unverified; answer 0"
                        ),
                    });
                }
                self.warn_if_not_yes_no(id, &a);
            }
            return Ok(walls);
        }
        let mut more = self.yes("wall.add")?;
        while more {
            let x = self.real("wall.x")?;
            let z = self.real("wall.z")?;
            walls.push(WallSpec { x, z });
            more = self.yes("wall.another")?;
        }
        Ok(walls)
    }
}
