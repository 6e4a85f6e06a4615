//! Repulsive-force walls (Monaghan & Kos with the Rogers & Dalrymple modification, `iBC` = 1;
//! docs/solver/boundaries.md §2–§3): the frame of every boundary particle — normal,
//! tangent(s) and the spacings to its neighbours along the wall — and the force a wall
//! particle puts on an approaching fluid particle. SPHysics: `updateNormals_2D`,
//! `monaghanBC_2D`, the `celij/self_BC_Monaghan` pair routines.
//!
//! The frames are recomputed from the pointers of `NORMALS.init` and the current positions
//! at start-up (the normals stored in the file are overwritten, as SPHysics does) and after
//! every paddle update ([`Walls::update`]). In 3D each particle also has j±1 neighbours: the
//! second tangent s = (r_{j+1} − r_{j−1})/|·|, the normal n = t × s, and the tangential factor
//! is the product of the factors along t and along s, each with its own spacing
//! (docs/3d.md §1).

use crate::error::{Error, Location, Result};
use crate::io::normals::Normals;
use crate::solver::neighbours::Periodic;
use nalgebra::SVector;
use std::path::Path;

/// The constants of the wall force, from INDAT. SPHysics: `h`, `h_SWL`, `coef`, `cs0`,
/// `visc_wall`, `grz`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WallConsts {
    /// Smoothing length. SPHysics: `h`.
    pub h: f64,
    /// Still-water depth. SPHysics: `h_SWL`.
    pub h_swl: f64,
    /// β = coef/10. SPHysics: `coef`.
    pub beta: f64,
    /// Reference sound speed √(γB/ρ0). SPHysics: `cs0`.
    pub cs0: f64,
    /// Wall viscosity. SPHysics: `visc_wall`.
    pub visc_wall: f64,
    /// |g| (9.81). SPHysics: `grz`.
    pub g: f64,
}

/// The frames of the boundary particles of a repulsive-wall run, one Vec per attribute
/// (empty for dynamic boundaries).
#[derive(Debug, Clone, Default)]
pub struct Walls<const D: usize> {
    /// Unit normals, pointing into the fluid. SPHysics: `xnb, (ynb,) znb`.
    pub n: Vec<SVector<f64, D>>,
    /// Tangents from the i−1 to the i+1 neighbour. SPHysics: `xtb, ..` (2D: from n).
    pub t: Vec<SVector<f64, D>>,
    /// Second tangents from the j−1 to the j+1 neighbour (3D; zero in 2D). SPHysics: `xsb, ..`.
    pub s: Vec<SVector<f64, D>>,
    /// Spacings to the i−1 and j−1 neighbours. SPHysics: `deltaBack`.
    pub back: Vec<[f64; 2]>,
    /// Spacings to the i+1 and j+1 neighbours. SPHysics: `deltaForward`.
    pub fwd: Vec<[f64; 2]>,
    /// 0-based i−1, i+1, j−1, j+1 neighbours (the j pair repeats the particle in 2D).
    /// SPHysics: `iBP_Pointer_Info(:,3..6)`.
    ptr: Vec<[usize; 4]>,
    /// The force's constants (all zero for dynamic boundaries).
    pub consts: WallConsts,
}

impl<const D: usize> Walls<D> {
    /// The frames of the `nb` boundary particles at positions `x`, from the pointers of
    /// `normals` (read from `file`); the stored normals are not used.
    pub fn new(
        normals: &Normals,
        file: &Path,
        x: &[SVector<f64, D>],
        nb: usize,
        consts: WallConsts,
        per: &Periodic<D>,
    ) -> Result<Self> {
        let (_, np, _) = Normals::layout(normals.dim);
        if normals.len() != nb || np != if D == 3 { 6 } else { 4 } {
            return Err(Error::Inconsistent {
                location: Location::new(file, 0),
                message: format!(
                    "NORMALS.init lists {} boundary particles in {}D, INDAT has nb = {nb} in {D}D",
                    normals.len(),
                    if np == 6 { 3 } else { 2 }
                ),
            });
        }
        let mut ptr = Vec::with_capacity(nb);
        for k in 0..nb {
            let row = &normals.pointers[k * np..(k + 1) * np];
            let mut p = [k; 4];
            for (j, slot) in p.iter_mut().enumerate().take(if D == 3 { 4 } else { 2 }) {
                let v = row[2 + j];
                if v < 1 || v as usize > nb {
                    return Err(Error::parse(
                        Location::new(file, k + 1),
                        format!(
                            "NORMALS.init pointer {} of boundary particle {}",
                            j + 3,
                            k + 1
                        ),
                        format!("a boundary particle 1..{nb}"),
                        v.to_string(),
                    ));
                }
                *slot = (v - 1) as usize;
            }
            ptr.push(p);
        }
        let zero = SVector::<f64, D>::zeros();
        let mut w = Self {
            n: vec![zero; nb],
            t: vec![zero; nb],
            s: vec![zero; nb],
            back: vec![[0.0; 2]; nb],
            fwd: vec![[0.0; 2]; nb],
            ptr,
            consts,
        };
        w.update(x, 0..nb, per);
        Ok(w)
    }

    /// Whether the run has repulsive walls.
    pub fn is_empty(&self) -> bool {
        self.n.is_empty()
    }

    /// Recomputes the frames of the boundary particles in `range` from the positions `x`
    /// (docs/solver/boundaries.md §2). SPHysics: `updateNormals_2D`.
    pub fn update(
        &mut self,
        x: &[SVector<f64, D>],
        range: std::ops::Range<usize>,
        per: &Periodic<D>,
    ) {
        let h = self.consts.h;
        for k in range {
            let [ib, if_, jb, jf] = self.ptr[k];
            let (ti, bi, fi) = axis(x, k, ib, if_, per, h);
            if D == 3 {
                let (sj, bj, fj) = axis(x, k, jb, jf, per, h);
                let (t, s) = (unit(ti), unit(sj));
                let mut n = SVector::<f64, D>::zeros();
                n[0] = t[1] * s[2] - t[2] * s[1];
                n[1] = t[2] * s[0] - t[0] * s[2];
                n[2] = t[0] * s[1] - t[1] * s[0];
                self.n[k] = n;
                self.t[k] = t;
                self.s[k] = s;
                self.back[k] = [bi, bj];
                self.fwd[k] = [fi, fj];
            } else {
                let l = ti.norm();
                let mut n = SVector::<f64, D>::zeros();
                if l > 0.0 {
                    n[0] = -ti[1] / l;
                    n[1] = ti[0] / l;
                }
                let mut t = SVector::<f64, D>::zeros();
                t[0] = n[1];
                t[1] = -n[0];
                self.n[k] = n;
                self.t[k] = t;
                self.back[k] = [bi, 1.0];
                self.fwd[k] = [fi, 1.0];
            }
        }
    }

    /// The acceleration boundary particle `w` (at `xw`, moving with `vw`) puts on a fluid
    /// particle at `xf` with velocity `vf` and sound speed `cf`, `d` = x_f − x_w
    /// (docs/solver/boundaries.md §3). Zero outside the wall particle's reach. SPHysics:
    /// `monaghanBC_2D`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn force(
        &self,
        w: usize,
        d: SVector<f64, D>,
        xf_z: f64,
        vf: SVector<f64, D>,
        cf: f64,
        xw_z: f64,
        vw: SVector<f64, D>,
    ) -> SVector<f64, D> {
        let c = &self.consts;
        let n = self.n[w];
        let psi = d.dot(&n);
        let q = psi / (2.0 * c.h);
        let along = d - psi * n;
        let xi = along.dot(&self.t[w]);
        let db = if xi > 0.0 {
            self.fwd[w][0]
        } else {
            self.back[w][0]
        };
        if !(psi > 0.0 && q < 1.0 && xi.abs() < db) {
            return SVector::zeros();
        }
        let mut p = 0.5 * (1.0 + (std::f64::consts::PI * xi.abs() / db).cos());
        if D == 3 {
            let eta = along.dot(&self.s[w]);
            let dbj = if eta > 0.0 {
                self.fwd[w][1]
            } else {
                self.back[w][1]
            };
            if eta.abs() >= dbj {
                return SVector::zeros();
            }
            p *= 0.5 * (1.0 + (std::f64::consts::PI * eta.abs() / dbj).cos());
        }
        let un = (vf - vw).dot(&n);
        let b2 = c.beta * c.beta;
        let a = if un > 0.0 {
            (0.01 * cf * cf / b2 - cf * un / c.beta) / c.h
        } else {
            0.01 * cf * cf / b2 / c.h
        };
        let head = vw.norm_squared() / (2.0 * c.g * c.h_swl);
        let depth = (1.0 - xw_z / c.h_swl).abs();
        let ez = if depth > 0.98 {
            1.0
        } else if xf_z > c.h_swl {
            0.02 + head
        } else {
            0.02 + depth + head
        };
        let ev = if un > 0.0 {
            0.0
        } else {
            (40.0 * un.abs() / c.cs0).min(1.0)
        };
        n * (p * a * (ez + ev) * (1.0 - q) / q.sqrt())
    }
}

/// The tangent r_next − r_prev of particle `k` along one wall direction (a self-pointer
/// mirrors the other neighbour through k) and the backward and forward spacings (10⁻³ h when
/// zero); periodic-corrected.
fn axis<const D: usize>(
    x: &[SVector<f64, D>],
    k: usize,
    prev: usize,
    next: usize,
    per: &Periodic<D>,
    h: f64,
) -> (SVector<f64, D>, f64, f64) {
    let c = x[k];
    let df_raw = if next == k {
        None
    } else {
        Some(per.delta(&x[next], &c))
    };
    let db_raw = if prev == k {
        None
    } else {
        Some(per.delta(&c, &x[prev]))
    };
    let zero = SVector::<f64, D>::zeros();
    let (df, db) = match (df_raw, db_raw) {
        (Some(f), Some(b)) => (f, b),
        (Some(f), None) => (f, f),
        (None, Some(b)) => (b, b),
        (None, None) => (zero, zero),
    };
    let floor = |l: f64| if l == 0.0 { 1e-3 * h } else { l };
    (df + db, floor(db.norm()), floor(df.norm()))
}

/// v/|v| (zero for a zero vector).
fn unit<const D: usize>(v: SVector<f64, D>) -> SVector<f64, D> {
    let l = v.norm();
    if l > 0.0 {
        v / l
    } else {
        v
    }
}
