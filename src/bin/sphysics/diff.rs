//! `sphysics diff`: two output folders side by side ([`sphysics::post::diff`]).

use std::path::PathBuf;

/// `sphysics diff` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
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
}

/// Prints the comparison; 3 when outside tolerance.
pub fn run(a: Args) -> sphysics::Result<i32> {
    use sphysics::post::diff::{diff_dirs, load_tolerances};
    let t = load_tolerances(a.tolerances.as_deref(), &a.profile, &a.tol)?;
    let r = diff_dirs(&a.a, &a.b, &t)?;
    if a.json {
        println!("{}", r.to_json());
    } else if a.csv {
        print!("{}", r.to_csv());
    } else {
        print!("{}", r.to_table(&t));
    }
    Ok(if r.within(&t) { 0 } else { 3 })
}
