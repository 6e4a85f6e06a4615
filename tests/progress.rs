//! What a person sees while a run goes: the live line under a terminal (simulated time
//! readings that change as the run goes), one line per frame off a terminal, and the legacy
//! `SPHysics_2D`'s Fortran-like lines, one set per PART file, in the Fortran's layout.

mod common;

use std::path::Path;
use std::process::Command;

/// The distinct `t = …` readings in a terminal transcript (carriage returns and escapes
/// split the redraws).
fn time_readings(text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for piece in text.split(['\r', '\n', '\u{1b}']) {
        let mut rest = piece;
        while let Some(k) = rest.find("t = ") {
            let tail = &rest[k + 4..];
            let num: String = tail
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            if !num.is_empty() && !out.contains(&num) {
                out.push(num.clone());
            }
            rest = &tail[num.len()..];
        }
    }
    out
}

fn part_files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("PART_"))
        .collect();
    v.sort();
    v
}

#[test]
fn a_terminal_sees_the_simulated_time_advance() {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case1.txt");
    let (_, dir) = common::generate_into(&case, sphysics::io::Dim::Two, "progress_tty");
    let bin = env!("CARGO_BIN_EXE_sphysics");
    // `script` gives the run a pseudo-terminal (util-linux, on every Debian machine).
    let cmd = format!("{bin} run {} --tmax 0.25 --threads 2", dir.display());
    let out = Command::new("script")
        .args(["-qfec", &cmd, "/dev/null"])
        .output()
        .expect("`script` (util-linux) runs the solver under a pseudo-terminal");
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    let t = time_readings(&text);
    assert!(t.len() >= 3, "fewer than three time readings: {t:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn off_a_terminal_each_frame_gets_a_line() {
    let f = common::fixtures().join("sphysics2d/Case1/case/Case1_early.txt");
    let (_, dir) = common::generate_into(&f, sphysics::io::Dim::Two, "progress_lines");
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["run", &dir.display().to_string()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    let parts = part_files(&dir);
    assert!(parts.len() >= 5, "{parts:?}");
    for p in &parts {
        let lines: Vec<&str> = err.lines().filter(|l| l.starts_with(p.as_str())).collect();
        assert_eq!(lines.len(), 1, "{p}: {err}");
        assert!(
            lines[0].contains("t = ") && lines[0].contains("step "),
            "{}",
            lines[0]
        );
    }
    assert!(err.lines().any(|l| l.starts_with("EPART")), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_legacy_solver_prints_the_fortran_lines_for_each_part_file() {
    let f = common::fixtures().join("sphysics2d/Case1/case/Case1_early.txt");
    let (_, dir) = common::generate_into(&f, sphysics::io::Dim::Two, "progress_legacy");
    let out = Command::new(env!("CARGO_BIN_EXE_SPHysics_2D"))
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().collect();
    let parts = part_files(&dir);
    assert!(parts.len() >= 5, "{parts:?}");
    // The Fortran's three lines per PART file, as in its solver_stdout.txt: the name padded
    // to 40 columns, `In poute_2D, itime =` with an I12 step count, `time, dt` with two
    // list-directed REAL(4) values and `ok`.
    for p in &parts {
        let k = lines
            .iter()
            .position(|l| *l == format!(" {p:<40}"))
            .unwrap_or_else(|| panic!("no line for {p}:\n{text}"));
        let poute = lines[k + 1];
        assert!(poute.starts_with(" In poute_2D, itime = "), "{poute}");
        assert_eq!(
            poute.len(),
            " In poute_2D, itime = ".len() + 12,
            "{poute:?}"
        );
        let step: u64 = poute[22..].trim().parse().unwrap();
        assert!(step > 0, "{poute}");
        let timing = lines[k + 2];
        assert!(
            timing.starts_with(" time, dt   ") && timing.ends_with("   ok"),
            "{timing:?}"
        );
        let values: Vec<f64> = timing[9..timing.len() - 5]
            .split_whitespace()
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(values.len(), 2, "{timing}");
        assert!(values[0] > 0.0 && values[1] > 0.0, "{timing}");
    }
    assert!(lines.iter().any(|l| l.trim() == "End"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_reading_parser_finds_every_time() {
    let t = time_readings("\r bar t = 0.001 s step 1\u{1b}[2K\r t = 0.002 s  t = 0.002 s\n");
    assert_eq!(t, ["0.001", "0.002"]);
}
