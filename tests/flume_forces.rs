//! The rough flume's force, density and shifting diagnostics on the generated narrow channel
//! (`tests/flume_ci.txt`): the nearest-neighbour spacing `stats` reports, the force on the bed
//! and across a horizontal cut split by pair term, the bed density of Boundary Conditions 3
//! over a short run, and particle shifting (density filter answers 12 and 22).

mod common;
#[path = "common/flume.rs"]
mod flume_common;

use flume_common::{narrow_variant, CASE};
use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::rough::mixing::MixingLength;
use sphysics::solver::kernel::{CubicSpline, Kernel};
use sphysics::solver::run::{run, RunOptions};
use std::path::Path;

#[test]
fn nearest_neighbour_spacing_is_dx_on_the_lattice_and_sees_a_pair() {
    // The pairing diagnostic of `stats`: on the generated lattice every fluid particle's
    // nearest fluid neighbour is dx away; push one particle 0.4 dx towards its streamwise
    // neighbour and the two of them, only, are 0.6 dx apart.
    let (g, dir) = common::generate_into(Path::new(CASE), Dim::Three, "flume_nearest");
    let d = Indat::read(&dir.join("INDAT")).unwrap();
    let dx = d.dx;
    let nb = d.nb as usize;
    let snap = sphysics::rough::frame::stress_snapshot::<3>(&d, &dir, &g.particles).unwrap();
    assert!(snap.nearest[..nb].iter().all(|r| r.is_infinite()));
    for (a, r) in snap.nearest.iter().enumerate().skip(nb) {
        assert!((r - dx).abs() < 1e-9 * dx, "particle {a}: {r} vs dx {dx}");
    }
    let mut p = g.particles.clone();
    // A particle off the periodic planes and its neighbour one dx downstream.
    let a = (nb..p.len())
        .find(|&a| p.x[a] > 3.0 * dx && p.x[a] < 0.1 && p.z[a] > 2.0 * dx)
        .unwrap();
    let b = (nb..p.len())
        .find(|&b| {
            (p.x[b] - p.x[a] - dx).abs() < 1e-9
                && (p.y[b] - p.y[a]).abs() < 1e-9
                && (p.z[b] - p.z[a]).abs() < 1e-9
        })
        .unwrap();
    p.x[a] += 0.4 * dx;
    let snap = sphysics::rough::frame::stress_snapshot::<3>(&d, &dir, &p).unwrap();
    for (c, r) in snap.nearest.iter().enumerate().skip(nb) {
        let want = if c == a || c == b { 0.6 * dx } else { dx };
        assert!((r - want).abs() < 1e-6 * dx, "particle {c}: {r} vs {want}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn boundary_answer_3_makes_the_bed_density_a_function_of_the_fluid_positions() {
    // The channel with its boundary densities at ρ0 and the fluid given a vertical velocity
    // of ±0.05 m/s alternating column by column, run about 150 steps with Boundary Conditions 2
    // (SPHysics: continuity, clamped at ρ0 at every stage) and 3 (the continuity equation's
    // exact integral). At the frame after about 140 steps each boundary particle's density is
    // compared with G = max(ρ(t0) + Σ_f m W(t) − Σ_f m W(t0), ρ0), summed here by brute force.
    // Answer 3 is G to the frame's digits (frames are written with the boundary densities of
    // their own positions); the clamped continuity integral drifts off it (every fall below
    // ρ0 is cut, and the fluid moves with its XSPH velocity while the continuity sum uses the
    // SPH velocity).
    let mut misfit = Vec::new();
    for bc in [2, 3] {
        let case = narrow_variant(bc, 0.016, 0.005, &format!("flume_bc{bc}"));
        let (mut g, dir) = common::generate_into(&case, Dim::Three, &format!("flume_bc{bc}"));
        let _ = std::fs::remove_file(&case);
        let d = g.indat.clone();
        assert_eq!(d.i_bc, 2, "the answer 3 is written as DBC");
        let r = d.rough_channel(Path::new("INDAT")).unwrap().unwrap();
        assert_eq!(r.wall_density, i32::from(bc == 3));
        let nb = d.nb as usize;
        let p = &mut g.particles;
        for a in 0..nb {
            p.rho[a] = 1000.0;
            p.p[a] = 0.0;
        }
        for a in nb..p.len() {
            let column = (p.x[a] / d.dx).floor() as i64;
            p.w[a] = if column % 2 == 0 { 0.05 } else { -0.05 };
        }
        g.write(&dir).unwrap();
        let s = run(&RunOptions {
            dir: dir.clone(),
            ..Default::default()
        })
        .unwrap();
        assert!(s.steps >= 140 && s.steps < 200, "{} steps", s.steps);
        let f = Particles::read(&dir.join("PART_0003"), Some(Dim::Three)).unwrap();
        let h = f64::from(d.h);
        // The narrow channel runs the cubic spline (Kernel answer 3).
        assert_eq!(d.i_kernel, 3);
        let k = CubicSpline::new(h, 3);
        // The periodic length: 18 columns (the generator test in tests/flume_model.rs).
        let period = 18.0 * d.dx;
        let sum = |q: &Particles, a: usize| -> f64 {
            (nb..q.len())
                .map(|b| {
                    let mut dxp = q.x[a] - q.x[b];
                    dxp -= period * (dxp / period).round();
                    let r2 = dxp * dxp + (q.y[a] - q.y[b]).powi(2) + (q.z[a] - q.z[b]).powi(2);
                    if r2 < 4.0 * h * h {
                        q.m[b] * k.w(r2.sqrt())
                    } else {
                        0.0
                    }
                })
                .sum()
        };
        let (mut e2, mut n) = (0.0, 0);
        for a in 0..nb {
            let s0 = sum(&g.particles, a);
            if s0 == 0.0 {
                continue;
            }
            let want = (1000.0 + sum(&f, a) - s0).max(1000.0);
            e2 += (f.rho[a] - want).powi(2);
            n += 1;
        }
        misfit.push((e2 / n as f64).sqrt());
        let _ = std::fs::remove_dir_all(dir);
    }
    println!(
        "RMS misfit to the positions' density (kg/m³): continuity {:.3}, summation {:.4}",
        misfit[0], misfit[1]
    );
    assert!(
        misfit[1] < 1e-3,
        "answer 3 follows the positions: {misfit:?}"
    );
    assert!(
        misfit[0] > 0.2,
        "the clamped continuity integral drifts off them: {misfit:?}"
    );
}

#[test]
fn force_on_the_bed_splits_by_pair_term_and_its_pressure_part_vanishes_on_the_lattice() {
    // The generated channel: a lattice, symmetric up- and downstream of every bed particle,
    // with the power-law flow over it. The pressure pairs push the bed straight down (no
    // streamwise part), the laminar and SPS pairs drag it downstream.
    let (g, dir) = common::generate_into(Path::new(CASE), Dim::Three, "flume_split");
    let d = Indat::read(&dir.join("INDAT")).unwrap();
    let split = |p: &Particles| {
        sphysics::rough::frame::boundary_force_split::<3>(&d, &dir, p)
            .unwrap()
            .expect("a flume")
    };
    let s = split(&g.particles);
    let scale = s.bed[1].abs() + s.bed[2].abs();
    assert!(s.bed[0].abs() < 1e-12 * scale, "{s:?}");
    assert!(s.wall[0].abs() < 1e-12 * scale, "{s:?}");
    assert!(s.bed[1] > 0.0 && s.bed[2] > 0.0, "{s:?}");
    assert!(s.bed[2] > s.bed[1], "SPS dominates the laminar term: {s:?}");
    // One first-layer particle 0.2 dx upstream: its pairs with the bed particles ahead of it
    // (now farther) and behind it (nearer) no longer cancel. This channel runs the cubic
    // spline, whose gradient peaks at r = dx (h = 1.5 dx): the nearer pairs repel *less*, the
    // farther ones more, so the bed is pushed downstream.
    let nb = d.nb as usize;
    let mut p = g.particles.clone();
    let a = (nb..p.len())
        .find(|&a| p.z[a] < 1.5 * d.dx && p.x[a] > 0.05 && p.y[a] > 0.04 && p.y[a] < 0.06)
        .unwrap();
    p.x[a] -= 0.2 * d.dx;
    let moved = split(&p);
    assert!(moved.bed[0] > 3e-4 * scale, "{moved:?}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn force_across_a_horizontal_cut_is_a_stress_and_its_pressure_part_vanishes_on_the_lattice() {
    // `layer_force_split`: the pair forces of the fluid above a cut on the fluid below. On the
    // generator's lattice (power-law flow) the pressure pairs cancel by symmetry, the SPS part
    // is the modelled shear stress ρ l² (dU/dz)² over the cut's area, and a cut above all the
    // fluid carries nothing (the pair forces are antisymmetric).
    let (g, dir) = common::generate_into(Path::new(CASE), Dim::Three, "flume_layer_split");
    let file = dir.join("INDAT");
    let d = Indat::read(&file).unwrap();
    let r = d.rough_channel(&file).unwrap().unwrap();
    let dx = d.dx;
    let layers = (r.depth / dx).round() as usize;
    let mut cuts: Vec<f64> = (2..layers - 1).map(|j| (j as f64 + 0.5) * dx).collect();
    cuts.push(r.depth + 3.0 * dx);
    let split = |p: &Particles| {
        sphysics::rough::frame::layer_force_split::<3>(&d, &dir, p, &cuts)
            .unwrap()
            .expect("a flume")
    };
    let s = split(&g.particles);
    let scale = s[0].terms[2];
    assert!(scale > 0.0, "{s:?}");
    for c in &s {
        assert!(
            c.terms[0].abs() < 1e-12 * scale,
            "pressure part on the lattice: {s:?}"
        );
    }
    let top = s.last().unwrap();
    assert!(top.terms.iter().all(|f| f.abs() < 1e-12 * scale), "{top:?}");
    // The SPS part against the model's stress over the cut: Σ over the lattice's columns of
    // ρ ½(l_x² + l_z²) (dU/dz)² dx L, with the directional lengths at the cut and the power
    // law's gradient there.
    let m = 2.8; // the case's exponent and initial bulk velocity (0.25 m/s)
    let umax = 0.25 * (m + 1.0) / m;
    let mix = MixingLength::new(r.depth, r.width);
    let length = (g.particles.x.iter().fold(0.0f64, |a, &b| a.max(b)) / dx).round() * dx;
    let columns = (r.width / dx).round() as usize;
    for (z, f) in cuts.iter().zip(&s).take(cuts.len() - 1) {
        let dudz = umax / (m * 0.044) * (z / 0.044).powf(1.0 / m - 1.0);
        let want: f64 = (1..columns)
            .map(|j| {
                let l = mix.lengths(j as f64 * dx, *z);
                1000.0 * MixingLength::coefficient(&l, 0, 2) * dudz * dudz * dx * length
            })
            .sum();
        println!(
            "cut {:.1} dx: SPS {:.4e} N, model {want:.4e} N",
            z / dx,
            f.terms[2]
        );
        assert!(
            (f.terms[2] / want - 1.0).abs() < 0.1,
            "cut {z}: {} vs {want}",
            f.terms[2]
        );
    }
    // A particle of the third layer 0.2 dx upstream: the pressure pairs across the cuts below
    // and above it no longer cancel, and still nothing crosses the cut above the fluid.
    let nb = d.nb as usize;
    let mut p = g.particles.clone();
    let a = (nb..p.len())
        .find(|&a| {
            (p.z[a] / dx - 3.0).abs() < 0.1 && p.x[a] > 0.05 && p.y[a] > 0.04 && p.y[a] < 0.06
        })
        .unwrap();
    p.x[a] -= 0.2 * dx;
    let moved = split(&p);
    assert!(moved[0].terms[0].abs() > 1e-4 * scale, "{moved:?}");
    assert!(
        moved
            .last()
            .unwrap()
            .terms
            .iter()
            .all(|f| f.abs() < 1e-12 * scale),
        "{moved:?}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

/// `CASE` with the Wendland kernel and the density filter answer 12 (MLS with particle
/// shifting) and its answer.
fn shifting_variant(tag: &str) -> std::path::PathBuf {
    shifting_variant_code(tag, 12)
}

/// [`shifting_variant`] with density filter answer `code` (10–12 or 20–22).
fn shifting_variant_code(tag: &str, code: i32) -> std::path::PathBuf {
    let text = std::fs::read_to_string(CASE).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    assert!(lines[1].contains("Kernel"));
    lines[1] = "5                    Kernel: 5=Wendland (as the shipped coarse cases)".into();
    assert!(lines[3].contains("Density Filter"));
    lines[3] = format!("{code}                   Density Filter: MLS with particle shifting");
    lines.insert(
        5,
        "2,0.1                Particle shifting: A, cap (fraction of dx)".into(),
    );
    let p = std::env::temp_dir().join(format!("sphysics_{tag}_{}.txt", std::process::id()));
    std::fs::write(&p, lines.join("\n") + "\n").unwrap();
    p
}

#[test]
fn filter_answer_12_adds_shifting_which_spreads_a_disturbed_channel_and_keeps_its_surface() {
    use sphysics::solver::kernel::Wendland;
    use sphysics::solver::neighbours::{self, Periodic};
    use sphysics::solver::shifting::{apply, shifts, Shifting};
    // The answer: the filter stays MLS, the shifting goes to INDAT's rough-channel block.
    let case = shifting_variant("flume_shift");
    let opts = sphysics::case::parse::ParseOptions {
        dim: Dim::Three,
        ..Default::default()
    };
    let c = sphysics::case::Case::read(&case, &opts).unwrap();
    assert_eq!(c.density_filter, 2);
    assert_eq!(c.ndt_filter_perform, 30);
    assert_eq!(
        c.shifting,
        Some(sphysics::case::ShiftSpec {
            a: 2.0,
            cap: 0.1,
            correction: 0
        })
    );
    let (g, dir) = common::generate_into(&case, Dim::Three, "flume_shift");
    let _ = std::fs::remove_file(&case);
    let d = Indat::read(&dir.join("INDAT")).unwrap();
    assert_eq!(d.i_density_filter, 2);
    let r = d.rough_channel(&dir.join("INDAT")).unwrap().unwrap();
    assert_eq!((r.shift_a, r.shift_cap), (2.0, 0.1));
    // The generated channel (power-law velocity) with every fluid particle displaced by up to
    // ±0.3 dx per axis (a fixed pseudo-random pattern), then 200 shifts of dt = 5e-4 s
    // (about 0.1 s of the flow's own steps).
    let dx = d.dx;
    let nb = d.nb as usize;
    let mut p = g.particles.clone();
    let jitter = |a: usize, k: usize| {
        let t = ((a * 3 + k) as f64 * 12.9898).sin() * 43758.5453;
        0.6 * dx * (t - t.floor() - 0.5)
    };
    let ztop = (nb..p.len()).map(|a| p.z[a]).fold(f64::MIN, f64::max);
    for a in nb..p.len() {
        p.x[a] += jitter(a, 0);
        p.y[a] += jitter(a, 1);
        if p.z[a] < ztop - 0.5 * dx {
            p.z[a] += jitter(a, 2);
        }
    }
    let snap = sphysics::rough::frame::stress_snapshot::<3>(&d, &dir, &p).unwrap();
    let mut s = snap.state;
    // The period as the solver takes it: the boundary particles' x range plus dx.
    let xs: Vec<f64> = (0..nb).map(|a| s.x[a][0]).collect();
    let lx =
        xs.iter().fold(f64::MIN, |m, &x| m.max(x)) - xs.iter().fold(f64::MAX, |m, &x| m.min(x));
    let per = Periodic::<3> {
        length: [lx + dx, 0.0, 0.0],
        min: [0.0; 3],
    };
    // The share of the fluid whose nearest fluid neighbour is closer than 0.6 dx, and the
    // smallest such distance over dx: `stats`' pairing diagnostic on the state's positions.
    let paired = |s: &sphysics::solver::State<3>| -> (f64, f64) {
        let mut q = p.clone();
        for a in nb..s.len() {
            (q.x[a], q.y[a], q.z[a]) = (s.x[a][0], s.x[a][1], s.x[a][2]);
        }
        let snap = sphysics::rough::frame::stress_snapshot::<3>(&d, &dir, &q).unwrap();
        let near: Vec<f64> = snap.nearest[nb..].iter().map(|r| r / dx).collect();
        let n = near.iter().filter(|&&r| r < 0.6).count();
        (
            n as f64 / near.len() as f64,
            near.iter().copied().fold(f64::MAX, f64::min),
        )
    };
    let before = paired(&s);
    let h = f64::from(d.h);
    let k = Wendland::new(h, 3);
    let sh = Shifting {
        a: r.shift_a,
        max_dx: r.shift_cap,
        dx,
        correction: r.shift_correction(),
    };
    let active = vec![true; s.len()];
    let (mut moved_max, mut top_max) = (0.0f64, f64::MIN);
    for _ in 0..200 {
        let nl = neighbours::build(&s.x, &active, 2.0 * h, &per, nb);
        let z = shifts(&s, &nl, &k, &per, &sh, 5e-4);
        moved_max = z.iter().map(|z| z.dr.norm()).fold(moved_max, f64::max);
        apply(&mut s, &z);
    }
    for a in nb..s.len() {
        top_max = top_max.max(s.x[a][2]);
        assert!(s.x[a][2] > 0.0, "particle {a} went into the bed");
    }
    let after = paired(&s);
    eprintln!("paired {before:?} -> {after:?}, top {top_max} vs {ztop}, max shift {moved_max}");
    assert!(before.0 > 0.1, "the disturbance pairs {before:?}");
    assert!(
        after.0 < 0.5 * before.0,
        "paired share {before:?} -> {after:?}"
    );
    assert!(
        after.1 > before.1 + 0.1,
        "closest pair {before:?} -> {after:?}"
    );
    assert!(moved_max <= 0.1 * dx * (1.0 + 1e-12), "cap: {moved_max}");
    // The free surface stays where it was (its normal part of each shift is removed).
    assert!(top_max < ztop + 0.25 * dx, "top {top_max} vs {ztop}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn filter_answer_22_selects_the_momentum_conserving_shift_correction() {
    use sphysics::solver::kernel::{Kernel, Wendland};
    use sphysics::solver::neighbours::{self, Periodic};
    use sphysics::solver::shifting::{shifts, Correction, Shifting};
    let case = shifting_variant_code("flume_shift22", 22);
    let opts = sphysics::case::parse::ParseOptions {
        dim: Dim::Three,
        ..Default::default()
    };
    let c = sphysics::case::Case::read(&case, &opts).unwrap();
    assert_eq!(c.density_filter, 2);
    assert_eq!(
        c.shifting.map(|s| (s.a, s.cap, s.correction)),
        Some((2.0, 0.1, 1))
    );
    let (g, dir) = common::generate_into(&case, Dim::Three, "flume_shift22");
    let _ = std::fs::remove_file(&case);
    let d = Indat::read(&dir.join("INDAT")).unwrap();
    let r = d.rough_channel(&dir.join("INDAT")).unwrap().unwrap();
    assert_eq!(r.shift_correction, 1);
    assert_eq!(r.shift_correction(), Correction::Pairwise);
    // On the generated channel, jittered, in the solver's periodic lists: the fluid's momentum
    // does not change, while the Taylor form's change is of the order of the increments
    // themselves — mostly the exchange with the wall neighbours (recomputed here pair by pair).
    let dx = d.dx;
    let nb = d.nb as usize;
    let mut p = g.particles.clone();
    for a in nb..p.len() {
        let t = ((a * 7) as f64 * 12.9898).sin() * 43758.5453;
        let j = 0.4 * dx * (t - t.floor() - 0.5);
        p.x[a] += j;
        p.y[a] -= 0.5 * j;
    }
    let snap = sphysics::rough::frame::stress_snapshot::<3>(&d, &dir, &p).unwrap();
    let s = snap.state;
    let xs: Vec<f64> = (0..nb).map(|a| s.x[a][0]).collect();
    let lx =
        xs.iter().fold(f64::MIN, |m, &x| m.max(x)) - xs.iter().fold(f64::MAX, |m, &x| m.min(x));
    let per = Periodic::<3> {
        length: [lx + dx, 0.0, 0.0],
        min: [0.0; 3],
    };
    let h = f64::from(d.h);
    let k = Wendland::new(h, 3);
    let active = vec![true; s.len()];
    let nl = neighbours::build(&s.x, &active, 2.0 * h, &per, nb);
    let run = |correction| {
        let sh = Shifting {
            a: r.shift_a,
            max_dx: r.shift_cap,
            dx,
            correction,
        };
        shifts(&s, &nl, &k, &per, &sh, 5e-4)
    };
    let (zt, zp) = (run(Correction::Taylor), run(Correction::Pairwise));
    let momentum = |z: &[sphysics::solver::shifting::Shift<3>]| {
        let mut sum = nalgebra::Vector3::zeros();
        let mut mag = 0.0;
        for (m, z) in s.m.iter().zip(z).skip(nb) {
            sum += *m * z.du;
            mag += *m * z.du.norm();
        }
        (sum, mag)
    };
    let (pt, mt) = momentum(&zt);
    let (pp, mp) = momentum(&zp);
    let mut wall = nalgebra::Vector3::zeros();
    for (a, za) in zt.iter().enumerate().skip(nb) {
        nl.each_within(a, &s.x, &per, k.support2(), 0, |b, dd, r2| {
            if b < nb {
                let (_, f) = k.wf(r2.sqrt());
                wall += s.m[a] * s.vol[b] * f * dd.dot(&za.dr) * (s.v[b] - s.v[a]);
            }
        });
    }
    eprintln!("Taylor {pt:?} / {mt}, pairwise {pp:?} / {mp}, wall {wall:?}");
    assert!(mp > 0.2 * mt && mp < 5.0 * mt, "{mp} vs {mt}");
    assert!(pp.norm() < 1e-12 * mp, "pairwise {pp:?} / {mp}");
    assert!(pt.norm() > 0.1 * mt, "Taylor {pt:?} / {mt}");
    assert!(
        wall.norm() > 0.5 * pt.norm() && wall.norm() < 1.5 * pt.norm(),
        "wall part {wall:?} of the Taylor change {pt:?}"
    );
    let _ = std::fs::remove_dir_all(dir);
}
