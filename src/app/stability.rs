//! Stability at the extremes, measured (`sphysics stability`, written as
//! `compat/STABILITY.md` with a stability map): runs of 2D test case 1, a 2D tank at rest and 3D
//! test case 5 at a coarse spacing with one setting pushed each — the coefficient of sound, the
//! CFL number, a fixed time step past the CFL limit, the spacing, no or laminar viscosity, each
//! kernel, each integrator — and a long run of the tank. For each run: whether the health check
//! let it finish, when and why it stopped, and what accuracy it kept (front and kinetic energy
//! against the base run, pressure noise against hydrostatic).

use super::cpu::cpu_seconds;
use super::tradeoff::{at_spacing, front_error, series_error, CASE1_2D};
use crate::case::parse::{parse_case, ParseOptions};
use crate::case::Case;
use crate::error::{Error, Result};
use crate::io::indat::Indat;
use crate::io::kinds::{Kind, Kinds};
use crate::io::options::{Algorithm, Kernel};
use crate::io::part::Particles;
use crate::io::Dim;
use crate::post::diff::kinetic;
use crate::post::frames::{self, FrameKind};
use crate::post::plot::{heatmap_svg, Grid, PlotSpec};
use crate::solver::run::{run, Fixes, RunOptions};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The tank at rest: 0.3 m × 0.2 m, 0.1 m of water, 12 mm spacing (313 particles), the
/// quintic Wendland kernel, the predictor-corrector and artificial viscosity α = 0.1 (with
/// the laminar ν = 1e-6 alone, still water pairs up and rings within a second).
pub const TANK: &str =
    "0\n5\n1\n0\n0\n1\n0.1\n0\n1\n0.1\n10\n2\n1\n1\n1\n0.3,0.2\n0.012,0.012\n0\n\
0,0,0\n0\n0\n0\n0\n0\n2\n0\n0.012,0.288\n0.012,0.1\n0\n1.0,0.1\n0\n0.0005,1.0,-1.0\n0.0001,1\n\
0.2\n1.2\n0\n1\n1\n";

/// One run of the study.
#[derive(Debug, Clone)]
pub struct Variant {
    /// Which case (`case 1`, `tank`, `case 5`).
    pub case: &'static str,
    /// What is pushed (`coefficient of sound`, `CFL`, ...).
    pub family: &'static str,
    /// The setting (`c = 3`, ...).
    pub label: String,
    /// The setting's value, for the map.
    pub value: f64,
    /// The case as run.
    pub setup: Case,
    /// Quirk fixes.
    pub fixes: Fixes,
}

/// What a run gave.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The variant.
    pub variant: Variant,
    /// Whether it reached its end time.
    pub stable: bool,
    /// Where it stopped: time (s) and step, when it did.
    pub stopped: Option<(f64, u64)>,
    /// What the health check (or the solver) said when it stopped.
    pub message: String,
    /// CPU seconds.
    pub cpu_s: f64,
    /// Particles.
    pub np: usize,
    /// Front error against the base run (relative), when the case has a front.
    pub front: Option<f64>,
    /// Fluid kinetic-energy error against the base run (relative to its peak).
    pub kinetic: Option<f64>,
    /// Pressure noise: the standard deviation of p − ρ0 g (z_top − z) over the fluid of the
    /// last frame, over ρ0 g H.
    pub noise: Option<f64>,
    /// Fluid kinetic energy of the last frame over m g H (the tank: should stay near 0).
    pub spurious: Option<f64>,
    /// Energy drift: the change of the fluid's total energy (kinetic + potential + thermal,
    /// from ENERGY) between its first and last rows, over m g H.
    pub drift: Option<f64>,
    /// Particle pairing: the smallest distance between two fluid particles in the last frame,
    /// over the initial spacing (1 when the lattice holds; near 0 when particles clump).
    pub pairing: Option<f64>,
}

/// Reads a Case text with the question flow of `dim`.
fn case_of(name: &str, text: &str, dim: Dim) -> Result<Case> {
    parse_case(
        Path::new(name),
        text,
        &ParseOptions {
            dim,
            ..Default::default()
        },
    )
}

/// The variants of the study.
pub fn variants(long_steps: u64) -> Result<Vec<Variant>> {
    let mut case1 = case_of("Case1.txt", CASE1_2D, Dim::Two)?;
    (case1.tmax, case1.out) = (0.4, 0.02);
    let tank = case_of("Tank.txt", TANK, Dim::Two)?;
    let mut case5 = at_spacing(
        &case_of("Case5_3D.txt", super::solve::DEMO_CASE, Dim::Three)?,
        0.06,
    );
    (case5.tmax, case5.out) = (0.2, 0.02);
    let mut out = Vec::new();
    let mut push = |case: &'static str,
                    family: &'static str,
                    label: String,
                    value: f64,
                    setup: Case,
                    fixes: Fixes| {
        out.push(Variant {
            case,
            family,
            label,
            value,
            setup,
            fixes,
        })
    };
    let d = Fixes::default();
    push("case 1", "base", "as shipped".into(), 0.0, case1.clone(), d);
    for c in [1.0, 3.0, 5.0, 20.0, 40.0, 100.0] {
        let mut s = case1.clone();
        s.coef_sound = c;
        push(
            "case 1",
            "coefficient of sound",
            format!("coef = {c}"),
            c,
            s,
            d,
        );
    }
    for cfl in [0.05, 0.1, 0.4, 0.8, 1.2, 2.0] {
        let mut s = case1.clone();
        s.cfl = cfl;
        push("case 1", "CFL number", format!("CFL = {cfl}"), cfl, s, d);
    }
    // Case 1's own variable dt is about 1.65e-4 s at CFL 0.2, so its limit at CFL 1 is about
    // 8e-4 s: these fixed steps go from half the usual to past the limit.
    for dt in [1e-4, 2e-4, 4e-4, 8e-4, 1.6e-3] {
        let mut s = case1.clone();
        s.ivar_dt = 0;
        s.dt = dt;
        push("case 1", "fixed time step", format!("dt = {dt}"), dt, s, d);
    }
    for dx in [0.015, 0.06] {
        push(
            "case 1",
            "spacing",
            format!("dx = {dx}"),
            dx,
            at_spacing(&case1, dx),
            d,
        );
    }
    {
        let mut s = case1.clone();
        s.viscos_val = 0.0;
        push("case 1", "viscosity", "artificial, α = 0".into(), 0.0, s, d);
        let mut s = case1.clone();
        s.viscosity = 2;
        s.viscos_val = 1e-6;
        push(
            "case 1",
            "viscosity",
            "laminar, ν = 1e-6".into(),
            1e-6,
            s,
            d,
        );
    }
    for &(_, code, name) in Kernel::ALL {
        if code == case1.kernel {
            continue;
        }
        let mut s = case1.clone();
        s.kernel = code;
        push("case 1", "kernel", name.into(), f64::from(code), s, d);
    }
    for &(a, code, name) in Algorithm::ALL {
        if code == case1.algorithm {
            continue;
        }
        let mut s = case1.clone();
        s.algorithm = code;
        if a == Algorithm::Verlet {
            s.ndt_verlet_perform = 40;
            s.ndt_dbc_perform = 1;
        }
        let fixes = Fixes {
            beeman: a == Algorithm::Beeman,
            ..d
        };
        push(
            "case 1",
            "integrator",
            name.into(),
            f64::from(code),
            s,
            fixes,
        );
    }
    // The tank: coefficient of sound × CFL number, the stability map.
    for c in [1.0, 3.0, 5.0, 10.0, 20.0, 40.0, 100.0] {
        for cfl in [0.05, 0.1, 0.2, 0.4, 0.8, 1.2, 2.0] {
            let mut s = tank.clone();
            s.coef_sound = c;
            s.cfl = cfl;
            push("tank", "map", format!("coef = {c}, CFL = {cfl}"), c, s, d);
        }
    }
    // The long run of the tank at rest.
    {
        let mut s = tank.clone();
        s.ivar_dt = 0;
        s.dt = 2e-4;
        s.tmax = 2e-4 * long_steps as f64;
        s.out = s.tmax / 20.0;
        push(
            "tank",
            "long run",
            format!("{long_steps} steps"),
            long_steps as f64,
            s,
            d,
        );
    }
    // 3D case 5 at a coarse spacing: the base, a low sound speed, a large CFL number.
    push("case 5", "base", "dx = 0.06".into(), 0.0, case5.clone(), d);
    for (family, label, c, cfl) in [
        ("coefficient of sound", "coef = 3", 3.0, None),
        ("CFL number", "CFL = 1.2", 0.0, Some(1.2)),
    ] {
        let mut s = case5.clone();
        if c > 0.0 {
            s.coef_sound = c;
        }
        if let Some(cfl) = cfl {
            s.cfl = cfl;
        }
        push("case 5", family, label.into(), c, s, d);
    }
    Ok(out)
}

/// The (time, step) in a health-check message ("at t = 0.15 s, step 912: ...").
fn stopped_at(message: &str) -> Option<(f64, u64)> {
    let t = message.split("at t = ").nth(1)?;
    let time: f64 = t.split(' ').next()?.parse().ok()?;
    let step: u64 = t
        .split("step ")
        .nth(1)?
        .split(|c: char| !c.is_ascii_digit())
        .next()?
        .parse()
        .ok()?;
    Some((time, step))
}

/// Runs one variant in `dir`.
pub fn run_variant(v: &Variant, dir: &Path) -> Result<Outcome> {
    let _ = std::fs::remove_dir_all(dir);
    let g = crate::gen::generate(&v.setup)?;
    g.write(dir)?;
    let c0 = cpu_seconds();
    let r = run(&RunOptions {
        dir: dir.to_path_buf(),
        fixes: v.fixes,
        ..Default::default()
    });
    let cpu_s = cpu_seconds() - c0;
    let (stable, message) = match r {
        Ok(_) => (true, String::new()),
        Err(e @ Error::Unstable { .. }) => (false, e.to_string()),
        Err(e) => return Err(e),
    };
    let d = Indat::read(&dir.join("INDAT"))?;
    let kinds = Kinds::read_with(dir, &d)?;
    let fluid = kinds.range(Kind::Fluid);
    let mut o = Outcome {
        variant: v.clone(),
        stable,
        stopped: stopped_at(&message),
        message,
        cpu_s,
        np: g.particles.len(),
        front: None,
        kinetic: None,
        noise: None,
        spurious: None,
        drift: None,
        pairing: None,
    };
    // The last frame: its pressure against hydrostatic and its kinetic energy.
    let last = frames::list(dir)?
        .into_iter()
        .rfind(|f| matches!(f.kind, FrameKind::Part | FrameKind::End));
    if let Some(f) = last {
        let p = Particles::read(&f.path, Some(d.dim()))?;
        let top = g.particles.z[fluid.clone()]
            .iter()
            .fold(f64::MIN, |a, &b| a.max(b))
            + 0.5 * d.dz;
        let (rho0, g0) = (f64::from(d.rho0), f64::from(crate::constants::G));
        let depth = top
            - g.particles.z[fluid.clone()]
                .iter()
                .fold(f64::MAX, |a, &b| a.min(b));
        let play = in_play(&p, fluid.clone(), &g.particles);
        let dev: Vec<f64> = play
            .iter()
            .copied()
            .filter(|&i| p.p[i].is_finite())
            .map(|i| p.p[i] - rho0 * g0 * (top - p.z[i]))
            .collect();
        if !dev.is_empty() && depth > 0.0 {
            let mean = dev.iter().sum::<f64>() / dev.len() as f64;
            let var = dev.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / dev.len() as f64;
            o.noise = Some(var.sqrt() / (rho0 * g0 * depth));
            let mass: f64 = fluid.clone().map(|i| p.m[i]).sum();
            o.spurious = Some(kinetic(&p, fluid.clone()) / (mass * g0 * depth));
            let energy = crate::io::energy::Energy::read(&dir.join("ENERGY"))?;
            if let (Some(a), Some(b)) = (energy.rows.first(), energy.rows.last()) {
                let total = |r: &[f64; 7]| r[1] + r[2] + r[3];
                o.drift = Some((total(b) - total(a)) / (mass * g0 * depth));
            }
            o.pairing = closest_pair(&p, &play).map(|r| r / d.dx);
        }
    }
    Ok(o)
}

/// The fluid particles still in play in `p`: finite x below the place where the run parks the
/// particles it lost (x = 2 (x_max + 0.1 h), x_max the largest x of `initial`;
/// docs/solver/overview.md), so that parked particles count in no front, noise or pairing.
fn in_play(p: &Particles, fluid: std::ops::Range<usize>, initial: &Particles) -> Vec<usize> {
    let park = 1.5 * initial.x.iter().fold(0.0f64, |a, &b| a.max(b));
    fluid
        .filter(|&i| p.x[i].is_finite() && p.x[i] < park)
        .collect()
}

/// The smallest distance between two particles of `range` with finite positions (a
/// cell-sorted search with cells as large as that distance can be, so linear in the count).
fn closest_pair(p: &Particles, range: &[usize]) -> Option<f64> {
    let pts: Vec<[f64; 3]> = range
        .iter()
        .map(|&i| [p.x[i], p.y.get(i).copied().unwrap_or(0.0), p.z[i]])
        .filter(|q| q.iter().all(|v| v.is_finite()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    // Start from an upper bound (the first two points), then search cells of that size.
    let d2 = |a: &[f64; 3], b: &[f64; 3]| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>();
    let mut best = d2(&pts[0], &pts[1]);
    let lo = pts.iter().fold([f64::MAX; 3], |m, q| {
        [m[0].min(q[0]), m[1].min(q[1]), m[2].min(q[2])]
    });
    let hi = pts.iter().fold([f64::MIN; 3], |m, q| {
        [m[0].max(q[0]), m[1].max(q[1]), m[2].max(q[2])]
    });
    // Cells no smaller than the domain over 1,000 per side, so the table stays small.
    let extent = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
    let size = best.sqrt().max(extent / 1000.0).max(f64::MIN_POSITIVE);
    let key = |q: &[f64; 3]| [0, 1, 2].map(|k| ((q[k] - lo[k]) / size).floor() as i64);
    let mut cells: std::collections::HashMap<[i64; 3], Vec<usize>> = Default::default();
    for (i, q) in pts.iter().enumerate() {
        cells.entry(key(q)).or_default().push(i);
    }
    for (i, q) in pts.iter().enumerate() {
        let c = key(q);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(list) = cells.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) {
                        for &j in list.iter().filter(|&&j| j > i) {
                            best = best.min(d2(q, &pts[j]));
                        }
                    }
                }
            }
        }
    }
    Some(best.sqrt())
}

/// (time, value) per PART frame.
type Series = Vec<(f64, f64)>;

/// The front (99.5th percentile of the fluid's x) and fluid kinetic energy per PART frame.
fn series(dir: &Path) -> Result<(Series, Series)> {
    let d = Indat::read(&dir.join("INDAT"))?;
    let kinds = Kinds::read_with(dir, &d)?;
    let fluid = kinds.range(Kind::Fluid);
    let initial = Particles::read(&dir.join("IPART"), Some(d.dim()))?;
    let (mut front, mut ke) = (Vec::new(), Vec::new());
    for f in frames::list(dir)? {
        let (FrameKind::Part, Some(t)) = (f.kind, f.time) else {
            continue;
        };
        let p = Particles::read(&f.path, Some(d.dim()))?;
        let mut xs: Vec<f64> = in_play(&p, fluid.clone(), &initial)
            .into_iter()
            .map(|i| p.x[i])
            .collect();
        xs.sort_by(f64::total_cmp);
        if let Some(&x) = xs.get(((xs.len().max(1) - 1) as f64 * 0.995) as usize) {
            front.push((t, x));
        }
        ke.push((t, kinetic(&p, fluid.clone())));
    }
    Ok((front, ke))
}

/// Runs the study in `work` (one folder per run, kept until its series are read) and writes
/// the report to `output` with the map beside it; returns the report.
pub fn study(work: &Path, output: &Path, long_steps: u64, only: &[String]) -> Result<String> {
    std::fs::create_dir_all(work).map_err(|e| Error::io(work, e))?;
    let mut outcomes: Vec<Outcome> = Vec::new();
    let mut bases: Vec<(&'static str, Series, Series)> = Vec::new();
    let t0 = std::time::Instant::now();
    for (k, v) in variants(long_steps)?.into_iter().enumerate() {
        if !only.is_empty()
            && !only
                .iter()
                .any(|o| v.case.contains(o.as_str()) || v.family.contains(o.as_str()))
        {
            continue;
        }
        let dir: PathBuf = work.join(format!("run{k:03}"));
        eprintln!("stability: {} / {} / {} ...", v.case, v.family, v.label);
        let mut o = run_variant(&v, &dir)?;
        let (front, ke) = series(&dir)?;
        if v.family == "base" {
            bases.push((v.case, front.clone(), ke.clone()));
        }
        if let Some((_, bf, bk)) = bases.iter().find(|(c, _, _)| *c == v.case) {
            if v.case != "tank" && !front.is_empty() {
                o.front = Some(front_error(&front, bf));
                let peak = bk.iter().map(|x| x.1).fold(0.0, f64::max);
                o.kinetic = Some(series_error(&ke, bk, peak));
            }
        }
        eprintln!(
            "  {} in {:.1} CPU s{}",
            if o.stable { "finished" } else { "stopped" },
            o.cpu_s,
            o.stopped
                .map_or(String::new(), |(t, s)| format!(" at t = {t} s, step {s}"))
        );
        let _ = std::fs::remove_dir_all(&dir);
        outcomes.push(o);
    }
    let map = output.with_extension("svg");
    if let Some(svg) = stability_map(&outcomes) {
        crate::io::write_whole(&map, svg)?;
    }
    let md = report(&outcomes, &map, t0.elapsed().as_secs_f64(), long_steps);
    if let Some(dir) = output.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
    }
    crate::io::write_whole(output, &md)?;
    Ok(md)
}

/// The tank's coefficient-of-sound × CFL map: the pressure noise of the runs that finished,
/// an empty cell (the colour scale's bottom, marked in the report) for those that stopped.
fn stability_map(outcomes: &[Outcome]) -> Option<String> {
    let map: Vec<&Outcome> = outcomes
        .iter()
        .filter(|o| o.variant.family == "map")
        .collect();
    if map.is_empty() {
        return None;
    }
    let coefs: Vec<f64> = dedup(map.iter().map(|o| o.variant.setup.coef_sound));
    let cfls: Vec<f64> = dedup(map.iter().map(|o| o.variant.setup.cfl));
    let mut values = vec![f64::NAN; coefs.len() * cfls.len()];
    for o in &map {
        let (i, j) = (
            cfls.iter().position(|&c| c == o.variant.setup.cfl)?,
            coefs
                .iter()
                .position(|&c| c == o.variant.setup.coef_sound)?,
        );
        values[j * cfls.len() + i] = match (o.stable, o.noise) {
            (true, Some(n)) => (100.0 * n).max(1e-3).log10(),
            _ => f64::NAN,
        };
    }
    let spec = PlotSpec {
        title: "Tank at rest: log10 of the pressure noise (% of ρ0 g H); blank = stopped".into(),
        x_label: "CFL number: 0.05, 0.1, 0.2, 0.4, 0.8, 1.2, 2 (one column each)".into(),
        y_label: "coefficient of sound: 1, 3, 5, 10, 20, 40, 100 (one row each)".into(),
        log_x: false,
        log_y: false,
    };
    let grid = Grid {
        x_edges: (0..=cfls.len()).map(|i| i as f64).collect(),
        y_edges: (0..=coefs.len()).map(|j| j as f64).collect(),
        values,
    };
    heatmap_svg(&spec, &grid, &[]).ok()
}

fn dedup(v: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for x in v {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

fn pct(x: Option<f64>) -> String {
    x.map_or("—".into(), |v| format!("{:.2} %", 100.0 * v))
}

/// The cause part of a health-check message.
fn cause(m: &str) -> String {
    let c = m.split("likely cause: ").nth(1).unwrap_or(m);
    c.split("; the last good state")
        .next()
        .and_then(|c| c.split("; the state that failed").next())
        .unwrap_or(c)
        .to_string()
}

/// The Markdown report.
fn report(outcomes: &[Outcome], map: &Path, seconds: f64, long_steps: u64) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Stability at the extremes\n\nProduced by `sphysics stability --long {long_steps}` \
         ({seconds:.0} s on {} threads; `compat/stability.sh`). Every run uses the default \
         health check (docs/solver/health.md): *stopped* means it failed, with the time, step \
         and cause it gave. Case 1 runs to 0.4 s (its front is still on the floor), the tank at \
         rest (313 particles, artificial viscosity α = 0.1) to 1 s and its long run at a fixed \
         dt = 2e-4 s, case 5 (3D, dx = 0.06) to 0.2 s. Particles the run lost (parked \
         beyond the domain) count in no front, pressure noise or pairing. Errors are against each \
         case's base run: the front (99.5th percentile of the fluid's x) and the fluid's kinetic \
         energy (over its peak), the largest over the PART frames; the pressure noise is the \
         standard deviation of p − ρ0 g (z_top − z) over the fluid of the last frame, over \
         ρ0 g H; the energy drift is the change of the fluid's total energy (ENERGY: kinetic + \
         potential + thermal) from the first row to the last, over m g H; the pairing is the \
         smallest distance between two fluid particles in the last frame over dx.\n",
        rayon::current_num_threads()
    );
    let mut family = ("", "");
    for o in outcomes.iter().filter(|o| o.variant.family != "map") {
        let v = &o.variant;
        if (v.case, v.family) != family {
            family = (v.case, v.family);
            let _ = writeln!(
                s,
                "\n## {} — {}\n\n| setting | outcome | stopped at | CPU s | front | kinetic energy | pressure noise | kinetic energy / (m g H) | energy drift / (m g H) | pairing |\n|---|---|---|---|---|---|---|---|---|---|",
                v.case, v.family
            );
        }
        let outcome = if o.stable {
            "finished".to_string()
        } else {
            format!("stopped: {}", cause(&o.message))
        };
        let at = o
            .stopped
            .map_or("—".into(), |(t, st)| format!("t = {t:.4} s, step {st}"));
        let _ = writeln!(
            s,
            "| {} | {outcome} | {at} | {:.1} | {} | {} | {} | {} | {} | {} |",
            v.label,
            o.cpu_s,
            pct(o.front),
            pct(o.kinetic),
            pct(o.noise),
            o.spurious.map_or("—".into(), |x| format!("{x:.2e}")),
            o.drift.map_or("—".into(), |x| format!("{x:+.2e}")),
            o.pairing.map_or("—".into(), |x| format!("{x:.2}"))
        );
    }
    let map_runs: Vec<&Outcome> = outcomes
        .iter()
        .filter(|o| o.variant.family == "map")
        .collect();
    if !map_runs.is_empty() {
        let _ = writeln!(
            s,
            "\n## Tank at rest — coefficient of sound × CFL number\n\nThe pressure noise of \
             every run (stopped: the health check's cause); the map: [{}]({}).\n",
            map.file_name()
                .map_or(String::new(), |n| n.to_string_lossy().into_owned()),
            map.file_name()
                .map_or(String::new(), |n| n.to_string_lossy().into_owned())
        );
        let coefs = dedup(map_runs.iter().map(|o| o.variant.setup.coef_sound));
        let cfls = dedup(map_runs.iter().map(|o| o.variant.setup.cfl));
        let _ = write!(s, "| coef \\ CFL |");
        for c in &cfls {
            let _ = write!(s, " {c} |");
        }
        let _ = write!(s, "\n|---|");
        for _ in &cfls {
            let _ = write!(s, "---|");
        }
        let _ = writeln!(s);
        for &c in &coefs {
            let _ = write!(s, "| {c} |");
            for &f in &cfls {
                let cell = map_runs
                    .iter()
                    .find(|o| o.variant.setup.coef_sound == c && o.variant.setup.cfl == f)
                    .map_or("—".to_string(), |o| {
                        if o.stable {
                            pct(o.noise)
                        } else {
                            format!("stopped t = {:.3}", o.stopped.map_or(f64::NAN, |x| x.0))
                        }
                    });
                let _ = write!(s, " {cell} |");
            }
            let _ = writeln!(s);
        }
    }
    let _ = writeln!(s, "\n## Safe ranges\n\n{}", safe_ranges(outcomes));
    s
}

/// The ranges a user can rely on, read off the runs: the smallest coefficient of sound, the
/// largest CFL number and fixed time step with which case 1 finished with a front within 5 %
/// of its base run, and the same on the tank's map.
fn safe_ranges(outcomes: &[Outcome]) -> String {
    let family = |case: &str, fam: &str| -> Vec<&Outcome> {
        outcomes
            .iter()
            .filter(|o| o.variant.case == case && o.variant.family == fam)
            .collect()
    };
    // (values that finished within 5 % of the base front, values that did not)
    let split = |runs: &[&Outcome]| -> (Vec<f64>, Vec<f64>) {
        let ok = |o: &Outcome| o.stable && o.front.is_none_or(|f| f < 0.05);
        let good = runs
            .iter()
            .filter(|o| ok(o))
            .map(|o| o.variant.value)
            .collect();
        let bad = runs
            .iter()
            .filter(|o| !ok(o))
            .map(|o| o.variant.value)
            .collect();
        (good, bad)
    };
    let mut lines = Vec::new();
    let (good, bad) = split(&family("case 1", "coefficient of sound"));
    lines.push(format!(
        "* Coefficient of sound (case 1, base 10): finished within 5 % of the base front for {}; \
         not for {}.",
        join(&good),
        join(&bad)
    ));
    let (good, bad) = split(&family("case 1", "CFL number"));
    lines.push(format!(
        "* CFL number (case 1, base 0.2): within 5 % for {}; not for {}.",
        join(&good),
        join(&bad)
    ));
    let (good, bad) = split(&family("case 1", "fixed time step"));
    lines.push(format!(
        "* Fixed time step (case 1, whose variable dt is about 1.65e-4 s at CFL 0.2): within 5 % \
         for {}; not for {}.",
        join(&good),
        join(&bad)
    ));
    let map = family("tank", "map");
    if !map.is_empty() {
        let stopped: Vec<String> = map
            .iter()
            .filter(|o| !o.stable)
            .map(|o| {
                format!(
                    "(coef {}, CFL {})",
                    o.variant.setup.coef_sound, o.variant.setup.cfl
                )
            })
            .collect();
        // Finished is not enough: at a CFL number of 0.8 the tank rings with a pressure noise
        // many times ρ0 g H while its density stays inside the health check's band.
        let quiet: Vec<String> = dedup(map.iter().map(|o| o.variant.setup.coef_sound))
            .into_iter()
            .filter_map(|c| {
                let cfls: Vec<f64> = map
                    .iter()
                    .filter(|o| o.variant.setup.coef_sound == c)
                    .filter(|o| o.stable && o.noise.is_some_and(|n| n < 0.25))
                    .map(|o| o.variant.setup.cfl)
                    .collect();
                (!cfls.is_empty()).then(|| format!("coef {c}: CFL {}", join(&cfls)))
            })
            .collect();
        lines.push(format!(
            "* Tank at rest, finished with a pressure noise below 25 % of ρ0 g H: {}.",
            if quiet.is_empty() {
                "none".into()
            } else {
                quiet.join("; ")
            }
        ));
        lines.push(format!(
            "* Tank at rest: {} of {} coefficient × CFL pairs finished; stopped: {}.",
            map.iter().filter(|o| o.stable).count(),
            map.len(),
            if stopped.is_empty() {
                "none".into()
            } else {
                stopped.join(", ")
            }
        ));
    }
    lines.join("\n")
}

fn join(v: &[f64]) -> String {
    if v.is_empty() {
        return "none".into();
    }
    v.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stop_is_read_from_the_health_message() {
        let m = "DIR: run stopped: at t = 0.1523 s, step 912: particle 4 (fluid) has ...";
        assert_eq!(stopped_at(m), Some((0.1523, 912)));
        assert_eq!(stopped_at("no stop"), None);
        assert_eq!(
            cause("...; likely cause: the CFL number is too large (2 > 0.5); the last good state is PART_0003"),
            "the CFL number is too large (2 > 0.5)"
        );
        assert_eq!(
            cause("...; likely cause: a; the state that failed the check is in UNSTABLE_PART"),
            "a"
        );
    }

    #[test]
    fn the_closest_pair_is_found_on_a_lattice_with_one_clump() {
        let mut p = Particles::default();
        for i in 0..30 {
            for k in 0..20 {
                p.x.push(0.01 * f64::from(i));
                p.z.push(0.01 * f64::from(k));
            }
        }
        let n = p.x.len();
        let all: Vec<usize> = (0..n).collect();
        let d = closest_pair(&p, &all).unwrap();
        assert!((d - 0.01).abs() < 1e-12, "{d}");
        // Move one particle to within 1 mm of a neighbour, far from the first two points.
        p.x[n - 1] = p.x[n - 2] + 0.001;
        p.z[n - 1] = p.z[n - 2];
        let d = closest_pair(&p, &all).unwrap();
        assert!((d - 0.001).abs() < 1e-12, "{d}");
        p.x[5] = f64::NAN;
        assert!(closest_pair(&p, &all).is_some());
        assert_eq!(closest_pair(&p, &all[..1]), None);
    }

    #[test]
    fn the_variants_parse_and_cover_the_families() {
        let v = variants(1000).unwrap();
        for fam in [
            "base",
            "coefficient of sound",
            "CFL number",
            "fixed time step",
            "spacing",
            "viscosity",
            "kernel",
            "integrator",
            "map",
            "long run",
        ] {
            assert!(v.iter().any(|x| x.family == fam), "{fam}");
        }
        assert_eq!(v.iter().filter(|x| x.family == "map").count(), 49);
    }
}
