//! The output frames of a run folder (`PART_nnnn`, `DETPART_nnnn`, `EPART`) and their times.
//!
//! PART files hold no time. SPHysics' `poute` appends one DT row per PART, DETPART and the
//! final EPART, in output order (FORMATS.md §6), so a frame's time is its DT row's `time`.
//! Without a detail window the rows are PART_0001, PART_0002, …, EPART. With one the rows
//! interleave; each is classified by the PART rule of the main loop: a PART is written when
//! the time before the step, `time − dt_new`, has reached `trec_ini + out·(ngrab + 1)`, and
//! within one step the PART row comes before the DETPART row.

use std::path::{Path, PathBuf};

use crate::io::dt::Dt;
use crate::io::indat::Indat;
use crate::Result;

/// Which output a frame is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FrameKind {
    /// `PART_nnnn`, every `out` seconds. SPHysics: `ngrab`.
    Part,
    /// `DETPART_nnnn`, every `dtrec_det` in the detail window.
    Detail,
    /// `EPART`, the end state.
    End,
}

/// One output frame file.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameFile {
    /// File name (`PART_0003`, `DETPART_0001`, `EPART`).
    pub name: String,
    /// Full path.
    pub path: PathBuf,
    /// Which output.
    pub kind: FrameKind,
    /// The number in the name (1-based; 0 for EPART).
    pub number: usize,
    /// Simulated time from DT, when DT accounts for every frame.
    pub time: Option<f64>,
}

/// The number of a frame file name `<prefix>nnnn` (exactly four digits), e.g.
/// `numbered("PART_0012", "PART_")` = 12.
pub fn numbered(name: &str, prefix: &str) -> Option<usize> {
    let digits = name.strip_prefix(prefix)?;
    if digits.len() == 4 && digits.bytes().all(|b| b.is_ascii_digit()) {
        digits.parse().ok()
    } else {
        None
    }
}

/// True when INDAT's DETPART window can write anything: a positive interval and a window
/// `t_sta_det ≤ t_end_det` that is not wholly before t = 0 (the shipped cases use −1).
pub fn detail_window_active(d: &Indat) -> bool {
    d.dtrec_det > 0.0 && d.t_end_det >= d.t_sta_det && d.t_end_det >= 0.0
}

pub use crate::io::input_file;

/// The frames of `dir`: PART files by number, then DETPART by number, then EPART; each with
/// its DT time when DT has its row (and INDAT tells DETPART rows apart).
pub fn list(dir: &Path) -> Result<Vec<FrameFile>> {
    let mut frames = Vec::new();
    for e in std::fs::read_dir(dir).map_err(|e| crate::Error::io(dir, e))? {
        let e = e.map_err(|e| crate::Error::io(dir, e))?;
        let name = e.file_name().to_string_lossy().into_owned();
        let (kind, number) = if let Some(n) = numbered(&name, "PART_") {
            (FrameKind::Part, n)
        } else if let Some(n) = numbered(&name, "DETPART_") {
            (FrameKind::Detail, n)
        } else if name == "EPART" {
            (FrameKind::End, 0)
        } else {
            continue;
        };
        frames.push(FrameFile {
            path: e.path(),
            name,
            kind,
            number,
            time: None,
        });
    }
    frames.sort_by_key(|f| (f.kind, f.number));
    let dt_path = dir.join("DT");
    if dt_path.exists() {
        let dt = Dt::read(&dt_path)?;
        let indat = Indat::read(&input_file(dir, "INDAT")).ok();
        assign_times(&mut frames, &dt, indat.as_ref());
    }
    Ok(frames)
}

/// Gives each frame its DT time (see the module documentation): `PART_n` gets the n-th PART
/// row, `DETPART_n` the n-th DETPART row, `EPART` the last row. Frames may be a subset of what
/// the run wrote (the fixtures keep only some PART files); a frame whose row does not exist
/// keeps an unknown time. DETPART rows are told apart only with INDAT's detail window.
pub fn assign_times(frames: &mut [FrameFile], dt: &Dt, indat: Option<&Indat>) {
    let has_end = frames.iter().any(|f| f.kind == FrameKind::End);
    let rows = &dt.rows;
    let body = if has_end && !rows.is_empty() {
        &rows[..rows.len() - 1]
    } else {
        &rows[..]
    };
    let detail_window = indat.is_some_and(detail_window_active);
    let has_detail = frames.iter().any(|f| f.kind == FrameKind::Detail);
    let mut part_times = Vec::with_capacity(body.len());
    let mut det_times = Vec::new();
    match indat {
        Some(d) if detail_window => {
            let mut ngrab = 0f32;
            let mut last_part_time = None;
            for r in body {
                let before = r.time - r.dt_new;
                let is_part = last_part_time != Some(r.time)
                    && (before - d.trec_ini) - d.out * ngrab >= d.out;
                if is_part {
                    ngrab += 1.0;
                    last_part_time = Some(r.time);
                    part_times.push(f64::from(r.time));
                } else {
                    det_times.push(f64::from(r.time));
                }
            }
        }
        _ if has_detail => return,
        _ => part_times.extend(body.iter().map(|r| f64::from(r.time))),
    }
    for f in frames.iter_mut() {
        f.time = match f.kind {
            FrameKind::Part => f
                .number
                .checked_sub(1)
                .and_then(|k| part_times.get(k))
                .copied(),
            FrameKind::Detail => f
                .number
                .checked_sub(1)
                .and_then(|k| det_times.get(k))
                .copied(),
            FrameKind::End => rows.last().map(|r| f64::from(r.time)),
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::dt::DtRow;

    fn frame(kind: FrameKind, number: usize) -> FrameFile {
        FrameFile {
            name: String::new(),
            path: PathBuf::new(),
            kind,
            number,
            time: None,
        }
    }

    fn row(time: f32, dt_new: f32) -> DtRow {
        DtRow {
            time,
            dt1: dt_new,
            dt2: dt_new,
            dt_new,
        }
    }

    #[test]
    fn rows_map_to_part_then_epart() {
        let mut f = vec![
            frame(FrameKind::Part, 1),
            frame(FrameKind::Part, 2),
            frame(FrameKind::End, 0),
        ];
        let dt = Dt {
            rows: vec![row(0.1, 0.01), row(0.2, 0.01), row(0.25, 0.01)],
            ..Default::default()
        };
        assign_times(&mut f, &dt, None);
        let t: Vec<_> = f.iter().map(|f| f.time.unwrap() as f32).collect();
        assert_eq!(t, [0.1, 0.2, 0.25]);
        // A subset of the frames (PART_0002 deleted) keeps its numbers' rows.
        let mut f2 = vec![frame(FrameKind::Part, 3), frame(FrameKind::End, 0)];
        let dt = Dt {
            rows: vec![
                row(0.1, 0.01),
                row(0.2, 0.01),
                row(0.3, 0.01),
                row(0.35, 0.01),
            ],
            ..Default::default()
        };
        assign_times(&mut f2, &dt, None);
        let t: Vec<_> = f2.iter().map(|f| f.time.unwrap() as f32).collect();
        assert_eq!(t, [0.3, 0.35]);
        // A PART beyond the rows has no time.
        let mut f3 = vec![frame(FrameKind::Part, 9), frame(FrameKind::End, 0)];
        assign_times(&mut f3, &dt, None);
        assert_eq!((f3[0].time, f3[1].time), (None, Some(f64::from(0.35f32))));
    }

    #[test]
    fn detail_rows_interleave_by_the_part_rule() {
        // out = 0.1, detail every 0.03 from 0: PART rows at the step after t crosses 0.1, 0.2.
        let d = Indat {
            out: 0.1,
            trec_ini: 0.0,
            dtrec_det: 0.03,
            t_sta_det: 0.0,
            t_end_det: 1.0,
            ..Default::default()
        };
        let dtn = 0.01f32;
        let mut rows = Vec::new();
        let mut kinds = Vec::new();
        let mut t = 0.0f32;
        let mut ngrab = 0.0f32;
        let mut tdet = 0.0f32;
        for _ in 0..25 {
            let before = t;
            t += dtn;
            if before - d.out * ngrab >= d.out {
                ngrab += 1.0;
                rows.push(row(t, dtn));
                kinds.push(FrameKind::Part);
            }
            tdet += dtn;
            if tdet >= 0.03 {
                tdet = 0.0;
                rows.push(row(t, dtn));
                kinds.push(FrameKind::Detail);
            }
        }
        rows.push(row(t, dtn));
        let n_part = kinds.iter().filter(|&&k| k == FrameKind::Part).count();
        let n_det = kinds.len() - n_part;
        assert!(n_part == 2 && n_det >= 7, "{kinds:?}");
        let mut f: Vec<FrameFile> = (1..=n_part)
            .map(|n| frame(FrameKind::Part, n))
            .chain((1..=n_det).map(|n| frame(FrameKind::Detail, n)))
            .chain([frame(FrameKind::End, 0)])
            .collect();
        let dt = Dt {
            rows: rows.clone(),
            ..Default::default()
        };
        assign_times(&mut f, &dt, Some(&d));
        let want_part: Vec<f64> = rows[..rows.len() - 1]
            .iter()
            .zip(&kinds)
            .filter(|(_, &k)| k == FrameKind::Part)
            .map(|(r, _)| f64::from(r.time))
            .collect();
        let got_part: Vec<f64> = f
            .iter()
            .filter(|f| f.kind == FrameKind::Part)
            .map(|f| f.time.unwrap())
            .collect();
        assert_eq!(got_part, want_part);
        assert!(f.iter().all(|f| f.time.is_some()));
    }
}
