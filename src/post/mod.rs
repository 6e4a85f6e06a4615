//! Post-processing of run folders: particle kinds, side-by-side diffs, ParaView files,
//! probes and plots (issue 6).

pub mod diff;
pub mod frames;
pub mod kinds;
pub mod plot;
pub mod probe;
pub mod stats;
pub mod vtu;
