//! The flume model of a generated case reduced to one vertical column
//! (`sphysics::rough::column`): its steady bulk velocity at the case's C_d, the C_d that
//! gives the measured Ū, and the transient from the case's initial profile (IPART's
//! middle-zone layers), row by row as FLUME_FORCES reports the 3D run:
//! `cargo run --release --example flume_column -- DIR [T_END] [EVERY]`.
use sphysics::io::indat::Indat;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::rough::column::{mean, Column};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().ok_or("usage: DIR [T_END] [EVERY]")?);
    let t_end: f64 = args.next().map_or(Ok(6.0), |s| s.parse())?;
    let every: f64 = args.next().map_or(Ok(0.5), |s| s.parse())?;
    let file = dir.join("INDAT");
    let d = Indat::read(&file)?;
    let r = d.rough_channel(&file)?.ok_or("not a rough flume case")?;
    let c = Column::of_run(&d, &r);
    let e = c.steady().ok_or("no steady column")?;
    let cd = c.roughness.map_or(0.0, |r| r.c_d);
    println!(
        "column: dx {:.4} m, {} layers, H {:.4} m, g_x {:.5} m/s2, nu {:.2e}, kappa {:.2}",
        c.dx, c.layers, c.depth, c.drive, c.nu, c.kappa
    );
    println!(
        "steady at C_d {cd}: U_bulk {:.4} m/s, drag share {:.3}, U by layer {:?}",
        e.u_bulk,
        e.drag_share,
        e.u.iter()
            .map(|u| (u * 1e4).round() / 1e4)
            .collect::<Vec<_>>()
    );
    if r.u_bulk > 0.0 {
        match c.c_d_for(r.u_bulk) {
            Some(x) => println!("C_d for the measured U_bulk {}: {x:.3}", r.u_bulk),
            None => println!("no C_d in 0.01-20 gives U_bulk {}", r.u_bulk),
        }
    }
    // The initial profile: IPART's fluid layers (all of them: the column has no walls).
    let p = Particles::read(&dir.join("IPART"), Some(Dim::Three))?;
    let mut sum = vec![0.0; c.layers];
    let mut count = vec![0usize; c.layers];
    for (z, u) in p.z.iter().zip(&p.u).skip(d.nb as usize) {
        let j = (z / c.dx).round() as i64;
        if (1..=c.layers as i64).contains(&j) {
            sum[j as usize - 1] += u;
            count[j as usize - 1] += 1;
        }
    }
    let mut u: Vec<f64> = sum
        .iter()
        .zip(&count)
        .map(|(s, &n)| s / n.max(1) as f64)
        .collect();
    println!("t U_bulk resistance/drive U_1 U_top");
    c.march(&mut u, t_end, every, |t, u| {
        println!(
            "{t:.2} {:.4} {:.3} {:.4} {:.4}",
            mean(u),
            c.resistance(u),
            u[0],
            u[u.len() - 1]
        );
    });
    Ok(())
}
