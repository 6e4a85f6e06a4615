//! Density filters (ALGORITHMS.md §15), applied to fluid only, over fluid–fluid pairs, every
//! `ndt_FilterPerform` steps. SPHysics: `i_densityFilter`.

use super::kernel::Kernel;
use super::neighbours::{Neighbours, Periodic};
use super::State;
use nalgebra::{DMatrix, SVector};
use rayon::prelude::*;

/// Which filter, chosen once per step. SPHysics: `i_densityFilter`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Filter {
    /// No filter (0).
    None,
    /// Zeroth-order Shepard filter (1).
    Shepard,
    /// First-order moving-least-squares filter (2).
    Mls,
}

/// Shepard: ρ_a = Σ m_b W / Σ V_b W (self included); updates the volume.
pub fn shepard<K: Kernel, const D: usize>(
    s: &mut State<D>,
    nl: &Neighbours,
    k: &K,
    per: &Periodic<D>,
) {
    let nb = s.nb;
    let w0 = k.w0();
    let st = &*s;
    let new: Vec<Option<f64>> = (0..st.len())
        .into_par_iter()
        .map(|a| {
            if a < nb || st.iflag[a] == 0 {
                return None;
            }
            let (mut sw, mut nw) = (w0 * st.vol[a], w0 * st.m[a]);
            nl.each_within(a, &st.x, per, k.support2(), nb, |b, _, r2| {
                let w = k.w(r2.sqrt());
                sw += w * st.vol[b];
                nw += w * st.m[b];
            });
            Some(nw / sw)
        })
        .collect();
    for (a, r) in new.into_iter().enumerate() {
        if let Some(r) = r {
            s.rho[a] = r;
            s.vol[a] = s.m[a] / r;
        }
    }
}

/// MLS: a first-order corrected kernel from the (D+1)² moment matrix, inverted by LU without
/// pivoting, with SPHysics' singularity checks and a Shepard fallback. The volume is not
/// refreshed (as in SPHysics).
pub fn mls<K: Kernel, const D: usize>(s: &mut State<D>, nl: &Neighbours, k: &K, per: &Periodic<D>) {
    let nb = s.nb;
    let w0 = k.w0();
    for a in nb..s.len() {
        s.vol[a] = s.m[a] / s.rho[a];
    }
    let st = &*s;
    let betas: Vec<Vec<f64>> = (0..st.len())
        .into_par_iter()
        .map(|a| {
            if a < nb || st.iflag[a] == 0 {
                return Vec::new();
            }
            let n = D + 1;
            let mut m = DMatrix::<f64>::zeros(n, n);
            m[(0, 0)] = w0 * st.vol[a];
            nl.each_within(
                a,
                &st.x,
                per,
                k.support2(),
                nb,
                |b, d: SVector<f64, D>, r2| {
                    let w = k.w(r2.sqrt()) * st.vol[b];
                    let mut v = vec![1.0; n];
                    for i in 0..D {
                        v[i + 1] = d[i];
                    }
                    for i in 0..n {
                        for j in 0..n {
                            if i == 0 && j == 0 {
                                m[(0, 0)] += w;
                            } else {
                                m[(i, j)] += w * v[i] * v[j];
                            }
                        }
                    }
                },
            );
            mls_beta(&m)
        })
        .collect();
    let new: Vec<Option<f64>> = (0..st.len())
        .into_par_iter()
        .map(|a| {
            if a < nb || st.iflag[a] == 0 {
                return None;
            }
            let beta = &betas[a];
            let mut rho = beta[0] * w0 * st.m[a];
            nl.each_within(a, &st.x, per, k.support2(), nb, |b, d, r2| {
                let w = k.w(r2.sqrt());
                let mut c = beta[0];
                for i in 0..D {
                    c += beta[i + 1] * d[i];
                }
                rho += st.m[b] * c * w;
            });
            Some(rho)
        })
        .collect();
    for (a, r) in new.into_iter().enumerate() {
        if let Some(r) = r {
            s.rho[a] = r;
        }
    }
}

/// The first column of A⁻¹ (Crout LU, no pivoting), or the Shepard fallback (1/A₁₁, 0, …)
/// when A is singular by SPHysics' tests.
fn mls_beta(a: &DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let fallback = || {
        let mut v = vec![0.0; n];
        v[0] = 1.0 / a[(0, 0)];
        v
    };
    let amax = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let row_min = (0..n)
        .map(|i| (0..n).map(|j| a[(i, j)].abs()).sum::<f64>())
        .fold(f64::INFINITY, f64::min);
    if amax < 1e-8 || row_min < 1e-16 {
        return fallback();
    }
    // Crout: A = L U with unit diagonal in U.
    let mut l = DMatrix::<f64>::zeros(n, n);
    let mut u = DMatrix::<f64>::identity(n, n);
    for j in 0..n {
        for i in j..n {
            let s: f64 = (0..j).map(|k| l[(i, k)] * u[(k, j)]).sum();
            l[(i, j)] = a[(i, j)] - s;
        }
        if l[(j, j)] == 0.0 {
            return fallback();
        }
        for i in j + 1..n {
            let s: f64 = (0..j).map(|k| l[(j, k)] * u[(k, i)]).sum();
            u[(j, i)] = (a[(j, i)] - s) / l[(j, j)];
        }
    }
    let diag: Vec<f64> = (0..n).map(|i| l[(i, i)]).collect();
    let dmin = diag.iter().cloned().fold(f64::INFINITY, f64::min);
    let dmax = diag.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    if dmin.abs() < 1e-14 * dmax.abs() {
        return fallback();
    }
    // Solve A x = e1: L y = e1, U x = y.
    let mut y = vec![0.0; n];
    for i in 0..n {
        let rhs = if i == 0 { 1.0 } else { 0.0 };
        let s: f64 = (0..i).map(|k| l[(i, k)] * y[k]).sum();
        y[i] = (rhs - s) / l[(i, i)];
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|k| u[(i, k)] * x[k]).sum();
        x[i] = y[i] - s;
    }
    x
}
