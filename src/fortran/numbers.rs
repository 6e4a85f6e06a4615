//! nom parsers for Fortran number tokens and whitespace-separated fields.
//!
//! Private to the crate: public readers return typed values and [`crate::Error`]s, never nom
//! types.

use nom::branch::alt;
use nom::bytes::complete::{tag_no_case, take_while1};
use nom::character::complete::{char, digit0, digit1, one_of, space0};
use nom::combinator::{all_consuming, opt, recognize};
use nom::sequence::{pair, preceded, tuple};
use nom::IResult;

fn sign(i: &str) -> IResult<&str, Option<char>> {
    opt(one_of("+-"))(i)
}

fn int_text(i: &str) -> IResult<&str, &str> {
    recognize(pair(sign, digit1))(i)
}

/// Mantissa: `12`, `12.`, `12.5`, `.5`.
fn mantissa(i: &str) -> IResult<&str, &str> {
    alt((
        recognize(tuple((digit1, opt(pair(char('.'), digit0))))),
        recognize(pair(char('.'), digit1)),
    ))(i)
}

/// Exponent: `E+05`, `e-5`, `D3`, `Q3`, or a bare signed exponent `+100` / `-05` (what Fortran
/// writes when the exponent has three digits, and accepts on input).
fn exponent(i: &str) -> IResult<&str, &str> {
    alt((
        recognize(tuple((one_of("eEdDqQ"), sign, digit1))),
        recognize(pair(one_of("+-"), digit1)),
    ))(i)
}

fn real_text(i: &str) -> IResult<&str, &str> {
    recognize(tuple((sign, mantissa, opt(exponent))))(i)
}

fn special_text(i: &str) -> IResult<&str, &str> {
    recognize(pair(
        sign,
        alt((
            tag_no_case("infinity"),
            tag_no_case("inf"),
            tag_no_case("nan"),
        )),
    ))(i)
}

/// Parses a whole token as a Fortran INTEGER.
pub(crate) fn parse_int(tok: &str) -> Option<i64> {
    let (_, t) = all_consuming(int_text)(tok).ok()?;
    t.parse().ok()
}

/// Normalises a whole token that is a valid Fortran REAL into Rust's float syntax.
pub(crate) fn normalise_real(tok: &str) -> Option<String> {
    if let Ok((_, t)) = all_consuming(special_text)(tok) {
        return Some(t.to_ascii_lowercase());
    }
    let (_, t) = all_consuming(real_text)(tok).ok()?;
    let (m, e) = match t.find(|c: char| "eEdDqQ".contains(c)) {
        Some(p) => (&t[..p], &t[p + 1..]),
        None => {
            // A bare signed exponent follows the mantissa: find the sign after position 0.
            match t[1..].find(['+', '-']) {
                Some(p) => (&t[..p + 1], &t[p + 1..]),
                None => (t, ""),
            }
        }
    };
    let mut s = String::with_capacity(t.len() + 2);
    s.push_str(m);
    if s.ends_with('.') {
        s.push('0');
    }
    if s.starts_with('.') || s.starts_with("-.") || s.starts_with("+.") {
        s = s.replacen('.', "0.", 1);
    }
    if !e.is_empty() {
        s.push('e');
        s.push_str(e);
    }
    Some(s)
}

/// Parses a whole token as a Fortran REAL, in double precision.
pub(crate) fn parse_f64(tok: &str) -> Option<f64> {
    normalise_real(tok)?.parse().ok()
}

/// Parses a whole token as a Fortran REAL(4), correctly rounded from the text.
pub(crate) fn parse_f32(tok: &str) -> Option<f32> {
    normalise_real(tok)?.parse().ok()
}

/// Splits a line into blank-separated fields with their 1-based start columns.
pub(crate) fn split_fields(line: &str) -> Vec<(usize, &str)> {
    fn field(i: &str) -> IResult<&str, &str> {
        preceded(space0, take_while1(|c: char| c != ' ' && c != '\t'))(i)
    }
    let total = line.len();
    let mut out = Vec::new();
    let mut rest = line;
    while let Ok((r, f)) = field(rest) {
        let start = total - rest.len() + (rest.len() - r.len() - f.len()) + 1;
        out.push((start, f));
        rest = r;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_reals() {
        assert_eq!(parse_f64("0.30000000E-01"), Some(0.03));
        assert_eq!(parse_f64("4."), Some(4.0));
        assert_eq!(parse_f64(".5"), Some(0.5));
        assert_eq!(parse_f64("-.5"), Some(-0.5));
        assert_eq!(parse_f64("1.0d-6"), Some(1e-6));
        assert_eq!(parse_f64("0.12345678-100"), Some(0.12345678e-100));
        assert_eq!(parse_f64("2"), Some(2.0));
        assert_eq!(parse_f64("1.0e"), None);
        assert_eq!(parse_f64("1,0"), None);
        assert_eq!(parse_f64("abc"), None);
        assert!(parse_f64("NaN").unwrap().is_nan());
        assert_eq!(parse_f32("0.300000012"), Some(0.3f32));
    }

    #[test]
    fn fortran_ints() {
        assert_eq!(parse_int("5"), Some(5));
        assert_eq!(parse_int("-801"), Some(-801));
        assert_eq!(parse_int("1.0"), None);
        assert_eq!(parse_int("1e3"), None);
    }

    #[test]
    fn fields_with_columns() {
        let f = split_fields("  0.1  -2.0\t3");
        assert_eq!(f, vec![(3, "0.1"), (8, "-2.0"), (13, "3")]);
    }
}
