//! Moving objects (docs/solver/moving-objects.md, docs/solver/floating-bodies.md): the gate,
//! the wavemaker paddles and the sliding wedge, prescribed, and the floating bodies, each a range of boundary particles with a motion, moved once per
//! step at its end with the step-start time (SPHysics' `movingObjects(1)`) through the
//! [`crate::solver::hooks::Hook`] of its type. Which objects a case has is read once, with the
//! run's configuration, from the files SPHysicsgen writes beside INDAT (`gate`, `wavemaker`,
//! `Tsunami_Landslide.txt`, `Floating_Bodies.txt`) and the motion files they name.
//! SPHysics: `movingObjects_2D`, `iopt_movingObject`.

pub mod floating;
pub mod gate;
pub mod paddle;
pub mod spec;
pub mod wedge;

pub use floating::Floating;
pub use gate::Gate;
pub use paddle::Paddle;
pub use wedge::Wedge;
