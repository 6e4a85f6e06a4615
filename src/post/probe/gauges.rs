//! Numerical gauges: named points, read from a gauge file or laid out along a line or over a
//! plane.

use std::collections::HashMap;
use std::path::Path;

use crate::error::Location;
use crate::{Error, Result};

/// A numerical gauge: a named point.
#[derive(Debug, Clone, PartialEq)]
pub struct Gauge {
    /// Name used in table headers and plot legends.
    pub name: String,
    /// Position (x, y, z); z is vertical; y is ignored in 2D.
    pub pos: [f64; 3],
}

/// Splits a line into (1-based column, token) on whitespace and commas.
fn tokens(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in line.char_indices() {
        let sep = c.is_whitespace() || c == ',';
        match (sep, start) {
            (true, Some(s)) => {
                out.push((s + 1, &line[s..i]));
                start = None;
            }
            (false, None) => start = Some(i),
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s + 1, &line[s..]));
    }
    out
}

/// Parses a gauge file's text (see [`read_points`]); `file` names it in errors.
pub fn parse_points(file: &Path, text: &str) -> Result<Vec<Gauge>> {
    let mut gauges: Vec<Gauge> = Vec::new();
    // (coordinate count, line) of the first gauge; line of each name.
    let mut first: Option<(usize, usize)> = None;
    let mut names: HashMap<String, usize> = HashMap::new();
    for (k, raw) in text.lines().enumerate() {
        let ln = k + 1;
        let content = raw.split('#').next().unwrap_or("");
        let toks = tokens(content);
        if toks.is_empty() {
            continue;
        }
        let at = |col: usize| Location::new(file, ln).with_column(col);
        let (name, nums) = if toks[0].1.parse::<f64>().is_err() {
            (Some(toks[0]), &toks[1..])
        } else {
            (None, &toks[..])
        };
        let index = gauges.len() + 1;
        let label = match name {
            Some((_, n)) => format!("gauge '{n}'"),
            None => format!("gauge {index}"),
        };
        if nums.len() != 2 && nums.len() != 3 {
            let col = nums.get(3).or(toks.last()).map_or(1, |t| t.0);
            return Err(Error::parse(
                at(col),
                format!("{label} coordinates"),
                "2 values (x z, 2D) or 3 values (x y z, 3D), after an optional name",
                format!(
                    "{} value{}",
                    nums.len(),
                    if nums.len() == 1 { "" } else { "s" }
                ),
            ));
        }
        if let Some((n0, l0)) = first {
            if nums.len() != n0 {
                return Err(Error::parse(
                    at(nums[0].0),
                    format!("{label} coordinates"),
                    format!("{n0} values like the gauge on line {l0}"),
                    format!("{} values", nums.len()),
                ));
            }
        } else {
            first = Some((nums.len(), ln));
        }
        let axes: &[&str] = if nums.len() == 2 {
            &["x", "z"]
        } else {
            &["x", "y", "z"]
        };
        let mut c = [0.0; 3];
        for (&(col, tok), axis) in nums.iter().zip(axes) {
            let v = tok.parse::<f64>().ok().filter(|v| v.is_finite());
            let Some(v) = v else {
                return Err(Error::parse(
                    at(col),
                    format!("{label} {axis}"),
                    "a finite number",
                    format!("'{tok}'"),
                ));
            };
            c[match *axis {
                "x" => 0,
                "y" => 1,
                _ => 2,
            }] = v;
        }
        let name_text = name.map_or_else(|| format!("g{index}"), |(_, n)| n.to_string());
        if let Some(&prev) = names.get(&name_text) {
            return Err(Error::parse(
                at(name.map_or(1, |t| t.0)),
                format!("{label} name"),
                format!("a name not used before (line {prev} has it)"),
                format!("'{name_text}'"),
            ));
        }
        names.insert(name_text.clone(), ln);
        gauges.push(Gauge {
            name: name_text,
            pos: c,
        });
    }
    if gauges.is_empty() {
        return Err(Error::parse(
            Location::new(file, 0),
            "gauges",
            "at least one line 'x z' (2D) or 'x y z' (3D)",
            "no gauge (only blank or comment lines)",
        ));
    }
    Ok(gauges)
}

/// Reads a gauge file: one gauge per line, `x z` in 2D or `x y z` in 3D (every line the same
/// count), optionally preceded by a name (a token that is not a number; default `g1`, `g2`, …
/// by position). Values are separated by blanks or commas; `#` starts a comment. A 2-value
/// gauge has y = 0. Errors name the file, line and column.
pub fn read_points(path: &Path) -> Result<Vec<Gauge>> {
    parse_points(path, &crate::error::read_text(path)?)
}

/// `n` gauges evenly spaced from `a` to `b`, both included (just `a` when `n` is 1), named
/// `l1` … `ln`.
pub fn line(a: [f64; 3], b: [f64; 3], n: usize) -> Vec<Gauge> {
    (0..n)
        .map(|i| {
            let t = if n > 1 {
                i as f64 / (n - 1) as f64
            } else {
                0.0
            };
            Gauge {
                name: format!("l{}", i + 1),
                pos: std::array::from_fn(|k| a[k] + t * (b[k] - a[k])),
            }
        })
        .collect()
}

/// An `nu` × `nv` grid of gauges `origin + s·du + t·dv`, s and t evenly spaced over [0, 1]
/// (0 along a direction with one point), named `p{i}_{j}` (1-based, i along `du`); `du` first.
pub fn plane(origin: [f64; 3], du: [f64; 3], dv: [f64; 3], nu: usize, nv: usize) -> Vec<Gauge> {
    let frac = |i: usize, n: usize| {
        if n > 1 {
            i as f64 / (n - 1) as f64
        } else {
            0.0
        }
    };
    let mut out = Vec::with_capacity(nu * nv);
    for j in 0..nv {
        for i in 0..nu {
            let (s, t) = (frac(i, nu), frac(j, nv));
            out.push(Gauge {
                name: format!("p{}_{}", i + 1, j + 1),
                pos: std::array::from_fn(|k| origin[k] + s * du[k] + t * dv[k]),
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_file_with_names_comments_and_commas() {
        let g = parse_points(
            Path::new("g.txt"),
            "# gauges\n  0.5 0.1  # first\nmid, 0.6, 0.2\n\n0.7\t0.3\n",
        )
        .unwrap();
        let names: Vec<_> = g.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(names, ["g1", "mid", "g3"]);
        assert_eq!(g[1].pos, [0.6, 0.0, 0.2]);
        let g3 = parse_points(Path::new("g.txt"), "a 1 2 3\n").unwrap();
        assert_eq!(g3[0].pos, [1.0, 2.0, 3.0]);
        let e = parse_points(Path::new("g.txt"), "0.5 0.1\n0.5 0.1 0.2\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("g.txt:2:1: gauge 2 coordinates: expected 2 values like"),
            "{e}"
        );
        let e = parse_points(Path::new("g.txt"), "a 0.5 0.1\na 0.6 0.1\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("g.txt:2:1: gauge 'a' name"), "{e}");
        let e = parse_points(Path::new("g.txt"), "# none\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("g.txt: gauges"), "{e}");
        let e = parse_points(Path::new("g.txt"), "0.5 nan\n")
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "g.txt:1:5: gauge 1 z: expected a finite number, found 'nan'"
        );
    }

    #[test]
    fn line_and_plane_layouts() {
        let l = line([0.0, 0.0, 0.0], [1.0, 0.0, 2.0], 3);
        assert_eq!(l[1].pos, [0.5, 0.0, 1.0]);
        assert_eq!(l[2].name, "l3");
        assert_eq!(line([1.0; 3], [2.0; 3], 1)[0].pos, [1.0; 3]);
        assert!(line([0.0; 3], [1.0; 3], 0).is_empty());
        let p = plane([0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 3, 2);
        assert_eq!(p.len(), 6);
        assert_eq!(p[4].name, "p2_2");
        assert_eq!(p[4].pos, [0.5, 1.0, 0.0]);
    }
}
