//! The library from Rust: parse a legacy Case file, generate it like SPHysicsgen, run the
//! solver like SPHysics, and post-process the PART files it wrote (front position and fluid
//! kinetic energy per frame).
//!
//! ```sh
//! cargo run --release --example dam_break_front -- legacy_inputs/Case1.txt 0.3
//! ```

use sphysics::case::parse::ParseOptions;
use sphysics::case::Case;
use sphysics::io::part::Particles;
use sphysics::solver::run::{run, RunOptions};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let case_file = PathBuf::from(args.next().unwrap_or("legacy_inputs/Case1.txt".into()));
    let tmax: f64 = args.next().map_or(Ok(0.3), |s| s.parse())?;
    let case = Case::read(&case_file, &ParseOptions::default())?;
    let dir = std::env::temp_dir().join("sphysics_example_dam_break");
    let _ = std::fs::remove_dir_all(&dir);
    let g = sphysics::gen::generate(&case)?;
    let nb = g.indat.nb as usize;
    g.write(&dir)?;
    let summary = run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(tmax),
        ..Default::default()
    })?;
    println!(
        "{} steps to t = {:.4} s, {} particles, {} lost; outputs in {}",
        summary.steps,
        summary.time,
        summary.np,
        summary.lost,
        dir.display()
    );
    let dt = sphysics::io::dt::Dt::read(&dir.join("DT"))?;
    println!("frame      t (s)    front x (m)  fluid Ek (J/m)");
    for (k, row) in dt.rows.iter().enumerate() {
        let name = format!("PART_{:04}", k + 1);
        let path = dir.join(&name);
        if !path.exists() {
            break;
        }
        let t = Particles::read(&path, None)?;
        let mut xs: Vec<f64> = t.x[nb..].to_vec();
        xs.sort_by(f64::total_cmp);
        let front = xs[((xs.len() - 1) as f64 * 0.995) as usize];
        let ek: f64 = (nb..t.len())
            .map(|i| 0.5 * t.m[i] * (t.u[i] * t.u[i] + t.w[i] * t.w[i]))
            .sum();
        println!("{name}  {:8.4}  {front:10.4}  {ek:12.2}", row.time);
    }
    Ok(())
}
