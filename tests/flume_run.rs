//! The rough flume of Gabreil et al. (2022) end to end: a run, its momentum balance D1 and
//! `sphysics stats`, on the flume's full 0.46 m width at the coarse dx
//! (`tests/flume_ci_wide.txt`: condition 1, 9,792 particles, c0 = 8 m/s, 2 s; several minutes).
//! The narrow channel of the other flume tests (`tests/flume_model.rs`,
//! `tests/flume_forces.rs`) is wall-dominated (a third of its section lies in the wall
//! subregions) and is still slowing down after 5 s, while the wide one is stationary from
//! about 0.9 s.

mod common;

use sphysics::io::flume_forces::FlumeForces;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::rough::stats::{compute, StatsOptions, DEFAULT_W_MIN};
use sphysics::solver::run::{run, RunOptions};
use std::path::Path;

/// The full-width channel that reaches a steady state in CI time.
const CASE_WIDE: &str = "tests/flume_ci_wide.txt";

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
    // D1 proper (docs/rough-channel.md §8): once the flow is steady the drive Σ m g_x is
    // carried by the drag and the reactions of the bed and the walls. The flow starts from the
    // power law, whose near-bed speed gives 1.8 × the drive in resistance; by 0.9 s that has
    // relaxed and Ū holds still. Over 1–2 s: D1 = +1.9%, Ū drifts by −0.23% (Wendland; the
    // cubic spline: +2.8%, −0.33%).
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
    // bed carries about 0.2 (compat/flume/REPORT.md, "Why the DBC bed receives less than the
    // one-column model's datum stress"; measured: 0.254 against 0.315 m/s). A column built
    // from the wrong records would leave this band.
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
    // Part of the first layer sinks towards the DBC bed (compat/flume/REPORT.md, "Particle
    // pairing: why the first layer sinks"); within 1-2 s it is still a minority of the layer.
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
