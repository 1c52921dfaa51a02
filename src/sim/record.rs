//! What a run produces: samples at each accepted step and event, the events, the phases.

use super::dynamics::{Dynamics, Forces, State, StateVector};
use super::integrate::SolverStats;
use crate::scenario::{EndCondition, QuantityName, event_names};

/// `angle` in (-pi, pi]: after a loop the integrated theta has gone round, the reported one
/// has not.
fn wrapped(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if angle > -PI && angle <= PI {
        return angle;
    }
    let turned = angle - TAU * (angle / TAU).round();
    if turned <= -PI { turned + TAU } else { turned }
}

/// The flight at one instant, as reported (speed >= 0; theta in (-180, 180] deg, -90 deg
/// when falling in a vertical phase).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub time_s: f64,
    /// Index of the phase in the scenario.
    pub phase: usize,
    pub state: State,
    pub forces: Forces,
}

impl Sample {
    /// Observe the integrated vector `y` at time `t` under `dynamics`.
    pub fn observe(time_s: f64, phase: usize, y: &StateVector, dynamics: &Dynamics<'_>) -> Self {
        Self::observe_with(time_s, phase, y, dynamics, None)
    }

    /// [`Self::observe`], with the forces at (`time_s`, `y`) when they are known already
    /// (the solver's evaluation at an accepted point, [`crate::sim::integrate::Leg::forces`]).
    pub fn observe_with(
        time_s: f64,
        phase: usize,
        y: &StateVector,
        dynamics: &Dynamics<'_>,
        known: Option<Forces>,
    ) -> Self {
        let raw = dynamics.scaling.to_state(y);
        let forces = known.unwrap_or_else(|| dynamics.forces(time_s, &raw));
        let mut state = raw;
        if state.velocity_m_s < 0.0 {
            state.velocity_m_s = -state.velocity_m_s;
            state.flight_path_angle_rad = -state.flight_path_angle_rad;
        }
        state.flight_path_angle_rad = wrapped(state.flight_path_angle_rad);
        Sample {
            time_s,
            phase,
            state,
            forces,
        }
    }

    /// Vertical velocity V sin(theta), m/s.
    pub fn vertical_velocity_m_s(&self) -> f64 {
        self.state.velocity_m_s * self.state.flight_path_angle_rad.sin()
    }

    /// The SI value of `quantity` in this sample.
    pub fn quantity(&self, quantity: QuantityName) -> f64 {
        use QuantityName::*;
        let s = &self.state;
        let f = &self.forces;
        match quantity {
            Time => self.time_s,
            Altitude => s.altitude_m,
            Range => s.range_m,
            Velocity => s.velocity_m_s,
            VerticalVelocity => self.vertical_velocity_m_s(),
            FlightPathAngle => s.flight_path_angle_rad,
            Mass => s.mass_kg,
            Mach => f.mach,
            DynamicPressure => f.dynamic_pressure_pa,
            Thrust => f.thrust_n,
            Drag => f.drag_n,
            Lift => f.lift_n,
            TotalImpulse => s.impulse_n_s,
        }
    }
}

/// An event: a phase end, a segment burnout, launch.
#[derive(Debug, Clone, PartialEq)]
pub struct EventRecord {
    /// Primary name, e.g. `apogee`, `boost.burnout`, `launch`.
    pub name: String,
    /// Other names a check may use for it, e.g. `coast.end`.
    pub aliases: Vec<String>,
    /// Name of the phase it happened in.
    pub phase: String,
    pub sample: Sample,
}

impl EventRecord {
    pub fn answers_to(&self, name: &str) -> bool {
        self.name == name || self.aliases.iter().any(|a| a == name)
    }
}

/// What ended a phase.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PhaseEnd {
    /// One of the phase's own `until` conditions.
    Condition(EndCondition),
    /// The vehicle reached the surface falling (the flight ends in any phase).
    Ground,
}

impl PhaseEnd {
    /// The event name it is recorded under.
    pub fn name(&self) -> &'static str {
        match self {
            PhaseEnd::Condition(c) => c.name(),
            PhaseEnd::Ground => event_names::IMPACT,
        }
    }

    /// True when the flight cannot go on: the vehicle is on the ground.
    pub fn is_impact(&self) -> bool {
        self.name() == event_names::IMPACT
    }
}

/// One flown phase.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseRecord {
    pub name: String,
    pub guidance: &'static str,
    pub start_s: f64,
    pub end_s: f64,
    /// What ended it.
    pub end_reason: PhaseEnd,
    /// Work of the integration proper.
    pub stats: SolverStats,
    /// Work spent locating events.
    pub event_location_stats: SolverStats,
}

/// A complete run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trajectory {
    pub samples: Vec<Sample>,
    pub events: Vec<EventRecord>,
    pub phases: Vec<PhaseRecord>,
    /// Things the user should know that did not stop the run (table ranges left, ...).
    pub warnings: Vec<String>,
    /// Interior extrema of the quantities the scenario's checks and records ask the maximum
    /// or minimum of, each located between two steps as a root of the quantity's time
    /// derivative (not stored as trajectory rows).
    pub extrema: Vec<Sample>,
    /// The rows of `output.interval`, when the scenario asks for them (one every interval of
    /// time since launch, from the integrator; see `sim::run::dense`).
    pub dense: Vec<Sample>,
}

/// The altitude's oscillation within a phase: its interior extrema (where the vertical
/// velocity changes sign between samples) and the largest swing between consecutive ones.
/// A maximum-L/D glide begun above its equilibrium altitude oscillates (the phugoid Walther
/// describes, thesis Section II, Ref. 5); this is how much.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Oscillation {
    pub extrema: usize,
    pub largest_swing_m: f64,
}

impl Trajectory {
    /// The altitude oscillation of phase `phase` (an index into the scenario's phases).
    pub fn altitude_oscillation(&self, phase: usize) -> Oscillation {
        let samples: Vec<&Sample> = self.samples.iter().filter(|s| s.phase == phase).collect();
        let mut extrema: Vec<f64> = Vec::new();
        for pair in samples.windows(2) {
            let (a, b) = (
                pair[0].vertical_velocity_m_s(),
                pair[1].vertical_velocity_m_s(),
            );
            if a != 0.0 && a.signum() != b.signum() {
                extrema.push(pair[1].state.altitude_m);
            }
        }
        let largest_swing_m = extrema
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .fold(0.0, f64::max);
        Oscillation {
            extrema: extrema.len(),
            largest_swing_m,
        }
    }

    /// Every event answering to `name`.
    pub fn events_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a EventRecord> {
        self.events.iter().filter(move |e| e.answers_to(name))
    }
}
