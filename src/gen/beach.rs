//! BEACH (geometry 2) placement (`docs/generator.md §3`): the walls (2D from the wall pieces
//! of [`super::walls`]; 3D as planes), the sliding wedge (`docs/generator.md §6`), and the
//! water over the flat part and over the slope.

use super::builder::{plane, run, Pointers};
use super::contents::Records;
use super::fill::{self, Exclusions, FilledRegion};
use super::objects::BeachBed;
use super::walls::{dbc_bottom, dbc_left, dbc_right, repulsive_left, repulsive_right};
use super::{nint, objects, objects3d, tan_r4, unsupported, Builder, Consts};
use crate::case::{BeachGeometry, Case};
use crate::error::Result;
use crate::io::Dim;

/// The beach's walls; returns where its slope starts.
pub(super) fn walls(
    bld: &mut Builder,
    c: &Consts,
    g: &BeachGeometry,
    log: &mut Vec<String>,
) -> BeachBed {
    if c.dim == Dim::Three {
        walls_3d(bld, c, g)
    } else {
        walls_2d(bld, c, g, log)
    }
}

/// The walls of a beach (2D): left wall only without a wavemaker, right wall from the slope
/// top, flat bed, slope starting one spacing after the flat part at height 0 (repulsive) or
/// at the flat part's end (DBC).
fn walls_2d(b: &mut Builder, c: &Consts, g: &BeachGeometry, log: &mut Vec<String>) -> BeachBed {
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

/// 3D beach walls: front and back (unless periodic in y), left (unless a wavemaker replaces
/// it), right (from the slope top), flat bed, slope — repulsive single planes or DBC
/// staggered double planes.
fn walls_3d(bld: &mut Builder, c: &Consts, g: &BeachGeometry) -> BeachBed {
    let [dx, dy, dz] = c.d;
    let n = nint(f64::from(g.l[0] as f32) / dx);
    let m = nint(f64::from(g.l[1] as f32) / dy);
    let l = nint(f64::from(g.l[2] as f32) / dz);
    let tb = f64::from(tan_r4(g.slope_deg));
    let vlx1 = f64::from(g.flat_length as f32);
    let n1 = if c.bc == 1 {
        (vlx1 / dx) as i64
    } else {
        nint(vlx1 / dx)
    };
    let n_start = if c.bc == 1 { n1 + 1 } else { n1 };
    let bed = |i: i64| (i - n_start).max(0) as f64 * dx * tb;
    let k0 = nint(bed(n) / dz);
    let dbc = c.bc == 2;
    // front (y = 0, n = +y: t along z, s along x) and back (n = −y: t along x, s along z)
    if g.periodic[1] == 0 {
        for (yw, yo, front) in [
            (0.0, -0.5 * dy, true),
            (m as f64 * dy, (m as f64 + 0.5) * dy, false),
        ] {
            plane(bld, n + 1, l + 1, !front, &|a, b| {
                [a as f64 * dx, yw, b as f64 * dz]
            });
            if dbc {
                plane(bld, n, l + 1, !front, &|a, b| {
                    [(a as f64 + 0.5) * dx, yo, (b as f64 - 0.5) * dz]
                });
            }
        }
    }
    // left (n = +x: t along y, s along z), right (n = −x: t along z, s along y)
    for (left, xw, xo, kk) in [
        (true, 0.0, -0.5 * dx, 0),
        (false, n as f64 * dx, (n as f64 + 0.5) * dx, k0),
    ] {
        if left && g.wavemaker_added == 1 {
            continue;
        }
        plane(bld, m + 1, l - kk + 1, left, &|a, b| {
            [xw, a as f64 * dy, (b + kk) as f64 * dz]
        });
        if dbc {
            plane(bld, m, l - kk + 1, left, &|a, b| {
                [xo, (a as f64 + 0.5) * dy, (b + kk) as f64 * dz - 0.5 * dz]
            });
        }
    }
    // bed: flat part then slope (n = +z: t along x, s along y)
    let (f0, f1) = if dbc { (1, n1 - 1) } else { (0, n1) };
    plane(bld, f1 - f0 + 1, m + 1, true, &|a, b| {
        [(a + f0) as f64 * dx, b as f64 * dy, 0.0]
    });
    let (s0, s1) = if dbc { (n1 + 1, n - 1) } else { (n_start, n) };
    plane(bld, s1 - s0 + 1, m + 1, true, &|a, b| {
        let i = a + s0;
        [i as f64 * dx, b as f64 * dy, bed(i)]
    });
    if dbc {
        plane(bld, n, m, true, &|a, b| {
            [
                (a as f64 + 0.5) * dx,
                (b as f64 + 0.5) * dy,
                bed(a) - 0.5 * dz,
            ]
        });
    }
    BeachBed {
        x_start: n_start as f64 * dx,
        tan_beta: tb,
    }
}

/// The sliding wedge, if the beach has one: placed (2D, or the 2D wedge swept over its width
/// in 3D), recorded in Tsunami_Landslide.txt and Benchmark_4_initialPositions.dat, and kept
/// out of the fluid.
pub(super) fn wedge(
    bld: &mut Builder,
    c: &Consts,
    g: &BeachGeometry,
    bed: BeachBed,
    rec: &mut Records,
    excl: &mut Exclusions,
) {
    if let Some(w) = &g.wedge {
        let dw = if c.bc == 1 { w.d } else { c.d };
        let first = bld.len();
        let mut scratch = Builder {
            dim: c.dim,
            ..Default::default()
        };
        let target = if c.dim == Dim::Three {
            &mut scratch
        } else {
            &mut *bld
        };
        let wd = objects::wedge(
            target,
            c,
            f64::from(c.h_swl),
            w.top_above_swl,
            w.size,
            dw,
            bed.x_start,
            bed.tan_beta,
        );
        if c.dim == Dim::Three {
            objects3d::wedge(bld, c, &wd, dw, w.size[2], g.l[1], bed);
        }
        excl.wedge = Some(wd);
        rec.tsunami.iopt_raichlen_wedge = 1;
        rec.tsunami.bslope = Some(bed.tan_beta as f32);
        rec.wedge_positions = Some(crate::io::wedge::WedgePositions {
            x: bld.pos[first..].iter().map(|p| p[0]).collect(),
            z: bld.pos[first..].iter().map(|p| p[2]).collect(),
        });
    }
}

/// The beach's water: over the flat part, then over the slope. Returns whether to correct the
/// boundary pressure (always) and the last region filled.
pub(super) fn fluid(
    bld: &mut Builder,
    c: &Consts,
    case: &Case,
    g: &BeachGeometry,
    excl: &Exclusions,
    log: &mut Vec<String>,
) -> Result<(bool, Option<FilledRegion>)> {
    let mut last = None;
    if let Some(r) = &g.water_flat {
        last = Some(fill::fill_part(bld, c, r, 0.0, excl, log));
    }
    if let Some(r) = &g.water_inclined {
        last = Some(fill::fill_part(bld, c, r, g.slope_deg, excl, log));
    }
    if g.solitary.is_some() {
        return Err(unsupported(case, "the solitary wave"));
    }
    Ok((true, last))
}
