//! Objects inside the container: SPHysicsgen `obstacle` (and later `wall`, `trapezoid`,
//! `gate`, `wavemaker`, bodies).
//!
//! Rectangular obstacle "with walls" (kind 2), as the real 3D case-5 IPART shows it: a single
//! shell at the refined spacing d/ndens, swept in x; the first and last x planes are full
//! faces, the planes between hold the two y faces (bed to top) and the top row between them;
//! no bottom face (the container floor is under it). In 2D the same shell is one y slice:
//! the two x faces and the top. A solid obstacle (kind 1) fills the refined lattice.
//! A slope other than 90° leans the x faces: x shifts by z/tan(slope) (inferred).

use super::{nint, Builder, Consts};
use crate::io::Dim;

/// One rectangular obstacle.
pub(crate) fn rect_obstacle(
    b: &mut Builder,
    c: &Consts,
    kind: i32,
    ndens: i32,
    min: [f64; 3],
    max: [f64; 3],
    slope_deg: f64,
) {
    let nd = f64::from(ndens.max(1));
    let d = [c.d[0] / nd, c.d[1] / nd, c.d[2] / nd];
    let three = c.dim == Dim::Three;
    let nx = nint((max[0] - min[0]) / d[0]);
    let ny = if three { nint((max[1] - min[1]) / d[1]) } else { 0 };
    let nz = nint((max[2] - min[2]) / d[2]);
    let lean = if (slope_deg - 90.0).abs() < 1e-9 {
        0.0
    } else {
        1.0 / (slope_deg as f32 as f64).to_radians().tan()
    };
    let at = |i: i64, j: i64, k: i64| {
        let z = min[2] + k as f64 * d[2];
        let x = min[0] + i as f64 * d[0];
        let x = if i == 0 {
            x + (z - min[2]) * lean
        } else if i == nx {
            x - (z - min[2]) * lean
        } else {
            x
        };
        [x, if three { min[1] + j as f64 * d[1] } else { 0.0 }, z]
    };
    for i in 0..=nx {
        let end = i == 0 || i == nx;
        if kind == 1 || end {
            for j in 0..=ny {
                for k in 0..=nz {
                    b.boundary(at(i, j, k));
                }
            }
        } else if three {
            for k in 0..=nz {
                b.boundary(at(i, 0, k));
            }
            for j in 1..ny {
                b.boundary(at(i, j, nz));
            }
            for k in 0..=nz {
                b.boundary(at(i, ny, k));
            }
        } else {
            b.boundary(at(i, 0, nz));
        }
    }
}
