//! Readers and writers for every legacy SPHysics file, one module per format.
//!
//! Each format is a typed struct with `parse(file, text)` (located errors, no panics),
//! `to_text()` (the exact bytes the Fortran writes) and `read(path)` / `write(path)`.
//! Where the Fortran stores a value in REAL(4) the struct holds an `f32`, so writing it
//! reproduces the Fortran's digits; values whose precision depends on the build (`kind_XZ`) are
//! a [`Real`] that remembers it.

pub mod dt;
pub mod energy;
pub mod floating;
pub mod flume_forces;
pub mod gate;
pub mod indat;
pub mod ini_pos_vel;
pub mod kinds;
pub mod matlabin;
pub mod normals;
pub mod obstacle;
pub mod options;
pub mod paddle;
pub mod part;
pub mod restart;
pub mod table;
pub mod tsunami;
pub mod vort;
pub mod vtu;
pub mod wavemaker;
pub mod wedge;

use crate::fortran::ld_write::{self, Dialect};
use std::path::{Path, PathBuf};

/// Spatial dimension of a case.
///
/// SPHysics: the choice between the `_2D` and `_3D` programs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dim {
    /// SPHysics 2D (x, z).
    #[default]
    Two,
    /// SPHysics 3D (x, y, z).
    Three,
}

impl Dim {
    /// 2 or 3.
    pub fn n(self) -> usize {
        match self {
            Dim::Two => 2,
            Dim::Three => 3,
        }
    }

    /// From a count of per-axis values (2 or 3).
    pub fn from_n(n: usize) -> Option<Dim> {
        match n {
            2 => Some(Dim::Two),
            3 => Some(Dim::Three),
            _ => None,
        }
    }
}

impl std::fmt::Display for Dim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}D", self.n())
    }
}

/// A real whose precision depends on how SPHysics was built (`kind_XZ`) or on which record it
/// is: the value and whether it is REAL(8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Real {
    /// The value (exactly the REAL(4) value when `double` is false).
    pub value: f64,
    /// True for REAL(8).
    pub double: bool,
}

impl Real {
    /// A REAL(4) value.
    pub fn single(x: f32) -> Self {
        Self {
            value: f64::from(x),
            double: false,
        }
    }

    /// A REAL(8) value.
    pub fn double(x: f64) -> Self {
        Self {
            value: x,
            double: true,
        }
    }

    /// From a list-directed token: REAL(8) when it carries more than 9 significant digits
    /// (gfortran writes 17 for REAL(8), 8 or 9 for REAL(4)).
    pub fn from_token(value: f64, text: &str) -> Self {
        let mantissa = text.split(['E', 'e', 'D', 'd']).next().unwrap_or(text);
        let digits = mantissa.bytes().filter(u8::is_ascii_digit).count();
        if digits > 10 {
            Self::double(value)
        } else {
            Self::single(value as f32)
        }
    }

    /// The list-directed item.
    pub fn ld(&self, dialect: Dialect) -> String {
        ld_write::real(self.value, self.double, dialect)
    }
}

/// Joins list-directed items into one record line.
pub(crate) fn record(items: impl IntoIterator<Item = String>) -> String {
    let mut s: String = items.into_iter().collect();
    s.push('\n');
    s
}

/// The legacy file types, recognised by their SPHysics file names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// `INDAT`.
    Indat,
    /// `IPART`, `PART_nnnn`, `DETPART_nnnn`, `EPART`.
    Particles,
    /// `DT`.
    Dt,
    /// `ENERGY`.
    Energy,
    /// `RESTART`.
    Restart,
    /// `VORT_nnnn`.
    Vort,
    /// `matlabin`.
    Matlabin,
    /// `NORMALS.init`.
    Normals,
    /// `obstacle`.
    Obstacle,
    /// `gate`.
    Gate,
    /// `wavemaker`.
    Wavemaker,
    /// `Tsunami_Landslide.txt`.
    Tsunami,
    /// `Floating_Bodies.txt`, `Floating_Bodies.RESTART`.
    FloatingBodies,
    /// `Benchmark_4_initialPositions.dat`.
    WedgePositions,
    /// `Benchmark_4_run30.txt`.
    WedgeMotion,
    /// `INI_POS_VEL`.
    IniPosVel,
}

impl FileKind {
    /// The kind of a file from its name, None for files that are not legacy SPHysics files
    /// (paddle-motion files have user-chosen names: read them with [`paddle::PaddleMotion`]).
    pub fn detect(name: &str) -> Option<FileKind> {
        let numbered = |p: &str| {
            name.strip_prefix(p)
                .is_some_and(|r| r.len() == 4 && r.bytes().all(|b| b.is_ascii_digit()))
        };
        Some(match name {
            "INDAT" => FileKind::Indat,
            "IPART" | "EPART" => FileKind::Particles,
            _ if numbered("PART_") || numbered("DETPART_") => FileKind::Particles,
            _ if numbered("VORT_") => FileKind::Vort,
            "DT" => FileKind::Dt,
            "ENERGY" => FileKind::Energy,
            "RESTART" => FileKind::Restart,
            "matlabin" => FileKind::Matlabin,
            "NORMALS.init" => FileKind::Normals,
            "obstacle" => FileKind::Obstacle,
            "gate" => FileKind::Gate,
            "wavemaker" => FileKind::Wavemaker,
            "Tsunami_Landslide.txt" => FileKind::Tsunami,
            "Floating_Bodies.txt" | "Floating_Bodies.RESTART" => FileKind::FloatingBodies,
            "Benchmark_4_initialPositions.dat" => FileKind::WedgePositions,
            "Benchmark_4_run30.txt" => FileKind::WedgeMotion,
            "INI_POS_VEL" => FileKind::IniPosVel,
            _ => return None,
        })
    }

    /// Parses `text` as this kind and writes it back: the round trip that must reproduce the
    /// Fortran's bytes.
    pub fn reformat(self, file: &std::path::Path, text: &str) -> crate::Result<String> {
        Ok(match self {
            FileKind::Indat => indat::Indat::parse(file, text)?.to_text(),
            FileKind::Particles => part::Particles::parse(file, text, None)?.to_text(),
            FileKind::Dt => dt::Dt::parse(file, text)?.to_text(),
            FileKind::Energy => energy::Energy::parse(file, text)?.to_text(),
            FileKind::Restart => restart::Restart::parse(file, text)?.to_text(),
            FileKind::Vort => vort::Vort::parse(file, text, None)?.to_text(),
            FileKind::Matlabin => matlabin::Matlabin::parse(file, text)?.to_text(),
            FileKind::Normals => normals::Normals::parse(file, text)?.to_text(),
            FileKind::Obstacle => obstacle::Obstacle::parse(file, text)?.to_text(),
            FileKind::Gate => gate::Gate::parse(file, text)?.to_text(),
            FileKind::Wavemaker => wavemaker::Wavemaker::parse(file, text)?.to_text(),
            FileKind::Tsunami => tsunami::TsunamiLandslide::parse(file, text)?.to_text(),
            FileKind::FloatingBodies => floating::FloatingBodies::parse(file, text)?.to_text(),
            FileKind::WedgePositions => wedge::WedgePositions::parse(file, text)?.to_text(),
            FileKind::WedgeMotion => wedge::WedgeMotion::parse(file, text)?.to_text(),
            FileKind::IniPosVel => ini_pos_vel::IniPosVel::parse(file, text)?.to_text(),
        })
    }
}

/// A generator file (`INDAT`, `IPART`, `Floating_Bodies.txt`, ...) for the run in `dir`: in
/// `dir` itself (SPHysics runs where it generates), else in `dir/../gen` (the fixtures' layout:
/// `CaseN/short` beside `CaseN/gen`), else in `dir/../../<dir name>/gen` (a rebuild's runs
/// beside the originals' generator files), else in `dir/../../gen`. Returns the path in `dir` when neither exists, so the
/// error names the expected place.
pub fn input_file(dir: &Path, name: &str) -> PathBuf {
    let here = dir.join(name);
    if here.exists() {
        return here;
    }
    let gen = dir.join("..").join("gen").join(name);
    if gen.exists() {
        return gen;
    }
    // A rebuild's outputs beside the originals (`A4/extra_fnoauto/early` → `A4/early/gen`).
    if let Some(stage) = dir.file_name() {
        let sibling = dir.join("../..").join(stage).join("gen").join(name);
        if sibling.exists() {
            return sibling;
        }
    }
    // ... or the short run's generator files two levels up (`A4/extra_fnoauto/short` → `A4/gen`).
    let up = dir.join("../../gen").join(name);
    if up.exists() {
        return up;
    }
    here
}

/// Writes a whole file so that it is never seen half written: the bytes go to a temporary
/// file beside `path` (`.NAME.partial`), which is then renamed over `path`. A run killed in the
/// middle leaves the previous version (or none), never a truncated one.
pub fn write_whole(path: &Path, bytes: impl AsRef<[u8]>) -> crate::Result<()> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.partial"));
    std::fs::write(&tmp, bytes).map_err(|e| crate::Error::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| crate::Error::io(path, e))
}
