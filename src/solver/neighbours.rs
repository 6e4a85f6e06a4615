//! Cell-linked neighbour search (cells of side 2h; docs/solver/neighbours.md): a gather list per
//! particle, built in parallel and in a fixed order (cells, then index), so results do not
//! depend on the thread count. The grid follows the particles (it grows when the fluid rises
//! above the initial domain, SPHysics' Z+ extension) and wraps in periodic directions.

use nalgebra::SVector;
use rayon::prelude::*;

/// Periodic images: the period per axis (0 = not periodic).
#[derive(Debug, Clone, Copy)]
pub struct Periodic<const D: usize> {
    /// Period length per axis, 0 where the axis is not periodic.
    pub length: [f64; D],
    /// Lower bound of the periodic interval per axis.
    pub min: [f64; D],
}

impl<const D: usize> Periodic<D> {
    /// No periodic axis.
    pub fn none() -> Self {
        Self {
            length: [0.0; D],
            min: [0.0; D],
        }
    }

    /// r_a − r_b with the minimum-image convention on periodic axes.
    #[inline(always)]
    pub fn delta(&self, a: &SVector<f64, D>, b: &SVector<f64, D>) -> SVector<f64, D> {
        let mut d = a - b;
        for k in 0..D {
            let l = self.length[k];
            if l > 0.0 {
                if d[k] > 0.5 * l {
                    d[k] -= l;
                } else if d[k] < -0.5 * l {
                    d[k] += l;
                }
            }
        }
        d
    }
}

/// Neighbour lists in CSR form.
#[derive(Debug, Default, Clone)]
pub struct Neighbours {
    /// Start of each particle's list in `list` (len n + 1).
    pub start: Vec<usize>,
    /// Neighbour indices.
    pub list: Vec<u32>,
}

impl Neighbours {
    /// Neighbours of particle a.
    #[inline(always)]
    pub fn of(&self, a: usize) -> &[u32] {
        &self.list[self.start[a]..self.start[a + 1]]
    }

    /// Calls `f(b, r_a − r_b, |r_a − r_b|²)` for each listed neighbour b ≥ `from` of particle
    /// a (`from` = 0 for all, nb for fluid only) inside the kernel support,
    /// 1e-18 < r² < `support2`, in list order: the pair filter every pair loop shares.
    #[inline(always)]
    pub fn each_within<const D: usize>(
        &self,
        a: usize,
        x: &[SVector<f64, D>],
        per: &Periodic<D>,
        support2: f64,
        from: usize,
        mut f: impl FnMut(usize, SVector<f64, D>, f64),
    ) {
        self.each_near(a, x, |x| x, per, support2, from, |b, _, d, r2| f(b, d, r2));
    }

    /// [`Self::each_within`] over per-particle records `items` whose position `pos` gives:
    /// `f(b, &items[b], r_a − r_b, |r_a − r_b|²)`. A pass that packs what it reads of a
    /// neighbour into one record touches one or two cache lines per pair instead of one per
    /// attribute array; the pairs, their order and the arithmetic are those of `each_within`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn each_near<T, const D: usize>(
        &self,
        a: usize,
        items: &[T],
        pos: impl Fn(&T) -> &SVector<f64, D>,
        per: &Periodic<D>,
        support2: f64,
        from: usize,
        mut f: impl FnMut(usize, &T, SVector<f64, D>, f64),
    ) {
        // Two stages per chunk of the list: a branch-free filter that compacts the pairs in
        // support (with their r_ab and r²), then the calls. In a developed flow which listed
        // neighbours fall inside 2h follows no pattern (about a third of them do not), so a
        // branch on it cannot be predicted; the pairs, their order and their values are the
        // same as with the branch.
        const CHUNK: usize = 64;
        let xa = *pos(&items[a]);
        let mut bs = [0u32; CHUNK];
        let mut ds = [SVector::<f64, D>::zeros(); CHUNK];
        let mut r2s = [0.0f64; CHUNK];
        for chunk in self.of(a).chunks(CHUNK) {
            let mut k = 0;
            for &b in chunk {
                let d = per.delta(&xa, pos(&items[b as usize]));
                let r2 = d.norm_squared();
                bs[k] = b;
                ds[k] = d;
                r2s[k] = r2;
                let keep = (b as usize >= from) & !((r2 >= support2) | (r2 <= 1e-18));
                k += usize::from(keep);
            }
            for j in 0..k {
                let b = bs[j] as usize;
                f(b, &items[b], ds[j], r2s[j]);
            }
        }
    }

    /// Average list length.
    pub fn mean(&self) -> f64 {
        self.list.len() as f64 / (self.start.len().max(2) - 1) as f64
    }
}

/// Whether some particle has moved farther than `limit` from where it was at the last list
/// build (`x0`). The displacement is the minimum image: a particle that crossed a periodic
/// plane has moved its short way, not the box length (counting the wrap as a move rebuilt
/// the lists at nearly every step of a developed periodic channel, 40 % of its cost).
pub fn moved_beyond<const D: usize>(
    x: &[SVector<f64, D>],
    x0: &[SVector<f64, D>],
    per: &Periodic<D>,
    limit: f64,
) -> bool {
    x.par_iter()
        .zip(x0)
        .any(|(x, x0)| per.delta(x, x0).norm_squared() > limit * limit)
}

/// Builds the lists of every particle with `active[a]`, holding the active particles b ≠ a
/// with 1e-18 < r² < `radius`², except pairs of two boundary particles (indices below `nb`).
/// With `radius` = 2h + skin the lists stay valid (a superset of the pairs within 2h) until
/// some particle has moved more than skin/2; users re-test r < 2h.
pub fn build<const D: usize>(
    x: &[SVector<f64, D>],
    active: &[bool],
    radius: f64,
    per: &Periodic<D>,
    nb: usize,
) -> Neighbours {
    let n = x.len();
    let cell = radius;
    let mut lo = [f64::INFINITY; D];
    let mut hi = [f64::NEG_INFINITY; D];
    for (i, p) in x.iter().enumerate() {
        if active[i] {
            for k in 0..D {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
    }
    // A runaway particle (the grid follows the fluid upward, as SPHysics' Z+ extension) must
    // not make the grid unbounded: cap the cell count; particles beyond the last cell share
    // it, which keeps every pair (distances are still tested), only slower.
    const MAX_CELLS: usize = 1 << 22;
    // Cells along an axis of `extent`, within 1..=MAX_CELLS whatever the extent (an extent
    // of 1e300 must not overflow the count).
    let cells_along = |extent: f64, extra: usize| -> usize {
        let c = (extent / cell).floor();
        if c.is_finite() && c >= 0.0 && c < MAX_CELLS as f64 {
            (c as usize + extra).max(1)
        } else {
            MAX_CELLS
        }
    };
    let mut ncell = [1usize; D];
    for k in 0..D {
        if per.length[k] > 0.0 {
            lo[k] = per.min[k];
            ncell[k] = cells_along(per.length[k], 0);
        } else if hi[k] >= lo[k] {
            ncell[k] = cells_along(hi[k] - lo[k], 1);
        }
    }
    while ncell.iter().product::<usize>() > MAX_CELLS {
        let k = (0..D).max_by_key(|&k| ncell[k]).expect("D > 0");
        ncell[k] = ncell[k].div_ceil(2);
    }
    let index = |p: &SVector<f64, D>| -> [usize; D] {
        let mut c = [0usize; D];
        for k in 0..D {
            let v = ((p[k] - lo[k]) / cell).floor();
            c[k] = (v.max(0.0) as usize).min(ncell[k] - 1);
        }
        c
    };
    let linear = |c: &[usize; D]| -> usize {
        let mut l = 0;
        for k in (0..D).rev() {
            l = l * ncell[k] + c[k];
        }
        l
    };
    let total: usize = ncell.iter().product();
    // Counting sort of the active particles by cell (ascending index within a cell).
    let mut count = vec![0usize; total + 1];
    let cells: Vec<usize> = x
        .iter()
        .enumerate()
        .map(|(i, p)| {
            if active[i] {
                linear(&index(p))
            } else {
                usize::MAX
            }
        })
        .collect();
    for &c in &cells {
        if c != usize::MAX {
            count[c + 1] += 1;
        }
    }
    for c in 0..total {
        count[c + 1] += count[c];
    }
    let mut fill = count.clone();
    let mut sorted = vec![0u32; count[total]];
    for (i, &c) in cells.iter().enumerate() {
        if c != usize::MAX {
            sorted[fill[c]] = i as u32;
            fill[c] += 1;
        }
    }
    // The (up to 3^D, distinct, ascending) cells around cell `l`, for the cells that hold a
    // particle only (a grid stretched by a runaway particle is mostly empty).
    let stencil = 3usize.pow(D as u32);
    let around = |l: usize, out: &mut Vec<usize>| {
        out.clear();
        let mut c0 = [0usize; D];
        let mut t = l;
        for k in 0..D {
            c0[k] = t % ncell[k];
            t /= ncell[k];
        }
        for s in 0..stencil {
            let mut c = [0usize; D];
            let mut t = s;
            let mut ok = true;
            for k in 0..D {
                let off = (t % 3) as i64 - 1;
                t /= 3;
                let mut v = c0[k] as i64 + off;
                if per.length[k] > 0.0 {
                    v = v.rem_euclid(ncell[k] as i64);
                } else if v < 0 || v >= ncell[k] as i64 {
                    ok = false;
                    break;
                }
                c[k] = v as usize;
            }
            if ok {
                out.push(linear(&c));
            }
        }
        out.sort_unstable();
        out.dedup();
    };
    let h2 = radius * radius;
    let periodic = per.length.iter().any(|&l| l > 0.0);
    const CHUNK: usize = 512;
    let chunks: Vec<(Vec<u32>, Vec<u32>)> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|ch| {
            let a0 = ch * CHUNK;
            let a1 = (a0 + CHUNK).min(n);
            let mut list = Vec::with_capacity((a1 - a0) * 48);
            let mut lens = Vec::with_capacity(a1 - a0);
            let mut near = Vec::with_capacity(stencil);
            let mut near_of = usize::MAX;
            for a in a0..a1 {
                let before = list.len();
                if active[a] {
                    let xa = x[a];
                    if cells[a] != near_of {
                        around(cells[a], &mut near);
                        near_of = cells[a];
                    }
                    for &l in &near {
                        for &b in &sorted[count[l]..count[l + 1]] {
                            let bu = b as usize;
                            if bu == a || (a < nb && bu < nb) {
                                continue;
                            }
                            let d = if periodic {
                                per.delta(&xa, &x[bu])
                            } else {
                                xa - x[bu]
                            };
                            let r2 = d.norm_squared();
                            if r2 > 1e-18 && r2 < h2 {
                                list.push(b);
                            }
                        }
                    }
                }
                lens.push((list.len() - before) as u32);
            }
            (list, lens)
        })
        .collect();
    let mut start = Vec::with_capacity(n + 1);
    start.push(0);
    let mut list = Vec::with_capacity(chunks.iter().map(|c| c.0.len()).sum());
    for (l, lens) in chunks {
        for len in lens {
            let last = *start.last().expect("non-empty");
            start.push(last + len as usize);
        }
        list.extend_from_slice(&l);
    }
    Neighbours { start, list }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_periodic_wrap_is_not_a_move_but_a_real_move_is() {
        let per = Periodic::<3> {
            length: [0.132, 0.0, 0.0],
            min: [0.0, 0.0, 0.0],
        };
        let x0 = vec![SVector::<f64, 3>::new(0.1319, 0.2, 0.01); 2];
        // The first particle crossed x = L and was wrapped to the start: it moved 0.2 mm.
        let mut x = x0.clone();
        x[0][0] = 0.0001;
        assert!(!moved_beyond(&x, &x0, &per, 0.001));
        // Without the period the same pair of positions is a 13 cm move.
        let open = Periodic::<3> {
            length: [0.0; 3],
            min: [0.0; 3],
        };
        assert!(moved_beyond(&x, &x0, &open, 0.001));
        // A real move beyond the limit along a periodic axis still counts.
        x[0][0] = 0.1319 - 0.0011;
        assert!(moved_beyond(&x, &x0, &per, 0.001));
        x[0][0] = 0.1319 - 0.0009;
        assert!(!moved_beyond(&x, &x0, &per, 0.001));
    }

    #[test]
    fn the_pair_filter_keeps_the_pairs_and_the_list_order_across_chunks() {
        // 300 pseudo-random particles in a periodic box, one list holding every other
        // particle in a scrambled order (several 64-entry chunks, most out of support, some
        // across the periodic plane, one coincident with a): each_within must give exactly
        // the pairs a plain per-candidate test gives, in the list's order, with the same
        // r_ab and r², for `from` = 0 and for a fluid-only `from`.
        let per = Periodic::<3> {
            length: [0.1, 0.0, 0.0],
            min: [0.0; 3],
        };
        let mut rnd = crate::test_rng::uniform(12345);
        let n = 300;
        let mut x: Vec<SVector<f64, 3>> = (0..n)
            .map(|_| SVector::<f64, 3>::new(0.1 * rnd(), 0.05 * rnd(), 0.05 * rnd()))
            .collect();
        x[0] = SVector::<f64, 3>::new(0.005, 0.025, 0.025);
        x[7] = x[0];
        x[8] = SVector::<f64, 3>::new(0.098, 0.026, 0.024);
        let mut order: Vec<u32> = (1..n as u32).collect();
        for i in (1..order.len()).rev() {
            let j = (rnd() * (i + 1) as f64) as usize;
            order.swap(i, j);
        }
        let mut start = vec![0usize; n + 1];
        for s in start.iter_mut().skip(1) {
            *s = order.len();
        }
        let nl = Neighbours { start, list: order };
        let support2 = 0.02f64 * 0.02;
        for from in [0usize, 100] {
            let mut got = Vec::new();
            nl.each_within(0, &x, &per, support2, from, |b, d, r2| got.push((b, d, r2)));
            let mut want = Vec::new();
            for &b in nl.of(0) {
                let b = b as usize;
                let d = per.delta(&x[0], &x[b]);
                let r2 = d.norm_squared();
                if b >= from && r2 < support2 && r2 > 1e-18 {
                    want.push((b, d, r2));
                }
            }
            assert!(
                want.len() > 5 && want.len() < nl.of(0).len() / 4,
                "{}",
                want.len()
            );
            assert!(want
                .iter()
                .any(|&(b, _, _)| (x[b][0] - x[0][0]).abs() > 0.05));
            assert_eq!(got, want);
        }
    }
}
