//! Every legacy reader over the files of one folder: IPART, PART_nnnn, EPART, ENERGY, DT,
//! INDAT and matlabin, with their row counts checked against each other.

use std::path::{Path, PathBuf};

use super::readers::{
    check_matlabin, indat_records, ld_r4_modern, matlab_load, read_fixed, textread_dt, IndatRecs,
};
use sphysics::io::Dim;

/// What the numpy side must find in one table file.
#[derive(Debug, Clone)]
pub struct TableSummary {
    pub path: PathBuf,
    pub rows: usize,
    pub cols: usize,
    pub first: Vec<f64>,
    pub last: Vec<f64>,
    pub colsum: Vec<f64>,
    pub abssum: Vec<f64>,
    /// Σ (i+1)·x_ij: catches reordered rows.
    pub wsum: Vec<f64>,
}

/// The summary of a table file's `rows` that the numpy side compares with what it reads.
pub fn summary(path: &Path, rows: &[Vec<f64>]) -> TableSummary {
    let cols = rows[0].len();
    let (mut colsum, mut abssum, mut wsum) = (vec![0.0; cols], vec![0.0; cols], vec![0.0; cols]);
    for (i, r) in rows.iter().enumerate() {
        for j in 0..cols {
            colsum[j] += r[j];
            abssum[j] += r[j].abs();
            wsum[j] += (i + 1) as f64 * r[j];
        }
    }
    TableSummary {
        path: path.to_path_buf(),
        rows: rows.len(),
        cols,
        first: rows[0].clone(),
        last: rows[rows.len() - 1].clone(),
        colsum,
        abssum,
        wsum,
    }
}

/// A PART-format file (IPART, PART_nnnn, EPART) read by PART2VTU (fixed columns) and by
/// MATLAB's load; both must give the same np×(7|9) matrix.
pub fn check_part(path: &Path, dim: Dim, np: Option<usize>) -> (Vec<Vec<f64>>, TableSummary) {
    let text = std::fs::read_to_string(path).unwrap();
    let n = dim.n() * 2 + 3;
    let rows = read_fixed(&text, n)
        .unwrap_or_else(|e| panic!("{}: PART2VTU ({n}e16.8) reader: {e}", path.display()));
    let m = matlab_load(&text).unwrap_or_else(|e| panic!("{}: MATLAB load: {e}", path.display()));
    assert!(
        m == rows,
        "{}: MATLAB load and the fixed-column read differ",
        path.display()
    );
    if let Some(np) = np {
        assert_eq!(rows.len(), np, "{}: rows vs INDAT np", path.display());
    }
    let s = summary(path, &rows);
    (rows, s)
}

/// ENERGY: `7e16.8` in 2D and 3D (time and six energies), read with the fixed format and with
/// MATLAB's load; the first row is t = 0 (docs/formats.md §3.2).
pub fn check_energy(path: &Path) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    let rows =
        read_fixed(&text, 7).unwrap_or_else(|e| panic!("{}: (7e16.8) reader: {e}", path.display()));
    let m = matlab_load(&text).unwrap_or_else(|e| panic!("{}: MATLAB load: {e}", path.display()));
    assert!(
        m == rows,
        "{}: MATLAB load and the fixed-column read differ",
        path.display()
    );
    assert_eq!(
        rows[0][0],
        0.0,
        "{}: first ENERGY row is not t = 0",
        path.display()
    );
    for w in rows.windows(2) {
        assert!(
            w[1][0] >= w[0][0],
            "{}: ENERGY times decrease",
            path.display()
        );
    }
    rows.len()
}

/// DT: textread with one header line, 4 numbers per row; each row is also the Fortran's
/// list-directed record of 4 REAL(4) items (4×17 characters). One row per PART, DETPART and the
/// final EPART. Returns the rows.
pub fn check_dt(path: &Path) -> Vec<[f64; 4]> {
    let text = std::fs::read_to_string(path).unwrap();
    let rows = textread_dt(&text).unwrap_or_else(|e| panic!("{}: textread: {e}", path.display()));
    for (k, line) in text.lines().skip(1).enumerate() {
        assert_eq!(
            line.len(),
            68,
            "{}: line {}: not 4 LD REAL(4) items of 17",
            path.display(),
            k + 2
        );
        for j in 0..4 {
            let v = ld_r4_modern(&line[17 * j..17 * (j + 1)])
                .unwrap_or_else(|e| panic!("{}: line {}: {e}", path.display(), k + 2));
            assert_eq!(v, rows[k][j]);
        }
    }
    for w in rows.windows(2) {
        assert!(w[1][0] >= w[0][0], "{}: DT times decrease", path.display());
    }
    rows
}

/// Everything the checks of one folder found, for the numpy side.
#[derive(Default)]
pub struct FolderReport {
    pub tables: Vec<TableSummary>,
    pub indat: Option<(PathBuf, IndatRecs)>,
    pub matlabin: Option<(PathBuf, Vec<f64>)>,
    pub parts: usize,
}

/// PART_nnnn files in `dir`, with their numbers, sorted.
pub fn part_files(dir: &Path) -> Vec<(u32, PathBuf)> {
    let mut v: Vec<(u32, PathBuf)> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            let name = p.file_name()?.to_str()?.to_string();
            let num = name.strip_prefix("PART_")?;
            (num.len() == 4 && num.bytes().all(|c| c.is_ascii_digit()))
                .then(|| (num.parse().unwrap(), p))
        })
        .collect();
    v.sort();
    v
}

/// Checks every legacy file present in `dir`. `indat` is the INDAT that goes with the folder
/// (the generator's, for a solver folder); `all_frames` says every PART file is present (our
/// runs; the fixtures keep only some), so the DT row count can be checked exactly.
pub fn check_folder(dir: &Path, indat: Option<&Path>, dim: Dim, all_frames: bool) -> FolderReport {
    let mut rep = FolderReport::default();
    let ind = indat.map(|p| {
        let t = std::fs::read_to_string(p).unwrap();
        let r = indat_records(&t, dim).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        (p.to_path_buf(), r)
    });
    let np = ind.as_ref().map(|(_, r)| r.np as usize);
    let ml = dir.join("matlabin");
    if ml.exists() {
        let (ip, r) = ind.as_ref().expect("matlabin without INDAT");
        let t = std::fs::read_to_string(&ml).unwrap();
        check_matlabin(&t, r, dim)
            .unwrap_or_else(|e| panic!("{} (vs {}): {e}", ml.display(), ip.display()));
        let v = matlab_load(&t).unwrap().into_iter().map(|r| r[0]).collect();
        rep.matlabin = Some((ml, v));
    }
    let mut rows_seen = None;
    let mut table = |p: &Path, rep: &mut FolderReport| {
        let (rows, s) = check_part(p, dim, np);
        if let Some(r) = rows_seen {
            assert_eq!(
                rows.len(),
                r,
                "{}: row count differs from the other PART files",
                p.display()
            );
        }
        rows_seen = Some(rows.len());
        rep.tables.push(s);
    };
    if dir.join("IPART").exists() {
        table(&dir.join("IPART"), &mut rep);
    }
    let parts = part_files(dir);
    for (_, p) in &parts {
        table(p, &mut rep);
    }
    rep.parts = parts.len();
    if dir.join("EPART").exists() {
        table(&dir.join("EPART"), &mut rep);
    }
    if dir.join("ENERGY").exists() {
        check_energy(&dir.join("ENERGY"));
    }
    if dir.join("DT").exists() {
        let dt = check_dt(&dir.join("DT"));
        let detparts = std::fs::read_dir(dir)
            .unwrap()
            .filter(|e| {
                e.as_ref()
                    .unwrap()
                    .file_name()
                    .to_string_lossy()
                    .starts_with("DETPART_")
            })
            .count();
        // One DT row per poute call: each PART (numbered 1..ngrab), each DETPART, EPART.
        let ngrab = parts.last().map_or(0, |(k, _)| *k as usize);
        if all_frames {
            let nums: Vec<u32> = parts.iter().map(|(k, _)| *k).collect();
            assert_eq!(
                nums,
                (1..=nums.len() as u32).collect::<Vec<_>>(),
                "{}: PART numbering",
                dir.display()
            );
            assert_eq!(
                dt.len(),
                ngrab + detparts + 1,
                "{}: DT rows vs PART files + EPART",
                dir.display()
            );
        } else {
            // Only some frames are kept; a run stopped by a timeout has no EPART (and no row).
            let epart = usize::from(dir.join("EPART").exists());
            assert!(
                dt.len() >= ngrab + epart,
                "{}: DT has {} rows for PART_{ngrab:04} and {epart} EPART",
                dir.display(),
                dt.len()
            );
        }
    }
    rep.indat = ind;
    rep
}
