//! `sphysics diff` (issue 6): a fixture folder against itself and against doctored copies,
//! and the refusal of folders that are not the same case.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::post::diff::{diff_dirs, Tolerances};

/// Copies a fixture run folder and its `../gen` beside it into a temporary folder; returns
/// the copy of the run folder.
fn copy_run(run: &Path, tag: &str) -> PathBuf {
    let root = std::env::temp_dir().join(format!("sphysics_diff_{tag}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    for (from, to) in [
        (run.to_path_buf(), root.join("run")),
        (run.join("../gen"), root.join("gen")),
    ] {
        std::fs::create_dir_all(&to).unwrap();
        for e in std::fs::read_dir(&from).unwrap() {
            let p = e.unwrap().path();
            if p.is_file() {
                std::fs::copy(&p, to.join(p.file_name().unwrap())).unwrap();
            }
        }
    }
    root.join("run")
}

fn sphysics(args: &[&Path]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("diff")
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn case1_short() -> PathBuf {
    common::fixtures().join("sphysics2d/Case1/short")
}

#[test]
fn a_folder_against_itself_is_all_zero_and_exits_0() {
    let f = case1_short();
    let (code, out, err) = sphysics(&[&f, &f]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("WITHIN TOLERANCE"), "{out}");
    let r = diff_dirs(&f, &f, &Tolerances::default()).unwrap();
    assert_eq!(
        r.frames.len(),
        5,
        "PART_0001, 0002, 0005, 0010 and EPART are kept"
    );
    assert!(r.missing_in_a.is_empty() && r.missing_in_b.is_empty());
    for fr in &r.frames {
        assert!(fr
            .fields
            .iter()
            .all(|s| s.max_abs == 0.0 && s.rms_abs == 0.0));
        assert_eq!(fr.derived.front.0, fr.derived.front.1);
        assert_eq!(fr.derived.surface, 0.0);
        assert!(fr.time_a.is_some());
    }
    // DT rows pair the kept frames with their times: PART_0005 is the 5th PART row.
    let t5 = r
        .frames
        .iter()
        .find(|f| f.name == "PART_0005")
        .unwrap()
        .time_b
        .unwrap();
    let dt = sphysics::io::dt::Dt::read(&f.join("DT")).unwrap();
    assert_eq!(t5, f64::from(dt.rows[4].time));
    assert_eq!(r.dt.as_ref().unwrap().max_abs, vec![0.0; 4]);
}

#[test]
fn one_particle_moved_by_a_millimetre_is_found() {
    let f = case1_short();
    let copy = copy_run(&f, "moved");
    let mut p = Particles::read(&copy.join("PART_0005"), Some(Dim::Two)).unwrap();
    p.z[3000] += 1e-3; // particle 3001, a fluid particle (nb = 801)
    p.write(&copy.join("PART_0005")).unwrap();
    let (code, out, _) = sphysics(&[&copy, &f]);
    assert_eq!(code, 3, "{out}");
    assert!(out.contains("OUTSIDE TOLERANCE"), "{out}");
    assert!(
        out.contains("PART_0005 z:"),
        "the failing check names frame and field:\n{out}"
    );
    let r = diff_dirs(&copy, &f, &Tolerances::default()).unwrap();
    let fr = r.frames.iter().find(|x| x.name == "PART_0005").unwrap();
    let z = fr
        .fields
        .iter()
        .find(|s| s.field == "z" && s.kind == "fluid")
        .unwrap();
    assert_eq!(z.worst, 3001);
    // Written back with e16.8: the moved value is rounded to 8 significant digits.
    assert!((z.max_abs - 1e-3).abs() < 1e-7, "{z:?}");
    assert!((z.worst_a - z.worst_b - 1e-3).abs() < 1e-7);
    // Nothing else moved.
    for fr2 in &r.frames {
        for s in &fr2.fields {
            if !(fr2.name == "PART_0005" && s.field == "z" && s.kind == "fluid") {
                assert_eq!(s.max_abs, 0.0, "{} {} {}", fr2.name, s.kind, s.field);
            }
        }
    }
    let _ = std::fs::remove_dir_all(copy.parent().unwrap());
}

#[test]
fn a_deleted_frame_is_reported_missing() {
    let f = case1_short();
    let copy = copy_run(&f, "deleted");
    std::fs::remove_file(copy.join("PART_0002")).unwrap();
    let (code, out, _) = sphysics(&[&copy, &f]);
    assert_eq!(code, 3, "{out}");
    assert!(out.contains("missing in A: PART_0002"), "{out}");
    let r = diff_dirs(&copy, &f, &Tolerances::default()).unwrap();
    assert_eq!(r.missing_in_a, ["PART_0002"]);
    assert_eq!(r.frames.len(), 4);
    let _ = std::fs::remove_dir_all(copy.parent().unwrap());
}

#[test]
fn folders_of_different_cases_are_refused() {
    let two = case1_short();
    let three = common::fixtures().join("sphysics3d_case5");
    let (code, out, err) = sphysics(&[&two, &three]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(
        err.contains("not the same case") && err.contains("2D") && err.contains("3D"),
        "{err}"
    );
    let other = common::fixtures().join("sphysics2d/Case2/short");
    let (code, _, err) = sphysics(&[&two, &other]);
    assert_eq!(code, 1);
    assert!(
        err.contains("not the same case") && err.contains("np ="),
        "{err}"
    );
    // Same particles, another order: IPART reversed in the copy.
    let copy = copy_run(&two, "order");
    let gen = copy.join("../gen/IPART");
    let mut p = Particles::read(&gen, Some(Dim::Two)).unwrap();
    p.x.swap(900, 901);
    p.z.swap(900, 901);
    p.write(&gen).unwrap();
    let (code, _, err) = sphysics(&[&copy, &two]);
    assert_eq!(code, 1);
    assert!(
        err.contains("particle order") && err.contains("particle 901"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(copy.parent().unwrap());
}

#[test]
fn three_d_runs_are_compared_field_by_field() {
    // Two steps of the 3D tank, and a copy with one particle's y moved by 2 mm.
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tank_3d.txt");
    let (_, dir) = common::generate_into(&case, Dim::Three, "diff3d");
    let mut d = sphysics::io::indat::Indat::read(&dir.join("INDAT")).unwrap();
    d.out = 0.0002;
    d.write(&dir.join("INDAT")).unwrap();
    sphysics::solver::run::run(&sphysics::solver::run::RunOptions {
        dir: dir.clone(),
        tmax: Some(0.0004),
        ..Default::default()
    })
    .unwrap();
    let copy = dir.with_extension("copy");
    let _ = std::fs::remove_dir_all(&copy);
    std::fs::create_dir_all(&copy).unwrap();
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, copy.join(p.file_name().unwrap())).unwrap();
    }
    let mut p = Particles::read(&copy.join("EPART"), Some(Dim::Three)).unwrap();
    let i = p.len() - 1;
    p.y[i] += 2e-3;
    p.write(&copy.join("EPART")).unwrap();
    let (code, out, _) = sphysics(&[&copy, &dir]);
    assert_eq!(code, 3, "{out}");
    assert!(out.contains("3D") && out.contains("EPART y:"), "{out}");
    let r = diff_dirs(&copy, &dir, &Tolerances::default()).unwrap();
    let e = r.frames.iter().find(|f| f.name == "EPART").unwrap();
    let y = e
        .fields
        .iter()
        .find(|s| s.field == "y" && s.kind == "fluid")
        .unwrap();
    assert_eq!(y.worst, i + 1);
    assert!((y.max_abs - 2e-3).abs() < 1e-8, "{y:?}");
    let (code, _, _) = sphysics(&[&dir, &dir]);
    assert_eq!(code, 0);
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&copy);
}
