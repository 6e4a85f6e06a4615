//! The `sphysics` command line (clap). The binaries are thin wrappers over [`main_with`].

use crate::error::{Error, Result};
use crate::fortran::unformatted::Endian;
use crate::io::part::Particles;
use crate::io::Dim;
use clap::{Parser, Subcommand, ValueEnum};
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// sphysics — a Rust drop-in replacement for SPHysics v2.2 (2D/3D) plus the Gabreil et al.
/// (2022) rough-channel model.
#[derive(Debug, Parser)]
#[command(name = "sphysics", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Read every legacy SPHysics file in a case folder (or one file) and print a summary:
    /// dimension, particle counts, options by name, frames and their times, and any gaps or
    /// inconsistencies. Exits non-zero with a located error on a malformed file.
    Info {
        /// Case folders or single legacy files (INDAT, IPART, PART_nnnn, DT, ...), read
        /// together as one case (e.g. a generator folder and a solver-output folder).
        #[arg(default_value = ".")]
        paths: Vec<PathBuf>,
        /// Also exit non-zero (code 3) when files disagree with each other.
        #[arg(long)]
        strict: bool,
    },
    /// Generate a case like SPHysicsgen_2D/3D: read a Case file (the answers SPHysicsgen asks
    /// for) and write INDAT, IPART, matlabin, obstacle, wavemaker, gate,
    /// Tsunami_Landslide.txt, Floating_Bodies.txt (and NORMALS.init, RESTART when the case
    /// needs them). Prints the prompt/answer transcript on stdout like the original.
    Gen {
        /// Which generator's question flow to follow (SPHysicsgen_2D or SPHysicsgen_3D).
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
        dim: u8,
        /// The Case file; `-` or nothing reads standard input, like `SPHysicsgen_2D < Case1.txt`.
        case_file: Option<PathBuf>,
        /// Output folder (default: the current folder, like the original).
        #[arg(short, long, default_value = ".")]
        output: PathBuf,
        /// 3D only: whether floating-body blocks start with a type answer (auto, yes, no).
        #[arg(long, value_enum, default_value_t = FbTypeArg::Auto)]
        fbtype: FbTypeArg,
    },
    /// Run the SPH solver on a case folder like SPHYSICS_2D/3D (INDAT, IPART, ... in DIR);
    /// writes PART_nnnn, DT, ENERGY, RESTART, EPART there at SPHysics' output times.
    Run {
        /// The case folder.
        #[arg(default_value = ".")]
        dir: PathBuf,
        /// Solver options.
        #[command(flatten)]
        solver: SolverArgs,
    },
    /// Generate a case file into DIR and run it (the CaseN_unix_gfortran.bat equivalent).
    Case {
        /// The Case file.
        case_file: PathBuf,
        /// Output folder.
        #[arg(short, long)]
        output: PathBuf,
        /// Which generator flow (2 or 3).
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
        dim: u8,
        /// Solver options.
        #[command(flatten)]
        solver: SolverArgs,
    },
    /// The main job on the embedded default case: SPHysics 3D test case 5 (dam break against
    /// a square column, 29,814 particles, guide §4.6), generated and run to a short end time.
    Demo {
        /// Output folder.
        #[arg(short, long, default_value = "out/case5_3d")]
        output: PathBuf,
        /// End time (s); the guide's case runs to 2 s.
        #[arg(long, default_value_t = 0.1)]
        tmax: f64,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Benchmark the solver on a case folder or case file: a fixed number of steps without
    /// output; prints particles, neighbours per particle, threads, CPU µs per particle-step and
    /// CPU ns per neighbour interaction.
    Bench {
        /// A case folder (INDAT, IPART) or a Case file (generated into a temporary folder).
        case: PathBuf,
        /// Steps to run.
        #[arg(long, default_value_t = 50)]
        steps: u64,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// Dimension of a Case file's question flow (2 or 3).
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
        dim: u8,
    },
    /// Convert a particle file (IPART / PART_nnnn / DETPART_nnnn / EPART) between the legacy
    /// text format and the binary (Fortran unformatted sequential) variant.
    Convert {
        /// Input particle file (text or binary; detected).
        input: PathBuf,
        /// Output file.
        output: PathBuf,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Binary)]
        to: Format,
        /// Byte order of binary output.
        #[arg(long, value_enum, default_value_t = ByteOrder::Little)]
        endian: ByteOrder,
        /// Simulated time to store in a binary header (NaN when unknown).
        #[arg(long)]
        time: Option<f64>,
    },
}

/// Options shared by the commands that run the solver.
#[derive(Debug, clap::Args)]
pub struct SolverArgs {
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Override INDAT's end time tmax (s).
    #[arg(long)]
    pub tmax: Option<f64>,
    /// Fix an SPHysics quirk (repeatable): time-f64, beeman, morris-sound-speed, ideal-gas-te0,
    /// step-time, all.
    #[arg(long = "fix")]
    pub fixes: Vec<String>,
}

/// The 3D floating-body type question (FORMATS.md §8.3 N1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FbTypeArg {
    /// A body block whose first line holds one integer starts with the type answer.
    Auto,
    /// Every body block starts with the type answer.
    Yes,
    /// No body block has a type answer.
    No,
}

/// Particle file formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// The legacy `7e16.8` / `9e16.8` text.
    Text,
    /// Fortran unformatted sequential records (see `io::part`).
    Binary,
}

/// Byte orders for binary output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ByteOrder {
    /// Little-endian.
    Little,
    /// Big-endian.
    Big,
}

fn read_particles_any(path: &Path) -> Result<(Particles, f64)> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    if bytes.len() >= 12 && &bytes[4..12] == b"SPHPART1" {
        return Particles::parse_binary(path, &bytes);
    }
    let text = crate::error::text_from_bytes(path, bytes)?;
    Ok((Particles::parse(path, &text, None::<Dim>)?, f64::NAN))
}

/// Generates a case (the `gen` subcommand and the SPHysicsgen_2D/3D binaries).
pub fn run_gen(dim: u8, case_file: Option<&Path>, output: &Path, fbtype: FbTypeArg) -> Result<()> {
    use crate::case::parse::{parse_case, FbType, ParseOptions};
    let opts = ParseOptions {
        dim: if dim == 3 { Dim::Three } else { Dim::Two },
        fbtype: match fbtype {
            FbTypeArg::Auto => FbType::Auto,
            FbTypeArg::Yes => FbType::Yes,
            FbTypeArg::No => FbType::No,
        },
    };
    let case = match case_file {
        Some(p) if p != Path::new("-") => crate::case::Case::read(p, &opts)?,
        _ => {
            let mut text = String::new();
            std::io::Read::read_to_string(&mut std::io::stdin(), &mut text)
                .map_err(|e| Error::io("<stdin>", e))?;
            parse_case(Path::new("<stdin>"), &text, &opts)?
        }
    };
    for w in &case.warnings {
        eprintln!("{w}");
    }
    let g = crate::gen::generate(&case)?;
    g.write(output)?;
    // The transcript goes to stdout; a closed pipe (`| head`) is not an error.
    let mut out = std::io::stdout().lock();
    for line in crate::case::transcript::render(&case, &g.log) {
        if writeln!(out, "{line}").is_err() {
            return Ok(());
        }
    }
    let _ = writeln!(out, " Generated np = {} particles", g.particles.len());
    Ok(())
}

/// The embedded default case: SPHysics 3D test case 5 (`legacy_inputs/Case5_3D.txt`).
pub const DEMO_CASE: &str = include_str!("../legacy_inputs/Case5_3D.txt");

/// Sizes rayon's global pool (`--threads`); a second call fails harmlessly when the pool
/// already exists.
fn set_threads(threads: Option<usize>) {
    if let Some(n) = threads {
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global();
    }
}

/// The `bench` subcommand.
pub fn bench(case: &Path, steps: u64, threads: Option<usize>, dim: u8) -> Result<()> {
    use crate::solver::run::{run, RunOptions};
    let dir = if case.is_dir() {
        case.to_path_buf()
    } else {
        let d = std::env::temp_dir().join(format!("sphysics_bench_{}", std::process::id()));
        let opts = crate::case::parse::ParseOptions {
            dim: if dim == 3 { Dim::Three } else { Dim::Two },
            ..Default::default()
        };
        let c = crate::case::Case::read(case, &opts)?;
        crate::gen::generate(&c)?.write(&d)?;
        d
    };
    set_threads(threads);
    let cpu0 = cpu_seconds();
    let s = run(&RunOptions {
        dir: dir.clone(),
        max_steps: Some(steps),
        no_output: true,
        ..Default::default()
    })?;
    let cpu = cpu_seconds() - cpu0;
    let ps = s.np as f64 * s.steps.max(1) as f64;
    println!("case: {}", case.display());
    println!("particles: {}", s.np);
    println!("steps: {}", s.steps);
    println!("threads: {}", rayon::current_num_threads());
    println!("neighbours per particle: {:.1}", s.mean_neighbours);
    println!("wall s: {:.3}", s.wall_s);
    println!("CPU s: {:.3}", cpu);
    println!("CPU us per particle-step: {:.3}", 1e6 * cpu / ps);
    println!("wall us per particle-step: {:.3}", 1e6 * s.wall_s / ps);
    println!(
        "CPU ns per neighbour interaction: {:.2}",
        1e9 * cpu / s.interactions.max(1) as f64
    );
    Ok(())
}

/// Runs the solver (the `run` subcommand and the SPHysics_2D/3D binaries).
pub fn run_solver(
    dir: &Path,
    threads: Option<usize>,
    tmax: Option<f64>,
    fixes: &[String],
) -> Result<()> {
    use crate::solver::run::{run, Fixes, RunOptions};
    let mut f = Fixes::default();
    for name in fixes {
        f.set(name).map_err(|m| Error::Unsupported {
            location: crate::error::Location::new("--fix", 0),
            message: m,
        })?;
    }
    set_threads(threads);
    let cpu0 = cpu_seconds();
    let s = run(&RunOptions {
        dir: dir.to_path_buf(),
        tmax,
        fixes: f,
        verbose: false,
        progress: std::io::IsTerminal::is_terminal(&std::io::stderr()),
        ..Default::default()
    })?;
    let cpu = cpu_seconds() - cpu0;
    eprintln!(
        "done: {} steps, t = {:.6} s, {} particles, {} lost; wall {:.2} s, CPU {:.2} s, {:.3} µs CPU per particle-step",
        s.steps,
        s.time,
        s.np,
        s.lost,
        s.wall_s,
        cpu,
        1e6 * cpu / (s.np as f64 * s.steps.max(1) as f64)
    );
    eprintln!(
        "outputs (PART_nnnn, DT, ENERGY, RESTART, EPART) are in {}",
        dir.display()
    );
    Ok(())
}

/// Process CPU time (user + system) in seconds, from /proc/self/stat (0 elsewhere).
pub fn cpu_seconds() -> f64 {
    let Ok(s) = std::fs::read_to_string("/proc/self/stat") else {
        return 0.0;
    };
    let rest = s.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = rest.split_whitespace().collect();
    let tick = 100.0;
    let ut: f64 = f.get(11).and_then(|v| v.parse().ok()).unwrap_or(0.0);
    let st: f64 = f.get(12).and_then(|v| v.parse().ok()).unwrap_or(0.0);
    (ut + st) / tick
}

/// Runs a parsed command line; returns the process exit code.
pub fn run(cli: Cli) -> Result<i32> {
    match cli.command {
        Command::Info { paths, strict } => {
            let s = crate::info::summarize_all(&paths)?;
            for w in &s.warnings {
                eprintln!("{w}");
            }
            print!("{}", crate::info::render(&s));
            if strict {
                if let Some(e) = crate::info::strict_error(&s) {
                    eprintln!("error: {e}");
                    return Ok(3);
                }
            }
            Ok(0)
        }
        Command::Gen {
            dim,
            case_file,
            output,
            fbtype,
        } => {
            run_gen(dim, case_file.as_deref(), &output, fbtype)?;
            Ok(0)
        }
        Command::Run { dir, solver } => {
            run_solver(&dir, solver.threads, solver.tmax, &solver.fixes)?;
            Ok(0)
        }
        Command::Case {
            case_file,
            output,
            dim,
            solver,
        } => {
            run_gen(dim, Some(&case_file), &output, FbTypeArg::Auto)?;
            run_solver(&output, solver.threads, solver.tmax, &solver.fixes)?;
            Ok(0)
        }
        Command::Demo {
            output,
            tmax,
            threads,
        } => {
            std::fs::create_dir_all(&output).map_err(|e| Error::io(&output, e))?;
            let case = output.join("Case5_3D.txt");
            std::fs::write(&case, DEMO_CASE).map_err(|e| Error::io(&case, e))?;
            run_gen(3, Some(&case), &output, FbTypeArg::Auto)?;
            run_solver(&output, threads, Some(tmax), &[])?;
            Ok(0)
        }
        Command::Bench {
            case,
            steps,
            threads,
            dim,
        } => {
            bench(&case, steps, threads, dim)?;
            Ok(0)
        }
        Command::Convert {
            input,
            output,
            to,
            endian,
            time,
        } => {
            let (p, t) = read_particles_any(&input)?;
            let bytes = match to {
                Format::Text => p.to_text().into_bytes(),
                Format::Binary => p.to_binary(
                    time.unwrap_or(t),
                    match endian {
                        ByteOrder::Little => Endian::Little,
                        ByteOrder::Big => Endian::Big,
                    },
                ),
            };
            std::fs::write(&output, bytes).map_err(|e| Error::io(&output, e))?;
            eprintln!(
                "wrote {} ({} particles, {})",
                output.display(),
                p.len(),
                p.dim
            );
            Ok(0)
        }
    }
}

/// Parses `args` and runs; prints errors and returns the exit code (0 ok, 1 error, 2 usage).
pub fn main_with<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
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
