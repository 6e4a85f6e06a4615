//! The streamwise force that crosses horizontal cuts of a flume's fluid, split by pair term
//! (pressure, laminar, SPS), in chosen PART frames of a run, beside what the uniform-flow
//! balance needs there, ρ g_x (H − z) per bed area (`sphysics::rough::frame::layer_force_split`):
//! `cargo run --release --example layer_force_split -- DIR FRAME...`.
use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().ok_or("usage: DIR FRAME...")?);
    let file = dir.join("INDAT");
    let d = Indat::read(&file)?;
    let r = d.rough_channel(&file)?.ok_or("not a rough flume case")?;
    let cuts = sphysics::rough::frame::layer_cuts(r.depth, d.dx);
    println!(
        "frame cut_z/dx pressure laminar sps total needed (N; needed = drive of the fluid above)"
    );
    for f in args {
        let parts = Particles::read(&dir.join(&f), Some(Dim::Three))?;
        let split = sphysics::rough::frame::layer_force_split::<3>(&d, &dir, &parts, &cuts)?
            .ok_or("not a rough flume case")?;
        for c in &split {
            let [p, l, s] = c.terms;
            println!(
                "{f} {:.1} {p:.5} {l:.5} {s:.5} {:.5} {:.5}",
                c.z_over_dx,
                p + l + s,
                c.drive_above
            );
        }
    }
    Ok(())
}
