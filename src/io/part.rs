//! Particle files: `IPART`, `PART_nnnn`, `DETPART_nnnn`, `EPART` (guide §3.2.1.3, §3.2.2.2).
//!
//! One row per particle, `7e16.8` in 2D (x z u w rho p m) and `9e16.8` in 3D
//! (x y z u v w rho p m); boundary particles first. The 7th/9th column is the mass (the
//! volume·ρ in SPHysics' Riemann-conservative build).
//!
//! # Binary variant
//!
//! For large 3D runs, [`Particles::to_binary`] writes a Fortran **unformatted sequential**
//! file (4-byte record markers, little- or big-endian), readable by
//! ```fortran
//! character(8) magic; integer(4) ndim, np; real(8) time
//! real(8), allocatable :: col(:)
//! open(23, file='PART_0001.bin', form='unformatted', access='sequential')
//! read(23) magic, ndim, np, time          ! record 1: 'SPHPART1', 2 or 3, np, time (s)
//! allocate(col(np))
//! read(23) col                            ! records 2..: x, [y,] z, u, [v,] w, rho, p, m
//! ```
//! or in MATLAB:
//! ```matlab
//! f = fopen('PART_0001.bin', 'r', 'ieee-le');
//! fread(f,1,'int32'); magic = fread(f,8,'*char')'; ndim = fread(f,1,'int32');
//! np = fread(f,1,'int32'); t = fread(f,1,'float64'); fread(f,1,'int32');
//! for k = 1:(2*ndim+3), fread(f,1,'int32'); col(:,k) = fread(f,np,'float64'); fread(f,1,'int32'); end
//! ```
//! Every record is one column of np REAL(8) values, in the text file's column order. The time
//! is NaN when unknown (IPART-like states carry no time in the text format).

use crate::error::{Error, Location, Result};
use crate::fortran::fixed::e16_8;
use crate::fortran::unformatted::{self, Endian};
use crate::io::table::read_rows;
use crate::io::Dim;
use std::path::Path;

/// A particle state as stored in IPART / PART / DETPART / EPART: one Vec per attribute.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Particles {
    /// 2D or 3D (7 or 9 columns).
    pub dim: Dim,
    /// x positions. SPHysics: `xp`.
    pub x: Vec<f64>,
    /// y positions (empty in 2D). SPHysics: `yp`.
    pub y: Vec<f64>,
    /// z positions (vertical). SPHysics: `zp`.
    pub z: Vec<f64>,
    /// x velocities. SPHysics: `up`.
    pub u: Vec<f64>,
    /// y velocities (empty in 2D). SPHysics: `vp`.
    pub v: Vec<f64>,
    /// z velocities. SPHysics: `wp`.
    pub w: Vec<f64>,
    /// Densities. SPHysics: `rhop`.
    pub rho: Vec<f64>,
    /// Pressures. SPHysics: `p`.
    pub p: Vec<f64>,
    /// Masses (volume·ρ in the Riemann-conservative build). SPHysics: `pm` / `Volrho`.
    pub m: Vec<f64>,
}

const MAGIC: &[u8; 8] = b"SPHPART1";

/// Column names for 7 (2D) or 9 (3D) columns.
pub fn column_names(ncols: usize) -> String {
    match ncols {
        9 => "x y z u v w rho p m (3D)".to_string(),
        7 => "x z u w rho p m (2D)".to_string(),
        n => format!("{n} columns"),
    }
}

impl Particles {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// An empty table of dimension `dim`.
    pub fn new(dim: Dim) -> Self {
        Self {
            dim,
            ..Default::default()
        }
    }

    /// The names of the columns in file order.
    pub fn column_labels(&self) -> &'static [&'static str] {
        match self.dim {
            Dim::Two => &["x", "z", "u", "w", "rho", "p", "m"],
            Dim::Three => &["x", "y", "z", "u", "v", "w", "rho", "p", "m"],
        }
    }

    /// What makes particles unfit to start a run, at most `limit` of each kind: a row with a
    /// non-finite value, a mass or density ≤ 0, and two particles of the rows `coincidence`
    /// at one position (closer than 1e-9 m in every coordinate: the pair loops ignore such
    /// pairs, so they would overlap for good). Rows are 1-based, as the file's lines. A saved
    /// frame is checked without `coincidence` (`None`): SPHysics parks every lost particle at
    /// one place.
    pub fn problems(
        &self,
        limit: usize,
        coincidence: Option<std::ops::Range<usize>>,
    ) -> Vec<String> {
        let mut out = Vec::new();
        let cols = self.columns();
        let labels = self.column_labels();
        let mut bad = 0;
        for i in 0..self.len() {
            let found = cols.iter().zip(labels).find(|(c, _)| !c[i].is_finite());
            let what = match found {
                Some((c, l)) => Some(format!("{l} = {}", c[i])),
                None if self.m[i] <= 0.0 => Some(format!("mass m = {} ≤ 0", self.m[i])),
                None if self.rho[i] <= 0.0 => Some(format!("density rho = {} ≤ 0", self.rho[i])),
                None => None,
            };
            if let Some(w) = what {
                bad += 1;
                if bad <= limit {
                    out.push(format!("row {}: {w}", i + 1));
                }
            }
        }
        if bad > limit {
            out.push(format!("{} more rows like these", bad - limit));
        }
        let pos = |i: usize| -> [f64; 3] {
            let y = if self.dim == Dim::Three {
                self.y[i]
            } else {
                0.0
            };
            [self.x[i], y, self.z[i]]
        };
        let rows = coincidence.map_or(0..0, |r| r.start.min(self.len())..r.end.min(self.len()));
        let mut order: Vec<usize> = rows
            .filter(|&i| pos(i).iter().all(|c| c.is_finite()))
            .collect();
        order.sort_by(|&a, &b| {
            let (pa, pb) = (pos(a), pos(b));
            pa[0]
                .total_cmp(&pb[0])
                .then(pa[1].total_cmp(&pb[1]))
                .then(pa[2].total_cmp(&pb[2]))
        });
        let mut same = 0;
        for w in order.windows(2) {
            let (pa, pb) = (pos(w[0]), pos(w[1]));
            if (0..3).all(|k| (pa[k] - pb[k]).abs() <= 1e-9) {
                same += 1;
                if same <= limit {
                    let (a, b) = (w[0].min(w[1]), w[0].max(w[1]));
                    out.push(format!(
                        "rows {} and {}: two particles at one position",
                        a + 1,
                        b + 1
                    ));
                }
            }
        }
        if same > limit {
            out.push(format!("{} more coincident pairs", same - limit));
        }
        out
    }

    /// Refuses particles that cannot start a run ([`Particles::problems`], coincident particles
    /// among the rows `coincidence`) with an error located at the first bad row of `file`.
    pub fn check_start(
        &self,
        file: &Path,
        coincidence: Option<std::ops::Range<usize>>,
    ) -> Result<()> {
        let p = self.problems(1, coincidence);
        let Some(first) = p.first() else {
            return Ok(());
        };
        let row: usize = first
            .trim_start_matches("rows ")
            .trim_start_matches("row ")
            .split(|c: char| !c.is_ascii_digit())
            .next()
            .and_then(|n| n.parse().ok())
            .unwrap_or(0);
        Err(Error::parse(
            Location::new(file, row),
            "particles",
            "finite values, masses and densities > 0, one particle per position",
            first.clone(),
        ))
    }

    /// The columns in file order.
    pub fn columns(&self) -> Vec<&Vec<f64>> {
        match self.dim {
            Dim::Two => vec![
                &self.x, &self.z, &self.u, &self.w, &self.rho, &self.p, &self.m,
            ],
            Dim::Three => vec![
                &self.x, &self.y, &self.z, &self.u, &self.v, &self.w, &self.rho, &self.p, &self.m,
            ],
        }
    }

    fn columns_mut(&mut self) -> Vec<&mut Vec<f64>> {
        match self.dim {
            Dim::Two => vec![
                &mut self.x,
                &mut self.z,
                &mut self.u,
                &mut self.w,
                &mut self.rho,
                &mut self.p,
                &mut self.m,
            ],
            Dim::Three => vec![
                &mut self.x,
                &mut self.y,
                &mut self.z,
                &mut self.u,
                &mut self.v,
                &mut self.w,
                &mut self.rho,
                &mut self.p,
                &mut self.m,
            ],
        }
    }

    /// Parses a text particle file. With `dim` None the dimension is taken from the first row
    /// (7 or 9 columns); otherwise rows must have that dimension's column count.
    pub fn parse(file: &Path, text: &str, dim: Option<Dim>) -> Result<Self> {
        let allowed: &[usize] = match dim {
            Some(Dim::Two) => &[7],
            Some(Dim::Three) => &[9],
            None => &[7, 9],
        };
        let rows = read_rows(file, text, 0, allowed, &column_names)?;
        let dim = match rows.ncols {
            9 => Dim::Three,
            7 => Dim::Two,
            _ => {
                return Err(Error::parse(
                    Location::new(file, 1),
                    "particle rows",
                    "at least one row of 7 (2D) or 9 (3D) values",
                    "an empty file",
                ))
            }
        };
        let mut out = Self::new(dim);
        let n = rows.nrows();
        let nc = rows.ncols;
        for (c, col) in out.columns_mut().into_iter().enumerate() {
            col.reserve_exact(n);
            col.extend((0..n).map(|i| rows.values[i * nc + c]));
        }
        Ok(out)
    }

    /// Reads a text particle file.
    pub fn read(path: &Path, dim: Option<Dim>) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?, dim)
    }

    /// The text file, `7e16.8` / `9e16.8` rows, as SPHysics writes it.
    pub fn to_text(&self) -> String {
        let cols = self.columns();
        let mut s = String::with_capacity(self.len() * (16 * cols.len() + 1));
        for i in 0..self.len() {
            for c in &cols {
                s.push_str(&e16_8(c[i]));
            }
            s.push('\n');
        }
        s
    }

    /// Writes the text file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }

    /// The binary (unformatted sequential) variant; `time` may be NaN.
    pub fn to_binary(&self, time: f64, endian: Endian) -> Vec<u8> {
        let mut out = Vec::new();
        let mut head = MAGIC.to_vec();
        head.extend(unformatted::i32_bytes(
            &[self.dim.n() as i32, self.len() as i32],
            endian,
        ));
        head.extend(unformatted::f64_bytes(&[time], endian));
        unformatted::write_record(&mut out, &head, endian);
        for c in self.columns() {
            unformatted::write_record(&mut out, &unformatted::f64_bytes(c, endian), endian);
        }
        out
    }

    /// Reads a particle file in either form: the binary variant ([`Particles::parse_binary`],
    /// recognised by its record marker) with its stored time, or the legacy text (time NaN).
    pub fn read_any(path: &Path) -> Result<(Self, f64)> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        if bytes.len() >= 12 && &bytes[4..12] == b"SPHPART1" {
            return Self::parse_binary(path, &bytes);
        }
        let text = crate::error::text_from_bytes(path, bytes)?;
        Ok((Self::parse(path, &text, None)?, f64::NAN))
    }

    /// Parses the binary variant; returns the state and its time.
    pub fn parse_binary(file: &Path, bytes: &[u8]) -> Result<(Self, f64)> {
        let (endian, recs) = unformatted::read_records(file, bytes)?;
        let bad = |field: &str, expected: String, found: String| {
            Error::parse(Location::new(file, 0), field, expected, found)
        };
        let head = recs[0];
        if head.len() != 24 || &head[..8] != MAGIC {
            return Err(bad(
                "record 1 (header)",
                "'SPHPART1', ndim, np, time (24 bytes)".into(),
                format!(
                    "{} bytes starting {:02x?}",
                    head.len(),
                    &head[..head.len().min(8)]
                ),
            ));
        }
        let ints = unformatted::i32s(&head[8..16], endian);
        let time = unformatted::f64s(&head[16..24], endian)[0];
        let dim = match ints[0] {
            2 => Dim::Two,
            3 => Dim::Three,
            d => return Err(bad("record 1 ndim", "2 or 3".into(), d.to_string())),
        };
        let np = usize::try_from(ints[1])
            .map_err(|_| bad("record 1 np", "np ≥ 0".into(), ints[1].to_string()))?;
        let mut out = Self::new(dim);
        let ncols = 2 * dim.n() + 3;
        if recs.len() != ncols + 1 {
            return Err(bad(
                "records",
                format!("{} column records after the header", ncols),
                format!("{}", recs.len() - 1),
            ));
        }
        for (k, col) in out.columns_mut().into_iter().enumerate() {
            let r = recs[k + 1];
            if r.len() != 8 * np {
                return Err(bad(
                    &format!(
                        "record {} ({})",
                        k + 2,
                        column_names(ncols).split(' ').nth(k).unwrap_or("")
                    ),
                    format!("{np} REAL(8) values ({} bytes)", 8 * np),
                    format!("{} bytes", r.len()),
                ));
            }
            *col = unformatted::f64s(r, endian);
        }
        Ok((out, time))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn six_columns_in_3d_part_is_located() {
        let row9 = "  0.1E+00".repeat(9);
        let text = format!("{row9}\n  0.1E+00  0.1E+00  0.1E+00  0.1E+00  0.1E+00  0.1E+00\n");
        let e = Particles::parse(Path::new("PART_0001"), &text, Some(Dim::Three))
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "PART_0001:2: row 2: expected 9 values (x y z u v w rho p m (3D)) like the rows \
             before, found 6 values"
        );
    }

    #[test]
    fn binary_round_trip() {
        let mut p = Particles::new(Dim::Three);
        for c in p.columns_mut() {
            c.extend([1.0, -2.5, 1e-9]);
        }
        for e in [Endian::Little, Endian::Big] {
            let b = p.to_binary(0.25, e);
            let (q, t) = Particles::parse_binary(Path::new("b"), &b).unwrap();
            assert_eq!(q, p);
            assert_eq!(t, 0.25);
        }
    }
}
