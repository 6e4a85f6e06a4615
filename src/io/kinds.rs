//! Which particles are fixed boundary, moving boundary, floating body or fluid.
//!
//! SPHysics orders particles as fixed boundary particles `1..nbf`, moving boundary particles
//! (paddles, gates, wedges) `nbf+1..nbfm`, floating-body particles `nbfm+1..nb` and fluid
//! `nb+1..np` (1-based). `nbfm` comes from `Floating_Bodies.txt`; without bodies it is `nb`.

use std::path::Path;

use crate::io::floating::FloatingBodies;
use crate::io::indat::Indat;
use crate::Result;

/// A particle's kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Kind {
    /// Fixed boundary particle (SPHysics: `1..nbf`).
    Fixed,
    /// Moving boundary particle: paddle, gate, wedge (SPHysics: `nbf+1..nbfm`).
    Moving,
    /// Floating-body particle (SPHysics: `nbfm+1..nb`).
    Floating,
    /// Fluid particle (SPHysics: `nb+1..np`).
    Fluid,
}

impl Kind {
    /// All kinds, in file order.
    pub const ALL: [Kind; 4] = [Kind::Fixed, Kind::Moving, Kind::Floating, Kind::Fluid];

    /// Lower-case name for tables.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Fixed => "fixed",
            Kind::Moving => "moving",
            Kind::Floating => "floating",
            Kind::Fluid => "fluid",
        }
    }

    /// Integer code (0 fixed, 1 moving, 2 floating, 3 fluid), as written to ParaView files.
    pub fn code(self) -> u8 {
        self as u8
    }
}

/// The index ranges of the four kinds (0-based, half-open).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Kinds {
    /// Fixed boundary particles end here. SPHysics: `nbf`.
    pub nbf: usize,
    /// Moving boundary particles end here. SPHysics: `nbfm`.
    pub nbfm: usize,
    /// Floating-body particles end here. SPHysics: `nb`.
    pub nb: usize,
    /// All particles. SPHysics: `np`.
    pub np: usize,
}

impl Kinds {
    /// From INDAT's counts and, when the folder has one with bodies, `Floating_Bodies.txt`.
    pub fn from_indat(d: &Indat, floating: Option<&FloatingBodies>) -> Self {
        let nb = d.nb.max(0) as usize;
        let np = (d.np.max(0) as usize).max(nb);
        let nbf = (d.nbf.max(0) as usize).min(nb);
        let nbfm = match floating {
            Some(f) if !f.bodies.is_empty() => (f.nbfm.max(0) as usize).clamp(nbf, nb),
            _ => nb,
        };
        Kinds { nbf, nbfm, nb, np }
    }

    /// Reads `INDAT` and, when present, `Floating_Bodies.txt` of a run folder (found by
    /// [`crate::io::input_file`]).
    pub fn read(dir: &Path) -> Result<Self> {
        let d = Indat::read(&crate::io::input_file(dir, "INDAT"))?;
        Self::read_with(dir, &d)
    }

    /// As [`Kinds::read`], with the run's INDAT already read.
    pub fn read_with(dir: &Path, d: &Indat) -> Result<Self> {
        let fb = crate::io::input_file(dir, "Floating_Bodies.txt");
        let f = if fb.exists() {
            Some(FloatingBodies::read(&fb)?)
        } else {
            None
        };
        Ok(Self::from_indat(d, f.as_ref()))
    }

    /// The kind of particle `i` (0-based).
    pub fn of(&self, i: usize) -> Kind {
        if i < self.nbf {
            Kind::Fixed
        } else if i < self.nbfm {
            Kind::Moving
        } else if i < self.nb {
            Kind::Floating
        } else {
            Kind::Fluid
        }
    }

    /// The index range of one kind.
    pub fn range(&self, k: Kind) -> std::ops::Range<usize> {
        match k {
            Kind::Fixed => 0..self.nbf,
            Kind::Moving => self.nbf..self.nbfm,
            Kind::Floating => self.nbfm..self.nb,
            Kind::Fluid => self.nb..self.np,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_partition_the_particles() {
        let k = Kinds {
            nbf: 3,
            nbfm: 5,
            nb: 6,
            np: 10,
        };
        let kinds: Vec<Kind> = (0..10).map(|i| k.of(i)).collect();
        use Kind::*;
        assert_eq!(
            kinds,
            [Fixed, Fixed, Fixed, Moving, Moving, Floating, Fluid, Fluid, Fluid, Fluid]
        );
        let total: usize = Kind::ALL.iter().map(|&x| k.range(x).len()).sum();
        assert_eq!(total, 10);
    }
}
