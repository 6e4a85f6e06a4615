//! `NORMALS.init`: boundary normals and neighbour pointers for repulsive walls (IBC = 1),
//! one line per boundary particle (guide §3.2.1.3, unit 21; docs/formats.md §2.10).
//!
//! 2D, format `2(e16.8,' '),4(i6,' '),2(e16.8,' ')`: xnb, znb, iBP_Pointer_Info(i,1..4)
//! (index, rank 0, i−1 and i+1 neighbours), BP_xz_Data(i,1..2) (x, z as REAL(4)).
//!
//! 3D, format `9(e16.8,' '),6(i6,' '),3(e16.8,' ')` (the guide's variable list with the 2D
//! layout rule; no 3D file exists to confirm it): normal xnb ynb znb, tangent xtb ytb ztb,
//! second tangent xsb ysb zsb, six pointers (index, rank, i−1, i+1, j−1, j+1), x y z.
//! Every value is followed by one blank, so lines end in a blank. The solver reads it
//! list-directed; so do we (any spacing is accepted).

use crate::error::{Error, Location, Result};
use crate::fortran::fixed;
use crate::fortran::numbers::{parse_f64, parse_int, split_fields};
use crate::io::Dim;
use std::path::Path;

/// The normals file, one Vec per attribute group (row-major within each group).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Normals {
    /// 2D (8 values per line) or 3D (18).
    pub dim: Dim,
    /// Unit vectors per particle: 2 (normal) in 2D, 9 (normal, tangent, second tangent) in 3D.
    /// SPHysics: `xnb, znb` / `xnb ... zsb`.
    pub vectors: Vec<f64>,
    /// Pointers per particle: 4 in 2D, 6 in 3D. SPHysics: `iBP_Pointer_Info`.
    pub pointers: Vec<i64>,
    /// Positions per particle: 2 in 2D, 3 in 3D. SPHysics: `BP_xz_Data` / `BP_xyz_Data`.
    pub positions: Vec<f64>,
}

impl Normals {
    /// (vectors, pointers, positions) per line for a dimension.
    pub fn layout(dim: Dim) -> (usize, usize, usize) {
        match dim {
            Dim::Two => (2, 4, 2),
            Dim::Three => (9, 6, 3),
        }
    }

    /// Number of boundary particles listed.
    pub fn len(&self) -> usize {
        self.pointers.len() / Self::layout(self.dim).1
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.pointers.is_empty()
    }

    /// Parses the file.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut out = Normals::default();
        let mut ncols = 0;
        for (k, raw) in text.split('\n').enumerate() {
            let line = raw.trim_end_matches('\r');
            let f = split_fields(line);
            if f.is_empty() {
                continue;
            }
            if ncols == 0 {
                ncols = f.len();
                out.dim = match ncols {
                    8 => Dim::Two,
                    18 => Dim::Three,
                    n => {
                        return Err(Error::parse(
                            Location::new(file, k + 1),
                            "NORMALS.init line",
                            "8 values (2D: xnb znb, 4 pointers, x z) or 18 (3D)",
                            format!("{n} values"),
                        ))
                    }
                };
            } else if f.len() != ncols {
                return Err(Error::parse(
                    Location::new(file, k + 1),
                    "NORMALS.init line",
                    format!("{ncols} values like the lines before"),
                    format!("{} values", f.len()),
                ));
            }
            let (a, b, _) = Self::layout(out.dim);
            for (j, (col, tok)) in f.iter().enumerate() {
                let loc = || Location::new(file, k + 1).with_column(*col);
                let particle = out.positions.len() / Self::layout(out.dim).2 + 1;
                if j >= a && j < a + b {
                    out.pointers.push(parse_int(tok).ok_or_else(|| {
                        Error::parse(
                            loc(),
                            format!("iBP_Pointer_Info({particle},{})", j - a + 1),
                            "an integer",
                            format!("'{tok}'"),
                        )
                    })?);
                } else {
                    let x = parse_f64(tok).ok_or_else(|| {
                        Error::parse(
                            loc(),
                            format!("NORMALS.init value {}", j + 1),
                            "a real number",
                            format!("'{tok}'"),
                        )
                    })?;
                    if j < a {
                        out.vectors.push(x)
                    } else {
                        out.positions.push(x)
                    }
                }
            }
        }
        if ncols == 0 {
            return Err(Error::parse(
                Location::new(file, 1),
                "NORMALS.init",
                "one line per boundary particle",
                "an empty file",
            ));
        }
        Ok(out)
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        let (a, b, c) = Self::layout(self.dim);
        let mut s = String::new();
        for i in 0..self.len() {
            for &x in &self.vectors[i * a..(i + 1) * a] {
                s += &fixed::e16_8(x);
                s.push(' ');
            }
            for &p in &self.pointers[i * b..(i + 1) * b] {
                s += &fixed::i(p, 6);
                s.push(' ');
            }
            for &x in &self.positions[i * c..(i + 1) * c] {
                s += &fixed::e16_8(f64::from(x as f32));
                s.push(' ');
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
