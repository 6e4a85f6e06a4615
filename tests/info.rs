//! Acceptance (issue 2): `sphysics info` on the fixture folders reports the right counts,
//! frames and frame times, checked against facts recorded independently (the fixture READMEs,
//! RESTART).

mod common;

use sphysics::app::info::summarize_all;
use std::process::Command;

/// The number after `key` in a README line such as `np = 5123   nb = 801`.
fn readme_number(readme: &str, key: &str) -> f64 {
    let at = readme
        .find(key)
        .unwrap_or_else(|| panic!("{key} not in README"));
    let rest = &readme[at + key.len()..];
    let tok: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == 'E' || *c == '-' || *c == '+')
        .collect();
    tok.parse()
        .unwrap_or_else(|_| panic!("bad number after {key}: {tok:?}"))
}

#[test]
fn info_matches_the_2d_fixture_readmes() {
    let root = common::fixtures().join("sphysics2d");
    for case in ["Case1", "Case2", "Case3", "Case6", "Case7"] {
        let dir = root.join(case);
        let readme = std::fs::read_to_string(dir.join("README.txt")).unwrap();
        let s = summarize_all(&[dir.join("gen"), dir.join("short")]).unwrap();
        let d = s.indat.as_ref().unwrap();
        assert_eq!(d.np as f64, readme_number(&readme, "np ="), "{case} np");
        assert_eq!(d.nb as f64, readme_number(&readme, "nb ="), "{case} nb");
        assert_eq!(d.nbf as f64, readme_number(&readme, "nbf ="), "{case} nbf");
        let nbfm = s.floating.as_ref().unwrap().nbfm;
        assert_eq!(
            nbfm as f64,
            readme_number(&readme, "nbfm (from Floating_Bodies.txt) =")
        );
        // Frames: the PART files kept in short/, each with its DT time.
        let kept = std::fs::read_dir(dir.join("short"))
            .unwrap()
            .filter(|e| {
                let n = e.as_ref().unwrap().file_name();
                n.to_string_lossy().starts_with("PART_")
            })
            .count();
        assert_eq!(s.parts.len(), kept, "{case} frame count");
        assert!(s
            .parts
            .iter()
            .all(|f| f.time.is_some() && f.rows == d.np as usize));
        // The last PART's time is RESTART's time (written at the same poute call).
        let rs = s.restart.unwrap();
        let last = s
            .parts
            .iter()
            .find(|f| f.number as i64 == rs.ngrab)
            .unwrap();
        let t = f64::from(last.time.unwrap());
        assert!(
            (t - rs.time).abs() <= 1e-7 * rs.time,
            "{case}: {t} vs {}",
            rs.time
        );
        // EPART's time is the README's final simulated time.
        let final_t = readme_number(&readme, "final simulated time =");
        let et = f64::from(s.epart.as_ref().unwrap().time.unwrap());
        assert!(
            (et - final_t).abs() < 1e-6,
            "{case}: EPART time {et} vs {final_t}"
        );
        assert_eq!(
            readme_number(&readme, "PART files:") as usize,
            s.dt.as_ref().unwrap().rows.len() - 1,
            "{case}: DT rows = PART calls + EPART"
        );
    }
}

#[test]
fn info_binary_prints_counts_and_frame_times() {
    let root = common::fixtures().join("sphysics2d/Case1");
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .arg("info")
        .arg(root.join("gen"))
        .arg(root.join("short"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for want in [
        "dimension: 2D",
        "np = 5123  nb = 801  nbf = 801  nbfm = 801  fluid = 4322",
        "kernel: 5 (Wendland (quintic))",
        "density filter: 2 (MLS)  every 30 steps",
        "PART frames: 4",
        "PART_0001  rows = 5123  time = 0.10017486",
        "PART_0010  rows = 5123  time = 1.0002844",
        "EPART: rows = 5123  time = 1.0501084",
        "PART frames missing (not kept or deleted): 3-4, 6-9",
    ] {
        assert!(text.contains(want), "missing {want:?} in:\n{text}");
    }
}

#[test]
fn info_on_3d_case5() {
    let s = summarize_all(&[common::fixtures().join("sphysics3d_case5")]).unwrap();
    let d = s.indat.unwrap();
    assert_eq!(s.dim, Some(sphysics::io::Dim::Three));
    assert_eq!((d.np, d.nb, d.nbf), (29814, 13987, 13987));
    assert_eq!(s.ipart_rows, Some(29814));
    assert!(s.findings.is_empty(), "{:?}", s.findings);
}

#[test]
fn info_on_every_option_variant_run() {
    // Every early/mid run of the option matrix: counts agree and every PART has a DT time.
    let root = common::fixtures().join("sphysics2d_options");
    let mut runs = 0;
    let mut frames = 0;
    for v in std::fs::read_dir(&root).unwrap() {
        let v = v.unwrap().path();
        for run in ["early", "mid", "early35"] {
            let (g, sol) = (v.join(run).join("gen"), v.join(run).join("solver"));
            if !sol.is_dir() {
                continue;
            }
            let s = summarize_all(&[v.join("gen"), g, sol.clone()]).unwrap();
            let np = s.indat.as_ref().unwrap().np as usize;
            frames += s.parts.len();
            for f in &s.parts {
                assert_eq!(f.rows, np);
                assert!(f.time.is_some(), "{} PART_{:04}", sol.display(), f.number);
            }
            runs += 1;
        }
    }
    assert!(runs >= 20, "only {runs} runs found");
    assert!(frames >= 60, "only {frames} PART frames found");
}
