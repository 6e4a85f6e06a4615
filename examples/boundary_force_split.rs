//! The streamwise force of the fluid on a flume's bed and side walls, split by pair term
//! (pressure, laminar, SPS), in chosen PART frames of a run:
//! `cargo run --release --example boundary_force_split -- DIR PART_0001 PART_0075 ...`.
use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().ok_or("usage: DIR FRAME...")?);
    let d = Indat::read(&dir.join("INDAT"))?;
    println!("frame bed_pressure bed_laminar bed_sps wall_pressure wall_laminar wall_sps");
    for f in args {
        let parts = Particles::read(&dir.join(&f), Some(Dim::Three))?;
        let s = sphysics::rough::frame::boundary_force_split::<3>(&d, &dir, &parts)?
            .ok_or("not a rough flume case")?;
        println!(
            "{f} {:.5} {:.5} {:.5} {:.5} {:.5} {:.5}",
            s.bed[0], s.bed[1], s.bed[2], s.wall[0], s.wall[1], s.wall[2]
        );
    }
    Ok(())
}
