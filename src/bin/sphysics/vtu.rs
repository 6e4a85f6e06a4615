//! `sphysics vtu`: a run folder's frames as ParaView files ([`sphysics::post::vtu`]).

use std::path::PathBuf;

/// `sphysics vtu` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The run folder.
    #[arg(default_value = ".")]
    dir: PathBuf,
    /// Output folder (default: DIR/vtu).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Converts the frames.
pub fn run(a: Args) -> sphysics::Result<i32> {
    let out = a.output.unwrap_or_else(|| a.dir.join("vtu"));
    let written = sphysics::post::vtu::convert_run(&a.dir, &out)?;
    eprintln!("{} files written to {}", written.len(), out.display());
    Ok(0)
}
