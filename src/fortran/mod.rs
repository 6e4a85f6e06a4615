//! Fortran I/O emulation: gfortran list-directed input and output, fixed edit descriptors, and
//! unformatted sequential records.

pub mod fixed;
pub mod ld_read;
pub mod ld_write;
pub(crate) mod numbers;
pub mod unformatted;
