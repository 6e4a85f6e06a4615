//! Every 3D object of a box or a beach, for SPHysicsgen_3D cases (the guide's 3D test cases
//! 3, 4, 6, 7): paddles, trapezoids, floating boxes and the sliding wedge
//! (`docs/generator.md §8`). The 3D walls are in [`super::box_geometry`] and
//! [`super::beach`]; rectangular obstacles and gates follow one rule in 2D and 3D
//! ([`super::objects`]).
//!
//! No SPHysicsgen_3D output exists for these (only the case-5 box), so everything here is the
//! 2D rule swept in y, with the choices stated on each item; the particle counts are checked
//! against closed-form counts in `tests/gen_3d_guide.rs`. Repulsive objects are planes of
//! particles with four neighbour pointers ([`plane`]).

use super::builder::plane;
use super::objects::{BeachBed, PaddleShape, Trapezoid};
use super::{nint, Builder, Consts};

/// A 3D paddle: the 2D column at each y line between YYmin and YYmax (n = +x).
pub(crate) fn wavemaker(
    bld: &mut Builder,
    c: &Consts,
    shape: &PaddleShape,
    y: [f64; 2],
    z: [f64; 2],
) {
    let [dx, dy, dz] = c.d;
    let (j0, j1) = (nint(y[0] / dy), nint(y[1] / dy));
    let (k0, k1) = (nint(z[0] / dz), nint(z[1] / dz));
    plane(bld, j1 - j0 + 1, k1 - k0 + 1, true, &|a, b| {
        let zk = (b + k0) as f64 * dz;
        [shape.x_at(zk), (a + j0) as f64 * dy, zk]
    });
    if c.bc == 2 {
        plane(bld, j1 - j0 + 1, k1 - k0, true, &|a, b| {
            let zk = (b + k0) as f64 * dz;
            [
                shape.x_at(zk) + 0.5 * dx,
                (a + j0) as f64 * dy + 0.5 * dy,
                zk + 0.5 * dz,
            ]
        });
    }
}

/// A 3D trapezoid: each 2D face swept over y (n up/outward: t along x, s along y).
pub(crate) fn trapezoid(bld: &mut Builder, c: &Consts, t: &Trapezoid, y: [f64; 2]) {
    let [dx, dy, _] = c.d;
    let (j0, j1) = (nint(y[0] / dy), nint(y[1] / dy));
    let nj = j1 - j0 + 1;
    let faces: [(i64, i64, u8); 3] = [
        (t.i[0], t.i[1], 0),
        (t.i[1], t.i[2], 1),
        (t.i[2], t.i[3], 2),
    ];
    for (a0, a1, f) in faces {
        plane(bld, a1 - a0 + 1, nj, true, &|a, b| {
            let x = (a + a0) as f64 * dx;
            let z = match f {
                0 => t.z1(x),
                1 => f64::from(t.ztop),
                _ => t.z2(x),
            };
            [x, (b + j0) as f64 * dy, z]
        });
    }
}

/// A floating box (3D): its six faces as planes of particles with outward normals (edges
/// and corners duplicated, as the 2D square duplicates its corners); velocities from U, V, W
/// and Ω × r.
pub(crate) fn floating_box(
    bld: &mut Builder,
    c: &Consts,
    corner: [f64; 3],
    dims: [f64; 3],
    centre: [f64; 3],
    vel: [f64; 3],
    omega: [f64; 3],
) {
    let n = [
        nint(dims[0] / c.d[0]),
        nint(dims[1] / c.d[1]),
        nint(dims[2] / c.d[2]),
    ];
    let p = |i: i64, j: i64, k: i64| {
        [
            corner[0] + i as f64 * c.d[0],
            corner[1] + j as f64 * c.d[1],
            corner[2] + k as f64 * c.d[2],
        ]
    };
    let first = bld.len();
    // (axis a, axis b, fixed axis, fixed index, t along a?) with n = t × s outward.
    let faces: [(usize, usize, usize, i64, bool); 6] = [
        (0, 1, 2, 0, false),    // bottom: t = y, s = x → −z
        (0, 1, 2, n[2], true),  // top: t = x, s = y → +z
        (0, 2, 1, 0, true),     // front: t = x, s = z → −y
        (0, 2, 1, n[1], false), // back: t = z, s = x → +y
        (1, 2, 0, 0, false),    // left: t = z, s = y → −x
        (1, 2, 0, n[0], true),  // right: t = y, s = z → +x
    ];
    for (a, b, f, fi, t_is_a) in faces {
        plane(bld, n[a] + 1, n[b] + 1, t_is_a, &|ia, ib| {
            let mut ijk = [0i64; 3];
            ijk[a] = ia;
            ijk[b] = ib;
            ijk[f] = fi;
            p(ijk[0], ijk[1], ijk[2])
        });
    }
    for q in first..bld.len() {
        let x = bld.pos[q];
        let r = [x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]];
        bld.vel[q] = [
            vel[0] + omega[1] * r[2] - omega[2] * r[1],
            vel[1] + omega[2] * r[0] - omega[0] * r[2],
            vel[2] + omega[0] * r[1] - omega[1] * r[0],
        ];
    }
}

/// The 3D sliding wedge: the 2D wedge's face and top swept over the block width, centred in
/// y (inferred). Each is a plane whose pointers give the 2D normals: −x on the face, +z on
/// the top.
pub(crate) fn wedge(
    bld: &mut Builder,
    c: &Consts,
    w2: &super::objects::Wedge,
    dw: [f64; 3],
    width: f64,
    ly: f64,
    bed: BeachBed,
) {
    let (dxw, dyw, dzw) = (dw[0], dw[1], dw[2]);
    let y0 = 0.5 * (ly - width);
    let nj = nint(width / dyw) + 1;
    let z_slope = (w2.x_face - bed.x_start) * bed.tan_beta;
    let k0 = (z_slope / dzw) as i64 + 1;
    let k1 = nint(w2.z_top / dzw);
    // The face: n = −x, into the fluid as in 2D (t along z, s along y, like the right wall).
    plane(bld, k1 - k0 + 1, nj, true, &|a, b| {
        [w2.x_face, y0 + b as f64 * dyw, (a + k0) as f64 * dzw]
    });
    // As in 2D, the repulsive top plane starts on the edge the face plane ends on (the edge
    // exists twice, once per plane, like every edge of the 3D repulsive walls).
    let n_top = ((w2.x_end - w2.x_face) / dxw) as i64;
    let i0 = super::objects::wedge_top_first(c.bc);
    plane(bld, n_top - i0 + 1, nj, true, &|a, b| {
        [
            w2.x_face + (a + i0) as f64 * dxw,
            y0 + b as f64 * dyw,
            w2.z_top,
        ]
    });
}

#[cfg(test)]
mod tests {
    use crate::case::parse::ParseOptions;
    use crate::case::Case;
    use crate::io::Dim;

    /// The guide's 3D test case 4 (repulsive walls, wedge spacing 0.04, width 0.61 → 16 rows
    /// in y): the face plane at x = 7.12 from z = 2.36 to the top z = 2.84 (13 levels) with
    /// n = −x, then the top plane from the face's top edge (x = 7.12, repeated) to x = 8.08
    /// (25 columns) with n = +z.
    #[test]
    fn case4_3d_wedge_planes() {
        let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case4_3D.txt");
        let opts = ParseOptions {
            dim: Dim::Three,
            ..Default::default()
        };
        let g = crate::gen::generate(&Case::read(&p, &opts).unwrap()).unwrap();
        let (nbf, nb) = (g.indat.nbf as usize, g.indat.nb as usize);
        assert_eq!(nb - nbf, (13 + 25) * 16);
        let n = g.normals.as_ref().unwrap();
        let t = &g.particles;
        let normal = |i: usize| [n.vectors[9 * i], n.vectors[9 * i + 1], n.vectors[9 * i + 2]];
        let close = |a: [f64; 3], b: [f64; 3]| (0..3).all(|k| (a[k] - b[k]).abs() < 1e-6);
        for q in 0..nb - nbf {
            let i = nbf + q;
            let (face, want) = if q < 13 * 16 {
                (true, [-1.0, 0.0, 0.0])
            } else {
                (false, [0.0, 0.0, 1.0])
            };
            assert!(
                close(normal(i), want),
                "particle {}: {:?}",
                i + 1,
                normal(i)
            );
            if face {
                assert!((t.x[i] - 7.12).abs() < 1e-9);
            } else {
                assert!((t.z[i] - 2.84).abs() < 1e-9);
            }
        }
        // The first top column is the face's top edge again.
        for j in 0..16 {
            let (a, b) = (nbf + 12 * 16 + j, nbf + 13 * 16 + j);
            assert!((t.x[a] - t.x[b]).abs() < 1e-12 && (t.z[a] - t.z[b]).abs() < 1e-12);
            assert!((t.y[a] - t.y[b]).abs() < 1e-12);
        }
    }
}
