//! Acceptance (issue 4): short-run agreement with the original SPHYSICS_2D (case 1 to 1.05 s,
//! the option variants to 0.3 s): at every kept PART time the fluid front (99.5th percentile
//! of fluid x), the fluid kinetic energy and the potential-energy change agree within 1% of
//! their peak values, and the same particles leave the domain.

mod common;

use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};
use std::path::Path;

struct Stats {
    front: f64,
    ke: f64,
    pe: f64,
    lost: Vec<usize>,
}

fn stats(t: &Particles, nb: usize) -> Stats {
    let front = common::front(&t.x[nb..]);
    let (mut ke, mut pe) = (0.0, 0.0);
    let xmax = t.x[..nb].iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let mut lost = Vec::new();
    for i in nb..t.len() {
        ke += 0.5 * t.m[i] * (t.u[i] * t.u[i] + t.w[i] * t.w[i]);
        pe += 9.81 * t.m[i] * t.z[i];
        if t.x[i] > 1.5 * xmax && t.z[i] == 0.0 {
            lost.push(i);
        }
    }
    Stats {
        front,
        ke,
        pe,
        lost,
    }
}

fn compare_short(case_file: &Path, reference: &Path, tag: &str) -> Vec<String> {
    compare_short_until(case_file, reference, tag, f64::INFINITY)
}

/// [`compare_short`] with the kinetic- and potential-energy criteria applied only to the
/// frames up to `energy_until` (s): past a case's chaotic horizon the energies of two runs
/// that differ by rounding part by more than 1% (the front still agrees).
fn compare_short_until(
    case_file: &Path,
    reference: &Path,
    tag: &str,
    energy_until: f64,
) -> Vec<String> {
    let (g, dir) = common::generate_into(case_file, Dim::Two, &format!("short_{tag}"));
    let nb = g.indat.nb as usize;
    if let Err(e) = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    }) {
        return vec![format!("{tag}: {e}")];
    }
    let pe0 = stats(&g.particles, nb).pe;
    let nbf = g.indat.nbf as usize;
    let xs = &g.particles.x[..nb];
    let length = xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - xs.iter().cloned().fold(f64::INFINITY, f64::min);
    let mut moving = Vec::new();
    let mut rows = Vec::new();
    // Frame times from the Fortran's DT file (one row per PART, in order).
    let dt = sphysics::io::dt::Dt::read(&reference.join("DT")).unwrap();
    let times: std::collections::HashMap<String, f64> = dt
        .rows
        .iter()
        .enumerate()
        .map(|(k, r)| (format!("PART_{:04}", k + 1), f64::from(r.time)))
        .collect();
    for e in std::fs::read_dir(reference).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with("PART_") || name == "EPART" {
            let (ta, tb) = (
                Particles::read(&dir.join(&name), None).unwrap(),
                Particles::read(&p, None).unwrap(),
            );
            // The moving boundary particles' paths (gates, paddles, wedges).
            let dmax = (nbf..nb)
                .map(|i| {
                    let (dx, dz) = (ta.x[i] - tb.x[i], ta.z[i] - tb.z[i]);
                    (dx * dx + dz * dz).sqrt()
                })
                .fold(0.0, f64::max);
            if dmax > 0.01 * length {
                moving.push(format!(
                    "{tag} {name}: a moving boundary particle is {dmax:.3e} m off the \
                     Fortran's path (1% of the domain length is {:.3e} m)",
                    0.01 * length
                ));
            }
            let a = stats(&ta, nb);
            let b = stats(&tb, nb);
            let time = times.get(&name).copied().unwrap_or(f64::INFINITY);
            rows.push((name, a, b, time <= energy_until));
        }
    }
    let peak = |f: &dyn Fn(&Stats) -> f64| rows.iter().map(|r| f(&r.2).abs()).fold(0.0, f64::max);
    let (fpk, kpk, ppk) = (peak(&|s| s.front), peak(&|s| s.ke), peak(&|s| s.pe - pe0));
    let mut bad = moving;
    for (name, a, b, energies) in &rows {
        let df = (a.front - b.front).abs() / fpk;
        let (mut dk, mut dp) = ((a.ke - b.ke).abs() / kpk, (a.pe - b.pe).abs() / ppk);
        if !energies {
            (dk, dp) = (0.0, 0.0);
        }
        if df > 0.01 || dk > 0.01 || dp > 0.01 {
            bad.push(format!(
                "{tag} {name}: front {:.2}%, KE {:.2}%, dPE {:.2}% of peak",
                100.0 * df,
                100.0 * dk,
                100.0 * dp
            ));
        }
        if a.lost != b.lost {
            bad.push(format!(
                "{tag} {name}: lost {:?} vs the Fortran's {:?}",
                a.lost, b.lost
            ));
        }
    }
    if rows.is_empty() {
        bad.push(format!("{tag}: no frames"));
    }
    let _ = std::fs::remove_dir_all(&dir);
    bad
}

#[test]
fn case1_short_run_agrees_with_the_fortran() {
    let root = common::fixtures().join("sphysics2d/Case1");
    let bad = compare_short(
        &root.join("case/Case1_short.txt"),
        &root.join("short"),
        "Case1",
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// Issue 38: Case 2 (the gate, dynamic boundaries) and Case 3 (repulsive walls, the
/// piston-flap paddle) to their short-run ends.
#[test]
fn moving_object_cases_short_runs_agree_with_the_fortran() {
    let mut bad = Vec::new();
    // Case 3's waves break after about 1.2 s: from there two runs of ours that differ by
    // rounding (the `time-f64` fix, 1e-7 relative) part by 5% in kinetic energy at 2.0 s
    // (compat/TOLERANCES.md), so its energies are compared up to 1.0 s and its front throughout.
    for (case, until) in [("Case2", f64::INFINITY), ("Case3", 1.05)] {
        let root = common::fixtures().join("sphysics2d").join(case);
        bad.extend(compare_short_until(
            &root.join(format!("case/{case}_short.txt")),
            &root.join("short"),
            case,
            until,
        ));
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn option_variants_short_runs_agree_with_the_fortran() {
    let root = common::fixtures().join("sphysics2d_options");
    let mut bad = Vec::new();
    let mut n = 0;
    for id in [
        "BASE", "K1", "K3", "A2", "A3", "F0", "F1", "C2", "V3", "D1", "P1",
    ] {
        let case = root.join(format!("{id}/case/{id}_short.txt"));
        let reference = root.join(format!("{id}/short"));
        if case.exists() && reference.is_dir() {
            n += 1;
            bad.extend(compare_short(&case, &reference, id));
        }
    }
    assert!(n >= 10, "only {n} variants");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
