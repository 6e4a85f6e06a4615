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
    /// Compare two output folders (ours against the Fortran's, or two of ours): frames paired
    /// by name with their DT times, per frame and field the max/mean/RMS absolute and relative
    /// difference by particle kind and the worst particle, DT and ENERGY row by row, and the
    /// derived quantities (front, energies, centre of mass, free surface). Exit status 0 when
    /// within tolerance, 3 when outside, 1 when the folders cannot be compared (not the same
    /// case: dimension, particle count, particle order).
    Diff {
        /// Folder A (e.g. ours).
        a: PathBuf,
        /// Folder B, the reference (e.g. the Fortran's).
        b: PathBuf,
        /// Tolerance file (TOML, one table per profile); default: compat/tolerances.toml in
        /// the current folder, else the copy built in.
        #[arg(long)]
        tolerances: Option<PathBuf>,
        /// Tolerance profile: step (early/mid runs), short (derived quantities), identical.
        #[arg(long, default_value = "step")]
        profile: String,
        /// Override one tolerance, e.g. `--tol x=1e-5`, `--tol front_rel=0.02` (repeatable).
        #[arg(long = "tol", value_name = "NAME=VALUE")]
        tol: Vec<String>,
        /// Print JSON instead of the table.
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// Print CSV (one row per frame, kind and field) instead of the table.
        #[arg(long)]
        csv: bool,
    },
    /// The compatibility suite: our generator and solver on every fixture case the original
    /// Fortran ran, diffed against its files; prints one table (case × stage × quantity ×
    /// worst difference × tolerance × verdict) and writes it as Markdown. Exit status 3 when
    /// a row fails.
    Compat {
        /// The fixtures folder (the Fortran's files).
        #[arg(default_value = "../shared/fixtures")]
        fixtures: PathBuf,
        /// Also run the short (0.3–1.05 s) runs: several minutes.
        #[arg(long)]
        full: bool,
        /// Only cases whose name contains this (repeatable), e.g. `--only Case1 --only K1`.
        #[arg(long)]
        only: Vec<String>,
        /// Markdown output.
        #[arg(short, long, default_value = "compat/RESULTS.md")]
        output: PathBuf,
        /// Tolerance file (default: compat/tolerances.toml as shipped).
        #[arg(long)]
        tolerances: Option<PathBuf>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Convert a run's frames (IPART, PART_nnnn, DETPART_nnnn, EPART) to ParaView `.vtu`
    /// files (position, velocity, density, pressure, mass, particle kind, index) with a `.pvd`
    /// time series (times from DT).
    Vtu {
        /// The run folder.
        #[arg(default_value = ".")]
        dir: PathBuf,
        /// Output folder (default: DIR/vtu).
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// Gauges: Shepard-normalised SPH interpolation of velocity, pressure and density of the
    /// fluid at points, and the free-surface elevation, for every frame, as CSV.
    Probe {
        /// The run folder.
        #[arg(default_value = ".")]
        dir: PathBuf,
        /// Gauge file: one gauge per line, `[name] x z` (2D) or `[name] x y z` (3D).
        #[arg(long)]
        points: Option<PathBuf>,
        /// A line of gauges: `x0,y0,z0,x1,y1,z1,n` (y ignored in 2D).
        #[arg(long, value_name = "X0,Y0,Z0,X1,Y1,Z1,N")]
        line: Option<String>,
        /// A plane of gauges: `ox,oy,oz,ux,uy,uz,vx,vy,vz,nu,nv` (origin and two edge
        /// vectors).
        #[arg(long, value_name = "O,U,V,NU,NV")]
        plane: Option<String>,
        /// Free-surface elevation at these horizontal positions: `x[,y]` (repeatable).
        #[arg(long = "eta", value_name = "X[,Y]")]
        eta: Vec<String>,
        /// CSV output (default: DIR/probes.csv).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Also draw the time series as SVG plots beside the CSV.
        #[arg(long)]
        plot: bool,
    },
    /// Rough-flume statistics (Gabreil et al. 2022, ROUGH_CHANNEL_MODEL.md §6 and §8): time
    /// averages over a window of velocity, SPS, viscous and resolved Reynolds stress and
    /// pressure on (z, y) bins spanning the periodic length; the centreline profiles against the
    /// log law and ρ g S0 (H − z); cross-section maps; the lateral bed shear at the crest; the
    /// bulk velocity Ū(t); the momentum balance D1 and the wall/bed partition D3. Writes CSV
    /// tables, summary.json/summary.md and SVG plots.
    Stats {
        /// The run folder (INDAT with the rough-channel block, PART frames, DT,
        /// FLUME_FORCES).
        #[arg(default_value = ".")]
        dir: PathBuf,
        /// Start of the averaging window (s).
        #[arg(long, default_value_t = 3.0)]
        from: f64,
        /// End of the averaging window (s).
        #[arg(long, default_value_t = 6.0)]
        to: f64,
        /// Bin size Δ in y and z (m); default 5/3 dx (2.5 mm at dx = 1.5 mm).
        #[arg(long)]
        bin: Option<f64>,
        /// The short window of the cross-section maps, at the end of the window (s).
        #[arg(long, default_value_t = 0.2)]
        map_window: f64,
        /// The amplitude, over U_max, that the smoothed mid-depth W must reach on both sides
        /// of a sign change for it to count as a secondary-flow cell boundary; 0 counts every
        /// sign change (the count before this option existed).
        #[arg(long, default_value_t = crate::rough::stats::DEFAULT_W_MIN)]
        w_min: f64,
        /// Output folder (default DIR/stats).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Do not draw the SVG plots.
        #[arg(long)]
        no_plots: bool,
    },
    /// The speed/accuracy trade: run a case in families that vary one thing (resolution,
    /// kernel, integrator, density-filter cadence, kernel correction), measure CPU seconds and
    /// the error against the finest run, and write a Markdown table, a Pareto plot and a
    /// recommendation.
    Tradeoff {
        /// The Case file (default: the embedded 2D test case 1).
        #[arg(long)]
        case: Option<PathBuf>,
        /// Which generator flow (2 or 3).
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
        dim: u8,
        /// End time of every run (s).
        #[arg(long, default_value_t = 0.5)]
        tmax: f64,
        /// PART interval (s).
        #[arg(long, default_value_t = 0.05)]
        out: f64,
        /// Resolutions; the last one is the reference (make it the finest). The other
        /// families run at the case file's own spacing.
        #[arg(long, value_delimiter = ',', default_values_t = [0.03, 0.06, 0.015])]
        dx: Vec<f64>,
        /// The bed probe: `x,y,z` (y ignored in 2D).
        #[arg(long, value_delimiter = ',', default_values_t = [0.5, 0.0, 0.1])]
        probe: Vec<f64>,
        /// Markdown output; the plot is written beside it (`.svg`).
        #[arg(short, long, default_value = "compat/TRADEOFF.md")]
        output: PathBuf,
        /// Track the front on the fluid particles that start at x < this (case 5: 0.45).
        #[arg(long)]
        front_from: Option<f64>,
        /// Only these families (resolution, kernel, integrator, filter, correction).
        #[arg(long, value_delimiter = ',')]
        only: Vec<String>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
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
    /// Also write every frame as ParaView `.vtu` (with a `run.pvd` time series) into this
    /// folder, relative to the case folder (`--vtu` alone: `vtu`).
    #[arg(long, value_name = "DIR", num_args = 0..=1, default_missing_value = "vtu")]
    pub vtu: Option<PathBuf>,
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
    println!(
        "neighbour-list builds: {} in {} force evaluations",
        s.list_builds, s.evaluations
    );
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
    vtu: Option<&Path>,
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
        vtu: vtu.map(|v| dir.join(v)),
        ..Default::default()
    })?;
    let cpu = cpu_seconds() - cpu0;
    eprintln!(
        "done: {} steps, t = {:.6} s, {} particles, {} lost; wall {:.2} s, CPU {:.2} s, {:.3} µs CPU per particle-step; neighbour lists built {} times in {} force evaluations",
        s.steps,
        s.time,
        s.np,
        s.lost,
        s.wall_s,
        cpu,
        1e6 * cpu / (s.np as f64 * s.steps.max(1) as f64),
        s.list_builds,
        s.evaluations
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

/// The tolerance file shipped in `compat/`.
pub const DEFAULT_TOLERANCES: &str = include_str!("../compat/tolerances.toml");

/// Loads a tolerance profile from `file` (or the shipped one) and applies `NAME=VALUE`
/// overrides (a PART field name, or a key of [`crate::post::diff::Tolerances`]).
pub fn load_tolerances(
    file: Option<&Path>,
    profile: &str,
    overrides: &[String],
) -> Result<crate::post::diff::Tolerances> {
    use crate::post::diff::ToleranceFile;
    // The given file, else compat/tolerances.toml in the current folder, else the shipped copy.
    let local = Path::new("compat/tolerances.toml");
    let file = file.or(local.exists().then_some(local));
    let (f, name) = match file {
        Some(p) => (ToleranceFile::read(p)?, p.to_path_buf()),
        None => {
            let p = PathBuf::from("compat/tolerances.toml (built in)");
            (ToleranceFile::parse(&p, DEFAULT_TOLERANCES)?, p)
        }
    };
    let mut t = f.profile(&name, profile)?;
    for o in overrides {
        let bad = |why: &str| Error::Unsupported {
            location: crate::Location::new("--tol", 0),
            message: format!("--tol {o}: {why} (expected NAME=VALUE, e.g. x=1e-5)"),
        };
        let (k, v) = o.split_once('=').ok_or_else(|| bad("no '='"))?;
        let v: f64 = v
            .trim()
            .parse()
            .map_err(|_| bad("the value is not a number"))?;
        let k = k.trim();
        match k {
            "time" => t.time = Some(v),
            "dt_rel" => t.dt_rel = Some(v),
            "energy_rel" => t.energy_rel = Some(v),
            "front_rel" => t.front_rel = Some(v),
            "kinetic_rel" => t.kinetic_rel = Some(v),
            "potential_rel" => t.potential_rel = Some(v),
            "centre" => t.centre = Some(v),
            "surface" => t.surface = Some(v),
            "x" | "y" | "z" | "u" | "v" | "w" | "rho" | "p" | "m" => {
                t.fields.insert(k.to_string(), v);
            }
            _ => return Err(bad("unknown tolerance name")),
        }
    }
    Ok(t)
}

fn run_compat(
    fixtures: &Path,
    full: bool,
    only: Vec<String>,
    output: &Path,
    tolerances: Option<&Path>,
) -> Result<i32> {
    use crate::compat::{render, run_suite, Stage, SuiteOptions, Verdict};
    use crate::post::diff::ToleranceFile;
    let tol = match tolerances {
        Some(p) => ToleranceFile::read(p)?,
        None => ToleranceFile::parse(Path::new("compat/tolerances.toml"), DEFAULT_TOLERANCES)?,
    };
    let mut stages = vec![Stage::Gen, Stage::Early, Stage::Mid, Stage::Early35];
    if full {
        stages.push(Stage::Short);
    }
    let work = std::env::temp_dir().join(format!("sphysics_compat_{}", std::process::id()));
    let t0 = std::time::Instant::now();
    let rows = run_suite(
        &SuiteOptions {
            fixtures: fixtures.to_path_buf(),
            stages,
            only: only.clone(),
            work: work.clone(),
            tolerances: tol,
        },
        |what| eprintln!("compat: {what}"),
    )?;
    let _ = std::fs::remove_dir_all(&work);
    let command = format!(
        "sphysics compat {}{}{}",
        fixtures.display(),
        if full { " --full" } else { "" },
        only.iter()
            .map(|o| format!(" --only {o}"))
            .collect::<String>()
    );
    let header = format!(
        "# Compatibility with the original SPHysics (fixtures)\n\n\
         Produced by `{command}` in {:.0} s ({} threads). Stages: gen = generator files byte for \
         byte; early/mid/early35 = step-level runs, `step` profile of `compat/tolerances.toml`; \
         short = 0.3–1.05 s runs, `short` profile (derived quantities){}. Worst difference = \
         the largest over the stage's frames (lines differing for generator files).\n",
        t0.elapsed().as_secs_f64(),
        rayon::current_num_threads(),
        if full {
            ""
        } else {
            " — not run here, add --full"
        }
    );
    let md = render(&rows, &header);
    print!("{md}");
    if let Some(dir) = output.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
    }
    std::fs::write(output, &md).map_err(|e| Error::io(output, e))?;
    eprintln!("written: {}", output.display());
    Ok(if rows.iter().any(|r| r.verdict == Verdict::Fail) {
        3
    } else {
        0
    })
}

fn numbers(flag: &str, text: &str, n: usize) -> Result<Vec<f64>> {
    let v: std::result::Result<Vec<f64>, _> =
        text.split(',').map(|t| t.trim().parse::<f64>()).collect();
    match v {
        Ok(v) if v.len() == n && v.iter().all(|x| x.is_finite()) => Ok(v),
        _ => Err(Error::Unsupported {
            location: crate::Location::new(flag, 0),
            message: format!("{flag} {text}: expected {n} comma-separated numbers"),
        }),
    }
}

fn run_probe(
    dir: &Path,
    points: Option<PathBuf>,
    line: Option<String>,
    plane: Option<String>,
    eta: &[String],
    output: Option<PathBuf>,
    plot: bool,
) -> Result<i32> {
    use crate::post::probe;
    let mut gauges = Vec::new();
    if let Some(p) = &points {
        gauges.extend(probe::read_points(p)?);
    }
    if let Some(l) = &line {
        let v = numbers("--line", l, 7)?;
        let n = v[6];
        if n < 1.0 || n.fract() != 0.0 {
            return Err(Error::Unsupported {
                location: crate::Location::new("--line", 0),
                message: format!("--line {l}: the count N must be a positive whole number"),
            });
        }
        gauges.extend(probe::line(
            [v[0], v[1], v[2]],
            [v[3], v[4], v[5]],
            n as usize,
        ));
    }
    if let Some(pl) = &plane {
        let v = numbers("--plane", pl, 11)?;
        let (nu, nv) = (v[9], v[10]);
        if nu < 1.0 || nv < 1.0 || nu.fract() != 0.0 || nv.fract() != 0.0 {
            return Err(Error::Unsupported {
                location: crate::Location::new("--plane", 0),
                message: format!("--plane {pl}: NU and NV must be positive whole numbers"),
            });
        }
        gauges.extend(probe::plane(
            [v[0], v[1], v[2]],
            [v[3], v[4], v[5]],
            [v[6], v[7], v[8]],
            nu as usize,
            nv as usize,
        ));
    }
    let mut at = Vec::new();
    for e in eta {
        let v: Vec<&str> = e.split(',').collect();
        let xy = numbers("--eta", e, v.len().clamp(1, 2))?;
        at.push((xy[0], xy.get(1).copied().unwrap_or(0.0)));
    }
    if gauges.is_empty() && at.is_empty() {
        return Err(Error::Unsupported {
            location: crate::Location::new("probe", 0),
            message: "no gauges: give --points FILE, --line, --plane or --eta".into(),
        });
    }
    let table = probe::probe_run(dir, &gauges, &at)?;
    let out = output.unwrap_or_else(|| dir.join("probes.csv"));
    table.write_csv(&out)?;
    eprintln!(
        "{} frames × {} gauges written to {}",
        table.rows.len(),
        gauges.len() + at.len(),
        out.display()
    );
    if plot {
        let pd = out.parent().map(Path::to_path_buf).unwrap_or_default();
        for p in table.write_plots(&pd)? {
            eprintln!("plot: {}", p.display());
        }
    }
    Ok(0)
}

/// The 2D test case 1 as shipped in `legacy_inputs/`.
const CASE1_2D: &str = include_str!("../legacy_inputs/Case1.txt");

#[allow(clippy::too_many_arguments)]
fn run_tradeoff(
    case: Option<&Path>,
    dim: u8,
    tmax: f64,
    out: f64,
    dxs: &[f64],
    probe: &[f64],
    front_from: Option<f64>,
    output: &Path,
    only: &[String],
) -> Result<()> {
    use crate::tradeoff::{families, read_case, report, run_variant, score, scratch};
    let dim = if dim == 3 { Dim::Three } else { Dim::Two };
    let work = std::env::temp_dir().join(format!("sphysics_tradeoff_{}", std::process::id()));
    std::fs::create_dir_all(&work).map_err(|e| Error::io(&work, e))?;
    let case_path = match case {
        Some(p) => p.to_path_buf(),
        None => {
            let p = work.join("Case1.txt");
            std::fs::write(&p, CASE1_2D).map_err(|e| Error::io(&p, e))?;
            p
        }
    };
    if probe.len() != 3 || dxs.is_empty() {
        return Err(Error::Unsupported {
            location: crate::Location::new("tradeoff", 0),
            message: "--probe takes x,y,z and --dx at least one spacing".into(),
        });
    }
    let base = read_case(&case_path, dim)?;
    let mut variants = families(&base, dxs);
    variants.retain(|v| only.is_empty() || only.iter().any(|o| o == v.family));
    let reference_label = format!("dx = {}", dxs[dxs.len() - 1]);
    // Runs that repeat the base case (every family has one) are run once.
    let mut done: Vec<(String, crate::tradeoff::Outcome)> = Vec::new();
    let mut outcomes = Vec::new();
    let mut reference = None;
    for v in &variants {
        let key = format!("{:?}{:?}", v.case, v.fixes);
        let o = match done.iter().find(|(k, _)| *k == key) {
            Some((_, o)) => {
                let mut o = o.clone();
                o.family = v.family;
                o.label = format!("{} (= base)", v.label);
                o
            }
            None => {
                eprintln!("tradeoff: {} / {} ...", v.family, v.label);
                let dir = scratch(&work, v.family, &v.label);
                let o = run_variant(
                    v,
                    &dir,
                    tmax,
                    out,
                    [probe[0], probe[1], probe[2]],
                    front_from,
                )?;
                let _ = std::fs::remove_dir_all(&dir);
                eprintln!(
                    "  {:.1} CPU s, {} steps, {} particles",
                    o.cpu_s, o.steps, o.np
                );
                done.push((key, o.clone()));
                o
            }
        };
        if v.family == "resolution" && v.label == reference_label {
            reference = Some(o.clone());
        }
        outcomes.push(o);
    }
    let Some(reference) = reference else {
        return Err(Error::Unsupported {
            location: crate::Location::new("tradeoff", 0),
            message: "the resolution family (the reference) was not run".into(),
        });
    };
    let p_scale = 1000.0 * f64::from(crate::gen::G) * base.h_swl;
    score(&mut outcomes, &reference, 1000.0, p_scale);
    let plot = output.with_extension("svg");
    if let Some(dir) = output.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
    }
    let command = format!(
        "sphysics tradeoff{} --dim {} --tmax {tmax} --out {out} --dx {} --probe {}{} -o {}",
        case.map_or(String::new(), |c| format!(" --case {}", c.display())),
        dim.n(),
        dxs.iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join(","),
        probe
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join(","),
        front_from.map_or(String::new(), |x| format!(" --front-from {x}")),
        output.display()
    );
    let title = format!(
        "{} ({}D), to t = {tmax} s on {} threads",
        case_path
            .file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned()),
        dim.n(),
        rayon::current_num_threads()
    );
    let md = report(&title, &command, &outcomes, &reference, &plot)?;
    std::fs::write(output, &md).map_err(|e| Error::io(output, e))?;
    print!("{md}");
    let _ = std::fs::remove_dir_all(&work);
    Ok(())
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
        Command::Diff {
            a,
            b,
            tolerances,
            profile,
            tol,
            json,
            csv,
        } => {
            let t = load_tolerances(tolerances.as_deref(), &profile, &tol)?;
            let r = crate::post::diff::diff_dirs(&a, &b, &t)?;
            if json {
                println!("{}", r.to_json());
            } else if csv {
                print!("{}", r.to_csv());
            } else {
                print!("{}", r.to_table(&t));
            }
            Ok(if r.within(&t) { 0 } else { 3 })
        }
        Command::Compat {
            fixtures,
            full,
            only,
            output,
            tolerances,
            threads,
        } => {
            set_threads(threads);
            run_compat(&fixtures, full, only, &output, tolerances.as_deref())
        }
        Command::Vtu { dir, output } => {
            let out = output.unwrap_or_else(|| dir.join("vtu"));
            let written = crate::post::vtu::convert_run(&dir, &out)?;
            eprintln!("{} files written to {}", written.len(), out.display());
            Ok(0)
        }
        Command::Probe {
            dir,
            points,
            line,
            plane,
            eta,
            output,
            plot,
        } => run_probe(&dir, points, line, plane, &eta, output, plot),
        Command::Stats {
            dir,
            from,
            to,
            bin,
            map_window,
            w_min,
            output,
            no_plots,
        } => {
            let out = output.unwrap_or_else(|| dir.join("stats"));
            let o = crate::rough::stats::StatsOptions {
                dir,
                from,
                to,
                bin,
                map_window,
                w_min,
                out: out.clone(),
                plots: !no_plots,
            };
            let st = crate::rough::stats::compute(&o)?;
            let files = st.write(&out, o.plots)?;
            print!("{}", st.summary_markdown());
            eprintln!("{} files written to {}", files.len(), out.display());
            Ok(0)
        }
        Command::Tradeoff {
            case,
            dim,
            tmax,
            out,
            dx,
            probe,
            output,
            front_from,
            only,
            threads,
        } => {
            set_threads(threads);
            run_tradeoff(
                case.as_deref(),
                dim,
                tmax,
                out,
                &dx,
                &probe,
                front_from,
                &output,
                &only,
            )?;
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
            run_solver(
                &dir,
                solver.threads,
                solver.tmax,
                &solver.fixes,
                solver.vtu.as_deref(),
            )?;
            Ok(0)
        }
        Command::Case {
            case_file,
            output,
            dim,
            solver,
        } => {
            run_gen(dim, Some(&case_file), &output, FbTypeArg::Auto)?;
            run_solver(
                &output,
                solver.threads,
                solver.tmax,
                &solver.fixes,
                solver.vtu.as_deref(),
            )?;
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
            run_solver(&output, threads, Some(tmax), &[], None)?;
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
