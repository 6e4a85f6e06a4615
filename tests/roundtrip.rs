//! Acceptance (issue 2): every file the Fortran programs wrote under `../shared/fixtures`
//! reads and writes back byte for byte.

mod common;

use sphysics::io::FileKind;

#[test]
fn every_fortran_written_fixture_round_trips_byte_identically() {
    let root = common::fixtures();
    let mut checked = std::collections::BTreeMap::<String, usize>::new();
    let mut failures = Vec::new();
    for path in common::walk(&root) {
        let rel = path
            .strip_prefix(&root)
            .unwrap()
            .to_string_lossy()
            .into_owned();
        // Inputs written by people (case files, paddle and wedge data) are not Fortran output.
        if rel.contains("/case/") || rel.starts_with("sphysics3d_guide_cases") {
            continue;
        }
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let Some(kind) = FileKind::detect(&name) else {
            continue;
        };
        let text = std::fs::read_to_string(&path).unwrap();
        match kind.reformat(&path, &text) {
            Ok(out) if out == text => {
                *checked.entry(format!("{kind:?}")).or_default() += 1;
            }
            Ok(out) => failures.push(format!("{rel}: {}", common::first_diff(&text, &out))),
            Err(e) => failures.push(format!("{rel}: {e}")),
        }
    }
    assert!(
        failures.is_empty(),
        "{} files differ:\n{}",
        failures.len(),
        failures.join("\n")
    );
    // Guard against a vacuous pass: the fixture set has these kinds in these numbers at least.
    for (kind, min) in [
        ("Indat", 50),
        ("Particles", 170),
        ("Dt", 50),
        ("Energy", 50),
        ("Restart", 40),
        ("Matlabin", 50),
        ("Gate", 50),
        ("Wavemaker", 50),
        ("Obstacle", 50),
        ("Tsunami", 50),
        ("FloatingBodies", 100),
        ("Normals", 6),
    ] {
        let n = checked.get(kind).copied().unwrap_or(0);
        assert!(
            n >= min,
            "only {n} {kind} files checked (expected ≥ {min}): {checked:?}"
        );
    }
    eprintln!("round-tripped: {checked:?}");
}

#[test]
fn case5_3d_indat_keeps_its_53_records_and_legacy_layout() {
    let p = common::fixtures().join("sphysics3d_case5/INDAT");
    let d = sphysics::io::indat::Indat::read(&p).unwrap();
    assert_eq!(d.extra.len(), 6);
    assert_eq!(d.extra[1].value, -1.0);
    assert_eq!(d.dialect, sphysics::fortran::ld_write::Dialect::Legacy);
    assert_eq!(d.dim(), sphysics::io::Dim::Three);
    assert_eq!((d.np, d.nb, d.nbf), (29814, 13987, 13987));
    assert_eq!(d.to_text(), std::fs::read_to_string(&p).unwrap());
}

#[test]
fn user_input_files_round_trip_by_value() {
    use sphysics::io::paddle::PaddleMotion;
    use sphysics::io::wedge::WedgeMotion;
    let root = common::fixtures();
    let p = root.join("sphysics2d/Case7/case/FocusWavePaddle.dat");
    let a = PaddleMotion::read(&p).unwrap();
    assert_eq!(a.t.len(), 20000);
    let b = PaddleMotion::parse(&p, &a.to_text()).unwrap();
    assert_eq!(a, b);
    let w = root.join("sphysics2d/Case4/case/Benchmark_4_run30.txt");
    let a = WedgeMotion::read(&w).unwrap();
    assert_eq!(a.t.len(), 601);
    assert_eq!(WedgeMotion::parse(&w, &a.to_text()).unwrap(), a);
}
