//! `sphysics diff A B`: two output folders side by side (ours against the Fortran's, or two of
//! ours), frame by frame and field by field, with the derived quantities that survive chaotic
//! divergence and an in/out-of-tolerance verdict.
//!
//! Differences are `A − B`; relative differences divide by the largest magnitude of the same
//! field among the same particles in B (so a field that is near zero everywhere, such as the
//! velocity of a tank at rest, is not blown up by division by tiny values).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::Location;
use crate::io::dt::Dt;
use crate::io::energy::Energy;
use crate::io::indat::Indat;
use crate::io::kinds::{Kind, Kinds};
use crate::io::part::Particles;
use crate::io::Dim;
use crate::post::frames::{self, FrameFile};
use crate::{Error, Result};

/// Gravity used for the potential energy of the derived quantities (SPHysics' 9.81).
const GRAVITY: f64 = 9.81;

/// Field names in PART column order.
pub fn field_names(dim: Dim) -> &'static [&'static str] {
    match dim {
        Dim::Two => &["x", "z", "u", "w", "rho", "p", "m"],
        Dim::Three => &["x", "y", "z", "u", "v", "w", "rho", "p", "m"],
    }
}

/// The tolerances a diff is judged by. Every limit is optional: a missing one is reported but
/// not judged. Read from TOML (`compat/tolerances.toml`), one table per profile.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerances {
    /// What the profile is for (free text).
    #[serde(default)]
    pub description: String,
    /// Largest absolute difference per PART field (`x`, `z`, `u`, `rho`, ...), over all kinds.
    #[serde(default)]
    pub fields: BTreeMap<String, f64>,
    /// Largest difference of a frame's DT time (s).
    #[serde(default)]
    pub time: Option<f64>,
    /// Largest relative difference of DT's dt columns.
    #[serde(default)]
    pub dt_rel: Option<f64>,
    /// Largest difference of ENERGY columns, relative to the column's peak magnitude in B.
    #[serde(default)]
    pub energy_rel: Option<f64>,
    /// Fluid front (99.5th percentile of fluid x): largest difference relative to B's front.
    #[serde(default)]
    pub front_rel: Option<f64>,
    /// Fluid kinetic energy: largest difference relative to B's peak over the frames.
    #[serde(default)]
    pub kinetic_rel: Option<f64>,
    /// Fluid potential-energy change from the first frame: relative to B's peak change.
    #[serde(default)]
    pub potential_rel: Option<f64>,
    /// Fluid centre of mass: largest difference of any coordinate (m).
    #[serde(default)]
    pub centre: Option<f64>,
    /// Free-surface height profile (equivalent water depth per x bin of width 2·dx, see
    /// [`surface_profile`]): largest difference over the bins (m).
    #[serde(default)]
    pub surface: Option<f64>,
    /// Whether frames missing on one side make the diff fail (default: yes).
    #[serde(default)]
    pub allow_missing: bool,
}

/// A tolerance file: named profiles.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ToleranceFile {
    /// Profiles by name (`step`, `short`, ...).
    #[serde(flatten)]
    pub profiles: BTreeMap<String, Tolerances>,
}

impl ToleranceFile {
    /// Parses TOML text; errors name the file (and the line when TOML reports a span).
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let profiles: BTreeMap<String, Tolerances> = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
                .unwrap_or(0);
            Error::Inconsistent {
                location: Location::new(file, line),
                message: format!("tolerance file: {}", e.message()),
            }
        })?;
        Ok(Self { profiles })
    }

    /// Reads a tolerance file.
    pub fn read(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Self::parse(path, &text)
    }

    /// One profile, or a located error listing the ones there are.
    pub fn profile(&self, file: &Path, name: &str) -> Result<Tolerances> {
        self.profiles
            .get(name)
            .cloned()
            .ok_or_else(|| Error::Unsupported {
                location: Location::new(file, 0),
                message: format!(
                    "no tolerance profile [{name}]; the file has: {}",
                    self.profiles.keys().cloned().collect::<Vec<_>>().join(", ")
                ),
            })
    }
}

/// The tolerance file shipped in `compat/`, built into the binary.
pub const DEFAULT_TOLERANCES: &str = include_str!("../../compat/tolerances.toml");

impl ToleranceFile {
    /// The shipped tolerance file ([`DEFAULT_TOLERANCES`]).
    pub fn shipped() -> Result<Self> {
        Self::parse(
            Path::new("compat/tolerances.toml (built in)"),
            DEFAULT_TOLERANCES,
        )
    }
}

/// Loads profile `profile` from `file` (else `compat/tolerances.toml` in the current folder,
/// else the shipped copy) and applies `NAME=VALUE` overrides (a PART field name, or a key of
/// [`Tolerances`]).
pub fn load_tolerances(
    file: Option<&Path>,
    profile: &str,
    overrides: &[String],
) -> Result<Tolerances> {
    let local = Path::new("compat/tolerances.toml");
    let file = file.or(local.exists().then_some(local));
    let (f, name) = match file {
        Some(p) => (ToleranceFile::read(p)?, p.to_path_buf()),
        None => (
            ToleranceFile::shipped()?,
            std::path::PathBuf::from("compat/tolerances.toml (built in)"),
        ),
    };
    let mut t = f.profile(&name, profile)?;
    for o in overrides {
        let bad = |why: &str| Error::Unsupported {
            location: Location::new("--tol", 0),
            message: format!("--tol {o}: {why} (expected NAME=VALUE, e.g. x=1e-5)"),
        };
        let (k, v) = o.split_once('=').ok_or_else(|| bad("no '='"))?;
        let v: f64 = v
            .trim()
            .parse()
            .map_err(|_| bad("the value is not a number"))?;
        let k = k.trim();
        match k {
            "time" => t.time = Some(v),
            "dt_rel" => t.dt_rel = Some(v),
            "energy_rel" => t.energy_rel = Some(v),
            "front_rel" => t.front_rel = Some(v),
            "kinetic_rel" => t.kinetic_rel = Some(v),
            "potential_rel" => t.potential_rel = Some(v),
            "centre" => t.centre = Some(v),
            "surface" => t.surface = Some(v),
            "x" | "y" | "z" | "u" | "v" | "w" | "rho" | "p" | "m" => {
                t.fields.insert(k.to_string(), v);
            }
            _ => return Err(bad("unknown tolerance name")),
        }
    }
    Ok(t)
}

/// Statistics of one field over one kind of particles in one frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldStats {
    /// Field name (`x`, `rho`, ...).
    pub field: String,
    /// Particle kind.
    pub kind: String,
    /// Particles compared.
    pub n: usize,
    /// Largest |A − B|.
    pub max_abs: f64,
    /// Mean |A − B|.
    pub mean_abs: f64,
    /// Root mean square of A − B.
    pub rms_abs: f64,
    /// Largest |A − B| / scale, scale = largest |B| of this field and kind.
    pub max_rel: f64,
    /// Mean relative difference.
    pub mean_rel: f64,
    /// RMS relative difference.
    pub rms_rel: f64,
    /// 1-based SPHysics number of the particle with the largest difference.
    pub worst: usize,
    /// Its value in A.
    pub worst_a: f64,
    /// Its value in B.
    pub worst_b: f64,
}

/// A derived quantity in one frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Derived {
    /// Fluid front (99.5th percentile of fluid x), A and B.
    pub front: (f64, f64),
    /// Fluid kinetic energy, A and B (J, per unit width in 2D).
    pub kinetic: (f64, f64),
    /// Fluid potential energy m g z, A and B.
    pub potential: (f64, f64),
    /// Fluid centre of mass, A and B (3 components; y = 0 in 2D).
    pub centre: ([f64; 3], [f64; 3]),
    /// Largest difference of the free-surface height profile over the common bins (m).
    pub surface: f64,
}

/// One paired frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrameDiff {
    /// File name, the same on both sides.
    pub name: String,
    /// DT time in A, when known.
    pub time_a: Option<f64>,
    /// DT time in B, when known.
    pub time_b: Option<f64>,
    /// Per field and kind.
    pub fields: Vec<FieldStats>,
    /// Derived quantities.
    pub derived: Derived,
}

/// A time series (DT or ENERGY) compared row by row.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeriesDiff {
    /// File name.
    pub file: String,
    /// Rows in A and in B.
    pub rows: (usize, usize),
    /// Column names.
    pub columns: Vec<String>,
    /// Per column, the largest |A − B| over the common rows.
    pub max_abs: Vec<f64>,
    /// Per column, the largest |A − B| relative to the column's peak |B|.
    pub max_rel: Vec<f64>,
}

/// One judged comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// Where (frame or file).
    pub at: String,
    /// What (field, derived quantity).
    pub quantity: String,
    /// The measured difference.
    pub value: f64,
    /// The tolerance.
    pub tolerance: f64,
    /// value ≤ tolerance.
    pub pass: bool,
}

/// The whole diff.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// Folder A.
    pub a: PathBuf,
    /// Folder B.
    pub b: PathBuf,
    /// 2 or 3.
    pub dim: usize,
    /// Particles.
    pub np: usize,
    /// Paired frames, in B's output order.
    pub frames: Vec<FrameDiff>,
    /// Frames only B has.
    pub missing_in_a: Vec<String>,
    /// Frames only A has.
    pub missing_in_b: Vec<String>,
    /// DT, when both have it.
    pub dt: Option<SeriesDiff>,
    /// ENERGY, when both have it.
    pub energy: Option<SeriesDiff>,
    /// Every judged comparison.
    pub checks: Vec<Check>,
}

impl Report {
    /// True when every judged comparison passes and (unless allowed) no frame is missing.
    pub fn within(&self, tol: &Tolerances) -> bool {
        self.checks.iter().all(|c| c.pass)
            && (tol.allow_missing || (self.missing_in_a.is_empty() && self.missing_in_b.is_empty()))
    }

    /// The failing checks.
    pub fn failures(&self) -> Vec<&Check> {
        self.checks.iter().filter(|c| !c.pass).collect()
    }

    /// A human-readable table.
    pub fn to_table(&self, tol: &Tolerances) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "A: {}\nB: {}\n{}D, {} particles, {} frames paired",
            self.a.display(),
            self.b.display(),
            self.dim,
            self.np,
            self.frames.len()
        );
        for (side, list) in [("A", &self.missing_in_a), ("B", &self.missing_in_b)] {
            if !list.is_empty() {
                let _ = writeln!(s, "missing in {side}: {}", list.join(" "));
            }
        }
        let _ = writeln!(
            s,
            "\n{:<13} {:>9} {:<8} {:<5} {:>11} {:>11} {:>11} {:>10} {:>8}",
            "frame", "time", "kind", "field", "max|Δ|", "mean|Δ|", "rms Δ", "max rel", "worst #"
        );
        for f in &self.frames {
            let t = f
                .time_b
                .or(f.time_a)
                .map_or("-".into(), |t| format!("{t:.6}"));
            for st in &f.fields {
                let _ = writeln!(
                    s,
                    "{:<13} {:>9} {:<8} {:<5} {:>11.3e} {:>11.3e} {:>11.3e} {:>10.2e} {:>8}",
                    f.name,
                    t,
                    st.kind,
                    st.field,
                    st.max_abs,
                    st.mean_abs,
                    st.rms_abs,
                    st.max_rel,
                    st.worst
                );
            }
        }
        let _ = writeln!(
            s,
            "\n{:<13} {:>10} {:>10} {:>11} {:>11} {:>10} {:>10}",
            "frame", "front A", "front B", "Ek A", "Ek B", "|Δcom|", "|Δη|max"
        );
        for f in &self.frames {
            let d = &f.derived;
            let dc = (0..3)
                .map(|k| (d.centre.0[k] - d.centre.1[k]).abs())
                .fold(0.0, f64::max);
            let _ = writeln!(
                s,
                "{:<13} {:>10.5} {:>10.5} {:>11.4e} {:>11.4e} {:>10.2e} {:>10.2e}",
                f.name, d.front.0, d.front.1, d.kinetic.0, d.kinetic.1, dc, d.surface
            );
        }
        for sd in [&self.dt, &self.energy].into_iter().flatten() {
            let _ = writeln!(
                s,
                "\n{}: {} rows in A, {} in B",
                sd.file, sd.rows.0, sd.rows.1
            );
            for (k, c) in sd.columns.iter().enumerate() {
                let _ = writeln!(
                    s,
                    "  {c:<10} max|Δ| {:.3e}  max rel {:.2e}",
                    sd.max_abs[k], sd.max_rel[k]
                );
            }
        }
        let fails = self.failures();
        let _ = writeln!(
            s,
            "\n{} checks, {} outside tolerance{}",
            self.checks.len(),
            fails.len(),
            if self.within(tol) {
                ": WITHIN TOLERANCE"
            } else {
                ": OUTSIDE TOLERANCE"
            }
        );
        for c in fails.iter().take(20) {
            let _ = writeln!(
                s,
                "  {} {}: {:.3e} > {:.3e}",
                c.at, c.quantity, c.value, c.tolerance
            );
        }
        s
    }

    /// One CSV row per frame, kind and field.
    pub fn to_csv(&self) -> String {
        let mut s = String::from(
            "frame,time_a,time_b,kind,field,n,max_abs,mean_abs,rms_abs,max_rel,mean_rel,rms_rel,worst,worst_a,worst_b\n",
        );
        let opt = |t: Option<f64>| t.map_or(String::new(), |t| format!("{t:e}"));
        for f in &self.frames {
            for st in &f.fields {
                let _ = writeln!(
                    s,
                    "{},{},{},{},{},{},{:e},{:e},{:e},{:e},{:e},{:e},{},{:e},{:e}",
                    f.name,
                    opt(f.time_a),
                    opt(f.time_b),
                    st.kind,
                    st.field,
                    st.n,
                    st.max_abs,
                    st.mean_abs,
                    st.rms_abs,
                    st.max_rel,
                    st.mean_rel,
                    st.rms_rel,
                    st.worst,
                    st.worst_a,
                    st.worst_b
                );
            }
        }
        s
    }

    /// JSON for machines.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

fn inconsistent(file: &Path, message: String) -> Error {
    Error::Inconsistent {
        location: Location::new(file, 0),
        message,
    }
}

/// Compares one field over an index range. `scale` floors at the smallest positive normal.
pub fn field_stats(
    name: &str,
    kind: Kind,
    a: &[f64],
    b: &[f64],
    range: std::ops::Range<usize>,
) -> FieldStats {
    let scale = range
        .clone()
        .map(|i| b[i].abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let n = range.len();
    let (mut max_abs, mut sum, mut sum2, mut worst) = (0.0f64, 0.0, 0.0, range.start);
    for i in range.clone() {
        let d = a[i] - b[i];
        if d.abs() > max_abs {
            max_abs = d.abs();
            worst = i;
        }
        sum += d.abs();
        sum2 += d * d;
    }
    let nf = n.max(1) as f64;
    FieldStats {
        field: name.to_string(),
        kind: kind.name().to_string(),
        n,
        max_abs,
        mean_abs: sum / nf,
        rms_abs: (sum2 / nf).sqrt(),
        max_rel: max_abs / scale,
        mean_rel: sum / nf / scale,
        rms_rel: (sum2 / nf).sqrt() / scale,
        worst: worst + 1,
        worst_a: a.get(worst).copied().unwrap_or(0.0),
        worst_b: b.get(worst).copied().unwrap_or(0.0),
    }
}

/// The fluid front: the 99.5th percentile of fluid x (0 without fluid).
pub fn front(p: &Particles, fluid: std::ops::Range<usize>) -> f64 {
    let mut v: Vec<f64> = p.x[fluid].to_vec();
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * 0.995) as usize]
}

/// Fluid kinetic energy Σ ½ m |u|².
pub fn kinetic(p: &Particles, fluid: std::ops::Range<usize>) -> f64 {
    fluid
        .map(|i| {
            let v = p.v.get(i).copied().unwrap_or(0.0);
            0.5 * p.m[i] * (p.u[i] * p.u[i] + v * v + p.w[i] * p.w[i])
        })
        .sum()
}

/// Fluid potential energy Σ m g z.
pub fn potential(p: &Particles, fluid: std::ops::Range<usize>) -> f64 {
    fluid.map(|i| p.m[i] * GRAVITY * p.z[i]).sum()
}

/// Fluid centre of mass (y = 0 in 2D).
pub fn centre(p: &Particles, fluid: std::ops::Range<usize>) -> [f64; 3] {
    let (mut m, mut c) = (0.0, [0.0; 3]);
    for i in fluid {
        m += p.m[i];
        c[0] += p.m[i] * p.x[i];
        c[1] += p.m[i] * p.y.get(i).copied().unwrap_or(0.0);
        c[2] += p.m[i] * p.z[i];
    }
    if m > 0.0 {
        c.iter_mut().for_each(|x| *x /= m);
    }
    c
}

/// The free-surface height profile as a water-level gauge sees it: in each x bin of width
/// `bin` (bin k covers [k·bin, (k+1)·bin)) the fluid volume Σ m/ρ divided by the bin's plan
/// area `bin · width` (`width` = 1 in 2D, the domain width in 3D) — the equivalent depth of
/// the water in the bin. Unlike the highest particle it does not jump with one splash.
pub fn surface_profile(
    p: &Particles,
    fluid: std::ops::Range<usize>,
    bin: f64,
    width: f64,
) -> BTreeMap<i64, f64> {
    let mut out: BTreeMap<i64, f64> = BTreeMap::new();
    if bin <= 0.0 || width <= 0.0 {
        return out;
    }
    for i in fluid {
        let k = (p.x[i] / bin).floor() as i64;
        *out.entry(k).or_insert(0.0) += p.m[i] / p.rho[i] / (bin * width);
    }
    out
}

/// Largest difference of two surface profiles over the bins either has (an empty bin is
/// depth 0).
pub fn surface_difference(a: &BTreeMap<i64, f64>, b: &BTreeMap<i64, f64>) -> f64 {
    let d = |x: &BTreeMap<i64, f64>, y: &BTreeMap<i64, f64>| {
        x.iter()
            .map(|(k, zx)| (zx - y.get(k).copied().unwrap_or(0.0)).abs())
            .fold(0.0, f64::max)
    };
    d(a, b).max(d(b, a))
}

fn series(file: &str, cols: &[&str], a: &[Vec<f64>], b: &[Vec<f64>]) -> SeriesDiff {
    let n = a.len().min(b.len());
    let mut max_abs = vec![0.0f64; cols.len()];
    let mut peak = vec![0.0f64; cols.len()];
    for (ra, rb) in a[..n].iter().zip(&b[..n]) {
        for k in 0..cols.len().min(ra.len()).min(rb.len()) {
            max_abs[k] = max_abs[k].max((ra[k] - rb[k]).abs());
            peak[k] = peak[k].max(rb[k].abs());
        }
    }
    let max_rel = max_abs
        .iter()
        .zip(&peak)
        .map(|(d, p)| d / p.max(f64::MIN_POSITIVE))
        .collect();
    SeriesDiff {
        file: file.to_string(),
        rows: (a.len(), b.len()),
        columns: cols.iter().map(|c| c.to_string()).collect(),
        max_abs,
        max_rel,
    }
}

fn read_dim(dir: &Path) -> Result<(Indat, Dim)> {
    let d = Indat::read(&frames::input_file(dir, "INDAT"))?;
    let dim = d.dim();
    Ok((d, dim))
}

/// Compares folder `a` with folder `b` (B is the reference) and judges by `tol`.
///
/// Refuses, with an error saying why, folders that are not the same case: a different
/// dimension, a different particle count, or a different initial particle order (IPART
/// positions that disagree, or, without IPART, a first frame whose particles match only after
/// reordering).
pub fn diff_dirs(a: &Path, b: &Path, tol: &Tolerances) -> Result<Report> {
    let (da, dim_a) = read_dim(a)?;
    let (db, dim_b) = read_dim(b)?;
    if dim_a != dim_b {
        return Err(inconsistent(
            &frames::input_file(a, "INDAT"),
            format!(
                "not the same case: {} is {}D but {} is {}D",
                a.display(),
                dim_a.n(),
                b.display(),
                dim_b.n()
            ),
        ));
    }
    let dim = dim_a;
    if da.np != db.np || da.nb != db.nb {
        return Err(inconsistent(
            &frames::input_file(a, "INDAT"),
            format!(
                "not the same case: np = {} (nb = {}) in {} but np = {} (nb = {}) in {}",
                da.np,
                da.nb,
                a.display(),
                db.np,
                db.nb,
                b.display()
            ),
        ));
    }
    let kinds = Kinds::read_with(b, &db)?;
    let fa = frames::list(a)?;
    let fb = frames::list(b)?;
    check_order(a, b, dim, &da, &fa, &fb)?;
    let by_name_a: BTreeMap<&str, &FrameFile> = fa.iter().map(|f| (f.name.as_str(), f)).collect();
    let names_b: std::collections::BTreeSet<&str> = fb.iter().map(|f| f.name.as_str()).collect();
    let missing_in_a = fb
        .iter()
        .filter(|f| !by_name_a.contains_key(f.name.as_str()))
        .map(|f| f.name.clone())
        .collect();
    let missing_in_b = fa
        .iter()
        .filter(|f| !names_b.contains(f.name.as_str()))
        .map(|f| f.name.clone())
        .collect();
    let bin = 2.0 * db.dx;
    let width = match dim {
        Dim::Two => 1.0,
        Dim::Three => f64::from(db.vly.max(f32::MIN_POSITIVE)),
    };
    let names = field_names(dim);
    let mut out_frames = Vec::new();
    let mut checks = Vec::new();
    for f in &fb {
        let Some(ga) = by_name_a.get(f.name.as_str()) else {
            continue;
        };
        let pa = Particles::read(&ga.path, Some(dim))?;
        let pb = Particles::read(&f.path, Some(dim))?;
        if pa.len() != pb.len() || pb.len() != kinds.np {
            return Err(inconsistent(
                &ga.path,
                format!(
                    "{} has {} particles in A and {} in B (INDAT np = {})",
                    f.name,
                    pa.len(),
                    pb.len(),
                    kinds.np
                ),
            ));
        }
        let ca = pa.columns();
        let cb = pb.columns();
        let mut fields = Vec::new();
        for kind in Kind::ALL {
            let r = kinds.range(kind);
            if r.is_empty() {
                continue;
            }
            for (k, name) in names.iter().enumerate() {
                fields.push(field_stats(name, kind, ca[k], cb[k], r.clone()));
            }
        }
        for name in names {
            if let Some(&t) = tol.fields.get(*name) {
                let worst = fields
                    .iter()
                    .filter(|s| s.field == *name)
                    .map(|s| s.max_abs)
                    .fold(0.0, f64::max);
                checks.push(Check {
                    at: f.name.clone(),
                    quantity: name.to_string(),
                    value: worst,
                    tolerance: t,
                    pass: worst <= t,
                });
            }
        }
        if let (Some(t), Some(ta), Some(tb)) = (tol.time, ga.time, f.time) {
            checks.push(Check {
                at: f.name.clone(),
                quantity: "time".into(),
                value: (ta - tb).abs(),
                tolerance: t,
                pass: (ta - tb).abs() <= t,
            });
        }
        let fl = kinds.range(Kind::Fluid);
        let derived = Derived {
            front: (front(&pa, fl.clone()), front(&pb, fl.clone())),
            kinetic: (kinetic(&pa, fl.clone()), kinetic(&pb, fl.clone())),
            potential: (potential(&pa, fl.clone()), potential(&pb, fl.clone())),
            centre: (centre(&pa, fl.clone()), centre(&pb, fl.clone())),
            surface: surface_difference(
                &surface_profile(&pa, fl.clone(), bin, width),
                &surface_profile(&pb, fl.clone(), bin, width),
            ),
        };
        out_frames.push(FrameDiff {
            name: f.name.clone(),
            time_a: ga.time,
            time_b: f.time,
            fields,
            derived,
        });
    }
    derived_checks(&out_frames, tol, &mut checks);
    let dt = match (a.join("DT").exists(), b.join("DT").exists()) {
        (true, true) => {
            let (ra, rb) = (Dt::read(&a.join("DT"))?, Dt::read(&b.join("DT"))?);
            let rows = |d: &Dt| -> Vec<Vec<f64>> {
                d.rows
                    .iter()
                    .map(|r| vec![r.time.into(), r.dt1.into(), r.dt2.into(), r.dt_new.into()])
                    .collect()
            };
            Some(series(
                "DT",
                &["time", "dt1", "dt2", "dt_new"],
                &rows(&ra),
                &rows(&rb),
            ))
        }
        _ => None,
    };
    if let Some(s) = &dt {
        checks.push(Check {
            at: "DT".into(),
            quantity: "rows".into(),
            value: s.rows.0.abs_diff(s.rows.1) as f64,
            tolerance: 0.0,
            pass: s.rows.0 == s.rows.1,
        });
        if let Some(t) = tol.time {
            checks.push(Check {
                at: "DT".into(),
                quantity: "time".into(),
                value: s.max_abs[0],
                tolerance: t,
                pass: s.max_abs[0] <= t,
            });
        }
        if let Some(t) = tol.dt_rel {
            let v = s.max_rel[1..].iter().copied().fold(0.0, f64::max);
            checks.push(Check {
                at: "DT".into(),
                quantity: "dt (relative)".into(),
                value: v,
                tolerance: t,
                pass: v <= t,
            });
        }
    }
    let energy = match (a.join("ENERGY").exists(), b.join("ENERGY").exists()) {
        (true, true) => {
            let (ea, eb) = (
                Energy::read(&a.join("ENERGY"))?,
                Energy::read(&b.join("ENERGY"))?,
            );
            let rows =
                |e: &Energy| -> Vec<Vec<f64>> { e.rows.iter().map(|r| r.to_vec()).collect() };
            Some(series(
                "ENERGY",
                &crate::io::energy::COLUMNS,
                &rows(&ea),
                &rows(&eb),
            ))
        }
        _ => None,
    };
    if let (Some(s), Some(t)) = (&energy, tol.energy_rel) {
        let n = s.rows.0.min(s.rows.1);
        checks.push(Check {
            at: "ENERGY".into(),
            quantity: "rows".into(),
            value: s.rows.0.abs_diff(s.rows.1) as f64,
            tolerance: 0.0,
            pass: s.rows.0 == s.rows.1 || n > 0 && tol.allow_missing,
        });
        // Column 0 is time; the energies are judged relative to their peaks.
        let v = s.max_rel.iter().skip(1).copied().fold(0.0, f64::max);
        checks.push(Check {
            at: "ENERGY".into(),
            quantity: "energies (relative to peak)".into(),
            value: v,
            tolerance: t,
            pass: v <= t,
        });
    }
    Ok(Report {
        a: a.to_path_buf(),
        b: b.to_path_buf(),
        dim: dim.n(),
        np: kinds.np,
        frames: out_frames,
        missing_in_a,
        missing_in_b,
        dt,
        energy,
        checks,
    })
}

fn derived_checks(frames: &[FrameDiff], tol: &Tolerances, checks: &mut Vec<Check>) {
    let peak_ke = frames
        .iter()
        .map(|f| f.derived.kinetic.1.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let pe0 = frames.first().map(|f| f.derived.potential);
    let peak_pe = frames
        .iter()
        .map(|f| (f.derived.potential.1 - pe0.map_or(0.0, |p| p.1)).abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    for f in frames {
        let d = &f.derived;
        let mut push = |q: &str, v: f64, t: Option<f64>| {
            if let Some(t) = t {
                checks.push(Check {
                    at: f.name.clone(),
                    quantity: q.into(),
                    value: v,
                    tolerance: t,
                    pass: v <= t,
                });
            }
        };
        push(
            "front (relative)",
            (d.front.0 - d.front.1).abs() / d.front.1.abs().max(f64::MIN_POSITIVE),
            tol.front_rel,
        );
        push(
            "kinetic energy (relative to peak)",
            (d.kinetic.0 - d.kinetic.1).abs() / peak_ke,
            tol.kinetic_rel,
        );
        if let Some((p0a, p0b)) = pe0 {
            push(
                "potential-energy change (relative to peak)",
                ((d.potential.0 - p0a) - (d.potential.1 - p0b)).abs() / peak_pe,
                tol.potential_rel,
            );
        }
        push(
            "centre of mass",
            (0..3)
                .map(|k| (d.centre.0[k] - d.centre.1[k]).abs())
                .fold(0.0, f64::max),
            tol.centre,
        );
        push("free-surface profile", d.surface, tol.surface);
    }
}

/// Refuses folders whose particles are not in the same initial order (`fa`, `fb`: their
/// frames, for folders without IPART).
fn check_order(
    a: &Path,
    b: &Path,
    dim: Dim,
    d: &Indat,
    fa: &[FrameFile],
    fb: &[FrameFile],
) -> Result<()> {
    let (ia, ib) = (
        frames::input_file(a, "IPART"),
        frames::input_file(b, "IPART"),
    );
    let spacing = d.dx.max(d.dz).max(1e-12);
    let (pa, pb) = if ia.exists() && ib.exists() {
        (
            Particles::read(&ia, Some(dim))?,
            Particles::read(&ib, Some(dim))?,
        )
    } else {
        let Some(first) = fb.iter().find(|f| fa.iter().any(|g| g.name == f.name)) else {
            return Ok(());
        };
        let ga = fa
            .iter()
            .find(|g| g.name == first.name)
            .map(|g| g.path.clone());
        let Some(ga) = ga else { return Ok(()) };
        let pa = Particles::read(&ga, Some(dim))?;
        let pb = Particles::read(&first.path, Some(dim))?;
        // A diverged run is not a reordered one: only refuse when the particles match as
        // sets but not index by index.
        let max = |p: &Particles, q: &Particles| {
            (0..p.len().min(q.len()))
                .map(|i| (p.x[i] - q.x[i]).abs().max((p.z[i] - q.z[i]).abs()))
                .fold(0.0, f64::max)
        };
        if max(&pa, &pb) > spacing {
            let key = |p: &Particles| {
                let mut v: Vec<(i64, i64)> = (0..p.len())
                    .map(|i| {
                        (
                            (p.x[i] / spacing * 10.0).round() as i64,
                            (p.z[i] / spacing * 10.0).round() as i64,
                        )
                    })
                    .collect();
                v.sort_unstable();
                v
            };
            if key(&pa) == key(&pb) {
                return Err(inconsistent(
                    &ga,
                    format!(
                        "not the same particle order: {} holds the same particles as in {} but in another order",
                        first.name,
                        b.display()
                    ),
                ));
            }
        }
        return Ok(());
    };
    if pa.len() != pb.len() {
        return Err(inconsistent(
            &ia,
            format!(
                "IPART has {} particles in A and {} in B",
                pa.len(),
                pb.len()
            ),
        ));
    }
    for i in 0..pa.len() {
        let dy = match dim {
            Dim::Two => 0.0,
            Dim::Three => (pa.y[i] - pb.y[i]).abs(),
        };
        let dmax = (pa.x[i] - pb.x[i])
            .abs()
            .max(dy)
            .max((pa.z[i] - pb.z[i]).abs());
        if dmax > 1e-6 * spacing.max(1.0) {
            return Err(inconsistent(
                &ia,
                format!(
                    "not the same case or not the same particle order: IPART particle {} is at x = {}, z = {} in A but x = {}, z = {} in B",
                    i + 1,
                    pa.x[i],
                    pa.z[i],
                    pb.x[i],
                    pb.z[i]
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(xs: &[f64], zs: &[f64]) -> Particles {
        let mut p = Particles::new(Dim::Two);
        for (&x, &z) in xs.iter().zip(zs) {
            p.x.push(x);
            p.z.push(z);
            p.u.push(1.0);
            p.w.push(0.0);
            p.rho.push(1000.0);
            p.p.push(0.0);
            p.m.push(2.0);
        }
        p
    }

    #[test]
    fn derived_quantities_have_their_closed_forms() {
        // 201 fluid particles at x = 0, 0.01, …, 2.0, z = x / 2.
        let xs: Vec<f64> = (0..=200).map(|i| i as f64 * 0.01).collect();
        let zs: Vec<f64> = xs.iter().map(|x| x / 2.0).collect();
        let p = frame(&xs, &zs);
        let r = 0..p.len();
        // 99.5th percentile of 201 sorted values: index floor(200·0.995) = 199.
        assert!((front(&p, r.clone()) - 1.99).abs() < 1e-12);
        // Σ ½ m u² = 201 · ½ · 2 · 1.
        assert!((kinetic(&p, r.clone()) - 201.0).abs() < 1e-12);
        // Σ m g z = 2 g Σ z = 2 g (Σ x)/2 = g · 201.
        assert!((potential(&p, r.clone()) - GRAVITY * 201.0).abs() < 1e-9);
        let c = centre(&p, r.clone());
        assert!((c[0] - 1.0).abs() < 1e-12 && (c[2] - 0.5).abs() < 1e-12 && c[1] == 0.0);
        // Bins of 0.5 m: 50 particles of volume 2/1000 in [0, 0.5) (floating point places
        // x = 0.5 in the second bin) make a depth of 50 · 0.002 / 0.5 = 0.2 m; the last bin
        // [2, 2.5) holds one particle.
        let s = surface_profile(&p, r.clone(), 0.5, 1.0);
        assert_eq!(s.len(), 5);
        assert!((s[&0] - 0.2).abs() < 1e-12, "{s:?}");
        assert!((s[&4] - 0.004).abs() < 1e-12, "{s:?}");
        // A splash (one particle thrown up) leaves the profile alone; moving it to another
        // bin changes both bins by its volume over the bin area.
        let mut q = p.clone();
        q.z[60] = 0.9;
        assert_eq!(
            surface_difference(&surface_profile(&q, r.clone(), 0.5, 1.0), &s),
            0.0
        );
        q.x[60] = 1.7;
        let sq = surface_profile(&q, r.clone(), 0.5, 1.0);
        assert!((surface_difference(&sq, &s) - 0.004).abs() < 1e-12);
        // In 3D the plan area includes the width.
        let s3 = surface_profile(&p, r, 0.5, 2.0);
        assert!((s3[&0] - 0.1).abs() < 1e-12);
    }

    #[test]
    fn field_stats_find_the_worst_particle() {
        let a = [1.0, 2.0, 3.0, 4.0];
        let b = [1.0, 2.5, 3.0, 3.9];
        let s = field_stats("x", Kind::Fluid, &a, &b, 0..4);
        assert_eq!(s.worst, 2);
        assert!((s.max_abs - 0.5).abs() < 1e-15);
        assert!((s.mean_abs - 0.15).abs() < 1e-12);
        assert!((s.rms_abs - ((0.25 + 0.01) / 4.0f64).sqrt()).abs() < 1e-12);
        assert!((s.max_rel - 0.5 / 3.9).abs() < 1e-12);
        let z = field_stats("x", Kind::Fluid, &a, &a, 1..3);
        assert_eq!((z.max_abs, z.rms_abs, z.worst), (0.0, 0.0, 2));
    }

    #[test]
    fn tolerance_files_parse_and_name_bad_lines() {
        let f = Path::new("tol.toml");
        let t = ToleranceFile::parse(f, "[step]\ntime = 1e-6\n[step.fields]\nx = 5e-6\n").unwrap();
        let s = t.profile(f, "step").unwrap();
        assert_eq!(s.time, Some(1e-6));
        assert_eq!(s.fields["x"], 5e-6);
        let e = t.profile(f, "nope").unwrap_err().to_string();
        assert!(
            e.contains("no tolerance profile [nope]") && e.contains("step"),
            "{e}"
        );
        let e = ToleranceFile::parse(f, "[step]\ntime = 1e-6\nfronnt_rel = 2\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("tol.toml:3") && e.contains("fronnt_rel"), "{e}");
    }
}
