//! The compat suite's cheap part (issue 6): every generator output and every early/mid run of
//! the fixtures, diffed against the Fortran's, every row within tolerance;
//! cases the solver cannot run are listed with their reason, not dropped. The whole suite is
//! `sphysics compat ../shared/fixtures --full` (it writes compat/RESULTS.md).

mod common;

use sphysics::app::compat::{render, run_suite, Stage, SuiteOptions, Verdict};
use sphysics::post::diff::ToleranceFile;
use std::path::Path;

/// The suite over the cases named in `only` (all when empty), in a work folder of its own
/// per test (`tag`): the tests run in parallel.
fn suite(tag: &str, only: &[&str], stages: Vec<Stage>) -> Vec<sphysics::app::compat::Row> {
    let tol = ToleranceFile::parse(
        Path::new("compat/tolerances.toml"),
        sphysics::post::diff::DEFAULT_TOLERANCES,
    )
    .unwrap();
    run_suite(
        &SuiteOptions {
            fixtures: common::fixtures(),
            stages,
            only: only.iter().map(|s| s.to_string()).collect(),
            work: std::env::temp_dir()
                .join(format!("sphysics_compat_test_{tag}_{}", std::process::id())),
            tolerances: tol,
        },
        |_| {},
    )
    .unwrap()
}

#[test]
fn every_fixture_case_passes_gen_early_and_mid_or_says_why_not() {
    // The whole cheap suite (about 40 s): every generator output and every early, mid and
    // early35 run of the fixtures.
    let rows = suite(
        "all",
        &[],
        vec![Stage::Gen, Stage::Early, Stage::Mid, Stage::Early35],
    );
    let md = render(&rows, "# test\n");
    for case in [
        "Case1",
        "Case2",
        "Case3",
        "options/BASE",
        "options/K1",
        "options/P1",
        "3D/Case5",
    ] {
        for stage in [Stage::Gen, Stage::Early] {
            let n = rows
                .iter()
                .filter(|r| r.case == case && r.stage == stage)
                .count();
            assert!(n >= 1, "{case} {stage:?}: no rows\n{md}");
        }
    }
    let judged = rows.iter().filter(|r| r.verdict == Verdict::Pass).count();
    assert!(judged > 400, "{judged} passing rows\n{md}");
    // The judged quantities are there: positions, DT times, energies.
    for q in [
        "x",
        "z",
        "u",
        "rho",
        "time",
        "energies (relative to peak)",
        "IPART (lines differing)",
    ] {
        assert!(rows.iter().any(|r| r.quantity == q), "no {q} row\n{md}");
    }
    // Every row passes but the step-level rows of the conservative (Vila) Riemann cases,
    // which run and stay within the bounds measured in tests/riemann_conservative.rs
    // (docs/solver/riemann.md §3.1), not within the step profile.
    let vila = |r: &sphysics::app::compat::Row| {
        (r.case == "Case6" || r.case == "Case7") && r.stage != Stage::Gen
    };
    assert!(
        rows.iter().all(|r| r.verdict != Verdict::Fail || vila(r)),
        "{md}"
    );
    for case in ["Case6", "Case7"] {
        assert!(
            rows.iter().any(|r| r.case == case
                && r.stage == Stage::Early
                && r.quantity == "x"
                && (r.verdict == Verdict::Pass) == (case == "Case7")
                && !matches!(r.verdict, Verdict::NotRun(_))),
            "{case}: the early run is judged (Case 7's positions pass)\n{md}"
        );
    }
    assert!(rows
        .iter()
        .all(|r| !matches!(&r.verdict, Verdict::NotRun(why) if why.is_empty())));
}

#[test]
fn unsupported_cases_are_listed_with_their_reason() {
    let rows = suite(
        "unsupported",
        &["Case4", "options/E3"],
        vec![Stage::Gen, Stage::Early],
    );
    let md = render(&rows, "");
    let reason = |case: &str, stage: Stage| {
        rows.iter()
            .find(|r| r.case == case && r.stage == stage)
            .map(|r| match &r.verdict {
                Verdict::NotRun(w) => w.clone(),
                v => format!("{v:?}"),
            })
            .unwrap_or_else(|| panic!("no {case} row\n{md}"))
    };
    assert!(
        reason("Case4", Stage::Gen).contains("case files only"),
        "{md}"
    );
    assert!(
        reason("options/E3", Stage::Early).contains("morris-sound-speed"),
        "{md}"
    );
    assert!(md.contains("not run: "), "{md}");
}
