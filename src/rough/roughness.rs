//! The roughness layer of Gabreil et al. (2022): the exposed sphere caps of the bed's top
//! layer, their frontal-area density and the drag body force on the fluid next to the bed and
//! the side walls (docs/rough-channel.md §4), as pure functions.
//!
//! Axes are ours: x streamwise, y lateral (side walls at y = 0 and y = B), z vertical (the
//! datum, h_d below the crest, at z = 0). The solver applies the drag after each force
//! evaluation ([`crate::rough::drag`]).

pub use crate::io::options::{DragSampling, DragVariant};

/// A height on the sphere cap for [`Roughness`]'s chord integrals: t = s − s_c (clamped to
/// ±r), q = √(r² − t²), asin = asin(t/r), the radius r and the centre's height s_c.
#[derive(Debug, Clone, Copy)]
struct CapPoint {
    t: f64,
    q: f64,
    asin: f64,
    r: f64,
    sc: f64,
}

/// Which boundary a fluid particle's drag and resistance are counted against (the Yang & Lim
/// division line z = k·d_w from each bottom corner).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Subregion {
    /// Below the division lines.
    Bed,
    /// Above a division line, next to a side wall.
    Wall,
}

/// The roughness layer: spheres of diameter `diameter` in a close-packed hexagonal layer,
/// exposed `h_d` above the datum, with drag coefficient `c_d`, and the bed/wall ratio `k` of
/// the Yang & Lim division lines (docs/rough-channel.md §4.2, §4.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Roughness {
    /// D (m).
    pub diameter: f64,
    /// h_d (m): crest height above the datum.
    pub h_d: f64,
    /// C_d.
    pub c_d: f64,
    /// k = u*_bed / u*_wall.
    pub k: f64,
    /// Which form of the drag.
    pub variant: DragVariant,
    /// Sampling of a_f: 0 = at the particle (docs/rough-channel.md §4.2 as written); > 0 = averaged over the
    /// particle's layer of this thickness (dx), the first layer's from the datum, so that the
    /// layers' sum is ∫₀^{h_d} a_f ds = A_d/A_τ at any resolution (a *choice*: with dx ≳ h_d the
    /// point sample misses most of the layer, or all of it when dx > h_d).
    pub cell: f64,
    /// With `cell` set: charge the first layer's drag (cells reaching down to the datum) at the
    /// cap's own velocity, u(s) = u_p · min(s/s_p, 1) linear from zero at the datum to the
    /// particle's velocity u_p at its height s_p, instead of at u_p over the whole cap
    /// (`sampling` 2; a *choice* of sphysics-rs, not the paper's: docs/rough-channel.md
    /// §4.2). Higher layers keep the layer average.
    pub profile: bool,
}

impl Roughness {
    /// The roughness of a run's INDAT block at spacing `dx`; `None` for a smooth bed (C_d or
    /// D zero). SPHysics: none (sphysics-rs's flume).
    pub fn of(r: &crate::io::indat::RoughChannel, dx: f64) -> Option<Self> {
        (r.c_d > 0.0 && r.diameter > 0.0).then(|| Self {
            diameter: r.diameter,
            h_d: r.h_d,
            c_d: r.c_d,
            k: r.k,
            // The code is checked when the block is read; an unknown one falls back to the
            // default rather than panicking here.
            variant: DragVariant::from_code(r.drag).unwrap_or_default(),
            cell: if r.sampling >= 1 { dx } else { 0.0 },
            profile: r.sampling == 2,
        })
    }

    /// Sphere radius R.
    pub fn radius(&self) -> f64 {
        0.5 * self.diameter
    }

    /// Chord of the exposed cap at height `s` above the datum (0 outside 0 ≤ s ≤ h_d).
    pub fn chord(&self, s: f64) -> f64 {
        if !(0.0..=self.h_d).contains(&s) {
            return 0.0;
        }
        let r = self.radius();
        let sc = self.h_d - r;
        2.0 * (r * r - (s - sc) * (s - sc)).max(0.0).sqrt()
    }

    /// F(b) − F(a) for an antiderivative F of the cap's chord times a weight, with a and b
    /// clipped to the cap (0 ≤ s ≤ h_d); `antiderivative` receives s's [`CapPoint`].
    fn over_cap(&self, a: f64, b: f64, antiderivative: impl Fn(CapPoint) -> f64) -> f64 {
        let (a, b) = (a.max(0.0), b.min(self.h_d));
        if b <= a {
            return 0.0;
        }
        let r = self.radius();
        let sc = self.h_d - r;
        let f = |s: f64| {
            let t = (s - sc).clamp(-r, r);
            antiderivative(CapPoint {
                t,
                q: (r * r - t * t).max(0.0).sqrt(),
                asin: (t / r).asin(),
                r,
                sc,
            })
        };
        f(b) - f(a)
    }

    /// ∫_a^b c(s) ds over the exposed cap (clipped to 0 ≤ s ≤ h_d).
    pub fn chord_integral(&self, a: f64, b: f64) -> f64 {
        self.over_cap(a, b, |p| p.t * p.q + p.r * p.r * p.asin)
    }

    /// ∫_a^b c(s) s² ds over the exposed cap (clipped to 0 ≤ s ≤ h_d), in closed form.
    pub fn chord_moment2(&self, a: f64, b: f64) -> f64 {
        // With t = s − s_c and c = 2√(r² − t²): c s² = 2√(r² − t²)(t² + 2 s_c t + s_c²).
        self.over_cap(a, b, |CapPoint { t, q, asin, r, sc }| {
            let f0 = 0.5 * (t * q + r * r * asin);
            let f1 = -q * q * q / 3.0;
            let f2 = t * (2.0 * t * t - r * r) * q / 8.0 + r.powi(4) * asin / 8.0;
            2.0 * (f2 + 2.0 * sc * f1 + sc * sc * f0)
        })
    }

    /// The frontal-area density of a particle at distance `s` from the datum: a_f(s), or
    /// its mean over the particle's layer when [`Roughness::cell`] is set; with
    /// [`Roughness::profile`], in the first layer, that mean weighted by (u(s)/u_p)² =
    /// min(s/s_p, 1)², so that the drag ½ C_d a u_p|u_p| is the cap's own velocity's.
    pub fn particle_density(&self, s: f64) -> f64 {
        if self.cell > 0.0 {
            let dx = self.cell;
            let first = s < 1.5 * dx;
            let lo = if first { 0.0 } else { s - 0.5 * dx };
            let hi = s + 0.5 * dx;
            let integral = if self.profile && first && s > 0.0 {
                self.chord_moment2(0.0, s) / (s * s) + self.chord_integral(s, hi)
            } else {
                self.chord_integral(lo, hi)
            };
            integral / (self.planar_area() * dx)
        } else {
            self.area_density(s)
        }
    }

    /// A_d: frontal area of the exposed cap, ∫₀^{h_d} c ds.
    pub fn frontal_area(&self) -> f64 {
        let r = self.radius();
        let h = self.h_d.min(self.diameter);
        r * r * ((r - h) / r).acos() - (r - h) * (2.0 * r * h - h * h).max(0.0).sqrt()
    }

    /// A_τ: planar area per sphere of a close-packed hexagonal layer, (√3/2) D².
    pub fn planar_area(&self) -> f64 {
        0.5 * 3f64.sqrt() * self.diameter * self.diameter
    }

    /// W_d(s) = h_d c(s) / A_d: the layer shape function, mean 1 over the layer.
    pub fn shape(&self, s: f64) -> f64 {
        self.h_d * self.chord(s) / self.frontal_area()
    }

    /// Frontal-area density a_f(s) = c(s) / A_τ (1/m).
    pub fn area_density(&self, s: f64) -> f64 {
        self.chord(s) / self.planar_area()
    }

    /// The self-consistent default k = 1 + √(1 − 2H/B) (docs/rough-channel.md §4.3), for H ≤ B/2.
    pub fn default_k(depth: f64, width: f64) -> f64 {
        1.0 + (1.0 - 2.0 * depth / width).max(0.0).sqrt()
    }

    /// The subregion of a point at lateral position `y`, height `z` (channel width `width`).
    pub fn subregion(&self, y: f64, z: f64, width: f64) -> Subregion {
        let wall = y.min(width - y);
        if z <= self.k * wall {
            Subregion::Bed
        } else {
            Subregion::Wall
        }
    }

    /// Whether B2's point (`along`, `across`) of a wall-parallel plane at distance `s` from
    /// the datum lies inside a sphere of the hexagonal layer (rows along `along`, centres
    /// h_d − R from the datum).
    fn inside_sphere(&self, along: f64, across: f64, s: f64) -> bool {
        let d = self.diameter;
        let r = self.radius();
        let sc = self.h_d - r;
        let row = 0.5 * 3f64.sqrt() * d;
        let j0 = (across / row).round() as i64;
        for j in j0 - 1..=j0 + 1 {
            let off = if j.rem_euclid(2) == 1 { 0.5 * d } else { 0.0 };
            let yc = j as f64 * row;
            let i0 = ((along - off) / d).round() as i64;
            for i in i0 - 1..=i0 + 1 {
                let xc = off + i as f64 * d;
                let q = (along - xc).powi(2) + (across - yc).powi(2) + (s - sc).powi(2);
                if q < r * r {
                    return true;
                }
            }
        }
        false
    }

    /// Drag acceleration of a fluid particle at (`x`, `y`, `z`) with velocity `u` (our axes)
    /// in a channel of width `width`, and its subregion: the bed drag on (u_x, u_y) below the
    /// division line z ≤ k·d_w, the wall drag (scaled 1/k²) on (u_x, u_z) above it.
    pub fn acceleration(
        &self,
        x: f64,
        y: f64,
        z: f64,
        u: [f64; 3],
        width: f64,
    ) -> ([f64; 3], Subregion) {
        let wall = y.min(width - y);
        let region = self.subregion(y, z, width);
        if z <= 0.0 || wall <= 0.0 {
            return ([0.0; 3], region);
        }
        let (mut ut, s, scale, across) = match region {
            Subregion::Bed => ([u[0], u[1], 0.0], z, 1.0, y),
            Subregion::Wall => {
                if self.variant == DragVariant::NoWall {
                    return ([0.0; 3], region);
                }
                ([u[0], 0.0, u[2]], wall, 1.0 / (self.k * self.k), z)
            }
        };
        let reach = if self.cell > 0.0 && self.variant != DragVariant::Resolved {
            0.5 * self.cell
        } else {
            0.0
        };
        if s >= self.h_d + reach {
            return ([0.0; 3], region);
        }
        let density = if self.variant == DragVariant::Resolved {
            if !self.inside_sphere(x, across, s) {
                return ([0.0; 3], region);
            }
            4.0 / (std::f64::consts::PI * self.chord(s).max(1e-12 * self.diameter))
        } else {
            self.particle_density(s)
        };
        let speed = if self.variant == DragVariant::FullSpeed {
            (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt()
        } else {
            (ut[0] * ut[0] + ut[1] * ut[1] + ut[2] * ut[2]).sqrt()
        };
        let f = -scale * 0.5 * self.c_d * density * speed;
        for c in &mut ut {
            *c *= f;
        }
        (ut, region)
    }
}

/// The area of a circular segment of height `h` on a circle of radius `r`, ½r²(θ − sin θ)
/// (an independent form of [`Roughness::frontal_area`], for the tests).
pub fn cap_area(r: f64, h: f64) -> f64 {
    let theta = 2.0 * ((r - h) / r).acos();
    0.5 * r * r * (theta - theta.sin())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layer(h_d: f64) -> Roughness {
        Roughness {
            diameter: 0.025,
            h_d,
            c_d: 0.45,
            k: 1.9,
            variant: DragVariant::Layer,
            cell: 0.0,
            profile: false,
        }
    }

    #[test]
    fn roughness_geometry_matches_the_spec_table() {
        // docs/rough-channel.md §4.2: A_d/A_τ = 0.250 (h_d = 8 mm), 0.167 (6 mm); A_τ = 541.3 mm²;
        // a_f(0) = 43.1 and 39.5 1/m, mean a_f = 31.3 and 27.9 1/m.
        for (h_d, ratio, af0, mean) in [(0.008, 0.250, 43.1, 31.3), (0.006, 0.167, 39.5, 27.9)] {
            let r = layer(h_d);
            assert!((r.planar_area() * 1e6 - 541.3).abs() < 0.05);
            assert!((r.frontal_area() / r.planar_area() - ratio).abs() < 5e-4);
            assert!(
                (r.area_density(0.0) - af0).abs() < 0.05,
                "{}",
                r.area_density(0.0)
            );
            let mean_af = r.frontal_area() / r.planar_area() / h_d;
            assert!((mean_af - mean).abs() < 0.05, "{mean_af}");
            // A_d is the integral of the chord; W_d averages to 1 over the layer.
            let n = 20_000;
            let ds = h_d / n as f64;
            let (mut a, mut w) = (0.0, 0.0);
            for i in 0..n {
                let s = (i as f64 + 0.5) * ds;
                a += r.chord(s) * ds;
                w += r.shape(s) * ds / h_d;
            }
            assert!((a / r.frontal_area() - 1.0).abs() < 1e-6);
            assert!((w - 1.0).abs() < 1e-6);
            assert!((cap_area(r.radius(), h_d) / r.frontal_area() - 1.0).abs() < 1e-12);
            assert_eq!(r.chord(h_d + 1e-9), 0.0);
            assert!(r.chord(h_d) < 1e-12, "zero at the crest");
        }
    }

    #[test]
    fn cell_averaged_density_sums_to_the_frontal_area_ratio_at_any_spacing() {
        for h_d in [0.008, 0.006] {
            let r0 = layer(h_d);
            let n = 20_000;
            let ds = h_d / n as f64;
            let num: f64 = (0..n).map(|i| r0.chord((i as f64 + 0.5) * ds) * ds).sum();
            assert!((r0.chord_integral(0.0, h_d) / num - 1.0).abs() < 1e-6);
            for dx in [0.0015, 0.0025, 0.0055, 0.0085] {
                let r = Roughness { cell: dx, ..r0 };
                let sum: f64 = (1..20)
                    .map(|k| r.particle_density(k as f64 * dx) * dx)
                    .sum();
                let want = r.frontal_area() / r.planar_area();
                assert!(
                    (sum / want - 1.0).abs() < 1e-9,
                    "h_d {h_d} dx {dx}: {sum} vs {want}"
                );
            }
        }
    }

    #[test]
    fn default_k_matches_the_spec_table() {
        for (h, k) in [
            (0.044, 1.899),
            (0.054, 1.875),
            (0.072, 1.829),
            (0.102, 1.746),
        ] {
            assert!((Roughness::default_k(h, 0.46) - k).abs() < 5e-4, "{h}");
        }
    }

    #[test]
    fn drag_is_the_spec_formula_and_splits_at_the_division_line() {
        let r = layer(0.008);
        let b = 0.46;
        let u = [0.3, 0.02, -0.01];
        // Bed subregion (z ≤ k d_w): acts on (u_x, u_y).
        let (y, z) = (0.2, 0.004);
        let (a, reg) = r.acceleration(0.0, y, z, u, b);
        assert_eq!(reg, Subregion::Bed);
        let ut = (u[0] * u[0] + u[1] * u[1]).sqrt();
        let want = -0.5 * 0.45 * r.area_density(z) * ut;
        assert!((a[0] - want * u[0]).abs() < 1e-15 && (a[1] - want * u[1]).abs() < 1e-15);
        assert_eq!(a[2], 0.0);
        // Wall subregion (z > k d_w): acts on (u_x, u_z), scaled by 1/k².
        let (y, z) = (0.002, 0.03);
        let (a, reg) = r.acceleration(0.0, y, z, u, b);
        assert_eq!(reg, Subregion::Wall);
        let ut = (u[0] * u[0] + u[2] * u[2]).sqrt();
        let want = -0.5 * 0.45 * r.area_density(0.002) * ut / (1.9 * 1.9);
        assert!((a[0] - want * u[0]).abs() < 1e-15 && (a[2] - want * u[2]).abs() < 1e-15);
        assert_eq!(a[1], 0.0);
        // Above the crest and beyond h_d from the wall: no drag.
        assert_eq!(r.acceleration(0.0, 0.2, 0.009, u, b).0, [0.0; 3]);
        assert_eq!(r.acceleration(0.0, 0.05, 0.03, u, b).0, [0.0; 3]);
        // B1: the full speed; B3: no wall drag.
        let full = Roughness {
            variant: DragVariant::FullSpeed,
            ..r
        };
        let (a, _) = full.acceleration(0.0, 0.2, 0.004, u, b);
        let speed = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
        let want = -0.5 * 0.45 * r.area_density(0.004) * speed;
        assert!((a[0] - want * u[0]).abs() < 1e-15 && a[2] == 0.0);
        let nowall = Roughness {
            variant: DragVariant::NoWall,
            ..r
        };
        assert_eq!(nowall.acceleration(0.0, 0.002, 0.03, u, b).0, [0.0; 3]);
        assert_eq!(
            nowall.acceleration(0.0, 0.2, 0.004, u, b),
            r.acceleration(0.0, 0.2, 0.004, u, b)
        );
    }

    #[test]
    fn cap_velocity_drag_is_the_chord_weighted_drag_of_the_linear_profile() {
        // Sampling 2: in the first layer the drag is ½ C_d/(A_τ dx) ∫ c(s) u(s)² ds with
        // u(s) = u_p min(s/s_p, 1); above it the layer average is unchanged. Checked against
        // midpoint quadrature of the chord, independent of the closed forms.
        let quad = |r: &Roughness, a: f64, b: f64, w: &dyn Fn(f64) -> f64| {
            let n = 200_000;
            let ds = (b - a) / n as f64;
            (0..n)
                .map(|i| {
                    let s = a + (i as f64 + 0.5) * ds;
                    r.chord(s) * w(s) * ds
                })
                .sum::<f64>()
        };
        for h_d in [0.006, 0.008] {
            let r0 = layer(h_d);
            for (a, b) in [
                (0.0f64, h_d),
                (0.001, 0.004),
                (-0.002, 0.003),
                (0.005, 0.02),
            ] {
                let want = quad(&r0, a.max(0.0), b.min(h_d), &|s| s * s);
                let got = r0.chord_moment2(a, b);
                assert!(
                    (got - want).abs() <= 1e-6 * want.abs().max(1e-12),
                    "{a} {b}"
                );
            }
            for dx in [0.0015, 0.0025, 0.0055, 0.0085] {
                let layer_avg = Roughness { cell: dx, ..r0 };
                let r = Roughness {
                    profile: true,
                    ..layer_avg
                };
                let u = [0.3f64, 0.02, 0.0];
                let ut = (u[0] * u[0] + u[1] * u[1]).sqrt();
                for sp in [0.3 * dx, dx, 1.4 * dx, 2.0 * dx, 3.0 * dx] {
                    let (a, reg) = r.acceleration(0.0, 0.2, sp, u, 0.46);
                    assert_eq!(reg, Subregion::Bed);
                    let plain = layer_avg.acceleration(0.0, 0.2, sp, u, 0.46).0;
                    if sp >= 1.5 * dx || sp >= h_d + 0.5 * dx {
                        // Higher layers, and particles beyond the drag's reach, unchanged.
                        assert_eq!(a, plain, "dx {dx} s_p {sp}");
                        continue;
                    }
                    let w = |s: f64| (s / sp).min(1.0).powi(2);
                    let integral = quad(&r, 0.0, (sp + 0.5 * dx).min(h_d), &w);
                    let want = -0.5 * 0.45 * integral / (r.planar_area() * dx) * ut * u[0];
                    assert!(
                        (a[0] / want - 1.0).abs() < 1e-6,
                        "h_d {h_d} dx {dx} s_p {sp}: {} vs {want}",
                        a[0]
                    );
                    // The cap below the particle moves slower than the particle.
                    assert!(a[0].abs() < plain[0].abs());
                }
            }
        }
        // INDAT's sampling 2 is the layer average with the profile; 1 without it.
        for (code, cell, profile) in [(0, 0.0, false), (1, 0.0085, false), (2, 0.0085, true)] {
            let rc = crate::io::indat::RoughChannel {
                c_d: 0.53,
                diameter: 0.025,
                h_d: 0.006,
                sampling: code,
                ..Default::default()
            };
            let r = Roughness::of(&rc, 0.0085).unwrap();
            assert_eq!((r.cell, r.profile), (cell, profile), "sampling {code}");
        }
    }

    #[test]
    fn resolved_drag_has_the_layer_drag_as_its_plane_average() {
        // B2: averaged over one hexagonal cell of the plane, the drag density equals c(s)/A_τ.
        let r = Roughness {
            variant: DragVariant::Resolved,
            ..layer(0.008)
        };
        let u = [0.3, 0.0, 0.0];
        let (d, row) = (0.025, 0.5 * 3f64.sqrt() * 0.025);
        for s in [0.001, 0.004, 0.007] {
            let n = 400;
            let mut sum = 0.0;
            for i in 0..n {
                for j in 0..n {
                    let x = (i as f64 + 0.5) / n as f64 * d;
                    let y = 0.1 + (j as f64 + 0.5) / n as f64 * 2.0 * row;
                    sum += r.acceleration(x, y, s, u, 0.46).0[0];
                }
            }
            let mean = sum / (n * n) as f64;
            let want = -0.5 * 0.45 * r.area_density(s) * 0.3 * 0.3;
            assert!(
                (mean / want - 1.0).abs() < 0.02,
                "s = {s}: {mean} vs {want}"
            );
        }
    }
}
