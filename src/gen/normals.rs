//! Boundary normals for repulsive walls (iBC = 1): SPHysicsgen `normals_Calc_2D` and the
//! `NORMALS.init` file it writes (`docs/solver/boundaries.md §2`, `docs/generator.md §6`;
//! `docs/formats.md §2`).
//!
//! # The computation (reverse-engineered from the fixtures)
//!
//! For boundary particle k with pointers `prev = iBP_Pointer_Info(k,3)` and
//! `next = iBP_Pointer_Info(k,4)`, and the generator's REAL(8) positions `r`:
//!
//! 1. **Neighbours in REAL(4).** `b = REAL(4)(r_prev)`, `f = REAL(4)(r_next)`, `c = REAL(4)(r_k)`.
//! 2. **Ends mirror in REAL(8).** When k is its own i−1 pointer, `b = REAL(4)(2·r_k − r_next)`;
//!    when it is its own i+1 pointer, `f = REAL(4)(2·r_k − r_prev)`. The mirror point is formed
//!    from the REAL(8) positions and only then rounded.
//! 3. **Tangent in REAL(4).** `D = (f − c) + (c − b)` (d_f + d_b,
//!    `docs/solver/boundaries.md §2`), `|D| = sqrt(Dx·Dx + Dz·Dz)`, all in single precision.
//! 4. **Normal.** `xnb = −Dz/|D|`, `znb = Dx/|D|`: the tangent turned +90°, so the fluid lies to
//!    the left of the walk from i−1 to i+1. Each component is a REAL(4) division by |D|, not a
//!    multiplication by 1/|D|.
//!
//! # Fixture evidence (`../shared/fixtures/sphysics2d/Case{3,6,7}/gen`)
//!
//! * **Differences in REAL(4).** The noise on a straight slope, e.g. Case3 lines 385/386
//!   (−0.73872097E-01 and −0.73871359E-01), is about 7e-7. Only differences of REAL(4)
//!   positions near x ≈ 3.7 produce noise that large. Differences of the REAL(8) positions
//!   (rounded afterwards or not) match only 112 of Case3's 418 lines: the axis-aligned walls.
//! * **Length and division in REAL(4).** With REAL(4) differences, the rest of the computation
//!   must also be REAL(4). A REAL(8) |D| matches 331/418 lines of Case3. |D| and the division
//!   both in REAL(8) match 304/418. Multiplying by 1/|D| matches 373/418.
//! * **Mirror in REAL(8).** With the mirror formed in REAL(4) from REAL(4) positions, nine end
//!   lines come out wrong: Case3 387, 388 and 418; Case6 487 and 518; Case7 664, 687, 700 and
//!   717. E.g. Case3 line 387, the top of the slope, gives −0.73871359E-01 instead of
//!   −0.73872097E-01. The other end lines happen to agree either way. The REAL(8) mirror
//!   reproduces all of them.
//! * **Signs.** The bottoms print `-0.00000000E+00` for xnb: this is −(+0)/|D|. The right wall
//!   prints `0.00000000E+00` for znb (Dx = +0). The floating squares' faces follow the same rule.
//! * **Not separable.** `D = r_next − r_prev` in one subtraction gives the same bits as
//!   d_f + d_b on every fixture line: the neighbours are close enough that the partial
//!   differences are exact. We follow the d_f + d_b of `docs/solver/boundaries.md §2`.
//!
//! With the generator's exact REAL(8) inputs, every line of the three fixtures is reproduced
//! byte for byte. The unit tests below rebuild those inputs. The slope is
//! `z = (i − N₁)·dx·tan(β)`, with REAL(4) β and REAL(4) `tan`; `(i − N₁)·(dx·tan β)` fits as
//! well. The piston-flap paddle sums
//! `flap_length + SWL` in REAL(4). The trapezoid uses a REAL(4) face slope and a REAL(4) top
//! height.
//!
//! # 3D (no fixture exists)
//!
//! The guide's formula (`docs/generator.md §8`), with the same precision rules: `t` from the
//! i pointers and `s` from the j pointers, each normalised as above. Then `n = t × s` in
//! REAL(4), not renormalised: it is a unit vector (to rounding) only when t ⟂ s.
//!
//! # Default pointers (`docs/generator.md §6`)
//!
//! A particle whose i−1 and i+1 pointers are both 0 gets sequential pointers (k−1, k+1). The
//! exceptions are self-pointers at the ends of the fixed and the moving ranges: particles 1 and
//! nbf+1 point back to themselves, and particles nbf and nb point forward to themselves. We
//! write the resolved pointers to `NORMALS.init`; no fixture shows a default pointer.

use crate::io::normals::Normals;
use crate::io::Dim;

/// 0-based index of a 1-based pointer of particle `k` (0-based).
///
/// # Panics
///
/// If the pointer is outside 1..=n.
fn index(ptr: i64, n: usize, k: usize, which: &str) -> usize {
    assert!(
        ptr >= 1 && ptr as usize <= n,
        "boundary particle {}: {which} pointer {ptr} outside 1..={n}",
        k + 1
    );
    (ptr - 1) as usize
}

fn r4(x: [f64; 3]) -> [f32; 3] {
    x.map(|v| v as f32)
}

/// The REAL(4) neighbours (i−1, i+1) of particle `k`, each mirrored through `k` in REAL(8) when
/// the pointer is `k` itself.
fn neighbours(pos: &[[f64; 3]], k: usize, prev: i64, next: i64) -> ([f32; 3], [f32; 3]) {
    let n = pos.len();
    let p = index(prev, n, k, "i-1");
    let q = index(next, n, k, "i+1");
    let mirror = |o: usize| {
        let (c, r) = (pos[k], pos[o]);
        r4([2.0 * c[0] - r[0], 2.0 * c[1] - r[1], 2.0 * c[2] - r[2]])
    };
    let b = if p == k { mirror(q) } else { r4(pos[p]) };
    let f = if q == k { mirror(p) } else { r4(pos[q]) };
    (b, f)
}

/// D = (f − c) + (c − b) in REAL(4), as SPHysics forms it from the forward and backward steps.
fn span(b: [f32; 3], c: [f32; 3], f: [f32; 3]) -> [f32; 3] {
    [0, 1, 2].map(|a| (f[a] - c[a]) + (c[a] - b[a]))
}

/// The unit tangent D/|D| in REAL(4), with the terms summed in x, y, z order.
fn unit(d: [f32; 3]) -> [f32; 3] {
    let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    d.map(|v| v / l)
}

/// The 2D normals, SPHysicsgen `normals_Calc_2D` (`xnb`, `znb`): for every boundary particle,
/// the unit normal (x, z) of the tangent from its i−1 neighbour to its i+1 neighbour, turned
/// +90°. The values are REAL(4), returned as f64.
///
/// `pos` holds the generator's REAL(8) positions `[x, y, z]`; y is ignored. `prev` and `next`
/// hold the 1-based i−1 and i+1 pointers (`iBP_Pointer_Info(k,3..4)`); a pointer equal to the
/// particle itself means "mirror through me". The precision and operation order are described
/// in the module documentation.
///
/// # Panics
///
/// If the slices differ in length or a pointer is outside 1..=pos.len() (default pointers must
/// first be resolved with [`default_pointers`]).
pub(crate) fn normals_2d(pos: &[[f64; 3]], prev: &[i64], next: &[i64]) -> Vec<[f64; 2]> {
    assert!(prev.len() == pos.len() && next.len() == pos.len());
    (0..pos.len())
        .map(|k| {
            let (b, f) = neighbours(pos, k, prev[k], next[k]);
            let c = r4(pos[k]);
            let (b, c, f) = ([b[0], 0.0, b[2]], [c[0], 0.0, c[2]], [f[0], 0.0, f[2]]);
            let d = span(b, c, f);
            let l = (d[0] * d[0] + d[2] * d[2]).sqrt();
            [f64::from(-d[2] / l), f64::from(d[0] / l)]
        })
        .collect()
}

/// The 3D normals and tangents (`xnb ynb znb xtb ytb ztb xsb ysb zsb`), computed with the
/// guide's formula (`docs/generator.md §8`): `t = (r_{i+1} − r_{i−1})/|·|`,
/// `s = (r_{j+1} − r_{j−1})/|·|`, `n = t × s`. Returns `[n, t, s]` per particle, as REAL(4)
/// values in f64.
///
/// This follows the 2D precision rules: REAL(4) neighbours, self-pointers mirrored in REAL(8),
/// REAL(4) differences, lengths and products. n is not renormalised; it has unit length when
/// t ⟂ s. The orientation comes from the pointers: n points into the fluid when
/// (i−1 → i+1, j−1 → j+1, fluid side) is right-handed. Example: a bed walked in +x by i and in
/// +y by j has n = +z. No 3D fixture exists to confirm any of this.
///
/// # Panics
///
/// If the slices differ in length or a pointer is outside 1..=pos.len().
pub(crate) fn normals_3d(
    pos: &[[f64; 3]],
    i_prev: &[i64],
    i_next: &[i64],
    j_prev: &[i64],
    j_next: &[i64],
) -> Vec<[f64; 9]> {
    let n = pos.len();
    assert!([i_prev.len(), i_next.len(), j_prev.len(), j_next.len()]
        .iter()
        .all(|&l| l == n));
    (0..n)
        .map(|k| {
            let c = r4(pos[k]);
            let (bi, fi) = neighbours(pos, k, i_prev[k], i_next[k]);
            let (bj, fj) = neighbours(pos, k, j_prev[k], j_next[k]);
            let t = unit(span(bi, c, fi));
            let s = unit(span(bj, c, fj));
            let nv = [
                t[1] * s[2] - t[2] * s[1],
                t[2] * s[0] - t[0] * s[2],
                t[0] * s[1] - t[1] * s[0],
            ];
            let mut out = [0.0; 9];
            for (o, v) in out.iter_mut().zip(nv.iter().chain(&t).chain(&s)) {
                *o = f64::from(*v);
            }
            out
        })
        .collect()
}

/// Resolves default pointers (SPHysicsgen `normals_Calc_2D`, `docs/generator.md §6`). A
/// particle whose i−1 and i+1 pointers are both 0 gets k−1 and k+1, except at the ends of the
/// ranges 1..=nbf (fixed) and nbf+1..=nb (moving). There it gets self-pointers: i−1 = k at
/// k = 1 and k = nbf+1, and i+1 = k at k = nbf and k = nb. Other pointers are returned
/// unchanged. The pointers are 1-based and nb = `prev.len()`.
pub(crate) fn default_pointers(prev: &[i64], next: &[i64], nbf: usize) -> (Vec<i64>, Vec<i64>) {
    let nb = prev.len();
    let mut p = prev.to_vec();
    let mut q = next.to_vec();
    for k in 1..=nb {
        if prev[k - 1] == 0 && next[k - 1] == 0 {
            p[k - 1] = if k == 1 || k == nbf + 1 { k } else { k - 1 } as i64;
            q[k - 1] = if k == nbf || k == nb { k } else { k + 1 } as i64;
        }
    }
    (p, q)
}

/// The REAL(4) positions as stored in `BP_xz_Data` / `BP_xyz_Data`.
fn bp_positions(pos: &[[f64; 3]], dim: Dim) -> Vec<f64> {
    let axes: &[usize] = if dim == Dim::Two { &[0, 2] } else { &[0, 1, 2] };
    pos.iter()
        .flat_map(|x| axes.iter().map(move |&a| f64::from(x[a] as f32)))
        .collect()
}

/// The 2D `NORMALS.init`: for each of the boundary particles `pos`, its normal
/// ([`normals_2d`]), the pointers `[k, 0, i−1, i+1]` (`iBP_Pointer_Info`), and x, z as REAL(4)
/// (`BP_xz_Data`). Default (0, 0) pointers are resolved first with [`default_pointers`]; `nbf`
/// is the number of fixed boundary particles (INDAT record 28).
pub(crate) fn normals_file_2d(pos: &[[f64; 3]], prev: &[i64], next: &[i64], nbf: usize) -> Normals {
    let (prev, next) = default_pointers(prev, next, nbf);
    let vectors = normals_2d(pos, &prev, &next)
        .into_iter()
        .flatten()
        .collect();
    let pointers = (0..pos.len())
        .flat_map(|k| [k as i64 + 1, 0, prev[k], next[k]])
        .collect();
    Normals {
        dim: Dim::Two,
        vectors,
        pointers,
        positions: bp_positions(pos, Dim::Two),
    }
}

/// The 3D `NORMALS.init`: normal, tangent and second tangent ([`normals_3d`]), the pointers
/// `[k, 0, i−1, i+1, j−1, j+1]`, and x, y, z as REAL(4). The 2D default rule is applied to the
/// i pointers ([`default_pointers`]; inferred for 3D). The j pointers must be given.
///
/// # Panics
///
/// If a pointer (after the defaults) is outside 1..=pos.len().
pub(crate) fn normals_file_3d(
    pos: &[[f64; 3]],
    i_prev: &[i64],
    i_next: &[i64],
    j_prev: &[i64],
    j_next: &[i64],
    nbf: usize,
) -> Normals {
    let (i_prev, i_next) = default_pointers(i_prev, i_next, nbf);
    let vectors = normals_3d(pos, &i_prev, &i_next, j_prev, j_next)
        .into_iter()
        .flatten()
        .collect();
    let pointers = (0..pos.len())
        .flat_map(|k| [k as i64 + 1, 0, i_prev[k], i_next[k], j_prev[k], j_next[k]])
        .collect();
    Normals {
        dim: Dim::Three,
        vectors,
        pointers,
        positions: bp_positions(pos, Dim::Three),
    }
}

/// `NORMALS.init` from a pointer table laid out as `[i−1, i+1, j−1, j+1]` per boundary
/// particle (the generator's `Builder::ptr`; the j pointers are ignored in 2D). Dispatches to
/// [`normals_file_2d`] or [`normals_file_3d`]. `pos` and `ptr` hold the nb boundary particles;
/// `nbf` is the number of fixed ones.
pub(crate) fn normals_file(dim: Dim, pos: &[[f64; 3]], ptr: &[[i64; 4]], nbf: usize) -> Normals {
    let col = |c: usize| ptr.iter().map(|p| p[c]).collect::<Vec<i64>>();
    match dim {
        Dim::Two => normals_file_2d(pos, &col(0), &col(1), nbf),
        Dim::Three => normals_file_3d(pos, &col(0), &col(1), &col(2), &col(3), nbf),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fortran::fixed::e16_8;
    use crate::io::indat::Indat;
    use crate::io::part::Particles;
    use std::path::{Path, PathBuf};

    fn fixture(case: &str, file: &str) -> PathBuf {
        Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../shared/fixtures/sphysics2d"
        ))
        .join(case)
        .join("gen")
        .join(file)
    }

    /// β in radians as SPHysicsgen holds it: REAL(4)(β_deg·π/180) with π = 4·atan(1)
    /// (Case3.out prints `beta 7.39391297E-02`).
    fn beta(deg: f32) -> f32 {
        let pi = 4.0 * 1f64.atan();
        (f64::from(deg) * pi / 180.0) as f32
    }

    /// Beach repulsive walls: right wall k = k0..=l at x = N·dx, flat bed i = 0..n1 at z = 0,
    /// slope i = n1..=N at z = (i − n1)·dx·tan(β) with a REAL(4) tan.
    fn beach(dx: f64, n: i64, n1: i64, k0: i64, l: i64, beta_deg: f32) -> Vec<[f64; 3]> {
        let mut p = Vec::new();
        for k in k0..=l {
            p.push([n as f64 * dx, 0.0, k as f64 * dx]);
        }
        for i in 0..n1 {
            p.push([i as f64 * dx, 0.0, 0.0]);
        }
        let tb = f64::from(beta(beta_deg).tan());
        for i in n1..=n {
            p.push([i as f64 * dx, 0.0, (i - n1) as f64 * dx * tb]);
        }
        p
    }

    /// Piston-flap paddle, one column k = 0..=l: X_PaddleCentre + 0.5(1 + (z − SWL)/(flap + SWL))
    /// ·stroke, with REAL(4) parameters and `flap + SWL` summed in REAL(4).
    fn flap_paddle(p: &mut Vec<[f64; 3]>, dz: f64, l: i64, xc: f32, swl: f32, flap: f32, st: f32) {
        for k in 0..=l {
            let z = k as f64 * dz;
            let x = f64::from(xc)
                + 0.5 * (1.0 + (z - f64::from(swl)) / f64::from(flap + swl)) * f64::from(st);
            p.push([x, 0.0, z]);
        }
    }

    /// The generator's REAL(8) boundary positions for each fixture (checked against IPART).
    fn positions(case: &str) -> Vec<[f64; 3]> {
        match case {
            "Case3" => {
                let mut p = beach(0.01, 375, 101, 20, 30, 4.2364);
                flap_paddle(&mut p, 0.01, 30, 0.13, 0.15, 0.1344, 0.2422);
                p
            }
            "Case6" => {
                let mut p = beach(0.01, 475, 201, 20, 30, 4.2364);
                flap_paddle(&mut p, 0.01, 30, 0.23, 0.15, 0.1344, 0.2);
                // Three floating squares (BPs 519..=602), computed by the generator in REAL(4):
                // IPART prints them precisely enough to recover the REAL(4) values.
                let ip = Particles::read(&fixture(case, "IPART"), None).unwrap();
                for k in 518..602 {
                    p.push([f64::from(ip.x[k] as f32), 0.0, f64::from(ip.z[k] as f32)]);
                }
                p
            }
            "Case7" => {
                let dx = 0.02;
                let mut p = beach(dx, 650, 75, 29, 40, 2.8624);
                // Trapezoid (9.605, 0.40625) → (10.065, 0.6085) → (10.28, 0.6085) → (10.62,
                // 0.457), REAL(4) corners. Case7.out prints the first and last points to 17
                // digits (0.40405183191271576, 0.45480171762498528).
                let (xs, zs, xts, zts) = (9.605f32, 0.40625f32, 10.065f32, 0.6085f32);
                let (xtf, ztf, xf, zf) = (10.28f32, 0.6085f32, 10.62f32, 0.457f32);
                let m1 = f64::from((zts - zs) / (xts - xs));
                let m3 = f64::from((zf - ztf) / (xf - xtf));
                let face1 = |x: f64| f64::from(zs) + (x - f64::from(xs)) * m1;
                for i in 480..=503 {
                    let x = i as f64 * dx;
                    p.push([x, 0.0, face1(x)]);
                }
                let top = f64::from(face1(503.0 * dx) as f32);
                for i in 503..=514 {
                    p.push([i as f64 * dx, 0.0, top]);
                }
                for i in 514..=531 {
                    let x = i as f64 * dx;
                    p.push([x, 0.0, top + (x - f64::from(xtf)) * m3]);
                }
                // Prescribed-motion paddle at X_PaddleStart_3 (REAL(4)).
                for k in 0..=35 {
                    p.push([f64::from(0.129365f32), 0.0, k as f64 * dx]);
                }
                p
            }
            _ => unreachable!(),
        }
    }

    fn check_fixture(case: &str) {
        let path = fixture(case, "NORMALS.init");
        let want = std::fs::read_to_string(&path).unwrap();
        let file = Normals::parse(&path, &want).unwrap();
        let indat = Indat::read(&fixture(case, "INDAT")).unwrap();
        let nb = indat.nb as usize;
        let pos = positions(case);
        assert_eq!(pos.len(), nb);
        assert_eq!(file.len(), nb);

        // The rebuilt inputs agree with IPART's 8 digits.
        let ip = Particles::read(&fixture(case, "IPART"), None).unwrap();
        for (k, x) in pos.iter().enumerate() {
            assert_eq!(
                e16_8(x[0]),
                e16_8(ip.x[k]),
                "{case} IPART x, particle {}",
                k + 1
            );
            assert_eq!(
                e16_8(x[2]),
                e16_8(ip.z[k]),
                "{case} IPART z, particle {}",
                k + 1
            );
        }

        let prev: Vec<i64> = (0..nb).map(|k| file.pointers[4 * k + 2]).collect();
        let next: Vec<i64> = (0..nb).map(|k| file.pointers[4 * k + 3]).collect();
        let got = normals_file_2d(&pos, &prev, &next, indat.nbf as usize).to_text();
        let table: Vec<[i64; 4]> = (0..nb).map(|k| [prev[k], next[k], 0, 0]).collect();
        let via_table = normals_file(Dim::Two, &pos, &table, indat.nbf as usize).to_text();
        assert!(
            via_table == got,
            "{case}: normals_file and normals_file_2d disagree"
        );
        let bad: Vec<String> = got
            .lines()
            .zip(want.lines())
            .enumerate()
            .filter(|(_, (g, w))| g != w)
            .map(|(k, (g, w))| format!("line {}:\n  got  {g}\n  want {w}", k + 1))
            .collect();
        assert!(
            bad.is_empty(),
            "{case}: {} lines differ\n{}",
            bad.len(),
            bad.join("\n")
        );
        assert_eq!(got, want, "{case}: whole file");
    }

    #[test]
    fn case3_normals_match_fixture() {
        check_fixture("Case3");
    }

    #[test]
    fn case6_normals_match_fixture() {
        check_fixture("Case6");
    }

    #[test]
    fn case7_normals_match_fixture() {
        check_fixture("Case7");
    }

    /// Case3 line 387, the top of the slope (i+1 pointer = itself): the mirror point must be
    /// formed in REAL(8). Forming it in REAL(4) gives −0.73871359E-01 instead of the fixture's
    /// −0.73872097E-01.
    #[test]
    fn end_mirror_is_formed_in_double_precision() {
        let pos = positions("Case3");
        let (k, p) = (386, 385);
        let sub = [pos[p - 1], pos[p], pos[k]];
        let got = normals_2d(&sub, &[1, 1, 2], &[2, 3, 3]);
        assert_eq!(e16_8(got[2][0]), " -0.73872097E-01");
        assert_eq!(e16_8(got[2][1]), "  0.99726772E+00");
        let c = r4(sub[2]);
        let b = r4(sub[1]);
        let f = [2.0 * c[0] - b[0], 0.0, 2.0 * c[2] - b[2]];
        let d = span(b, c, f);
        let l = (d[0] * d[0] + d[2] * d[2]).sqrt();
        assert_eq!(e16_8(f64::from(-d[2] / l)), " -0.73871359E-01");
    }

    #[test]
    fn horizontal_and_vertical_walls_give_signed_zeros() {
        // Bottom walked in +x (fluid above): n = (-0, 1), as the fixtures print.
        let bed: Vec<[f64; 3]> = (0..3).map(|i| [i as f64 * 0.01, 0.0, 0.0]).collect();
        let n = normals_2d(&bed, &[1, 1, 2], &[2, 3, 3]);
        for v in &n {
            assert_eq!(v[0], 0.0);
            assert!(v[0].is_sign_negative());
            assert_eq!(v[1], 1.0);
        }
        // Right wall walked upwards (fluid to the left): n = (-1, +0).
        let wall: Vec<[f64; 3]> = (0..3).map(|k| [3.75, 0.0, k as f64 * 0.01]).collect();
        let n = normals_2d(&wall, &[1, 1, 2], &[2, 3, 3]);
        for v in &n {
            assert_eq!(v[0], -1.0);
            assert!(v[1] == 0.0 && v[1].is_sign_positive());
        }
        let text = normals_file_2d(&bed, &[1, 1, 2], &[2, 3, 3], 3).to_text();
        assert!(text.starts_with(" -0.00000000E+00   0.10000000E+01      1      0      1      2 "));
    }

    #[test]
    fn default_pointers_are_sequential_with_self_ends() {
        let (p, q) = default_pointers(&[0; 6], &[0; 6], 4);
        assert_eq!(p, vec![1, 1, 2, 3, 5, 5]);
        assert_eq!(q, vec![2, 3, 4, 4, 6, 6]);
        // Explicit pointers are kept; a single 0 is not a default.
        let (p, q) = default_pointers(&[2, 0, 0], &[2, 1, 0], 3);
        assert_eq!(p, vec![2, 0, 2]);
        assert_eq!(q, vec![2, 1, 3]);
        // All fixed (nbf = nb).
        let (p, q) = default_pointers(&[0; 3], &[0; 3], 3);
        assert_eq!((p, q), (vec![1, 1, 2], vec![2, 3, 3]));
    }

    #[test]
    fn default_pointers_in_the_file() {
        let pos: Vec<[f64; 3]> = (0..4).map(|i| [0.0, 0.0, 0.3 - i as f64 * 0.01]).collect();
        let nf = normals_file_2d(&pos, &[0; 4], &[0; 4], 4);
        assert_eq!(nf.pointers[..8], [1, 0, 1, 2, 2, 0, 1, 3]);
        assert_eq!(nf.pointers[12..], [4, 0, 3, 4]);
        // Walked downwards at x = 0 (a left wall): n = +x.
        assert_eq!(nf.vectors[..2], [1.0, 0.0]);
    }

    fn dot(a: &[f64], b: &[f64]) -> f64 {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }

    /// A 3×3 patch of points `at(a, b)`; i runs along a, j along b, ends self-pointed.
    fn patch(at: impl Fn(f64, f64) -> [f64; 3]) -> (Vec<[f64; 3]>, [Vec<i64>; 4]) {
        let mut pos = Vec::new();
        let mut ptr: [Vec<i64>; 4] = Default::default();
        for a in 0..3i64 {
            for b in 0..3i64 {
                pos.push(at(a as f64, b as f64));
                let id = |a: i64, b: i64| 1 + 3 * a.clamp(0, 2) + b.clamp(0, 2);
                ptr[0].push(id(a - 1, b));
                ptr[1].push(id(a + 1, b));
                ptr[2].push(id(a, b - 1));
                ptr[3].push(id(a, b + 1));
            }
        }
        (pos, ptr)
    }

    fn check_frame(pos: &[[f64; 3]], ptr: &[Vec<i64>; 4], want_n: [f64; 3]) {
        let l = dot(&want_n, &want_n).sqrt();
        let want_n = want_n.map(|c| c / l);
        let v = normals_3d(pos, &ptr[0], &ptr[1], &ptr[2], &ptr[3]);
        for f in &v {
            let (n, t, s) = (&f[0..3], &f[3..6], &f[6..9]);
            for u in [n, t, s] {
                assert!((dot(u, u) - 1.0).abs() < 1e-6, "not unit: {u:?}");
            }
            assert!(dot(n, t).abs() < 1e-6 && dot(n, s).abs() < 1e-6 && dot(t, s).abs() < 1e-6);
            assert!(dot(n, &want_n) > 0.999_999, "n = {n:?}, want {want_n:?}");
        }
    }

    #[test]
    fn flat_bed_3d_normal_points_up() {
        let (pos, ptr) = patch(|a, b| [0.1 + 0.02 * a, 0.3 + 0.02 * b, 0.0]);
        check_frame(&pos, &ptr, [0.0, 0.0, 1.0]);
        let v = normals_3d(&pos, &ptr[0], &ptr[1], &ptr[2], &ptr[3]);
        assert_eq!(v[4][..3], [0.0, 0.0, 1.0]);
        assert_eq!(v[4][3..6], [1.0, 0.0, 0.0]);
        assert_eq!(v[4][6..9], [0.0, 1.0, 0.0]);
    }

    #[test]
    fn vertical_wall_3d_normal_points_into_the_fluid() {
        // Left wall x = 0, fluid at x > 0: i along +y, j along +z gives n = y × z = +x.
        let (pos, ptr) = patch(|a, b| [0.0, 0.01 * a, 0.01 * b]);
        check_frame(&pos, &ptr, [1.0, 0.0, 0.0]);
        // Right wall x = 1, fluid at x < 0: i along +z, j along +y gives n = z × y = −x.
        let (pos, ptr) = patch(|a, b| [1.0, 0.01 * b, 0.01 * a]);
        check_frame(&pos, &ptr, [-1.0, 0.0, 0.0]);
    }

    #[test]
    fn sloped_bed_3d_matches_2d_normal() {
        // A slope in x only: the 3D normal's (x, z) equals the 2D normal bit for bit.
        let tb = f64::from(beta(4.2364).tan());
        let (pos, ptr) = patch(|a, b| [1.01 + 0.01 * a, 0.01 * b, a * 0.01 * tb]);
        check_frame(&pos, &ptr, [-0.0739, 0.0, 0.9973]);
        let v = normals_3d(&pos, &ptr[0], &ptr[1], &ptr[2], &ptr[3]);
        let two = normals_2d(&pos, &ptr[0], &ptr[1]);
        for (a, b) in v.iter().zip(&two) {
            assert_eq!([a[0], a[2]], *b);
        }
        let nf = normals_file_3d(&pos, &ptr[0], &ptr[1], &ptr[2], &ptr[3], 9);
        let table: Vec<[i64; 4]> = (0..9).map(|k| [0, 1, 2, 3].map(|c| ptr[c][k])).collect();
        assert_eq!(normals_file(Dim::Three, &pos, &table, 9), nf);
        let line = nf.to_text().lines().next().unwrap().to_string();
        assert_eq!(line.split_whitespace().count(), 18);
        assert_eq!(nf.pointers[..6], [1, 0, 1, 4, 1, 2]);
    }
}
