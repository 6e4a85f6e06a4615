//! Acceptance (issue 4): short-run agreement with the original SPHYSICS_2D (case 1 to 1.05 s,
//! the option variants to 0.3 s): at every kept PART time the fluid front (99.5th percentile
//! of fluid x), the fluid kinetic energy and the potential-energy change agree within 1% of
//! their peak values, and the same particles leave the domain.

mod common;

use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};
use std::path::Path;

struct Stats {
    front: f64,
    ke: f64,
    pe: f64,
    lost: Vec<usize>,
}

fn stats(t: &Particles, nb: usize) -> Stats {
    let front = common::front(&t.x[nb..]);
    let (mut ke, mut pe) = (0.0, 0.0);
    let xmax = t.x[..nb].iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let mut lost = Vec::new();
    for i in nb..t.len() {
        ke += 0.5 * t.m[i] * (t.u[i] * t.u[i] + t.w[i] * t.w[i]);
        pe += 9.81 * t.m[i] * t.z[i];
        if t.x[i] > 1.5 * xmax && t.z[i] == 0.0 {
            lost.push(i);
        }
    }
    Stats {
        front,
        ke,
        pe,
        lost,
    }
}

fn compare_short(case_file: &Path, reference: &Path, tag: &str) -> Vec<String> {
    let (g, dir) = common::generate_into(case_file, Dim::Two, &format!("short_{tag}"));
    let nb = g.indat.nb as usize;
    if let Err(e) = run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    }) {
        return vec![format!("{tag}: {e}")];
    }
    let pe0 = stats(&g.particles, nb).pe;
    let mut rows = Vec::new();
    for e in std::fs::read_dir(reference).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with("PART_") || name == "EPART" {
            let a = stats(&Particles::read(&dir.join(&name), None).unwrap(), nb);
            let b = stats(&Particles::read(&p, None).unwrap(), nb);
            rows.push((name, a, b));
        }
    }
    let peak = |f: &dyn Fn(&Stats) -> f64| rows.iter().map(|r| f(&r.2).abs()).fold(0.0, f64::max);
    let (fpk, kpk, ppk) = (peak(&|s| s.front), peak(&|s| s.ke), peak(&|s| s.pe - pe0));
    let mut bad = Vec::new();
    for (name, a, b) in &rows {
        let df = (a.front - b.front).abs() / fpk;
        let dk = (a.ke - b.ke).abs() / kpk;
        let dp = (a.pe - b.pe).abs() / ppk;
        if df > 0.01 || dk > 0.01 || dp > 0.01 {
            bad.push(format!(
                "{tag} {name}: front {:.2}%, KE {:.2}%, dPE {:.2}% of peak",
                100.0 * df,
                100.0 * dk,
                100.0 * dp
            ));
        }
        if a.lost != b.lost {
            bad.push(format!(
                "{tag} {name}: lost {:?} vs the Fortran's {:?}",
                a.lost, b.lost
            ));
        }
    }
    if rows.is_empty() {
        bad.push(format!("{tag}: no frames"));
    }
    let _ = std::fs::remove_dir_all(&dir);
    bad
}

#[test]
fn case1_short_run_agrees_with_the_fortran() {
    let root = common::fixtures().join("sphysics2d/Case1");
    let bad = compare_short(
        &root.join("case/Case1_short.txt"),
        &root.join("short"),
        "Case1",
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn option_variants_short_runs_agree_with_the_fortran() {
    let root = common::fixtures().join("sphysics2d_options");
    let mut bad = Vec::new();
    let mut n = 0;
    for id in [
        "BASE", "K1", "K3", "A2", "A3", "F0", "F1", "C2", "V3", "D1", "P1",
    ] {
        let case = root.join(format!("{id}/case/{id}_short.txt"));
        let reference = root.join(format!("{id}/short"));
        if case.exists() && reference.is_dir() {
            n += 1;
            bad.extend(compare_short(&case, &reference, id));
        }
    }
    assert!(n >= 10, "only {n} variants");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
