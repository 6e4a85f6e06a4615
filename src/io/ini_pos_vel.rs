//! `INI_POS_VEL`: the external geometry SPHysicsgen reads for geometry 3 (2D only): list
//! directed `np nb nbf`, `dx dz`, `lattice`, then np records `x z u w` (docs/case-files.md §2.4).

use crate::error::{Error, Result};
use crate::fortran::ld_read::LdReader;
use crate::fortran::ld_write;
use std::path::Path;

/// The external initial geometry.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IniPosVel {
    /// SPHysics: `np`.
    pub np: i32,
    /// SPHysics: `nb`.
    pub nb: i32,
    /// SPHysics: `nbf`.
    pub nbf: i32,
    /// SPHysics: `dx`.
    pub dx: f64,
    /// SPHysics: `dz`.
    pub dz: f64,
    /// 1 SC, 2 BCC. SPHysics: `lattice`.
    pub lattice: i32,
    /// x, z, u, w per particle.
    pub x: Vec<f64>,
    /// z positions.
    pub z: Vec<f64>,
    /// x velocities.
    pub u: Vec<f64>,
    /// z velocities.
    pub w: Vec<f64>,
}

impl IniPosVel {
    /// Parses the file.
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let mut r = LdReader::new(file, text);
        let c = r.ints(&["INI_POS_VEL np", "INI_POS_VEL nb", "INI_POS_VEL nbf"])?;
        let line1 = r.line();
        let d = r.r8s(&["INI_POS_VEL dx", "INI_POS_VEL dz"])?;
        let lattice = r.int("INI_POS_VEL lattice")? as i32;
        let (np, nb, nbf) = (c[0] as i32, c[1] as i32, c[2] as i32);
        if np < 0 || nb < 0 || nb > np || nbf > nb || nbf < 0 {
            return Err(Error::parse(
                r.loc(line1, None),
                "INI_POS_VEL np nb nbf",
                "0 ≤ nbf ≤ nb ≤ np",
                format!("{np} {nb} {nbf}"),
            ));
        }
        let mut out = IniPosVel {
            np,
            nb,
            nbf,
            dx: d[0],
            dz: d[1],
            lattice,
            ..Default::default()
        };
        for i in 1..=np {
            let v = r.r8s(&[
                &format!("particle {i} x"),
                &format!("particle {i} z"),
                &format!("particle {i} u"),
                &format!("particle {i} w"),
            ])?;
            out.x.push(v[0]);
            out.z.push(v[1]);
            out.u.push(v[2]);
            out.w.push(v[3]);
        }
        Ok(out)
    }

    /// Reads the file.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(path, &crate::error::read_text(path)?)
    }

    /// The file text (list-directed, REAL(8) values).
    pub fn to_text(&self) -> String {
        let mut s = format!(
            "{}{}{}\n{}{}\n{}\n",
            ld_write::int(self.np.into()),
            ld_write::int(self.nb.into()),
            ld_write::int(self.nbf.into()),
            ld_write::r8(self.dx),
            ld_write::r8(self.dz),
            ld_write::int(self.lattice.into())
        );
        for i in 0..self.x.len() {
            s += &format!(
                "{}{}{}{}\n",
                ld_write::r8(self.x[i]),
                ld_write::r8(self.z[i]),
                ld_write::r8(self.u[i]),
                ld_write::r8(self.w[i])
            );
        }
        s
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        crate::io::write_whole(path, self.to_text())
    }
}
