//! `matlabin`: np, vlx, vly, vlz, out, nb, nbf, one list-directed value per record; read by
//! the MATLAB post-processing only (guide §3.2.1.3).

use crate::error::Result;
use crate::fortran::ld_read::LdReader;
use crate::fortran::ld_write::{self, Dialect};
use std::path::Path;

/// The matlabin file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Matlabin {
    /// SPHysics: `np`.
    pub np: i32,
    /// SPHysics: `vlx`.
    pub vlx: f32,
    /// SPHysics: `vly` (0 in 2D).
    pub vly: f32,
    /// SPHysics: `vlz`.
    pub vlz: f32,
    /// SPHysics: `out`.
    pub out: f32,
    /// SPHysics: `nb`.
    pub nb: i32,
    /// SPHysics: `nbf`.
    pub nbf: i32,
    /// Layout of the REAL(4) records.
    pub dialect: Dialect,
}

impl Matlabin {
    /// Parses matlabin text.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut r = LdReader::new(file, text);
        let np = r.int("matlabin record 1 (np)")? as i32;
        let vlx = r.r4("matlabin record 2 (vlx)")?;
        let dialect = Dialect::detect_r4_record(r.line_text(2)).unwrap_or_default();
        Ok(Self {
            np,
            vlx,
            vly: r.r4("matlabin record 3 (vly)")?,
            vlz: r.r4("matlabin record 4 (vlz)")?,
            out: r.r4("matlabin record 5 (out)")?,
            nb: r.int("matlabin record 6 (nb)")? as i32,
            nbf: r.int("matlabin record 7 (nbf)")? as i32,
            dialect,
        })
    }

    /// Reads a matlabin file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        let d = self.dialect;
        [
            ld_write::int(self.np.into()),
            ld_write::r4(self.vlx, d),
            ld_write::r4(self.vly, d),
            ld_write::r4(self.vlz, d),
            ld_write::r4(self.out, d),
            ld_write::int(self.nb.into()),
            ld_write::int(self.nbf.into()),
        ]
        .iter()
        .map(|s| format!("{s}\n"))
        .collect()
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
