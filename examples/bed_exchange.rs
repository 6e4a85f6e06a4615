//! How much of the first fluid layers' SPS stress a flume's DBC bed receives, in chosen PART
//! frames of a run (Wendland kernel cases):
//! `cargo run --release --example bed_exchange -- DIR PART_0001 PART_0075 ...`.
//!
//! The boundary particles store no SPS stress, so a fluid–bed pair passes m_a m_b (τ_a/ρ_a²)·∇W
//! only. Per fluid particle a this prints the bed weight w_a = Σ_b (m_b/ρ_a)(−∂W_ab/∂z) over
//! the bed particles (the factor that turns the particle's τ_xz into a force per unit of its
//! volume), with the bed's real masses and with full fluid masses, by layer; and the bed's
//! SPS force rebuilt from the frame's per-particle stress, −Σ_a Σ_b m_a m_b (τ_a/ρ_a²)_xj
//! ∂W_ab/∂x_j (≈ Σ_a V_a τ_a,xz w_a), beside the one the solver's pair loop gives
//! ([`sphysics::rough::frame::boundary_force_split`]). SPHysicsgen gives DBC particles half a
//! fluid particle's mass (docs/generator.md §5), and the flume keeps that convention.
use nalgebra::SVector;
use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::rough::frame::SavedFrame;
use sphysics::solver::kernel::{Kernel, Wendland};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().ok_or("usage: DIR FRAME...")?);
    let d = Indat::read(&dir.join("INDAT"))?;
    let rough = d
        .rough_channel(&dir.join("INDAT"))?
        .ok_or("not a rough flume case")?;
    if d.i_kernel != 5 {
        return Err(format!(
            "the case's kernel is {}, this example sums the Wendland (5)",
            d.i_kernel
        )
        .into());
    }
    let (dx, width) = (d.dx as f64, rough.width);
    // As `sphysics stats` normalises: ρ0 g (H − h_d) S0.
    let tau_b = rough.tau_b(f64::from(d.rho0));
    let kernel = Wendland::new(d.h as f64, 3);
    let support2 = kernel.support2();
    println!(
        "frame layer n mean_z/dx w_real w_full tau_xz/tau_b (1/m for w) | bed_sps: rebuilt, solver (N) | bed area (m2)"
    );
    for f in args {
        let parts = Particles::read(&dir.join(&f), Some(Dim::Three))?;
        let frame = SavedFrame::<3>::new(&d, &dir, &parts)?;
        let snap = frame.stress_snapshot();
        let s = &snap.state;
        let nb = s.nb;
        // The periodic length: the bed columns sit at (i + ½) dx.
        let length = s.x[..nb].iter().map(|x| x[0]).fold(0.0_f64, f64::max) + 0.5 * dx;
        let bed: Vec<usize> = (0..nb)
            .filter(|&b| s.x[b][1] >= 0.5 * dx && s.x[b][1] <= width - 0.5 * dx)
            .collect();
        let fluid_mass = s.m[nb..].iter().sum::<f64>() / (s.len() - nb) as f64;
        // Layers 1 and 2 (z within ±dx/2 of dx and 2dx).
        let mut acc = [[0.0_f64; 5]; 2];
        let mut rebuilt = 0.0;
        for a in nb..s.len() {
            let xa: SVector<f64, 3> = s.x[a];
            if xa[2] > 3.0 * dx {
                continue;
            }
            let (mut w_real, mut w_full, mut fx) = (0.0, 0.0, 0.0);
            let t = snap.tau[a] / s.rho[a];
            for &b in &bed {
                let mut r = xa - s.x[b];
                r[0] -= length * (r[0] / length).round();
                let r2 = r.norm_squared();
                if r2 >= support2 || r2 == 0.0 {
                    continue;
                }
                // ∇_a W = F(r) r; the bed below gives a negative ∂W/∂z_a.
                let grad = r * kernel.f(r2.sqrt());
                w_real -= s.m[b] / s.rho[a] * grad[2];
                w_full -= fluid_mass / s.rho[a] * grad[2];
                // The x force on the bed from a's stress: minus the pair's force on a,
                // m_a m_b (τ_a/ρ_a²)_xj ∂W/∂x_j.
                fx -= s.m[a] * s.m[b] * (t.row(0) * grad)[0];
            }
            let tau_xz = s.rho[a] * snap.tau[a][(0, 2)];
            rebuilt += fx;
            let layer = (xa[2] / dx).round() as i64;
            if (1..=2).contains(&layer) {
                let e = &mut acc[(layer - 1) as usize];
                e[0] += 1.0;
                e[1] += xa[2] / dx;
                e[2] += w_real;
                e[3] += w_full;
                e[4] += tau_xz / tau_b;
            }
        }
        let (split, _) = frame.force_split(&[])?.ok_or("not a rough flume case")?;
        let area = length * (width - dx);
        for (k, e) in acc.iter().enumerate() {
            let n = e[0].max(1.0);
            println!(
                "{f} {} {} {:.3} {:.4} {:.4} {:.4} | {:.5e} {:.5e} | {:.4} (L {length:.4} m)",
                k + 1,
                e[0],
                e[1] / n,
                e[2] / n,
                e[3] / n,
                e[4] / n,
                rebuilt,
                split.bed[2],
                area
            );
        }
    }
    Ok(())
}
