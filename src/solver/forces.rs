//! The pair-interaction pass (docs/solver/pair-terms.md §1, dynamic boundaries
//! docs/solver/boundaries.md §1), in gather form: each
//! particle sums over its own neighbour list and writes only its own rates, so the result does
//! not depend on the thread count. Generic over kernel, kernel correction and viscosity: the
//! options are resolved before the loop, which holds only the physics' own branches.

use super::boundary::{Model, Walls};
use super::config::RunConfig;
use super::correction::{kgc_inverse, Correction};
use super::kernel::Kernel;
use super::neighbours::{Neighbours, Periodic};
use super::riemann::{self, RiemannConsts, Side};
use super::viscosity::{Pair, Viscosity};
use super::State;
use nalgebra::{SMatrix, SVector};
use rayon::prelude::*;

/// Per-pass constants.
#[derive(Debug, Clone, Copy)]
pub struct PassConsts {
    /// XSPH ε. SPHysics: `eps`.
    pub eps: f64,
    /// SPS (0.12 Δl)². SPHysics: `Smag`.
    pub smag: f64,
    /// SPS (2/3)·0.0066·Δl². SPHysics: `Blin_const`.
    pub blin: f64,
    /// The Riemann star state's constants (used with a Riemann solver only).
    pub riemann: RiemannConsts,
}

impl PassConsts {
    /// The constants of a run: ε from INDAT and the SPS constants from SPHysics' filter
    /// width ([`RunConfig::sps_constants`]). SPHysics: `eps`, `Smag`, `Blin_const`.
    pub fn of(cfg: &RunConfig) -> Self {
        let (smag, blin) = cfg.sps_constants();
        Self {
            eps: cfg.eps,
            smag,
            blin,
            riemann: RiemannConsts {
                b: cfg.b,
                rho0: cfg.rho0,
                gamma: cfg.tait_gamma(),
                cs0: cfg.cs0(),
                tvd: cfg.tvd,
                beta: cfg.beta_lim,
                tait: cfg.eos == crate::io::options::Eos::Tait,
            },
        }
    }
}

/// What the force pass reads of a neighbour, packed into one record (96 bytes in 3D) so that
/// a pair touches one or two cache lines for it instead of one per attribute array; built
/// once per pass.
#[derive(Clone, Copy)]
pub struct Near<const D: usize> {
    x: SVector<f64, D>,
    v: SVector<f64, D>,
    /// P/ρ².
    pr: f64,
    p: f64,
    rho: f64,
    c: f64,
    m: f64,
    vol: f64,
}

/// A neighbour's record in the force pass: [`Near`] alone, or with the stored SPS stress
/// τ/ρ² beside it for SPS cases, so that the stress of b arrives with b's other values instead
/// of from a second array (one more cache miss per pair in a developed flow, where b's index
/// is far from a's). Chosen once per pass from `Viscosity::SPS`.
pub trait Record<const D: usize>: Copy + Send + Sync {
    /// The record of particle `a`.
    fn of(s: &State<D>, a: usize) -> Self;
    /// The values every pair reads.
    fn near(&self) -> &Near<D>;
    /// The stored τ/ρ² (zero for a case without SPS).
    fn tau(&self) -> SMatrix<f64, D, D>;
}

/// The neighbour record a viscosity's pass reads ([`Near`], or [`NearSps`] for SPS), chosen
/// by type so that each pass instantiates one pair loop.
pub trait Gathered<const D: usize> {
    /// The record type.
    type Rec: Record<D>;
}

impl<const D: usize> Gathered<D> for super::viscosity::Artificial {
    type Rec = Near<D>;
}

impl<const D: usize> Gathered<D> for super::viscosity::Laminar {
    type Rec = Near<D>;
}

impl<const D: usize> Gathered<D> for super::viscosity::LaminarSps {
    type Rec = NearSps<D>;
}

impl<const D: usize> Gathered<D> for super::viscosity::LaminarMixingSps {
    type Rec = NearSps<D>;
}

impl<const D: usize> Record<D> for Near<D> {
    #[inline(always)]
    fn of(s: &State<D>, a: usize) -> Self {
        Self {
            x: s.x[a],
            v: s.v[a],
            pr: s.p[a] / (s.rho[a] * s.rho[a]),
            p: s.p[a],
            rho: s.rho[a],
            c: s.c[a],
            m: s.m[a],
            vol: s.vol[a],
        }
    }
    #[inline(always)]
    fn near(&self) -> &Near<D> {
        self
    }
    #[inline(always)]
    fn tau(&self) -> SMatrix<f64, D, D> {
        SMatrix::zeros()
    }
}

/// [`Near`] with the SPS stress τ/ρ² of the particle.
#[derive(Clone, Copy)]
pub struct NearSps<const D: usize> {
    near: Near<D>,
    tau: SMatrix<f64, D, D>,
}

impl<const D: usize> Record<D> for NearSps<D> {
    #[inline(always)]
    fn of(s: &State<D>, a: usize) -> Self {
        Self {
            near: <Near<D> as Record<D>>::of(s, a),
            tau: s.tau[a],
        }
    }
    #[inline(always)]
    fn near(&self) -> &Near<D> {
        &self.near
    }
    #[inline(always)]
    fn tau(&self) -> SMatrix<f64, D, D> {
        self.tau
    }
}

#[derive(Clone, Copy)]
struct Rates<const D: usize> {
    acc: SVector<f64, D>,
    rdot: f64,
    wdot: f64,
    tedot: f64,
    ux: SVector<f64, D>,
    visc_dt: f64,
    shepard: f64,
    grad: SMatrix<f64, D, D>,
    grad_rho: SVector<f64, D>,
    pairs: u32,
}

/// KGC pre-pass: M_a = −Σ V_b ∇W ⊗ r_ab over the pass's pairs, then L_a = M_a⁻¹ for fluid.
pub fn kgc_matrices<K: Kernel, const D: usize>(
    s: &State<D>,
    nl: &Neighbours,
    k: &K,
    per: &Periodic<D>,
) -> Vec<SMatrix<f64, D, D>> {
    (0..s.len())
        .into_par_iter()
        .map(|a| {
            if a < s.nb || s.iflag[a] == 0 {
                return SMatrix::identity();
            }
            let mut m = SMatrix::<f64, D, D>::zeros();
            nl.each_within(a, &s.x, per, k.support2(), 0, |b, d, r2| {
                let r = r2.sqrt();
                let g = k.f(r) * d;
                m -= s.vol[b] * g * d.transpose();
            });
            kgc_inverse(&m)
        })
        .collect()
}

/// One force evaluation: fills `acc` (without gravity), `rdot`, `tedot`, `xcor`, and for SPS the
/// new stress; returns the pass's `visc_dt` (signed maximum of r·v/(r² + η²)) and the number of
/// (directed) pair interactions.
#[allow(clippy::too_many_arguments)]
pub fn pass<
    K: Kernel,
    C: Correction<D>,
    V: Viscosity<D> + Gathered<D>,
    B: Model,
    const D: usize,
>(
    s: &mut State<D>,
    nl: &Neighbours,
    k: &K,
    visc: &V,
    per: &Periodic<D>,
    kgc: &[SMatrix<f64, D, D>],
    pc: &PassConsts,
    eta2: f64,
    walls: &Walls<D>,
) -> (f64, u64) {
    let rates = pair_rates::<V::Rec, K, C, V, B, D>(s, nl, k, visc, per, kgc, eta2, walls, pc);
    finish::<K, C, V, B, D>(s, &rates, k, visc, pc)
}

/// The pair sums of every particle, reading neighbours from records of type `R`. With
/// repulsive walls (`B`), boundary particles get no rates and a fluid–wall pair gives the
/// fluid particle the wall force and the wall viscosity only (docs/solver/boundaries.md §3).
#[allow(clippy::too_many_arguments)]
fn pair_rates<
    R: Record<D>,
    K: Kernel,
    C: Correction<D>,
    V: Viscosity<D>,
    B: Model,
    const D: usize,
>(
    s: &State<D>,
    nl: &Neighbours,
    k: &K,
    visc: &V,
    per: &Periodic<D>,
    kgc: &[SMatrix<f64, D, D>],
    eta2: f64,
    walls: &Walls<D>,
    pc: &PassConsts,
) -> Vec<Rates<D>> {
    let rk = pc.riemann;
    // MUSCL: the gradients of the previous force evaluation (none on the first).
    let muscl = B::RIEMANN && rk.tvd && !s.grad_v.is_empty();
    let visc_wall = walls.consts.visc_wall;
    let n = s.len();
    let near: Vec<R> = (0..n).into_par_iter().map(|a| R::of(s, a)).collect();
    let tensile = k.tensile_w();
    let support2 = k.support2();
    let identity = SMatrix::<f64, D, D>::identity();
    let nb = s.nb;
    (0..n)
        .into_par_iter()
        .map(|a| {
            let mut r = Rates {
                acc: SVector::zeros(),
                rdot: 0.0,
                wdot: 0.0,
                tedot: 0.0,
                ux: SVector::zeros(),
                visc_dt: 0.0,
                shepard: 0.0,
                grad: SMatrix::zeros(),
                grad_rho: SVector::zeros(),
                pairs: 0,
            };
            if s.iflag[a] == 0 || (B::REPULSIVE && a < nb) {
                return r;
            }
            let la = if C::CODE == 2 && !kgc.is_empty() {
                &kgc[a]
            } else {
                &identity
            };
            let tau_a = near[a].tau();
            let pa = *near[a].near();
            let ra = if tensile.is_some() {
                tensile_r(pa.p, pa.pr)
            } else {
                0.0
            };
            nl.each_near(
                a,
                &near,
                |q| &q.near().x,
                per,
                support2,
                0,
                |b, rec, d, r2| {
                    let q = rec.near();
                    r.pairs += 1;
                    let dist = r2.sqrt();
                    let (w, fr) = k.wf(dist);
                    let g = C::grad(la, fr * d);
                    let dv = pa.v - q.v;
                    let dot = d.dot(&dv);
                    let vd = dot / (r2 + eta2);
                    if vd > r.visc_dt {
                        r.visc_dt = vd;
                    }
                    if B::REPULSIVE && b < nb {
                        let vert = D - 1;
                        r.acc += walls.force(b, d, pa.x[vert], pa.v, pa.c, q.x[vert], q.v);
                        r.acc += (pa.vol * visc_wall * d.dot(&g) / (r2 + eta2)) * dv;
                        return;
                    }
                    let m_b = q.m;
                    let gdv = g.dot(&dv);
                    // The pressure term's factor, the continuity term and the pressure work.
                    let (p_v, drho, work) = if B::RIEMANN {
                        // The star state along e = (x_b − x_a)/r, left = a, right = b.
                        let e = -d / dist;
                        let (mut rl, mut rr) = (pa.rho, q.rho);
                        let (mut ul, mut ur) = (pa.v.dot(&e), q.v.dot(&e));
                        if muscl {
                            let half = 0.5 * dist;
                            let da = half * s.grad_rho[a].dot(&e);
                            let db = half * s.grad_rho[b].dot(&e);
                            let dr = riemann::limited(da, db, rk.beta, rr - rl);
                            rl += dr;
                            rr -= dr;
                            let da = half * e.dot(&(s.grad_v[a] * e));
                            let db = half * e.dot(&(s.grad_v[b] * e));
                            let du = riemann::limited(da, db, rk.beta, ur - ul);
                            ul += du;
                            ur -= du;
                        }
                        let side = |rho: f64, u: f64, p0: &Near<D>| {
                            let (p, c) = if rk.tait && rho != p0.rho {
                                let qq = rho / rk.rho0;
                                (rk.b * (qq.powi(rk.gamma) - 1.0), rk.cs0 * qq * qq * qq)
                            } else {
                                (p0.p, p0.c)
                            };
                            Side { rho, u, p, c }
                        };
                        let (sl, sr) = (side(rl, ul, &pa), side(rr, ur, q));
                        if B::VILA {
                            // The fluxes through the interface moving with the pair's mean
                            // velocity v0 (guide eqs. 1.44b–d): per unit volume of a.
                            let v0 = 0.5 * (pa.v + q.v);
                            let xi = v0.dot(&e);
                            let h = riemann::hllc(sl, sr, xi, &rk);
                            let vk = if h.left { pa.v } else { q.v };
                            let v_a = vk + (h.u - vk.dot(&e)) * e;
                            let flux = h.rho * (v_a - v0).dot(&g);
                            let wb2 = 2.0 * q.vol;
                            r.rdot -= pa.vol * wb2 * flux;
                            r.wdot -= pa.vol * q.vol * gdv;
                            r.acc -= (wb2 / pa.rho) * (h.p * g + flux * v_a);
                            (0.0, 0.0, 0.0)
                        } else {
                            let (us, ps) = riemann::star(sl, sr, &rk);
                            let f = 2.0 * ps / (pa.rho * q.rho);
                            // (u* e − v_a)·g: the star velocity relative to a.
                            let rel = (us * e - pa.v).dot(&g);
                            (f, -(2.0 * pa.rho * q.vol * rel), -f * rel)
                        }
                    } else {
                        let mut p_v = pa.pr + q.pr;
                        if let Some(wdp) = tensile {
                            let f = (w / wdp).powi(4);
                            p_v += (ra + tensile_r(q.p, q.pr)) * f;
                        }
                        (p_v, m_b * gdv, 0.5 * p_v * gdv)
                    };
                    r.acc -= m_b * p_v * g;
                    let tau_b = rec.tau();
                    let pair = Pair {
                        dv,
                        rab: d,
                        r2,
                        g,
                        rho: [pa.rho, q.rho],
                        c_bar: 0.5 * (pa.c + q.c),
                        dot,
                        m_b,
                    };
                    let (va, term2) = visc.pair(&pair, [&tau_a, &tau_b]);
                    r.acc += va;
                    r.tedot += m_b * (work + term2);
                    r.rdot += drho;
                    let rho_bar = 0.5 * (pa.rho + q.rho);
                    r.ux -= (m_b * w / rho_bar) * dv;
                    if C::CODE == 1 && b >= nb {
                        r.shepard += w * q.vol;
                    }
                    if V::SPS || (B::RIEMANN && rk.tvd) {
                        r.grad -= q.vol * dv * g.transpose();
                    }
                    if B::RIEMANN && rk.tvd {
                        r.grad_rho -= q.vol * (pa.rho - q.rho) * g;
                    }
                },
            );
            r
        })
        .collect()
}

/// Writes a pass's pair sums into the state (XSPH with its Shepard sum, the SPS stress from
/// the velocity gradients) and returns the pass's `visc_dt` and pair count.
fn finish<K: Kernel, C: Correction<D>, V: Viscosity<D>, B: Model, const D: usize>(
    s: &mut State<D>,
    rates: &[Rates<D>],
    k: &K,
    visc: &V,
    pc: &PassConsts,
) -> (f64, u64) {
    let nb = s.nb;
    let mut visc_dt = 0.0f64;
    let pairs: u64 = rates.iter().map(|r| u64::from(r.pairs)).sum();
    let w0 = k.w0();
    let m_over_rho: Vec<f64> = if C::CODE == 1 {
        s.m.iter().zip(&s.rho).map(|(m, r)| m / r).collect()
    } else {
        Vec::new()
    };
    let st_m_rho = |a: usize| m_over_rho[a];
    let eps = pc.eps;
    s.acc
        .par_iter_mut()
        .zip(s.rdot.par_iter_mut())
        .zip(s.tedot.par_iter_mut())
        .zip(s.xcor.par_iter_mut())
        .zip(rates.par_iter())
        .enumerate()
        .for_each(|(a, ((((acc, rdot), tedot), xcor), r))| {
            *acc = r.acc;
            *rdot = r.rdot;
            *tedot = r.tedot;
            let mut xc = eps * r.ux;
            if C::CODE == 1 && a >= nb {
                let sum = r.shepard + w0 * st_m_rho(a);
                if sum >= 0.1 {
                    xc /= sum;
                }
            }
            *xcor = xc;
        });
    for r in rates {
        if r.visc_dt > visc_dt {
            visc_dt = r.visc_dt;
        }
    }
    if B::VILA {
        s.wdot = rates.iter().map(|r| r.wdot).collect();
    }
    if B::RIEMANN && pc.riemann.tvd {
        // Kept for the next evaluation's reconstruction (fluid only; boundary rows are zero).
        s.grad_v = rates.iter().map(|r| r.grad).collect();
        s.grad_rho = rates.iter().map(|r| r.grad_rho).collect();
    }
    if V::SPS {
        for (a, r) in rates.iter().enumerate() {
            s.tau[a] = if a >= nb {
                visc.stress(&r.grad, &s.x[a], pc.smag, pc.blin) / s.rho[a]
            } else {
                SMatrix::zeros()
            };
        }
    }
    (visc_dt, pairs)
}

/// The force each boundary particle `w` in `range` gets from its active fluid neighbours f:
/// −Σ_f m_f (a_wall + a_visc), the fluid's repulsive wall acceleration and wall viscosity of
/// the pair pass evaluated from the same values, so that action and reaction cancel
/// (docs/solver/floating-bodies.md §2). SPHysics: the `ax_k -= m_f f_MON` sums of
/// `celij_BC_Monaghan_FloatingBodies_2D`.
pub fn wall_reactions<K: Kernel, C: Correction<D>, const D: usize>(
    s: &State<D>,
    nl: &Neighbours,
    k: &K,
    per: &Periodic<D>,
    walls: &Walls<D>,
    eta2: f64,
    range: std::ops::Range<usize>,
) -> Vec<SVector<f64, D>> {
    let kgc = if C::CODE == 2 {
        kgc_matrices(s, nl, k, per)
    } else {
        Vec::new()
    };
    let identity = SMatrix::<f64, D, D>::identity();
    let visc_wall = walls.consts.visc_wall;
    let vert = D - 1;
    range
        .into_par_iter()
        .map(|w| {
            let mut f = SVector::<f64, D>::zeros();
            nl.each_within(w, &s.x, per, k.support2(), s.nb, |a, d_wa, r2| {
                if s.iflag[a] == 0 {
                    return;
                }
                let d = -d_wa;
                let la = if kgc.is_empty() { &identity } else { &kgc[a] };
                let (_, fr) = k.wf(r2.sqrt());
                let g = C::grad(la, fr * d);
                let dv = s.v[a] - s.v[w];
                let acc = walls.force(w, d, s.x[a][vert], s.v[a], s.c[a], s.x[w][vert], s.v[w])
                    + (s.vol[a] * visc_wall * d.dot(&g) / (r2 + eta2)) * dv;
                f -= s.m[a] * acc;
            });
            f
        })
        .collect()
}

/// Velocity gradients ∂u_i/∂x_j = −Σ_b V_b (v_a − v_b)_i (∇_a W)_j of the active fluid, with
/// the pass's kernel correction (zeros for boundary and parked particles): the gradients the
/// SPS stress of the force pass is built from, for post-processing a saved state.
pub fn velocity_gradients<K: Kernel, C: Correction<D>, const D: usize>(
    s: &State<D>,
    nl: &Neighbours,
    k: &K,
    per: &Periodic<D>,
) -> Vec<SMatrix<f64, D, D>> {
    let kgc = if C::CODE == 2 {
        kgc_matrices(s, nl, k, per)
    } else {
        Vec::new()
    };
    let identity = SMatrix::<f64, D, D>::identity();
    (0..s.len())
        .into_par_iter()
        .map(|a| {
            let mut grad = SMatrix::<f64, D, D>::zeros();
            if a < s.nb || s.iflag[a] == 0 {
                return grad;
            }
            let la = if kgc.is_empty() { &identity } else { &kgc[a] };
            nl.each_within(a, &s.x, per, k.support2(), 0, |b, d, r2| {
                let g = C::grad(la, k.f(r2.sqrt()) * d);
                grad -= s.vol[b] * (s.v[a] - s.v[b]) * g.transpose();
            });
            grad
        })
        .collect()
}

/// Monaghan's tensile term R for one particle: 0.01·P/ρ² when P > 0, else 0.2·|P/ρ²|.
#[inline(always)]
fn tensile_r(p: f64, pr: f64) -> f64 {
    if p > 0.0 {
        0.01 * pr
    } else {
        0.2 * pr.abs()
    }
}

/// Vorticity of the fluid (docs/solver/pair-terms.md §6): ω_a = Σ_b (m_b/ρ_a) (v_a − v_b) × g_a over
/// fluid neighbours; 2D gives the single component ω_y = ∂u/∂z − ∂w/∂x, 3D the vector.
/// Boundary particles get 0. SPHysics accumulates it inside the output step's force loops;
/// we evaluate it on the state written to PART (documented difference).
pub fn vorticity<K: Kernel, C: Correction<D>, const D: usize>(
    s: &State<D>,
    nl: &Neighbours,
    k: &K,
    per: &Periodic<D>,
) -> Vec<f64> {
    let kgc = if C::CODE == 2 {
        kgc_matrices(s, nl, k, per)
    } else {
        Vec::new()
    };
    let identity = SMatrix::<f64, D, D>::identity();
    let ncomp = if D == 3 { 3 } else { 1 };
    let rows: Vec<[f64; 3]> = (0..s.len())
        .into_par_iter()
        .map(|a| {
            let mut w = [0.0; 3];
            if a < s.nb || s.iflag[a] == 0 {
                return w;
            }
            let la = if kgc.is_empty() { &identity } else { &kgc[a] };
            nl.each_within(a, &s.x, per, k.support2(), s.nb, |b, d, r2| {
                let g = C::grad(la, k.f(r2.sqrt()) * d);
                let dv = s.v[a] - s.v[b];
                let f = s.m[b] / s.rho[a];
                if D == 3 {
                    w[0] += f * (dv[1] * g[2] - dv[2] * g[1]);
                    w[1] += f * (dv[2] * g[0] - dv[0] * g[2]);
                    w[2] += f * (dv[0] * g[1] - dv[1] * g[0]);
                } else {
                    w[0] += f * (dv[1] * g[0] - dv[0] * g[1]);
                }
            });
            w
        })
        .collect();
    rows.iter().flat_map(|r| r[..ncomp].to_vec()).collect()
}
