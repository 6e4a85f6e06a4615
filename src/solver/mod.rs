//! The SPHysics solver in Rust: weakly-compressible SPH in 2D and 3D from one code generic
//! over the dimension `D` (docs/solver/overview.md; the layout in docs/ARCHITECTURE.md).
//!
//! A run is parsed once into a typed [`config::RunConfig`]; [`dispatch`] turns its per-pair
//! options (kernel, kernel correction, viscosity) into one monomorphised force pass, and picks
//! the integrator and the stage hooks. A time step ([`step`]) is the integrator's stages over
//! the particles with the hooks between them; the main loop ([`run`]) decides when SPHysics
//! writes what and tells the observers ([`output`]). State is f64 (the Fortran keeps most of
//! it in REAL(4), so digits differ at the 1e-7 relative level); the simulated time and dt are
//! kept in REAL(4) as SPHysics does ([`clock`]).

pub mod boundary;
pub mod checkpoint;
pub mod clock;
pub mod config;
pub mod correction;
pub mod dispatch;
pub mod eos;
pub mod filter;
pub mod forces;
pub mod health;
pub mod hooks;
pub mod integrator;
pub mod kernel;
pub mod limits;
pub mod neighbours;
pub mod objects;
pub mod output;
pub mod resume;
pub mod riemann;
pub mod run;
pub mod shifting;
pub mod state;
pub mod step;
pub mod stepper;
pub mod viscosity;

pub use state::State;
