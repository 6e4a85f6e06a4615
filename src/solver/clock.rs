//! The simulated time and the time step as SPHysics keeps them (docs/solver/integrators.md
//! §8): both REAL(4), the time accumulated step by step in REAL(4), which the output cadence
//! depends on. With the `time-f64` fix the time is accumulated in double beside it, and that
//! sum is what the run compares and reports.

use crate::error::Result;
use crate::io::restart::Restart;
use crate::solver::checkpoint::{Reader, Writer};

/// Time, time step and step counter of a run. SPHysics: `time`, `dt`, `itime`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// Steps since the run's origin (a restart continues the count). SPHysics: `itime`.
    pub itime: u64,
    /// The time step of the next step (REAL(4)). SPHysics: `dt`.
    pub dt: f32,
    /// The time accumulated in REAL(4).
    time: f32,
    /// The same sum accumulated in f64.
    time64: f64,
    /// The `time-f64` fix: compare and report `time64`.
    double: bool,
}

impl Clock {
    /// A new run at t = 0 with the initial time step `dt`.
    pub fn new(dt: f32, double: bool) -> Self {
        Self {
            itime: 0,
            dt,
            time: 0.0,
            time64: 0.0,
            double,
        }
    }

    /// A run resumed from a RESTART record (its time, step count and dt).
    pub fn resume(r: &Restart, double: bool) -> Self {
        Self {
            itime: r.itime.max(0) as u64,
            dt: r.dt as f32,
            time: r.time as f32,
            time64: r.time,
            double,
        }
    }

    /// The time as the run compares it with the schedule and writes it into DT, RESTART and
    /// the progress lines (REAL(4)).
    pub fn now(&self) -> f32 {
        if self.double {
            self.time64 as f32
        } else {
            self.time
        }
    }

    /// The time as ENERGY and FLUME_FORCES rows and the run summary carry it.
    pub fn seconds(&self) -> f64 {
        if self.double {
            self.time64
        } else {
            f64::from(self.time)
        }
    }

    /// The time step as the integrators take it.
    pub fn dt64(&self) -> f64 {
        f64::from(self.dt)
    }

    /// Writes the clock into a checkpoint, bit for bit.
    pub fn save(&self, w: &mut Writer) {
        w.u64(self.itime);
        w.f32(self.dt);
        w.f32(self.time);
        w.f64(self.time64);
        w.bool(self.double);
    }

    /// Reads what [`Clock::save`] wrote.
    pub fn load(r: &mut Reader) -> Result<Self> {
        Ok(Self {
            itime: r.u64("itime")?,
            dt: r.f32("dt")?,
            time: r.f32("time")?,
            time64: r.f64("time (f64)")?,
            double: r.bool("time-f64")?,
        })
    }

    /// Ends a step: counts it, sets the next step's dt and advances the time by `by`.
    pub fn tick(&mut self, next_dt: f32, by: f32) {
        self.itime += 1;
        self.dt = next_dt;
        self.time += by;
        self.time64 += f64::from(by);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn real4_time_drifts_and_the_double_sum_does_not() {
        let mut a = Clock::new(1e-4, false);
        let mut b = Clock::new(1e-4, true);
        for _ in 0..10_000 {
            a.tick(1e-4, 1e-4);
            b.tick(1e-4, 1e-4);
        }
        assert_eq!(a.itime, 10_000);
        // REAL(4) accumulation of 1e-4 ten thousand times is not 1 (SPHysics' drift) ...
        assert!((a.seconds() - 1.0).abs() > 1e-5, "{}", a.seconds());
        // ... the double sum of the same REAL(4) steps is 1e4 · f32(1e-4).
        assert!((b.seconds() - 1e4 * f64::from(1e-4f32)).abs() < 1e-12);
        assert_eq!(b.now(), b.seconds() as f32);
    }
}
