//! What the commands do, as library functions (docs/ARCHITECTURE.md §1): generating a case,
//! running the solver with progress a person can see, benchmarking, the compatibility suite,
//! the speed/accuracy study, the stability study, the fuzz campaign, the summary of a case
//! folder. The command-line parsing lives
//! with the binaries (`src/bin/`); everything they call is here, so that tests and other
//! programs call the same code.

pub mod bench;
pub mod compat;
pub mod cpu;
pub mod fuzz;
pub mod generate;
pub mod info;
pub mod progress;
pub mod solve;
pub mod stability;
pub mod tradeoff;
