//! The option codes of INDAT and of the rough-channel block, with their names: the one list
//! that the solver's configuration, the case grammar, `info`, `probe`, `tradeoff` and `stats`
//! all read (docs/formats.md §2 for the records, docs/case-files.md for the answers that set
//! them).
//!
//! Each option is an enum whose variants are the values SPHysics (or sphysics-rs, for the
//! rough-channel block) accepts; [`ALL`](Kernel::ALL) lists them with their integer codes and
//! names. Decoding is `from_code`; a code outside the list is `None`, which the caller turns
//! into a located error.

/// Defines one option enum: its variants with their codes and names, and the INDAT record it
/// is stored in.
macro_rules! option_codes {
    (
        $(#[$meta:meta])*
        $name:ident, $field:literal {
            $( $(#[$vmeta:meta])* $variant:ident = $code:literal, $label:literal; )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum $name {
            $( $(#[$vmeta])* $variant, )+
        }

        impl $name {
            /// Every value with its code and name, in the order SPHysics numbers them.
            pub const ALL: &'static [($name, i32, &'static str)] =
                &[$( ($name::$variant, $code, $label), )+];

            /// The accepted codes, in order.
            pub const CODES: &'static [i32] = &[$( $code, )+];

            /// The name of the record (the [`crate::io::indat::Indat`] field, or the
            /// rough-channel block's record) that stores this option.
            pub const FIELD: &'static str = $field;

            /// The value's integer code.
            pub fn code(self) -> i32 {
                match self {
                    $( $name::$variant => $code, )+
                }
            }

            /// The value's name, as `info` prints it.
            pub fn name(self) -> &'static str {
                match self {
                    $( $name::$variant => $label, )+
                }
            }

            /// The value of an integer code, `None` for a code the option does not have.
            pub fn from_code(code: i32) -> Option<Self> {
                match code {
                    $( $code => Some($name::$variant), )+
                    _ => None,
                }
            }

            /// The accepted codes as an error message lists them: "1, 2, 3 or 5".
            pub fn expected() -> String {
                list_codes(Self::CODES)
            }
        }
    };
}

/// "1, 2, 3 or 5".
pub fn list_codes(codes: &[i32]) -> String {
    let words: Vec<String> = codes.iter().map(i32::to_string).collect();
    match words.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

option_codes! {
    /// The smoothing kernel (docs/solver/kernels.md §1). SPHysics: `i_kernel`.
    Kernel, "i_kernel" {
        /// Gaussian, truncated at 2h.
        Gaussian = 1, "Gaussian";
        /// Quadratic.
        Quadratic = 2, "quadratic";
        /// Cubic spline.
        CubicSpline = 3, "cubic spline";
        /// Wendland quintic.
        Wendland = 5, "Wendland (quintic)";
    }
}

option_codes! {
    /// The time integrator (docs/solver/integrators.md §2–§5). SPHysics: `i_algorithm`.
    Algorithm, "i_algorithm" {
        /// Predictor–corrector.
        PredictorCorrector = 1, "predictor-corrector";
        /// Verlet.
        Verlet = 2, "Verlet";
        /// Symplectic.
        Symplectic = 3, "symplectic";
        /// Beeman.
        Beeman = 4, "Beeman";
    }
}

option_codes! {
    /// The density filter (docs/solver/filters.md). SPHysics: `i_densityFilter`.
    DensityFilter, "i_density_filter" {
        /// No filter.
        None = 0, "none";
        /// Zeroth-order Shepard filter.
        Shepard = 1, "Shepard";
        /// First-order moving-least-squares filter.
        Mls = 2, "MLS";
    }
}

option_codes! {
    /// The viscosity model (docs/solver/viscosity.md). SPHysics: `i_viscos` (4 is
    /// sphysics-rs's mixing-length SPS, docs/rough-channel.md §3).
    Viscosity, "i_viscos" {
        /// Monaghan's artificial viscosity.
        Artificial = 1, "artificial";
        /// Laminar (Lo & Shao).
        Laminar = 2, "laminar";
        /// Laminar + sub-particle-scale (Smagorinsky) stress.
        LaminarSps = 3, "laminar + SPS";
        /// Laminar + SPS with the direction-dependent mixing lengths of Gabreil et al.
        MixingLengthSps = 4, "laminar + mixing-length SPS";
    }
}

option_codes! {
    /// The boundary treatment (docs/solver/boundaries.md). SPHysics: `iBC`.
    Boundary, "i_bc" {
        /// Repulsive-force walls (Monaghan & Kos).
        Repulsive = 1, "repulsive (Monaghan)";
        /// Dynamic boundary particles (Dalrymple).
        Dynamic = 2, "dynamic (Dalrymple)";
    }
}

option_codes! {
    /// The initial lattice. SPHysics: `lattice`.
    Lattice, "lattice" {
        /// Simple cubic.
        Sc = 1, "SC";
        /// Body-centred cubic.
        Bcc = 2, "BCC";
    }
}

option_codes! {
    /// The equation of state (docs/solver/eos.md). SPHysics: `i_EoS`.
    Eos, "i_eos" {
        /// Tait.
        Tait = 1, "Tait";
        /// Ideal gas.
        IdealGas = 2, "ideal gas";
        /// Morris.
        Morris = 3, "Morris";
    }
}

option_codes! {
    /// How a run starts and whether it checkpoints (docs/formats.md §5). SPHysics:
    /// `i_restartRun`.
    RestartMode, "i_restart_run" {
        /// A new run.
        New = 0, "new run";
        /// A restart from RESTART.
        Restart = 1, "restart";
        /// A new run that writes checkpoints.
        NewCheckpointed = 2, "new run with checkpointing";
        /// A restart that writes checkpoints.
        RestartCheckpointed = 3, "restart with checkpointing";
    }
}

option_codes! {
    /// The kernel correction (docs/solver/kernel-correction.md). SPHysics:
    /// `i_kernelcorrection`.
    KernelCorrection, "i_kernel_correction" {
        /// None.
        None = 0, "none";
        /// Kernel correction (XSPH normalised by the Shepard sum).
        Kc = 1, "kernel correction";
        /// Kernel gradient correction.
        Kgc = 2, "kernel gradient correction";
    }
}

option_codes! {
    /// The Riemann solver (docs/solver/riemann.md). SPHysics: `iRiemannSolver`.
    RiemannSolver, "i_riemann_solver" {
        /// None: the standard SPH formulation.
        None = 0, "none";
        /// Conservative (Vila).
        Conservative = 1, "conservative (Vila)";
        /// Non-conservative (Parshikov).
        NonConservative = 2, "non-conservative (Parshikov)";
    }
}

option_codes! {
    /// How the three mixing lengths follow from the boundary distances (docs/rough-channel.md
    /// §3.2). Rough-channel block: `mixing` (0 = no mixing length).
    #[derive(Default)]
    MixingVariant, "mixing" {
        /// l_x = l_lat = κ F_s m, l_vert = κ F_s √(d_b m), m = min(d_b, d_w).
        #[default]
        Directional = 1, "directional";
        /// A1: every length κ F_s m.
        Isotropic = 2, "isotropic (A1)";
        /// A2: the directional lengths scaled by the Nezu–Nakagawa intensity ratios.
        Anisotropic = 3, "anisotropic (A2)";
        /// A3: κ z √(1 − z/H) in every direction (no side-wall damping).
        BedOnly = 4, "bed only (A3)";
    }
}

option_codes! {
    /// How the roughness drag is applied (docs/rough-channel.md §4.2). Rough-channel block:
    /// `drag`.
    #[derive(Default)]
    DragVariant, "drag" {
        /// Layer-uniform drag on the wall-parallel velocity, bed and wall split by the
        /// division lines.
        #[default]
        Layer = 0, "layer";
        /// B1: |u| is the full speed.
        FullSpeed = 1, "full speed (B1)";
        /// B2: only inside the sphere outlines of the hexagonal top layer.
        Resolved = 2, "resolved spheres (B2)";
        /// B3: the bed drag only.
        NoWall = 3, "no wall drag (B3)";
    }
}

option_codes! {
    /// Where the roughness drag's frontal-area density is sampled (docs/rough-channel.md
    /// §4.2). Rough-channel block: `sampling`.
    DragSampling, "sampling" {
        /// At the particle.
        Point = 0, "at the particle";
        /// Averaged over the particle's layer.
        Layer = 1, "layer average";
        /// The layer average, the first layer's drag at the cap's own velocity.
        CapProfile = 2, "layer average, first layer at the cap's velocity";
    }
}

option_codes! {
    /// How the density of the dynamic boundary particles evolves (docs/solver/boundaries.md
    /// §6). Rough-channel block: `wall_density`.
    WallDensity, "wall_density" {
        /// Continuity, clamped at ρ0 at every stage (SPHysics' DBC).
        Continuity = 0, "continuity (SPHysics)";
        /// The exact time integral of the continuity equation over the fluid neighbours'
        /// positions.
        Summation = 1, "summation over the fluid neighbours";
    }
}

option_codes! {
    /// How a shifted particle's velocity follows it (docs/solver/shifting.md §2).
    /// Rough-channel block: `shift_correction`.
    #[derive(Default)]
    ShiftCorrection, "shift_correction" {
        /// u_a += (∇u)_a δr_a: first order, not momentum-conserving.
        #[default]
        Taylor = 0, "Taylor";
        /// The antisymmetric exchange between fluid pairs: momentum-conserving.
        Pairwise = 1, "pairwise";
    }
}

/// The name of `code` for the option stored in record `field` (an INDAT field name such as
/// `i_kernel`, or a rough-channel record such as `drag`); "unknown code" for a code the option
/// does not have or a record that is not an option.
pub fn name_of(field: &str, code: i32) -> &'static str {
    fn find<T: Copy>(all: &[(T, i32, &'static str)], code: i32) -> Option<&'static str> {
        all.iter().find(|&&(_, c, _)| c == code).map(|&(_, _, n)| n)
    }
    let name = match field {
        Kernel::FIELD => find(Kernel::ALL, code),
        Algorithm::FIELD => find(Algorithm::ALL, code),
        DensityFilter::FIELD => find(DensityFilter::ALL, code),
        Viscosity::FIELD => find(Viscosity::ALL, code),
        Boundary::FIELD => find(Boundary::ALL, code),
        Lattice::FIELD => find(Lattice::ALL, code),
        Eos::FIELD => find(Eos::ALL, code),
        RestartMode::FIELD => find(RestartMode::ALL, code),
        KernelCorrection::FIELD => find(KernelCorrection::ALL, code),
        RiemannSolver::FIELD => find(RiemannSolver::ALL, code),
        MixingVariant::FIELD => find(MixingVariant::ALL, code),
        DragVariant::FIELD => find(DragVariant::ALL, code),
        DragSampling::FIELD => find(DragSampling::ALL, code),
        WallDensity::FIELD => find(WallDensity::ALL, code),
        ShiftCorrection::FIELD => find(ShiftCorrection::ALL, code),
        _ => None,
    };
    name.unwrap_or("unknown code")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_and_unknown_codes_are_none() {
        for &(k, c, n) in Kernel::ALL {
            assert_eq!(Kernel::from_code(c), Some(k));
            assert_eq!(k.code(), c);
            assert_eq!(k.name(), n);
        }
        assert_eq!(Kernel::from_code(4), None);
        assert_eq!(Kernel::expected(), "1, 2, 3 or 5");
        assert_eq!(DensityFilter::expected(), "0, 1 or 2");
        assert_eq!(name_of("i_kernel", 5), "Wendland (quintic)");
        assert_eq!(name_of("i_bc", 3), "unknown code");
        assert_eq!(name_of("np", 1), "unknown code");
        assert_eq!(list_codes(&[7]), "7");
    }
}
