//! Numerical gauges: SPH interpolation of the fluid's velocity, pressure and density at fixed
//! points, and the free-surface elevation at horizontal positions, over every frame of a run.
//!
//! # Interpolation
//!
//! A gauge at **r** takes the Shepard-normalised kernel average over the fluid particles `j`
//! (only [`Kind::Fluid`]; boundary and floating-body particles are left out) within the
//! kernel support 2h:
//!
//! ```text
//! f(r) = Σ_j f_j W(|r − r_j|, h) V_j / Σ_j W(|r − r_j|, h) V_j,    V_j = m_j / ρ_j
//! ```
//!
//! with the run's kernel (INDAT `i_kernel`) and smoothing length (INDAT `h`). The
//! normalisation makes it exact for a constant field and keeps it unbiased next to the free
//! surface and the walls, where the support is only partly filled. A gauge with no fluid
//! particle within 2h has no value. Particles with a non-finite position, or a volume that is
//! not finite and positive, are left out. The normalisation does not fade a value out: a
//! gauge just above the free surface (but within 2h of it) reports the average of the few
//! particles it reaches; [`Sample::neighbours`] and [`FluidIndex::fraction`] tell such gauges
//! apart.
//!
//! Neighbours are found on a uniform grid of cubic (2D: square) cells of side 2h, built once per
//! frame over the fluid particles: the cost is O(N + gauges · neighbours), not O(N · gauges).
//!
//! # Free-surface elevation
//!
//! The fluid fraction at **r** is the kernel sum of fluid volume `φ(r) = Σ_j V_j W(|r − r_j|)`:
//! about 1 inside the fluid, 0 more than 2h outside it and about ½ on a flat free surface. The
//! elevation η at a horizontal position (x, y) is the **highest z with φ ≥ ½** on the vertical
//! through it, found by scanning down in steps of h/10 from 2h above the highest fluid
//! particle near that vertical and refining the first crossing by bisection to 10⁻⁶ h. There is
//! none when φ stays below ½ all the way down (no fluid there, or only spray thinner than the
//! kernel). Scanning from above, a drop or a jet above the main free surface gives its own
//! top; next to a wall the fraction is lower (the wall particles are not fluid), so η reads low
//! within 2h of a wall.
//!
//! In 2D the y coordinate of a gauge is ignored and z is vertical.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::error::Location;
use crate::io::indat::Indat;
use crate::io::kinds::{Kind, Kinds};
use crate::io::part::Particles;
use crate::io::Dim;
use crate::post::frames::{self, FrameFile};
use crate::post::plot::{self, PlotSpec, Series, Style};
use crate::solver::kernel::{CubicSpline, Gaussian, Kernel, Quadratic, Wendland};
use crate::{Error, Result};

/// A numerical gauge: a named point.
#[derive(Debug, Clone, PartialEq)]
pub struct Gauge {
    /// Name used in table headers and plot legends.
    pub name: String,
    /// Position (x, y, z); z is vertical; y is ignored in 2D.
    pub pos: [f64; 3],
}

/// The interpolated fluid state at a gauge.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// x velocity (m/s).
    pub u: f64,
    /// y velocity (m/s); 0 in 2D.
    pub v: f64,
    /// z (vertical) velocity (m/s).
    pub w: f64,
    /// Pressure (Pa).
    pub p: f64,
    /// Density (kg/m³).
    pub rho: f64,
    /// Fluid particles within 2h that contributed.
    pub neighbours: usize,
}

/// Splits a line into (1-based column, token) on whitespace and commas.
fn tokens(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in line.char_indices() {
        let sep = c.is_whitespace() || c == ',';
        match (sep, start) {
            (true, Some(s)) => {
                out.push((s + 1, &line[s..i]));
                start = None;
            }
            (false, None) => start = Some(i),
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s + 1, &line[s..]));
    }
    out
}

/// Parses a gauge file's text (see [`read_points`]); `file` names it in errors.
pub fn parse_points(file: &Path, text: &str) -> Result<Vec<Gauge>> {
    let mut gauges: Vec<Gauge> = Vec::new();
    // (coordinate count, line) of the first gauge; line of each name.
    let mut first: Option<(usize, usize)> = None;
    let mut names: HashMap<String, usize> = HashMap::new();
    for (k, raw) in text.lines().enumerate() {
        let ln = k + 1;
        let content = raw.split('#').next().unwrap_or("");
        let toks = tokens(content);
        if toks.is_empty() {
            continue;
        }
        let at = |col: usize| Location::new(file, ln).with_column(col);
        let (name, nums) = if toks[0].1.parse::<f64>().is_err() {
            (Some(toks[0]), &toks[1..])
        } else {
            (None, &toks[..])
        };
        let index = gauges.len() + 1;
        let label = match name {
            Some((_, n)) => format!("gauge '{n}'"),
            None => format!("gauge {index}"),
        };
        if nums.len() != 2 && nums.len() != 3 {
            let col = nums.get(3).or(toks.last()).map_or(1, |t| t.0);
            return Err(Error::parse(
                at(col),
                format!("{label} coordinates"),
                "2 values (x z, 2D) or 3 values (x y z, 3D), after an optional name",
                format!(
                    "{} value{}",
                    nums.len(),
                    if nums.len() == 1 { "" } else { "s" }
                ),
            ));
        }
        if let Some((n0, l0)) = first {
            if nums.len() != n0 {
                return Err(Error::parse(
                    at(nums[0].0),
                    format!("{label} coordinates"),
                    format!("{n0} values like the gauge on line {l0}"),
                    format!("{} values", nums.len()),
                ));
            }
        } else {
            first = Some((nums.len(), ln));
        }
        let axes: &[&str] = if nums.len() == 2 {
            &["x", "z"]
        } else {
            &["x", "y", "z"]
        };
        let mut c = [0.0; 3];
        for (&(col, tok), axis) in nums.iter().zip(axes) {
            let v = tok.parse::<f64>().ok().filter(|v| v.is_finite());
            let Some(v) = v else {
                return Err(Error::parse(
                    at(col),
                    format!("{label} {axis}"),
                    "a finite number",
                    format!("'{tok}'"),
                ));
            };
            c[match *axis {
                "x" => 0,
                "y" => 1,
                _ => 2,
            }] = v;
        }
        let name_text = name.map_or_else(|| format!("g{index}"), |(_, n)| n.to_string());
        if let Some(&prev) = names.get(&name_text) {
            return Err(Error::parse(
                at(name.map_or(1, |t| t.0)),
                format!("{label} name"),
                format!("a name not used before (line {prev} has it)"),
                format!("'{name_text}'"),
            ));
        }
        names.insert(name_text.clone(), ln);
        gauges.push(Gauge {
            name: name_text,
            pos: c,
        });
    }
    if gauges.is_empty() {
        return Err(Error::parse(
            Location::new(file, 0),
            "gauges",
            "at least one line 'x z' (2D) or 'x y z' (3D)",
            "no gauge (only blank or comment lines)",
        ));
    }
    Ok(gauges)
}

/// Reads a gauge file: one gauge per line, `x z` in 2D or `x y z` in 3D (every line the same
/// count), optionally preceded by a name (a token that is not a number; default `g1`, `g2`, …
/// by position). Values are separated by blanks or commas; `#` starts a comment. A 2-value
/// gauge has y = 0. Errors name the file, line and column.
pub fn read_points(path: &Path) -> Result<Vec<Gauge>> {
    parse_points(path, &crate::error::read_text(path)?)
}

/// `n` gauges evenly spaced from `a` to `b`, both included (just `a` when `n` is 1), named
/// `l1` … `ln`.
pub fn line(a: [f64; 3], b: [f64; 3], n: usize) -> Vec<Gauge> {
    (0..n)
        .map(|i| {
            let t = if n > 1 {
                i as f64 / (n - 1) as f64
            } else {
                0.0
            };
            Gauge {
                name: format!("l{}", i + 1),
                pos: std::array::from_fn(|k| a[k] + t * (b[k] - a[k])),
            }
        })
        .collect()
}

/// An `nu` × `nv` grid of gauges `origin + s·du + t·dv`, s and t evenly spaced over [0, 1]
/// (0 along a direction with one point), named `p{i}_{j}` (1-based, i along `du`); `du` first.
pub fn plane(origin: [f64; 3], du: [f64; 3], dv: [f64; 3], nu: usize, nv: usize) -> Vec<Gauge> {
    let frac = |i: usize, n: usize| {
        if n > 1 {
            i as f64 / (n - 1) as f64
        } else {
            0.0
        }
    };
    let mut out = Vec::with_capacity(nu * nv);
    for j in 0..nv {
        for i in 0..nu {
            let (s, t) = (frac(i, nu), frac(j, nv));
            out.push(Gauge {
                name: format!("p{}_{}", i + 1, j + 1),
                pos: std::array::from_fn(|k| origin[k] + s * du[k] + t * dv[k]),
            });
        }
    }
    out
}

/// The fluid particles of one frame on a uniform grid of cells of side 2h, with the kernel:
/// answers gauge, fluid-fraction and surface queries in O(neighbours) each.
#[derive(Debug, Clone)]
pub struct FluidIndex<'a, K: Kernel> {
    p: &'a Particles,
    kernel: K,
    three_d: bool,
    inv_cell: f64,
    cell: f64,
    cells: HashMap<[i64; 3], Vec<usize>>,
    /// Occupied z cells of each (x, y) column, highest first.
    columns: HashMap<[i64; 2], Vec<i64>>,
}

impl<'a, K: Kernel> FluidIndex<'a, K> {
    /// Indexes the fluid particles (`kinds.range(Kind::Fluid)`, clipped to the columns'
    /// length) of `p`. With a smoothing length that is not finite and positive the index is
    /// empty.
    pub fn new(p: &'a Particles, kinds: &Kinds, kernel: K) -> Self {
        let three_d = p.dim == Dim::Three;
        let cell = 2.0 * kernel.h();
        let mut idx = Self {
            p,
            kernel,
            three_d,
            inv_cell: 1.0 / cell,
            cell,
            cells: HashMap::new(),
            columns: HashMap::new(),
        };
        if !(cell.is_finite() && cell > 0.0) {
            return idx;
        }
        let mut n = [&p.x, &p.z, &p.u, &p.w, &p.rho, &p.p, &p.m]
            .iter()
            .map(|c| c.len())
            .min()
            .unwrap_or(0);
        if three_d {
            n = n.min(p.y.len()).min(p.v.len());
        }
        let fluid = kinds.range(Kind::Fluid);
        for j in fluid.start.min(n)..fluid.end.min(n) {
            let y = if three_d { p.y[j] } else { 0.0 };
            let vol = p.m[j] / p.rho[j];
            let ok = p.x[j].is_finite() && y.is_finite() && p.z[j].is_finite();
            if !(ok && vol.is_finite() && vol > 0.0) {
                continue;
            }
            let key = idx.key([p.x[j], y, p.z[j]]);
            idx.cells.entry(key).or_default().push(j);
        }
        for key in idx.cells.keys() {
            idx.columns
                .entry([key[0], key[1]])
                .or_default()
                .push(key[2]);
        }
        for c in idx.columns.values_mut() {
            c.sort_unstable_by(|a, b| b.cmp(a));
        }
        idx
    }

    /// The kernel.
    pub fn kernel(&self) -> &K {
        &self.kernel
    }

    fn key(&self, r: [f64; 3]) -> [i64; 3] {
        // `as` saturates: far-away (parked) particles share an edge cell, found by distance.
        let c = |v: f64| (v * self.inv_cell).floor() as i64;
        [c(r[0]), if self.three_d { c(r[1]) } else { 0 }, c(r[2])]
    }

    /// Calls `f(j, W·V_j)` for every indexed fluid particle within 2h of `r`.
    fn for_neighbours(&self, r: [f64; 3], mut f: impl FnMut(usize, f64)) {
        if self.cells.is_empty() || !r.iter().all(|v| v.is_finite()) {
            return;
        }
        let r = [r[0], if self.three_d { r[1] } else { 0.0 }, r[2]];
        let c = self.key(r);
        let s2 = self.kernel.support2();
        let dys: &[i64] = if self.three_d { &[-1, 0, 1] } else { &[0] };
        let p = self.p;
        for dz in [-1i64, 0, 1] {
            for &dy in dys {
                for dx in [-1i64, 0, 1] {
                    let key = match (
                        c[0].checked_add(dx),
                        c[1].checked_add(dy),
                        c[2].checked_add(dz),
                    ) {
                        (Some(a), Some(b), Some(d)) => [a, b, d],
                        _ => continue,
                    };
                    let Some(list) = self.cells.get(&key) else {
                        continue;
                    };
                    for &j in list {
                        let ry = if self.three_d { r[1] - p.y[j] } else { 0.0 };
                        let (rx, rz) = (r[0] - p.x[j], r[2] - p.z[j]);
                        let d2 = rx * rx + ry * ry + rz * rz;
                        if d2 < s2 {
                            f(j, self.kernel.w(d2.sqrt()) * p.m[j] / p.rho[j]);
                        }
                    }
                }
            }
        }
    }

    /// The Shepard-normalised state at `r`; None with no fluid particle within 2h.
    pub fn sample(&self, r: [f64; 3]) -> Option<Sample> {
        let p = self.p;
        let (mut sw, mut n) = (0.0, 0usize);
        let mut s = Sample::default();
        self.for_neighbours(r, |j, wv| {
            sw += wv;
            n += 1;
            s.u += wv * p.u[j];
            s.w += wv * p.w[j];
            s.p += wv * p.p[j];
            s.rho += wv * p.rho[j];
            if self.three_d {
                s.v += wv * p.v[j];
            }
        });
        if n == 0 || sw <= 0.0 || !sw.is_finite() {
            return None;
        }
        Some(Sample {
            u: s.u / sw,
            v: s.v / sw,
            w: s.w / sw,
            p: s.p / sw,
            rho: s.rho / sw,
            neighbours: n,
        })
    }

    /// The fluid fraction `Σ_j V_j W(|r − r_j|)` at `r` (see the module documentation).
    pub fn fraction(&self, r: [f64; 3]) -> f64 {
        let mut phi = 0.0;
        self.for_neighbours(r, |_, wv| phi += wv);
        phi
    }

    /// The free-surface elevation on the vertical through (x, y) (y ignored in 2D): the
    /// highest z with fluid fraction ≥ ½ (see the module documentation).
    pub fn surface_elevation(&self, x: f64, y: f64) -> Option<f64> {
        if !(x.is_finite() && (y.is_finite() || !self.three_d)) || self.cells.is_empty() {
            return None;
        }
        let y = if self.three_d { y } else { 0.0 };
        let c = self.key([x, y, 0.0]);
        let dys: &[i64] = if self.three_d { &[-1, 0, 1] } else { &[0] };
        let mut zs: Vec<i64> = Vec::new();
        for &dy in dys {
            for dx in [-1i64, 0, 1] {
                if let (Some(a), Some(b)) = (c[0].checked_add(dx), c[1].checked_add(dy)) {
                    if let Some(col) = self.columns.get(&[a, b]) {
                        zs.extend_from_slice(col);
                    }
                }
            }
        }
        zs.sort_unstable_by(|a, b| b.cmp(a));
        zs.dedup();
        let (cell, h) = (self.cell, self.kernel.h());
        let step = 0.1 * h;
        let phi = |z: f64| self.fraction([x, y, z]);
        // Particles of z cell iz lie in [iz, iz + 1)·cell and reach ((iz − 1)·cell,
        // (iz + 2)·cell): the scan visits only those ranges, highest first, and jumps over
        // the gaps between them, where φ = 0. `z_out` is the last z seen with φ < ½.
        let cap = (3.0 * cell / step).ceil() as usize + 2;
        let mut z_out: Option<f64> = None;
        for &iz in &zs {
            let top = (iz as f64 + 2.0) * cell;
            let bot = (iz as f64 - 1.0) * cell;
            let mut z = match z_out {
                Some(z) if z <= top => z,
                _ => top,
            };
            z_out = Some(z);
            for _ in 0..cap {
                z -= step;
                if z <= bot {
                    break;
                }
                if phi(z) >= 0.5 {
                    let (mut z_in, mut z_o) = (z, z_out.unwrap_or(top));
                    for _ in 0..64 {
                        if z_o - z_in <= 1e-6 * h {
                            break;
                        }
                        let mid = 0.5 * (z_in + z_o);
                        if phi(mid) >= 0.5 {
                            z_in = mid;
                        } else {
                            z_o = mid;
                        }
                    }
                    return Some(0.5 * (z_in + z_o));
                }
                z_out = Some(z);
            }
        }
        None
    }
}

/// Runs `$body` with `$k` bound to the kernel for INDAT code `$id` (None for another code).
macro_rules! with_kernel {
    ($id:expr, $h:expr, $dim:expr, |$k:ident| $body:expr) => {
        match $id {
            1 => {
                let $k = Gaussian::new($h, $dim);
                Some($body)
            }
            2 => {
                let $k = Quadratic::new($h, $dim);
                Some($body)
            }
            3 => {
                let $k = CubicSpline::new($h, $dim);
                Some($body)
            }
            5 => {
                let $k = Wendland::new($h, $dim);
                Some($body)
            }
            _ => None,
        }
    };
}

/// True for the INDAT kernel codes [`interpolate`] and [`surface_elevation`] know: 1
/// Gaussian, 2 quadratic, 3 cubic spline, 5 Wendland.
pub fn kernel_known(kernel_id: i32) -> bool {
    matches!(kernel_id, 1 | 2 | 3 | 5)
}

/// The fluid state at each gauge of `at` in frame `p` (see the module documentation), with
/// the kernel of INDAT code `kernel_id` and smoothing length `h`. None for a gauge with no
/// fluid particle within 2h, and for every gauge when `kernel_id` is not a kernel code (see
/// [`kernel_known`]).
pub fn interpolate(
    p: &Particles,
    kinds: &Kinds,
    kernel_id: i32,
    h: f64,
    at: &[Gauge],
) -> Vec<Option<Sample>> {
    with_kernel!(kernel_id, h, p.dim.n(), |k| interpolate_with(
        p, kinds, k, at
    ))
    .unwrap_or_else(|| vec![None; at.len()])
}

/// [`interpolate`] with a given kernel.
pub fn interpolate_with<K: Kernel>(
    p: &Particles,
    kinds: &Kinds,
    kernel: K,
    at: &[Gauge],
) -> Vec<Option<Sample>> {
    let idx = FluidIndex::new(p, kinds, kernel);
    at.iter().map(|g| idx.sample(g.pos)).collect()
}

/// The free-surface elevation of frame `p` at horizontal position (x, y) (y ignored in 2D):
/// the highest z where the fluid fraction is at least ½ (see the module documentation). None
/// when there is no such z or `kernel_id` is not a kernel code.
pub fn surface_elevation(
    p: &Particles,
    kinds: &Kinds,
    kernel_id: i32,
    h: f64,
    x: f64,
    y: f64,
) -> Option<f64> {
    with_kernel!(kernel_id, h, p.dim.n(), |k| FluidIndex::new(p, kinds, k)
        .surface_elevation(x, y))
    .flatten()
}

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
            "a kernel code 1, 2, 3 or 5",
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A pseudo-random 2D or 3D cloud (fluid after `nb` boundary particles).
    fn cloud(dim: Dim, n: usize, nb: usize) -> (Particles, Kinds) {
        let mut p = Particles::new(dim);
        let mut rnd = crate::test_rng::uniform(12345);
        for _ in 0..n {
            p.x.push(rnd());
            p.z.push(rnd() * 0.5);
            if dim == Dim::Three {
                p.y.push(rnd() * 0.3);
                p.v.push(rnd() - 0.5);
            }
            p.u.push(rnd());
            p.w.push(rnd() - 0.5);
            p.rho.push(1000.0 + rnd());
            p.p.push(rnd() * 100.0);
            p.m.push(0.01 + 0.001 * rnd());
        }
        let kinds = Kinds {
            nbf: nb,
            nbfm: nb,
            nb,
            np: n,
        };
        (p, kinds)
    }

    /// The O(N·gauges) sum, for comparison with the grid.
    fn brute<K: Kernel>(p: &Particles, kinds: &Kinds, k: K, r: [f64; 3]) -> Option<Sample> {
        let three = p.dim == Dim::Three;
        let (mut sw, mut n, mut s) = (0.0, 0, Sample::default());
        for j in kinds.range(Kind::Fluid) {
            let dy = if three { r[1] - p.y[j] } else { 0.0 };
            let d2 = (r[0] - p.x[j]).powi(2) + dy * dy + (r[2] - p.z[j]).powi(2);
            if d2 < k.support2() {
                let wv = k.w(d2.sqrt()) * p.m[j] / p.rho[j];
                sw += wv;
                n += 1;
                s.u += wv * p.u[j];
                s.w += wv * p.w[j];
                s.p += wv * p.p[j];
                s.rho += wv * p.rho[j];
                if three {
                    s.v += wv * p.v[j];
                }
            }
        }
        (n > 0).then(|| Sample {
            u: s.u / sw,
            v: s.v / sw,
            w: s.w / sw,
            p: s.p / sw,
            rho: s.rho / sw,
            neighbours: n,
        })
    }

    #[test]
    fn grid_lookup_matches_brute_force() {
        for dim in [Dim::Two, Dim::Three] {
            let (p, kinds) = cloud(dim, 3000, 200);
            let k = CubicSpline::new(0.03, dim.n());
            let at = line([-0.1, 0.15, -0.1], [1.1, 0.1, 0.6], 97);
            let got = interpolate(&p, &kinds, 3, 0.03, &at);
            for (g, s) in at.iter().zip(got) {
                let want = brute(&p, &kinds, k, g.pos);
                match (s, want) {
                    (None, None) => {}
                    (Some(a), Some(b)) => {
                        assert_eq!(a.neighbours, b.neighbours, "{g:?}");
                        for (x, y) in [
                            (a.u, b.u),
                            (a.v, b.v),
                            (a.w, b.w),
                            (a.p, b.p),
                            (a.rho, b.rho),
                        ] {
                            assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{g:?}: {x} {y}");
                        }
                    }
                    (a, b) => panic!("{g:?}: grid {a:?}, brute force {b:?}"),
                }
            }
        }
    }

    #[test]
    fn unknown_kernel_or_bad_h_gives_no_values() {
        let (p, kinds) = cloud(Dim::Two, 100, 0);
        let at = line([0.5, 0.0, 0.25], [0.5, 0.0, 0.25], 1);
        assert_eq!(interpolate(&p, &kinds, 4, 0.05, &at), vec![None]);
        assert_eq!(interpolate(&p, &kinds, 5, 0.0, &at), vec![None]);
        assert_eq!(interpolate(&p, &kinds, 5, f64::NAN, &at), vec![None]);
        assert!(interpolate(&p, &kinds, 5, 0.05, &at)[0].is_some());
        assert_eq!(surface_elevation(&p, &kinds, 4, 0.05, 0.5, 0.0), None);
    }

    #[test]
    fn points_file_with_names_comments_and_commas() {
        let g = parse_points(
            Path::new("g.txt"),
            "# gauges\n  0.5 0.1  # first\nmid, 0.6, 0.2\n\n0.7\t0.3\n",
        )
        .unwrap();
        let names: Vec<_> = g.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(names, ["g1", "mid", "g3"]);
        assert_eq!(g[1].pos, [0.6, 0.0, 0.2]);
        let g3 = parse_points(Path::new("g.txt"), "a 1 2 3\n").unwrap();
        assert_eq!(g3[0].pos, [1.0, 2.0, 3.0]);
        let e = parse_points(Path::new("g.txt"), "0.5 0.1\n0.5 0.1 0.2\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("g.txt:2:1: gauge 2 coordinates: expected 2 values like"),
            "{e}"
        );
        let e = parse_points(Path::new("g.txt"), "a 0.5 0.1\na 0.6 0.1\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("g.txt:2:1: gauge 'a' name"), "{e}");
        let e = parse_points(Path::new("g.txt"), "# none\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("g.txt: gauges"), "{e}");
        let e = parse_points(Path::new("g.txt"), "0.5 nan\n")
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "g.txt:1:5: gauge 1 z: expected a finite number, found 'nan'"
        );
    }

    #[test]
    fn line_and_plane_layouts() {
        let l = line([0.0, 0.0, 0.0], [1.0, 0.0, 2.0], 3);
        assert_eq!(l[1].pos, [0.5, 0.0, 1.0]);
        assert_eq!(l[2].name, "l3");
        assert_eq!(line([1.0; 3], [2.0; 3], 1)[0].pos, [1.0; 3]);
        assert!(line([0.0; 3], [1.0; 3], 0).is_empty());
        let p = plane([0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 3, 2);
        assert_eq!(p.len(), 6);
        assert_eq!(p[4].name, "p2_2");
        assert_eq!(p[4].pos, [0.5, 1.0, 0.0]);
    }
}
