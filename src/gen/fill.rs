//! Fluid placement: SPHysicsgen `fill_part` (`docs/generator.md §4`) on SC or BCC lattices.
//!
//! Region limits are snapped to the particle grid (x max and z max to the nearest grid line,
//! z max clipped at h_SWL); the fill starts at the bed whatever ZMin says (a documented quirk
//! of the original); each SC point is followed by its BCC companion half a spacing up and
//! along. In 3D the SC levels start half a spacing above the bed (as in the real case-5
//! IPART), and the y direction is treated like x.

use super::objects::PaddleShape;
use super::{nint, tan_r4, Builder, Consts};
use crate::case::Region;
use crate::io::Dim;

/// The fill region actually used (limits snapped as `fill_part` does), for the boundary
/// pressure correction.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FilledRegion {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

/// Places where `fill_part` puts no fluid.
#[derive(Debug, Clone, Default)]
pub(crate) struct Exclusions {
    /// Nothing behind a paddle: x ≤ X_extra(z) + ½dx.
    pub paddles: Vec<PaddleShape>,
    /// Floating-body boxes (x0, y0, z0, x1, y1, z1; y ignored in 2D), enlarged by 0.99
    /// spacing.
    pub bodies: Vec<[f64; 6]>,
    /// Nothing under a trapezoid: clearance 0.75dz over the face toward the paddle and the
    /// top (the case 7 IPART pins 0.75 there), 1.25dz over the far face (`docs/generator.md
    /// §4`; no fixture reaches it).
    pub trapezoids: Vec<super::objects::Trapezoid>,
    /// Nothing inside the sliding wedge: x in [xs − ¼dx, x_end + ¼dx], z ≤ top + ½dz.
    pub wedge: Option<super::objects::Wedge>,
}

impl Exclusions {
    fn excludes(&self, c: &Consts, x: f64, y: f64, z: f64) -> bool {
        let [dx, dy, dz] = c.d;
        let three = c.dim == Dim::Three;
        self.paddles.iter().any(|p| x <= p.x_at(z) + 0.5 * dx)
            || self.bodies.iter().any(|r| {
                x >= r[0] - 0.99 * dx
                    && x <= r[3] + 0.99 * dx
                    && z >= r[2] - 0.99 * dz
                    && z <= r[5] + 0.99 * dz
                    && (!three || (y >= r[1] - 0.99 * dy && y <= r[4] + 0.99 * dy))
            })
            || self.wedge.is_some_and(|w| {
                x >= w.xs.min(w.x_face) - 0.25 * dx
                    && x <= w.x_end + 0.25 * dx
                    && z <= w.z_top + 0.5 * dz
            })
            || self.trapezoids.iter().any(|t| match t.surface(x) {
                Some((zs, far_face)) => z <= zs + if far_face { 1.25 * dz } else { 0.75 * dz },
                None => false,
            })
    }
}

/// Fills one region; `beta_deg` is the bed slope under it (0 in a box).
pub(crate) fn fill_part(
    b: &mut Builder,
    c: &Consts,
    r: &Region,
    beta_deg: f64,
    excl: &Exclusions,
    log: &mut Vec<String>,
) -> FilledRegion {
    let [dx, dy, dz] = c.d;
    let three = c.dim == Dim::Three;
    let tb = f64::from(tan_r4(beta_deg));
    // SPHysicsgen keeps XMax, ZMin and ZMax as given in REAL(4) (its "XXmax_initial" echo).
    let xmax_in = f64::from(r.max[0] as f32);
    let zmax_in = f64::from(r.max[2] as f32);
    let n_ini = nint(r.min[0] / dx);
    let n_end = nint(r.max[0] / dx);
    let xmax = n_end as f64 * dx;
    let xmin = r.min[0];
    let (m_ini, m_end, ymin, ymax) = if three {
        let (a, e) = (nint(r.min[1] / dy), nint(r.max[1] / dy));
        (a, e, r.min[1], e as f64 * dy)
    } else {
        (0, 0, 0.0, 0.0)
    };
    let mut zmax = nint(r.max[2] / dz) as f64 * dz;
    let h_swl = f64::from(c.h_swl);
    if zmax > h_swl {
        zmax = h_swl;
    }
    // The recalculated ZMin (used by the boundary-pressure correction): on the grid for DBC,
    // half a spacing lower for repulsive walls (L_ini − 1 + ½).
    let zmin = if c.bc == 1 {
        (nint(r.min[2] / dz) as f64 - 0.5) * dz
    } else {
        nint(r.min[2] / dz) as f64 * dz
    };
    let z0 = if three { 0.5 * dz } else { 0.0 };
    let before = b.len();
    for i in n_ini..=n_end {
        let x1 = xmin + (i - n_ini) as f64 * dx;
        let hk = (i - n_ini) as f64 * dx * tb;
        let zinf = 0.0f64.min(hk);
        let l_ini = (zinf / dz) as i64;
        let mut l_end = (zmax / dz) as i64;
        if (l_end as f64) * dz < zmax_in {
            l_end += 1;
        }
        for j in m_ini..=m_end {
            let y1 = if three {
                ymin + (j - m_ini) as f64 * dy
            } else {
                0.0
            };
            for k in l_ini..=l_end {
                let z1 = zinf + z0 + (k - l_ini) as f64 * dz;
                if excl.excludes(c, x1, y1, z1) {
                    continue;
                }
                // The SC point's tests (`docs/generator.md §4`): above the bed by a quarter
                // spacing, under ZMax, inside the region's x (and y) limits.
                let sc_ok = |x: f64, y: f64, z: f64| {
                    let hk2 = (x - n_ini as f64 * dx) * tb;
                    let y_ok = !three || (y > 0.999 * r.min[1] && y < 0.999 * r.max[1] + 0.5 * dy);
                    z > 1.001 * hk2 + 0.25 * dz
                        && z < 1.001 * zmax
                        && x > 0.999 * r.min[0]
                        && x < 0.999 * xmax_in + 0.5 * dx
                        && y_ok
                };
                if sc_ok(x1, y1, z1) {
                    add(b, c, [x1, y1, z1], zmax);
                }
                if c.lattice == 2 {
                    let (x2, y2, z2) = (x1 + 0.5 * dx, y1 + 0.5 * dy, z1 + 0.5 * dz);
                    // DBC: only the upper limits (so BCC points can land in a sloping bed, as
                    // in the original); repulsive: the SC tests.
                    let ok = if c.bc == 2 {
                        x2 <= 1.001 * xmax && z2 <= 1.001 * zmax && (!three || y2 <= 1.001 * ymax)
                    } else {
                        sc_ok(x2, y2, z2)
                    };
                    if ok {
                        add(b, c, [x2, if three { y2 } else { 0.0 }, z2], zmax);
                    }
                }
            }
        }
    }
    log.push(format!(" Last Particle {:>11}", b.len()));
    let _ = before;
    FilledRegion {
        min: [xmin, ymin, zmin],
        max: [xmax, ymax, zmax],
    }
}

fn add(b: &mut Builder, c: &Consts, x: [f64; 3], zmax: f64) {
    let (rho, p) = c.hydrostatic(zmax, x[2]);
    let m = c.fluid_mass(rho);
    b.fluid(x, [0.0; 3], rho, p, m);
}
