//! `sphysics convert`: a particle file between the legacy text and the binary variant
//! ([`sphysics::io::part`]).

use clap::ValueEnum;
use sphysics::fortran::unformatted::Endian;
use sphysics::io::part::Particles;
use sphysics::Error;
use std::path::PathBuf;

/// `sphysics convert` arguments.
#[derive(Debug, clap::Args)]
pub struct Args {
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
}

/// Particle file formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    /// The legacy `7e16.8` / `9e16.8` text.
    Text,
    /// Fortran unformatted sequential records (see `io::part`).
    Binary,
}

/// Byte orders for binary output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ByteOrder {
    /// Little-endian.
    Little,
    /// Big-endian.
    Big,
}

/// Converts the file.
pub fn run(a: Args) -> sphysics::Result<i32> {
    let (p, t) = Particles::read_any(&a.input)?;
    let bytes = match a.to {
        Format::Text => p.to_text().into_bytes(),
        Format::Binary => p.to_binary(
            a.time.unwrap_or(t),
            match a.endian {
                ByteOrder::Little => Endian::Little,
                ByteOrder::Big => Endian::Big,
            },
        ),
    };
    std::fs::write(&a.output, bytes).map_err(|e| Error::io(&a.output, e))?;
    eprintln!(
        "wrote {} ({} particles, {})",
        a.output.display(),
        p.len(),
        p.dim
    );
    Ok(0)
}
