//! Restart modes and the time-accumulation quirk switch (issue 4).

mod common;

use sphysics::io::dt::Dt;
use sphysics::io::indat::Indat;
use sphysics::io::restart::Restart;
use sphysics::solver::run::{run, Fixes, RunOptions};
use std::path::PathBuf;

fn case1_early(tag: &str) -> PathBuf {
    common::case1_early(&format!("restart_{tag}"))
}

/// Generates case 1 early, edits its INDAT, runs it and returns the error the run must give.
fn run_error_after(tag: &str, edit: impl Fn(&mut Indat)) -> String {
    common::indat_run_error(&format!("restart_{tag}"), edit).0
}

#[test]
fn restart_mode_1_continues_from_the_last_part() {
    let dir = case1_early("r1");
    let first = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap();
    let r = Restart::read(&dir.join("RESTART")).unwrap();
    assert_eq!(r.ngrab, 10);
    let rows_before = Dt::read(&dir.join("DT")).unwrap().rows.len();
    // Switch INDAT to restart mode 1 and run further.
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.i_restart_run = 1;
    d.write(&dir.join("INDAT")).unwrap();
    let second = run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(0.0030),
        ..Default::default()
    })
    .unwrap();
    assert!(second.steps > 0 && second.time > first.time);
    assert!(
        dir.join("PART_0011").exists(),
        "numbering continues after PART_0010"
    );
    let r2 = Restart::read(&dir.join("RESTART")).unwrap();
    assert!(r2.itime > r.itime && r2.ngrab > 10);
    // DT is appended to (one header, more rows), as SPHysics does in modes 1 and 3.
    let text = std::fs::read_to_string(dir.join("DT")).unwrap();
    assert_eq!(text.matches("dt_new").count(), 1);
    assert!(Dt::read(&dir.join("DT")).unwrap().rows.len() > rows_before);
    // DT rows never go back in time or repeat: the first run's EPART row (after the restart
    // frame) is dropped, the restart frame's own row kept.
    // (Only the last row, EPART's, may share the last PART's time, as in any SPHysics run.)
    let dt = Dt::read(&dir.join("DT")).unwrap();
    let n = dt.rows.len();
    for w in dt.rows[..n - 1].windows(2) {
        assert!(
            w[1].time > w[0].time,
            "DT goes back: {} then {}",
            w[0].time,
            w[1].time
        );
    }
    // ENERGY keeps the first run's history before the restart time, then continues.
    let e = sphysics::io::energy::Energy::read(&dir.join("ENERGY")).unwrap();
    assert_eq!(e.rows[0][0], 0.0, "the history from t = 0 is kept");
    assert!(
        e.rows.iter().any(|row| (row[0] - r.time).abs() < 1e-6),
        "a row at the restart"
    );
    for w in e.rows.windows(2) {
        assert!(
            w[1][0] > w[0][0],
            "ENERGY goes back: {} then {}",
            w[0][0],
            w[1][0]
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn restart_without_a_restart_file_is_a_located_error() {
    let e = run_error_after("r0", |d| d.i_restart_run = 1);
    assert!(e.contains("RESTART"), "{e}");
}

#[test]
fn time_accumulates_in_real4_unless_fixed() {
    let dir = case1_early("t32");
    let compat = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap();
    // The Fortran's final time (its DT's last row) is reproduced exactly in REAL(4).
    let fortran = Dt::read(&common::fixtures().join("sphysics2d/Case1/early/solver/DT")).unwrap();
    assert_eq!(compat.time as f32, fortran.rows.last().unwrap().time);
    let fixed = run(&RunOptions {
        dir: dir.clone(),
        fixes: Fixes {
            time_f64: true,
            ..Default::default()
        },
        ..Default::default()
    })
    .unwrap();
    // f64 accumulation: the same steps, a slightly different (more exact) sum.
    assert_eq!(fixed.steps, compat.steps);
    assert!((fixed.time - compat.time).abs() < 1e-8);
    assert_ne!(fixed.time, compat.time);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn step_time_fix_advances_time_by_the_dt_used() {
    let dir = case1_early("st");
    let opts = |fixes| RunOptions {
        dir: dir.clone(),
        tmax: Some(0.0015),
        fixes,
        ..Default::default()
    };
    let compat = run(&opts(Fixes::default())).unwrap();
    let fixed = run(&opts(Fixes {
        step_time: true,
        ..Default::default()
    }))
    .unwrap();
    // Compat: time is the sum of the NEW dts; fixed: of the dts used (the first is INDAT's
    // 1e-4, later ones ≈ 1.7e-4), so after the same number of steps the fixed time is behind.
    let n = compat.steps.min(fixed.steps);
    assert!(n >= 5);
    assert!(
        fixed.steps >= compat.steps,
        "{} vs {}",
        fixed.steps,
        compat.steps
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ideal_gas_is_refused_in_compat_mode_and_has_pressure_with_the_te0_fix() {
    // Case 1 early with the ideal-gas EoS: the coefficient answer becomes TE0 = 10.
    let f = common::fixtures().join("sphysics2d/Case1/case/Case1_early.txt");
    let text = std::fs::read_to_string(&f).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let k = lines
        .iter()
        .position(|l| l.contains("Equation of State"))
        .unwrap();
    lines[k] = format!("2{}", &lines[k][1..]);
    let case_text = lines.join("\n") + "\n";
    let case = sphysics::case::parse::parse_case(
        &f,
        &case_text,
        &sphysics::case::parse::ParseOptions::default(),
    )
    .unwrap();
    assert_eq!(case.eos, 2);
    assert_eq!(case.te0, 10.0);
    let dir = std::env::temp_dir().join(format!("sphysics_ideal_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut g = sphysics::gen::generate(&case).unwrap();
    // SPHysicsgen's hydrostatic density divides by B, which is 0 for the ideal gas (it writes
    // infinite densities); start this test from a uniform gas at ρ0 = 1 instead.
    for i in 801..g.particles.len() {
        g.particles.rho[i] = 1.0;
        g.particles.p[i] = 0.0;
        g.particles.m[i] = 0.5 * 0.03 * 0.03;
    }
    g.write(&dir).unwrap();
    let e = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap_err()
    .to_string();
    assert!(e.contains("--fix ideal-gas-te0"), "{e}");
    run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(0.0005),
        fixes: Fixes {
            ideal_gas_te0: true,
            ..Default::default()
        },
        ..Default::default()
    })
    .unwrap();
    let t = sphysics::io::part::Particles::read(&dir.join("EPART"), None).unwrap();
    // p = ρ(γ − 1)e with ρ ≈ 1 (the generator's ideal-gas ρ0), e ≈ 10: about 4 Pa.
    let p = t.p[801..].iter().sum::<f64>() / (t.len() - 801) as f64;
    assert!((p - 4.0).abs() < 0.5, "mean p = {p}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_zero_smoothing_length_is_a_located_error() {
    let e = run_error_after("h0", |d| d.h = 0.0);
    assert!(
        e.ends_with("INDAT:25: INDAT record 25 (h): expected a positive smoothing length, found 0"),
        "{e}"
    );
}
