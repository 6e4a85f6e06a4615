//! The gauge time series of a run: every frame probed at the gauges and the surface-elevation
//! points, as a table written to CSV and plotted as SVG.

use std::path::{Path, PathBuf};

use rayon::prelude::*;

use super::{kernel_known, FluidIndex, Gauge, Sample};
use crate::error::Location;
use crate::io::indat::Indat;
use crate::io::kinds::Kinds;
use crate::io::options::Kernel as KernelCode;
use crate::io::part::Particles;
use crate::io::Dim;
use crate::post::frames::{self, FrameFile};
use crate::post::plot::{self, PlotSpec, Series, Style};
use crate::solver::kernel::Kernel;
use crate::{Error, Result};

/// One frame's gauge values.
#[derive(Debug, Clone, PartialEq)]
pub struct ProbeRow {
    /// Frame file name (`PART_0003`, `DETPART_0001`, `EPART`).
    pub frame: String,
    /// Simulated time from DT, when known.
    pub time: Option<f64>,
    /// The state at each gauge, in gauge order.
    pub samples: Vec<Option<Sample>>,
    /// The surface elevation at each elevation point, in order.
    pub eta: Vec<Option<f64>>,
}

/// Gauge time series of a run: one row per frame.
#[derive(Debug, Clone, PartialEq)]
pub struct ProbeTable {
    /// The run's dimension (3D tables have a v column per gauge).
    pub dim: Dim,
    /// The gauges.
    pub gauges: Vec<Gauge>,
    /// The (x, y) positions of the surface elevations (y ignored in 2D).
    pub elevation_at: Vec<(f64, f64)>,
    /// The frames, by time when every frame's time is known, otherwise PART, DETPART, EPART.
    pub rows: Vec<ProbeRow>,
}

/// The gauge values of one frame: the frame is indexed once and queried for every gauge and
/// every elevation point.
fn probe_frame<K: Kernel>(
    p: &Particles,
    kinds: &Kinds,
    k: K,
    gauges: &[Gauge],
    elevation_at: &[(f64, f64)],
) -> (Vec<Option<Sample>>, Vec<Option<f64>>) {
    let idx = FluidIndex::new(p, kinds, k);
    (
        gauges.iter().map(|g| idx.sample(g.pos)).collect(),
        elevation_at
            .iter()
            .map(|&(x, y)| idx.surface_elevation(x, y))
            .collect(),
    )
}

/// Probes every frame of the run folder `dir` (`PART_nnnn`, `DETPART_nnnn`, `EPART`; times
/// from DT) at `gauges` and at the surface-elevation points `elevation_at`, with INDAT's
/// kernel, smoothing length and dimension and the particle kinds of INDAT (and
/// `Floating_Bodies.txt`).
///
/// Errors: INDAT, DT or a frame unreadable or malformed; a frame whose row count differs from
/// INDAT's np; no frame in the folder.
pub fn probe_run(dir: &Path, gauges: &[Gauge], elevation_at: &[(f64, f64)]) -> Result<ProbeTable> {
    let indat_path = frames::input_file(dir, "INDAT");
    let indat = Indat::read(&indat_path)?;
    let dim = indat.dim();
    let h = f64::from(indat.h);
    if !(h.is_finite() && h > 0.0) {
        return Err(Error::parse(
            Location::new(&indat_path, 25),
            "INDAT record 25 (h)",
            "a positive smoothing length",
            h.to_string(),
        ));
    }
    if !kernel_known(indat.i_kernel) {
        return Err(Error::parse(
            Location::new(&indat_path, 1),
            "INDAT record 1 (i_kernel)",
            format!("a kernel code {}", KernelCode::expected()),
            indat.i_kernel.to_string(),
        ));
    }
    let kinds = Kinds::read_with(dir, &indat)?;
    let frames = frames::list(dir)?;
    if frames.is_empty() {
        return Err(Error::Inconsistent {
            location: Location::new(dir, 0),
            message: "no output frame (PART_nnnn, DETPART_nnnn or EPART) to probe".into(),
        });
    }
    let one = |f: &FrameFile| -> Result<ProbeRow> {
        let p = Particles::read(&f.path, Some(dim))?;
        if p.len() != kinds.np {
            return Err(Error::Inconsistent {
                location: Location::new(&f.path, 0),
                message: format!(
                    "{} particle rows, but INDAT (np) says {}",
                    p.len(),
                    kinds.np
                ),
            });
        }
        let (samples, eta) = with_kernel!(indat.i_kernel, h, dim.n(), |k| probe_frame(
            &p,
            &kinds,
            k,
            gauges,
            elevation_at
        ))
        .unwrap_or_else(|| (vec![None; gauges.len()], vec![None; elevation_at.len()]));
        Ok(ProbeRow {
            frame: f.name.clone(),
            time: f.time,
            samples,
            eta,
        })
    };
    let mut rows = frames.par_iter().map(one).collect::<Result<Vec<_>>>()?;
    if rows.iter().all(|r| r.time.is_some()) {
        rows.sort_by(|a, b| a.time.unwrap_or(0.0).total_cmp(&b.time.unwrap_or(0.0)));
    }
    Ok(ProbeTable {
        dim,
        gauges: gauges.to_vec(),
        elevation_at: elevation_at.to_vec(),
        rows,
    })
}

/// A CSV field, quoted when it holds a comma, quote or line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A CSV number: `NaN` when missing; the shortest text that reads back to the same value,
/// taken at single precision when the value is a REAL(4) one (DT times, PART columns).
fn num(v: Option<f64>) -> String {
    match v {
        Some(v) if f64::from(v as f32) == v => format!("{}", v as f32),
        Some(v) => format!("{v}"),
        None => "NaN".to_string(),
    }
}

/// A gauge quantity: CSV suffix, plot axis label, plot title word, value.
type Quantity = (&'static str, &'static str, &'static str, fn(&Sample) -> f64);

impl ProbeTable {
    fn quantities(&self) -> Vec<Quantity> {
        let mut q: Vec<Quantity> = vec![("u", "u (m/s)", "Horizontal velocity u", |s| s.u)];
        if self.dim == Dim::Three {
            q.push(("v", "v (m/s)", "Transverse velocity v", |s| s.v));
        }
        q.push(("w", "w (m/s)", "Vertical velocity w", |s| s.w));
        q.push(("p", "p (Pa)", "Pressure p", |s| s.p));
        q.push(("rho", "ρ (kg/m³)", "Density ρ", |s| s.rho));
        q
    }

    fn eta_name(&self, k: usize) -> String {
        let (x, y) = self.elevation_at[k];
        match self.dim {
            Dim::Two => format!("eta_x{x}"),
            Dim::Three => format!("eta_x{x}_y{y}"),
        }
    }

    /// The table as CSV: a header line, then one line per frame: `time`, then for each
    /// gauge `<name>_u`, `<name>_v` (3D only), `<name>_w`, `<name>_p`, `<name>_rho`, then for
    /// each elevation point `eta_x<x>` (3D: `eta_x<x>_y<y>`). A missing value (unknown time,
    /// no fluid near the gauge, no surface) is `NaN`.
    pub fn to_csv(&self) -> String {
        let qs = self.quantities();
        let mut head = vec!["time".to_string()];
        for g in &self.gauges {
            for q in &qs {
                head.push(csv_field(&format!("{}_{}", g.name, q.0)));
            }
        }
        head.extend((0..self.elevation_at.len()).map(|k| self.eta_name(k)));
        let mut s = head.join(",");
        s.push('\n');
        for r in &self.rows {
            let mut f = vec![num(r.time)];
            for k in 0..self.gauges.len() {
                let smp = r.samples.get(k).copied().flatten();
                f.extend(qs.iter().map(|q| num(smp.as_ref().map(q.3))));
            }
            f.extend((0..self.elevation_at.len()).map(|k| num(r.eta.get(k).copied().flatten())));
            s.push_str(&f.join(","));
            s.push('\n');
        }
        s
    }

    /// Writes the CSV ([`ProbeTable::to_csv`]) to `path`.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        std::fs::write(path, self.to_csv()).map_err(|e| Error::io(path, e))
    }

    /// Writes one SVG per quantity into `dir` (created when missing), one series per gauge
    /// against time (against the frame's position when a time is unknown): `probe_u.svg`,
    /// `probe_v.svg` (3D), `probe_w.svg`, `probe_p.svg`, `probe_rho.svg` and, with elevation
    /// points, `probe_eta.svg`. Returns the paths written.
    pub fn write_plots(&self, dir: &Path) -> Result<Vec<PathBuf>> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let timed = self.rows.iter().all(|r| r.time.is_some());
        let xs: Vec<f64> = self
            .rows
            .iter()
            .enumerate()
            .map(|(k, r)| {
                if timed {
                    r.time.unwrap_or(0.0)
                } else {
                    (k + 1) as f64
                }
            })
            .collect();
        let x_label = if timed { "time (s)" } else { "frame" };
        // A single frame draws as markers (a one-point line is invisible).
        let style = if self.rows.len() > 1 {
            Style::Line
        } else {
            Style::Markers
        };
        let mut out = Vec::new();
        let mut emit = |file: String, title: String, y_label: &str, series: Vec<Series>| {
            let path = dir.join(file);
            let spec = PlotSpec {
                title,
                x_label: x_label.to_string(),
                y_label: y_label.to_string(),
                log_x: false,
                log_y: false,
            };
            plot::write_svg(&path, &spec, &series)?;
            out.push(path);
            Ok::<(), Error>(())
        };
        for q in self.quantities() {
            let series = self
                .gauges
                .iter()
                .enumerate()
                .map(|(k, g)| {
                    let pts = self
                        .rows
                        .iter()
                        .zip(&xs)
                        .map(|(r, &x)| {
                            let v = r.samples.get(k).copied().flatten();
                            (x, v.as_ref().map_or(f64::NAN, q.3))
                        })
                        .collect();
                    Series::new(g.name.clone(), pts, style)
                })
                .collect();
            emit(
                format!("probe_{}.svg", q.0),
                format!("{} at the gauges", q.2),
                q.1,
                series,
            )?;
        }
        if !self.elevation_at.is_empty() {
            let series = (0..self.elevation_at.len())
                .map(|k| {
                    let pts = self
                        .rows
                        .iter()
                        .zip(&xs)
                        .map(|(r, &x)| (x, r.eta.get(k).copied().flatten().unwrap_or(f64::NAN)))
                        .collect();
                    Series::new(self.eta_name(k), pts, style)
                })
                .collect();
            emit(
                "probe_eta.svg".into(),
                "Free-surface elevation".into(),
                "η (m)",
                series,
            )?;
        }
        Ok(out)
    }
}
