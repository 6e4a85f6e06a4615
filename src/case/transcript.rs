//! The generator's stdout: each question's prompt and the answer echoed, like SPHysicsgen's
//! `CaseN.out`, followed by the generator's diagnostics.

use super::{AnswerValue, Case};
use crate::fortran::ld_write::{self, Dialect};

/// The prompt printed before the answer to `question` (the stable id of
/// [`super::Answer::question`]).
pub fn prompt(question: &str) -> &str {
    question
}

/// The transcript lines: prompts and echoed answers in question order, then `log`.
pub fn render(case: &Case, log: &[String]) -> Vec<String> {
    let mut out = Vec::new();
    for a in &case.transcript {
        out.push(format!(" {}", prompt(a.question)));
        let mut line = String::new();
        for v in &a.values {
            match v {
                AnswerValue::Int(i) => line.push_str(&ld_write::int(*i)),
                AnswerValue::Real(x) => line.push_str(&ld_write::r4(*x as f32, Dialect::Modern)),
                AnswerValue::Str(s) => line.push_str(&format!(" {s}")),
            }
        }
        out.push(line);
    }
    out.extend(log.iter().cloned());
    out
}
