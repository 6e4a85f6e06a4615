use sphysics::case::*;
use sphysics::io::Dim;
use std::path::PathBuf;

fn base(dim: Dim) -> Case {
    Case {
        dim,
        restart: 0,
        kernel: 5,
        algorithm: 1,
        ndt_verlet_perform: 0,
        density_filter: 2,
        ndt_filter_perform: 30,
        kernel_correction: 0,
        viscosity: 1,
        viscos_val: 0.3,
        vorticity: 0,
        eos: 1,
        h_swl: 2.0,
        coef_sound: 10.0,
        te0: 0.0,
        bc: 2,
        visc_wall: 0.0,
        ndt_dbc_perform: 15,
        lattice: 2,
        geometry: Geometry::External,
        tmax: 1.05,
        out: 0.1,
        trec_ini: 0.0,
        dtrec_det: 0.0005,
        t_sta_det: 1.0,
        t_end_det: -1.0,
        dt: 0.0001,
        ivar_dt: 1,
        cfl: 0.2,
        h_coefficient: 0.92,
        riemann: 0,
        itvd: 0,
        beta_lim: 0.0,
        compiler: 1,
        precision: 1,
        transcript: vec![],
        warnings: vec![],
        source: PathBuf::from("x"),
    }
}

fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let (case, dir) = if which == "5" {
        let mut c = base(Dim::Three);
        c.kernel = 3;
        c.viscos_val = 0.1;
        c.h_swl = 0.3;
        c.ndt_dbc_perform = 1;
        c.tmax = 2.0;
        c.out = 0.01;
        c.dt = 2.5e-5;
        c.cfl = 0.1;
        c.h_coefficient = 0.866025;
        c.precision = 2;
        c.ndt_filter_perform = 300000000;
        let r = |a: [f64; 6]| Region {
            min: [a[0], a[2], a[4]],
            max: [a[1], a[3], a[5]],
        };
        c.geometry = Geometry::Box(BoxGeometry {
            l: [1.6, 0.67, 0.4],
            d: [0.0225; 3],
            beta_deg: 0.0,
            tita_deg: 0.0,
            periodic: [0; 3],
            no_left_wall: 0,
            walls: vec![],
            obstacles: vec![ObstacleSpec::Rect {
                kind: 2,
                ndens: 2,
                min: [0.9, 0.24, 0.0],
                max: [1.02, 0.36, 0.45],
                slope_deg: 90.0,
            }],
            wavemakers: vec![],
            gates: vec![],
            bodies: vec![],
            initial: Initial::Fill {
                correct_pressure: 0,
                regions: vec![
                    r([0.0225, 0.4, 0.0225, 0.6475, 0.0225, 0.36]),
                    r([0.4225, 0.8775, 0.0225, 0.6475, 0.0225, 0.03]),
                    r([0.9, 1.025, 0.0225, 0.2175, 0.0225, 0.03]),
                    r([0.9, 1.025, 0.3825, 0.6475, 0.0225, 0.03]),
                    r([1.0425, 1.5775, 0.0225, 0.6475, 0.0225, 0.03]),
                ],
            },
        });
        (c, "../shared/fixtures/sphysics3d_case5")
    } else {
        let mut c = base(Dim::Two);
        c.geometry = Geometry::Box(BoxGeometry {
            l: [4.0, 0.0, 4.0],
            d: [0.03, 0.0, 0.03],
            beta_deg: 0.0,
            tita_deg: 0.0,
            periodic: [0; 3],
            no_left_wall: 0,
            walls: vec![],
            obstacles: vec![],
            wavemakers: vec![],
            gates: vec![],
            bodies: vec![],
            initial: Initial::Fill {
                correct_pressure: 0,
                regions: vec![Region {
                    min: [0.03, 0.0, 0.03],
                    max: [1.0, 0.0, 2.0],
                }],
            },
        });
        (c, "../shared/fixtures/sphysics2d/Case1/gen")
    };
    let g = sphysics::gen::generate(&case).unwrap();
    let out = PathBuf::from("/tmp/gen_out");
    g.write(&out).unwrap();
    for f in ["INDAT", "IPART"] {
        let a = std::fs::read_to_string(PathBuf::from(dir).join(f)).unwrap();
        let b = std::fs::read_to_string(out.join(f)).unwrap();
        let al: Vec<&str> = a.lines().collect();
        let bl: Vec<&str> = b.lines().collect();
        let nd = al.iter().zip(&bl).filter(|(x, y)| x != y).count();
        println!(
            "{f}: fortran {} lines, ours {} lines, {} differ",
            al.len(),
            bl.len(),
            nd
        );
        for (k, (x, y)) in al
            .iter()
            .zip(&bl)
            .enumerate()
            .filter(|(_, (x, y))| x != y)
            .take(6)
        {
            println!("  {}: {x}\n  {}: {y}", k + 1, k + 1);
        }
    }
}
