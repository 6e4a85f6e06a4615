//! The direction-dependent mixing lengths of the modified SPS closure of Gabreil et al.
//! (2022), as pure functions of the boundary distances (docs/rough-channel.md §3.2).
//!
//! Axes are ours (SPHysics'): x streamwise, y lateral, z vertical; the paper's (x, y, z) is
//! our (x, z, y). Distances: height above the numerical bed (the zero-velocity datum, h_d
//! below the sphere crest) and distance to the nearer side wall. The solver uses them
//! through the mixing-length SPS viscosity (`i_viscos` = 4,
//! [`crate::solver::viscosity::LaminarMixingSps`]).

pub use crate::io::options::MixingVariant;

/// Von Kármán's constant.
pub const KAPPA: f64 = 0.40;

/// A2's intensity ratios (streamwise, lateral, vertical in our axes), scaled so that
/// ½(s_x² + s_z²) = 1.
const A2_SCALE: [f64; 3] = {
    // 2.30, 1.63, 1.27 over √(½(2.30² + 1.27²)).
    let n = 1.8578078479756726;
    [2.30 / n, 1.63 / n, 1.27 / n]
};

/// Direction-dependent mixing lengths in a channel of depth `depth` (the mean depth H above the
/// datum) and width `width` (B, side walls at y = 0 and y = B).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MixingLength {
    /// H (m).
    pub depth: f64,
    /// B (m).
    pub width: f64,
    /// κ.
    pub kappa: f64,
    /// Which distribution.
    pub variant: MixingVariant,
}

impl MixingLength {
    /// The model's defaults (κ = 0.4, directional lengths).
    pub fn new(depth: f64, width: f64) -> Self {
        Self {
            depth,
            width,
            kappa: KAPPA,
            variant: MixingVariant::Directional,
        }
    }

    /// (l_x, l_y, l_z) in our axes (streamwise, lateral, vertical) at lateral position `y` and
    /// height `z` above the datum. Zero at and outside the walls, the bed and the surface.
    /// A width of 0 means no side walls (2D): the middle-zone form everywhere.
    pub fn lengths(&self, y: f64, z: f64) -> [f64; 3] {
        let wall = if self.width > 0.0 {
            y.min(self.width - y)
        } else {
            f64::INFINITY
        };
        if z <= 0.0 || z >= self.depth || wall <= 0.0 {
            return [0.0; 3];
        }
        let fs = (1.0 - z / self.depth).max(0.0).sqrt();
        let m = z.min(wall);
        let l = self.kappa * fs * m;
        match self.variant {
            MixingVariant::Directional => [l, l, self.kappa * fs * (z * m).sqrt()],
            MixingVariant::Isotropic => [l, l, l],
            MixingVariant::Anisotropic => {
                let lz = self.kappa * fs * (z * m).sqrt();
                [A2_SCALE[0] * l, A2_SCALE[1] * l, A2_SCALE[2] * lz]
            }
            MixingVariant::BedOnly => [self.kappa * fs * z; 3],
        }
    }

    /// The coefficient ½(l_i² + l_j²) of stress component (i, j) (our axes, 0 = x, 1 = y,
    /// 2 = z); for i = j it is l_i².
    pub fn coefficient(l: &[f64; 3], i: usize, j: usize) -> f64 {
        0.5 * (l[i] * l[i] + l[j] * l[j])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mixing_lengths_vanish_at_walls_and_follow_the_log_law_in_the_middle() {
        let ml = MixingLength::new(0.044, 0.46);
        for z in [0.0, 0.044, 0.05, -0.001] {
            assert_eq!(ml.lengths(0.2, z), [0.0; 3], "z = {z}");
        }
        for y in [0.0, 0.46, -0.01] {
            assert_eq!(ml.lengths(y, 0.02), [0.0; 3], "y = {y}");
        }
        // Middle zone (d_w ≥ d_b): all three equal κ z √(1 − z/H).
        for z in [0.001, 0.01, 0.03, 0.043] {
            let l = ml.lengths(0.23, z);
            let lb = KAPPA * z * (1.0 - z / 0.044).sqrt();
            for li in l {
                assert!((li - lb).abs() < 1e-15, "{l:?} vs {lb}");
            }
        }
        // Edge zone at d_w = 5 mm, z = 20 mm: l_x = l_y = κ F_s d_w, l_z = κ F_s √(z d_w).
        let (y, z) = (0.005, 0.02);
        let fs = (1.0 - z / 0.044f64).sqrt();
        let l = ml.lengths(y, z);
        assert!((l[0] - KAPPA * fs * y).abs() < 1e-15);
        assert!((l[1] - KAPPA * fs * y).abs() < 1e-15);
        assert!((l[2] - KAPPA * fs * (z * y).sqrt()).abs() < 1e-15);
        // Continuous at the zone boundary d_w = d_b.
        let a = ml.lengths(0.01 - 1e-9, 0.01);
        let b = ml.lengths(0.01 + 1e-9, 0.01);
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-9);
        }
        assert_eq!(MixingLength::coefficient(&[1.0, 2.0, 3.0], 0, 2), 5.0);
    }

    #[test]
    fn a2_keeps_the_middle_zone_shear_length_and_a3_ignores_the_walls() {
        let mut ml = MixingLength::new(0.044, 0.46);
        let base = ml.lengths(0.23, 0.01);
        ml.variant = MixingVariant::Anisotropic;
        let a2 = ml.lengths(0.23, 0.01);
        let c = |l: &[f64; 3]| MixingLength::coefficient(l, 0, 2);
        assert!((c(&a2) / c(&base) - 1.0).abs() < 1e-12);
        assert!((a2[0] / a2[2] - 2.30 / 1.27).abs() < 1e-12);
        ml.variant = MixingVariant::BedOnly;
        let z = 0.02;
        let lb = KAPPA * z * (1.0 - z / 0.044f64).sqrt();
        for l in ml.lengths(0.003, z) {
            assert!((l - lb).abs() < 1e-15);
        }
    }
}
