//! The conservative (Vila) Riemann solver (issue 38, docs/solver/riemann.md §3; its pair fluxes'
//! exact exchange of mass and momentum is in `tests/solver_invariants.rs`): Case 7
//! (focused-wave paddle, repulsive walls, Vila with TVD) and Case 6 (the same with three floating boxes) follow the Fortran's early
//! runs to the bounds measured here, and the options SPHysics does not build are refused.

mod common;

use sphysics::io::energy::Energy;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};

/// The largest |Δ| of a column over all particles.
fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// One kept frame of an early run: its name, ours, the Fortran's.
type Frame = (String, Particles, Particles);

/// Runs the early case `name` (Case6 or Case7); returns the kept Fortran frames beside ours,
/// and the run's folder.
fn early(name: &str) -> (Vec<Frame>, std::path::PathBuf) {
    let root = common::fixtures().join(format!("sphysics2d/{name}"));
    let case = root.join(format!("case/{name}_early.txt"));
    let (_, dir) = common::generate_into(&case, Dim::Two, &format!("vila_{name}"));
    run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap_or_else(|e| panic!("{name}: {e}"));
    let reference = root.join("early/solver");
    let mut names: Vec<String> = std::fs::read_dir(&reference)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("PART_"))
        .collect();
    names.sort();
    assert!(names.len() >= 3, "{name}: {names:?}");
    let frames = names
        .into_iter()
        .map(|n| {
            let a = Particles::read(&dir.join(&n), None).unwrap();
            let b = Particles::read(&reference.join(&n), None).unwrap();
            (n, a, b)
        })
        .collect();
    (frames, dir)
}

/// Per frame, max |Δx|, |Δu|, |Δρ|, |Δm| (x and z, u and w) over the particles in `range`.
fn diffs(frames: &[Frame], range: std::ops::Range<usize>) -> Vec<(String, [f64; 4])> {
    frames
        .iter()
        .map(|(n, a, b)| {
            let d = |x: &[f64], y: &[f64]| max_diff(&x[range.clone()], &y[range.clone()]);
            (
                n.clone(),
                [
                    d(&a.x, &b.x).max(d(&a.z, &b.z)),
                    d(&a.u, &b.u).max(d(&a.w, &b.w)),
                    d(&a.rho, &b.rho),
                    d(&a.m, &b.m),
                ],
            )
        })
        .collect()
}

fn within(rows: &[(String, [f64; 4])], bound: [f64; 4], what: &str) {
    for (n, d) in rows {
        println!(
            "{what} {n}: |dx| {:.2e} |du| {:.2e} |drho| {:.2e} |dm| {:.2e}",
            d[0], d[1], d[2], d[3]
        );
        for k in 0..4 {
            assert!(d[k] <= bound[k], "{what} {n}: {d:?} beyond {bound:?}");
        }
    }
}

/// Case 7 with the Vila solver, 7 steps: positions within the 5e-6 m; velocities,
/// densities and the (evolving) mass column within the bounds measured at the last frame
/// (1.2e-3 m/s, 1.0e-2 kg/m³, 3.6e-6 kg: docs/solver/riemann.md §3.1), the DT times within
/// 1e-6 s; the ENERGY file's thermal column is −Ek as the Fortran's is.
#[test]
fn case7_vila_early_follows_the_fortran() {
    let (frames, dir) = early("Case7");
    let rows = diffs(&frames, 753..8604);
    within(&rows, [5e-6, 2e-3, 1.5e-2, 5e-6], "Case7 fluid");
    // The first frame (two steps) is within the step-level tolerances.
    let first = rows[0].1;
    assert!(first[1] <= 2e-4 && first[2] <= 5e-3, "{first:?}");
    let ours = sphysics::io::dt::Dt::read(&dir.join("DT")).unwrap();
    let theirs =
        sphysics::io::dt::Dt::read(&common::fixtures().join("sphysics2d/Case7/early/solver/DT"))
            .unwrap();
    assert_eq!(ours.rows.len(), theirs.rows.len());
    for (a, b) in ours.rows.iter().zip(&theirs.rows) {
        assert!(
            (f64::from(a.time) - f64::from(b.time)).abs() <= 1e-6,
            "{a:?} {b:?}"
        );
        assert!((a.dt_new / b.dt_new - 1.0).abs() <= 1e-4, "{a:?} {b:?}");
    }
    let e = Energy::read(&dir.join("ENERGY")).unwrap();
    let f = Energy::read(&common::fixtures().join("sphysics2d/Case7/early/solver/ENERGY")).unwrap();
    let peak = f.rows.iter().map(|r| r[1].abs()).fold(0.0f64, f64::max);
    for (a, b) in e.rows.iter().zip(&f.rows) {
        assert_eq!(a[3], -a[1], "thermal column is -Ek: {a:?}");
        assert!((a[1] - b[1]).abs() <= 2e-3 * peak, "Ek {a:?} vs {b:?}");
        assert!((a[3] - b[3]).abs() <= 2e-3 * peak, "TE {a:?} vs {b:?}");
    }
    // Mass moves between particles but its total is kept.
    let ipart = Particles::read(&dir.join("IPART"), None).unwrap();
    let last = Particles::read(&dir.join("EPART"), None).unwrap();
    let (m0, m1): (f64, f64) = (ipart.m[753..].iter().sum(), last.m[753..].iter().sum());
    assert!((m1 - m0).abs() <= 1e-6 * m0, "{m0} {m1}");
    assert!(max_diff(&ipart.m[753..], &last.m[753..]) > 1e-7);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Case 6 (Vila, three floating boxes, the third spinning at 10 rad/s), 36 steps: the fluid
/// within the bounds measured at the last frame (9.4e-6 m, 4.6e-3 m/s, 6.0e-2 kg/m³,
/// 1.4e-5 kg, largest on the beach slope as in Case 7); the two boxes released at rest
/// (particles 519–574) within 4.5e-6 m and 1.05e-3 m/s (measured); the spinning box lags the
/// Fortran's by a fixed angle of ω0·(dt0 + dt1) = 3.2e-3 rad from the first frame on
/// (docs/solver/riemann.md §3.1): 0.98–1.10e-4 m, 2.9e-3 m/s.
#[test]
fn case6_vila_with_floating_bodies_early() {
    let (frames, dir) = early("Case6");
    // 36 steps: the sloped-bed difference of Case 7 grows further (largest on the beach).
    within(
        &diffs(&frames, 602..5856),
        [1.5e-5, 7e-3, 9e-2, 2.2e-5],
        "Case6 fluid",
    );
    within(
        &diffs(&frames, 518..574),
        [7e-6, 1.6e-3, 1.0, 1.0],
        "Case6 boxes 1-2",
    );
    let spin = diffs(&frames, 574..602);
    within(&spin, [1.6e-4, 4.5e-3, 1.0, 1.0], "Case6 box 3");
    // The lag is there (a fixed offset, not a drift): at least 0.9e-4 m in every frame.
    assert!(spin.iter().all(|(_, d)| d[0] > 0.9e-4), "{spin:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// SPHysics builds the conservative pair routines for repulsive walls and the conservative
/// steppers for the predictor–corrector and symplectic schemes only.
#[test]
fn vila_outside_what_sphysics_builds_is_refused_at_its_record() {
    let (e, stepped) = common::indat_run_error("vila_dbc", |d| d.i_riemann_solver = 1);
    assert!(!stepped);
    assert!(
        e.contains("INDAT:41") && e.contains("repulsive walls"),
        "{e}"
    );
    let root = common::fixtures().join("sphysics2d/Case7");
    let (_, dir) =
        common::generate_into(&root.join("case/Case7_early.txt"), Dim::Two, "vila_verlet");
    let p = dir.join("INDAT");
    let mut d = sphysics::io::indat::Indat::read(&p).unwrap();
    d.i_algorithm = 2;
    d.write(&p).unwrap();
    let e = common::run_error(&dir);
    assert!(e.contains("INDAT:41") && e.contains("symplectic"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
