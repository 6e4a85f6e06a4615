//! SPHysicsgen in Rust: from a [`Case`] to the particles and files SPHysicsgen_2D/3D write.
//!
//! Particle order, placement and precision follow `docs/generator.md` (§1–§7 for 2D, §8 for
//! 3D), checked against the original generator's outputs in `../shared/fixtures`: fixed
//! walls, then obstacles, then moving objects (wavemakers, gates, wedge), then floating
//! bodies, then fluid. Positions are computed in f64 (SPHysicsgen keeps them in REAL(8));
//! densities, pressures, masses, B and h in f32 (REAL(4)), with the same mixed-precision
//! expression order where it changes printed digits.
//!
//! [`generate`] is the order itself; each step is elsewhere:
//!
//! * one placement file per geometry: `box_geometry` (walls, interior walls, fill regions),
//!   `beach` (walls, sliding wedge, water), [`flume`] (the rough flume's bed, walls and
//!   water); the external geometry (INI_POS_VEL) is not generated;
//! * what a box or a beach holds: `contents` (obstacles, wavemakers, gates, floating bodies
//!   and their files), placed by `objects` (2D) and `objects3d` (every 3D object), from the
//!   wall pieces of `walls`; the fluid by `fill`;
//! * `consts` (the constants from the answers and the particles' initial density, pressure
//!   and mass), `indat` (INDAT, matlabin and [`rough_channel`]), `builder` (the particle
//!   arrays and their pointered runs and planes), `normals` (NORMALS.init).

mod beach;
mod box_geometry;
mod builder;
mod consts;
mod contents;
mod fill;
pub mod flume;
mod indat;
pub(crate) mod normals;
mod objects;
mod objects3d;
mod walls;

pub use indat::rough_channel;

pub(crate) use builder::Builder;
pub(crate) use consts::Consts;

use crate::case::{Case, Geometry};
use crate::error::{Error, Location, Result};
use crate::fortran::ld_write::Dialect;
use crate::io::floating::FloatingBodies;
use crate::io::gate::Gate;
use crate::io::indat::Indat;
use crate::io::matlabin::Matlabin;
use crate::io::obstacle::Obstacle;
use crate::io::part::Particles;
use crate::io::restart::Restart;
use crate::io::tsunami::TsunamiLandslide;
use crate::io::wavemaker::Wavemaker;
use crate::io::Dim;
use std::path::Path;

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

/// The error for a part of a case the generator does not place.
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

pub use crate::case::MAX_PARTICLES;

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
    let c = Consts::of(case)?;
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
    let mut rec = contents::Records::new(dim, dialect);
    let mut excl = fill::Exclusions::default();
    let mut beach_bed = None;
    let (obstacles, wavemakers, gates, bodies): (&[_], &[_], &[_], &[_]) = match &case.geometry {
        Geometry::Box(g) => {
            box_geometry::walls(&mut bld, &c, case, g, &mut log)?;
            (&g.obstacles, &g.wavemakers, &g.gates, &g.bodies)
        }
        Geometry::Beach(g) => {
            beach_bed = Some(beach::walls(&mut bld, &c, g, &mut log));
            (&g.obstacles, &g.wavemakers, &g.gates, &g.bodies)
        }
        Geometry::Flume(f) => {
            flume::walls(&mut bld, &c, f, &mut log);
            (&[], &[], &[], &[])
        }
        Geometry::External => return Err(unsupported(case, "the external geometry")),
    };
    contents::obstacles(&mut bld, &c, obstacles, &mut rec.obstacle, &mut excl);
    let nbf = bld.len();
    log.push(format!(" No of B. Fixed Particles {:>11}", nbf));
    contents::wavemakers(&mut bld, &c, wavemakers, &mut rec.wavemaker, &mut excl)?;
    contents::gates(&mut bld, &c, gates, &mut rec.gate);
    if let (Geometry::Beach(g), Some(bed)) = (&case.geometry, beach_bed) {
        beach::wedge(&mut bld, &c, g, bed, &mut rec, &mut excl);
    }
    let nbfm = bld.len();
    log.push(format!(" nbfm {:>12}", nbfm));
    contents::bodies(&mut bld, &c, case, bodies, &mut rec.floating, &mut excl)?;
    let nb = bld.len();
    log.push(format!(" No of B. Particles {:>11}", nb));
    rec.floating.nbfm = nbfm as i32;
    let (correct_pb, last_region) = match &case.geometry {
        Geometry::Box(g) => box_geometry::fluid(&mut bld, &c, case, g, &excl, &mut log)?,
        Geometry::Beach(g) => beach::fluid(&mut bld, &c, case, g, &excl, &mut log)?,
        Geometry::Flume(f) => flume::water(&mut bld, &c, case, f)?,
        Geometry::External => unreachable!("refused above"),
    };
    consts::boundary_density(&mut bld, &c, nb, nbfm, correct_pb, last_region.as_ref());
    let np = bld.len();
    log.push(format!(" No of Particles {:>11}", np));
    let indat = indat::make_indat(case, &c, np, nb, nbf);
    let matlabin = indat::matlabin(case, np, nb, nbf, dialect);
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
        gate: rec.gate,
        wavemaker: rec.wavemaker,
        obstacle: rec.obstacle,
        tsunami: rec.tsunami,
        wedge_positions: rec.wedge_positions,
        floating: rec.floating,
        normals,
        restart,
        log,
    })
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
