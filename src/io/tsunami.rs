//! `Tsunami_Landslide.txt`: iopt_RaichlenWedge, and when 1 the beach slope tan(angle)
//! (guide §3.2.1.3, unit 88).

use crate::error::Result;
use crate::fortran::ld_read::LdReader;
use crate::fortran::ld_write::{self, Dialect};
use std::path::Path;

/// The sliding-wedge switch file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TsunamiLandslide {
    /// SPHysics: `iopt_RaichlenWedge`.
    pub iopt_raichlen_wedge: i32,
    /// tan(beach angle), present when the wedge is on. SPHysics: `bslope`.
    pub bslope: Option<f32>,
    /// Layout of the REAL(4) record.
    pub dialect: Dialect,
}

impl TsunamiLandslide {
    /// Parses the file.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut r = LdReader::new(file, text);
        let iopt = r.int("Tsunami_Landslide.txt record 1 (iopt_RaichlenWedge)")? as i32;
        let mut out = Self {
            iopt_raichlen_wedge: iopt,
            bslope: None,
            dialect: Dialect::Modern,
        };
        if iopt == 1 {
            out.bslope = Some(r.r4("Tsunami_Landslide.txt record 2 (bslope)")?);
            out.dialect = Dialect::detect_r4_record(r.line_text(2)).unwrap_or_default();
        }
        Ok(out)
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        let mut s = format!("{}\n", ld_write::int(self.iopt_raichlen_wedge.into()));
        if let Some(b) = self.bslope {
            s.push_str(&ld_write::r4(b, self.dialect));
            s.push('\n');
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
