//! The main loop (ALGORITHMS.md §3), the integrators (§13), the variable time step (§14),
//! `check_limits` (§19) and the legacy outputs at SPHysics' times (FORMATS.md §6).

use super::boundary::{self, WallDensity};
use super::dispatch::{physics, Physics};
use super::eos::{Eos, IdealGas, Morris, Tait};
use super::filter::Filter;
use super::neighbours::{self, Neighbours, Periodic};
use super::rough::{Roughness, Subregion};
use super::shifting::{self, Shifting};
use super::State;
use crate::error::{Error, Location, Result};
use crate::io::dt::{Dt, DtRow, HEADER};
use crate::io::energy::Energy;
use crate::io::flume_forces::{FlumeRow, HEADER as FLUME_HEADER};
use crate::io::indat::Indat;
use crate::io::part::Particles;
use crate::io::restart::Restart;
use crate::io::Dim;
use nalgebra::{SMatrix, SVector};
use rayon::prelude::*;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Neighbour-list skin in units of h.
const SKIN: f64 = 0.3;

/// Switches that fix SPHysics quirks (ALGORITHMS.md §25). By default every quirk is
/// reproduced, because that is what users compare against. SPHysics: none (`--fix NAME`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Fixes {
    /// Accumulate `time` in f64 instead of REAL(4) (§25 item 2).
    pub time_f64: bool,
    /// Beeman: keep dt_p/dt_c as state between steps, starting at 0 as the original does when
    /// built with `-fno-automatic` (item 4); without it the original never advances time and
    /// the run is refused.
    pub beeman: bool,
    /// Morris EoS: give it the sound speed √(γB/ρ0) (item 3); without it p ≡ 0 and the run is
    /// refused.
    pub morris_sound_speed: bool,
    /// Ideal gas: start the thermal energy at INDAT's TE0 (item 3); SPHysics reads TE0 but
    /// starts every particle at 0, so p = c = 0 and the run is refused without the fix.
    pub ideal_gas_te0: bool,
    /// Predictor–corrector and symplectic: advance `time` by the dt the step was integrated
    /// with, not by the new dt computed at its end (item 1).
    pub step_time: bool,
}

impl Fixes {
    /// Parses a `--fix` name.
    pub fn set(&mut self, name: &str) -> std::result::Result<(), String> {
        match name {
            "time-f64" => self.time_f64 = true,
            "beeman" => self.beeman = true,
            "morris-sound-speed" => self.morris_sound_speed = true,
            "ideal-gas-te0" => self.ideal_gas_te0 = true,
            "step-time" => self.step_time = true,
            "all" => {
                self.time_f64 = true;
                self.beeman = true;
                self.morris_sound_speed = true;
                self.ideal_gas_te0 = true;
                self.step_time = true;
            }
            _ => {
                return Err(format!(
                    "unknown fix '{name}' (known: time-f64, beeman, morris-sound-speed, \
                     ideal-gas-te0, step-time, all)"
                ))
            }
        }
        Ok(())
    }
}

/// How to run a case.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// The case folder (INDAT, IPART, ...; outputs are written there).
    pub dir: PathBuf,
    /// Override INDAT's tmax.
    pub tmax: Option<f64>,
    /// Also write each PART/DETPART/EPART as ParaView `.vtu` into this folder, with a `run.pvd`
    /// collection of the PART and EPART frames (from the f64 state, at the frame's time).
    pub vtu: Option<PathBuf>,
    /// Stop after this many steps (benchmarks); no EPART then unless the run ended.
    pub max_steps: Option<u64>,
    /// Quirk fixes.
    pub fixes: Fixes,
    /// Do not write output files (benchmarks).
    pub no_output: bool,
    /// Print SPHysics-like progress lines on stdout.
    pub verbose: bool,
    /// Show a progress bar with ETA on stderr.
    pub progress: bool,
}

/// What a run did.
#[derive(Debug, Clone, Default)]
pub struct RunSummary {
    /// Particles.
    pub np: usize,
    /// Steps taken.
    pub steps: u64,
    /// Simulated time reached.
    pub time: f64,
    /// Particles parked after leaving the domain.
    pub lost: usize,
    /// Wall-clock seconds in the main loop.
    pub wall_s: f64,
    /// Mean neighbours (within 2h) per particle and force evaluation.
    pub mean_neighbours: f64,
    /// Pair interactions evaluated (gather form counts each pair from both sides).
    pub interactions: u64,
    /// Force evaluations (two per predictor-corrector or symplectic step).
    pub evaluations: u64,
    /// Neighbour-list builds: lists are reused until some particle has moved half the skin.
    pub list_builds: u64,
}

#[derive(Debug, Clone, Copy)]
enum EosKind {
    Tait(Tait),
    Morris(Morris),
    Ideal(IdealGas),
}

impl EosKind {
    fn apply<const D: usize>(&self, s: &mut State<D>, range: std::ops::Range<usize>) {
        fn go<E: Eos, const D: usize>(e: &E, s: &mut State<D>, r: std::ops::Range<usize>) {
            for a in r {
                let (p, c) = e.pc(s.rho[a], s.te[a]);
                s.p[a] = p;
                s.c[a] = c;
            }
        }
        match self {
            EosKind::Tait(e) => go(e, s, range),
            EosKind::Morris(e) => go(e, s, range),
            EosKind::Ideal(e) => go(e, s, range),
        }
    }
}

/// The integrator, chosen once per run and matched once per step. SPHysics: `i_algorithm`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Integrator {
    PredictorCorrector,
    Verlet,
    Symplectic,
    Beeman,
}

struct Sim<const D: usize> {
    s: State<D>,
    phys: Box<dyn Physics<D>>,
    eos: EosKind,
    per: Periodic<D>,
    d: Indat,
    h: f64,
    g: SVector<f64, D>,
    integ: Integrator,
    filter: Filter,
    dbc: bool,
    // saved states
    x_o: Vec<SVector<f64, D>>,
    v_o: Vec<SVector<f64, D>>,
    rho_o: Vec<f64>,
    te_o: Vec<f64>,
    v_m1: Vec<SVector<f64, D>>,
    rho_m1: Vec<f64>,
    te_m1: Vec<f64>,
    udot_o: Vec<SVector<f64, D>>,
    udot_m1: Vec<SVector<f64, D>>,
    rdot_o: Vec<f64>,
    rdot_m1: Vec<f64>,
    nstep_dbc: i64,
    nstep_verlet: i64,
    ddt_p: f64,
    ddt_c: f64,
    visc_dt: f64,
    dt1: f64,
    dt2: f64,
    dt_new: f64,
    nl: Neighbours,
    nl_x0: Vec<SVector<f64, D>>,
    nl_active: Vec<bool>,
    xmin_c: [f64; D],
    xmax_c: [f64; D],
    xtrash: f64,
    lost: usize,
    interactions: u64,
    /// Neighbour-list builds so far.
    list_builds: u64,
    evaluations: u64,
    file: PathBuf,
    /// The rough-channel model's per-particle parts (None for legacy cases).
    rough: Option<RoughRun>,
    /// How the boundary particles' density evolves (the rough-channel block's `wall_density`).
    walls: WallDensity,
    /// [`WallDensity::Summation`]: ρ(t0) − Σ_f m W(t0) per boundary particle, set at the
    /// first force evaluation.
    wall_offset: Vec<f64>,
    /// Particle shifting after each step (None: off, as in SPHysics).
    shift: Option<Shifting>,
}

/// The rough-channel model's per-pass parts: the roughness drag (a body force applied after
/// each force evaluation) and the force balance written to FLUME_FORCES.
#[derive(Debug, Clone)]
struct RoughRun {
    /// The drag layer (None without roughness).
    drag: Option<Roughness>,
    /// Channel width B (side walls at y = 0 and y = B).
    width: f64,
    /// Lattice spacing (tells wall particles from bed particles).
    dx: f64,
    /// −Σ m a_drag,x of the last force evaluation over the (bed, wall) subregions.
    last_drag: [f64; 2],
    /// Time integrals since the last row (`interval` = their length).
    sums: FlumeRow,
    /// Σ m g_x over the active fluid, with the parked count it was summed at.
    drive: Option<(usize, f64)>,
}

/// Adds the roughness drag to the fluid accelerations; returns −Σ m a_drag,x over the bed
/// and the wall subregions.
fn add_drag<const D: usize>(s: &mut State<D>, rg: &Roughness, width: f64) -> [f64; 2] {
    let mut sums = [0.0; 2];
    for a in s.nb..s.len() {
        if s.iflag[a] == 0 {
            continue;
        }
        let (x, v) = (s.x[a], s.v[a]);
        let (y, vy) = if D == 3 {
            (x[1], v[1])
        } else {
            (0.5 * width, 0.0)
        };
        let (acc, region) = rg.acceleration(x[0], y, x[D - 1], [v[0], vy, v[D - 1]], width);
        if acc == [0.0; 3] {
            continue;
        }
        s.acc[a][0] += acc[0];
        if D == 3 {
            s.acc[a][1] += acc[1];
        }
        s.acc[a][D - 1] += acc[2];
        let k = usize::from(region == Subregion::Wall);
        sums[k] -= s.m[a] * acc[0];
    }
    sums
}

fn vec_of<const D: usize>(t: &Particles, i: usize, which: &str) -> SVector<f64, D> {
    let mut v = SVector::<f64, D>::zeros();
    let (a, b, c) = match which {
        "x" => (&t.x, &t.y, &t.z),
        _ => (&t.u, &t.v, &t.w),
    };
    v[0] = a[i];
    if D == 3 {
        v[1] = b[i];
    }
    v[D - 1] = c[i];
    v
}

impl<const D: usize> Sim<D> {
    fn new(d: Indat, parts: &Particles, dir: &Path, fixes: &Fixes) -> Result<Self> {
        let file = dir.join("INDAT");
        let np = parts.len();
        if np != d.np as usize {
            return Err(Error::Inconsistent {
                location: Location::new(&file, 26),
                message: format!("INDAT np = {} but the particle file has {np} rows", d.np),
            });
        }
        let nb = d.nb as usize;
        let h = f64::from(d.h);
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error::parse(
                Location::new(&file, 25),
                "INDAT record 25 (h)",
                "a positive smoothing length",
                d.h.to_string(),
            ));
        }
        let rho0 = f64::from(d.rho0);
        let b = f64::from(d.b);
        let gamma = f64::from(d.gamma);
        let eos = match d.i_eos {
            1 => EosKind::Tait(Tait {
                b,
                rho0,
                gamma: gamma.round() as i32,
                cs0: (gamma * b / rho0).sqrt(),
            }),
            3 => {
                if !fixes.morris_sound_speed {
                    return Err(Error::Unsupported {
                        location: Location::new(&file, 10),
                        message: "the Morris EoS (i_EoS = 3) in SPHysics never sets its sound \
                                  speed, so p ≡ 0 and the fluid free-falls; rerun with \
                                  `--fix morris-sound-speed` to give it c0 = √(γB/ρ0)"
                            .into(),
                    });
                }
                EosKind::Morris(Morris {
                    cs0: (gamma * b / rho0).sqrt(),
                    rho0,
                })
            }
            2 => {
                if !fixes.ideal_gas_te0 {
                    return Err(Error::Unsupported {
                        location: Location::new(&file, 39),
                        message: "SPHysics starts the ideal-gas thermal energy at 0 whatever \
                                  TE0 says, so p = c = 0; rerun with `--fix ideal-gas-te0` to \
                                  start it at TE0"
                            .into(),
                    });
                }
                EosKind::Ideal(IdealGas { gamma })
            }
            v => {
                return Err(Error::parse(
                    Location::new(&file, 10),
                    "INDAT record 10 (i_EoS)",
                    "1 (Tait), 2 (ideal gas) or 3 (Morris)",
                    v.to_string(),
                ))
            }
        };
        let integ = match d.i_algorithm {
            1 => Integrator::PredictorCorrector,
            2 => Integrator::Verlet,
            3 => Integrator::Symplectic,
            4 => {
                if !fixes.beeman {
                    return Err(Error::Unsupported {
                        location: Location::new(&file, 2),
                        message: "SPHysics' Beeman integrator (i_algorithm = 4) uses \
                                  uninitialised time steps and never advances time; rerun \
                                  with `--fix beeman` for the intended scheme"
                            .into(),
                    });
                }
                Integrator::Beeman
            }
            v => {
                return Err(Error::parse(
                    Location::new(&file, 2),
                    "INDAT record 2 (i_algorithm)",
                    "1, 2, 3 or 4",
                    v.to_string(),
                ))
            }
        };
        let filter = match d.i_density_filter {
            0 => Filter::None,
            1 => Filter::Shepard,
            2 => Filter::Mls,
            v => {
                return Err(Error::parse(
                    Location::new(&file, 3),
                    "INDAT record 3 (i_densityFilter)",
                    "0, 1 or 2",
                    v.to_string(),
                ))
            }
        };
        if d.i_bc != 2 {
            return Err(Error::Unsupported {
                location: Location::new(&file, 5),
                message: "repulsive (Monaghan) boundaries are not implemented in the solver \
                          yet; dynamic boundaries (iBC = 2) are"
                    .into(),
            });
        }
        if d.nbf < d.nb {
            return Err(Error::Unsupported {
                location: Location::new(&file, 28),
                message: format!(
                    "moving boundaries (gates, paddles, wedges, floating bodies: particles \
                     nbf + 1 = {} to nb = {}) are not implemented in the solver yet; only \
                     fixed boundaries (nbf = nb) are",
                    d.nbf + 1,
                    d.nb
                ),
            });
        }
        if d.i_riemann_solver != 0 {
            return Err(Error::Unsupported {
                location: Location::new(&file, 41),
                message: "Riemann solvers are not implemented in the solver yet".into(),
            });
        }
        let phys = physics::<D>(&d, &file)?;
        let n = np;
        let mut s = State::<D>::new(
            nb,
            d.nbf as usize,
            (0..n).map(|i| vec_of::<D>(parts, i, "x")).collect(),
            (0..n).map(|i| vec_of::<D>(parts, i, "v")).collect(),
            parts.rho.clone(),
            parts.m.clone(),
        );
        if fixes.ideal_gas_te0 {
            s.te.fill(f64::from(d.te0));
        }
        eos.apply(&mut s, 0..n);
        // Container limits from the boundary particles (§2.6).
        let mut xmin_c = [f64::INFINITY; D];
        let mut xmax_c = [f64::NEG_INFINITY; D];
        for a in 0..nb {
            for k in 0..D {
                xmin_c[k] = xmin_c[k].min(s.x[a][k]);
                xmax_c[k] = xmax_c[k].max(s.x[a][k]);
            }
        }
        let periodic = [d.i_periodic_x, d.i_periodic_y, d.i_periodic_z];
        let spacing = [d.dx, d.dy, d.dz];
        let vnorm = if d.lattice == 2 { 0.5 } else { 1.0 };
        let mut per = Periodic::<D>::none();
        for k in 0..D - 1 {
            let axis = if D == 3 { k } else { 0 };
            if periodic[axis] == 1 {
                xmax_c[k] += vnorm * spacing[axis];
                per.length[k] = xmax_c[k] - xmin_c[k];
                per.min[k] = xmin_c[k];
            }
        }
        let mut xmax_all = f64::NEG_INFINITY;
        for a in 0..n {
            xmax_all = xmax_all.max(s.x[a][0]);
        }
        let dt0 = f64::from(d.dt);
        let mut g = State::<D>::gravity(f64::from(crate::gen::G));
        let mut walls = WallDensity::Continuity;
        let mut shift = None;
        let rough = match d.rough_channel(&file)? {
            Some(r) => {
                walls = WallDensity::from_code(r.wall_density);
                shift = (r.shift_a > 0.0).then_some(Shifting {
                    a: r.shift_a,
                    max_dx: r.shift_cap,
                    dx: d.dx,
                    correction: r.shift_correction(),
                });
                // Gravity becomes the block's vector (tilted by the bed slope in a flume).
                g[0] = r.gravity[0];
                if D == 3 {
                    g[1] = r.gravity[1];
                }
                g[D - 1] = r.gravity[2];
                let drag = Roughness::of(&r, d.dx);
                Some(RoughRun {
                    drag,
                    width: r.width,
                    dx: d.dx,
                    last_drag: [0.0; 2],
                    sums: FlumeRow::default(),
                    drive: None,
                })
            }
            None => None,
        };
        Ok(Self {
            phys,
            eos,
            per,
            h,
            g,
            rough,
            integ,
            filter,
            dbc: d.i_bc == 2,
            x_o: s.x.clone(),
            v_o: s.v.clone(),
            rho_o: s.rho.clone(),
            te_o: s.te.clone(),
            v_m1: s.v.clone(),
            rho_m1: s.rho.clone(),
            te_m1: s.te.clone(),
            udot_o: vec![SVector::zeros(); n],
            udot_m1: vec![SVector::zeros(); n],
            rdot_o: vec![0.0; n],
            rdot_m1: vec![0.0; n],
            nstep_dbc: 0,
            nstep_verlet: 0,
            ddt_p: dt0,
            ddt_c: dt0,
            visc_dt: 0.0,
            dt1: 0.0,
            dt2: 0.0,
            dt_new: dt0,
            nl: Neighbours::default(),
            nl_x0: Vec::new(),
            nl_active: Vec::new(),
            xmin_c,
            xmax_c,
            xtrash: 2.0 * (xmax_all + 0.1 * h),
            lost: 0,
            interactions: 0,
            list_builds: 0,
            evaluations: 0,
            s,
            d,
            file,
            walls,
            wall_offset: Vec::new(),
            shift,
        })
    }

    fn fluid(&self) -> std::ops::Range<usize> {
        self.s.nb..self.s.len()
    }

    fn nstart(&self) -> usize {
        if self.dbc {
            0
        } else {
            self.s.nb
        }
    }

    /// `check_limits` (§19): park fluid particles that left the container, wrap periodic ones.
    fn check_limits(&mut self) -> Result<()> {
        let mut ncases = 0;
        for a in self.fluid() {
            if self.s.iflag[a] != 1 {
                continue;
            }
            let x = self.s.x[a];
            let vert = D - 1;
            let mut out = x[vert] < self.xmin_c[vert];
            let mut wrap = false;
            for k in 0..vert {
                if x[k] > self.xmax_c[k] || x[k] < self.xmin_c[k] {
                    if self.per.length[k] > 0.0 && !out {
                        wrap = true;
                    } else {
                        out = true;
                    }
                }
            }
            if out {
                ncases += 1;
                self.lost += 1;
                self.s.iflag[a] = 0;
                let mut p = SVector::<f64, D>::zeros();
                p[0] = self.xtrash;
                self.s.x[a] = p;
                self.s.v[a] = SVector::zeros();
                self.v_o[a] = SVector::zeros();
                self.v_m1[a] = SVector::zeros();
            } else if wrap {
                for k in 0..vert {
                    let l = self.per.length[k];
                    if l > 0.0 {
                        if self.s.x[a][k] > self.xmax_c[k] {
                            self.s.x[a][k] -= l;
                        } else if self.s.x[a][k] < self.xmin_c[k] {
                            self.s.x[a][k] += l;
                        }
                    }
                }
            }
        }
        if ncases >= 100 {
            return Err(Error::Unsupported {
                location: Location::new(&self.file, 0),
                message: format!(
                    "{ncases} particles left the domain in one step (SPHysics stops at 100)"
                ),
            });
        }
        Ok(())
    }

    /// Rebuilds the neighbour lists if they are stale.
    fn refresh_lists(&mut self) {
        let nb = self.s.nb;
        let active: Vec<bool> = self.s.iflag.iter().map(|&f| f == 1).collect();
        // Verlet-list reuse: rebuild when the active set changed or a particle moved more
        // than half the skin since the last build (results do not depend on the thread count
        // either way; the pair loops re-test r < 2h).
        let skin = SKIN * self.h;
        let stale = active != self.nl_active
            || self.nl_x0.len() != self.s.len()
            || neighbours::moved_beyond(&self.s.x, &self.nl_x0, &self.per, 0.5 * skin);
        if stale {
            self.list_builds += 1;
            self.nl = neighbours::build(&self.s.x, &active, 2.0 * self.h + skin, &self.per, nb);
            self.nl_x0 = self.s.x.clone();
            self.nl_active = active;
        }
    }

    /// Particle shifting after a step of length `dt` ([`crate::solver::shifting`]); a no-op
    /// when the case does not use it.
    fn shift(&mut self, dt: f64) -> Result<()> {
        let Some(sh) = self.shift else {
            return Ok(());
        };
        self.check_limits()?;
        self.refresh_lists();
        let z = self.phys.shifts(&self.s, &self.nl, &self.per, &sh, dt);
        shifting::apply(&mut self.s, &z);
        let r = self.fluid();
        self.eos.apply(&mut self.s, r);
        Ok(())
    }

    /// FORCES(): limits, neighbour lists, pair pass, `correct`.
    fn forces(&mut self) -> Result<()> {
        self.check_limits()?;
        self.refresh_lists();
        self.sync_walls();
        let (vd, pairs) = self.phys.forces(&mut self.s, &self.nl, &self.per);
        self.interactions += pairs;
        self.evaluations += 1;
        if let Some(rr) = &mut self.rough {
            if let Some(rg) = &rr.drag {
                rr.last_drag = add_drag(&mut self.s, rg, rr.width);
            }
        }
        if vd > self.visc_dt {
            self.visc_dt = vd;
        }
        Ok(())
    }

    /// Adds one step's force balance (weighted by `dt`) to the FLUME_FORCES sums.
    fn flume_accumulate(&mut self, dt: f64) {
        let Some(rr) = &mut self.rough else {
            return;
        };
        let s = &self.s;
        let [bed, wall] = boundary_x_forces(s, &s.m, rr.width, rr.dx);
        // Σ m g_x changes only when a particle is parked: recomputed then, not every step.
        let drive = match rr.drive {
            Some((lost, d)) if lost == self.lost => d,
            _ => {
                let mut d = 0.0;
                for a in s.nb..s.len() {
                    if s.iflag[a] == 1 {
                        d += s.m[a] * self.g[0];
                    }
                }
                rr.drive = Some((self.lost, d));
                d
            }
        };
        let t = &mut rr.sums;
        t.interval += dt;
        t.drive += dt * drive;
        t.drag_bed += dt * rr.last_drag[0];
        t.drag_wall += dt * rr.last_drag[1];
        t.react_bed += dt * bed;
        t.react_wall += dt * wall;
    }

    /// The FLUME_FORCES row at `time` (averages since the last row), restarting the sums.
    fn flume_take(&mut self, time: f64) -> Option<FlumeRow> {
        let rr = self.rough.as_mut()?;
        let t = std::mem::take(&mut rr.sums);
        let n = if t.interval > 0.0 { t.interval } else { 1.0 };
        let (mut mass, mut px) = (0.0, 0.0);
        for a in self.s.nb..self.s.len() {
            if self.s.iflag[a] == 1 {
                mass += self.s.m[a];
                px += self.s.m[a] * self.s.v[a][0];
            }
        }
        Some(FlumeRow {
            time,
            interval: t.interval,
            mass,
            drive: t.drive / n,
            drag_bed: t.drag_bed / n,
            drag_wall: t.drag_wall / n,
            react_bed: t.react_bed / n,
            react_wall: t.react_wall / n,
            px,
        })
    }

    fn udot(&self, a: usize) -> SVector<f64, D> {
        self.s.acc[a] + self.g * f64::from(self.s.iflag[a])
    }

    fn xdot(&self, a: usize) -> SVector<f64, D> {
        self.s.v[a] + self.s.xcor[a]
    }

    /// The variable time step (§14).
    fn vts(&mut self) -> f64 {
        let mut fmax = -1.0;
        let mut ifa = None;
        let mut cs_max = 0.0f64;
        for a in self.fluid() {
            let f = self.s.acc[a].norm();
            if f >= fmax {
                fmax = f;
                ifa = Some(a);
            }
            cs_max = cs_max.max(self.s.c[a]);
        }
        let f = match ifa {
            Some(a) => (self.s.acc[a] + self.g).norm(),
            None => self.g.norm(),
        };
        let h = self.h;
        self.dt1 = (h / f).sqrt();
        self.dt2 = if cs_max > 0.0 {
            h / (cs_max + h * self.visc_dt)
        } else {
            self.dt1
        };
        self.dt_new = f64::from(self.d.cfl_number) * self.dt1.min(self.dt2);
        self.dt_new
    }

    fn eos_all(&mut self, range: std::ops::Range<usize>) {
        for a in range.clone() {
            self.s.vol[a] = self.s.m[a] / self.s.rho[a];
        }
        self.eos.apply(&mut self.s, range);
    }

    fn dbc_tick(&mut self) -> bool {
        // Summation walls take their density from the positions before each force
        // evaluation ([`Self::forces`]), not from the integrator.
        if !self.dbc || self.walls == WallDensity::Summation {
            return false;
        }
        self.nstep_dbc += 1;
        let n = i64::from(self.d.ndt_dbc_perform.max(1));
        if self.nstep_dbc % n == 0 {
            self.nstep_dbc = 0;
            true
        } else {
            false
        }
    }

    fn save(&mut self) {
        for a in self.nstart()..self.s.len() {
            self.x_o[a] = self.s.x[a];
            self.v_o[a] = self.s.v[a];
            self.rho_o[a] = self.s.rho[a];
            self.te_o[a] = self.s.te[a];
        }
    }

    /// One step; returns the dt for the next step (f64) and whether dt changed now.
    fn step(&mut self, dt: f64) -> Result<f64> {
        let rho0 = f64::from(self.d.rho0);
        let ivar = self.d.ivar_dt == 1;
        let nb = self.s.nb;
        let n = self.s.len();
        let mut next_dt = dt;
        match self.integ {
            Integrator::PredictorCorrector | Integrator::Symplectic => {
                let dt2 = 0.5 * dt;
                let symplectic = self.integ == Integrator::Symplectic;
                self.forces()?;
                if ivar {
                    self.ddt_p = self.vts();
                }
                self.save();
                for a in nb..n {
                    self.s.rho[a] = self.rho_o[a] + dt2 * self.s.rdot[a];
                    self.s.te[a] = self.te_o[a] + dt2 * self.s.tedot[a];
                }
                self.eos_all(nb..n);
                let idbc = self.dbc_tick();
                if idbc {
                    for a in 0..nb {
                        self.s.rho[a] = (self.rho_o[a] + dt2 * self.s.rdot[a]).max(rho0);
                        self.s.te[a] = self.te_o[a] + dt2 * self.s.tedot[a];
                    }
                    self.eos_all(0..nb);
                }
                for a in nb..n {
                    let xd = self.xdot(a);
                    let ud = self.udot(a);
                    self.s.x[a] = self.x_o[a] + dt2 * xd;
                    self.s.v[a] = self.v_o[a] + dt2 * ud;
                }
                self.forces()?;
                if symplectic {
                    for a in nb..n {
                        let eps = -self.s.rdot[a] / self.s.rho[a];
                        self.s.rho[a] = self.rho_o[a] * (2.0 - eps * dt) / (2.0 + eps * dt);
                        self.s.te[a] += dt2 * self.s.tedot[a];
                    }
                    self.eos_all(nb..n);
                    if idbc {
                        for a in 0..nb {
                            let eps = -self.s.rdot[a] / self.s.rho[a];
                            self.s.rho[a] =
                                (self.rho_o[a] * (2.0 - eps * dt) / (2.0 + eps * dt)).max(rho0);
                            self.s.te[a] += dt2 * self.s.tedot[a];
                        }
                        self.eos_all(0..nb);
                    }
                    for a in nb..n {
                        let ud = self.udot(a);
                        let v_new = self.v_o[a] + dt * ud;
                        self.s.x[a] = self.x_o[a] + dt2 * (self.v_o[a] + v_new);
                        self.s.v[a] = v_new;
                    }
                    if ivar {
                        self.ddt_c = self.vts();
                        next_dt = self.ddt_p.min(self.ddt_c);
                    }
                } else {
                    if ivar {
                        self.ddt_c = self.vts();
                        next_dt = self.ddt_p.min(self.ddt_c);
                    }
                    for a in nb..n {
                        self.s.rho[a] = self.rho_o[a] + dt2 * self.s.rdot[a];
                        self.s.te[a] = self.te_o[a] + dt2 * self.s.tedot[a];
                    }
                    if idbc {
                        for a in 0..nb {
                            self.s.rho[a] = (self.rho_o[a] + dt2 * self.s.rdot[a]).max(rho0);
                            self.s.te[a] = self.te_o[a] + dt2 * self.s.tedot[a];
                        }
                    }
                    for a in nb..n {
                        let xd = self.xdot(a);
                        let ud = self.udot(a);
                        self.s.x[a] = self.x_o[a] + dt2 * xd;
                        self.s.v[a] = self.v_o[a] + dt2 * ud;
                    }
                    for a in nb..n {
                        self.s.rho[a] = 2.0 * self.s.rho[a] - self.rho_o[a];
                        self.s.te[a] = 2.0 * self.s.te[a] - self.te_o[a];
                    }
                    self.eos_all(nb..n);
                    if idbc {
                        for a in 0..nb {
                            self.s.rho[a] = (2.0 * self.s.rho[a] - self.rho_o[a]).max(rho0);
                            self.s.te[a] = 2.0 * self.s.te[a] - self.te_o[a];
                        }
                        self.eos_all(0..nb);
                    }
                    for a in nb..n {
                        self.s.x[a] = 2.0 * self.s.x[a] - self.x_o[a];
                        self.s.v[a] = 2.0 * self.s.v[a] - self.v_o[a];
                    }
                }
            }
            Integrator::Verlet => {
                self.forces()?;
                let dt = if ivar { self.vts() } else { dt };
                next_dt = dt;
                for a in self.nstart()..n {
                    self.v_m1[a] = self.v_o[a];
                    self.x_o[a] = self.s.x[a];
                    self.v_o[a] = self.s.v[a];
                    self.rho_m1[a] = self.rho_o[a];
                    self.rho_o[a] = self.s.rho[a];
                    self.te_m1[a] = self.te_o[a];
                    self.te_o[a] = self.s.te[a];
                }
                self.nstep_verlet += 1;
                let every = i64::from(self.d.ndt_verlet_perform.max(1));
                let euler = self.nstep_verlet % every == 0;
                if euler {
                    self.nstep_verlet = 0;
                }
                for a in nb..n {
                    let xd = self.xdot(a);
                    let ud = self.udot(a);
                    self.s.x[a] = self.x_o[a] + xd * dt + 0.5 * ud * dt * dt;
                    self.s.v[a] = if euler {
                        self.v_o[a] + dt * ud
                    } else {
                        self.v_m1[a] + 2.0 * dt * ud
                    };
                }
                for a in self.nstart()..n {
                    let (r, t) = if euler {
                        (
                            self.rho_o[a] + dt * self.s.rdot[a],
                            self.te_o[a] + dt * self.s.tedot[a],
                        )
                    } else {
                        (
                            self.rho_m1[a] + 2.0 * dt * self.s.rdot[a],
                            self.te_m1[a] + 2.0 * dt * self.s.tedot[a],
                        )
                    };
                    self.s.rho[a] = r;
                    self.s.te[a] = t;
                }
                let ns = self.nstart();
                self.eos_all(ns..n);
            }
            Integrator::Beeman => {
                let dt = self.ddt_p.min(self.ddt_c);
                next_dt = dt;
                let dt2 = 0.5 * dt;
                let dt_sq = dt * dt;
                for a in self.nstart()..n {
                    self.udot_m1[a] = self.udot_o[a];
                    self.rdot_m1[a] = self.rdot_o[a];
                }
                self.save();
                self.forces()?;
                if ivar {
                    self.ddt_p = self.vts();
                }
                for a in nb..n {
                    let xd = self.xdot(a);
                    let ud = self.udot(a);
                    self.s.x[a] = self.x_o[a] + xd * dt + (2.0 / 3.0) * ud * dt_sq
                        - (1.0 / 6.0) * self.udot_m1[a] * dt_sq;
                    self.s.v[a] = self.v_o[a] + 1.5 * ud * dt - 0.5 * self.udot_m1[a] * dt;
                    self.udot_o[a] = ud;
                    self.s.rho[a] =
                        self.rho_o[a] + 1.5 * self.s.rdot[a] * dt - 0.5 * self.rdot_m1[a] * dt;
                    self.rdot_o[a] = self.s.rdot[a];
                    self.s.te[a] = self.te_o[a] + dt2 * self.s.tedot[a];
                }
                self.eos_all(nb..n);
                let idbc = self.dbc_tick();
                if idbc {
                    for a in 0..nb {
                        self.s.rho[a] = (self.rho_o[a] + 1.5 * self.s.rdot[a] * dt
                            - 0.5 * self.rdot_m1[a] * dt)
                            .max(rho0);
                        self.rdot_o[a] = self.s.rdot[a];
                    }
                    self.eos_all(0..nb);
                }
                self.forces()?;
                if ivar {
                    self.ddt_c = self.vts();
                }
                for a in nb..n {
                    let xd = self.xdot(a);
                    let ud = self.udot(a);
                    self.s.x[a] =
                        self.x_o[a] + dt * xd + ud * dt_sq / 6.0 + self.udot_o[a] * dt_sq / 3.0;
                    self.s.v[a] = self.v_o[a]
                        + (5.0 * ud + 8.0 * self.udot_o[a] - self.udot_m1[a]) * dt / 12.0;
                    self.s.rho[a] = self.rho_o[a]
                        + (5.0 * self.s.rdot[a] + 8.0 * self.rdot_o[a] - self.rdot_m1[a]) * dt
                            / 12.0;
                    // SPHysics advances TE by dt/2 from the same base twice (§25 item 4).
                    self.s.te[a] = self.te_o[a] + dt2 * self.s.tedot[a];
                }
                self.eos_all(nb..n);
                if idbc {
                    for a in 0..nb {
                        self.s.rho[a] = (self.rho_o[a]
                            + (5.0 * self.s.rdot[a] + 8.0 * self.rdot_o[a] - self.rdot_m1[a]) * dt
                                / 12.0)
                            .max(rho0);
                    }
                    self.eos_all(0..nb);
                }
                // The main loop advances time by this step's dt (set at its start).
            }
        }
        Ok(next_dt)
    }

    fn density_filter(&mut self) {
        match self.filter {
            Filter::None => {}
            Filter::Shepard => {
                self.phys.shepard(&mut self.s, &self.nl, &self.per);
                let r = self.fluid();
                self.eos.apply(&mut self.s, r);
            }
            Filter::Mls => {
                self.phys.mls(&mut self.s, &self.nl, &self.per);
                let r = self.fluid();
                self.eos.apply(&mut self.s, r);
            }
        }
    }

    /// [`WallDensity::Summation`]: sets the boundary densities (and P, c) from the current
    /// positions; the offsets are taken at the first call. Called before every force
    /// evaluation and before every output, so a frame's boundary densities are those of its
    /// own positions (a restart from it continues the same function). A no-op otherwise.
    fn sync_walls(&mut self) {
        if !(self.dbc && self.walls == WallDensity::Summation) {
            return;
        }
        let nb = self.s.nb;
        let sums = self.phys.wall_sums(&self.s, &self.nl, &self.per);
        if self.wall_offset.is_empty() {
            self.wall_offset = (0..nb).map(|a| self.s.rho[a] - sums[a]).collect();
        }
        boundary::set_summation(
            &mut self.s,
            &sums,
            &self.wall_offset,
            f64::from(self.d.rho0),
        );
        self.eos.apply(&mut self.s, 0..nb);
    }

    /// The particles as written to PART/DETPART/EPART (boundary densities synced first).
    fn particles(&mut self) -> Particles {
        self.sync_walls();
        let dim = if D == 3 { Dim::Three } else { Dim::Two };
        let mut t = Particles::new(dim);
        for a in 0..self.s.len() {
            let x = self.s.x[a];
            let v = self.s.v[a];
            t.x.push(x[0]);
            t.z.push(x[D - 1]);
            t.u.push(v[0]);
            t.w.push(v[D - 1]);
            if D == 3 {
                t.y.push(x[1]);
                t.v.push(v[1]);
            }
            t.rho.push(self.s.rho[a]);
            t.p.push(self.s.p[a]);
            t.m.push(self.s.m[a]);
        }
        t
    }

    fn energy_row(&self, time: f64) -> [f64; 7] {
        let g = f64::from(crate::gen::G);
        let sum = |r: std::ops::Range<usize>| {
            let (mut ek, mut ep, mut te) = (0.0, 0.0, 0.0);
            for a in r {
                let m = self.s.m[a];
                ek += 0.5 * m * self.s.v[a].norm_squared();
                ep += g * m * self.s.x[a][D - 1];
                te += m * self.s.te[a];
            }
            (ek, ep, te)
        };
        let f = sum(self.fluid());
        let b = sum(self.nstart()..self.s.nb);
        [time, f.0, f.1, f.2, b.0, b.1, b.2]
    }
}

struct Outputs {
    dir: PathBuf,
    enabled: bool,
    dt: std::fs::File,
    energy: std::fs::File,
    /// ParaView output.
    vtu: Option<VtuOutput>,
    /// FLUME_FORCES (rough-channel cases only).
    flume: Option<std::fs::File>,
}

/// ParaView output during a run: folder, particle kinds, and the (time, file) entries so far.
type VtuOutput = (PathBuf, crate::post::kinds::Kinds, Vec<(f64, String)>);

impl Outputs {
    fn open(dir: &Path, enabled: bool, append_dt: bool) -> Result<Self> {
        let path_dt = dir.join("DT");
        let path_e = dir.join("ENERGY");
        let (dt, energy) = if enabled {
            let dt = std::fs::OpenOptions::new()
                .create(true)
                .append(append_dt)
                .write(true)
                .truncate(!append_dt)
                .open(&path_dt)
                .map_err(|e| Error::io(&path_dt, e))?;
            let e = std::fs::File::create(&path_e).map_err(|e| Error::io(&path_e, e))?;
            (dt, e)
        } else {
            let null = || std::fs::OpenOptions::new().write(true).open("/dev/null");
            (
                null().map_err(|e| Error::io("/dev/null", e))?,
                null().map_err(|e| Error::io("/dev/null", e))?,
            )
        };
        let mut o = Self {
            dir: dir.to_path_buf(),
            enabled,
            dt,
            energy,
            vtu: None,
            flume: None,
        };
        if enabled && !append_dt {
            o.write_dt_text(&format!("{HEADER}\n"))?;
        }
        Ok(o)
    }

    fn write_dt_text(&mut self, s: &str) -> Result<()> {
        let p = self.dir.join("DT");
        self.dt
            .write_all(s.as_bytes())
            .map_err(|e| Error::io(&p, e))
    }

    fn dt_row(&mut self, time: f32, dt1: f64, dt2: f64, dt_new: f64) -> Result<()> {
        if !self.enabled {
            return Ok(());
        }
        let row = DtRow {
            time,
            dt1: dt1 as f32,
            dt2: dt2 as f32,
            dt_new: dt_new as f32,
        };
        let text = Dt::row_text(&row, crate::fortran::ld_write::Dialect::Modern);
        self.write_dt_text(&text)
    }

    /// Opens FLUME_FORCES (appending on a restart that appends DT).
    fn open_flume(&mut self, append: bool) -> Result<()> {
        if !self.enabled {
            return Ok(());
        }
        let p = self.dir.join("FLUME_FORCES");
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(append)
            .write(true)
            .truncate(!append)
            .open(&p)
            .map_err(|e| Error::io(&p, e))?;
        if !append {
            f.write_all(format!("{FLUME_HEADER}\n").as_bytes())
                .map_err(|e| Error::io(&p, e))?;
        }
        self.flume = Some(f);
        Ok(())
    }

    fn flume_row(&mut self, row: Option<FlumeRow>) -> Result<()> {
        if let (Some(f), Some(r)) = (&mut self.flume, row) {
            let p = self.dir.join("FLUME_FORCES");
            f.write_all(r.text().as_bytes())
                .map_err(|e| Error::io(&p, e))?;
        }
        Ok(())
    }

    fn energy_row(&mut self, row: &[f64; 7]) -> Result<()> {
        if !self.enabled {
            return Ok(());
        }
        let p = self.dir.join("ENERGY");
        self.energy
            .write_all(Energy::row_text(row).as_bytes())
            .map_err(|e| Error::io(&p, e))
    }

    fn particles(&mut self, name: &str, t: &Particles, time: f32) -> Result<()> {
        if !self.enabled {
            return Ok(());
        }
        t.write(&self.dir.join(name))?;
        if let Some((dir, kinds, entries)) = &mut self.vtu {
            let file = format!("{name}.vtu");
            crate::post::vtu::write_vtu(&dir.join(&file), t, kinds, Some(f64::from(time)))?;
            if !name.starts_with("DETPART") {
                entries.push((f64::from(time), file));
            }
        }
        Ok(())
    }

    /// Rewrites the `.pvd` collection of the frames written so far (`run.pvd`).
    fn pvd(&self) -> Result<()> {
        match &self.vtu {
            Some((dir, _, entries)) if self.enabled => {
                crate::post::vtu::write_pvd(&dir.join("run.pvd"), entries)
            }
            _ => Ok(()),
        }
    }

    fn restart(&self, r: &Restart) -> Result<()> {
        if !self.enabled {
            return Ok(());
        }
        r.write(&self.dir.join("RESTART"))
    }

    fn floating_restart(&self) -> Result<()> {
        if !self.enabled {
            return Ok(());
        }
        let p = self.dir.join("Floating_Bodies.RESTART");
        std::fs::write(&p, "           0\n           0\n").map_err(|e| Error::io(&p, e))
    }
}

/// A saved frame evaluated like the solver's force pass: its state, the velocity gradients
/// and SPS stress τ/ρ of every particle, for post-processing (`sphysics stats`).
#[derive(Debug, Clone)]
pub struct StressSnapshot<const D: usize> {
    /// The state (densities, pressures and velocities as saved).
    pub state: State<D>,
    /// ∂u_i/∂x_j per particle (zeros for boundary particles).
    pub grad: Vec<SMatrix<f64, D, D>>,
    /// τ/ρ per particle (zeros for boundary particles and without SPS).
    pub tau: Vec<SMatrix<f64, D, D>>,
    /// Distance from each fluid particle to its nearest fluid neighbour within 2h (infinite
    /// for boundary particles and for fluid with no fluid neighbour): on the initial lattice
    /// it is dx; much less means the particles have paired.
    pub nearest: Vec<f64>,
}

/// The case in `dir` (its INDAT `d`) set up on the particles of one saved frame, with
/// neighbour lists of radius 2h over all of them and the frame's velocity gradients and SPS
/// stress: the start of every post-processing evaluation of a frame
/// ([`Frame::stress_snapshot`], [`Frame::force_split`]), built once per frame.
pub struct Frame<const D: usize> {
    sim: Sim<D>,
    nl: Neighbours,
    /// ∂u_i/∂x_j and τ/ρ per particle ([`Physics::stress_field`]).
    grad: Vec<SMatrix<f64, D, D>>,
    tau: Vec<SMatrix<f64, D, D>>,
    /// The case's INDAT, the location of errors in rebuilding its physics.
    file: PathBuf,
}

impl<const D: usize> Frame<D> {
    /// Sets up the case in `dir` (INDAT `d`) on the particles `parts` (a PART frame).
    pub fn new(d: &Indat, dir: &Path, parts: &Particles) -> Result<Self> {
        let mut d = d.clone();
        d.np = parts.len() as i32;
        let sim = Sim::<D>::new(d, parts, dir, &Fixes::default())?;
        let active = vec![true; sim.s.len()];
        let nl = neighbours::build(&sim.s.x, &active, 2.0 * sim.h, &sim.per, sim.s.nb);
        let (grad, tau) = sim.phys.stress_field(&sim.s, &nl, &sim.per);
        Ok(Self {
            sim,
            nl,
            grad,
            tau,
            file: dir.join("INDAT"),
        })
    }

    /// [`stress_snapshot`] of this frame.
    pub fn stress_snapshot(&self) -> StressSnapshot<D> {
        let (s, nl, per) = (&self.sim.s, &self.nl, &self.sim.per);
        let support2 = 4.0 * self.sim.h * self.sim.h;
        let nearest = (0..s.len())
            .into_par_iter()
            .map(|a| {
                let mut r2min = f64::INFINITY;
                if a >= s.nb {
                    nl.each_within(a, &s.x, per, support2, s.nb, |_, _, r2| {
                        r2min = r2min.min(r2);
                    });
                }
                r2min.sqrt()
            })
            .collect();
        StressSnapshot {
            state: s.clone(),
            grad: self.grad.clone(),
            tau: self.tau.clone(),
            nearest,
        }
    }

    /// [`frame_force_split`] of this frame.
    pub fn force_split(&self, cuts: &[f64]) -> Result<Option<(BoundaryForceSplit, Vec<CutForce>)>> {
        let (sim, nl) = (&self.sim, &self.nl);
        let Some((width, dx)) = sim.rough.as_ref().map(|r| (r.width, r.dx)) else {
            return Ok(None);
        };
        let fluid = sim.s.nb..sim.s.len();
        // Per evaluation: the force on the bed and on the walls, then the force across each cut.
        let mut totals: [Vec<f64>; 3] = Default::default();
        for (i, t) in totals.iter_mut().enumerate() {
            let mut s = sim.s.clone();
            // Pressure only and + laminar: the case rebuilt with those viscosities; the last
            // pass is the case's own physics with the frame's stress (the pass's lagged stress
            // is τ/ρ²; stress_field gives τ/ρ; the laminar passes ignore it).
            let rebuilt = if i < 2 {
                let mut di = sim.d.clone();
                di.i_viscos = 2;
                if i == 0 {
                    di.viscos_val = 0.0;
                }
                Some(crate::solver::dispatch::physics::<D>(&di, &self.file)?)
            } else {
                s.tau = self.tau.iter().zip(&s.rho).map(|(t, r)| t / *r).collect();
                None
            };
            let phys = rebuilt.as_deref().unwrap_or(sim.phys.as_ref());
            // Boundary particles exert no force on the fluid; the force on them from the fluid
            // (their acc) is unchanged and is weighed with their own masses (`sim.s.m`).
            s.m[..s.nb].fill(0.0);
            phys.forces(&mut s, nl, &sim.per);
            *t = boundary_x_forces(&s, &sim.s.m, width, dx).to_vec();
            t.extend(cuts.iter().map(|&c| {
                fluid
                    .clone()
                    .filter(|&a| s.x[a][D - 1] < c)
                    .map(|a| s.m[a] * s.acc[a][0])
                    .sum::<f64>()
            }));
        }
        let term = |k: usize| {
            let [p, l, v] = [totals[0][k], totals[1][k], totals[2][k]];
            [p, l - p, v - l]
        };
        let cut_forces = cuts
            .iter()
            .enumerate()
            .map(|(k, &z)| CutForce {
                z,
                z_over_dx: z / dx,
                terms: term(k + 2),
                drive_above: fluid
                    .clone()
                    .filter(|&a| sim.s.x[a][D - 1] >= z)
                    .map(|a| sim.s.m[a] * sim.g[0])
                    .sum(),
            })
            .collect();
        Ok(Some((
            BoundaryForceSplit {
                bed: term(0),
                wall: term(1),
            },
            cut_forces,
        )))
    }
}

/// Evaluates the velocity gradients and the SPS stress of the case in `dir` (its INDAT `d`)
/// on the particles `parts` (a PART frame), with the case's kernel, correction and viscosity.
pub fn stress_snapshot<const D: usize>(
    d: &Indat,
    dir: &Path,
    parts: &Particles,
) -> Result<StressSnapshot<D>> {
    Ok(Frame::<D>::new(d, dir, parts)?.stress_snapshot())
}

/// Σ m a_x over the boundary particles (masses `m`), split into the bed and the side walls (a boundary
/// particle within dx/2 of y = 0 or y = B belongs to a wall): the force the fluid's pair terms
/// put on them (FLUME_FORCES `react_bed`, `react_wall`).
fn boundary_x_forces<const D: usize>(s: &State<D>, m: &[f64], width: f64, dx: f64) -> [f64; 2] {
    let (mut bed, mut wall) = (0.0, 0.0);
    for (a, m) in m.iter().enumerate().take(s.nb) {
        let f = m * s.acc[a][0];
        let y = if D == 3 { s.x[a][1] } else { 0.5 * width };
        if y < 0.5 * dx || y > width - 0.5 * dx {
            wall += f;
        } else {
            bed += f;
        }
    }
    [bed, wall]
}

/// The streamwise force of the fluid on the flume's bed and side walls in one saved frame,
/// split by pair term: pressure, laminar viscosity and SPS stress (N). Each part is one force
/// evaluation of the frame with the case's kernel and correction: pressure alone (viscosity
/// 0), plus the laminar term, plus the SPS stress built from the frame's velocity gradients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryForceSplit {
    /// Bed: [pressure, laminar, SPS].
    pub bed: [f64; 3],
    /// Side walls: [pressure, laminar, SPS].
    pub wall: [f64; 3],
}

/// Evaluates [`BoundaryForceSplit`] for the flume case in `dir` (INDAT `d`) on the frame
/// `parts`; `None` when the case is not a rough flume.
pub fn boundary_force_split<const D: usize>(
    d: &Indat,
    dir: &Path,
    parts: &Particles,
) -> Result<Option<BoundaryForceSplit>> {
    Ok(frame_force_split::<D>(d, dir, parts, &[])?.map(|(b, _)| b))
}

/// The force that the fluid above a horizontal cut puts on the fluid below it, by pair term,
/// beside the drive of the fluid above: in uniform flow the two are equal less the side
/// walls' share, and the SPS part alone is the modelled shear stress times the cut's area.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct CutForce {
    /// Height of the cut above the datum (m).
    pub z: f64,
    /// The same over dx.
    pub z_over_dx: f64,
    /// Pressure, laminar and SPS parts (N).
    pub terms: [f64; 3],
    /// Σ m g_x over the fluid above the cut (N).
    pub drive_above: f64,
}

/// The cuts halfway between a flume lattice's fluid layers of spacing `dx` over `depth`:
/// z = 1.5 dx, 2.5 dx, … below the top layer.
pub fn layer_cuts(depth: f64, dx: f64) -> Vec<f64> {
    let layers = (depth / dx).round().max(1.0) as usize;
    (1..layers).map(|j| (j as f64 + 0.5) * dx).collect()
}

/// The streamwise force of the fluid above each height in `cuts` on the fluid below it, in
/// one saved frame of a flume case, split by pair term as [`boundary_force_split`] splits the
/// force on the bed ([`CutForce`]). The pair forces are antisymmetric, so the sum of m a_x
/// over the fluid below a cut, with the boundary particles' masses set to zero, is what
/// crosses the cut: its SPS part is the modelled shear stress over the cut's area, the rest
/// the momentum the pressure and laminar pairs carry down. `None` when the case is not a
/// rough flume.
pub fn layer_force_split<const D: usize>(
    d: &Indat,
    dir: &Path,
    parts: &Particles,
    cuts: &[f64],
) -> Result<Option<Vec<CutForce>>> {
    Ok(frame_force_split::<D>(d, dir, parts, cuts)?.map(|(_, c)| c))
}

/// [`boundary_force_split`] and [`layer_force_split`] from one set of three force evaluations
/// of the frame: pressure only (viscosity 0), plus the laminar term, plus the case's own
/// viscosity with the SPS stress of the frame's velocity gradients. Each part of a pair term
/// is the difference of two consecutive evaluations.
pub fn frame_force_split<const D: usize>(
    d: &Indat,
    dir: &Path,
    parts: &Particles,
    cuts: &[f64],
) -> Result<Option<(BoundaryForceSplit, Vec<CutForce>)>> {
    Frame::<D>::new(d, dir, parts)?.force_split(cuts)
}

/// Runs the case in `opts.dir` as SPHYSICS_2D/3D does.
pub fn run(opts: &RunOptions) -> Result<RunSummary> {
    let d = Indat::read(&opts.dir.join("INDAT"))?;
    match d.dim() {
        Dim::Two => run_dim::<2>(d, opts),
        Dim::Three => run_dim::<3>(d, opts),
    }
}

fn run_dim<const D: usize>(mut d: Indat, opts: &RunOptions) -> Result<RunSummary> {
    let dir = &opts.dir;
    if let Some(t) = opts.tmax {
        d.tmax = t as f32;
    }
    // Restart (FORMATS.md §7).
    let mut itime: u64 = 0;
    let mut time: f32 = 0.0;
    let mut time64: f64 = 0.0;
    let mut ngrab: i64 = 0;
    let mut dt: f32 = d.dt;
    let mut from_part = None;
    if d.i_restart_run >= 1 {
        let r = Restart::read(&dir.join("RESTART"))?;
        if r.itime > 0 {
            itime = r.itime as u64;
            time = r.time as f32;
            time64 = r.time;
            ngrab = r.ngrab;
            dt = r.dt as f32;
            from_part = Some(format!("PART_{:04}", r.ngrab));
        }
    }
    let initial = match &from_part {
        Some(name) => dir.join(name),
        None => dir.join("IPART"),
    };
    let dim = if D == 3 { Dim::Three } else { Dim::Two };
    let parts = Particles::read(&initial, Some(dim))?;
    let mut sim = Sim::<D>::new(d.clone(), &parts, dir, &opts.fixes)?;
    if opts.fixes.beeman {
        // As the original does when its lost locals are made static (-fno-automatic, the
        // fixture's extra_fnoauto run): they start at 0, so the first step has dt = 0 and
        // every later step uses the previous step's variable dt.
        sim.ddt_p = 0.0;
        sim.ddt_c = 0.0;
    }
    let append_dt = from_part.is_some() && matches!(d.i_restart_run, 1 | 3);
    let mut out = Outputs::open(dir, !opts.no_output, append_dt)?;
    if sim.rough.is_some() {
        out.open_flume(append_dt)?;
    }
    if let Some(v) = &opts.vtu {
        std::fs::create_dir_all(v).map_err(|e| Error::io(v, e))?;
        out.vtu = Some((
            v.clone(),
            crate::post::kinds::Kinds::read_with(dir, &d)?,
            Vec::new(),
        ));
    }
    let t_of = |t32: f32, t64: f64| {
        if opts.fixes.time_f64 {
            t64
        } else {
            f64::from(t32)
        }
    };
    out.energy_row(&sim.energy_row(t_of(time, time64)))?;
    let (tmax, outv, trec_ini) = (d.tmax, d.out, d.trec_ini);
    let mut grab_e: f32 = 0.0;
    let mut tdetail: f32 = 0.0;
    let mut ngrab_det = 0;
    let start = std::time::Instant::now();
    let mut steps = 0u64;
    let np = sim.s.len();
    let bar = if opts.progress {
        let b = indicatif::ProgressBar::new(1000);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} t = {msg} s  [{elapsed_precise} elapsed, ETA {eta}]",
            )
            .expect("valid template"),
        );
        Some(b)
    } else {
        None
    };
    loop {
        let now = if opts.fixes.time_f64 {
            time64 as f32
        } else {
            time
        };
        if now >= tmax {
            break;
        }
        if opts.max_steps.is_some_and(|m| steps >= m) {
            break;
        }
        sim.visc_dt = 0.0;
        let ipoute = (now - trec_ini) - outv * ngrab as f32 >= outv;
        let used = dt;
        let next = sim.step(f64::from(dt))?;
        sim.shift(f64::from(used))?;
        sim.flume_accumulate(f64::from(used));
        steps += 1;
        itime += 1;
        dt = next as f32;
        // SPHysics advances time by the NEW dt (§25 item 1) unless `step-time` is on.
        let advance = if opts.fixes.step_time && sim.integ != Integrator::Verlet {
            if sim.integ == Integrator::Beeman {
                dt
            } else {
                used
            }
        } else {
            dt
        };
        time += advance;
        time64 += f64::from(advance);
        let tnow = if opts.fixes.time_f64 {
            time64 as f32
        } else {
            time
        };
        if ipoute {
            ngrab += 1;
            let name = format!("PART_{ngrab:04}");
            out.particles(&name, &sim.particles(), tnow)?;
            out.pvd()?;
            if d.i_vort == 1 && out.enabled {
                let v = crate::io::vort::Vort {
                    dim,
                    values: sim.phys.vorticity(&sim.s, &sim.nl, &sim.per),
                };
                v.write(&dir.join(format!("VORT_{ngrab:04}")))?;
            }
            out.dt_row(tnow, sim.dt1, sim.dt2, sim.dt_new)?;
            out.floating_restart()?;
            out.restart(&Restart {
                itime: itime as i64,
                time: f64::from(tnow),
                ngrab,
                dt: f64::from(dt),
            })?;
            if opts.verbose {
                println!(" {name:<40}");
                println!(" In poute, itime = {itime}");
                println!(" time, dt {tnow} {dt} ok");
            }
        }
        if sim.filter != Filter::None
            && d.ndt_filter_perform > 0
            && itime % d.ndt_filter_perform as u64 == 0
        {
            sim.density_filter();
        }
        if grab_e > outv || tnow == trec_ini {
            out.energy_row(&sim.energy_row(t_of(tnow, time64)))?;
            // FLUME_FORCES follows ENERGY's cadence (every `out` from the start).
            let row = sim.flume_take(t_of(tnow, time64));
            out.flume_row(row)?;
            grab_e = 0.0;
        } else {
            grab_e += dt;
        }
        tdetail += dt;
        if d.t_sta_det <= tnow && tnow <= d.t_end_det && tdetail >= d.dtrec_det {
            tdetail = 0.0;
            ngrab_det += 1;
            out.particles(&format!("DETPART_{ngrab_det:04}"), &sim.particles(), tnow)?;
            out.dt_row(tnow, sim.dt1, sim.dt2, sim.dt_new)?;
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let finished = opts.max_steps.is_none_or(|m| steps < m);
    if finished {
        let tnow = if opts.fixes.time_f64 {
            time64 as f32
        } else {
            time
        };
        out.particles("EPART", &sim.particles(), tnow)?;
        out.pvd()?;
        out.dt_row(tnow, sim.dt1, sim.dt2, sim.dt_new)?;
        out.floating_restart()?;
    }
    Ok(RunSummary {
        np,
        steps,
        time: if opts.fixes.time_f64 {
            time64
        } else {
            f64::from(time)
        },
        lost: sim.lost,
        wall_s: start.elapsed().as_secs_f64(),
        mean_neighbours: sim.interactions as f64 / (sim.evaluations.max(1) as f64 * np as f64),
        interactions: sim.interactions,
        evaluations: sim.evaluations,
        list_builds: sim.list_builds,
    })
}
