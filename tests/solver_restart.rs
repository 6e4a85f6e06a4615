//! Restart modes and the time-accumulation quirk switch (issue 4).

mod common;

use sphysics::case::parse::ParseOptions;
use sphysics::case::Case;
use sphysics::io::dt::Dt;
use sphysics::io::indat::Indat;
use sphysics::io::restart::Restart;
use sphysics::solver::run::{run, Fixes, RunOptions};
use std::path::PathBuf;

fn case1_early(tag: &str) -> PathBuf {
    let f = common::fixtures().join("sphysics2d/Case1/case/Case1_early.txt");
    let case = Case::read(&f, &ParseOptions::default()).unwrap();
    let dir = std::env::temp_dir().join(format!("sphysics_restart_{}_{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    sphysics::gen::generate(&case).unwrap().write(&dir).unwrap();
    dir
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
    assert!(dir.join("PART_0011").exists(), "numbering continues after PART_0010");
    let r2 = Restart::read(&dir.join("RESTART")).unwrap();
    assert!(r2.itime > r.itime && r2.ngrab > 10);
    // DT is appended to (one header, more rows), as SPHysics does in modes 1 and 3.
    let text = std::fs::read_to_string(dir.join("DT")).unwrap();
    assert_eq!(text.matches("dt_new").count(), 1);
    assert!(Dt::read(&dir.join("DT")).unwrap().rows.len() > rows_before);
    // ENERGY is rewritten from the restart time.
    let e = sphysics::io::energy::Energy::read(&dir.join("ENERGY")).unwrap();
    assert!((e.rows[0][0] - r.time).abs() < 1e-6, "first ENERGY row at {}", e.rows[0][0]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn restart_without_a_restart_file_is_a_located_error() {
    let dir = case1_early("r0");
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.i_restart_run = 1;
    d.write(&dir.join("INDAT")).unwrap();
    let e = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap_err()
    .to_string();
    assert!(e.contains("RESTART"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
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
