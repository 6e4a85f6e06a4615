//! Post-processing of run folders: side-by-side diffs, ParaView files, probes and plots. The
//! rough flume's statistics are the rough-channel feature's ([`crate::rough::stats`]).

pub mod diff;
pub mod frames;
pub mod plot;
pub mod probe;
pub mod vtu;
