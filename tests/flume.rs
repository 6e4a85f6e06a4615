//! The rough flume of Gabreil et al. (2022) end to end. The case grammar, INDAT block and
//! generator are checked on a narrow, coarse channel (`tests/flume_ci.txt`: condition 1's
//! depth, slope and roughness in a 0.1 m wide channel, dx = 7.3 mm, 2,736 particles). The run,
//! its momentum balance D1 and `sphysics stats` are checked on the flume's full 0.46 m width
//! at the same dx (`tests/flume_ci_wide.txt`: 9,792 particles, c0 = 8 m/s, 2 s): the narrow
//! channel is wall-dominated (a third of its section lies in the wall subregions) and is
//! still slowing down after 5 s, while the wide one is stationary from about 0.9 s.

mod common;

use sphysics::case::Geometry;
use sphysics::io::flume_forces::FlumeForces;
use sphysics::io::indat::{Indat, RoughChannel};
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::rough::mixing::MixingLength;
use sphysics::rough::stats::{compute, StatsOptions, DEFAULT_W_MIN};
use sphysics::solver::kernel::{CubicSpline, Kernel};
use sphysics::solver::run::{run, RunOptions};
use std::path::Path;

const CASE: &str = "tests/flume_ci.txt";
/// The full-width channel that reaches a steady state in CI time.
const CASE_WIDE: &str = "tests/flume_ci_wide.txt";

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
fn coarse_flume_run_closes_its_momentum_balance_and_stats_agree_with_it() {
    let (g, dir) = common::generate_into(Path::new(CASE_WIDE), Dim::Three, "flume_run");
    let s = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })
    .unwrap();
    assert_eq!(s.lost, 0);
    // Particles cross the periodic plane at almost every step; the lists are rebuilt only
    // when a particle has moved half the skin (about every 60 steps at 0.3 m/s), not at each
    // wrap.
    assert!(
        s.list_builds * 20 < s.evaluations,
        "{} list builds in {} force evaluations",
        s.list_builds,
        s.evaluations
    );
    let ff = FlumeForces::read(&dir.join("FLUME_FORCES")).unwrap();
    assert!(ff.rows.len() >= 39, "{} rows", ff.rows.len());
    let mass0: f64 = g.particles.m[g.indat.nb as usize..].iter().sum();
    let p0: f64 = (g.indat.nb as usize..g.particles.len())
        .map(|a| g.particles.m[a] * g.particles.u[a])
        .sum();
    // The impulse of drive minus resistance (drag + the force on the walls and the bed) is the
    // fluid's momentum change: nothing else (XSPH, the density filter, the periodic wrap)
    // may change it. Checked row by row, each row's interval against its momentum step.
    let mut prev = p0;
    let mut impulse_total = 0.0;
    for r in &ff.rows {
        assert!(
            (r.mass / mass0 - 1.0).abs() < 1e-6,
            "mass is conserved (IPART holds 8 digits)"
        );
        let impulse = (r.drive - r.resistance()) * r.interval;
        let dp = r.px - prev;
        assert!(
            (dp - impulse).abs() < 0.05 * r.drive * r.interval,
            "t = {}: ΔP = {dp:e} but the forces give {impulse:e}",
            r.time
        );
        impulse_total += r.drive * r.interval;
        prev = r.px;
    }
    // Over the whole run the balance closes to 1% of the drive's impulse.
    let last = ff.rows.last().unwrap();
    let res_impulse: f64 = ff.rows.iter().map(|r| r.resistance() * r.interval).sum();
    let d1 = (impulse_total - res_impulse - (last.px - p0)) / impulse_total;
    assert!(d1.abs() < 0.01, "D1 with the momentum change: {d1}");
    // D1 proper (ROUGH_CHANNEL_MODEL.md §8): once the flow is steady the drive Σ m g_x is
    // carried by the drag and the reactions of the bed and the walls. The flow starts from the
    // power law, whose near-bed speed gives 1.8 × the drive in resistance; by 0.9 s that has
    // relaxed and Ū holds still. Over 1–2 s: D1 = +1.9%, Ū drifts by −0.23% (Wendland; the cubic spline: +2.8%, −0.33%).
    let window: Vec<_> = ff
        .rows
        .iter()
        .filter(|r| r.time > 1.0 + 0.01 && r.time <= 2.0 + 0.01)
        .collect();
    assert!(window.len() >= 19, "{} rows in 1-2 s", window.len());
    let drive: f64 = window.iter().map(|r| r.drive * r.interval).sum();
    let resist: f64 = window.iter().map(|r| r.resistance() * r.interval).sum();
    let d1_steady = resist / drive - 1.0;
    assert!(d1_steady.abs() < 0.05, "D1 over 1-2 s: {d1_steady}");
    println!(
        "D1 over 1-2 s: {:+.2}% (resistance {resist:.4e} N s, drive {drive:.4e} N s)",
        100.0 * d1_steady
    );
    let ub = |r: &sphysics::io::flume_forces::FlumeRow| r.px / r.mass;
    let (u_start, u_end) = (ub(window[0]), ub(window[window.len() - 1]));
    assert!(
        (u_end / u_start - 1.0).abs() < 0.01,
        "Ū is stationary: {u_start} → {u_end}"
    );
    let first = &ff.rows[0];
    assert!(
        first.resistance() > 1.2 * first.drive,
        "the power law starts out of balance: {first:?}"
    );
    // stats over the same window: its D1 is the same balance (and with the momentum change it
    // closes), and its bulk velocity is FLUME_FORCES's.
    let out = dir.join("stats");
    let st = compute(&StatsOptions {
        dir: dir.clone(),
        from: 1.0,
        to: 2.0,
        bin: None,
        map_window: 0.2,
        w_min: DEFAULT_W_MIN,
        out: out.clone(),
        plots: true,
    })
    .unwrap();
    let sm = &st.summary;
    assert!((sm.d1 + sm.momentum_change).abs() < 0.01, "{sm:?}");
    assert!((sm.d1 - d1_steady).abs() < 0.01, "{} vs {d1_steady}", sm.d1);
    assert!(sm.frames >= 19, "{} frames", sm.frames);
    assert!(sm.u_bulk_std_rel < 0.01, "{sm:?}");
    // The fitted drift over the window stays below 1 %, as the end-to-end change does.
    assert!(sm.u_bulk_trend.abs() < 0.01, "{sm:?}");
    // So does each third of the window, and the thirds' D1 average to the window's (the
    // rows are evenly spaced and the drive is constant).
    for u in sm.u_bulk_thirds {
        assert!((u / sm.u_bulk - 1.0).abs() < 0.01, "{sm:?}");
    }
    let d1_mean = sm.d1_thirds.iter().sum::<f64>() / 3.0;
    assert!((d1_mean - sm.d1).abs() < 2e-3, "{sm:?}");
    // The one-column model at this dx (the developed start's profile) settles slower than the
    // 3D channel: its datum stress carries about 0.4 of the drive where the force on the DBC
    // bed carries about 0.2 (REPORT.md, sixteenth session; 0.254 against 0.315 m/s when
    // this test was written). A column built from the wrong records would leave this band.
    let col = sm.u_bulk_column.expect("a drive down the slope");
    println!(
        "stationary U_bulk {:.4} m/s, one-column model {col:.4}",
        sm.u_bulk
    );
    assert!(
        (0.7..0.95).contains(&(col / sm.u_bulk)),
        "{col} vs {}",
        sm.u_bulk
    );
    // The bed drag recomputed from the frames' particles is the solver's (FLUME_FORCES
    // averages over each interval, the frames sample its ends).
    assert!(
        (sm.bed_drag_frames / sm.bed_drag - 1.0).abs() < 0.1,
        "bed drag {} from the frames, {} from FLUME_FORCES",
        sm.bed_drag_frames,
        sm.bed_drag
    );
    // Part of the first layer sinks towards the DBC bed (REPORT.md); within 1-2 s it is
    // still a minority of the layer.
    assert!(
        (0.0..0.5).contains(&sm.sunk_share) && (0.0..=1.0).contains(&sm.sunk_drag_share),
        "{sm:?}"
    );
    println!(
        "bed drag {:.4e} N (frames {:.4e}); first layer below 0.8 dx: {:.1}% (last {:.1}%), {:.1}% of the bed drag",
        sm.bed_drag,
        sm.bed_drag_frames,
        100.0 * sm.sunk_share,
        100.0 * sm.sunk_share_last,
        100.0 * sm.sunk_drag_share
    );
    assert!(sm.u_bulk > 0.25 && sm.u_bulk < 0.35 && (sm.u_bulk - ub(last)).abs() < 0.01);
    // The SPS stress is resolved: positive and of the order of τ_b at the crest; in the wide
    // channel the walls take a small share, of the order of Yang–Lim's H/(kB) = 5%.
    assert!(
        sm.crest_tau_over_tau_b > 0.05 && sm.crest_tau_over_tau_b < 2.0,
        "{sm:?}"
    );
    assert!(sm.wall_share > 0.0 && sm.wall_share < 0.25, "{sm:?}");
    // The paper's central claim, a priori: on this same velocity field the stock Smagorinsky
    // SPS (length C_s Δl = 0.12 × 0.87 dx, a small fraction of the crest's mixing length) gives
    // a small fraction of the crest stress the mixing lengths give, and misses the analytical
    // line by far more.
    assert!(
        sm.crest_stock_tau_over_tau_b > 0.0
            && sm.crest_stock_tau_over_tau_b < 0.2 * sm.crest_tau_over_tau_b
            && sm.centreline_stock_tau_error > 2.0 * sm.centreline_tau_error,
        "{sm:?}"
    );
    // The force across the cuts between the six layers: what the fluid above hands down is
    // of the order of its drive in this nearly steady window, and the SPS carries part of it.
    assert_eq!(sm.cuts.len(), 5, "{:?}", sm.cuts);
    for (i, c) in sm.cuts.iter().enumerate() {
        let total: f64 = c.terms.iter().sum();
        println!(
            "cut {:.1} dx: pressure / laminar / SPS {:?}, total / drive above {:.3}",
            c.z_over_dx,
            c.terms,
            total / c.drive_above
        );
        assert!(c.terms[2] > 0.0 && total / c.drive_above > 0.5 && total / c.drive_above < 2.0);
        if i > 0 {
            assert!(c.drive_above < sm.cuts[i - 1].drive_above);
        }
    }
    let files = st.write(&out, true).unwrap();
    for name in [
        "centreline.csv",
        "section.csv",
        "summary.json",
        "map_U.svg",
        "bulk.svg",
    ] {
        assert!(files.iter().any(|f| f.ends_with(name)), "{name}");
    }
    let centre = std::fs::read_to_string(out.join("centreline.csv")).unwrap();
    assert!(centre.lines().count() >= 4, "{centre}");
    assert!(centre
        .lines()
        .next()
        .unwrap()
        .ends_with(",tau_analytic_over_tau_b,tau_stock_sps_over_tau_b"));
    let parts = Particles::read(&dir.join("EPART"), Some(Dim::Three)).unwrap();
    assert_eq!(parts.len(), g.particles.len());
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
    // Conditions 1 and 4 with Boundary Conditions 3 (the seventh and ninth sessions' runs),
    // and every condition with it and particle shifting, with either SPS (the tenth and
    // eleventh): the same particles, the bed density by summation.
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
    // The c0 = 10 m/s variants of the shifting cases (fourteenth session): their twins with
    // only the sound-speed coefficient changed, to c0 = coef √(g H) = 10 m/s.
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
        // The developed starts (sixteenth session): the c10 cases with m = 0 and Ū = 0.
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

/// `CASE` with the Boundary Conditions answer replaced and a run of `tmax` seconds writing
/// PART frames every `out` seconds from the start.
fn narrow_variant(bc: i32, tmax: f64, out: f64, tag: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(CASE).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    assert!(lines[13].contains("Boundary Conditions"));
    lines[13] = format!("{bc}                    Boundary Conditions");
    assert!(lines[24].contains("tmax and out"));
    lines[24] = format!("{tmax},{out}             Input the tmax and out");
    lines[25] = "0.0                  initial time of outputting general data".into();
    let p = std::env::temp_dir().join(format!("sphysics_{tag}_{}.txt", std::process::id()));
    std::fs::write(&p, lines.join("\n") + "\n").unwrap();
    p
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
        // The periodic length: 18 columns (the generator test above).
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
    // The drag sampling answer 2 (twenty-fifth session): the case reads, INDAT carries 2, the
    // run's roughness has the profile weight, and in the flume model reduced to one column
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
