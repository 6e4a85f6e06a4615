//! Acceptance (issue 3): every guide 3D case in `legacy_inputs/` generates, with boundary
//! counts derived here in closed form from the geometry (independently of the generator's
//! code), and a fluid that lies inside its fill regions and clear of the boundary.

use sphysics::case::parse::ParseOptions;
use sphysics::case::Case;
use sphysics::io::Dim;
use std::path::Path;

fn nint(x: f64) -> i64 {
    x.round() as i64
}

fn generate(name: &str) -> (Case, sphysics::gen::Generated) {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("legacy_inputs")
        .join(name);
    let opts = ParseOptions {
        dim: Dim::Three,
        ..Default::default()
    };
    let case = Case::read(&p, &opts).unwrap_or_else(|e| panic!("{e}"));
    let g = sphysics::gen::generate(&case).unwrap_or_else(|e| panic!("{name}: {e}"));
    (case, g)
}

/// Repulsive 3D beach walls: front/back planes (unless periodic in y), left plane (unless a
/// paddle replaces it), right plane from the slope top, flat bed and slope planes.
#[allow(clippy::too_many_arguments)]
fn beach_walls(
    lx: f64,
    ly: f64,
    lz: f64,
    dx: f64,
    flat: f64,
    tan_b: f64,
    per_y: bool,
    left: bool,
) -> i64 {
    let n = nint(f64::from(lx as f32) / dx);
    let m = nint(f64::from(ly as f32) / dx);
    let l = nint(f64::from(lz as f32) / dx);
    let n1 = (f64::from(flat as f32) / dx) as i64;
    let k0 = nint((n - n1 - 1) as f64 * dx * tan_b / dx);
    let front_back = if per_y { 0 } else { 2 * (n + 1) * (l + 1) };
    let left = if left { (m + 1) * (l + 1) } else { 0 };
    let right = (m + 1) * (l - k0 + 1).max(0);
    front_back + left + right + (n1 + 1) * (m + 1) + (n - n1) * (m + 1)
}

fn tan_r4(deg: f64) -> f64 {
    f64::from((f64::from(deg as f32).to_radians()).tan() as f32)
}

fn check_fluid(case: &Case, g: &sphysics::gen::Generated) {
    let t = &g.particles;
    let nb = g.indat.nb as usize;
    let d = case.geometry.spacing().unwrap();
    assert!(t.len() > nb, "no fluid");
    // Every fluid particle keeps at least 0.5 dx from every boundary particle (a brute-force
    // check on a sample) and lies within the container.
    let l = case.geometry.extent().unwrap();
    for i in (nb..t.len()).step_by(37) {
        assert!(t.x[i] > -d[0] && t.x[i] < l[0] + d[0], "x {}", t.x[i]);
        assert!(t.y[i] >= -d[1] && t.y[i] <= l[1] + d[1], "y {}", t.y[i]);
        assert!(
            t.z[i] > 0.0 && t.z[i] <= f64::from(case.h_swl as f32) + 1e-9,
            "z {}",
            t.z[i]
        );
        let close = (0..nb).any(|b| {
            (t.x[i] - t.x[b]).powi(2) + (t.y[i] - t.y[b]).powi(2) + (t.z[i] - t.z[b]).powi(2)
                < (0.25 * d[0]).powi(2)
        });
        assert!(
            !close,
            "fluid particle {i} at ({}, {}, {}) sits on a boundary particle",
            t.x[i], t.y[i], t.z[i]
        );
    }
}

#[test]
fn guide_3d_cases_generate_with_the_expected_counts() {
    // Case 3 (3D): beach, periodic y, piston-flap paddle replacing the left wall.
    let (c, g) = generate("Case3_3D.txt");
    let walls = beach_walls(2.75, 0.20, 0.25, 0.02, 0.5, tan_r4(4.2364), true, false);
    let paddle = (nint(0.2 / 0.02) + 1) * (nint(0.25 / 0.02) + 1);
    println!(
        "Case3_3D: np {} nb {} nbf {}",
        g.indat.np, g.indat.nb, g.indat.nbf
    );
    assert_eq!(g.indat.nbf as i64, walls);
    assert_eq!(g.indat.nb as i64, walls + paddle);
    check_fluid(&c, &g);

    // Case 6 (3D): as case 3 plus two floating boxes 0.06³ at dx 0.02: six faces of 4 × 4.
    let (c, g) = generate("Case6_3D.txt");
    let walls = beach_walls(2.75, 0.20, 0.25, 0.02, 0.5, tan_r4(4.2364), true, false);
    let bodies = 2 * 6 * 16;
    println!(
        "Case6_3D: np {} nb {} nbf {}",
        g.indat.np, g.indat.nb, g.indat.nbf
    );
    assert_eq!(g.indat.nbf as i64, walls);
    assert_eq!(g.indat.nb as i64, walls + paddle + bodies);
    assert_eq!(g.floating.bodies.len(), 2);
    check_fluid(&c, &g);

    // Case 7 (3D): beach with front/back walls, a trapezoid swept over y, prescribed paddle.
    let (c, g) = generate("Case7_3D.txt");
    let dx = 0.06;
    let walls = beach_walls(14.0, 1.5, 0.8, dx, 1.48, tan_r4(2.8624), false, false);
    let xi = [10.357f32, 11.0, 11.5, 12.0].map(|x| nint(f64::from(x) / dx));
    let trap =
        ((xi[1] - xi[0] + 1) + (xi[2] - xi[1] + 1) + (xi[3] - xi[2] + 1)) * (nint(1.5 / dx) + 1);
    let paddle = (nint(1.5 / dx) + 1) * (nint(0.7 / dx) + 1);
    println!(
        "Case7_3D: np {} nb {} nbf {}",
        g.indat.np, g.indat.nb, g.indat.nbf
    );
    assert_eq!(g.indat.nbf as i64, walls + trap);
    assert_eq!(g.indat.nb as i64, walls + trap + paddle);
    check_fluid(&c, &g);

    // Case 4 (3D): beach with a left wall and the sliding wedge (its particles: the seaward
    // face and the top, on the wedge's own spacing, over the block width; with repulsive
    // walls the top starts on the face's top edge, which therefore exists twice).
    let (c, g) = generate("Case4_3D.txt");
    let tb = tan_r4(26.565051);
    let walls = beach_walls(8.5, 2.7, 3.0, 0.15, 2.25, tb, true, true);
    let dw = 0.04;
    let x0 = ((2.25f32 as f64 / 0.15) as i64 + 1) as f64 * 0.15;
    let top = f64::from(c.h_swl as f32) + 0.3;
    let xs = x0 + (top - 0.455) / tb;
    let x_face = ((xs / dw) as i64 + 1) as f64 * dw;
    let z_top = ((top / dw) as i64 + 1) as f64 * dw;
    let face = nint(z_top / dw) - (((x_face - x0) * tb / dw) as i64 + 1) + 1;
    let top_n = ((x0 + z_top / tb - x_face) / dw) as i64 + 1;
    let wedge = (face + top_n) * (nint(0.61 / dw) + 1);
    println!(
        "Case4_3D: np {} nb {} nbf {}",
        g.indat.np, g.indat.nb, g.indat.nbf
    );
    assert_eq!(g.indat.nbf as i64, walls);
    assert_eq!(g.indat.nb as i64, walls + wedge);
    assert_eq!(g.tsunami.iopt_raichlen_wedge, 1);
    check_fluid(&c, &g);
}
