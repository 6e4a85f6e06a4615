//! ParaView files of a run folder: every saved frame converted to `.vtu` with `.pvd` time
//! series ([`convert_run`]); the format is [`crate::io::vtu`]'s.

use std::path::{Path, PathBuf};

use crate::io::indat::Indat;
use crate::io::kinds::Kinds;
use crate::io::part::Particles;
use crate::io::vtu::{write_pvd, write_vtu};
use crate::post::frames::{self, FrameKind};
use crate::{Error, Result};

struct Job {
    source: PathBuf,
    vtu: String,
    /// The DT time, when known.
    time: Option<f64>,
    /// The time used when DT does not give one.
    index: f64,
}

/// The collection entries of `jobs`, in time order. When any frame lacks a (finite) DT time,
/// every frame of the collection uses its index time instead, so that the order stays
/// meaningful.
fn entries(jobs: &[&Job]) -> Vec<(f64, String)> {
    let known = jobs.iter().all(|j| j.time.is_some_and(f64::is_finite));
    let mut e: Vec<(f64, String)> = jobs
        .iter()
        .map(|j| {
            let t = if known {
                j.time.unwrap_or(j.index)
            } else {
                j.index
            };
            (t, j.vtu.clone())
        })
        .collect();
    e.sort_by(|a, b| a.0.total_cmp(&b.0));
    e
}

/// Converts every frame of the run folder `dir` to ParaView files in `out` (created when
/// missing); returns the paths written, the `.vtu` files first.
///
/// * Each of `IPART` (when present), `PART_nnnn`, `DETPART_nnnn` and `EPART` becomes
///   `out/<NAME>.vtu`, with its time from DT ([`frames::list`]) as `TimeValue`; IPART is
///   t = 0.
/// * `out/<run>.pvd`, `<run>` being the folder's name, lists IPART, the PART files and EPART
///   in time order; `out/<run>_detail.pvd` lists the DETPART files, when there are any.
/// * **Frames with unknown time**: when DT does not account for every frame (a missing or
///   truncated DT), the collections use index times instead: IPART 0, `PART_n` n, EPART one
///   more than the highest PART number, `DETPART_n` n. Those `.vtu` files then carry no
///   `TimeValue` (IPART keeps t = 0).
///
/// The dimension comes from `INDAT`, the particle kinds from `INDAT` and
/// `Floating_Bodies.txt` ([`Kinds::read`]).
pub fn convert_run(dir: &Path, out: &Path) -> Result<Vec<PathBuf>> {
    let indat = Indat::read(&frames::input_file(dir, "INDAT"))?;
    let dim = indat.dim();
    let kinds = Kinds::read_with(dir, &indat)?;
    let list = frames::list(dir)?;

    let last_part = list
        .iter()
        .filter(|f| f.kind == FrameKind::Part)
        .map(|f| f.number)
        .max()
        .unwrap_or(0);
    let mut main = Vec::new();
    let mut detail = Vec::new();
    let ipart = dir.join("IPART");
    if ipart.is_file() {
        main.push(Job {
            source: ipart,
            vtu: "IPART.vtu".to_string(),
            time: Some(0.0),
            index: 0.0,
        });
    }
    for f in &list {
        let index = match f.kind {
            FrameKind::End => last_part as f64 + 1.0,
            _ => f.number as f64,
        };
        let job = Job {
            source: f.path.clone(),
            vtu: format!("{}.vtu", f.name),
            time: f.time.filter(|t| t.is_finite()),
            index,
        };
        match f.kind {
            FrameKind::Detail => detail.push(job),
            FrameKind::Part | FrameKind::End => main.push(job),
        }
    }

    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let mut written = Vec::with_capacity(main.len() + detail.len() + 2);
    for job in main.iter().chain(&detail) {
        let p = Particles::read(&job.source, Some(dim))?;
        let path = out.join(&job.vtu);
        write_vtu(&path, &p, &kinds, job.time)?;
        written.push(path);
    }

    let run = run_name(dir);
    let path = out.join(format!("{run}.pvd"));
    write_pvd(&path, &entries(&main.iter().collect::<Vec<_>>()))?;
    written.push(path);
    if !detail.is_empty() {
        let path = out.join(format!("{run}_detail.pvd"));
        write_pvd(&path, &entries(&detail.iter().collect::<Vec<_>>()))?;
        written.push(path);
    }
    Ok(written)
}

/// The run's name: the folder's last component (resolving `.` and `..`), else `run`.
fn run_name(dir: &Path) -> String {
    let name = dir.file_name().map(|s| s.to_os_string()).or_else(|| {
        dir.canonicalize()
            .ok()
            .and_then(|c| c.file_name().map(|s| s.to_os_string()))
    });
    match name {
        Some(s) if !s.is_empty() => s.to_string_lossy().into_owned(),
        _ => "run".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_times_use_the_index() {
        let job = |t: Option<f64>, i: f64, n: &str| Job {
            source: PathBuf::new(),
            vtu: n.to_string(),
            time: t,
            index: i,
        };
        let a = [
            job(Some(0.0), 0.0, "IPART.vtu"),
            job(Some(0.3), 3.0, "EPART.vtu"),
            job(Some(0.1), 1.0, "PART_0001.vtu"),
        ];
        let e = entries(&a.iter().collect::<Vec<_>>());
        assert_eq!(e[1], (0.1, "PART_0001.vtu".to_string()));
        let b = [
            job(Some(0.0), 0.0, "IPART.vtu"),
            job(None, 2.0, "EPART.vtu"),
            job(None, 1.0, "PART_0001.vtu"),
        ];
        let e = entries(&b.iter().collect::<Vec<_>>());
        let t: Vec<f64> = e.iter().map(|x| x.0).collect();
        assert_eq!(t, [0.0, 1.0, 2.0]);
        assert_eq!(e[2].1, "EPART.vtu");
    }

    #[test]
    fn run_name_of_dot_is_the_folder() {
        assert_eq!(run_name(Path::new("/tmp/case1")), "case1");
        assert!(!run_name(Path::new(".")).is_empty());
        assert_eq!(run_name(Path::new("/")), "run");
    }
}
