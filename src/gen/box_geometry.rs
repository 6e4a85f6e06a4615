//! BOX (geometry 1) placement (`docs/generator.md §2`): the container walls (2D from the wall
//! pieces of [`super::walls`]; 3D as DBC double planes), the interior walls, and the fluid
//! regions of its initial condition.

use super::builder::{run, Pointers};
use super::fill::{self, Exclusions, FilledRegion};
use super::walls::{
    dbc_bottom, dbc_left, dbc_right, interior_wall, repulsive_left, repulsive_right,
};
use super::{nint, tan_r4, unsupported, Builder, Consts};
use crate::case::{BoxGeometry, Case, Initial};
use crate::error::Result;
use crate::io::Dim;

/// The box's walls, then its interior walls (2D only).
pub(super) fn walls(
    bld: &mut Builder,
    c: &Consts,
    case: &Case,
    g: &BoxGeometry,
    log: &mut Vec<String>,
) -> Result<()> {
    box_walls(bld, c, g, log);
    for w in &g.walls {
        if c.dim == Dim::Three {
            return Err(unsupported(case, "interior walls in 3D"));
        }
        interior_wall(bld, c, w.x, w.z);
    }
    Ok(())
}

/// The walls of a box.
fn box_walls(b: &mut Builder, c: &Consts, g: &BoxGeometry, log: &mut Vec<String>) {
    let [dx, _, dz] = c.d;
    let n = nint(f64::from(g.l[0] as f32) / dx);
    let l = nint(f64::from(g.l[2] as f32) / dz);
    let tb = f64::from(tan_r4(g.beta_deg));
    if c.dim == Dim::Three {
        return box_dbc_3d(b, c, g, n, l, tb);
    }
    let k0_right = nint(n as f64 * dx * tb / dz);
    if c.bc == 1 {
        if g.periodic[0] == 0 {
            repulsive_left(b, l, dz, log);
            repulsive_right(b, n as f64 * dx, k0_right, l, dz, log);
        }
        log.push(format!(" Bottom boundary starts at {:>20}", b.len() + 1));
        let pts: Vec<_> = (0..=n)
            .map(|i| [i as f64 * dx, 0.0, i as f64 * dx * tb])
            .collect();
        run(b, &pts, Pointers::Forward);
        return;
    }
    if g.periodic[0] == 0 {
        dbc_left(b, dx, l, dz, log);
        dbc_right(b, n, dx, k0_right, l, dz, log);
    }
    log.push(format!(" Bottom boundary starts at {:>20}", b.len() + 1));
    let inner_end = if g.periodic[0] == 1 { n } else { n - 1 };
    dbc_bottom(b, c, 1, inner_end, 0, n - 1, 0, tb);
}

/// The 3D box walls (DBC): front (y = 0) and back (y = LY) unless periodic in y, left (unless
/// a wavemaker replaces it) and right unless periodic in x, then the bed; each inner layer
/// first.
fn box_dbc_3d(b: &mut Builder, c: &Consts, g: &BoxGeometry, n: i64, l: i64, tb: f64) {
    let [dx, dy, dz] = c.d;
    let m = nint(f64::from(g.l[1] as f32) / dy);
    let tt = f64::from(tan_r4(g.tita_deg));
    let bed = |x: f64, y: f64| x * tb + y * tt;
    // Periodic in y (inferred; no 3D fixture): the inner layers stop one spacing short, as the
    // case-5 bed already does in x, so that the boundary lattice repeats with period M·dy
    // (SPHysics' period is max − min of the boundary y plus vnorm_mass·dy).
    let m_inner = if g.periodic[1] == 1 { m - 1 } else { m };
    if g.periodic[1] == 0 {
        for y_wall in [0.0, m as f64 * dy] {
            let y_out = if y_wall == 0.0 {
                -0.5 * dy
            } else {
                (m as f64 + 0.5) * dy
            };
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
            for j in 0..=m_inner {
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
        for j in 0..=m_inner {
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

/// The box's fluid: each fill region in turn. Returns whether to correct the boundary
/// pressure and the last region filled.
pub(super) fn fluid(
    bld: &mut Builder,
    c: &Consts,
    case: &Case,
    g: &BoxGeometry,
    excl: &Exclusions,
    log: &mut Vec<String>,
) -> Result<(bool, Option<FilledRegion>)> {
    match &g.initial {
        Initial::Fill {
            correct_pressure,
            regions,
        } => {
            let mut last = None;
            for r in regions {
                last = Some(fill::fill_part(bld, c, r, 0.0, excl, log));
            }
            Ok((*correct_pressure == 1, last))
        }
        _ => Err(unsupported(case, "initial conditions 1 (set) and 3 (drop)")),
    }
}
