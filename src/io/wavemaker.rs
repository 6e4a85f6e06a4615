//! `wavemaker`: the paddle (guide §3.2.1.3, unit 66; docs/formats.md §2.6). Line 1
//! `iopt_wavemaker`; when 1: `i_paddleType`, `nwavemaker_ini`, `nwavemaker_end`,
//! `X_PaddleCentre`, `X_PaddleStart`, `paddle_SWL`, `flap_length`, `stroke`, `twavemaker`,
//! `paddle_fileName` (CHARACTER(40)), `Nfreq`, then per frequency `A_wavemaker`, `Period`,
//! `Phase`, `twinitial`. Blocks for further paddles follow the first and are kept.

use crate::error::{Error, Result};
use crate::fortran::ld_read::LdReader;
use crate::fortran::ld_write::{self, Dialect};
use crate::io::record;
use std::path::Path;

/// Declared length of `paddle_fileName`.
pub const FILE_NAME_LEN: usize = 40;

/// One frequency component of the paddle motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frequency {
    /// SPHysics: `A_wavemaker` (0 unless piston type 1).
    pub amplitude: f32,
    /// SPHysics: `Period`.
    pub period: f32,
    /// SPHysics: `Phase`.
    pub phase: f32,
    /// SPHysics: `twinitial`.
    pub twinitial: f32,
}

/// One paddle block.
#[derive(Debug, Clone, PartialEq)]
pub struct Paddle {
    /// SPHysics: `iopt_wavemaker` (1).
    pub iopt_wavemaker: i32,
    /// 1 piston, 2 piston-flap, 3 prescribed from a file. SPHysics: `i_paddleType`.
    pub i_paddle_type: i32,
    /// First paddle particle. SPHysics: `nwavemaker_ini`.
    pub nwavemaker_ini: i32,
    /// Last paddle particle. SPHysics: `nwavemaker_end`.
    pub nwavemaker_end: i32,
    /// SPHysics: `X_PaddleCentre`.
    pub x_paddle_centre: f32,
    /// SPHysics: `X_PaddleStart` (0.5·stroke).
    pub x_paddle_start: f32,
    /// SPHysics: `paddle_SWL`.
    pub paddle_swl: f32,
    /// SPHysics: `flap_length`.
    pub flap_length: f32,
    /// SPHysics: `stroke`.
    pub stroke: f32,
    /// SPHysics: `twavemaker`.
    pub twavemaker: f32,
    /// Prescribed-motion file (`noPaddleFileName` unless type 3). SPHysics: `paddle_fileName`.
    pub paddle_file_name: String,
    /// SPHysics: `A_wavemaker, Period, Phase, twinitial` for each of `Nfreq`.
    pub frequencies: Vec<Frequency>,
}

/// The wavemaker file.
#[derive(Debug, Clone, PartialEq)]
pub struct Wavemaker {
    /// The first record.
    pub iopt_wavemaker: i32,
    /// Paddle blocks (empty when `iopt_wavemaker` = 0).
    pub paddles: Vec<Paddle>,
    /// Layout of the REAL(4) records.
    pub dialect: Dialect,
}

impl Wavemaker {
    /// Parses the file.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut r = LdReader::new(file, text);
        let mut out = Wavemaker {
            iopt_wavemaker: 0,
            paddles: Vec::new(),
            dialect: Dialect::Modern,
        };
        let mut first = true;
        loop {
            if !first && r.at_eof() {
                break;
            }
            let iopt = r.int("wavemaker iopt_wavemaker")? as i32;
            if first {
                out.iopt_wavemaker = iopt;
                first = false;
            }
            if iopt != 1 {
                if !r.at_eof() {
                    return Err(Error::parse(
                        r.loc(r.next_line_number(), None),
                        "wavemaker",
                        "end of file after iopt_wavemaker = 0",
                        "more records",
                    ));
                }
                break;
            }
            let i_paddle_type = r.int("wavemaker i_paddleType")? as i32;
            let nwavemaker_ini = r.int("wavemaker nwavemaker_ini")? as i32;
            let nwavemaker_end = r.int("wavemaker nwavemaker_end")? as i32;
            let x_paddle_centre = r.r4("wavemaker X_PaddleCentre")?;
            out.dialect = Dialect::detect_r4_record(r.line_text(r.line())).unwrap_or_default();
            let x_paddle_start = r.r4("wavemaker X_PaddleStart")?;
            let paddle_swl = r.r4("wavemaker paddle_SWL")?;
            let flap_length = r.r4("wavemaker flap_length")?;
            let stroke = r.r4("wavemaker stroke")?;
            let twavemaker = r.r4("wavemaker twavemaker")?;
            let paddle_file_name = r.string("wavemaker paddle_fileName")?;
            let nfreq = r.int("wavemaker Nfreq")?;
            if !(0..=10_000).contains(&nfreq) {
                return Err(Error::parse(
                    r.loc(r.line(), None),
                    "wavemaker Nfreq",
                    "a frequency count between 0 and 10000",
                    nfreq.to_string(),
                ));
            }
            let mut frequencies = Vec::new();
            for k in 1..=nfreq {
                frequencies.push(Frequency {
                    amplitude: r.r4(&format!("wavemaker A_wavemaker({k})"))?,
                    period: r.r4(&format!("wavemaker Period({k})"))?,
                    phase: r.r4(&format!("wavemaker Phase({k})"))?,
                    twinitial: r.r4(&format!("wavemaker twinitial({k})"))?,
                });
            }
            out.paddles.push(Paddle {
                iopt_wavemaker: iopt,
                i_paddle_type,
                nwavemaker_ini,
                nwavemaker_end,
                x_paddle_centre,
                x_paddle_start,
                paddle_swl,
                flap_length,
                stroke,
                twavemaker,
                paddle_file_name,
                frequencies,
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
        if self.paddles.is_empty() {
            return record([ld_write::int(self.iopt_wavemaker.into())]);
        }
        let mut s = String::new();
        for p in &self.paddles {
            s += &record([ld_write::int(p.iopt_wavemaker.into())]);
            s += &record([ld_write::int(p.i_paddle_type.into())]);
            s += &record([ld_write::int(p.nwavemaker_ini.into())]);
            s += &record([ld_write::int(p.nwavemaker_end.into())]);
            for x in [
                p.x_paddle_centre,
                p.x_paddle_start,
                p.paddle_swl,
                p.flap_length,
                p.stroke,
                p.twavemaker,
            ] {
                s += &record([ld_write::r4(x, d)]);
            }
            s += &record([ld_write::string(&p.paddle_file_name, FILE_NAME_LEN)]);
            s += &record([ld_write::int(p.frequencies.len() as i64)]);
            for f in &p.frequencies {
                for x in [f.amplitude, f.period, f.phase, f.twinitial] {
                    s += &record([ld_write::r4(x, d)]);
                }
            }
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
