//! Prescribed paddle motion (wavemaker type 3, e.g. `FocusWavePaddle.dat`): list-directed
//! rows `t x u` (time, paddle displacement, paddle velocity), read by SPHysicsgen (first line)
//! and by the solver (all rows, at most 20001). A user input file, not written by the Fortran:
//! our writer uses tab-separated shortest round-trip numbers, which any list-directed read takes.

use crate::error::{Error, Location, Result};
use crate::fortran::numbers::parse_f64;
use std::path::Path;

/// The most rows SPHysics reads from a paddle file.
pub const MAX_ROWS: usize = 20001;

/// A prescribed paddle motion.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PaddleMotion {
    /// Times (s).
    pub t: Vec<f64>,
    /// Displacements (m).
    pub x: Vec<f64>,
    /// Velocities (m/s).
    pub u: Vec<f64>,
}

impl PaddleMotion {
    /// Parses the file. Values are separated by blanks, tabs or commas; extra values on a line
    /// are ignored (as a list-directed read of three variables does).
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut out = Self::default();
        for (k, raw) in text.split('\n').enumerate() {
            let line = raw.trim_end_matches('\r');
            let toks: Vec<(usize, &str)> = line
                .split([' ', '\t', ','])
                .scan(0usize, |p, t| {
                    let c = *p + 1;
                    *p += t.len() + 1;
                    Some((c, t))
                })
                .filter(|(_, t)| !t.is_empty())
                .collect();
            if toks.is_empty() {
                continue;
            }
            if toks.len() < 3 {
                return Err(Error::parse(
                    Location::new(file, k + 1),
                    format!("paddle row {}", out.t.len() + 1),
                    "3 values (t x u)",
                    format!("{} values", toks.len()),
                ));
            }
            let mut v = [0.0; 3];
            for (j, (col, tok)) in toks.iter().take(3).enumerate() {
                v[j] = parse_f64(tok).ok_or_else(|| {
                    Error::parse(
                        Location::new(file, k + 1).with_column(*col),
                        format!("paddle row {}, {}", out.t.len() + 1, ["t", "x", "u"][j]),
                        "a real number",
                        format!("'{tok}'"),
                    )
                })?;
            }
            out.t.push(v[0]);
            out.x.push(v[1]);
            out.u.push(v[2]);
        }
        if out.t.is_empty() {
            return Err(Error::parse(
                Location::new(file, 1),
                "paddle rows",
                "at least one row t x u",
                "an empty file",
            ));
        }
        Ok(out)
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// Our text form.
    pub fn to_text(&self) -> String {
        (0..self.t.len())
            .map(|i| format!("{}\t{}\t{}\n", self.t[i], self.x[i], self.u[i]))
            .collect()
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
