//! The run's parameter files: INDAT (with the rough-channel block of a case that uses the
//! mixing-length SPS or the rough flume) and matlabin, from the answers and the particle
//! counts (`docs/generator.md §1`; `docs/formats.md §2`).

use super::{flume, Consts};
use crate::case::{Case, Geometry};
use crate::constants::G;
use crate::fortran::ld_write::Dialect;
use crate::io::indat::{ExtraRecord, Indat, RoughChannel};
use crate::io::matlabin::Matlabin;
use crate::io::Dim;

/// The rough-channel INDAT block of a case that uses the mixing-length SPS or the flume.
pub fn rough_channel(case: &Case) -> Option<RoughChannel> {
    let mixing = case.mixing.map_or(0, |m| m.variant);
    let kappa = case.mixing.map_or(crate::rough::mixing::KAPPA, |m| m.kappa);
    let g = f64::from(G);
    match &case.geometry {
        Geometry::Flume(f) => {
            let width = flume::FlumeLattice::of(f).width(f.dx);
            let theta = f.slope.atan();
            let r = f.roughness;
            Some(RoughChannel {
                gravity: [g * theta.sin(), 0.0, -g * theta.cos()],
                slope: f.slope,
                depth: f.l[2],
                width,
                mixing,
                kappa,
                diameter: r.map_or(0.0, |r| r.diameter),
                h_d: r.map_or(0.0, |r| r.h_d),
                c_d: r.map_or(0.0, |r| r.c_d),
                k: r.map_or(0.0, |r| {
                    if r.k > 0.0 {
                        r.k
                    } else {
                        crate::rough::roughness::Roughness::default_k(f.l[2], width)
                    }
                }),
                drag: r.map_or(0, |r| r.variant),
                datum: f.reference.datum,
                u_bulk: f.reference.u_bulk,
                u_star: f.reference.u_star,
                k_s: f.reference.k_s,
                sampling: r.map_or(0, |r| r.sampling),
                wall_density: case.wall_density,
                shift_a: case.shifting.map_or(0.0, |s| s.a),
                shift_cap: case.shifting.map_or(0.0, |s| s.cap),
                shift_correction: case.shifting.map_or(0, |s| s.correction),
            })
        }
        _ if mixing > 0 => Some(RoughChannel {
            gravity: [0.0, 0.0, -g],
            depth: case.h_swl,
            width: if case.dim == Dim::Three {
                case.geometry.extent().map_or(0.0, |l| l[1])
            } else {
                0.0
            },
            mixing,
            kappa,
            ..Default::default()
        }),
        _ => None,
    }
}

/// INDAT for `np` particles, `nb` of them boundaries, `nbf` of those fixed.
pub(super) fn make_indat(case: &Case, c: &Consts, np: usize, nb: usize, nbf: usize) -> Indat {
    let mut l = case.geometry.extent().unwrap_or_default();
    if let Geometry::Flume(f) = &case.geometry {
        let lat = flume::FlumeLattice::of(f);
        l = [
            lat.nx as f64 * f.dx,
            lat.width(f.dx),
            (lat.nz + 4) as f64 * f.dx,
        ];
    }
    let d = c.d;
    let h = (case.h_coefficient as f32 as f64 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
        as f32;
    let three = case.dim == Dim::Three;
    let periodic = match &case.geometry {
        Geometry::Box(b) => b.periodic,
        Geometry::Beach(b) => b.periodic,
        Geometry::Flume(_) => [1, 0, 0],
        Geometry::External => [0; 3],
    };
    Indat {
        i_kernel: case.kernel,
        i_algorithm: case.algorithm,
        i_density_filter: if case.riemann > 0 {
            0
        } else {
            case.density_filter
        },
        i_viscos: case.viscosity,
        i_bc: case.bc,
        i_periodic_x: periodic[0],
        i_periodic_y: periodic[1],
        i_periodic_z: periodic[2],
        lattice: case.lattice,
        i_eos: case.eos,
        h_swl: c.h_swl,
        b: c.b,
        gamma: c.gamma,
        coef: if case.eos == 2 {
            0.0
        } else {
            case.coef_sound as f32
        },
        eps: 0.5,
        rho0: c.rho0,
        viscos_val: case.viscos_val as f32,
        visc_wall: if case.bc == 2 {
            0.0
        } else {
            case.visc_wall as f32
        },
        vlx: l[0] as f32,
        vly: l[1] as f32,
        vlz: l[2] as f32,
        dx: d[0],
        dy: d[1],
        dz: d[2],
        h,
        np: np as i32,
        nb: nb as i32,
        nbf: nbf as i32,
        ivar_dt: case.ivar_dt,
        dt: case.dt as f32,
        tmax: case.tmax as f32,
        out: case.out as f32,
        trec_ini: case.trec_ini as f32,
        dtrec_det: case.dtrec_det as f32,
        t_sta_det: case.t_sta_det as f32,
        t_end_det: case.t_end_det as f32,
        i_restart_run: case.restart,
        cfl_number: case.cfl as f32,
        te0: case.te0 as f32,
        i_kernel_correction: case.kernel_correction,
        i_riemann_solver: case.riemann,
        i_tvd: case.itvd,
        beta_lim: case.beta_lim as f32,
        i_vort: case.vorticity,
        ndt_verlet_perform: if case.algorithm == 2 {
            case.ndt_verlet_perform
        } else {
            0
        },
        ndt_filter_perform: case.ndt_filter_perform,
        ndt_dbc_perform: if case.bc == 1 {
            0
        } else {
            case.ndt_dbc_perform
        },
        // SPHysicsgen_3D writes six more REAL(8) records; the real file holds 0, -1, 0, 0, 0,
        // 0 and the guide does not say what they are, so we write those values. The
        // rough-channel block follows when the case uses it.
        extra: {
            let mut e: Vec<ExtraRecord> = if three {
                [0.0, -1.0, 0.0, 0.0, 0.0, 0.0]
                    .iter()
                    .map(|&v| ExtraRecord {
                        value: v,
                        text: crate::fortran::ld_write::r8(v),
                    })
                    .collect()
            } else {
                Vec::new()
            };
            if let Some(r) = rough_channel(case) {
                e.extend(r.records());
            }
            e
        },
        dialect: if three {
            Dialect::Legacy
        } else {
            Dialect::Modern
        },
    }
}

/// matlabin for `np` particles, `nb` of them boundaries, `nbf` of those fixed.
pub(super) fn matlabin(
    case: &Case,
    np: usize,
    nb: usize,
    nbf: usize,
    dialect: Dialect,
) -> Matlabin {
    let extent = case.geometry.extent().unwrap_or_default();
    Matlabin {
        np: np as i32,
        vlx: extent[0] as f32,
        vly: extent[1] as f32,
        vlz: extent[2] as f32,
        out: case.out as f32,
        nb: nb as i32,
        nbf: nbf as i32,
        dialect,
    }
}
