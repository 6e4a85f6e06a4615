//! 3D solver checks (issue 4). The run of test case 5 to 0.6 s takes a few minutes on 2 cores,
//! so it is `#[ignore]`d in CI; run it with
//! `cargo test --release --test solver_3d -- --ignored --nocapture`.

mod common;

use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};

#[test]
#[ignore = "several minutes: run with --ignored"]
fn case5_runs_to_0_6_s_conserving_mass_and_losing_no_particle() {
    let f = common::fixtures().join("sphysics3d_case5/Case5.txt");
    let (g, dir) = common::generate_into(&f, Dim::Three, "case5");
    // A PART every 0.05 s.
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.out = 0.05;
    d.write(&dir.join("INDAT")).unwrap();
    let nb = d.nb as usize;
    let s = run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(0.6),
        ..Default::default()
    })
    .unwrap();
    assert_eq!(s.lost, 0, "particles lost");
    let ipart = &g.particles;
    let reservoir: Vec<usize> = (nb..ipart.len()).filter(|&i| ipart.x[i] < 0.45).collect();
    // Masses never change: every PART file's mass column equals IPART's, digit for digit.
    let m0: f64 = Particles::read(&dir.join("IPART"), Some(Dim::Three))
        .unwrap()
        .m
        .iter()
        .sum();
    let dt = sphysics::io::dt::Dt::read(&dir.join("DT")).unwrap();
    println!("| t (s) | reservoir front x (m) | fluid Ek (J) | fluid Ep (J) |");
    println!("|---|---|---|---|");
    let mut reached = None;
    let mut names: Vec<String> = (1..)
        .map(|k| format!("PART_{k:04}"))
        .take_while(|n| dir.join(n).exists())
        .collect();
    names.push("EPART".into());
    assert!(names.len() >= 12, "{names:?}");
    for (k, name) in names.iter().enumerate() {
        let t = Particles::read(&dir.join(name), Some(Dim::Three)).unwrap();
        let m: f64 = t.m.iter().sum();
        assert_eq!(m, m0, "mass changed in {name}");
        let xs: Vec<f64> = reservoir.iter().map(|&i| t.x[i]).collect();
        let front = common::front(&xs);
        let (mut ek, mut ep) = (0.0, 0.0);
        for i in nb..t.len() {
            ek += 0.5 * t.m[i] * (t.u[i].powi(2) + t.v[i].powi(2) + t.w[i].powi(2));
            ep += 9.81 * t.m[i] * t.z[i];
        }
        let time = dt.rows[k].time;
        if reached.is_none() && front >= 0.9 {
            reached = Some(time);
        }
        println!("| {time:.4} | {front:.4} | {ek:.3} | {ep:.3} |");
    }
    println!("front reaches the column (x = 0.9 m) at t ≈ {reached:?} s");
    assert!(reached.is_some(), "the front never reached the column");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Front (99.5th percentile of fluid x) and kinetic energy per unit width.
fn front_and_ke(t: &Particles, nb: usize, width: f64) -> (f64, f64) {
    let front = common::front(&t.x[nb..]);
    let mut ke = 0.0;
    for i in nb..t.len() {
        let v2 = t.u[i].powi(2) + t.w[i].powi(2) + t.v.get(i).map_or(0.0, |v| v * v);
        ke += 0.5 * t.m[i] * v2;
    }
    (front, ke / width)
}

#[test]
#[ignore = "about 8 minutes on 2 cores: run with --ignored"]
fn quasi_2d_3d_case1_follows_the_2d_fortran() {
    // Case 1 extruded over 4 spacings in y with periodic y; the 3D h coefficient 0.7512 =
    // 0.92·√(2/3) gives the 2D run's h (0.0390335 vs 0.0390323 m).
    let f = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/quasi2d_case1_3d.txt");
    let (g, dir) = common::generate_into(&f, Dim::Three, "q2d");
    let nb3 = g.indat.nb as usize;
    let s = run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(1.05),
        ..Default::default()
    })
    .unwrap();
    // With h = 1.3 dx (the 2D h) the 3D walls are thinner than usual: a few particles escape
    // through the right wall at the impact (19 by t = 1 s; the 2D Fortran loses 1).
    println!("particles lost: {}", s.lost);
    let fortran = common::fixtures().join("sphysics2d/Case1/short");
    let mut rows = Vec::new();
    for name in ["PART_0001", "PART_0002", "PART_0005", "PART_0010"] {
        let a = front_and_ke(
            &Particles::read(&dir.join(name), Some(Dim::Three)).unwrap(),
            nb3,
            0.12,
        );
        let b = front_and_ke(
            &Particles::read(&fortran.join(name), Some(Dim::Two)).unwrap(),
            801,
            1.0,
        );
        rows.push((name, a, b));
    }
    let ke_peak = rows.iter().map(|r| r.2 .1).fold(0.0, f64::max);
    for (name, a, b) in &rows {
        println!(
            "{name}: front 3D {:.4} vs 2D Fortran {:.4} m; KE/width {:.1} vs {:.1} J/m",
            a.0, b.0, a.1, b.1
        );
        assert!(
            (a.0 - b.0).abs() <= 0.05 * b.0,
            "{name}: front {} vs {}",
            a.0,
            b.0
        );
        assert!(
            (a.1 - b.1).abs() <= 0.05 * ke_peak,
            "{name}: KE {} vs {}",
            a.1,
            b.1
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
