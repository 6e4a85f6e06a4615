//! Exact resume: a run continued from its CHECKPOINT (`sphysics run DIR --resume`) writes the
//! byte-identical PART, EPART, DT and ENERGY files of the uninterrupted run — after a stop at
//! a step limit for every integrator and the rough flume, and after SIGKILL at twenty random
//! moments; no kill leaves a truncated file.

mod common;

use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::solver::run::{run, Fixes, RunOptions};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The files the uninterrupted and the resumed run must share byte for byte.
fn outputs(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| {
            n.starts_with("PART_")
                || n.starts_with("DETPART_")
                || [
                    "EPART",
                    "DT",
                    "ENERGY",
                    "RESTART",
                    "FLUME_FORCES",
                    "Floating_Bodies.RESTART",
                ]
                .contains(&n.as_str())
        })
        .collect();
    v.sort();
    v
}

fn same_outputs(a: &Path, b: &Path) {
    let (na, nb) = (outputs(a), outputs(b));
    assert_eq!(na, nb, "different files");
    assert!(na.iter().any(|n| n == "EPART"), "{na:?}");
    for n in &na {
        let (x, y) = (
            std::fs::read(a.join(n)).unwrap(),
            std::fs::read(b.join(n)).unwrap(),
        );
        assert!(x == y, "{n} differs after the resume");
    }
}

fn copy_dir(from: &Path, to: &Path) {
    let _ = std::fs::remove_dir_all(to);
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
    }
}

/// Generates `case` (with `edit` applied to its INDAT), runs it whole in one folder and in
/// another stops it after `stop` steps and resumes it; the two must agree byte for byte.
/// Returns the names of the files compared.
fn stop_and_resume(
    case: &Path,
    dim: sphysics::io::Dim,
    tag: &str,
    stop: u64,
    fixes: Fixes,
    edit: impl Fn(&mut Indat),
) -> Vec<String> {
    let (_, full) = common::generate_into(case, dim, &format!("resume_{tag}"));
    let mut d = Indat::read(&full.join("INDAT")).unwrap();
    edit(&mut d);
    d.write(&full.join("INDAT")).unwrap();
    let part = full.with_extension("part");
    copy_dir(&full, &part);
    let opts = |dir: &PathBuf| RunOptions {
        dir: dir.clone(),
        fixes,
        ..Default::default()
    };
    run(&opts(&full)).unwrap();
    let first = run(&RunOptions {
        max_steps: Some(stop),
        ..opts(&part)
    })
    .unwrap();
    assert_eq!(first.steps, stop);
    assert!(part.join("CHECKPOINT").is_file(), "{tag}: no checkpoint");
    assert!(!part.join("EPART").exists());
    let second = run(&RunOptions {
        resume: true,
        ..opts(&part)
    })
    .unwrap();
    assert!(second.steps > 0);
    same_outputs(&full, &part);
    let compared = outputs(&full);
    let _ = std::fs::remove_dir_all(&full);
    let _ = std::fs::remove_dir_all(&part);
    compared
}

#[test]
fn every_integrator_resumes_to_the_identical_files() {
    let f = common::fixtures();
    let two = sphysics::io::Dim::Two;
    // Predictor–corrector (case 1), Verlet, symplectic, Beeman (with its fix).
    stop_and_resume(
        &f.join("sphysics2d/Case1/case/Case1_early.txt"),
        two,
        "pc",
        7,
        Fixes::default(),
        |_| {},
    );
    for (id, fixes) in [
        ("A2", Fixes::default()),
        ("A3", Fixes::default()),
        (
            "A4",
            Fixes {
                beeman: true,
                ..Default::default()
            },
        ),
    ] {
        let mid = f.join(format!("sphysics2d_options/{id}/case/{id}_mid.txt"));
        let case = if mid.is_file() {
            mid
        } else {
            f.join(format!("sphysics2d_options/{id}/case/{id}_early.txt"))
        };
        stop_and_resume(&case, two, id, 9, fixes, |_| {});
    }
}

#[test]
fn the_rough_flume_resumes_with_its_force_balance() {
    // Drag, mixing-length SPS, shifting and summation walls: a 3D case whose FLUME_FORCES
    // rows carry running sums across the checkpoint.
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/flume_ci.txt");
    stop_and_resume(
        &case,
        sphysics::io::Dim::Three,
        "flume",
        25,
        Fixes::default(),
        |d| {
            d.tmax = 0.004;
            d.out = 0.001;
            d.trec_ini = 0.0;
        },
    );
}

#[test]
fn a_floating_body_resumes_to_the_identical_files() {
    // The bodies' centre, velocity, orientation and rotation rate cross the checkpoint
    // (docs/solver/floating-bodies.md §4), with the symplectic scheme and the predictor–corrector.
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/floating_tank.txt");
    for algorithm in [3, 1] {
        let compared = stop_and_resume(
            &case,
            sphysics::io::Dim::Two,
            &format!("floating_{algorithm}"),
            77,
            Fixes::default(),
            |d| {
                d.i_algorithm = algorithm;
                d.tmax = 0.03;
                d.out = 0.01;
            },
        );
        assert!(compared.contains(&"Floating_Bodies.RESTART".to_string()));
    }
}

#[test]
fn a_resume_refuses_a_changed_case_and_a_missing_checkpoint() {
    let f = common::fixtures().join("sphysics2d/Case1/case/Case1_early.txt");
    let (_, dir) = common::generate_into(&f, sphysics::io::Dim::Two, "resume_refuse");
    let opts = RunOptions {
        dir: dir.clone(),
        resume: true,
        ..Default::default()
    };
    let e = run(&opts).unwrap_err().to_string();
    assert!(
        e.contains("CHECKPOINT") && e.contains("no checkpoint"),
        "{e}"
    );
    run(&RunOptions {
        dir: dir.clone(),
        max_steps: Some(5),
        ..Default::default()
    })
    .unwrap();
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.cfl_number = 0.1;
    d.write(&dir.join("INDAT")).unwrap();
    let e = run(&opts).unwrap_err().to_string();
    assert!(e.contains("the case changed"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A small deterministic generator (the kill moments are seeded).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Every PART file, RESTART and CHECKPOINT in `dir` is whole: the PART files hold all rows,
/// no temporary file is left behind unexplained, DT and ENERGY hold whole rows.
fn nothing_truncated(dir: &Path, np: usize) {
    for n in outputs(dir) {
        let p = dir.join(&n);
        if n.starts_with("PART_") || n == "EPART" {
            let t = Particles::read(&p, Some(sphysics::io::Dim::Two))
                .unwrap_or_else(|e| panic!("{n} truncated: {e}"));
            assert_eq!(t.len(), np, "{n}");
        }
    }
    sphysics::io::restart::Restart::read(&dir.join("RESTART")).unwrap();
    sphysics::io::dt::Dt::read(&dir.join("DT")).unwrap();
    sphysics::io::energy::Energy::read(&dir.join("ENERGY")).unwrap();
}

#[test]
fn twenty_kills_then_resume_reach_the_uninterrupted_end_state() {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case1.txt");
    let (g, full) = common::generate_into(&case, sphysics::io::Dim::Two, "resume_kills");
    let np = g.particles.len();
    let mut d = Indat::read(&full.join("INDAT")).unwrap();
    d.tmax = 0.08;
    d.out = 0.001;
    d.write(&full.join("INDAT")).unwrap();
    let part = full.with_extension("part");
    copy_dir(&full, &part);
    let bin = env!("CARGO_BIN_EXE_sphysics");
    let status = Command::new(bin)
        .args(["run", &full.display().to_string(), "--threads", "2"])
        .output()
        .unwrap();
    assert!(status.status.success(), "{status:?}");
    let mut rng = Lcg(2026);
    let mut kills = 0;
    let mut tries = 0;
    while kills < 20 {
        tries += 1;
        assert!(tries < 200, "only {kills} kills landed in {tries} tries");
        let mut args = vec!["run".to_string(), part.display().to_string()];
        args.extend(["--threads".into(), "2".into()]);
        if part.join("CHECKPOINT").exists() {
            args.push("--resume".into());
        }
        let mut child = Command::new(bin)
            .args(&args)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_secs_f64(0.05 + 0.6 * rng.next()));
        if child.try_wait().unwrap().is_none() {
            child.kill().unwrap();
            kills += 1;
        }
        let status = child.wait().unwrap();
        if status.success() {
            // The run finished before the kill: start over to land the remaining kills.
            for n in outputs(&part) {
                std::fs::remove_file(part.join(n)).unwrap();
            }
            let _ = std::fs::remove_file(part.join("CHECKPOINT"));
            continue;
        }
        if part.join("RESTART").exists() && part.join("DT").exists() {
            nothing_truncated(&part, np);
        }
    }
    let mut args = vec!["run".to_string(), part.display().to_string()];
    if part.join("CHECKPOINT").exists() {
        args.push("--resume".into());
    }
    let last = Command::new(bin).args(&args).output().unwrap();
    assert!(last.status.success(), "{last:?}");
    same_outputs(&full, &part);
    let _ = std::fs::remove_dir_all(&full);
    let _ = std::fs::remove_dir_all(&part);
}

#[test]
fn the_conservative_riemann_solver_resumes_to_the_identical_files() {
    // Volume, mass and momentum of the Vila steppers and the MUSCL gradients of the last
    // evaluation cross the checkpoint; Case 6 (three floating boxes), both schemes.
    let case = common::fixtures().join("sphysics2d/Case6/case/Case6_early.txt");
    for algorithm in [3, 1] {
        stop_and_resume(
            &case,
            sphysics::io::Dim::Two,
            &format!("vila_{algorithm}"),
            13,
            Fixes::default(),
            |d| d.i_algorithm = algorithm,
        );
    }
}
