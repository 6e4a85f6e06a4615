//! The rough-channel model of Gabreil et al. (2022, Front. Mar. Sci. 9:935098) gathered in one
//! place (docs/rough-channel.md): a 3D open channel over a bed of spheres, with a
//! mixing-length SPS closure and a roughness drag.
//!
//! The feature spans the layers of the crate (docs/ARCHITECTURE.md §6), file by file:
//!
//! * the model, as pure functions below the solver: [`mixing`] (the direction-dependent
//!   mixing lengths the solver's mixing-length SPS viscosity uses), [`roughness`] (the sphere
//!   caps' frontal-area density and drag), [`column`](mod@column) (the model reduced to one column: its
//!   steady profile and bulk velocity, which the generator's developed start also uses);
//! * its parts of a run, attached to the solver's hooks and observers: [`drag`] (the drag
//!   body force after each force evaluation), [`balance`] (the FLUME_FORCES force balance);
//! * its post-processing above the solver: [`frame`] (a saved frame evaluated as the force
//!   pass does: stresses and force splits), [`stats`] (`sphysics stats`).
//!
//! SPHysics has none of it; a case without the rough-channel block in INDAT runs none of it.

pub mod balance;
pub mod column;
pub mod drag;
pub mod frame;
pub mod mixing;
pub mod roughness;
pub mod stats;
