//! Container walls: SPHysicsgen `boundaries_left/right/bottom` (and `front/back` in 3D).
//!
//! Dynamic boundaries (iBC = 2) are staggered double layers: an inner layer on the wall line
//! and an outer layer half a spacing outside it, offset half a spacing along the wall.
//! Order (checked against the 2D case 1 and 3D case 5 IPART files): 2D left, right, bottom;
//! 3D front (y = 0), back (y = LY), left, right, bottom; each wall inner layer first.

use super::{nint, Builder, Consts};
use crate::case::BoxGeometry;
use crate::io::Dim;

/// The staggered DBC walls of a box.
pub(crate) fn box_dbc(b: &mut Builder, c: &Consts, g: &BoxGeometry, log: &mut Vec<String>) {
    let [dx, dy, dz] = c.d;
    let n = nint(f64::from(g.l[0] as f32) / dx);
    let l = nint(f64::from(g.l[2] as f32) / dz);
    let tb = (g.beta_deg as f32 as f64).to_radians().tan();
    match c.dim {
        Dim::Two => {
            let k0_right = nint(n as f64 * dx * tb / dz);
            if g.periodic[0] == 0 {
                log.push(format!(" Left  wall (x = x1) starts at {:>12}", b.len() + 1));
                for k in 0..=l {
                    b.boundary([0.0, 0.0, k as f64 * dz]);
                }
                for k in 0..=l {
                    b.boundary([-0.5 * dx, 0.0, (k as f64 - 0.5) * dz]);
                }
                log.push(format!(" Right wall (x = x2) starts at {:>12}", b.len() + 1));
                for k in k0_right..=l {
                    b.boundary([n as f64 * dx, 0.0, k as f64 * dz]);
                }
                for k in k0_right..=l {
                    b.boundary([(n as f64 + 0.5) * dx, 0.0, (k as f64 - 0.5) * dz]);
                }
            }
            log.push(format!(" Bottom boundary starts at {:>20}", b.len() + 1));
            let inner_end = if g.periodic[0] == 1 { n } else { n - 1 };
            for i in 1..=inner_end {
                let x = i as f64 * dx;
                b.boundary([x, 0.0, x * tb]);
            }
            for i in 0..n {
                let x = i as f64 * dx;
                b.boundary([(i as f64 + 0.5) * dx, 0.0, x * tb - 0.5 * dz]);
            }
        }
        Dim::Three => {
            let m = nint(f64::from(g.l[1] as f32) / dy);
            let tt = (g.tita_deg as f32 as f64).to_radians().tan();
            let bed = |x: f64, y: f64| x * tb + y * tt;
            if g.periodic[1] == 0 {
                for y_wall in [0.0, m as f64 * dy] {
                    let y_out = if y_wall == 0.0 { -0.5 * dy } else { (m as f64 + 0.5) * dy };
                    for i in 0..=n {
                        for k in 0..=l {
                            b.boundary([i as f64 * dx, y_wall, k as f64 * dz]);
                        }
                    }
                    for i in 0..n {
                        for k in 0..=l {
                            b.boundary([(i as f64 + 0.5) * dx, y_out, (k as f64 - 0.5) * dz]);
                        }
                    }
                }
            }
            if g.periodic[0] == 0 {
                for (wall, x_wall, x_out) in [
                    (0, 0.0, -0.5 * dx),
                    (1, n as f64 * dx, (n as f64 + 0.5) * dx),
                ] {
                    if wall == 0 && g.no_left_wall == 1 {
                        continue;
                    }
                    for j in 0..=m {
                        for k in 0..=l {
                            b.boundary([x_wall, j as f64 * dy, k as f64 * dz]);
                        }
                    }
                    for j in 0..m {
                        for k in 0..=l {
                            b.boundary([x_out, (j as f64 + 0.5) * dy, (k as f64 - 0.5) * dz]);
                        }
                    }
                }
            }
            for i in 0..n {
                for j in 0..=m {
                    let (x, y) = (i as f64 * dx, j as f64 * dy);
                    b.boundary([x, y, bed(x, y)]);
                }
            }
            for i in 0..n {
                for j in 0..m {
                    let (x, y) = (i as f64 * dx, j as f64 * dy);
                    b.boundary([
                        (i as f64 + 0.5) * dx,
                        (j as f64 + 0.5) * dy,
                        bed(x, y) - 0.5 * dz,
                    ]);
                }
            }
        }
    }
}
