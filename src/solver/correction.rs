//! Kernel corrections (docs/solver/kernel-correction.md). SPHysics: `i_kernelcorrection`.
//! The force pass is generic over them; "none" is an empty type.

use nalgebra::{SMatrix, SVector};

/// A kernel correction seen from particle a.
pub trait Correction<const D: usize>: Copy + Send + Sync + 'static {
    /// 1 for KC (normalise XSPH by the Shepard sum), 2 for KGC (corrected gradients), 0 none.
    const CODE: u8;
    /// a's gradient from the raw kernel gradient and a's correction matrix.
    fn grad(l: &SMatrix<f64, D, D>, g: SVector<f64, D>) -> SVector<f64, D>;
}

/// No correction. SPHysics: `i_kernelcorrection` = 0.
#[derive(Debug, Clone, Copy)]
pub struct NoCorrection;

impl<const D: usize> Correction<D> for NoCorrection {
    const CODE: u8 = 0;
    #[inline(always)]
    fn grad(_l: &SMatrix<f64, D, D>, g: SVector<f64, D>) -> SVector<f64, D> {
        g
    }
}

/// Kernel correction: only the XSPH term is normalised by Σ W V. SPHysics:
/// `i_kernelcorrection` = 1.
#[derive(Debug, Clone, Copy)]
pub struct Kc;

impl<const D: usize> Correction<D> for Kc {
    const CODE: u8 = 1;
    #[inline(always)]
    fn grad(_l: &SMatrix<f64, D, D>, g: SVector<f64, D>) -> SVector<f64, D> {
        g
    }
}

/// Kernel-gradient correction: g = L_a ∇W with L = M⁻¹. SPHysics: `i_kernelcorrection` = 2.
#[derive(Debug, Clone, Copy)]
pub struct Kgc;

impl<const D: usize> Correction<D> for Kgc {
    const CODE: u8 = 2;
    #[inline(always)]
    fn grad(l: &SMatrix<f64, D, D>, g: SVector<f64, D>) -> SVector<f64, D> {
        l * g
    }
}

/// L = M⁻¹ after symmetrising the off-diagonals, when M is well conditioned (|det| > 0.01
/// and every |M_ii| > 0.25, SPHysics' thresholds), else the identity.
pub fn kgc_inverse<const D: usize>(m: &SMatrix<f64, D, D>) -> SMatrix<f64, D, D> {
    let s = 0.5 * (m + m.transpose());
    let diag_ok = (0..D).all(|i| s[(i, i)].abs() > 0.25);
    // Explicit cofactor inverse (D is 2 or 3).
    let a = |i: usize, j: usize| s[(i, j)];
    let mut inv = SMatrix::<f64, D, D>::identity();
    let det = if D == 2 {
        let det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
        if det != 0.0 {
            inv[(0, 0)] = a(1, 1) / det;
            inv[(0, 1)] = -a(0, 1) / det;
            inv[(1, 0)] = -a(1, 0) / det;
            inv[(1, 1)] = a(0, 0) / det;
        }
        det
    } else {
        let c = |i: usize, j: usize| {
            let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
            let (j1, j2) = ((j + 1) % 3, (j + 2) % 3);
            a(i1, j1) * a(i2, j2) - a(i1, j2) * a(i2, j1)
        };
        let det = a(0, 0) * c(0, 0) + a(0, 1) * c(0, 1) + a(0, 2) * c(0, 2);
        if det != 0.0 {
            for i in 0..3 {
                for j in 0..3 {
                    inv[(i, j)] = c(j, i) / det;
                }
            }
        }
        det
    };
    if det.abs() > 0.01 && diag_ok {
        inv
    } else {
        SMatrix::identity()
    }
}
