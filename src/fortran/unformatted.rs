//! Fortran unformatted sequential files: each record is a 4-byte length marker, the payload,
//! and the same marker again (gfortran's default, `-frecord-marker=4`), in either byte order.

use crate::error::{Error, Location, Result};
use byteorder::{BigEndian, ByteOrder, LittleEndian, WriteBytesExt};
use std::path::Path;

/// Byte order of an unformatted file.
///
/// SPHysics: none (gfortran's `-fconvert=` option / `CONVERT=` specifier).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Endian {
    /// Little-endian (x86, ARM Linux: gfortran's native order here).
    #[default]
    Little,
    /// Big-endian (`-fconvert=big-endian`).
    Big,
}

/// Appends one record holding `payload` to `out`.
pub fn write_record(out: &mut Vec<u8>, payload: &[u8], endian: Endian) {
    let n = u32::try_from(payload.len()).expect("record under 2 GiB");
    match endian {
        Endian::Little => out.write_u32::<LittleEndian>(n),
        Endian::Big => out.write_u32::<BigEndian>(n),
    }
    .expect("writing to a Vec cannot fail");
    out.extend_from_slice(payload);
    match endian {
        Endian::Little => out.write_u32::<LittleEndian>(n),
        Endian::Big => out.write_u32::<BigEndian>(n),
    }
    .expect("writing to a Vec cannot fail");
}

/// Splits an unformatted sequential file into its records, detecting the byte order from the
/// first record's markers.
pub fn read_records<'a>(file: &Path, bytes: &'a [u8]) -> Result<(Endian, Vec<&'a [u8]>)> {
    let endian = detect(bytes).ok_or_else(|| {
        Error::parse(
            Location::new(file, 0),
            "record 1 length marker",
            "a Fortran unformatted sequential file (matching 4-byte record markers)",
            if bytes.len() < 8 {
                format!("{} bytes", bytes.len())
            } else {
                format!("marker bytes {:02x?}", &bytes[..4])
            },
        )
    })?;
    let get = |b: &[u8]| match endian {
        Endian::Little => LittleEndian::read_u32(b),
        Endian::Big => BigEndian::read_u32(b),
    } as usize;
    let mut recs = Vec::new();
    let mut pos = 0;
    while pos < bytes.len() {
        let k = recs.len() + 1;
        let bad = |what: String| {
            Error::parse(
                Location::new(file, 0),
                format!("record {k} (at byte {pos})"),
                "a complete record with matching length markers",
                what,
            )
        };
        if pos + 4 > bytes.len() {
            return Err(bad(format!("{} trailing bytes", bytes.len() - pos)));
        }
        let n = get(&bytes[pos..pos + 4]);
        if pos + 8 + n > bytes.len() {
            return Err(bad(format!(
                "a length marker of {n} bytes with only {} left",
                bytes.len() - pos - 4
            )));
        }
        let tail = get(&bytes[pos + 4 + n..pos + 8 + n]);
        if tail != n {
            return Err(bad(format!(
                "leading marker {n} but trailing marker {tail}"
            )));
        }
        recs.push(&bytes[pos + 4..pos + 4 + n]);
        pos += 8 + n;
    }
    Ok((endian, recs))
}

fn detect(bytes: &[u8]) -> Option<Endian> {
    if bytes.len() < 8 {
        return None;
    }
    for e in [Endian::Little, Endian::Big] {
        let n = match e {
            Endian::Little => LittleEndian::read_u32(bytes),
            Endian::Big => BigEndian::read_u32(bytes),
        } as usize;
        if bytes.len() >= n + 8 {
            let t = match e {
                Endian::Little => LittleEndian::read_u32(&bytes[n + 4..]),
                Endian::Big => BigEndian::read_u32(&bytes[n + 4..]),
            } as usize;
            if t == n {
                return Some(e);
            }
        }
    }
    None
}

/// Reads f64 values from a record payload.
pub fn f64s(payload: &[u8], endian: Endian) -> Vec<f64> {
    payload
        .chunks_exact(8)
        .map(|c| match endian {
            Endian::Little => LittleEndian::read_f64(c),
            Endian::Big => BigEndian::read_f64(c),
        })
        .collect()
}

/// Encodes f64 values as a record payload.
pub fn f64_bytes(values: &[f64], endian: Endian) -> Vec<u8> {
    let mut out = vec![0u8; values.len() * 8];
    match endian {
        Endian::Little => LittleEndian::write_f64_into(values, &mut out),
        Endian::Big => BigEndian::write_f64_into(values, &mut out),
    }
    out
}

/// Reads i32 values from a record payload.
pub fn i32s(payload: &[u8], endian: Endian) -> Vec<i32> {
    payload
        .chunks_exact(4)
        .map(|c| match endian {
            Endian::Little => LittleEndian::read_i32(c),
            Endian::Big => BigEndian::read_i32(c),
        })
        .collect()
}

/// Encodes i32 values as payload bytes.
pub fn i32_bytes(values: &[i32], endian: Endian) -> Vec<u8> {
    let mut out = vec![0u8; values.len() * 4];
    match endian {
        Endian::Little => LittleEndian::write_i32_into(values, &mut out),
        Endian::Big => BigEndian::write_i32_into(values, &mut out),
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_round_trip_both_orders() {
        for e in [Endian::Little, Endian::Big] {
            let mut buf = Vec::new();
            write_record(&mut buf, &i32_bytes(&[3, 7], e), e);
            write_record(&mut buf, &f64_bytes(&[1.5, -2.0, 1e-300], e), e);
            let (found, recs) = read_records(Path::new("x"), &buf).unwrap();
            assert_eq!(found, e);
            assert_eq!(i32s(recs[0], e), vec![3, 7]);
            assert_eq!(f64s(recs[1], e), vec![1.5, -2.0, 1e-300]);
        }
    }

    #[test]
    fn truncated_record_is_located() {
        let mut buf = Vec::new();
        write_record(&mut buf, &[1, 2, 3, 4, 5, 6, 7, 8], Endian::Little);
        write_record(&mut buf, &[0; 16], Endian::Little);
        buf.truncate(buf.len() - 3);
        let e = read_records(Path::new("x"), &buf).unwrap_err().to_string();
        assert!(e.contains("record 2"), "{e}");
    }
}
