//! What a box or a beach holds besides its walls and its water: obstacles, wavemakers, gates
//! and floating bodies, in that order. Each is placed (2D and the dimension-generic rules:
//! [`super::objects`]; the 3D sweeps: [`super::objects3d`]), recorded for the file SPHysics
//! reads it from (obstacle, wavemaker, gate, Floating_Bodies.txt), and kept out of the fluid
//! ([`Exclusions`]) (`docs/generator.md §6`, §8 in 3D).

use super::fill::Exclusions;
use super::{objects, objects3d, unsupported, Builder, Consts};
use crate::case::{BodySpec, Case, GateSpec, ObstacleSpec, PaddleSpec};
use crate::error::Result;
use crate::fortran::ld_write::Dialect;
use crate::io::floating::FloatingBodies;
use crate::io::gate::Gate;
use crate::io::obstacle::Obstacle;
use crate::io::tsunami::TsunamiLandslide;
use crate::io::wavemaker::Wavemaker;
use crate::io::Dim;

/// The object files' records, filled in as the objects are placed.
#[derive(Debug, Clone)]
pub(super) struct Records {
    /// gate.
    pub gate: Gate,
    /// wavemaker.
    pub wavemaker: Wavemaker,
    /// obstacle.
    pub obstacle: Obstacle,
    /// Floating_Bodies.txt.
    pub floating: FloatingBodies,
    /// Tsunami_Landslide.txt (the beach's sliding wedge).
    pub tsunami: TsunamiLandslide,
    /// Benchmark_4_initialPositions.dat (the sliding wedge only).
    pub wedge_positions: Option<crate::io::wedge::WedgePositions>,
}

impl Records {
    /// Every file with no object in it, in the `dim` generator's `dialect`.
    pub fn new(dim: Dim, dialect: Dialect) -> Self {
        Records {
            gate: Gate {
                iopt_gate: 0,
                blocks: Vec::new(),
                dialect,
            },
            wavemaker: Wavemaker {
                iopt_wavemaker: 0,
                paddles: Vec::new(),
                dialect,
            },
            obstacle: Obstacle {
                iopt_obst: 0,
                rectangles: Vec::new(),
                dialect,
            },
            floating: FloatingBodies {
                iopt_floating_bodies: 0,
                nbfm: 0,
                bodies: Vec::new(),
                dim,
                dialect,
            },
            tsunami: TsunamiLandslide {
                iopt_raichlen_wedge: 0,
                bslope: None,
                dialect,
            },
            wedge_positions: None,
        }
    }
}

/// Places the obstacles (fixed boundary particles) and records the rectangles; trapezoids go
/// into the fill exclusions.
pub(super) fn obstacles(
    bld: &mut Builder,
    c: &Consts,
    obstacles: &[ObstacleSpec],
    out: &mut Obstacle,
    excl: &mut Exclusions,
) {
    out.iopt_obst = i32::from(!obstacles.is_empty());
    for o in obstacles {
        match o {
            ObstacleSpec::Rect {
                kind,
                ndens,
                min,
                max,
                slope_deg,
            } => {
                objects::rect_obstacle(bld, c, *kind, *ndens, *min, *max, *slope_deg);
                let r8 = crate::io::Real::double;
                let r4 = |x: f64| crate::io::Real::single(x as f32);
                out.rectangles.push(crate::io::obstacle::RectObstacle {
                    iopt_obst: 1,
                    values: [
                        r8(min[0]),
                        r8(max[0]),
                        r4(min[1]),
                        r4(max[1]),
                        r4(min[2]),
                        r8(max[2]),
                        r4((*slope_deg as f32 as f64).to_radians()),
                    ],
                });
            }
            ObstacleSpec::Trapezoid { points, y } => {
                let t = objects::Trapezoid::new(points, c.d[0]);
                if c.dim == Dim::Three {
                    objects3d::trapezoid(bld, c, &t, *y);
                } else {
                    objects::trapezoid(bld, c, &t);
                }
                excl.trapezoids.push(t);
            }
        }
    }
}

/// Places the wavemakers (the first moving boundary particles) and records them; nothing is
/// filled behind a paddle.
pub(super) fn wavemakers(
    bld: &mut Builder,
    c: &Consts,
    wavemakers: &[PaddleSpec],
    out: &mut Wavemaker,
    excl: &mut Exclusions,
) -> Result<()> {
    for w in wavemakers {
        let answer = w.frequencies.last().map_or(0.0, |f| f.amplitude_or_stroke) as f32;
        let stroke = if w.paddle_type == 1 {
            2.0 * answer
        } else {
            answer
        };
        let x_start_3 = match &w.file_path {
            Some(p) if w.paddle_type == 3 => {
                let m = crate::io::paddle::PaddleMotion::read(p)?;
                m.x[0] as f32
            }
            _ => 0.0,
        };
        let shape = objects::PaddleShape {
            paddle_type: w.paddle_type,
            x_centre: w.x_centre as f32,
            swl: if w.paddle_type == 1 {
                0.0
            } else {
                w.paddle_swl as f32
            },
            flap: if w.paddle_type == 2 {
                w.flap_length as f32
            } else {
                0.0
            },
            stroke,
            x_start_3,
        };
        let first = bld.len() + 1;
        if c.dim == Dim::Three {
            objects3d::wavemaker(bld, c, &shape, w.y, w.z);
        } else {
            objects::wavemaker(bld, c, &shape, w.z);
        }
        excl.paddles.push(shape);
        out.iopt_wavemaker = 1;
        out.paddles.push(crate::io::wavemaker::Paddle {
            iopt_wavemaker: 1,
            i_paddle_type: w.paddle_type,
            nwavemaker_ini: first as i32,
            nwavemaker_end: bld.len() as i32,
            x_paddle_centre: shape.x_centre,
            x_paddle_start: 0.5 * stroke,
            paddle_swl: shape.swl,
            flap_length: shape.flap,
            stroke,
            twavemaker: w.twavemaker as f32,
            paddle_file_name: w
                .file_name
                .clone()
                .unwrap_or_else(|| "noPaddleFileName".to_string()),
            frequencies: w
                .frequencies
                .iter()
                .map(|f| crate::io::wavemaker::Frequency {
                    amplitude: if w.paddle_type == 1 {
                        f.amplitude_or_stroke as f32
                    } else {
                        0.0
                    },
                    period: f.period as f32,
                    phase: f.phase as f32,
                    twinitial: f.twinitial as f32,
                })
                .collect(),
        });
    }
    Ok(())
}

/// Places the gates and records them.
pub(super) fn gates(bld: &mut Builder, c: &Consts, gates: &[GateSpec], out: &mut Gate) {
    for gt in gates {
        let first = bld.len() + 1;
        objects::gate(bld, c, gt.x, gt.y, gt.z);
        out.iopt_gate = 1;
        out.blocks.push(crate::io::gate::GateBlock {
            iopt_gate: 1,
            ngate_ini: first as i32,
            ngate_end: bld.len() as i32,
            velocity: if c.dim == Dim::Three {
                vec![gt.v[0] as f32, gt.v[1] as f32, gt.v[2] as f32]
            } else {
                vec![gt.v[0] as f32, gt.v[2] as f32]
            },
            tgate: gt.tgate as f32,
        });
    }
}

/// Places the floating bodies (after every fixed and moving boundary particle) and records
/// them; nothing is filled inside a body.
pub(super) fn bodies(
    bld: &mut Builder,
    c: &Consts,
    case: &Case,
    bodies: &[BodySpec],
    out: &mut FloatingBodies,
    excl: &mut Exclusions,
) -> Result<()> {
    for (k, body) in bodies.iter().enumerate() {
        if c.dim == Dim::Three {
            let dims = body.dims.map(|v| f64::from(v as f32));
            let corner = body.corner.map(|v| f64::from(v as f32));
            let centre = [0, 1, 2].map(|a| corner[a] + 0.5 * dims[a] + body.cog_shift[a]);
            let sw = body.specific_weight as f32;
            let mass = c.rho0 * sw * (dims[0] * dims[1] * dims[2]) as f32;
            let shift2 = body.cog_shift.iter().map(|s| s * s).sum::<f64>() as f32;
            let inertia: Vec<f32> = [(1, 2), (0, 2), (0, 1)]
                .iter()
                .map(|&(a, b)| {
                    mass * ((dims[a] * dims[a] + dims[b] * dims[b]) / 12.0) as f32 + mass * shift2
                })
                .collect();
            objects3d::floating_box(bld, c, corner, dims, centre, body.velocity, body.omega);
            excl.bodies.push([
                corner[0],
                corner[1],
                corner[2],
                corner[0] + dims[0],
                corner[1] + dims[1],
                corner[2] + dims[2],
            ]);
            out.iopt_floating_bodies = 1;
            out.bodies.push(crate::io::floating::Body {
                index: k as i32 + 1,
                mass,
                inertia,
                dims: dims.iter().map(|&v| v as f32).collect(),
                density: c.rho0 * sw,
                specific_weight: sw,
                friction: body.friction as f32,
                centre: centre
                    .iter()
                    .map(|&v| crate::io::Real::single(v as f32))
                    .collect(),
                velocity: body.velocity.iter().map(|&v| v as f32).collect(),
                omega: body.omega.iter().map(|&v| v as f32).collect(),
                nb_fb: bld.len() as i32,
            });
            continue;
        }
        if body.body_type != 1 {
            return Err(unsupported(case, "antifer floating bodies"));
        }
        let (xd, zd) = (body.dims[0] as f32, body.dims[2] as f32);
        let corner = [body.corner[0] as f32, body.corner[2] as f32];
        let shift = [body.cog_shift[0] as f32, body.cog_shift[2] as f32];
        let centre = [
            corner[0] + 0.5 * xd + shift[0],
            corner[1] + 0.5 * zd + shift[1],
        ];
        let sw = body.specific_weight as f32;
        let mass = c.rho0 * sw * xd * zd;
        let inertia =
            mass * (xd * xd + zd * zd) / 12.0 + mass * (shift[0] * shift[0] + shift[1] * shift[1]);
        let sq = objects::Square {
            corner,
            dims: [xd, zd],
            centre,
            velocity: [body.velocity[0] as f32, body.velocity[2] as f32],
            angle_deg: body.angle_deg[1] as f32,
            omega: body.omega[1] as f32,
        };
        objects::floating_square(bld, c, &sq);
        excl.bodies.push([
            f64::from(corner[0]),
            0.0,
            f64::from(corner[1]),
            f64::from(corner[0] + xd),
            0.0,
            f64::from(corner[1] + zd),
        ]);
        out.iopt_floating_bodies = 1;
        out.bodies.push(crate::io::floating::Body {
            index: k as i32 + 1,
            mass,
            inertia: vec![inertia],
            dims: vec![xd, zd],
            density: c.rho0 * sw,
            specific_weight: sw,
            friction: body.friction as f32,
            centre: vec![
                crate::io::Real::single(centre[0]),
                crate::io::Real::single(centre[1]),
            ],
            velocity: vec![sq.velocity[0], sq.velocity[1]],
            omega: vec![sq.omega],
            nb_fb: bld.len() as i32,
        });
    }
    Ok(())
}
