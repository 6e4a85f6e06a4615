//! `sphysics diff A B`: two output folders side by side (ours against the Fortran's, or two of
//! ours), frame by frame and field by field, with the derived quantities that survive chaotic
//! divergence and an in/out-of-tolerance verdict.
//!
//! Differences are `A − B`; relative differences divide by the largest magnitude of the same
//! field among the same particles in B (so a field that is near zero everywhere, such as the
//! velocity of a tank at rest, is not blown up by division by tiny values).
//!
//! The comparison itself is here ([`diff_dirs`], [`field_stats`]); the tolerances it is judged
//! by ([`Tolerances`], [`load_tolerances`]) are in `tolerances`, the derived quantities
//! ([`front`], [`kinetic`], [`surface_profile`], …) in `derived`, and the [`Report`] with its
//! table, CSV and JSON forms in `report`. Everything public is re-exported here.

mod derived;
mod report;
mod tolerances;

use std::collections::BTreeMap;
use std::path::Path;

use crate::error::Location;
use crate::io::dt::Dt;
use crate::io::energy::Energy;
use crate::io::indat::Indat;
use crate::io::kinds::{Kind, Kinds};
use crate::io::part::Particles;
use crate::io::Dim;
use crate::post::frames::{self, FrameFile};
use crate::{Error, Result};

pub use derived::{centre, front, kinetic, potential, surface_difference, surface_profile};
pub use report::{Check, Derived, FieldStats, FrameDiff, Report, SeriesDiff};
pub use tolerances::{load_tolerances, ToleranceFile, Tolerances, DEFAULT_TOLERANCES};

/// Field names in PART column order.
pub fn field_names(dim: Dim) -> &'static [&'static str] {
    match dim {
        Dim::Two => &["x", "z", "u", "w", "rho", "p", "m"],
        Dim::Three => &["x", "y", "z", "u", "v", "w", "rho", "p", "m"],
    }
}

/// A located "not the same case" error about `file`.
fn inconsistent(file: &Path, message: String) -> Error {
    Error::Inconsistent {
        location: Location::new(file, 0),
        message,
    }
}

/// Compares one field over an index range. `scale` floors at the smallest positive normal.
pub fn field_stats(
    name: &str,
    kind: Kind,
    a: &[f64],
    b: &[f64],
    range: std::ops::Range<usize>,
) -> FieldStats {
    let scale = range
        .clone()
        .map(|i| b[i].abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let n = range.len();
    let (mut max_abs, mut sum, mut sum2, mut worst) = (0.0f64, 0.0, 0.0, range.start);
    for i in range.clone() {
        let d = a[i] - b[i];
        if d.abs() > max_abs {
            max_abs = d.abs();
            worst = i;
        }
        sum += d.abs();
        sum2 += d * d;
    }
    let nf = n.max(1) as f64;
    FieldStats {
        field: name.to_string(),
        kind: kind.name().to_string(),
        n,
        max_abs,
        mean_abs: sum / nf,
        rms_abs: (sum2 / nf).sqrt(),
        max_rel: max_abs / scale,
        mean_rel: sum / nf / scale,
        rms_rel: (sum2 / nf).sqrt() / scale,
        worst: worst + 1,
        worst_a: a.get(worst).copied().unwrap_or(0.0),
        worst_b: b.get(worst).copied().unwrap_or(0.0),
    }
}

/// A time series compared row by row over the rows both sides have: per column, the largest
/// difference and that difference relative to the column's peak magnitude in B.
fn series(file: &str, cols: &[&str], a: &[Vec<f64>], b: &[Vec<f64>]) -> SeriesDiff {
    let n = a.len().min(b.len());
    let mut max_abs = vec![0.0f64; cols.len()];
    let mut peak = vec![0.0f64; cols.len()];
    for (ra, rb) in a[..n].iter().zip(&b[..n]) {
        for k in 0..cols.len().min(ra.len()).min(rb.len()) {
            max_abs[k] = max_abs[k].max((ra[k] - rb[k]).abs());
            peak[k] = peak[k].max(rb[k].abs());
        }
    }
    let max_rel = max_abs
        .iter()
        .zip(&peak)
        .map(|(d, p)| d / p.max(f64::MIN_POSITIVE))
        .collect();
    SeriesDiff {
        file: file.to_string(),
        rows: (a.len(), b.len()),
        columns: cols.iter().map(|c| c.to_string()).collect(),
        max_abs,
        max_rel,
    }
}

/// The INDAT of run folder `dir` and its dimension.
fn read_dim(dir: &Path) -> Result<(Indat, Dim)> {
    let d = Indat::read(&frames::input_file(dir, "INDAT"))?;
    let dim = d.dim();
    Ok((d, dim))
}

/// Compares folder `a` with folder `b` (B is the reference) and judges by `tol`.
///
/// Refuses, with an error saying why, folders that are not the same case: a different
/// dimension, a different particle count, or a different initial particle order (IPART
/// positions that disagree, or, without IPART, a first frame whose particles match only after
/// reordering).
pub fn diff_dirs(a: &Path, b: &Path, tol: &Tolerances) -> Result<Report> {
    let (da, dim_a) = read_dim(a)?;
    let (db, dim_b) = read_dim(b)?;
    if dim_a != dim_b {
        return Err(inconsistent(
            &frames::input_file(a, "INDAT"),
            format!(
                "not the same case: {} is {}D but {} is {}D",
                a.display(),
                dim_a.n(),
                b.display(),
                dim_b.n()
            ),
        ));
    }
    let dim = dim_a;
    if da.np != db.np || da.nb != db.nb {
        return Err(inconsistent(
            &frames::input_file(a, "INDAT"),
            format!(
                "not the same case: np = {} (nb = {}) in {} but np = {} (nb = {}) in {}",
                da.np,
                da.nb,
                a.display(),
                db.np,
                db.nb,
                b.display()
            ),
        ));
    }
    let kinds = Kinds::read_with(b, &db)?;
    let fa = frames::list(a)?;
    let fb = frames::list(b)?;
    check_order(a, b, dim, &da, &fa, &fb)?;
    let by_name_a: BTreeMap<&str, &FrameFile> = fa.iter().map(|f| (f.name.as_str(), f)).collect();
    let names_b: std::collections::BTreeSet<&str> = fb.iter().map(|f| f.name.as_str()).collect();
    let missing_in_a = fb
        .iter()
        .filter(|f| !by_name_a.contains_key(f.name.as_str()))
        .map(|f| f.name.clone())
        .collect();
    let missing_in_b = fa
        .iter()
        .filter(|f| !names_b.contains(f.name.as_str()))
        .map(|f| f.name.clone())
        .collect();
    let bin = 2.0 * db.dx;
    let width = match dim {
        Dim::Two => 1.0,
        Dim::Three => f64::from(db.vly.max(f32::MIN_POSITIVE)),
    };
    let names = field_names(dim);
    let mut out_frames = Vec::new();
    let mut checks = Vec::new();
    for f in &fb {
        let Some(ga) = by_name_a.get(f.name.as_str()) else {
            continue;
        };
        let pa = Particles::read(&ga.path, Some(dim))?;
        let pb = Particles::read(&f.path, Some(dim))?;
        if pa.len() != pb.len() || pb.len() != kinds.np {
            return Err(inconsistent(
                &ga.path,
                format!(
                    "{} has {} particles in A and {} in B (INDAT np = {})",
                    f.name,
                    pa.len(),
                    pb.len(),
                    kinds.np
                ),
            ));
        }
        let ca = pa.columns();
        let cb = pb.columns();
        let mut fields = Vec::new();
        for kind in Kind::ALL {
            let r = kinds.range(kind);
            if r.is_empty() {
                continue;
            }
            for (k, name) in names.iter().enumerate() {
                fields.push(field_stats(name, kind, ca[k], cb[k], r.clone()));
            }
        }
        for name in names {
            if let Some(&t) = tol.fields.get(*name) {
                let worst = fields
                    .iter()
                    .filter(|s| s.field == *name)
                    .map(|s| s.max_abs)
                    .fold(0.0, f64::max);
                checks.push(Check {
                    at: f.name.clone(),
                    quantity: name.to_string(),
                    value: worst,
                    tolerance: t,
                    pass: worst <= t,
                });
            }
        }
        if let (Some(t), Some(ta), Some(tb)) = (tol.time, ga.time, f.time) {
            checks.push(Check {
                at: f.name.clone(),
                quantity: "time".into(),
                value: (ta - tb).abs(),
                tolerance: t,
                pass: (ta - tb).abs() <= t,
            });
        }
        let fl = kinds.range(Kind::Fluid);
        let derived = Derived {
            front: (front(&pa, fl.clone()), front(&pb, fl.clone())),
            kinetic: (kinetic(&pa, fl.clone()), kinetic(&pb, fl.clone())),
            potential: (potential(&pa, fl.clone()), potential(&pb, fl.clone())),
            centre: (centre(&pa, fl.clone()), centre(&pb, fl.clone())),
            surface: surface_difference(
                &surface_profile(&pa, fl.clone(), bin, width),
                &surface_profile(&pb, fl.clone(), bin, width),
            ),
        };
        out_frames.push(FrameDiff {
            name: f.name.clone(),
            time_a: ga.time,
            time_b: f.time,
            fields,
            derived,
        });
    }
    derived_checks(&out_frames, tol, &mut checks);
    let dt = match (a.join("DT").exists(), b.join("DT").exists()) {
        (true, true) => {
            let (ra, rb) = (Dt::read(&a.join("DT"))?, Dt::read(&b.join("DT"))?);
            let rows = |d: &Dt| -> Vec<Vec<f64>> {
                d.rows
                    .iter()
                    .map(|r| vec![r.time.into(), r.dt1.into(), r.dt2.into(), r.dt_new.into()])
                    .collect()
            };
            Some(series(
                "DT",
                &["time", "dt1", "dt2", "dt_new"],
                &rows(&ra),
                &rows(&rb),
            ))
        }
        _ => None,
    };
    if let Some(s) = &dt {
        checks.push(Check {
            at: "DT".into(),
            quantity: "rows".into(),
            value: s.rows.0.abs_diff(s.rows.1) as f64,
            tolerance: 0.0,
            pass: s.rows.0 == s.rows.1,
        });
        if let Some(t) = tol.time {
            checks.push(Check {
                at: "DT".into(),
                quantity: "time".into(),
                value: s.max_abs[0],
                tolerance: t,
                pass: s.max_abs[0] <= t,
            });
        }
        if let Some(t) = tol.dt_rel {
            let v = s.max_rel[1..].iter().copied().fold(0.0, f64::max);
            checks.push(Check {
                at: "DT".into(),
                quantity: "dt (relative)".into(),
                value: v,
                tolerance: t,
                pass: v <= t,
            });
        }
    }
    let energy = match (a.join("ENERGY").exists(), b.join("ENERGY").exists()) {
        (true, true) => {
            let (ea, eb) = (
                Energy::read(&a.join("ENERGY"))?,
                Energy::read(&b.join("ENERGY"))?,
            );
            let rows =
                |e: &Energy| -> Vec<Vec<f64>> { e.rows.iter().map(|r| r.to_vec()).collect() };
            Some(series(
                "ENERGY",
                &crate::io::energy::COLUMNS,
                &rows(&ea),
                &rows(&eb),
            ))
        }
        _ => None,
    };
    if let (Some(s), Some(t)) = (&energy, tol.energy_rel) {
        let n = s.rows.0.min(s.rows.1);
        checks.push(Check {
            at: "ENERGY".into(),
            quantity: "rows".into(),
            value: s.rows.0.abs_diff(s.rows.1) as f64,
            tolerance: 0.0,
            pass: s.rows.0 == s.rows.1 || n > 0 && tol.allow_missing,
        });
        // Column 0 is time; the energies are judged relative to their peaks.
        let v = s.max_rel.iter().skip(1).copied().fold(0.0, f64::max);
        checks.push(Check {
            at: "ENERGY".into(),
            quantity: "energies (relative to peak)".into(),
            value: v,
            tolerance: t,
            pass: v <= t,
        });
    }
    Ok(Report {
        a: a.to_path_buf(),
        b: b.to_path_buf(),
        dim: dim.n(),
        np: kinds.np,
        frames: out_frames,
        missing_in_a,
        missing_in_b,
        dt,
        energy,
        checks,
    })
}

/// Judges the derived quantities of every paired frame by `tol`: the front relative to B's,
/// the kinetic energy and the potential-energy change relative to B's peaks over the frames,
/// the centre of mass and the surface profile in metres.
fn derived_checks(frames: &[FrameDiff], tol: &Tolerances, checks: &mut Vec<Check>) {
    let peak_ke = frames
        .iter()
        .map(|f| f.derived.kinetic.1.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let pe0 = frames.first().map(|f| f.derived.potential);
    let peak_pe = frames
        .iter()
        .map(|f| (f.derived.potential.1 - pe0.map_or(0.0, |p| p.1)).abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    for f in frames {
        let d = &f.derived;
        let mut push = |q: &str, v: f64, t: Option<f64>| {
            if let Some(t) = t {
                checks.push(Check {
                    at: f.name.clone(),
                    quantity: q.into(),
                    value: v,
                    tolerance: t,
                    pass: v <= t,
                });
            }
        };
        push(
            "front (relative)",
            (d.front.0 - d.front.1).abs() / d.front.1.abs().max(f64::MIN_POSITIVE),
            tol.front_rel,
        );
        push(
            "kinetic energy (relative to peak)",
            (d.kinetic.0 - d.kinetic.1).abs() / peak_ke,
            tol.kinetic_rel,
        );
        if let Some((p0a, p0b)) = pe0 {
            push(
                "potential-energy change (relative to peak)",
                ((d.potential.0 - p0a) - (d.potential.1 - p0b)).abs() / peak_pe,
                tol.potential_rel,
            );
        }
        push(
            "centre of mass",
            (0..3)
                .map(|k| (d.centre.0[k] - d.centre.1[k]).abs())
                .fold(0.0, f64::max),
            tol.centre,
        );
        push("free-surface profile", d.surface, tol.surface);
    }
}

/// Refuses folders whose particles are not in the same initial order (`fa`, `fb`: their
/// frames, for folders without IPART).
fn check_order(
    a: &Path,
    b: &Path,
    dim: Dim,
    d: &Indat,
    fa: &[FrameFile],
    fb: &[FrameFile],
) -> Result<()> {
    let (ia, ib) = (
        frames::input_file(a, "IPART"),
        frames::input_file(b, "IPART"),
    );
    let spacing = d.dx.max(d.dz).max(1e-12);
    let (pa, pb) = if ia.exists() && ib.exists() {
        (
            Particles::read(&ia, Some(dim))?,
            Particles::read(&ib, Some(dim))?,
        )
    } else {
        let Some(first) = fb.iter().find(|f| fa.iter().any(|g| g.name == f.name)) else {
            return Ok(());
        };
        let ga = fa
            .iter()
            .find(|g| g.name == first.name)
            .map(|g| g.path.clone());
        let Some(ga) = ga else { return Ok(()) };
        let pa = Particles::read(&ga, Some(dim))?;
        let pb = Particles::read(&first.path, Some(dim))?;
        // A diverged run is not a reordered one: only refuse when the particles match as
        // sets but not index by index.
        let max = |p: &Particles, q: &Particles| {
            (0..p.len().min(q.len()))
                .map(|i| (p.x[i] - q.x[i]).abs().max((p.z[i] - q.z[i]).abs()))
                .fold(0.0, f64::max)
        };
        if max(&pa, &pb) > spacing {
            let key = |p: &Particles| {
                let mut v: Vec<(i64, i64)> = (0..p.len())
                    .map(|i| {
                        (
                            (p.x[i] / spacing * 10.0).round() as i64,
                            (p.z[i] / spacing * 10.0).round() as i64,
                        )
                    })
                    .collect();
                v.sort_unstable();
                v
            };
            if key(&pa) == key(&pb) {
                return Err(inconsistent(
                    &ga,
                    format!(
                        "not the same particle order: {} holds the same particles as in {} but in another order",
                        first.name,
                        b.display()
                    ),
                ));
            }
        }
        return Ok(());
    };
    if pa.len() != pb.len() {
        return Err(inconsistent(
            &ia,
            format!(
                "IPART has {} particles in A and {} in B",
                pa.len(),
                pb.len()
            ),
        ));
    }
    for i in 0..pa.len() {
        let dy = match dim {
            Dim::Two => 0.0,
            Dim::Three => (pa.y[i] - pb.y[i]).abs(),
        };
        let dmax = (pa.x[i] - pb.x[i])
            .abs()
            .max(dy)
            .max((pa.z[i] - pb.z[i]).abs());
        if dmax > 1e-6 * spacing.max(1.0) {
            return Err(inconsistent(
                &ia,
                format!(
                    "not the same case or not the same particle order: IPART particle {} is at x = {}, z = {} in A but x = {}, z = {} in B",
                    i + 1,
                    pa.x[i],
                    pa.z[i],
                    pb.x[i],
                    pb.z[i]
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_stats_find_the_worst_particle() {
        let a = [1.0, 2.0, 3.0, 4.0];
        let b = [1.0, 2.5, 3.0, 3.9];
        let s = field_stats("x", Kind::Fluid, &a, &b, 0..4);
        assert_eq!(s.worst, 2);
        assert!((s.max_abs - 0.5).abs() < 1e-15);
        assert!((s.mean_abs - 0.15).abs() < 1e-12);
        assert!((s.rms_abs - ((0.25 + 0.01) / 4.0f64).sqrt()).abs() < 1e-12);
        assert!((s.max_rel - 0.5 / 3.9).abs() < 1e-12);
        let z = field_stats("x", Kind::Fluid, &a, &a, 1..3);
        assert_eq!((z.max_abs, z.rms_abs, z.worst), (0.0, 0.0, 2));
    }
}
