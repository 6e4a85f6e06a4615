//! Strict emulations of the legacy readers: gfortran's fixed-format `e16.8` read (PART2VTU),
//! MATLAB's `load` and `textread`, and the list-directed and `es13.7` records of INDAT and
//! matlabin as a PySPH-style reader takes them line by line.

use sphysics::io::Dim;

/// One `e16.8` field as gfortran writes it (docs/formats.md §1.2): `  0.dddddddd E±ee` (two
/// blanks, or a blank and `-`; mantissa in [0.1, 1) with 8 digits; zero is `0.00000000E+00`),
/// or, for a 3-digit exponent, `0.dddddddd±eee` with the `E` dropped. Returns the value.
pub fn e16_8(f: &str) -> Result<f64, String> {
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
pub fn read_fixed(text: &str, n: usize) -> Result<Vec<Vec<f64>>, String> {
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
pub fn numeric_token(t: &str) -> Option<f64> {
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
pub fn matlab_load(text: &str) -> Result<Vec<Vec<f64>>, String> {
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

/// The DT header line the Fortran writes (docs/formats.md §3.2).
pub const DT_HEADER: &str = " time dt1 dt2 dt_new";

/// MATLAB `textread(file,'%f %f %f %f','headerlines',1)` of DT, strictly: the header line is
/// the Fortran's (textread would silently drop a first data row in its place), then every line
/// holds exactly 4 `%f` tokens.
pub fn textread_dt(text: &str) -> Result<Vec<[f64; 4]>, String> {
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

/// One gfortran (≥ 4.5) list-directed REAL(4) item, 17 characters (docs/formats.md §1.1): a
/// blank
/// and a 16-character field with 9 significant digits, F form plus 4 blanks when
/// 0.1 ≤ |x| < 1e9 or x = 0 (`0.00000000`), else `d.ddddddddE±dd` right-justified.
pub fn ld_r4_modern(slot: &str) -> Result<f64, String> {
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
pub fn ld_r4_record(line: &str) -> Result<(f64, usize), String> {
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
pub fn ld_int_record(line: &str) -> Result<i64, String> {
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
pub fn es13_7(line: &str) -> Result<f64, String> {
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
pub struct IndatRecs {
    pub vlx: f64,
    pub vly: f64,
    pub vlz: f64,
    pub dx: f64,
    pub dy: f64,
    pub dz: f64,
    pub h: f64,
    pub np: i64,
    pub nb: i64,
    pub nbf: i64,
    pub out: f64,
    /// Width of the REAL(4) records (17 modern, 16 legacy gfortran).
    pub r4_width: usize,
}

/// INDAT records 19–28 and 32 of `text` (see [`IndatRecs`]), or the first record whose layout
/// is not the Fortran's.
pub fn indat_records(text: &str, dim: Dim) -> Result<IndatRecs, String> {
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
/// (docs/formats.md §2.4), integers where counts are, laid out list-directed one item per line
/// like INDAT. Checked against the INDAT the same generator run wrote.
pub fn check_matlabin(text: &str, ind: &IndatRecs, dim: Dim) -> Result<(), String> {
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
