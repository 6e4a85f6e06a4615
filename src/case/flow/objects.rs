//! The object blocks the box and the beach share: OBSTACLES (rectangles and trapezoids),
//! WAVEMAKER (with the prescribed-motion file), GATES and BODIES (with the 3D type-line
//! rule, [`FbType`]).

use crate::case::parse::FbType;
use crate::case::questions::*;
use crate::case::reader::Parser;
use crate::case::{BodySpec, Case, FrequencySpec, GateSpec, ObstacleSpec, PaddleSpec};
use crate::error::{Error, Result};
use crate::fortran::ld_read::{Kind, Value};
use crate::fortran::numbers::{parse_f64, parse_int};
use std::path::{Path, PathBuf};

impl Parser<'_> {
    /// `addObstacle loop{ shape ; SHAPE ; addObstacle }`.
    pub(super) fn obstacles(&mut self, c: &Case) -> Result<Vec<ObstacleSpec>> {
        let mut out = Vec::new();
        let mut more = self.yes("obstacle.add")?;
        while more {
            let shape = self.code("obstacle.shape", SHAPES, "obstacle shape")?;
            out.push(match shape.value {
                1 => self.rectangle(c)?,
                _ => self.trapezoid()?,
            });
            more = self.yes("obstacle.another")?;
        }
        Ok(out)
    }

    fn rectangle(&mut self, c: &Case) -> Result<ObstacleSpec> {
        let kind = self.code("obstacle.kind", OBSTACLE_KINDS, "kind of obstacle")?;
        if kind.value == 1 && c.bc == 1 {
            return Err(Error::parse(
                kind.loc,
                Q_OBST_KIND,
                format!(
                    "2 with repulsive boundary conditions (line {}) (SPHysicsgen stops: a solid \
                     obstacle needs dynamic boundary conditions, BC 2)",
                    self.line_of("bc")
                ),
                "1",
            ));
        }
        let ndens = self.int("obstacle.ndens")?.value;
        let x = self.pair("obstacle.x", ["XMin", "XMax"])?;
        let y = if self.three() {
            self.pair("obstacle.y", ["YMin", "YMax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("obstacle.z", ["ZMin", "ZMax"])?;
        let slope_deg = self.real("obstacle.slope")?;
        Ok(ObstacleSpec::Rect {
            kind: kind.value,
            ndens,
            min: [x[0], y[0], z[0]],
            max: [x[1], y[1], z[1]],
            slope_deg,
        })
    }

    fn trapezoid(&mut self) -> Result<ObstacleSpec> {
        let mut points = [[0.0; 2]; 4];
        for (k, id) in [
            "obstacle.start",
            "obstacle.top_start",
            "obstacle.top_end",
            "obstacle.end",
        ]
        .into_iter()
        .enumerate()
        {
            points[k] = self.pair(id, ["x", "z"])?;
        }
        let y = if self.three() {
            self.pair("obstacle.trap_y", ["YYMin", "YYmax"])?
        } else {
            [0.0; 2]
        };
        Ok(ObstacleSpec::Trapezoid { points, y })
    }

    /// `loop{ WAVEMAKER ; anotherWavemaker }` (entered after a yes).
    pub(super) fn wavemakers(&mut self) -> Result<Vec<PaddleSpec>> {
        let mut out = Vec::new();
        loop {
            out.push(self.wavemaker()?);
            if !self.yes("wavemaker.another")? {
                return Ok(out);
            }
        }
    }

    fn wavemaker(&mut self) -> Result<PaddleSpec> {
        let paddle_type = self
            .code("wavemaker.type", PADDLE_TYPES, "paddle type")?
            .value;
        let x_centre = self.real("wavemaker.x_centre")?;
        let (mut paddle_swl, mut flap_length) = (0.0, 0.0);
        let (mut file_name, mut file_path) = (None, None);
        match paddle_type {
            2 => {
                paddle_swl = self.real("wavemaker.swl")?;
                flap_length = self.real("wavemaker.flap_length")?;
            }
            3 => {
                let (name, path) = self.paddle_file()?;
                file_name = Some(name);
                file_path = Some(path);
                paddle_swl = self.real("wavemaker.swl")?;
            }
            _ => {}
        }
        let y = if self.three() {
            self.pair("wavemaker.y", ["YYMin", "YYmax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("wavemaker.z", ["ZZMin", "ZZmax"])?;
        let twavemaker = self.real("wavemaker.t_start")?;
        let nfreq = self.int("wavemaker.nfreq")?.value;
        let mut frequencies = Vec::new();
        for _ in 0..nfreq.max(0) {
            let amplitude_or_stroke = if paddle_type == 1 {
                self.real("wavemaker.amplitude")?
            } else {
                self.real("wavemaker.stroke")?
            };
            let period = self.real("wavemaker.period")?;
            let phase = self.real("wavemaker.phase")?;
            let twinitial = self.real("wavemaker.twinitial")?;
            frequencies.push(FrequencySpec {
                amplitude_or_stroke,
                period,
                phase,
                twinitial,
            });
        }
        Ok(PaddleSpec {
            paddle_type,
            x_centre,
            paddle_swl,
            flap_length,
            file_name,
            file_path,
            y,
            z,
            twavemaker,
            frequencies,
        })
    }

    /// The prescribed-motion file name (`paddle_fileName`), resolved against the case folder,
    /// then the current folder. SPHysicsgen opens the file right away
    /// (`docs/case-files.md §4`, N23), so it must exist.
    fn paddle_file(&mut self) -> Result<(String, PathBuf)> {
        let a = self.ask("wavemaker.file", &[(Q_WM_FILE, Kind::Str)])?;
        let it = &a.items[0];
        let loc = self.loc(it);
        let name = match &it.value {
            Some(Value::Str(s)) if !s.is_empty() => s.clone(),
            Some(Value::Str(_)) => {
                return Err(Error::parse(
                    loc,
                    Q_WM_FILE,
                    "a file name",
                    "an empty name ''",
                ))
            }
            _ => {
                return Err(Error::parse(
                    loc,
                    Q_WM_FILE,
                    "a file name",
                    "a null value (empty field or '/')",
                ))
            }
        };
        let in_dir = self.dir.join(&name);
        if in_dir.is_file() {
            return Ok((name, in_dir));
        }
        let here = PathBuf::from(&name);
        if here.is_file() {
            return Ok((name, here));
        }
        let looked = if self.dir.as_os_str().is_empty() || Path::new(&name).is_absolute() {
            "looked in the current folder".to_string()
        } else {
            format!("looked in {} and in the current folder", self.dir.display())
        };
        // An undelimited name stops at a blank, comma or '/': say so when that cut it short.
        let line = self.rd.line_text(it.line);
        let quoted = line[it.column - 1..].starts_with(['\'', '"']);
        let next = line[it.column - 1..]
            .get(name.len()..)
            .and_then(|s| s.chars().next());
        let hint = match next {
            Some(ch @ ('/' | ',')) if !quoted => format!(
                "; an unquoted name ends at the first blank, comma or '/' (here the '{ch}'), \
                 so quote it"
            ),
            _ => String::new(),
        };
        Err(Error::parse(
            loc,
            Q_WM_FILE,
            format!(
                "the name of an existing file (SPHysicsgen opens it and reads its first line; \
                 {looked}){hint}"
            ),
            format!("'{name}'"),
        ))
    }

    /// `addGate loop{ Xgate ; (Ymin,Ymax ;) Zmin,Zmax ; V ; tgate ; addGate }`.
    pub(super) fn gates(&mut self) -> Result<Vec<GateSpec>> {
        let mut out = Vec::new();
        let mut more = self.yes("gate.add")?;
        while more {
            let x = self.real("gate.x")?;
            let y = if self.three() {
                self.pair("gate.y", ["Ymin", "Ymax"])?
            } else {
                [0.0; 2]
            };
            let z = self.pair("gate.z", ["Zmin", "Zmax"])?;
            let v = self.xyz("gate.v", ["VXgate", "VYgate", "VZgate"])?;
            let tgate = self.real("gate.t")?;
            out.push(GateSpec { x, y, z, v, tgate });
            more = self.yes("gate.another")?;
        }
        Ok(out)
    }

    /// `addBody loop{ [type] ; dims ; … ; friction ; addBody }`.
    pub(super) fn bodies(&mut self) -> Result<Vec<BodySpec>> {
        let mut out = Vec::new();
        let mut more = self.yes("body.add")?;
        while more {
            out.push(self.body()?);
            more = self.yes("body.another")?;
        }
        Ok(out)
    }

    /// Whether this 3D body block starts with the type question (`docs/case-files.md §4`, N1).
    fn body_has_type_line(&self) -> bool {
        match self.opts.fbtype {
            FbType::Yes => true,
            FbType::No => false,
            FbType::Auto => {
                if self.rd.at_eof() {
                    return false;
                }
                let mut n = self.rd.next_line_number();
                while self.rd.line_text(n).trim().is_empty() {
                    n += 1;
                }
                is_single_integer_line(self.rd.line_text(n))
            }
        }
    }

    fn body(&mut self) -> Result<BodySpec> {
        let body_type = if !self.three() {
            self.code("body.type", BODY_TYPES, "floating body type")?
                .value
        } else if self.body_has_type_line() {
            let t = self.int("body.type")?;
            if t.value >= 2 {
                return Err(Error::Unsupported {
                    location: t.loc,
                    message: format!(
                        "{Q_BODY_TYPE}: {} in 3D: only square bodies (type 1) are verified in \
                         3D (docs/case-files.md §4.2)",
                        t.value
                    ),
                });
            }
            if t.value != 1 {
                return Err(Error::parse(
                    t.loc.clone(),
                    Q_BODY_TYPE,
                    "1 (SPHysicsgen stops on any other floating body type)",
                    t.found(),
                ));
            }
            1
        } else {
            1
        };
        let dims = if body_type == 2 {
            self.reals("body.antifer_dims", ["bottom", "top", "height"])?
        } else {
            self.xyz("body.dims", ["Xdim", "Ydim", "Zdim"])?
        };
        let specific_weight = self.real("body.specific_weight")?;
        let corner = self.xyz("body.corner", ["xBL", "yBL", "zBL"])?;
        let cog_shift = self.xyz("body.cog_shift", ["dxCofG", "dyCofG", "dzCofG"])?;
        let velocity = self.xyz("body.velocity", ["U", "V", "W"])?;
        let (angle_deg, omega) = if self.three() {
            let a = self.reals("body.angle", ["angleX", "angleY", "angleZ"])?;
            let o = self.reals("body.omega", ["omegaX", "omegaY", "omegaZ"])?;
            (a, o)
        } else {
            let [a, o] = self.reals("body.angle_omega", ["angle", "omega"])?;
            ([0.0, a, 0.0], [0.0, o, 0.0])
        };
        let friction = self.real("body.friction")?;
        Ok(BodySpec {
            body_type,
            dims,
            specific_weight,
            corner,
            cog_shift,
            velocity,
            angle_deg,
            omega,
            friction,
        })
    }
}

/// The FbType::Auto rule: the first token is an integer and is not followed by another value.
fn is_single_integer_line(line: &str) -> bool {
    let mut toks = line.split([' ', '\t', ',']).filter(|t| !t.is_empty());
    let Some(first) = toks.next() else {
        return false;
    };
    if parse_int(first).is_none() {
        return false;
    }
    match toks.next() {
        None => true,
        Some(t) => parse_f64(t).is_none() && !t.contains('*'),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_body_type_rule() {
        assert!(is_single_integer_line(
            "1                    Type of Floating Object"
        ));
        assert!(is_single_integer_line("1"));
        assert!(is_single_integer_line("1, (1) Square"));
        assert!(!is_single_integer_line(
            "0.06, 0.06, 0.06     Enter X, Y & Z"
        ));
        assert!(!is_single_integer_line("1 1 1   dims as integers"));
        assert!(!is_single_integer_line("1.0   one real"));
        assert!(!is_single_integer_line("3*0.06"));
        assert!(!is_single_integer_line("   "));
    }
}
