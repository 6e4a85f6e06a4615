//! Shared helpers for integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// `../shared/fixtures`, which CI provides beside the clone. Panics with a clear message when
/// it is missing: these tests must not pass vacuously.
pub fn fixtures() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/fixtures");
    assert!(
        p.is_dir(),
        "fixtures not found at {} (the tests need ../shared beside the checkout)",
        p.display()
    );
    p
}

/// Every file under `dir`, recursively, sorted.
pub fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The first differing line of two texts, for failure messages.
pub fn first_diff(a: &str, b: &str) -> String {
    for (k, (x, y)) in a.split('\n').zip(b.split('\n')).enumerate() {
        if x != y {
            return format!("line {}:\n  fortran: {:?}\n  ours:    {:?}", k + 1, x, y);
        }
    }
    format!(
        "lengths differ: {} vs {} bytes ({} vs {} lines)",
        a.len(),
        b.len(),
        a.split('\n').count(),
        b.split('\n').count()
    )
}

/// Parses `case_file` with the `dim` question flow and generates it into a fresh temporary
/// folder named after `tag`; returns the generator's result and the folder.
pub fn generate_into(
    case_file: &Path,
    dim: sphysics::io::Dim,
    tag: &str,
) -> (sphysics::gen::Generated, PathBuf) {
    let opts = sphysics::case::parse::ParseOptions {
        dim,
        ..Default::default()
    };
    let case = sphysics::case::Case::read(case_file, &opts).unwrap_or_else(|e| panic!("{e}"));
    let g = sphysics::gen::generate(&case).unwrap_or_else(|e| panic!("{e}"));
    let dir = std::env::temp_dir().join(format!("sphysics_{tag}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    g.write(&dir).unwrap();
    sphysics::app::generate::motion_files(&case, &dir).unwrap_or_else(|e| panic!("{e}"));
    (g, dir)
}

/// The fixture case 1 early, generated into a fresh temporary folder named after `tag`.
pub fn case1_early(tag: &str) -> PathBuf {
    let f = fixtures().join("sphysics2d/Case1/case/Case1_early.txt");
    generate_into(&f, sphysics::io::Dim::Two, tag).1
}

/// The error a run of `dir` with default options must end in.
pub fn run_error(dir: &Path) -> String {
    sphysics::solver::run::run(&sphysics::solver::run::RunOptions {
        dir: dir.to_path_buf(),
        ..Default::default()
    })
    .expect_err("the run must fail")
    .to_string()
}

/// Case 1 early with `edit` applied to its INDAT: the run's error, and whether it took a step
/// (wrote PART_0001) before failing. The folder is removed.
pub fn indat_run_error(
    tag: &str,
    edit: impl Fn(&mut sphysics::io::indat::Indat),
) -> (String, bool) {
    let dir = case1_early(tag);
    let mut d = sphysics::io::indat::Indat::read(&dir.join("INDAT")).unwrap();
    edit(&mut d);
    d.write(&dir.join("INDAT")).unwrap();
    let e = run_error(&dir);
    let stepped = dir.join("PART_0001").exists();
    let _ = std::fs::remove_dir_all(&dir);
    (e, stepped)
}

/// The fluid front: the 99.5th percentile of `xs`.
pub fn front(xs: &[f64]) -> f64 {
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * 0.995) as usize]
}

/// SPHysicsgen's boundary-pressure correction reaches only the wall particles inside the last
/// fill box, so in a tank the outer DBC layers would start at ρ0 and the fluid would fall into
/// that pressure hole. This corrects every wall particle of `dir/IPART` below the top fluid
/// layer (the generator's hydrostatic reference) to the hydrostatic density, scaling its mass
/// with its density as the generator does.
pub fn hydrostatic_walls(dir: &Path, g: &sphysics::gen::Generated, dim: sphysics::io::Dim) {
    use sphysics::io::part::Particles;
    let d = &g.indat;
    let nb = d.nb as usize;
    let ip = &g.particles;
    let mut start = Particles::read(&dir.join("IPART"), Some(dim)).unwrap();
    let (b, gamma, rho0) = (f64::from(d.b), f64::from(d.gamma), f64::from(d.rho0));
    let fill_top = ((nb..ip.len()).map(|i| ip.z[i]).fold(f64::MIN, f64::max) * 1e6).round() / 1e6;
    for i in 0..nb {
        if start.z[i] < fill_top {
            let rho = rho0 * (1.0 + rho0 * 9.81 * (fill_top - start.z[i]) / b).powf(1.0 / gamma);
            start.m[i] *= rho / start.rho[i];
            start.rho[i] = rho;
            start.p[i] = b * ((rho / rho0).powf(gamma) - 1.0);
        }
    }
    start.write(&dir.join("IPART")).unwrap();
}

/// A state of fluid particles only (no boundary), at rest in the rates, with sound speed `c`,
/// zero thermal energy and zero SPS stress, for tests that drive the pair pass directly.
pub fn fluid_state<const D: usize>(
    x: Vec<nalgebra::SVector<f64, D>>,
    v: Vec<nalgebra::SVector<f64, D>>,
    rho: Vec<f64>,
    m: Vec<f64>,
    p: Vec<f64>,
    c: f64,
) -> sphysics::solver::State<D> {
    let mut s = sphysics::solver::State::new(0, 0, x, v, rho, m);
    s.p = p;
    s.c.fill(c);
    s
}
