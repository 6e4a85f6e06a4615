//! `Floating_Bodies.txt` (written by SPHysicsgen) and `Floating_Bodies.RESTART` (rewritten by
//! the solver at every output) — the same layout (guide §3.2.1.3, unit 99; docs/formats.md §2.8):
//! `iopt_FloatingBodies`, `nbfm`, then one block per body.
//!
//! 2D block, 10 records: index; mass; I_yy; `Xdim Zdim`; density; specific weight; friction;
//! `Box_XC Box_ZC` (REAL(8) when positions are double precision, `kind_XZ`); `U W Omega`; nb_FB.
//!
//! 3D block, 11 records (the guide's variable list; no 3D file exists to confirm the record
//! breaks): index; mass; `Ixx Iyy Izz`; `Xdim Ydim Zdim`; density; specific weight; friction;
//! `Box_XC Box_YC Box_ZC`; `U V W`; `OmegaX OmegaY OmegaZ`; nb_FB.
//! The dimension is told by the number of values on the dimensions record (2 or 3).

use crate::error::{Error, Result};
use crate::fortran::ld_read::LdReader;
use crate::fortran::ld_write::{self, Dialect};
use crate::fortran::numbers::parse_f32;
use crate::io::table::n_values;
use crate::io::{record, Dim, Real};
use std::path::Path;

/// One floating body.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// SPHysics: `num_FB`.
    pub index: i32,
    /// SPHysics: `bigMass`.
    pub mass: f32,
    /// Moments of inertia: I_yy in 2D; Ixx, Iyy, Izz in 3D. SPHysics: `bigInertiaYY`, ...
    pub inertia: Vec<f32>,
    /// Body dimensions (2 or 3). SPHysics: `XcylinderDimension`, ...
    pub dims: Vec<f32>,
    /// SPHysics: `cylinderDensity`.
    pub density: f32,
    /// SPHysics: `FB_SpecificWeight`.
    pub specific_weight: f32,
    /// SPHysics: `friction_coeff`.
    pub friction: f32,
    /// Centre of gravity (2 or 3), in `kind_XZ` precision. SPHysics: `Box_XC`, ...
    pub centre: Vec<Real>,
    /// Velocity (2 or 3). SPHysics: `bigU`, `bigV`, `bigW`.
    pub velocity: Vec<f32>,
    /// Angular velocity: Omega in 2D (written on the velocity record), 3 components in 3D.
    /// SPHysics: `bigOmega...`.
    pub omega: Vec<f32>,
    /// Index of the body's last particle. SPHysics: `nb_FB`.
    pub nb_fb: i32,
}

/// The floating-bodies file.
#[derive(Debug, Clone, PartialEq)]
pub struct FloatingBodies {
    /// SPHysics: `iopt_FloatingBodies`.
    pub iopt_floating_bodies: i32,
    /// Index of the last non-floating boundary particle. SPHysics: `nbfm`.
    pub nbfm: i32,
    /// The bodies.
    pub bodies: Vec<Body>,
    /// 2D or 3D layout (2D when there are no bodies).
    pub dim: Dim,
    /// Layout of REAL(4) items.
    pub dialect: Dialect,
}

fn f32s(v: &[(f64, String)]) -> Vec<f32> {
    v.iter()
        .map(|(x, t)| parse_f32(t).unwrap_or(*x as f32))
        .collect()
}

impl FloatingBodies {
    /// Parses the file.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut r = LdReader::new(file, text);
        let mut out = FloatingBodies {
            iopt_floating_bodies: r.int("record 1 (iopt_FloatingBodies)")? as i32,
            nbfm: r.int("record 2 (nbfm)")? as i32,
            bodies: Vec::new(),
            dim: Dim::Two,
            dialect: Dialect::Modern,
        };
        while !r.at_eof() {
            let k = out.bodies.len() + 1;
            let index = r.int(&format!("body {k} index (num_FB)"))? as i32;
            let mass = r.r4(&format!("body {k} mass (bigMass)"))?;
            out.dialect = Dialect::detect_r4_record(r.line_text(r.line())).unwrap_or_default();
            let inertia = f32s(&r.reals_on_record(&format!("body {k} inertia"), &[1, 3])?);
            let dims = f32s(&r.reals_on_record(&format!("body {k} dimensions"), &[2, 3])?);
            let dim = if dims.len() == 3 {
                Dim::Three
            } else {
                Dim::Two
            };
            let want = if dim == Dim::Three { 3 } else { 1 };
            if inertia.len() != want {
                return Err(Error::parse(
                    r.loc(r.line() - 1, None),
                    format!("body {k} inertia"),
                    format!("{} for a {dim} body", n_values(want)),
                    n_values(inertia.len()),
                ));
            }
            out.dim = dim;
            let n = dim.n();
            let density = r.r4(&format!("body {k} density (cylinderDensity)"))?;
            let specific_weight = r.r4(&format!("body {k} specific weight"))?;
            let friction = r.r4(&format!("body {k} friction_coeff"))?;
            let centre = r
                .reals_on_record(&format!("body {k} centre (Box_XC ... )"), &[n])?
                .iter()
                .map(|(x, t)| Real::from_token(*x, t))
                .collect();
            let (velocity, omega) = if dim == Dim::Two {
                let v = f32s(&r.reals_on_record(&format!("body {k} U W Omega"), &[3])?);
                (v[..2].to_vec(), v[2..].to_vec())
            } else {
                (
                    f32s(&r.reals_on_record(&format!("body {k} U V W"), &[3])?),
                    f32s(&r.reals_on_record(&format!("body {k} OmegaX OmegaY OmegaZ"), &[3])?),
                )
            };
            let nb_fb = r.int(&format!("body {k} nb_FB"))? as i32;
            out.bodies.push(Body {
                index,
                mass,
                inertia,
                dims,
                density,
                specific_weight,
                friction,
                centre,
                velocity,
                omega,
                nb_fb,
            });
        }
        Ok(out)
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text.
    pub fn to_text(&self) -> String {
        let d = self.dialect;
        let r4s = |v: &[f32]| record(v.iter().map(|&x| ld_write::r4(x, d)));
        let mut s = record([ld_write::int(self.iopt_floating_bodies.into())]);
        s += &record([ld_write::int(self.nbfm.into())]);
        for b in &self.bodies {
            s += &record([ld_write::int(b.index.into())]);
            s += &r4s(&[b.mass]);
            s += &r4s(&b.inertia);
            s += &r4s(&b.dims);
            s += &r4s(&[b.density]);
            s += &r4s(&[b.specific_weight]);
            s += &r4s(&[b.friction]);
            s += &record(b.centre.iter().map(|c| c.ld(d)));
            if self.dim == Dim::Two {
                let mut v = b.velocity.clone();
                v.extend(&b.omega);
                s += &r4s(&v);
            } else {
                s += &r4s(&b.velocity);
                s += &r4s(&b.omega);
            }
            s += &record([ld_write::int(b.nb_fb.into())]);
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
