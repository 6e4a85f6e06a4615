//! Acceptance (issue 4): results do not depend on the thread count — `--threads 1` and
//! `--threads 2` write byte-identical PART files (2D case 1 and 3D case 5).

mod common;

use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};
use std::path::{Path, PathBuf};

fn run_with_threads(case_file: &Path, dim: Dim, tmax: f64, threads: usize) -> PathBuf {
    let stem = case_file.file_stem().unwrap().to_string_lossy();
    let (_, dir) = common::generate_into(case_file, dim, &format!("det_{stem}_{threads}"));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        run(&RunOptions {
            dir: dir.clone(),
            tmax: Some(tmax),
            ..Default::default()
        })
        .unwrap()
    });
    dir
}

fn same_outputs(a: &Path, b: &Path) -> usize {
    let mut n = 0;
    for e in std::fs::read_dir(a).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with("PART_") || name == "EPART" || name == "DT" || name == "ENERGY" {
            let x = std::fs::read(&p).unwrap();
            let y = std::fs::read(b.join(&name)).unwrap();
            assert!(x == y, "{name} differs between 1 and 2 threads");
            n += 1;
        }
    }
    n
}

#[test]
fn one_and_two_threads_give_identical_files_2d() {
    let case = common::fixtures().join("sphysics2d/Case1/case/Case1_early.txt");
    let a = run_with_threads(&case, Dim::Two, 0.0021, 1);
    let b = run_with_threads(&case, Dim::Two, 0.0021, 2);
    assert!(same_outputs(&a, &b) >= 12);
}

#[test]
fn one_and_two_threads_give_identical_files_3d() {
    let case = common::fixtures().join("sphysics3d_case5/Case5.txt");
    // A PART every 0.01 s in the case; run 0.012 s (a few dozen steps) to get one.
    let a = run_with_threads(&case, Dim::Three, 0.012, 1);
    let b = run_with_threads(&case, Dim::Three, 0.012, 2);
    assert!(same_outputs(&a, &b) >= 4);
}
