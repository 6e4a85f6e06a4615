//! gfortran list-directed input (`read(unit,*)`), one read statement at a time.
//!
//! Semantics (docs/case-files.md §1, checked with a gfortran test program):
//! * each read statement starts at the next record (line); what is left of the line after the
//!   values it needs is discarded, so trailing comments are fine;
//! * values are separated by blanks/tabs and/or one comma; two commas make a null value, which
//!   leaves the variable unchanged (our readers then use the default they were given);
//! * `r*c` repeats `c` r times, `r*` is r null values; `/` ends the read, leaving the remaining
//!   variables unchanged;
//! * when a line has too few values the read continues onto the next line — gfortran does this
//!   silently, we do it too but record a [`Warning`] naming both lines;
//! * blank lines are skipped (also with a warning); CRLF line ends are accepted;
//! * an INTEGER given `1.0` is an error, a REAL accepts `2`, `4.`, `1.0e-6`, `1d-6`;
//! * an undelimited string ends at a blank, comma or `/`; quotes allow blanks.

use super::numbers::{parse_f32, parse_f64, parse_int};
use crate::error::{Error, Location, Result};
use std::path::{Path, PathBuf};

/// The type of variable a read statement fills.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// INTEGER.
    Int,
    /// REAL (kept in f64; [`Item::as_f32`] rounds from the text, as a REAL(4) read does).
    Real,
    /// CHARACTER.
    Str,
}

/// A value read for one variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// An INTEGER.
    Int(i64),
    /// A REAL.
    Real(f64),
    /// A CHARACTER value.
    Str(String),
}

/// One variable's worth of a read statement: the value (None for a null value) and where it
/// was found.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// The value, or None when the input gave a null value (or a `/` ended the read first).
    pub value: Option<Value>,
    /// The value's text as written in the file (without a repeat prefix).
    pub text: String,
    /// 1-based line of the value.
    pub line: usize,
    /// 1-based column of the value.
    pub column: usize,
}

impl Item {
    /// The INTEGER value, or `default` for a null.
    pub fn int_or(&self, default: i64) -> i64 {
        match self.value {
            Some(Value::Int(i)) => i,
            _ => default,
        }
    }

    /// The REAL value in double precision, or `default` for a null.
    pub fn real_or(&self, default: f64) -> f64 {
        match self.value {
            Some(Value::Real(x)) => x,
            Some(Value::Int(i)) => i as f64,
            _ => default,
        }
    }

    /// The REAL value as a REAL(4) read would store it (correctly rounded from the text, not
    /// via f64), or `default` for a null.
    pub fn as_f32(&self, default: f32) -> f32 {
        match self.value {
            Some(Value::Real(_)) => parse_f32(&self.text).unwrap_or(default),
            _ => default,
        }
    }

    /// The CHARACTER value, or `default` for a null.
    pub fn str_or(&self, default: &str) -> String {
        match &self.value {
            Some(Value::Str(s)) => s.clone(),
            _ => default.to_string(),
        }
    }
}

/// A warning about input that gfortran accepts silently but that is probably a mistake.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Warning {
    /// Where.
    pub location: Location,
    /// What happened.
    pub message: String,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "warning: {}: {}", self.location, self.message)
    }
}

/// A list-directed reader over a whole text file.
#[derive(Debug)]
pub struct LdReader {
    file: PathBuf,
    lines: Vec<String>,
    next_line: usize,
    last_line: usize,
    warnings: Vec<Warning>,
}

struct Cursor {
    line: usize,
    col: usize,
    after_value: bool,
    terminated: bool,
    repeat: usize,
    repeat_item: Option<Item>,
}

impl LdReader {
    /// A reader over `text`, reporting errors against `file`.
    pub fn new(file: impl AsRef<Path>, text: &str) -> Self {
        let lines = text
            .split('\n')
            .map(|l| l.strip_suffix('\r').unwrap_or(l).to_string())
            .collect::<Vec<_>>();
        // A final newline does not start another record.
        let mut lines = lines;
        if lines.last().is_some_and(|l| l.is_empty()) {
            lines.pop();
        }
        Self {
            file: file.as_ref().to_path_buf(),
            lines,
            next_line: 0,
            last_line: 0,
            warnings: Vec::new(),
        }
    }

    /// The file name errors are reported against.
    pub fn file(&self) -> &Path {
        &self.file
    }

    /// Warnings collected so far.
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }

    /// Takes the warnings collected so far.
    pub fn take_warnings(&mut self) -> Vec<Warning> {
        std::mem::take(&mut self.warnings)
    }

    /// 1-based line of the last record a read statement touched.
    pub fn line(&self) -> usize {
        self.last_line
    }

    /// The text of 1-based line `n` (empty if out of range).
    pub fn line_text(&self, n: usize) -> &str {
        n.checked_sub(1)
            .and_then(|i| self.lines.get(i))
            .map_or("", String::as_str)
    }

    /// True when only blank lines remain.
    pub fn at_eof(&self) -> bool {
        self.lines[self.next_line.min(self.lines.len())..]
            .iter()
            .all(|l| l.trim().is_empty())
    }

    /// 1-based number of the next line a read statement would start on.
    pub fn next_line_number(&self) -> usize {
        self.next_line + 1
    }

    /// A location in this file.
    pub fn loc(&self, line: usize, column: Option<usize>) -> Location {
        let l = Location::new(&self.file, line);
        match column {
            Some(c) => l.with_column(c),
            None => l,
        }
    }

    /// Skips one record without reading it (as `read(unit,*)` with no variables does).
    pub fn skip_record(&mut self) {
        if self.next_line < self.lines.len() {
            self.next_line += 1;
            self.last_line = self.next_line;
        }
    }

    /// Returns the next record's raw text without interpreting it, or None at end of file.
    pub fn raw_record(&mut self) -> Option<(usize, String)> {
        let l = self.lines.get(self.next_line)?.clone();
        self.next_line += 1;
        self.last_line = self.next_line;
        Some((self.next_line, l))
    }

    /// Reads every real value of the next record (a record whose value count tells the
    /// dimension, e.g. `VXgate VZgate` vs `VXgate VYgate VZgate`). `allowed` lists the
    /// acceptable counts. Returns each value with its text.
    pub fn reals_on_record(
        &mut self,
        field: &str,
        allowed: &[usize],
    ) -> Result<Vec<(f64, String)>> {
        let Some((line, raw)) = self.raw_record() else {
            return Err(Error::parse(
                self.loc(self.lines.len() + 1, None),
                field,
                format!("a record of {allowed:?} values"),
                "end of file",
            ));
        };
        let mut out = Vec::new();
        for (col, tok) in raw
            .split([' ', '\t', ','])
            .scan(0usize, |pos, t| {
                let c = *pos + 1;
                *pos += t.len() + 1;
                Some((c, t))
            })
            .filter(|(_, t)| !t.is_empty())
        {
            match parse_f64(tok) {
                Some(x) => out.push((x, tok.to_string())),
                None => {
                    return Err(Error::parse(
                        self.loc(line, Some(col)),
                        field,
                        "a real number",
                        format!("'{tok}'"),
                    ))
                }
            }
        }
        if !allowed.contains(&out.len()) {
            let exp: Vec<String> = allowed.iter().map(usize::to_string).collect();
            let plural = |n: usize| if n == 1 { "value" } else { "values" };
            return Err(Error::parse(
                self.loc(line, None),
                field,
                format!(
                    "{} {}",
                    exp.join(" or "),
                    plural(*allowed.last().unwrap_or(&2))
                ),
                format!("{} {}", out.len(), plural(out.len())),
            ));
        }
        Ok(out)
    }

    /// Executes one read statement for `fields` (name and kind of each variable).
    pub fn read(&mut self, fields: &[(&str, Kind)]) -> Result<Vec<Item>> {
        let mut cur = Cursor {
            line: self.next_line,
            col: 0,
            after_value: false,
            terminated: false,
            repeat: 0,
            repeat_item: None,
        };
        // Skip blank records before the first value, as gfortran does.
        let start = cur.line;
        let mut out = Vec::with_capacity(fields.len());
        for (k, &(name, kind)) in fields.iter().enumerate() {
            let item = self.next_item(&mut cur, name, kind, fields, k)?;
            out.push(item);
        }
        if let Some(first) = out.first() {
            if first.value.is_some() && first.line > start + 1 && out.len() == fields.len() {
                let skipped = first.line - start - 1;
                if skipped > 0 && (start..first.line - 1).all(|l| self.lines[l].trim().is_empty()) {
                    self.warnings.push(Warning {
                        location: self.loc(start + 1, None),
                        message: format!(
                            "{} blank line(s) skipped before the value of {}",
                            skipped, fields[0].0
                        ),
                    });
                }
            }
        }
        self.next_line = cur.line + 1;
        self.last_line = cur.line + 1;
        Ok(out)
    }

    /// Reads one INTEGER from the next record (a null value is an error here).
    pub fn int(&mut self, field: &str) -> Result<i64> {
        let it = self.read(&[(field, Kind::Int)])?.remove(0);
        match it.value {
            Some(Value::Int(i)) => Ok(i),
            _ => Err(self.null_error(field, &it)),
        }
    }

    /// Reads one REAL from the next record as REAL(4).
    pub fn r4(&mut self, field: &str) -> Result<f32> {
        let it = self.read(&[(field, Kind::Real)])?.remove(0);
        match it.value {
            Some(Value::Real(_)) => Ok(it.as_f32(0.0)),
            _ => Err(self.null_error(field, &it)),
        }
    }

    /// Reads one REAL from the next record as REAL(8).
    pub fn r8(&mut self, field: &str) -> Result<f64> {
        let it = self.read(&[(field, Kind::Real)])?.remove(0);
        match it.value {
            Some(Value::Real(x)) => Ok(x),
            _ => Err(self.null_error(field, &it)),
        }
    }

    /// One read statement of `names.len()` variables of one kind, each converted by `get`
    /// (None for a null value, which is an error here).
    fn read_all<T>(
        &mut self,
        names: &[&str],
        kind: Kind,
        get: impl Fn(&Item) -> Option<T>,
    ) -> Result<Vec<T>> {
        let fields: Vec<_> = names.iter().map(|n| (*n, kind)).collect();
        let items = self.read(&fields)?;
        items
            .iter()
            .zip(names)
            .map(|(it, n)| get(it).ok_or_else(|| self.null_error(n, it)))
            .collect()
    }

    /// Reads `names.len()` REALs from the next record(s) as REAL(4).
    pub fn r4s(&mut self, names: &[&str]) -> Result<Vec<f32>> {
        self.read_all(names, Kind::Real, |it| match it.value {
            Some(Value::Real(_)) => Some(it.as_f32(0.0)),
            _ => None,
        })
    }

    /// Reads `names.len()` REALs from the next record(s) in double precision.
    pub fn r8s(&mut self, names: &[&str]) -> Result<Vec<f64>> {
        self.read_all(names, Kind::Real, |it| match it.value {
            Some(Value::Real(x)) => Some(x),
            _ => None,
        })
    }

    /// Reads `names.len()` INTEGERs from the next record(s).
    pub fn ints(&mut self, names: &[&str]) -> Result<Vec<i64>> {
        self.read_all(names, Kind::Int, |it| match it.value {
            Some(Value::Int(i)) => Some(i),
            _ => None,
        })
    }

    /// Reads one CHARACTER value.
    pub fn string(&mut self, field: &str) -> Result<String> {
        let it = self.read(&[(field, Kind::Str)])?.remove(0);
        match it.value {
            Some(Value::Str(s)) => Ok(s),
            _ => Err(self.null_error(field, &it)),
        }
    }

    fn null_error(&self, field: &str, it: &Item) -> Error {
        Error::parse(
            self.loc(it.line, Some(it.column)),
            field,
            "a value",
            "a null value (empty field or '/')",
        )
    }

    fn next_item(
        &mut self,
        cur: &mut Cursor,
        name: &str,
        kind: Kind,
        fields: &[(&str, Kind)],
        k: usize,
    ) -> Result<Item> {
        if cur.repeat > 0 {
            cur.repeat -= 1;
            let mut it = cur.repeat_item.clone().expect("repeat item set with count");
            it.value = match (&it.value, kind) {
                (None, _) => None,
                _ => self.convert(&it.text, name, kind, it.line, it.column)?,
            };
            return Ok(it);
        }
        if cur.terminated {
            return Ok(Item {
                value: None,
                text: String::new(),
                line: cur.line + 1,
                column: cur.col + 1,
            });
        }
        let mut continued_from: Option<usize> = None;
        loop {
            let Some(line) = self.lines.get(cur.line) else {
                let what = if k == 0 {
                    match kind {
                        Kind::Int => "an integer".to_string(),
                        Kind::Real => "a real number".to_string(),
                        Kind::Str => "a string".to_string(),
                    }
                } else {
                    format!(
                        "{} more value(s) ({}) for this read",
                        fields.len() - k,
                        fields[k..]
                            .iter()
                            .map(|f| f.0)
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                };
                let found = if self.lines.iter().all(|l| l.trim().is_empty()) {
                    "an empty file"
                } else {
                    "end of file"
                };
                return Err(Error::parse(
                    self.loc(cur.line + 1, None),
                    name,
                    what,
                    found,
                ));
            };
            let bytes = line.as_bytes();
            while cur.col < bytes.len() && (bytes[cur.col] == b' ' || bytes[cur.col] == b'\t') {
                cur.col += 1;
            }
            if cur.col >= bytes.len() {
                // End of record acts as a blank: move on (continuation when values are missing).
                if k > 0 || cur.after_value || continued_from.is_some() || !line.trim().is_empty() {
                    continued_from.get_or_insert(cur.line + 1);
                }
                cur.line += 1;
                cur.col = 0;
                cur.after_value = false;
                continue;
            }
            let c = bytes[cur.col];
            if c == b',' {
                cur.col += 1;
                if cur.after_value {
                    cur.after_value = false;
                    continue;
                }
                return Ok(Item {
                    value: None,
                    text: String::new(),
                    line: cur.line + 1,
                    column: cur.col,
                });
            }
            if c == b'/' {
                cur.terminated = true;
                return Ok(Item {
                    value: None,
                    text: String::new(),
                    line: cur.line + 1,
                    column: cur.col + 1,
                });
            }
            // A token.
            let start = cur.col;
            if (c == b'\'' || c == b'"') && kind == Kind::Str {
                let q = c;
                // Bytes, not chars: the line is UTF-8 and the quotes are ASCII.
                let mut sb = Vec::new();
                let mut j = start + 1;
                let mut closed = false;
                while j < bytes.len() {
                    if bytes[j] == q {
                        if j + 1 < bytes.len() && bytes[j + 1] == q {
                            sb.push(q);
                            j += 2;
                            continue;
                        }
                        closed = true;
                        j += 1;
                        break;
                    }
                    sb.push(bytes[j]);
                    j += 1;
                }
                let s = String::from_utf8_lossy(&sb).into_owned();
                if !closed {
                    return Err(Error::parse(
                        self.loc(cur.line + 1, Some(start + 1)),
                        name,
                        "a closing quote",
                        "end of line",
                    ));
                }
                cur.col = j;
                cur.after_value = true;
                let line_no = cur.line + 1;
                if let Some(from) = continued_from {
                    self.warn_continuation(from, line_no, fields);
                }
                return Ok(Item {
                    value: Some(Value::Str(s.clone())),
                    text: s,
                    line: line_no,
                    column: start + 1,
                });
            }
            let mut j = start;
            while j < bytes.len() && !matches!(bytes[j], b' ' | b'\t' | b',' | b'/') {
                j += 1;
            }
            let text = line[start..j].to_string();
            cur.col = j;
            cur.after_value = true;
            let line_no = cur.line + 1;
            if let Some(from) = continued_from {
                self.warn_continuation(from, line_no, fields);
            }
            // Repeat count r*c.
            let (count, body, body_col) = match text.find('*') {
                Some(p) if p > 0 && text[..p].bytes().all(|b| b.is_ascii_digit()) => {
                    let r: usize = text[..p].parse().unwrap_or(0);
                    if r == 0 {
                        return Err(Error::parse(
                            self.loc(line_no, Some(start + 1)),
                            name,
                            "a repeat count of at least 1 in r*c",
                            format!("'{text}'"),
                        ));
                    }
                    (r, text[p + 1..].to_string(), start + p + 2)
                }
                _ => (1, text.clone(), start + 1),
            };
            let value = if body.is_empty() && count > 1 || (body.is_empty() && text.ends_with('*'))
            {
                None
            } else {
                self.convert(&body, name, kind, line_no, body_col)?
            };
            let item = Item {
                value,
                text: body,
                line: line_no,
                column: body_col,
            };
            if count > 1 {
                cur.repeat = count - 1;
                cur.repeat_item = Some(item.clone());
            }
            return Ok(item);
        }
    }

    fn warn_continuation(&mut self, from: usize, to: usize, fields: &[(&str, Kind)]) {
        if from == to {
            return;
        }
        let names: Vec<&str> = fields.iter().map(|f| f.0).collect();
        self.warnings.push(Warning {
            location: self.loc(from, None),
            message: format!(
                "line {from} has too few values for the read of ({}); the read continued onto \
                 line {to}, as gfortran does silently",
                names.join(", ")
            ),
        });
    }

    fn convert(
        &self,
        text: &str,
        name: &str,
        kind: Kind,
        line: usize,
        col: usize,
    ) -> Result<Option<Value>> {
        let loc = || self.loc(line, Some(col));
        match kind {
            Kind::Int => match parse_int(text) {
                Some(i) if i32::try_from(i).is_ok() => Ok(Some(Value::Int(i))),
                Some(_) => Err(Error::parse(
                    loc(),
                    name,
                    "an integer that fits a default INTEGER (32 bits)",
                    format!("'{text}'"),
                )),
                None => Err(Error::parse(loc(), name, "an integer", format!("'{text}'"))),
            },
            Kind::Real => match parse_f64(text) {
                Some(x) => Ok(Some(Value::Real(x))),
                None => Err(Error::parse(
                    loc(),
                    name,
                    "a real number",
                    format!("'{text}'"),
                )),
            },
            Kind::Str => Ok(Some(Value::Str(text.to_string()))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rd(t: &str) -> LdReader {
        LdReader::new("t", t)
    }

    #[test]
    fn comments_and_separators() {
        let mut r = rd("4.0,4.0  Box dimensions\r\n0, 1.0\n2.75 0.20 x\n");
        assert_eq!(r.r8s(&["LX", "LZ"]).unwrap(), vec![4.0, 4.0]);
        assert_eq!(r.r8s(&["a", "b"]).unwrap(), vec![0.0, 1.0]);
        assert_eq!(r.r8s(&["a", "b"]).unwrap(), vec![2.75, 0.2]);
        assert!(r.at_eof());
        assert!(r.warnings().is_empty());
    }

    #[test]
    fn continuation_warns() {
        let mut r = rd("1.0\n2.0 rest\n3\n");
        assert_eq!(r.r8s(&["a", "b"]).unwrap(), vec![1.0, 2.0]);
        assert_eq!(r.warnings().len(), 1);
        assert!(r.warnings()[0].message.contains("line 1"));
        assert!(r.warnings()[0].message.contains("line 2"));
        assert_eq!(r.int("c").unwrap(), 3);
    }

    #[test]
    fn comment_starting_with_text_on_short_line_is_an_error() {
        let mut r = rd("1.0 comment\n2.0\n");
        let e = r.r8s(&["a", "b"]).unwrap_err().to_string();
        assert_eq!(e, "t:1:5: b: expected a real number, found 'comment'");
    }

    #[test]
    fn repeats_nulls_slash() {
        let mut r = rd("2*0.5\n,7\n1 /\n");
        assert_eq!(r.r8s(&["a", "b"]).unwrap(), vec![0.5, 0.5]);
        let items = r.read(&[("a", Kind::Int), ("b", Kind::Int)]).unwrap();
        assert_eq!(items[0].int_or(-1), -1);
        assert_eq!(items[1].int_or(-1), 7);
        let items = r.read(&[("a", Kind::Int), ("b", Kind::Int)]).unwrap();
        assert_eq!(items[0].int_or(-1), 1);
        assert_eq!(items[1].value, None);
    }

    #[test]
    fn integer_given_real_is_an_error() {
        let mut r = rd("1.0   kernel\n");
        let e = r.int("kernel").unwrap_err().to_string();
        assert_eq!(e, "t:1:1: kernel: expected an integer, found '1.0'");
    }

    #[test]
    fn eof_is_located() {
        let mut r = rd("1\n");
        r.int("a").unwrap();
        let e = r.int("b").unwrap_err().to_string();
        assert_eq!(e, "t:2: b: expected an integer, found end of file");
    }

    #[test]
    fn strings() {
        let mut r = rd("dir/file.dat x\n'a b' c\n");
        assert_eq!(r.string("f").unwrap(), "dir");
        assert_eq!(r.string("f").unwrap(), "a b");
    }
}
