//! Numerical gauges (`sphysics::post::probe`): a hydrostatic tank run, synthetic frames with
//! known answers, and located errors on bad gauge files.
//!
//! (a) The 2D tank of `solver_tank.rs` (0.3 m of water, Wendland kernel, dynamic walls) runs to
//!     t = 0.6 s; on the last frame a gauge at x = 0.5, z = 0.1 reads the hydrostatic pressure
//!     ρ0 g (0.305 − 0.1) within 2% and the surface elevation at x = 0.5 is the still-water
//!     level 0.305 within one particle spacing (0.01 m).
//! (b) Regular lattices carrying linear and constant fields: the interpolation is exact for
//!     constants and within 10⁻³ (relative) for linear fields in the interior, for every
//!     kernel, in 2D and 3D; boundary particles are ignored; gauges away from the fluid have no
//!     value; the surface elevation of a flat lattice is its top.
//! (c) Bad gauge files give errors naming the file, line and column.

mod common;

use std::path::{Path, PathBuf};

use sphysics::io::indat::Indat;
use sphysics::io::kinds::Kinds;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::post::probe::{self, Gauge};
use sphysics::solver::run::{run, RunOptions};

fn gauge(name: &str, pos: [f64; 3]) -> Gauge {
    Gauge {
        name: name.into(),
        pos,
    }
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphysics_probe_{tag}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn hydrostatic_tank_gauge_reads_rho_g_depth_and_the_still_surface() {
    let dim = Dim::Two;
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tank_2d.txt");
    let (g, dir) = common::generate_into(&case, dim, "probe_tank");
    let d = Indat::read(&dir.join("INDAT")).unwrap();
    let nb = d.nb as usize;
    common::hydrostatic_walls(&dir, &g, dim);
    let rho0 = f64::from(d.rho0);
    let ip = &g.particles;
    // The still-water surface: half a layer pitch above the top fluid layer.
    let mut levels: Vec<f64> = (nb..ip.len()).map(|i| ip.z[i]).collect();
    levels.sort_by(f64::total_cmp);
    levels.dedup_by(|a, b| (*a - *b).abs() < 1e-7);
    let pitch = levels[1] - levels[0];
    let surface = levels[levels.len() - 1] + pitch / 2.0;
    assert!((surface - 0.305).abs() < 1e-6, "surface {surface}");
    assert!((pitch - 0.01).abs() < 1e-6, "pitch {pitch}");

    let s = run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(0.6),
        ..Default::default()
    })
    .unwrap();
    assert_eq!(s.lost, 0);

    let gauges = [gauge("mid", [0.5, 0.0, 0.1]), gauge("air", [0.5, 0.0, 0.5])];
    let table = probe::probe_run(&dir, &gauges, &[(0.5, 0.0)]).unwrap();
    assert!(table.rows.len() >= 2, "{} frames", table.rows.len());
    let times: Vec<f64> = table.rows.iter().map(|r| r.time.unwrap()).collect();
    assert!(times.windows(2).all(|w| w[0] <= w[1]), "{times:?}");
    let last = table.rows.last().unwrap();
    assert!((last.time.unwrap() - 0.6).abs() < 1e-3, "{times:?}");
    let smp = last.samples[0].expect("the gauge is in the water");
    let want = rho0 * 9.81 * (0.305 - 0.1);
    println!(
        "{}: t = {:.4} s, p = {:.1} Pa (ρ0 g (H − z) = {want:.1}, {:+.2}%), {} neighbours, η = {:?}",
        last.frame,
        last.time.unwrap(),
        smp.p,
        100.0 * (smp.p / want - 1.0),
        smp.neighbours,
        last.eta[0]
    );
    assert!((smp.p / want - 1.0).abs() < 0.02, "p = {} vs {want}", smp.p);
    assert!(smp.u.abs() < 0.05 && smp.w.abs() < 0.05, "{smp:?}");
    assert!((smp.rho / rho0 - 1.0).abs() < 0.01, "{smp:?}");
    assert_eq!(last.samples[1], None, "a gauge in the air has no value");
    let eta = last.eta[0].expect("a surface at x = 0.5");
    assert!((eta - 0.305).abs() < 0.01, "η = {eta}");

    // The table and its plots.
    let csv = table.to_csv();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time,mid_u,mid_w,mid_p,mid_rho,air_u,air_w,air_p,air_rho,eta_x0.5"
    );
    assert_eq!(lines.clone().count(), table.rows.len());
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        assert_eq!(f.len(), 10, "{l}");
        assert_eq!(&f[5..9], ["NaN"; 4], "{l}");
        assert!(f[3].parse::<f64>().unwrap() > 0.0, "{l}");
    }
    let plots = probe::probe_run(&dir, &gauges, &[(0.5, 0.0)])
        .unwrap()
        .write_plots(&dir.join("plots"))
        .unwrap();
    let names: Vec<String> = plots
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "probe_u.svg",
            "probe_w.svg",
            "probe_p.svg",
            "probe_rho.svg",
            "probe_eta.svg"
        ]
    );
    let svg = std::fs::read_to_string(&plots[2]).unwrap();
    for text in [
        "Pressure p at the gauges",
        "time (s)",
        "p (Pa)",
        "mid",
        "air",
    ] {
        assert!(svg.contains(text), "probe_p.svg lacks {text:?}");
    }

    // A folder with INDAT but no frame is an error, not an empty table.
    let empty = temp_dir("noframes");
    std::fs::copy(dir.join("INDAT"), empty.join("INDAT")).unwrap();
    let e = probe::probe_run(&empty, &gauges, &[])
        .unwrap_err()
        .to_string();
    assert!(e.contains("no output frame"), "{e}");
    let _ = std::fs::remove_dir_all(&empty);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A regular lattice of fluid particles at cell centres of spacing `dx` filling
/// [0, lx] × [0, ly] × [0, lz] (y dropped in 2D), with ρ = 1000, m = ρ dx^D and the fields of
/// `f(x, y, z) -> (u, v, w, p)`, after `nb` boundary particles at the centre carrying wild values.
fn lattice(
    dim: Dim,
    dx: f64,
    l: [f64; 3],
    nb: usize,
    f: impl Fn(f64, f64, f64) -> (f64, f64, f64, f64),
) -> (Particles, Kinds) {
    let mut p = Particles::new(dim);
    let three = dim == Dim::Three;
    let rho = 1000.0;
    let m = rho * dx.powi(dim.n() as i32);
    let mut push = |x: f64, y: f64, z: f64, (u, v, w, pr): (f64, f64, f64, f64)| {
        p.x.push(x);
        p.z.push(z);
        if three {
            p.y.push(y);
            p.v.push(v);
        }
        p.u.push(u);
        p.w.push(w);
        p.p.push(pr);
        p.rho.push(rho);
        p.m.push(m);
    };
    for k in 0..nb {
        let c = 0.5 + 0.001 * k as f64;
        push(c * l[0], c * l[1], c * l[2], (1e6, 1e6, 1e6, 1e9));
    }
    let n = |len: f64| (len / dx).round() as usize;
    let ny = if three { n(l[1]) } else { 1 };
    for k in 0..n(l[2]) {
        for j in 0..ny {
            for i in 0..n(l[0]) {
                let x = (i as f64 + 0.5) * dx;
                let y = if three { (j as f64 + 0.5) * dx } else { 0.0 };
                let z = (k as f64 + 0.5) * dx;
                push(x, y, z, f(x, y, z));
            }
        }
    }
    let np = p.len();
    (
        p,
        Kinds {
            nbf: nb,
            nbfm: nb,
            nb,
            np,
        },
    )
}

#[test]
fn lattice_fields_are_reproduced_for_every_kernel() {
    let (a, bx, by, bz) = (1000.0, 300.0, -150.0, -2000.0);
    let linear = |x: f64, y: f64, z: f64| a + bx * x + by * y + bz * z;
    for dim in [Dim::Two, Dim::Three] {
        let three = dim == Dim::Three;
        let (dx, l) = if three {
            (0.02, [0.3, 0.3, 0.3])
        } else {
            (0.01, [1.0, 0.0, 0.5])
        };
        let h = 0.92 * (dim.n() as f64).sqrt() * dx;
        let (p, kinds) = lattice(dim, dx, l, 3, |x, y, z| (0.7, -0.3, 0.2, linear(x, y, z)));
        // Interior points, on and off the lattice (more than 2h from every face).
        let at: Vec<Gauge> = if three {
            vec![
                gauge("c", [0.15, 0.15, 0.15]),
                gauge("off", [0.1234, 0.1711, 0.0987]),
                gauge("node", [0.13, 0.17, 0.21]),
            ]
        } else {
            vec![
                gauge("c", [0.5, 0.0, 0.25]),
                gauge("off", [0.2037, 0.0, 0.1171]),
                gauge("node", [0.755, 0.0, 0.335]),
                gauge("edge", [0.3333, 0.0, 0.4444]),
            ]
        };
        let outside = [
            gauge("far", [l[0] + 1.0, 0.5 * l[1], 0.5 * l[2]]),
            gauge("above", [0.5 * l[0], 0.5 * l[1], l[2] + 2.0 * h + 0.5 * dx]),
        ];
        for kernel in [1, 2, 3, 5] {
            let got = probe::interpolate(&p, &kinds, kernel, h, &at);
            for (g, s) in at.iter().zip(&got) {
                let s = s.unwrap_or_else(|| panic!("{dim} kernel {kernel}: no value at {g:?}"));
                let [x, y, z] = g.pos;
                let want = linear(x, if three { y } else { 0.0 }, z);
                let rel = (s.p - want).abs() / want.abs();
                println!("{dim} kernel {kernel} {}: p = {:.6} vs {want:.6} (rel {rel:.1e}), {} neighbours", g.name, s.p, s.neighbours);
                assert!(
                    rel < 1e-3,
                    "{dim} kernel {kernel} {g:?}: p {} vs {want}",
                    s.p
                );
                // Constants are exact (to rounding).
                assert!((s.u - 0.7).abs() < 1e-12, "{s:?}");
                assert!((s.w - 0.2).abs() < 1e-12, "{s:?}");
                assert!((s.rho - 1000.0).abs() < 1e-9, "{s:?}");
                let v = if three { -0.3 } else { 0.0 };
                assert!((s.v - v).abs() < 1e-12, "{s:?}");
                assert!(s.neighbours > 4, "{s:?}");
            }
            let none = probe::interpolate(&p, &kinds, kernel, h, &outside);
            assert_eq!(none, vec![None, None], "{dim} kernel {kernel}");
            // The flat top of the lattice is its surface: within a tenth of the spacing.
            let eta = probe::surface_elevation(&p, &kinds, kernel, h, 0.37 * l[0], 0.41 * l[1])
                .unwrap_or_else(|| panic!("{dim} kernel {kernel}: no surface"));
            println!("{dim} kernel {kernel}: η = {eta:.6} (top {})", l[2]);
            assert!(
                (eta - l[2]).abs() < 0.1 * dx,
                "{dim} kernel {kernel}: η = {eta}"
            );
            // Beside the lattice there is no surface.
            assert_eq!(
                probe::surface_elevation(&p, &kinds, kernel, h, l[0] + 1.0, 0.5 * l[1]),
                None
            );
        }
    }
}

#[test]
fn surface_scan_finds_a_detached_layer_above_a_gap() {
    // Two slabs with a gap of 10 h between them: the scan jumps the gap and reports the top
    // of the upper slab; without it, the top of the lower one.
    let dx = 0.01;
    let h = 0.92 * 2f64.sqrt() * dx;
    let (mut p, mut kinds) = lattice(Dim::Two, dx, [1.0, 0.0, 0.2], 0, |_, _, _| {
        (0.0, 0.0, 0.0, 0.0)
    });
    let lower = p.clone();
    let lower_kinds = kinds;
    let gap = 10.0 * h;
    let (upper, _) = lattice(Dim::Two, dx, [1.0, 0.0, 0.1], 0, |_, _, _| {
        (0.0, 0.0, 0.0, 0.0)
    });
    for i in 0..upper.len() {
        p.x.push(upper.x[i]);
        p.z.push(upper.z[i] + 0.2 + gap);
        p.u.push(0.0);
        p.w.push(0.0);
        p.p.push(0.0);
        p.rho.push(upper.rho[i]);
        p.m.push(upper.m[i]);
    }
    kinds.np = p.len();
    let eta = probe::surface_elevation(&p, &kinds, 5, h, 0.5, 0.0).unwrap();
    assert!((eta - (0.3 + gap)).abs() < 0.1 * dx, "η = {eta}");
    let eta = probe::surface_elevation(&lower, &lower_kinds, 5, h, 0.5, 0.0).unwrap();
    assert!((eta - 0.2).abs() < 0.1 * dx, "η = {eta}");
}

#[test]
fn bad_gauge_files_give_located_errors() {
    let dir = temp_dir("points");
    let path = dir.join("gauges.txt");
    let cases = [
        (
            "# x z\nA 0.5 0.1\nB 0.5 zz\n",
            ":3:7: gauge 'B' z: expected a finite number, found 'zz'",
        ),
        (
            "0.5 0.1\n\n0.5 0.1 0.2 0.3\n",
            ":3:13: gauge 2 coordinates: expected 2 values",
        ),
        (
            "0.5 0.1\n0.5 0.1 0.2\n",
            ":2:1: gauge 2 coordinates: expected 2 values like the gauge on line 1",
        ),
        (
            "P1 0.5 0.1\nP1 0.6 0.1\n",
            ":2:1: gauge 'P1' name: expected a name not used before (line 1 has it)",
        ),
        (
            "name_only\n",
            ":1:1: gauge 'name_only' coordinates: expected 2 values",
        ),
        ("# nothing\n\n", ": gauges: expected at least one line"),
    ];
    for (text, want) in cases {
        std::fs::write(&path, text).unwrap();
        let e = probe::read_points(&path).unwrap_err().to_string();
        let expected = format!("{}{want}", path.display());
        assert!(
            e.starts_with(&expected),
            "{text:?}:\n  got  {e}\n  want {expected}…"
        );
    }
    std::fs::write(&path, "A 0.5 0.1  # comment\n0.6,0.2\n").unwrap();
    let g = probe::read_points(&path).unwrap();
    assert_eq!(
        g,
        [gauge("A", [0.5, 0.0, 0.1]), gauge("g2", [0.6, 0.0, 0.2])]
    );
    let missing = dir.join("missing.txt");
    let e = probe::read_points(&missing).unwrap_err().to_string();
    assert!(e.starts_with(&missing.display().to_string()), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
