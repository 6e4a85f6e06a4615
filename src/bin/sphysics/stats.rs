//! `sphysics stats`: the rough flume's statistics ([`sphysics::rough::stats`]).

use std::path::PathBuf;

/// `sphysics stats` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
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
    /// sign change.
    #[arg(long, default_value_t = sphysics::rough::stats::DEFAULT_W_MIN)]
    w_min: f64,
    /// Output folder (default DIR/stats).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Do not draw the SVG plots.
    #[arg(long)]
    no_plots: bool,
}

/// Computes and writes the statistics; prints the summary.
pub fn run(a: Args) -> sphysics::Result<i32> {
    use sphysics::rough::stats::{compute, StatsOptions};
    let out = a.output.unwrap_or_else(|| a.dir.join("stats"));
    let o = StatsOptions {
        dir: a.dir,
        from: a.from,
        to: a.to,
        bin: a.bin,
        map_window: a.map_window,
        w_min: a.w_min,
        out: out.clone(),
        plots: !a.no_plots,
    };
    let st = compute(&o)?;
    let files = st.write(&out, o.plots)?;
    print!("{}", st.summary_markdown());
    eprintln!("{} files written to {}", files.len(), out.display());
    Ok(0)
}
