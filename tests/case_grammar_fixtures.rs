//! The Case-file question flow (`docs/case-files.md §2` / §3) on every shipped case file: each
//! one is consumed exactly and decodes to the values written in it.

mod common;
#[path = "common/case_grammar.rs"]
mod grammar;

use grammar::{fixture, fixture_cases, opts, paddle_2d, parse_fixture};
use sphysics::case::parse::{parse_case, FbType, ParseOptions};
use sphysics::case::{AnswerValue, Case, Geometry, Initial, ObstacleSpec};
use sphysics::io::Dim;
use std::path::Path;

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
