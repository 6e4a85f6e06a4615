//! The rough flume of Gabreil et al. (2022) before the solver runs: the case grammar (every
//! shipped flume case, the developed start, the drag sampling answer, the full-mass bed), the
//! INDAT rough-channel block and the generator, checked on a narrow, coarse channel
//! (`tests/flume_ci.txt`: condition 1's depth, slope and roughness in a 0.1 m wide channel,
//! dx = 7.3 mm, 2,736 particles).

mod common;
#[path = "common/flume.rs"]
mod flume_common;

use flume_common::{narrow_variant, CASE};
use sphysics::case::Geometry;
use sphysics::io::indat::{Indat, RoughChannel};
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use std::path::Path;

#[test]
fn legacy_indat_has_no_block_and_a_broken_block_is_located() {
    let p = common::fixtures().join("sphysics3d_case5/INDAT");
    let d = Indat::read(&p).unwrap();
    assert_eq!(d.extra.len(), 6);
    assert_eq!(d.rough_channel(&p).unwrap(), None);
    // A block cut short after its tag: an error naming the record.
    let (g, dir) = common::generate_into(Path::new(CASE), Dim::Three, "flume_indat");
    let text = std::fs::read_to_string(dir.join("INDAT")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 53 + RoughChannel::RECORDS);
    let cut = lines[..60].join("\n") + "\n";
    let e = Indat::parse(Path::new("INDAT"), &cut)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("INDAT:") && e.contains("rough-channel block"),
        "{e}"
    );
    let bad = text.replacen("2022.0000000000000", "2021.0000000000000", 1);
    let e = Indat::parse(Path::new("INDAT"), &bad)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("INDAT:54:"), "{e}");
    // The block reads back as written.
    let r = g.indat.rough_channel(Path::new("INDAT")).unwrap().unwrap();
    let back = Indat::read(&dir.join("INDAT")).unwrap();
    assert_eq!(back.rough_channel(&dir.join("INDAT")).unwrap(), Some(r));
    assert_eq!(r.mixing, 1);
    assert!(
        (r.gravity[0] / -r.gravity[2] - 0.004).abs() < 1e-12,
        "tan θ = S0"
    );
    assert!((r.gravity[0].hypot(r.gravity[2]) - 9.81f32 as f64).abs() < 1e-6);
    assert!((r.k - (1.0 + (1.0 - 2.0 * 0.044 / r.width).sqrt())).abs() < 1e-12);
    assert_eq!((r.h_d, r.c_d, r.sampling), (0.008, 0.45, 1));
    // Blocks written before `shift_correction` (one fewer), before the shifting records (three
    // fewer) and before `wall_density` (four fewer) still read, as the Taylor correction, no
    // shifting and the SPHysics continuity; a 20th record of 1 is the summation (Boundary
    // Conditions answer 3).
    assert_eq!(
        (r.wall_density, r.shift_a, r.shift_cap, r.shift_correction),
        (0, 0.0, 0.0, 0)
    );
    for drop in [1, 3, 4] {
        let old = lines[..lines.len() - drop].join("\n") + "\n";
        let o = Indat::parse(Path::new("INDAT"), &old).unwrap();
        assert_eq!(
            o.rough_channel(Path::new("INDAT")).unwrap(),
            Some(r),
            "{drop}"
        );
    }
    let two = lines[..lines.len() - 2].join("\n") + "\n";
    let e = Indat::parse(Path::new("INDAT"), &two)
        .unwrap_err()
        .to_string();
    assert!(e.contains("records in the block"), "{e}");
    // The INDAT text with the block's record `from_end` places before the last set to `value`.
    let edited = |from_end: usize, value: &str| -> String {
        let mut l: Vec<String> = text.lines().map(str::to_string).collect();
        let k = l.len() - 1 - from_end;
        l[k] = l[k].replacen("0.0000000000000000", value, 1);
        l.join("\n") + "\n"
    };
    let n = Indat::parse(Path::new("INDAT"), &edited(3, "1.0000000000000000")).unwrap();
    let rn = n.rough_channel(Path::new("INDAT")).unwrap().unwrap();
    assert_eq!(rn.wall_density, 1);
    // A shifting coefficient with a cap of 0 is refused, naming the record.
    let e = Indat::parse(Path::new("INDAT"), &edited(2, "2.0000000000000000"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("shift_cap") && e.contains("0 < cap"), "{e}");
    // A correction code other than 0 or 1 is refused, naming the record.
    let e = Indat::parse(Path::new("INDAT"), &edited(0, "2.0000000000000000"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("shift_correction") && e.contains("0..1"), "{e}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn generator_lays_a_periodic_channel_with_the_power_law_and_hydrostatic_density() {
    let (g, dir) = common::generate_into(Path::new(CASE), Dim::Three, "flume_gen");
    let d = &g.indat;
    let dx = 0.0073;
    let (nx, ny, nz) = (18usize, 14usize, 6usize);
    let nb = d.nb as usize;
    assert_eq!(d.np as usize - nb, nx * (ny - 1) * nz, "fluid lattice");
    assert_eq!(nb, nx * (ny - 1) * 2 + 2 * nx * 2 * (nz + 4 + 2));
    assert_eq!((d.i_periodic_x, d.i_periodic_y, d.i_periodic_z), (1, 0, 0));
    let p = &g.particles;
    let umax = 0.25 * 3.8 / 2.8;
    let (rho0, b) = (1000.0, f64::from(d.b));
    for a in nb..p.len() {
        let (y, z) = (p.y[a], p.z[a]);
        assert!(y > 0.5 * dx && y < ny as f64 * dx - 0.5 * dx && z > 0.5 * dx);
        let u = umax * (z / 0.044).min(1.0).powf(1.0 / 2.8);
        assert!((p.u[a] - u).abs() < 1e-12, "power law at z = {z}");
        assert_eq!((p.v[a], p.w[a]), (0.0, 0.0));
        let rho = rho0 * (1.0 + rho0 * 9.81 * (nz as f64 * dx - z) / b).powf(1.0 / 7.0);
        assert!((p.rho[a] - rho).abs() < 1e-3, "hydrostatic at z = {z}");
    }
    // The streamwise spacing closes the period: columns at (i + ½) dx, i < nx.
    let xs: Vec<f64> = (0..p.len()).map(|a| p.x[a]).collect();
    let max = xs.iter().cloned().fold(f64::MIN, f64::max);
    let min = xs.iter().cloned().fold(f64::MAX, f64::min);
    assert!((max - min - (nx as f64 - 1.0) * dx).abs() < 1e-12);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn every_shipped_flume_case_parses_and_the_coarse_ones_generate_their_documented_size() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/flume");
    let opts = sphysics::case::parse::ParseOptions {
        dim: Dim::Three,
        ..Default::default()
    };
    let mut n = 0;
    for (name, np, nb) in [
        ("Flume1_coarse", 21_264, 5_328),
        ("Flume2_coarse", 24_192, 5_724),
        ("Flume3_coarse", 26_164, 6_014),
        ("Flume4_coarse", 29_304, 6_408),
    ] {
        for tail in ["", "_stockSPS"] {
            let case = sphysics::case::Case::read(&dir.join(format!("{name}{tail}.txt")), &opts)
                .unwrap_or_else(|e| panic!("{e}"));
            assert!(
                case.warnings.is_empty(),
                "{name}{tail}: {:?}",
                case.warnings
            );
            assert_eq!(case.viscosity, if tail.is_empty() { 4 } else { 3 });
            let g = sphysics::gen::generate(&case).unwrap();
            assert_eq!((g.indat.np, g.indat.nb), (np, nb), "{name}{tail}");
            n += 1;
        }
        let paper = name.replace("coarse", "paper");
        let c = sphysics::case::Case::read(&dir.join(format!("{paper}.txt")), &opts).unwrap();
        assert!(c.warnings.is_empty());
        n += 1;
    }
    assert_eq!(n, 12);
    // Conditions 1 and 4 with Boundary Conditions 3, and every condition with it and particle
    // shifting, with either SPS: the same particles, the bed density by summation.
    let mut variants = vec![
        ("Flume1_coarse_bc3".to_string(), 21_264, 5_328),
        ("Flume4_coarse_bc3".to_string(), 29_304, 6_408),
    ];
    for (n, np, nb) in [
        (1, 21_264, 5_328),
        (2, 24_192, 5_724),
        (3, 26_164, 6_014),
        (4, 29_304, 6_408),
    ] {
        for sps in ["", "_stockSPS"] {
            variants.push((format!("Flume{n}_coarse{sps}_bc3_shift"), np, nb));
        }
    }
    for (name, np, nb) in variants {
        let c = sphysics::case::Case::read(&dir.join(format!("{name}.txt")), &opts).unwrap();
        assert!(c.warnings.is_empty());
        let stock = name.contains("_stockSPS");
        assert_eq!(c.viscosity, if stock { 3 } else { 4 }, "{name}");
        // The twins differ only in the viscosity answers (and what they imply).
        if stock {
            let twin = name.replace("_stockSPS", "");
            let t = sphysics::case::Case::read(&dir.join(format!("{twin}.txt")), &opts).unwrap();
            let key = |c: &sphysics::case::Case| {
                (
                    c.shifting,
                    c.bc,
                    c.wall_density,
                    c.geometry.clone(),
                    c.kernel,
                )
            };
            assert_eq!(key(&t), key(&c), "{name}");
        }
        let g = sphysics::gen::generate(&c).unwrap();
        assert_eq!(
            (g.indat.np, g.indat.nb, g.indat.i_bc),
            (np, nb, 2),
            "{name}"
        );
        let r = g.indat.rough_channel(Path::new("INDAT")).unwrap().unwrap();
        assert_eq!(r.wall_density, 1, "{name}");
        let shift = if name.ends_with("_shift") {
            (2.0, 0.1)
        } else {
            (0.0, 0.0)
        };
        assert_eq!((r.shift_a, r.shift_cap), shift, "{name}");
    }
    // The c0 = 10 m/s variants of the shifting cases: their twins with only the sound-speed
    // coefficient changed, to c0 = coef √(g H) = 10 m/s.
    for n in 1..=4 {
        for sps in ["", "_stockSPS"] {
            let name = format!("Flume{n}_coarse{sps}_bc3_shift");
            let twin = sphysics::case::Case::read(&dir.join(format!("{name}.txt")), &opts).unwrap();
            let path = dir.join(format!("{name}_c10.txt"));
            let mut c = sphysics::case::Case::read(&path, &opts).unwrap();
            let c0 = c.coef_sound * (9.81 * c.h_swl).sqrt();
            assert!((c0 - 10.0).abs() < 1e-3, "{name}_c10: c0 = {c0}");
            assert!(c.warnings.is_empty(), "{name}_c10");
            c.coef_sound = twin.coef_sound;
            c.source = twin.source.clone();
            let answers = |c: &sphysics::case::Case| {
                c.transcript
                    .iter()
                    .filter(|a| a.question != "coef_sound")
                    .cloned()
                    .collect::<Vec<_>>()
            };
            assert_eq!(answers(&c), answers(&twin), "{name}_c10");
            c.transcript = twin.transcript.clone();
            assert_eq!(c, twin, "{name}_c10");
        }
        // The developed starts: the c10 cases with m = 0 and Ū = 0.
        for sps in ["", "_stockSPS"] {
            let c10 = format!("Flume{n}_coarse{sps}_bc3_shift_c10");
            let twin = sphysics::case::Case::read(&dir.join(format!("{c10}.txt")), &opts).unwrap();
            let mut c =
                sphysics::case::Case::read(&dir.join(format!("{c10}_dev.txt")), &opts).unwrap();
            assert!(c.warnings.is_empty(), "{c10}_dev");
            match (&mut c.geometry, &twin.geometry) {
                (Geometry::Flume(f), Geometry::Flume(t)) => {
                    assert_eq!((f.u_bulk, f.m), (0.0, 0.0), "{c10}_dev");
                    (f.u_bulk, f.m) = (t.u_bulk, t.m);
                }
                _ => panic!("{c10}_dev: not a flume"),
            }
            c.source = twin.source.clone();
            c.transcript = twin.transcript.clone();
            assert_eq!(c, twin, "{c10}_dev");
        }
    }
}

#[test]
fn boundary_answers_12_and_13_give_the_dynamic_boundary_particles_the_fluids_mass() {
    // SPHysicsgen gives the fixed DBC particles half the fluid's mass; 12 and 13 are the
    // answers 2 and 3 with the fluid's (the full-mass bed of compat/flume/REPORT.md, which
    // receives the first layer's stress: tests/rough_model.rs). The generated case is the
    // same particle for particle, INDAT byte for byte, except the boundary masses, doubled
    // to the whole ρ dx dy dz at each boundary particle's own initial density, as the fluid's.
    for (half, full) in [(2, 12), (3, 13)] {
        let mut out = Vec::new();
        for bc in [half, full] {
            let case = narrow_variant(bc, 0.016, 0.005, &format!("flume_mass{bc}"));
            let (g, dir) = common::generate_into(&case, Dim::Three, &format!("flume_mass{bc}"));
            let _ = std::fs::remove_file(&case);
            let indat = std::fs::read(dir.join("INDAT")).unwrap();
            let ipart = std::fs::read_to_string(dir.join("IPART")).unwrap();
            let _ = std::fs::remove_dir_all(dir);
            out.push((g, indat, ipart));
        }
        let ((a, indat_a, ipart_a), (b, indat_b, ipart_b)) = (&out[0], &out[1]);
        assert_eq!(indat_a, indat_b, "bc {full}: INDAT as bc {half}'s");
        let r = b.indat.rough_channel(Path::new("INDAT")).unwrap().unwrap();
        assert_eq!((b.indat.i_bc, r.wall_density), (2, i32::from(full == 13)));
        let nb = a.indat.nb as usize;
        let (p, q) = (&a.particles, &b.particles);
        assert_eq!(p.len(), q.len());
        assert!(nb > 0 && nb < p.len());
        for i in 0..p.len() {
            let same = [
                (p.x[i], q.x[i]),
                (p.y[i], q.y[i]),
                (p.z[i], q.z[i]),
                (p.u[i], q.u[i]),
                (p.w[i], q.w[i]),
                (p.rho[i], q.rho[i]),
                (p.p[i], q.p[i]),
            ];
            assert!(same.iter().all(|(s, t)| s == t), "bc {full}: particle {i}");
            let factor = if i < nb { 2.0 } else { 1.0 };
            assert_eq!(q.m[i], factor * p.m[i], "bc {full}: mass of particle {i}");
        }
        // A boundary particle now carries ρ dx dy dz at its own density (ρ0, or the generator's
        // hydrostatic value near the fill), as a fluid particle does at its hydrostatic one.
        let vol = b.indat.dx * b.indat.dy * b.indat.dz;
        for i in [0, nb / 2, nb - 1] {
            let want = q.rho[i] * vol;
            assert!(
                (q.m[i] - want).abs() < 1e-6 * want,
                "bc {full}: boundary particle {i} has {} for ρ dx dy dz = {want}",
                q.m[i]
            );
        }
        // IPART: only the mass field (the last of each line) of the first nb lines changes.
        let (la, lb): (Vec<&str>, Vec<&str>) =
            (ipart_a.lines().collect(), ipart_b.lines().collect());
        assert_eq!(la.len(), lb.len());
        let changed = (0..la.len()).filter(|&i| la[i] != lb[i]).count();
        assert_eq!(changed, nb, "bc {full}: IPART lines changed");
        for i in 0..nb {
            let cut = la[i].len() - 16;
            assert_eq!(
                la[i][..cut],
                lb[i][..cut],
                "bc {full}: IPART line {}",
                i + 1
            );
        }
    }
}

#[test]
fn developed_start_lays_the_one_column_steady_profile_scaled_to_the_bulk_velocity() {
    // Flume velocity answer m = 0 (the developed start): every fluid layer starts at the
    // speed of the flume model reduced to one column (`solver::column`), at the case's own
    // spacing, drag and viscosity, scaled to the answer's Ū (0.25 m/s here) or as it is for
    // Ū = 0. The profile read back from IPART is the column's steady profile: it balances
    // the drive exactly in the column, where the power law of the same Ū does not.
    use sphysics::rough::column::{mean, Column};
    let text = std::fs::read_to_string(CASE).unwrap();
    let line = "0.25,2.8             Flume: initial bulk velocity, power-law exponent m";
    assert!(text.contains(line));
    let layer_means = |p: &Particles, nb: usize, dx: f64, n: usize| -> Vec<f64> {
        let (mut s, mut c) = (vec![0.0; n], vec![0usize; n]);
        for a in nb..p.len() {
            let k = (p.z[a] / dx).round() as usize;
            s[k - 1] += p.u[a];
            c[k - 1] += 1;
            // One speed per layer, none across or up.
            assert_eq!((p.v[a], p.w[a]), (0.0, 0.0));
        }
        assert!(c.iter().all(|&k| k == c[0]), "equal layers {c:?}");
        s.iter().zip(&c).map(|(s, &k)| s / k as f64).collect()
    };
    let mut profiles = Vec::new();
    for (u, tag) in [("0.25", "dev_scaled"), ("0", "dev_own"), ("", "power")] {
        let answer = if u.is_empty() {
            line.to_string()
        } else {
            format!("{u},0                Flume: developed start")
        };
        let p = std::env::temp_dir().join(format!("sphysics_{tag}_{}.txt", std::process::id()));
        std::fs::write(&p, text.replace(line, &answer)).unwrap();
        let (g, dir) = common::generate_into(&p, Dim::Three, tag);
        let _ = std::fs::remove_file(&p);
        let d = &g.indat;
        let r = d.rough_channel(Path::new("INDAT")).unwrap().unwrap();
        let column = Column::of_run(d, &r);
        let back = Particles::read(&dir.join("IPART"), Some(Dim::Three)).unwrap();
        let u_layers = layer_means(&back, d.nb as usize, d.dx, column.layers);
        profiles.push((tag, column, u_layers));
        let _ = std::fs::remove_dir_all(dir);
    }
    let steady = profiles[0].1.steady().unwrap();
    for (tag, column, u) in &profiles {
        assert_eq!(u.len(), steady.u.len(), "{tag}");
        let n = u.len() as f64;
        let want = match *tag {
            "dev_scaled" => 0.25,
            "dev_own" => steady.u_bulk,
            // The power law's U_max = Ū (m + 1)/m gives the continuous depth mean Ū; the
            // lattice's layers z = k dx, k = 1..N, average more (8 % here, six layers).
            _ => {
                let umax = 0.25 * 3.8 / 2.8;
                (1..=u.len())
                    .map(|k| umax * (k as f64 * column.dx / column.depth).powf(1.0 / 2.8))
                    .sum::<f64>()
                    / n
            }
        };
        // IPART holds eight significant digits.
        assert!(
            (mean(u) - want).abs() < 1e-7,
            "{tag}: Ū {} vs {want}",
            mean(u)
        );
        let scale = want / steady.u_bulk;
        let worst = u
            .iter()
            .zip(&steady.u)
            .map(|(a, b)| (a - b * scale).abs())
            .fold(0.0f64, f64::max);
        if *tag == "power" {
            // The power law is another profile: its bed layer is faster, its top slower.
            assert!(worst > 0.01, "power law vs column: {worst}");
        } else {
            assert!(worst < 1e-7, "{tag}: {worst}");
        }
        if *tag == "dev_own" {
            // Unscaled, the column resists exactly its drive: a fixed point of the model.
            assert!((column.resistance(u) - 1.0).abs() < 1e-5);
        }
    }
    // Scaled to 0.25 m/s the resistance goes as Ū²; the power law of the same Ū resists more
    // (its sheared bed layer), so it decelerates towards the column's Ū.
    let (scaled, power) = (&profiles[0], &profiles[2]);
    let ratio = (0.25 / steady.u_bulk).powi(2);
    assert!((scaled.1.resistance(&scaled.2) / ratio - 1.0).abs() < 0.02);
    assert!(power.1.resistance(&power.2) > 1.2 * scaled.1.resistance(&scaled.2));
}

#[test]
fn sampling_2_reaches_indat_and_charges_only_the_first_layer_at_the_caps_velocity() {
    // The drag sampling answer 2 (docs/rough-channel.md §4.2): the case reads, INDAT carries
    // 2, the run's roughness has the profile weight, and in the flume model reduced to one column
    // only the first layer's drag changes — by the cap's mean of (s/z_1)² against its chord,
    // computed here by quadrature — so the steady column runs faster than with sampling 1.
    use sphysics::rough::column::Column;
    use sphysics::rough::roughness::Roughness;
    let text = std::fs::read_to_string(CASE).unwrap();
    let line = "0.45,0,0,1           Flume: Cd";
    assert!(text.contains(line));
    let mut columns = Vec::new();
    for code in [1, 2] {
        let p = std::env::temp_dir().join(format!("sphysics_s{code}_{}.txt", std::process::id()));
        std::fs::write(
            &p,
            text.replace(line, &format!("0.45,0,0,{code}           Flume: Cd")),
        )
        .unwrap();
        let (g, dir) = common::generate_into(&p, Dim::Three, &format!("sampling{code}"));
        let back = Indat::read(&dir.join("INDAT")).unwrap();
        let r = back.rough_channel(&dir.join("INDAT")).unwrap().unwrap();
        assert_eq!(r.sampling, code);
        assert_eq!(
            back.rough_channel(Path::new("INDAT")).unwrap(),
            g.indat.rough_channel(Path::new("INDAT")).unwrap()
        );
        let rg = Roughness::of(&r, back.dx).unwrap();
        assert_eq!(rg.profile, code == 2);
        columns.push(Column::of_run(&back, &r));
        let _ = std::fs::remove_dir_all(dir);
        let _ = std::fs::remove_file(p);
    }
    let (c1, c2) = (&columns[0], &columns[1]);
    let rg = c2.roughness.unwrap();
    let (dx, h_d) = (c2.dx, rg.h_d);
    // The first layer's cell [0, 1.5 dx] with the particle at dx: weight (s/dx)² below it.
    let n = 100_000;
    let ds = (1.5 * dx).min(h_d) / n as f64;
    let (mut plain, mut weighted) = (0.0, 0.0);
    for i in 0..n {
        let s = (i as f64 + 0.5) * ds;
        plain += rg.chord(s) * ds;
        weighted += rg.chord(s) * (s / dx).min(1.0).powi(2) * ds;
    }
    let u = 0.2;
    let ratio = c2.drag(1, u) / c1.drag(1, u);
    assert!((ratio / (weighted / plain) - 1.0).abs() < 1e-6, "{ratio}");
    assert!(
        ratio < 0.9,
        "the cap below the first particle is slower: {ratio}"
    );
    for j in 2..=c1.layers {
        assert_eq!(c1.drag(j, u), c2.drag(j, u), "layer {j}");
    }
    let (e1, e2) = (c1.steady().unwrap(), c2.steady().unwrap());
    assert!(e2.u_bulk > e1.u_bulk && e2.drag_share < e1.drag_share);
}
