//! What a person sees while a run goes (docs/ARCHITECTURE.md §5): on a terminal a live line
//! with the simulated time, step, dt, particles lost and the time left ([`Bar`]); off a
//! terminal one line per written frame ([`Lines`]); and for the legacy `SPHysics_2D` /
//! `SPHysics_3D` programs the Fortran solver's banner and its three lines per output
//! ([`Legacy`]), so that scripts that read the Fortran's stdout keep working.

use crate::fortran::ld_write::{self, Dialect};
use crate::io::Dim;
use crate::solver::output::{Event, Progress, Reporter};
use std::io::Write as _;
use std::time::{Duration, Instant};

/// How a run reports its progress.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A live bar on a terminal (stderr), else one line per frame.
    Auto,
    /// One line per frame written, on stderr.
    Lines,
    /// The Fortran solver's stdout.
    Legacy,
    /// Nothing.
    Quiet,
}

/// The reporter of a style ([`Style::Auto`] looks at stderr).
pub fn reporter(style: Style) -> Box<dyn Reporter> {
    match style {
        Style::Auto if std::io::IsTerminal::is_terminal(&std::io::stderr()) => Box::new(Bar::new()),
        Style::Auto | Style::Lines => Box::new(Lines::new()),
        Style::Legacy => Box::new(Legacy::new()),
        Style::Quiet => Box::new(crate::solver::output::Silent),
    }
}

/// The remaining wall time at the run's present rate, as `1h02m`, `3m05s` or `12s`.
pub fn eta(elapsed: Duration, time: f64, start: f64, tmax: f64) -> String {
    let done = time - start;
    let left = tmax - time;
    if !(done > 0.0 && left >= 0.0 && done.is_finite() && left.is_finite()) {
        return "?".into();
    }
    let secs = (elapsed.as_secs_f64() * left / done).round();
    if !secs.is_finite() || secs > 1e9 {
        return "?".into();
    }
    let s = secs as u64;
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, (s % 3600) / 60)
    } else if s >= 60 {
        format!("{}m{:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

/// One line of the state of the run: time, step, dt, lost.
fn state(p: &Progress) -> String {
    format!(
        "t = {:.6} s  step {}  dt {:.3e}  lost {}",
        p.time, p.itime, p.dt, p.lost
    )
}

/// A live status line on the terminal, redrawn at most ten times a second.
pub struct Bar {
    bar: indicatif::ProgressBar,
    start: Instant,
    t0: f64,
    last: Option<Instant>,
}

impl Bar {
    /// A bar on stderr.
    pub fn new() -> Self {
        let bar = indicatif::ProgressBar::new(1000);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:16} {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        Self {
            bar,
            start: Instant::now(),
            t0: 0.0,
            last: None,
        }
    }
}

impl Default for Bar {
    fn default() -> Self {
        Self::new()
    }
}

impl Reporter for Bar {
    fn report(&mut self, p: &Progress) {
        let (time, tmax) = (f64::from(p.time), f64::from(p.tmax));
        match p.event {
            Event::Started => {
                self.start = Instant::now();
                self.t0 = time;
            }
            Event::Stepped => {
                if self
                    .last
                    .is_some_and(|l| l.elapsed() < Duration::from_millis(100))
                {
                    return;
                }
                self.last = Some(Instant::now());
            }
            Event::Wrote(name) => self.bar.println(format!("{name}  {}", state(p))),
            Event::Finished => {
                self.bar.finish_and_clear();
                return;
            }
        }
        let frac = if tmax > 0.0 { time / tmax } else { 0.0 };
        self.bar
            .set_position((1000.0 * frac.clamp(0.0, 1.0)) as u64);
        self.bar.set_message(format!(
            "{}  ETA {}",
            state(p),
            eta(self.start.elapsed(), time, self.t0, tmax)
        ));
    }
}

/// One line per frame written, on stderr.
pub struct Lines {
    start: Instant,
    t0: f64,
}

impl Lines {
    /// A line log.
    pub fn new() -> Self {
        Self {
            start: Instant::now(),
            t0: 0.0,
        }
    }
}

impl Default for Lines {
    fn default() -> Self {
        Self::new()
    }
}

impl Reporter for Lines {
    fn report(&mut self, p: &Progress) {
        match p.event {
            Event::Started => {
                self.start = Instant::now();
                self.t0 = f64::from(p.time);
                eprintln!(
                    "run: {} particles, from t = {} s to {} s",
                    p.np, p.time, p.tmax
                );
            }
            Event::Wrote(name) => eprintln!(
                "{name}  {}  {:.1} s elapsed, ETA {}",
                state(p),
                self.start.elapsed().as_secs_f64(),
                eta(
                    self.start.elapsed(),
                    f64::from(p.time),
                    self.t0,
                    f64::from(p.tmax)
                )
            ),
            Event::Stepped | Event::Finished => {}
        }
    }
}

/// The Fortran solver's stdout: a banner with the run's parameters, then for each PART and
/// DETPART file its name, the step and the time and dt, as `SPHYSICS_2D` prints them
/// (list-directed output; for EPART the step and time only), and `End` with the run time
/// (docs/formats.md §4.6).
pub struct Legacy {
    start: Instant,
    out: std::io::Stdout,
}

impl Legacy {
    /// Lines on stdout.
    pub fn new() -> Self {
        Self {
            start: Instant::now(),
            out: std::io::stdout(),
        }
    }

    fn say(&mut self, line: &str) {
        // A closed pipe is not the run's concern.
        let _ = writeln!(self.out, "{line}");
    }
}

impl Default for Legacy {
    fn default() -> Self {
        Self::new()
    }
}

/// The lines `SPHYSICS_2D` prints after writing a frame: `In poute_2D, itime = …` and
/// `time, dt … ok` (list-directed; `poute_3D` in 3D).
pub fn poute_lines(dim: Dim, itime: u64, time: f32, dt: f32) -> [String; 2] {
    let m = Dialect::Modern;
    let routine = format!("In poute_{}D, itime = ", dim.n());
    [
        format!(
            "{}{}",
            ld_write::string(&routine, routine.len()),
            ld_write::int(itime as i64)
        ),
        format!(
            "{}{}{}{}",
            ld_write::string("time, dt  ", 10),
            ld_write::r4(time, m),
            ld_write::r4(dt, m),
            ld_write::string("  ok", 4)
        ),
    ]
}

impl Reporter for Legacy {
    fn report(&mut self, p: &Progress) {
        let cfg = p.cfg;
        let m = Dialect::Modern;
        match p.event {
            Event::Started => {
                self.start = Instant::now();
                let dim = cfg.dim.n();
                for line in [
                    String::new(),
                    format!(
                        "  ---     SPHYSICS_{dim}D (sphysics-rs {})     ---",
                        env!("CARGO_PKG_VERSION")
                    ),
                    "  ---   Distributed under     ---".to_string(),
                    "  ---    the GPL License      ---".to_string(),
                    "  ".to_string(),
                    format!(
                        "{}{}{}{}{}{}",
                        ld_write::string("np, nb, nbf, ivar_dt, dt ", 25),
                        ld_write::int(cfg.np as i64),
                        ld_write::int(cfg.nb as i64),
                        ld_write::int(cfg.nbf as i64),
                        ld_write::int(i64::from(cfg.variable_dt)),
                        ld_write::r4(cfg.dt, m)
                    ),
                    format!(
                        "{}{}",
                        ld_write::string("h = ", 4),
                        ld_write::r4(cfg.h as f32, m)
                    ),
                    format!(
                        "{}{}",
                        ld_write::string("CFL_number = ", 13),
                        ld_write::r4(cfg.cfl as f32, m)
                    ),
                    format!(
                        "{}{}",
                        ld_write::string("i_restartRun", 12),
                        ld_write::int(i64::from(cfg.restart.code()))
                    ),
                    "  ".to_string(),
                    format!(
                        " {} / {} / {} / {} / {}",
                        cfg.kernel.name(),
                        cfg.algorithm.name(),
                        cfg.viscosity.name(),
                        cfg.eos.name(),
                        cfg.boundary.name()
                    ),
                    "  ".to_string(),
                    format!(
                        "{}{}{}{}",
                        ld_write::string("In step:   time = ", 18),
                        ld_write::r4(p.time, m),
                        ld_write::string("itime = ", 8),
                        ld_write::int(p.itime as i64)
                    ),
                ] {
                    self.say(&line);
                }
            }
            Event::Wrote(name) => {
                // SPHYSICS_2D prints the name of every PART and DETPART file, not EPART's.
                if name != "EPART" {
                    self.say(&ld_write::string(name, 40));
                }
                for line in poute_lines(cfg.dim, p.itime, p.time, p.dt) {
                    self.say(&line);
                }
            }
            Event::Stepped => {}
            Event::Finished => {
                self.say(" End ");
                let secs = self.start.elapsed().as_secs_f64();
                self.say(&format!(
                    "{}{}{}",
                    ld_write::string("Time of operation was", 21),
                    ld_write::r4(secs as f32, m),
                    ld_write::string("seconds", 7)
                ));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poute_lines_are_the_fortran_layout() {
        // SPHYSICS_2D's stdout after PART_0001 of the 2D test case 1 (fixture solver_stdout.txt).
        let [a, b] = poute_lines(Dim::Two, 591, 0.100_174_86, 1.679_667_5e-4);
        assert_eq!(a, " In poute_2D, itime =          591");
        assert_eq!(b, " time, dt    0.100174859       1.67966748E-04   ok");
    }

    #[test]
    fn eta_scales_the_elapsed_time() {
        let e = Duration::from_secs(10);
        assert_eq!(eta(e, 0.5, 0.0, 1.0), "10s");
        assert_eq!(eta(e, 0.1, 0.0, 1.0), "1m30s");
        assert_eq!(eta(Duration::from_secs(400), 0.1, 0.0, 1.0), "1h00m");
        assert_eq!(eta(e, 0.0, 0.0, 1.0), "?");
    }
}
