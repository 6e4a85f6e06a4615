//! Acceptance (issue 3): the generator reproduces what SPHysicsgen wrote, byte for byte.

mod common;

use sphysics::case::parse::ParseOptions;
use sphysics::case::Case;
use sphysics::io::Dim;
use std::path::Path;

/// Generates `case_file` into a temp folder and compares every file of `gen_dir` that we
/// write; returns the list of differences.
fn compare(
    case_file: &Path,
    gen_dir: &Path,
    dim: Dim,
    skip_indat_records: &[usize],
) -> Vec<String> {
    let opts = ParseOptions {
        dim,
        ..Default::default()
    };
    let case = Case::read(case_file, &opts).unwrap_or_else(|e| panic!("{e}"));
    let g = match sphysics::gen::generate(&case) {
        Ok(g) => g,
        Err(e) => return vec![format!("{}: {e}", case_file.display())],
    };
    let out = std::env::temp_dir().join(format!(
        "sphysics_gen_{}_{}",
        std::process::id(),
        case_file.file_stem().unwrap().to_string_lossy()
    ));
    g.write(&out).unwrap();
    let mut diffs = Vec::new();
    for d in sphysics::app::compat::gen_file_diffs(&out, gen_dir, skip_indat_records) {
        let Some(&k) = d.lines.first() else {
            continue;
        };
        diffs.push(format!(
            "{}: {}: {} of {} lines differ (ours {} lines); first at line {k}:\n  fortran: {:?}\n  ours:    {:?}",
            gen_dir.display(),
            d.file,
            d.lines.len(),
            d.fortran.len(),
            d.ours.len(),
            d.fortran.get(k - 1),
            d.ours.get(k - 1)
        ));
    }
    let _ = std::fs::remove_dir_all(&out);
    diffs
}

#[test]
fn gen_2d_cases_are_byte_identical() {
    let root = common::fixtures().join("sphysics2d");
    let mut diffs = Vec::new();
    for n in [1, 2, 3, 6, 7] {
        let dir = root.join(format!("Case{n}"));
        let case = dir.join(format!("case/Case{n}_short.txt"));
        diffs.extend(compare(&case, &dir.join("gen"), Dim::Two, &[]));
    }
    assert!(diffs.is_empty(), "{}", diffs.join("\n"));
}

#[test]
fn gen_2d_option_variants_are_byte_identical() {
    let root = common::fixtures().join("sphysics2d_options");
    let mut diffs = Vec::new();
    let mut n = 0;
    for v in std::fs::read_dir(&root).unwrap() {
        let v = v.unwrap().path();
        let id = v.file_name().unwrap().to_string_lossy().into_owned();
        let case = v.join(format!("case/{id}_short.txt"));
        if !case.exists() || !v.join("gen").is_dir() {
            continue;
        }
        n += 1;
        diffs.extend(compare(&case, &v.join("gen"), Dim::Two, &[]));
    }
    assert!(n >= 10, "only {n} variants");
    assert!(diffs.is_empty(), "{}", diffs.join("\n"));
}

#[test]
fn gen_3d_case5_is_byte_identical() {
    // Records 30, 38 and 46 come from other run-control answers than Case5.txt's (see the
    // fixture README); everything else must match.
    let dir = common::fixtures().join("sphysics3d_case5");
    let diffs = compare(&dir.join("Case5.txt"), &dir, Dim::Three, &[30, 38, 46]);
    assert!(diffs.is_empty(), "{}", diffs.join("\n"));
}

#[test]
fn degenerate_spacings_are_refused_with_a_located_error() {
    let base = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case1.txt"),
    )
    .unwrap();
    for (spacing, want) in [
        (
            "0.0,0.03",
            "Spacing dx: expected a positive spacing, found 0",
        ),
        (
            "0.03,-0.03",
            "Spacing dz: expected a positive spacing, found -0.03",
        ),
        (
            "1e-6,0.03",
            "Spacing dx, dz: expected a spacing giving fewer than 2e8 particles",
        ),
    ] {
        let text = base.replacen("0.03,0.03", spacing, 1);
        let case = sphysics::case::parse::parse_case(
            Path::new("Case1.txt"),
            &text,
            &ParseOptions::default(),
        )
        .unwrap();
        let e = sphysics::gen::generate(&case).unwrap_err().to_string();
        assert!(e.starts_with("Case1.txt:18: "), "{e}");
        assert!(e.contains(want), "{e}");
    }
}
