//! The files `sphysics stats` writes: CSV tables, summary.json and summary.md, and the SVG
//! plots.

use super::{log_law, tau_line, FlumeStats};
use crate::error::{Error, Result};
use crate::post::plot::{self, PlotSpec, Series, Style};
use crate::rough::stats::bins::{Bins, CellMean};
use std::path::{Path, PathBuf};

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
        row("configuration", s.configuration.clone());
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
