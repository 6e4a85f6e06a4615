//! The exact-resume checkpoint (docs/formats.md §5.5): everything the next step reads, in
//! full precision, written at every output time as `CHECKPOINT` in the run folder, so that
//! `sphysics run DIR --resume` continues to the byte-identical result of the uninterrupted
//! run. SPHysics' own RESTART keeps 8 digits and restarts approximately; this does not.
//!
//! The file is little-endian binary: the magic `SPHCKPT1`, a format version, the dimension,
//! the particle count and a fingerprint of the case (INDAT without its tmax), then the
//! sections in a fixed order — the clock and the main loop's counters, the particles and the
//! step's internals, the integrator's history, and each observer's state by name.

use crate::error::{Error, Location, Result};
use byteorder::{ByteOrder, LittleEndian};
use nalgebra::{SMatrix, SVector};
use std::path::{Path, PathBuf};

/// The checkpoint's file name in the run folder.
pub const FILE: &str = "CHECKPOINT";

/// The first bytes of a checkpoint.
pub const MAGIC: &[u8; 8] = b"SPHCKPT1";

/// The format version this build writes and reads.
pub const VERSION: u32 = 1;

/// What the checkpoint is written into.
#[derive(Debug, Default)]
pub struct Writer {
    /// The bytes so far.
    pub bytes: Vec<u8>,
}

impl Writer {
    /// One byte.
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    /// A u32.
    pub fn u32(&mut self, v: u32) {
        let mut b = [0; 4];
        LittleEndian::write_u32(&mut b, v);
        self.bytes.extend_from_slice(&b);
    }
    /// A u64.
    pub fn u64(&mut self, v: u64) {
        let mut b = [0; 8];
        LittleEndian::write_u64(&mut b, v);
        self.bytes.extend_from_slice(&b);
    }
    /// An i64.
    pub fn i64(&mut self, v: i64) {
        self.u64(v as u64);
    }
    /// A usize (as u64).
    pub fn usize(&mut self, v: usize) {
        self.u64(v as u64);
    }
    /// An f32, bit for bit.
    pub fn f32(&mut self, v: f32) {
        self.u32(v.to_bits());
    }
    /// An f64, bit for bit.
    pub fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    /// A length-prefixed slice of f64.
    pub fn f64s(&mut self, v: &[f64]) {
        self.usize(v.len());
        for &x in v {
            self.f64(x);
        }
    }
    /// A length-prefixed slice of bytes.
    pub fn u8s(&mut self, v: &[u8]) {
        self.usize(v.len());
        self.bytes.extend_from_slice(v);
    }
    /// A length-prefixed slice of usize.
    pub fn usizes(&mut self, v: &[usize]) {
        self.usize(v.len());
        for &x in v {
            self.usize(x);
        }
    }
    /// A length-prefixed slice of vectors.
    pub fn vecs<const D: usize>(&mut self, v: &[SVector<f64, D>]) {
        self.usize(v.len());
        for x in v {
            for &c in x.iter() {
                self.f64(c);
            }
        }
    }
    /// A length-prefixed slice of matrices (column-major).
    pub fn mats<const D: usize>(&mut self, v: &[SMatrix<f64, D, D>]) {
        self.usize(v.len());
        for m in v {
            for &c in m.iter() {
                self.f64(c);
            }
        }
    }
    /// A length-prefixed UTF-8 string.
    pub fn str(&mut self, s: &str) {
        self.u8s(s.as_bytes());
    }
    /// A boolean.
    pub fn bool(&mut self, b: bool) {
        self.u8(u8::from(b));
    }
}

/// What a checkpoint is read from; every error names the file and the byte offset.
pub struct Reader<'a> {
    file: PathBuf,
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// A reader over the bytes of `file`.
    pub fn new(file: &Path, bytes: &'a [u8]) -> Self {
        Self {
            file: file.to_path_buf(),
            bytes,
            pos: 0,
        }
    }

    /// An error at the current offset.
    pub fn error(&self, what: &str, expected: &str, found: String) -> Error {
        Error::parse(
            Location::new(&self.file, 0),
            format!("{what} at byte {}", self.pos),
            expected,
            found,
        )
    }

    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8]> {
        if self.bytes.len() - self.pos < n {
            return Err(self.error(
                what,
                &format!("{n} more bytes"),
                format!("the end of the file ({} bytes)", self.bytes.len()),
            ));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    /// One byte.
    pub fn u8(&mut self, what: &str) -> Result<u8> {
        Ok(self.take(1, what)?[0])
    }
    /// A u32.
    pub fn u32(&mut self, what: &str) -> Result<u32> {
        Ok(LittleEndian::read_u32(self.take(4, what)?))
    }
    /// A u64.
    pub fn u64(&mut self, what: &str) -> Result<u64> {
        Ok(LittleEndian::read_u64(self.take(8, what)?))
    }
    /// An i64.
    pub fn i64(&mut self, what: &str) -> Result<i64> {
        Ok(self.u64(what)? as i64)
    }
    /// A usize.
    pub fn usize(&mut self, what: &str) -> Result<usize> {
        let v = self.u64(what)?;
        usize::try_from(v).map_err(|_| self.error(what, "a count", v.to_string()))
    }
    /// An f32.
    pub fn f32(&mut self, what: &str) -> Result<f32> {
        Ok(f32::from_bits(self.u32(what)?))
    }
    /// An f64.
    pub fn f64(&mut self, what: &str) -> Result<f64> {
        Ok(f64::from_bits(self.u64(what)?))
    }
    /// A boolean.
    pub fn bool(&mut self, what: &str) -> Result<bool> {
        Ok(self.u8(what)? != 0)
    }
    /// A length, checked against `expected` when given and against the bytes left.
    fn len(&mut self, what: &str, expected: Option<usize>, item: usize) -> Result<usize> {
        let n = self.usize(what)?;
        if let Some(e) = expected {
            if n != e {
                return Err(self.error(what, &format!("{e} entries"), n.to_string()));
            }
        }
        if n.saturating_mul(item) > self.bytes.len() - self.pos {
            return Err(self.error(what, "a length within the file", n.to_string()));
        }
        Ok(n)
    }
    /// A length-prefixed slice of f64 (of `n` entries when given).
    pub fn f64s(&mut self, what: &str, n: Option<usize>) -> Result<Vec<f64>> {
        let n = self.len(what, n, 8)?;
        (0..n).map(|_| self.f64(what)).collect()
    }
    /// A length-prefixed slice of bytes.
    pub fn u8s(&mut self, what: &str, n: Option<usize>) -> Result<Vec<u8>> {
        let n = self.len(what, n, 1)?;
        Ok(self.take(n, what)?.to_vec())
    }
    /// A length-prefixed slice of usize.
    pub fn usizes(&mut self, what: &str) -> Result<Vec<usize>> {
        let n = self.len(what, None, 8)?;
        (0..n).map(|_| self.usize(what)).collect()
    }
    /// A length-prefixed slice of vectors (of `n` entries when given).
    pub fn vecs<const D: usize>(
        &mut self,
        what: &str,
        n: Option<usize>,
    ) -> Result<Vec<SVector<f64, D>>> {
        let n = self.len(what, n, 8 * D)?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let mut v = SVector::<f64, D>::zeros();
            for c in v.iter_mut() {
                *c = self.f64(what)?;
            }
            out.push(v);
        }
        Ok(out)
    }
    /// A length-prefixed slice of matrices (of `n` entries when given).
    pub fn mats<const D: usize>(
        &mut self,
        what: &str,
        n: Option<usize>,
    ) -> Result<Vec<SMatrix<f64, D, D>>> {
        let n = self.len(what, n, 8 * D * D)?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let mut m = SMatrix::<f64, D, D>::zeros();
            for c in m.iter_mut() {
                *c = self.f64(what)?;
            }
            out.push(m);
        }
        Ok(out)
    }
    /// A length-prefixed string.
    pub fn str(&mut self, what: &str) -> Result<String> {
        let b = self.u8s(what, None)?;
        String::from_utf8(b).map_err(|_| self.error(what, "UTF-8 text", "other bytes".into()))
    }
    /// Whether every byte has been read.
    pub fn at_end(&self) -> bool {
        self.pos == self.bytes.len()
    }
}

/// The FNV-1a hash of `bytes`: the case fingerprint.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_round_trip_bit_for_bit_and_short_files_are_located() {
        let mut w = Writer::default();
        w.f32(0.1);
        w.f64(f64::NAN);
        w.f64s(&[1.0, -0.0, 1e-300]);
        w.vecs(&[SVector::<f64, 2>::new(1.0, 2.0)]);
        w.mats(&[SMatrix::<f64, 2, 2>::new(1.0, 2.0, 3.0, 4.0)]);
        w.str("PC");
        w.usizes(&[3, 4]);
        w.bool(true);
        let p = Path::new("CHECKPOINT");
        let mut r = Reader::new(p, &w.bytes);
        assert_eq!(r.f32("a").unwrap().to_bits(), 0.1f32.to_bits());
        assert!(r.f64("b").unwrap().is_nan());
        let v = r.f64s("c", Some(3)).unwrap();
        assert_eq!(v[1].to_bits(), (-0.0f64).to_bits());
        assert_eq!(r.vecs::<2>("d", None).unwrap()[0][1], 2.0);
        assert_eq!(
            r.mats::<2>("e", None).unwrap()[0],
            SMatrix::<f64, 2, 2>::new(1.0, 2.0, 3.0, 4.0)
        );
        assert_eq!(r.str("f").unwrap(), "PC");
        assert_eq!(r.usizes("g").unwrap(), [3, 4]);
        assert!(r.bool("h").unwrap());
        assert!(r.at_end());
        let mut short = Reader::new(p, &w.bytes[..6]);
        short.f32("a").unwrap();
        let e = short.f64("b").unwrap_err().to_string();
        assert_eq!(
            e,
            "CHECKPOINT: b at byte 4: expected 8 more bytes, found the end of the file (6 bytes)"
        );
        let mut wrong = Reader::new(p, &w.bytes[12..]);
        let e = wrong.f64s("c", Some(2)).unwrap_err().to_string();
        assert!(e.contains("expected 2 entries, found 3"), "{e}");
    }
}
