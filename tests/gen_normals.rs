//! NORMALS.init fixtures (repulsive walls, Cases 3, 6, 7): the facts that the generator's
//! normal computation (`src/gen/normals.rs`) relies on. That module's unit tests rebuild every
//! line byte for byte; these tests check the fixture structure through the public API.

mod common;

use sphysics::io::indat::Indat;
use sphysics::io::normals::Normals;
use sphysics::io::part::Particles;
use sphysics::io::Dim;

const CASES: [&str; 3] = ["Case3", "Case6", "Case7"];

/// One REAL(4) ulp at |x|.
fn ulp32(x: f64) -> f64 {
    let f = (x as f32).abs();
    f64::from(f32::from_bits(f.to_bits() + 1) - f)
}

#[test]
fn normals_rows_describe_the_boundary_particles() {
    for case in CASES {
        let dir = common::fixtures().join("sphysics2d").join(case).join("gen");
        let n = Normals::read(&dir.join("NORMALS.init")).unwrap();
        let indat = Indat::read(&dir.join("INDAT")).unwrap();
        let ip = Particles::read(&dir.join("IPART"), None).unwrap();
        let nb = indat.nb as usize;
        assert_eq!(n.dim, Dim::Two, "{case}");
        assert_eq!(
            n.len(),
            nb,
            "{case}: one row per boundary particle (INDAT nb)"
        );
        for k in 0..nb {
            let p = &n.pointers[4 * k..4 * k + 4];
            assert_eq!(p[0], k as i64 + 1, "{case} row {}: index", k + 1);
            assert_eq!(p[1], 0, "{case} row {}: rank", k + 1);
            for &q in &p[2..] {
                assert!(
                    q >= 1 && q <= nb as i64,
                    "{case} row {}: pointer {q}",
                    k + 1
                );
            }
            // The two neighbours are distinct (at most one self-pointer per particle).
            assert_ne!(p[2], p[3], "{case} row {}", k + 1);
            // A unit normal, to REAL(4) precision.
            let v = &n.vectors[2 * k..2 * k + 2];
            assert!(
                (v[0] * v[0] + v[1] * v[1] - 1.0).abs() < 1e-6,
                "{case} row {}",
                k + 1
            );
            // BP_xz_Data is the REAL(4) copy of the IPART position.
            for (a, want) in [(0, ip.x[k]), (1, ip.z[k])] {
                let got = n.positions[2 * k + a];
                assert!(
                    (got - want).abs() <= 1.5 * ulp32(want) + 1e-12,
                    "{case} row {}: position {got} vs IPART {want}",
                    k + 1
                );
            }
        }
    }
}

#[test]
fn early_and_final_gen_normals_are_identical() {
    for case in CASES {
        let root = common::fixtures().join("sphysics2d").join(case);
        let a = std::fs::read(root.join("gen/NORMALS.init")).unwrap();
        let b = std::fs::read(root.join("early/gen/NORMALS.init")).unwrap();
        assert!(a == b, "{case}");
    }
}

#[test]
fn normals_text_round_trips() {
    for case in CASES {
        let path = common::fixtures()
            .join("sphysics2d")
            .join(case)
            .join("gen/NORMALS.init");
        let text = std::fs::read_to_string(&path).unwrap();
        let n = Normals::parse(&path, &text).unwrap();
        let out = n.to_text();
        assert!(out == text, "{case}: {}", common::first_diff(&text, &out));
    }
}
