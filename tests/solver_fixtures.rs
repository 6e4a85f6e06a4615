//! Acceptance (issue 4): step-level agreement with the original SPHYSICS_2D on case 1 and
//! every variant of the option matrix (early ≈ 13 steps, mid ≈ 73 steps, early35): the full DT
//! series (row count, times to 1e-6 s) and every kept PART file within the tolerances of
//! `compat/TOLERANCES.md` (|Δx|, |Δz| ≤ 5e-6 m, |Δu|, |Δw| ≤ 2e-4 m/s, |Δρ| ≤ 5e-3 kg/m³).

mod common;

use sphysics::io::dt::Dt;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::solver::run::{run, Fixes, RunOptions};
use std::path::{Path, PathBuf};

const TOL_X: f64 = 5e-6;
const TOL_U: f64 = 2e-4;
const TOL_RHO: f64 = 5e-3;

fn generate(case_file: &Path, tag: &str) -> PathBuf {
    common::generate_into(case_file, Dim::Two, &format!("solver_{tag}")).1
}

/// Runs `case_file` and compares with the Fortran's `reference` folder; returns problems.
fn compare(case_file: &Path, reference: &Path, tag: &str, fixes: Fixes) -> Vec<String> {
    let dir = generate(case_file, tag);
    let mut bad = Vec::new();
    if let Err(e) = run(&RunOptions {
        dir: dir.clone(),
        fixes,
        ..Default::default()
    }) {
        return vec![format!("{tag}: run failed: {e}")];
    }
    let ours = Dt::read(&dir.join("DT")).unwrap();
    let theirs = Dt::read(&reference.join("DT")).unwrap();
    if ours.rows.len() != theirs.rows.len() {
        bad.push(format!(
            "{tag}: DT has {} rows, the Fortran's {}",
            ours.rows.len(),
            theirs.rows.len()
        ));
    }
    for (k, (a, b)) in ours.rows.iter().zip(&theirs.rows).enumerate() {
        if (f64::from(a.time) - f64::from(b.time)).abs() > 1e-6 {
            bad.push(format!(
                "{tag}: DT row {} time {} vs {}",
                k + 1,
                a.time,
                b.time
            ));
        }
    }
    let mut frames = 0;
    for e in std::fs::read_dir(reference).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if !name.starts_with("PART_") && name != "EPART" {
            continue;
        }
        frames += 1;
        let a = Particles::read(&dir.join(&name), None).unwrap();
        let b = Particles::read(&p, None).unwrap();
        let max = |x: &[f64], y: &[f64]| {
            x.iter()
                .zip(y)
                .map(|(u, v)| (u - v).abs())
                .fold(0.0f64, f64::max)
        };
        let dx = max(&a.x, &b.x).max(max(&a.z, &b.z));
        let du = max(&a.u, &b.u).max(max(&a.w, &b.w));
        let dr = max(&a.rho, &b.rho);
        if dx > TOL_X || du > TOL_U || dr > TOL_RHO {
            bad.push(format!(
                "{tag}: {name}: max|dx| {dx:.2e}, max|du| {du:.2e}, max|drho| {dr:.2e}"
            ));
        }
    }
    if frames == 0 {
        bad.push(format!(
            "{tag}: no reference frames in {}",
            reference.display()
        ));
    }
    let _ = std::fs::remove_dir_all(&dir);
    bad
}

fn variant_runs(id: &str, fixes: Fixes) -> (usize, Vec<String>) {
    let root = common::fixtures().join("sphysics2d_options").join(id);
    let mut bad = Vec::new();
    let mut n = 0;
    for run in ["early", "mid", "early35"] {
        let case = root.join(format!("case/{id}_{run}.txt"));
        let reference = root.join(run).join("solver");
        if case.exists() && reference.is_dir() {
            n += 1;
            bad.extend(compare(&case, &reference, &format!("{id}_{run}"), fixes));
        }
    }
    (n, bad)
}

#[test]
fn case1_early_matches_the_fortran() {
    let root = common::fixtures().join("sphysics2d/Case1");
    let bad = compare(
        &root.join("case/Case1_early.txt"),
        &root.join("early/solver"),
        "Case1_early",
        Fixes::default(),
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn option_matrix_matches_the_fortran_step_by_step() {
    let mut bad = Vec::new();
    let mut runs = 0;
    for id in [
        "BASE", "K1", "K3", "A2", "A3", "F0", "F1", "C2", "V3", "D1", "P1",
    ] {
        let (n, b) = variant_runs(id, Fixes::default());
        assert!(n >= 2, "{id}: only {n} runs found");
        runs += n;
        bad.extend(b);
    }
    assert!(runs >= 25, "only {runs} runs");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn beeman_is_refused_in_compat_mode_and_matches_fno_automatic_with_the_fix() {
    let root = common::fixtures().join("sphysics2d_options/A4");
    let dir = generate(&root.join("case/A4_early.txt"), "A4_refuse");
    let e = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap_err()
    .to_string();
    assert!(e.contains("--fix beeman"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
    let fixes = Fixes {
        beeman: true,
        ..Default::default()
    };
    let bad = compare(
        &root.join("case/A4_early.txt"),
        &root.join("extra_fnoauto/early"),
        "A4_fix",
        fixes,
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn morris_is_refused_in_compat_mode_and_gets_a_sound_speed_with_the_fix() {
    let root = common::fixtures().join("sphysics2d_options/E3");
    let dir = generate(&root.join("case/E3_early.txt"), "E3");
    let e = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap_err()
    .to_string();
    assert!(e.contains("--fix morris-sound-speed"), "{e}");
    let fixes = Fixes {
        morris_sound_speed: true,
        ..Default::default()
    };
    run(&RunOptions {
        dir: dir.clone(),
        fixes,
        ..Default::default()
    })
    .unwrap();
    // With a sound speed the pressure is no longer identically zero and the column stays
    // put over these steps (it free-falls in the original: p ≡ 0).
    let t = Particles::read(&dir.join("EPART"), None).unwrap();
    let nb = 801;
    let pmax = t.p[nb..].iter().fold(0.0f64, |m, p| m.max(p.abs()));
    assert!(pmax > 1000.0, "max |p| = {pmax}");
    let wmin = t.w[nb..].iter().fold(0.0f64, |m, w| m.min(*w));
    // Free fall for 2.2 ms gives w = −0.0216 m/s everywhere; with pressure the bulk is held.
    let held = t.w[nb..].iter().filter(|w| w.abs() < 0.01).count();
    assert!(
        held > t.w.len() / 2,
        "only {held} particles held (min w {wmin})"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 38: the gate of Case 2 (dynamic boundaries, particles 932–996 lifted at 1.5 m/s)
/// step by step with the Fortran.
#[test]
fn case2_gate_early_matches_the_fortran() {
    let root = common::fixtures().join("sphysics2d/Case2");
    let bad = compare(
        &root.join("case/Case2_early.txt"),
        &root.join("early/solver"),
        "Case2_early",
        Fixes::default(),
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// Issue 38: the repulsive walls and the piston-flap paddle of Case 3 step by step with the
/// Fortran.
#[test]
fn case3_repulsive_walls_and_flap_early_match_the_fortran() {
    let root = common::fixtures().join("sphysics2d/Case3");
    let bad = compare(
        &root.join("case/Case3_early.txt"),
        &root.join("early/solver"),
        "Case3_early",
        Fixes::default(),
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
