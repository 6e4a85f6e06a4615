//! Objects inside the container, SPHysicsgen's 2D rules (`docs/generator.md §6`): rectangular
//! obstacles and gates (whose rules also give the 3D ones), paddles, floating squares,
//! trapezoids and the sliding wedge, with the shapes ([`PaddleShape`], [`Trapezoid`],
//! [`Wedge`]) that the 3D sweeps ([`super::objects3d`]) and the fill exclusions also use.

use super::builder::{run, Pointers};
use super::{nint, Builder, Consts};
use crate::io::Dim;

/// Where the beach slope starts and how steep it is.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BeachBed {
    /// x where the slope starts (bed height 0 there).
    pub x_start: f64,
    /// tan β as SPHysicsgen holds it (REAL(4)).
    pub tan_beta: f64,
}

/// One rectangular obstacle.
///
/// Rectangular obstacle "with walls" (kind 2), as the real 3D case-5 IPART shows it: a single
/// shell at the refined spacing d/ndens, swept in x; the first and last x planes are full
/// faces, the planes between hold the two y faces (bed to top) and the top row between them;
/// no bottom face (the container floor is under it). In 2D the same shell is one y slice:
/// the two x faces and the top. A solid obstacle (kind 1) fills the refined lattice.
/// A slope other than 90° leans the x faces: x shifts by z/tan(slope) (inferred).
pub(crate) fn rect_obstacle(
    b: &mut Builder,
    c: &Consts,
    kind: i32,
    ndens: i32,
    min: [f64; 3],
    max: [f64; 3],
    slope_deg: f64,
) {
    let nd = f64::from(ndens.max(1));
    let d = [c.d[0] / nd, c.d[1] / nd, c.d[2] / nd];
    let three = c.dim == Dim::Three;
    let nx = nint((max[0] - min[0]) / d[0]);
    let ny = if three {
        nint((max[1] - min[1]) / d[1])
    } else {
        0
    };
    let nz = nint((max[2] - min[2]) / d[2]);
    let lean = if (slope_deg - 90.0).abs() < 1e-9 {
        0.0
    } else {
        1.0 / (slope_deg as f32 as f64).to_radians().tan()
    };
    let at = |i: i64, j: i64, k: i64| {
        let z = min[2] + k as f64 * d[2];
        let x = min[0] + i as f64 * d[0];
        let x = if i == 0 {
            x + (z - min[2]) * lean
        } else if i == nx {
            x - (z - min[2]) * lean
        } else {
            x
        };
        [x, if three { min[1] + j as f64 * d[1] } else { 0.0 }, z]
    };
    for i in 0..=nx {
        let end = i == 0 || i == nx;
        if kind == 1 || end {
            for j in 0..=ny {
                for k in 0..=nz {
                    b.boundary(at(i, j, k));
                }
            }
        } else if three {
            for k in 0..=nz {
                b.boundary(at(i, 0, k));
            }
            for j in 1..ny {
                b.boundary(at(i, j, nz));
            }
            for k in 0..=nz {
                b.boundary(at(i, ny, k));
            }
        } else {
            b.boundary(at(i, 0, nz));
        }
    }
}

/// Paddle x position at height z. SPHysics: `X_extra` (`docs/generator.md §4`, §6).
///
/// Type 1 (piston): the centre. Type 2 (piston-flap): the paddle leans about a pivot
/// `flap_length` under the bed, `X_c + ½(1 + (z − SWL)/(flap + SWL))·stroke`, with the
/// REAL(4) inputs and `flap + SWL` summed in REAL(4) (that reproduces the case 3 IPART).
/// Type 3 (prescribed): the first x of the motion file.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PaddleShape {
    pub paddle_type: i32,
    pub x_centre: f32,
    pub swl: f32,
    pub flap: f32,
    pub stroke: f32,
    pub x_start_3: f32,
}

impl PaddleShape {
    pub fn x_at(&self, z: f64) -> f64 {
        match self.paddle_type {
            2 => {
                let lever = f64::from(self.flap + self.swl);
                f64::from(self.x_centre)
                    + 0.5 * (1.0 + (z - f64::from(self.swl)) / lever) * f64::from(self.stroke)
            }
            3 => f64::from(self.x_start_3),
            _ => f64::from(self.x_centre),
        }
    }
}

/// Wavemaker particles: repulsive, one column with the left-wall pointer convention; DBC, an
/// inner column above ZZmin and an outer column half a spacing toward the fluid.
pub(crate) fn wavemaker(b: &mut Builder, c: &Consts, shape: &PaddleShape, z: [f64; 2]) {
    let [dx, _, dz] = c.d;
    let (k0, k1) = (nint(z[0] / dz), nint(z[1] / dz));
    if c.bc == 1 {
        let pts: Vec<_> = (k0..=k1)
            .map(|k| {
                let zk = k as f64 * dz;
                [shape.x_at(zk), 0.0, zk]
            })
            .collect();
        run(b, &pts, Pointers::Reverse);
    } else {
        for k in k0..=k1 {
            let zk = k as f64 * dz;
            let x = shape.x_at(zk);
            if zk > z[0] {
                b.boundary([x, 0.0, zk]);
            }
            if k < k1 {
                b.boundary([x + 0.5 * dx, 0.0, (k as f64 + 0.5) * dz]);
            }
        }
    }
}

/// Gate particles: `(X, k dz)` and `(X + ½dx, (k + ½)dz)` interleaved, the outer one only
/// below the top (checked against the case 2 IPART). In 3D each y line of the gate.
pub(crate) fn gate(b: &mut Builder, c: &Consts, x: f64, y: [f64; 2], z: [f64; 2]) {
    let [dx, dy, dz] = c.d;
    let (k0, k1) = (nint(z[0] / dz), nint(z[1] / dz));
    let (j0, j1) = if c.dim == Dim::Three {
        (nint(y[0] / dy), nint(y[1] / dy))
    } else {
        (0, 0)
    };
    for j in j0..=j1 {
        let yj = j as f64 * dy;
        for k in k0..=k1 {
            b.boundary([x, yj, k as f64 * dz]);
            if k < k1 {
                b.boundary([x + 0.5 * dx, yj + 0.5 * dy, (k as f64 + 0.5) * dz]);
            }
        }
    }
}

/// A floating square (2D): one layer per side, left (upward), top, right (downward), bottom,
/// corners duplicated, positions accumulated in REAL(4) steps from the bottom-left corner
/// (the case 6 IPART shows the single-precision drift), rotated by the body angle about the
/// centre of gravity; particle velocities U − Ω(z − z_c), W + Ω(x − x_c).
pub(crate) struct Square {
    pub corner: [f32; 2],
    pub dims: [f32; 2],
    pub centre: [f32; 2],
    pub velocity: [f32; 2],
    pub angle_deg: f32,
    pub omega: f32,
}

pub(crate) fn floating_square(b: &mut Builder, c: &Consts, s: &Square) {
    let (dx, dz) = (c.d[0] as f32, c.d[2] as f32);
    let nx = nint(f64::from(s.dims[0]) / c.d[0]);
    let nz = nint(f64::from(s.dims[1]) / c.d[2]);
    let mut pts: Vec<[f32; 2]> = Vec::new();
    let (mut x, mut z) = (s.corner[0], s.corner[1]);
    for k in 0..=nz {
        pts.push([x, z]);
        if k < nz {
            z += dz;
        }
    }
    for i in 0..=nx {
        pts.push([x, z]);
        if i < nx {
            x += dx;
        }
    }
    for k in 0..=nz {
        pts.push([x, z]);
        if k < nz {
            z -= dz;
        }
    }
    for i in 0..=nx {
        pts.push([x, z]);
        if i < nx {
            x -= dx;
        }
    }
    let a = (f64::from(s.angle_deg)).to_radians();
    let (sa, ca) = (a.sin() as f32, a.cos() as f32);
    let side = (nz + 1) as usize;
    let top = (nx + 1) as usize;
    let mut start = 0;
    for len in [side, top, side, top] {
        let mut run_pts = Vec::with_capacity(len);
        let mut vels = Vec::with_capacity(len);
        for p in &pts[start..start + len] {
            let (rx, rz) = (p[0] - s.centre[0], p[1] - s.centre[1]);
            let (x, z) = if s.angle_deg == 0.0 {
                (p[0], p[1])
            } else {
                (
                    s.centre[0] + rx * ca - rz * sa,
                    s.centre[1] + rx * sa + rz * ca,
                )
            };
            let u = s.velocity[0] - s.omega * (z - s.centre[1]);
            let w = s.velocity[1] + s.omega * (x - s.centre[0]);
            run_pts.push([f64::from(x), 0.0, f64::from(z)]);
            vels.push([f64::from(u), 0.0, f64::from(w)]);
        }
        let first = b.len();
        run(b, &run_pts, Pointers::Forward);
        for (k, v) in vels.into_iter().enumerate() {
            b.vel[first + k] = v;
        }
        start += len;
    }
}

/// A trapezoid obstacle (2D): its seaward face, flat top and landward face, each a run of
/// boundary particles on the x grid between the snapped corner abscissae (corners
/// duplicated). The face slopes are REAL(4) quotients of the REAL(4) corner coordinates; the
/// top height is the seaward face's last height rounded to REAL(4); the landward face starts
/// from that height at the REAL(4) top-end abscissa (all checked digit for digit against the
/// case 7 IPART). DBC adds a second layer offset by (+½dx, +½dz) (`docs/generator.md §6`,
/// inferred: no fixture).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Trapezoid {
    /// x of the four corners (start, top start, top end, end) as snapped grid indices.
    pub i: [i64; 4],
    pub xs: f32,
    pub zs: f32,
    pub s1: f32,
    pub ztop: f32,
    pub xf: f32,
    pub s2: f32,
    pub dx: f64,
}

impl Trapezoid {
    pub fn new(points: &[[f64; 2]; 4], dx: f64) -> Self {
        let p: Vec<[f32; 2]> = points.iter().map(|q| [q[0] as f32, q[1] as f32]).collect();
        let i = [
            nint(f64::from(p[0][0]) / dx),
            nint(f64::from(p[1][0]) / dx),
            nint(f64::from(p[2][0]) / dx),
            nint(f64::from(p[3][0]) / dx),
        ];
        let s1 = (p[1][1] - p[0][1]) / (p[1][0] - p[0][0]);
        let s2 = (p[3][1] - p[2][1]) / (p[3][0] - p[2][0]);
        let (xs, zs) = (p[0][0], p[0][1]);
        let ztop = (f64::from(zs) + (i[1] as f64 * dx - f64::from(xs)) * f64::from(s1)) as f32;
        Self {
            i,
            xs,
            zs,
            s1,
            ztop,
            xf: p[2][0],
            s2,
            dx,
        }
    }

    /// Surface height on the seaward face at x.
    pub fn z1(&self, x: f64) -> f64 {
        f64::from(self.zs) + (x - f64::from(self.xs)) * f64::from(self.s1)
    }

    /// Surface height on the landward face at x.
    pub fn z2(&self, x: f64) -> f64 {
        f64::from(self.ztop) + (x - f64::from(self.xf)) * f64::from(self.s2)
    }

    /// The surface height at x and whether x is on the far (landward) face (None outside).
    pub fn surface(&self, x: f64) -> Option<(f64, bool)> {
        let dx = self.dx;
        let [a, b, c, d] = self.i.map(|i| i as f64 * dx);
        if x < a || x > d {
            None
        } else if x <= b {
            Some((self.z1(x), false))
        } else if x <= c {
            Some((f64::from(self.ztop), false))
        } else {
            Some((self.z2(x), true))
        }
    }
}

/// Places a trapezoid's particles.
pub(crate) fn trapezoid(b: &mut Builder, c: &Consts, t: &Trapezoid) {
    let dx = c.d[0];
    let faces: [Vec<[f64; 3]>; 3] = [
        (t.i[0]..=t.i[1])
            .map(|i| {
                let x = i as f64 * dx;
                [x, 0.0, t.z1(x)]
            })
            .collect(),
        (t.i[1]..=t.i[2])
            .map(|i| [i as f64 * dx, 0.0, f64::from(t.ztop)])
            .collect(),
        (t.i[2]..=t.i[3])
            .map(|i| {
                let x = i as f64 * dx;
                [x, 0.0, t.z2(x)]
            })
            .collect(),
    ];
    for f in &faces {
        run(b, f, Pointers::Forward);
    }
    if c.bc == 2 {
        for f in &faces {
            for p in f {
                b.boundary([p[0] + 0.5 * dx, 0.0, p[2] + 0.5 * c.d[2]]);
            }
        }
    }
}

/// The Raichlen sliding wedge (2D beach; `docs/generator.md §6`, geometry inferred —
/// no fixture): a right-angled block of length L and height H whose hypotenuse lies on the slope
/// and whose top is `top` above the still-water level. Particles on its vertical (seaward)
/// face at x = (int(xs/dxW) + 1)·dxW and on its top at z = (int(top/dzW) + 1)·dzW, on the
/// wedge's own spacing; DBC adds a second layer half a spacing inside the block.
///
/// The corner (x_face, z_top) ends the face. With repulsive walls the top is a run of its own
/// that starts at that corner too, so the corner exists twice, once per face with its own
/// normal, as at every corner of SPHysicsgen's repulsive walls (BOX walls and bottom, beach
/// slope and right wall, trapezoid faces, floating squares); with DBC a corner belongs to one
/// face only (as the BOX bottom's i = 1..N−1), so the top starts one spacing further on.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Wedge {
    /// Seaward face x (snapped).
    pub x_face: f64,
    /// Top z (snapped).
    pub z_top: f64,
    /// Landward end of the top (where it meets the slope).
    pub x_end: f64,
    /// Seaward face x before snapping.
    pub xs: f64,
}

/// The first top-face point of the wedge, in spacings from the vertical face: 0 (the shared
/// corner, repeated) with repulsive walls, 1 with DBC (see [`Wedge`]).
pub(crate) fn wedge_top_first(bc: i32) -> i64 {
    if bc == 1 {
        0
    } else {
        1
    }
}

/// Places the wedge's particles and returns its extent (for the fill exclusion).
#[allow(clippy::too_many_arguments)]
pub(crate) fn wedge(
    b: &mut Builder,
    c: &Consts,
    h_swl: f64,
    top_above_swl: f64,
    size: [f64; 3],
    dw: [f64; 3],
    slope_x0: f64,
    tan_beta: f64,
) -> Wedge {
    let top = h_swl + top_above_swl;
    let bottom = top - size[1];
    let xs = slope_x0 + bottom / tan_beta;
    let (dxw, dzw) = (dw[0], dw[2]);
    let x_face = ((xs / dxw) as i64 + 1) as f64 * dxw;
    let z_top = ((top / dzw) as i64 + 1) as f64 * dzw;
    let x_end = slope_x0 + z_top / tan_beta;
    let z_slope = (x_face - slope_x0) * tan_beta;
    let k0 = (z_slope / dzw) as i64 + 1;
    let k1 = nint(z_top / dzw);
    let face: Vec<[f64; 3]> = (k0..=k1).map(|k| [x_face, 0.0, k as f64 * dzw]).collect();
    let n_top = ((x_end - x_face) / dxw) as i64;
    let top_pts: Vec<[f64; 3]> = (wedge_top_first(c.bc)..=n_top)
        .map(|i| [x_face + i as f64 * dxw, 0.0, z_top])
        .collect();
    if c.bc == 1 {
        run(b, &face, Pointers::Forward);
        run(b, &top_pts, Pointers::Forward);
    } else {
        for p in face.iter().chain(&top_pts) {
            b.boundary(*p);
        }
        for p in &face {
            if p[2] - 0.5 * dzw > (p[0] + 0.5 * dxw - slope_x0) * tan_beta {
                b.boundary([p[0] + 0.5 * dxw, 0.0, p[2] - 0.5 * dzw]);
            }
        }
        for p in &top_pts {
            if z_top - 0.5 * dzw > (p[0] + 0.5 * dxw - slope_x0) * tan_beta {
                b.boundary([p[0] + 0.5 * dxw, 0.0, z_top - 0.5 * dzw]);
            }
        }
    }
    Wedge {
        x_face,
        z_top,
        x_end,
        xs,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::parse::ParseOptions;
    use crate::case::Case;

    fn case4() -> Case {
        let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/Case4.txt");
        let opts = ParseOptions {
            dim: Dim::Two,
            ..Default::default()
        };
        Case::read(&p, &opts).unwrap()
    }

    fn close(a: [f64; 2], b: [f64; 2]) -> bool {
        (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9
    }

    /// Test case 4 (repulsive walls, dx = 0.05, flat part 2.25, tan β = 0.5, SWL 3.0, top 0.3
    /// above it, H = 0.455, dxW = dzW = 0.04), from the formulas of docs/generator.md §6.6:
    /// the slope starts at (int(2.25/0.05) + 1)·0.05 = 2.30, so xs = 2.30 + (3.3 − 0.455)/0.5
    /// = 7.99; the face is at x = (int(7.99/0.04) + 1)·0.04 = 8.00 and the top at
    /// z = (int(3.3/0.04) + 1)·0.04 = 3.32. The face runs from the first level above the bed
    /// there ((int(2.85/0.04) + 1)·0.04 = 2.88) to the top, k = 72..=83 (12 particles); the top
    /// runs from the corner to the last point before the slope (x_end = 2.30 + 3.32/0.5 = 8.94),
    /// i = 0..=23 (24 particles), so the corner (8.00, 3.32) is there twice: index nbf + 12
    /// (end of the face, normal −x) and nbf + 13 (start of the top, normal +z).
    #[test]
    fn case4_wedge_has_the_corner_on_both_faces() {
        let g = crate::gen::generate(&case4()).unwrap();
        let (nbf, nb) = (g.indat.nbf as usize, g.indat.nb as usize);
        assert_eq!((g.indat.np, nb, nbf), (6608, 317, 281));
        assert_eq!(g.floating.nbfm, 317);
        let t = &g.particles;
        let at = |i: usize| [t.x[i - 1], t.z[i - 1]];
        let mut want = Vec::new();
        for k in 72..=83 {
            want.push([8.0, k as f64 * 0.04]);
        }
        for i in 0..=23 {
            want.push([8.0 + i as f64 * 0.04, 3.32]);
        }
        assert_eq!(nb - nbf, want.len());
        for (q, w) in want.iter().enumerate() {
            let i = nbf + 1 + q;
            assert!(close(at(i), *w), "particle {i}: {:?} vs {w:?}", at(i));
        }
        assert!(close(at(nbf + 12), [8.0, 3.32]) && close(at(nbf + 13), [8.0, 3.32]));
        let wp = g.wedge_positions.as_ref().unwrap();
        assert_eq!(wp.x.len(), 36);
        // Pointers: two runs, each ending on itself; the moving range nbf+1..nb starts and
        // ends on a self-pointer.
        let n = g.normals.as_ref().unwrap();
        let ptr = |i: usize| [n.pointers[4 * (i - 1) + 2], n.pointers[4 * (i - 1) + 3]];
        let nrm = |i: usize| [n.vectors[2 * (i - 1)], n.vectors[2 * (i - 1) + 1]];
        for i in nbf + 1..=nb {
            let i = i as i64;
            let (lo, hi) = if i <= nbf as i64 + 12 {
                (nbf as i64 + 1, nbf as i64 + 12)
            } else {
                (nbf as i64 + 13, nb as i64)
            };
            assert_eq!(
                ptr(i as usize),
                [(i - 1).max(lo), (i + 1).min(hi)],
                "pointers of {i}"
            );
        }
        assert!(close(nrm(nbf + 12), [-1.0, 0.0]), "{:?}", nrm(nbf + 12));
        assert!(close(nrm(nbf + 13), [0.0, 1.0]), "{:?}", nrm(nbf + 13));
    }

    /// With DBC the wedge's corner stays on the face only: its inner layer (the first points
    /// placed) holds no point twice.
    #[test]
    fn dbc_wedge_corner_is_not_repeated() {
        let case = case4();
        let mut c = Consts::of(&case).unwrap();
        c.bc = 2;
        let mut b = Builder::default();
        let bed = 2.3;
        let w = wedge(
            &mut b,
            &c,
            3.0,
            0.3,
            [0.91, 0.455, 0.61],
            [0.04, 0.0, 0.04],
            bed,
            0.5,
        );
        assert!(close([w.x_face, w.z_top], [8.0, 3.32]));
        let inner = 12 + 23;
        for i in 0..inner {
            for j in 0..i {
                let (a, q) = (b.pos[i], b.pos[j]);
                assert!(!close([a[0], a[2]], [q[0], q[2]]), "{i} and {j} coincide");
            }
        }
        assert!(close([b.pos[11][0], b.pos[11][2]], [8.0, 3.32]));
        assert!(close([b.pos[12][0], b.pos[12][2]], [8.04, 3.32]));
    }
}
