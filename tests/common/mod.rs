//! Shared helpers for integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// `../shared/fixtures`, which CI provides beside the clone. Panics with a clear message when
/// it is missing: these tests must not pass vacuously.
pub fn fixtures() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/fixtures");
    assert!(
        p.is_dir(),
        "fixtures not found at {} (the tests need ../shared beside the checkout)",
        p.display()
    );
    p
}

/// Every file under `dir`, recursively, sorted.
pub fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The first differing line of two texts, for failure messages.
pub fn first_diff(a: &str, b: &str) -> String {
    for (k, (x, y)) in a.split('\n').zip(b.split('\n')).enumerate() {
        if x != y {
            return format!("line {}:\n  fortran: {:?}\n  ours:    {:?}", k + 1, x, y);
        }
    }
    format!(
        "lengths differ: {} vs {} bytes ({} vs {} lines)",
        a.len(),
        b.len(),
        a.split('\n').count(),
        b.split('\n').count()
    )
}
