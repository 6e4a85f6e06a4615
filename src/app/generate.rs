//! Generating a case like SPHysicsgen_2D/3D (`sphysics gen`, the legacy `SPHysicsgen_2D` and
//! `SPHysicsgen_3D`): the Case file (or standard input) to the generator's files, with the
//! prompt/answer transcript on stdout.

use crate::case::parse::{parse_case, FbType, ParseOptions};
use crate::case::Case;
use crate::error::{Error, Result};
use crate::gen::Generated;
use crate::io::Dim;
use std::io::Write as _;
use std::path::Path;

/// Reads the Case file `case_file` (standard input for `None` or `-`) with the question flow
/// of `dim`, generates it into `output` and prints the transcript; returns what was written.
pub fn generate(
    dim: Dim,
    case_file: Option<&Path>,
    output: &Path,
    fbtype: FbType,
) -> Result<Generated> {
    let opts = ParseOptions { dim, fbtype };
    let case = match case_file {
        Some(p) if p != Path::new("-") => Case::read(p, &opts)?,
        _ => {
            let mut bytes = Vec::new();
            std::io::Read::read_to_end(&mut std::io::stdin(), &mut bytes)
                .map_err(|e| Error::io("<stdin>", e))?;
            let stdin = Path::new("<stdin>");
            let text = crate::error::text_from_bytes(stdin, bytes)?;
            parse_case(stdin, &text, &opts)?
        }
    };
    for w in &case.warnings {
        eprintln!("{w}");
    }
    let g = crate::gen::generate(&case)?;
    g.write(output)?;
    motion_files(&case, output)?;
    // The transcript goes to stdout; a closed pipe (`| head`) is not an error.
    let mut out = std::io::stdout().lock();
    for line in crate::case::transcript::render(&case, &g.log) {
        if writeln!(out, "{line}").is_err() {
            return Ok(g);
        }
    }
    let _ = writeln!(out, " Generated np = {} particles", g.particles.len());
    Ok(g)
}

/// Reads and generates the Case file `case_file` (3D question flow when `dim` is 3D) into the
/// folder `dir`, without a transcript (benchmarks, studies).
pub fn generate_quietly(case_file: &Path, dim: Dim, dir: &Path) -> Result<Generated> {
    let opts = ParseOptions {
        dim,
        ..Default::default()
    };
    let case = Case::read(case_file, &opts)?;
    let g = crate::gen::generate(&case)?;
    g.write(dir)?;
    motion_files(&case, dir)?;
    Ok(g)
}

/// Copies into the run folder `dir` the motion files the solver reads there and SPHysicsgen
/// does not write: a type-3 paddle's prescribed motion (`paddle_fileName`, found beside the
/// case file, then in the current folder, as the generator read it) and the sliding wedge's
/// measured trajectory (`Benchmark_4_run30.txt`, beside the case file, then in the current
/// folder). A file already in `dir` is left as it is.
pub fn motion_files(case: &Case, dir: &Path) -> Result<()> {
    use crate::case::Geometry;
    let (paddles, wedge) = match &case.geometry {
        Geometry::Box(b) => (&b.wavemakers[..], false),
        Geometry::Beach(b) => (&b.wavemakers[..], b.wedge.is_some()),
        _ => (&[][..], false),
    };
    let mut wanted: Vec<(String, Option<std::path::PathBuf>, bool)> = paddles
        .iter()
        .filter_map(|p| p.file_path.clone())
        .filter_map(|p| {
            let name = p.file_name()?.to_string_lossy().into_owned();
            Some((name, Some(p), true))
        })
        .collect();
    if wedge {
        // The generator does not need the trajectory: without it the solver says so.
        let name = crate::solver::objects::spec::TRAJECTORY.to_string();
        wanted.push((name, None, false));
    }
    let beside = case.source.parent().unwrap_or(Path::new("."));
    for (name, known, needed) in wanted {
        let target = dir.join(&name);
        if target.exists() {
            continue;
        }
        let from = known
            .into_iter()
            .chain([beside.join(&name), Path::new(".").join(&name)])
            .find(|p| p.exists());
        match from {
            Some(f) => {
                std::fs::copy(&f, &target).map_err(|e| Error::io(&target, e))?;
            }
            None if !needed => {}
            None => {
                return Err(Error::parse(
                    crate::error::Location::new(&case.source, 0),
                    "motion file",
                    format!("{name} beside the case file or in the current folder"),
                    "no such file".to_string(),
                ))
            }
        }
    }
    Ok(())
}

/// The legacy `SPHysicsgen_2D` / `SPHysicsgen_3D`: the answers from standard input, the files
/// into the current folder; returns the process exit code.
pub fn legacy(dim: Dim) -> i32 {
    match generate(dim, None, Path::new("."), FbType::Auto) {
        Ok(_) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}
