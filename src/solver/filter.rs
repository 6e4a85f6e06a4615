//! Density filters (docs/solver/filters.md), applied to fluid only, over fluid–fluid pairs, every
//! `ndt_FilterPerform` steps. SPHysics: `i_densityFilter`.

use super::kernel::Kernel;
use super::neighbours::{Neighbours, Periodic};
use super::State;
use nalgebra::SVector;
use rayon::prelude::*;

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
    let betas: Vec<Beta> = (0..st.len())
        .into_par_iter()
        .map(|a| {
            if a < nb || st.iflag[a] == 0 {
                return [0.0; MAX_N];
            }
            let n = D + 1;
            let mut m = [[0.0; MAX_N]; MAX_N];
            m[0][0] = w0 * st.vol[a];
            nl.each_within(
                a,
                &st.x,
                per,
                k.support2(),
                nb,
                |b, d: SVector<f64, D>, r2| {
                    let w = k.w(r2.sqrt()) * st.vol[b];
                    let mut v = [1.0; MAX_N];
                    v[1..n].copy_from_slice(d.as_slice());
                    for i in 0..n {
                        for j in 0..n {
                            m[i][j] += w * v[i] * v[j];
                        }
                    }
                },
            );
            mls_beta(&m, n)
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

/// The largest moment matrix, (D + 1)² for D ≤ 3; smaller D use its top-left block.
const MAX_N: usize = 4;

/// The (D + 1) MLS coefficients β of one particle, padded to [`MAX_N`].
type Beta = [f64; MAX_N];

/// The first column of A⁻¹ (Crout LU, no pivoting) for the top-left n × n block of `a`, or the
/// Shepard fallback (1/A₁₁, 0, …) when A is singular by SPHysics' tests.
fn mls_beta(a: &[[f64; MAX_N]; MAX_N], n: usize) -> Beta {
    let fallback = || {
        let mut v = [0.0; MAX_N];
        v[0] = 1.0 / a[0][0];
        v
    };
    let amax = a[..n]
        .iter()
        .flat_map(|r| &r[..n])
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let row_min = a[..n]
        .iter()
        .map(|r| r[..n].iter().map(|x| x.abs()).sum::<f64>())
        .fold(f64::INFINITY, f64::min);
    if amax < 1e-8 || row_min < 1e-16 {
        return fallback();
    }
    // Crout: A = L U with unit diagonal in U.
    let mut l = [[0.0; MAX_N]; MAX_N];
    let mut u = [[0.0; MAX_N]; MAX_N];
    for (i, r) in u.iter_mut().enumerate() {
        r[i] = 1.0;
    }
    for j in 0..n {
        for i in j..n {
            let s: f64 = (0..j).map(|k| l[i][k] * u[k][j]).sum();
            l[i][j] = a[i][j] - s;
        }
        if l[j][j] == 0.0 {
            return fallback();
        }
        for i in j + 1..n {
            let s: f64 = (0..j).map(|k| l[j][k] * u[k][i]).sum();
            u[j][i] = (a[j][i] - s) / l[j][j];
        }
    }
    let dmin = (0..n).map(|i| l[i][i]).fold(f64::INFINITY, f64::min);
    let dmax = (0..n).map(|i| l[i][i]).fold(f64::NEG_INFINITY, f64::max);
    if dmin.abs() < 1e-14 * dmax.abs() {
        return fallback();
    }
    // Solve A x = e1: L y = e1, U x = y.
    let mut y = [0.0; MAX_N];
    for i in 0..n {
        let rhs = if i == 0 { 1.0 } else { 0.0 };
        let s: f64 = (0..i).map(|k| l[i][k] * y[k]).sum();
        y[i] = (rhs - s) / l[i][i];
    }
    let mut x = [0.0; MAX_N];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|k| u[i][k] * x[k]).sum();
        x[i] = y[i] - s;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A moment-like symmetric matrix: diagonal-dominant, so the Crout LU needs no pivoting.
    fn moments(n: usize) -> [[f64; MAX_N]; MAX_N] {
        let mut a = [[0.0; MAX_N]; MAX_N];
        for (i, row) in a.iter_mut().enumerate().take(n) {
            for (j, x) in row.iter_mut().enumerate().take(n) {
                *x = if i == j {
                    2.0 + i as f64
                } else {
                    0.1 * (i + j) as f64
                };
            }
        }
        a
    }

    #[test]
    fn beta_is_the_first_column_of_the_inverse_in_2d_and_3d() {
        for n in [3, 4] {
            let a = moments(n);
            let beta = mls_beta(&a, n);
            for (i, row) in a[..n].iter().enumerate() {
                let e: f64 = row[..n].iter().zip(&beta).map(|(x, b)| x * b).sum();
                let want = if i == 0 { 1.0 } else { 0.0 };
                assert!((e - want).abs() < 1e-14, "n = {n}, row {i}: {e}");
            }
            assert!(beta[n..].iter().all(|&b| b == 0.0));
        }
    }

    #[test]
    fn a_singular_matrix_falls_back_to_shepard() {
        let mut a = moments(3);
        // Row 2 = row 1: singular, caught by the pivot test.
        a[2] = a[1];
        let beta = mls_beta(&a, 3);
        assert_eq!(beta, [1.0 / a[0][0], 0.0, 0.0, 0.0]);
    }
}
