//! The sliding (Raichlen) wedge of test case 4 (docs/solver/moving-objects.md §4): every
//! moving boundary particle follows the measured trajectory of `Benchmark_4_run30.txt` down
//! the beach slope. SPHysics: `movingWedge_2D`, `Tsunami_Landslide.txt`.

use super::spec::WedgeSpec;
use crate::error::Result;
use crate::solver::hooks::{Hook, Update};
use crate::solver::step::Core;

/// The wedge of a run.
#[derive(Debug, Clone)]
pub struct Wedge {
    spec: WedgeSpec,
    /// Rest positions (x, z). SPHysics: `xp_initial`, `zp_initial`.
    rest: Vec<(f64, f64)>,
}

impl Wedge {
    /// The wedge `spec` over the run's initial state.
    pub fn new<const D: usize>(spec: &WedgeSpec, core: &Core<D>) -> Self {
        let rest = spec
            .range
            .clone()
            .map(|a| (core.s.x[a][0], core.s.x[a][D - 1]))
            .collect();
        Self {
            spec: spec.clone(),
            rest,
        }
    }
}

impl<const D: usize> Hook<D> for Wedge {
    fn name(&self) -> &'static str {
        "sliding wedge"
    }

    /// At the end of the step, for the step-start time t in (t_{i−1}, t_i]: the wedge's
    /// position interpolated in the trajectory, down the slope, and its velocity from the
    /// displacement over the step (from REAL(4) old positions, as SPHysics keeps them).
    fn after_update(&mut self, core: &mut Core<D>, at: Update, dt: f64) -> Result<()> {
        if at != Update::Corrector {
            return Ok(());
        }
        let (t, w) = (core.time, &self.spec);
        let i = w.t.partition_point(|&ti| ti < t);
        if i == 0 || i >= w.t.len() {
            return Ok(());
        }
        let f = (t - w.t[i - 1]) / (w.t[i] - w.t[i - 1]);
        let shift = w.x[i - 1] + f * (w.x[i] - w.x[i - 1]);
        for (k, a) in w.range.clone().enumerate() {
            let (x0, z0) = self.rest[k];
            let x = x0 - shift;
            let z = z0 - (x0 - x) * w.slope;
            let (xo, zo) = (
                f64::from(core.s.x[a][0] as f32),
                f64::from(core.s.x[a][D - 1] as f32),
            );
            core.s.x[a][0] = x;
            core.s.x[a][D - 1] = z;
            core.s.v[a][0] = (x - xo) / dt;
            core.s.v[a][D - 1] = (z - zo) / dt;
        }
        Ok(())
    }
}
