//! The roughness drag as a stage hook of the solver (docs/rough-channel.md §4): after each
//! force evaluation every active fluid particle in the roughness layer gets the drag
//! acceleration of [`Roughness::acceleration`], and the streamwise drag it puts on the fluid
//! is summed by subregion for FLUME_FORCES ([`crate::rough::balance`]).

use super::roughness::{Roughness, Subregion};
use crate::solver::hooks::Hook;
use crate::solver::step::Core;
use crate::solver::State;

/// The drag hook of a rough-channel run.
#[derive(Debug, Clone, Copy)]
pub struct Drag {
    roughness: Roughness,
    /// Channel width B (side walls at y = 0 and y = B).
    width: f64,
}

impl Drag {
    /// The drag of `roughness` in a channel of width `width`.
    pub fn new(roughness: Roughness, width: f64) -> Self {
        Self { roughness, width }
    }
}

impl<const D: usize> Hook<D> for Drag {
    fn name(&self) -> &'static str {
        "roughness drag"
    }

    fn after_forces(&mut self, core: &mut Core<D>) {
        core.facts.drag_x = add(&mut core.s, &self.roughness, self.width);
    }
}

/// Adds the roughness drag to the fluid accelerations; returns −Σ m a_drag,x over the bed
/// and the wall subregions. In 2D every particle is on the channel's centreline.
pub fn add<const D: usize>(s: &mut State<D>, rg: &Roughness, width: f64) -> [f64; 2] {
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
