//! # sphysics
//!
//! A Rust drop-in replacement for SPHysics v2.2 (2D and 3D weakly-compressible SPH for
//! free-surface flows), extended with the rough-bed turbulence model of Gabreil et al. (2022).
//!
//! This crate reads and writes every legacy SPHysics file byte for byte ([`io`], on top of the
//! gfortran I/O emulation in [`fortran`]), generates cases as SPHysicsgen does ([`case`],
//! [`gen`]), runs them as SPHYSICS_2D/3D does ([`solver`]), post-processes runs ([`post`]),
//! carries the rough-channel model ([`rough`]) and reports every bad input as a located
//! [`Error`]; [`app`] is what the command line's commands do. The layers are drawn in
//! `docs/ARCHITECTURE.md`.
//!
//! ```
//! use sphysics::fortran::{fixed, ld_write};
//! // The fields SPHysics writes, digit for digit:
//! assert_eq!(fixed::e16_8(0.03), "  0.30000000E-01");
//! assert_eq!(ld_write::r4(0.3, ld_write::Dialect::Modern), "  0.300000012    ");
//! assert_eq!(ld_write::int(5123), "        5123");
//! ```

#![warn(missing_docs)]

pub mod app;
pub mod case;
pub mod constants;
pub mod error;
pub mod fortran;
pub mod gen;
pub mod io;
pub mod post;
pub mod rough;
pub mod solver;

#[cfg(test)]
mod test_rng;

pub use error::{Error, Location, Result};
