//! Legacy post-processing compatibility: our output files must be read by the programs that
//! read SPHysics' files, exactly as they read them.
//!
//! - SPHysics' MATLAB routines `load` matlabin and PART_nnnn (a rectangular numeric ASCII
//!   matrix), and read DT with `textread(file,'%f %f %f %f','headerlines',1)`.
//! - PART2VTU (Fortran) reads PART files with the fixed format `(7e16.8)` (2D) / `(9e16.8)`
//!   (3D), np rows.
//! - PySPH's SPHysics reader uses `numpy.loadtxt` on IPART/PART and takes INDAT records 22–28
//!   (dx, dy, dz, h, np, nb, nbf) line by line.
//!
//! Octave is not installed here or in CI, so the MATLAB readers are emulated in Rust (below,
//! written from the format descriptions in `../shared/reference/FORMATS.md`, not with the
//! crate's own parsers). The fixed-format reader is strict: it accepts exactly what gfortran's
//! `Ew.d` editing writes (FORMATS.md §5.2), a subset of what a Fortran read accepts, so any
//! deviation of our writer fails. The numpy side is `tests/python/legacy_readers.py`, run with
//! `python3`; without python3 or numpy the test fails when `CI` is set and is skipped (with a
//! note on stderr) otherwise.
//!
//! Every reader is first run over the original Fortran's own files in `../shared/fixtures` (a
//! reader that rejects them is wrong), then over the files of a short 2D run (legacy case 1)
//! and a short 3D run (`tests/tank_3d.txt`). Unit tests show that each reader rejects the
//! deviations it is meant to catch.

mod common;

use sphysics::io::indat::Indat;
use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

// ---------------------------------------------------------------------------------------------
// Strict readers
// ---------------------------------------------------------------------------------------------

/// One `e16.8` field as gfortran writes it (FORMATS.md §5.2): `  0.dddddddd E±ee` (two blanks,
/// or a blank and `-`; mantissa in [0.1, 1) with 8 digits; zero is `0.00000000E+00`), or, for a
/// 3-digit exponent, `0.dddddddd±eee` with the `E` dropped. Returns the value.
fn e16_8(f: &str) -> Result<f64, String> {
    let b = f.as_bytes();
    if b.len() != 16 {
        return Err(format!("field {f:?} is {} characters, not 16", b.len()));
    }
    if b[0] != b' ' || !(b[1] == b' ' || b[1] == b'-') {
        return Err(format!(
            "field {f:?} does not start with two blanks or ' -'"
        ));
    }
    if &b[2..4] != b"0." {
        return Err(format!(
            "field {f:?}: mantissa does not start with '0.' in column 3"
        ));
    }
    if !b[4..12].iter().all(u8::is_ascii_digit) {
        return Err(format!("field {f:?}: mantissa is not 8 digits"));
    }
    let exp: i32 = if b[12] == b'E' {
        if !(b[13] == b'+' || b[13] == b'-') || !b[14..16].iter().all(u8::is_ascii_digit) {
            return Err(format!("field {f:?}: exponent is not E±dd"));
        }
        f[13..16].parse().unwrap()
    } else if b[12] == b'+' || b[12] == b'-' {
        // gfortran drops the E only when the exponent needs 3 digits.
        if !b[13..16].iter().all(u8::is_ascii_digit) {
            return Err(format!("field {f:?}: exponent is neither E±dd nor ±ddd"));
        }
        let e: i32 = f[12..16].parse().unwrap();
        if e.abs() <= 99 {
            return Err(format!(
                "field {f:?}: 3-digit exponent without E for |e| <= 99"
            ));
        }
        e
    } else {
        return Err(format!("field {f:?}: no exponent in columns 13-16"));
    };
    let zero = b[4..12].iter().all(|&c| c == b'0');
    if zero && exp != 0 {
        return Err(format!("field {f:?}: zero mantissa with exponent {exp}"));
    }
    if !zero && b[4] == b'0' {
        return Err(format!("field {f:?}: mantissa not normalised to [0.1, 1)"));
    }
    let v: f64 = format!(
        "{}0.{}e{exp}",
        if b[1] == b'-' { "-" } else { "" },
        &f[4..12]
    )
    .parse()
    .unwrap();
    Ok(v)
}

/// A file read the way PART2VTU reads it with `read(unit,'(ne16.8)')`, strictly: LF line ends
/// (the Fortran writes LF), every line exactly n·16 characters with no trailing blank or CR,
/// every field a gfortran `e16.8` item, a final LF, no blank line. Returns the rows.
fn read_fixed(text: &str, n: usize) -> Result<Vec<Vec<f64>>, String> {
    if text.is_empty() {
        return Err("empty file".into());
    }
    let Some(body) = text.strip_suffix('\n') else {
        return Err("the last record has no line end".into());
    };
    let mut rows = Vec::new();
    for (k, line) in body.split('\n').enumerate() {
        let ln = k + 1;
        if line.contains('\r') {
            return Err(format!(
                "line {ln}: CR in the line (the Fortran writes LF only)"
            ));
        }
        if !line.is_ascii() {
            return Err(format!("line {ln}: non-ASCII characters"));
        }
        if line.len() != 16 * n {
            return Err(format!(
                "line {ln}: {} characters, not {n}x16 = {} ({line:?})",
                line.len(),
                16 * n
            ));
        }
        let mut row = Vec::with_capacity(n);
        for j in 0..n {
            row.push(e16_8(&line[16 * j..16 * (j + 1)]).map_err(|e| format!("line {ln}: {e}"))?);
        }
        rows.push(row);
    }
    Ok(rows)
}

/// A numeric token MATLAB's `load` (and C's `%f`) reads as one number:
/// `[+-]digits[.digits][e[+-]digits]` or `[+-].digits[...]`. Inf and NaN are refused (they are
/// never valid data here).
fn numeric_token(t: &str) -> Option<f64> {
    let b = t.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let s = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    let mut digits = i - s;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        let s = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        digits += i - s;
    }
    if digits == 0 {
        return None;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        let s = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        if i == s {
            return None;
        }
    }
    if i != b.len() {
        return None;
    }
    t.parse().ok()
}

/// MATLAB `load` of an ASCII file, strictly: every line holds the same number (≥ 1) of
/// blank-separated numeric tokens; no header, no blank line anywhere, no CR, a final LF.
fn matlab_load(text: &str) -> Result<Vec<Vec<f64>>, String> {
    let Some(body) = text.strip_suffix('\n') else {
        return Err("empty file or no final line end".into());
    };
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for (k, line) in body.split('\n').enumerate() {
        let ln = k + 1;
        if line.contains('\r') {
            return Err(format!("line {ln}: CR"));
        }
        let toks: Vec<&str> = line.split([' ', '\t']).filter(|t| !t.is_empty()).collect();
        if toks.is_empty() {
            return Err(format!("line {ln}: blank line"));
        }
        let row = toks
            .iter()
            .map(|t| numeric_token(t).ok_or_else(|| format!("line {ln}: {t:?} is not a number")))
            .collect::<Result<Vec<f64>, String>>()?;
        if let Some(r0) = rows.first() {
            if r0.len() != row.len() {
                return Err(format!(
                    "line {ln}: {} columns, line 1 has {} (not rectangular)",
                    row.len(),
                    r0.len()
                ));
            }
        }
        rows.push(row);
    }
    Ok(rows)
}

/// The DT header line the Fortran writes (FORMATS.md §5.4).
const DT_HEADER: &str = " time dt1 dt2 dt_new";

/// MATLAB `textread(file,'%f %f %f %f','headerlines',1)` of DT, strictly: the header line is
/// the Fortran's (textread would silently drop a first data row in its place), then every line
/// holds exactly 4 `%f` tokens.
fn textread_dt(text: &str) -> Result<Vec<[f64; 4]>, String> {
    let Some(body) = text.strip_suffix('\n') else {
        return Err("empty file or no final line end".into());
    };
    let mut lines = body.split('\n');
    let head = lines.next().unwrap();
    if head != DT_HEADER {
        return Err(format!("header line is {head:?}, not {DT_HEADER:?}"));
    }
    let mut rows = Vec::new();
    for (k, line) in lines.enumerate() {
        let ln = k + 2;
        if line.contains('\r') {
            return Err(format!("line {ln}: CR"));
        }
        let toks: Vec<&str> = line.split([' ', '\t']).filter(|t| !t.is_empty()).collect();
        if toks.len() != 4 {
            return Err(format!(
                "line {ln}: {} tokens, not 4 ({line:?})",
                toks.len()
            ));
        }
        let mut row = [0.0; 4];
        for (j, t) in toks.iter().enumerate() {
            row[j] = numeric_token(t).ok_or_else(|| format!("line {ln}: {t:?} is not %f"))?;
        }
        rows.push(row);
    }
    Ok(rows)
}

/// One gfortran (≥ 4.5) list-directed REAL(4) item, 17 characters (FORMATS.md §5.1): a blank
/// and a 16-character field with 9 significant digits, F form plus 4 blanks when
/// 0.1 ≤ |x| < 1e9 or x = 0 (`0.00000000`), else `d.ddddddddE±dd` right-justified.
fn ld_r4_modern(slot: &str) -> Result<f64, String> {
    let bad = |why: &str| Err(format!("LD REAL(4) item {slot:?}: {why}"));
    if slot.len() != 17 || !slot.is_ascii() || !slot.starts_with(' ') {
        return bad("not a blank plus 16 characters");
    }
    let field = &slot[1..];
    if let Some(f) = field.strip_suffix("    ") {
        // F form, right-justified in 12 characters.
        let core = f.trim_start_matches(' ');
        if core.is_empty() || core.contains(' ') {
            return bad("F form not right-justified");
        }
        let unsigned = core.strip_prefix('-').unwrap_or(core);
        let Some((ip, fp)) = unsigned.split_once('.') else {
            return bad("F form without a decimal point");
        };
        if ip.is_empty()
            || !ip.bytes().all(|c| c.is_ascii_digit())
            || !fp.bytes().all(|c| c.is_ascii_digit())
        {
            return bad("F form is not digits.digits");
        }
        let v: f64 = core.parse().unwrap();
        if v == 0.0 {
            if unsigned != "0.00000000" {
                return bad("zero is not 0.00000000");
            }
        } else {
            let sig = format!("{ip}{fp}").trim_start_matches('0').len();
            if sig != 9 {
                return bad("F form without 9 significant digits");
            }
            if !(0.1..1e9).contains(&v.abs()) {
                return bad("F form outside 0.1 <= |x| < 1e9");
            }
        }
        Ok(v)
    } else {
        let core = field.trim_start_matches(' ');
        let b = core.strip_prefix('-').unwrap_or(core).as_bytes();
        let shape = b.len() == 14
            && (b'1'..=b'9').contains(&b[0])
            && b[1] == b'.'
            && b[2..10].iter().all(u8::is_ascii_digit)
            && b[10] == b'E'
            && (b[11] == b'+' || b[11] == b'-')
            && b[12..14].iter().all(u8::is_ascii_digit);
        if !shape {
            return bad("E form is not d.ddddddddE±dd");
        }
        let v: f64 = core.parse().unwrap();
        if (0.1..1e9).contains(&v.abs()) {
            return bad("E form for 0.1 <= |x| < 1e9");
        }
        Ok(v)
    }
}

/// One list-directed REAL(4) record of one item, in either gfortran generation: the modern
/// 17-character item (checked exactly) or the older 16-character one (the real SPHysicsgen_3D
/// INDAT; a blank and one numeric token with a decimal point). Returns (value, width).
fn ld_r4_record(line: &str) -> Result<(f64, usize), String> {
    match line.len() {
        17 => ld_r4_modern(line).map(|v| (v, 17)),
        16 => {
            let t = line.trim_start_matches(' ').trim_end_matches(' ');
            match numeric_token(t) {
                Some(v) if line.starts_with(' ') && t.contains('.') && !t.contains(' ') => {
                    Ok((v, 16))
                }
                _ => Err(format!("LD REAL(4) item {line:?} is not one number")),
            }
        }
        n => Err(format!(
            "LD REAL(4) item {line:?} is {n} characters, not 16 or 17"
        )),
    }
}

/// One list-directed integer record: 12 characters, right-justified.
fn ld_int_record(line: &str) -> Result<i64, String> {
    let t = line.trim_start_matches(' ');
    let digits = t.strip_prefix('-').unwrap_or(t);
    if line.len() != 12 || digits.is_empty() || !digits.bytes().all(|c| c.is_ascii_digit()) {
        return Err(format!(
            "LD integer record {line:?} is not 12 characters, right-justified"
        ));
    }
    Ok(t.parse().unwrap())
}

/// `es13.7`, as INDAT records 22–24: `d.dddddddE±dd`, no leading blank.
fn es13_7(line: &str) -> Result<f64, String> {
    let b = line.as_bytes();
    let ok = b.len() == 13
        && b[0].is_ascii_digit()
        && b[1] == b'.'
        && b[2..9].iter().all(u8::is_ascii_digit)
        && b[9] == b'E'
        && (b[10] == b'+' || b[10] == b'-')
        && b[11..13].iter().all(u8::is_ascii_digit);
    if !ok {
        return Err(format!("{line:?} is not es13.7 (d.dddddddE±dd)"));
    }
    Ok(line.parse().unwrap())
}

/// INDAT records 19–28 and 32, read line by line (record k is line k, as a PySPH-style reader
/// takes it), with the Fortran layout of each record checked.
#[derive(Debug, Clone, Copy)]
struct IndatRecs {
    vlx: f64,
    vly: f64,
    vlz: f64,
    dx: f64,
    dy: f64,
    dz: f64,
    h: f64,
    np: i64,
    nb: i64,
    nbf: i64,
    out: f64,
    /// Width of the REAL(4) records (17 modern, 16 legacy gfortran).
    r4_width: usize,
}

fn indat_records(text: &str, dim: Dim) -> Result<IndatRecs, String> {
    let body = text.strip_suffix('\n').ok_or("INDAT: no final line end")?;
    if body.contains('\r') {
        return Err("INDAT: CR line ends".into());
    }
    let lines: Vec<&str> = body.split('\n').collect();
    let allowed: &[usize] = match dim {
        Dim::Two => &[47],
        _ => &[47, 53],
    };
    if !allowed.contains(&lines.len()) {
        return Err(format!(
            "INDAT has {} records, expected {allowed:?}",
            lines.len()
        ));
    }
    let rec = |k: usize| lines[k - 1];
    let r4 = |k: usize| ld_r4_record(rec(k)).map_err(|e| format!("INDAT record {k}: {e}"));
    let int = |k: usize| ld_int_record(rec(k)).map_err(|e| format!("INDAT record {k}: {e}"));
    let es = |k: usize| es13_7(rec(k)).map_err(|e| format!("INDAT record {k}: {e}"));
    let (vlx, r4_width) = r4(19)?;
    for k in [11, 12, 13, 14, 15, 16, 17, 18, 20, 21, 25, 30, 31, 32, 33] {
        if r4(k)?.1 != r4_width {
            return Err(format!(
                "INDAT record {k}: REAL(4) width differs from record 19"
            ));
        }
    }
    for k in (1..=10).chain([26, 27, 28, 29, 37, 40, 41, 42, 44, 45, 46, 47]) {
        int(k)?;
    }
    Ok(IndatRecs {
        vlx,
        vly: r4(20)?.0,
        vlz: r4(21)?.0,
        dx: es(22)?,
        dy: es(23)?,
        dz: es(24)?,
        h: r4(25)?.0,
        np: int(26)?,
        nb: int(27)?,
        nbf: int(28)?,
        out: r4(32)?.0,
        r4_width,
    })
}

/// matlabin as the MATLAB scripts `load` it: a 7×1 column np, vlx, vly, vlz, out, nb, nbf
/// (FORMATS.md §5.3), integers where counts are, laid out list-directed one item per line like
/// INDAT. Checked against the INDAT the same generator run wrote.
fn check_matlabin(text: &str, ind: &IndatRecs, dim: Dim) -> Result<(), String> {
    let m = matlab_load(text).map_err(|e| format!("matlabin: {e}"))?;
    if m.len() != 7 || m[0].len() != 1 {
        return Err(format!(
            "matlabin loads as {}x{}, not 7x1",
            m.len(),
            m.first().map_or(0, Vec::len)
        ));
    }
    let v: Vec<f64> = m.iter().map(|r| r[0]).collect();
    let lines: Vec<&str> = text.strip_suffix('\n').unwrap().split('\n').collect();
    for k in [0, 5, 6] {
        ld_int_record(lines[k]).map_err(|e| format!("matlabin line {}: {e}", k + 1))?;
    }
    for (k, line) in lines.iter().enumerate().take(5).skip(1) {
        let (_, w) = ld_r4_record(line).map_err(|e| format!("matlabin line {}: {e}", k + 1))?;
        if w != ind.r4_width {
            return Err(format!(
                "matlabin line {}: REAL(4) width {w}, INDAT's is {}",
                k + 1,
                ind.r4_width
            ));
        }
    }
    let want = [
        ("np", ind.np as f64),
        ("vlx", ind.vlx),
        ("vly", ind.vly),
        ("vlz", ind.vlz),
        ("out", ind.out),
        ("nb", ind.nb as f64),
        ("nbf", ind.nbf as f64),
    ];
    for (k, (name, w)) in want.iter().enumerate() {
        // REAL(4) items: equal as REAL(4).
        if v[k] as f32 != *w as f32 {
            return Err(format!(
                "matlabin line {} ({name}) = {}, INDAT says {w}",
                k + 1,
                v[k]
            ));
        }
    }
    if dim == Dim::Two && v[2] != 0.0 {
        return Err(format!("matlabin vly = {} in 2D, expected 0", v[2]));
    }
    if !(ind.nbf <= ind.nb && ind.nb <= ind.np) {
        return Err("matlabin/INDAT counts not nbf <= nb <= np".into());
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Checking one folder of files
// ---------------------------------------------------------------------------------------------

/// What the numpy side must find in one table file.
#[derive(Debug, Clone)]
struct TableSummary {
    path: PathBuf,
    rows: usize,
    cols: usize,
    first: Vec<f64>,
    last: Vec<f64>,
    colsum: Vec<f64>,
    abssum: Vec<f64>,
    /// Σ (i+1)·x_ij: catches reordered rows.
    wsum: Vec<f64>,
}

fn summary(path: &Path, rows: &[Vec<f64>]) -> TableSummary {
    let cols = rows[0].len();
    let (mut colsum, mut abssum, mut wsum) = (vec![0.0; cols], vec![0.0; cols], vec![0.0; cols]);
    for (i, r) in rows.iter().enumerate() {
        for j in 0..cols {
            colsum[j] += r[j];
            abssum[j] += r[j].abs();
            wsum[j] += (i + 1) as f64 * r[j];
        }
    }
    TableSummary {
        path: path.to_path_buf(),
        rows: rows.len(),
        cols,
        first: rows[0].clone(),
        last: rows[rows.len() - 1].clone(),
        colsum,
        abssum,
        wsum,
    }
}

/// A PART-format file (IPART, PART_nnnn, EPART) read by PART2VTU (fixed columns) and by
/// MATLAB's load; both must give the same np×(7|9) matrix.
fn check_part(path: &Path, dim: Dim, np: Option<usize>) -> (Vec<Vec<f64>>, TableSummary) {
    let text = std::fs::read_to_string(path).unwrap();
    let n = dim.n() * 2 + 3;
    let rows = read_fixed(&text, n)
        .unwrap_or_else(|e| panic!("{}: PART2VTU ({n}e16.8) reader: {e}", path.display()));
    let m = matlab_load(&text).unwrap_or_else(|e| panic!("{}: MATLAB load: {e}", path.display()));
    assert!(
        m == rows,
        "{}: MATLAB load and the fixed-column read differ",
        path.display()
    );
    if let Some(np) = np {
        assert_eq!(rows.len(), np, "{}: rows vs INDAT np", path.display());
    }
    let s = summary(path, &rows);
    (rows, s)
}

/// ENERGY: `7e16.8` in 2D and 3D (time and six energies, guide §3.2.2.2), read with the fixed
/// format and with MATLAB's load; the first row is t = 0 (FORMATS.md §5.4).
fn check_energy(path: &Path) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    let rows =
        read_fixed(&text, 7).unwrap_or_else(|e| panic!("{}: (7e16.8) reader: {e}", path.display()));
    let m = matlab_load(&text).unwrap_or_else(|e| panic!("{}: MATLAB load: {e}", path.display()));
    assert!(
        m == rows,
        "{}: MATLAB load and the fixed-column read differ",
        path.display()
    );
    assert_eq!(
        rows[0][0],
        0.0,
        "{}: first ENERGY row is not t = 0",
        path.display()
    );
    for w in rows.windows(2) {
        assert!(
            w[1][0] >= w[0][0],
            "{}: ENERGY times decrease",
            path.display()
        );
    }
    rows.len()
}

/// DT: textread with one header line, 4 numbers per row; each row is also the Fortran's
/// list-directed record of 4 REAL(4) items (4×17 characters). One row per PART, DETPART and the
/// final EPART. Returns the rows.
fn check_dt(path: &Path) -> Vec<[f64; 4]> {
    let text = std::fs::read_to_string(path).unwrap();
    let rows = textread_dt(&text).unwrap_or_else(|e| panic!("{}: textread: {e}", path.display()));
    for (k, line) in text.lines().skip(1).enumerate() {
        assert_eq!(
            line.len(),
            68,
            "{}: line {}: not 4 LD REAL(4) items of 17",
            path.display(),
            k + 2
        );
        for j in 0..4 {
            let v = ld_r4_modern(&line[17 * j..17 * (j + 1)])
                .unwrap_or_else(|e| panic!("{}: line {}: {e}", path.display(), k + 2));
            assert_eq!(v, rows[k][j]);
        }
    }
    for w in rows.windows(2) {
        assert!(w[1][0] >= w[0][0], "{}: DT times decrease", path.display());
    }
    rows
}

/// Everything the checks of one folder found, for the numpy side.
#[derive(Default)]
struct FolderReport {
    tables: Vec<TableSummary>,
    indat: Option<(PathBuf, IndatRecs)>,
    matlabin: Option<(PathBuf, Vec<f64>)>,
    parts: usize,
}

/// PART_nnnn files in `dir`, with their numbers, sorted.
fn part_files(dir: &Path) -> Vec<(u32, PathBuf)> {
    let mut v: Vec<(u32, PathBuf)> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            let name = p.file_name()?.to_str()?.to_string();
            let num = name.strip_prefix("PART_")?;
            (num.len() == 4 && num.bytes().all(|c| c.is_ascii_digit()))
                .then(|| (num.parse().unwrap(), p))
        })
        .collect();
    v.sort();
    v
}

/// Checks every legacy file present in `dir`. `indat` is the INDAT that goes with the folder
/// (the generator's, for a solver folder); `all_frames` says every PART file is present (our
/// runs; the fixtures keep only some), so the DT row count can be checked exactly.
fn check_folder(dir: &Path, indat: Option<&Path>, dim: Dim, all_frames: bool) -> FolderReport {
    let mut rep = FolderReport::default();
    let ind = indat.map(|p| {
        let t = std::fs::read_to_string(p).unwrap();
        let r = indat_records(&t, dim).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        (p.to_path_buf(), r)
    });
    let np = ind.as_ref().map(|(_, r)| r.np as usize);
    let ml = dir.join("matlabin");
    if ml.exists() {
        let (ip, r) = ind.as_ref().expect("matlabin without INDAT");
        let t = std::fs::read_to_string(&ml).unwrap();
        check_matlabin(&t, r, dim)
            .unwrap_or_else(|e| panic!("{} (vs {}): {e}", ml.display(), ip.display()));
        let v = matlab_load(&t).unwrap().into_iter().map(|r| r[0]).collect();
        rep.matlabin = Some((ml, v));
    }
    let mut rows_seen = None;
    let mut table = |p: &Path, rep: &mut FolderReport| {
        let (rows, s) = check_part(p, dim, np);
        if let Some(r) = rows_seen {
            assert_eq!(
                rows.len(),
                r,
                "{}: row count differs from the other PART files",
                p.display()
            );
        }
        rows_seen = Some(rows.len());
        rep.tables.push(s);
    };
    if dir.join("IPART").exists() {
        table(&dir.join("IPART"), &mut rep);
    }
    let parts = part_files(dir);
    for (_, p) in &parts {
        table(p, &mut rep);
    }
    rep.parts = parts.len();
    if dir.join("EPART").exists() {
        table(&dir.join("EPART"), &mut rep);
    }
    if dir.join("ENERGY").exists() {
        check_energy(&dir.join("ENERGY"));
    }
    if dir.join("DT").exists() {
        let dt = check_dt(&dir.join("DT"));
        let detparts = std::fs::read_dir(dir)
            .unwrap()
            .filter(|e| {
                e.as_ref()
                    .unwrap()
                    .file_name()
                    .to_string_lossy()
                    .starts_with("DETPART_")
            })
            .count();
        // One DT row per poute call: each PART (numbered 1..ngrab), each DETPART, EPART.
        let ngrab = parts.last().map_or(0, |(k, _)| *k as usize);
        if all_frames {
            let nums: Vec<u32> = parts.iter().map(|(k, _)| *k).collect();
            assert_eq!(
                nums,
                (1..=nums.len() as u32).collect::<Vec<_>>(),
                "{}: PART numbering",
                dir.display()
            );
            assert_eq!(
                dt.len(),
                ngrab + detparts + 1,
                "{}: DT rows vs PART files + EPART",
                dir.display()
            );
        } else {
            // Only some frames are kept; a run stopped by a timeout has no EPART (and no row).
            let epart = usize::from(dir.join("EPART").exists());
            assert!(
                dt.len() >= ngrab + epart,
                "{}: DT has {} rows for PART_{ngrab:04} and {epart} EPART",
                dir.display(),
                dt.len()
            );
        }
    }
    rep.indat = ind;
    rep
}

// ---------------------------------------------------------------------------------------------
// The numpy side
// ---------------------------------------------------------------------------------------------

/// python3 with numpy, or why not. Policy: unavailable → failure when `CI` is set, else a skip
/// note on stderr.
fn python_with_numpy() -> bool {
    let why = match Command::new("python3")
        .args(["-c", "import numpy"])
        .output()
    {
        Err(e) => format!("python3 cannot be run ({e})"),
        Ok(o) if !o.status.success() => format!(
            "python3 cannot import numpy ({})",
            String::from_utf8_lossy(&o.stderr).trim()
        ),
        Ok(_) => return true,
    };
    if std::env::var_os("CI").is_some() {
        panic!("CI is set but {why}: the numpy readers cannot be checked (CI must `pip install numpy meshio`)");
    }
    eprintln!("note: skipping the numpy.loadtxt checks of legacy_readers: {why}");
    false
}

fn to_json(
    reports: &[&FolderReport],
    expected_indat: &[(PathBuf, serde_json::Value)],
) -> serde_json::Value {
    let mut tables = Vec::new();
    let mut matlabins = Vec::new();
    for r in reports {
        for t in &r.tables {
            tables.push(serde_json::json!({
                "path": t.path, "rows": t.rows, "cols": t.cols, "first": t.first, "last": t.last,
                "colsum": t.colsum, "abssum": t.abssum, "wsum": t.wsum,
            }));
        }
        if let Some((p, v)) = &r.matlabin {
            matlabins.push(serde_json::json!({"path": p, "values": v}));
        }
    }
    let indat: Vec<serde_json::Value> = expected_indat
        .iter()
        .map(|(p, v)| {
            let mut v = v.clone();
            v["path"] = serde_json::json!(p);
            v
        })
        .collect();
    serde_json::json!({"tables": tables, "matlabin": matlabins, "indat": indat})
}

fn indat_json(r: &IndatRecs) -> serde_json::Value {
    serde_json::json!({"dx": r.dx, "dy": r.dy, "dz": r.dz, "h": r.h, "np": r.np, "nb": r.nb, "nbf": r.nbf})
}

/// Runs `tests/python/legacy_readers.py spec.json`; panics with its output on failure.
fn run_python(spec: &serde_json::Value, tag: &str) {
    if !python_with_numpy() {
        return;
    }
    let path =
        std::env::temp_dir().join(format!("sphysics_legacy_{tag}_{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(spec).unwrap()).unwrap();
    let o = Command::new("python3")
        .arg("tests/python/legacy_readers.py")
        .arg(&path)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("python3 ran a moment ago");
    let out = String::from_utf8_lossy(&o.stdout);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        o.status.success(),
        "numpy reader failed ({tag}):\n{out}\n{err}"
    );
    println!("{tag}: {}", out.trim());
    let _ = std::fs::remove_file(&path);
}

// ---------------------------------------------------------------------------------------------
// Our runs
// ---------------------------------------------------------------------------------------------

struct OurRun {
    dir: PathBuf,
    dim: Dim,
    g: sphysics::gen::Generated,
    /// INDAT as the generator wrote it (matlabin goes with it; `out` is edited afterwards).
    gen_indat: PathBuf,
}

/// Generates `case`, sets INDAT's `out`, runs to `tmax`.
fn our_run(case: &Path, dim: Dim, tag: &str, out: f32, tmax: f64) -> OurRun {
    let (g, dir) = common::generate_into(case, dim, tag);
    let gen_indat = dir.join("INDAT.gen");
    std::fs::copy(dir.join("INDAT"), &gen_indat).unwrap();
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.out = out;
    d.write(&dir.join("INDAT")).unwrap();
    run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(tmax),
        ..Default::default()
    })
    .unwrap();
    OurRun {
        dir,
        dim,
        g,
        gen_indat,
    }
}

fn run_2d() -> &'static OurRun {
    static R: OnceLock<OurRun> = OnceLock::new();
    R.get_or_init(|| {
        let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case1.txt");
        // dt ≈ 1.7e-4: about 15 steps, a PART every ~3 steps.
        our_run(&case, Dim::Two, "legacy_readers_2d", 0.0005, 0.0025)
    })
}

fn run_3d() -> &'static OurRun {
    static R: OnceLock<OurRun> = OnceLock::new();
    R.get_or_init(|| {
        let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tank_3d.txt");
        our_run(&case, Dim::Three, "legacy_readers_3d", 0.0005, 0.002)
    })
}

/// All legacy readers over one of our runs; returns the report.
fn check_our_run(r: &OurRun) -> FolderReport {
    let rep = check_folder(&r.dir, Some(&r.gen_indat), r.dim, true);
    // The edited INDAT is read the same way and differs only in `out`.
    let edited = std::fs::read_to_string(r.dir.join("INDAT")).unwrap();
    let e = indat_records(&edited, r.dim).unwrap_or_else(|e| panic!("edited INDAT: {e}"));
    let (_, gi) = rep.indat.as_ref().unwrap();
    assert_eq!(
        (e.np, e.nb, e.nbf, e.dx, e.dz),
        (gi.np, gi.nb, gi.nbf, gi.dx, gi.dz)
    );
    // INDAT records 22–28 say what the generator made.
    let d = &r.g.indat;
    let close = |a: f64, b: f64, rel: f64| (a - b).abs() <= rel * b.abs();
    assert!(close(gi.dx, d.dx, 5e-8) && close(gi.dy, d.dy, 5e-8) && close(gi.dz, d.dz, 5e-8));
    assert!(close(gi.h, f64::from(d.h), 1e-7), "h {} vs {}", gi.h, d.h);
    assert_eq!(
        (gi.np, gi.nb, gi.nbf),
        (i64::from(d.np), i64::from(d.nb), i64::from(d.nbf))
    );
    assert_eq!(gi.np as usize, r.g.particles.len());
    if r.dim == Dim::Two {
        assert_eq!(gi.dy, 0.0);
    }
    // IPART holds the generated particles, each value rounded to nearest in 8 digits.
    let text = std::fs::read_to_string(r.dir.join("IPART")).unwrap();
    let n = r.dim.n() * 2 + 3;
    let rows = read_fixed(&text, n).unwrap();
    let cols = r.g.particles.columns();
    assert_eq!(cols.len(), n);
    for (i, row) in rows.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            let x = cols[j][i];
            let ulp = if x == 0.0 {
                0.0
            } else {
                10f64.powi(x.abs().log10().floor() as i32 + 1 - 8)
            };
            assert!(
                (v - x).abs() <= 0.5 * ulp * (1.0 + 1e-9) + 1e-300,
                "IPART line {} field {}: {v} is not {x} rounded to 8 digits",
                i + 1,
                j + 1
            );
        }
    }
    assert!(
        rep.parts >= 3,
        "{}: only {} PART files",
        r.dir.display(),
        rep.parts
    );
    assert!(
        rep.tables.iter().any(|t| t.path.ends_with("EPART")),
        "no EPART"
    );
    rep
}

#[test]
fn our_2d_outputs_pass_the_legacy_readers() {
    let r = run_2d();
    let rep = check_our_run(r);
    println!(
        "2D: {} PART files + IPART + EPART, np = {}",
        rep.parts,
        rep.indat.as_ref().unwrap().1.np
    );
}

#[test]
fn our_3d_outputs_pass_the_legacy_readers() {
    let r = run_3d();
    let rep = check_our_run(r);
    println!(
        "3D: {} PART files + IPART + EPART, np = {}",
        rep.parts,
        rep.indat.as_ref().unwrap().1.np
    );
}

#[test]
fn numpy_reads_our_outputs() {
    let mut reports = Vec::new();
    let mut ind = Vec::new();
    for r in [run_2d(), run_3d()] {
        let rep = check_folder(&r.dir, Some(&r.gen_indat), r.dim, true);
        // Expected INDAT 22–28 from the generator itself, not from any text reader.
        let d = &r.g.indat;
        let want = serde_json::json!({"dx": d.dx, "dy": d.dy, "dz": d.dz, "h": f64::from(d.h),
            "np": d.np, "nb": d.nb, "nbf": d.nbf});
        ind.push((r.dir.join("INDAT"), want.clone()));
        ind.push((r.gen_indat.clone(), want));
        reports.push(rep);
    }
    let refs: Vec<&FolderReport> = reports.iter().collect();
    run_python(&to_json(&refs, &ind), "ours");
}

// ---------------------------------------------------------------------------------------------
// The original Fortran's files
// ---------------------------------------------------------------------------------------------

/// Every fixture folder that holds legacy output files, with the INDAT that goes with it.
fn fixture_folders() -> Vec<(PathBuf, Option<PathBuf>)> {
    let fx = common::fixtures();
    let mut dirs: Vec<PathBuf> = common::walk(&fx)
        .into_iter()
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n == "IPART"
                || n == "EPART"
                || n == "DT"
                || n == "ENERGY"
                || n == "matlabin"
                || n.starts_with("PART_")
        })
        .map(|p| p.parent().unwrap().to_path_buf())
        .collect();
    dirs.sort();
    dirs.dedup();
    dirs.into_iter()
        .map(|d| {
            let own = d.join("INDAT");
            let sibling = d.parent().unwrap().join("gen/INDAT");
            let ind = [own, sibling].into_iter().find(|p| p.exists());
            (d, ind)
        })
        .collect()
}

#[test]
fn the_fortran_files_pass_the_legacy_readers() {
    let fx = common::fixtures();
    let mut n_dirs = 0;
    let mut n_tables = 0;
    for (dir, indat) in fixture_folders() {
        let dim = if dir.starts_with(fx.join("sphysics3d_case5")) {
            Dim::Three
        } else {
            Dim::Two
        };
        let rep = check_folder(&dir, indat.as_deref(), dim, false);
        n_dirs += 1;
        n_tables += rep.tables.len();
    }
    println!("{n_dirs} fixture folders, {n_tables} PART-format files");
    assert!(
        n_dirs >= 20 && n_tables >= 50,
        "too few fixture files found: {n_dirs} folders, {n_tables} files"
    );
    // The specific files named in the issue are among them.
    let c1 = fx.join("sphysics2d/Case1");
    let g = indat_records(
        &std::fs::read_to_string(c1.join("gen/INDAT")).unwrap(),
        Dim::Two,
    )
    .unwrap();
    assert_eq!((g.np, g.nb, g.nbf, g.r4_width), (5123, 801, 801, 17));
    assert_eq!(
        textread_dt(&std::fs::read_to_string(c1.join("short/DT")).unwrap())
            .unwrap()
            .len(),
        11
    );
    let g3 = indat_records(
        &std::fs::read_to_string(fx.join("sphysics3d_case5/INDAT")).unwrap(),
        Dim::Three,
    )
    .unwrap();
    assert_eq!(
        (g3.np, g3.nb, g3.nbf, g3.r4_width),
        (29814, 13987, 13987, 16)
    );
}

#[test]
fn numpy_reads_the_fortran_files() {
    let fx = common::fixtures();
    let c1 = fx.join("sphysics2d/Case1");
    let rep2 = check_folder(
        &c1.join("gen"),
        Some(&c1.join("gen/INDAT")),
        Dim::Two,
        false,
    );
    let rep2s = check_folder(
        &c1.join("short"),
        Some(&c1.join("gen/INDAT")),
        Dim::Two,
        false,
    );
    let c5 = fx.join("sphysics3d_case5");
    let rep3 = check_folder(&c5, Some(&c5.join("INDAT")), Dim::Three, false);
    let ind: Vec<(PathBuf, serde_json::Value)> = [&rep2, &rep3]
        .iter()
        .map(|r| {
            let (p, v) = r.indat.as_ref().unwrap();
            (p.clone(), indat_json(v))
        })
        .collect();
    assert_eq!(rep2s.tables.len(), 5);
    run_python(&to_json(&[&rep2, &rep2s, &rep3], &ind), "fortran");
}

// ---------------------------------------------------------------------------------------------
// The readers reject deviations
// ---------------------------------------------------------------------------------------------

/// A valid 2D row, as the Fortran writes it (Case1 IPART).
const ROW: &str = "  0.00000000E+00  0.29999999E-01  0.00000000E+00  0.00000000E+00  0.10092794E+04  0.18720812E+05  0.44999999E+00";

#[test]
fn e16_8_reader_accepts_gfortran_fields() {
    assert_eq!(e16_8("  0.30000000E-01").unwrap(), 0.03);
    assert_eq!(e16_8(" -0.38686969E+05").unwrap(), -38686.969);
    assert_eq!(e16_8("  0.00000000E+00").unwrap(), 0.0);
    assert_eq!(e16_8("  0.12345678+100").unwrap(), 0.12345678e100);
    assert_eq!(e16_8(" -0.12345678-123").unwrap(), -0.12345678e-123);
    let r = read_fixed(&format!("{ROW}\n{ROW}\n"), 7).unwrap();
    assert_eq!(r.len(), 2);
    assert_eq!(r[1][4], 1009.2794);
}

#[test]
fn e16_8_reader_rejects_deviations() {
    let bad_fields = [
        (" 0.30000000E-01 ", "shifted one column left"),
        ("   0.30000000E-0", "shifted one column right"),
        ("  0.3000000E-01", "15 characters"),
        ("   0.3000000E-01", "7 mantissa digits, right-justified"),
        ("      0.30000000", "missing exponent"),
        ("  0.30000000    ", "missing exponent, left-justified"),
        ("  0.30000000e-01", "lowercase e"),
        ("  0.30000000D-01", "D exponent"),
        ("  0.30000000E-1 ", "one exponent digit"),
        ("  0.03000000E+00", "not normalised"),
        ("  3.00000000E-02", "1P scale (es16.8)"),
        ("  0.00000000E+05", "zero with exponent"),
        (
            "  0.30000000-001",
            "3-digit exponent without E for a small exponent",
        ),
        (" +0.30000000E-01", "plus sign"),
        ("   .30000000E-01", "no leading zero"),
        ("  0.3000000 E-01", "blank inside"),
        ("             NaN", "NaN"),
        ("        Infinity", "Infinity"),
        ("****************", "overflow asterisks"),
    ];
    for (f, why) in bad_fields {
        assert!(e16_8(f).is_err(), "e16.8 accepted {f:?} ({why})");
    }
    let shift = {
        // One field moved one column left inside an otherwise valid line of the right length.
        let mut s = ROW.to_string();
        s.replace_range(32..48, " 0.00000000E+00 ");
        s
    };
    let short_field = ROW.replacen("  0.29999999E-01", "  0.2999999E-01", 1);
    let bad_files = [
        (format!("{shift}\n"), "a field shifted by a column"),
        (format!("{short_field}\n"), "a 15-character field"),
        (format!("{ROW} \n"), "trailing blank"),
        (format!("{ROW}\r\n"), "CRLF"),
        (ROW.to_string(), "no final line end"),
        (format!("{ROW}\n\n{ROW}\n"), "blank line"),
        (format!("{ROW}\n{}\n", &ROW[..96]), "a short row"),
        (format!("{ROW}{}\n", &ROW[..16]), "8 fields"),
        (String::new(), "empty"),
    ];
    for (t, why) in &bad_files {
        assert!(read_fixed(t, 7).is_err(), "(7e16.8) accepted {why}");
    }
    // 2D rows are not 3D rows.
    assert!(read_fixed(&format!("{ROW}\n"), 9).is_err());
}

#[test]
fn matlab_load_and_textread_reject_deviations() {
    assert_eq!(
        matlab_load("1 2.5\n-3.0E+02 .5\n").unwrap(),
        vec![vec![1.0, 2.5], vec![-300.0, 0.5]]
    );
    for (t, why) in [
        ("1 2\n3\n", "ragged"),
        ("1 2\n\n3 4\n", "blank line in the middle"),
        ("x y\n1 2\n", "header"),
        ("1 2\n3 NaN\n", "NaN"),
        ("1 2\n3 4", "no final line end"),
        ("1 2\r\n3 4\r\n", "CR"),
        ("1 2\n3 0.12345678+100\n", "E-less exponent"),
        ("1 2\n3 4\n\n", "trailing blank line"),
        ("", "empty"),
    ] {
        assert!(matlab_load(t).is_err(), "load accepted {why}");
    }
    let row = "  0.100174859       2.30201893E-02   8.39838351E-04   1.67967679E-04";
    assert_eq!(
        textread_dt(&format!("{DT_HEADER}\n{row}\n")).unwrap()[0][1],
        2.30201893E-02
    );
    for (t, why) in [
        (format!("{row}\n{row}\n"), "no header"),
        (format!("{DT_HEADER}\n{}\n", &row[..51]), "3 columns"),
        (format!("{DT_HEADER}\n{row} 1.0\n"), "5 columns"),
        (format!("{DT_HEADER}\n{row}\n\n"), "blank line"),
        (
            format!("{DT_HEADER}\n{}\n", row.replace("E-02", "D-02")),
            "D exponent",
        ),
    ] {
        assert!(textread_dt(&t).is_err(), "textread accepted {why}");
    }
    // The Fortran's list-directed REAL(4) items, and deviations from them.
    assert_eq!(ld_r4_modern("  0.100174859    ").unwrap(), 0.100174859);
    assert_eq!(ld_r4_modern("   2.30201893E-02").unwrap(), 2.30201893E-02);
    assert_eq!(ld_r4_modern("   0.00000000    ").unwrap(), 0.0);
    assert_eq!(ld_r4_modern("   100000000.    ").unwrap(), 1e8);
    for s in [
        "  0.10017486     ",
        "  0.100174859   ",
        "   1.00174859E-01",
        "   2.3020189E-02 ",
        " 0.0230201893    ",
        "  2.30201893E-02 ",
        "  0.000000000    ",
    ] {
        assert!(ld_r4_modern(s).is_err(), "LD REAL(4) accepted {s:?}");
    }
    assert!(es13_7("3.0000000E-02").is_ok());
    for s in [
        " 3.0000000E-02",
        "3.000000E-02",
        "3.0000000E-2",
        "0.0300000    ",
    ] {
        assert!(es13_7(s).is_err(), "es13.7 accepted {s:?}");
    }
    // matlabin values must match INDAT, in the documented order.
    let fx = common::fixtures().join("sphysics2d/Case1/gen");
    let ind = indat_records(
        &std::fs::read_to_string(fx.join("INDAT")).unwrap(),
        Dim::Two,
    )
    .unwrap();
    let ml = std::fs::read_to_string(fx.join("matlabin")).unwrap();
    check_matlabin(&ml, &ind, Dim::Two).unwrap();
    let lines: Vec<&str> = ml.lines().collect();
    let mut swapped = lines.clone();
    swapped.swap(5, 0);
    assert!(
        check_matlabin(&(swapped.join("\n") + "\n"), &ind, Dim::Two).is_err(),
        "np/nb swap"
    );
    let mut changed = lines.clone();
    changed[1] = "   4.10000000    ";
    assert!(
        check_matlabin(&(changed.join("\n") + "\n"), &ind, Dim::Two).is_err(),
        "vlx changed"
    );
    assert!(
        check_matlabin(&(lines[..6].join("\n") + "\n"), &ind, Dim::Two).is_err(),
        "6 lines"
    );
}
