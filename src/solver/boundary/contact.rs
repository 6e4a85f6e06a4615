//! Contact of floating bodies with walls and with each other (docs/solver/floating-bodies.md
//! §4): the boundary–boundary pairs the fluid pass leaves out, visited for the particles of
//! each body against every boundary particle outside it. With dynamic walls a touching pair
//! is an SPH pair (continuity and pressure, as SPHysics' DBC sweep visits boundary–boundary
//! pairs); with repulsive walls the touched particle's wall force acts on the body's particle,
//! with Coulomb friction along the wall.
//! SPHysics: the boundary–boundary branches of `celij_BC_Dalrymple_FloatingBodies_2D` and
//! `monaghanBC_FloatingBodies_2D`.

use super::{Model, Walls};
use crate::solver::kernel::Kernel;
use crate::solver::neighbours::Periodic;
use crate::solver::State;
use nalgebra::SVector;
use std::ops::Range;

/// One touching pair: particle `k` of a body, boundary particle `j` outside it, d = x_k − x_j.
#[derive(Debug, Clone, Copy)]
struct Touch<const D: usize> {
    k: usize,
    j: usize,
    d: SVector<f64, D>,
    r2: f64,
}

/// The pairs within `reach2` (squared) between each body's particles and the boundary
/// particles outside that body, in body, particle, partner order (independent of threads).
/// A body's partners are first narrowed to the particles within its radius plus the reach of
/// its centre, so the cost is the boundary count plus the touching pairs.
fn touches<const D: usize>(
    s: &State<D>,
    per: &Periodic<D>,
    bodies: &[(Range<usize>, f64)],
    reach2: f64,
) -> Vec<Touch<D>> {
    let mut out = Vec::new();
    for (body, _) in bodies {
        let n = body.len() as f64;
        let anchor = s.x[body.start];
        let centre = anchor
            + body
                .clone()
                .map(|k| per.delta(&s.x[k], &anchor))
                .sum::<SVector<f64, D>>()
                / n;
        let radius = body
            .clone()
            .map(|k| per.delta(&s.x[k], &centre).norm())
            .fold(0.0, f64::max);
        let near = radius + reach2.sqrt();
        let partners: Vec<usize> = (0..s.nb)
            .filter(|j| !body.contains(j) && s.iflag[*j] != 0)
            .filter(|&j| per.delta(&s.x[j], &centre).norm_squared() < near * near)
            .collect();
        for k in body.clone() {
            for &j in &partners {
                let d = per.delta(&s.x[k], &s.x[j]);
                let r2 = d.norm_squared();
                if r2 < reach2 && r2 > 0.0 {
                    out.push(Touch { k, j, d, r2 });
                }
            }
        }
    }
    out
}

/// The contact accelerations of the body particles `first..nb` (index `k − first`), from the
/// boundary particles within the kernel's support outside each body. Dynamic walls: the
/// pressure term −m_j (p_k/ρ_k² + p_j/ρ_j²) ∇W and the continuity terms of both particles
/// (a partner on another body gets its own from the pair seen from its side); repulsive
/// walls: the partner's wall force a_n with the reference sound speed, plus friction against
/// the sliding velocity u_t along the partner's wall, −μ |a_n| min(1, |u_t| / u_ref) u_t/|u_t|
/// (regularised Coulomb, u_ref = 1e-4 c_s0, SPHysics' threshold for full dynamic friction; μ
/// the body's coefficient), and on a partner of another body the reaction of both, so that
/// contact conserves momentum. No friction with dynamic walls, as in SPHysics.
pub fn contacts<K: Kernel, B: Model, const D: usize>(
    s: &mut State<D>,
    kernel: &K,
    per: &Periodic<D>,
    walls: &Walls<D>,
    bodies: &[(Range<usize>, f64)],
) -> Vec<SVector<f64, D>> {
    let first = bodies.first().map_or(s.nb, |b| b.0.start);
    let mut acc = vec![SVector::<f64, D>::zeros(); s.nb - first];
    let floats = |j: usize| bodies.iter().any(|b| b.0.contains(&j));
    let friction = |k: usize| {
        bodies
            .iter()
            .find(|b| b.0.contains(&k))
            .map_or(0.0, |b| b.1)
    };
    let u_ref = 1e-4 * walls.consts.cs0;
    let vert = D - 1;
    for t in touches(s, per, bodies, kernel.support2()) {
        let (k, j) = (t.k, t.j);
        let dv = s.v[k] - s.v[j];
        if B::REPULSIVE {
            let mut a = walls.force(
                j,
                t.d,
                s.x[k][vert],
                dv + s.v[j],
                walls.consts.cs0,
                s.x[j][vert],
                s.v[j],
            );
            let (an, mu) = (a.norm(), friction(k));
            if an > 0.0 && mu > 0.0 {
                let n = walls.n[j];
                let ut = dv - dv.dot(&n) * n;
                let speed = ut.norm();
                if speed > 0.0 {
                    a -= (mu * an * (speed / u_ref).min(1.0) / speed) * ut;
                }
            }
            acc[k - first] += a;
            if floats(j) {
                acc[j - first] -= (s.m[k] / s.m[j]) * a;
            }
        } else {
            let g = kernel.f(t.r2.sqrt()) * t.d;
            let pk = s.p[k] / (s.rho[k] * s.rho[k]);
            let pj = s.p[j] / (s.rho[j] * s.rho[j]);
            acc[k - first] -= s.m[j] * (pk + pj) * g;
            let div = dv.dot(&g);
            s.rdot[k] += s.m[j] * div;
            if !floats(j) {
                s.rdot[j] += s.m[k] * div;
            }
        }
    }
    acc
}
