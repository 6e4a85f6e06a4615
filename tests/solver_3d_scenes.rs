//! Issue 38, 3D: the guide's 3D test cases with repulsive walls and moving objects — Case 3
//! (piston-flap paddle), Case 4 (sliding wedge) and Case 7 (paddle driven by
//! `FocusWavePaddle.dat`, Parshikov Riemann solver with TVD), and Case 6 (floating boxes, the
//! Vila Riemann solver) — generate and run without a
//! health-check stop, keep their mass exactly, and move their paddle or wedge particles on
//! the prescribed path to 1e-6 m. Run with a fixed time step (INDAT's initial dt) so that the
//! step-start time of the last step is known exactly: (N − 1) REAL(4) additions of dt.

mod common;

use sphysics::io::indat::Indat;
use sphysics::io::paddle::PaddleMotion;
use sphysics::io::part::Particles;
use sphysics::io::tsunami::TsunamiLandslide;
use sphysics::io::wavemaker::Wavemaker;
use sphysics::io::wedge::WedgeMotion;
use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};
use std::path::{Path, PathBuf};

const STEPS: u64 = 30;

/// Generates `legacy_inputs/{name}.txt` in 3D, switches the variable time step off, runs
/// [`STEPS`] steps; returns the folder, the initial particles, INDAT and the last step's start
/// time.
fn run_case(name: &str) -> (PathBuf, Particles, Indat, f64) {
    let case = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("legacy_inputs")
        .join(format!("{name}.txt"));
    let (g, dir) = common::generate_into(&case, Dim::Three, &format!("scene3d_{name}"));
    let mut d = g.indat.clone();
    d.ivar_dt = 0;
    d.write(&dir.join("INDAT")).unwrap();
    // The run stops at the first step end at or past tmax: STEPS steps of dt.
    run(&RunOptions {
        dir: dir.clone(),
        tmax: Some((STEPS as f64 - 0.5) * f64::from(d.dt)),
        ..Default::default()
    })
    .unwrap_or_else(|e| panic!("{name}: {e}"));
    let mut t = 0.0f32;
    for _ in 0..STEPS - 1 {
        t += d.dt;
    }
    // The particle file as written (the masses as the run read them).
    let ipart = Particles::read(&dir.join("IPART"), None).unwrap();
    assert_eq!(ipart.len(), g.particles.len());
    (dir, ipart, d, f64::from(t))
}

fn check_mass(name: &str, ipart: &Particles, end: &Particles) {
    assert_eq!(ipart.m, end.m, "{name}: the masses changed");
}

#[test]
fn case3_3d_flap_paddle_follows_its_motion() {
    let (dir, ini, d, t) = run_case("Case3_3D");
    let end = Particles::read(&dir.join("EPART"), None).unwrap();
    check_mass("Case3_3D", &ini, &end);
    let w = Wavemaker::read(&dir.join("wavemaker")).unwrap();
    let p = &w.paddles[0];
    assert_eq!(p.i_paddle_type, 2);
    let omega = 2.0 * std::f64::consts::PI / f64::from(p.frequencies[0].period);
    let (swl, fl) = (f64::from(p.paddle_swl), f64::from(p.flap_length));
    let mut worst = 0.0f64;
    for k in (p.nwavemaker_ini - 1) as usize..p.nwavemaker_end as usize {
        let zf = 1.0 + (end.z[k] - swl) / (swl + fl);
        let x = f64::from(p.x_paddle_centre) + zf * 0.5 * f64::from(p.stroke) * (omega * t).cos();
        worst = worst.max((end.x[k] - x).abs());
        assert_eq!(end.z[k], ini.z[k], "the flap moves in x only");
    }
    assert!(worst <= 1e-6, "paddle off its path by {worst:e} m");
    assert!(d.nbf < d.nb);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn case4_3d_wedge_slides_down_its_trajectory() {
    let (dir, ini, d, t) = run_case("Case4_3D");
    let end = Particles::read(&dir.join("EPART"), None).unwrap();
    check_mass("Case4_3D", &ini, &end);
    let slope = f64::from(
        TsunamiLandslide::read(&dir.join("Tsunami_Landslide.txt"))
            .unwrap()
            .bslope
            .unwrap(),
    );
    let m = WedgeMotion::read(&dir.join("Benchmark_4_run30.txt")).unwrap();
    let i = m.t.iter().position(|&ti| ti >= t).unwrap();
    let f = (t - m.t[i - 1]) / (m.t[i] - m.t[i - 1]);
    let cm = f64::from(0.01f32);
    let shift = cm * m.x_cm[i - 1] + f * (cm * m.x_cm[i] - cm * m.x_cm[i - 1]);
    assert!(shift > 0.0, "the wedge has moved by step {STEPS}");
    let mut worst = 0.0f64;
    for k in d.nbf as usize..d.nb as usize {
        let x = ini.x[k] - shift;
        let z = ini.z[k] - shift * slope;
        worst = worst.max((end.x[k] - x).abs()).max((end.z[k] - z).abs());
        assert_eq!(end.y[k], ini.y[k]);
    }
    assert!(worst <= 1e-6, "wedge off its path by {worst:e} m");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn case7_3d_table_paddle_follows_its_file() {
    let (dir, ini, _, t) = run_case("Case7_3D");
    let end = Particles::read(&dir.join("EPART"), None).unwrap();
    check_mass("Case7_3D", &ini, &end);
    let w = Wavemaker::read(&dir.join("wavemaker")).unwrap();
    let p = &w.paddles[0];
    assert_eq!(p.i_paddle_type, 3);
    let m = PaddleMotion::read(&dir.join(p.paddle_file_name.trim())).unwrap();
    let i = m.t.iter().position(|&ti| ti >= t).unwrap();
    let f = (t - m.t[i - 1]) / (m.t[i] - m.t[i - 1]);
    let x = m.x[i - 1] + f * (m.x[i] - m.x[i - 1]);
    let mut worst = 0.0f64;
    for k in (p.nwavemaker_ini - 1) as usize..p.nwavemaker_end as usize {
        worst = worst.max((end.x[k] - x).abs());
    }
    assert!(worst <= 1e-6, "paddle off its path by {worst:e} m");
    // The fluid stayed in the tank under the Riemann pair terms: none parked beyond the walls.
    let d = Indat::read(&dir.join("INDAT")).unwrap();
    let nb = d.nb as usize;
    let xmax = ini.x[..nb]
        .iter()
        .cloned()
        .fold(f64::NEG_INFINITY, f64::max);
    let parked = (nb..end.len()).filter(|&k| end.x[k] > xmax).count();
    assert_eq!(parked, 0, "fluid particles left the tank");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Case6_3D: two floating boxes with the conservative (Vila) Riemann solver and a piston-flap
/// paddle, periodic in y: the total fluid mass is kept while mass moves between particles,
/// each box stays rigid (its particles' distances to its first particle to 3e-7 m, what the
/// PART file's eight digits resolve) and has
/// moved, and no fluid left the tank.
#[test]
fn case6_3d_floating_boxes_with_the_vila_solver() {
    use sphysics::io::floating::FloatingBodies;
    let (dir, ini, d, _) = run_case("Case6_3D");
    let end = Particles::read(&dir.join("EPART"), None).unwrap();
    let nb = d.nb as usize;
    let (m0, m1): (f64, f64) = (ini.m[nb..].iter().sum(), end.m[nb..].iter().sum());
    assert!((m1 - m0).abs() <= 1e-6 * m0, "fluid mass {m0} -> {m1}");
    assert!(ini.m[nb..] != end.m[nb..], "the particle masses evolve");
    assert_eq!(ini.m[..nb], end.m[..nb], "boundary masses are fixed");
    let f = FloatingBodies::read(&dir.join("Floating_Bodies.txt")).unwrap();
    assert_eq!(f.bodies.len(), 2);
    // The bodies follow the fixed and moving boundary (nbfm of them); each ends at its nb_FB.
    let mut start = f.nbfm as usize;
    for b in &f.bodies {
        let r = start..b.nb_fb as usize;
        start = r.end;
        assert!(r.len() > 8, "body {}: {r:?}", b.index);
        let p = |t: &Particles, k: usize| nalgebra::Vector3::new(t.x[k], t.y[k], t.z[k]);
        let mut moved = 0.0f64;
        for k in r.clone() {
            let (a, e) = (p(&ini, k) - p(&ini, r.start), p(&end, k) - p(&end, r.start));
            let d = (a.norm() - e.norm()).abs();
            assert!(d <= 3e-7, "body {}: not rigid ({d:e} m)", b.index);
            moved = moved.max((p(&end, k) - p(&ini, k)).norm());
        }
        assert!(moved > 1e-7, "body {} did not move", b.index);
    }
    let parked = (nb..end.len()).filter(|&k| end.x[k] > 2.75).count();
    assert_eq!(parked, 0, "fluid particles left the tank");
    let _ = std::fs::remove_dir_all(&dir);
}
