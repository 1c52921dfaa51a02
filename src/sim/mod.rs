//! The simulator: a scenario's phases flown as one ODE system with located events.
//!
//! Each phase is integrated in legs; a leg ends at the next known time (a segment burnout, a
//! time condition, the phase's guard) or just past a sign change of a watched event
//! function, which [`locate`] then pins to within 1e-10 s. The next leg or phase starts from
//! the state there (on the step's continuous extension, or one exact step from the step's
//! start: `solver.location`); the thrust law and guidance never change inside a leg, so the
//! right-hand side is smooth wherever the integrator steps.

pub mod continuous_extension;
pub mod dynamics;
mod error;
pub mod events;
pub mod integrate;
pub mod locate;
pub mod record;
mod run;
mod watch;

pub use dynamics::{Forces, State};
pub use error::SimError;
pub use integrate::SolverStats;
pub use record::{EventRecord, PhaseEnd, PhaseRecord, Sample, Trajectory};
pub use run::simulate;
