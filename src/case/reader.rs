//! The answer reader under the question flow: the character checks a case file passes
//! before it is read, and the `Parser`'s reading machinery — one question is one gfortran
//! list-directed `read(*,*)`, recorded in the transcript, with the checks every menu and
//! yes/no answer gets. The flow itself (which question comes when) is in [`super::flow`].

use super::questions::question_text;
use super::{Answer, AnswerValue};
use crate::error::{Error, Location, Result};
use crate::fortran::ld_read::{Item, Kind, LdReader, Warning};
use crate::io::Dim;
use std::path::{Path, PathBuf};

/// Whether the 3D floating-body block starts with a "Type of Floating Object" question
/// (`docs/case-files.md §4`, note N1: unresolved). 2D always asks it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FbType {
    /// A body block whose first line holds exactly one integer value starts with the type
    /// answer; otherwise it starts with the dimensions (which always hold three values).
    #[default]
    Auto,
    /// Every 3D body block starts with the type answer.
    Yes,
    /// No 3D body block has a type answer (type 1, square, as in the guide's table 6).
    No,
}

/// How to read a case file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ParseOptions {
    /// Which generator's questions to follow: SPHysicsgen_2D or SPHysicsgen_3D.
    pub dim: Dim,
    /// The 3D floating-body type question (ignored in 2D).
    pub fbtype: FbType,
}

/// Reads a case file as gfortran reads standard input ([`crate::error::text_from_bytes`]: a
/// byte-order mark dropped, lone CRs ending lines, non-UTF-8 bytes read one character per
/// byte, binary content refused with a located error).
pub(super) fn read_text(path: &Path) -> Result<String> {
    crate::error::read_text(path)
}

/// One answer: the items read (each knows its line and column).
pub(super) struct Ans {
    pub(super) items: Vec<Item>,
}

impl Ans {
    /// Value `k` as an INTEGER (0 for a null value).
    pub(super) fn int(&self, k: usize) -> i32 {
        // The reader only accepts values that fit a default INTEGER.
        self.items[k].int_or(0) as i32
    }

    /// Value `k` as a REAL (0 for a null value).
    pub(super) fn real(&self, k: usize) -> f64 {
        self.items[k].real_or(0.0)
    }
}

/// An INTEGER answer: its value, location, and whether the file gave a null value.
pub(super) struct Code {
    pub(super) value: i32,
    pub(super) loc: Location,
    pub(super) line: usize,
    pub(super) null: bool,
}

impl Code {
    /// The answer as found in the file, for messages.
    pub(super) fn found(&self) -> String {
        if self.null {
            "a null value (empty field or '/'), which keeps the default 0".to_string()
        } else {
            self.value.to_string()
        }
    }
}

/// The state of one walk of the question flow over one case file.
pub(super) struct Parser<'o> {
    pub(super) rd: LdReader,
    pub(super) opts: &'o ParseOptions,
    /// Folder of the case file ("" for a bare file name).
    pub(super) dir: PathBuf,
    pub(super) transcript: Vec<Answer>,
    pub(super) warnings: Vec<Warning>,
}

impl<'o> Parser<'o> {
    /// A walk over `text`, the content of `file`.
    pub(super) fn new(file: &Path, text: &str, opts: &'o ParseOptions) -> Self {
        Self {
            rd: LdReader::new(file, text),
            opts,
            dir: file.parent().map(Path::to_path_buf).unwrap_or_default(),
            transcript: Vec::new(),
            warnings: Vec::new(),
        }
    }

    /// Whether this is the SPHysicsgen_3D flow.
    pub(super) fn three(&self) -> bool {
        self.opts.dim == Dim::Three
    }

    /// The wording of question `id` in this flow (the id itself if it is missing from
    /// `QUESTIONS`, which the tests rule out).
    pub(super) fn text(&self, id: &'static str) -> &'static str {
        question_text(id, self.opts.dim).unwrap_or(id)
    }

    /// The location of item `it`.
    pub(super) fn loc(&self, it: &Item) -> Location {
        self.rd.loc(it.line, Some(it.column))
    }

    /// The error for answer `it`: `field` names the question, then what was expected and found.
    pub(super) fn reject(
        &self,
        it: &Item,
        field: impl Into<String>,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Error {
        Error::parse(self.loc(it), field, expected, found)
    }

    /// The line of the last answer to question `id` (0 if none).
    pub(super) fn line_of(&self, id: &str) -> usize {
        self.transcript
            .iter()
            .rev()
            .find(|a| a.question == id)
            .map_or(0, |a| a.line)
    }

    /// Records a warning.
    pub(super) fn warn(&mut self, location: Location, message: String) {
        self.warnings.push(Warning { location, message });
    }

    // --- one read statement -------------------------------------------------------------------

    /// Asks question `id`: one list-directed read of `vars`, recorded in the transcript.
    pub(super) fn ask(&mut self, id: &'static str, vars: &[(&str, Kind)]) -> Result<Ans> {
        let text = self.text(id);
        let names: Vec<String> = if vars.len() == 1 {
            vec![text.to_string()]
        } else {
            vars.iter().map(|(v, _)| format!("{text} [{v}]")).collect()
        };
        let fields: Vec<(&str, Kind)> = names
            .iter()
            .zip(vars)
            .map(|(n, &(_, k))| (n.as_str(), k))
            .collect();
        let result = self.rd.read(&fields);
        let mut warnings = self.rd.take_warnings();
        if vars.len() > 1 {
            // The reader lists every variable by its field name; name them once instead.
            let full = names.join(", ");
            let short = vars.iter().map(|v| v.0).collect::<Vec<_>>().join(", ");
            for w in &mut warnings {
                w.message = w
                    .message
                    .replace(&format!("({full})"), &format!("{text} ({short})"));
            }
            if let Err(Error::Parse(p)) = &result {
                let mut p = p.clone();
                for (n, v) in names.iter().zip(vars) {
                    p.expected = p.expected.replace(n.as_str(), v.0);
                }
                self.warnings.extend(warnings);
                return Err(Error::Parse(p));
            }
        }
        self.warnings.extend(warnings);
        let items = result?;
        // Infinity, NaN or a value beyond REAL(4) can only give a case that hangs or fills its
        // outputs with NaN.
        for (it, (name, k)) in items.iter().zip(&fields) {
            if *k == Kind::Real {
                let x = it.real_or(0.0);
                if !(x.is_finite() && x.abs() <= f64::from(f32::MAX)) {
                    return Err(self.reject(
                        it,
                        name.to_string(),
                        "a finite number",
                        it.text.clone(),
                    ));
                }
            }
        }
        let values = items
            .iter()
            .zip(vars)
            .map(|(it, &(_, k))| match k {
                Kind::Int => AnswerValue::Int(it.int_or(0)),
                Kind::Real => AnswerValue::Real(it.real_or(0.0)),
                Kind::Str => AnswerValue::Str(it.str_or("")),
            })
            .collect();
        let line = items.first().map_or(self.rd.line(), |it| it.line);
        self.transcript.push(Answer {
            question: id,
            line,
            values,
        });
        Ok(Ans { items })
    }

    /// One INTEGER.
    pub(super) fn int(&mut self, id: &'static str) -> Result<Code> {
        let a = self.ask(id, &[("", Kind::Int)])?;
        Ok(Code {
            value: a.int(0),
            loc: self.loc(&a.items[0]),
            line: a.items[0].line,
            null: a.items[0].value.is_none(),
        })
    }

    /// One REAL.
    pub(super) fn real(&mut self, id: &'static str) -> Result<f64> {
        Ok(self.ask(id, &[("", Kind::Real)])?.real(0))
    }

    /// N REALs named `names`.
    pub(super) fn reals<const N: usize>(
        &mut self,
        id: &'static str,
        names: [&str; N],
    ) -> Result<[f64; N]> {
        let vars: Vec<(&str, Kind)> = names.iter().map(|n| (*n, Kind::Real)).collect();
        let a = self.ask(id, &vars)?;
        Ok(std::array::from_fn(|k| a.real(k)))
    }

    /// Refuses value `k` of answer `a` (question `id`, variable `var`, "" for a one-value
    /// question) unless it is greater than 0; `why` says what a value ≤ 0 would do.
    pub(super) fn require_positive(
        &self,
        a: &Ans,
        k: usize,
        id: &'static str,
        var: &str,
        why: &str,
    ) -> Result<()> {
        if a.real(k) > 0.0 {
            return Ok(());
        }
        let field = if var.is_empty() {
            self.text(id).to_string()
        } else {
            format!("{} [{var}]", self.text(id))
        };
        let it = &a.items[k];
        let found = if it.value.is_none() {
            "a null value (empty field or '/'), which keeps the default 0".to_string()
        } else {
            it.text.clone()
        };
        Err(self.reject(it, field, format!("a value > 0 ({why})"), found))
    }

    /// An (x, y, z) answer: 3 values in 3D, (x, z) in 2D with y = 0.
    pub(super) fn xyz(&mut self, id: &'static str, names: [&str; 3]) -> Result<[f64; 3]> {
        if self.three() {
            self.reals(id, names)
        } else {
            let [x, z] = self.reals(id, [names[0], names[2]])?;
            Ok([x, 0.0, z])
        }
    }

    /// A (min, max) pair.
    pub(super) fn pair(&mut self, id: &'static str, names: [&str; 2]) -> Result<[f64; 2]> {
        self.reals(id, names)
    }

    /// A menu answer that must be one of `allowed` (`what` names the menu in the message).
    pub(super) fn code(&mut self, id: &'static str, allowed: &[i32], what: &str) -> Result<Code> {
        let c = self.int(id)?;
        if !allowed.contains(&c.value) {
            return Err(Error::parse(
                c.loc.clone(),
                self.text(id),
                format!(
                    "{} (SPHysicsgen stops on any other {what})",
                    list_codes(allowed)
                ),
                c.found(),
            ));
        }
        Ok(c)
    }

    /// A yes/no answer: only 1 means yes (as in SPHysicsgen's `if (answer == 1)`); any value
    /// other than 0 and 1 is taken as no, with a warning.
    pub(super) fn yes(&mut self, id: &'static str) -> Result<bool> {
        let c = self.int(id)?;
        self.warn_if_not_yes_no(id, &c);
        Ok(c.value == 1)
    }

    /// Warns when a yes/no answer is neither 0 nor 1.
    pub(super) fn warn_if_not_yes_no(&mut self, id: &'static str, c: &Code) {
        if c.value != 0 && c.value != 1 {
            let text = self.text(id);
            self.warn(
                c.loc.clone(),
                format!(
                    "{text}: answer {} is taken as no (only 1 means yes)",
                    c.value
                ),
            );
        }
    }
}

pub(super) use crate::io::options::list_codes;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn code_lists() {
        assert_eq!(list_codes(&[1, 2, 3, 5]), "1, 2, 3 or 5");
        assert_eq!(list_codes(&[1, 2]), "1 or 2");
        assert_eq!(list_codes(&[1]), "1");
    }
}
