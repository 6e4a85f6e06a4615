//! The Case-file question flow: SPHysicsgen_2D / SPHysicsgen_3D answers → [`Case`].
//!
//! [`parse_case`] walks exactly the question flow of `docs/case-files.md §2` (2D) or §3 (3D).
//! Each question is **one** gfortran list-directed `read(*,*)` statement ([`LdReader::read`]):
//! it starts on the next line, takes as many values as the question has variables
//! (continuing onto the next line, with a warning, when a line has too few) and discards the
//! rest of the line as a comment. A null value (empty field, `/`) keeps the documented
//! default, 0. Every answer is recorded in [`Case::transcript`] under a stable question id,
//! and every check SPHysicsgen makes is made here, as a located [`Error`] that quotes the
//! question.
//!
//! The question ids, their wordings and the codes each menu accepts are in
//! [`super::questions`] (re-exported here: [`question_text`], [`question_ids`]); the reading
//! machinery and the character checks are in the private `reader` module, the flow in the
//! private `flow` module (one file per geometry).
//!
//! [`LdReader::read`]: crate::fortran::ld_read::LdReader::read
//! [`Error`]: crate::error::Error

pub use super::questions::{question_ids, question_text};
use super::reader::{read_text, Parser};
pub use super::reader::{FbType, ParseOptions};
use super::Case;
use crate::error::Result;
use std::path::Path;

/// Parses the text of a case file (`file` names it in errors and is where relative paddle file
/// names are looked up first).
pub fn parse_case(file: &Path, text: &str, opts: &ParseOptions) -> Result<Case> {
    // As gfortran reads it: no byte-order mark, lone CRs end lines, no binary content.
    let text = crate::error::text_from_bytes(file, text.as_bytes().to_vec())?;
    Parser::new(file, &text, opts).run()
}

impl Case {
    /// Reads and parses a case file (UTF-8 text; NUL and other binary bytes are refused with a
    /// located error).
    pub fn read(path: &Path, opts: &ParseOptions) -> Result<Case> {
        parse_case(path, &read_text(path)?, opts)
    }
}
