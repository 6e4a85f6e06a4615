//! gfortran list-directed output (`write(unit,*)`), reproduced byte for byte.
//!
//! Every item is written as one separating blank followed by a fixed-width field, and the
//! items of one record are concatenated (docs/formats.md §1.1):
//!
//! | item | modern gfortran (≥ 4.5, the 2D fixtures) | legacy gfortran (the 3D case-5 INDAT) |
//! |---|---|---|
//! | integer | 11 columns, right-justified | same |
//! | REAL(4), 0.1 ≤ \|x\| < 1e9 (and 0) | F form, 9 significant digits, 4 trailing blanks, 16 wide | F form, **8** significant digits, 4 trailing blanks, 15 wide |
//! | REAL(4), otherwise | `d.ddddddddE±ee`, 9 digits, 16 wide | same digits, 15 wide |
//! | REAL(8) | 17 significant digits: F form + 5 blanks for 0.1 ≤ \|x\| < 1e17, else `E±eee`, 25 wide | same |
//! | character | the variable padded to its declared length | same |
//!
//! Rounding is to nearest on the exact binary value (what gfortran's default `RN`-like mode
//! and Rust's formatter both do), so REAL(4) fields must be given the REAL(4) value: callers
//! pass `f32` where SPHysics stores REAL(4).

/// Which gfortran generation wrote a list-directed file.
///
/// SPHysics: no variable; the difference is the compiler that built SPHysicsgen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dialect {
    /// gfortran ≥ 4.5 (the 2D fixtures, gfortran 12.2): REAL(4) in 9 significant digits, 17
    /// characters per item.
    #[default]
    Modern,
    /// Older gfortran (the real SPHysicsgen_3D INDAT of test case 5): REAL(4) in F form with 8
    /// significant digits, 16 characters per item.
    Legacy,
}

impl Dialect {
    /// Guesses the dialect from the text of one list-directed record that holds a single
    /// REAL(4) item (e.g. an INDAT record): modern items are 17 characters long, legacy 16.
    pub fn detect_r4_record(line: &str) -> Option<Dialect> {
        let line = line.trim_end_matches(['\r', '\n']);
        match line.len() {
            17 => Some(Dialect::Modern),
            16 => Some(Dialect::Legacy),
            _ => None,
        }
    }
}

/// Decimal digits of |x| rounded to `sig` significant digits, and the decimal exponent of the
/// first digit (x ≈ d1.d2d3… × 10^exp). Zero gives all zeros and exponent 0.
pub(crate) fn sig_digits(x: f64, sig: usize) -> (Vec<u8>, i32) {
    if x == 0.0 {
        return (vec![b'0'; sig], 0);
    }
    let s = format!("{:.*e}", sig - 1, x.abs());
    let (mant, exp) = s.split_once('e').expect("LowerExp always has an exponent");
    let digits: Vec<u8> = mant.bytes().filter(u8::is_ascii_digit).collect();
    (
        digits,
        exp.parse().expect("LowerExp exponent is an integer"),
    )
}

fn non_finite(x: f64) -> Option<&'static str> {
    if x.is_nan() {
        Some("NaN")
    } else if x.is_infinite() {
        Some(if x > 0.0 { "Infinity" } else { "-Infinity" })
    } else {
        None
    }
}

/// F-form text of `x` with `sig` significant digits given its rounded digits and exponent.
fn f_form(neg: bool, digits: &[u8], exp: i32) -> String {
    let mut s = String::with_capacity(digits.len() + 3);
    if neg {
        s.push('-');
    }
    if exp < 0 {
        s.push_str("0.");
        for _ in 0..(-exp - 1) {
            s.push('0');
        }
        s.push_str(std::str::from_utf8(digits).expect("ascii"));
    } else {
        let k = (exp as usize + 1).min(digits.len());
        s.push_str(std::str::from_utf8(&digits[..k]).expect("ascii"));
        s.push('.');
        s.push_str(std::str::from_utf8(&digits[k..]).expect("ascii"));
    }
    s
}

/// E-form text `d.dddE±ee` (exponent at least `exp_digits` wide).
fn e_form(neg: bool, digits: &[u8], exp: i32, exp_digits: usize) -> String {
    let mut s = String::new();
    if neg {
        s.push('-');
    }
    s.push(digits[0] as char);
    s.push('.');
    s.push_str(std::str::from_utf8(&digits[1..]).expect("ascii"));
    s.push('E');
    s.push(if exp < 0 { '-' } else { '+' });
    s.push_str(&format!("{:0w$}", exp.abs(), w = exp_digits));
    s
}

/// One list-directed INTEGER item: a blank and 11 right-justified columns.
///
/// SPHysics: any `write(unit,*) i` of a default INTEGER.
pub fn int(i: i64) -> String {
    format!(" {i:>11}")
}

/// One list-directed REAL(4) item.
pub fn r4(x: f32, dialect: Dialect) -> String {
    let x = f64::from(x);
    let (sig_f, f_width, e_width, f_max_exp) = match dialect {
        Dialect::Modern => (9, 12, 16, 8),
        Dialect::Legacy => (8, 11, 15, 7),
    };
    if let Some(t) = non_finite(x) {
        return format!(" {t:>e_width$}");
    }
    let neg = x.is_sign_negative();
    let (digits, exp) = sig_digits(x, 9);
    if x == 0.0 || (-1..=f_max_exp).contains(&exp) {
        let (digits, exp) = if sig_f == 9 {
            (digits, exp)
        } else {
            sig_digits(x, sig_f)
        };
        let s = f_form(neg, &digits, exp);
        format!(" {s:>f_width$}    ")
    } else {
        let s = e_form(neg, &digits, exp, 2);
        format!(" {s:>e_width$}")
    }
}

/// One list-directed REAL(8) item: 17 significant digits.
pub fn r8(x: f64) -> String {
    if let Some(t) = non_finite(x) {
        return format!(" {t:>25}");
    }
    let neg = x.is_sign_negative();
    let (digits, exp) = sig_digits(x, 17);
    if x == 0.0 || (-1..=16).contains(&exp) {
        let s = f_form(neg, &digits, exp);
        format!(" {s:>20}     ")
    } else {
        let s = e_form(neg, &digits, exp, 3);
        format!(" {s:>25}")
    }
}

/// One list-directed CHARACTER item: a blank, then the value padded to its declared length.
pub fn string(s: &str, len: usize) -> String {
    let mut t: String = s.chars().take(len).collect();
    while t.chars().count() < len {
        t.push(' ');
    }
    format!(" {t}")
}

/// One list-directed real item in the precision SPHysics stores the variable in.
///
/// SPHysics: `kind_XZ` chooses REAL(4) or REAL(8) for positions and body centres.
pub fn real(x: f64, double: bool, dialect: Dialect) -> String {
    if double {
        r8(x)
    } else {
        r4(x as f32, dialect)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn r4_modern_matches_fixture_fields() {
        let d = Dialect::Modern;
        assert_eq!(r4(2.0, d), "   2.00000000    ");
        assert_eq!(r4(0.5, d), "  0.500000000    ");
        assert_eq!(r4(280285.72, d), "   280285.719    ");
        assert_eq!(r4(-1.0, d), "  -1.00000000    ");
        assert_eq!(r4(1e8, d), "   100000000.    ");
        assert_eq!(r4(1e-4, d), "   9.99999975E-05");
        assert_eq!(r4(1e9, d), "   1.00000000E+09");
        assert_eq!(r4(0.0, d), "   0.00000000    ");
        assert_eq!(r4(0.3, d), "  0.300000012    ");
    }

    #[test]
    fn r4_legacy_matches_3d_indat() {
        let d = Dialect::Legacy;
        assert_eq!(r4(0.3, d), "  0.30000001    ");
        assert_eq!(r4(42042.863, d), "   42042.863    ");
        assert_eq!(r4(0.0, d), "   0.0000000    ");
        assert_eq!(r4(-1.0, d), "  -1.0000000    ");
        assert_eq!(r4(0.01, d), "  9.99999978E-03");
        assert_eq!(r4(0.033_749_983, d), "  3.37499827E-02");
    }

    #[test]
    fn r8_forms() {
        assert_eq!(r8(1.0), "   1.0000000000000000     ");
        assert_eq!(r8(0.0), "   0.0000000000000000     ");
        assert_eq!(r8(-1.0), "  -1.0000000000000000     ");
        assert_eq!(r8(1e-5), "   1.0000000000000001E-005");
        assert_eq!(r8(2.397_101_566_319_698), "   2.3971015663196980     ");
        assert_eq!(r8(0.170_144_538_468_388_42), "  0.17014453846838842     ");
    }

    #[test]
    fn int_and_string() {
        assert_eq!(int(5), "           5");
        assert_eq!(int(-801), "        -801");
        assert_eq!(string("noPaddleFileName", 40).len(), 41);
    }
}
