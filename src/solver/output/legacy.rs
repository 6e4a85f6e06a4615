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
use crate::solver::checkpoint::{Reader, Writer};
use std::fs::File;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The legacy files of a run folder.
pub struct LegacyFiles {
    dir: PathBuf,
    dt: File,
    energy: File,
    /// A resumed run: its first ENERGY row is already in the file.
    resumed: bool,
}

/// How a run's DT and ENERGY files start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// A new run: DT with its header, ENERGY empty.
    New,
    /// SPHysics' restart from a PART frame at time `t` (RESTART, modes 1 and 3): the rows up
    /// to `t` are kept, and the run appends from there, so no row is lost, repeated or out of
    /// order.
    Restart(f32),
    /// An exact resume: the files are cut back to their lengths in the checkpoint
    /// ([`Observer::load`]) and appended to.
    Resume,
}

/// The rows of a table file (after `header` lines) whose first value is a time `keep` accepts,
/// written back whole; a row that does not start with a number is kept.
fn keep_rows(path: &Path, header: usize, mut keep: impl FnMut(f64) -> bool) -> Result<()> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Ok(());
    };
    let mut out = String::with_capacity(text.len());
    for (k, line) in text.split_inclusive('\n').enumerate() {
        let t = line
            .split_whitespace()
            .next()
            .and_then(|v| v.parse::<f64>().ok());
        if k < header || t.is_none_or(&mut keep) {
            out.push_str(line);
        }
    }
    if out.len() != text.len() {
        crate::io::write_whole(path, out)?;
    }
    Ok(())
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
    /// Opens DT and ENERGY in `dir` as the run's `start` asks.
    pub fn open(dir: &Path, start: Start) -> Result<Self> {
        let (dt_path, energy_path) = (dir.join("DT"), dir.join("ENERGY"));
        if let Start::Restart(t) = start {
            // A DT row is written at each PART: the restart frame's own row stays, and only it
            // (an EPART row of the earlier run can share its time). ENERGY gets the restart's
            // first row at t, so the older rows from t on go.
            let t = f64::from(t);
            let slack = 1e-7 * t.abs();
            let mut at_t = 0;
            keep_rows(&dt_path, 1, |r| {
                if (r - t).abs() <= slack {
                    at_t += 1;
                    return at_t == 1;
                }
                r < t
            })?;
            keep_rows(&energy_path, 0, |r| r < t - slack)?;
        }
        let append = start != Start::New;
        let mut dt = open(&dt_path, append)?;
        let energy = open(&energy_path, append)?;
        if !append {
            write(&mut dt, &dt_path, &format!("{HEADER}\n"))?;
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            dt,
            energy,
            resumed: start == Start::Resume,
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

    /// Floating_Bodies.RESTART: the bodies' current state (no bodies: two zero counts).
    fn floating_restart<const D: usize>(&self, run: &RunView<D>) -> Result<()> {
        let p = self.dir.join("Floating_Bodies.RESTART");
        match &run.core.floating {
            Some(f) => f.write(&p),
            None => crate::io::write_whole(&p, "           0\n           0\n"),
        }
    }
}

/// The length of an open file.
fn length(f: &File, path: &Path) -> Result<u64> {
    f.metadata()
        .map(|m| m.len())
        .map_err(|e| Error::io(path, e))
}

impl<const D: usize> Observer<D> for LegacyFiles {
    fn started(&mut self, run: &RunView<D>) -> Result<()> {
        if self.resumed {
            return Ok(());
        }
        self.energy_row(run)
    }

    fn state_name(&self) -> Option<&'static str> {
        Some("legacy files")
    }

    fn save(&self, w: &mut Writer) -> Result<()> {
        w.u64(length(&self.dt, &self.dir.join("DT"))?);
        w.u64(length(&self.energy, &self.dir.join("ENERGY"))?);
        Ok(())
    }

    fn load(&mut self, r: &mut Reader) -> Result<()> {
        for (f, name) in [(&self.dt, "DT"), (&self.energy, "ENERGY")] {
            let len = r.u64(name)?;
            let path = self.dir.join(name);
            if length(f, &path)? < len {
                return Err(Error::Inconsistent {
                    location: crate::Location::new(&path, 0),
                    message: format!(
                        "shorter than when the checkpoint was written ({len} bytes): the run \
                         folder is not the checkpoint's"
                    ),
                });
            }
            f.set_len(len).map_err(|e| Error::io(&path, e))?;
        }
        Ok(())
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
        self.floating_restart(run)?;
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
            self.floating_restart(run)?;
        }
        Ok(())
    }
}
