//! The container and what happens to a particle that leaves it (docs/solver/boundaries.md §4
//! and §5): the container limits from the boundary particles, the periodic images, the wrap
//! of periodic particles and the parking of lost ones. SPHysics: `check_limits`.

use super::config::RunConfig;
use super::neighbours::Periodic;
use super::State;
use crate::error::{Error, Location, Result};
use crate::io::options::Lattice;
use nalgebra::SVector;
use std::path::Path;

/// SPHysics stops a run when this many particles leave the domain in one call.
pub const MAX_LOST_AT_ONCE: usize = 100;

/// The container of a run. SPHysics: `xmin_container`, `xmax_container`, `zmin_container`,
/// `xtrash`.
#[derive(Debug, Clone)]
pub struct Domain<const D: usize> {
    /// Lower container limits per axis (only the vertical one and the periodic ones are
    /// checked from below).
    pub min: [f64; D],
    /// Upper container limits per axis (the vertical one is never checked: the grid grows).
    pub max: [f64; D],
    /// The periodic images.
    pub periodic: Periodic<D>,
    /// Where parked particles are put (x). SPHysics: `xtrash` = 2 (x_max + 0.1 h).
    pub xtrash: f64,
    /// Particles parked so far.
    pub lost: usize,
    /// Of them, those that left through the floor (below the lowest boundary particle).
    pub lost_floor: usize,
    /// The last one parked: its index, where it left and whether through the floor (for the
    /// health check's message; not kept in a checkpoint).
    pub last_lost: Option<(usize, SVector<f64, D>, bool)>,
}

impl<const D: usize> Domain<D> {
    /// The container of the particles `s` (limits from the boundary particles, the x/y
    /// periods extended by the lattice's `vnorm_mass` spacing, docs/solver/boundaries.md §4).
    pub fn of(cfg: &RunConfig, s: &State<D>) -> Self {
        let mut min = [f64::INFINITY; D];
        let mut max = [f64::NEG_INFINITY; D];
        for a in 0..s.nb {
            for k in 0..D {
                min[k] = min[k].min(s.x[a][k]);
                max[k] = max[k].max(s.x[a][k]);
            }
        }
        let vnorm = if cfg.lattice == Lattice::Bcc {
            0.5
        } else {
            1.0
        };
        let mut periodic = Periodic::<D>::none();
        for k in 0..D - 1 {
            let axis = if D == 3 { k } else { 0 };
            if cfg.periodic[axis] {
                max[k] += vnorm * cfg.spacing[axis];
                periodic.length[k] = max[k] - min[k];
                periodic.min[k] = min[k];
            }
        }
        let mut xmax_all = f64::NEG_INFINITY;
        for x in &s.x {
            xmax_all = xmax_all.max(x[0]);
        }
        Self {
            min,
            max,
            periodic,
            xtrash: 2.0 * (xmax_all + 0.1 * cfg.h),
            lost: 0,
            lost_floor: 0,
            last_lost: None,
        }
    }

    /// Moves a position outside the container on a periodic axis in by one period.
    pub fn wrap(&self, x: &mut SVector<f64, D>) {
        for k in 0..D - 1 {
            let l = self.periodic.length[k];
            if l > 0.0 {
                if x[k] > self.max[k] {
                    x[k] -= l;
                } else if x[k] < self.min[k] {
                    x[k] += l;
                }
            }
        }
    }

    /// Parks the active fluid particles that left the container (at (xtrash, 0), at rest)
    /// and wraps the periodic ones; the parked indices are appended to `parked` (their
    /// integrator history is cleared by the integrator). Errors, as SPHysics stops, when
    /// [`MAX_LOST_AT_ONCE`] or more leave in one call.
    pub fn check(&mut self, s: &mut State<D>, parked: &mut Vec<usize>, file: &Path) -> Result<()> {
        let mut ncases = 0;
        let mut first: Option<(usize, SVector<f64, D>, bool)> = None;
        for a in s.nb..s.len() {
            if s.iflag[a] != 1 {
                continue;
            }
            let x = s.x[a];
            let vert = D - 1;
            let mut out = x[vert] < self.min[vert];
            let mut wrap = false;
            for k in 0..vert {
                if x[k] > self.max[k] || x[k] < self.min[k] {
                    if self.periodic.length[k] > 0.0 && !out {
                        wrap = true;
                    } else {
                        out = true;
                    }
                }
            }
            if out {
                ncases += 1;
                self.lost += 1;
                let floor = x[vert] < self.min[vert];
                if floor {
                    self.lost_floor += 1;
                }
                first.get_or_insert((a, x, floor));
                self.last_lost = Some((a, x, floor));
                s.iflag[a] = 0;
                let mut p = SVector::<f64, D>::zeros();
                p[0] = self.xtrash;
                s.x[a] = p;
                s.v[a] = SVector::zeros();
                parked.push(a);
            } else if wrap {
                self.wrap(&mut s.x[a]);
            }
        }
        // Moving boundary particles (gates, paddles, wedges) wrap too in periodic runs.
        for a in s.nbf..s.nb {
            self.wrap(&mut s.x[a]);
        }
        if let (true, Some((a, x, floor))) = (ncases >= MAX_LOST_AT_ONCE, first) {
            let at: Vec<String> = x.iter().map(|c| format!("{c:.6}")).collect();
            return Err(Error::Unstable {
                location: Location::new(file, 0),
                message: format!(
                    "{ncases} particles left the domain in one check (SPHysics stops at {}); the \
                     first, particle {} (fluid), left through the {} at ({}): the flow has blown \
                     up or the container is too small",
                    MAX_LOST_AT_ONCE,
                    a + 1,
                    if floor { "floor" } else { "side" },
                    at.join(", ")
                ),
            });
        }
        Ok(())
    }
}
