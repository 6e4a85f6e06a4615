//! Helpers shared by the flume tests (`tests/flume_model.rs`, `tests/flume_forces.rs`): the
//! narrow CI channel and its variants with another Boundary Conditions answer.

/// The narrow, coarse CI channel: condition 1's depth, slope and roughness in a 0.1 m wide
/// channel, dx = 7.3 mm, 2,736 particles.
pub const CASE: &str = "tests/flume_ci.txt";

/// `CASE` with the Boundary Conditions answer replaced and a run of `tmax` seconds writing
/// PART frames every `out` seconds from the start.
pub fn narrow_variant(bc: i32, tmax: f64, out: f64, tag: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(CASE).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    assert!(lines[13].contains("Boundary Conditions"));
    lines[13] = format!("{bc}                    Boundary Conditions");
    assert!(lines[24].contains("tmax and out"));
    lines[24] = format!("{tmax},{out}             Input the tmax and out");
    lines[25] = "0.0                  initial time of outputting general data".into();
    let p = std::env::temp_dir().join(format!("sphysics_{tag}_{}.txt", std::process::id()));
    std::fs::write(&p, lines.join("\n") + "\n").unwrap();
    p
}
