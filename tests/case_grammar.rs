//! The Case-file question flow (FORMATS.md §8.2 / §8.3) on every shipped case file: each one is
//! consumed exactly, decodes to the values written in it, and loses or shifts something
//! detectable when any single line is deleted.

mod common;

use sphysics::case::parse::{parse_case, question_ids, question_text, FbType, ParseOptions};
use sphysics::case::{AnswerValue, Case, Geometry, Initial, ObstacleSpec};
use sphysics::io::Dim;
use std::path::{Path, PathBuf};

fn opts(dim: Dim) -> ParseOptions {
    ParseOptions {
        dim,
        fbtype: FbType::Auto,
    }
}

/// Data files that sit beside the case files but are not case files.
const DATA_FILES: &[&str] = &["Benchmark_4_run30.txt"];

fn txt_files(dir: &Path) -> Vec<PathBuf> {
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
fn fixture_cases() -> Vec<(PathBuf, Dim)> {
    let fx = common::fixtures();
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

/// The 2D Case7 motion file, which the 3D guide case 7 also needs (FORMATS.md §8.3.4).
fn paddle_2d() -> PathBuf {
    common::fixtures().join("sphysics2d/Case7/case/FocusWavePaddle.dat")
}

/// Parses a fixture case. A case whose paddle file is not beside it (the transcribed 3D guide
/// case 7) is copied, with the 2D motion file, into a scratch folder first.
fn parse_fixture(path: &Path, dim: Dim) -> Case {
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

fn fixture(rel: &str, dim: Dim) -> Case {
    parse_fixture(&common::fixtures().join(rel), dim)
}

#[test]
fn every_fixture_case_file_is_consumed_exactly() {
    let cases = fixture_cases();
    assert!(cases.len() >= 92, "only {} case files found", cases.len());
    for (path, dim) in &cases {
        let c = parse_fixture(path, *dim);
        assert!(
            c.warnings.is_empty(),
            "{}: unexpected warnings: {:?}",
            path.display(),
            c.warnings
        );
        assert_eq!(c.dim, *dim);
        assert!(c.precision == 1 || c.precision == 2);
        assert_eq!(c.transcript.last().unwrap().question, "precision");
        // The last answer is on the last non-blank line.
        let text = std::fs::read_to_string(path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        let last = lines.iter().rposition(|l| !l.trim().is_empty()).unwrap() + 1;
        assert_eq!(
            c.transcript.last().unwrap().line,
            last,
            "{}",
            path.display()
        );
    }
}

#[test]
fn an_extra_line_after_the_last_answer_is_a_warning() {
    let path = common::fixtures().join("sphysics2d/Case1/case/Case1.txt");
    let text = std::fs::read_to_string(&path).unwrap() + "\n\n7  stray answer\n";
    let c = parse_case(Path::new("Case1.txt"), &text, &opts(Dim::Two)).unwrap();
    assert_eq!(c.warnings.len(), 1);
    assert_eq!(
        c.warnings[0].to_string(),
        "warning: Case1.txt:42: unread line after the last question (Precision of XYZ \
         variables (1 Single, 2 Double)): '7  stray answer' (gfortran ignores it)"
    );
    // Trailing blank lines alone are fine.
    let text = std::fs::read_to_string(&path).unwrap() + "\r\n\r\n   \n";
    let c = parse_case(Path::new("Case1.txt"), &text, &opts(Dim::Two)).unwrap();
    assert!(c.warnings.is_empty());
}

#[test]
fn case1_decodes_its_values() {
    let c = fixture("sphysics2d/Case1/case/Case1.txt", Dim::Two);
    assert_eq!(
        (
            c.restart,
            c.kernel,
            c.algorithm,
            c.density_filter,
            c.ndt_filter_perform
        ),
        (0, 5, 1, 2, 30)
    );
    assert_eq!(
        (c.kernel_correction, c.viscosity, c.viscos_val),
        (0, 1, 0.3)
    );
    assert_eq!((c.eos, c.h_swl, c.coef_sound, c.te0), (1, 2.0, 10.0, 0.0));
    assert_eq!((c.bc, c.ndt_dbc_perform, c.visc_wall), (2, 15, 0.0));
    assert_eq!(c.lattice, 2);
    let Geometry::Box(b) = &c.geometry else {
        panic!("Case1 is a box")
    };
    assert_eq!(b.l, [4.0, 0.0, 4.0]);
    assert_eq!(b.d, [0.03, 0.0, 0.03]);
    assert_eq!(b.periodic, [0, 0, 0]);
    assert!(b.walls.is_empty() && b.obstacles.is_empty() && b.wavemakers.is_empty());
    assert!(b.gates.is_empty() && b.bodies.is_empty());
    let Initial::Fill {
        correct_pressure,
        regions,
    } = &b.initial
    else {
        panic!("Case1 fills a region")
    };
    assert_eq!(*correct_pressure, 0);
    assert_eq!(regions.len(), 1);
    assert_eq!(regions[0].min, [0.03, 0.0, 0.03]);
    assert_eq!(regions[0].max, [1.0, 0.0, 2.0]);
    assert_eq!((c.tmax, c.out, c.trec_ini), (3.0, 0.02, 0.0));
    assert_eq!((c.dtrec_det, c.t_sta_det, c.t_end_det), (0.0005, 1.0, -1.0));
    assert_eq!(
        (c.dt, c.ivar_dt, c.cfl, c.h_coefficient),
        (0.0001, 1, 0.2, 0.92)
    );
    assert_eq!((c.riemann, c.compiler, c.precision), (0, 1, 1));
    assert!(c.source.ends_with("Case1/case/Case1.txt"));
}

#[test]
fn case1_transcript_ids_and_lines() {
    let c = fixture("sphysics2d/Case1/case/Case1.txt", Dim::Two);
    let ids: Vec<&str> = c.transcript.iter().map(|a| a.question).collect();
    assert_eq!(
        ids,
        [
            "restart",
            "kernel",
            "algorithm",
            "density_filter",
            "ndt_filter_perform",
            "kernel_correction",
            "viscosity",
            "viscos_val",
            "vorticity",
            "eos",
            "h_swl",
            "coef_sound",
            "bc",
            "ndt_dbc_perform",
            "geometry",
            "lattice",
            "box.dims",
            "box.spacing",
            "box.beta",
            "periodicity",
            "wall.add",
            "obstacle.add",
            "wavemaker.add",
            "gate.add",
            "body.add",
            "initial",
            "fill.correct_pressure",
            "fill.x",
            "fill.z",
            "fill.another",
            "tmax_out",
            "trec_ini",
            "detail",
            "dt",
            "cfl",
            "h_coefficient",
            "riemann",
            "compiler",
            "precision",
        ]
    );
    // One answer per line, lines 1..=39.
    let lines: Vec<usize> = c.transcript.iter().map(|a| a.line).collect();
    assert_eq!(lines, (1..=39).collect::<Vec<_>>());
    let dt = &c.transcript[33];
    assert_eq!(dt.values, [AnswerValue::Real(0.0001), AnswerValue::Int(1)]);
}

#[test]
fn case7_beach_trapezoid_and_prescribed_paddle() {
    let c = fixture("sphysics2d/Case7/case/Case7.txt", Dim::Two);
    let Geometry::Beach(b) = &c.geometry else {
        panic!("Case7 is a beach")
    };
    assert_eq!(b.l, [13.0, 0.0, 0.8]);
    assert_eq!(
        (b.flat_length, b.slope_deg, b.wavemaker_added),
        (1.48, 2.8624, 1)
    );
    assert_eq!(b.obstacles.len(), 1);
    let ObstacleSpec::Trapezoid { points, y } = &b.obstacles[0] else {
        panic!("a trapezoid")
    };
    assert_eq!(
        *points,
        [
            [9.605, 0.40625],
            [10.065, 0.6085],
            [10.28, 0.6085],
            [10.62, 0.457]
        ]
    );
    assert_eq!(*y, [0.0, 0.0]);
    assert_eq!(b.wavemakers.len(), 1);
    let p = &b.wavemakers[0];
    assert_eq!((p.paddle_type, p.x_centre, p.paddle_swl), (3, 0.0, 0.5));
    assert_eq!(p.file_name.as_deref(), Some("FocusWavePaddle.dat"));
    let fp = p.file_path.as_ref().unwrap();
    assert!(fp.is_file());
    assert_eq!(
        fp.canonicalize().unwrap(),
        paddle_2d().canonicalize().unwrap()
    );
    assert_eq!(
        (p.z, p.twavemaker, p.frequencies.len()),
        ([0.0, 0.7], 0.0, 1)
    );
    assert!(b.gates.is_empty() && b.wedge.is_none() && b.bodies.is_empty());
    assert_eq!(b.water_flat.as_ref().unwrap().max, [1.48, 0.0, 0.5]);
    assert_eq!(b.water_inclined.as_ref().unwrap().min, [1.5, 0.0, 0.02]);
    assert!(b.solitary.is_none());
    assert_eq!((c.riemann, c.itvd, c.beta_lim, c.precision), (1, 1, 1.3, 2));
    assert_eq!((c.bc, c.visc_wall, c.ndt_dbc_perform), (1, 8.0e-4, 0));
}

#[test]
fn case6_has_three_floating_bodies() {
    let c = fixture("sphysics2d/Case6/case/Case6.txt", Dim::Two);
    let Geometry::Beach(b) = &c.geometry else {
        panic!("Case6 is a beach")
    };
    assert_eq!(b.bodies.len(), 3);
    let corners: Vec<[f64; 3]> = b.bodies.iter().map(|b| b.corner).collect();
    assert_eq!(
        corners,
        [[2.38, 0.0, 0.16], [2.70, 0.0, 0.16], [3.56, 0.0, 0.22]]
    );
    for body in &b.bodies {
        assert_eq!(body.body_type, 1);
        assert_eq!(body.dims, [0.06, 0.0, 0.06]);
        assert_eq!((body.specific_weight, body.friction), (1.0, 0.2));
    }
    assert_eq!(b.bodies[2].omega, [0.0, 10.0, 0.0]);
    assert_eq!(b.wavemakers[0].flap_length, 0.1344);
}

#[test]
fn case4_wedge_and_case2_gate_and_case8_periodic_obstacle() {
    let c = fixture("sphysics2d/Case4/case/Case4.txt", Dim::Two);
    let Geometry::Beach(b) = &c.geometry else {
        panic!("beach")
    };
    let w = b.wedge.as_ref().unwrap();
    assert_eq!((w.top_above_swl, w.specific_weight), (0.3, 2.14));
    assert_eq!((w.size, w.d), ([0.91, 0.455, 0.61], [0.04, 0.0, 0.04]));

    let c = fixture("sphysics2d/Case2/case/Case2.txt", Dim::Two);
    let Geometry::Box(b) = &c.geometry else {
        panic!("box")
    };
    assert_eq!(b.gates.len(), 1);
    let g = &b.gates[0];
    assert_eq!(
        (g.x, g.z, g.v, g.tgate),
        (0.388, [0.0, 0.16], [0.0, 0.0, 1.5], 0.0)
    );
    let Initial::Fill { regions, .. } = &b.initial else {
        panic!("fill")
    };
    assert_eq!(regions.len(), 2);

    let c = fixture("sphysics2d/Case8/case/Case8.txt", Dim::Two);
    let Geometry::Box(b) = &c.geometry else {
        panic!("box")
    };
    assert_eq!(b.periodic, [1, 0, 0]);
    assert_eq!(
        b.obstacles,
        [ObstacleSpec::Rect {
            kind: 2,
            ndens: 2,
            min: [1.0, 0.0, 0.03],
            max: [2.0, 0.0, 2.0],
            slope_deg: 90.0
        }]
    );
    assert_eq!(b.bodies.len(), 2);
    assert_eq!(b.bodies[1].friction, 0.0);
}

#[test]
fn case5_3d_box_with_obstacle_and_five_regions() {
    let c = fixture("sphysics3d_case5/Case5.txt", Dim::Three);
    let Geometry::Box(b) = &c.geometry else {
        panic!("Case5 is a box")
    };
    assert_eq!(b.l, [1.6, 0.67, 0.4]);
    assert_eq!(b.d, [0.0225; 3]);
    assert_eq!((b.beta_deg, b.tita_deg, b.no_left_wall), (0.0, 0.0, 0));
    assert_eq!(
        b.obstacles,
        [ObstacleSpec::Rect {
            kind: 2,
            ndens: 2,
            min: [0.9, 0.24, 0.0],
            max: [1.02, 0.36, 0.45],
            slope_deg: 90.0
        }]
    );
    let Initial::Fill { regions, .. } = &b.initial else {
        panic!("fill")
    };
    assert_eq!(regions.len(), 5);
    assert_eq!(regions[0].min, [0.0225, 0.0225, 0.0225]);
    assert_eq!(regions[0].max, [0.4, 0.6475, 0.36]);
    assert_eq!(regions[4].min, [1.0425, 0.0225, 0.0225]);
    assert_eq!((c.ndt_dbc_perform, c.h_coefficient), (1, 0.866025));
    let ids: Vec<&str> = c.transcript.iter().map(|a| a.question).collect();
    assert_eq!(
        ids[16..25],
        [
            "box.dims",
            "box.spacing",
            "box.beta",
            "box.tita",
            "periodicity",
            "box.no_left_wall",
            "wall.add",
            "wall_slot.add",
            "wall_hole.add"
        ]
    );
}

#[test]
fn case6_3d_with_and_without_the_type_rows_decode_the_same_bodies() {
    let plain = fixture("sphysics3d_guide_cases/Case6_3D.txt", Dim::Three);
    let typed = fixture(
        "sphysics3d_guide_cases/variants/Case6_3D_with_fbtype.txt",
        Dim::Three,
    );
    let bodies = |c: &Case| match &c.geometry {
        Geometry::Beach(b) => b.bodies.clone(),
        _ => panic!("beach"),
    };
    let b = bodies(&plain);
    assert_eq!(b.len(), 2);
    assert_eq!(b, bodies(&typed));
    assert_eq!(b[0].dims, [0.06; 3]);
    assert_eq!(b[0].corner, [1.0, 0.08, 0.2]);
    assert_eq!(b[1].corner, [1.6, 0.16, 0.24]);
    assert_eq!(b[1].omega, [10.0, 0.0, 0.0]);
    assert_eq!(
        typed
            .transcript
            .iter()
            .filter(|a| a.question == "body.type")
            .count(),
        2
    );
    // The forced hypotheses: each file parses under its own and fails under the other.
    let fx = common::fixtures().join("sphysics3d_guide_cases");
    let with = |fbtype| ParseOptions {
        dim: Dim::Three,
        fbtype,
    };
    let p = fx.join("Case6_3D.txt");
    let v = fx.join("variants/Case6_3D_with_fbtype.txt");
    assert_eq!(bodies(&Case::read(&p, &with(FbType::No)).unwrap()), b);
    assert_eq!(bodies(&Case::read(&v, &with(FbType::Yes)).unwrap()), b);
    assert!(Case::read(&p, &with(FbType::Yes)).is_err());
    assert!(Case::read(&v, &with(FbType::No)).is_err());
}

#[test]
fn case7_3d_needs_its_paddle_file() {
    let p = common::fixtures().join("sphysics3d_guide_cases/Case7_3D.txt");
    let e = Case::read(&p, &opts(Dim::Three)).unwrap_err().to_string();
    let dir = p.parent().unwrap().display().to_string();
    assert_eq!(
        e,
        format!(
            "{}:32:1: Filename of prescribed motion: expected the name of an existing file \
             (SPHysicsgen opens it and reads its first line; looked in {dir} and in the current \
             folder), found 'FocusWavePaddle.dat'",
            p.display()
        )
    );
    let c = fixture("sphysics3d_guide_cases/Case7_3D.txt", Dim::Three);
    let Geometry::Beach(b) = &c.geometry else {
        panic!("beach")
    };
    let ObstacleSpec::Trapezoid { y, .. } = &b.obstacles[0] else {
        panic!("trapezoid")
    };
    assert_eq!(*y, [0.0, 1.5]);
    assert_eq!(b.wavemakers[0].y, [0.0, 1.5]);
    assert_eq!(b.water_inclined.as_ref().unwrap().max, [11.0, 1.44, 0.5]);
    assert_eq!((c.riemann, c.itvd, c.beta_lim), (2, 1, 1.4));
}

#[test]
fn case3_and_case4_3d() {
    let c = fixture("sphysics3d_guide_cases/Case3_3D.txt", Dim::Three);
    let Geometry::Beach(b) = &c.geometry else {
        panic!("beach")
    };
    assert_eq!(b.periodic, [0, 1, 0]);
    assert_eq!(b.wavemakers[0].frequencies[0].amplitude_or_stroke, 0.2442);
    assert_eq!(c.ivar_dt, 0);
    let c = fixture("sphysics3d_guide_cases/Case4_3D.txt", Dim::Three);
    let Geometry::Beach(b) = &c.geometry else {
        panic!("beach")
    };
    assert_eq!(b.wedge.as_ref().unwrap().d, [0.04; 3]);
    assert_eq!(
        b.water_inclined.as_ref().unwrap().min,
        [2.3249999, 0.0751, 0.075]
    );
}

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

// --- Branches no shipped file takes, on edited copies of Case1 / Case4 / Case5 -------------------

/// `rel` with lines `from..=to` (1-based) replaced by `new`.
fn splice(rel: &str, edits: &[(usize, usize, &[&str])]) -> String {
    let text = std::fs::read_to_string(common::fixtures().join(rel)).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    // Apply from the bottom so earlier line numbers stay valid.
    let mut edits = edits.to_vec();
    edits.sort_by_key(|e| std::cmp::Reverse(e.0));
    for (from, to, new) in edits {
        lines.splice(from - 1..to, new.iter().map(|s| s.to_string()));
    }
    lines.join("\n") + "\n"
}

fn parse_text(text: &str, dim: Dim) -> Case {
    let c = parse_case(Path::new("edited.txt"), text, &opts(dim)).unwrap_or_else(|e| panic!("{e}"));
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    c
}

fn ids_from(c: &Case, first: &str) -> Vec<&'static str> {
    let k = c
        .transcript
        .iter()
        .position(|a| a.question == first)
        .unwrap();
    c.transcript[k..].iter().map(|a| a.question).collect()
}

#[test]
fn box_2d_walls_piston_gate_antifer_and_set_particles() {
    const C1: &str = "sphysics2d/Case1/case/Case1.txt";
    let text = splice(
        C1,
        &[
            (
                21,
                21,
                &[
                    "1 add wall",
                    "2.0 Xwall",
                    "1.5 Zwall",
                    "1 another",
                    "3.0",
                    "0.5",
                    "0",
                ],
            ),
            (
                23,
                23,
                &[
                    "1 add wavemaker",
                    "1 piston",
                    "0.1 X_PaddleCentre",
                    "0.0,1.0 Z",
                    "0.25 t",
                    "2 Nfreq",
                    "0.05 amplitude",
                    "1.0 period",
                    "0 phase",
                    "0 twinitial",
                    "0.02",
                    "0.5",
                    "0.1",
                    "0.2",
                    "0 another",
                ],
            ),
            (
                24,
                24,
                &[
                    "1 add gate",
                    "2.5 Xgate",
                    "0,1 Z",
                    "0.1,0.2 V",
                    "0.5 tgate",
                    "0",
                ],
            ),
            (
                25,
                25,
                &[
                    "1 add body",
                    "2 antifer",
                    "0.2,0.1,0.15 bottom top height",
                    "1.5 sw",
                    "3.0,0.1 corner",
                    "0.01,0.02 cog",
                    "0.3,0.4 U W",
                    "15,2 angle omega",
                    "0.3 friction",
                    "0 another",
                ],
            ),
            (
                26,
                30,
                &[
                    "1 initial",
                    "2 count",
                    "0.5,0.5 x z",
                    "0.0,-1.0 u w",
                    "0.6 0.5",
                    "0 0",
                ],
            ),
        ],
    );
    let c = parse_text(&text, Dim::Two);
    let Geometry::Box(b) = &c.geometry else {
        panic!("box")
    };
    assert_eq!(b.walls.len(), 2);
    assert_eq!((b.walls[1].x, b.walls[1].z), (3.0, 0.5));
    let w = &b.wavemakers[0];
    assert_eq!(
        (w.paddle_type, w.x_centre, w.z, w.twavemaker),
        (1, 0.1, [0.0, 1.0], 0.25)
    );
    assert_eq!(w.frequencies.len(), 2);
    assert_eq!(w.frequencies[1].amplitude_or_stroke, 0.02);
    assert_eq!(w.frequencies[1].twinitial, 0.2);
    let g = &b.gates[0];
    assert_eq!((g.x, g.v, g.tgate), (2.5, [0.1, 0.0, 0.2], 0.5));
    let body = &b.bodies[0];
    assert_eq!((body.body_type, body.dims), (2, [0.2, 0.1, 0.15]));
    assert_eq!(
        (body.cog_shift, body.velocity),
        ([0.01, 0.0, 0.02], [0.3, 0.0, 0.4])
    );
    assert_eq!(
        (body.angle_deg, body.omega),
        ([0.0, 15.0, 0.0], [0.0, 2.0, 0.0])
    );
    assert_eq!(
        b.initial,
        Initial::Set(vec![
            ([0.5, 0.0, 0.5], [0.0, 0.0, -1.0]),
            ([0.6, 0.0, 0.5], [0.0, 0.0, 0.0])
        ])
    );
    assert_eq!(
        ids_from(&c, "wall.add")[..7],
        [
            "wall.add",
            "wall.x",
            "wall.z",
            "wall.another",
            "wall.x",
            "wall.z",
            "wall.another"
        ]
    );
    assert!(ids_from(&c, "wavemaker.type").contains(&"wavemaker.amplitude"));
    assert_eq!(
        ids_from(&c, "body.add")[..11],
        [
            "body.add",
            "body.type",
            "body.antifer_dims",
            "body.specific_weight",
            "body.corner",
            "body.cog_shift",
            "body.velocity",
            "body.angle_omega",
            "body.friction",
            "body.another",
            "initial"
        ]
    );
    assert_eq!(
        ids_from(&c, "initial")[..7],
        [
            "initial",
            "set.count",
            "set.position",
            "set.velocity",
            "set.position",
            "set.velocity",
            "tmax_out"
        ]
    );
}

#[test]
fn drop_external_geometry_and_ideal_gas() {
    const C1: &str = "sphysics2d/Case1/case/Case1.txt";
    let c = parse_text(
        &splice(
            C1,
            &[(
                26,
                30,
                &["3 drop", "1.0,2.0 centre", "0.5 radius", "0,-1 u w"],
            )],
        ),
        Dim::Two,
    );
    let Geometry::Box(b) = &c.geometry else {
        panic!("box")
    };
    assert_eq!(
        b.initial,
        Initial::Drop {
            centre: [1.0, 0.0, 2.0],
            radius: 0.5,
            velocity: [0.0, 0.0, -1.0]
        }
    );
    // Geometry 3: no lattice and no geometry block.
    let c = parse_text(&splice(C1, &[(15, 30, &["3 external"])]), Dim::Two);
    assert_eq!((c.geometry.clone(), c.lattice), (Geometry::External, 0));
    assert_eq!(ids_from(&c, "geometry")[..2], ["geometry", "tmax_out"]);
    // EoS 2 asks TE0 instead of the sound-speed coefficient.
    let c = parse_text(
        &splice(C1, &[(10, 10, &["2"]), (12, 12, &["300 TE0"])]),
        Dim::Two,
    );
    assert_eq!((c.eos, c.te0, c.coef_sound), (2, 300.0, 0.0));
    assert!(c.transcript.iter().any(|a| a.question == "te0"));
}

#[test]
fn beach_2d_gate_wedge_with_dbc_and_solitary_wave() {
    const C4: &str = "sphysics2d/Case4/case/Case4.txt";
    let text = splice(
        C4,
        &[
            (13, 14, &["2 DBC", "1 ndt_DBCPerform"]),
            (24, 24, &["1 add gate", "1.0", "0,0.5", "0,1", "0", "0"]),
            (29, 29, &[]), // BC 2: no dxW, dzW line
            (
                37,
                37,
                &[
                    "1 solitary",
                    "3,4 X",
                    "0,0 Y",
                    "0.05 zmin",
                    "2.5 depth",
                    "0.3 amplitude",
                    "3.5 x0",
                ],
            ),
        ],
    );
    let c = parse_text(&text, Dim::Two);
    let Geometry::Beach(b) = &c.geometry else {
        panic!("beach")
    };
    assert_eq!(b.gates.len(), 1);
    assert_eq!(b.wedge.as_ref().unwrap().d, [0.05, 0.0, 0.05]);
    let s = b.solitary.as_ref().unwrap();
    assert_eq!(
        (s.x, s.y, s.zmin, s.depth, s.amplitude, s.x0),
        ([3.0, 4.0], [0.0, 0.0], 0.05, 2.5, 0.3, 3.5)
    );
    assert!(!c.transcript.iter().any(|a| a.question == "wedge.spacing"));
}

#[test]
fn box_3d_gate_and_set_particles() {
    const C5: &str = "sphysics3d_case5/Case5.txt";
    let text = splice(
        C5,
        &[
            (
                36,
                36,
                &[
                    "1 add gate",
                    "0.5 Xgate",
                    "0,0.67 Y",
                    "0,0.4 Z",
                    "0.1,0.2,0.3 V",
                    "0.2 t",
                    "0",
                ],
            ),
            (38, 59, &["1 set", "1", "0.1,0.2,0.3 x y z", "1,2,3 u v w"]),
        ],
    );
    let c = parse_text(&text, Dim::Three);
    let Geometry::Box(b) = &c.geometry else {
        panic!("box")
    };
    let g = &b.gates[0];
    assert_eq!(
        (g.x, g.y, g.z, g.v, g.tgate),
        (0.5, [0.0, 0.67], [0.0, 0.4], [0.1, 0.2, 0.3], 0.2)
    );
    assert_eq!(
        b.initial,
        Initial::Set(vec![([0.1, 0.2, 0.3], [1.0, 2.0, 3.0])])
    );
}

#[test]
fn every_answered_question_has_its_wording() {
    let ids: Vec<&str> = question_ids().collect();
    let mut unique = ids.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), ids.len(), "duplicate ids");
    assert_eq!(
        ids.len(),
        129,
        "120 of SPHysicsgen and 9 of sphysics-rs (the mixing-length SPS, the flume, shifting)"
    );
    assert_eq!(question_text("nonsense", Dim::Two), None);
    assert_eq!(
        question_text("box.dims", Dim::Three),
        Some("Box dimension LX,LY,LZ")
    );
    assert_eq!(
        question_text("viscosity", Dim::Two),
        Some("Kind of viscosity (1 Artificial, 2 Laminar, 3 Laminar+SPS)")
    );
    for (path, dim) in fixture_cases() {
        for a in parse_fixture(&path, dim).transcript {
            assert!(question_text(a.question, dim).is_some(), "{}", a.question);
        }
    }
}

#[test]
fn a_quoted_paddle_file_name_may_hold_blanks_slashes_and_utf8() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("quoted_paddle");
    std::fs::create_dir_all(dir.join("sub dir")).unwrap();
    std::fs::write(dir.join("sub dir/vague é.dat"), "0.00 0.1 0.0\n").unwrap();
    let text = splice(
        "sphysics2d/Case7/case/Case7.txt",
        &[(31, 31, &["'sub dir/vague é.dat'   Enter filename"])],
    );
    std::fs::write(dir.join("case.txt"), text).unwrap();
    let c = Case::read(&dir.join("case.txt"), &opts(Dim::Two)).unwrap();
    let Geometry::Beach(b) = &c.geometry else {
        panic!("beach")
    };
    let w = &b.wavemakers[0];
    assert_eq!(w.file_name.as_deref(), Some("sub dir/vague é.dat"));
    assert_eq!(
        w.file_path.as_deref(),
        Some(dir.join("sub dir/vague é.dat").as_path())
    );
    let file = c
        .transcript
        .iter()
        .find(|a| a.question == "wavemaker.file")
        .unwrap();
    assert_eq!(
        file.values,
        [AnswerValue::Str("sub dir/vague é.dat".into())]
    );
}
