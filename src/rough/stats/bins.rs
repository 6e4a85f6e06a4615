//! The accumulators of `sphysics stats`: the (y, z) bins and their means, the pairing and
//! near-bed diagnostics, the secondary-cell count and the window's thirds.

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
pub(super) struct Sample {
    pub(super) y: f64,
    pub(super) z: f64,
    pub(super) u: [f64; 3],
    pub(super) p: f64,
    pub(super) rho: f64,
    pub(super) sps_xz: f64,
    pub(super) sps_xy: f64,
    pub(super) visc_xz: f64,
    pub(super) visc_xy: f64,
    pub(super) stock_xz: f64,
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

    pub(super) fn add(&mut self, s: &Sample) {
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

/// Particle spacing summed over the frames: the pairing diagnostic.
#[derive(Debug, Default)]
pub(super) struct Spacing {
    pub(super) frames: f64,
    pub(super) paired: f64,
    pub(super) paired_last: f64,
    pub(super) median: f64,
}

impl Spacing {
    /// A fluid particle counts as paired when its nearest fluid neighbour is closer than
    /// this many dx.
    pub(super) const PAIRED: f64 = 0.8;

    /// Adds one frame: the nearest-fluid-neighbour distances of its fluid particles.
    pub(super) fn add(&mut self, nearest: &[f64], dx: f64, last: bool) {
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
pub(super) struct NearBedFrame {
    /// Fluid particles of the first layer (below 1.5 dx).
    pub(super) layer: f64,
    /// Those of them below 0.8 dx.
    pub(super) sunk: f64,
    /// Bed drag on the fluid (N).
    pub(super) drag: f64,
    /// The part of it on the sunk particles (N).
    pub(super) sunk_drag: f64,
}

/// The near-bed diagnostic summed over the frames.
#[derive(Debug, Default)]
pub(super) struct NearBed {
    pub(super) frames: f64,
    pub(super) share: f64,
    pub(super) share_last: f64,
    pub(super) bed_drag: f64,
    pub(super) drag_share: f64,
}

impl NearBed {
    /// The first layer: fluid below this many dx.
    pub(super) const LAYER: f64 = 1.5;
    /// A fluid particle of the first layer counts as sunk below this many dx.
    pub(super) const SUNK: f64 = 0.8;

    /// Adds one frame.
    pub(super) fn add(&mut self, f: &NearBedFrame, last: bool) {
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

/// The boundaries between up- and down-flow regions across the width: sign changes of the
/// mid-depth W, smoothed by a running mean, between stretches whose |W| reaches a threshold.
/// A stretch that stays below the threshold (noise, or the edge of a weak cell) belongs to
/// neither side. A boundary sits at the linearly interpolated zero of the smoothed W between
/// the last strong bin of one sign and the first of the other (the mean of the zeros when
/// noise crosses zero several times there).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct SecondaryCells {
    /// Boundary positions in bins from the first bin's centre.
    pub(super) crossings: Vec<f64>,
}

impl SecondaryCells {
    /// `w`: W per y-bin; `half`: the running mean's half width in bins; `threshold`: the
    /// amplitude (same units as `w`) a bin must reach to count. With threshold 0 every
    /// change of `signum` counts (0 counts as positive).
    pub(super) fn of(w: &[f64], half: usize, threshold: f64) -> Self {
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
    pub(super) fn spacing(&self) -> Option<f64> {
        let c = &self.crossings;
        (c.len() >= 2).then(|| (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64)
    }
}

/// Interval-weighted means of `f` over the rows ending in each third of `from`–`to` (a
/// third without rows reads NaN).
pub(super) fn thirds(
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
pub(super) fn linear_slope(x: &[f64], y: &[f64]) -> f64 {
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
