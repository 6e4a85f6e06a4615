//! Trust: an input that can only hang or give NaN is refused before any step, located at its
//! record or row; a run that goes wrong stops with exit code 4 and says when, where and why,
//! with the failing state on disk; `info` reports unfit particles and refuses what holds no
//! case; gfortran's reading of byte-order marks, CR line ends and Latin-1 comments holds.

mod common;

use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::solver::run::{run, RunOptions};
use std::path::{Path, PathBuf};
use std::process::Command;

fn case1_early(tag: &str) -> PathBuf {
    common::case1_early(&format!("trust_{tag}"))
}

/// The error of running case 1 early with `edit` applied to its INDAT (before any step).
fn indat_error(tag: &str, edit: impl Fn(&mut Indat)) -> String {
    let (e, stepped) = common::indat_run_error(&format!("trust_{tag}"), edit);
    assert!(!stepped, "{tag}: a step was taken");
    e
}

/// (tag, the edit of INDAT, what the error must say).
type IndatCase = (&'static str, fn(&mut Indat), &'static str);

#[test]
fn inputs_that_can_only_hang_or_give_nan_are_refused_at_their_record() {
    let cases: [IndatCase; 8] = [
        (
            "b_inf",
            |d| d.b = f32::INFINITY,
            "INDAT:12: INDAT record 12 (b): expected a finite number, found inf",
        ),
        (
            "cfl0",
            |d| d.cfl_number = 0.0,
            "INDAT record 38 (cfl_number): expected a CFL number > 0",
        ),
        (
            "dt0",
            |d| d.dt = 0.0,
            "INDAT record 30 (dt): expected a time step > 0",
        ),
        (
            "tmax_nan",
            |d| d.tmax = f32::NAN,
            "INDAT record 31 (tmax): expected a finite number, found NaN",
        ),
        (
            "out0",
            |d| d.out = 0.0,
            "INDAT record 32 (out): expected an output interval > 0",
        ),
        ("b0", |d| d.b = 0.0, "INDAT record 12 (b): expected B > 0"),
        (
            "rho0",
            |d| d.rho0 = -1.0,
            "INDAT record 16 (rho0): expected a reference density > 0",
        ),
        (
            "restart9",
            |d| d.i_restart_run = 9,
            "INDAT record 37 (i_restartRun): expected 0, 1, 2 or 3, found 9",
        ),
    ];
    for (tag, edit, want) in cases {
        let e = indat_error(tag, edit);
        assert!(e.contains(want), "{tag}: {e}");
    }
}

#[test]
fn a_non_finite_end_time_on_the_command_line_is_refused() {
    let dir = case1_early("tmax_cli");
    for t in [f64::NAN, f64::INFINITY, 0.0, -1.0] {
        let e = run(&RunOptions {
            dir: dir.clone(),
            tmax: Some(t),
            ..Default::default()
        })
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("--tmax: end time: expected a finite time > 0"),
            "{e}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The error of running case 1 early with `edit` applied to its IPART.
fn ipart_error(tag: &str, edit: impl Fn(&mut Particles)) -> String {
    let dir = case1_early(tag);
    let mut p = Particles::read(&dir.join("IPART"), None).unwrap();
    edit(&mut p);
    p.write(&dir.join("IPART")).unwrap();
    let e = common::run_error(&dir);
    // info reports the same rows as findings.
    let s = sphysics::app::info::summarize(&dir).unwrap();
    assert!(
        s.findings.iter().any(|f| f.starts_with("IPART: row")),
        "{tag}: {:?}",
        s.findings
    );
    let _ = std::fs::remove_dir_all(&dir);
    e
}

#[test]
fn unfit_particles_are_refused_at_their_row_and_reported_by_info() {
    let e = ipart_error("nan_row", |p| p.rho[900] = f64::NAN);
    assert!(
        e.contains("IPART:901: particles") && e.contains("row 901: rho = NaN"),
        "{e}"
    );
    let e = ipart_error("zero_mass", |p| p.m[1000] = 0.0);
    assert!(
        e.contains("IPART:1001") && e.contains("mass m = 0 ≤ 0"),
        "{e}"
    );
    let e = ipart_error("negative_rho", |p| p.rho[1100] = -5.0);
    assert!(
        e.contains("IPART:1101") && e.contains("density rho = -5 ≤ 0"),
        "{e}"
    );
    let e = ipart_error("coincident", |p| {
        p.x[1201] = p.x[1200];
        p.z[1201] = p.z[1200];
    });
    assert!(
        e.contains("rows 1201 and 1202: two particles at one position"),
        "{e}"
    );
}

#[test]
fn a_restart_record_that_would_hang_is_refused() {
    let dir = case1_early("restart_nan");
    run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap();
    let text = std::fs::read_to_string(dir.join("RESTART")).unwrap();
    // RESTART is (i8, e16.8, i8, e16.8): replace the time field.
    let bad = format!("{}{:>16}{}", &text[..8], "NaN", &text[24..]);
    std::fs::write(dir.join("RESTART"), bad).unwrap();
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.i_restart_run = 1;
    d.write(&dir.join("INDAT")).unwrap();
    let e = common::run_error(&dir);
    assert!(
        e.contains("RESTART:1: time: expected a finite time ≥ 0, found NaN"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Runs `sphysics run` on case 1 (coarse, to 0.3 s) with `edit` applied to its INDAT; returns
/// the exit code, stderr and the folder.
fn unstable_run(tag: &str, edit: impl Fn(&mut Indat), extra: &[&str]) -> (i32, String, PathBuf) {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case1.txt");
    let (_, dir) = common::generate_into(&case, sphysics::io::Dim::Two, &format!("trust_{tag}"));
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.tmax = 0.3;
    d.out = 0.01;
    edit(&mut d);
    d.write(&dir.join("INDAT")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["run", &dir.display().to_string()])
        .args(extra)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    (out.status.code().unwrap_or(-1), err, dir)
}

#[test]
fn a_run_that_blows_up_stops_with_a_diagnosis_and_keeps_its_last_state() {
    // A coefficient of sound of 1: B = 1² ρ0 g h_SWL / 7.
    let (code, err, dir) =
        unstable_run("coef1", |d| d.b = 1000.0 * 9.81 * f32::from(2u8) / 7.0, &[]);
    assert_eq!(code, 4, "{err}");
    assert!(
        err.contains("run stopped: at t = ") && err.contains(", step "),
        "{err}"
    );
    assert!(
        err.contains("particle ") && err.contains("(fluid)"),
        "{err}"
    );
    assert!(
        err.contains("the sound speed is too low for this depth"),
        "{err}"
    );
    let bad = Particles::read(&dir.join("UNSTABLE_PART"), None).unwrap();
    assert_eq!(
        bad.len(),
        Particles::read(&dir.join("IPART"), None).unwrap().len()
    );
    // No output holds NaN.
    for e in std::fs::read_dir(&dir).unwrap() {
        let n = e.unwrap().file_name().to_string_lossy().into_owned();
        if n.starts_with("PART_") || n == "ENERGY" || n == "DT" {
            let t = std::fs::read_to_string(dir.join(&n)).unwrap();
            assert!(!t.contains("NaN"), "{n} holds NaN");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);

    // A CFL number of 2.
    let (code, err, dir) = unstable_run("cfl2", |d| d.cfl_number = 2.0, &[]);
    assert_eq!(code, 4, "{err}");
    assert!(
        err.contains("likely cause: the CFL number is too large (2 > 0.5)"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);

    // The same with --keep-going runs to its end and says so once (a short end: past the
    // failure, the collapsing time step makes every further 0.01 s cost thousands of steps).
    let (code, err, dir) = unstable_run(
        "cfl2_keep",
        |d| {
            d.cfl_number = 2.0;
            d.tmax = 0.03;
        },
        &["--keep-going"],
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(err.matches("warning: at t = ").count(), 1, "{err}");
    assert!(dir.join("EPART").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_healthy_run_passes_the_health_check() {
    // The plain case 1 with a tight density band still passes: the check does not fire on a
    // healthy dam break.
    let (code, err, dir) = unstable_run("healthy", |_| {}, &["--health-density", "0.1"]);
    assert_eq!(code, 0, "{err}");
    assert!(dir.join("EPART").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn info_refuses_what_holds_no_case() {
    let empty = std::env::temp_dir().join(format!("trust_empty_{}", std::process::id()));
    std::fs::create_dir_all(&empty).unwrap();
    std::fs::write(empty.join("notes.txt"), "hello\n").unwrap();
    let bin = env!("CARGO_BIN_EXE_sphysics");
    let out = Command::new(bin)
        .args(["info", &empty.display().to_string()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no SPHysics case here"));
    let binary = empty.join("program");
    std::fs::write(&binary, [0x7f, b'E', b'L', b'F', 0, 1, 2]).unwrap();
    let out = Command::new(bin)
        .args(["info", &binary.display().to_string()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a legacy SPHysics file"));
    let _ = std::fs::remove_dir_all(&empty);
}

#[test]
fn case_files_read_as_gfortran_reads_them() {
    let plain = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case1.txt");
    let bytes = std::fs::read(&plain).unwrap();
    let opts = sphysics::case::parse::ParseOptions::default();
    let reference = sphysics::gen::generate(&sphysics::case::Case::read(&plain, &opts).unwrap())
        .unwrap()
        .indat
        .to_text();
    let variants: [(&str, Vec<u8>); 3] = [
        ("bom", [b"\xef\xbb\xbf".as_slice(), &bytes].concat()),
        (
            "cr",
            bytes
                .iter()
                .copied()
                .filter(|&b| b != b'\n')
                .collect::<Vec<u8>>(),
        ),
        ("latin1", {
            // "Kernel correction é": an accented comment, one byte 0xe9 (Latin-1).
            let key = b"Kernel correction";
            let k = bytes.windows(key.len()).position(|w| w == key).unwrap() + key.len();
            [&bytes[..k], b" \xe9".as_slice(), &bytes[k..]].concat()
        }),
    ];
    for (tag, v) in variants {
        let p = std::env::temp_dir().join(format!("trust_case_{tag}_{}.txt", std::process::id()));
        std::fs::write(&p, &v).unwrap();
        let case = sphysics::case::Case::read(&p, &opts).unwrap_or_else(|e| panic!("{tag}: {e}"));
        let got = sphysics::gen::generate(&case).unwrap().indat.to_text();
        assert_eq!(got, reference, "{tag}");
        let _ = std::fs::remove_file(&p);
    }
    // The shipped comment with Latin-1 bytes that gfortran reads.
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/latin1_comment_case.txt");
    let case = sphysics::case::Case::read(&p, &opts).unwrap();
    assert_eq!(case.kernel, 5);
}
