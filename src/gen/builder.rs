//! Particle arrays under construction and the primitives every placement uses: single
//! particles, runs of repulsive-wall particles with their i−1, i+1 pointers, and (3D) planes
//! with four pointers.

use crate::io::part::Particles;
use crate::io::Dim;

/// Particle arrays under construction.
#[derive(Debug, Clone, Default)]
pub(crate) struct Builder {
    pub dim: Dim,
    pub pos: Vec<[f64; 3]>,
    pub vel: Vec<[f64; 3]>,
    pub rho: Vec<f32>,
    pub p: Vec<f32>,
    pub m: Vec<f32>,
    /// Repulsive-wall neighbour pointers (1-based i−1, i+1, and in 3D j−1, j+1; 0 =
    /// default).
    pub ptr: Vec<[i64; 4]>,
}

impl Builder {
    /// Adds a boundary particle with neighbour pointers.
    pub fn boundary_with(&mut self, x: [f64; 3], ptr: [i64; 2]) {
        self.boundary(x);
        *self.ptr.last_mut().expect("just pushed") = [ptr[0], ptr[1], 0, 0];
    }

    /// Adds a 3D boundary particle with its four neighbour pointers.
    pub fn boundary_with4(&mut self, x: [f64; 3], ptr: [i64; 4]) {
        self.boundary(x);
        *self.ptr.last_mut().expect("just pushed") = ptr;
    }

    /// NORMALS.init for the first `nb` particles (repulsive walls), from their positions and
    /// neighbour pointers.
    pub(super) fn normals(&self, nb: usize, nbf: usize) -> crate::io::normals::Normals {
        super::normals::normals_file(self.dim, &self.pos[..nb], &self.ptr[..nb], nbf)
    }

    /// Adds a boundary particle at rest (density and mass set later).
    pub fn boundary(&mut self, x: [f64; 3]) {
        self.ptr.push([0; 4]);
        self.pos.push(x);
        self.vel.push([0.0; 3]);
        self.rho.push(0.0);
        self.p.push(0.0);
        self.m.push(0.0);
    }

    /// Adds a fluid particle.
    pub fn fluid(&mut self, x: [f64; 3], v: [f64; 3], rho: f32, p: f32, m: f32) {
        self.ptr.push([0; 4]);
        self.pos.push(x);
        self.vel.push(v);
        self.rho.push(rho);
        self.p.push(p);
        self.m.push(m);
    }

    /// The number of particles placed so far.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// The particles in SPHysics index order, as IPART holds them.
    pub(super) fn into_particles(self) -> Particles {
        let mut t = Particles::new(self.dim);
        let three = self.dim == Dim::Three;
        for i in 0..self.pos.len() {
            t.x.push(self.pos[i][0]);
            t.z.push(self.pos[i][2]);
            t.u.push(self.vel[i][0]);
            t.w.push(self.vel[i][2]);
            if three {
                t.y.push(self.pos[i][1]);
                t.v.push(self.vel[i][1]);
            }
            t.rho.push(f64::from(self.rho[i]));
            t.p.push(f64::from(self.p[i]));
            t.m.push(f64::from(self.m[i]));
        }
        t
    }
}

/// How a run of repulsive wall particles points to its neighbours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Pointers {
    /// i−1 = previous index, i+1 = next index (right walls, bottoms, slopes).
    Forward,
    /// i−1 = next index, i+1 = previous index (left walls, paddles: normal +x).
    Reverse,
}

/// Adds a run of repulsive-wall particles with neighbour pointers.
pub(crate) fn run(b: &mut Builder, points: &[[f64; 3]], dir: Pointers) {
    let first = b.len() as i64 + 1;
    let last = first + points.len() as i64 - 1;
    for (k, &p) in points.iter().enumerate() {
        let idx = first + k as i64;
        let (lo, hi) = ((idx - 1).max(first), (idx + 1).min(last));
        let ptr = match dir {
            Pointers::Forward => [lo, hi],
            Pointers::Reverse => [hi, lo],
        };
        b.boundary_with(p, ptr);
    }
}

/// Adds a plane of `na × nb` points `at(a, b)` (b fastest) with pointers: i along a when
/// `t_is_a`, else along b; j along the other.
///
/// A 3D repulsive wall is such a plane: its particles point to their neighbours i−1, i+1 along
/// the first in-plane axis t and j−1, j+1 along the second s (themselves at the edges), in an
/// order that makes n = t × s point into the fluid (guide §2.x: NORMALS 3D).
pub(crate) fn plane(
    bld: &mut Builder,
    na: i64,
    nb: i64,
    t_is_a: bool,
    at: &dyn Fn(i64, i64) -> [f64; 3],
) {
    let base = bld.len() as i64 + 1;
    let idx = |a: i64, b: i64| base + a * nb + b;
    for a in 0..na {
        for b in 0..nb {
            let (am, ap) = (idx((a - 1).max(0), b), idx((a + 1).min(na - 1), b));
            let (bm, bp) = (idx(a, (b - 1).max(0)), idx(a, (b + 1).min(nb - 1)));
            let ptr = if t_is_a {
                [am, ap, bm, bp]
            } else {
                [bm, bp, am, ap]
            };
            bld.boundary_with4(at(a, b), ptr);
        }
    }
}
