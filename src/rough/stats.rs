//! `sphysics stats`: the rough-flume statistics of docs/rough-channel.md §6 and the
//! diagnostics of §8, from a run folder (INDAT with the rough-channel block, the PART frames,
//! DT and FLUME_FORCES).
//!
//! Axes are ours: x streamwise, y lateral (side walls at y = 0 and y = B), z vertical
//! (numerical bed at z = 0). The paper's vertical coordinate is our z and its lateral our y.
//!
//! * **Bins** of Δ × Δ in (y, z) spanning the periodic length (a streamwise average); a bin's
//!   value is the mean over every fluid particle in it and every frame in the window.
//! * **Stresses** (Pa): the modelled SPS stress ρ τ_xz (and τ_xy), evaluated on each saved frame
//!   with the run's own kernel and viscosity ([`crate::rough::frame::stress_snapshot`]); the
//!   viscous ρ ν0 (∂u/∂z + ∂w/∂x); the resolved Reynolds stress −ρ(⟨uw⟩ − ⟨u⟩⟨w⟩) about the
//!   bin mean. The "SPH shear stress" compared with the paper is SPS + viscous (§6.3).
//!   Beside it, a priori, the stock Smagorinsky SPS stress (C_s = 0.12, SPHysics' Δl) of the
//!   same frames' velocity gradients: what the stock closure would give on this flow.
//! * **Centreline** profile: particles with |y − B/2| ≤ Δ/2, z-bins from the bed.
//! * **Lateral bed shear**: the z-bin centred on the crest z = h_d, for every y-bin.
//! * **Maps**: U, V, W over U_max and τ over τ_b, averaged over the window and over its last
//!   `map_window` seconds (0.2 s, as in the paper's figures).
//! * **Bulk velocity** Ū(t) = Σ m u / Σ m from FLUME_FORCES, its mean and standard deviation
//!   over the window.
//! * **D1**: the time-averaged resistance (drag + force on the walls and bed) over the drive
//!   Σ m g_x; **D3**: the wall share of the resistance against the Yang & Lim division-line
//!   areas, 2A_w/A = H/(kB).
//! * **Secondary cells**: sign changes across the width of the mean vertical velocity W at
//!   mid-depth, smoothed over ±H/4, between stretches whose |W| reaches `w_min` U_max (so that
//!   noise without cross flow counts nothing), and the mean width of the up-/down-flow regions
//!   over H.

use std::path::{Path, PathBuf};

use crate::error::{Error, Location, Result};
use crate::io::dt::Dt;
use crate::io::flume_forces::FlumeForces;
use crate::io::indat::{Indat, RoughChannel};
use crate::io::part::Particles;
use crate::io::Dim;
use crate::post::frames::{self, FrameKind};
use crate::post::plot::{self, PlotSpec, Series, Style};
use crate::rough::frame::CutForce;
use crate::rough::mixing::KAPPA;
use crate::rough::roughness::{Roughness, Subregion};
use crate::solver::config::sps_constants;
use crate::solver::viscosity::sps_stress;

/// The default of [`StatsOptions::w_min`]: a secondary-flow region counts when its smoothed
/// mid-depth |W| reaches 0.5 % of U_max (the paper gives no amplitude).
pub const DEFAULT_W_MIN: f64 = 0.005;

/// What `sphysics stats` does.
#[derive(Debug, Clone)]
pub struct StatsOptions {
    /// The run folder.
    pub dir: PathBuf,
    /// Start of the averaging window (s).
    pub from: f64,
    /// End of the averaging window (s).
    pub to: f64,
    /// Bin size Δ (m); None = 5/3 dx.
    pub bin: Option<f64>,
    /// Length of the short map window at the end of the window (s).
    pub map_window: f64,
    /// The amplitude, over U_max, that the smoothed mid-depth W must reach on both sides of a
    /// sign change for it to count as a secondary-flow cell boundary (0 counts every change).
    pub w_min: f64,
    /// Output folder.
    pub out: PathBuf,
    /// Also draw the SVG plots.
    pub plots: bool,
}

/// Sums over the particles and frames falling in one bin.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Cell {
    /// Particle samples.
    pub n: f64,
    /// Σ u, v, w.
    pub u: [f64; 3],
    /// Σ u u, u w, v w, u v (for the Reynolds stresses).
    pub uu: f64,
    /// Σ u w.
    pub uw: f64,
    /// Σ u v.
    pub uv: f64,
    /// Σ p.
    pub p: f64,
    /// Σ ρ.
    pub rho: f64,
    /// Σ SPS τ_xz (Pa).
    pub sps_xz: f64,
    /// Σ SPS τ_xy (Pa).
    pub sps_xy: f64,
    /// Σ viscous τ_xz (Pa).
    pub visc_xz: f64,
    /// Σ viscous τ_xy (Pa).
    pub visc_xy: f64,
    /// Σ stock SPS τ_xz (Pa) on the same velocity gradients (a priori).
    pub stock_xz: f64,
}

/// The means of one bin.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CellMean {
    /// Samples.
    pub n: f64,
    /// U, V, W (m/s).
    pub u: [f64; 3],
    /// p (Pa).
    pub p: f64,
    /// SPS τ_xz, viscous τ_xz, Reynolds −ρ⟨u′w′⟩ (Pa).
    pub tau_xz: [f64; 3],
    /// SPS τ_xy, viscous τ_xy, Reynolds −ρ⟨u′v′⟩ (Pa).
    pub tau_xy: [f64; 3],
    /// ⟨u′u′⟩ (m²/s²).
    pub uu: f64,
    /// The stock Smagorinsky SPS τ_xz (Pa) the same velocity field would give (a priori).
    pub stock_xz: f64,
}

impl Cell {
    /// The bin means (all zero for an empty bin).
    pub fn mean(&self) -> CellMean {
        if self.n == 0.0 {
            return CellMean::default();
        }
        let n = self.n;
        let u = [self.u[0] / n, self.u[1] / n, self.u[2] / n];
        let rho = self.rho / n;
        CellMean {
            n,
            u,
            p: self.p / n,
            tau_xz: [
                self.sps_xz / n,
                self.visc_xz / n,
                -rho * (self.uw / n - u[0] * u[2]),
            ],
            tau_xy: [
                self.sps_xy / n,
                self.visc_xy / n,
                -rho * (self.uv / n - u[0] * u[1]),
            ],
            uu: self.uu / n - u[0] * u[0],
            stock_xz: self.stock_xz / n,
        }
    }
}

/// A regular grid of bins in (y, z).
#[derive(Debug, Clone, PartialEq)]
pub struct Bins {
    /// Lower edges of the first bin (y, z).
    pub origin: [f64; 2],
    /// Bin size (y, z).
    pub size: [f64; 2],
    /// Bins along y and z.
    pub count: [usize; 2],
    /// Cells, z-major: cell (iy, iz) at `iz * count[0] + iy`.
    pub cells: Vec<Cell>,
}

/// One fluid particle's sample.
#[derive(Debug, Clone, Copy)]
struct Sample {
    y: f64,
    z: f64,
    u: [f64; 3],
    p: f64,
    rho: f64,
    sps_xz: f64,
    sps_xy: f64,
    visc_xz: f64,
    visc_xy: f64,
    stock_xz: f64,
}

impl Bins {
    /// Empty bins.
    pub fn new(origin: [f64; 2], size: [f64; 2], count: [usize; 2]) -> Self {
        Self {
            origin,
            size,
            count,
            cells: vec![Cell::default(); count[0] * count[1]],
        }
    }

    /// Centre of bin (iy, iz).
    pub fn centre(&self, iy: usize, iz: usize) -> [f64; 2] {
        [
            self.origin[0] + (iy as f64 + 0.5) * self.size[0],
            self.origin[1] + (iz as f64 + 0.5) * self.size[1],
        ]
    }

    /// The cell of (iy, iz).
    pub fn cell(&self, iy: usize, iz: usize) -> &Cell {
        &self.cells[iz * self.count[0] + iy]
    }

    fn add(&mut self, s: &Sample) {
        let fy = (s.y - self.origin[0]) / self.size[0];
        let fz = (s.z - self.origin[1]) / self.size[1];
        if !(fy >= 0.0 && fz >= 0.0) {
            return;
        }
        let (iy, iz) = (fy as usize, fz as usize);
        if iy >= self.count[0] || iz >= self.count[1] {
            return;
        }
        let c = &mut self.cells[iz * self.count[0] + iy];
        c.n += 1.0;
        for k in 0..3 {
            c.u[k] += s.u[k];
        }
        c.uu += s.u[0] * s.u[0];
        c.uw += s.u[0] * s.u[2];
        c.uv += s.u[0] * s.u[1];
        c.p += s.p;
        c.rho += s.rho;
        c.sps_xz += s.sps_xz;
        c.sps_xy += s.sps_xy;
        c.visc_xz += s.visc_xz;
        c.visc_xy += s.visc_xy;
        c.stock_xz += s.stock_xz;
    }
}

/// The numbers of `compat/flume/REPORT.md` for one run.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct Summary {
    /// Window (s).
    pub window: [f64; 2],
    /// Frames averaged.
    pub frames: usize,
    /// Bin size (m).
    pub bin: f64,
    /// Fluid particles.
    pub fluid_particles: usize,
    /// Mean bulk velocity over the window (m/s).
    pub u_bulk: f64,
    /// Its standard deviation over the window, relative to the mean.
    pub u_bulk_std_rel: f64,
    /// Its drift over the window: the least-squares slope of Ū(t) (FLUME_FORCES rows) times
    /// the window's length, relative to the mean; negative when the flow decelerates. A
    /// stationary window has both this and `u_bulk_std_rel` near zero; a steady drift shows
    /// here with its sign, where the standard deviation only says that Ū moved.
    pub u_bulk_trend: f64,
    /// Ū over the window's first, middle and last third (interval-weighted FLUME_FORCES
    /// rows, m/s): an overshoot or a late drift that the linear fit averages away shows here.
    pub u_bulk_thirds: [f64; 3],
    /// D1 (resistance / drive − 1) over the same thirds: near zero in all three once the flow
    /// is in equilibrium.
    pub d1_thirds: [f64; 3],
    /// The steady Ū of the flume model reduced to one column at the run's dx, drag, ν and κ
    /// ([`crate::rough::column::Column::steady`]; no side walls): the equilibrium the model
    /// itself sets at this resolution, and the developed start's initial Ū. `None` without a
    /// drive down the slope.
    pub u_bulk_column: Option<f64>,
    /// Measured Ū (Table 1), 0 if unknown.
    pub u_bulk_measured: f64,
    /// (Ū − Ū_measured)/Ū_measured.
    pub u_bulk_error: Option<f64>,
    /// τ_b = ρ g (H − h_d) S0 (Pa).
    pub tau_b: f64,
    /// U_max: the largest bin-mean U of the section (m/s).
    pub u_max: f64,
    /// Centreline mean |U − U_log|/U_log over the bins above the crest.
    pub centreline_u_error: Option<f64>,
    /// Centreline mean |τ_SPS+visc − ρgS0(H − z)|/τ_b over the bins above the crest.
    pub centreline_tau_error: f64,
    /// The same with the total stress (SPS + viscous + Reynolds) (diagnostic D2).
    pub centreline_total_tau_error: f64,
    /// Centreline SPS+viscous stress at the crest bin over τ_b.
    pub crest_tau_over_tau_b: f64,
    /// A priori: the centreline τ error, as `centreline_tau_error`, had the stock Smagorinsky
    /// SPS (C_s = 0.12, SPHysics' Δl) stood in for the case's SPS on the same velocity field.
    pub centreline_stock_tau_error: f64,
    /// A priori: the stock SPS + viscous stress at the crest bin over τ_b, on the same field.
    pub crest_stock_tau_over_tau_b: f64,
    /// Lateral bed shear at the crest: peak, mean and wall-bin values over τ_b.
    pub bed_shear_peak: f64,
    /// Mean over the width.
    pub bed_shear_mean: f64,
    /// Mean of the two bins next to the walls.
    pub bed_shear_wall: f64,
    /// Sign changes of the mean vertical velocity W across the width at mid-depth (W
    /// smoothed over ±H/4), between stretches whose |W| reaches `secondary_w_min` U_max.
    pub secondary_sign_changes: usize,
    /// Mean width of the up-/down-flow regions between them, in units of H.
    pub secondary_spacing_over_h: Option<f64>,
    /// The amplitude a region's smoothed W must reach to count, over U_max.
    pub secondary_w_min: f64,
    /// Drive Σ m g_x averaged over the window (N).
    pub drive: f64,
    /// Resistance: drag + reactions (N).
    pub resistance: f64,
    /// D1 = resistance / drive − 1.
    pub d1: f64,
    /// The momentum change over the window relative to the drive impulse,
    /// ΔP / (drive · Δt).
    pub momentum_change: f64,
    /// Drag share of the resistance.
    pub drag_share: f64,
    /// D3: wall-subregion share of the resistance (drag on wall-subregion fluid plus the
    /// force on the side walls).
    pub wall_share: f64,
    /// Yang & Lim's wall share 2A_w/A = H/(kB).
    pub wall_share_yang_lim: f64,
    /// Bed drag averaged over the window from FLUME_FORCES (N).
    pub bed_drag: f64,
    /// The bed drag recomputed from each frame's particles, averaged over the frames (N).
    pub bed_drag_frames: f64,
    /// Share of the first layer (fluid below 1.5 dx) that has sunk below 0.8 dx, averaged
    /// over the frames: the DBC bed letting the layer down into the roughness layer.
    pub sunk_share: f64,
    /// The same at the last frame.
    pub sunk_share_last: f64,
    /// The sunk particles' share of the recomputed bed drag, averaged over the frames.
    pub sunk_drag_share: f64,
    /// Share of the fluid whose nearest fluid neighbour is closer than 0.8 dx, averaged over
    /// the frames: particle pairing (0 on the initial lattice).
    pub paired_share: f64,
    /// The same at the last frame.
    pub paired_share_last: f64,
    /// Median nearest-fluid-neighbour distance over dx, averaged over the frames (1 on the
    /// initial lattice).
    pub nearest_median_over_dx: f64,
    /// The streamwise force of the fluid on the bed by pair term — pressure, laminar, SPS
    /// ([`crate::rough::frame::boundary_force_split`]) — averaged over the frames (N).
    pub bed_force_terms: [f64; 3],
    /// The same on the side walls (N).
    pub wall_force_terms: [f64; 3],
    /// Pressure of the top bed layer (z = 0, between the walls): mean and standard deviation
    /// over its particles, averaged over the frames (Pa). Hydrostatic: ρ0 g H, no spread.
    pub bed_pressure: [f64; 2],
    /// The streamwise force across horizontal cuts between the fluid layers
    /// ([`crate::rough::frame::layer_force_split`]), averaged over the frames.
    pub cuts: Vec<CutForce>,
}

/// Particle spacing summed over the frames: the pairing diagnostic.
#[derive(Debug, Default)]
struct Spacing {
    frames: f64,
    paired: f64,
    paired_last: f64,
    median: f64,
}

impl Spacing {
    /// A fluid particle counts as paired when its nearest fluid neighbour is closer than
    /// this many dx.
    const PAIRED: f64 = 0.8;

    /// Adds one frame: the nearest-fluid-neighbour distances of its fluid particles.
    fn add(&mut self, nearest: &[f64], dx: f64, last: bool) {
        let n = nearest.len().max(1) as f64;
        let paired = nearest.iter().filter(|&&r| r < Self::PAIRED * dx).count() as f64 / n;
        let mut finite: Vec<f64> = nearest.iter().copied().filter(|r| r.is_finite()).collect();
        finite.sort_by(f64::total_cmp);
        let median = finite.get(finite.len() / 2).map_or(f64::NAN, |r| r / dx);
        self.frames += 1.0;
        self.paired += paired;
        self.median += median;
        if last {
            self.paired_last = paired;
        }
    }
}

/// One frame's near-bed sums.
#[derive(Debug, Default)]
struct NearBedFrame {
    /// Fluid particles of the first layer (below 1.5 dx).
    layer: f64,
    /// Those of them below 0.8 dx.
    sunk: f64,
    /// Bed drag on the fluid (N).
    drag: f64,
    /// The part of it on the sunk particles (N).
    sunk_drag: f64,
}

/// The near-bed diagnostic summed over the frames.
#[derive(Debug, Default)]
struct NearBed {
    frames: f64,
    share: f64,
    share_last: f64,
    bed_drag: f64,
    drag_share: f64,
}

impl NearBed {
    /// The first layer: fluid below this many dx.
    const LAYER: f64 = 1.5;
    /// A fluid particle of the first layer counts as sunk below this many dx.
    const SUNK: f64 = 0.8;

    /// Adds one frame.
    fn add(&mut self, f: &NearBedFrame, last: bool) {
        let share = f.sunk / f.layer.max(1.0);
        self.frames += 1.0;
        self.share += share;
        if last {
            self.share_last = share;
        }
        self.bed_drag += f.drag;
        if f.drag > 0.0 {
            self.drag_share += f.sunk_drag / f.drag;
        }
    }
}

/// Everything `stats` computes.
#[derive(Debug, Clone)]
pub struct FlumeStats {
    /// The run's rough-channel block.
    pub rough: RoughChannel,
    /// ρ0.
    pub rho0: f64,
    /// The section over the window.
    pub section: Bins,
    /// The section over the last `map_window` seconds.
    pub map: Bins,
    /// The centreline column.
    pub centre: Bins,
    /// The crest row.
    pub crest: Bins,
    /// (t, Ū) for every FLUME_FORCES row.
    pub bulk: Vec<(f64, f64)>,
    /// The scalar results.
    pub summary: Summary,
}

/// The rough log law U = (u*/κ) ln(30 z/k_s) with the measured u* and k_s, z from the
/// numerical bed (§6.9); None where it is undefined (unknown u* or k_s, or z ≤ k_s/30).
fn log_law(r: &RoughChannel, z: f64) -> Option<f64> {
    (r.u_star > 0.0 && r.k_s > 0.0 && z > r.k_s / 30.0)
        .then(|| r.u_star / KAPPA * (30.0 * z / r.k_s).ln())
}

/// The analytical total shear stress ρ0 g S0 (H − z) (Pa).
fn tau_line(r: &RoughChannel, rho0: f64, z: f64) -> f64 {
    rho0 * r.g() * r.slope * (r.depth - z)
}

fn stats_error(dir: &Path, what: &str, expected: &str, found: String) -> Error {
    Error::parse(Location::new(dir.join("INDAT"), 0), what, expected, found)
}

/// Computes the statistics of the run in `o.dir`.
pub fn compute(o: &StatsOptions) -> Result<FlumeStats> {
    let dir = &o.dir;
    let indat_path = dir.join("INDAT");
    let d = Indat::read(&indat_path)?;
    if d.dim() != Dim::Three {
        return Err(stats_error(
            dir,
            "INDAT",
            "a 3D flume run",
            "a 2D case".into(),
        ));
    }
    let rough = d.rough_channel(&indat_path)?.ok_or_else(|| {
        stats_error(
            dir,
            "INDAT records after 53",
            "the rough-channel block (a flume case)",
            "none".into(),
        )
    })?;
    if o.to.is_nan() || o.from.is_nan() || o.to <= o.from {
        return Err(Error::parse(
            Location::new(dir, 0),
            "--from/--to",
            "a window with to > from",
            format!("{} to {}", o.from, o.to),
        ));
    }
    if !(o.w_min >= 0.0 && o.w_min.is_finite()) {
        return Err(Error::parse(
            Location::new(dir, 0),
            "--w-min",
            "a finite amplitude ≥ 0 (a fraction of U_max)",
            o.w_min.to_string(),
        ));
    }
    let rho0 = f64::from(d.rho0);
    let nu = f64::from(d.viscos_val);
    // The stock Smagorinsky SPS of the same case, evaluated a priori on the frames' gradients.
    let (stock_smag, stock_blin) = sps_constants([d.dx, d.dy, d.dz], Dim::Three);
    let (width, depth) = (rough.width, rough.depth);
    let bin = o.bin.unwrap_or(5.0 / 3.0 * d.dx);
    if !(bin > 0.0 && bin.is_finite()) {
        return Err(Error::parse(
            Location::new(dir, 0),
            "--bin",
            "a positive bin size",
            bin.to_string(),
        ));
    }
    let ny = ((width / bin).round() as usize).max(1);
    let nz = ((depth / bin).ceil() as usize + 2).max(1);
    let by = width / ny as f64;
    let mut section = Bins::new([0.0, 0.0], [by, bin], [ny, nz]);
    let mut map = section.clone();
    let mut centre = Bins::new([0.5 * width - 0.5 * bin, 0.0], [bin, bin], [1, nz]);
    let mut crest = Bins::new([0.0, rough.h_d - 0.5 * bin], [by, bin], [ny, 1]);
    // Frames in the window, with their DT times.
    let mut fr = frames::list(dir)?;
    let dt_path = dir.join("DT");
    if dt_path.is_file() {
        frames::assign_times(&mut fr, &Dt::read(&dt_path)?, Some(&d));
    }
    let eps = 1e-6;
    let chosen: Vec<_> = fr
        .iter()
        .filter(|f| f.kind == FrameKind::Part)
        .filter_map(|f| f.time.map(|t| (t, f)))
        .filter(|(t, _)| *t >= o.from - eps && *t <= o.to + eps)
        .collect();
    if chosen.is_empty() {
        return Err(Error::parse(
            Location::new(dir, 0),
            "PART frames",
            format!(
                "at least one PART frame with its DT time in {}–{} s",
                o.from, o.to
            ),
            format!("{} frames, none in the window", fr.len()),
        ));
    }
    let t_last = chosen.iter().map(|c| c.0).fold(f64::MIN, f64::max);
    let mut fluid_particles = 0;
    let roughness = Roughness::of(&rough, d.dx);
    let mut near = NearBed::default();
    let mut pairing = Spacing::default();
    let (mut bed_terms, mut wall_terms, mut bed_p) = ([0.0; 3], [0.0; 3], [0.0; 2]);
    // Cuts halfway between the lattice's fluid layers.
    let cut_z = crate::rough::frame::layer_cuts(rough.depth, d.dx);
    let mut cuts: Vec<CutForce> = cut_z
        .iter()
        .map(|&z| CutForce {
            z,
            z_over_dx: z / d.dx,
            ..CutForce::default()
        })
        .collect();
    for (t, f) in &chosen {
        let parts = Particles::read(&f.path, Some(Dim::Three))?;
        let eval = crate::rough::frame::SavedFrame::<3>::new(&d, dir, &parts)?;
        let snap = eval.stress_snapshot();
        let s = &snap.state;
        fluid_particles = s.len() - s.nb;
        pairing.add(&snap.nearest[s.nb..], d.dx, *t >= t_last - eps);
        let in_map = *t >= t_last - o.map_window - eps;
        let mut frame = NearBedFrame::default();
        for a in s.nb..s.len() {
            let (x, v) = (s.x[a], s.v[a]);
            // The first layer and the part of it that has sunk towards the bed, with their
            // bed drag recomputed from the frame.
            let sunk = x[2] < NearBed::SUNK * d.dx;
            if x[2] < NearBed::LAYER * d.dx {
                frame.layer += 1.0;
                if sunk {
                    frame.sunk += 1.0;
                }
            }
            if let Some(rg) = &roughness {
                let (acc, region) = rg.acceleration(x[0], x[1], x[2], [v[0], v[1], v[2]], width);
                if region == Subregion::Bed {
                    let fx = -s.m[a] * acc[0];
                    frame.drag += fx;
                    if sunk {
                        frame.sunk_drag += fx;
                    }
                }
            }
            let (g, tau) = (&snap.grad[a], &snap.tau[a]);
            let rho = s.rho[a];
            let smp = Sample {
                y: x[1],
                z: x[2],
                u: [v[0], v[1], v[2]],
                p: s.p[a],
                rho,
                sps_xz: rho * tau[(0, 2)],
                sps_xy: rho * tau[(0, 1)],
                visc_xz: rho * nu * (g[(0, 2)] + g[(2, 0)]),
                visc_xy: rho * nu * (g[(0, 1)] + g[(1, 0)]),
                stock_xz: rho * sps_stress(g, stock_smag, stock_blin)[(0, 2)],
            };
            section.add(&smp);
            centre.add(&smp);
            crest.add(&smp);
            if in_map {
                map.add(&smp);
            }
        }
        near.add(&frame, *t >= t_last - eps);
        // The force on the bed by pair term, and the spread of the top bed layer's pressure.
        if let Some((sp, cf)) = eval.force_split(&cut_z)? {
            for k in 0..3 {
                bed_terms[k] += sp.bed[k];
                wall_terms[k] += sp.wall[k];
            }
            for (c, f) in cuts.iter_mut().zip(&cf) {
                for (t, v) in c.terms.iter_mut().zip(&f.terms) {
                    *t += v;
                }
                c.drive_above += f.drive_above;
            }
        }
        let top: Vec<f64> = (0..s.nb)
            .filter(|&a| {
                s.x[a][2].abs() < 0.5 * d.dx
                    && s.x[a][1] > 0.5 * d.dx
                    && s.x[a][1] < width - 0.5 * d.dx
            })
            .map(|a| s.p[a])
            .collect();
        if !top.is_empty() {
            let n = top.len() as f64;
            let mean = top.iter().sum::<f64>() / n;
            let var = top.iter().map(|p| (p - mean) * (p - mean)).sum::<f64>() / n;
            bed_p[0] += mean;
            bed_p[1] += var.sqrt();
        }
    }
    let nf = chosen.len() as f64;
    let bed_terms = bed_terms.map(|v| v / nf);
    let wall_terms = wall_terms.map(|v| v / nf);
    let bed_p = bed_p.map(|v| v / nf);
    for c in &mut cuts {
        c.terms = c.terms.map(|v| v / nf);
        c.drive_above /= nf;
    }
    // Bulk velocity and the force balance.
    let ff_path = dir.join("FLUME_FORCES");
    let ff = FlumeForces::read(&ff_path)?;
    let bulk: Vec<(f64, f64)> = ff
        .rows
        .iter()
        .filter(|r| r.mass > 0.0)
        .map(|r| (r.time, r.px / r.mass))
        .collect();
    let win: Vec<_> = ff
        .rows
        .iter()
        .filter(|r| r.time > o.from + eps && r.time <= o.to + eps && r.interval > 0.0)
        .collect();
    if win.is_empty() {
        return Err(Error::parse(
            Location::new(&ff_path, 0),
            "FLUME_FORCES rows",
            format!("rows in {}–{} s", o.from, o.to),
            format!("{} rows, none in the window", ff.rows.len()),
        ));
    }
    let tw: f64 = win.iter().map(|r| r.interval).sum();
    let avg = |f: &dyn Fn(&crate::io::flume_forces::FlumeRow) -> f64| {
        win.iter().map(|r| f(r) * r.interval).sum::<f64>() / tw
    };
    let drive = avg(&|r| r.drive);
    let resistance = avg(&|r| r.resistance());
    let drag = avg(&|r| r.drag_bed + r.drag_wall);
    let bed_drag = avg(&|r| r.drag_bed);
    let wall = avg(&|r| r.drag_wall + r.react_wall);
    let ub: Vec<f64> = win.iter().map(|r| r.px / r.mass).collect();
    let u_mean = ub.iter().sum::<f64>() / ub.len() as f64;
    let u_std = (ub.iter().map(|u| (u - u_mean).powi(2)).sum::<f64>() / ub.len() as f64).sqrt();
    let tb: Vec<f64> = win.iter().map(|r| r.time).collect();
    let u_trend = linear_slope(&tb, &ub) * (o.to - o.from) / u_mean.abs().max(1e-30);
    let u_thirds = thirds(&win, o.from, o.to, |r| r.px / r.mass);
    let resistance_thirds = thirds(&win, o.from, o.to, |r| r.resistance());
    let drive_thirds = thirds(&win, o.from, o.to, |r| r.drive);
    let d1_thirds: [f64; 3] =
        std::array::from_fn(|k| resistance_thirds[k] / drive_thirds[k].abs().max(1e-300) - 1.0);
    // Momentum at the window's start: the last row at or before `from` (or the first row).
    let p_start = ff
        .rows
        .iter()
        .rev()
        .find(|r| r.time <= o.from + eps)
        .or(ff.rows.first())
        .map_or(0.0, |r| r.px);
    let p_end = win.last().map_or(0.0, |r| r.px);
    let tau_b = rough.tau_b(rho0);
    // Centreline errors above the crest.
    let (mut eu, mut nu_, mut et, mut ett, mut nt) = (0.0, 0, 0.0, 0.0, 0);
    let (mut crest_tau, mut crest_stock, mut es) = (f64::NAN, f64::NAN, 0.0);
    for iz in 0..centre.count[1] {
        let z = centre.centre(0, iz)[1];
        let m = centre.cell(0, iz).mean();
        if m.n == 0.0 || z < rough.h_d || z > depth {
            continue;
        }
        if crest_tau.is_nan() {
            crest_tau = (m.tau_xz[0] + m.tau_xz[1]) / tau_b;
            crest_stock = (m.stock_xz + m.tau_xz[1]) / tau_b;
        }
        if let Some(ul) = log_law(&rough, z) {
            eu += (m.u[0] - ul).abs() / ul;
            nu_ += 1;
        }
        let line = tau_line(&rough, rho0, z);
        et += (m.tau_xz[0] + m.tau_xz[1] - line).abs() / tau_b;
        ett += (m.tau_xz.iter().sum::<f64>() - line).abs() / tau_b;
        es += (m.stock_xz + m.tau_xz[1] - line).abs() / tau_b;
        nt += 1;
    }
    // Lateral bed shear at the crest.
    let shear: Vec<f64> = (0..crest.count[0])
        .map(|iy| {
            let m = crest.cell(iy, 0).mean();
            (m.tau_xz[0] + m.tau_xz[1]) / tau_b
        })
        .collect();
    let peak = shear.iter().cloned().fold(f64::MIN, f64::max);
    let mean_shear = shear.iter().sum::<f64>() / shear.len() as f64;
    let wall_shear = 0.5 * (shear[0] + shear[shear.len() - 1]);
    // U_max and the secondary-flow regions at mid-depth.
    let u_max = section
        .cells
        .iter()
        .map(|c| c.mean())
        .filter(|m| m.n > 0.0)
        .map(|m| m.u[0])
        .fold(0.0, f64::max);
    let iz_mid = (((0.5 * depth) / bin) as usize).min(nz - 1);
    let w_mid: Vec<f64> = (0..ny)
        .filter_map(|iy| {
            let m = section.cell(iy, iz_mid).mean();
            (m.n > 0.0).then_some(m.u[2])
        })
        .collect();
    // Smoothed over ±H/4 and thresholded at w_min U_max so that particle noise does not
    // count as cells.
    let half = ((0.25 * depth / by).round() as usize).max(1);
    let cells = SecondaryCells::of(&w_mid, half, o.w_min * u_max);
    let spacing = cells.spacing().map(|s| s * by / depth);
    let k = if rough.k > 0.0 { rough.k } else { 1.0 };
    let summary = Summary {
        window: [o.from, o.to],
        frames: chosen.len(),
        bin,
        fluid_particles,
        u_bulk: u_mean,
        u_bulk_std_rel: u_std / u_mean.abs().max(1e-30),
        u_bulk_trend: u_trend,
        u_bulk_thirds: u_thirds,
        d1_thirds,
        u_bulk_column: crate::rough::column::Column::of_run(&d, &rough)
            .steady()
            .map(|e| e.u_bulk),
        u_bulk_measured: rough.u_bulk,
        u_bulk_error: (rough.u_bulk > 0.0).then(|| (u_mean - rough.u_bulk) / rough.u_bulk),
        tau_b,
        u_max,
        centreline_u_error: (nu_ > 0).then(|| eu / nu_ as f64),
        centreline_tau_error: et / nt.max(1) as f64,
        centreline_total_tau_error: ett / nt.max(1) as f64,
        crest_tau_over_tau_b: crest_tau,
        centreline_stock_tau_error: es / nt.max(1) as f64,
        crest_stock_tau_over_tau_b: crest_stock,
        bed_shear_peak: peak,
        bed_shear_mean: mean_shear,
        bed_shear_wall: wall_shear,
        secondary_sign_changes: cells.crossings.len(),
        secondary_spacing_over_h: spacing,
        secondary_w_min: o.w_min,
        drive,
        resistance,
        d1: resistance / drive - 1.0,
        momentum_change: (p_end - p_start) / (drive * tw),
        drag_share: drag / resistance,
        wall_share: wall / resistance,
        wall_share_yang_lim: depth / (k * width),
        bed_drag,
        bed_drag_frames: near.bed_drag / near.frames.max(1.0),
        sunk_share: near.share / near.frames.max(1.0),
        sunk_share_last: near.share_last,
        sunk_drag_share: near.drag_share / near.frames.max(1.0),
        paired_share: pairing.paired / pairing.frames.max(1.0),
        paired_share_last: pairing.paired_last,
        nearest_median_over_dx: pairing.median / pairing.frames.max(1.0),
        bed_force_terms: bed_terms,
        wall_force_terms: wall_terms,
        bed_pressure: bed_p,
        cuts,
    };
    Ok(FlumeStats {
        rough,
        rho0,
        section,
        map,
        centre,
        crest,
        bulk,
        summary,
    })
}

fn fmt(x: f64) -> String {
    format!("{x:.6e}")
}

impl FlumeStats {
    /// ŷ = (z − y0)/(H − y0), the paper's plot coordinate.
    pub fn y_hat(&self, z: f64) -> f64 {
        let hw = self.rough.depth - self.rough.datum;
        (z - self.rough.datum) / hw
    }

    fn section_csv(&self, b: &Bins) -> String {
        let tb = self.summary.tau_b;
        let um = self.summary.u_max.max(1e-30);
        let mut s = String::from(
            "y,z,n,U,V,W,p,tau_sps_xz,tau_visc_xz,tau_reynolds_xz,tau_sps_xy,tau_visc_xy,\
             tau_reynolds_xy,U_over_Umax,V_over_Umax,W_over_Umax,tau_over_tau_b\n",
        );
        for iz in 0..b.count[1] {
            for iy in 0..b.count[0] {
                let [y, z] = b.centre(iy, iz);
                let m = b.cell(iy, iz).mean();
                if m.n == 0.0 {
                    continue;
                }
                let row = [
                    y,
                    z,
                    m.n,
                    m.u[0],
                    m.u[1],
                    m.u[2],
                    m.p,
                    m.tau_xz[0],
                    m.tau_xz[1],
                    m.tau_xz[2],
                    m.tau_xy[0],
                    m.tau_xy[1],
                    m.tau_xy[2],
                    m.u[0] / um,
                    m.u[1] / um,
                    m.u[2] / um,
                    (m.tau_xz[0] + m.tau_xz[1]) / tb,
                ];
                s.push_str(&row.map(fmt).join(","));
                s.push('\n');
            }
        }
        s
    }

    /// The centreline rows: z, ŷ, U, U_log, SPS, viscous, Reynolds, total and analytical
    /// stress over τ_b, and the stock SPS stress over τ_b on the same field (a priori).
    pub fn centreline_rows(&self) -> Vec<[f64; 10]> {
        let r = &self.rough;
        let tb = self.summary.tau_b;
        (0..self.centre.count[1])
            .filter_map(|iz| {
                let z = self.centre.centre(0, iz)[1];
                let m = self.centre.cell(0, iz).mean();
                (m.n > 0.0 && z <= r.depth).then(|| {
                    let ul = log_law(r, z).unwrap_or(f64::NAN);
                    let line = if z >= r.h_d {
                        tau_line(r, self.rho0, z) / tb
                    } else {
                        f64::NAN
                    };
                    [
                        z,
                        self.y_hat(z),
                        m.u[0],
                        ul,
                        m.tau_xz[0] / tb,
                        m.tau_xz[1] / tb,
                        m.tau_xz[2] / tb,
                        m.tau_xz.iter().sum::<f64>() / tb,
                        line,
                        m.stock_xz / tb,
                    ]
                })
            })
            .collect()
    }

    /// Writes the CSV tables, `summary.json`, `summary.md` and (with `plots`) the SVG plots
    /// into `out`; returns the files written.
    pub fn write(&self, out: &Path, plots: bool) -> Result<Vec<PathBuf>> {
        std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
        let mut files = Vec::new();
        let mut put = |name: &str, text: String| -> Result<()> {
            let p = out.join(name);
            std::fs::write(&p, text).map_err(|e| Error::io(&p, e))?;
            files.push(p);
            Ok(())
        };
        put("section.csv", self.section_csv(&self.section))?;
        put("section_map.csv", self.section_csv(&self.map))?;
        let mut c = String::from(
            "z,y_hat,U,U_loglaw,tau_sps_over_tau_b,tau_visc_over_tau_b,tau_reynolds_over_tau_b,\
             tau_total_over_tau_b,tau_analytic_over_tau_b,tau_stock_sps_over_tau_b\n",
        );
        for r in self.centreline_rows() {
            c.push_str(&r.map(fmt).join(","));
            c.push('\n');
        }
        put("centreline.csv", c)?;
        let mut b = String::from("y,y_over_B,tau_over_tau_b\n");
        for (y, t) in self.bed_shear() {
            b.push_str(&format!(
                "{},{},{}\n",
                fmt(y),
                fmt(y / self.rough.width),
                fmt(t)
            ));
        }
        put("bed_shear.csv", b)?;
        let mut u = String::from("time,U_bulk\n");
        for (t, v) in &self.bulk {
            u.push_str(&format!("{},{}\n", fmt(*t), fmt(*v)));
        }
        put("bulk.csv", u)?;
        let json = serde_json::to_string_pretty(&self.summary).expect("plain numbers");
        put("summary.json", json + "\n")?;
        put("summary.md", self.summary_markdown())?;
        if plots {
            files.extend(self.plots(out)?);
        }
        Ok(files)
    }

    /// (y, τ/τ_b) of the crest row.
    pub fn bed_shear(&self) -> Vec<(f64, f64)> {
        (0..self.crest.count[0])
            .filter_map(|iy| {
                let m = self.crest.cell(iy, 0).mean();
                (m.n > 0.0).then(|| {
                    (
                        self.crest.centre(iy, 0)[0],
                        (m.tau_xz[0] + m.tau_xz[1]) / self.summary.tau_b,
                    )
                })
            })
            .collect()
    }

    /// The summary as a Markdown table.
    pub fn summary_markdown(&self) -> String {
        let s = &self.summary;
        let pct = |x: f64| format!("{:+.1} %", 100.0 * x);
        let opt = |x: Option<f64>| x.map_or("—".to_string(), |v| format!("{:.1} %", 100.0 * v));
        let mut t = String::from("| quantity | value |\n|---|---|\n");
        let mut row = |k: &str, v: String| t.push_str(&format!("| {k} | {v} |\n"));
        row(
            "window (s), frames",
            format!("{}–{}, {}", s.window[0], s.window[1], s.frames),
        );
        row("fluid particles", s.fluid_particles.to_string());
        row("bin Δ (mm)", format!("{:.2}", 1e3 * s.bin));
        row(
            "bulk velocity Ū (m/s)",
            format!("{:.4} (measured {:.2})", s.u_bulk, s.u_bulk_measured),
        );
        row("Ū error vs Table 1", s.u_bulk_error.map_or("—".into(), pct));
        row("Ū std / mean over the window", pct(s.u_bulk_std_rel));
        row(
            "Ū drift over the window (linear fit × window / mean)",
            pct(s.u_bulk_trend),
        );
        row(
            "Ū over the window's thirds (m/s); D1 over the thirds",
            format!(
                "{:.4} / {:.4} / {:.4}; {} / {} / {}",
                s.u_bulk_thirds[0],
                s.u_bulk_thirds[1],
                s.u_bulk_thirds[2],
                pct(s.d1_thirds[0]),
                pct(s.d1_thirds[1]),
                pct(s.d1_thirds[2])
            ),
        );
        row(
            "one-column model's steady Ū at this dx (no side walls; m/s)",
            s.u_bulk_column.map_or("—".into(), |u| format!("{u:.4}")),
        );
        row("U_max (m/s)", format!("{:.4}", s.u_max));
        row("τ_b (Pa)", format!("{:.3}", s.tau_b));
        row(
            "centreline U error vs log law (above the crest)",
            opt(s.centreline_u_error),
        );
        row(
            "centreline τ error, SPS + viscous (% of τ_b)",
            format!("{:.1} %", 100.0 * s.centreline_tau_error),
        );
        row(
            "centreline τ error, total incl. resolved (D2)",
            format!("{:.1} %", 100.0 * s.centreline_total_tau_error),
        );
        row(
            "SPS + viscous τ at the crest / τ_b",
            format!("{:.3}", s.crest_tau_over_tau_b),
        );
        row(
            "a priori, stock SPS on this velocity field: centreline τ error (% of τ_b), crest τ / τ_b",
            format!(
                "{:.1} %, {:.3}",
                100.0 * s.centreline_stock_tau_error,
                s.crest_stock_tau_over_tau_b
            ),
        );
        row(
            "bed shear at the crest: peak / mean / walls (× τ_b)",
            format!(
                "{:.3} / {:.3} / {:.3}",
                s.bed_shear_peak, s.bed_shear_mean, s.bed_shear_wall
            ),
        );
        row(
            "secondary flow: W sign changes at mid-depth, region width / H",
            format!(
                "{}, {} (regions with |W| ≥ {} U_max)",
                s.secondary_sign_changes,
                s.secondary_spacing_over_h
                    .map_or("—".into(), |v| format!("{v:.2}")),
                s.secondary_w_min
            ),
        );
        row(
            "D1: resistance / drive − 1",
            format!("{} (drive {:.4e} N)", pct(s.d1), s.drive),
        );
        row("momentum change ΔP/(drive·Δt)", pct(s.momentum_change));
        row("drag share of the resistance", pct(s.drag_share));
        row(
            "bed drag: FLUME_FORCES / recomputed on the frames (N)",
            format!("{:.4e} / {:.4e}", s.bed_drag, s.bed_drag_frames),
        );
        row(
            "first layer below 0.8 dx: share (mean / last frame), its share of the bed drag",
            format!(
                "{:.1} % / {:.1} %, {:.1} %",
                100.0 * s.sunk_share,
                100.0 * s.sunk_share_last,
                100.0 * s.sunk_drag_share
            ),
        );
        row(
            "pairing: fluid with its nearest fluid neighbour below 0.8 dx (mean / last frame), median nearest distance",
            format!(
                "{:.1} % / {:.1} %, {:.3} dx",
                100.0 * s.paired_share,
                100.0 * s.paired_share_last,
                s.nearest_median_over_dx
            ),
        );
        row(
            "force on the bed by pair term: pressure / laminar / SPS (N)",
            format!(
                "{:.4e} / {:.4e} / {:.4e}",
                s.bed_force_terms[0], s.bed_force_terms[1], s.bed_force_terms[2]
            ),
        );
        row(
            "force on the side walls by pair term: pressure / laminar / SPS (N)",
            format!(
                "{:.4e} / {:.4e} / {:.4e}",
                s.wall_force_terms[0], s.wall_force_terms[1], s.wall_force_terms[2]
            ),
        );
        row(
            "top bed layer pressure: mean ± spread (Pa)",
            format!("{:.0} ± {:.0}", s.bed_pressure[0], s.bed_pressure[1]),
        );
        for c in &s.cuts {
            row(
                &format!(
                    "force across z = {:.1} dx: pressure / laminar / SPS, total / drive above (N)",
                    c.z_over_dx
                ),
                format!(
                    "{:.4e} / {:.4e} / {:.4e}, {:.4e} / {:.4e}",
                    c.terms[0],
                    c.terms[1],
                    c.terms[2],
                    c.terms.iter().sum::<f64>(),
                    c.drive_above
                ),
            );
        }
        row(
            "D3: wall share of the resistance (Yang–Lim H/(kB))",
            format!(
                "{:.1} % ({:.1} %)",
                100.0 * s.wall_share,
                100.0 * s.wall_share_yang_lim
            ),
        );
        t
    }

    fn grid(&self, b: &Bins, f: &dyn Fn(&CellMean) -> f64) -> plot::Grid {
        let (ny, nz) = (b.count[0], b.count[1]);
        plot::Grid {
            x_edges: (0..=ny)
                .map(|i| (b.origin[0] + i as f64 * b.size[0]) / self.rough.width)
                .collect(),
            y_edges: (0..=nz)
                .map(|j| self.y_hat(b.origin[1] + j as f64 * b.size[1]))
                .collect(),
            values: (0..nz)
                .flat_map(|iz| (0..ny).map(move |iy| (iy, iz)))
                .map(|(iy, iz)| {
                    let m = b.cell(iy, iz).mean();
                    if m.n > 0.0 {
                        f(&m)
                    } else {
                        f64::NAN
                    }
                })
                .collect(),
        }
    }

    fn plots(&self, out: &Path) -> Result<Vec<PathBuf>> {
        let mut files = Vec::new();
        let rows = self.centreline_rows();
        let col = |k: usize| -> Vec<(f64, f64)> {
            rows.iter()
                .filter(|r| r[k].is_finite())
                .map(|r| (r[k], r[1]))
                .collect()
        };
        let p = out.join("centreline_U.svg");
        plot::write_svg(
            &p,
            &PlotSpec {
                title: "Centreline velocity (t-averaged over the window)".into(),
                x_label: "U (m/s)".into(),
                y_label: "ŷ = (z − y0)/h_w".into(),
                ..Default::default()
            },
            &[
                Series::new("SPH", col(2), Style::Markers),
                Series::new("log law (Table 1 u*, k_s)", col(3), Style::Dashed),
            ],
        )?;
        files.push(p);
        // Column k plus the viscous stress (column 5), against ŷ.
        let plus_viscous = |k: usize| -> Vec<(f64, f64)> {
            col(k)
                .iter()
                .zip(col(5))
                .map(|(a, b)| (a.0 + b.0, a.1))
                .collect()
        };
        let p = out.join("centreline_tau.svg");
        plot::write_svg(
            &p,
            &PlotSpec {
                title: "Centreline shear stress / τ_b".into(),
                x_label: "τ / τ_b".into(),
                y_label: "ŷ".into(),
                ..Default::default()
            },
            &[
                Series::new("SPS + viscous", plus_viscous(4), Style::Markers),
                Series::new("total (with resolved −ρu′w′)", col(7), Style::Line),
                Series::new(
                    "stock SPS + viscous, same field (a priori)",
                    plus_viscous(9),
                    Style::Line,
                ),
                Series::new("ρ g S0 (H − z)", col(8), Style::Dashed),
            ],
        )?;
        files.push(p);
        let p = out.join("bed_shear.svg");
        let bs: Vec<(f64, f64)> = self
            .bed_shear()
            .into_iter()
            .map(|(y, t)| (y / self.rough.width, t))
            .collect();
        plot::write_svg(
            &p,
            &PlotSpec {
                title: "Lateral bed shear at the crest (SPS + viscous)".into(),
                x_label: "y / B".into(),
                y_label: "τ / τ_b".into(),
                ..Default::default()
            },
            &[
                Series::new("SPH", bs, Style::Line),
                Series::new("τ_b", vec![(0.0, 1.0), (1.0, 1.0)], Style::Dashed),
            ],
        )?;
        files.push(p);
        let p = out.join("bulk.svg");
        let mut series = vec![Series::new("Ū(t) = Σmu/Σm", self.bulk.clone(), Style::Line)];
        if self.rough.u_bulk > 0.0 {
            let t1 = self.bulk.last().map_or(1.0, |b| b.0);
            series.push(Series::new(
                "Table 1",
                vec![(0.0, self.rough.u_bulk), (t1, self.rough.u_bulk)],
                Style::Dashed,
            ));
        }
        plot::write_svg(
            &p,
            &PlotSpec {
                title: "Bulk velocity".into(),
                x_label: "t (s)".into(),
                y_label: "Ū (m/s)".into(),
                ..Default::default()
            },
            &series,
        )?;
        files.push(p);
        let um = self.summary.u_max.max(1e-30);
        let tb = self.summary.tau_b;
        type Field = (&'static str, &'static str, fn(&CellMean, f64, f64) -> f64);
        let fields: [Field; 4] = [
            ("U", "U / U_max", |m, um, _| m.u[0] / um),
            ("V", "V / U_max (lateral)", |m, um, _| m.u[1] / um),
            ("W", "W / U_max (vertical)", |m, um, _| m.u[2] / um),
            ("tau", "τ_xz / τ_b (SPS + viscous)", |m, _, tb| {
                (m.tau_xz[0] + m.tau_xz[1]) / tb
            }),
        ];
        for (bins, tag, what) in [
            (&self.section, "", "window average"),
            (&self.map, "_last", "last map window"),
        ] {
            for (name, label, f) in fields {
                let grid = self.grid(bins, &|m| f(m, um, tb));
                let p = out.join(format!("map_{name}{tag}.svg"));
                plot::write_heatmap_svg(
                    &p,
                    &PlotSpec {
                        title: format!("{label}, {what}"),
                        x_label: "y / B".into(),
                        y_label: "ŷ".into(),
                        ..Default::default()
                    },
                    &grid,
                    &[],
                )?;
                files.push(p);
            }
        }
        Ok(files)
    }
}

/// The boundaries between up- and down-flow regions across the width: sign changes of the
/// mid-depth W, smoothed by a running mean, between stretches whose |W| reaches a threshold.
/// A stretch that stays below the threshold (noise, or the edge of a weak cell) belongs to
/// neither side. A boundary sits at the linearly interpolated zero of the smoothed W between
/// the last strong bin of one sign and the first of the other (the mean of the zeros when
/// noise crosses zero several times there).
#[derive(Debug, Clone, PartialEq)]
struct SecondaryCells {
    /// Boundary positions in bins from the first bin's centre.
    crossings: Vec<f64>,
}

impl SecondaryCells {
    /// `w`: W per y-bin; `half`: the running mean's half width in bins; `threshold`: the
    /// amplitude (same units as `w`) a bin must reach to count. With threshold 0 every
    /// change of `signum` counts (0 counts as positive).
    fn of(w: &[f64], half: usize, threshold: f64) -> Self {
        let smooth: Vec<f64> = (0..w.len())
            .map(|i| {
                let (a, b) = (i.saturating_sub(half), (i + half + 1).min(w.len()));
                w[a..b].iter().sum::<f64>() / (b - a) as f64
            })
            .collect();
        let zero = |k: usize| {
            let (a, b) = (smooth[k], smooth[k + 1]);
            k as f64 + if a == b { 0.5 } else { a / (a - b) }
        };
        let mut crossings = Vec::new();
        let mut last: Option<(usize, f64)> = None;
        for (i, v) in smooth.iter().enumerate() {
            if v.abs() < threshold {
                continue;
            }
            let sign = v.signum();
            if let Some((j, s)) = last {
                if s != sign {
                    let zeros: Vec<f64> = (j..i)
                        .filter(|&k| smooth[k].signum() != smooth[k + 1].signum())
                        .map(zero)
                        .collect();
                    crossings.push(zeros.iter().sum::<f64>() / zeros.len() as f64);
                }
            }
            last = Some((i, sign));
        }
        Self { crossings }
    }

    /// The mean distance between boundaries, in bins (None below two boundaries).
    fn spacing(&self) -> Option<f64> {
        let c = &self.crossings;
        (c.len() >= 2).then(|| (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64)
    }
}

/// Interval-weighted means of `f` over the rows ending in each third of `from`–`to` (a
/// third without rows reads NaN).
fn thirds(
    rows: &[&crate::io::flume_forces::FlumeRow],
    from: f64,
    to: f64,
    f: impl Fn(&crate::io::flume_forces::FlumeRow) -> f64,
) -> [f64; 3] {
    let (mut sum, mut weight) = ([0.0; 3], [0.0; 3]);
    let len = (to - from).max(1e-300);
    for r in rows {
        let k = ((3.0 * (r.time - from) / len).ceil() as usize).clamp(1, 3) - 1;
        sum[k] += f(r) * r.interval;
        weight[k] += r.interval;
    }
    std::array::from_fn(|k| {
        if weight[k] > 0.0 {
            sum[k] / weight[k]
        } else {
            f64::NAN
        }
    })
}

/// Least-squares slope of `y` against `x` (0 when fewer than two distinct x).
fn linear_slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len());
    if n < 2 {
        return 0.0;
    }
    let mx = x[..n].iter().sum::<f64>() / n as f64;
    let my = y[..n].iter().sum::<f64>() / n as f64;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (xi, yi) in x[..n].iter().zip(&y[..n]) {
        sxy += (xi - mx) * (yi - my);
        sxx += (xi - mx) * (xi - mx);
    }
    if sxx > 0.0 {
        sxy / sxx
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thirds_split_an_overshoot_that_the_fit_hides() {
        use crate::io::flume_forces::FlumeRow;
        // Ū rises to 0.36 m/s at the middle of a 3–6 s window and falls back as fast: the
        // linear fit sees nothing, the thirds see the peak.
        let rows: Vec<FlumeRow> = (1..=30)
            .map(|i| {
                let t = 3.0 + 0.1 * f64::from(i);
                let u = 0.36 - 0.04 * (t - 4.55).abs();
                FlumeRow {
                    time: t,
                    interval: 0.1,
                    mass: 2.0,
                    drive: 1.0,
                    drag_bed: if t <= 4.0 { 0.5 } else { 1.5 },
                    px: 2.0 * u,
                    ..FlumeRow::default()
                }
            })
            .collect();
        let refs: Vec<&FlumeRow> = rows.iter().collect();
        let u = thirds(&refs, 3.0, 6.0, |r| r.px / r.mass);
        // Rows 3.1–4.0, 4.1–5.0, 5.1–6.0: means 0.36 − 0.04 × (1.0, 0.25, 1.0).
        for (got, want) in u.iter().zip([0.32, 0.35, 0.32]) {
            assert!((got - want).abs() < 1e-9, "{u:?}");
        }
        let drag = thirds(&refs, 3.0, 6.0, |r| r.drag_bed);
        for (got, want) in drag.iter().zip([0.5, 1.5, 1.5]) {
            assert!((got - want).abs() < 1e-12, "{drag:?}");
        }
        let t: Vec<f64> = rows.iter().map(|r| r.time).collect();
        let ub: Vec<f64> = rows.iter().map(|r| r.px / r.mass).collect();
        assert!(linear_slope(&t, &ub).abs() < 1e-9);
        assert!(thirds(&refs, 3.0, 9.0, |r| r.drive)[2].is_nan());
    }

    #[test]
    fn the_drift_is_the_fitted_slope() {
        let t: Vec<f64> = (0..31).map(|i| 3.0 + 0.1 * f64::from(i)).collect();
        // Ū = 0.36 − 0.006 (t − 3) with a zero-mean wiggle: slope −0.006 m/s².
        let u: Vec<f64> = t
            .iter()
            .enumerate()
            .map(|(i, t)| 0.36 - 0.006 * (t - 3.0) + if i % 2 == 0 { 1e-4 } else { -1e-4 })
            .collect();
        let slope = linear_slope(&t, &u);
        assert!((slope + 0.006).abs() < 2e-5, "{slope}");
        assert!(linear_slope(&t, &vec![0.3; t.len()]).abs() < 1e-12);
        assert_eq!(linear_slope(&[1.0], &[2.0]), 0.0);
        assert_eq!(linear_slope(&[1.0, 1.0], &[2.0, 3.0]), 0.0);
    }

    #[test]
    fn secondary_cells_count_strong_regions_only() {
        // Two cells per 4 H of width: W = a sin(π y / H), 8 bins per H, 32 bins.
        let w: Vec<f64> = (0..32)
            .map(|i| 0.02 * (std::f64::consts::PI * (f64::from(i) + 0.5) / 8.0).sin())
            .collect();
        let c = SecondaryCells::of(&w, 2, 0.005);
        assert_eq!(c.crossings.len(), 3, "{c:?}");
        assert!((c.spacing().unwrap() - 8.0).abs() < 1e-12, "{c:?}");
        // The boundaries at the sine's zeros, y = H, 2H, 3H (bins 7.5, 15.5, 23.5).
        for (x, want) in c.crossings.iter().zip([7.5, 15.5, 23.5]) {
            assert!((x - want).abs() < 1e-9, "{c:?}");
        }
        // Noise ten times weaker than the threshold, alternating in sign: no cells at a
        // threshold, every alternation without one (the count before the threshold).
        let noise: Vec<f64> = (0..32)
            .map(|i| if (i / 3) % 2 == 0 { 4e-4 } else { -4e-4 })
            .collect();
        assert!(SecondaryCells::of(&noise, 0, 0.004).crossings.is_empty());
        assert_eq!(SecondaryCells::of(&noise, 0, 0.0).crossings.len(), 10);
        assert_eq!(SecondaryCells::of(&noise, 0, 0.0).spacing(), Some(3.0));
        // A cell whose edge stays weak is still one boundary, at the zero of its weak edge;
        // noise crossing zero three times there puts it at the zeros' mean.
        let edge = [0.01, 0.001, -0.001, -0.002, -0.01];
        let c = SecondaryCells::of(&edge, 0, 0.005);
        assert_eq!(c.crossings, vec![1.5]);
        assert_eq!(c.spacing(), None);
        let noisy = [0.01, 0.001, -0.001, 0.001, -0.001, -0.01];
        assert_eq!(SecondaryCells::of(&noisy, 0, 0.005).crossings, vec![2.5]);
    }

    fn sample(y: f64, z: f64, u: [f64; 3]) -> Sample {
        Sample {
            y,
            z,
            u,
            p: 100.0,
            rho: 1000.0,
            sps_xz: 2.0,
            sps_xy: 0.0,
            visc_xz: 0.5,
            visc_xy: 0.0,
            stock_xz: 0.25,
        }
    }

    #[test]
    fn pairing_share_and_median_spacing() {
        let dx = 0.01;
        let mut p = Spacing::default();
        // One pair (0.5 dx), one close but not paired (0.9 dx), one on the lattice, one alone.
        p.add(&[0.5 * dx, 0.9 * dx, dx, f64::INFINITY], dx, false);
        p.add(&[dx; 4], dx, true);
        assert!((p.paired / p.frames - 0.125).abs() < 1e-12);
        assert_eq!(p.paired_last, 0.0);
        // Medians 0.9 (the finite three) and 1.0.
        assert!((p.median / p.frames - 0.95).abs() < 1e-12);
    }

    #[test]
    fn bin_means_and_reynolds_stress_about_the_bin_mean() {
        let mut b = Bins::new([0.0, 0.0], [0.01, 0.01], [2, 3]);
        // Two samples in bin (1, 2): u = 1 ± a, w = ±a → −ρ⟨u′w′⟩ = −ρ a².
        let a = 0.1;
        b.add(&sample(0.015, 0.025, [1.0 + a, 0.0, a]));
        b.add(&sample(0.015, 0.025, [1.0 - a, 0.0, -a]));
        // Outside the bins: ignored.
        b.add(&sample(0.025, 0.025, [9.0, 9.0, 9.0]));
        b.add(&sample(-0.001, 0.005, [9.0, 9.0, 9.0]));
        let m = b.cell(1, 2).mean();
        assert_eq!(m.n, 2.0);
        assert!((m.u[0] - 1.0).abs() < 1e-15 && m.u[2].abs() < 1e-15);
        assert!(
            (m.tau_xz[2] + 1000.0 * a * a).abs() < 1e-9,
            "{:?}",
            m.tau_xz
        );
        assert_eq!((m.tau_xz[0], m.tau_xz[1], m.p), (2.0, 0.5, 100.0));
        assert!((m.uu - a * a).abs() < 1e-12);
        assert_eq!(b.cells.iter().map(|c| c.n).sum::<f64>(), 2.0);
        assert_eq!(b.centre(1, 2), [0.015, 0.025]);
        assert_eq!(Cell::default().mean(), CellMean::default());
    }
}
