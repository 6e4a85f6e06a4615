//! `RESTART`: one record `(i8,e16.8,i8,e16.8)` = itime, time, ngrab, dt, rewritten after
//! every PART and read back with the same format on restart (docs/formats.md §1.2, §5).

use crate::error::{Error, Location, Result};
use crate::fortran::fixed;
use crate::fortran::numbers::{parse_f64, parse_int};
use std::path::Path;

/// The RESTART checkpoint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Restart {
    /// Steps taken. SPHysics: `itime`.
    pub itime: i64,
    /// Simulated time. SPHysics: `time`.
    pub time: f64,
    /// Number of the last PART file written. SPHysics: `ngrab`.
    pub ngrab: i64,
    /// Current time step. SPHysics: `dt`.
    pub dt: f64,
}

impl Restart {
    /// Parses RESTART text with the fixed columns 1–8, 9–24, 25–32, 33–48.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let line = text.split('\n').next().unwrap_or("").trim_end_matches('\r');
        let cols = [
            (0usize, 8usize, "itime"),
            (8, 24, "time"),
            (24, 32, "ngrab"),
            (32, 48, "dt"),
        ];
        let mut vals = [0f64; 4];
        let mut ints = [0i64; 2];
        for (k, &(a, b, name)) in cols.iter().enumerate() {
            // Columns are characters (a byte each in the Fortran's files).
            let field: String = line.chars().skip(a).take(b - a).collect();
            let field = field.trim();
            let loc = Location::new(file, 1).with_column(a + 1);
            let what = if k % 2 == 0 {
                "an integer in format i8"
            } else {
                "a real in format e16.8"
            };
            if field.is_empty() {
                return Err(Error::parse(
                    loc,
                    format!("RESTART {name} (columns {}-{})", a + 1, b),
                    what,
                    if text.trim().is_empty() {
                        "an empty file".to_string()
                    } else {
                        "blank columns".to_string()
                    },
                ));
            }
            let ok = if k % 2 == 0 {
                parse_int(field).map(|i| {
                    ints[k / 2] = i;
                })
            } else {
                parse_f64(field).map(|x| vals[k] = x)
            };
            if ok.is_none() {
                return Err(Error::parse(
                    loc,
                    format!("RESTART {name} (columns {}-{})", a + 1, b),
                    what,
                    format!("'{field}'"),
                ));
            }
        }
        Ok(Self {
            itime: ints[0],
            time: vals[1],
            ngrab: ints[1],
            dt: vals[3],
        })
    }

    /// Reads a RESTART file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        format!(
            "{}{}{}{}\n",
            fixed::i(self.itime, 8),
            fixed::e16_8(self.time),
            fixed::i(self.ngrab, 8),
            fixed::e16_8(self.dt)
        )
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
