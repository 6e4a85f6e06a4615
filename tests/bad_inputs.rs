//! Corpus of deliberately broken legacy SPHysics files (`tests/bad_inputs/<case>/`): for each
//! case folder, `sphysics info .` run inside it must exit with code 1 and print exactly
//! `error: ` + the folder's `expected.txt` on stderr, without panicking.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The case folders, sorted by name.
fn case_dirs() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_inputs");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", root.display()))
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    dirs
}

/// Runs one case; returns a description of what went wrong, if anything.
fn check(dir: &Path) -> Option<String> {
    let name = dir.file_name().unwrap_or_default().to_string_lossy();
    let expected = match std::fs::read_to_string(dir.join("expected.txt")) {
        Ok(s) => format!("error: {s}"),
        Err(e) => return Some(format!("{name}: cannot read expected.txt: {e}")),
    };
    let out = match Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["info", "."])
        .current_dir(dir)
        .output()
    {
        Ok(o) => o,
        Err(e) => return Some(format!("{name}: cannot run sphysics: {e}")),
    };
    let stderr = String::from_utf8_lossy(&out.stderr);
    let mut problems = Vec::new();
    if out.status.code() != Some(1) {
        problems.push(format!("exit status {:?}, expected 1", out.status.code()));
    }
    if stderr.contains("panicked") {
        problems.push("stderr contains 'panicked'".to_string());
    }
    if stderr != expected {
        problems.push(format!(
            "stderr differs\n    expected: {expected:?}\n    found:    {stderr:?}"
        ));
    }
    if problems.is_empty() {
        None
    } else {
        Some(format!("{name}: {}", problems.join("; ")))
    }
}

#[test]
fn every_bad_input_gives_its_located_error() {
    let dirs = case_dirs();
    assert!(
        dirs.len() >= 24,
        "expected at least 24 cases under tests/bad_inputs, found {}",
        dirs.len()
    );
    let failures: Vec<String> = dirs.iter().filter_map(|d| check(d)).collect();
    assert!(
        failures.is_empty(),
        "{} of {} bad-input cases failed:\n  {}",
        failures.len(),
        dirs.len(),
        failures.join("\n  ")
    );
}
