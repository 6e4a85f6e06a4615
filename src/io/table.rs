//! Rows of whitespace-separated Fortran reals, as written by `Ne16.8` formats, with located
//! errors. Shared by the particle, energy and vorticity files.

use crate::error::{Error, Location, Result};
use crate::fortran::numbers::{parse_f64, split_fields};
use std::path::Path;

/// A table of reals read row by row.
#[derive(Debug, Clone, PartialEq)]
pub struct Rows {
    /// Values per row.
    pub ncols: usize,
    /// All values, row-major.
    pub values: Vec<f64>,
}

impl Rows {
    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.values.len().checked_div(self.ncols).unwrap_or(0)
    }

    /// Row `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.values[i * self.ncols..(i + 1) * self.ncols]
    }
}

/// "1 value", "7 values".
pub fn n_values(n: usize) -> String {
    if n == 1 {
        "1 value".to_string()
    } else {
        format!("{n} values")
    }
}

/// Reads rows of reals from `text`, skipping `skip` header lines.
///
/// `allowed` lists the acceptable column counts (e.g. `[7, 9]` for a PART file of unknown
/// dimension); the first data row fixes the count and every later row must match it.
/// `describe(ncols)` names the columns for error messages. Trailing blank lines are ignored; a
/// blank line followed by data is an error.
pub fn read_rows(
    file: &Path,
    text: &str,
    skip: usize,
    allowed: &[usize],
    describe: &dyn Fn(usize) -> String,
) -> Result<Rows> {
    let mut ncols = 0usize;
    let mut values = Vec::new();
    let mut blank_at: Option<usize> = None;
    for (k, raw) in text.split('\n').enumerate().skip(skip) {
        let line_no = k + 1;
        let line = raw.strip_suffix('\r').unwrap_or(raw);
        let fields = split_fields(line);
        if fields.is_empty() {
            blank_at.get_or_insert(line_no);
            continue;
        }
        if let Some(b) = blank_at {
            return Err(Error::parse(
                Location::new(file, b),
                format!("row {}", b - skip),
                format!(
                    "a row of {}",
                    describe(if ncols == 0 { allowed[0] } else { ncols })
                ),
                "a blank line before more data",
            ));
        }
        if ncols == 0 {
            if !allowed.contains(&fields.len()) {
                return Err(Error::parse(
                    Location::new(file, line_no),
                    format!("row {}", line_no - skip),
                    allowed
                        .iter()
                        .map(|&n| format!("{} ({})", n_values(n), describe(n)))
                        .collect::<Vec<_>>()
                        .join(" or "),
                    n_values(fields.len()),
                ));
            }
            ncols = fields.len();
        } else if fields.len() != ncols {
            return Err(Error::parse(
                Location::new(file, line_no),
                format!("row {}", line_no - skip),
                format!(
                    "{} ({}) like the rows before",
                    n_values(ncols),
                    describe(ncols)
                ),
                n_values(fields.len()),
            ));
        }
        for (c, (col, tok)) in fields.iter().enumerate() {
            match parse_f64(tok) {
                Some(x) => values.push(x),
                None => {
                    let names = describe(ncols);
                    let name = names.split_whitespace().nth(c).unwrap_or("value");
                    return Err(Error::parse(
                        Location::new(file, line_no).with_column(*col),
                        format!("row {}, column {} ({name})", line_no - skip, c + 1),
                        "a real number",
                        format!("'{tok}'"),
                    ));
                }
            }
        }
    }
    Ok(Rows { ncols, values })
}
