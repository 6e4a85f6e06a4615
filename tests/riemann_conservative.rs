//! The conservative (Vila) Riemann solver (issue 38, docs/solver/riemann.md §3): the pair
//! fluxes exchange mass and momentum exactly, Case 7 (focused-wave paddle, repulsive walls,
//! Vila with TVD) and Case 6 (the same with three floating boxes) follow the Fortran's early
//! runs to the bounds measured here, and the options SPHysics does not build are refused.

mod common;

use nalgebra::SVector;
use sphysics::io::energy::Energy;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::solver::correction::NoCorrection;
use sphysics::solver::forces::{pass, PassConsts};
use sphysics::solver::kernel::{CubicSpline, Kernel};
use sphysics::solver::neighbours::{build, Periodic};
use sphysics::solver::riemann::{RiemannConsts, Vila};
use sphysics::solver::run::{run, RunOptions};
use sphysics::solver::viscosity::Laminar;

/// A jittered n×n lattice of fluid in a periodic box, with random velocities and densities.
fn periodic_state(n: usize, dx: f64, b: f64, cs0: f64) -> sphysics::solver::State<2> {
    let mut rng = 7u64;
    let mut next = || {
        rng = rng
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((rng >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    let (mut x, mut v) = (Vec::new(), Vec::new());
    for i in 0..n {
        for k in 0..n {
            x.push(SVector::<f64, 2>::new(
                (i as f64 + 0.5 + 0.2 * next()) * dx,
                (k as f64 + 0.5 + 0.2 * next()) * dx,
            ));
            v.push(SVector::<f64, 2>::new(0.3 * next(), 0.3 * next()));
        }
    }
    let rho: Vec<f64> = (0..x.len())
        .map(|_| 1000.0 * (1.0 + 0.01 * next()))
        .collect();
    let m: Vec<f64> = rho.iter().map(|r| r * dx * dx).collect();
    let p = rho
        .iter()
        .map(|r| b * ((r / 1000.0f64).powi(7) - 1.0))
        .collect();
    let mut s = common::fluid_state(x, v, rho, m, p, cs0);
    for a in 0..s.len() {
        let q = s.rho[a] / 1000.0;
        s.c[a] = cs0 * q * q * q;
    }
    s
}

/// Σ over the particles, and Σ of the magnitudes (the scale a sum's cancellation is judged by).
fn net<T: Copy>(v: &[T], f: impl Fn(T) -> SVector<f64, 2>) -> (SVector<f64, 2>, f64) {
    v.iter().fold((SVector::zeros(), 0.0), |(s, m), &x| {
        let y = f(x);
        (s + y, m + y.norm())
    })
}

/// With gravity off and no walls, every pair's mass and momentum fluxes cancel: Σ d(ωρ)/dt = 0
/// and Σ d(ωρv)/dt = 0 to rounding, at every step of a run of the conserved variables,
/// MUSCL reconstruction included (the HLLC state seen from b is a's mirrored).
#[test]
fn vila_fluxes_conserve_mass_and_momentum() {
    let (n, dx) = (24, 0.01);
    let l = n as f64 * dx;
    let h = 1.3 * dx;
    let b = 1e4;
    let cs0 = (7.0 * b / 1000.0f64).sqrt();
    let mut s = periodic_state(n, dx, b, cs0);
    let per = Periodic {
        length: [l, l],
        min: [0.0, 0.0],
    };
    let k = CubicSpline::new(h, 2);
    let eta2 = 0.01 * h * h;
    let visc = Laminar { nu: 1e-6, eta2 };
    let pc = PassConsts {
        eps: 0.0,
        smag: 0.0,
        blin: 0.0,
        riemann: RiemannConsts {
            b,
            rho0: 1000.0,
            gamma: 7,
            cs0,
            tvd: true,
            beta: 1.3,
            tait: true,
        },
    };
    let active = vec![true; s.len()];
    let walls = sphysics::solver::boundary::Walls::default();
    let m_start = s.m.clone();
    let mass0: f64 = s.m.iter().sum();
    let dt = 1e-5;
    for step in 0..200 {
        let nl = build(&s.x, &active, 2.0 * h, &per, 0);
        pass::<CubicSpline, NoCorrection, Laminar, Vila, 2>(
            &mut s,
            &nl,
            &k,
            &visc,
            &per,
            &[],
            &pc,
            eta2,
            &walls,
        );
        assert_eq!(s.wdot.len(), s.len(), "the volume rates are written");
        let (dm, dm_scale) = net(&s.rdot, |r| SVector::<f64, 2>::new(r, 0.0));
        assert!(dm_scale > 0.0, "no mass flux at all");
        assert!(
            dm[0].abs() <= 1e-12 * dm_scale,
            "step {step}: Σ dm/dt {dm:?}"
        );
        let rates: Vec<SVector<f64, 2>> = s.acc.iter().zip(&s.m).map(|(a, m)| *m * a).collect();
        let (f, fs) = net(&rates, |x| x);
        assert!(
            f.norm() <= 1e-12 * fs,
            "step {step}: net force {f:?} vs {fs}"
        );
        // Forward Euler on ω, ωρ, ωρv: the totals of mass and momentum stay put.
        for (a, rate) in rates.iter().enumerate() {
            let mv = s.m[a] * s.v[a] + dt * rate;
            s.m[a] += dt * s.rdot[a];
            s.vol[a] += dt * s.wdot[a];
            s.v[a] = mv / s.m[a];
            s.rho[a] = s.m[a] / s.vol[a];
            let q = s.rho[a] / 1000.0;
            s.p[a] = b * (q.powi(7) - 1.0);
            s.c[a] = cs0 * q * q * q;
            let mut xn = s.x[a] + dt * s.v[a];
            for c in 0..2 {
                xn[c] = xn[c].rem_euclid(l);
            }
            s.x[a] = xn;
        }
    }
    let mass: f64 = s.m.iter().sum();
    assert!((mass - mass0).abs() <= 1e-13 * mass0, "{mass} vs {mass0}");
    // The particle masses did change: mass moved between particles.
    let moved =
        s.m.iter()
            .zip(&m_start)
            .filter(|(m, m0)| (**m - **m0).abs() > 1e-9 * **m0)
            .count();
    assert!(moved > s.len() / 2, "{moved}");
}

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
