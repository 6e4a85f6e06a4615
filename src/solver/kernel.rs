//! Smoothing kernels with SPHysics' constants (docs/solver/kernels.md §1): support 2h, gradient
//! as `F(r)·r_ab` with `F = (dW/dr)/r`, and the tensile-correction reference value W(Δp) for the
//! kernels that use it (Gaussian, cubic spline).
//!
//! Dimension enters only through the normalisation constants (`D` = 2 or 3).

use std::f64::consts::PI;

/// A smoothing kernel. SPHysics: `i_kernel` and `kernel_*_2D.f` / `_3D.f`.
pub trait Kernel: Copy + Send + Sync + 'static {
    /// The kernel for smoothing length `h` in `dim` dimensions.
    fn new(h: f64, dim: usize) -> Self;
    /// W(r), for r < 2h.
    fn w(&self, r: f64) -> f64;
    /// F(r) = (dW/dr)/r, for 0 < r < 2h.
    fn f(&self, r: f64) -> f64;
    /// W(r) and F(r) together (shares the work of both).
    #[inline(always)]
    fn wf(&self, r: f64) -> (f64, f64) {
        (self.w(r), self.f(r))
    }
    /// W(0). SPHysics: `adh`.
    fn w0(&self) -> f64;
    /// The smoothing length.
    fn h(&self) -> f64;
    /// (2h)²: pairs interact when r² < (2h)².
    #[inline(always)]
    fn support2(&self) -> f64 {
        4.0 * self.h() * self.h()
    }
    /// W(Δp) when the tensile correction is on for this kernel. SPHysics: `index_tensile`.
    fn tensile_w(&self) -> Option<f64>;
}

/// Gaussian, truncated at 2h without renormalisation. SPHysics: `i_kernel` = 1.
#[derive(Debug, Clone, Copy)]
pub struct Gaussian {
    h: f64,
    a2: f64,
    f1: f64,
}

impl Kernel for Gaussian {
    fn new(h: f64, dim: usize) -> Self {
        let (a2, aa) = if dim == 3 {
            (
                1.0 / (PI.powf(1.5) * h.powi(3)),
                1.0 / (PI.powf(1.5) * h.powi(4)),
            )
        } else {
            (1.0 / (PI * h * h), 1.0 / (PI * h.powi(3)))
        };
        Self {
            h,
            a2,
            f1: -2.0 * aa,
        }
    }
    #[inline(always)]
    fn w(&self, r: f64) -> f64 {
        let q = r / self.h;
        self.a2 * (-q * q).exp()
    }
    #[inline(always)]
    fn f(&self, r: f64) -> f64 {
        let q = r / self.h;
        self.f1 * (-q * q).exp() / self.h
    }
    fn h(&self) -> f64 {
        self.h
    }
    fn w0(&self) -> f64 {
        self.a2
    }
    fn tensile_w(&self) -> Option<f64> {
        Some(self.a2 * (-0.5f64).exp())
    }
}

/// Quadratic (Johnson et al.). SPHysics: `i_kernel` = 2.
#[derive(Debug, Clone, Copy)]
pub struct Quadratic {
    h: f64,
    b1: f64,
    e1: f64,
}

impl Kernel for Quadratic {
    fn new(h: f64, dim: usize) -> Self {
        let (b1, e1) = if dim == 3 {
            (
                15.0 / (16.0 * PI * h.powi(3)),
                15.0 / (16.0 * PI * h.powi(4)),
            )
        } else {
            let a1 = 10.0 / (7.0 * PI);
            (21.0 / 20.0 * a1 / (h * h), 21.0 / 20.0 * a1 / h.powi(3))
        };
        Self { h, b1, e1 }
    }
    #[inline(always)]
    fn w(&self, r: f64) -> f64 {
        let q = r / self.h;
        self.b1 * (0.25 * q * q - q + 1.0)
    }
    #[inline(always)]
    fn f(&self, r: f64) -> f64 {
        let q = r / self.h;
        self.e1 * (0.5 * q - 1.0) / r
    }
    fn h(&self) -> f64 {
        self.h
    }
    fn w0(&self) -> f64 {
        self.b1
    }
    fn tensile_w(&self) -> Option<f64> {
        None
    }
}

/// Cubic spline (Monaghan & Lattanzio). SPHysics: `i_kernel` = 3.
#[derive(Debug, Clone, Copy)]
pub struct CubicSpline {
    h: f64,
    a2: f64,
    c1: f64,
    d1: f64,
    c2: f64,
}

impl Kernel for CubicSpline {
    fn new(h: f64, dim: usize) -> Self {
        let a2 = if dim == 3 {
            1.0 / (PI * h.powi(3))
        } else {
            10.0 / (7.0 * PI * h * h)
        };
        let aa = a2 / h;
        Self {
            h,
            a2,
            c1: -3.0 * aa,
            d1: 9.0 * aa / 4.0,
            c2: -3.0 * aa / 4.0,
        }
    }
    #[inline(always)]
    fn w(&self, r: f64) -> f64 {
        let q = r / self.h;
        if q > 1.0 {
            0.25 * self.a2 * (2.0 - q).powi(3)
        } else {
            self.a2 * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        }
    }
    #[inline(always)]
    fn f(&self, r: f64) -> f64 {
        let q = r / self.h;
        if q > 1.0 {
            self.c2 * (2.0 - q) * (2.0 - q) / r
        } else {
            (self.c1 + self.d1 * q) / self.h
        }
    }
    fn h(&self) -> f64 {
        self.h
    }
    fn w0(&self) -> f64 {
        self.a2
    }
    fn tensile_w(&self) -> Option<f64> {
        Some(self.w(self.h / 1.5))
    }
}

/// Wendland quintic. SPHysics: `i_kernel` = 5 (2D constants as coded: 0.557/h², −2.7852/h³).
#[derive(Debug, Clone, Copy)]
pub struct Wendland {
    h: f64,
    inv_h: f64,
    awen: f64,
    bwen: f64,
}

impl Kernel for Wendland {
    fn new(h: f64, dim: usize) -> Self {
        let (awen, bwen) = if dim == 3 {
            (
                21.0 / (16.0 * PI * h.powi(3)),
                -105.0 / (16.0 * PI * h.powi(4)),
            )
        } else {
            (0.557 / (h * h), -2.7852 / h.powi(3))
        };
        Self {
            h,
            inv_h: 1.0 / h,
            awen,
            bwen,
        }
    }
    #[inline(always)]
    fn wf(&self, r: f64) -> (f64, f64) {
        let q = r * self.inv_h;
        let t = 1.0 - 0.5 * q;
        let t3 = t * t * t;
        (
            self.awen * t3 * t * (2.0 * q + 1.0),
            self.bwen * t3 * self.inv_h,
        )
    }
    #[inline(always)]
    fn w(&self, r: f64) -> f64 {
        let q = r / self.h;
        let t = 1.0 - 0.5 * q;
        self.awen * t * t * t * t * (2.0 * q + 1.0)
    }
    #[inline(always)]
    fn f(&self, r: f64) -> f64 {
        let q = r / self.h;
        let t = 1.0 - 0.5 * q;
        self.bwen * t * t * t / self.h
    }
    fn h(&self) -> f64 {
        self.h
    }
    fn w0(&self) -> f64 {
        self.awen
    }
    fn tensile_w(&self) -> Option<f64> {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫ W over the support, by a fine midpoint rule in polar/spherical shells.
    fn integral<K: Kernel>(dim: usize) -> f64 {
        let h = 0.1;
        let k = K::new(h, dim);
        let n = 200_000;
        let dr = 2.0 * h / n as f64;
        (0..n)
            .map(|i| {
                let r = (i as f64 + 0.5) * dr;
                let shell = if dim == 3 {
                    4.0 * PI * r * r
                } else {
                    2.0 * PI * r
                };
                k.w(r) * shell * dr
            })
            .sum()
    }

    #[test]
    fn kernels_integrate_to_one() {
        for dim in [2, 3] {
            // The Gaussian is truncated at q = 2: its integral is 1 − e^{-4}(1 + 4 [3D: …]).
            let g = integral::<Gaussian>(dim);
            let trunc = if dim == 2 {
                1.0 - (-4.0f64).exp()
            } else {
                // ∫_0^2 4π q² e^{-q²}/π^{3/2} dq = erf(2) − (4/√π)·e^{-4}
                erf2() - 4.0 / PI.sqrt() * (-4.0f64).exp()
            };
            assert!((g - trunc).abs() < 1e-4, "Gaussian {dim}D: {g} vs {trunc}");
            let q = integral::<Quadratic>(dim);
            assert!((q - 1.0).abs() < 1e-4, "quadratic {dim}D: {q}");
            let c = integral::<CubicSpline>(dim);
            assert!((c - 1.0).abs() < 1e-4, "cubic {dim}D: {c}");
            let w = integral::<Wendland>(dim);
            // The 2D constant is coded as 0.557 (7/(4π) = 0.55704): still 1 to 1e-4.
            assert!((w - 1.0).abs() < 1e-4, "Wendland {dim}D: {w}");
        }
    }

    fn erf2() -> f64 {
        // erf(2) to 1e-12.
        0.995_322_265_018_952_7
    }

    #[test]
    fn gradient_factor_matches_numerical_derivative() {
        fn check<K: Kernel>(dim: usize) {
            let h = 0.05;
            let k = K::new(h, dim);
            for i in 1..40 {
                let r = i as f64 * 2.0 * h / 40.0;
                let e = 1e-7;
                let num = (k.w(r + e) - k.w(r - e)) / (2.0 * e) / r;
                let ana = k.f(r);
                assert!(
                    (num - ana).abs() <= 2e-4 * ana.abs().max(1.0),
                    "r={r}: {num} vs {ana}"
                );
            }
        }
        for dim in [2, 3] {
            check::<Gaussian>(dim);
            check::<Quadratic>(dim);
            check::<CubicSpline>(dim);
            check::<Wendland>(dim);
        }
    }
}
