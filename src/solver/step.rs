//! The stages of a time step (docs/ARCHITECTURE.md §3): [`Core`] is what every stage works on
//! — the particles, the case's physics, the neighbour lists, the container and the step's
//! running figures — with the stages themselves: a force evaluation ([`Core::forces`],
//! SPHysics' FORCES: limits, lists, pair pass), the variable time step ([`Core::vts`]), the
//! EoS update and the DBC cadence. The integrators ([`crate::solver::integrator`]) order
//! them, with the stage hooks ([`crate::solver::hooks`]) between; [`crate::solver::stepper`]
//! puts a run's together.

use super::boundary::{self, WallConsts, Walls};
use super::checkpoint::{Reader, Writer};
use super::config::RunConfig;
use super::dispatch::Physics;
use super::eos::EosModel;
use super::limits::Domain;
use super::neighbours::{self, Neighbours};
use super::State;
use crate::error::{Error, Location, Result};
use crate::io::options::{DensityFilter, WallDensity};
use crate::io::part::Particles;
use crate::io::Dim;
use nalgebra::SVector;

/// Neighbour-list skin in units of h (docs/solver/neighbours.md §3).
pub const SKIN: f64 = 0.3;

/// The running figures of a run that the stages set and the outputs read.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Facts {
    /// Signed maximum of r·v/(r² + η²) over the pairs of the step's force evaluations (reset
    /// at the start of each step). SPHysics: `visc_dt`.
    pub visc_dt: f64,
    /// √(h/|a|max) of the last time-step estimate. SPHysics: `dt_1`.
    pub dt1: f64,
    /// h/(c_max + h visc_dt) of the last estimate. SPHysics: `dt_2`.
    pub dt2: f64,
    /// CFL · min(dt1, dt2) of the last estimate. SPHysics: `dt_new`.
    pub dt_new: f64,
    /// Directed pair interactions evaluated (gather form counts each pair from both sides).
    pub interactions: u64,
    /// Force evaluations.
    pub evaluations: u64,
    /// Neighbour-list builds: lists are reused until some particle has moved half the skin.
    pub list_builds: u64,
    /// −Σ m a_x of the roughness drag of the last force evaluation over the (bed, wall)
    /// subregions (N; zero without a drag hook): what FLUME_FORCES accounts.
    pub drag_x: [f64; 2],
}

/// The neighbour lists and what they were built from.
#[derive(Debug, Default)]
struct Lists<const D: usize> {
    nl: Neighbours,
    x0: Vec<SVector<f64, D>>,
    active: Vec<bool>,
}

/// What every stage of a step works on.
pub struct Core<const D: usize> {
    /// The run's configuration.
    pub cfg: RunConfig,
    /// The particles.
    pub s: State<D>,
    /// The per-pair physics (kernel × correction × viscosity), chosen once.
    pub phys: Box<dyn Physics<D>>,
    /// The equation of state.
    pub eos: EosModel,
    /// The container, periodic images and lost particles.
    pub domain: Domain<D>,
    /// Gravity (the rough-channel block's vector when it has one).
    pub g: SVector<f64, D>,
    /// The step's running figures.
    pub facts: Facts,
    lists: Lists<D>,
    /// Steps since the last DBC density update. SPHysics: `nstep_DBC`.
    dbc_count: i64,
    /// [`WallDensity::Summation`]: ρ(t0) − Σ_f m W(t0) per boundary particle, set at the
    /// first force evaluation.
    wall_offset: Vec<f64>,
    /// Particles parked since the integrator last cleared their history.
    parked: Vec<usize>,
    /// The time at the start of the current step, as the moving objects read it.
    /// SPHysics: `time` inside the step.
    pub time: f64,
    /// The frames of repulsive walls (empty for dynamic boundaries).
    pub walls: Walls<D>,
    /// The floating bodies' current state as Floating_Bodies.RESTART holds it (set by the
    /// floating-body hook, docs/solver/floating-bodies.md §4; none without bodies).
    pub floating: Option<crate::io::floating::FloatingBodies>,
}

/// A vector from the x, y, z columns of a particle file (y dropped in 2D).
fn column<const D: usize>(a: &[f64], b: &[f64], c: &[f64], i: usize) -> SVector<f64, D> {
    let mut v = SVector::<f64, D>::zeros();
    v[0] = a[i];
    if D == 3 {
        v[1] = b[i];
    }
    v[D - 1] = c[i];
    v
}

impl<const D: usize> Core<D> {
    /// Sets up the case `cfg` on the particles `parts` (IPART, or the PART frame a run
    /// restarts from): EoS at read-in, the container, gravity (docs/solver/overview.md §2).
    pub fn new(cfg: RunConfig, parts: &Particles) -> Result<Self> {
        let np = parts.len();
        if np != cfg.np {
            return Err(Error::Inconsistent {
                location: Location::new(&cfg.file, 26),
                message: format!("INDAT np = {} but the particle file has {np} rows", cfg.np),
            });
        }
        let phys = super::dispatch::physics::<D>(&cfg);
        let eos = EosModel::of(&cfg);
        let mut s = State::<D>::new(
            cfg.nb,
            cfg.nbf,
            (0..np)
                .map(|i| column(&parts.x, &parts.y, &parts.z, i))
                .collect(),
            (0..np)
                .map(|i| column(&parts.u, &parts.v, &parts.w, i))
                .collect(),
            parts.rho.clone(),
            parts.m.clone(),
        );
        if cfg.fixes.ideal_gas_te0 {
            s.te.fill(cfg.te0);
        }
        eos.apply(&mut s, 0..np);
        let domain = Domain::of(&cfg, &s);
        let walls = match &cfg.repulsive {
            Some(r) => {
                let consts = WallConsts {
                    h: cfg.h,
                    h_swl: r.h_swl,
                    beta: r.coef / 10.0,
                    cs0: cfg.cs0(),
                    visc_wall: r.visc_wall,
                    g: f64::from(crate::constants::G),
                };
                Walls::new(&r.normals, &r.file, &s.x, cfg.nb, consts, &domain.periodic)?
            }
            None => Walls::default(),
        };
        let mut g = State::<D>::gravity(f64::from(crate::constants::G));
        if let Some(r) = &cfg.rough {
            // Gravity becomes the block's vector (tilted by the bed slope in a flume).
            let v = r.block.gravity;
            g[0] = v[0];
            if D == 3 {
                g[1] = v[1];
            }
            g[D - 1] = v[2];
        }
        Ok(Self {
            cfg,
            s,
            phys,
            eos,
            domain,
            g,
            facts: Facts::default(),
            lists: Lists::default(),
            dbc_count: 0,
            wall_offset: Vec::new(),
            parked: Vec::new(),
            time: 0.0,
            walls,
            floating: None,
        })
    }

    /// Writes everything of the core the next step reads into a checkpoint: the particles
    /// (every attribute), the running figures, the lists' positions, the DBC counter, the
    /// summation walls' offsets, the parked particles not yet cleared, the container.
    pub fn save(&self, w: &mut Writer) {
        let s = &self.s;
        w.usize(s.nb);
        w.usize(s.nbf);
        w.vecs(&s.x);
        w.vecs(&s.v);
        for a in [&s.rho, &s.p, &s.c, &s.m, &s.vol, &s.te] {
            w.f64s(a);
        }
        w.u8s(&s.iflag);
        w.vecs(&s.acc);
        w.f64s(&s.rdot);
        w.f64s(&s.tedot);
        w.vecs(&s.xcor);
        w.mats(&s.tau);
        let f = &self.facts;
        for v in [f.visc_dt, f.dt1, f.dt2, f.dt_new, f.drag_x[0], f.drag_x[1]] {
            w.f64(v);
        }
        for v in [f.interactions, f.evaluations, f.list_builds] {
            w.u64(v);
        }
        w.vecs(&self.lists.x0);
        let active: Vec<u8> = self.lists.active.iter().map(|&b| u8::from(b)).collect();
        w.u8s(&active);
        w.i64(self.dbc_count);
        w.f64s(&self.wall_offset);
        w.usizes(&self.parked);
        let dm = &self.domain;
        for v in [&dm.min, &dm.max, &dm.periodic.length, &dm.periodic.min] {
            w.f64s(v);
        }
        w.f64(dm.xtrash);
        w.usize(dm.lost);
        w.usize(dm.lost_floor);
        if self.muscl() {
            w.vecs(&s.grad_rho);
            w.mats(&s.grad_v);
        }
    }

    /// Whether the pair pass keeps gradients between evaluations (a Riemann solver with the
    /// MUSCL reconstruction).
    fn muscl(&self) -> bool {
        self.cfg.tvd && self.cfg.riemann != crate::io::options::RiemannSolver::None
    }

    /// Reads what [`Core::save`] wrote, over a core set up for the same case, and rebuilds
    /// the neighbour lists from the saved build positions (the lists are a function of them).
    pub fn load(&mut self, r: &mut Reader) -> Result<()> {
        let n = self.s.len();
        let (nb, nbf) = (r.usize("nb")?, r.usize("nbf")?);
        if (nb, nbf) != (self.s.nb, self.s.nbf) {
            return Err(r.error(
                "nb, nbf",
                &format!("{}, {} as in INDAT", self.s.nb, self.s.nbf),
                format!("{nb}, {nbf}"),
            ));
        }
        let s = &mut self.s;
        s.x = r.vecs("x", Some(n))?;
        s.v = r.vecs("v", Some(n))?;
        for (a, name) in [
            (&mut s.rho, "rho"),
            (&mut s.p, "p"),
            (&mut s.c, "c"),
            (&mut s.m, "m"),
            (&mut s.vol, "vol"),
            (&mut s.te, "te"),
        ] {
            *a = r.f64s(name, Some(n))?;
        }
        s.iflag = r.u8s("iflag", Some(n))?;
        s.acc = r.vecs("acc", Some(n))?;
        s.rdot = r.f64s("rdot", Some(n))?;
        s.tedot = r.f64s("tedot", Some(n))?;
        s.xcor = r.vecs("xcor", Some(n))?;
        s.tau = r.mats("tau", Some(n))?;
        let f = &mut self.facts;
        let [bed, wall] = &mut f.drag_x;
        for v in [
            &mut f.visc_dt,
            &mut f.dt1,
            &mut f.dt2,
            &mut f.dt_new,
            bed,
            wall,
        ] {
            *v = r.f64("facts")?;
        }
        for v in [&mut f.interactions, &mut f.evaluations, &mut f.list_builds] {
            *v = r.u64("facts")?;
        }
        self.lists.x0 = r.vecs("list positions", None)?;
        self.lists.active = r
            .u8s("list flags", None)?
            .into_iter()
            .map(|b| b != 0)
            .collect();
        self.dbc_count = r.i64("dbc counter")?;
        self.wall_offset = r.f64s("wall offsets", None)?;
        self.parked = r.usizes("parked")?;
        let dm = &mut self.domain;
        for (v, name) in [
            (&mut dm.min, "container min"),
            (&mut dm.max, "container max"),
            (&mut dm.periodic.length, "periods"),
            (&mut dm.periodic.min, "period origins"),
        ] {
            let x = r.f64s(name, Some(D))?;
            v.copy_from_slice(&x);
        }
        dm.xtrash = r.f64("xtrash")?;
        dm.lost = r.usize("lost")?;
        dm.lost_floor = r.usize("lost through the floor")?;
        if self.muscl() {
            self.s.grad_rho = r.vecs("density gradients", None)?;
            self.s.grad_v = r.mats("velocity gradients", None)?;
        }
        if !self.walls.is_empty() {
            let nb = self.s.nb;
            self.walls.update(&self.s.x, 0..nb, &self.domain.periodic);
        }
        if !self.lists.x0.is_empty() {
            let radius = 2.0 * self.cfg.h + SKIN * self.cfg.h;
            self.lists.nl = neighbours::build(
                &self.lists.x0,
                &self.lists.active,
                radius,
                &self.domain.periodic,
                self.s.nb,
            );
        }
        Ok(())
    }

    /// The fluid particles.
    pub fn fluid(&self) -> std::ops::Range<usize> {
        self.s.nb..self.s.len()
    }

    /// The first particle whose density evolves: 0 with dynamic boundaries, nb otherwise.
    /// SPHysics: `nstart`.
    pub fn nstart(&self) -> usize {
        if self.cfg.dynamic_walls() {
            0
        } else {
            self.s.nb
        }
    }

    /// Recomputes the repulsive-wall frames of the boundary particles in `range` from their
    /// current positions (a no-op for dynamic boundaries). SPHysics: `updateNormals_2D`.
    pub fn update_walls(&mut self, range: std::ops::Range<usize>) {
        if !self.walls.is_empty() {
            self.walls.update(&self.s.x, range, &self.domain.periodic);
        }
    }

    /// The neighbour lists of the last build.
    pub fn neighbours(&self) -> &Neighbours {
        &self.lists.nl
    }

    /// `check_limits` (docs/solver/boundaries.md §5).
    pub fn check_limits(&mut self) -> Result<()> {
        self.domain
            .check(&mut self.s, &mut self.parked, &self.cfg.file)
    }

    /// The particles parked since the last call (the integrator clears their velocity
    /// history).
    pub fn take_parked(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.parked)
    }

    /// Rebuilds the neighbour lists if they are stale: when the active set changed or a
    /// particle moved more than half the skin since the last build (results do not depend on
    /// the thread count either way; the pair loops re-test r < 2h).
    pub fn refresh_lists(&mut self) {
        let nb = self.s.nb;
        let active: Vec<bool> = self.s.iflag.iter().map(|&f| f == 1).collect();
        let skin = SKIN * self.cfg.h;
        let per = &self.domain.periodic;
        let stale = active != self.lists.active
            || self.lists.x0.len() != self.s.len()
            || neighbours::moved_beyond(&self.s.x, &self.lists.x0, per, 0.5 * skin);
        if stale {
            self.facts.list_builds += 1;
            self.lists.nl = neighbours::build(&self.s.x, &active, 2.0 * self.cfg.h + skin, per, nb);
            self.lists.x0 = self.s.x.clone();
            self.lists.active = active;
        }
    }

    /// A force evaluation (SPHysics' FORCES): limits, lists, the summation walls'
    /// densities, the pair pass (KGC pre-pass included). The stage hooks around it are the
    /// integrator's ([`crate::solver::integrator::evaluate`]).
    pub fn forces(&mut self) -> Result<()> {
        self.check_limits()?;
        self.refresh_lists();
        self.sync_walls();
        let (vd, pairs) = self.phys.forces(
            &mut self.s,
            &self.lists.nl,
            &self.domain.periodic,
            &self.walls,
        );
        self.facts.interactions += pairs;
        self.facts.evaluations += 1;
        if vd > self.facts.visc_dt {
            self.facts.visc_dt = vd;
        }
        Ok(())
    }

    /// The acceleration with gravity (zero gravity for parked particles). SPHysics: `udot`.
    pub fn udot(&self, a: usize) -> SVector<f64, D> {
        self.s.acc[a] + self.g * f64::from(self.s.iflag[a])
    }

    /// The advection velocity with the XSPH correction. SPHysics: `xdot`.
    pub fn xdot(&self, a: usize) -> SVector<f64, D> {
        self.s.v[a] + self.s.xcor[a]
    }

    /// The two time-step limits of the variable time step (docs/solver/integrators.md §7)
    /// for the current rates: dt1 = √(h/|a|max) (gravity added for the particle of the largest
    /// pair acceleration), dt2 = h/(c_max + h visc_dt).
    pub fn dt_limits(&self) -> (f64, f64) {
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
        let h = self.cfg.h;
        let dt1 = (h / f).sqrt();
        let dt2 = if cs_max > 0.0 {
            h / (cs_max + h * self.facts.visc_dt)
        } else {
            dt1
        };
        (dt1, dt2)
    }

    /// The variable time step (docs/solver/integrators.md §7): sets dt1, dt2 and dt_new of
    /// [`Facts`] and returns dt_new = CFL · min(dt1, dt2).
    pub fn vts(&mut self) -> f64 {
        let (dt1, dt2) = self.dt_limits();
        let facts = &mut self.facts;
        facts.dt1 = dt1;
        facts.dt2 = dt2;
        facts.dt_new = self.cfg.cfl * dt1.min(dt2);
        facts.dt_new
    }

    /// Volumes m/ρ, then p and c, of the particles in `range`.
    pub fn eos_all(&mut self, range: std::ops::Range<usize>) {
        for a in range.clone() {
            self.s.vol[a] = self.s.m[a] / self.s.rho[a];
        }
        self.eos.apply(&mut self.s, range);
    }

    /// Whether this step updates the boundary densities (docs/solver/integrators.md §9):
    /// every `ndt_DBCPerform`-th step with continuity walls; never with summation walls,
    /// whose densities follow the positions before each force evaluation.
    pub fn dbc_tick(&mut self) -> bool {
        if !self.cfg.dynamic_walls() || self.cfg.walls == WallDensity::Summation {
            return false;
        }
        self.dbc_count += 1;
        if self.dbc_count % self.cfg.dbc_every == 0 {
            self.dbc_count = 0;
            true
        } else {
            false
        }
    }

    /// The density filter of the run (docs/solver/filters.md), over the lists of the step's
    /// last force evaluation.
    pub fn density_filter(&mut self) {
        let (nl, per) = (&self.lists.nl, &self.domain.periodic);
        match self.cfg.filter {
            DensityFilter::None => return,
            DensityFilter::Shepard => self.phys.shepard(&mut self.s, nl, per),
            DensityFilter::Mls => self.phys.mls(&mut self.s, nl, per),
        }
        let r = self.fluid();
        self.eos.apply(&mut self.s, r);
    }

    /// [`WallDensity::Summation`]: sets the boundary densities (and P, c) from the current
    /// positions; the offsets are taken at the first call. Called before every force
    /// evaluation and before every output, so a frame's boundary densities are those of its
    /// own positions (a restart from it continues the same function). A no-op otherwise.
    pub fn sync_walls(&mut self) {
        if !(self.cfg.dynamic_walls() && self.cfg.walls == WallDensity::Summation) {
            return;
        }
        let nb = self.s.nb;
        let sums = self
            .phys
            .wall_sums(&self.s, &self.lists.nl, &self.domain.periodic);
        if self.wall_offset.is_empty() {
            self.wall_offset = (0..nb).map(|a| self.s.rho[a] - sums[a]).collect();
        }
        boundary::set_summation(&mut self.s, &sums, &self.wall_offset, self.cfg.rho0);
        self.eos.apply(&mut self.s, 0..nb);
    }

    /// The particles as PART, DETPART and EPART hold them (x z u w ρ p m; 3D with y, v).
    pub fn particles(&self) -> Particles {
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

    /// An ENERGY row at `time`: time, then kinetic, potential (g z with g = 9.81) and
    /// thermal energy of the fluid and of the boundary particles whose density evolves
    /// (docs/solver/overview.md §4).
    pub fn energy_row(&self, time: f64) -> [f64; 7] {
        let g = f64::from(crate::constants::G);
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

    /// The fluid vorticity of the current state (docs/solver/pair-terms.md §6): 1 (2D) or 3
    /// (3D) components per particle, zero for boundary particles.
    pub fn vorticity(&self) -> Vec<f64> {
        self.phys
            .vorticity(&self.s, &self.lists.nl, &self.domain.periodic)
    }
}
