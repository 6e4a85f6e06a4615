//! Container walls: the pieces of SPHysicsgen `boundaries_left/right/bottom` that the box
//! ([`super::box_geometry`]) and the beach ([`super::beach`]) build their 2D walls from, and
//! the box's interior walls.
//!
//! Dynamic boundaries (iBC = 2) are staggered double layers: an inner layer on the wall line
//! and an outer layer half a spacing outside it, offset half a spacing along the wall.
//! Repulsive boundaries (iBC = 1) are single layers whose particles point to their wall
//! neighbours (NORMALS.init); wall ends point to themselves.
//! The box and the beach place their walls in this order (checked against the 2D cases 1, 3,
//! 6, 7 and the 3D case 5 IPART files): 2D left, right, bottom (beach: flat part, then
//! slope); 3D front (y = 0), back (y = LY), left, right, bottom; each DBC wall inner layer
//! first.

use super::builder::{run, Pointers};
use super::{nint, Builder, Consts};

/// Repulsive left wall `(0, k dz)`, k = 0..=l, normal +x.
pub(super) fn repulsive_left(b: &mut Builder, l: i64, dz: f64, log: &mut Vec<String>) {
    log.push(format!(
        " Left  wall (x = x1) starts at {:>12}",
        b.len() + 1
    ));
    let pts: Vec<_> = (0..=l).map(|k| [0.0, 0.0, k as f64 * dz]).collect();
    run(b, &pts, Pointers::Reverse);
}

/// Repulsive right wall `(x, k dz)`, k = k0..=l, normal −x.
pub(super) fn repulsive_right(
    b: &mut Builder,
    x: f64,
    k0: i64,
    l: i64,
    dz: f64,
    log: &mut Vec<String>,
) {
    log.push(format!(
        " Right wall (x = x2) starts at {:>12}",
        b.len() + 1
    ));
    let pts: Vec<_> = (k0..=l).map(|k| [x, 0.0, k as f64 * dz]).collect();
    run(b, &pts, Pointers::Forward);
}

/// DBC left wall: inner layer at x = 0, outer at −½dx.
pub(super) fn dbc_left(b: &mut Builder, dx: f64, l: i64, dz: f64, log: &mut Vec<String>) {
    log.push(format!(
        " Left  wall (x = x1) starts at {:>12}",
        b.len() + 1
    ));
    dbc_vertical(b, 0.0, -0.5 * dx, 0, l, dz);
}

/// DBC right wall: inner layer at x = n·dx, outer at (n + ½)·dx, from row k0.
pub(super) fn dbc_right(
    b: &mut Builder,
    n: i64,
    dx: f64,
    k0: i64,
    l: i64,
    dz: f64,
    log: &mut Vec<String>,
) {
    log.push(format!(
        " Right wall (x = x2) starts at {:>12}",
        b.len() + 1
    ));
    dbc_vertical(b, n as f64 * dx, (n as f64 + 0.5) * dx, k0, l, dz);
}

/// A DBC vertical wall: the inner layer at `x_in`, rows k0..=l, then the outer layer at
/// `x_out`, half a spacing lower.
pub(super) fn dbc_vertical(b: &mut Builder, x_in: f64, x_out: f64, k0: i64, l: i64, dz: f64) {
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
pub(super) fn dbc_bottom(
    b: &mut Builder,
    c: &Consts,
    i0: i64,
    i1: i64,
    o0: i64,
    o1: i64,
    n0: i64,
    tb: f64,
) {
    let [dx, _, dz] = c.d;
    let z = |i: i64| (i - n0).max(0) as f64 * dx * tb;
    for i in i0..=i1 {
        b.boundary([i as f64 * dx, 0.0, z(i)]);
    }
    for i in o0..=o1 {
        b.boundary([(i as f64 + 0.5) * dx, 0.0, z(i) - 0.5 * dz]);
    }
}

/// An interior wall (2D): DBC-style double layer `(X, k dz)` and `(X + ½dx, (k + ½)dz)`
/// from the bed to `Zwall`, whatever the boundary type (`docs/generator.md §6`).
pub(crate) fn interior_wall(b: &mut Builder, c: &Consts, x: f64, ztop: f64) {
    let [dx, _, dz] = c.d;
    let k1 = nint(ztop / dz);
    for k in 0..=k1 {
        b.boundary([x, 0.0, k as f64 * dz]);
    }
    for k in 0..k1 {
        b.boundary([x + 0.5 * dx, 0.0, (k as f64 + 0.5) * dz]);
    }
}
