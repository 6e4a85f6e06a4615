//! Floating bodies (issue 39; docs/solver/floating-bodies.md §4): the rigid-body hook keeps the
//! total linear momentum of fluid and bodies, with dynamic and with repulsive walls; a body
//! lighter than water floats at its Archimedes draft; a heavy one sinks and rests on the bed,
//! which it does not pass through.

mod common;

use nalgebra::{SVector, Vector3};
use sphysics::io::floating::FloatingBodies;
use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::solver::config::{Fixes, RunConfig};
use sphysics::solver::objects::floating::lift;
use sphysics::solver::run::{run, RunOptions};
use sphysics::solver::step::Core;
use sphysics::solver::stepper::Stepper;
use std::path::{Path, PathBuf};

/// The 2D case `name` in tests/, its lines edited by `edit`, generated into a fresh folder.
fn generate(name: &str, tag: &str, edit: impl Fn(String) -> String) -> PathBuf {
    generate_dim(name, tag, Dim::Two, edit)
}

/// [`generate`] in 2D or 3D.
fn generate_dim(name: &str, tag: &str, dim: Dim, edit: impl Fn(String) -> String) -> PathBuf {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests")
            .join(name),
    )
    .unwrap();
    let case = std::env::temp_dir().join(format!("sphysics_case_{tag}_{}.txt", std::process::id()));
    std::fs::write(&case, edit(text)).unwrap();
    common::generate_into(&case, dim, tag).1
}

/// The run of the case in `dir` as the solver sets it up.
fn stepper<const D: usize>(dir: &Path) -> Stepper<D> {
    let file = dir.join("INDAT");
    let d = Indat::read(&file).unwrap();
    let cfg = RunConfig::from_indat(&d, &file, Fixes::default()).unwrap_or_else(|e| panic!("{e}"));
    let dim = if D == 3 { Dim::Three } else { Dim::Two };
    let parts = Particles::read(&dir.join("IPART"), Some(dim)).unwrap();
    Stepper::new(Core::<D>::new(cfg, &parts).unwrap_or_else(|e| panic!("{e}")))
}

/// Σ m v of the active fluid plus Σ M U of the bodies, in three components (2D: x, 0, z).
fn momentum<const D: usize>(st: &Stepper<D>) -> Vector3<f64> {
    let s = &st.core.s;
    let mut p = SVector::<f64, D>::zeros();
    for a in s.nb..s.len() {
        assert_eq!(s.iflag[a], 1, "fluid particle {a} left the domain");
        p += s.m[a] * s.v[a];
    }
    lift(&p) + st.objects_momentum()
}

/// The repulsive-wall variant of a dynamic-wall case file.
fn repulsive(text: String) -> String {
    let dbc = "2    \t\t\tBoundary Conditions: 2=Dalrymple\n\
               1                       ndt_DBCPerform ? (1 means no correction)\n";
    assert!(text.contains(dbc));
    text.replace(
        dbc,
        "1    \t\t\tBoundary Conditions: 1=Repulsive\n\
         0.0e-3  \t\tWall viscosity value for Repulsive Force BC\n",
    )
}

/// A body pushed through a fluid layer without walls (periodic sides, the bed's particles
/// parked, gravity off), starting with the momentum `body0`: per step the total momentum
/// changes by at most 1e-10 of its initial value, while the body hands a visible part of its
/// own to the fluid.
fn conserves_momentum<const D: usize>(
    case: &str,
    tag: &str,
    body0: Vector3<f64>,
    edit: impl Fn(String) -> String,
) {
    let dim = if D == 3 { Dim::Three } else { Dim::Two };
    let dir = generate_dim(case, tag, dim, edit);
    let mut st = stepper::<D>(&dir);
    assert_eq!(st.hook_names(), ["floating bodies"]);
    st.core.g = SVector::zeros();
    // No walls either: the fixed wall particles are taken out of the run (the fluid layer
    // rests on the bed as generated; parked particles are in no neighbour list).
    let first = st.core.cfg.objects.floating.as_ref().unwrap().first();
    for a in 0..first {
        st.core.s.iflag[a] = 0;
    }
    let p0 = momentum(&st);
    assert!(
        (st.objects_momentum() - body0).norm() < 1e-5 * body0.norm(),
        "M U = {}",
        st.objects_momentum()
    );
    let (dt, mut t) = (5e-5, 0.0);
    let mut prev = p0;
    let mut worst = 0.0f64;
    for _ in 0..300 {
        st.step(t, dt).unwrap_or_else(|e| panic!("{e}"));
        t += dt;
        let p = momentum(&st);
        worst = worst.max((p - prev).norm() / p0.norm());
        prev = p;
    }
    let lost = (st.objects_momentum() - body0).norm() / body0.norm();
    println!(
        "{tag}: worst per-step change {worst:.2e} of |P0|; the body lost {lost:.2e} of its own"
    );
    assert!(
        worst <= 1e-10,
        "momentum changed by {worst:e} of |P0| in one step"
    );
    assert!(lost > 1e-3, "the fluid hardly acts on the body: {lost:e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// 2D: a square body (20 kg/m) with U = 0.3, W = 0.1 m/s and Ω = 2/s in an x-periodic layer.
const PUSHED_2D: &str = "floating_periodic.txt";

#[test]
fn a_body_pushed_through_still_fluid_keeps_the_total_momentum_dynamic_walls() {
    conserves_momentum::<2>(PUSHED_2D, "fb_mom_dbc", Vector3::new(3.0, 0.0, 1.0), |t| t);
}

#[test]
fn a_body_pushed_through_still_fluid_keeps_the_total_momentum_repulsive_walls() {
    conserves_momentum::<2>(
        PUSHED_2D,
        "fb_mom_rep",
        Vector3::new(3.0, 0.0, 1.0),
        repulsive,
    );
}

/// 3D: a cube (0.1 m, 1 kg, submerged) with U = (0.3, −0.2, 0.1) m/s and Ω = (2, −1, 3)/s in a
/// fluid layer periodic in x and y: the rotation couples all three axes.
#[test]
fn a_body_pushed_through_still_fluid_keeps_the_total_momentum_in_3d() {
    conserves_momentum::<3>(
        "floating_periodic_3d.txt",
        "fb_mom_3d",
        Vector3::new(0.3, -0.2, 0.1),
        |t| t,
    );
}

/// The surface height of the fluid in the columns with x outside `skip`: each column's top
/// particle plus half a spacing (a particle stands for a dx × dz cell), the median over columns.
fn surface(p: &Particles, fluid: std::ops::Range<usize>, skip: (f64, f64), dx: f64) -> f64 {
    let mut top = std::collections::BTreeMap::<i64, f64>::new();
    for a in fluid {
        if p.x[a] < skip.0 || p.x[a] > skip.1 {
            let t = top.entry((p.x[a] / dx).round() as i64).or_insert(f64::MIN);
            *t = t.max(p.z[a]);
        }
    }
    let mut t: Vec<f64> = top.into_values().collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2] + dx / 2.0
}

/// The spacing of `tests/floating_tank.txt`.
const DX: f64 = 0.01;

/// The tank case with the body's specific weight, bottom-left corner height and end time
/// replaced, generated and run; returns the folder and the body's particle range.
fn tank(tag: &str, weight: &str, z: &str, tmax: &str) -> (PathBuf, std::ops::Range<usize>) {
    tank_with(tag, weight, z, tmax, |t| t)
}

/// [`tank`] with the case text's walls edited by `walls` first ([`repulsive`]).
fn tank_with(
    tag: &str,
    weight: &str,
    z: &str,
    tmax: &str,
    walls: impl Fn(String) -> String,
) -> (PathBuf, std::ops::Range<usize>) {
    let dir = generate("floating_tank.txt", tag, |t| {
        let t = walls(t);
        let mut out = String::new();
        for line in t.lines() {
            // The answer ends at the first tab; the description follows.
            let rest = line.split_once('\t').map_or("", |(_, r)| r).trim_start();
            let first = if rest.starts_with("Enter specific Weight") {
                weight.to_string()
            } else if rest.starts_with("Enter x,z of Bottom Left") {
                format!("0.25, {z}")
            } else if rest.starts_with("Input the tmax") {
                format!("{tmax},0.5")
            } else {
                out += line;
                out += "\n";
                continue;
            };
            out += &format!("{first}\t\t{rest}\n");
        }
        out
    });
    run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap_or_else(|e| panic!("{e}"));
    let fb = FloatingBodies::read(&dir.join("Floating_Bodies.txt")).unwrap();
    let body = fb.nbfm as usize..fb.bodies[0].nb_fb as usize;
    (dir, body)
}

/// The frames from t = `from` s (PART every 0.5 s) to the end (EPART), with their names.
fn frames(dir: &Path, from: f64) -> Vec<(String, Particles)> {
    let mut names: Vec<String> = (1..)
        .map(|k| format!("PART_{k:04}"))
        .take_while(|n| dir.join(n).exists())
        .skip((from / 0.5).round() as usize - 1)
        .collect();
    names.push("EPART".to_string());
    names
        .into_iter()
        .map(|n| {
            let p = Particles::read(&dir.join(&n), Some(Dim::Two)).unwrap();
            (n, p)
        })
        .collect()
}

/// The mean position of the particles in `r`.
fn centre(p: &Particles, r: &std::ops::Range<usize>) -> (f64, f64) {
    let n = r.len() as f64;
    let x = p.x[r.clone()].iter().sum::<f64>() / n;
    let z = p.z[r.clone()].iter().sum::<f64>() / n;
    (x, z)
}

/// The lowest particle of `r`.
fn lowest(p: &Particles, r: &std::ops::Range<usize>) -> f64 {
    p.z[r.clone()].iter().copied().fold(f64::MAX, f64::min)
}

/// How far the body `r` turned from `start` to `p` about its centre, in degrees
/// (anticlockwise in x–z positive).
fn angle(start: &Particles, p: &Particles, r: &std::ops::Range<usize>) -> f64 {
    let ((x0, z0), (x1, z1)) = (centre(start, r), centre(p, r));
    let (mut cross, mut dot) = (0.0, 0.0);
    for a in r.clone() {
        let (rx0, rz0) = (start.x[a] - x0, start.z[a] - z0);
        let (rx, rz) = (p.x[a] - x1, p.z[a] - z1);
        cross += rx0 * rz - rz0 * rx;
        dot += rx0 * rx + rz0 * rz;
    }
    f64::atan2(cross, dot).to_degrees()
}

/// A flat box (0.3 × 0.1 m, specific weight 0.5, dx = 0.01 m) let go in a tank at rest: from
/// t = 2 s to 10 s its draft stays within 5% of half its height (0.05 m), its centre within one
/// spacing of where it started and its angle under 1°. The draft is measured from the fluid's
/// surface to the bottom of the body's particle row less half a spacing, the convention the
/// surface is measured with (docs/solver/floating-bodies.md §4.1). A square box of the same
/// specific weight would not do: upright, it is unstable (metacentric height < 0) and turns.
#[test]
fn a_box_of_specific_weight_half_floats_at_half_its_height() {
    floats_at_half_its_height(tank("fb_draft", "0.5", "0.16", "10.0"), 0.05);
}

/// The same with repulsive walls, the body held by the reactions to its particles' wall force
/// on the fluid: the draft is 0.0465–0.0500 m, the surface sinking by 2 mm from 5 s to 10 s as
/// the fluid settles against the repulsive walls (7.0% short at the end; the bound is 10%,
/// docs/solver/floating-bodies.md §4.1).
#[test]
fn a_box_of_specific_weight_half_floats_at_half_its_height_repulsive_walls() {
    floats_at_half_its_height(
        tank_with("fb_draft_rep", "0.5", "0.16", "10.0", repulsive),
        0.10,
    );
}

/// The draft checks of the flat box, the draft within `tol` (relative) of 0.05 m.
fn floats_at_half_its_height((dir, body): (PathBuf, std::ops::Range<usize>), tol: f64) {
    let start = Particles::read(&dir.join("IPART"), Some(Dim::Two)).unwrap();
    let (x0, _) = centre(&start, &body);
    let all = frames(&dir, 2.0);
    assert_eq!(
        all.len(),
        17,
        "PART_0004..PART_0019 and EPART (t = 2..10 s)"
    );
    for (name, p) in &all {
        let (x, _) = centre(p, &body);
        let draft = surface(p, body.end..p.x.len(), (0.2, 0.6), DX) - (lowest(p, &body) - DX / 2.0);
        let turned = angle(&start, p, &body);
        println!(
            "{name}: draft {draft:.4} m, centre moved {:.4} m, angle {turned:.2}°",
            x - x0
        );
        assert!(
            (draft - 0.05).abs() <= tol * 0.05,
            "{name}: draft {draft} m"
        );
        assert!(
            (x - x0).abs() <= DX,
            "{name}: the body drifted {} m",
            x - x0
        );
        assert!(turned.abs() < 1.0, "{name}: the body turned {turned}°");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A box three times as heavy as water, let go 0.16 m above the bed, sinks within 2 s and
/// rests on the bed: its lowest particles between half a spacing and two spacings above the
/// bed's top row (z = 0; one layer of fluid particles stays trapped beneath, as dynamic walls
/// keep a gap), its height steady to a twentieth of a spacing and its angle under 1° to t = 5 s.
#[test]
fn a_heavy_box_sinks_and_rests_on_the_bed() {
    let (dir, body) = tank("fb_sink", "3.0", "0.16", "5.0");
    let start = Particles::read(&dir.join("IPART"), Some(Dim::Two)).unwrap();
    let all = frames(&dir, 2.0);
    let z_rest = lowest(&all[0].1, &body);
    for (name, p) in &all {
        let z = lowest(p, &body);
        let turned = angle(&start, p, &body);
        println!("{name}: lowest particle at {z:.4} m, angle {turned:.2}°");
        assert!(
            (0.5 * DX..=2.0 * DX).contains(&z),
            "{name}: lowest particle at {z} m"
        );
        assert!(
            (z - z_rest).abs() < 0.05 * DX,
            "{name}: moved from {z_rest} to {z}"
        );
        assert!(turned.abs() < 1.0, "{name}: the body turned {turned}°");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Contact: a box of specific weight 1.2 set one spacing above the bed, with no fluid beneath,
/// stays there for 3 s (its lowest particles within a tenth of a spacing of z = dx) instead of
/// falling through the bed, which it does in free fall without the body–wall pairs.
#[test]
fn a_box_set_on_the_bed_stays_on_it() {
    let (dir, body) = tank("fb_contact", "1.2", "0.01", "3.0");
    stays_at(&dir, &body, DX);
}

/// With repulsive walls the bed's wall force holds the body: it settles from z = dx to 0.8 dx
/// within 0.5 s and stays there.
#[test]
fn a_box_set_on_a_repulsive_bed_stays_on_it() {
    let (dir, body) = tank_with("fb_contact_rep", "1.2", "0.01", "3.0", repulsive);
    stays_at(&dir, &body, 0.8 * DX);
}

/// The body's lowest particles stay within a tenth of a spacing of `z` from t = 0.5 s on.
fn stays_at(dir: &Path, body: &std::ops::Range<usize>, z: f64) {
    for (name, p) in &frames(dir, 0.5) {
        let low = lowest(p, body);
        println!("{name}: lowest particle at {low:.4} m");
        assert!(
            (low - z).abs() < 0.1 * DX,
            "{name}: lowest particle at {low} m"
        );
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// The repulsive-wall tank with a box of specific weight 3 set on the bed and pushed along it
/// at U = 0.2 m/s, its friction coefficient `mu`: the body's centre displacement in x at
/// t = 0.5 s and 1.0 s.
fn slide(tag: &str, mu: &str) -> [f64; 2] {
    let (dir, body) = tank_with(tag, "3.0", "0.01", "1.0", |t| {
        let t = repulsive(t);
        let (u, f) = (
            "0.0, 0.0   \t\tEnter initial U,W velocity of Object",
            "0.20   \t\t\tEnter coefficient of Friction",
        );
        assert!(t.contains(u) && t.contains(f));
        t.replace(u, "0.2, 0.0\t\tEnter initial U,W velocity of Object")
            .replace(f, &format!("{mu}\t\t\tEnter coefficient of Friction"))
    });
    let start = Particles::read(&dir.join("IPART"), Some(Dim::Two)).unwrap();
    let x0 = centre(&start, &body).0;
    let all = frames(&dir, 0.5);
    assert_eq!(all.len(), 2, "PART_0001 (0.5 s) and EPART (1.0 s)");
    let moved = [0, 1].map(|i| centre(&all[i].1, &body).0 - x0);
    println!(
        "{tag}: moved {:.4} m by 0.5 s, {:.4} m by 1.0 s",
        moved[0], moved[1]
    );
    let _ = std::fs::remove_dir_all(&dir);
    moved
}

/// Friction (repulsive walls): a box of specific weight 3 pushed along the bed at 0.2 m/s stops
/// within Coulomb's distance U² / (2 μ g (1 − 1/3)) = 6.1 mm for μ = 0.5 (3.6 mm measured: the
/// fluid's drag adds to the friction) and stays stopped, where without friction it slides
/// 5 cm in 0.5 s.
#[test]
fn friction_stops_a_box_sliding_on_the_bed() {
    let coulomb = 0.2f64.powi(2) / (2.0 * 0.5 * 9.81 * (1.0 - 1.0 / 3.0));
    let rough = slide("fb_friction", "0.5");
    for d in rough {
        assert!(
            (0.2 * coulomb..=coulomb).contains(&d),
            "with friction: moved {d} m, Coulomb {coulomb} m"
        );
    }
    assert!(
        (rough[1] - rough[0]).abs() < 5e-4,
        "still sliding: {rough:?}"
    );
    let smooth = slide("fb_frictionless", "0.0");
    assert!(smooth[0] > 0.04, "without friction: moved {} m", smooth[0]);
}
