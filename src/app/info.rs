//! `sphysics info`: read every legacy file in a case folder and summarise it.
//!
//! Every recognised file is parsed in full (a malformed one stops the summary with its located
//! error); cross-file checks (PART rows vs INDAT np, DT rows vs frames, NORMALS vs nb, ...)
//! are collected as findings.

use crate::error::{Error, Location, Result};
use crate::io::dt::Dt;
use crate::io::energy::Energy;
use crate::io::floating::FloatingBodies;
use crate::io::gate::Gate;
use crate::io::indat::Indat;
use crate::io::matlabin::Matlabin;
use crate::io::normals::Normals;
use crate::io::obstacle::Obstacle;
use crate::io::part::Particles;
use crate::io::restart::Restart;
use crate::io::tsunami::TsunamiLandslide;
use crate::io::vort::Vort;
use crate::io::wavemaker::Wavemaker;
use crate::io::Dim;
use crate::post::frames::detail_window_active;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A numbered output frame found in the folder (PART_nnnn, DETPART_nnnn, VORT_nnnn).
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// The number in the name.
    pub number: u32,
    /// Rows in the file.
    pub rows: usize,
    /// The frame's time from DT, when it can be told.
    pub time: Option<f32>,
}

/// What `info` found in a folder.
#[derive(Debug, Default)]
pub struct Summary {
    /// The folder (the first one given).
    pub dir: PathBuf,
    /// All folders and files given.
    pub inputs: Vec<PathBuf>,
    /// INDAT, if present.
    pub indat: Option<Indat>,
    /// Dimension (from INDAT, else from the particle files).
    pub dim: Option<Dim>,
    /// Rows of IPART.
    pub ipart_rows: Option<usize>,
    /// PART frames, by number.
    pub parts: Vec<Frame>,
    /// DETPART frames, by number.
    pub detparts: Vec<Frame>,
    /// VORT frames, by number.
    pub vorts: Vec<Frame>,
    /// Rows of EPART and its time (last DT row).
    pub epart: Option<Frame>,
    /// DT.
    pub dt: Option<Dt>,
    /// ENERGY rows and their time span.
    pub energy: Option<Energy>,
    /// RESTART.
    pub restart: Option<Restart>,
    /// matlabin.
    pub matlabin: Option<Matlabin>,
    /// Floating_Bodies.txt.
    pub floating: Option<FloatingBodies>,
    /// Floating_Bodies.RESTART.
    pub floating_restart: Option<FloatingBodies>,
    /// NORMALS.init.
    pub normals: Option<Normals>,
    /// gate.
    pub gate: Option<Gate>,
    /// wavemaker.
    pub wavemaker: Option<Wavemaker>,
    /// obstacle.
    pub obstacle: Option<Obstacle>,
    /// Tsunami_Landslide.txt.
    pub tsunami: Option<TsunamiLandslide>,
    /// Files present that are not legacy SPHysics files.
    pub other_files: Vec<String>,
    /// Warnings of the list-directed reads (input gfortran accepts silently).
    pub warnings: Vec<String>,
    /// Gaps and inconsistencies found across files.
    pub findings: Vec<String>,
}

fn numbered(name: &str, prefix: &str) -> Option<u32> {
    crate::post::frames::numbered(name, prefix).map(|n| n as u32)
}

/// Decoded name of an INDAT option value ([`crate::io::options::name_of`]).
pub fn option_name(record: &str, v: i32) -> &'static str {
    crate::io::options::name_of(record, v)
}

fn display_path(dir: &Path, name: &str) -> PathBuf {
    if dir == Path::new(".") || dir.as_os_str().is_empty() {
        PathBuf::from(name)
    } else {
        dir.join(name)
    }
}

/// Reads every legacy file in `dir` (or the single file `dir`) and cross-checks them.
pub fn summarize(dir: &Path) -> Result<Summary> {
    summarize_all(&[dir.to_path_buf()])
}

/// Reads every legacy file in several folders (or single files) as one case — e.g. a
/// generator folder and a solver-output folder — and cross-checks them. A file name present in
/// several folders is taken from the last.
pub fn summarize_all(paths: &[PathBuf]) -> Result<Summary> {
    let mut files: std::collections::BTreeMap<String, PathBuf> = Default::default();
    for path in paths {
        if path.is_file() {
            let name = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            files.insert(name, path.clone());
        } else {
            let entries = std::fs::read_dir(path).map_err(|e| Error::io(path, e))?;
            for e in entries.filter_map(|e| e.ok()) {
                if e.path().is_file() {
                    let name = e.file_name().to_string_lossy().into_owned();
                    files.insert(name.clone(), display_path(path, &name));
                }
            }
        }
    }
    let mut s = Summary {
        dir: paths.first().cloned().unwrap_or_default(),
        inputs: paths.to_vec(),
        ..Default::default()
    };
    let names: Vec<String> = files.keys().cloned().collect();
    let has = |n: &str| files.contains_key(n);
    let p = |n: &str| files[n].clone();

    if has("INDAT") {
        let path = p("INDAT");
        let (d, w) = Indat::parse_with_warnings(&path, &crate::error::read_text(&path)?)?;
        s.warnings.extend(w.iter().map(ToString::to_string));
        s.indat = Some(d);
    }
    s.dim = s.indat.as_ref().map(Indat::dim);
    let mut unfit = Vec::new();
    // Coincident particles only in IPART (a run parks every lost particle at one place), and
    // only fluid ones, as the run refuses them (docs/solver/health.md §1).
    let fluid_from = s.indat.as_ref().map_or(0, |d| d.nb.max(0) as usize);
    let mut note = |name: &str, t: &Particles| {
        let rows = if name == "IPART" {
            fluid_from..t.len()
        } else {
            0..0
        };
        for problem in t.problems(3, Some(rows)) {
            unfit.push(format!("{name}: {problem}"));
        }
    };
    if has("IPART") {
        let t = Particles::read(&p("IPART"), s.dim)?;
        s.dim.get_or_insert(t.dim);
        s.ipart_rows = Some(t.len());
        note("IPART", &t);
    }
    for name in &names {
        if let Some(n) = numbered(name, "PART_") {
            let t = Particles::read(&p(name), s.dim)?;
            s.dim.get_or_insert(t.dim);
            note(name, &t);
            s.parts.push(Frame {
                number: n,
                rows: t.len(),
                time: None,
            });
        } else if let Some(n) = numbered(name, "DETPART_") {
            let t = Particles::read(&p(name), s.dim)?;
            s.dim.get_or_insert(t.dim);
            s.detparts.push(Frame {
                number: n,
                rows: t.len(),
                time: None,
            });
        } else if let Some(n) = numbered(name, "VORT_") {
            let v = Vort::read(&p(name), s.dim)?;
            s.vorts.push(Frame {
                number: n,
                rows: v.values.len() / v.ncomp(),
                time: None,
            });
        }
    }
    if has("EPART") {
        let t = Particles::read(&p("EPART"), s.dim)?;
        s.dim.get_or_insert(t.dim);
        note("EPART", &t);
        s.epart = Some(Frame {
            number: 0,
            rows: t.len(),
            time: None,
        });
    }
    if has("DT") {
        s.dt = Some(Dt::read(&p("DT"))?);
    }
    if has("ENERGY") {
        s.energy = Some(Energy::read(&p("ENERGY"))?);
    }
    if has("RESTART") {
        s.restart = Some(Restart::read(&p("RESTART"))?);
    }
    if has("matlabin") {
        s.matlabin = Some(Matlabin::read(&p("matlabin"))?);
    }
    if has("Floating_Bodies.txt") {
        s.floating = Some(FloatingBodies::read(&p("Floating_Bodies.txt"))?);
    }
    if has("Floating_Bodies.RESTART") {
        s.floating_restart = Some(FloatingBodies::read(&p("Floating_Bodies.RESTART"))?);
    }
    if has("NORMALS.init") {
        s.normals = Some(Normals::read(&p("NORMALS.init"))?);
    }
    if has("gate") {
        s.gate = Some(Gate::read(&p("gate"))?);
    }
    if has("wavemaker") {
        s.wavemaker = Some(Wavemaker::read(&p("wavemaker"))?);
    }
    if has("obstacle") {
        s.obstacle = Some(Obstacle::read(&p("obstacle"))?);
    }
    if has("Tsunami_Landslide.txt") {
        s.tsunami = Some(TsunamiLandslide::read(&p("Tsunami_Landslide.txt"))?);
    }
    let known = [
        "INDAT",
        "IPART",
        "EPART",
        "DT",
        "ENERGY",
        "RESTART",
        "matlabin",
        "Floating_Bodies.txt",
        "Floating_Bodies.RESTART",
        "NORMALS.init",
        "gate",
        "wavemaker",
        "obstacle",
        "Tsunami_Landslide.txt",
    ];
    s.other_files = names
        .iter()
        .filter(|n| {
            !known.contains(&n.as_str())
                && numbered(n, "PART_").is_none()
                && numbered(n, "DETPART_").is_none()
                && numbered(n, "VORT_").is_none()
        })
        .cloned()
        .collect();
    // A file named on the command line must be a legacy file; a folder must hold a case.
    for path in paths {
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
        if path.is_file() && name.as_ref().is_some_and(|n| s.other_files.contains(n)) {
            return Err(Error::Unsupported {
                location: Location::new(path, 0),
                message: "not a legacy SPHysics file (INDAT, IPART, PART_nnnn, DETPART_nnnn, \
                          EPART, VORT_nnnn, DT, ENERGY, RESTART, matlabin, gate, wavemaker, \
                          obstacle, Floating_Bodies.txt/.RESTART, NORMALS.init, \
                          Tsunami_Landslide.txt)"
                    .into(),
            });
        }
    }
    if s.other_files.len() == names.len() {
        let dir = paths.first().cloned().unwrap_or_default();
        return Err(Error::Unsupported {
            location: Location::new(&dir, 0),
            message: format!(
                "no SPHysics case here: none of INDAT, IPART, PART_nnnn, EPART, DT, ENERGY, \
                 RESTART or the generator's object files ({} other files)",
                names.len()
            ),
        });
    }
    s.findings.extend(unfit);
    cross_check(&mut s);
    Ok(s)
}

fn cross_check(s: &mut Summary) {
    let f = &mut s.findings;
    if let Some(d) = &s.indat {
        let np = d.np as usize;
        for (name, rows) in [
            ("IPART", s.ipart_rows),
            ("EPART", s.epart.as_ref().map(|e| e.rows)),
        ] {
            if let Some(r) = rows {
                if r != np {
                    f.push(format!("{name} has {r} rows but INDAT np = {np}"));
                }
            }
        }
        for fr in &s.parts {
            if fr.rows != np {
                f.push(format!(
                    "PART_{:04} has {} rows but INDAT np = {np}",
                    fr.number, fr.rows
                ));
            }
        }
        for fr in &s.detparts {
            if fr.rows != np {
                f.push(format!(
                    "DETPART_{:04} has {} rows but INDAT np = {np}",
                    fr.number, fr.rows
                ));
            }
        }
        if let Some(m) = &s.matlabin {
            if (m.np, m.nb, m.nbf) != (d.np, d.nb, d.nbf) {
                f.push(format!(
                    "matlabin np/nb/nbf = {}/{}/{} but INDAT says {}/{}/{}",
                    m.np, m.nb, m.nbf, d.np, d.nb, d.nbf
                ));
            }
        }
        if let Some(n) = &s.normals {
            if n.len() != d.nb as usize {
                f.push(format!(
                    "NORMALS.init has {} lines but INDAT nb = {}",
                    n.len(),
                    d.nb
                ));
            }
            if d.i_bc != 1 {
                f.push("NORMALS.init present although INDAT iBC is not 1 (repulsive)".into());
            }
        }
        if let Some(fb) = &s.floating {
            if fb.nbfm < d.nbf || fb.nbfm > d.nb {
                f.push(format!(
                    "Floating_Bodies.txt nbfm = {} outside nbf..nb = {}..{}",
                    fb.nbfm, d.nbf, d.nb
                ));
            }
        }
    }
    // Gaps in PART numbering.
    if let Some(last) = s.parts.last().map(|p| p.number) {
        let present: Vec<u32> = s.parts.iter().map(|p| p.number).collect();
        let missing: Vec<u32> = (1..=last).filter(|n| !present.contains(n)).collect();
        if !missing.is_empty() {
            f.push(format!(
                "PART frames missing (not kept or deleted): {}",
                compress(&missing)
            ));
        }
    }
    // Frame times from DT: one row per poute call (PART, DETPART, final EPART).
    let mut times_known = false;
    if let Some(dt) = &s.dt {
        let detail = s.indat.as_ref().is_some_and(detail_window_active) || !s.detparts.is_empty();
        if detail {
            f.push(
                "DETPART output is active, so DT rows interleave PART and DETPART calls; PART \
                 times cannot be told from DT alone"
                    .into(),
            );
        } else {
            let nrows = dt.rows.len();
            for fr in &mut s.parts {
                if let Some(r) = dt.rows.get(fr.number as usize - 1) {
                    fr.time = Some(r.time);
                }
            }
            times_known = true;
            if let Some(ep) = &mut s.epart {
                ep.time = dt.rows.last().map(|r| r.time);
            }
            let expected_parts = nrows.saturating_sub(usize::from(s.epart.is_some() || nrows > 0));
            if let Some(last) = s.parts.last() {
                if (last.number as usize) > expected_parts {
                    f.push(format!(
                        "PART_{:04} has no DT row (DT has {nrows} rows)",
                        last.number
                    ));
                }
            }
            if let Some(rs) = &s.restart {
                if rs.ngrab as usize + 1 != nrows
                    && s.indat.as_ref().is_none_or(|d| d.i_restart_run == 0)
                {
                    f.push(format!(
                        "RESTART ngrab = {} but DT has {nrows} rows (expected ngrab + 1 for the final EPART row)",
                        rs.ngrab
                    ));
                }
            }
        }
    }
    let _ = times_known;
}

fn compress(v: &[u32]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < v.len() {
        let mut j = i;
        while j + 1 < v.len() && v[j + 1] == v[j] + 1 {
            j += 1;
        }
        parts.push(if i == j {
            format!("{}", v[i])
        } else {
            format!("{}-{}", v[i], v[j])
        });
        i = j + 1;
    }
    parts.join(", ")
}

/// The summary as printed by `sphysics info`.
pub fn render(s: &Summary) -> String {
    let mut o = String::new();
    let inputs: Vec<String> = s.inputs.iter().map(|p| p.display().to_string()).collect();
    let _ = writeln!(o, "case: {}", inputs.join(" + "));
    match s.dim {
        Some(d) => {
            let _ = writeln!(o, "dimension: {d}");
        }
        None => {
            let _ = writeln!(o, "dimension: unknown (no INDAT or particle file)");
        }
    }
    if let Some(d) = &s.indat {
        let _ = writeln!(
            o,
            "np = {}  nb = {}  nbf = {}  nbfm = {}  fluid = {}",
            d.np,
            d.nb,
            d.nbf,
            s.floating
                .as_ref()
                .map_or("?".to_string(), |f| f.nbfm.to_string()),
            d.np - d.nb
        );
        let _ = writeln!(
            o,
            "dx = {}  dy = {}  dz = {}  h = {}  B = {}  h_SWL = {}  rho0 = {}  gamma = {}  coef = {}",
            d.dx, d.dy, d.dz, d.h, d.b, d.h_swl, d.rho0, d.gamma, d.coef
        );
        let _ = writeln!(
            o,
            "domain: vlx = {}  vly = {}  vlz = {}",
            d.vlx, d.vly, d.vlz
        );
        let opt = |n: &str, v: i32| format!("{v} ({})", option_name(n, v));
        let _ = writeln!(o, "kernel: {}", opt("i_kernel", d.i_kernel));
        let _ = writeln!(o, "time stepping: {}", opt("i_algorithm", d.i_algorithm));
        if d.i_algorithm == 2 {
            let _ = writeln!(o, "  ndt_VerletPerform = {}", d.ndt_verlet_perform);
        }
        let _ = writeln!(
            o,
            "density filter: {}  every {} steps",
            opt("i_density_filter", d.i_density_filter),
            d.ndt_filter_perform
        );
        let _ = writeln!(
            o,
            "kernel correction: {}",
            opt("i_kernel_correction", d.i_kernel_correction)
        );
        let _ = writeln!(
            o,
            "viscosity: {}  value = {}",
            opt("i_viscos", d.i_viscos),
            d.viscos_val
        );
        let _ = writeln!(o, "equation of state: {}", opt("i_eos", d.i_eos));
        let _ = writeln!(
            o,
            "boundary: {}  visc_wall = {}  ndt_DBCPerform = {}",
            opt("i_bc", d.i_bc),
            d.visc_wall,
            d.ndt_dbc_perform
        );
        let _ = writeln!(
            o,
            "periodic: x = {}  y = {}  z = {}",
            d.i_periodic_x, d.i_periodic_y, d.i_periodic_z
        );
        let _ = writeln!(o, "lattice: {}", opt("lattice", d.lattice));
        let _ = writeln!(
            o,
            "Riemann solver: {}  TVD = {}  beta_lim = {}",
            opt("i_riemann_solver", d.i_riemann_solver),
            d.i_tvd,
            d.beta_lim
        );
        let _ = writeln!(o, "vorticity output: {}", d.i_vort);
        let _ = writeln!(
            o,
            "run: dt = {}  variable dt = {}  CFL = {}  tmax = {}  out = {}  trec_ini = {}",
            d.dt, d.ivar_dt, d.cfl_number, d.tmax, d.out, d.trec_ini
        );
        let _ = writeln!(
            o,
            "detail output: every {} s from {} to {}",
            d.dtrec_det, d.t_sta_det, d.t_end_det
        );
        let _ = writeln!(o, "restart mode: {}", opt("i_restart_run", d.i_restart_run));
        if !d.extra.is_empty() {
            let v: Vec<String> = d.extra.iter().map(|e| e.value.to_string()).collect();
            let _ = writeln!(
                o,
                "INDAT records 48-{}: {}",
                47 + d.extra.len(),
                v.join(", ")
            );
        }
        if let Ok(Some(r)) = d.rough_channel(std::path::Path::new("INDAT")) {
            let _ = writeln!(
                o,
                "rough channel: g = ({}, {}, {})  S0 = {}  H = {}  B = {}  mixing = {}  \
                 kappa = {}  D = {}  h_d = {}  Cd = {}  k = {}  drag variant = {}  sampling = {}  \
                 wall density = {}",
                r.gravity[0],
                r.gravity[1],
                r.gravity[2],
                r.slope,
                r.depth,
                r.width,
                r.mixing,
                r.kappa,
                r.diameter,
                r.h_d,
                r.c_d,
                r.k,
                r.drag,
                r.sampling,
                if r.wall_density == 1 {
                    "summation"
                } else {
                    "continuity"
                }
            );
            if r.shift_a > 0.0 {
                let _ = writeln!(
                    o,
                    "  particle shifting: A = {}, cap {} dx per step, {} velocity correction",
                    r.shift_a,
                    r.shift_cap,
                    match r.shift_correction() {
                        crate::io::options::ShiftCorrection::Pairwise => "momentum-conserving pair",
                        crate::io::options::ShiftCorrection::Taylor => "first-order Taylor",
                    }
                );
            }
        }
    }
    if let Some(r) = s.ipart_rows {
        let _ = writeln!(o, "IPART: {r} particles");
    }
    let _ = writeln!(o, "PART frames: {}", s.parts.len());
    for fr in &s.parts {
        let _ = writeln!(
            o,
            "  PART_{:04}  rows = {}  time = {}",
            fr.number,
            fr.rows,
            fr.time.map_or("?".to_string(), |t| t.to_string())
        );
    }
    if !s.detparts.is_empty() {
        let _ = writeln!(o, "DETPART frames: {}", s.detparts.len());
    }
    if !s.vorts.is_empty() {
        let _ = writeln!(o, "VORT frames: {}", s.vorts.len());
    }
    if let Some(e) = &s.epart {
        let _ = writeln!(
            o,
            "EPART: rows = {}  time = {}",
            e.rows,
            e.time.map_or("?".to_string(), |t| t.to_string())
        );
    }
    if let Some(dt) = &s.dt {
        let _ = writeln!(
            o,
            "DT: {} rows, time {} to {}",
            dt.rows.len(),
            dt.rows.first().map_or(0.0, |r| r.time),
            dt.rows.last().map_or(0.0, |r| r.time)
        );
    }
    if let Some(e) = &s.energy {
        let _ = writeln!(
            o,
            "ENERGY: {} rows, time {} to {}",
            e.rows.len(),
            e.rows.first().map_or(0.0, |r| r[0]),
            e.rows.last().map_or(0.0, |r| r[0])
        );
    }
    if let Some(r) = &s.restart {
        let _ = writeln!(
            o,
            "RESTART: itime = {}  time = {}  ngrab = {}  dt = {}",
            r.itime, r.time, r.ngrab, r.dt
        );
    }
    if let Some(g) = &s.gate {
        let _ = writeln!(
            o,
            "gate: iopt_gate = {}  blocks = {}",
            g.iopt_gate,
            g.blocks.len()
        );
    }
    if let Some(w) = &s.wavemaker {
        let _ = writeln!(
            o,
            "wavemaker: iopt_wavemaker = {}  paddles = {}",
            w.iopt_wavemaker,
            w.paddles.len()
        );
        for p in &w.paddles {
            let _ = writeln!(
                o,
                "  paddle type {}  particles {}..{}  frequencies = {}  file = {}",
                p.i_paddle_type,
                p.nwavemaker_ini,
                p.nwavemaker_end,
                p.frequencies.len(),
                p.paddle_file_name
            );
        }
    }
    if let Some(ob) = &s.obstacle {
        let _ = writeln!(
            o,
            "obstacle: iopt_obst = {}  rectangles = {}",
            ob.iopt_obst,
            ob.rectangles.len()
        );
    }
    if let Some(t) = &s.tsunami {
        let _ = writeln!(
            o,
            "Tsunami_Landslide.txt: wedge = {}",
            t.iopt_raichlen_wedge
        );
    }
    if let Some(fb) = &s.floating {
        let _ = writeln!(
            o,
            "floating bodies: {}  nbfm = {}",
            fb.bodies.len(),
            fb.nbfm
        );
    }
    if let Some(n) = &s.normals {
        let _ = writeln!(
            o,
            "NORMALS.init: {} boundary particles ({})",
            n.len(),
            n.dim
        );
    }
    if !s.other_files.is_empty() {
        let _ = writeln!(o, "other files: {}", s.other_files.join(", "));
    }
    if s.findings.is_empty() {
        let _ = writeln!(o, "findings: none");
    } else {
        let _ = writeln!(o, "findings:");
        for x in &s.findings {
            let _ = writeln!(o, "  - {x}");
        }
    }
    o
}

/// An error for `info --strict` when findings exist.
pub fn strict_error(s: &Summary) -> Option<Error> {
    if s.findings.is_empty() {
        None
    } else {
        Some(Error::Inconsistent {
            location: Location::new(&s.dir, 0),
            message: s.findings.join("; "),
        })
    }
}
