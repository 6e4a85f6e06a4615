//! Legacy entry point: `SPHysics_3D` runs the case in the current folder (INDAT, IPART, ...)
//! like the Fortran program.
#![allow(non_snake_case)]

fn main() {
    std::process::exit(sphysics::cli::main_with(["SPHysics_3D", "run", "."]));
}
