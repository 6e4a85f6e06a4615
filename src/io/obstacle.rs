//! `obstacle`: written for the MATLAB plots, not read by the solver (guide §3.2.1.3, unit 55;
//! docs/formats.md §2.9). The first `iopt_obst` answer, then for each *rectangular* obstacle a block
//! `1, XXmin, XXmax, YYmin, YYmax, ZZinf, ZZmax, slope` (one value per record; XXmin, XXmax and
//! ZZmax are REAL(8) in SPHysicsgen, the rest REAL(4) — each value's precision is taken from
//! its text, so any layout round-trips). Trapezoids write nothing.

use crate::error::{Error, Result};
use crate::fortran::ld_read::{Kind, LdReader};
use crate::fortran::ld_write::{self, Dialect};
use crate::io::{record, Real};
use std::path::Path;

/// Names of a rectangle block's seven reals.
pub const NAMES: [&str; 7] = [
    "XXmin", "XXmax", "YYmin", "YYmax", "ZZinf", "ZZmax", "slope",
];

/// One rectangular obstacle.
#[derive(Debug, Clone, PartialEq)]
pub struct RectObstacle {
    /// The block's leading flag (1).
    pub iopt_obst: i32,
    /// XXmin, XXmax, YYmin, YYmax, ZZinf, ZZmax, slope (radians), in that order.
    pub values: [Real; 7],
}

/// The obstacle file.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// The first record: the first "add obstacle" answer. SPHysics: `iopt_obst`.
    pub iopt_obst: i32,
    /// Rectangular obstacles.
    pub rectangles: Vec<RectObstacle>,
    /// Layout of REAL(4) items.
    pub dialect: Dialect,
}

impl Obstacle {
    /// Parses the file.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut r = LdReader::new(file, text);
        let iopt_obst = r.int("obstacle record 1 (iopt_obst)")? as i32;
        let mut out = Obstacle {
            iopt_obst,
            rectangles: Vec::new(),
            dialect: Dialect::Modern,
        };
        while !r.at_eof() {
            let b = out.rectangles.len() + 1;
            let flag = r.int(&format!("obstacle block {b} flag (iopt_obst)"))? as i32;
            let mut values = [Real::single(0.0); 7];
            for (k, name) in NAMES.iter().enumerate() {
                let field = format!("obstacle block {b} {name}");
                let it = r.read(&[(&field, Kind::Real)])?.remove(0);
                if it.value.is_none() {
                    return Err(Error::parse(
                        r.loc(it.line, Some(it.column)),
                        field,
                        "a value",
                        "a null value",
                    ));
                }
                values[k] = Real::from_token(it.real_or(0.0), &it.text);
                if !values[k].double {
                    out.dialect =
                        Dialect::detect_r4_record(r.line_text(it.line)).unwrap_or_default();
                }
            }
            out.rectangles.push(RectObstacle {
                iopt_obst: flag,
                values,
            });
        }
        Ok(out)
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        let mut s = record([ld_write::int(self.iopt_obst.into())]);
        for o in &self.rectangles {
            s += &record([ld_write::int(o.iopt_obst.into())]);
            for v in &o.values {
                s += &record([v.ld(self.dialect)]);
            }
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
