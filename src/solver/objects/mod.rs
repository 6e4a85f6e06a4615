//! Prescribed moving objects (docs/solver/moving-objects.md): the gate, the wavemaker paddles
//! and the sliding wedge, each a range of boundary particles with a motion, moved once per
//! step at its end with the step-start time (SPHysics' `movingObjects(1)`) through the
//! [`crate::solver::hooks::Hook`] of its type. Which objects a case has is read once, with the
//! run's configuration, from the files SPHysicsgen writes beside INDAT (`gate`, `wavemaker`,
//! `Tsunami_Landslide.txt`, `Floating_Bodies.txt`) and the motion files they name.
//! SPHysics: `movingObjects_2D`, `iopt_movingObject`.

pub mod gate;
pub mod paddle;
pub mod wedge;

pub use gate::Gate;
pub use paddle::Paddle;
pub use wedge::Wedge;

use crate::error::{Error, Location, Result};
use crate::io::floating::FloatingBodies;
use crate::io::gate::Gate as GateFile;
use crate::io::tsunami::TsunamiLandslide;
use crate::io::wavemaker::Wavemaker;
use std::ops::Range;
use std::path::Path;

/// The prescribed moving objects of a case (empty when nbf = nb).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Objects {
    /// The gate (the first block of `gate`). SPHysics: `iopt_gate`.
    pub gate: Option<gate::GateSpec>,
    /// The paddle (the first paddle of `wavemaker`). SPHysics: `iopt_wavemaker`.
    pub paddle: Option<paddle::PaddleSpec>,
    /// The sliding wedge. SPHysics: `iopt_RaichlenWedge`.
    pub wedge: Option<wedge::WedgeSpec>,
}

/// A 1-based SPHysics particle range `ini..=end` as 0-based indices, checked against the
/// moving boundary particles nbf+1..nb.
fn moving_range(
    file: &Path,
    what: &str,
    ini: i32,
    end: i32,
    nb: usize,
    nbf: usize,
) -> Result<Range<usize>> {
    if ini < 1 || end < ini || end as usize > nb || (ini as usize) <= nbf {
        return Err(Error::parse(
            Location::new(file, 2),
            format!("{what} particle range"),
            format!("moving boundary particles within {}..={nb}", nbf + 1),
            format!("{ini}..={end}"),
        ));
    }
    Ok(ini as usize - 1..end as usize)
}

impl Objects {
    /// The objects of the case in `dir` whose boundary particles nbf+1..nb move (`dim` = 2 or
    /// 3). Every moving boundary particle must belong to an object the solver moves: floating
    /// bodies are refused (not simulated yet).
    pub fn read(dir: &Path, nb: usize, nbf: usize, dim: usize) -> Result<Self> {
        let mut out = Self::default();
        if nbf >= nb {
            return Ok(out);
        }
        let fb = dir.join("Floating_Bodies.txt");
        if fb.exists() {
            let f = FloatingBodies::read(&fb)?;
            if f.iopt_floating_bodies == 1 && (f.nbfm as usize) < nb {
                return Err(Error::Unsupported {
                    location: Location::new(&fb, 1),
                    message: format!(
                        "floating bodies (boundary particles {} to {nb}) are not simulated \
                         yet; gates, paddles and the sliding wedge are",
                        f.nbfm + 1
                    ),
                });
            }
        }
        let gfile = dir.join("gate");
        if gfile.exists() {
            let g = GateFile::read(&gfile)?;
            if let Some(b) = g.blocks.first().filter(|_| g.iopt_gate == 1) {
                out.gate = Some(gate::GateSpec::of(b, &gfile, nb, nbf, dim)?);
            }
        }
        let wfile = dir.join("wavemaker");
        if wfile.exists() {
            let w = Wavemaker::read(&wfile)?;
            if let Some(p) = w.paddles.first().filter(|_| w.iopt_wavemaker == 1) {
                out.paddle = Some(paddle::PaddleSpec::of(p, &wfile, dir, nb, nbf)?);
            }
        }
        let tfile = dir.join("Tsunami_Landslide.txt");
        if tfile.exists() {
            let t = TsunamiLandslide::read(&tfile)?;
            if let (1, Some(slope)) = (t.iopt_raichlen_wedge, t.bslope) {
                out.wedge = Some(wedge::WedgeSpec::read(dir, f64::from(slope), nb, nbf)?);
            }
        }
        let covered = |a: usize| {
            out.wedge.is_some()
                || out.gate.as_ref().is_some_and(|g| g.range.contains(&a))
                || out.paddle.as_ref().is_some_and(|p| p.range.contains(&a))
        };
        if let Some(a) = (nbf..nb).find(|&a| !covered(a)) {
            return Err(Error::Inconsistent {
                location: Location::new(dir.join("INDAT"), 28),
                message: format!(
                    "boundary particle {} is a moving one (nbf = {nbf} < nb = {nb}) but no \
                     gate, paddle or wedge file moves it",
                    a + 1
                ),
            });
        }
        Ok(out)
    }

    /// Whether the case has any prescribed moving object. SPHysics: `iopt_movingObject`.
    pub fn any(&self) -> bool {
        self.gate.is_some() || self.paddle.is_some() || self.wedge.is_some()
    }
}
