//! The kernel interpolation grid: one frame's fluid particles on cells of side 2h, queried for
//! the Shepard-normalised state and the fluid fraction at any point.

use std::collections::HashMap;

use super::Gauge;
use crate::io::kinds::{Kind, Kinds};
use crate::io::options::Kernel as KernelCode;
use crate::io::part::Particles;
use crate::io::Dim;
use crate::solver::kernel::Kernel;

/// The interpolated fluid state at a gauge.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// x velocity (m/s).
    pub u: f64,
    /// y velocity (m/s); 0 in 2D.
    pub v: f64,
    /// z (vertical) velocity (m/s).
    pub w: f64,
    /// Pressure (Pa).
    pub p: f64,
    /// Density (kg/m³).
    pub rho: f64,
    /// Fluid particles within 2h that contributed.
    pub neighbours: usize,
}

/// The fluid particles of one frame on a uniform grid of cells of side 2h, with the kernel:
/// answers gauge, fluid-fraction and surface queries in O(neighbours) each.
#[derive(Debug, Clone)]
pub struct FluidIndex<'a, K: Kernel> {
    p: &'a Particles,
    /// The kernel.
    pub(super) kernel: K,
    /// True for a 3D frame (y cells and y distances are used).
    pub(super) three_d: bool,
    inv_cell: f64,
    /// The cell side 2h.
    pub(super) cell: f64,
    /// The indexed fluid particles of each cell.
    pub(super) cells: HashMap<[i64; 3], Vec<usize>>,
    /// Occupied z cells of each (x, y) column, highest first.
    pub(super) columns: HashMap<[i64; 2], Vec<i64>>,
}

impl<'a, K: Kernel> FluidIndex<'a, K> {
    /// Indexes the fluid particles (`kinds.range(Kind::Fluid)`, clipped to the columns'
    /// length) of `p`. With a smoothing length that is not finite and positive the index is
    /// empty.
    pub fn new(p: &'a Particles, kinds: &Kinds, kernel: K) -> Self {
        let three_d = p.dim == Dim::Three;
        let cell = 2.0 * kernel.h();
        let mut idx = Self {
            p,
            kernel,
            three_d,
            inv_cell: 1.0 / cell,
            cell,
            cells: HashMap::new(),
            columns: HashMap::new(),
        };
        if !(cell.is_finite() && cell > 0.0) {
            return idx;
        }
        let mut n = [&p.x, &p.z, &p.u, &p.w, &p.rho, &p.p, &p.m]
            .iter()
            .map(|c| c.len())
            .min()
            .unwrap_or(0);
        if three_d {
            n = n.min(p.y.len()).min(p.v.len());
        }
        let fluid = kinds.range(Kind::Fluid);
        for j in fluid.start.min(n)..fluid.end.min(n) {
            let y = if three_d { p.y[j] } else { 0.0 };
            let vol = p.m[j] / p.rho[j];
            let ok = p.x[j].is_finite() && y.is_finite() && p.z[j].is_finite();
            if !(ok && vol.is_finite() && vol > 0.0) {
                continue;
            }
            let key = idx.key([p.x[j], y, p.z[j]]);
            idx.cells.entry(key).or_default().push(j);
        }
        for key in idx.cells.keys() {
            idx.columns
                .entry([key[0], key[1]])
                .or_default()
                .push(key[2]);
        }
        for c in idx.columns.values_mut() {
            c.sort_unstable_by(|a, b| b.cmp(a));
        }
        idx
    }

    /// The kernel.
    pub fn kernel(&self) -> &K {
        &self.kernel
    }

    /// The cell holding `r` (y cell 0 in 2D).
    pub(super) fn key(&self, r: [f64; 3]) -> [i64; 3] {
        // `as` saturates: far-away (parked) particles share an edge cell, found by distance.
        let c = |v: f64| (v * self.inv_cell).floor() as i64;
        [c(r[0]), if self.three_d { c(r[1]) } else { 0 }, c(r[2])]
    }

    /// Calls `f(j, W·V_j)` for every indexed fluid particle within 2h of `r`.
    fn for_neighbours(&self, r: [f64; 3], mut f: impl FnMut(usize, f64)) {
        if self.cells.is_empty() || !r.iter().all(|v| v.is_finite()) {
            return;
        }
        let r = [r[0], if self.three_d { r[1] } else { 0.0 }, r[2]];
        let c = self.key(r);
        let s2 = self.kernel.support2();
        let dys: &[i64] = if self.three_d { &[-1, 0, 1] } else { &[0] };
        let p = self.p;
        for dz in [-1i64, 0, 1] {
            for &dy in dys {
                for dx in [-1i64, 0, 1] {
                    let key = match (
                        c[0].checked_add(dx),
                        c[1].checked_add(dy),
                        c[2].checked_add(dz),
                    ) {
                        (Some(a), Some(b), Some(d)) => [a, b, d],
                        _ => continue,
                    };
                    let Some(list) = self.cells.get(&key) else {
                        continue;
                    };
                    for &j in list {
                        let ry = if self.three_d { r[1] - p.y[j] } else { 0.0 };
                        let (rx, rz) = (r[0] - p.x[j], r[2] - p.z[j]);
                        let d2 = rx * rx + ry * ry + rz * rz;
                        if d2 < s2 {
                            f(j, self.kernel.w(d2.sqrt()) * p.m[j] / p.rho[j]);
                        }
                    }
                }
            }
        }
    }

    /// The Shepard-normalised state at `r`; None with no fluid particle within 2h.
    pub fn sample(&self, r: [f64; 3]) -> Option<Sample> {
        let p = self.p;
        let (mut sw, mut n) = (0.0, 0usize);
        let mut s = Sample::default();
        self.for_neighbours(r, |j, wv| {
            sw += wv;
            n += 1;
            s.u += wv * p.u[j];
            s.w += wv * p.w[j];
            s.p += wv * p.p[j];
            s.rho += wv * p.rho[j];
            if self.three_d {
                s.v += wv * p.v[j];
            }
        });
        if n == 0 || sw <= 0.0 || !sw.is_finite() {
            return None;
        }
        Some(Sample {
            u: s.u / sw,
            v: s.v / sw,
            w: s.w / sw,
            p: s.p / sw,
            rho: s.rho / sw,
            neighbours: n,
        })
    }

    /// The fluid fraction `Σ_j V_j W(|r − r_j|)` at `r` (see [`post::probe`](super)).
    pub fn fraction(&self, r: [f64; 3]) -> f64 {
        let mut phi = 0.0;
        self.for_neighbours(r, |_, wv| phi += wv);
        phi
    }
}

/// True for the INDAT kernel codes [`interpolate`] and
/// [`surface_elevation`](super::surface_elevation) know, the codes of the option list
/// [`Kernel`](crate::io::options::Kernel): 1 Gaussian, 2 quadratic, 3 cubic spline,
/// 5 Wendland.
pub fn kernel_known(kernel_id: i32) -> bool {
    KernelCode::from_code(kernel_id).is_some()
}

/// The fluid state at each gauge of `at` in frame `p` (see [`post::probe`](super)), with
/// the kernel of INDAT code `kernel_id` and smoothing length `h`. None for a gauge with no
/// fluid particle within 2h, and for every gauge when `kernel_id` is not a kernel code (see
/// [`kernel_known`]).
pub fn interpolate(
    p: &Particles,
    kinds: &Kinds,
    kernel_id: i32,
    h: f64,
    at: &[Gauge],
) -> Vec<Option<Sample>> {
    with_kernel!(kernel_id, h, p.dim.n(), |k| interpolate_with(
        p, kinds, k, at
    ))
    .unwrap_or_else(|| vec![None; at.len()])
}

/// [`interpolate`] with a given kernel.
pub fn interpolate_with<K: Kernel>(
    p: &Particles,
    kinds: &Kinds,
    kernel: K,
    at: &[Gauge],
) -> Vec<Option<Sample>> {
    let idx = FluidIndex::new(p, kinds, kernel);
    at.iter().map(|g| idx.sample(g.pos)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::post::probe::{line, surface_elevation};
    use crate::solver::kernel::CubicSpline;

    /// A pseudo-random 2D or 3D cloud (fluid after `nb` boundary particles).
    fn cloud(dim: Dim, n: usize, nb: usize) -> (Particles, Kinds) {
        let mut p = Particles::new(dim);
        let mut rnd = crate::test_rng::uniform(12345);
        for _ in 0..n {
            p.x.push(rnd());
            p.z.push(rnd() * 0.5);
            if dim == Dim::Three {
                p.y.push(rnd() * 0.3);
                p.v.push(rnd() - 0.5);
            }
            p.u.push(rnd());
            p.w.push(rnd() - 0.5);
            p.rho.push(1000.0 + rnd());
            p.p.push(rnd() * 100.0);
            p.m.push(0.01 + 0.001 * rnd());
        }
        let kinds = Kinds {
            nbf: nb,
            nbfm: nb,
            nb,
            np: n,
        };
        (p, kinds)
    }

    /// The O(N·gauges) sum, for comparison with the grid.
    fn brute<K: Kernel>(p: &Particles, kinds: &Kinds, k: K, r: [f64; 3]) -> Option<Sample> {
        let three = p.dim == Dim::Three;
        let (mut sw, mut n, mut s) = (0.0, 0, Sample::default());
        for j in kinds.range(Kind::Fluid) {
            let dy = if three { r[1] - p.y[j] } else { 0.0 };
            let d2 = (r[0] - p.x[j]).powi(2) + dy * dy + (r[2] - p.z[j]).powi(2);
            if d2 < k.support2() {
                let wv = k.w(d2.sqrt()) * p.m[j] / p.rho[j];
                sw += wv;
                n += 1;
                s.u += wv * p.u[j];
                s.w += wv * p.w[j];
                s.p += wv * p.p[j];
                s.rho += wv * p.rho[j];
                if three {
                    s.v += wv * p.v[j];
                }
            }
        }
        (n > 0).then(|| Sample {
            u: s.u / sw,
            v: s.v / sw,
            w: s.w / sw,
            p: s.p / sw,
            rho: s.rho / sw,
            neighbours: n,
        })
    }

    #[test]
    fn grid_lookup_matches_brute_force() {
        for dim in [Dim::Two, Dim::Three] {
            let (p, kinds) = cloud(dim, 3000, 200);
            let k = CubicSpline::new(0.03, dim.n());
            let at = line([-0.1, 0.15, -0.1], [1.1, 0.1, 0.6], 97);
            let got = interpolate(&p, &kinds, 3, 0.03, &at);
            for (g, s) in at.iter().zip(got) {
                let want = brute(&p, &kinds, k, g.pos);
                match (s, want) {
                    (None, None) => {}
                    (Some(a), Some(b)) => {
                        assert_eq!(a.neighbours, b.neighbours, "{g:?}");
                        for (x, y) in [
                            (a.u, b.u),
                            (a.v, b.v),
                            (a.w, b.w),
                            (a.p, b.p),
                            (a.rho, b.rho),
                        ] {
                            assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{g:?}: {x} {y}");
                        }
                    }
                    (a, b) => panic!("{g:?}: grid {a:?}, brute force {b:?}"),
                }
            }
        }
    }

    #[test]
    fn unknown_kernel_or_bad_h_gives_no_values() {
        let (p, kinds) = cloud(Dim::Two, 100, 0);
        let at = line([0.5, 0.0, 0.25], [0.5, 0.0, 0.25], 1);
        assert_eq!(interpolate(&p, &kinds, 4, 0.05, &at), vec![None]);
        assert_eq!(interpolate(&p, &kinds, 5, 0.0, &at), vec![None]);
        assert_eq!(interpolate(&p, &kinds, 5, f64::NAN, &at), vec![None]);
        assert!(interpolate(&p, &kinds, 5, 0.05, &at)[0].is_some());
        assert_eq!(surface_elevation(&p, &kinds, 4, 0.05, 0.5, 0.0), None);
    }
}
