//! The Case-file question flow's branches that no shipped file takes, on edited copies of
//! Case1 / Case4 / Case5 / Case7, and the question table every answer is worded from.

mod common;
#[path = "common/case_grammar.rs"]
mod grammar;

use grammar::{fixture_cases, opts, parse_fixture};
use sphysics::case::parse::{parse_case, question_ids, question_text};
use sphysics::case::{AnswerValue, Case, Geometry, Initial};
use sphysics::io::Dim;
use std::path::Path;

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
