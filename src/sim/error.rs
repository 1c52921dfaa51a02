//! Numerical failures, each naming scenario, phase, time and the full state.

use super::dynamics::State;
use super::record::Trajectory;
use crate::units::significant;
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub struct SimError {
    pub scenario: String,
    pub phase: String,
    pub time_s: f64,
    pub state: State,
    pub reason: String,
    /// The run up to the failure: every sample, event and phase recorded before the leg that
    /// failed (its own steps are lost with it), so a failed run still has a trajectory to
    /// write and plot.
    pub partial: Trajectory,
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = &self.state;
        write!(
            f,
            "scenario '{}', phase '{}', t = {:.9} s: {}\n  state: range {} m, altitude {} m, \
             velocity {} m/s, flight path angle {} deg, mass {} kg, impulse {} N s",
            self.scenario,
            self.phase,
            self.time_s,
            self.reason,
            significant(s.range_m, 10),
            significant(s.altitude_m, 10),
            significant(s.velocity_m_s, 10),
            significant(s.flight_path_angle_rad.to_degrees(), 10),
            significant(s.mass_kg, 10),
            significant(s.impulse_n_s, 10)
        )
    }
}

impl std::error::Error for SimError {}
