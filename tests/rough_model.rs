//! The rough-channel model (issue 5), first acceptance points: the mixing-length SPS stress of
//! the implementation, from one force evaluation on a lattice with a prescribed log-law
//! velocity, equals ρ l² (dU/dz)² with l = κ z √(1 − z/H) in the middle zone: within 1% from
//! mid-depth up, and near the bed off by the log profile's curvature over the kernel, which
//! scales as (h/z)² (6% at z = 3.3h).

mod common;

use nalgebra::SVector;
use sphysics::solver::correction::Kgc;
use sphysics::solver::forces::{kgc_matrices, pass, PassConsts};
use sphysics::solver::kernel::{CubicSpline, Kernel};
use sphysics::solver::neighbours::{build, Periodic};
use sphysics::solver::rough::{MixingLength, KAPPA};
use sphysics::solver::viscosity::{Laminar, LaminarMixingSps};

#[test]
fn mixing_length_sps_stress_on_a_log_law_is_rho_l2_shear2() {
    // Condition 1 of the paper: H = 44 mm, u* = 0.039 m/s, k_s = 35 mm, its dx = 1.5 mm,
    // h = 1.5 dx, cubic spline.
    let (dx, depth, ustar, ks) = (0.0015, 0.044, 0.039, 0.035);
    let h = 1.5 * dx;
    let (nx, ny) = (8usize, 8usize);
    let (lx, ly) = (nx as f64 * dx, ny as f64 * dx);
    // Periodic in x and y (a strip of the middle zone: the walls are far, B = 1 m); layers
    // from z = dx to z = H − dx.
    let nz = (depth / dx).round() as usize - 1;
    let u_of = |z: f64| ustar / KAPPA * (30.0 * z / ks).ln();
    let mut x = Vec::new();
    let mut v = Vec::new();
    for i in 0..nx {
        for j in 0..ny {
            for k in 1..=nz {
                let z = k as f64 * dx;
                x.push(SVector::<f64, 3>::new(
                    (i as f64 + 0.5) * dx,
                    0.5 + (j as f64 + 0.5) * dx,
                    z,
                ));
                v.push(SVector::<f64, 3>::new(u_of(z), 0.0, 0.0));
            }
        }
    }
    let np = x.len();
    let rho0 = 1000.0;
    let m = rho0 * dx * dx * dx;
    let mut s = common::fluid_state::<3>(x, v, vec![rho0; np], vec![m; np], vec![0.0; np], 20.0);
    let per = Periodic {
        length: [lx, ly, 0.0],
        min: [0.0, 0.5, 0.0],
    };
    let k = CubicSpline::new(h, 3);
    let visc = LaminarMixingSps {
        laminar: Laminar {
            nu: 1e-6,
            eta2: 0.01 * h * h,
        },
        lengths: MixingLength::new(depth, 1.0),
        z_bed: 0.0,
        y_wall: 0.0,
        blin: 2.0 / 3.0 * 0.0066 * dx * dx / 3.0,
    };
    let pc = PassConsts {
        eps: 0.5,
        smag: 0.0,
        blin: 0.0,
    };
    let active = vec![true; np];
    let nl = build(&s.x, &active, 2.0 * h, &per, 0);
    // With the kernel-gradient correction the SPH gradient of a linear field is exact, so
    // what remains is the closure and the profile's curvature over the kernel.
    let kgc = kgc_matrices(&s, &nl, &k, &per);
    pass::<CubicSpline, Kgc, LaminarMixingSps, 3>(
        &mut s,
        &nl,
        &k,
        &visc,
        &per,
        &kgc,
        &pc,
        0.01 * h * h,
    );
    // Particles with a full kernel support (more than 2h from the top and bottom layers).
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for a in 0..np {
        let z = s.x[a][2];
        if z < dx + 2.0 * h + 1e-9 || z > nz as f64 * dx - 2.0 * h - 1e-9 {
            continue;
        }
        let l = KAPPA * z * (1.0 - z / depth).sqrt();
        let dudz = ustar / (KAPPA * z);
        let want = rho0 * l * l * dudz * dudz;
        // tau holds τ/ρ²: τ_xz = ρ² · tau.
        let got = rho0 * rho0 * s.tau[a][(0, 2)];
        let err = got / want - 1.0;
        // The log profile's curvature over the kernel adds (h/z)²·c to the SPH gradient with
        // the corrected kernel (c ≈ 0.33 per gradient, doubled in the stress); from mid-depth
        // up that is below 1%, and it is what a 1.5 mm lattice gives near the bed.
        let c = err * (z / h).powi(2);
        assert!((0.5..0.8).contains(&c), "z = {z}: error {err} = {c}·(h/z)²");
        if z >= 0.5 * depth {
            worst = worst.max(err.abs());
        }
        checked += 1;
        // The other shear components vanish; |τ_xy| is round-off.
        assert!(s.tau[a][(0, 1)].abs() * rho0 * rho0 < 1e-9 * want);
    }
    assert!(checked >= 20 * nx * ny, "{checked} particles checked");
    assert!(
        worst > 0.0 && worst < 0.01,
        "worst relative error above mid-depth {worst}"
    );
    println!("{checked} particles, worst relative error of τ_xz above mid-depth {worst:.2e}");
}
