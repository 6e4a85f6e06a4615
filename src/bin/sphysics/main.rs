//! The `sphysics` command line: one subcommand per file beside this one, each a clap `Args`
//! struct and a `run` that calls the library ([`sphysics::app`] and the modules it uses).

mod bench;
mod case;
mod compat;
mod convert;
mod demo;
mod diff;
mod fuzz;
mod gen;
mod info;
mod probe;
mod run;
mod stability;
mod stats;
mod tradeoff;
mod vtu;

use clap::{Parser, Subcommand};

/// sphysics — a Rust drop-in replacement for SPHysics v2.2 (2D/3D) plus the Gabreil et al.
/// (2022) rough-channel model.
#[derive(Debug, Parser)]
#[command(name = "sphysics", version, about, long_about = None)]
struct Cli {
    /// What to do.
    #[command(subcommand)]
    command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Read every legacy SPHysics file in a case folder (or one file) and print a summary:
    /// dimension, particle counts, options by name, frames and their times, and any gaps or
    /// inconsistencies. Exits non-zero with a located error on a malformed file.
    Info(info::Args),
    /// Generate a case like SPHysicsgen_2D/3D: read a Case file (the answers SPHysicsgen asks
    /// for) and write INDAT, IPART, matlabin, obstacle, wavemaker, gate,
    /// Tsunami_Landslide.txt, Floating_Bodies.txt (and NORMALS.init, RESTART when the case
    /// needs them). Prints the prompt/answer transcript on stdout like the original.
    Gen(gen::Args),
    /// Run the SPH solver on a case folder like SPHYSICS_2D/3D (INDAT, IPART, ... in DIR);
    /// writes PART_nnnn, DT, ENERGY, RESTART, EPART there at SPHysics' output times. Shows the
    /// simulated time, step, dt, lost particles and ETA on a terminal, a line per frame
    /// otherwise.
    Run(run::Args),
    /// Generate a case file into DIR and run it (the CaseN_unix_gfortran.bat equivalent).
    Case(case::Args),
    /// The main job on the embedded default case: SPHysics 3D test case 5 (dam break against
    /// a square column, 29,814 particles, guide §4.6), generated and run to a short end time.
    Demo(demo::Args),
    /// Benchmark the solver on a case folder or case file: a fixed number of steps without
    /// output; prints particles, neighbours per particle, threads, CPU µs per particle-step and
    /// CPU ns per neighbour interaction.
    Bench(bench::Args),
    /// Compare two output folders (ours against the Fortran's, or two of ours): frames paired
    /// by name with their DT times, per frame and field the max/mean/RMS absolute and relative
    /// difference by particle kind and the worst particle, DT and ENERGY row by row, and the
    /// derived quantities (front, energies, centre of mass, free surface). Exit status 0 when
    /// within tolerance, 3 when outside, 1 when the folders cannot be compared (not the same
    /// case: dimension, particle count, particle order).
    Diff(diff::Args),
    /// The compatibility suite: our generator and solver on every fixture case the original
    /// Fortran ran, diffed against its files; prints one table (case × stage × quantity ×
    /// worst difference × tolerance × verdict) and writes it as Markdown. Exit status 3 when
    /// a row fails.
    Compat(compat::Args),
    /// Convert a run's frames (IPART, PART_nnnn, DETPART_nnnn, EPART) to ParaView `.vtu`
    /// files (position, velocity, density, pressure, mass, particle kind, index) with a `.pvd`
    /// time series (times from DT).
    Vtu(vtu::Args),
    /// Gauges: Shepard-normalised SPH interpolation of velocity, pressure and density of the
    /// fluid at points, and the free-surface elevation, for every frame, as CSV.
    Probe(probe::Args),
    /// Rough-flume statistics (Gabreil et al. 2022; docs/rough-channel.md §6 and §8): time
    /// averages over a window of velocity, SPS, viscous and resolved Reynolds stress and
    /// pressure on (z, y) bins spanning the periodic length; the centreline profiles against the
    /// log law and ρ g S0 (H − z); cross-section maps; the lateral bed shear at the crest; the
    /// bulk velocity Ū(t); the momentum balance D1 and the wall/bed partition D3. Writes CSV
    /// tables, summary.json/summary.md and SVG plots.
    Stats(stats::Args),
    /// The speed/accuracy trade: run a case in families that vary one thing (resolution,
    /// kernel, integrator, density-filter cadence, kernel correction), measure CPU seconds and
    /// the error against the finest run, and write a Markdown table, a Pareto plot and a
    /// recommendation.
    Tradeoff(tradeoff::Args),
    /// Convert a particle file (IPART / PART_nnnn / DETPART_nnnn / EPART) between the legacy
    /// text format and the binary (Fortran unformatted sequential) variant.
    Convert(convert::Args),
    /// Fuzz the readers and the solver's start: seeded, structured mutations of real Case,
    /// INDAT, IPART, PART, RESTART, DT and ENERGY files, each read (and the run inputs run for
    /// three steps); counts panics, hangs and errors without a location. Exit status 3 when
    /// there is any.
    Fuzz(fuzz::Args),
    /// Stability at the extremes: case 1, a tank at rest and 3D case 5 with one setting pushed
    /// each (coefficient of sound, CFL number, fixed time step, spacing, viscosity, kernel,
    /// integrator; the tank's coefficient × CFL map; a long run of the tank), with what the
    /// health check said and the accuracy kept; writes a Markdown report and the map (SVG).
    Stability(stability::Args),
}

fn dispatch(command: Command) -> sphysics::Result<i32> {
    match command {
        Command::Info(a) => info::run(a),
        Command::Gen(a) => gen::run(a),
        Command::Run(a) => run::run(a),
        Command::Case(a) => case::run(a),
        Command::Demo(a) => demo::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Diff(a) => diff::run(a),
        Command::Compat(a) => compat::run(a),
        Command::Vtu(a) => vtu::run(a),
        Command::Probe(a) => probe::run(a),
        Command::Stats(a) => stats::run(a),
        Command::Tradeoff(a) => tradeoff::run(a),
        Command::Convert(a) => convert::run(a),
        Command::Fuzz(a) => fuzz::run(a),
        Command::Stability(a) => stability::run(a),
    }
}

/// Parses the arguments and runs; prints errors; exit code 0 ok, 1 error, 2 usage, 4 a run
/// stopped by its health check (or what the command returns, e.g. 3 for a diff outside
/// tolerance).
fn main() {
    let code = match Cli::try_parse() {
        Ok(cli) => match dispatch(cli.command) {
            Ok(code) => code,
            Err(e) => {
                eprintln!("error: {e}");
                sphysics::app::solve::exit_code(&e)
            }
        },
        Err(e) => {
            let _ = e.print();
            if e.use_stderr() {
                2
            } else {
                0
            }
        }
    };
    std::process::exit(code);
}

/// A dimension argument (2 or 3) as the library's [`sphysics::io::Dim`].
fn dim_of(n: u8) -> sphysics::io::Dim {
    if n == 3 {
        sphysics::io::Dim::Three
    } else {
        sphysics::io::Dim::Two
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn clap_definition_is_valid() {
        Cli::command().debug_assert();
    }

    #[test]
    fn every_option_is_documented() {
        let cmd = Cli::command();
        for sub in cmd.get_subcommands() {
            assert!(
                sub.get_about().is_some(),
                "subcommand {} lacks help",
                sub.get_name()
            );
            for arg in sub.get_arguments() {
                assert!(
                    arg.get_help().is_some(),
                    "{} {} lacks help",
                    sub.get_name(),
                    arg.get_id()
                );
            }
        }
    }
}
