//! Invariants of the solver's building blocks (issue 4): momentum conservation of the pair
//! pass in a fully periodic box without gravity or walls (with the ordinary, the Parshikov and
//! the Vila pair terms; the last also its mass), and the vorticity of a solid-body rotation. (Kernel integrals are unit tests in `src/solver/kernel.rs`.)

mod common;

use nalgebra::SVector;
use sphysics::solver::correction::NoCorrection;
use sphysics::solver::forces::{pass, vorticity, PassConsts};
use sphysics::solver::kernel::{CubicSpline, Kernel, Wendland};
use sphysics::solver::neighbours::{build, Periodic};
use sphysics::solver::riemann::{Parshikov, RiemannConsts, Vila};
use sphysics::solver::viscosity::{Artificial, Laminar};
use sphysics::solver::State;

/// A jittered lattice of n×n fluid particles in a periodic [0, L)² box.
fn periodic_state(n: usize, dx: f64, seed: u64) -> State<2> {
    let mut rng = seed;
    let mut next = || {
        rng = rng
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((rng >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    let mut x = Vec::new();
    let mut v = Vec::new();
    for i in 0..n {
        for k in 0..n {
            x.push(SVector::<f64, 2>::new(
                (i as f64 + 0.5 + 0.2 * next()) * dx,
                (k as f64 + 0.5 + 0.2 * next()) * dx,
            ));
            v.push(SVector::<f64, 2>::new(0.3 * next(), 0.3 * next()));
        }
    }
    let np = x.len();
    let rho: Vec<f64> = (0..np).map(|_| 1000.0 * (1.0 + 0.01 * next())).collect();
    let m = vec![1000.0 * dx * dx; np];
    let p: Vec<f64> = rho
        .iter()
        .map(|r| 1e4 * ((r / 1000.0f64).powi(7) - 1.0))
        .collect();
    common::fluid_state(x, v, rho, m, p, 20.0)
}

/// Total linear momentum Σ m v.
fn momentum(s: &State<2>) -> SVector<f64, 2> {
    s.v.iter()
        .zip(&s.m)
        .fold(SVector::<f64, 2>::zeros(), |acc, (v, m)| acc + *m * v)
}

/// Σ m |v|, the scale momentum drifts are measured against.
fn scale(s: &State<2>) -> f64 {
    s.v.iter().zip(&s.m).map(|(v, m)| m * v.norm()).sum::<f64>()
}

#[test]
fn periodic_box_conserves_momentum_over_1000_steps() {
    let (n, dx) = (24, 0.01);
    let l = n as f64 * dx;
    let h = 1.3 * dx;
    let mut s = periodic_state(n, dx, 7);
    let per = Periodic {
        length: [l, l],
        min: [0.0, 0.0],
    };
    let k = CubicSpline::new(h, 2);
    let visc = Artificial {
        alpha: 0.1,
        h,
        eta2: 0.01 * h * h,
    };
    let pc = PassConsts {
        eps: 0.5,
        smag: 0.0,
        blin: 0.0,
        riemann: Default::default(),
    };
    let p0 = momentum(&s);
    let dt = 1e-5;
    let active = vec![true; s.len()];
    for step in 0..1000 {
        let nl = build(&s.x, &active, 2.0 * h, &per, 0);
        pass::<CubicSpline, NoCorrection, Artificial, sphysics::solver::boundary::Dynamic, 2>(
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
        if step == 0 {
            // One evaluation: the pair forces cancel.
            let f: SVector<f64, 2> = s
                .acc
                .iter()
                .zip(&s.m)
                .fold(SVector::zeros(), |a, (x, m)| a + *m * x);
            let fs: f64 = s.acc.iter().zip(&s.m).map(|(x, m)| m * x.norm()).sum();
            assert!(f.norm() <= 1e-12 * fs, "net force {f:?} vs {fs}");
        }
        for a in 0..s.len() {
            let acc = s.acc[a];
            s.v[a] += dt * acc;
            let xc = s.xcor[a];
            let mut xn = s.x[a] + dt * (s.v[a] + xc);
            for c in 0..2 {
                xn[c] = xn[c].rem_euclid(l);
            }
            s.x[a] = xn;
            s.rho[a] += dt * s.rdot[a];
        }
    }
    let p1 = momentum(&s);
    let rel = (p1 - p0).norm() / scale(&s);
    assert!(rel < 1e-12, "momentum drift {rel:e}: {p0:?} -> {p1:?}");
}

/// A periodic box for the Riemann pair terms: the jittered lattice of [`periodic_state`] with
/// Tait sound speeds, its period, kernel, laminar viscosity and pass constants (B = 1e4, TVD,
/// β = 1.3, XSPH ε = `eps`).
struct RiemannBox {
    s: State<2>,
    per: Periodic<2>,
    k: CubicSpline,
    visc: Laminar,
    pc: PassConsts,
    eta2: f64,
    l: f64,
    h: f64,
    b: f64,
    cs0: f64,
}

fn riemann_box(seed: u64, eps: f64) -> RiemannBox {
    let (n, dx) = (24, 0.01);
    let l = n as f64 * dx;
    let h = 1.3 * dx;
    let mut s = periodic_state(n, dx, seed);
    let b = 1e4;
    let cs0 = (7.0 * b / 1000.0f64).sqrt();
    for a in 0..s.len() {
        let q = s.rho[a] / 1000.0;
        s.c[a] = cs0 * q * q * q;
    }
    let eta2 = 0.01 * h * h;
    RiemannBox {
        s,
        per: Periodic {
            length: [l, l],
            min: [0.0, 0.0],
        },
        k: CubicSpline::new(h, 2),
        visc: Laminar { nu: 1e-6, eta2 },
        pc: PassConsts {
            eps,
            smag: 0.0,
            blin: 0.0,
            riemann: RiemannConsts {
                b,
                rho0: 1000.0,
                gamma: 7,
                cs0,
                tvd: true,
                beta: 1.3,
                tait: true,
            },
        },
        eta2,
        l,
        h,
        b,
        cs0,
    }
}

impl RiemannBox {
    /// One force evaluation with the boundary model `B` (no walls) over fresh lists.
    fn pass<B: sphysics::solver::boundary::Model>(&mut self) {
        let active = vec![true; self.s.len()];
        let nl = build(&self.s.x, &active, 2.0 * self.h, &self.per, 0);
        pass::<CubicSpline, NoCorrection, Laminar, B, 2>(
            &mut self.s,
            &nl,
            &self.k,
            &self.visc,
            &self.per,
            &[],
            &self.pc,
            self.eta2,
            &sphysics::solver::boundary::Walls::default(),
        );
    }

    /// Moves particle `a` by `dx`, wrapped into the box, and sets its p and c from its ρ.
    fn finish(&mut self, a: usize, dx: SVector<f64, 2>) {
        let s = &mut self.s;
        let mut xn = s.x[a] + dx;
        for c in 0..2 {
            xn[c] = xn[c].rem_euclid(self.l);
        }
        s.x[a] = xn;
        let q = s.rho[a] / 1000.0;
        s.p[a] = self.b * (q.powi(7) - 1.0);
        s.c[a] = self.cs0 * q * q * q;
    }
}

/// The Parshikov Riemann pair terms with the MUSCL reconstruction (issue 38): the star state
/// of a pair seen from b is the mirror of the one seen from a (u* → −u*, the same P*, the
/// limiter odd in its arguments), so the pair forces cancel and a periodic box without walls
/// or gravity keeps its momentum.
#[test]
fn parshikov_riemann_pairs_conserve_momentum() {
    let mut bx = riemann_box(11, 0.5);
    let p0 = momentum(&bx.s);
    let dt = 1e-5;
    for step in 0..300 {
        bx.pass::<Parshikov>();
        let s = &bx.s;
        assert_eq!(
            s.grad_rho.len(),
            s.len(),
            "the gradients are kept for MUSCL"
        );
        let f: SVector<f64, 2> = s
            .acc
            .iter()
            .zip(&s.m)
            .fold(SVector::zeros(), |a, (x, m)| a + *m * x);
        let fs: f64 = s.acc.iter().zip(&s.m).map(|(x, m)| m * x.norm()).sum();
        assert!(
            f.norm() <= 1e-12 * fs,
            "step {step}: net force {f:?} vs {fs}"
        );
        for a in 0..bx.s.len() {
            let s = &mut bx.s;
            let acc = s.acc[a];
            s.v[a] += dt * acc;
            let dx = dt * (s.v[a] + s.xcor[a]);
            s.rho[a] += dt * s.rdot[a];
            bx.finish(a, dx);
        }
    }
    let p1 = momentum(&bx.s);
    let rel = (p1 - p0).norm() / scale(&bx.s);
    assert!(rel < 1e-12, "momentum drift {rel:e}: {p0:?} -> {p1:?}");
}

/// Σ over the particles, and Σ of the magnitudes (the scale a sum's cancellation is judged by).
fn net<T: Copy>(v: &[T], f: impl Fn(T) -> SVector<f64, 2>) -> (SVector<f64, 2>, f64) {
    v.iter().fold((SVector::zeros(), 0.0), |(s, m), &x| {
        let y = f(x);
        (s + y, m + y.norm())
    })
}

/// The Vila (conservative) Riemann fluxes (issue 38, docs/solver/riemann.md §3): with gravity
/// off and no walls, every pair's mass and momentum fluxes cancel: Σ d(ωρ)/dt = 0
/// and Σ d(ωρv)/dt = 0 to rounding, at every step of a run of the conserved variables,
/// MUSCL reconstruction included (the HLLC state seen from b is a's mirrored).
#[test]
fn vila_fluxes_conserve_mass_and_momentum() {
    let mut bx = riemann_box(7, 0.0);
    let m_start = bx.s.m.clone();
    let mass0: f64 = bx.s.m.iter().sum();
    let dt = 1e-5;
    for step in 0..200 {
        bx.pass::<Vila>();
        let s = &bx.s;
        assert_eq!(s.wdot.len(), s.len(), "the volume rates are written");
        let (dm, dm_scale) = net(&s.rdot, |r| SVector::<f64, 2>::new(r, 0.0));
        assert!(dm_scale > 0.0, "no mass flux at all");
        assert!(
            dm[0].abs() <= 1e-12 * dm_scale,
            "step {step}: Σ dm/dt {dm:?}"
        );
        let rates: Vec<SVector<f64, 2>> = s.acc.iter().zip(&s.m).map(|(a, m)| *m * a).collect();
        let (f, fs) = net(&rates, |x| x);
        assert!(
            f.norm() <= 1e-12 * fs,
            "step {step}: net force {f:?} vs {fs}"
        );
        // Forward Euler on ω, ωρ, ωρv: the totals of mass and momentum stay put.
        for (a, rate) in rates.iter().enumerate() {
            let s = &mut bx.s;
            let mv = s.m[a] * s.v[a] + dt * rate;
            s.m[a] += dt * s.rdot[a];
            s.vol[a] += dt * s.wdot[a];
            s.v[a] = mv / s.m[a];
            s.rho[a] = s.m[a] / s.vol[a];
            let dx = dt * s.v[a];
            bx.finish(a, dx);
        }
    }
    let s = &bx.s;
    let mass: f64 = s.m.iter().sum();
    assert!((mass - mass0).abs() <= 1e-13 * mass0, "{mass} vs {mass0}");
    // The particle masses did change: mass moved between particles.
    let moved =
        s.m.iter()
            .zip(&m_start)
            .filter(|(m, m0)| (**m - **m0).abs() > 1e-9 * **m0)
            .count();
    assert!(moved > s.len() / 2, "{moved}");
}

#[test]
fn solid_body_rotation_has_vorticity_two_omega() {
    let (n, dx) = (30, 0.01);
    let omega = 2.0;
    let mut s = periodic_state(n, dx, 3);
    let c = SVector::<f64, 2>::new(0.15, 0.15);
    for a in 0..s.len() {
        // Regular lattice (no jitter) for a clean estimate.
        let (i, k) = (a / n, a % n);
        s.x[a] = SVector::<f64, 2>::new((i as f64 + 0.5) * dx, (k as f64 + 0.5) * dx);
        let r = s.x[a] - c;
        // v = Ω × r with Ω along +y in the x–z plane: (u, w) = (Ω z', −Ω x').
        s.v[a] = SVector::<f64, 2>::new(omega * r[1], -omega * r[0]);
        s.rho[a] = 1000.0;
    }
    let h = 1.5 * dx;
    let k = Wendland::new(h, 2);
    let active = vec![true; s.len()];
    let per = Periodic::none();
    let nl = build(&s.x, &active, 2.0 * h, &per, 0);
    let w = vorticity::<Wendland, NoCorrection, 2>(&s, &nl, &k, &per);
    for (a, (x, wa)) in s.x.iter().zip(&w).enumerate() {
        if (x - c).norm() < 0.08 {
            // ∂u/∂z − ∂w/∂x = Ω + Ω, to the accuracy of the plain SPH gradient at h = 1.5 dx.
            assert!(
                (wa - 2.0 * omega).abs() < 0.02 * 2.0 * omega,
                "ω = {wa} at {a}"
            );
        }
    }
}
