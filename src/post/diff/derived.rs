//! The derived quantities of one frame's fluid that survive chaotic divergence, where particle
//! by particle comparison does not: the front, the kinetic and potential energies, the centre
//! of mass and the free-surface height profile.

use std::collections::BTreeMap;

use crate::io::part::Particles;

/// Gravity used for the potential energy of the derived quantities: SPHysics' REAL(4) g, as
/// the solver's ENERGY rows use it ([`crate::constants::G`]).
const GRAVITY: f64 = crate::constants::G as f64;

/// The fluid front: the 99.5th percentile of fluid x (0 without fluid).
pub fn front(p: &Particles, fluid: std::ops::Range<usize>) -> f64 {
    let mut v: Vec<f64> = p.x[fluid].to_vec();
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * 0.995) as usize]
}

/// Fluid kinetic energy Σ ½ m |u|².
pub fn kinetic(p: &Particles, fluid: std::ops::Range<usize>) -> f64 {
    fluid
        .map(|i| {
            let v = p.v.get(i).copied().unwrap_or(0.0);
            0.5 * p.m[i] * (p.u[i] * p.u[i] + v * v + p.w[i] * p.w[i])
        })
        .sum()
}

/// Fluid potential energy Σ m g z.
pub fn potential(p: &Particles, fluid: std::ops::Range<usize>) -> f64 {
    fluid.map(|i| p.m[i] * GRAVITY * p.z[i]).sum()
}

/// Fluid centre of mass (y = 0 in 2D).
pub fn centre(p: &Particles, fluid: std::ops::Range<usize>) -> [f64; 3] {
    let (mut m, mut c) = (0.0, [0.0; 3]);
    for i in fluid {
        m += p.m[i];
        c[0] += p.m[i] * p.x[i];
        c[1] += p.m[i] * p.y.get(i).copied().unwrap_or(0.0);
        c[2] += p.m[i] * p.z[i];
    }
    if m > 0.0 {
        c.iter_mut().for_each(|x| *x /= m);
    }
    c
}

/// The free-surface height profile as a water-level gauge sees it: in each x bin of width
/// `bin` (bin k covers [k·bin, (k+1)·bin)) the fluid volume Σ m/ρ divided by the bin's plan
/// area `bin · width` (`width` = 1 in 2D, the domain width in 3D) — the equivalent depth of
/// the water in the bin. Unlike the highest particle it does not jump with one splash.
pub fn surface_profile(
    p: &Particles,
    fluid: std::ops::Range<usize>,
    bin: f64,
    width: f64,
) -> BTreeMap<i64, f64> {
    let mut out: BTreeMap<i64, f64> = BTreeMap::new();
    if bin <= 0.0 || width <= 0.0 {
        return out;
    }
    for i in fluid {
        let k = (p.x[i] / bin).floor() as i64;
        *out.entry(k).or_insert(0.0) += p.m[i] / p.rho[i] / (bin * width);
    }
    out
}

/// Largest difference of two surface profiles over the bins either has (an empty bin is
/// depth 0).
pub fn surface_difference(a: &BTreeMap<i64, f64>, b: &BTreeMap<i64, f64>) -> f64 {
    let d = |x: &BTreeMap<i64, f64>, y: &BTreeMap<i64, f64>| {
        x.iter()
            .map(|(k, zx)| (zx - y.get(k).copied().unwrap_or(0.0)).abs())
            .fold(0.0, f64::max)
    };
    d(a, b).max(d(b, a))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::Dim;

    fn frame(xs: &[f64], zs: &[f64]) -> Particles {
        let mut p = Particles::new(Dim::Two);
        for (&x, &z) in xs.iter().zip(zs) {
            p.x.push(x);
            p.z.push(z);
            p.u.push(1.0);
            p.w.push(0.0);
            p.rho.push(1000.0);
            p.p.push(0.0);
            p.m.push(2.0);
        }
        p
    }

    #[test]
    fn derived_quantities_have_their_closed_forms() {
        // 201 fluid particles at x = 0, 0.01, …, 2.0, z = x / 2.
        let xs: Vec<f64> = (0..=200).map(|i| i as f64 * 0.01).collect();
        let zs: Vec<f64> = xs.iter().map(|x| x / 2.0).collect();
        let p = frame(&xs, &zs);
        let r = 0..p.len();
        // 99.5th percentile of 201 sorted values: index floor(200·0.995) = 199.
        assert!((front(&p, r.clone()) - 1.99).abs() < 1e-12);
        // Σ ½ m u² = 201 · ½ · 2 · 1.
        assert!((kinetic(&p, r.clone()) - 201.0).abs() < 1e-12);
        // Σ m g z = 2 g Σ z = 2 g (Σ x)/2 = g · 201.
        assert!((potential(&p, r.clone()) - GRAVITY * 201.0).abs() < 1e-9);
        let c = centre(&p, r.clone());
        assert!((c[0] - 1.0).abs() < 1e-12 && (c[2] - 0.5).abs() < 1e-12 && c[1] == 0.0);
        // Bins of 0.5 m: 50 particles of volume 2/1000 in [0, 0.5) (floating point places
        // x = 0.5 in the second bin) make a depth of 50 · 0.002 / 0.5 = 0.2 m; the last bin
        // [2, 2.5) holds one particle.
        let s = surface_profile(&p, r.clone(), 0.5, 1.0);
        assert_eq!(s.len(), 5);
        assert!((s[&0] - 0.2).abs() < 1e-12, "{s:?}");
        assert!((s[&4] - 0.004).abs() < 1e-12, "{s:?}");
        // A splash (one particle thrown up) leaves the profile alone; moving it to another
        // bin changes both bins by its volume over the bin area.
        let mut q = p.clone();
        q.z[60] = 0.9;
        assert_eq!(
            surface_difference(&surface_profile(&q, r.clone(), 0.5, 1.0), &s),
            0.0
        );
        q.x[60] = 1.7;
        let sq = surface_profile(&q, r.clone(), 0.5, 1.0);
        assert!((surface_difference(&sq, &s) - 0.004).abs() < 1e-12);
        // In 3D the plan area includes the width.
        let s3 = surface_profile(&p, r, 0.5, 2.0);
        assert!((s3[&0] - 0.1).abs() < 1e-12);
    }
}
