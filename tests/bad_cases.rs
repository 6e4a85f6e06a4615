//! Corpus of broken case files (`tests/bad_cases/NAME.txt`, see its README.md): each must fail
//! with exactly the error in `NAME.expected`, without panicking. Plus the gfortran continuation
//! rule: a line with too few values is completed from the next line, with a warning.

mod common;

use sphysics::case::parse::{parse_case, FbType, ParseOptions};
use sphysics::case::{Case, Geometry};
use sphysics::io::Dim;
use std::path::{Path, PathBuf};

/// The folder, as the relative path the errors name (integration tests run in the crate root).
const DIR: &str = "tests/bad_cases";

fn opts_for(name: &str) -> ParseOptions {
    ParseOptions {
        dim: if name.ends_with("_3D") {
            Dim::Three
        } else {
            Dim::Two
        },
        fbtype: FbType::Auto,
    }
}

fn cases() -> Vec<PathBuf> {
    assert_eq!(
        std::env::current_dir().unwrap().canonicalize().unwrap(),
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .canonicalize()
            .unwrap(),
        "integration tests must run in the crate root"
    );
    let mut v: Vec<PathBuf> = std::fs::read_dir(DIR)
        .unwrap()
        .map(|e| Path::new(DIR).join(e.unwrap().file_name()))
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_bad_case_gives_its_exact_error() {
    let cases = cases();
    assert!(cases.len() >= 32, "only {} bad cases", cases.len());
    let mut problems = Vec::new();
    for path in &cases {
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        let expected = match std::fs::read_to_string(path.with_extension("expected")) {
            Ok(s) => s.strip_suffix('\n').unwrap_or(&s).to_string(),
            Err(e) => {
                problems.push(format!("{name}: no .expected file: {e}"));
                continue;
            }
        };
        let opts = opts_for(&name);
        let p = path.clone();
        match std::panic::catch_unwind(move || Case::read(&p, &opts)) {
            Err(_) => problems.push(format!("{name}: panicked")),
            Ok(Ok(_)) => problems.push(format!("{name}: parsed without error")),
            Ok(Err(e)) if e.to_string() != expected => problems.push(format!(
                "{name}:\n    expected: {expected}\n    found:    {e}"
            )),
            Ok(Err(_)) => {}
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn every_expected_file_has_its_case() {
    for e in std::fs::read_dir(DIR).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "expected") {
            assert!(
                p.with_extension("txt").is_file(),
                "{} has no .txt",
                p.display()
            );
        }
    }
}

fn case1() -> (PathBuf, String) {
    let p = common::fixtures().join("sphysics2d/Case1/case/Case1.txt");
    let t = std::fs::read_to_string(&p).unwrap();
    (p, t)
}

fn two() -> ParseOptions {
    ParseOptions::default()
}

/// The Case without what a layout change alters (transcript lines, warnings).
fn decoded(mut c: Case) -> Case {
    c.transcript.clear();
    c.warnings.clear();
    c
}

#[test]
fn a_short_line_continues_onto_the_next_with_a_warning_naming_both_lines() {
    let (p, text) = case1();
    // Line 17 "4.0,4.0  Box dimension LX,LZ?" split over two lines: "4.0" then "4.0  ...".
    let mut lines: Vec<String> = text.split_inclusive('\n').map(str::to_string).collect();
    assert!(lines[16].starts_with("4.0,4.0"));
    lines[16] = lines[16].replacen("4.0,4.0", "4.0\r\n4.0", 1);
    let split: String = lines.concat();
    let c = parse_case(Path::new("split.txt"), &split, &two()).unwrap();
    assert_eq!(c.warnings.len(), 1, "{:?}", c.warnings);
    assert_eq!(
        c.warnings[0].to_string(),
        "warning: split.txt:17: line 17 has too few values for the read of Box dimension \
         LX,LZ (LX, LZ); the read continued onto line 18, as gfortran does silently"
    );
    let box_dims = c
        .transcript
        .iter()
        .find(|a| a.question == "box.dims")
        .unwrap();
    assert_eq!(box_dims.line, 17);
    // Every later answer is one line further down, and the decoded case is unchanged.
    let spacing = c
        .transcript
        .iter()
        .find(|a| a.question == "box.spacing")
        .unwrap();
    assert_eq!(spacing.line, 19);
    let original = Case::read(&p, &two()).unwrap();
    let mut again = decoded(c);
    again.source = original.source.clone();
    assert_eq!(again, decoded(original));
}

#[test]
fn a_short_line_can_silently_eat_the_next_answer() {
    // gfortran semantics: "0.03" alone on the spacing line takes dz from the next line (the
    // floor inclination "0"); the inclination then reads the periodicity line, and the
    // periodicity read meets the comment of "0  Add wall".
    let (_, text) = case1();
    let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
    assert!(lines[17].starts_with("0.03,0.03"));
    lines[17] = "0.03\r\n";
    let e = parse_case(Path::new("eat.txt"), &lines.concat(), &two()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "eat.txt:21:9: Periodic lateral boundaries in X, Y and Z directions (1 yes) [Y]: \
         expected an integer, found 'Add'"
    );
}

#[test]
fn verlet_with_dbc_cadence_0_means_1() {
    let (_, text) = case1();
    let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
    lines[2] = "2   Verlet\r\n";
    lines.insert(3, "40  ndt_VerletPerform\r\n");
    let dbc = lines.iter().position(|l| l.starts_with("15 ")).unwrap();
    lines[dbc] = "0   ndt_DBCPerform\r\n";
    let c = parse_case(Path::new("v.txt"), &lines.concat(), &two()).unwrap();
    assert_eq!(
        (c.algorithm, c.ndt_verlet_perform, c.ndt_dbc_perform),
        (2, 40, 1)
    );
}

#[test]
fn riemann_forces_the_density_filter_off() {
    // Case1 with laminar viscosity and a Riemann solver: its MLS filter is switched off.
    let (_, text) = case1();
    let mut lines: Vec<String> = text.split_inclusive('\n').map(str::to_string).collect();
    lines[6] = "2   viscosity\r\n".into();
    lines[36] = "1   Riemann\r\n".into();
    lines.insert(37, "1, 1.3   TVD\r\n".into());
    let c = parse_case(Path::new("r.txt"), &lines.concat(), &two()).unwrap();
    assert_eq!((c.riemann, c.itvd, c.beta_lim), (1, 1, 1.3));
    assert_eq!((c.density_filter, c.ndt_filter_perform), (0, 30));
    assert_eq!(c.warnings.len(), 1);
    assert_eq!(
        c.warnings[0].to_string(),
        "warning: r.txt:37:1: the density filter (2) is switched off because a Riemann solver \
         is used, as SPHysicsgen does"
    );
}

#[test]
fn comments_may_hold_utf8_and_values_may_use_ld_forms() {
    let (_, text) = case1();
    let text = text
        .replacen("Kernel correction", "Kernel correction — réglage °", 1)
        .replacen("4.0,4.0", "2*4.0", 1)
        .replacen("0,0,0 ", "0 0,, ", 1);
    let c = parse_case(Path::new("u.txt"), &text, &two()).unwrap();
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let Geometry::Box(b) = &c.geometry else {
        panic!("box")
    };
    assert_eq!((b.l, b.periodic), ([4.0, 0.0, 4.0], [0, 0, 0]));
    // Through Case::read as well (UTF-8 is accepted, only binary bytes are refused).
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bad_cases");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("u.txt"), &text).unwrap();
    assert!(Case::read(&dir.join("u.txt"), &two()).is_ok());
}

#[test]
fn a_missing_case_file_is_an_io_error() {
    let e = Case::read(Path::new("tests/bad_cases/no_such_case.txt"), &two()).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("tests/bad_cases/no_such_case.txt: "),
        "{e}"
    );
}

#[test]
fn unchecked_answers_only_warn() {
    // SPHysicsgen takes any yes/no answer other than 1 as no, and does not check the restart
    // or Riemann codes: accepted, with warnings.
    let (_, text) = case1();
    let mut lines: Vec<String> = text.split_inclusive('\n').map(str::to_string).collect();
    lines[0] = "7   restart\r\n".into();
    lines[20] = "2   Add wall\r\n".into();
    lines[36] = "-1   Riemann\r\n".into();
    let c = parse_case(Path::new("w.txt"), &lines.concat(), &two()).unwrap();
    let w: Vec<String> = c.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(
        w,
        [
            "warning: w.txt:1:1: Choose starting options (0 new, 1 restart, 2 new with \
             checkpointing, 3 restart with checkpointing): answer 7 is not one of 0, 1, 2, 3 \
             (SPHysicsgen does not check it)",
            "warning: w.txt:21:1: Add wall (1 yes): answer 2 is taken as no (only 1 means yes)",
            "warning: w.txt:37:1: Use of Riemann solver (0 None, 1 Conservative (Vila), 2 \
             Non-conservative (Parshikov)): answer -1 is not one of 0, 1, 2 (SPHysicsgen does \
             not check it)",
        ]
    );
    assert_eq!((c.restart, c.riemann, c.itvd), (7, -1, 0));
}
