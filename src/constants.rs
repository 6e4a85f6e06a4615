//! SPHysics' fixed physical constants (docs/solver/overview.md §1): the values both the
//! generator and the solver take as given rather than reading them from a file.

/// Gravitational acceleration (m/s², REAL(4) as SPHysics stores it). The gravity vector is
/// (0, …, −g) unless a rough-channel block tilts it. SPHysics: `g` (`grx`, `grz`).
pub const G: f32 = 9.81;
