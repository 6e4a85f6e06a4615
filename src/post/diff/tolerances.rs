//! The tolerances a diff is judged by: the named profiles of a TOML tolerance file, the copy
//! of `compat/tolerances.toml` built into the binary, and `NAME=VALUE` overrides.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::Location;
use crate::{Error, Result};

/// The tolerances a diff is judged by. Every limit is optional: a missing one is reported but
/// not judged. Read from TOML (`compat/tolerances.toml`), one table per profile.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerances {
    /// What the profile is for (free text).
    #[serde(default)]
    pub description: String,
    /// Largest absolute difference per PART field (`x`, `z`, `u`, `rho`, ...), over all kinds.
    #[serde(default)]
    pub fields: BTreeMap<String, f64>,
    /// Largest difference of a frame's DT time (s).
    #[serde(default)]
    pub time: Option<f64>,
    /// Largest relative difference of DT's dt columns.
    #[serde(default)]
    pub dt_rel: Option<f64>,
    /// Largest difference of ENERGY columns, relative to the column's peak magnitude in B.
    #[serde(default)]
    pub energy_rel: Option<f64>,
    /// Fluid front (99.5th percentile of fluid x): largest difference relative to B's front.
    #[serde(default)]
    pub front_rel: Option<f64>,
    /// Fluid kinetic energy: largest difference relative to B's peak over the frames.
    #[serde(default)]
    pub kinetic_rel: Option<f64>,
    /// Fluid potential-energy change from the first frame: relative to B's peak change.
    #[serde(default)]
    pub potential_rel: Option<f64>,
    /// Fluid centre of mass: largest difference of any coordinate (m).
    #[serde(default)]
    pub centre: Option<f64>,
    /// Free-surface height profile (equivalent water depth per x bin of width 2·dx, see
    /// [`surface_profile`](super::surface_profile)): largest difference over the bins (m).
    #[serde(default)]
    pub surface: Option<f64>,
    /// Whether frames missing on one side make the diff fail (default: yes).
    #[serde(default)]
    pub allow_missing: bool,
}

/// A tolerance file: named profiles.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ToleranceFile {
    /// Profiles by name (`step`, `short`, ...).
    #[serde(flatten)]
    pub profiles: BTreeMap<String, Tolerances>,
}

impl ToleranceFile {
    /// Parses TOML text; errors name the file (and the line when TOML reports a span).
    pub fn parse(file: &Path, text: &str) -> Result<Self> {
        let profiles: BTreeMap<String, Tolerances> = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
                .unwrap_or(0);
            Error::Inconsistent {
                location: Location::new(file, line),
                message: format!("tolerance file: {}", e.message()),
            }
        })?;
        Ok(Self { profiles })
    }

    /// Reads a tolerance file.
    pub fn read(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Self::parse(path, &text)
    }

    /// One profile, or a located error listing the ones there are.
    pub fn profile(&self, file: &Path, name: &str) -> Result<Tolerances> {
        self.profiles
            .get(name)
            .cloned()
            .ok_or_else(|| Error::Unsupported {
                location: Location::new(file, 0),
                message: format!(
                    "no tolerance profile [{name}]; the file has: {}",
                    self.profiles.keys().cloned().collect::<Vec<_>>().join(", ")
                ),
            })
    }
}

/// The tolerance file shipped in `compat/`, built into the binary.
pub const DEFAULT_TOLERANCES: &str = include_str!("../../../compat/tolerances.toml");

impl ToleranceFile {
    /// The shipped tolerance file ([`DEFAULT_TOLERANCES`]).
    pub fn shipped() -> Result<Self> {
        Self::parse(
            Path::new("compat/tolerances.toml (built in)"),
            DEFAULT_TOLERANCES,
        )
    }
}

/// Loads profile `profile` from `file` (else `compat/tolerances.toml` in the current folder,
/// else the shipped copy) and applies `NAME=VALUE` overrides (a PART field name, or a key of
/// [`Tolerances`]).
pub fn load_tolerances(
    file: Option<&Path>,
    profile: &str,
    overrides: &[String],
) -> Result<Tolerances> {
    let local = Path::new("compat/tolerances.toml");
    let file = file.or(local.exists().then_some(local));
    let (f, name) = match file {
        Some(p) => (ToleranceFile::read(p)?, p.to_path_buf()),
        None => (
            ToleranceFile::shipped()?,
            std::path::PathBuf::from("compat/tolerances.toml (built in)"),
        ),
    };
    let mut t = f.profile(&name, profile)?;
    for o in overrides {
        let bad = |why: &str| Error::Unsupported {
            location: Location::new("--tol", 0),
            message: format!("--tol {o}: {why} (expected NAME=VALUE, e.g. x=1e-5)"),
        };
        let (k, v) = o.split_once('=').ok_or_else(|| bad("no '='"))?;
        let v: f64 = v
            .trim()
            .parse()
            .map_err(|_| bad("the value is not a number"))?;
        let k = k.trim();
        match k {
            "time" => t.time = Some(v),
            "dt_rel" => t.dt_rel = Some(v),
            "energy_rel" => t.energy_rel = Some(v),
            "front_rel" => t.front_rel = Some(v),
            "kinetic_rel" => t.kinetic_rel = Some(v),
            "potential_rel" => t.potential_rel = Some(v),
            "centre" => t.centre = Some(v),
            "surface" => t.surface = Some(v),
            "x" | "y" | "z" | "u" | "v" | "w" | "rho" | "p" | "m" => {
                t.fields.insert(k.to_string(), v);
            }
            _ => return Err(bad("unknown tolerance name")),
        }
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_files_parse_and_name_bad_lines() {
        let f = Path::new("tol.toml");
        let t = ToleranceFile::parse(f, "[step]\ntime = 1e-6\n[step.fields]\nx = 5e-6\n").unwrap();
        let s = t.profile(f, "step").unwrap();
        assert_eq!(s.time, Some(1e-6));
        assert_eq!(s.fields["x"], 5e-6);
        let e = t.profile(f, "nope").unwrap_err().to_string();
        assert!(
            e.contains("no tolerance profile [nope]") && e.contains("step"),
            "{e}"
        );
        let e = ToleranceFile::parse(f, "[step]\ntime = 1e-6\nfronnt_rel = 2\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("tol.toml:3") && e.contains("fronnt_rel"), "{e}");
    }
}
