//! The `sphysics` binary: a thin wrapper over the library's command line.

fn main() {
    std::process::exit(sphysics::cli::main_with(std::env::args_os()));
}
