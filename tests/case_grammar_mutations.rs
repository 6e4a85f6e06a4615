//! The Case-file question flow on damaged copies of shipped case files: a case loses or shifts
//! something detectable when any single line is deleted (or, mostly, doubled); and the case
//! files shipped in `legacy_inputs/` all parse.

mod common;
#[path = "common/case_grammar.rs"]
mod grammar;

use grammar::{opts, txt_files};
use sphysics::case::parse::parse_case;
use sphysics::case::{Case, Geometry};
use sphysics::io::Dim;
use std::path::Path;

/// The Case with what always changes when a line is deleted (line numbers) removed.
fn decoded(c: &Case) -> Case {
    let mut c = c.clone();
    c.transcript.clear();
    c.warnings.clear();
    c
}

/// Deletes (or, with `duplicate`, doubles) each non-blank line in turn; returns (caught,
/// trials).
fn mutations(rel: &str, dim: Dim, duplicate: bool) -> (usize, usize) {
    let path = common::fixtures().join(rel);
    let text = std::fs::read_to_string(&path).unwrap();
    let original = decoded(&Case::read(&path, &opts(dim)).unwrap());
    let lines: Vec<&str> = text.lines().collect();
    let mut caught = 0;
    let mut trials = 0;
    for k in 0..lines.len() {
        if lines[k].trim().is_empty() {
            continue;
        }
        trials += 1;
        let mutated: String = lines
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != k || duplicate)
            .map(|(j, l)| {
                if j == k {
                    format!("{l}\n{l}\n")
                } else {
                    format!("{l}\n")
                }
            })
            .collect();
        match parse_case(&path, &mutated, &opts(dim)) {
            Err(_) => caught += 1,
            Ok(c) if decoded(&c) != original || !c.warnings.is_empty() => caught += 1,
            Ok(_) => {}
        }
    }
    (caught, trials)
}

#[test]
fn deleting_any_line_is_caught() {
    let (c1, n1) = mutations("sphysics2d/Case1/case/Case1.txt", Dim::Two, false);
    let (c5, n5) = mutations("sphysics3d_case5/Case5.txt", Dim::Three, false);
    assert_eq!((n1, n5), (39, 68));
    eprintln!("deletions caught: Case1 {c1}/{n1}, Case5 3D {c5}/{n5}");
    // A deletion shifts every later answer, so it changes the flow or a value: all are caught.
    assert_eq!(c1, n1, "Case1");
    assert_eq!(c5, n5, "Case5");
}

#[test]
fn duplicating_any_line_is_caught_or_an_unread_line() {
    let (c1, n1) = mutations("sphysics2d/Case1/case/Case1.txt", Dim::Two, true);
    let (c5, n5) = mutations("sphysics3d_case5/Case5.txt", Dim::Three, true);
    eprintln!("duplications caught: Case1 {c1}/{n1}, Case5 3D {c5}/{n5}");
    // A duplicated last line is an unread line (a warning, as gfortran ignores it); a duplicated
    // "another? 0" answer can be a legitimate other reading. Most must be caught.
    assert!(c1 * 10 >= n1 * 9, "Case1: {c1}/{n1}");
    assert!(c5 * 10 >= n5 * 9, "Case5: {c5}/{n5}");
}

/// `legacy_inputs/`: the case files shipped with this crate.
#[test]
fn every_legacy_input_parses() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs");
    let files = txt_files(&dir);
    let names: Vec<&str> = files
        .iter()
        .map(|p| p.file_name().unwrap().to_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "Case1.txt",
            "Case2.txt",
            "Case3.txt",
            "Case3_3D.txt",
            "Case4.txt",
            "Case4_3D.txt",
            "Case5_3D.txt",
            "Case6.txt",
            "Case6_3D.txt",
            "Case7.txt",
            "Case7_3D.txt",
            "Case8.txt",
        ]
    );
    // Unmodified copies of the fixtures.
    let fx = common::fixtures();
    for (ours, theirs) in [
        ("Case1.txt", "sphysics2d/Case1/case/Case1.txt"),
        ("Case5_3D.txt", "sphysics3d_case5/Case5.txt"),
        ("Case7_3D.txt", "sphysics3d_guide_cases/Case7_3D.txt"),
        (
            "FocusWavePaddle.dat",
            "sphysics2d/Case7/case/FocusWavePaddle.dat",
        ),
        (
            "Benchmark_4_run30.txt",
            "sphysics2d/Case4/case/Benchmark_4_run30.txt",
        ),
    ] {
        assert_eq!(
            std::fs::read(dir.join(ours)).unwrap(),
            std::fs::read(fx.join(theirs)).unwrap(),
            "{ours}"
        );
    }
    for p in files {
        let stem = p.file_stem().unwrap().to_str().unwrap();
        let dim = if stem.ends_with("_3D") {
            Dim::Three
        } else {
            Dim::Two
        };
        let c = Case::read(&p, &opts(dim)).unwrap_or_else(|e| panic!("{e}"));
        assert!(c.warnings.is_empty(), "{}: {:?}", p.display(), c.warnings);
        // Case7 and Case7_3D find their motion file beside them.
        if let Geometry::Beach(b) = &c.geometry {
            for w in b.wavemakers.iter().filter(|w| w.paddle_type == 3) {
                assert_eq!(
                    w.file_path.as_deref(),
                    Some(dir.join("FocusWavePaddle.dat").as_path())
                );
            }
        }
    }
}
