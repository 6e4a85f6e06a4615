//! Legacy entry point: `SPHysicsgen_3D < CaseN.txt` reads the answers from standard input
//! and writes the generator's files into the current folder, like the Fortran program.
#![allow(non_snake_case)]

fn main() {
    std::process::exit(sphysics::app::generate::legacy(sphysics::io::Dim::Three));
}
