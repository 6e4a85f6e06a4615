//! The generator's stdout: each question's prompt and the answer echoed, like SPHysicsgen's
//! `CaseN.out`, with the generator's diagnostics where SPHysicsgen prints them.
//!
//! Everything is data, in the tables of the private `tables` file:
//!
//! * [`PROMPTS`] — the prompt lines of each question id exactly as SPHysicsgen_2D prints them
//!   (copied from the 2D fixtures' `gen/*.out`), with a condition for the ids whose wording
//!   depends on an earlier answer (box or beach, viscosity kind, paddle type). An id missing
//!   from it (3D-only questions, branches no fixture takes) is prompted with [`question_text`].
//!   In 3D, the ids of [`DIM_SPECIFIC`] (whose 2D wording names x and z only) use it too.
//! * [`ECHOES`] — how each answer is echoed: list-directed, in the precision of the SPHysics
//!   variable (REAL(4), REAL(8), INTEGER, CHARACTER), on one or more lines, some with a label
//!   (` i_EoS           1`).
//! * [`NOTES`] — fixed lines printed after an answer under a condition.
//! * [`LOG_PLACES`] — before which question each kind of generator diagnostic goes; a line of
//!   an unknown kind goes with the next known line, and lines whose question never comes go at
//!   the end.

mod tables;

pub use tables::{EchoLine, Kind, When, DIM_SPECIFIC, ECHOES, LOG_PLACES, NOTES, PROMPTS};

use super::questions::question_text;
use super::{AnswerValue, Case, Geometry};
use crate::fortran::ld_write::{self, Dialect};
use crate::io::Dim;
use Kind::{I, R4, R8};

/// One question as printed: its prompt lines and its echoed answer lines.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// The question id ([`super::Answer::question`]).
    pub question: &'static str,
    /// The prompt lines.
    pub prompt: Vec<String>,
    /// The echoed answer lines.
    pub answer: Vec<String>,
    /// Fixed lines printed after the answer ([`NOTES`]).
    pub notes: Vec<String>,
}

/// What the conditions of [`When`] look at.
struct Context {
    geometry: i32,
    viscosity: i32,
    algorithm: i32,
    paddle: i32,
}

impl Context {
    fn holds(&self, w: When) -> bool {
        match w {
            When::Any => true,
            When::Box => self.geometry == 1,
            When::Beach => self.geometry == 2,
            When::Viscosity(v) => self.viscosity == v,
            When::Paddle(p) => self.paddle == p,
            When::Algorithm(a) => self.algorithm == a,
        }
    }
}

/// The prompt lines of `question` in the `dim` flow under `ctx`.
fn prompt_lines(question: &str, dim: Dim, ctx: &Context) -> Vec<String> {
    let row = PROMPTS
        .iter()
        .find(|(id, w, _)| *id == question && ctx.holds(*w))
        .filter(|_| !(dim == Dim::Three && DIM_SPECIFIC.contains(&question)));
    match row {
        Some((_, _, lines)) => lines.iter().map(|s| s.to_string()).collect(),
        None => vec![format!(
            " {}",
            question_text(question, dim).unwrap_or(question)
        )],
    }
}

/// The echo lines of `values` for `question` (by value type for an id missing from
/// [`ECHOES`]).
fn echo_lines(question: &str, values: &[AnswerValue]) -> Vec<String> {
    let spec: &[EchoLine] = ECHOES
        .iter()
        .find(|(id, _)| *id == question)
        .map_or(&[("", &[])], |(_, s)| *s);
    let mut out = Vec::new();
    let mut vals = values.iter();
    for (k, (label, kinds)) in spec.iter().enumerate() {
        let last = k + 1 == spec.len();
        let mut line = if label.is_empty() {
            String::new()
        } else {
            format!(" {label}")
        };
        let mut n = 0;
        loop {
            if n >= kinds.len() && !last {
                break;
            }
            let Some(v) = vals.next() else { break };
            let kind = kinds.get(n).or(kinds.last()).copied();
            line.push_str(&item(v, kind, !label.is_empty()));
            n += 1;
        }
        out.push(line);
    }
    out
}

/// One list-directed item; `after_text` when it follows a CHARACTER item on the line (which
/// leaves no separating blank before another CHARACTER item).
fn item(v: &AnswerValue, kind: Option<Kind>, after_text: bool) -> String {
    let real = |x: f64| match kind {
        Some(R8) => ld_write::r8(x),
        _ => ld_write::r4(x as f32, Dialect::Modern),
    };
    match v {
        AnswerValue::Int(i) => match kind {
            Some(R4 | R8) => real(*i as f64),
            _ => ld_write::int(*i),
        },
        AnswerValue::Real(x) => match kind {
            Some(I) => ld_write::int(*x as i64),
            _ => real(*x),
        },
        AnswerValue::Str(s) => {
            let len = match kind {
                Some(Kind::S(len)) => len,
                _ => s.chars().count(),
            };
            let t = ld_write::string(s, len);
            if after_text {
                t[1..].to_string()
            } else {
                t
            }
        }
    }
}

/// Every answered question of `case` as SPHysicsgen prints it, in question order.
pub fn entries(case: &Case) -> Vec<Entry> {
    let mut ctx = Context {
        geometry: match case.geometry {
            Geometry::Box(_) => 1,
            Geometry::Beach(_) => 2,
            Geometry::External => 3,
            Geometry::Flume(_) => 4,
        },
        viscosity: case.viscosity,
        algorithm: case.algorithm,
        paddle: 0,
    };
    let mut out = Vec::new();
    for a in &case.transcript {
        if a.question == "wavemaker.type" {
            if let Some(AnswerValue::Int(t)) = a.values.first() {
                ctx.paddle = *t as i32;
            }
        }
        let notes = NOTES
            .iter()
            .filter(|(id, w, _)| *id == a.question && ctx.holds(*w))
            .flat_map(|(_, _, lines)| lines.iter().map(|s| s.to_string()))
            .collect();
        out.push(Entry {
            question: a.question,
            prompt: prompt_lines(a.question, case.dim, &ctx),
            answer: echo_lines(a.question, &a.values),
            notes,
        });
    }
    out
}

/// For each line of `log`, the index of the entry it is printed before (`entries.len()` for
/// the end); non-decreasing.
fn log_slots(entries: &[Entry], log: &[String]) -> Vec<usize> {
    let end = entries.len();
    // The LOG_PLACES row of each line.
    let kind: Vec<Option<usize>> = log
        .iter()
        .map(|l| LOG_PLACES.iter().position(|(p, _)| l.starts_with(p)))
        .collect();
    let mut slots = vec![None; log.len()];
    let (mut from, mut prev_kind) = (0, None);
    for (k, row) in kind.iter().enumerate() {
        if let Some(row) = *row {
            // A repeated kind (one line per fill region, …) belongs to a later question.
            if prev_kind == Some(row) && from < end {
                from += 1;
            }
            let ids = LOG_PLACES[row].1;
            let s = (from..end)
                .find(|&i| ids.contains(&entries[i].question))
                .unwrap_or(end);
            slots[k] = Some(s);
            from = s;
            prev_kind = Some(row);
        }
    }
    // A line of unknown kind goes with the next known line (progress lines come before the
    // summary line that ends their block), or at the end.
    let mut next = None;
    for k in (0..log.len()).rev() {
        if slots[k].is_none() {
            slots[k] = next;
        }
        next = slots[k];
    }
    slots.into_iter().map(|s| s.unwrap_or(end)).collect()
}

/// The transcript lines: prompts and echoed answers in question order, with the generator's
/// `log` lines placed per [`LOG_PLACES`].
pub fn render(case: &Case, log: &[String]) -> Vec<String> {
    let entries = entries(case);
    let slots = log_slots(&entries, log);
    let mut out = Vec::new();
    let mut next_log = 0;
    for (i, e) in entries.iter().enumerate() {
        while next_log < log.len() && slots[next_log] == i {
            out.push(log[next_log].clone());
            next_log += 1;
        }
        out.extend(e.prompt.iter().cloned());
        out.extend(e.answer.iter().cloned());
        out.extend(e.notes.iter().cloned());
    }
    out.extend(log[next_log..].iter().cloned());
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::questions::question_ids;

    #[test]
    fn every_question_has_an_echo_and_tables_name_known_ids() {
        for id in question_ids() {
            assert!(ECHOES.iter().any(|e| e.0 == id), "{id} has no echo");
        }
        let known: Vec<&str> = question_ids().collect();
        for id in PROMPTS
            .iter()
            .map(|p| p.0)
            .chain(ECHOES.iter().map(|e| e.0))
            .chain(NOTES.iter().map(|n| n.0))
            .chain(DIM_SPECIFIC.iter().copied())
            .chain(LOG_PLACES.iter().flat_map(|l| l.1.iter().copied()))
        {
            assert!(known.contains(&id), "unknown question id {id}");
        }
    }

    #[test]
    fn echo_formats() {
        use AnswerValue::{Int, Real, Str};
        assert_eq!(echo_lines("eos", &[Int(1)]), [" i_EoS           1"]);
        assert_eq!(
            echo_lines("lattice", &[Int(2)]),
            [" Lattice Type =            2"]
        );
        assert_eq!(
            echo_lines("dt", &[Real(1e-4), Int(1)]),
            ["   9.99999975E-05           1"]
        );
        assert_eq!(
            echo_lines("box.spacing", &[Real(0.03), Real(0.03)]),
            ["   2.9999999999999999E-002   2.9999999999999999E-002"]
        );
        assert_eq!(
            echo_lines("periodicity", &[Int(0), Int(1), Int(0)]),
            [
                " X-Direction:            0",
                " Y-Direction:            1",
                " Z-Direction:            0"
            ]
        );
        assert_eq!(
            echo_lines("wavemaker.file", &[Str("FocusWavePaddle.dat".into())]),
            ["  paddle_fileName = FocusWavePaddle.dat                     "]
        );
        // Unknown ids echo by value type.
        assert_eq!(echo_lines("nope", &[Int(3)]), ["           3"]);
    }
}
