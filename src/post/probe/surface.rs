//! The free-surface elevation: the highest point of a vertical where the fluid fraction is at
//! least ½, found by scanning down the occupied cells and refining by bisection.

use super::FluidIndex;
use crate::io::kinds::Kinds;
use crate::io::part::Particles;
use crate::solver::kernel::Kernel;

impl<K: Kernel> FluidIndex<'_, K> {
    /// The free-surface elevation on the vertical through (x, y) (y ignored in 2D): the
    /// highest z with fluid fraction ≥ ½ (see [`post::probe`](super)).
    pub fn surface_elevation(&self, x: f64, y: f64) -> Option<f64> {
        if !(x.is_finite() && (y.is_finite() || !self.three_d)) || self.cells.is_empty() {
            return None;
        }
        let y = if self.three_d { y } else { 0.0 };
        let c = self.key([x, y, 0.0]);
        let dys: &[i64] = if self.three_d { &[-1, 0, 1] } else { &[0] };
        let mut zs: Vec<i64> = Vec::new();
        for &dy in dys {
            for dx in [-1i64, 0, 1] {
                if let (Some(a), Some(b)) = (c[0].checked_add(dx), c[1].checked_add(dy)) {
                    if let Some(col) = self.columns.get(&[a, b]) {
                        zs.extend_from_slice(col);
                    }
                }
            }
        }
        zs.sort_unstable_by(|a, b| b.cmp(a));
        zs.dedup();
        let (cell, h) = (self.cell, self.kernel.h());
        let step = 0.1 * h;
        let phi = |z: f64| self.fraction([x, y, z]);
        // Particles of z cell iz lie in [iz, iz + 1)·cell and reach ((iz − 1)·cell,
        // (iz + 2)·cell): the scan visits only those ranges, highest first, and jumps over
        // the gaps between them, where φ = 0. `z_out` is the last z seen with φ < ½.
        let cap = (3.0 * cell / step).ceil() as usize + 2;
        let mut z_out: Option<f64> = None;
        for &iz in &zs {
            let top = (iz as f64 + 2.0) * cell;
            let bot = (iz as f64 - 1.0) * cell;
            let mut z = match z_out {
                Some(z) if z <= top => z,
                _ => top,
            };
            z_out = Some(z);
            for _ in 0..cap {
                z -= step;
                if z <= bot {
                    break;
                }
                if phi(z) >= 0.5 {
                    let (mut z_in, mut z_o) = (z, z_out.unwrap_or(top));
                    for _ in 0..64 {
                        if z_o - z_in <= 1e-6 * h {
                            break;
                        }
                        let mid = 0.5 * (z_in + z_o);
                        if phi(mid) >= 0.5 {
                            z_in = mid;
                        } else {
                            z_o = mid;
                        }
                    }
                    return Some(0.5 * (z_in + z_o));
                }
                z_out = Some(z);
            }
        }
        None
    }
}

/// The free-surface elevation of frame `p` at horizontal position (x, y) (y ignored in 2D):
/// the highest z where the fluid fraction is at least ½ (see [`post::probe`](super)). None
/// when there is no such z or `kernel_id` is not a kernel code.
pub fn surface_elevation(
    p: &Particles,
    kinds: &Kinds,
    kernel_id: i32,
    h: f64,
    x: f64,
    y: f64,
) -> Option<f64> {
    with_kernel!(kernel_id, h, p.dim.n(), |k| FluidIndex::new(p, kinds, k)
        .surface_elevation(x, y))
    .flatten()
}
