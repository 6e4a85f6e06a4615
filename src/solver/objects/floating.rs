//! Floating bodies (docs/solver/floating-bodies.md): rigid bodies of boundary particles moved
//! by the forces the fluid puts on them. After each force evaluation the hook sums the force
//! and torque on every body; after each position update it advances the body's centre,
//! velocity, orientation and rotation rate with the integrator's own pattern, and places the
//! body's particles rigidly. One source for 2D and 3D: angular quantities are kept in three
//! components (a 2D case's x–z plane is the y = 0 plane, its rotation the y component).
//! SPHysics: `rigid_body_motion_2D`, `iopt_FloatingBodies`.

use super::spec::{BodySpec, FloatingSpec};
use crate::error::Result;
use crate::io::floating::FloatingBodies;
use crate::io::options::Algorithm;
use crate::io::Real;
use crate::solver::checkpoint::{Reader, Writer};
use crate::solver::hooks::{Hook, Update};
use crate::solver::step::Core;
use nalgebra::{Matrix3, Rotation3, SVector, Vector3};

/// A vector of the run's dimension in three components ((x, z) → (x, 0, z) in 2D).
pub fn lift<const D: usize>(v: &SVector<f64, D>) -> Vector3<f64> {
    if D == 3 {
        Vector3::new(v[0], v[1], v[2])
    } else {
        Vector3::new(v[0], 0.0, v[D - 1])
    }
}

/// The run's components of a three-component vector (the inverse of [`lift`]).
pub fn drop<const D: usize>(w: &Vector3<f64>) -> SVector<f64, D> {
    let mut v = SVector::<f64, D>::zeros();
    v[0] = w[0];
    if D == 3 {
        v[1] = w[1];
    }
    v[D - 1] = w[2];
    v
}

/// The motion of one body at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Motion {
    /// Centre of gravity. SPHysics: `Box_XC`, `Box_ZC`.
    centre: Vector3<f64>,
    /// SPHysics: `bigU`, `bigW`.
    velocity: Vector3<f64>,
    /// Orientation from the initial one.
    rotation: Rotation3<f64>,
    /// SPHysics: `bigOmegaY`.
    omega: Vector3<f64>,
}

/// One body: its constants, its particles' offsets in the body frame and its motion.
#[derive(Debug, Clone)]
struct Body {
    range: std::ops::Range<usize>,
    mass: f64,
    /// SPHysics: `friction_coeff`.
    friction: f64,
    /// Principal moments about the initial axes.
    inertia: Matrix3<f64>,
    /// The particles' offsets from the centre at t = 0.
    offsets: Vec<Vector3<f64>>,
    now: Motion,
    /// The motion at the start of the step.
    start: Motion,
    /// The translational and angular accelerations of the last force evaluation.
    acc: (Vector3<f64>, Vector3<f64>),
}

/// The floating bodies of a run.
pub struct Floating<const D: usize> {
    bodies: Vec<Body>,
    file: FloatingBodies,
    scheme: Algorithm,
    /// The step's time step, kept from the predictor (the predictor–corrector passes the
    /// next step's dt to its corrector hooks).
    dt: f64,
}

/// exp(θ [ω]×): the rotation by the angle |θ ω| about ω.
fn turn(omega: &Vector3<f64>, t: f64) -> Rotation3<f64> {
    Rotation3::from_scaled_axis(omega * t)
}

impl<const D: usize> Floating<D> {
    /// The bodies of `spec` over the run's initial state: offsets from the particles'
    /// positions, the particles given the body's rigid velocity.
    pub fn new(spec: &FloatingSpec, core: &mut Core<D>) -> Self {
        let bodies = spec
            .bodies
            .iter()
            .map(|b: &BodySpec| {
                let centre = Vector3::from(b.centre);
                let now = Motion {
                    centre,
                    velocity: Vector3::from(b.velocity),
                    rotation: Rotation3::identity(),
                    omega: Vector3::from(b.omega),
                };
                Body {
                    range: b.range.clone(),
                    mass: b.mass,
                    friction: b.friction,
                    inertia: Matrix3::from_diagonal(&Vector3::from(b.inertia)),
                    offsets: b
                        .range
                        .clone()
                        .map(|a| lift(&core.s.x[a]) - centre)
                        .collect(),
                    now,
                    start: now,
                    acc: (Vector3::zeros(), Vector3::zeros()),
                }
            })
            .collect();
        let mut f = Self {
            bodies,
            file: spec.file.clone(),
            scheme: core.cfg.algorithm,
            dt: f64::from(core.cfg.dt),
        };
        for i in 0..f.bodies.len() {
            f.place(core, i, false);
        }
        f.record(core);
        f
    }

    /// The particles of body `i` at its current motion: x = X + R r₀ (wrapped into a
    /// periodic domain), v = U + ω × R r₀; with `move_x` false only the velocities.
    fn place(&self, core: &mut Core<D>, i: usize, move_x: bool) {
        let b = &self.bodies[i];
        let m = &b.now;
        for (k, a) in b.range.clone().enumerate() {
            let r = m.rotation * b.offsets[k];
            if move_x {
                let mut x = drop::<D>(&(m.centre + r));
                core.domain.wrap(&mut x);
                core.s.x[a] = x;
            }
            core.s.v[a] = drop::<D>(&(m.velocity + m.omega.cross(&r)));
        }
        if move_x {
            core.update_walls(b.range.clone());
        }
    }

    /// The bodies' state as Floating_Bodies.RESTART writes it.
    fn record(&mut self, core: &mut Core<D>) {
        for (b, r) in self.bodies.iter().zip(self.file.bodies.iter_mut()) {
            let m = &b.now;
            let two = |v: &Vector3<f64>| -> Vec<f64> {
                if D == 3 {
                    vec![v[0], v[1], v[2]]
                } else {
                    vec![v[0], v[2]]
                }
            };
            let double = r.centre.first().is_some_and(|c| c.double);
            r.centre = two(&m.centre)
                .into_iter()
                .map(|value| {
                    if double {
                        Real { value, double }
                    } else {
                        Real {
                            value: f64::from(value as f32),
                            double,
                        }
                    }
                })
                .collect();
            r.velocity = two(&m.velocity).into_iter().map(|x| x as f32).collect();
            r.omega = if D == 3 {
                vec![m.omega[0] as f32, m.omega[1] as f32, m.omega[2] as f32]
            } else {
                vec![m.omega[1] as f32]
            };
        }
        core.floating = Some(self.file.clone());
    }

    /// Advances every body over the stage that ends at `at` and places its particles.
    fn advance(&mut self, core: &mut Core<D>, at: Update) {
        let dt = self.dt;
        let symplectic = self.scheme == Algorithm::Symplectic;
        for i in 0..self.bodies.len() {
            let b = &mut self.bodies[i];
            let (a, alpha) = b.acc;
            match at {
                Update::Predictor => {
                    b.start = b.now;
                    let o = b.start;
                    b.now = Motion {
                        centre: o.centre + 0.5 * dt * o.velocity,
                        velocity: o.velocity + 0.5 * dt * a,
                        rotation: turn(&o.omega, 0.5 * dt) * o.rotation,
                        omega: o.omega + 0.5 * dt * alpha,
                    };
                }
                Update::Corrector => {
                    let (o, h) = (b.start, b.now);
                    let velocity = o.velocity + dt * a;
                    let omega = o.omega + dt * alpha;
                    // The fluid's position update: x + dt/2 (v^n + v^{n+1}) in the
                    // symplectic scheme, x + dt v^{n+½} in the predictor–corrector.
                    let (centre, rotation) = if symplectic {
                        (
                            o.centre + 0.5 * dt * (o.velocity + velocity),
                            turn(&omega, 0.5 * dt) * h.rotation,
                        )
                    } else {
                        (o.centre + dt * h.velocity, turn(&h.omega, dt) * o.rotation)
                    };
                    b.now = Motion {
                        centre,
                        velocity,
                        rotation,
                        omega,
                    };
                }
                Update::Step => return,
            }
            self.place(core, i, true);
        }
        if at == Update::Corrector {
            self.record(core);
        }
    }
}

impl<const D: usize> Hook<D> for Floating<D> {
    fn name(&self) -> &'static str {
        "floating bodies"
    }

    /// The force and torque on each body from its particles' forces (dynamic walls: m a of
    /// the pair pass; repulsive walls: the reaction to the wall force and wall viscosity on
    /// the fluid), giving A = F/M + g and α = I⁻¹(τ − ω × Iω) with I = R I₀ Rᵀ.
    fn after_forces(&mut self, core: &mut Core<D>) {
        let first = self.bodies[0].range.start;
        let range = first..core.s.nb;
        let ranges: Vec<_> = self
            .bodies
            .iter()
            .map(|b| (b.range.clone(), b.friction))
            .collect();
        let touch = core
            .phys
            .contacts(&mut core.s, &core.domain.periodic, &core.walls, &ranges);
        let fluid: Vec<SVector<f64, D>> = if core.cfg.dynamic_walls() {
            range.clone().map(|a| core.s.m[a] * core.s.acc[a]).collect()
        } else {
            core.phys.wall_reactions(
                &core.s,
                core.neighbours(),
                &core.domain.periodic,
                &core.walls,
                range.clone(),
            )
        };
        let forces: Vec<SVector<f64, D>> = range
            .zip(fluid.iter().zip(&touch))
            .map(|(a, (f, t))| f + core.s.m[a] * t)
            .collect();
        let g = lift(&core.g);
        for b in &mut self.bodies {
            let mut f = Vector3::zeros();
            let mut tau = Vector3::zeros();
            for (k, a) in b.range.clone().enumerate() {
                let fk = lift(&forces[a - first]);
                f += fk;
                tau += (b.now.rotation * b.offsets[k]).cross(&fk);
            }
            let r = b.now.rotation.matrix();
            let iw = r * b.inertia * r.transpose();
            let w = b.now.omega;
            let alpha = iw
                .try_inverse()
                .map_or(Vector3::zeros(), |inv| inv * (tau - w.cross(&(iw * w))));
            let alpha = if D == 3 {
                alpha
            } else {
                Vector3::new(0.0, alpha[1], 0.0)
            };
            b.acc = (f / b.mass + g, alpha);
        }
    }

    /// Σ M U over the bodies.
    fn momentum(&self) -> Option<Vector3<f64>> {
        Some(self.bodies.iter().map(|b| b.mass * b.now.velocity).sum())
    }

    fn after_update(&mut self, core: &mut Core<D>, at: Update, dt: f64) -> Result<()> {
        if at == Update::Predictor {
            self.dt = dt;
        }
        self.advance(core, at);
        Ok(())
    }

    fn save(&self, w: &mut Writer) {
        for b in &self.bodies {
            for m in [&b.now, &b.start] {
                let q = m.rotation.matrix();
                for v in [&m.centre, &m.velocity, &m.omega] {
                    for k in 0..3 {
                        w.f64(v[k]);
                    }
                }
                for k in 0..9 {
                    w.f64(q[k]);
                }
            }
            for v in [&b.acc.0, &b.acc.1] {
                for k in 0..3 {
                    w.f64(v[k]);
                }
            }
        }
        w.f64(self.dt);
    }

    fn load(&mut self, r: &mut Reader) -> Result<()> {
        let v3 = |r: &mut Reader, name: &str| -> Result<Vector3<f64>> {
            Ok(Vector3::new(r.f64(name)?, r.f64(name)?, r.f64(name)?))
        };
        for b in &mut self.bodies {
            let mut ms = [b.now, b.start];
            for m in &mut ms {
                m.centre = v3(r, "body centre")?;
                m.velocity = v3(r, "body velocity")?;
                m.omega = v3(r, "body rotation rate")?;
                let mut q = Matrix3::zeros();
                for k in 0..9 {
                    q[k] = r.f64("body rotation")?;
                }
                m.rotation = Rotation3::from_matrix_unchecked(q);
            }
            [b.now, b.start] = ms;
            b.acc = (
                v3(r, "body acceleration")?,
                v3(r, "body angular acceleration")?,
            );
        }
        self.dt = r.f64("body time step")?;
        Ok(())
    }
}
