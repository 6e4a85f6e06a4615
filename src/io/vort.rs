//! `VORT_nnnn`: vorticity written with each PART when `i_vort` = 1 (guide §3.2.2.2).
//! 2D: one `e16.8` per particle (0 for boundary particles, the curl for fluid);
//! 3D: `vortx vorty vortz` per particle (`3e16.8`, the layout inferred from the guide's list).

use crate::error::{Error, Result};
use crate::fortran::fixed::e16_8;
use crate::io::table::read_rows;
use crate::io::Dim;
use std::path::Path;

/// A VORT file: `ncomp` values per particle, row-major.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Vort {
    /// 2D (1 component) or 3D (3 components).
    pub dim: Dim,
    /// Values, row-major (`ncomp` per particle). SPHysics: `vort` / `vortx_temp, ...`.
    pub values: Vec<f64>,
}

impl Vort {
    /// Components per particle.
    pub fn ncomp(&self) -> usize {
        match self.dim {
            Dim::Two => 1,
            Dim::Three => 3,
        }
    }

    /// Parses VORT text (dimension from the column count unless given).
    pub fn parse(file: &Path, text: &str, dim: Option<Dim>) -> Result<Self> {
        let allowed: &[usize] = match dim {
            Some(Dim::Two) => &[1],
            Some(Dim::Three) => &[3],
            None => &[1, 3],
        };
        let rows = read_rows(file, text, 0, allowed, &|n| {
            if n == 3 {
                "vortx vorty vortz".into()
            } else {
                "vorticity".into()
            }
        })?;
        if rows.nrows() == 0 {
            return Err(Error::parse(
                crate::error::Location::new(file, 1),
                "VORT rows",
                "one row per particle",
                "an empty file",
            ));
        }
        Ok(Self {
            dim: if rows.ncols == 3 {
                Dim::Three
            } else {
                Dim::Two
            },
            values: rows.values,
        })
    }

    /// Reads a VORT file.
    pub fn read(path: &Path, dim: Option<Dim>) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?, dim)
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        for row in self.values.chunks(self.ncomp()) {
            for &x in row {
                s.push_str(&e16_8(x));
            }
            s.push('\n');
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
