//! `FLUME_FORCES`: the streamwise force balance of a rough-channel run (ours; SPHysics has no
//! equivalent). One header line, then one row per ENERGY row (every `out` seconds from the start) with the time averages over the
//! steps since the previous row (each step weighted by its dt), in newtons unless noted:
//!
//! `time interval mass drive drag_bed drag_wall react_bed react_wall px`
//!
//! * `drive` = Σ m g_x over the fluid;
//! * `drag_bed`, `drag_wall` = −Σ m a_drag,x over the fluid of the bed and wall subregions
//!   (positive when the drag resists a downstream flow);
//! * `react_bed`, `react_wall` = Σ m a_x over the bed and side-wall boundary particles: the
//!   force the fluid exerts on them (pressure, viscous and SPS pair terms);
//! * `px` = Σ m u over the fluid at the row's time (kg m/s), `mass` its mass (kg).
//!
//! In a steady uniform flow drive = drag + reactions (docs/rough-channel.md §8, D1).
//!
//! A run continued from its RESTART (INDAT's restart answer 3) appends its rows from the
//! RESTART's time, a little before the first run's last row; reading the file, the
//! continuation's rows replace the first run's from there on (`FlumeForces::parse`).

use crate::error::{Error, Result};
use crate::io::table::read_rows;
use std::path::Path;

/// The header line.
pub const HEADER: &str = "# time interval mass drive drag_bed drag_wall react_bed react_wall px";

/// One row.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlumeRow {
    /// Simulated time at the end of the interval (s).
    pub time: f64,
    /// Length of the averaging interval (s).
    pub interval: f64,
    /// Fluid mass (kg).
    pub mass: f64,
    /// Σ m g_x (N).
    pub drive: f64,
    /// Bed-subregion drag (N).
    pub drag_bed: f64,
    /// Wall-subregion drag (N).
    pub drag_wall: f64,
    /// Force on the bed particles (N).
    pub react_bed: f64,
    /// Force on the side-wall particles (N).
    pub react_wall: f64,
    /// Fluid momentum (kg m/s).
    pub px: f64,
}

impl FlumeRow {
    /// The total resistance: drags plus reactions (N).
    pub fn resistance(&self) -> f64 {
        self.drag_bed + self.drag_wall + self.react_bed + self.react_wall
    }

    /// The row as text.
    pub fn text(&self) -> String {
        let v = [
            self.time,
            self.interval,
            self.mass,
            self.drive,
            self.drag_bed,
            self.drag_wall,
            self.react_bed,
            self.react_wall,
            self.px,
        ];
        let mut s: String = v.iter().map(|x| format!(" {x:.9e}")).collect();
        s.push('\n');
        s
    }
}

/// The whole file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FlumeForces {
    /// Rows in time order, each interval following the previous one.
    pub rows: Vec<FlumeRow>,
}

/// The rows with those a continued run superseded dropped: a row whose interval starts
/// before the end of the rows kept so far (by more than half its own interval) replaces the
/// kept rows ending after its start. The file of a run and its continuation from RESTART then
/// reads as one run; a file without restarts is returned unchanged.
fn drop_superseded(rows: impl IntoIterator<Item = FlumeRow>) -> Vec<FlumeRow> {
    let mut kept: Vec<FlumeRow> = Vec::new();
    for r in rows {
        let start = r.time - r.interval;
        while kept
            .last()
            .is_some_and(|k| k.time > start + 0.5 * r.interval)
        {
            kept.pop();
        }
        kept.push(r);
    }
    kept
}

impl FlumeForces {
    /// Parses the file text; the rows a continued run appended replace those of the first
    /// run from the continuation's start on.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let first = text.lines().next().unwrap_or("");
        if first.trim() != HEADER {
            return Err(Error::parse(
                crate::error::Location::new(file, 1),
                "FLUME_FORCES header",
                format!("'{HEADER}'"),
                first.chars().take(80).collect::<String>(),
            ));
        }
        let t = read_rows(file, text, 1, &[9], &|_| HEADER[2..].replace(' ', ", "))?;
        let rows = drop_superseded((0..t.nrows()).map(|i| {
            let r = t.row(i);
            FlumeRow {
                time: r[0],
                interval: r[1],
                mass: r[2],
                drive: r[3],
                drag_bed: r[4],
                drag_wall: r[5],
                react_bed: r[6],
                react_wall: r[7],
                px: r[8],
            }
        }));
        Ok(Self { rows })
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        let mut s = format!("{HEADER}\n");
        for r in &self.rows {
            s.push_str(&r.text());
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_located_errors() {
        let f = FlumeForces {
            rows: vec![FlumeRow {
                time: 0.01,
                interval: 0.01,
                mass: 12.5,
                drive: 0.49,
                drag_bed: 0.3,
                drag_wall: 0.01,
                react_bed: 0.15,
                react_wall: 0.02,
                px: 3.5,
            }],
        };
        let p = Path::new("FLUME_FORCES");
        assert_eq!(FlumeForces::parse(p, &f.to_text()).unwrap(), f);
        let bad = f.to_text().replace("3.500000000e0", "3.5x");
        let e = FlumeForces::parse(p, &bad).unwrap_err().to_string();
        assert!(e.starts_with("FLUME_FORCES:2:"), "{e}");
        let e = FlumeForces::parse(p, "time\n").unwrap_err().to_string();
        assert!(e.contains("FLUME_FORCES:1:") && e.contains("header"), "{e}");
    }

    /// A run's rows every 0.02 s to 0.08 s, then a continuation from a RESTART at 0.0503 s
    /// (its first interval 0.0503–0.0706 s): the first run's row at 0.08 s is superseded, the
    /// one at 0.06 s (half an interval from the continuation's start) kept, the rest in order.
    #[test]
    fn a_continued_runs_rows_replace_the_first_runs_from_its_start() {
        let row = |time: f64, interval: f64, px: f64| FlumeRow {
            time,
            interval,
            mass: 1.0,
            drive: 0.5,
            px,
            ..FlumeRow::default()
        };
        let first: Vec<FlumeRow> = (1..=4)
            .map(|k| row(0.02 * k as f64, 0.02, k as f64))
            .collect();
        let cont = vec![row(0.0706, 0.0203, 10.0), row(0.0909, 0.0203, 11.0)];
        let mut text = FlumeForces {
            rows: first.clone(),
        }
        .to_text();
        for r in &cont {
            text.push_str(&r.text());
        }
        let f = FlumeForces::parse(Path::new("FLUME_FORCES"), &text).unwrap();
        let px: Vec<f64> = f.rows.iter().map(|r| r.px).collect();
        assert_eq!(px, [1.0, 2.0, 3.0, 10.0, 11.0]);
        assert!(f.rows.windows(2).all(|w| w[1].time > w[0].time));
        // Without a restart the rows are returned as written.
        let plain = FlumeForces { rows: first };
        assert_eq!(
            FlumeForces::parse(Path::new("FLUME_FORCES"), &plain.to_text()).unwrap(),
            plain
        );
    }
}
