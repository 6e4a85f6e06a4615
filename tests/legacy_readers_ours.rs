//! Legacy post-processing compatibility of our outputs: the files of a short 2D run (legacy
//! case 1) and a short 3D run (`tests/tank_3d.txt`) pass the strict emulations of PART2VTU's
//! fixed-format read and MATLAB's `load` and `textread`, and `numpy.loadtxt`
//! (`tests/common/legacy/mod.rs` describes the readers).

mod common;
#[path = "common/legacy/mod.rs"]
mod legacy;

use legacy::folders::{check_folder, FolderReport};
use legacy::numpy::{run_python, to_json};
use legacy::readers::{indat_records, read_fixed};
use sphysics::io::indat::Indat;
use sphysics::io::Dim;
use sphysics::solver::run::{run, RunOptions};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// One of our runs, generated and run into a temporary folder.
struct OurRun {
    dir: PathBuf,
    dim: Dim,
    g: sphysics::gen::Generated,
    /// INDAT as the generator wrote it (matlabin goes with it; `out` is edited afterwards).
    gen_indat: PathBuf,
}

/// Generates `case`, sets INDAT's `out`, runs to `tmax`.
fn our_run(case: &Path, dim: Dim, tag: &str, out: f32, tmax: f64) -> OurRun {
    let (g, dir) = common::generate_into(case, dim, tag);
    let gen_indat = dir.join("INDAT.gen");
    std::fs::copy(dir.join("INDAT"), &gen_indat).unwrap();
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.out = out;
    d.write(&dir.join("INDAT")).unwrap();
    run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(tmax),
        ..Default::default()
    })
    .unwrap();
    OurRun {
        dir,
        dim,
        g,
        gen_indat,
    }
}

/// The 2D run (legacy case 1), made once per test binary.
fn run_2d() -> &'static OurRun {
    static R: OnceLock<OurRun> = OnceLock::new();
    R.get_or_init(|| {
        let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case1.txt");
        // dt ≈ 1.7e-4: about 15 steps, a PART every ~3 steps.
        our_run(&case, Dim::Two, "legacy_readers_2d", 0.0005, 0.0025)
    })
}

/// The 3D run (`tests/tank_3d.txt`), made once per test binary.
fn run_3d() -> &'static OurRun {
    static R: OnceLock<OurRun> = OnceLock::new();
    R.get_or_init(|| {
        let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tank_3d.txt");
        our_run(&case, Dim::Three, "legacy_readers_3d", 0.0005, 0.002)
    })
}

/// All legacy readers over one of our runs; returns the report.
fn check_our_run(r: &OurRun) -> FolderReport {
    let rep = check_folder(&r.dir, Some(&r.gen_indat), r.dim, true);
    // The edited INDAT is read the same way and differs only in `out`.
    let edited = std::fs::read_to_string(r.dir.join("INDAT")).unwrap();
    let e = indat_records(&edited, r.dim).unwrap_or_else(|e| panic!("edited INDAT: {e}"));
    let (_, gi) = rep.indat.as_ref().unwrap();
    assert_eq!(
        (e.np, e.nb, e.nbf, e.dx, e.dz),
        (gi.np, gi.nb, gi.nbf, gi.dx, gi.dz)
    );
    // INDAT records 22–28 say what the generator made.
    let d = &r.g.indat;
    let close = |a: f64, b: f64, rel: f64| (a - b).abs() <= rel * b.abs();
    assert!(close(gi.dx, d.dx, 5e-8) && close(gi.dy, d.dy, 5e-8) && close(gi.dz, d.dz, 5e-8));
    assert!(close(gi.h, f64::from(d.h), 1e-7), "h {} vs {}", gi.h, d.h);
    assert_eq!(
        (gi.np, gi.nb, gi.nbf),
        (i64::from(d.np), i64::from(d.nb), i64::from(d.nbf))
    );
    assert_eq!(gi.np as usize, r.g.particles.len());
    if r.dim == Dim::Two {
        assert_eq!(gi.dy, 0.0);
    }
    // IPART holds the generated particles, each value rounded to nearest in 8 digits.
    let text = std::fs::read_to_string(r.dir.join("IPART")).unwrap();
    let n = r.dim.n() * 2 + 3;
    let rows = read_fixed(&text, n).unwrap();
    let cols = r.g.particles.columns();
    assert_eq!(cols.len(), n);
    for (i, row) in rows.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            let x = cols[j][i];
            let ulp = if x == 0.0 {
                0.0
            } else {
                10f64.powi(x.abs().log10().floor() as i32 + 1 - 8)
            };
            assert!(
                (v - x).abs() <= 0.5 * ulp * (1.0 + 1e-9) + 1e-300,
                "IPART line {} field {}: {v} is not {x} rounded to 8 digits",
                i + 1,
                j + 1
            );
        }
    }
    assert!(
        rep.parts >= 3,
        "{}: only {} PART files",
        r.dir.display(),
        rep.parts
    );
    assert!(
        rep.tables.iter().any(|t| t.path.ends_with("EPART")),
        "no EPART"
    );
    rep
}

#[test]
fn our_2d_outputs_pass_the_legacy_readers() {
    let r = run_2d();
    let rep = check_our_run(r);
    println!(
        "2D: {} PART files + IPART + EPART, np = {}",
        rep.parts,
        rep.indat.as_ref().unwrap().1.np
    );
}

#[test]
fn our_3d_outputs_pass_the_legacy_readers() {
    let r = run_3d();
    let rep = check_our_run(r);
    println!(
        "3D: {} PART files + IPART + EPART, np = {}",
        rep.parts,
        rep.indat.as_ref().unwrap().1.np
    );
}

#[test]
fn numpy_reads_our_outputs() {
    let mut reports = Vec::new();
    let mut ind = Vec::new();
    for r in [run_2d(), run_3d()] {
        let rep = check_folder(&r.dir, Some(&r.gen_indat), r.dim, true);
        // Expected INDAT 22–28 from the generator itself, not from any text reader.
        let d = &r.g.indat;
        let want = serde_json::json!({"dx": d.dx, "dy": d.dy, "dz": d.dz, "h": f64::from(d.h),
            "np": d.np, "nb": d.nb, "nbf": d.nbf});
        ind.push((r.dir.join("INDAT"), want.clone()));
        ind.push((r.gen_indat.clone(), want));
        reports.push(rep);
    }
    let refs: Vec<&FolderReport> = reports.iter().collect();
    run_python(&to_json(&refs, &ind), "ours");
}
