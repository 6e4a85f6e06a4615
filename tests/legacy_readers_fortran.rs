//! Legacy post-processing compatibility, checked on the original Fortran's own files in
//! `../shared/fixtures`: every strict reader (`tests/common/legacy/mod.rs`) and `numpy.loadtxt`
//! accept them (a reader that rejects them is wrong).

mod common;
#[path = "common/legacy/mod.rs"]
mod legacy;

use legacy::folders::check_folder;
use legacy::numpy::{indat_json, run_python, to_json};
use legacy::readers::{indat_records, textread_dt};
use sphysics::io::Dim;
use std::path::PathBuf;

/// Every fixture folder that holds legacy output files, with the INDAT that goes with it.
fn fixture_folders() -> Vec<(PathBuf, Option<PathBuf>)> {
    let fx = common::fixtures();
    let mut dirs: Vec<PathBuf> = common::walk(&fx)
        .into_iter()
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n == "IPART"
                || n == "EPART"
                || n == "DT"
                || n == "ENERGY"
                || n == "matlabin"
                || n.starts_with("PART_")
        })
        .map(|p| p.parent().unwrap().to_path_buf())
        .collect();
    dirs.sort();
    dirs.dedup();
    dirs.into_iter()
        .map(|d| {
            let own = d.join("INDAT");
            let sibling = d.parent().unwrap().join("gen/INDAT");
            let ind = [own, sibling].into_iter().find(|p| p.exists());
            (d, ind)
        })
        .collect()
}

#[test]
fn the_fortran_files_pass_the_legacy_readers() {
    let fx = common::fixtures();
    let mut n_dirs = 0;
    let mut n_tables = 0;
    for (dir, indat) in fixture_folders() {
        let dim = if dir.starts_with(fx.join("sphysics3d_case5")) {
            Dim::Three
        } else {
            Dim::Two
        };
        let rep = check_folder(&dir, indat.as_deref(), dim, false);
        n_dirs += 1;
        n_tables += rep.tables.len();
    }
    println!("{n_dirs} fixture folders, {n_tables} PART-format files");
    assert!(
        n_dirs >= 20 && n_tables >= 50,
        "too few fixture files found: {n_dirs} folders, {n_tables} files"
    );
    // Among them, case 1's generator INDAT and short-run DT, and the 3D case 5's INDAT.
    let c1 = fx.join("sphysics2d/Case1");
    let g = indat_records(
        &std::fs::read_to_string(c1.join("gen/INDAT")).unwrap(),
        Dim::Two,
    )
    .unwrap();
    assert_eq!((g.np, g.nb, g.nbf, g.r4_width), (5123, 801, 801, 17));
    assert_eq!(
        textread_dt(&std::fs::read_to_string(c1.join("short/DT")).unwrap())
            .unwrap()
            .len(),
        11
    );
    let g3 = indat_records(
        &std::fs::read_to_string(fx.join("sphysics3d_case5/INDAT")).unwrap(),
        Dim::Three,
    )
    .unwrap();
    assert_eq!(
        (g3.np, g3.nb, g3.nbf, g3.r4_width),
        (29814, 13987, 13987, 16)
    );
}

#[test]
fn numpy_reads_the_fortran_files() {
    let fx = common::fixtures();
    let c1 = fx.join("sphysics2d/Case1");
    let rep2 = check_folder(
        &c1.join("gen"),
        Some(&c1.join("gen/INDAT")),
        Dim::Two,
        false,
    );
    let rep2s = check_folder(
        &c1.join("short"),
        Some(&c1.join("gen/INDAT")),
        Dim::Two,
        false,
    );
    let c5 = fx.join("sphysics3d_case5");
    let rep3 = check_folder(&c5, Some(&c5.join("INDAT")), Dim::Three, false);
    let ind: Vec<(PathBuf, serde_json::Value)> = [&rep2, &rep3]
        .iter()
        .map(|r| {
            let (p, v) = r.indat.as_ref().unwrap();
            (p.clone(), indat_json(v))
        })
        .collect();
    assert_eq!(rep2s.tables.len(), 5);
    run_python(&to_json(&[&rep2, &rep2s, &rep3], &ind), "fortran");
}
