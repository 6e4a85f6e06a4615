//! The rough-bed flume (geometry 4; no SPHysicsgen equivalent; `docs/generator.md §9`): a
//! periodic open channel of `docs/rough-channel.md §5.3` in our axes — x streamwise
//! (periodic), y lateral, z vertical.
//!
//! * Bed: two dynamic-boundary layers at z = 0 and z = −dx, for 0 < y < B.
//! * Side walls: two layers each at y ∈ {−dx, 0} and y ∈ {B, B + dx}, from z = −dx to four
//!   layers above the water (the corners belong to the walls).
//! * Fluid: a simple cubic lattice at x = (i + ½) dx, y = j dx (1 ≤ j < B/dx),
//!   z = k dx (1 ≤ k ≤ H/dx), hydrostatic density below the top layer, velocity
//!   U = U_max (z/H)^(1/m), U_max = Ū (m + 1)/m, or with m = 0 the one-column model's steady
//!   profile (`initial_speeds`).
//!
//! Particle order: bed, left wall, right wall (each x-major, then y, then z), then fluid
//! (x-major, then y, then z). L, B and H are rounded to whole spacings; the rounded values
//! are logged and written to INDAT.

use super::fill::FilledRegion;
use super::{nint, rough_channel, Builder, Consts};
use crate::case::{Case, FlumeGeometry};
use crate::error::{Error, Location, Result};
use crate::io::indat::RoughChannel;
use crate::rough::column::Column;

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

/// The initial streamwise speed of the fluid layers k = 1..=nz (index k − 1).
///
/// * m > 0: the power law U_max (z/H)^(1/m), U_max = Ū (m + 1)/m, z = k dx.
/// * m = 0, the **developed start**: the steady profile of the flume model reduced to one
///   column at the lattice spacing ([`Column::steady`]: the middle zone's mixing length, the
///   bed's roughness drag, no side walls), scaled so that its layer mean is Ū, or as it is
///   when Ū = 0. The column relaxes from the power law over several seconds at the coarse
///   dx (`examples/flume_column.rs`), so a run started from it spends less of its 3–6 s
///   window developing the profile.
///
/// `rough` is the case's rough-channel block ([`super::rough_channel`]) and `nu` the laminar
/// kinematic viscosity as INDAT holds it; both serve the developed start only. `None` when
/// the column has no steady profile (no layer, or no drive down the slope: the parser refuses
/// m = 0 with S0 ≤ 0).
pub(crate) fn initial_speeds(
    c: &Consts,
    f: &FlumeGeometry,
    rough: Option<&RoughChannel>,
    nu: f64,
) -> Option<Vec<f64>> {
    let dx = c.d[0];
    let lat = FlumeLattice::of(f);
    if f.m != 0.0 {
        let umax = f.u_bulk * (f.m + 1.0) / f.m;
        let depth = f.l[2];
        return Some(
            (1..=lat.nz)
                .map(|k| umax * (k as f64 * dx / depth).min(1.0).powf(1.0 / f.m))
                .collect(),
        );
    }
    let column = Column::of_channel(dx, lat.nz.max(0) as usize, nu, rough?);
    let e = column.steady()?;
    let scale = if f.u_bulk != 0.0 {
        f.u_bulk / e.u_bulk
    } else {
        1.0
    };
    Some(e.u.iter().map(|u| u * scale).collect())
}

/// Places the fluid with layer speeds `speeds` ([`initial_speeds`]); returns the level of the
/// top fluid layer (the hydrostatic reference).
pub(crate) fn fluid(b: &mut Builder, c: &Consts, f: &FlumeGeometry, speeds: &[f64]) -> f64 {
    let dx = c.d[0];
    let lat = FlumeLattice::of(f);
    let ztop = lat.nz as f64 * dx;
    for i in 0..lat.nx {
        let x = (i as f64 + 0.5) * dx;
        for j in 1..lat.ny {
            let y = j as f64 * dx;
            for (k, &u) in (1..=lat.nz).zip(speeds) {
                let z = k as f64 * dx;
                let (rho, p) = c.hydrostatic(ztop, z);
                b.fluid([x, y, z], [u, 0.0, 0.0], rho, p, c.fluid_mass(rho));
            }
        }
    }
    ztop
}

/// The flume's water: the layer speeds of [`initial_speeds`], then [`fluid`]. Returns whether
/// to correct the boundary pressure (always: every wall and bed particle below the water gets
/// the hydrostatic density) and the region that correction uses (everything below the top
/// fluid layer).
pub(crate) fn water(
    b: &mut Builder,
    c: &Consts,
    case: &Case,
    f: &FlumeGeometry,
) -> Result<(bool, Option<FilledRegion>)> {
    let rough = rough_channel(case);
    let nu = f64::from(case.viscos_val as f32);
    let speeds = initial_speeds(c, f, rough.as_ref(), nu).ok_or_else(|| Error::Unsupported {
        location: Location::new(&case.source, 0),
        message: "the developed start (flume velocity m = 0): the one-column \
                  model has no steady profile for this flume"
            .to_string(),
    })?;
    let ztop = fluid(b, c, f, &speeds);
    let big = f64::MAX;
    Ok((
        true,
        Some(FilledRegion {
            min: [-big; 3],
            max: [big, big, ztop],
        }),
    ))
}
