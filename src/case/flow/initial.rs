//! How the fluid is placed: the box's initial condition (particles set one by one, filled
//! regions, a drop) and the FILL region block the beach's water questions use too.

use crate::case::questions::INITIALS;
use crate::case::reader::Parser;
use crate::case::{Initial, Region};
use crate::error::Result;

impl Parser<'_> {
    /// The box's initial condition.
    pub(super) fn initial(&mut self) -> Result<Initial> {
        let ic = self.code("initial", INITIALS, "initial condition")?;
        Ok(match ic.value {
            1 => {
                let n = self.int("set.count")?.value;
                let mut particles = Vec::new();
                for _ in 0..n.max(0) {
                    let p = self.xyz("set.position", ["x", "y", "z"])?;
                    let v = self.xyz("set.velocity", ["u", "v", "w"])?;
                    particles.push((p, v));
                }
                Initial::Set(particles)
            }
            2 => {
                let correct_pressure = self.int("fill.correct_pressure")?.value;
                let mut regions = vec![self.fill()?];
                while self.yes("fill.another")? {
                    regions.push(self.fill()?);
                }
                Initial::Fill {
                    correct_pressure,
                    regions,
                }
            }
            _ => {
                let centre = self.xyz("drop.centre", ["Xc", "Yc", "Zc"])?;
                let radius = self.real("drop.radius")?;
                let velocity = self.xyz("drop.velocity", ["u", "v", "w"])?;
                Initial::Drop {
                    centre,
                    radius,
                    velocity,
                }
            }
        })
    }

    /// FILL: XMin,XMax ; (YMin,YMax ;) ZMin,ZMax.
    pub(super) fn fill(&mut self) -> Result<Region> {
        let x = self.pair("fill.x", ["XMin", "XMax"])?;
        let y = if self.three() {
            self.pair("fill.y", ["YMin", "YMax"])?
        } else {
            [0.0; 2]
        };
        let z = self.pair("fill.z", ["ZMin", "ZMax"])?;
        Ok(Region {
            min: [x[0], y[0], z[0]],
            max: [x[1], y[1], z[1]],
        })
    }
}
