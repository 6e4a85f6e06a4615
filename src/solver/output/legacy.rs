//! The files SPHysics writes during a run, in its formats and at its times
//! (docs/formats.md §3–§5): PART_nnnn (with VORT_nnnn), DETPART_nnnn, EPART, DT, ENERGY,
//! RESTART and Floating_Bodies.RESTART.

use super::{Frame, Observer, RunView};
use crate::error::{Error, Result};
use crate::fortran::ld_write::Dialect;
use crate::io::dt::{Dt, DtRow, HEADER};
use crate::io::energy::Energy;
use crate::io::restart::Restart;
use crate::io::vort::Vort;
use crate::io::Dim;
use std::fs::File;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The legacy files of a run folder.
pub struct LegacyFiles {
    dir: PathBuf,
    dt: File,
    energy: File,
}

/// Opens `path` for writing: appended to when `append`, else truncated.
pub fn open(path: &Path, append: bool) -> Result<File> {
    std::fs::OpenOptions::new()
        .create(true)
        .append(append)
        .write(true)
        .truncate(!append)
        .open(path)
        .map_err(|e| Error::io(path, e))
}

fn write(f: &mut File, path: &Path, text: &str) -> Result<()> {
    f.write_all(text.as_bytes()).map_err(|e| Error::io(path, e))
}

impl LegacyFiles {
    /// Opens DT (appended to on a restart in modes 1 and 3, `append`; otherwise new, with its
    /// header) and ENERGY (new) in `dir`.
    pub fn open(dir: &Path, append: bool) -> Result<Self> {
        let mut dt = open(&dir.join("DT"), append)?;
        let energy = open(&dir.join("ENERGY"), false)?;
        if !append {
            write(&mut dt, &dir.join("DT"), &format!("{HEADER}\n"))?;
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            dt,
            energy,
        })
    }

    /// A DT row at the frame's time: dt1, dt2 and dt_new of the last time-step estimate.
    fn dt_row<const D: usize>(&mut self, run: &RunView<D>) -> Result<()> {
        let f = &run.core.facts;
        let row = DtRow {
            time: run.clock.now(),
            dt1: f.dt1 as f32,
            dt2: f.dt2 as f32,
            dt_new: f.dt_new as f32,
        };
        let text = Dt::row_text(&row, Dialect::Modern);
        write(&mut self.dt, &self.dir.join("DT"), &text)
    }

    fn energy_row<const D: usize>(&mut self, run: &RunView<D>) -> Result<()> {
        let row = run.core.energy_row(run.clock.seconds());
        write(
            &mut self.energy,
            &self.dir.join("ENERGY"),
            &Energy::row_text(&row),
        )
    }

    /// Floating_Bodies.RESTART (no bodies: two zero counts).
    fn floating_restart(&self) -> Result<()> {
        let p = self.dir.join("Floating_Bodies.RESTART");
        std::fs::write(&p, "           0\n           0\n").map_err(|e| Error::io(&p, e))
    }
}

impl<const D: usize> Observer<D> for LegacyFiles {
    fn started(&mut self, run: &RunView<D>) -> Result<()> {
        self.energy_row(run)
    }

    fn part(&mut self, run: &RunView<D>, frame: &Frame) -> Result<()> {
        frame.particles.write(&self.dir.join(frame.name))?;
        if run.core.cfg.vorticity {
            let v = Vort {
                dim: if D == 3 { Dim::Three } else { Dim::Two },
                values: run.core.vorticity(),
            };
            v.write(&self.dir.join(format!("VORT_{:04}", run.ngrab)))?;
        }
        self.dt_row(run)?;
        self.floating_restart()?;
        Restart {
            itime: run.clock.itime as i64,
            time: f64::from(run.clock.now()),
            ngrab: run.ngrab,
            dt: f64::from(run.clock.dt),
        }
        .write(&self.dir.join("RESTART"))
    }

    fn energy(&mut self, run: &RunView<D>) -> Result<()> {
        self.energy_row(run)
    }

    fn detail(&mut self, run: &RunView<D>, frame: &Frame) -> Result<()> {
        frame.particles.write(&self.dir.join(frame.name))?;
        self.dt_row(run)
    }

    fn finished(&mut self, run: &RunView<D>, frame: Option<&Frame>) -> Result<()> {
        if let Some(f) = frame {
            f.particles.write(&self.dir.join(f.name))?;
            self.dt_row(run)?;
            self.floating_restart()?;
        }
        Ok(())
    }
}
