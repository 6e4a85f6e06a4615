//! `sphysics probe`: gauges and free-surface elevation over a run's frames
//! ([`sphysics::post::probe`]).

use sphysics::post::probe;
use sphysics::{Error, Location};
use std::path::{Path, PathBuf};

/// `sphysics probe` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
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
}

/// `n` comma-separated finite numbers of option `flag`.
fn numbers(flag: &str, text: &str, n: usize) -> sphysics::Result<Vec<f64>> {
    let v: Result<Vec<f64>, _> = text.split(',').map(|t| t.trim().parse::<f64>()).collect();
    match v {
        Ok(v) if v.len() == n && v.iter().all(|x| x.is_finite()) => Ok(v),
        _ => Err(Error::Unsupported {
            location: Location::new(flag, 0),
            message: format!("{flag} {text}: expected {n} comma-separated numbers"),
        }),
    }
}

/// A positive whole count of option `flag`.
fn count(flag: &str, text: &str, v: f64, what: &str) -> sphysics::Result<usize> {
    if v < 1.0 || v.fract() != 0.0 {
        return Err(Error::Unsupported {
            location: Location::new(flag, 0),
            message: format!("{flag} {text}: {what} must be a positive whole number"),
        });
    }
    Ok(v as usize)
}

/// Interpolates every gauge in every frame; writes the CSV (and plots).
pub fn run(a: Args) -> sphysics::Result<i32> {
    let mut gauges = Vec::new();
    if let Some(p) = &a.points {
        gauges.extend(probe::read_points(p)?);
    }
    if let Some(l) = &a.line {
        let v = numbers("--line", l, 7)?;
        let n = count("--line", l, v[6], "the count N")?;
        gauges.extend(probe::line([v[0], v[1], v[2]], [v[3], v[4], v[5]], n));
    }
    if let Some(pl) = &a.plane {
        let v = numbers("--plane", pl, 11)?;
        if v[9] < 1.0 || v[10] < 1.0 || v[9].fract() != 0.0 || v[10].fract() != 0.0 {
            return Err(Error::Unsupported {
                location: Location::new("--plane", 0),
                message: format!("--plane {pl}: NU and NV must be positive whole numbers"),
            });
        }
        gauges.extend(probe::plane(
            [v[0], v[1], v[2]],
            [v[3], v[4], v[5]],
            [v[6], v[7], v[8]],
            v[9] as usize,
            v[10] as usize,
        ));
    }
    let mut at = Vec::new();
    for e in &a.eta {
        let parts = e.split(',').count();
        let xy = numbers("--eta", e, parts.clamp(1, 2))?;
        at.push((xy[0], xy.get(1).copied().unwrap_or(0.0)));
    }
    if gauges.is_empty() && at.is_empty() {
        return Err(Error::Unsupported {
            location: Location::new("probe", 0),
            message: "no gauges: give --points FILE, --line, --plane or --eta".into(),
        });
    }
    let table = probe::probe_run(&a.dir, &gauges, &at)?;
    let out = a.output.unwrap_or_else(|| a.dir.join("probes.csv"));
    table.write_csv(&out)?;
    eprintln!(
        "{} frames × {} gauges written to {}",
        table.rows.len(),
        gauges.len() + at.len(),
        out.display()
    );
    if a.plot {
        let pd = out.parent().map(Path::to_path_buf).unwrap_or_default();
        for p in table.write_plots(&pd)? {
            eprintln!("plot: {}", p.display());
        }
    }
    Ok(0)
}
