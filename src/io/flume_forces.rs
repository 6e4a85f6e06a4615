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
//! In a steady uniform flow drive = drag + reactions (ROUGH_CHANNEL_MODEL.md §8, D1).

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
    /// Rows in time order.
    pub rows: Vec<FlumeRow>,
}

impl FlumeForces {
    /// Parses the file text.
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
        let rows = (0..t.nrows())
            .map(|i| {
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
            })
            .collect();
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
}
