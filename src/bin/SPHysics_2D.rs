//! Legacy entry point: `SPHysics_2D` runs the case in the current folder (INDAT, IPART, ...)
//! like the Fortran program, with its banner and a line per output on stdout.
#![allow(non_snake_case)]

fn main() {
    std::process::exit(sphysics::app::solve::legacy());
}
