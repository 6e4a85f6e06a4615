//! The rough-channel model (issue 5), first acceptance points: the mixing-length SPS stress of
//! the implementation, from one force evaluation on a lattice with a prescribed log-law
//! velocity, equals ρ l² (dU/dz)² with l = κ z √(1 − z/H) in the middle zone: within 1% from
//! mid-depth up, and near the bed off by the log profile's curvature over the kernel, which
//! scales as (h/z)² (6% at z = 3.3h). And how much of the fluid's SPS stress the pair term
//! passes to a dynamic-boundary bed.

mod common;

use nalgebra::SVector;
use sphysics::rough::mixing::{MixingLength, KAPPA};
use sphysics::solver::correction::Kgc;
use sphysics::solver::forces::{kgc_matrices, pass, PassConsts};
use sphysics::solver::kernel::{CubicSpline, Kernel};
use sphysics::solver::neighbours::{build, Periodic};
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
        riemann: Default::default(),
    };
    let active = vec![true; np];
    let nl = build(&s.x, &active, 2.0 * h, &per, 0);
    // With the kernel-gradient correction the SPH gradient of a linear field is exact, so
    // what remains is the closure and the profile's curvature over the kernel.
    let kgc = kgc_matrices(&s, &nl, &k, &per);
    pass::<CubicSpline, Kgc, LaminarMixingSps, sphysics::solver::boundary::Dynamic, 3>(
        &mut s,
        &nl,
        &k,
        &visc,
        &per,
        &kgc,
        &pc,
        0.01 * h * h,
        &sphysics::solver::boundary::Walls::default(),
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

/// How much of the fluid's SPS stress a dynamic-boundary bed receives through the pair term
/// m_b (τ_a/ρ_a² + τ_b/ρ_b²) ∇_a W (SPHysics' form, ours for the stock and the mixing-length
/// SPS). A uniform shear stress τ_xz sits on a periodic lattice above a bed of boundary
/// particles (four layers, a full kernel support), the condition-3 coarse spacing, the
/// Wendland kernel at h = 1.5 dx, every velocity and pressure zero, so the pass's acceleration
/// is the stress term alone; the bed's x force is Σ_bed m_b a_b. When the bed carries the
/// fluid's stress and mass (the lattice continued) it receives τ_xz · area, to the lattice
/// sum's accuracy. The solver gives boundary particles no stress (`finish` writes τ = 0 for
/// them), so the pairs pass half of that; the generator gives them half the fluid's mass, so
/// a shipped flume bed receives a quarter of the first layers' stress. That is the lattice
/// estimate and frame measurement of compat/flume/REPORT.md ("Why the DBC bed receives less
/// than the one-column model's datum stress"), held here as a test
/// that fails if the boundary's stress or the pair form changes; with full-mass DBC
/// particles (compat/flume/full_mass_bed.py) the bed receives half.
#[test]
fn stress_free_dbc_bed_receives_half_the_traction_times_its_mass_ratio() {
    use sphysics::solver::correction::NoCorrection;
    use sphysics::solver::kernel::Wendland;
    use sphysics::solver::viscosity::LaminarSps;
    let dx = 0.007;
    let h = 1.5 * dx;
    let (nx, ny, nbed, nfluid) = (6usize, 6usize, 4usize, 16usize);
    let rho0 = 1000.0;
    let m = rho0 * dx * dx * dx;
    let tau_xz = 0.7; // Pa: condition 3's τ_b = ρ g S0 H ≈ 2.1 Pa at the bed, a third of it
    let bed_force = |tau_bed: bool, bed_mass: f64| -> f64 {
        let mut x = Vec::new();
        for layer in 0..nbed + nfluid {
            // Bed layers first (boundary particles are 0..nb), z = −3 dx … 0, fluid above.
            let z = (layer as f64 - (nbed as f64 - 1.0)) * dx;
            for i in 0..nx {
                for j in 0..ny {
                    x.push(SVector::<f64, 3>::new(
                        (i as f64 + 0.5) * dx,
                        (j as f64 + 0.5) * dx,
                        z,
                    ));
                }
            }
        }
        let np = x.len();
        let nb = nbed * nx * ny;
        let mut mass = vec![m; np];
        mass[..nb].fill(bed_mass);
        let mut s = sphysics::solver::State::new(
            nb,
            nb,
            x,
            vec![SVector::zeros(); np],
            vec![rho0; np],
            mass,
        );
        s.c.fill(10.0);
        for a in 0..np {
            if a >= nb || tau_bed {
                // τ/ρ², the form the state holds.
                s.tau[a][(0, 2)] = tau_xz / (rho0 * rho0);
                s.tau[a][(2, 0)] = tau_xz / (rho0 * rho0);
            }
        }
        let per = Periodic {
            length: [nx as f64 * dx, ny as f64 * dx, 0.0],
            min: [0.0, 0.0, 0.0],
        };
        let k = Wendland::new(h, 3);
        let visc = LaminarSps {
            laminar: Laminar {
                nu: 0.0,
                eta2: 0.01 * h * h,
            },
        };
        let pc = PassConsts {
            eps: 0.0,
            smag: 0.0,
            blin: 0.0,
            riemann: Default::default(),
        };
        let active = vec![true; np];
        // The solver's lists: no pairs of two boundary particles.
        let nl = build(&s.x, &active, 2.0 * h, &per, nb);
        pass::<Wendland, NoCorrection, LaminarSps, sphysics::solver::boundary::Dynamic, 3>(
            &mut s,
            &nl,
            &k,
            &visc,
            &per,
            &[],
            &pc,
            0.01 * h * h,
            &sphysics::solver::boundary::Walls::default(),
        );
        (0..nb).map(|b| s.m[b] * s.acc[b][0]).sum()
    };
    let area = (nx * ny) as f64 * dx * dx;
    let traction = tau_xz * area;
    let continued = bed_force(true, m);
    let solver = bed_force(false, m);
    let shipped = bed_force(false, 0.5 * m);
    println!(
        "bed force / (τ area): lattice continued {:.4}, stress-free bed {:.4}, \
         stress-free half-mass bed {:.4}",
        continued / traction,
        solver / traction,
        shipped / traction
    );
    assert!(
        (continued / traction - 1.0).abs() < 0.02,
        "a bed carrying the fluid's stress receives {continued} N, τ·area = {traction} N"
    );
    assert!(
        (solver / continued - 0.5).abs() < 1e-9,
        "{solver} / {continued}"
    );
    assert!(
        (shipped / continued - 0.25).abs() < 1e-9,
        "{shipped} / {continued}"
    );
}
