//! Bit-identity guard: the FNV-1a hashes of every file the solver writes for three short runs
//! (case 1 early: artificial viscosity; V3 early: laminar + SPS; C2 early: kernel-gradient
//! correction) and of the 3D tank at rest to 0.1 s are pinned. New physics that a case does not select (the rough-channel model of
//! issue 5, repulsive walls, moving bodies, ...) must leave these bytes unchanged; a deliberate
//! change of the plain solver updates `tests/golden_outputs.txt` with
//! `SPHYSICS_BLESS=1 cargo test --release --test golden_outputs`.

mod common;

use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};
use std::path::Path;

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

fn hashes(case: &Path, tag: &str) -> Vec<String> {
    hashes_with(case, tag, Dim::Two, None)
}

fn hashes_with(case: &Path, tag: &str, dim: Dim, tmax: Option<f64>) -> Vec<String> {
    let (_, dir) = common::generate_into(case, dim, tag);
    run(&RunOptions {
        dir: dir.clone(),
        tmax,
        ..Default::default()
    })
    .unwrap();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| {
            n.starts_with("PART_") || ["EPART", "DT", "ENERGY", "RESTART"].contains(&n.as_str())
        })
        .collect();
    names.sort();
    let out = names
        .iter()
        .map(|n| {
            format!(
                "{tag} {n} {:016x}",
                fnv1a(&std::fs::read(dir.join(n)).unwrap())
            )
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    out
}

#[test]
fn plain_solver_outputs_are_unchanged() {
    let f = common::fixtures();
    let mut got = Vec::new();
    got.extend(hashes(
        &f.join("sphysics2d/Case1/case/Case1_early.txt"),
        "case1_early",
    ));
    got.extend(hashes(
        &f.join("sphysics2d_options/V3/case/V3_early.txt"),
        "v3_early",
    ));
    got.extend(hashes(
        &f.join("sphysics2d_options/C2/case/C2_early.txt"),
        "c2_early",
    ));
    // 3D: the tank at rest to 0.1 s (its hashes were first taken with the solver as it was
    // before the rough-channel model, whose drag and tilted gravity live in the 3D run loop).
    got.extend(hashes_with(
        Path::new("tests/tank_3d.txt"),
        "tank3d_0.1s",
        Dim::Three,
        Some(0.1),
    ));
    let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden_outputs.txt");
    let text = got.join("\n") + "\n";
    if std::env::var_os("SPHYSICS_BLESS").is_some() {
        std::fs::write(&golden, &text).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&golden).unwrap();
    assert!(got.len() > 20, "{got:?}");
    assert_eq!(
        text, want,
        "solver outputs changed (see the module comment)"
    );
}
