//! The rough-bed flume (geometry 4; no SPHysicsgen equivalent): a periodic open channel of
//! ROUGH_CHANNEL_MODEL.md §5.3 in our axes — x streamwise (periodic), y lateral, z vertical.
//!
//! * Bed: two dynamic-boundary layers at z = 0 and z = −dx, for 0 < y < B.
//! * Side walls: two layers each at y ∈ {−dx, 0} and y ∈ {B, B + dx}, from z = −dx to four
//!   layers above the water (the corners belong to the walls).
//! * Fluid: a simple cubic lattice at x = (i + ½) dx, y = j dx (1 ≤ j < B/dx),
//!   z = k dx (1 ≤ k ≤ H/dx), hydrostatic density below the top layer, velocity
//!   U = U_max (z/H)^(1/m), U_max = Ū (m + 1)/m.
//!
//! Particle order: bed, left wall, right wall (each x-major, then y, then z), then fluid
//! (x-major, then y, then z). L, B and H are rounded to whole spacings; the rounded values
//! are logged and written to INDAT.

use super::{nint, Builder, Consts};
use crate::case::FlumeGeometry;

/// The lattice of a flume: counts of spacings along x, y and z.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FlumeLattice {
    /// Fluid columns along x (the periodic length is `nx`·dx).
    pub nx: i64,
    /// Width in spacings (walls at y = 0 and y = `ny`·dx).
    pub ny: i64,
    /// Fluid layers (the top layer is at z = `nz`·dx).
    pub nz: i64,
}

/// Wall layers above the top fluid layer.
const WALL_FREEBOARD: i64 = 4;

impl FlumeLattice {
    /// The lattice of `f`.
    pub fn of(f: &FlumeGeometry) -> Self {
        let n = |l: f64| nint(l / f.dx).max(3);
        Self {
            nx: n(f.l[0]),
            ny: n(f.l[1]),
            nz: n(f.l[2]),
        }
    }

    /// The width between the side walls, `ny`·dx.
    pub fn width(&self, dx: f64) -> f64 {
        self.ny as f64 * dx
    }
}

/// Places the bed and the side walls (density and mass are set by the caller).
pub(crate) fn walls(b: &mut Builder, c: &Consts, f: &FlumeGeometry, log: &mut Vec<String>) {
    let dx = c.d[0];
    let lat = FlumeLattice::of(f);
    let xs = |i: i64| (i as f64 + 0.5) * dx;
    for i in 0..lat.nx {
        for j in 1..lat.ny {
            for k in [-1, 0] {
                b.boundary([xs(i), j as f64 * dx, k as f64 * dx]);
            }
        }
    }
    for jw in [[-1, 0], [lat.ny, lat.ny + 1]] {
        for i in 0..lat.nx {
            for j in jw {
                for k in -1..=lat.nz + WALL_FREEBOARD {
                    b.boundary([xs(i), j as f64 * dx, k as f64 * dx]);
                }
            }
        }
    }
    let (l, w, h) = (lat.nx as f64 * dx, lat.width(dx), lat.nz as f64 * dx);
    log.push(format!(
        " Flume lattice: L = {l:.6} m ({} columns), B = {w:.6} m, top fluid layer z = {h:.6} m \
         (asked {}, {}, {})",
        lat.nx, f.l[0], f.l[1], f.l[2]
    ));
}

/// Places the fluid; returns the level of the top fluid layer (the hydrostatic reference).
pub(crate) fn fluid(b: &mut Builder, c: &Consts, f: &FlumeGeometry) -> f64 {
    let dx = c.d[0];
    let lat = FlumeLattice::of(f);
    let ztop = lat.nz as f64 * dx;
    let umax = f.u_bulk * (f.m + 1.0) / f.m;
    let depth = f.l[2];
    for i in 0..lat.nx {
        let x = (i as f64 + 0.5) * dx;
        for j in 1..lat.ny {
            let y = j as f64 * dx;
            for k in 1..=lat.nz {
                let z = k as f64 * dx;
                let u = umax * (z / depth).min(1.0).powf(1.0 / f.m);
                let (rho, p) = c.hydrostatic(ztop, z);
                b.fluid([x, y, z], [u, 0.0, 0.0], rho, p, c.fluid_mass(rho));
            }
        }
    }
    ztop
}
