//! `gate`: the moving gate (guide §3.2.1.3, unit 77; docs/formats.md §2.5). Line 1 `iopt_gate`;
//! when 1: `ngate_ini`, `ngate_end`, the velocity (`VXgate VZgate` in 2D,
//! `VXgate VYgate VZgate` in 3D) on one record, `tgate`. SPHysicsgen appends one such block
//! per further gate; the solver reads only the first, we keep them all.

use crate::error::{Error, Result};
use crate::fortran::ld_read::LdReader;
use crate::fortran::ld_write::{self, Dialect};
use crate::fortran::numbers::parse_f32;
use crate::io::record;
use std::path::Path;

/// One gate block.
#[derive(Debug, Clone, PartialEq)]
pub struct GateBlock {
    /// SPHysics: `iopt_gate` (1 = gate present).
    pub iopt_gate: i32,
    /// First gate particle. SPHysics: `ngate_ini`.
    pub ngate_ini: i32,
    /// Last gate particle. SPHysics: `ngate_end`.
    pub ngate_end: i32,
    /// Velocity, 2 (x, z) or 3 (x, y, z) components. SPHysics: `VXgate, [VYgate,] VZgate`.
    pub velocity: Vec<f32>,
    /// Start of the motion. SPHysics: `tgate`.
    pub tgate: f32,
}

/// The gate file.
#[derive(Debug, Clone, PartialEq)]
pub struct Gate {
    /// The first record (`iopt_gate`).
    pub iopt_gate: i32,
    /// Gate blocks (empty when `iopt_gate` = 0). The first block's `iopt_gate` is the file's
    /// first record.
    pub blocks: Vec<GateBlock>,
    /// Layout of the REAL(4) items.
    pub dialect: Dialect,
}

impl Gate {
    /// Parses the file.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut r = LdReader::new(file, text);
        let mut out = Gate {
            iopt_gate: 0,
            blocks: Vec::new(),
            dialect: Dialect::Modern,
        };
        let mut first = true;
        loop {
            if !first && r.at_eof() {
                break;
            }
            let n = r.next_line_number();
            let iopt = r.int(&format!("gate record {n} (iopt_gate)"))? as i32;
            if first {
                out.iopt_gate = iopt;
                first = false;
            }
            if iopt != 1 {
                if !r.at_eof() {
                    return Err(Error::parse(
                        r.loc(r.next_line_number(), None),
                        "gate",
                        "end of file after iopt_gate = 0",
                        "more records",
                    ));
                }
                break;
            }
            let ngate_ini = r.int("gate ngate_ini")? as i32;
            let ngate_end = r.int("gate ngate_end")? as i32;
            let v = r.reals_on_record("gate velocity (VXgate [VYgate] VZgate)", &[2, 3])?;
            let tgate = r.r4("gate tgate")?;
            out.dialect = Dialect::detect_r4_record(r.line_text(r.line())).unwrap_or_default();
            out.blocks.push(GateBlock {
                iopt_gate: iopt,
                ngate_ini,
                ngate_end,
                velocity: v
                    .iter()
                    .map(|(x, t)| parse_f32(t).unwrap_or(*x as f32))
                    .collect(),
                tgate,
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
        let d = self.dialect;
        if self.blocks.is_empty() {
            return record([ld_write::int(self.iopt_gate.into())]);
        }
        let mut s = String::new();
        for b in &self.blocks {
            s += &record([ld_write::int(b.iopt_gate.into())]);
            s += &record([ld_write::int(b.ngate_ini.into())]);
            s += &record([ld_write::int(b.ngate_end.into())]);
            s += &record(b.velocity.iter().map(|&v| ld_write::r4(v, d)));
            s += &record([ld_write::r4(b.tgate, d)]);
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
