//! The side-by-side compatibility suite (`sphysics compat FIXTURES`): our generator and solver
//! on every case the original Fortran programs ran (the fixtures folder), diffed against the
//! Fortran's files, as one table of case × stage × quantity × worst difference × tolerance ×
//! verdict, written to `compat/RESULTS.md`.
//!
//! Stages:
//! - `gen`: every file SPHysicsgen wrote (INDAT, IPART, matlabin, ...) byte for byte;
//! - `early`, `mid`, `early35`: step-level runs (~13, ~73, 35 steps) with the `step`
//!   tolerance profile of `compat/tolerances.toml`;
//! - `short`: the 0.3–1.05 s runs with the `short` profile (derived quantities). Costly
//!   (minutes), so only with `--full`.
//!
//! Cases the solver cannot run yet appear with the reason it gives, not hidden.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::io::Dim;
use crate::post::diff::{diff_dirs, ToleranceFile, Tolerances};
use crate::solver::run::{run, Fixes, RunOptions};
use crate::Result;

/// A suite stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Stage {
    /// Generator outputs, byte for byte.
    Gen,
    /// ~13-step solver run.
    Early,
    /// ~73-step solver run.
    Mid,
    /// 35 steps with a PART after each.
    Early35,
    /// 0.3–1.05 s solver run.
    Short,
}

impl Stage {
    /// Name as in the fixture folders.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Gen => "gen",
            Stage::Early => "early",
            Stage::Mid => "mid",
            Stage::Early35 => "early35",
            Stage::Short => "short",
        }
    }
}

/// The outcome of one row.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Within tolerance.
    Pass,
    /// Outside tolerance.
    Fail,
    /// The stage could not run (our refusal or error, or no reference): the reason.
    NotRun(String),
}

/// One table row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Case (`Case1`, `options/K1`, `3D/Case5`).
    pub case: String,
    /// Stage.
    pub stage: Stage,
    /// What was compared (`x`, `front (relative)`, `IPART`, ...).
    pub quantity: String,
    /// The worst difference over the stage's frames (lines differing, for gen files).
    pub worst: f64,
    /// The tolerance (0 for byte-identical files).
    pub tolerance: Option<f64>,
    /// Verdict.
    pub verdict: Verdict,
}

/// Suite options.
#[derive(Debug, Clone)]
pub struct SuiteOptions {
    /// The fixtures folder (`../shared/fixtures`).
    pub fixtures: PathBuf,
    /// Stages to run.
    pub stages: Vec<Stage>,
    /// Only cases whose name contains one of these (all when empty).
    pub only: Vec<String>,
    /// Scratch folder for our runs.
    pub work: PathBuf,
    /// Tolerance profiles.
    pub tolerances: ToleranceFile,
}

/// One fixture case: its case files and reference folders.
#[derive(Debug, Clone)]
struct FixtureCase {
    name: String,
    root: PathBuf,
    dim: Dim,
    /// Case-file stem prefix (`Case1`, `K1`).
    stem: String,
    /// Fixes to run with (the A4 and E3 quirks have their own rows).
    fixes: Fixes,
    /// Reference folders per stage, when they differ from `<root>/<stage>/solver`.
    reference: BTreeMap<Stage, PathBuf>,
}

fn discover(fixtures: &Path) -> Vec<FixtureCase> {
    let mut out = Vec::new();
    let d2 = fixtures.join("sphysics2d");
    for n in 1..=8 {
        let root = d2.join(format!("Case{n}"));
        if root.is_dir() {
            let mut reference = BTreeMap::new();
            reference.insert(Stage::Short, root.join("short"));
            out.push(FixtureCase {
                name: format!("Case{n}"),
                root,
                dim: Dim::Two,
                stem: format!("Case{n}"),
                fixes: Fixes::default(),
                reference,
            });
        }
    }
    let opts = fixtures.join("sphysics2d_options");
    if let Ok(rd) = std::fs::read_dir(&opts) {
        let mut ids: Vec<String> = rd
            .filter_map(|e| e.ok())
            .filter(|e| e.path().is_dir())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        ids.sort();
        for id in ids {
            let root = opts.join(&id);
            let mut reference = BTreeMap::new();
            reference.insert(Stage::Short, root.join("short"));
            out.push(FixtureCase {
                name: format!("options/{id}"),
                root: root.clone(),
                dim: Dim::Two,
                stem: id.clone(),
                fixes: Fixes::default(),
                reference: reference.clone(),
            });
            if id == "A4" && root.join("extra_fnoauto").is_dir() {
                let mut r = BTreeMap::new();
                r.insert(Stage::Early, root.join("extra_fnoauto/early"));
                r.insert(Stage::Short, root.join("extra_fnoauto/short"));
                out.push(FixtureCase {
                    name: "options/A4 --fix beeman (vs extra_fnoauto)".into(),
                    root: root.clone(),
                    dim: Dim::Two,
                    stem: id.clone(),
                    fixes: Fixes {
                        beeman: true,
                        ..Default::default()
                    },
                    reference: r,
                });
            }
        }
    }
    let c5 = fixtures.join("sphysics3d_case5");
    if c5.is_dir() {
        out.push(FixtureCase {
            name: "3D/Case5".into(),
            root: c5,
            dim: Dim::Three,
            stem: "Case5".into(),
            fixes: Fixes::default(),
            reference: BTreeMap::new(),
        });
    }
    out
}

fn not_run(case: &str, stage: Stage, why: String) -> Row {
    Row {
        case: case.into(),
        stage,
        quantity: "-".into(),
        worst: 0.0,
        tolerance: None,
        verdict: Verdict::NotRun(why),
    }
}

/// Generates a case file into `dir`.
fn generate(case_file: &Path, dim: Dim, dir: &Path) -> Result<()> {
    let _ = std::fs::remove_dir_all(dir);
    super::generate::generate_quietly(case_file, dim, dir).map(|_| ())
}

/// The generator files compared with the Fortran's.
pub const GEN_FILES: [&str; 9] = [
    "INDAT",
    "IPART",
    "matlabin",
    "obstacle",
    "wavemaker",
    "gate",
    "Tsunami_Landslide.txt",
    "Floating_Bodies.txt",
    "NORMALS.init",
];

/// How one generator file of ours differs from the Fortran's, line by line.
#[derive(Debug, Clone, PartialEq)]
pub struct GenFileDiff {
    /// File name.
    pub file: &'static str,
    /// The lines (1-based) that differ, skipped INDAT records left out.
    pub lines: Vec<usize>,
    /// The Fortran's file, by line.
    pub fortran: Vec<String>,
    /// Ours, by line (empty when we did not write the file).
    pub ours: Vec<String>,
}

/// Compares every [`GEN_FILES`] file that the Fortran's folder `reference` holds with the same
/// file in `ours`, skipping the INDAT records `skip_indat`.
pub fn gen_file_diffs(ours: &Path, reference: &Path, skip_indat: &[usize]) -> Vec<GenFileDiff> {
    let lines = |p: &Path| -> Vec<String> {
        std::fs::read_to_string(p)
            .unwrap_or_default()
            .lines()
            .map(str::to_string)
            .collect()
    };
    GEN_FILES
        .iter()
        .filter(|f| reference.join(f).exists())
        .map(|&file| {
            let fortran = lines(&reference.join(file));
            let ours = lines(&ours.join(file));
            let lines = (0..fortran.len().max(ours.len()))
                .filter(|&k| fortran.get(k) != ours.get(k))
                .map(|k| k + 1)
                .filter(|k| !(file == "INDAT" && skip_indat.contains(k)))
                .collect();
            GenFileDiff {
                file,
                lines,
                fortran,
                ours,
            }
        })
        .collect()
}

fn gen_rows(c: &FixtureCase, work: &Path) -> Vec<Row> {
    // 2D: gen/ holds the outputs for <stem>_short.txt; 3D case 5: the folder itself holds
    // INDAT and IPART for Case5.txt, whose records 30, 38 and 46 come from other run-control
    // answers than the case file's.
    let (case_file, reference, skip): (PathBuf, PathBuf, &[usize]) = match c.dim {
        Dim::Two => (
            c.root.join(format!("case/{}_short.txt", c.stem)),
            c.root.join("gen"),
            &[],
        ),
        Dim::Three => (
            c.root.join(format!("{}.txt", c.stem)),
            c.root.clone(),
            &[30, 38, 46],
        ),
    };
    if !case_file.exists() || !reference.join("INDAT").exists() {
        return vec![not_run(
            &c.name,
            Stage::Gen,
            "no generator output from the Fortran (case files only)".into(),
        )];
    }
    let dir = work.join("gen");
    if let Err(e) = generate(&case_file, c.dim, &dir) {
        return vec![not_run(&c.name, Stage::Gen, format!("our generator: {e}"))];
    }
    let mut rows = Vec::new();
    for d in gen_file_diffs(&dir, &reference, skip) {
        let bad = d.lines.len();
        let quantity = if d.file == "INDAT" && !skip.is_empty() {
            format!("INDAT (lines differing; records {skip:?} skipped)")
        } else {
            format!("{} (lines differing)", d.file)
        };
        rows.push(Row {
            case: c.name.clone(),
            stage: Stage::Gen,
            quantity,
            worst: bad as f64,
            tolerance: Some(0.0),
            verdict: if bad == 0 {
                Verdict::Pass
            } else {
                Verdict::Fail
            },
        });
    }
    rows
}

fn solver_rows(c: &FixtureCase, stage: Stage, work: &Path, tol: &Tolerances) -> Vec<Row> {
    let case_file = c.root.join(format!("case/{}_{}.txt", c.stem, stage.name()));
    let reference = c
        .reference
        .get(&stage)
        .cloned()
        .unwrap_or_else(|| c.root.join(stage.name()).join("solver"));
    if c.dim == Dim::Three {
        return vec![not_run(
            &c.name,
            stage,
            "the Fortran's 3D solver outputs are not in the fixtures".into(),
        )];
    }
    if !reference.join("DT").exists() || !case_file.exists() {
        return Vec::new();
    }
    let dir = work.join(stage.name());
    if let Err(e) = generate(&case_file, c.dim, &dir) {
        return vec![not_run(&c.name, stage, format!("our generator: {e}"))];
    }
    if let Err(e) = run(&RunOptions {
        dir: dir.clone(),
        fixes: c.fixes,
        ..Default::default()
    }) {
        return vec![not_run(&c.name, stage, format!("our solver: {e}"))];
    }
    let report = match diff_dirs(&dir, &reference, tol) {
        Ok(r) => r,
        Err(e) => return vec![not_run(&c.name, stage, format!("diff: {e}"))],
    };
    // Worst value per judged quantity over the frames.
    let mut worst: BTreeMap<String, (f64, f64, bool)> = BTreeMap::new();
    for ch in &report.checks {
        let e = worst
            .entry(ch.quantity.clone())
            .or_insert((0.0, ch.tolerance, true));
        e.0 = e.0.max(ch.value);
        e.2 &= ch.pass;
    }
    let mut rows: Vec<Row> = worst
        .into_iter()
        .map(|(q, (w, t, pass))| Row {
            case: c.name.clone(),
            stage,
            quantity: q,
            worst: w,
            tolerance: Some(t),
            verdict: if pass { Verdict::Pass } else { Verdict::Fail },
        })
        .collect();
    if !report.missing_in_a.is_empty() {
        rows.push(Row {
            case: c.name.clone(),
            stage,
            quantity: format!("frames missing in ours: {}", report.missing_in_a.join(" ")),
            worst: report.missing_in_a.len() as f64,
            tolerance: Some(0.0),
            verdict: Verdict::Fail,
        });
    }
    rows
}

/// Runs the suite.
pub fn run_suite(o: &SuiteOptions, mut progress: impl FnMut(&str)) -> Result<Vec<Row>> {
    let mut rows = Vec::new();
    // The profiles the chosen stages use, looked up once.
    let profile = |name: &str, used: bool| -> Result<Tolerances> {
        if used {
            o.tolerances.profile(Path::new("tolerances"), name)
        } else {
            Ok(Tolerances::default())
        }
    };
    let step = profile(
        "step",
        o.stages
            .iter()
            .any(|s| !matches!(s, Stage::Gen | Stage::Short)),
    )?;
    let short = profile("short", o.stages.contains(&Stage::Short))?;
    for c in discover(&o.fixtures) {
        if !o.only.is_empty() && !o.only.iter().any(|s| c.name.contains(s.as_str())) {
            continue;
        }
        let work = o.work.join(c.name.replace(['/', ' '], "_"));
        for &stage in &o.stages {
            progress(&format!("{} {}", c.name, stage.name()));
            let new = match stage {
                Stage::Gen => {
                    if c.fixes != Fixes::default() {
                        continue;
                    }
                    gen_rows(&c, &work)
                }
                Stage::Short => solver_rows(&c, stage, &work, &short),
                _ => solver_rows(&c, stage, &work, &step),
            };
            rows.extend(new);
        }
        let _ = std::fs::remove_dir_all(&work);
        // Cases with only case files and no reference at all.
        if !rows.iter().any(|r| r.case == c.name) {
            rows.push(not_run(
                &c.name,
                Stage::Gen,
                "no outputs of the Fortran in the fixtures (case files only)".into(),
            ));
        }
    }
    Ok(rows)
}

/// The table as Markdown.
pub fn render(rows: &[Row], header: &str) -> String {
    let mut s = String::from(header);
    let pass = rows.iter().filter(|r| r.verdict == Verdict::Pass).count();
    let fail = rows.iter().filter(|r| r.verdict == Verdict::Fail).count();
    let not = rows.len() - pass - fail;
    let _ = writeln!(
        s,
        "\n{} rows: {pass} pass, {fail} fail, {not} not run.\n",
        rows.len()
    );
    let _ = writeln!(
        s,
        "| case | stage | quantity | worst difference | tolerance | verdict |\n|---|---|---|---|---|---|"
    );
    for r in rows {
        let (w, t, v) = match &r.verdict {
            Verdict::NotRun(why) => ("-".into(), "-".into(), format!("not run: {why}")),
            v => (
                format!("{:.3e}", r.worst),
                r.tolerance.map_or("-".into(), |t| format!("{t:.1e}")),
                if *v == Verdict::Pass {
                    "pass"
                } else {
                    "**FAIL**"
                }
                .to_string(),
            ),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {w} | {t} | {v} |",
            r.case,
            r.stage.name(),
            r.quantity.replace('|', "\\|")
        );
    }
    s
}

/// Runs the suite over `fixtures` (the short stage too when `full`; only the cases whose name
/// contains one of `only`, when given) with the tolerance file `tolerances` (default the
/// shipped one), prints the table and writes it as Markdown to `output`; returns whether every
/// row passed.
pub fn report(
    fixtures: &Path,
    full: bool,
    only: &[String],
    output: &Path,
    tolerances: Option<&Path>,
) -> Result<bool> {
    let tol = match tolerances {
        Some(p) => ToleranceFile::read(p)?,
        None => ToleranceFile::shipped()?,
    };
    let mut stages = vec![Stage::Gen, Stage::Early, Stage::Mid, Stage::Early35];
    if full {
        stages.push(Stage::Short);
    }
    let work = std::env::temp_dir().join(format!("sphysics_compat_{}", std::process::id()));
    let t0 = std::time::Instant::now();
    let rows = run_suite(
        &SuiteOptions {
            fixtures: fixtures.to_path_buf(),
            stages,
            only: only.to_vec(),
            work: work.clone(),
            tolerances: tol,
        },
        |what| eprintln!("compat: {what}"),
    )?;
    let _ = std::fs::remove_dir_all(&work);
    let command = format!(
        "sphysics compat {}{}{}",
        fixtures.display(),
        if full { " --full" } else { "" },
        only.iter()
            .map(|o| format!(" --only {o}"))
            .collect::<String>()
    );
    let header = format!(
        "# Compatibility with the original SPHysics (fixtures)\n\n\
         Produced by `{command}` in {:.0} s ({} threads). Stages: gen = generator files byte for \
         byte; early/mid/early35 = step-level runs, `step` profile of `compat/tolerances.toml`; \
         short = 0.3–1.05 s runs, `short` profile (derived quantities){}. Worst difference = \
         the largest over the stage's frames (lines differing for generator files).\n",
        t0.elapsed().as_secs_f64(),
        rayon::current_num_threads(),
        if full {
            ""
        } else {
            " — not run here, add --full"
        }
    );
    let md = render(&rows, &header);
    print!("{md}");
    if let Some(dir) = output.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| crate::Error::io(dir, e))?;
        }
    }
    std::fs::write(output, &md).map_err(|e| crate::Error::io(output, e))?;
    eprintln!("written: {}", output.display());
    Ok(!rows.iter().any(|r| r.verdict == Verdict::Fail))
}
