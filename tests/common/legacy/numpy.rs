//! The numpy side: `tests/python/legacy_readers.py` reads the files with `numpy.loadtxt`, as
//! PySPH-style scripts do, and compares them with what the Rust readers found.

use std::path::PathBuf;
use std::process::Command;

use super::folders::FolderReport;
use super::readers::IndatRecs;

/// python3 with numpy, or why not. Policy: unavailable → failure when `CI` is set, else a skip
/// note on stderr.
pub fn python_with_numpy() -> bool {
    let why = match Command::new("python3")
        .args(["-c", "import numpy"])
        .output()
    {
        Err(e) => format!("python3 cannot be run ({e})"),
        Ok(o) if !o.status.success() => format!(
            "python3 cannot import numpy ({})",
            String::from_utf8_lossy(&o.stderr).trim()
        ),
        Ok(_) => return true,
    };
    if std::env::var_os("CI").is_some() {
        panic!("CI is set but {why}: the numpy readers cannot be checked (CI must `pip install numpy meshio`)");
    }
    eprintln!("note: skipping the numpy.loadtxt checks of legacy_readers: {why}");
    false
}

/// The spec the numpy side reads: every table summary and matlabin of `reports`, and the
/// INDAT values expected of each INDAT file.
pub fn to_json(
    reports: &[&FolderReport],
    expected_indat: &[(PathBuf, serde_json::Value)],
) -> serde_json::Value {
    let mut tables = Vec::new();
    let mut matlabins = Vec::new();
    for r in reports {
        for t in &r.tables {
            tables.push(serde_json::json!({
                "path": t.path, "rows": t.rows, "cols": t.cols, "first": t.first, "last": t.last,
                "colsum": t.colsum, "abssum": t.abssum, "wsum": t.wsum,
            }));
        }
        if let Some((p, v)) = &r.matlabin {
            matlabins.push(serde_json::json!({"path": p, "values": v}));
        }
    }
    let indat: Vec<serde_json::Value> = expected_indat
        .iter()
        .map(|(p, v)| {
            let mut v = v.clone();
            v["path"] = serde_json::json!(p);
            v
        })
        .collect();
    serde_json::json!({"tables": tables, "matlabin": matlabins, "indat": indat})
}

/// INDAT records 22–28 as the numpy side expects them.
pub fn indat_json(r: &IndatRecs) -> serde_json::Value {
    serde_json::json!({"dx": r.dx, "dy": r.dy, "dz": r.dz, "h": r.h, "np": r.np, "nb": r.nb, "nbf": r.nbf})
}

/// Runs `tests/python/legacy_readers.py spec.json`; panics with its output on failure.
pub fn run_python(spec: &serde_json::Value, tag: &str) {
    if !python_with_numpy() {
        return;
    }
    let path =
        std::env::temp_dir().join(format!("sphysics_legacy_{tag}_{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(spec).unwrap()).unwrap();
    let o = Command::new("python3")
        .arg("tests/python/legacy_readers.py")
        .arg(&path)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("python3 ran a moment ago");
    let out = String::from_utf8_lossy(&o.stdout);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        o.status.success(),
        "numpy reader failed ({tag}):\n{out}\n{err}"
    );
    println!("{tag}: {}", out.trim());
    let _ = std::fs::remove_file(&path);
}
