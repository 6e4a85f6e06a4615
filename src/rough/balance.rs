//! FLUME_FORCES: the streamwise force balance of a rough-channel run, written as an observer
//! of the run (the format is [`crate::io::flume_forces`]'s). Each step adds its forces, weighted
//! by its dt; each row, at ENERGY's cadence, holds the averages since the previous row.

use crate::error::{Error, Result};
use crate::io::flume_forces::{FlumeRow, HEADER};
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::output::legacy::open;
use crate::solver::output::{Observer, RunView};
use crate::solver::step::Core;
use crate::solver::State;
use std::fs::File;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The FLUME_FORCES file of a run and the sums of its current row.
pub struct FlumeForces {
    path: PathBuf,
    file: File,
    /// Channel width B.
    width: f64,
    /// Lattice spacing (tells wall particles from bed particles).
    dx: f64,
    /// Time integrals since the last row (`interval` = their length).
    sums: FlumeRow,
    /// Σ m g_x over the active fluid, with the parked count it was summed at.
    drive: Option<(usize, f64)>,
}

impl FlumeForces {
    /// FLUME_FORCES in `dir` for a rough-channel run (`None` for any other run): appended to
    /// when `append` (a restart that appends DT), else new with its header.
    pub fn open<const D: usize>(core: &Core<D>, dir: &Path, append: bool) -> Result<Option<Self>> {
        let Some(r) = &core.cfg.rough else {
            return Ok(None);
        };
        let path = dir.join("FLUME_FORCES");
        let mut file = open(&path, append)?;
        if !append {
            file.write_all(format!("{HEADER}\n").as_bytes())
                .map_err(|e| Error::io(&path, e))?;
        }
        Ok(Some(Self {
            path,
            file,
            width: r.block.width,
            dx: core.cfg.spacing[0],
            sums: FlumeRow::default(),
            drive: None,
        }))
    }
}

impl<const D: usize> Observer<D> for FlumeForces {
    fn state_name(&self) -> Option<&'static str> {
        Some("FLUME_FORCES")
    }

    fn save(&self, w: &mut Writer) -> Result<()> {
        let len = self
            .file
            .metadata()
            .map_err(|e| Error::io(&self.path, e))?
            .len();
        w.u64(len);
        let t = &self.sums;
        for v in [
            t.time,
            t.interval,
            t.mass,
            t.drive,
            t.drag_bed,
            t.drag_wall,
            t.react_bed,
            t.react_wall,
            t.px,
        ] {
            w.f64(v);
        }
        w.bool(self.drive.is_some());
        let (lost, d) = self.drive.unwrap_or((0, 0.0));
        w.usize(lost);
        w.f64(d);
        Ok(())
    }

    fn load(&mut self, r: &mut Reader) -> Result<()> {
        let len = r.u64("FLUME_FORCES length")?;
        self.file
            .set_len(len)
            .map_err(|e| Error::io(&self.path, e))?;
        let t = &mut self.sums;
        for v in [
            &mut t.time,
            &mut t.interval,
            &mut t.mass,
            &mut t.drive,
            &mut t.drag_bed,
            &mut t.drag_wall,
            &mut t.react_bed,
            &mut t.react_wall,
            &mut t.px,
        ] {
            *v = r.f64("FLUME_FORCES sums")?;
        }
        let some = r.bool("drive")?;
        let (lost, d) = (r.usize("drive")?, r.f64("drive")?);
        self.drive = some.then_some((lost, d));
        Ok(())
    }

    /// Adds one step's force balance, weighted by its `dt`.
    fn stepped(&mut self, run: &RunView<D>, dt: f64) -> Result<()> {
        let core = run.core;
        let s = &core.s;
        let [bed, wall] = boundary_x_forces(s, &s.m, self.width, self.dx);
        // Σ m g_x changes only when a particle is parked: recomputed then, not every step.
        let lost = core.domain.lost;
        let drive = match self.drive {
            Some((l, d)) if l == lost => d,
            _ => {
                let mut d = 0.0;
                for a in s.nb..s.len() {
                    if s.iflag[a] == 1 {
                        d += s.m[a] * core.g[0];
                    }
                }
                self.drive = Some((lost, d));
                d
            }
        };
        let t = &mut self.sums;
        t.interval += dt;
        t.drive += dt * drive;
        t.drag_bed += dt * core.facts.drag_x[0];
        t.drag_wall += dt * core.facts.drag_x[1];
        t.react_bed += dt * bed;
        t.react_wall += dt * wall;
        Ok(())
    }

    /// The row at the run's time (averages since the last row), restarting the sums.
    fn energy(&mut self, run: &RunView<D>) -> Result<()> {
        let s = &run.core.s;
        let t = std::mem::take(&mut self.sums);
        let n = if t.interval > 0.0 { t.interval } else { 1.0 };
        let (mut mass, mut px) = (0.0, 0.0);
        for a in s.nb..s.len() {
            if s.iflag[a] == 1 {
                mass += s.m[a];
                px += s.m[a] * s.v[a][0];
            }
        }
        let row = FlumeRow {
            time: run.clock.seconds(),
            interval: t.interval,
            mass,
            drive: t.drive / n,
            drag_bed: t.drag_bed / n,
            drag_wall: t.drag_wall / n,
            react_bed: t.react_bed / n,
            react_wall: t.react_wall / n,
            px,
        };
        self.file
            .write_all(row.text().as_bytes())
            .map_err(|e| Error::io(&self.path, e))
    }
}

/// Σ m a_x over the boundary particles (masses `m`), split into the bed and the side walls (a boundary
/// particle within dx/2 of y = 0 or y = B belongs to a wall): the force the fluid's pair terms
/// put on them (FLUME_FORCES `react_bed`, `react_wall`).
pub fn boundary_x_forces<const D: usize>(s: &State<D>, m: &[f64], width: f64, dx: f64) -> [f64; 2] {
    let (mut bed, mut wall) = (0.0, 0.0);
    for (a, m) in m.iter().enumerate().take(s.nb) {
        let f = m * s.acc[a][0];
        let y = if D == 3 { s.x[a][1] } else { 0.5 * width };
        if y < 0.5 * dx || y > width - 0.5 * dx {
            wall += f;
        } else {
            bed += f;
        }
    }
    [bed, wall]
}
