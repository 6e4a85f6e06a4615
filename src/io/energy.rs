//! `ENERGY`: `7e16.8` rows of time, Ek_fluid, Ep_fluid, TE_fluid, Ek_bound, Ep_bound,
//! TE_bound (guide §3.2.2.2; SPHysics: `ENERGY_2D.f`/`ENERGY_3D.f`, unit 50).

use crate::error::{Error, Result};
use crate::fortran::fixed::e16_8;
use crate::io::table::read_rows;
use std::path::Path;

/// Column names.
pub const COLUMNS: [&str; 7] = ["time", "Eki_p", "Epo_p", "TE_p", "Eki_b", "Epo_b", "TE_b"];

/// The ENERGY file: one `[f64; 7]` per row.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Energy {
    /// Rows: time, kinetic/potential/thermal energy of the fluid, then of the boundary.
    pub rows: Vec<[f64; 7]>,
}

impl Energy {
    /// Parses ENERGY text.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let rows = read_rows(file, text, 0, &[7], &|_| COLUMNS.join(" "))?;
        if rows.nrows() == 0 {
            return Err(Error::parse(
                crate::error::Location::new(file, 1),
                "ENERGY rows",
                "at least the t = 0 row of 7 values",
                "an empty file",
            ));
        }
        Ok(Self {
            rows: (0..rows.nrows())
                .map(|i| rows.row(i).try_into().expect("7 columns"))
                .collect(),
        })
    }

    /// Reads an ENERGY file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// One row as written.
    pub fn row_text(r: &[f64; 7]) -> String {
        let mut s: String = r.iter().map(|&x| e16_8(x)).collect();
        s.push('\n');
        s
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        self.rows.iter().map(Self::row_text).collect()
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
