//! A seeded fuzz campaign over the legacy inputs (`sphysics fuzz`): structured mutations of real
//! files — Case files, INDAT, IPART, PART, RESTART, DT, ENERGY — each read by its parser and,
//! for the files a run starts from, run for a few steps. Every input must end in a value or a
//! located error, never a panic, and within a time limit; the figures are counted.

use crate::case::parse::{parse_case, ParseOptions};
use crate::error::{Error, Result};
use crate::io::dt::Dt;
use crate::io::energy::Energy;
use crate::io::indat::Indat;
use crate::io::part::Particles;
use crate::io::restart::Restart;
use crate::io::Dim;
use crate::solver::run::{run, RunOptions};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// A small 2D tank, the run the solver-level mutations start from (about 300 particles).
const TANK: &str = "0\n3\n1\n0\n0\n2\n1e-6\n0\n1\n0.1\n10\n2\n1\n1\n1\n0.3,0.2\n\
0.012,0.012\n0\n0,0,0\n0\n0\n0\n0\n0\n2\n0\n0.012,0.288\n0.012,0.1\n0\n0.02,0.002\n0\n\
0.0005,1.0,-1.0\n0.0001,1\n0.2\n0.92\n0\n1\n1\n";

/// What a campaign found.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Report {
    /// Inputs tried.
    pub inputs: u64,
    /// Inputs that were accepted (parsed, and ran when run).
    pub accepted: u64,
    /// Inputs refused with a located error.
    pub located: u64,
    /// Inputs refused with an error that names no file.
    pub unlocated: u64,
    /// Inputs that panicked.
    pub panics: u64,
    /// Inputs that took longer than the time limit.
    pub hangs: u64,
    /// The first few problems (panics, hangs, unlocated errors), for the report.
    pub examples: Vec<String>,
}

impl Report {
    /// One line per figure.
    pub fn lines(&self) -> Vec<String> {
        let mut v = vec![
            format!("inputs: {}", self.inputs),
            format!("accepted: {}", self.accepted),
            format!("refused with a located error: {}", self.located),
            format!("refused without a location: {}", self.unlocated),
            format!("panics: {}", self.panics),
            format!("over the time limit: {}", self.hangs),
        ];
        v.extend(self.examples.iter().map(|e| format!("  {e}")));
        v
    }
}

/// A small seeded generator (splitmix64): the campaign is the same for the same seed.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    /// The next 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// A number in `0..n` (`n` > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
}

/// The values a number in a file is replaced with.
const VALUES: &[&str] = &[
    "NaN",
    "Inf",
    "-Inf",
    "1e39",
    "1e200000",
    "-1",
    "0",
    "0.0",
    "-0.0",
    "1e-40",
    "2147483648",
    "99999999999",
    "abc",
    "1.0",
    "1d0",
    "3*",
    ",",
    "/",
    "",
    "1e",
    ".",
    "--1",
    "\u{e9}",
    "1.5e+3",
];

/// The byte strings inserted into a file.
const BYTES: &[&[u8]] = &[
    b"\0",
    b"\xe9",
    b"\xef\xbb\xbf",
    b"\r",
    b"\n",
    b"\r\n",
    b"\t",
    b"\x07",
    b" ",
    b"!",
    b"\xff\xfe",
];

/// One structured mutation of `text`.
pub fn mutate(text: &str, rng: &mut Rng) -> Vec<u8> {
    let mut lines: Vec<String> = text.split('\n').map(str::to_string).collect();
    let n = lines.len().max(1);
    match rng.below(9) {
        // Replace one number with another value.
        0..=2 => {
            let k = rng.below(n);
            let words: Vec<&str> = lines[k].split([' ', ',', '\t']).collect();
            let numeric: Vec<usize> = (0..words.len())
                .filter(|&i| {
                    words[i]
                        .chars()
                        .next()
                        .is_some_and(|c| c.is_ascii_digit() || c == '-' || c == '.')
                })
                .collect();
            if let Some(&i) = numeric.get(rng.below(numeric.len().max(1))) {
                let v = VALUES[rng.below(VALUES.len())];
                lines[k] = lines[k].replacen(words[i], v, 1);
            }
        }
        // Delete, duplicate or swap lines.
        3 => {
            lines.remove(rng.below(n).min(lines.len().saturating_sub(1)));
        }
        4 => {
            let k = rng.below(n);
            let l = lines[k].clone();
            lines.insert(k, l);
        }
        5 => {
            let (a, b) = (rng.below(n), rng.below(n));
            lines.swap(a, b);
        }
        // Change one digit.
        6 => {
            let k = rng.below(n);
            let chars: Vec<char> = lines[k].chars().collect();
            let digits: Vec<usize> = (0..chars.len())
                .filter(|&i| chars[i].is_ascii_digit())
                .collect();
            if let Some(&i) = digits.get(rng.below(digits.len().max(1))) {
                let mut c = chars.clone();
                c[i] = char::from(b'0' + rng.below(10) as u8);
                lines[k] = c.into_iter().collect();
            }
        }
        _ => {}
    }
    let mut bytes = lines.join("\n").into_bytes();
    match rng.below(6) {
        // Truncate.
        0 => bytes.truncate(rng.below(bytes.len() + 1)),
        // Insert odd bytes.
        1 => {
            let at = rng.below(bytes.len() + 1);
            let b = BYTES[rng.below(BYTES.len())];
            bytes.splice(at..at, b.iter().copied());
        }
        _ => {}
    }
    bytes
}

/// The kinds of input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Input {
    Case2d,
    Case3d,
    Indat,
    Ipart,
    Part,
    Restart,
    Dt,
    Energy,
}

const INPUTS: [Input; 8] = [
    Input::Case2d,
    Input::Case3d,
    Input::Indat,
    Input::Ipart,
    Input::Part,
    Input::Restart,
    Input::Dt,
    Input::Energy,
];

/// The seed files: real files of a generated and briefly run tank, and the shipped cases.
struct Seeds {
    dir: PathBuf,
    case2d: Vec<String>,
    case3d: String,
    indat: String,
    ipart: String,
    part: String,
    restart: String,
    dt: String,
    energy: String,
}

fn seeds(work: &Path) -> Result<Seeds> {
    let dir = work.join("seed");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    let tank = dir.join("Tank.txt");
    std::fs::write(&tank, TANK).map_err(|e| Error::io(&tank, e))?;
    super::generate::generate_quietly(&tank, Dim::Two, &dir)?;
    let mut d = Indat::read(&dir.join("INDAT"))?;
    d.tmax = 0.002;
    d.out = 0.0005;
    d.write(&dir.join("INDAT"))?;
    run(&RunOptions {
        dir: dir.clone(),
        ..Default::default()
    })?;
    let read = |n: &str| crate::error::read_text(&dir.join(n));
    Ok(Seeds {
        case2d: vec![TANK.to_string(), super::tradeoff::CASE1_2D.to_string()],
        case3d: super::solve::DEMO_CASE.to_string(),
        indat: read("INDAT")?,
        ipart: read("IPART")?,
        part: read("PART_0001")?,
        restart: read("RESTART")?,
        dt: read("DT")?,
        energy: read("ENERGY")?,
        dir,
    })
}

/// The outcome of one input.
enum Outcome {
    Accepted,
    Refused(Error),
}

/// Copies the seed run into `to` with `name` replaced by `bytes`.
fn staged(seeds: &Seeds, to: &Path, name: &str, bytes: &[u8]) -> Result<()> {
    let _ = std::fs::remove_dir_all(to);
    std::fs::create_dir_all(to).map_err(|e| Error::io(to, e))?;
    for f in ["INDAT", "IPART", "PART_0001", "RESTART"] {
        std::fs::copy(seeds.dir.join(f), to.join(f)).map_err(|e| Error::io(to, e))?;
    }
    let p = to.join(name);
    std::fs::write(&p, bytes).map_err(|e| Error::io(&p, e))
}

/// Runs the staged folder `dir` for at most three steps, without output files.
fn three_steps(dir: &Path) -> Result<()> {
    run(&RunOptions {
        dir: dir.to_path_buf(),
        max_steps: Some(3),
        no_output: true,
        ..Default::default()
    })
    .map(|_| ())
}

fn one(kind: Input, seeds: &Seeds, bytes: &[u8], scratch: &Path) -> Result<()> {
    let text = |name: &str| crate::error::text_from_bytes(Path::new(name), bytes.to_vec());
    match kind {
        Input::Case2d | Input::Case3d => {
            let dim = if kind == Input::Case3d {
                Dim::Three
            } else {
                Dim::Two
            };
            let t = text("Case.txt")?;
            parse_case(
                Path::new("Case.txt"),
                &t,
                &ParseOptions {
                    dim,
                    ..Default::default()
                },
            )
            .map(|_| ())
        }
        Input::Indat => {
            Indat::parse(Path::new("INDAT"), &text("INDAT")?)?;
            staged(seeds, scratch, "INDAT", bytes)?;
            three_steps(scratch)
        }
        Input::Ipart => {
            Particles::parse(Path::new("IPART"), &text("IPART")?, Some(Dim::Two))?;
            staged(seeds, scratch, "IPART", bytes)?;
            three_steps(scratch)
        }
        Input::Part => {
            Particles::parse(Path::new("PART_0001"), &text("PART_0001")?, None).map(|_| ())
        }
        Input::Restart => {
            Restart::parse(Path::new("RESTART"), &text("RESTART")?)?;
            staged(seeds, scratch, "RESTART", bytes)?;
            let mut d = Indat::read(&scratch.join("INDAT"))?;
            d.i_restart_run = 1;
            d.write(&scratch.join("INDAT"))?;
            three_steps(scratch)
        }
        Input::Dt => Dt::parse(Path::new("DT"), &text("DT")?).map(|_| ()),
        Input::Energy => Energy::parse(Path::new("ENERGY"), &text("ENERGY")?).map(|_| ()),
    }
}

/// Whether an error names where it is: a parse or consistency error with its file, an I/O
/// error with its file.
fn located(e: &Error) -> bool {
    match e {
        Error::Io { file, .. } => !file.as_os_str().is_empty(),
        other => other
            .location()
            .is_some_and(|l| !l.file.as_os_str().is_empty()),
    }
}

/// Runs `inputs` mutated inputs from `seed`, each under `limit`, in the scratch folder `work`.
pub fn campaign(seed: u64, inputs: u64, limit: Duration, work: &Path) -> Result<Report> {
    let seeds = seeds(work)?;
    let scratch = work.join("input");
    let mut rng = Rng::new(seed);
    let mut r = Report::default();
    let hook = std::panic::take_hook();
    // A panic's place and message go into the report, not onto stderr.
    static LAST: std::sync::Mutex<String> = std::sync::Mutex::new(String::new());
    std::panic::set_hook(Box::new(|info| {
        if let Ok(mut l) = LAST.lock() {
            *l = info.to_string();
        }
    }));
    for i in 0..inputs {
        let kind = INPUTS[rng.below(INPUTS.len())];
        let base: &str = match kind {
            Input::Case2d => &seeds.case2d[rng.below(seeds.case2d.len())],
            Input::Case3d => &seeds.case3d,
            Input::Indat => &seeds.indat,
            Input::Ipart => &seeds.ipart,
            Input::Part => &seeds.part,
            Input::Restart => &seeds.restart,
            Input::Dt => &seeds.dt,
            Input::Energy => &seeds.energy,
        };
        let bytes = mutate(base, &mut rng);
        let t0 = Instant::now();
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            match one(kind, &seeds, &bytes, &scratch) {
                Ok(()) => Outcome::Accepted,
                Err(e) => Outcome::Refused(e),
            }
        }));
        r.inputs += 1;
        let note = |r: &mut Report, what: String| {
            if r.examples.len() < 10 {
                r.examples.push(format!("input {i} ({kind:?}): {what}"));
            }
        };
        if t0.elapsed() > limit {
            r.hangs += 1;
            note(&mut r, format!("took {:.1} s", t0.elapsed().as_secs_f64()));
        }
        match outcome {
            Err(_) => {
                r.panics += 1;
                let what = LAST.lock().map(|l| l.clone()).unwrap_or_default();
                let head: String = String::from_utf8_lossy(&bytes).chars().take(120).collect();
                note(&mut r, format!("panicked: {what}; input starts {head:?}"));
            }
            Ok(Outcome::Accepted) => r.accepted += 1,
            Ok(Outcome::Refused(e)) if located(&e) => r.located += 1,
            Ok(Outcome::Refused(e)) => {
                r.unlocated += 1;
                note(&mut r, format!("unlocated: {e}"));
            }
        }
    }
    std::panic::set_hook(hook);
    let _ = std::fs::remove_dir_all(&scratch);
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mutations_are_seeded() {
        let text = "1 2 3\n4.5,6\nabc\n";
        let a: Vec<Vec<u8>> = (0..20).map(|_| mutate(text, &mut Rng::new(7))).collect();
        let b: Vec<Vec<u8>> = (0..20).map(|_| mutate(text, &mut Rng::new(7))).collect();
        assert_eq!(a, b);
        let mut rng = Rng::new(1);
        let many: Vec<Vec<u8>> = (0..50).map(|_| mutate(text, &mut rng)).collect();
        assert!(many.iter().any(|m| m != text.as_bytes()));
    }
}
