//! Acceptance: `sphysics gen` prints the same questions and answers, in the same order, as
//! SPHysicsgen_2D's stdout (`gen/*.out` of the 2D fixtures).
//!
//! For each fixture the real binary is run on the case file. Each answered question's prompt
//! lines ([`transcript::entries`]) are looked up, in order, in our stdout and in the `.out`,
//! each at or after the end of the previous match (so the `.out`'s diagnostics are skipped);
//! the answer lines that follow are then compared: numbers as values (integers exactly, reals
//! to 1e-6 relative), other words as text, and the whole line byte for byte (which checks the
//! REAL(4)/REAL(8) echo precision). Every question of `case.transcript` must be matched.

mod common;

use sphysics::case::parse::ParseOptions;
use sphysics::case::{transcript, Case};
use sphysics::io::Dim;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The 2D fixture pairs (case file, SPHysicsgen_2D stdout) that exist.
fn fixture_pairs() -> Vec<(PathBuf, PathBuf)> {
    let fx = common::fixtures();
    let mut pairs = Vec::new();
    // variant of the case file name -> folder of its generator output
    let variants = [
        ("short", ""),
        ("early", "early"),
        ("mid", "mid"),
        ("early35", "early35"),
    ];
    let mut add = |dir: &Path, name: &str| {
        for (suffix, sub) in variants {
            let case = dir.join("case").join(format!("{name}_{suffix}.txt"));
            let out = dir.join(sub).join("gen").join(format!("{name}.out"));
            if case.is_file() && out.is_file() {
                pairs.push((case, out));
            }
        }
    };
    for n in [1, 2, 3, 6, 7] {
        let name = format!("Case{n}");
        add(&fx.join("sphysics2d").join(&name), &name);
    }
    let options = fx.join("sphysics2d_options");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&options)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    for d in dirs {
        let name = d.file_name().unwrap().to_string_lossy().into_owned();
        add(&d, &name);
    }
    pairs
}

/// A token of an answer line.
#[derive(Debug, Clone, PartialEq)]
enum Token {
    Int(i64),
    Real(f64),
    Word(String),
}

fn tokens(line: &str) -> Vec<Token> {
    line.split_whitespace()
        .map(|t| {
            if let Ok(i) = t.parse::<i64>() {
                Token::Int(i)
            } else if let Ok(x) = t.parse::<f64>() {
                Token::Real(x)
            } else {
                Token::Word(t.to_string())
            }
        })
        .collect()
}

fn same(a: &Token, b: &Token) -> bool {
    match (a, b) {
        (Token::Real(x), Token::Real(y)) => (x - y).abs() <= 1e-6 * x.abs().max(y.abs()),
        _ => a == b,
    }
}

/// First index `>= from` where `block` occurs as consecutive lines of `text`.
fn find_block(text: &[&str], from: usize, block: &[String]) -> Option<usize> {
    (from..=text.len().checked_sub(block.len())?)
        .find(|&i| block.iter().zip(&text[i..]).all(|(b, t)| b == t))
}

/// What one fixture comparison found.
struct Report {
    /// Questions whose prompt and answer match.
    matched: usize,
    /// Question/answer mismatches.
    bad: Vec<String>,
    /// Our diagnostics that the `.out` prints between other questions.
    misplaced: Vec<String>,
}

/// Runs the binary on `case_file` and compares its stdout with `out_file`.
fn compare(case_file: &Path, out_file: &Path) -> Report {
    static RUN: AtomicUsize = AtomicUsize::new(0);
    let opts = ParseOptions {
        dim: Dim::Two,
        ..Default::default()
    };
    let case = Case::read(case_file, &opts).unwrap_or_else(|e| panic!("{e}"));
    let tmp = std::env::temp_dir().join(format!(
        "sphysics_transcript_{}_{}_{}",
        std::process::id(),
        RUN.fetch_add(1, Ordering::Relaxed),
        case_file.file_stem().unwrap().to_string_lossy()
    ));
    let run = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("gen")
        .arg(case_file)
        .arg("-o")
        .arg(&tmp)
        .output()
        .expect("run sphysics gen");
    let _ = std::fs::remove_dir_all(&tmp);
    let name = format!("{} vs {}", case_file.display(), out_file.display());
    let mut report = Report {
        matched: 0,
        bad: Vec::new(),
        misplaced: Vec::new(),
    };
    if !run.status.success() {
        let err = String::from_utf8_lossy(&run.stderr);
        report
            .bad
            .push(format!("{name}: sphysics gen failed: {err}"));
        return report;
    }
    let ours_text = String::from_utf8(run.stdout).expect("UTF-8 stdout");
    let want_text = std::fs::read_to_string(out_file).unwrap();
    let ours: Vec<&str> = ours_text.lines().collect();
    let want: Vec<&str> = want_text.lines().collect();

    let bad = &mut report.bad;
    // Line ranges [start, end) of each matched question in ours and in the .out.
    let mut spans: Vec<(usize, usize, usize, usize)> = Vec::new();
    let (mut po, mut pw) = (0, 0);
    for e in transcript::entries(&case) {
        let q = e.question;
        let Some(io) = find_block(&ours, po, &e.prompt) else {
            bad.push(format!(
                "{name}: {q}: prompt {:?} not in our stdout after line {po}",
                e.prompt
            ));
            continue;
        };
        let Some(iw) = find_block(&want, pw, &e.prompt) else {
            bad.push(format!(
                "{name}: {q}: our prompt (stdout line {}) {:?} not in the .out after line {pw}",
                io + 1,
                e.prompt
            ));
            po = io + e.prompt.len();
            continue;
        };
        let (ao, aw) = (io + e.prompt.len(), iw + e.prompt.len());
        let n = e.answer.len();
        let our_ans = ours.get(ao..ao + n).unwrap_or_default();
        let want_ans = want.get(aw..aw + n).unwrap_or_default();
        po = ao + n;
        pw = aw + n;
        if our_ans.len() != n || want_ans.len() != n {
            bad.push(format!(
                "{name}: {q}: {n} answer line(s) expected after our line {ao} / .out line {aw}"
            ));
            continue;
        }
        if our_ans.iter().zip(&e.answer).any(|(a, b)| a != b) {
            bad.push(format!(
                "{name}: {q}: stdout line {} {our_ans:?} is not the rendered answer {:?}",
                ao + 1,
                e.answer
            ));
        }
        let (to, tw) = (tokens(&our_ans.join(" ")), tokens(&want_ans.join(" ")));
        if to.len() != tw.len() || to.iter().zip(&tw).any(|(a, b)| !same(a, b)) {
            bad.push(format!(
                "{name}: {q}: values differ: ours (line {}) {our_ans:?}, .out (line {}) {want_ans:?}",
                ao + 1,
                aw + 1
            ));
            continue;
        }
        if our_ans != want_ans {
            bad.push(format!(
                "{name}: {q}: same values, different text: ours (line {}) {our_ans:?}, .out (line {}) {want_ans:?}",
                ao + 1,
                aw + 1
            ));
            continue;
        }
        let k = e.notes.len();
        let our_notes = ours.get(po..po + k).unwrap_or_default();
        let want_notes = want.get(pw..pw + k).unwrap_or_default();
        if our_notes != e.notes.as_slice() || want_notes != e.notes.as_slice() {
            bad.push(format!(
                "{name}: {q}: notes {:?} after the answer: ours (line {}) {our_notes:?}, .out (line {}) {want_notes:?}",
                e.notes,
                po + 1,
                pw + 1
            ));
            continue;
        }
        po += k;
        pw += k;
        report.matched += 1;
        spans.push((io, po, iw, pw));
    }
    if report.matched != case.transcript.len() {
        bad.push(format!(
            "{name}: matched {} of {} answered questions",
            report.matched,
            case.transcript.len()
        ));
        return report;
    }
    // Each of our other lines (diagnostics) that the .out prints must sit between the same two
    // questions there.
    let mut covered = vec![false; ours.len()];
    for &(a, b, _, _) in &spans {
        covered[a..b].iter_mut().for_each(|c| *c = true);
    }
    for (i, line) in ours.iter().enumerate() {
        if covered[i] || !want.contains(line) {
            continue;
        }
        let g = spans.iter().take_while(|s| s.0 < i).count();
        let lo = if g == 0 { 0 } else { spans[g - 1].3 };
        let hi = spans.get(g).map_or(want.len(), |s| s.2);
        if !want[lo..hi].contains(line) {
            report.misplaced.push(format!(
                "{name}: our line {} {line:?} is not between .out lines {} and {}",
                i + 1,
                lo + 1,
                hi
            ));
        }
    }
    report
}

#[test]
fn gen_stdout_lists_the_questions_and_answers_of_sphysicsgen_2d() {
    let pairs = fixture_pairs();
    let shorts = pairs
        .iter()
        .filter(|(c, _)| c.to_string_lossy().ends_with("_short.txt"))
        .count();
    // Case1, 2, 3, 6, 7 and the 13 option folders with a gen/ output.
    assert!(shorts >= 18, "only {shorts} _short fixtures found");
    let mut all_bad = Vec::new();
    let mut ok = 0;
    let mut questions = 0;
    for (case, out) in &pairs {
        let r = compare(case, out);
        questions += r.matched;
        if r.bad.is_empty() {
            ok += 1;
        }
        all_bad.extend(r.bad);
    }
    eprintln!(
        "{ok} of {} fixtures match ({questions} questions matched)",
        pairs.len()
    );
    assert!(
        all_bad.is_empty(),
        "{} mismatch(es) ({ok} of {} fixtures match):\n{}",
        all_bad.len(),
        pairs.len(),
        all_bad.join("\n")
    );
}

/// The generator's diagnostics that SPHysicsgen_2D also prints come between the same two
/// questions as in the `.out`.
#[test]
fn gen_diagnostics_sit_between_the_same_questions() {
    let pairs = fixture_pairs();
    assert!(!pairs.is_empty());
    let misplaced: Vec<String> = pairs
        .iter()
        .flat_map(|(case, out)| compare(case, out).misplaced)
        .collect();
    assert!(
        misplaced.is_empty(),
        "{} misplaced diagnostic(s):\n{}",
        misplaced.len(),
        misplaced.join("\n")
    );
}

/// The 3D flow renders every answered question too (no 3D stdout fixture exists, so only
/// completeness is checked).
#[test]
fn every_3d_answer_is_rendered() {
    let fx = common::fixtures();
    let mut files = vec![fx.join("sphysics3d_case5/Case5.txt")];
    files.extend(
        common::walk(&fx.join("sphysics3d_guide_cases"))
            .into_iter()
            .filter(|p| p.extension().is_some_and(|e| e == "txt")),
    );
    let opts = ParseOptions {
        dim: Dim::Three,
        ..Default::default()
    };
    let mut n = 0;
    for f in files {
        let Ok(case) = Case::read(&f, &opts) else {
            continue;
        };
        let entries = transcript::entries(&case);
        assert_eq!(entries.len(), case.transcript.len(), "{}", f.display());
        for e in &entries {
            assert!(
                e.prompt.iter().any(|l| !l.trim().is_empty()) && !e.answer.is_empty(),
                "{}: {} has an empty prompt or answer",
                f.display(),
                e.question
            );
        }
        let lines = transcript::render(&case, &[]);
        let expected: usize = entries
            .iter()
            .map(|e| e.prompt.len() + e.answer.len() + e.notes.len())
            .sum();
        assert_eq!(lines.len(), expected);
        n += 1;
    }
    assert!(n > 0, "no 3D case file parsed");
}
