//! `DT`: the time-step log (guide §3.2.2.2, docs/formats.md §3.2). One header line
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
    /// Header lines as found (one, or several after restarts that append; empty when the
    /// file was created by a restart in mode 1 or 3, which appends without a header).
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
    /// Parses DT text: the header, then rows of four reals. A file that starts with a row
    /// has no header: SPHysics' restart modes 1 and 3 open DT to append, so a restart in a
    /// folder without the earlier DT writes one like that.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut lines = text.split('\n').enumerate().peekable();
        let mut out = Dt {
            header: String::new(),
            ..Default::default()
        };
        let first: Option<&str> = lines.peek().map(|&(_, h)| h);
        let headerless = first.is_some_and(|h| {
            let f = split_fields(h.trim_end_matches('\r'));
            f.len() == 4 && f.iter().all(|(_, t)| parse_f32(t).is_some())
        });
        match first {
            _ if headerless => {}
            Some(h) if h.trim_end_matches('\r').trim() == HEADER.trim() => {
                out.header = h.trim_end_matches('\r').to_string();
                lines.next();
            }
            Some(h) if !h.trim().is_empty() => {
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
        let mut s = if self.header.is_empty() {
            String::new()
        } else {
            format!("{}\n", self.header)
        };
        for r in &self.rows {
            s.push_str(&Self::row_text(r, self.dialect));
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dt_created_by_an_appending_restart_has_no_header_and_still_reads() {
        let row = "   3.77201152       2.31172573E-02   3.92431015E-04   7.84861986E-05\n";
        let text = format!("{row}{row}");
        let dt = Dt::parse(Path::new("DT"), &text).unwrap();
        assert_eq!(dt.header, "");
        assert_eq!(dt.rows.len(), 2);
        assert_eq!(dt.rows[0].time, 3.772_011_5);
        assert_eq!(dt.to_text(), text, "round trip without inventing a header");
        // A first line that is neither the header nor a row is still an error.
        let bad = format!(" time dt1 dt2\n{row}");
        assert!(Dt::parse(Path::new("DT"), &bad).is_err());
        let three = "   3.77201152       2.31172573E-02   3.92431015E-04\n";
        assert!(Dt::parse(Path::new("DT"), three).is_err());
    }
}
