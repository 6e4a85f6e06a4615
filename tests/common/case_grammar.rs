//! Helpers shared by the Case-grammar tests (`tests/case_grammar_*.rs`): the parse options,
//! the shipped case files, and parsing one of them (with its paddle file beside it).
#![allow(dead_code)]

use sphysics::case::parse::{FbType, ParseOptions};
use sphysics::case::Case;
use sphysics::io::Dim;
use std::path::{Path, PathBuf};

/// The `dim` question flow with the automatic 3D body-type rule.
pub fn opts(dim: Dim) -> ParseOptions {
    ParseOptions {
        dim,
        fbtype: FbType::Auto,
    }
}

/// Data files that sit beside the case files but are not case files.
pub const DATA_FILES: &[&str] = &["Benchmark_4_run30.txt"];

/// The case files (`*.txt` but the data files) in `dir`, sorted.
pub fn txt_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "txt"))
        .filter(|p| !DATA_FILES.contains(&p.file_name().unwrap().to_str().unwrap()))
        .collect();
    v.sort();
    v
}

/// Every case file under the fixtures, with the generator it is meant for.
pub fn fixture_cases() -> Vec<(PathBuf, Dim)> {
    let fx = crate::common::fixtures();
    let mut out = Vec::new();
    for group in ["sphysics2d", "sphysics2d_options"] {
        let mut dirs: Vec<PathBuf> = std::fs::read_dir(fx.join(group))
            .unwrap()
            .map(|e| e.unwrap().path().join("case"))
            .filter(|p| p.is_dir())
            .collect();
        dirs.sort();
        for d in dirs {
            out.extend(txt_files(&d).into_iter().map(|p| (p, Dim::Two)));
        }
    }
    out.push((fx.join("sphysics3d_case5/Case5.txt"), Dim::Three));
    for d in ["sphysics3d_guide_cases", "sphysics3d_guide_cases/variants"] {
        out.extend(txt_files(&fx.join(d)).into_iter().map(|p| (p, Dim::Three)));
    }
    out
}

/// The 2D Case7 motion file, which the 3D guide case 7 also needs (`docs/case-files.md §3`).
pub fn paddle_2d() -> PathBuf {
    crate::common::fixtures().join("sphysics2d/Case7/case/FocusWavePaddle.dat")
}

/// Parses a fixture case. A case whose paddle file is not beside it (the transcribed 3D guide
/// case 7) is copied, with the 2D motion file, into a scratch folder first.
pub fn parse_fixture(path: &Path, dim: Dim) -> Case {
    let text = std::fs::read_to_string(path).unwrap();
    let dir = path.parent().unwrap();
    let path = if text.contains("FocusWavePaddle.dat") && !dir.join("FocusWavePaddle.dat").exists()
    {
        let name = path.file_name().unwrap();
        // A folder per call: tests run in parallel and must not rewrite each other's copy.
        static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let k = CALLS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        let scratch = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("case_grammar")
            .join(format!(
                "{}_{}_{k}",
                name.to_string_lossy(),
                std::process::id()
            ));
        std::fs::create_dir_all(&scratch).unwrap();
        std::fs::copy(paddle_2d(), scratch.join("FocusWavePaddle.dat")).unwrap();
        std::fs::copy(path, scratch.join(name)).unwrap();
        scratch.join(name)
    } else {
        path.to_path_buf()
    };
    Case::read(&path, &opts(dim)).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Parses the fixture case `rel` (relative to the fixtures folder).
pub fn fixture(rel: &str, dim: Dim) -> Case {
    parse_fixture(&crate::common::fixtures().join(rel), dim)
}
