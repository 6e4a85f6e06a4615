//! The Raichlen sliding-wedge benchmark files (2D test case 4):
//! * `Benchmark_4_initialPositions.dat`, written by SPHysicsgen: x, z of each wedge particle,
//!   format `3e18.10` with two values per record (so two 18-wide fields per line);
//! * `Benchmark_4_run30.txt`, read by the solver: a count on line 1, then `t x_cm` rows (the
//!   measured wedge position in cm; the solver multiplies by 0.01).

use crate::error::{Error, Location, Result};
use crate::fortran::fixed;
use crate::fortran::numbers::{parse_f64, parse_int, split_fields};
use crate::io::table::read_rows;
use std::path::Path;

/// `Benchmark_4_initialPositions.dat`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WedgePositions {
    /// x of each wedge particle.
    pub x: Vec<f64>,
    /// z of each wedge particle.
    pub z: Vec<f64>,
}

impl WedgePositions {
    /// Parses the file.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let rows = read_rows(file, text, 0, &[2], &|_| "x z".into())?;
        Ok(Self {
            x: (0..rows.nrows()).map(|i| rows.row(i)[0]).collect(),
            z: (0..rows.nrows()).map(|i| rows.row(i)[1]).collect(),
        })
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text as SPHysicsgen writes it.
    pub fn to_text(&self) -> String {
        (0..self.x.len())
            .map(|i| {
                format!(
                    "{}{}\n",
                    fixed::e(self.x[i], 18, 10),
                    fixed::e(self.z[i], 18, 10)
                )
            })
            .collect()
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}

/// `Benchmark_4_run30.txt`: the measured wedge trajectory.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WedgeMotion {
    /// Times (s).
    pub t: Vec<f64>,
    /// Positions as in the file (cm).
    pub x_cm: Vec<f64>,
}

impl WedgeMotion {
    /// Parses the file: the count, then at least that many rows.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut lines = text.split('\n').enumerate();
        let (_, first) = lines.next().unwrap_or((0, ""));
        let f = split_fields(first.trim_end_matches('\r'));
        let count = f
            .first()
            .and_then(|(_, t)| parse_int(t))
            .filter(|&n| n >= 0)
            .ok_or_else(|| {
                Error::parse(
                    Location::new(file, 1),
                    "wedge record count",
                    "a non-negative integer",
                    f.first()
                        .map_or("an empty line".to_string(), |(_, t)| format!("'{t}'")),
                )
            })? as usize;
        let mut out = Self::default();
        for (k, raw) in lines {
            if out.t.len() == count {
                break;
            }
            let f = split_fields(raw.trim_end_matches('\r'));
            if f.is_empty() {
                continue;
            }
            if f.len() < 2 {
                return Err(Error::parse(
                    Location::new(file, k + 1),
                    format!("wedge row {}", out.t.len() + 1),
                    "2 values (t x_cm)",
                    format!("{} values", f.len()),
                ));
            }
            let mut v = [0.0; 2];
            for j in 0..2 {
                v[j] = parse_f64(f[j].1).ok_or_else(|| {
                    Error::parse(
                        Location::new(file, k + 1).with_column(f[j].0),
                        format!("wedge row {}, {}", out.t.len() + 1, ["t", "x_cm"][j]),
                        "a real number",
                        format!("'{}'", f[j].1),
                    )
                })?;
            }
            out.t.push(v[0]);
            out.x_cm.push(v[1]);
        }
        if out.t.len() < count {
            return Err(Error::parse(
                Location::new(file, text.lines().count() + 1),
                "wedge rows",
                format!("{count} rows as line 1 says"),
                format!("{} rows", out.t.len()),
            ));
        }
        Ok(out)
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// Our text form (count, then tab-separated rows).
    pub fn to_text(&self) -> String {
        let mut s = format!("{}\n", self.t.len());
        for i in 0..self.t.len() {
            s += &format!("{}\t{}\n", self.t[i], self.x_cm[i]);
        }
        s
    }
}
