//! Fortran fixed-format edit descriptors used by SPHysics files: `Ew.d`, `ESw.d`, `Iw`, and a
//! whitespace-tolerant reader for rows of `Ew.d` fields.
//!
//! `e16.8` (IPART, PART, EPART, ENERGY, ...) writes `0.dddddddd E±ee` with the mantissa in
//! [0.1, 1), rounded to nearest; zero is `0.00000000E+00`; an exponent above 99 drops the `E`
//! (`0.12345678+100`), as gfortran does.

use super::ld_write::sig_digits;

/// Fortran `Ew.d`: `0.` + d digits + exponent, right-justified in `w` columns (asterisks when
/// it does not fit, as Fortran does).
pub fn e(x: f64, w: usize, d: usize) -> String {
    if x.is_nan() {
        return format!("{:>w$}", "NaN");
    }
    if x.is_infinite() {
        return format!("{:>w$}", if x > 0.0 { "Infinity" } else { "-Infinity" });
    }
    let (digits, exp) = sig_digits(x, d);
    let fexp = if x == 0.0 { 0 } else { exp + 1 };
    let mut s = String::with_capacity(w);
    if x.is_sign_negative() {
        s.push('-');
    }
    s.push_str("0.");
    s.push_str(std::str::from_utf8(&digits).expect("ascii"));
    let sign = if fexp < 0 { '-' } else { '+' };
    if fexp.abs() <= 99 {
        s.push('E');
        s.push(sign);
        s.push_str(&format!("{:02}", fexp.abs()));
    } else {
        s.push(sign);
        s.push_str(&format!("{:03}", fexp.abs()));
    }
    if s.len() > w {
        return "*".repeat(w);
    }
    format!("{s:>w$}")
}

/// Fortran `e16.8`, the format of every particle and energy file.
pub fn e16_8(x: f64) -> String {
    e(x, 16, 8)
}

/// Fortran `ESw.d`: one digit before the point, `d` after, two-digit exponent.
///
/// SPHysics: INDAT records 22–24 (`dx`, `dy`, `dz`) are `es13.7`.
pub fn es(x: f64, w: usize, d: usize) -> String {
    if !x.is_finite() {
        return e(x, w, d);
    }
    let (digits, exp) = sig_digits(x, d + 1);
    let exp = if x == 0.0 { 0 } else { exp };
    let mut s = String::new();
    if x.is_sign_negative() {
        s.push('-');
    }
    s.push(digits[0] as char);
    s.push('.');
    s.push_str(std::str::from_utf8(&digits[1..]).expect("ascii"));
    s.push('E');
    s.push(if exp < 0 { '-' } else { '+' });
    s.push_str(&format!("{:02}", exp.abs()));
    if s.len() > w {
        return "*".repeat(w);
    }
    format!("{s:>w$}")
}

/// Fortran `Iw`.
pub fn i(v: i64, w: usize) -> String {
    let s = v.to_string();
    if s.len() > w {
        return "*".repeat(w);
    }
    format!("{s:>w$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn e16_8_matches_fixture_fields() {
        assert_eq!(e16_8(0.0), "  0.00000000E+00");
        assert_eq!(e16_8(0.03), "  0.30000000E-01");
        assert_eq!(e16_8(-38686.969), " -0.38686969E+05");
        assert_eq!(e16_8(1000.0), "  0.10000000E+04");
        assert_eq!(e16_8(0.1), "  0.10000000E+00");
        assert_eq!(e16_8(1.0), "  0.10000000E+01");
        assert_eq!(e16_8(0.123_456_78e-100), "  0.12345678-100");
    }

    #[test]
    fn es13_7_matches_indat() {
        assert_eq!(es(0.03, 13, 7), "3.0000000E-02");
        assert_eq!(es(0.0, 13, 7), "0.0000000E+00");
        assert_eq!(es(0.0225, 13, 7), "2.2500000E-02");
    }

    #[test]
    fn iw() {
        assert_eq!(i(6329, 8), "    6329");
        assert_eq!(i(1, 6), "     1");
        assert_eq!(i(1234567, 6), "******");
    }
}
