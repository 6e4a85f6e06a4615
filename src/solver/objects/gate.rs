//! The gate (docs/solver/moving-objects.md §2): a range of boundary particles that, from its
//! start time on, moves with a constant velocity, its vertical position capped at the top of
//! the initial domain. SPHysics: `movingGate_2D`, the `gate` file.

use super::spec::GateSpec;
use crate::error::Result;
use crate::solver::hooks::{Hook, Update};
use crate::solver::step::Core;
use nalgebra::SVector;
use std::ops::Range;

/// The gate of a run.
#[derive(Debug, Clone)]
pub struct Gate<const D: usize> {
    range: Range<usize>,
    velocity: SVector<f64, D>,
    start: f64,
    /// The cap of the vertical position: the top of the initial domain, max z + 0.1 h.
    /// SPHysics: `zmax_ini`.
    top: f64,
}

impl<const D: usize> Gate<D> {
    /// The gate `spec` over the run's initial state.
    pub fn new(spec: &GateSpec, core: &Core<D>) -> Self {
        let mut velocity = SVector::<f64, D>::zeros();
        velocity[0] = spec.velocity[0];
        if D == 3 {
            velocity[1] = spec.velocity[1];
        }
        velocity[D - 1] = spec.velocity[2];
        let zmax = core
            .s
            .x
            .iter()
            .map(|x| x[D - 1])
            .fold(f64::NEG_INFINITY, f64::max);
        Self {
            range: spec.range.clone(),
            velocity,
            start: spec.start,
            top: zmax + 0.1 * core.cfg.h,
        }
    }
}

impl<const D: usize> Hook<D> for Gate<D> {
    fn name(&self) -> &'static str {
        "gate"
    }

    /// At the end of the step, once the step-start time has reached the start time:
    /// x += v dt, z capped at the initial top, and the gate's velocity set.
    fn after_update(&mut self, core: &mut Core<D>, at: Update, dt: f64) -> Result<()> {
        if at != Update::Corrector || core.time < self.start {
            return Ok(());
        }
        let s = &mut core.s;
        for a in self.range.clone() {
            let mut x = s.x[a] + self.velocity * dt;
            x[D - 1] = x[D - 1].min(self.top);
            s.x[a] = x;
            s.v[a] = self.velocity;
        }
        Ok(())
    }
}
