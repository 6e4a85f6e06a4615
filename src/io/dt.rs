//! `DT`: the time-step log (guide §3.2.2.2, FORMATS.md §5.4). One header line
//! ` time dt1 dt2 dt_new`, then one list-directed row of four REAL(4) values per `poute` call
//! (each PART, each DETPART and the final EPART): time, dt_1 (force criterion), dt_2
//! (Courant/viscous), dt_new = CFL·min(dt_1, dt_2).

use crate::error::{Error, Location, Result};
use crate::fortran::ld_write::{self, Dialect};
use crate::fortran::numbers::{parse_f32, split_fields};
use std::path::Path;

/// The header SPHysics writes.
pub const HEADER: &str = " time dt1 dt2 dt_new";

/// One DT row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DtRow {
    /// Simulated time. SPHysics: `time`.
    pub time: f32,
    /// Force-based step. SPHysics: `dt_1`.
    pub dt1: f32,
    /// Courant/viscous step. SPHysics: `dt_2`.
    pub dt2: f32,
    /// The next step. SPHysics: `dt_new`.
    pub dt_new: f32,
}

/// The DT file.
#[derive(Debug, Clone, PartialEq)]
pub struct Dt {
    /// Header lines as found (one, or several after restarts that append).
    pub header: String,
    /// Rows in file order.
    pub rows: Vec<DtRow>,
    /// Layout of the REAL(4) items.
    pub dialect: Dialect,
}

impl Default for Dt {
    fn default() -> Self {
        Self {
            header: HEADER.to_string(),
            rows: Vec::new(),
            dialect: Dialect::Modern,
        }
    }
}

impl Dt {
    /// Parses DT text: the header, then rows of four reals.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut lines = text.split('\n').enumerate().peekable();
        let mut out = Dt {
            header: String::new(),
            ..Default::default()
        };
        match lines.next() {
            Some((_, h)) if h.trim_end_matches('\r').trim() == HEADER.trim() => {
                out.header = h.trim_end_matches('\r').to_string();
            }
            Some((_, h)) if !h.trim().is_empty() => {
                return Err(Error::parse(
                    Location::new(file, 1),
                    "DT header",
                    format!("'{HEADER}'"),
                    format!("'{}'", h.trim_end_matches('\r')),
                ))
            }
            _ => {
                return Err(Error::parse(
                    Location::new(file, 1),
                    "DT header",
                    format!("'{HEADER}'"),
                    "an empty file",
                ))
            }
        }
        let mut first = true;
        for (k, raw) in lines {
            let line = raw.trim_end_matches('\r');
            if line.trim().is_empty() {
                continue;
            }
            if line.trim() == HEADER.trim() {
                // A restart in mode 1/3 appends without a new header; keep any anyway.
                continue;
            }
            if first {
                out.dialect = match line.len() {
                    64 => Dialect::Legacy,
                    _ => Dialect::Modern,
                };
                first = false;
            }
            let f = split_fields(line);
            const NAMES: [&str; 4] = ["time", "dt1", "dt2", "dt_new"];
            if f.len() != 4 {
                return Err(Error::parse(
                    Location::new(file, k + 1),
                    format!("DT row {}", out.rows.len() + 1),
                    "4 values (time dt1 dt2 dt_new)",
                    format!("{} values", f.len()),
                ));
            }
            let mut v = [0f32; 4];
            for (j, (col, tok)) in f.iter().enumerate() {
                v[j] = parse_f32(tok).ok_or_else(|| {
                    Error::parse(
                        Location::new(file, k + 1).with_column(*col),
                        format!("DT row {}, {}", out.rows.len() + 1, NAMES[j]),
                        "a real number",
                        format!("'{tok}'"),
                    )
                })?;
            }
            out.rows.push(DtRow {
                time: v[0],
                dt1: v[1],
                dt2: v[2],
                dt_new: v[3],
            });
        }
        Ok(out)
    }

    /// Reads a DT file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// One row as SPHysics writes it.
    pub fn row_text(r: &DtRow, dialect: Dialect) -> String {
        let mut s = String::with_capacity(70);
        for x in [r.time, r.dt1, r.dt2, r.dt_new] {
            s.push_str(&ld_write::r4(x, dialect));
        }
        s.push('\n');
        s
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        let mut s = format!("{}\n", self.header);
        for r in &self.rows {
            s.push_str(&Self::row_text(r, self.dialect));
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        std::fs::write(path, self.to_text()).map_err(|e| Error::io(path, e))
    }
}
