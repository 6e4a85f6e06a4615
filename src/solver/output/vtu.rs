//! ParaView output during a run (`sphysics run --vtu`): each PART, DETPART and EPART frame
//! also as `.vtu`, and a `run.pvd` collection of the PART and EPART frames rewritten after
//! each (docs/formats.md §3; the format is [`crate::io::vtu`]'s).

use super::{Frame, Observer, RunView};
use crate::error::Result;
use crate::io::kinds::Kinds;
use crate::io::vtu::{write_pvd, write_vtu};
use crate::solver::checkpoint::{Reader, Writer};
use std::path::PathBuf;

/// The ParaView files of a run.
pub struct VtuFiles {
    dir: PathBuf,
    kinds: Kinds,
    /// (time, file) of the frames in the collection so far.
    entries: Vec<(f64, String)>,
}

impl VtuFiles {
    /// Writes into `dir` (created when missing), the particle kinds `kinds`.
    pub fn new(dir: PathBuf, kinds: Kinds) -> Result<Self> {
        std::fs::create_dir_all(&dir).map_err(|e| crate::Error::io(&dir, e))?;
        Ok(Self {
            dir,
            kinds,
            entries: Vec::new(),
        })
    }

    fn frame(&mut self, time: f32, frame: &Frame, listed: bool) -> Result<()> {
        let file = format!("{}.vtu", frame.name);
        let t = f64::from(time);
        write_vtu(&self.dir.join(&file), frame.particles, &self.kinds, Some(t))?;
        if listed {
            self.entries.push((t, file));
            write_pvd(&self.dir.join("run.pvd"), &self.entries)?;
        }
        Ok(())
    }
}

impl<const D: usize> Observer<D> for VtuFiles {
    fn state_name(&self) -> Option<&'static str> {
        Some("ParaView collection")
    }

    fn save(&self, w: &mut Writer) -> Result<()> {
        w.usize(self.entries.len());
        for (t, f) in &self.entries {
            w.f64(*t);
            w.str(f);
        }
        Ok(())
    }

    fn load(&mut self, r: &mut Reader) -> Result<()> {
        let n = r.usize("frames")?;
        self.entries = (0..n)
            .map(|_| Ok((r.f64("time")?, r.str("file")?)))
            .collect::<Result<_>>()?;
        Ok(())
    }

    fn part(&mut self, run: &RunView<D>, frame: &Frame) -> Result<()> {
        self.frame(run.clock.now(), frame, true)
    }

    fn detail(&mut self, run: &RunView<D>, frame: &Frame) -> Result<()> {
        self.frame(run.clock.now(), frame, false)
    }

    fn finished(&mut self, run: &RunView<D>, frame: Option<&Frame>) -> Result<()> {
        match frame {
            Some(f) => self.frame(run.clock.now(), f, true),
            None => Ok(()),
        }
    }
}
