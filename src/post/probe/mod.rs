//! Numerical gauges: SPH interpolation of the fluid's velocity, pressure and density at fixed
//! points, and the free-surface elevation at horizontal positions, over every frame of a run.
//!
//! # Interpolation
//!
//! A gauge at **r** takes the Shepard-normalised kernel average over the fluid particles `j`
//! (only [`Kind::Fluid`](crate::io::kinds::Kind::Fluid); boundary and floating-body particles
//! are left out) within the kernel support 2h:
//!
//! ```text
//! f(r) = Σ_j f_j W(|r − r_j|, h) V_j / Σ_j W(|r − r_j|, h) V_j,    V_j = m_j / ρ_j
//! ```
//!
//! with the run's kernel (INDAT `i_kernel`) and smoothing length (INDAT `h`). The
//! normalisation makes it exact for a constant field and keeps it unbiased next to the free
//! surface and the walls, where the support is only partly filled. A gauge with no fluid
//! particle within 2h has no value. Particles with a non-finite position, or a volume that is
//! not finite and positive, are left out. The normalisation does not fade a value out: a
//! gauge just above the free surface (but within 2h of it) reports the average of the few
//! particles it reaches; [`Sample::neighbours`] and [`FluidIndex::fraction`] tell such gauges
//! apart.
//!
//! Neighbours are found on a uniform grid of cubic (2D: square) cells of side 2h, built once per
//! frame over the fluid particles: the cost is O(N + gauges · neighbours), not O(N · gauges).
//!
//! # Free-surface elevation
//!
//! The fluid fraction at **r** is the kernel sum of fluid volume `φ(r) = Σ_j V_j W(|r − r_j|)`:
//! about 1 inside the fluid, 0 more than 2h outside it and about ½ on a flat free surface. The
//! elevation η at a horizontal position (x, y) is the **highest z with φ ≥ ½** on the vertical
//! through it, found by scanning down in steps of h/10 from 2h above the highest fluid
//! particle near that vertical and refining the first crossing by bisection to 10⁻⁶ h. There is
//! none when φ stays below ½ all the way down (no fluid there, or only spray thinner than the
//! kernel). Scanning from above, a drop or a jet above the main free surface gives its own
//! top; next to a wall the fraction is lower (the wall particles are not fluid), so η reads low
//! within 2h of a wall.
//!
//! In 2D the y coordinate of a gauge is ignored and z is vertical.
//!
//! # Layout
//!
//! The gauges and their files, lines and planes are in `gauges`, the interpolation grid
//! ([`FluidIndex`], [`interpolate`]) in `grid`, the free-surface elevation in `surface` and
//! the run-level [`ProbeTable`] with its CSV and plots in `table`. Everything public is
//! re-exported here.

/// Runs `$body` with `$k` bound to the kernel of INDAT code `$id`, decoded with the option
/// list [`Kernel::from_code`](crate::io::options::Kernel::from_code); `None` for a code that
/// is not a kernel.
macro_rules! with_kernel {
    ($id:expr, $h:expr, $dim:expr, |$k:ident| $body:expr) => {
        match $crate::io::options::Kernel::from_code($id) {
            Some($crate::io::options::Kernel::Gaussian) => {
                let $k = <$crate::solver::kernel::Gaussian as $crate::solver::kernel::Kernel>::new(
                    $h, $dim,
                );
                Some($body)
            }
            Some($crate::io::options::Kernel::Quadratic) => {
                let $k = <$crate::solver::kernel::Quadratic as $crate::solver::kernel::Kernel>::new(
                    $h, $dim,
                );
                Some($body)
            }
            Some($crate::io::options::Kernel::CubicSpline) => {
                let $k =
                    <$crate::solver::kernel::CubicSpline as $crate::solver::kernel::Kernel>::new(
                        $h, $dim,
                    );
                Some($body)
            }
            Some($crate::io::options::Kernel::Wendland) => {
                let $k = <$crate::solver::kernel::Wendland as $crate::solver::kernel::Kernel>::new(
                    $h, $dim,
                );
                Some($body)
            }
            None => None,
        }
    };
}

mod gauges;
mod grid;
mod surface;
mod table;

pub use gauges::{line, parse_points, plane, read_points, Gauge};
pub use grid::{interpolate, interpolate_with, kernel_known, FluidIndex, Sample};
pub use surface::surface_elevation;
pub use table::{probe_run, ProbeRow, ProbeTable};
