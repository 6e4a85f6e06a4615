//! The result of a diff (per field and kind, per frame, per time series, per judged check)
//! and its forms: a table for people, CSV and JSON.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde::Serialize;

use super::Tolerances;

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
