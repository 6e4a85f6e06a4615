//! The speed/accuracy trade, measured (`sphysics tradeoff`): one case run in families that
//! each vary one thing — resolution, kernel, integrator, density-filter cadence, kernel
//! correction — with each run's CPU seconds and its error against a reference run (the finest
//! resolution with the base options), written as `compat/TRADEOFF.md` with a Pareto plot.
//!
//! Errors (all against the reference, at the PART times both runs have):
//! - front: max |x_f − x_f,ref| / x_f,ref, x_f the 99.5th percentile of fluid x;
//! - kinetic energy: max |Ek − Ek,ref| / max Ek,ref;
//! - bed pressure: max |p − p_ref| / (ρ0 g h_SWL) at a probe near the bed (Shepard-normalised
//!   interpolation of the fluid);
//! - density: max |ρ − ρ_ref| / ρ0 at the same probe.
//!
//! The solver keeps its state in f64 only (positions are written in the legacy REAL(4) text),
//! so there is no f32/f64 family.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::case::parse::ParseOptions;
use crate::case::{Case, Geometry, Initial};
use crate::io::indat::Indat;
use crate::io::kinds::Kinds;
use crate::io::options::{Algorithm, DensityFilter, Kernel, KernelCorrection};
use crate::io::part::Particles;
use crate::io::Dim;
use crate::post::diff::kinetic;
use crate::post::frames::{self, FrameKind};
use crate::post::plot::{write_svg, PlotSpec, Series, Style};
use crate::post::probe::{interpolate, Gauge};
use crate::solver::run::{run, Fixes, RunOptions};
use crate::{Error, Result};

/// One run of a family.
#[derive(Debug, Clone)]
pub struct Variant {
    /// Family (`resolution`, `kernel`, ...).
    pub family: &'static str,
    /// What this run changes (`dx = 0.015`, `cubic`, ...).
    pub label: String,
    /// The case as run.
    pub case: Case,
    /// Quirk fixes (Beeman needs one).
    pub fixes: Fixes,
}

/// A time series sampled at PART times: (time, value).
pub type TimeSeries = Vec<(f64, f64)>;

/// What one run gave.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Family.
    pub family: &'static str,
    /// Label.
    pub label: String,
    /// Particles.
    pub np: usize,
    /// Steps.
    pub steps: u64,
    /// CPU seconds of the solver (all threads).
    pub cpu_s: f64,
    /// Particles lost.
    pub lost: usize,
    /// Front position per frame.
    pub front: TimeSeries,
    /// Fluid kinetic energy per frame.
    pub kinetic: TimeSeries,
    /// Probe pressure per frame.
    pub pressure: TimeSeries,
    /// Probe density per frame.
    pub density: TimeSeries,
    /// Errors against the reference (front, kinetic, pressure, density), once computed.
    pub errors: Option<[f64; 4]>,
}

/// The largest difference between `ours` and `reference` at the times of `ours` that the
/// reference spans, `reference` interpolated linearly in time, divided by `norm`. 0 when
/// no time of `ours` falls in the reference's span.
pub fn series_error(ours: &[(f64, f64)], reference: &[(f64, f64)], norm: f64) -> f64 {
    let worst = ours
        .iter()
        .filter_map(|&(t, v)| at_time(reference, t).map(|r| (v - r).abs()))
        .fold(0.0, f64::max);
    worst / norm.abs().max(f64::MIN_POSITIVE)
}

/// Relative front error: max |x_f − x_f,ref| / x_f,ref at the times of `ours` that the
/// reference spans (the reference interpolated linearly in time: runs at other resolutions
/// write their PARTs at slightly different times).
pub fn front_error(ours: &[(f64, f64)], reference: &[(f64, f64)]) -> f64 {
    let mut worst: f64 = 0.0;
    for &(t, v) in ours {
        if let Some(r) = at_time(reference, t) {
            if r != 0.0 {
                worst = worst.max(((v - r) / r).abs());
            }
        }
    }
    worst
}

/// `s` at time `t`, linearly interpolated; None outside its span.
fn at_time(s: &[(f64, f64)], t: f64) -> Option<f64> {
    let k = s.partition_point(|&(tr, _)| tr < t);
    if k < s.len() && (s[k].0 - t).abs() < 1e-12 {
        return Some(s[k].1);
    }
    if k == 0 || k == s.len() {
        return None;
    }
    let (t0, v0) = s[k - 1];
    let (t1, v1) = s[k];
    Some(v0 + (v1 - v0) * (t - t0) / (t1 - t0))
}

fn peak(s: &[(f64, f64)]) -> f64 {
    s.iter().map(|v| v.1.abs()).fold(0.0, f64::max)
}

/// Runs one variant in `dir` to `tmax` with a PART every `out`, and reads its series.
///
/// The front is taken over the fluid particles that start at x < `front_from` when given
/// (case 5's wet bed would otherwise pin the 99.5th percentile at the far end).
pub fn run_variant(
    v: &Variant,
    dir: &Path,
    tmax: f64,
    out: f64,
    probe: [f64; 3],
    front_from: Option<f64>,
) -> Result<Outcome> {
    let mut case = v.case.clone();
    case.tmax = tmax;
    case.out = out;
    let g = crate::gen::generate(&case)?;
    let _ = std::fs::remove_dir_all(dir);
    g.write(dir)?;
    let c0 = super::cpu::cpu_seconds();
    let s = run(&RunOptions {
        dir: dir.to_path_buf(),
        fixes: v.fixes,
        ..Default::default()
    })?;
    let cpu_s = super::cpu::cpu_seconds() - c0;
    let d = Indat::read(&dir.join("INDAT"))?;
    let kinds = Kinds::read_with(dir, &d)?;
    let dim = d.dim();
    let gauge = [Gauge {
        name: "bed".into(),
        pos: probe,
    }];
    let mut o = Outcome {
        family: v.family,
        label: v.label.clone(),
        np: s.np,
        steps: s.steps,
        cpu_s,
        lost: s.lost,
        front: Vec::new(),
        kinetic: Vec::new(),
        pressure: Vec::new(),
        density: Vec::new(),
        errors: None,
    };
    let fl = kinds.range(crate::io::kinds::Kind::Fluid);
    let tracked: Vec<usize> = fl
        .clone()
        .filter(|&i| front_from.is_none_or(|x0| g.particles.x[i] < x0))
        .collect();
    for f in frames::list(dir)? {
        let (FrameKind::Part, Some(t)) = (f.kind, f.time) else {
            continue;
        };
        let p = Particles::read(&f.path, Some(dim))?;
        let mut xs: Vec<f64> = tracked.iter().map(|&i| p.x[i]).collect();
        xs.sort_by(f64::total_cmp);
        let xf = xs
            .get(((xs.len().max(1) - 1) as f64 * 0.995) as usize)
            .copied()
            .unwrap_or(0.0);
        o.front.push((t, xf));
        o.kinetic.push((t, kinetic(&p, fl.clone())));
        if let Some(Some(smp)) = interpolate(&p, &kinds, d.i_kernel, f64::from(d.h), &gauge).first()
        {
            o.pressure.push((t, smp.p));
            o.density.push((t, smp.rho));
        }
    }
    Ok(o)
}

/// Fills in each outcome's errors against `reference`.
pub fn score(outcomes: &mut [Outcome], reference: &Outcome, rho0: f64, p_scale: f64) {
    let ke = peak(&reference.kinetic);
    for o in outcomes.iter_mut() {
        o.errors = Some([
            front_error(&o.front, &reference.front),
            series_error(&o.kinetic, &reference.kinetic, ke),
            series_error(&o.pressure, &reference.pressure, p_scale),
            series_error(&o.density, &reference.density, rho0),
        ]);
    }
}

/// The box case `base` (one fill region whose lower corner sits one spacing off the walls) at
/// the particle spacing `dx`: the spacings scaled, the fluid kept one spacing off the walls, a
/// layer thinner than a spacing kept one layer. At the case's own spacing the case comes back
/// as shipped (so a run at it is shared with the other families' base instead of differing in
/// the last bit of a region limit).
pub fn at_spacing(base: &Case, dx: f64) -> Case {
    let base_dx = match &base.geometry {
        Geometry::Box(b) => b.d[0],
        _ => 0.0,
    };
    let mut c = base.clone();
    let rescale = (dx - base_dx).abs() > 1e-12 * base_dx.abs();
    if let (true, Geometry::Box(b)) = (rescale, &mut c.geometry) {
        let ratio = dx / base_dx;
        for (k, d) in b.d.iter_mut().enumerate() {
            if *d > 0.0 && (k != 1 || c.dim == Dim::Three) {
                *d *= ratio;
            }
        }
        let l = b.l;
        if let Initial::Fill { regions, .. } = &mut b.initial {
            for r in regions.iter_mut() {
                for (k, &lk) in l.iter().enumerate() {
                    let thin = r.max[k] - r.min[k] < base_dx - 1e-9;
                    let width = r.max[k] - r.min[k];
                    // Keep the fluid one spacing off the walls at every resolution...
                    if (r.min[k] - base_dx).abs() < 1e-9 {
                        r.min[k] = dx;
                    }
                    if (r.max[k] - (lk - base_dx)).abs() < 1e-9 {
                        r.max[k] = lk - dx;
                    }
                    // ...and a layer thinner than a spacing (case 5's wet bed) one layer.
                    if thin {
                        r.max[k] = r.min[k] + width;
                    }
                }
            }
        }
    }
    c
}

/// Case 1-like families around `base` (a 2D or 3D box case with one fill region whose lower
/// corner sits one spacing off the walls): resolution `dxs` (the first is the base), the
/// four kernels, the four integrators, filter off/30/10, kernel corrections.
pub fn families(base: &Case, dxs: &[f64]) -> Vec<Variant> {
    let mut out = Vec::new();
    let mut push = |family: &'static str, label: String, case: Case, fixes: Fixes| {
        out.push(Variant {
            family,
            label,
            case,
            fixes,
        })
    };
    for &dx in dxs {
        let c = at_spacing(base, dx);
        push("resolution", format!("dx = {dx}"), c, Fixes::default());
    }
    for &(_, k, name) in Kernel::ALL {
        let mut c = base.clone();
        c.kernel = k;
        push("kernel", name.into(), c, Fixes::default());
    }
    for &(a, code, name) in Algorithm::ALL {
        let mut c = base.clone();
        c.algorithm = code;
        if a == Algorithm::Verlet && c.ndt_verlet_perform <= 0 {
            c.ndt_verlet_perform = 40;
        }
        // SPHysics' Beeman runs only with its fix.
        let beeman = a == Algorithm::Beeman;
        let fixes = Fixes {
            beeman,
            ..Default::default()
        };
        let label = if beeman {
            format!("{name} (--fix beeman)")
        } else {
            name.to_string()
        };
        push("integrator", label, c, fixes);
    }
    let mls = DensityFilter::Mls;
    for (f, n) in [(DensityFilter::None, 0), (mls, 30), (mls, 10)] {
        let mut c = base.clone();
        c.density_filter = f.code();
        c.ndt_filter_perform = n;
        let label = if n == 0 {
            "no filter".to_string()
        } else {
            format!("{} every {n}", f.name())
        };
        push("filter", label, c, Fixes::default());
    }
    for &(_, k, name) in KernelCorrection::ALL {
        let mut c = base.clone();
        c.kernel_correction = k;
        push("correction", name.into(), c, Fixes::default());
    }
    out
}

/// Reads a Case file.
pub fn read_case(path: &Path, dim: Dim) -> Result<Case> {
    Case::read(
        path,
        &ParseOptions {
            dim,
            ..Default::default()
        },
    )
}

/// The Markdown report and the Pareto plot (`plot` is written beside it).
pub fn report(
    title: &str,
    command: &str,
    outcomes: &[Outcome],
    reference: &Outcome,
    plot: &Path,
) -> Result<String> {
    let mut s = String::new();
    let _ = writeln!(s, "## {title}\n");
    let _ = writeln!(
        s,
        "Produced by `{command}`. Reference: {} ({} particles, {:.1} CPU s). Errors are the \
         largest over the PART times (see the module documentation of `src/tradeoff.rs`).\n",
        reference.label, reference.np, reference.cpu_s
    );
    let _ = writeln!(
        s,
        "| family | run | particles | steps | CPU s | front err | Ek err | bed p err | ρ err | lost |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for o in outcomes {
        let e = o.errors.unwrap_or([f64::NAN; 4]);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {:.1} | {:.2}% | {:.2}% | {:.2}% | {:.3}% | {} |",
            o.family,
            o.label,
            o.np,
            o.steps,
            o.cpu_s,
            100.0 * e[0],
            100.0 * e[1],
            100.0 * e[2],
            100.0 * e[3],
            o.lost
        );
    }
    // Pareto plot: front error against CPU seconds, one series per family.
    let mut series = Vec::new();
    // The reference run (error 0 by definition; other families list it again when it is their
    // base) is neither plotted nor recommended.
    let is_ref = |o: &Outcome| {
        o.np == reference.np && o.steps == reference.steps && o.cpu_s == reference.cpu_s
    };
    let mut fams: Vec<&str> = outcomes.iter().map(|o| o.family).collect();
    fams.dedup();
    for f in &fams {
        let pts: Vec<(f64, f64)> = outcomes
            .iter()
            .filter(|o| o.family == *f && !is_ref(o))
            .filter_map(|o| o.errors.map(|e| (o.cpu_s, e[0].max(1e-5))))
            .collect();
        series.push(Series::new(*f, pts, Style::Markers));
    }
    let front_pts: Vec<(f64, f64)> = pareto(
        outcomes
            .iter()
            .filter(|o| !is_ref(o))
            .filter_map(|o| o.errors.map(|e| (o.cpu_s, e[0].max(1e-5))))
            .collect(),
    );
    series.push(Series::new("Pareto front", front_pts, Style::Dashed));
    write_svg(
        plot,
        &PlotSpec {
            title: format!("{title}: front error against cost"),
            x_label: "CPU seconds".into(),
            y_label: "front error (relative, floor 1e-5)".into(),
            log_x: true,
            log_y: true,
        },
        &series,
    )?;
    let _ = writeln!(
        s,
        "\n![Pareto plot]({})\n",
        plot.file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned())
    );
    let _ = writeln!(s, "What to use:\n");
    for target in [0.005, 0.01, 0.02, 0.05] {
        let best = outcomes
            .iter()
            .filter(|o| {
                !is_ref(o) && o.errors.is_some_and(|e| e[0] <= target) && o.lost <= reference.lost
            })
            .min_by(|a, b| a.cpu_s.total_cmp(&b.cpu_s));
        match best {
            Some(b) => {
                let e = b.errors.unwrap_or_default();
                let _ = writeln!(
                    s,
                    "- for a front error ≤ {:.1}%: **{} ({})**, {:.1} CPU s ({:.1}× cheaper than the reference), kinetic-energy error {:.1}%, bed-pressure error {:.1}%.",
                    100.0 * target,
                    b.label,
                    b.family,
                    b.cpu_s,
                    reference.cpu_s / b.cpu_s.max(1e-9),
                    100.0 * e[1],
                    100.0 * e[2]
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "- for a front error ≤ {:.1}%: none of these runs; only the reference resolution.",
                    100.0 * target
                );
            }
        }
    }
    Ok(s)
}

/// The lower-left (Pareto) front of (cost, error) points, sorted by cost.
pub fn pareto(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for p in pts {
        if out.last().is_none_or(|l| p.1 < l.1) {
            out.push(p);
        }
    }
    out
}

/// Scratch folder for a variant.
pub fn scratch(root: &Path, family: &str, label: &str) -> PathBuf {
    let clean: String = format!("{family}_{label}")
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    root.join(clean)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_error_interpolates_the_reference() {
        // Reference v = 2t sampled at 0, 1, 2; ours at 0.5 and 1.5 with offsets 0.1 and −0.3.
        let r = [(0.0, 0.0), (1.0, 2.0), (2.0, 4.0)];
        let o = [(0.5, 1.1), (1.5, 2.7), (3.0, 100.0)];
        // |1.1 − 1| = 0.1, |2.7 − 3| = 0.3; t = 3 is outside the reference's span.
        assert!((series_error(&o, &r, 2.0) - 0.15).abs() < 1e-12);
        assert_eq!(series_error(&[(5.0, 1.0)], &r, 1.0), 0.0);
        // Exact times use the sample itself.
        assert!((series_error(&[(1.0, 2.5)], &r, 1.0) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn front_error_is_relative_to_the_interpolated_reference() {
        let r = [(0.1, 1.0), (0.2, 2.0)];
        let o = [(0.1, 1.01), (0.2, 1.9), (0.3, 9.0)];
        assert!((front_error(&o, &r) - 0.05).abs() < 1e-12);
        // Times between the reference's: at 0.15 the reference is 1.5; 1.56 is 4% ahead.
        let o = [(0.1004, 1.0004), (0.15, 1.56)];
        assert!(
            (front_error(&o, &r) - 0.04).abs() < 1e-9,
            "{}",
            front_error(&o, &r)
        );
    }

    #[test]
    fn the_resolution_family_at_the_case_spacing_is_the_case_itself() {
        // So the reference run of case 5 is shared with the other families' base, and the
        // coarser runs keep the wet bed one layer thick and the fluid one spacing off the walls.
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case5_3D.txt");
        let base = read_case(&path, Dim::Three).unwrap();
        let v = families(&base, &[0.045, 0.0225]);
        assert_eq!(v[1].case, base);
        let Geometry::Box(b) = &v[0].case.geometry else {
            panic!("box")
        };
        assert_eq!(b.d, [0.045; 3]);
        let Initial::Fill { regions, .. } = &b.initial else {
            panic!("fill")
        };
        // The reservoir starts one spacing off the walls; the thin bed layers stay 7.5 mm.
        assert!((regions[0].min[0] - 0.045).abs() < 1e-12);
        assert!((regions[0].max[1] - (0.67 - 0.045)).abs() < 1e-12);
        assert!((regions[1].max[2] - regions[1].min[2] - 0.0075).abs() < 1e-12);
        let generated = crate::gen::generate(&v[0].case).unwrap();
        assert!(generated.particles.len() > 5000);
    }

    #[test]
    fn pareto_keeps_the_lower_left_front() {
        let p = pareto(vec![
            (1.0, 0.5),
            (2.0, 0.6),
            (3.0, 0.1),
            (0.5, 0.9),
            (4.0, 0.1),
        ]);
        assert_eq!(p, vec![(0.5, 0.9), (1.0, 0.5), (3.0, 0.1)]);
    }
}

/// The 2D test case 1 as shipped in `legacy_inputs/`: the study's default case.
pub const CASE1_2D: &str = include_str!("../../legacy_inputs/Case1.txt");

/// A speed/accuracy study.
#[derive(Debug, Clone)]
pub struct Study {
    /// The Case file (None: the embedded 2D test case 1).
    pub case: Option<PathBuf>,
    /// Its question flow.
    pub dim: Dim,
    /// End time of every run (s).
    pub tmax: f64,
    /// PART interval (s).
    pub out: f64,
    /// Resolutions; the last is the reference.
    pub dx: Vec<f64>,
    /// The bed probe (x, y, z).
    pub probe: [f64; 3],
    /// Track the front on the fluid that starts at x < this.
    pub front_from: Option<f64>,
    /// Only these families (all when empty).
    pub only: Vec<String>,
    /// The Markdown report; the plot goes beside it (`.svg`).
    pub output: PathBuf,
}

/// Runs the study: every family's runs (a run repeating the base case once), the errors
/// against the finest resolution, the report written to `output` with its plot; returns the
/// report.
pub fn study(o: &Study) -> Result<String> {
    let work = std::env::temp_dir().join(format!("sphysics_tradeoff_{}", std::process::id()));
    std::fs::create_dir_all(&work).map_err(|e| Error::io(&work, e))?;
    let case_path = match &o.case {
        Some(p) => p.clone(),
        None => {
            let p = work.join("Case1.txt");
            std::fs::write(&p, CASE1_2D).map_err(|e| Error::io(&p, e))?;
            p
        }
    };
    let Some(&finest) = o.dx.last() else {
        return Err(Error::Unsupported {
            location: crate::Location::new("tradeoff", 0),
            message: "--dx takes at least one spacing".into(),
        });
    };
    let base = read_case(&case_path, o.dim)?;
    let mut variants = families(&base, &o.dx);
    variants.retain(|v| o.only.is_empty() || o.only.iter().any(|f| f == v.family));
    let reference_label = format!("dx = {finest}");
    // Runs that repeat the base case (every family has one) are run once.
    let mut done: Vec<(String, Outcome)> = Vec::new();
    let mut outcomes = Vec::new();
    let mut reference = None;
    for v in &variants {
        let key = format!("{:?}{:?}", v.case, v.fixes);
        let out = match done.iter().find(|(k, _)| *k == key) {
            Some((_, found)) => {
                let mut c = found.clone();
                c.family = v.family;
                c.label = format!("{} (= base)", v.label);
                c
            }
            None => {
                eprintln!("tradeoff: {} / {} ...", v.family, v.label);
                let dir = scratch(&work, v.family, &v.label);
                let r = run_variant(v, &dir, o.tmax, o.out, o.probe, o.front_from)?;
                let _ = std::fs::remove_dir_all(&dir);
                eprintln!(
                    "  {:.1} CPU s, {} steps, {} particles",
                    r.cpu_s, r.steps, r.np
                );
                done.push((key, r.clone()));
                r
            }
        };
        if v.family == "resolution" && v.label == reference_label {
            reference = Some(out.clone());
        }
        outcomes.push(out);
    }
    let Some(reference) = reference else {
        return Err(Error::Unsupported {
            location: crate::Location::new("tradeoff", 0),
            message: "the resolution family (the reference) was not run".into(),
        });
    };
    let p_scale = 1000.0 * f64::from(crate::constants::G) * base.h_swl;
    score(&mut outcomes, &reference, 1000.0, p_scale);
    let plot = o.output.with_extension("svg");
    if let Some(dir) = o.output.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
    }
    let list = |v: &[f64]| {
        v.iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    let command = format!(
        "sphysics tradeoff{} --dim {} --tmax {} --out {} --dx {} --probe {}{} -o {}",
        o.case
            .as_ref()
            .map_or(String::new(), |c| format!(" --case {}", c.display())),
        o.dim.n(),
        o.tmax,
        o.out,
        list(&o.dx),
        list(&o.probe),
        o.front_from
            .map_or(String::new(), |x| format!(" --front-from {x}")),
        o.output.display()
    );
    let title = format!(
        "{} ({}D), to t = {} s on {} threads",
        case_path
            .file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned()),
        o.dim.n(),
        o.tmax,
        rayon::current_num_threads()
    );
    let md = report(&title, &command, &outcomes, &reference, &plot)?;
    std::fs::write(&o.output, &md).map_err(|e| Error::io(&o.output, e))?;
    let _ = std::fs::remove_dir_all(&work);
    Ok(md)
}
