//! The checked scenario: what [`super::load`] returns once every field has been validated.
//! Everything is SI; nothing here can hold a state the simulator would have to re-check.

use super::EndCondition;
use super::{Check, Plot, Record};
use crate::aero::Aerodynamics;
use crate::atmosphere::AtmosphereModel;
use crate::earth::Earth;
use crate::geometry::Geometry;
use crate::propulsion::ThrustProgram;
use std::path::PathBuf;

#[derive(Debug, Clone)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    /// The scenario file this came from.
    pub file: PathBuf,
    pub vehicle: Vehicle,
    pub program: ThrustProgram,
    pub atmosphere: AtmosphereModel,
    pub earth: Earth,
    pub solver: SolverSettings,
    pub initial: InitialState,
    pub phases: Vec<Phase>,
    pub checks: Vec<Check>,
    /// Quantities reported without a reference.
    pub records: Vec<Record>,
    /// Plots the scenario declares beyond the standard ones.
    pub plots: Vec<Plot>,
    /// Time between the rows of `trajectory.csv`, s (`None`: a row per step and event).
    pub output_interval_s: Option<f64>,
}

#[derive(Debug, Clone)]
pub struct Vehicle {
    pub name: String,
    pub source: String,
    /// Gross (launch) mass: payload + structure + propellant + residual propellant, kg.
    pub launch_mass_kg: f64,
    pub payload_kg: f64,
    pub structure_kg: f64,
    /// The propellant the thrust program burns, kg.
    pub propellant_kg: f64,
    /// Propellant carried and never burnt (trapped in tanks and lines), kg: part of the
    /// mass after burnout.
    pub residual_propellant_kg: f64,
    pub diameter_m: f64,
    /// Largest wing incidence allowed, rad (Table I), when the vehicle has a wing.
    pub wing_alpha_max_rad: Option<f64>,
    /// Full Table I geometry, when the file gives the nose (needed by the build-up).
    pub geometry: Option<Geometry>,
    pub aerodynamics: Aerodynamics,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    Dop853,
    Dopri5,
}

impl Method {
    /// The scenario file's word for it (`solver: { method: ... }`).
    pub fn name(self) -> &'static str {
        match self {
            Method::Dop853 => "dop853",
            Method::Dopri5 => "dopri5",
        }
    }
}

/// How an event's state inside an accepted step is found (`solver: { location: ... }`;
/// `sim::locate`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// On DOP853's continuous extension of order 7 (three right-hand-side evaluations per
    /// located step), as scipy and Hairer's code locate events; Dopri5 takes exact steps.
    Interpolant,
    /// Every trial state one exact Runge-Kutta step from the step's start (about twelve
    /// evaluations each): the state at an event carries the step's own error only.
    ExactStep,
}

impl Location {
    /// The scenario file's word for it (`solver: { location: ... }`).
    pub fn name(self) -> &'static str {
        match self {
            Location::Interpolant => "interpolant",
            Location::ExactStep => "exact_step",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    pub method: Method,
    pub location: Location,
    pub rtol: f64,
    pub atol: f64,
    pub max_step_s: f64,
    pub max_steps: u32,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            method: Method::Dop853,
            location: Location::Interpolant,
            rtol: 1e-10,
            atol: 1e-10,
            max_step_s: 5.0,
            max_steps: 100_000,
        }
    }
}

/// State at launch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialState {
    pub altitude_m: f64,
    pub range_m: f64,
    pub velocity_m_s: f64,
    pub flight_path_angle_rad: f64,
}

/// How the vehicle is steered in a phase: the checked form of a phase's `guidance:`. The
/// laws themselves (what incidence each commands, when it changes mode) are in
/// [`crate::guidance`].
#[derive(Debug, Clone, PartialEq)]
pub enum GuidanceLaw {
    /// theta = +/-90 deg held exactly; V is the signed speed along the vertical.
    Vertical,
    /// Wing at zero incidence: no lift, theta turns under gravity alone.
    Ballistic,
    /// Wing held at a fixed incidence, rad.
    ConstantIncidence { alpha_rad: f64 },
    /// Wing incidence solved so that dtheta/dt = 0 (Section II, phase 2), limited by the
    /// wing's alpha_max (assumption 4).
    ConstantFlightPathAngle { theta_rad: f64, alpha_max_rad: f64 },
    /// Wing at the incidence of maximum L/D for the current Mach number (Section II, phase 3),
    /// limited by alpha_max and by a load factor L / (m g0).
    MaxLiftDrag {
        alpha_max_rad: f64,
        max_load_factor: Option<f64>,
    },
    /// Wing incidence read from a schedule (rad) against the time in the phase or the Mach
    /// number; body at zero angle of attack, thrust along the path.
    IncidenceSchedule(Schedule),
    /// Attitude (the thrust direction above the local horizontal, rad) read from a schedule:
    /// the thrust leaves the flight path and the angle of attack is attitude - theta.
    PitchProgram(Schedule),
    /// Walther's equilibrium glide: zero lift until theta falls to `theta_rad`, then that
    /// angle held as [`GuidanceLaw::ConstantFlightPathAngle`] holds its climb.
    EquilibriumGlide { theta_rad: f64, alpha_max_rad: f64 },
}

impl GuidanceLaw {
    /// Name as written in scenario files.
    pub fn name(&self) -> &'static str {
        match self {
            GuidanceLaw::Vertical => "vertical",
            GuidanceLaw::Ballistic => "ballistic",
            GuidanceLaw::ConstantIncidence { .. } => "constant_incidence",
            GuidanceLaw::ConstantFlightPathAngle { .. } => "constant_flight_path_angle",
            GuidanceLaw::MaxLiftDrag { .. } => "max_lift_drag",
            GuidanceLaw::IncidenceSchedule(_) => "incidence_schedule",
            GuidanceLaw::PitchProgram(_) => "pitch_program",
            GuidanceLaw::EquilibriumGlide { .. } => "equilibrium_glide",
        }
    }

    pub fn is_vertical(&self) -> bool {
        matches!(self, GuidanceLaw::Vertical)
    }

    /// The schedule the law reads, if it reads one.
    pub fn schedule(&self) -> Option<&Schedule> {
        match self {
            GuidanceLaw::IncidenceSchedule(s) | GuidanceLaw::PitchProgram(s) => Some(s),
            _ => None,
        }
    }
}

/// What a [`Schedule`] is tabulated against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScheduleAxis {
    /// Time since the phase began, s.
    Elapsed,
    /// Flight Mach number.
    Mach,
}

/// An angle tabulated against time in the phase or Mach number: piecewise linear between
/// the points (continuous, so no mode switch is needed inside a phase; the nodes are leg
/// boundaries so that no step straddles a kink), the end values held beyond the ends.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    pub axis: ScheduleAxis,
    /// Strictly increasing abscissae (s or Mach).
    pub at: Vec<f64>,
    /// The angle at each abscissa, rad.
    pub angle_rad: Vec<f64>,
}

impl Schedule {
    /// The scheduled angle at abscissa `x`, rad.
    pub fn angle_at(&self, x: f64) -> f64 {
        crate::numeric::interpolate(&self.at, &self.angle_rad, x)
    }

    /// The scheduled angle at abscissa `x` by the formula of the cell that holds `branch`
    /// (its line continued past the cell's nodes: [`crate::numeric::interpolate_in_cell`]),
    /// rad; [`Self::angle_at`] when `branch` = `x`.
    pub fn angle_in_cell(&self, x: f64, branch: f64) -> f64 {
        crate::numeric::interpolate_in_cell(&self.at, &self.angle_rad, x, branch)
    }
}

/// A finite pitch-over at a phase's start (the what-if of assumption 1): the path is turned
/// by wing lift from its entry angle to `to_rad`, then the phase's law takes over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchOver {
    /// The flight-path angle at which the turn ends, rad.
    pub to_rad: f64,
    pub how: TurnRate,
    /// The wing's largest incidence, rad (assumption 4): a turn that needs more is flown at
    /// alpha_max, slower.
    pub alpha_max_rad: f64,
}

/// How fast a [`PitchOver`] turns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TurnRate {
    /// |dtheta/dt|, rad/s.
    Rate(f64),
    /// The lift as a multiple of the surface weight, |L| = n m g0.
    LoadFactor(f64),
}

/// A staging event at a phase's start (checked: the stack holds more than it drops).
#[derive(Debug, Clone)]
pub struct Stage {
    /// Mass dropped, kg (> 0).
    pub jettison_kg: f64,
    /// The vehicle flown from here on, if it changes.
    pub vehicle: Option<Box<Vehicle>>,
    /// The thrust program from here on, its times counted from the phase's start.
    pub program: Option<ThrustProgram>,
}

#[derive(Debug, Clone)]
pub struct Phase {
    pub name: String,
    pub guidance: GuidanceLaw,
    /// Flight-path angle set at the phase's start, rad: an instantaneous turn without loss of
    /// speed (Section II, assumption 1).
    pub turn_to_rad: Option<f64>,
    /// A finite turn at the phase's start instead of `turn_to`'s instantaneous one.
    pub pitch_over: Option<PitchOver>,
    /// Staging at the phase's start.
    pub stage: Option<Stage>,
    /// The phase ends at the first of these.
    pub ends: Vec<EndCondition>,
    /// Guard on the phase's duration, s.
    pub time_limit_s: f64,
}
