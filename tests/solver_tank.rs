//! The tank at rest (issue 4, 3D acceptance (a) and the 2D hydrostatic invariant).
//!
//! Water 0.3 m deep in a closed box, dynamic boundaries, Wendland kernel, artificial
//! viscosity α = 0.3, sound-speed coefficient 20, run for 1 s with a PART every 0.01 s.
//! Checked at every PART:
//! - the fluid stays at rest: max |u| < 0.02·√(g H) over every fluid particle;
//! - the bed pressure is hydrostatic within 2%: a gauge in the middle of the bed, i.e. a
//!   least-squares line through the pressures of the fluid particles of the central column
//!   (more than 3h from every side wall) in the bulk (more than 2h from the bed and from the
//!   surface), extrapolated to the bed level, equals ρ0 g H: every frame from 0.5 s within 2%,
//!   and their mean. The start rings (±8% at first).
//!
//! With the coefficient 10 of case 1 the fluid corner particle next to the bed reaches
//! 0.05 m/s in the first 0.01 s (the softer fluid settles further onto the walls), so the tank
//! uses 20, inside the guide's recommended 10–40. In 3D the corner particles settle faster
//! still (0.04 m/s at α = 0.3), so the 3D tank uses α = 0.5.
//!
//! The depth H and the bed level are the fluid's own: the bed half a layer pitch below the
//! lowest initial fluid layer, the still-water surface half a pitch above the top one.
//!
//! The 2D tank runs in CI (~10 s); the 3D one takes a few minutes:
//! `cargo test --release --test solver_tank -- --ignored --nocapture`.

mod common;

use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};

/// What one frame of the tank shows.
#[derive(Debug)]
struct Frame {
    max_speed: f64,
    bed_pressure: f64,
    slope: f64,
}

/// Least-squares line p = a + b z through the fluid in the bulk of the central column (more
/// than 3h from every side wall), evaluated at the bed: a gauge in the middle of the bed.
fn frame(t: &Particles, nb: usize, bed: f64, depth: f64, h: f64, centre: &Centre) -> Frame {
    let mut max_speed: f64 = 0.0;
    let (mut n, mut sz, mut sp, mut szz, mut szp) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for i in nb..t.len() {
        let v2 = t.u[i].powi(2) + t.w[i].powi(2) + t.v.get(i).map_or(0.0, |v| v * v);
        max_speed = max_speed.max(v2.sqrt());
        let z = t.z[i];
        let inside = z > bed + 2.0 * h
            && z < bed + depth - 2.0 * h
            && centre.contains(t.x[i], t.y.get(i).copied());
        if inside {
            n += 1.0;
            sz += z;
            sp += t.p[i];
            szz += z * z;
            szp += z * t.p[i];
        }
    }
    let slope = (n * szp - sz * sp) / (n * szz - sz * sz);
    let a = (sp - slope * sz) / n;
    Frame {
        max_speed,
        bed_pressure: a + slope * bed,
        slope,
    }
}

/// The horizontal extent of the fluid, less 3h at every side wall.
struct Centre {
    x: (f64, f64),
    y: Option<(f64, f64)>,
}

impl Centre {
    fn contains(&self, x: f64, y: Option<f64>) -> bool {
        let inside = |v: f64, r: (f64, f64)| v > r.0 && v < r.1;
        inside(x, self.x) && self.y.zip(y).is_none_or(|(r, y)| inside(y, r))
    }
}

fn tank(case: &str, dim: Dim, tag: &str) {
    let f = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(case);
    let (g, dir) = common::generate_into(&f, dim, tag);
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.out = 0.01;
    d.write(&dir.join("INDAT")).unwrap();
    let nb = d.nb as usize;
    common::hydrostatic_walls(&dir, &g, dim);
    let ip = &g.particles;
    let gravity = 9.81;
    let rho0 = f64::from(d.rho0);
    // The fluid's layers: bed half a layer pitch below the lowest, surface half above the top.
    let mut levels: Vec<f64> = (nb..ip.len()).map(|i| ip.z[i]).collect();
    levels.sort_by(f64::total_cmp);
    levels.dedup_by(|a, b| (*a - *b).abs() < 1e-7);
    let pitch = levels[1] - levels[0];
    let bed = levels[0] - pitch / 2.0;
    let depth = levels[levels.len() - 1] + pitch / 2.0 - bed;
    let h = f64::from(d.h);
    let span = |v: &[f64]| {
        let (lo, hi) = v[nb..]
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        (lo + 3.0 * h, hi - 3.0 * h)
    };
    let centre = Centre {
        x: span(&ip.x),
        y: (dim == Dim::Three).then(|| span(&ip.y)),
    };
    let s = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap();
    assert_eq!(s.lost, 0);
    assert!((s.time - 1.0).abs() < 1e-3, "ran to {}", s.time);
    let speed_limit = 0.02 * (gravity * depth).sqrt();
    let p_bed = rho0 * gravity * depth;
    println!("H = {depth:.5} m, bed at z = {bed:.4} m, ρ0 g H = {p_bed:.1} Pa, |u| limit {speed_limit:.4} m/s");
    let mut frames = Vec::new();
    for k in 1.. {
        let name = format!("PART_{k:04}");
        if !dir.join(&name).exists() {
            break;
        }
        let t = Particles::read(&dir.join(&name), Some(dim)).unwrap();
        let fr = frame(&t, nb, bed, depth, h, &centre);
        println!(
            "{name}: max|u| = {:.5} m/s, bed p = {:.1} Pa ({:+.2}%), dp/dz = {:.1} (−ρ0 g = {:.1})",
            fr.max_speed,
            fr.bed_pressure,
            100.0 * (fr.bed_pressure / p_bed - 1.0),
            fr.slope,
            -rho0 * gravity
        );
        frames.push((name, fr));
    }
    assert_eq!(frames.len(), 99, "one PART every 0.01 s");
    let (mut mean, mut n) = (0.0, 0.0);
    for (k, (name, fr)) in frames.iter().enumerate() {
        let t = 0.01 * (k + 1) as f64;
        assert!(fr.max_speed < speed_limit, "{name}: {fr:?}");
        // The weakly-compressible start rings (the fluid settles onto the dynamic-boundary
        // walls and the column oscillates, decaying over a few tenths of a second); from
        // t = 0.5 s on every frame must be within 2%, and so must their mean.
        if t >= 0.5 - 1e-9 {
            assert!(
                (fr.bed_pressure / p_bed - 1.0).abs() < 0.02,
                "{name}: bed pressure {fr:?} vs {p_bed}"
            );
            mean += fr.bed_pressure;
            n += 1.0;
        }
    }
    mean /= n;
    println!(
        "mean bed pressure over 0.5–1 s: {mean:.1} Pa ({:+.2}%)",
        100.0 * (mean / p_bed - 1.0)
    );
    assert!(
        (mean / p_bed - 1.0).abs() < 0.02,
        "mean bed pressure {mean} vs {p_bed}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn tank_2d_stays_at_rest_with_hydrostatic_bed_pressure() {
    tank("tank_2d.txt", Dim::Two, "tank2d");
}

#[test]
#[ignore = "a few minutes: run with --ignored"]
fn tank_3d_stays_at_rest_with_hydrostatic_bed_pressure() {
    // Measured: max |u| 0.028 m/s (first frame, limit 0.034); from 0.5 s every frame's bed
    // pressure within ±1.8%, their mean +0.26%.
    tank("tank_3d.txt", Dim::Three, "tank3d");
}
