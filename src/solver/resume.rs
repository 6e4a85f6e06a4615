//! Writing and reading the exact-resume checkpoint of a run (docs/formats.md §5.5; the byte
//! layout is [`crate::solver::checkpoint`]'s): the main loop's clock and counters, the
//! stepper (particles, step internals, integrator history) and each observer's state.

use super::checkpoint::{fnv1a, Reader, Writer, FILE, MAGIC, VERSION};
use super::clock::Clock;
use super::config::RunConfig;
use super::output::Observer;
use super::stepper::Stepper;
use crate::error::{Error, Location, Result};
use std::path::Path;

/// The main loop's counters besides the clock. SPHysics: `ngrab`, `ngrab_det`, `grab_E`,
/// `tdetail`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Counters {
    /// PART frames written. SPHysics: `ngrab`.
    pub ngrab: i64,
    /// DETPART frames written. SPHysics: `ngrab_det`.
    pub ngrab_det: i64,
    /// Time since the last ENERGY row. SPHysics: `grab_E`.
    pub grab_e: f32,
    /// Time since the last DETPART frame. SPHysics: `tdetail`.
    pub tdetail: f32,
    /// Steps taken since the run (not the resume) started.
    pub steps: u64,
}

/// The fingerprint of a case: INDAT (its end time left out, so a run can be resumed to a
/// later tmax) and the quirk fixes.
pub fn fingerprint(cfg: &RunConfig) -> u64 {
    let mut d = cfg.indat.clone();
    d.tmax = 0.0;
    let text = format!("{}{:?}", d.to_text(), cfg.fixes);
    fnv1a(text.as_bytes())
}

/// Writes the checkpoint of the run into `dir` (whole, under a temporary name first).
pub fn write<const D: usize>(
    dir: &Path,
    stepper: &Stepper<D>,
    clock: &Clock,
    c: &Counters,
    observers: &[Box<dyn Observer<D> + '_>],
) -> Result<()> {
    let mut w = Writer::default();
    w.bytes.extend_from_slice(MAGIC);
    w.u32(VERSION);
    w.u32(D as u32);
    w.usize(stepper.core.s.len());
    w.u64(fingerprint(&stepper.core.cfg));
    clock.save(&mut w);
    w.i64(c.ngrab);
    w.i64(c.ngrab_det);
    w.f32(c.grab_e);
    w.f32(c.tdetail);
    w.u64(c.steps);
    stepper.save(&mut w);
    let named: Vec<_> = observers
        .iter()
        .filter_map(|o| o.state_name().map(|n| (n, o)))
        .collect();
    w.usize(named.len());
    for (name, o) in named {
        let mut inner = Writer::default();
        o.save(&mut inner)?;
        w.str(name);
        w.u8s(&inner.bytes);
    }
    crate::io::write_whole(&dir.join(FILE), &w.bytes)
}

/// Reads the checkpoint in `dir` over a stepper and observers set up for the same case;
/// returns the clock and counters to continue the main loop from.
pub fn load<const D: usize>(
    dir: &Path,
    stepper: &mut Stepper<D>,
    observers: &mut [Box<dyn Observer<D> + '_>],
) -> Result<(Clock, Counters)> {
    let path = dir.join(FILE);
    let bytes = std::fs::read(&path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => Error::Unsupported {
            location: Location::new(&path, 0),
            message: "no checkpoint to resume from (a run writes one at every PART output)".into(),
        },
        _ => Error::io(&path, e),
    })?;
    let mut r = Reader::new(&path, &bytes);
    let head: Vec<u8> = (0..MAGIC.len())
        .map(|_| r.u8("magic"))
        .collect::<Result<_>>()?;
    if head != MAGIC {
        return Err(r.error(
            "magic",
            "SPHCKPT1 (an sphysics-rs checkpoint)",
            String::from_utf8_lossy(&head).into_owned(),
        ));
    }
    let version = r.u32("version")?;
    if version != VERSION {
        return Err(r.error("version", &VERSION.to_string(), version.to_string()));
    }
    let dim = r.u32("dimension")?;
    if dim as usize != D {
        return Err(r.error("dimension", &D.to_string(), dim.to_string()));
    }
    let np = r.usize("particles")?;
    if np != stepper.core.s.len() {
        return Err(r.error(
            "particles",
            &stepper.core.s.len().to_string(),
            np.to_string(),
        ));
    }
    let fp = r.u64("fingerprint")?;
    if fp != fingerprint(&stepper.core.cfg) {
        return Err(Error::Inconsistent {
            location: Location::new(&path, 0),
            message: "the case changed since the checkpoint was written (INDAT other than tmax, \
                      or the --fix switches): a resume would not continue the same run"
                .into(),
        });
    }
    let clock = Clock::load(&mut r)?;
    let c = Counters {
        ngrab: r.i64("ngrab")?,
        ngrab_det: r.i64("ngrab_det")?,
        grab_e: r.f32("grab_E")?,
        tdetail: r.f32("tdetail")?,
        steps: r.u64("steps")?,
    };
    stepper.load(&mut r)?;
    let count = r.usize("observers")?;
    let mut saved = Vec::with_capacity(count);
    for _ in 0..count {
        let name = r.str("observer")?;
        saved.push((name, r.u8s("observer state", None)?));
    }
    if !r.at_end() {
        return Err(r.error("end", "the end of the checkpoint", "more bytes".into()));
    }
    for o in observers.iter_mut() {
        let Some(name) = o.state_name() else {
            continue;
        };
        if let Some((_, b)) = saved.iter().find(|(n, _)| n == name) {
            o.load(&mut Reader::new(&path, b))?;
        }
    }
    Ok((clock, c))
}
