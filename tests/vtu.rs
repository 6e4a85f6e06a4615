//! ParaView output (issue 6): `post::vtu::convert_run` on short 2D and 3D runs, read back
//! with an independent reader (meshio, through `tests/python/read_vtu.py`) and compared value
//! for value with the PART files they came from.
//!
//! Python policy: when `python3` or `import meshio` is unavailable the meshio part fails if the
//! environment variable `CI` is set (CI installs `numpy meshio` with pip) and is skipped with a
//! note on stderr otherwise.

mod common;

use serde_json::Value;
use sphysics::io::indat::Indat;
use sphysics::io::kinds::Kinds;
use sphysics::io::part::Particles;
use sphysics::io::Dim;
use sphysics::post::frames::{self, FrameFile, FrameKind};
use sphysics::post::vtu::convert_run;
use sphysics::solver::run::{run, RunOptions};
use std::path::{Path, PathBuf};
use std::process::Command;

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// True when `python3` can `import meshio`. Otherwise fails under CI, or prints a skip note and
/// returns false.
fn meshio_available() -> bool {
    let why = match Command::new("python3")
        .args(["-c", "import meshio, numpy"])
        .output()
    {
        Ok(o) if o.status.success() => return true,
        Ok(o) => format!(
            "`python3 -c \"import meshio, numpy\"` failed: {}",
            String::from_utf8_lossy(&o.stderr).trim()
        ),
        Err(e) => format!("cannot run python3: {e}"),
    };
    if std::env::var_os("CI").is_some() {
        panic!("{why}; CI must provide python3 with meshio and numpy (pip install numpy meshio)");
    }
    eprintln!("note: skipping the meshio checks of tests/vtu.rs: {why}");
    false
}

/// Runs `tests/python/read_vtu.py` on `files`; its JSON object keyed by path.
fn read_with_python(files: &[PathBuf]) -> Value {
    let o = Command::new("python3")
        .arg(manifest().join("tests/python/read_vtu.py"))
        .args(files)
        .output()
        .expect("run python3");
    assert!(
        o.status.success(),
        "read_vtu.py failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("read_vtu.py prints JSON")
}

/// The values of one array from the script (each value is text that parses exactly).
fn values<T: std::str::FromStr>(a: &Value) -> Vec<T>
where
    T::Err: std::fmt::Debug,
{
    a["values"]
        .as_array()
        .expect("values")
        .iter()
        .map(|v| v.as_str().expect("value text").parse().expect("number"))
        .collect()
}

fn shape(a: &Value) -> Vec<u64> {
    a["shape"]
        .as_array()
        .expect("shape")
        .iter()
        .map(|v| v.as_u64().unwrap())
        .collect()
}

/// Generates `case` into a fresh folder, sets the output intervals and runs it to `tmax`.
fn run_case(case: &Path, dim: Dim, tag: &str, tmax: f64, edit: impl Fn(&mut Indat)) -> PathBuf {
    let (_, dir) = common::generate_into(case, dim, tag);
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    edit(&mut d);
    d.write(&dir.join("INDAT")).unwrap();
    run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(tmax),
        ..Default::default()
    })
    .unwrap_or_else(|e| panic!("{e}"));
    dir
}

/// One frame as the test expects it in the ParaView files.
struct Expect {
    source: PathBuf,
    vtu: PathBuf,
    time: f64,
}

/// Parses a `.pvd` with a minimal reader: (timestep, file) pairs.
fn pvd_entries(path: &Path) -> Vec<(f64, String)> {
    let text = std::fs::read_to_string(path).unwrap();
    let attr = |tag: &str, name: &str| {
        let key = format!(" {name}=\"");
        let s = tag.find(&key).unwrap() + key.len();
        tag[s..s + tag[s..].find('"').unwrap()].to_string()
    };
    text.split("<DataSet")
        .skip(1)
        .map(|t| (attr(t, "timestep").parse().unwrap(), attr(t, "file")))
        .collect()
}

fn check_run(dir: &Path, dim: Dim, min_part: usize, want_detail: bool) {
    let out = dir.join("paraview");
    let written = convert_run(dir, &out).unwrap_or_else(|e| panic!("{e}"));
    let list = frames::list(dir).unwrap();
    let n_part = list.iter().filter(|f| f.kind == FrameKind::Part).count();
    let n_det = list.iter().filter(|f| f.kind == FrameKind::Detail).count();
    assert!(n_part >= min_part, "{n_part} PART files");
    assert!(list.iter().any(|f| f.kind == FrameKind::End), "no EPART");
    assert_eq!(want_detail, n_det > 0, "{n_det} DETPART files");
    assert!(
        list.iter().all(|f| f.time.is_some()),
        "DT accounts for every frame"
    );

    // The files written: one .vtu per frame plus IPART, then the collections.
    let run_name = dir.file_name().unwrap().to_string_lossy().into_owned();
    let main_pvd = out.join(format!("{run_name}.pvd"));
    let detail_pvd = out.join(format!("{run_name}_detail.pvd"));
    let mut want: Vec<PathBuf> = std::iter::once("IPART".to_string())
        .chain(list.iter().map(|f| f.name.clone()))
        .map(|n| out.join(format!("{n}.vtu")))
        .collect();
    want.push(main_pvd.clone());
    if n_det > 0 {
        want.push(detail_pvd.clone());
    }
    let (mut got, mut want_sorted) = (written.clone(), want.clone());
    got.sort();
    want_sorted.sort();
    assert_eq!(got, want_sorted);
    assert!(written.iter().all(|p| p.is_file()));
    assert_eq!(detail_pvd.exists(), n_det > 0);

    // The collections list the frames with their DT times, in time order.
    let entry = |f: &FrameFile| (f.time.unwrap(), format!("{}.vtu", f.name));
    let mut main_want: Vec<(f64, String)> = vec![(0.0, "IPART.vtu".to_string())];
    main_want.extend(
        list.iter()
            .filter(|f| f.kind != FrameKind::Detail)
            .map(entry),
    );
    main_want.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert_eq!(pvd_entries(&main_pvd), main_want);
    if n_det > 0 {
        let det_want: Vec<(f64, String)> = list
            .iter()
            .filter(|f| f.kind == FrameKind::Detail)
            .map(entry)
            .collect();
        assert_eq!(pvd_entries(&detail_pvd), det_want);
    }

    if !meshio_available() {
        return;
    }
    let expects: Vec<Expect> = std::iter::once(Expect {
        source: dir.join("IPART"),
        vtu: out.join("IPART.vtu"),
        time: 0.0,
    })
    .chain(list.iter().map(|f| Expect {
        source: f.path.clone(),
        vtu: out.join(format!("{}.vtu", f.name)),
        time: f.time.unwrap(),
    }))
    .collect();
    let mut files: Vec<PathBuf> = expects.iter().map(|e| e.vtu.clone()).collect();
    files.push(main_pvd.clone());
    if n_det > 0 {
        files.push(detail_pvd.clone());
    }
    let json = read_with_python(&files);
    let kinds = Kinds::read(dir).unwrap();
    for e in &expects {
        let key = e.vtu.to_string_lossy().into_owned();
        let m = &json[key.as_str()];
        let p = Particles::read(&e.source, Some(dim)).unwrap();
        check_vtu(m, &p, &kinds, e.time, &key);
    }
    // meshio-independent pvd check through the script's XML reader.
    for pvd in [&main_pvd, &detail_pvd] {
        if !pvd.exists() {
            continue;
        }
        let sets = json[pvd.to_string_lossy().as_ref()]["datasets"]
            .as_array()
            .unwrap()
            .clone();
        let from_py: Vec<(f64, String)> = sets
            .iter()
            .map(|d| {
                assert_eq!(d["exists"], Value::Bool(true), "{d}");
                (
                    d["timestep"].as_str().unwrap().parse().unwrap(),
                    d["file"].as_str().unwrap().to_string(),
                )
            })
            .collect();
        assert_eq!(from_py, pvd_entries(pvd));
    }
}

/// Compares the meshio view of one `.vtu` with the particle table it came from: exactly.
fn check_vtu(m: &Value, p: &Particles, kinds: &Kinds, time: f64, what: &str) {
    let n = p.len();
    assert!(n > 0, "{what}: empty source");
    let two_d = p.dim == Dim::Two;
    let lat = |c: &[f64], i: usize| if two_d { 0.0 } else { c[i] };

    assert_eq!(shape(&m["points"]), [n as u64, 3], "{what}: points");
    let pts: Vec<f64> = values(&m["points"]);
    let pd = &m["point_data"];
    assert_eq!(shape(&pd["velocity"]), [n as u64, 3], "{what}: velocity");
    let vel: Vec<f64> = values(&pd["velocity"]);
    for i in 0..n {
        assert_eq!(
            pts[3 * i..3 * i + 3],
            [p.x[i], lat(&p.y, i), p.z[i]],
            "{what}: point {i}"
        );
        assert_eq!(
            vel[3 * i..3 * i + 3],
            [p.u[i], lat(&p.v, i), p.w[i]],
            "{what}: velocity {i}"
        );
    }
    for (name, col) in [("density", &p.rho), ("pressure", &p.p), ("mass", &p.m)] {
        assert_eq!(pd[name]["dtype"], "float64", "{what}: {name}");
        assert_eq!(&values::<f64>(&pd[name]), col, "{what}: {name}");
    }
    assert_eq!(pd["kind"]["dtype"], "uint8", "{what}: kind");
    let want_kinds: Vec<u8> = (0..n).map(|i| kinds.of(i).code()).collect();
    assert_eq!(values::<u8>(&pd["kind"]), want_kinds, "{what}: kind");
    assert!(want_kinds.contains(&0) && want_kinds.contains(&3));
    assert_eq!(pd["index"]["dtype"], "int64", "{what}: index");
    let want_index: Vec<i64> = (1..=n as i64).collect();
    assert_eq!(values::<i64>(&pd["index"]), want_index, "{what}: index");
    assert_eq!(pd.as_object().unwrap().len(), 6, "{what}: point data {pd}");

    let cells = m["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 1, "{what}: one cell block");
    assert_eq!(cells[0]["type"], "vertex", "{what}");
    assert_eq!(cells[0]["count"], n as u64, "{what}");
    let conn: Vec<u64> = cells[0]["connectivity"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap())
        .collect();
    assert!(conn.iter().copied().eq(0..n as u64), "{what}: connectivity");

    let tv: Vec<f64> = values(&m["field_data"]["TimeValue"]);
    assert_eq!(tv, [time], "{what}: TimeValue");
}

#[test]
fn case1_2d_converts_and_reads_back_with_meshio() {
    // Case 1 has PART every 0.02 s and no detail window; for a 0.002 s run write a PART every
    // 0.0005 s and a DETPART every 0.0003 s so both collections have several frames.
    let case = manifest().join("legacy_inputs/Case1.txt");
    let dir = run_case(&case, Dim::Two, "vtu_case1_2d", 0.002, |d| {
        d.out = 0.0005;
        d.dtrec_det = 0.0003;
        d.t_sta_det = 0.0;
        d.t_end_det = 1.0;
    });
    check_run(&dir, Dim::Two, 3, true);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn tank_3d_converts_and_reads_back_with_meshio() {
    // A few steps of the 3D tank with a PART every 0.0002 s; no DETPART.
    let case = manifest().join("tests/tank_3d.txt");
    let dir = run_case(&case, Dim::Three, "vtu_tank_3d", 0.0006, |d| {
        d.out = 0.0002;
    });
    check_run(&dir, Dim::Three, 2, false);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn run_with_vtu_writes_the_frames_during_the_run() {
    // `sphysics run --vtu`: the .vtu files come from the f64 state at each PART/EPART, so they
    // agree with the PART text to its 8 significant digits, and run.pvd lists them with DT's
    // times.
    let case = manifest().join("legacy_inputs/Case1.txt");
    let (_, dir) = common::generate_into(&case, Dim::Two, "vtu_during_run");
    let mut d = Indat::read(&dir.join("INDAT")).unwrap();
    d.out = 0.0005;
    d.write(&dir.join("INDAT")).unwrap();
    run(&RunOptions {
        dir: dir.clone(),
        tmax: Some(0.0015),
        vtu: Some(dir.join("vtu")),
        ..Default::default()
    })
    .unwrap();
    let pvd = pvd_entries(&dir.join("vtu/run.pvd"));
    let frames: Vec<FrameFile> = frames::list(&dir)
        .unwrap()
        .into_iter()
        .filter(|f| f.kind != FrameKind::Detail)
        .collect();
    assert!(frames.len() >= 3, "{frames:?}");
    let want: Vec<(f64, String)> = frames
        .iter()
        .map(|f| (f.time.unwrap(), format!("{}.vtu", f.name)))
        .collect();
    assert_eq!(pvd, want);
    if !meshio_available() {
        return;
    }
    let files: Vec<PathBuf> = frames
        .iter()
        .map(|f| dir.join("vtu").join(format!("{}.vtu", f.name)))
        .collect();
    let m = read_with_python(&files);
    for (f, path) in frames.iter().zip(&files) {
        let p = Particles::read(&f.path, Some(Dim::Two)).unwrap();
        let v = &m[path.to_string_lossy().as_ref()];
        let pts: Vec<f64> = values(&v["points"]);
        let rho: Vec<f64> = values(&v["point_data"]["density"]);
        for i in 0..p.len() {
            let close = |a: f64, b: f64| (a - b).abs() <= 6e-8 * b.abs().max(1e-30);
            assert!(
                close(pts[3 * i], p.x[i]) && close(pts[3 * i + 2], p.z[i]),
                "{} {i}",
                f.name
            );
            assert!(
                close(rho[i], p.rho[i]),
                "{} {i}: {} vs {}",
                f.name,
                rho[i],
                p.rho[i]
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
