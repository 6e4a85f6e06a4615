//! Helpers shared by the legacy-reader tests (`tests/legacy_readers_*.rs`): our output files
//! must be read by the programs that read SPHysics' files, exactly as they read them.
//!
//! - SPHysics' MATLAB routines `load` matlabin and PART_nnnn (a rectangular numeric ASCII
//!   matrix), and read DT with `textread(file,'%f %f %f %f','headerlines',1)`.
//! - PART2VTU (Fortran) reads PART files with the fixed format `(7e16.8)` (2D) / `(9e16.8)`
//!   (3D), np rows.
//! - PySPH's SPHysics reader uses `numpy.loadtxt` on IPART/PART and takes INDAT records 22–28
//!   (dx, dy, dz, h, np, nb, nbf) line by line.
//!
//! Octave is not installed here or in CI, so the MATLAB readers are emulated in Rust
//! ([`readers`], written from the format descriptions in `docs/formats.md`, not with the
//! crate's own parsers). The fixed-format reader is strict: it accepts exactly what gfortran's
//! `Ew.d` editing writes (docs/formats.md §1.2), a subset of what a Fortran read accepts, so
//! any deviation of our writer fails. [`folders`] runs every reader over the legacy files of
//! one folder. The numpy side ([`numpy`]) is `tests/python/legacy_readers.py`, run with
//! `python3`; without python3 or numpy the test fails when `CI` is set and is skipped (with a
//! note on stderr) otherwise.
#![allow(dead_code)]

pub mod folders;
pub mod numpy;
pub mod readers;
