//! SPHysicsgen in Rust: from a [`Case`] to the particles and files SPHysicsgen_2D/3D write.
//!
//! Particle order, placement and precision follow `../shared/reference/ALGORITHMS.md` §24
//! (2D) and §26 (3D), checked against the original generator's outputs in
//! `../shared/fixtures`: fixed walls, then obstacles, then moving objects (wavemakers, gates,
//! wedge), then floating bodies, then fluid. Positions are computed in f64 (SPHysicsgen keeps
//! them in REAL(8)); densities, pressures, masses, B and h in f32 (REAL(4)), with the same
//! mixed-precision expression order where it changes printed digits.

mod beach3d;
mod fill;
pub mod flume;
pub(crate) mod normals;
mod objects;
mod walls;

use crate::case::{Case, Geometry, Initial, ObstacleSpec, Region};
use crate::error::{Error, Location, Result};
use crate::fortran::ld_write::Dialect;
use crate::io::floating::FloatingBodies;
use crate::io::gate::Gate;
use crate::io::indat::{ExtraRecord, Indat, RoughChannel};
use crate::io::matlabin::Matlabin;
use crate::io::obstacle::Obstacle;
use crate::io::part::Particles;
use crate::io::restart::Restart;
use crate::io::tsunami::TsunamiLandslide;
use crate::io::wavemaker::Wavemaker;
use crate::io::Dim;
use std::path::Path;

/// Gravity used by SPHysicsgen (REAL(4)). SPHysics: `g`.
pub const G: f32 = 9.81;

/// Everything SPHysicsgen writes for one case.
#[derive(Debug, Clone)]
pub struct Generated {
    /// The particles, in SPHysics index order (IPART).
    pub particles: Particles,
    /// INDAT.
    pub indat: Indat,
    /// matlabin.
    pub matlabin: Matlabin,
    /// gate.
    pub gate: Gate,
    /// wavemaker.
    pub wavemaker: Wavemaker,
    /// obstacle.
    pub obstacle: Obstacle,
    /// Tsunami_Landslide.txt.
    pub tsunami: TsunamiLandslide,
    /// Floating_Bodies.txt.
    pub floating: FloatingBodies,
    /// RESTART (restart mode 2 only).
    pub restart: Option<Restart>,
    /// Benchmark_4_initialPositions.dat (the sliding wedge only).
    pub wedge_positions: Option<crate::io::wedge::WedgePositions>,
    /// NORMALS.init (repulsive boundaries only).
    pub normals: Option<crate::io::normals::Normals>,
    /// Diagnostics printed while generating (part of the transcript).
    pub log: Vec<String>,
}

/// Particle arrays under construction.
#[derive(Debug, Clone, Default)]
pub(crate) struct Builder {
    pub dim: Dim,
    pub pos: Vec<[f64; 3]>,
    pub vel: Vec<[f64; 3]>,
    pub rho: Vec<f32>,
    pub p: Vec<f32>,
    pub m: Vec<f32>,
    /// Repulsive-wall neighbour pointers (1-based i−1, i+1, and in 3D j−1, j+1; 0 =
    /// default).
    pub ptr: Vec<[i64; 4]>,
}

impl Builder {
    /// Adds a boundary particle with neighbour pointers.
    pub fn boundary_with(&mut self, x: [f64; 3], ptr: [i64; 2]) {
        self.boundary(x);
        *self.ptr.last_mut().expect("just pushed") = [ptr[0], ptr[1], 0, 0];
    }

    /// Adds a 3D boundary particle with its four neighbour pointers.
    pub fn boundary_with4(&mut self, x: [f64; 3], ptr: [i64; 4]) {
        self.boundary(x);
        *self.ptr.last_mut().expect("just pushed") = ptr;
    }

    /// NORMALS.init for the first `nb` particles (repulsive walls), from their positions and
    /// neighbour pointers.
    fn normals(&self, nb: usize, nbf: usize) -> crate::io::normals::Normals {
        normals::normals_file(self.dim, &self.pos[..nb], &self.ptr[..nb], nbf)
    }

    /// Adds a boundary particle at rest (density and mass set later).
    pub fn boundary(&mut self, x: [f64; 3]) {
        self.ptr.push([0; 4]);
        self.pos.push(x);
        self.vel.push([0.0; 3]);
        self.rho.push(0.0);
        self.p.push(0.0);
        self.m.push(0.0);
    }

    /// Adds a fluid particle.
    pub fn fluid(&mut self, x: [f64; 3], v: [f64; 3], rho: f32, p: f32, m: f32) {
        self.ptr.push([0; 4]);
        self.pos.push(x);
        self.vel.push(v);
        self.rho.push(rho);
        self.p.push(p);
        self.m.push(m);
    }

    pub fn len(&self) -> usize {
        self.pos.len()
    }

    fn into_particles(self) -> Particles {
        let mut t = Particles::new(self.dim);
        let three = self.dim == Dim::Three;
        for i in 0..self.pos.len() {
            t.x.push(self.pos[i][0]);
            t.z.push(self.pos[i][2]);
            t.u.push(self.vel[i][0]);
            t.w.push(self.vel[i][2]);
            if three {
                t.y.push(self.pos[i][1]);
                t.v.push(self.vel[i][1]);
            }
            t.rho.push(f64::from(self.rho[i]));
            t.p.push(f64::from(self.p[i]));
            t.m.push(f64::from(self.m[i]));
        }
        t
    }
}

/// Constants derived from the answers, as SPHysicsgen computes them.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Consts {
    pub dim: Dim,
    pub rho0: f32,
    pub gamma: f32,
    pub expont: f32,
    pub b: f32,
    pub d: [f64; 3],
    pub h_swl: f32,
    /// 1 (SC) or 0.5 (BCC). SPHysics: `vnorm_mass`.
    pub vnorm_mass: f32,
    pub bc: i32,
    /// The case's [`Case::wall_mass`]: 1 gives the fixed DBC particles the fluid's mass.
    pub wall_mass: i32,
    pub lattice: i32,
}

impl Consts {
    /// dx·dz (2D) or dx·dy·dz (3D), in f64.
    pub fn cell_volume(&self) -> f64 {
        match self.dim {
            Dim::Two => self.d[0] * self.d[2],
            Dim::Three => self.d[0] * self.d[1] * self.d[2],
        }
    }

    /// Hydrostatic fluid density below the level `zmax`. SPHysics: `pressure`.
    pub fn hydrostatic(&self, zmax: f64, z: f64) -> (f32, f32) {
        let t = f64::from(self.rho0 * G) * (zmax - z) / f64::from(self.b);
        let rho = (f64::from(self.rho0) * (1.0 + t).powf(f64::from(self.expont))) as f32;
        let q = rho / self.rho0;
        let q_gamma = if self.dim == Dim::Three {
            // The real SPHysicsgen_3D output was built by an older gfortran whose REAL(4)
            // power is exp(γ·log q) in single precision: it shows in one z level of the
            // case-5 IPART (p = 0.26119265E+04 at z = 0.03375, where a correctly rounded
            // power gives 0.26119216E+04).
            let lg = f64::from(q).ln() as f32;
            f64::from(self.gamma * lg).exp() as f32
        } else {
            q.powf(self.gamma)
        };
        let p = self.b * (q_gamma - 1.0);
        (rho, p)
    }

    /// Fluid mass for density `rho`: vnorm_mass·ρ·dx·dz (·dy in 3D).
    pub fn fluid_mass(&self, rho: f32) -> f32 {
        let mut m = f64::from(self.vnorm_mass * rho) * self.d[0];
        if self.dim == Dim::Three {
            m *= self.d[1];
        }
        (m * self.d[2]) as f32
    }
}

fn unsupported(case: &Case, what: &str) -> Error {
    Error::Unsupported {
        location: Location::new(&case.source, 0),
        message: format!("the generator does not implement {what} yet"),
    }
}

/// Tangent of an angle given in degrees, as SPHysicsgen holds it: a REAL(4) (the case 3
/// slope heights, e.g. 0.74074164E-03 at one spacing, show it).
pub(crate) fn tan_r4(deg: f64) -> f32 {
    (f64::from(deg as f32) * std::f64::consts::PI / 180.0).tan() as f32
}

/// The most particles the generator will place (SPHysicsgen's own limit is 300,000; we allow
/// far more, but refuse sizes that could only come from a typing error).
pub const MAX_PARTICLES: f64 = 2.0e8;

/// Refuses spacings and extents that would make the generator loop forever or exhaust memory
/// (a zero or negative spacing, a non-positive box, an absurd particle count).
fn check_sizes(case: &Case) -> Result<()> {
    let (Some(d), Some(l)) = (case.geometry.spacing(), case.geometry.extent()) else {
        return Ok(());
    };
    let line = |q: &str| {
        case.transcript
            .iter()
            .find(|a| a.question == q)
            .map_or(0, |a| a.line)
    };
    let axes: &[usize] = if case.dim == Dim::Three {
        &[0, 1, 2]
    } else {
        &[0, 2]
    };
    let names = ["dx", "dy", "dz"];
    let lnames = ["LX", "LY", "LZ"];
    let mut cells = 1.0f64;
    for &a in axes {
        if !(d[a] > 0.0 && d[a].is_finite()) {
            return Err(Error::parse(
                Location::new(&case.source, line("box.spacing")),
                format!("Spacing {}", names[a]),
                "a positive spacing",
                d[a].to_string(),
            ));
        }
        if !(l[a] > 0.0 && l[a].is_finite()) {
            return Err(Error::parse(
                Location::new(&case.source, line("box.dims")),
                format!("Box dimension {}", lnames[a]),
                "a positive length",
                l[a].to_string(),
            ));
        }
        cells *= l[a] / d[a] + 2.0;
    }
    if cells * 2.0 > MAX_PARTICLES {
        return Err(Error::parse(
            Location::new(&case.source, line("box.spacing")),
            "Spacing dx, dz",
            format!("a spacing giving fewer than {MAX_PARTICLES:e} particles"),
            format!("about {:.3e} lattice points", cells * 2.0),
        ));
    }
    Ok(())
}

/// Runs SPHysicsgen on a parsed case.
pub fn generate(case: &Case) -> Result<Generated> {
    check_sizes(case)?;
    let dim = case.dim;
    let (rho0, gamma) = if case.eos == 2 {
        (1.0f32, 1.4f32)
    } else {
        (1000.0f32, 7.0f32)
    };
    let coef = if case.eos == 2 {
        0.0f32
    } else {
        case.coef_sound as f32
    };
    let h_swl = case.h_swl as f32;
    let b = coef * coef * rho0 * G * h_swl / 7.0;
    let d = case
        .geometry
        .spacing()
        .ok_or_else(|| unsupported(case, "the external geometry (INI_POS_VEL)"))?;
    let c = Consts {
        dim,
        rho0,
        gamma,
        expont: 1.0 / gamma,
        b,
        d,
        h_swl,
        vnorm_mass: if case.lattice == 2 { 0.5 } else { 1.0 },
        bc: case.bc,
        wall_mass: case.wall_mass,
        lattice: case.lattice,
    };
    let mut bld = Builder {
        dim,
        ..Default::default()
    };
    let mut log = Vec::new();
    let dialect = if dim == Dim::Three {
        Dialect::Legacy
    } else {
        Dialect::Modern
    };
    let mut out_gate = Gate {
        iopt_gate: 0,
        blocks: Vec::new(),
        dialect,
    };
    let mut out_wave = Wavemaker {
        iopt_wavemaker: 0,
        paddles: Vec::new(),
        dialect,
    };
    let mut out_obst = Obstacle {
        iopt_obst: 0,
        rectangles: Vec::new(),
        dialect,
    };
    let mut out_fb = FloatingBodies {
        iopt_floating_bodies: 0,
        nbfm: 0,
        bodies: Vec::new(),
        dim,
        dialect,
    };
    let mut excl = fill::Exclusions::default();
    let mut beach_bed = None;
    let (no_obstacles, no_wavemakers, no_gates, no_bodies) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (obstacles, wavemakers, gates, bodies) = match &case.geometry {
        Geometry::Box(g) => {
            walls::box_walls(&mut bld, &c, g, &mut log);
            for w in &g.walls {
                if dim == Dim::Three {
                    return Err(unsupported(case, "interior walls in 3D"));
                }
                objects::interior_wall(&mut bld, &c, w.x, w.z);
            }
            (&g.obstacles, &g.wavemakers, &g.gates, &g.bodies)
        }
        Geometry::Beach(g) => {
            beach_bed = Some(if dim == Dim::Three {
                let b = beach3d::beach_walls(&mut bld, &c, g);
                walls::BeachBed {
                    x_start: b.x_start,
                    tan_beta: b.tan_beta,
                }
            } else {
                walls::beach_walls(&mut bld, &c, g, &mut log)
            });
            (&g.obstacles, &g.wavemakers, &g.gates, &g.bodies)
        }
        Geometry::Flume(f) => {
            flume::walls(&mut bld, &c, f, &mut log);
            (&no_obstacles, &no_wavemakers, &no_gates, &no_bodies)
        }
        Geometry::External => return Err(unsupported(case, "the external geometry")),
    };
    out_obst.iopt_obst = i32::from(!obstacles.is_empty());
    for o in obstacles {
        match o {
            ObstacleSpec::Rect {
                kind,
                ndens,
                min,
                max,
                slope_deg,
            } => {
                objects::rect_obstacle(&mut bld, &c, *kind, *ndens, *min, *max, *slope_deg);
                let r8 = crate::io::Real::double;
                let r4 = |x: f64| crate::io::Real::single(x as f32);
                out_obst.rectangles.push(crate::io::obstacle::RectObstacle {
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
                if dim == Dim::Three {
                    beach3d::trapezoid(&mut bld, &c, &t, *y);
                } else {
                    objects::trapezoid(&mut bld, &c, &t);
                }
                excl.trapezoids.push(t);
            }
        }
    }
    let nbf = bld.len();
    log.push(format!(" No of B. Fixed Particles {:>11}", nbf));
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
        if dim == Dim::Three {
            beach3d::wavemaker(&mut bld, &c, &shape, w.y, w.z);
        } else {
            objects::wavemaker(&mut bld, &c, &shape, w.z);
        }
        excl.paddles.push(shape);
        out_wave.iopt_wavemaker = 1;
        out_wave.paddles.push(crate::io::wavemaker::Paddle {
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
    for gt in gates {
        let first = bld.len() + 1;
        objects::gate(&mut bld, &c, gt.x, gt.y, gt.z);
        out_gate.iopt_gate = 1;
        out_gate.blocks.push(crate::io::gate::GateBlock {
            iopt_gate: 1,
            ngate_ini: first as i32,
            ngate_end: bld.len() as i32,
            velocity: if dim == Dim::Three {
                vec![gt.v[0] as f32, gt.v[1] as f32, gt.v[2] as f32]
            } else {
                vec![gt.v[0] as f32, gt.v[2] as f32]
            },
            tgate: gt.tgate as f32,
        });
    }
    let mut tsunami = TsunamiLandslide {
        iopt_raichlen_wedge: 0,
        bslope: None,
        dialect,
    };
    let mut wedge_positions = None;
    if let (Geometry::Beach(g), Some(bed)) = (&case.geometry, beach_bed) {
        if let Some(w) = &g.wedge {
            let dw = if case.bc == 1 { w.d } else { d };
            let first = bld.len();
            let mut scratch = Builder {
                dim,
                ..Default::default()
            };
            let target = if dim == Dim::Three {
                &mut scratch
            } else {
                &mut bld
            };
            let wd = objects::wedge(
                target,
                &c,
                f64::from(h_swl),
                w.top_above_swl,
                w.size,
                dw,
                bed.x_start,
                bed.tan_beta,
            );
            if dim == Dim::Three {
                beach3d::wedge(
                    &mut bld,
                    &c,
                    &wd,
                    dw,
                    w.size[2],
                    g.l[1],
                    beach3d::Bed {
                        x_start: bed.x_start,
                        tan_beta: bed.tan_beta,
                    },
                );
            }
            excl.wedge = Some(wd);
            tsunami.iopt_raichlen_wedge = 1;
            tsunami.bslope = Some(bed.tan_beta as f32);
            wedge_positions = Some(crate::io::wedge::WedgePositions {
                x: bld.pos[first..].iter().map(|p| p[0]).collect(),
                z: bld.pos[first..].iter().map(|p| p[2]).collect(),
            });
        }
    }
    let nbfm = bld.len();
    log.push(format!(" nbfm {:>12}", nbfm));
    for (k, body) in bodies.iter().enumerate() {
        if dim == Dim::Three {
            let dims = body.dims.map(|v| f64::from(v as f32));
            let corner = body.corner.map(|v| f64::from(v as f32));
            let centre = [0, 1, 2].map(|a| corner[a] + 0.5 * dims[a] + body.cog_shift[a]);
            let sw = body.specific_weight as f32;
            let mass = rho0 * sw * (dims[0] * dims[1] * dims[2]) as f32;
            let shift2 = body.cog_shift.iter().map(|s| s * s).sum::<f64>() as f32;
            let inertia: Vec<f32> = [(1, 2), (0, 2), (0, 1)]
                .iter()
                .map(|&(a, b)| {
                    mass * ((dims[a] * dims[a] + dims[b] * dims[b]) / 12.0) as f32 + mass * shift2
                })
                .collect();
            beach3d::floating_box(
                &mut bld,
                &c,
                corner,
                dims,
                centre,
                body.velocity,
                body.omega,
            );
            excl.bodies.push([
                corner[0],
                corner[1],
                corner[2],
                corner[0] + dims[0],
                corner[1] + dims[1],
                corner[2] + dims[2],
            ]);
            out_fb.iopt_floating_bodies = 1;
            out_fb.bodies.push(crate::io::floating::Body {
                index: k as i32 + 1,
                mass,
                inertia,
                dims: dims.iter().map(|&v| v as f32).collect(),
                density: rho0 * sw,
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
        let mass = rho0 * sw * xd * zd;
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
        objects::floating_square(&mut bld, &c, &sq);
        excl.bodies.push([
            f64::from(corner[0]),
            0.0,
            f64::from(corner[1]),
            f64::from(corner[0] + xd),
            0.0,
            f64::from(corner[1] + zd),
        ]);
        out_fb.iopt_floating_bodies = 1;
        out_fb.bodies.push(crate::io::floating::Body {
            index: k as i32 + 1,
            mass,
            inertia: vec![inertia],
            dims: vec![xd, zd],
            density: rho0 * sw,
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
    let nb = bld.len();
    log.push(format!(" No of B. Particles {:>11}", nb));
    out_fb.nbfm = nbfm as i32;
    let (correct_pb, last_region) = match &case.geometry {
        Geometry::Box(g) => match &g.initial {
            Initial::Fill {
                correct_pressure,
                regions,
            } => {
                let mut last = None;
                for r in regions {
                    last = Some(fill::fill_part(&mut bld, &c, r, 0.0, &excl, &mut log));
                }
                (*correct_pressure == 1, last)
            }
            _ => return Err(unsupported(case, "initial conditions 1 (set) and 3 (drop)")),
        },
        Geometry::Beach(g) => {
            let mut last = None;
            if let Some(r) = &g.water_flat {
                last = Some(fill::fill_part(&mut bld, &c, r, 0.0, &excl, &mut log));
            }
            if let Some(r) = &g.water_inclined {
                last = Some(fill::fill_part(
                    &mut bld,
                    &c,
                    r,
                    g.slope_deg,
                    &excl,
                    &mut log,
                ));
            }
            if g.solitary.is_some() {
                return Err(unsupported(case, "the solitary wave"));
            }
            (true, last)
        }
        Geometry::Flume(f) => {
            // Every wall and bed particle below the water gets the hydrostatic density.
            let rough = rough_channel(case);
            let nu = f64::from(case.viscos_val as f32);
            let speeds = flume::initial_speeds(&c, f, rough.as_ref(), nu).ok_or_else(|| {
                Error::Unsupported {
                    location: Location::new(&case.source, 0),
                    message: "the developed start (flume velocity m = 0): the one-column \
                              model has no steady profile for this flume"
                        .to_string(),
                }
            })?;
            let ztop = flume::fluid(&mut bld, &c, f, &speeds);
            let big = f64::MAX;
            (
                true,
                Some(FilledRegion {
                    min: [-big; 3],
                    max: [big, big, ztop],
                }),
            )
        }
        Geometry::External => unreachable!("refused above"),
    };
    boundary_density(&mut bld, &c, nb, nbfm, correct_pb, last_region.as_ref());
    let np = bld.len();
    log.push(format!(" No of Particles {:>11}", np));
    let indat = make_indat(case, &c, np, nb, nbf);
    let extent = case.geometry.extent().unwrap_or_default();
    let matlabin = Matlabin {
        np: np as i32,
        vlx: extent[0] as f32,
        vly: extent[1] as f32,
        vlz: extent[2] as f32,
        out: case.out as f32,
        nb: nb as i32,
        nbf: nbf as i32,
        dialect,
    };
    let restart = (case.restart == 2).then(|| Restart {
        itime: 0,
        time: 0.0,
        ngrab: 0,
        dt: f64::from(case.dt as f32),
    });
    let normals = (case.bc == 1).then(|| bld.normals(nb, nbf));
    Ok(Generated {
        particles: bld.into_particles(),
        indat,
        matlabin,
        gate: out_gate,
        wavemaker: out_wave,
        obstacle: out_obst,
        tsunami,
        wedge_positions,
        floating: out_fb,
        normals,
        restart,
        log,
    })
}

/// The fill region actually used (limits snapped as `fill_part` does), for the boundary
/// pressure correction.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FilledRegion {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

/// SPHysics `p_boundaries` / `correct_p_boundaries`: boundary density, pressure and mass.
fn boundary_density(
    bld: &mut Builder,
    c: &Consts,
    nb: usize,
    nbfm: usize,
    correct: bool,
    last: Option<&FilledRegion>,
) {
    // SPHysicsgen stores dx·dz (dx·dy·dz) in a REAL(4) before multiplying (the 3D case-5
    // masses, 0.56953127E-02, show it).
    let vol = f64::from(c.cell_volume() as f32);
    for i in 0..nb {
        let mut rho = c.rho0;
        let mut p = 0.0f32;
        if correct {
            if let Some(r) = last {
                let x = bld.pos[i];
                let inside = (0..3).all(|a| {
                    (c.dim == Dim::Two && a == 1) || (x[a] >= r.min[a] && x[a] <= r.max[a])
                });
                if inside {
                    (rho, p) = c.hydrostatic(r.max[2], x[2]);
                }
            }
        }
        // SPHysicsgen halves the fixed DBC particles' mass; bc 12 and 13 of the rough flume
        // (Case::wall_mass) keep the fluid's.
        let factor = if c.bc == 2 && i < nbfm && c.wall_mass == 0 {
            0.5
        } else {
            1.0
        };
        bld.rho[i] = rho;
        bld.p[i] = p;
        bld.m[i] = (factor * f64::from(rho) * vol) as f32;
    }
}

/// The rough-channel INDAT block of a case that uses the mixing-length SPS or the flume.
pub fn rough_channel(case: &Case) -> Option<RoughChannel> {
    let mixing = case.mixing.map_or(0, |m| m.variant);
    let kappa = case.mixing.map_or(crate::solver::rough::KAPPA, |m| m.kappa);
    let g = f64::from(G);
    match &case.geometry {
        Geometry::Flume(f) => {
            let width = flume::FlumeLattice::of(f).width(f.dx);
            let theta = f.slope.atan();
            let r = f.roughness;
            Some(RoughChannel {
                gravity: [g * theta.sin(), 0.0, -g * theta.cos()],
                slope: f.slope,
                depth: f.l[2],
                width,
                mixing,
                kappa,
                diameter: r.map_or(0.0, |r| r.diameter),
                h_d: r.map_or(0.0, |r| r.h_d),
                c_d: r.map_or(0.0, |r| r.c_d),
                k: r.map_or(0.0, |r| {
                    if r.k > 0.0 {
                        r.k
                    } else {
                        crate::solver::rough::Roughness::default_k(f.l[2], width)
                    }
                }),
                drag: r.map_or(0, |r| r.variant),
                datum: f.reference.datum,
                u_bulk: f.reference.u_bulk,
                u_star: f.reference.u_star,
                k_s: f.reference.k_s,
                sampling: r.map_or(0, |r| r.sampling),
                wall_density: case.wall_density,
                shift_a: case.shifting.map_or(0.0, |s| s.a),
                shift_cap: case.shifting.map_or(0.0, |s| s.cap),
                shift_correction: case.shifting.map_or(0, |s| s.correction),
            })
        }
        _ if mixing > 0 => Some(RoughChannel {
            gravity: [0.0, 0.0, -g],
            depth: case.h_swl,
            width: if case.dim == Dim::Three {
                case.geometry.extent().map_or(0.0, |l| l[1])
            } else {
                0.0
            },
            mixing,
            kappa,
            ..Default::default()
        }),
        _ => None,
    }
}

fn make_indat(case: &Case, c: &Consts, np: usize, nb: usize, nbf: usize) -> Indat {
    let mut l = case.geometry.extent().unwrap_or_default();
    if let Geometry::Flume(f) = &case.geometry {
        let lat = flume::FlumeLattice::of(f);
        l = [
            lat.nx as f64 * f.dx,
            lat.width(f.dx),
            (lat.nz + 4) as f64 * f.dx,
        ];
    }
    let d = c.d;
    let h = (case.h_coefficient as f32 as f64 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
        as f32;
    let three = case.dim == Dim::Three;
    let periodic = match &case.geometry {
        Geometry::Box(b) => b.periodic,
        Geometry::Beach(b) => b.periodic,
        Geometry::Flume(_) => [1, 0, 0],
        Geometry::External => [0; 3],
    };
    Indat {
        i_kernel: case.kernel,
        i_algorithm: case.algorithm,
        i_density_filter: if case.riemann > 0 {
            0
        } else {
            case.density_filter
        },
        i_viscos: case.viscosity,
        i_bc: case.bc,
        i_periodic_x: periodic[0],
        i_periodic_y: periodic[1],
        i_periodic_z: periodic[2],
        lattice: case.lattice,
        i_eos: case.eos,
        h_swl: c.h_swl,
        b: c.b,
        gamma: c.gamma,
        coef: if case.eos == 2 {
            0.0
        } else {
            case.coef_sound as f32
        },
        eps: 0.5,
        rho0: c.rho0,
        viscos_val: case.viscos_val as f32,
        visc_wall: if case.bc == 2 {
            0.0
        } else {
            case.visc_wall as f32
        },
        vlx: l[0] as f32,
        vly: l[1] as f32,
        vlz: l[2] as f32,
        dx: d[0],
        dy: d[1],
        dz: d[2],
        h,
        np: np as i32,
        nb: nb as i32,
        nbf: nbf as i32,
        ivar_dt: case.ivar_dt,
        dt: case.dt as f32,
        tmax: case.tmax as f32,
        out: case.out as f32,
        trec_ini: case.trec_ini as f32,
        dtrec_det: case.dtrec_det as f32,
        t_sta_det: case.t_sta_det as f32,
        t_end_det: case.t_end_det as f32,
        i_restart_run: case.restart,
        cfl_number: case.cfl as f32,
        te0: case.te0 as f32,
        i_kernel_correction: case.kernel_correction,
        i_riemann_solver: case.riemann,
        i_tvd: case.itvd,
        beta_lim: case.beta_lim as f32,
        i_vort: case.vorticity,
        ndt_verlet_perform: if case.algorithm == 2 {
            case.ndt_verlet_perform
        } else {
            0
        },
        ndt_filter_perform: case.ndt_filter_perform,
        ndt_dbc_perform: if case.bc == 1 {
            0
        } else {
            case.ndt_dbc_perform
        },
        // SPHysicsgen_3D writes six more REAL(8) records; the real file holds 0, -1, 0, 0, 0,
        // 0 and the guide does not say what they are, so we write those values. The
        // rough-channel block follows when the case uses it.
        extra: {
            let mut e: Vec<ExtraRecord> = if three {
                [0.0, -1.0, 0.0, 0.0, 0.0, 0.0]
                    .iter()
                    .map(|&v| ExtraRecord {
                        value: v,
                        text: crate::fortran::ld_write::r8(v),
                    })
                    .collect()
            } else {
                Vec::new()
            };
            if let Some(r) = rough_channel(case) {
                e.extend(r.records());
            }
            e
        },
        dialect: if three {
            Dialect::Legacy
        } else {
            Dialect::Modern
        },
    }
}

impl Generated {
    /// Writes every file SPHysicsgen writes into `dir`.
    pub fn write(&self, dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        self.indat.write(&dir.join("INDAT"))?;
        self.particles.write(&dir.join("IPART"))?;
        self.matlabin.write(&dir.join("matlabin"))?;
        self.obstacle.write(&dir.join("obstacle"))?;
        self.wavemaker.write(&dir.join("wavemaker"))?;
        self.gate.write(&dir.join("gate"))?;
        self.tsunami.write(&dir.join("Tsunami_Landslide.txt"))?;
        self.floating.write(&dir.join("Floating_Bodies.txt"))?;
        if let Some(r) = &self.restart {
            r.write(&dir.join("RESTART"))?;
        }
        if let Some(w) = &self.wedge_positions {
            w.write(&dir.join("Benchmark_4_initialPositions.dat"))?;
        }
        if let Some(n) = &self.normals {
            n.write(&dir.join("NORMALS.init"))?;
        }
        Ok(())
    }
}

/// Rounds like Fortran `nint` (half away from zero).
pub(crate) fn nint(x: f64) -> i64 {
    x.round() as i64
}

impl Region {
    /// The region's bounds as given.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        (self.min, self.max)
    }
}
