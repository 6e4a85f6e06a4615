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

mod bins;
mod report;

use bins::{linear_slope, thirds, NearBed, NearBedFrame, Sample, SecondaryCells, Spacing};
pub use bins::{Bins, Cell, CellMean};

use std::path::{Path, PathBuf};

use crate::error::{Error, Location, Result};
use crate::io::dt::Dt;
use crate::io::flume_forces::FlumeForces;
use crate::io::indat::{Indat, RoughChannel};
use crate::io::part::Particles;
use crate::io::Dim;
use crate::post::frames::{self, FrameKind};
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

/// The numbers of `compat/flume/REPORT.md` for one run.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct Summary {
    /// The run's options by name ([`configuration`]).
    pub configuration: String,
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
pub(super) fn log_law(r: &RoughChannel, z: f64) -> Option<f64> {
    (r.u_star > 0.0 && r.k_s > 0.0 && z > r.k_s / 30.0)
        .then(|| r.u_star / KAPPA * (30.0 * z / r.k_s).ln())
}

/// The analytical total shear stress ρ0 g S0 (H − z) (Pa).
pub(super) fn tau_line(r: &RoughChannel, rho0: f64, z: f64) -> f64 {
    rho0 * r.g() * r.slope * (r.depth - z)
}

fn stats_error(dir: &Path, what: &str, expected: &str, found: String) -> Error {
    Error::parse(Location::new(dir.join("INDAT"), 0), what, expected, found)
}

/// The options of a flume run by name, from the option list ([`crate::io::options`]):
/// kernel, viscosity (with its mixing-length distribution), the roughness drag's variant and
/// sampling, the boundary particles' density.
pub fn configuration(d: &Indat, r: &RoughChannel) -> String {
    use crate::io::options::name_of;
    let mixing = if r.mixing > 0 {
        format!(" ({})", name_of("mixing", r.mixing))
    } else {
        String::new()
    };
    let drag = if r.c_d > 0.0 && r.diameter > 0.0 {
        format!(
            "C_d {}, {} drag, sampled {}",
            r.c_d,
            name_of("drag", r.drag),
            name_of("sampling", r.sampling)
        )
    } else {
        "smooth bed".to_string()
    };
    format!(
        "{} kernel; {} viscosity{mixing}; {drag}; wall density by {}",
        name_of("i_kernel", d.i_kernel),
        name_of("i_viscos", d.i_viscos),
        name_of("wall_density", r.wall_density)
    )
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
        configuration: configuration(&d, &rough),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_configuration_names_the_options_from_the_option_list() {
        let d = Indat {
            i_kernel: 5,
            i_viscos: 4,
            ..Default::default()
        };
        let r = RoughChannel {
            mixing: 1,
            c_d: 0.45,
            diameter: 0.025,
            drag: 0,
            sampling: 1,
            wall_density: 1,
            ..Default::default()
        };
        assert_eq!(
            configuration(&d, &r),
            "Wendland (quintic) kernel; laminar + mixing-length SPS viscosity (directional); \
             C_d 0.45, layer drag, sampled layer average; wall density by summation over the \
             fluid neighbours"
        );
        let smooth = RoughChannel {
            wall_density: 0,
            ..Default::default()
        };
        let d3 = Indat {
            i_kernel: 3,
            i_viscos: 3,
            ..Default::default()
        };
        assert_eq!(
            configuration(&d3, &smooth),
            "cubic spline kernel; laminar + SPS viscosity; smooth bed; wall density by \
             continuity (SPHysics)"
        );
    }
}
