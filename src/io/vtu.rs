//! ParaView output: one VTK XML UnstructuredGrid (`.vtu`) file per particle frame and a
//! ParaView Collection (`.pvd`) that lists the frames with their times.
//!
//! Each `.vtu` holds one `VTK_VERTEX` cell per particle. All arrays are stored as **raw
//! appended binary** (`<AppendedData encoding="raw">`, `header_type="UInt64"`,
//! `byte_order="LittleEndian"`): after the `_` marker, each array is an 8-byte little-endian
//! byte count followed by its values, at the byte offset its `DataArray` element names.
//!
//! | array                | type            | content                                        |
//! |----------------------|-----------------|------------------------------------------------|
//! | `Points`             | Float64 × 3     | (x, y, z); in 2D (x, 0, z), z stays vertical   |
//! | `velocity`           | Float64 × 3     | (u, v, w); in 2D (u, 0, w)                     |
//! | `density`            | Float64         | ρ (`rhop`)                                     |
//! | `pressure`           | Float64         | p                                              |
//! | `mass`               | Float64         | m (`pm`)                                       |
//! | `kind`               | UInt8           | [`Kind::code`](crate::io::kinds::Kind::code): 0 fixed, 1 moving, 2 floating, 3 fluid |
//! | `index`              | Int64           | the 1-based SPHysics particle number           |
//! | `connectivity`       | Int64           | 0, 1, …, np − 1                                |
//! | `offsets`            | Int64           | 1, 2, …, np                                    |
//! | `types`              | UInt8           | 1 (`VTK_VERTEX`)                               |
//!
//! When the frame's time is known it is stored as the field-data array `TimeValue`, which
//! ParaView shows as the dataset's time.

use std::fmt::Write as _;
use std::path::Path;

use crate::io::kinds::Kinds;
use crate::io::part::Particles;
use crate::io::Dim;
use crate::Result;

struct Appended {
    data: Vec<u8>,
}

impl Appended {
    /// Starts a new array of `nbytes` bytes; returns its offset.
    fn begin(&mut self, nbytes: usize) -> usize {
        let offset = self.data.len();
        self.data.extend_from_slice(&(nbytes as u64).to_le_bytes());
        self.data.reserve(nbytes);
        offset
    }

    fn f64s(&mut self, values: impl ExactSizeIterator<Item = f64>) -> usize {
        let offset = self.begin(8 * values.len());
        for v in values {
            self.data.extend_from_slice(&v.to_le_bytes());
        }
        offset
    }

    fn i64s(&mut self, values: impl ExactSizeIterator<Item = i64>) -> usize {
        let offset = self.begin(8 * values.len());
        for v in values {
            self.data.extend_from_slice(&v.to_le_bytes());
        }
        offset
    }

    fn u8s(&mut self, values: impl ExactSizeIterator<Item = u8>) -> usize {
        let offset = self.begin(values.len());
        self.data.extend(values);
        offset
    }
}

/// A `DataArray` element pointing into the appended data.
fn data_array(xml: &mut String, indent: &str, ty: &str, name: &str, ncomp: usize, offset: usize) {
    let comps = if ncomp > 1 {
        format!(" NumberOfComponents=\"{ncomp}\"")
    } else {
        String::new()
    };
    let _ = writeln!(
        xml,
        "{indent}<DataArray type=\"{ty}\" Name=\"{name}\"{comps} format=\"appended\" \
         offset=\"{offset}\"/>"
    );
}

/// Escapes text for an XML attribute value.
fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A time as text that parses back to the same `f64` (shortest round-trip form).
fn time_text(t: f64) -> String {
    format!("{t:?}")
}

/// The `.vtu` file of one particle frame: a VTK XML UnstructuredGrid with one `VTK_VERTEX`
/// cell per particle and raw appended binary arrays (see the module documentation).
///
/// In 2D the points are (x, 0, z) and the velocities (u, 0, w). `kinds` gives each particle's
/// `kind` code; `time`, when given and finite, is stored as the field data `TimeValue`.
/// Columns shorter than `x` (a malformed table built in code) read as NaN there.
pub fn vtu_bytes(p: &Particles, kinds: &Kinds, time: Option<f64>) -> Vec<u8> {
    let n = p.len();
    let two_d = p.dim == Dim::Two;
    let at = |c: &[f64], i: usize| c.get(i).copied().unwrap_or(f64::NAN);
    let lateral = |c: &[f64], i: usize| if two_d { 0.0 } else { at(c, i) };

    let mut app = Appended {
        data: Vec::with_capacity(n * (8 * 12 + 8 + 2) + 10 * 8),
    };
    let off_vel = app.f64s((0..3 * n).map(|k| {
        let i = k / 3;
        match k % 3 {
            0 => at(&p.u, i),
            1 => lateral(&p.v, i),
            _ => at(&p.w, i),
        }
    }));
    let off_rho = app.f64s((0..n).map(|i| at(&p.rho, i)));
    let off_p = app.f64s((0..n).map(|i| at(&p.p, i)));
    let off_m = app.f64s((0..n).map(|i| at(&p.m, i)));
    let off_kind = app.u8s((0..n).map(|i| kinds.of(i).code()));
    let off_index = app.i64s((0..n).map(|i| i as i64 + 1));
    let off_points = app.f64s((0..3 * n).map(|k| {
        let i = k / 3;
        match k % 3 {
            0 => at(&p.x, i),
            1 => lateral(&p.y, i),
            _ => at(&p.z, i),
        }
    }));
    let off_conn = app.i64s((0..n).map(|i| i as i64));
    let off_offsets = app.i64s((0..n).map(|i| i as i64 + 1));
    let off_types = app.u8s((0..n).map(|_| 1u8));

    let mut xml = String::with_capacity(2048);
    xml.push_str("<?xml version=\"1.0\"?>\n");
    xml.push_str(
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" \
         header_type=\"UInt64\">\n",
    );
    xml.push_str("  <UnstructuredGrid>\n");
    if let Some(t) = time.filter(|t| t.is_finite()) {
        xml.push_str("    <FieldData>\n");
        let _ = writeln!(
            xml,
            "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" \
             format=\"ascii\">{}</DataArray>",
            time_text(t)
        );
        xml.push_str("    </FieldData>\n");
    }
    let _ = writeln!(
        xml,
        "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">"
    );
    let ind = "        ";
    xml.push_str("      <PointData Scalars=\"density\" Vectors=\"velocity\">\n");
    data_array(&mut xml, ind, "Float64", "velocity", 3, off_vel);
    data_array(&mut xml, ind, "Float64", "density", 1, off_rho);
    data_array(&mut xml, ind, "Float64", "pressure", 1, off_p);
    data_array(&mut xml, ind, "Float64", "mass", 1, off_m);
    data_array(&mut xml, ind, "UInt8", "kind", 1, off_kind);
    data_array(&mut xml, ind, "Int64", "index", 1, off_index);
    xml.push_str("      </PointData>\n");
    xml.push_str("      <Points>\n");
    data_array(&mut xml, ind, "Float64", "Points", 3, off_points);
    xml.push_str("      </Points>\n");
    xml.push_str("      <Cells>\n");
    data_array(&mut xml, ind, "Int64", "connectivity", 1, off_conn);
    data_array(&mut xml, ind, "Int64", "offsets", 1, off_offsets);
    data_array(&mut xml, ind, "UInt8", "types", 1, off_types);
    xml.push_str("      </Cells>\n");
    xml.push_str("    </Piece>\n");
    xml.push_str("  </UnstructuredGrid>\n");
    xml.push_str("  <AppendedData encoding=\"raw\">\n   _");

    let mut out = Vec::with_capacity(xml.len() + app.data.len() + 40);
    out.extend_from_slice(xml.as_bytes());
    out.extend_from_slice(&app.data);
    out.extend_from_slice(b"\n  </AppendedData>\n</VTKFile>\n");
    out
}

/// Writes [`vtu_bytes`] to `path`.
pub fn write_vtu(path: &Path, p: &Particles, kinds: &Kinds, time: Option<f64>) -> Result<()> {
    crate::io::write_whole(path, vtu_bytes(p, kinds, time))
}

/// A ParaView Collection (`.pvd`) listing `entries` as `(time, file)` pairs, in the given
/// order. File names are written as given (relative names are relative to the `.pvd` file);
/// times in the shortest form that parses back to the same `f64`.
pub fn pvd_text(entries: &[(f64, String)]) -> String {
    let mut s = String::with_capacity(128 + 80 * entries.len());
    s.push_str("<?xml version=\"1.0\"?>\n");
    s.push_str("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    s.push_str("  <Collection>\n");
    for (t, file) in entries {
        let _ = writeln!(
            s,
            "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>",
            time_text(*t),
            xml_escape(file)
        );
    }
    s.push_str("  </Collection>\n");
    s.push_str("</VTKFile>\n");
    s
}

/// Writes [`pvd_text`] to `path`.
pub fn write_pvd(path: &Path, entries: &[(f64, String)]) -> Result<()> {
    crate::io::write_whole(path, pvd_text(entries))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::kinds::Kind;

    /// One array as a tiny independent reader sees it.
    #[derive(Debug)]
    struct Array {
        ty: String,
        ncomp: usize,
        bytes: Vec<u8>,
    }

    fn attr(tag: &str, name: &str) -> Option<String> {
        let key = format!(" {name}=\"");
        let start = tag.find(&key)? + key.len();
        let len = tag[start..].find('"')?;
        Some(tag[start..start + len].to_string())
    }

    /// Reads every appended `DataArray` by its `offset=` and the UInt64 length header.
    fn read_arrays(bytes: &[u8]) -> (String, std::collections::BTreeMap<String, Array>, usize) {
        let marker = b"<AppendedData encoding=\"raw\">";
        let pos = bytes
            .windows(marker.len())
            .position(|w| w == marker)
            .expect("AppendedData");
        let head = std::str::from_utf8(&bytes[..pos]).unwrap().to_string();
        let underscore = pos
            + marker.len()
            + bytes[pos + marker.len()..]
                .iter()
                .position(|&b| b == b'_')
                .unwrap();
        let base = underscore + 1;
        let mut out = std::collections::BTreeMap::new();
        for piece in head.split("<DataArray").skip(1) {
            let tag = &piece[..piece.find('>').unwrap()];
            let Some(offset) = attr(tag, "offset") else {
                continue;
            };
            let o = base + offset.parse::<usize>().unwrap();
            let len = u64::from_le_bytes(bytes[o..o + 8].try_into().unwrap()) as usize;
            out.insert(
                attr(tag, "Name").unwrap(),
                Array {
                    ty: attr(tag, "type").unwrap(),
                    ncomp: attr(tag, "NumberOfComponents").map_or(1, |s| s.parse().unwrap()),
                    bytes: bytes[o + 8..o + 8 + len].to_vec(),
                },
            );
        }
        let tail = std::str::from_utf8(&bytes[bytes.len() - 30..]).unwrap();
        assert!(tail.ends_with("</AppendedData>\n</VTKFile>\n"), "{tail:?}");
        (head, out, base)
    }

    fn f64s(a: &Array) -> Vec<f64> {
        assert_eq!(a.ty, "Float64");
        a.bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect()
    }

    fn i64s(a: &Array) -> Vec<i64> {
        assert_eq!(a.ty, "Int64");
        a.bytes
            .chunks_exact(8)
            .map(|c| i64::from_le_bytes(c.try_into().unwrap()))
            .collect()
    }

    fn sample(dim: Dim) -> Particles {
        let mut p = Particles::new(dim);
        let n = 5;
        for i in 0..n {
            let f = i as f64;
            p.x.push(0.1 * f + 1e-9);
            p.z.push(-0.3 * f);
            p.u.push(1.5 - f);
            p.w.push(f * f * 1e-7);
            p.rho.push(1000.0 + f / 3.0);
            p.p.push(-12.5 * f);
            p.m.push(0.02 + f);
            if dim == Dim::Three {
                p.y.push(7.0 + f);
                p.v.push(-f / 7.0);
            }
        }
        p
    }

    fn check(dim: Dim) {
        let p = sample(dim);
        let kinds = Kinds {
            nbf: 1,
            nbfm: 2,
            nb: 3,
            np: 5,
        };
        let bytes = vtu_bytes(&p, &kinds, Some(0.125));
        let (head, a, base) = read_arrays(&bytes);
        assert!(head.contains("header_type=\"UInt64\""));
        assert!(head.contains("byte_order=\"LittleEndian\""));
        assert!(head.contains("NumberOfPoints=\"5\" NumberOfCells=\"5\""));
        assert!(head.contains(
            "<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" \
             format=\"ascii\">0.125</DataArray>"
        ));
        let lat = |c: &[f64], i: usize| if dim == Dim::Two { 0.0 } else { c[i] };
        let pts = f64s(&a["Points"]);
        assert_eq!(a["Points"].ncomp, 3);
        assert_eq!(pts.len(), 15);
        let vel = f64s(&a["velocity"]);
        assert_eq!(a["velocity"].ncomp, 3);
        assert_eq!(vel.len(), 15);
        for i in 0..5 {
            assert_eq!(pts[3 * i..3 * i + 3], [p.x[i], lat(&p.y, i), p.z[i]]);
            assert_eq!(vel[3 * i..3 * i + 3], [p.u[i], lat(&p.v, i), p.w[i]]);
        }
        assert_eq!(f64s(&a["density"]), p.rho);
        assert_eq!(f64s(&a["pressure"]), p.p);
        assert_eq!(f64s(&a["mass"]), p.m);
        assert_eq!(a["kind"].ty, "UInt8");
        assert_eq!(a["kind"].bytes, [0, 1, 2, 3, 3]);
        assert_eq!(
            a["kind"].bytes[4],
            Kind::Fluid.code(),
            "codes are Kind::code()"
        );
        assert_eq!(i64s(&a["index"]), [1, 2, 3, 4, 5]);
        assert_eq!(i64s(&a["connectivity"]), [0, 1, 2, 3, 4]);
        assert_eq!(i64s(&a["offsets"]), [1, 2, 3, 4, 5]);
        assert_eq!(a["types"].ty, "UInt8");
        assert_eq!(a["types"].bytes, [1; 5]);
        assert_eq!(a.len(), 10);
        // Arrays are contiguous: the last one ends where the appended data ends.
        let total: usize = a.values().map(|x| 8 + x.bytes.len()).sum();
        assert_eq!(&bytes[base + total..], b"\n  </AppendedData>\n</VTKFile>\n");
    }

    #[test]
    fn vtu_2d_reads_back() {
        check(Dim::Two);
    }

    #[test]
    fn vtu_3d_reads_back() {
        check(Dim::Three);
    }

    #[test]
    fn no_time_no_field_data_and_empty_tables() {
        let p = sample(Dim::Two);
        let kinds = Kinds {
            nbf: 0,
            nbfm: 0,
            nb: 0,
            np: 5,
        };
        let b = vtu_bytes(&p, &kinds, None);
        assert!(!String::from_utf8_lossy(&b).contains("FieldData"));
        let nan = vtu_bytes(&p, &kinds, Some(f64::NAN));
        assert_eq!(nan, b);
        let (_, a, _) = read_arrays(&vtu_bytes(&Particles::new(Dim::Three), &kinds, Some(0.0)));
        assert!(a.values().all(|x| x.bytes.is_empty()));
        // A short column reads as NaN instead of panicking.
        let mut bad = sample(Dim::Three);
        bad.rho.truncate(2);
        let (_, a, _) = read_arrays(&vtu_bytes(&bad, &kinds, None));
        let rho = f64s(&a["density"]);
        assert_eq!(rho.len(), 5);
        assert!(rho[2].is_nan() && rho[1] == bad.rho[1]);
    }

    #[test]
    fn pvd_lists_times_that_round_trip() {
        let t = [0.0, f64::from(0.1f32), 1.0 / 3.0, 2.5e-7];
        let e: Vec<(f64, String)> = t
            .iter()
            .enumerate()
            .map(|(i, &t)| (t, format!("PART_{i:04}&.vtu")))
            .collect();
        let s = pvd_text(&e);
        assert!(s.starts_with("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\""));
        let got: Vec<f64> = s
            .split("timestep=\"")
            .skip(1)
            .map(|x| x[..x.find('"').unwrap()].parse().unwrap())
            .collect();
        assert_eq!(got, t);
        assert!(s.contains("file=\"PART_0001&amp;.vtu\"/>"));
    }
}
