//! Typed, located errors for everything that reads user input.
//!
//! Every bad input produces an [`Error`] that names the file, the line (and the column where
//! it helps), the field or record, what was expected and what was found. The binary prints the
//! error with `Display` and exits non-zero; the library never panics on user input.

use std::fmt;
use std::path::{Path, PathBuf};

/// Where in an input file a problem was found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The file as the user named it (or `<stdin>`).
    pub file: PathBuf,
    /// 1-based line number; 0 when the problem concerns the whole file.
    pub line: usize,
    /// 1-based column, when it helps.
    pub column: Option<usize>,
}

impl Location {
    /// A location at `line` (1-based) of `file`, no column.
    pub fn new(file: impl AsRef<Path>, line: usize) -> Self {
        Self {
            file: file.as_ref().to_path_buf(),
            line,
            column: None,
        }
    }

    /// The same location with a column.
    pub fn with_column(mut self, column: usize) -> Self {
        self.column = Some(column);
        self
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if self.line > 0 {
            write!(f, ":{}", self.line)?;
            if let Some(c) = self.column {
                write!(f, ":{c}")?;
            }
        }
        Ok(())
    }
}

/// A bad value or record in an input file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    /// Where.
    pub location: Location,
    /// The field or record name, with its SPHysics variable name where there is one
    /// (e.g. `INDAT record 26 (np)`).
    pub field: String,
    /// What the format requires there.
    pub expected: String,
    /// What the file holds there (quoted text, `end of file`, ...).
    pub found: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {}: expected {}, found {}",
            self.location, self.field, self.expected, self.found
        )
    }
}

/// Every error the library reports.
#[derive(Debug)]
pub enum Error {
    /// A malformed value or record.
    Parse(Box<ParseError>),
    /// A file could not be opened, read or written.
    Io {
        /// The file concerned.
        file: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// Files that are each well formed but disagree with one another (e.g. a PART file whose
    /// row count differs from INDAT's np).
    Inconsistent {
        /// The file in which the disagreement shows.
        location: Location,
        /// What disagrees with what.
        message: String,
    },
    /// A valid request that this program refuses (an option SPHysics rejects, an unverified
    /// legacy branch, ...).
    Unsupported {
        /// Where the request was made.
        location: Location,
        /// Why it is refused.
        message: String,
    },
    /// A run that went wrong and was stopped: a failed health check or too many particles
    /// lost at once (docs/solver/health.md).
    Unstable {
        /// The run folder.
        location: Location,
        /// Time, step, particle, field, value and the likely cause.
        message: String,
    },
}

/// The library's result type.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// A parse error at `location`.
    pub fn parse(
        location: Location,
        field: impl Into<String>,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Self {
        Error::Parse(Box::new(ParseError {
            location,
            field: field.into(),
            expected: expected.into(),
            found: found.into(),
        }))
    }

    /// An I/O error on `file`.
    pub fn io(file: impl AsRef<Path>, source: std::io::Error) -> Self {
        Error::Io {
            file: file.as_ref().to_path_buf(),
            source,
        }
    }

    /// The location of the error, if it has one.
    pub fn location(&self) -> Option<&Location> {
        match self {
            Error::Parse(p) => Some(&p.location),
            Error::Io { .. } => None,
            Error::Inconsistent { location, .. }
            | Error::Unsupported { location, .. }
            | Error::Unstable { location, .. } => Some(location),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Parse(p) => p.fmt(f),
            Error::Io { file, source } => write!(f, "{}: {}", file.display(), source),
            Error::Inconsistent { location, message } => write!(f, "{location}: {message}"),
            Error::Unsupported { location, message } => {
                write!(f, "{location}: not supported: {message}")
            }
            Error::Unstable { location, message } => {
                write!(f, "{location}: run stopped: {message}")
            }
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// Reads a whole file as text as gfortran reads a formatted file ([`text_from_bytes`]),
/// rejecting binary content with a located error.
pub fn read_text(path: &Path) -> Result<String> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    text_from_bytes(path, bytes)
}

/// The UTF-8 byte-order mark some editors put at the start of a file.
const BOM: &[u8] = b"\xef\xbb\xbf";

/// Position of the first NUL or control byte other than tab, LF, CR and form feed.
fn first_control(bytes: &[u8]) -> Option<usize> {
    bytes
        .iter()
        .position(|&b| b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0c))
}

/// Converts file bytes to text as gfortran's formatted reads see them: a leading UTF-8
/// byte-order mark is dropped; a lone CR (old Mac line ends) ends a line as LF does; the
/// bytes are UTF-8 or, where they are not, one character per byte (Latin-1), so an accented
/// comment after the values reads as it does in the Fortran. NUL and other control bytes
/// (tab, LF, CR and form feed apart) mean a binary file: a located error (line and column
/// counted in bytes).
pub fn text_from_bytes(path: &Path, mut bytes: Vec<u8>) -> Result<String> {
    if bytes.starts_with(BOM) {
        bytes.drain(..BOM.len());
    }
    if let Some(pos) = first_control(&bytes) {
        let line = bytes[..pos].iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = bytes[..pos]
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |p| p + 1);
        let found = match bytes[pos] {
            0 => "byte 0x00 (NUL)".to_string(),
            b => format!("control byte 0x{b:02x}"),
        };
        return Err(Error::parse(
            Location::new(path, line).with_column(pos - line_start + 1),
            "file content",
            "text (a Fortran formatted file)",
            found,
        ));
    }
    let text = match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => e.into_bytes().iter().map(|&b| char::from(b)).collect(),
    };
    Ok(lone_cr_to_lf(text))
}

/// Replaces every CR that is not followed by LF with LF.
fn lone_cr_to_lf(text: String) -> String {
    if !text.contains('\r') {
        return text;
    }
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\r' && chars.peek() != Some(&'\n') {
            out.push('\n');
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_read_as_gfortran_reads_it() {
        let p = Path::new("F");
        // A byte-order mark is dropped, lone CRs end lines, Latin-1 bytes are characters.
        let t = text_from_bytes(p, b"\xef\xbb\xbf1 caf\xe9\r2\r\n3".to_vec()).unwrap();
        assert_eq!(t, "1 caf\u{e9}\n2\r\n3");
        // UTF-8 stays UTF-8.
        assert_eq!(text_from_bytes(p, "é".as_bytes().to_vec()).unwrap(), "é");
        // NUL and control bytes are a binary file, located.
        let e = text_from_bytes(p, b"1 2\n3\x00".to_vec())
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "F:2:2: file content: expected text (a Fortran formatted file), found byte 0x00 (NUL)"
        );
        let e = text_from_bytes(p, b"\x07".to_vec())
            .unwrap_err()
            .to_string();
        assert!(e.contains("control byte 0x07"), "{e}");
    }
}
