//! Container walls: SPHysicsgen `boundaries_left/right/bottom` (and `front/back` in 3D).
//!
//! Dynamic boundaries (iBC = 2) are staggered double layers: an inner layer on the wall line
//! and an outer layer half a spacing outside it, offset half a spacing along the wall.
//! Repulsive boundaries (iBC = 1) are single layers whose particles point to their wall
//! neighbours (NORMALS.init); wall ends point to themselves.
//! Order (checked against the 2D cases 1, 3, 6, 7 and the 3D case 5 IPART files): 2D left,
//! right, bottom (beach: flat part, then slope); 3D front (y = 0), back (y = LY), left, right,
//! bottom; each DBC wall inner layer first.

use super::{nint, tan_r4, Builder, Consts};
use crate::case::{BeachGeometry, BoxGeometry};
use crate::io::Dim;

/// How a run of repulsive wall particles points to its neighbours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Pointers {
    /// i−1 = previous index, i+1 = next index (right walls, bottoms, slopes).
    Forward,
    /// i−1 = next index, i+1 = previous index (left walls, paddles: normal +x).
    Reverse,
}

/// Adds a run of repulsive-wall particles with neighbour pointers.
pub(crate) fn run(b: &mut Builder, points: &[[f64; 3]], dir: Pointers) {
    let first = b.len() as i64 + 1;
    let last = first + points.len() as i64 - 1;
    for (k, &p) in points.iter().enumerate() {
        let idx = first + k as i64;
        let (lo, hi) = ((idx - 1).max(first), (idx + 1).min(last));
        let ptr = match dir {
            Pointers::Forward => [lo, hi],
            Pointers::Reverse => [hi, lo],
        };
        b.boundary_with(p, ptr);
    }
}

/// The walls of a box.
pub(crate) fn box_walls(b: &mut Builder, c: &Consts, g: &BoxGeometry, log: &mut Vec<String>) {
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

/// Repulsive left wall `(0, k dz)`, k = 0..=l, normal +x.
fn repulsive_left(b: &mut Builder, l: i64, dz: f64, log: &mut Vec<String>) {
    log.push(format!(
        " Left  wall (x = x1) starts at {:>12}",
        b.len() + 1
    ));
    let pts: Vec<_> = (0..=l).map(|k| [0.0, 0.0, k as f64 * dz]).collect();
    run(b, &pts, Pointers::Reverse);
}

/// Repulsive right wall `(x, k dz)`, k = k0..=l, normal −x.
fn repulsive_right(b: &mut Builder, x: f64, k0: i64, l: i64, dz: f64, log: &mut Vec<String>) {
    log.push(format!(
        " Right wall (x = x2) starts at {:>12}",
        b.len() + 1
    ));
    let pts: Vec<_> = (k0..=l).map(|k| [x, 0.0, k as f64 * dz]).collect();
    run(b, &pts, Pointers::Forward);
}

/// DBC left wall: inner layer at x = 0, outer at −½dx.
fn dbc_left(b: &mut Builder, dx: f64, l: i64, dz: f64, log: &mut Vec<String>) {
    log.push(format!(
        " Left  wall (x = x1) starts at {:>12}",
        b.len() + 1
    ));
    dbc_vertical(b, 0.0, -0.5 * dx, 0, l, dz);
}

/// DBC right wall: inner layer at x = n·dx, outer at (n + ½)·dx, from row k0.
fn dbc_right(b: &mut Builder, n: i64, dx: f64, k0: i64, l: i64, dz: f64, log: &mut Vec<String>) {
    log.push(format!(
        " Right wall (x = x2) starts at {:>12}",
        b.len() + 1
    ));
    dbc_vertical(b, n as f64 * dx, (n as f64 + 0.5) * dx, k0, l, dz);
}

fn dbc_vertical(b: &mut Builder, x_in: f64, x_out: f64, k0: i64, l: i64, dz: f64) {
    for k in k0..=l {
        b.boundary([x_in, 0.0, k as f64 * dz]);
    }
    for k in k0..=l {
        b.boundary([x_out, 0.0, (k as f64 - 0.5) * dz]);
    }
}

/// DBC bed: inner `(i dx, z(i))` for i in `i0..=i1`, outer `((i+½)dx, z(i) − ½dz)` for i in
/// `o0..=o1`, with z(i) = max(0, i − n0)·dx·tanβ.
#[allow(clippy::too_many_arguments)]
fn dbc_bottom(b: &mut Builder, c: &Consts, i0: i64, i1: i64, o0: i64, o1: i64, n0: i64, tb: f64) {
    let [dx, _, dz] = c.d;
    let z = |i: i64| (i - n0).max(0) as f64 * dx * tb;
    for i in i0..=i1 {
        b.boundary([i as f64 * dx, 0.0, z(i)]);
    }
    for i in o0..=o1 {
        b.boundary([(i as f64 + 0.5) * dx, 0.0, z(i) - 0.5 * dz]);
    }
}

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

/// The walls of a beach (2D): left wall only without a wavemaker, right wall from the slope
/// top, flat bed, slope starting one spacing after the flat part at height 0 (repulsive) or
/// at the flat part's end (DBC).
pub(crate) fn beach_walls(
    b: &mut Builder,
    c: &Consts,
    g: &BeachGeometry,
    log: &mut Vec<String>,
) -> BeachBed {
    let [dx, _, dz] = c.d;
    let n = nint(f64::from(g.l[0] as f32) / dx);
    let l = nint(f64::from(g.l[2] as f32) / dz);
    let tb = f64::from(tan_r4(g.slope_deg));
    let vlx1 = f64::from(g.flat_length as f32);
    if c.bc == 1 {
        let n1 = (vlx1 / dx) as i64;
        let n_start = n1 + 1;
        let z_top = (n - n_start) as f64 * dx * tb;
        let k0 = nint(z_top / dz);
        if g.wavemaker_added == 0 {
            repulsive_left(b, l, dz, log);
        }
        repulsive_right(b, n as f64 * dx, k0, l, dz, log);
        log.push(format!(" Bottom boundary starts at {:>20}", b.len() + 1));
        let pts: Vec<_> = (0..=n1).map(|i| [i as f64 * dx, 0.0, 0.0]).collect();
        run(b, &pts, Pointers::Forward);
        log.push(format!(
            " Inclined Plane boundary starts at {:>12}",
            b.len() + 1
        ));
        let pts: Vec<_> = (n_start..=n)
            .map(|i| [i as f64 * dx, 0.0, (i - n_start) as f64 * dx * tb])
            .collect();
        run(b, &pts, Pointers::Forward);
        BeachBed {
            x_start: n_start as f64 * dx,
            tan_beta: tb,
        }
    } else {
        let n1 = nint(vlx1 / dx);
        let z_top = (n - n1) as f64 * dx * tb;
        let k0 = nint(z_top / dz);
        if g.wavemaker_added == 0 {
            dbc_left(b, dx, l, dz, log);
        }
        dbc_right(b, n, dx, k0, l, dz, log);
        log.push(format!(" Bottom boundary starts at {:>20}", b.len() + 1));
        dbc_bottom(b, c, 1, n1 - 1, 0, n1 - 1, 0, 0.0);
        log.push(format!(
            " Inclined Plane boundary starts at {:>12}",
            b.len() + 1
        ));
        dbc_bottom(b, c, n1 + 1, n - 1, n1, n - 1, n1, tb);
        BeachBed {
            x_start: n1 as f64 * dx,
            tan_beta: tb,
        }
    }
}

/// Where the beach slope starts and how steep it is.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BeachBed {
    /// x where the slope starts (bed height 0 there).
    pub x_start: f64,
    /// tan β as SPHysicsgen holds it (REAL(4)).
    pub tan_beta: f64,
}
