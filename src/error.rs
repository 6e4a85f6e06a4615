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
            Error::Inconsistent { location, .. } | Error::Unsupported { location, .. } => {
                Some(location)
            }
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

/// Reads a whole file as text, rejecting binary content with a located error.
///
/// Fortran formatted files are ASCII; a NUL byte or invalid UTF-8 means the file is not one.
pub fn read_text(path: &Path) -> Result<String> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    text_from_bytes(path, bytes)
}

/// Converts file bytes to text, with a located error on binary content.
pub fn text_from_bytes(path: &Path, bytes: Vec<u8>) -> Result<String> {
    let bad = bytes.iter().position(|&b| {
        b == 0 || b >= 0x80 || (b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0c))
    });
    let check = match bad {
        Some(pos) => Err(pos),
        None => String::from_utf8(bytes.clone()).map_err(|e| e.utf8_error().valid_up_to()),
    };
    match check {
        Ok(s) => Ok(s),
        Err(pos) => {
            let line = bytes[..pos].iter().filter(|&&b| b == b'\n').count() + 1;
            let col = pos
                - bytes[..pos]
                    .iter()
                    .rposition(|&b| b == b'\n')
                    .map_or(0, |p| p + 1)
                + 1;
            Err(Error::parse(
                Location::new(path, line).with_column(col),
                "file content",
                "ASCII text (a Fortran formatted file)",
                format!("byte 0x{:02x}", bytes[pos]),
            ))
        }
    }
}
