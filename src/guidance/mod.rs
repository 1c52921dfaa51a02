//! Guidance: how the vehicle is steered in each flight phase.
//!
//! Thesis Section II: the body flies at zero angle of attack, thrust along the flight path,
//! and lift is controlled by the wing incidence alpha_w (assumption 3), never beyond the
//! wing's alpha_max (assumption 4). A phase's law ([`GuidanceLaw`], from the scenario) is
//! flown as a sequence of [`Mode`]s: inside one mode the commanded incidence is a smooth
//! function of the state, and every change of mode is a located event ([`Switch`]), so the
//! integrator never steps across a kink of the law.
//!
//! - `vertical`, `ballistic`, `constant_incidence`: one mode, no switches.
//! - `constant_flight_path_angle` ([`constant_flight_path_angle`]): hold theta, or the wing at
//!   alpha_max when holding needs more.
//! - `max_lift_drag` ([`max_lift_drag`]): the incidence of maximum L/D, or alpha_max, or the
//!   incidence of the load-factor limit, whichever is smallest.
//! - `incidence_schedule`, `pitch_program` ([`schedule`]): an angle read from a table; one
//!   mode each, continuous (piecewise linear), the table's nodes are leg boundaries.
//! - `equilibrium_glide` ([`equilibrium_glide`]): zero lift until theta reaches the glide
//!   angle, then that angle held as the constant-angle climb holds its own.
//! - a phase's `pitch_over` ([`pitch_over`]): a finite turn at the phase's start, at a rate
//!   or a load factor, before the phase's own law.

pub mod constant_flight_path_angle;
pub mod equilibrium_glide;
mod flight;
pub mod max_lift_drag;
pub mod pitch_over;
pub mod schedule;

pub use flight::Flight;

use crate::scenario::{Direction, GuidanceLaw};

/// An incidence that no wing reaches, rad: what a mode commands where no incidence gives the
/// lift it asks for (no air). Larger than any alpha_max, so it never wins a `min`.
pub const UNREACHABLE_INCIDENCE_RAD: f64 = std::f64::consts::FRAC_PI_2;

/// One smooth piece of a guidance law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mode {
    /// theta = +/-90 deg held exactly; no lift.
    Vertical,
    /// The wing at a fixed incidence, rad (0: ballistic).
    Fixed { alpha_rad: f64 },
    /// Incidence solved so that dtheta/dt = 0: L = m (g cos theta - V^2 cos theta / (R + y)).
    HoldFlightPath,
    /// Incidence of maximum L/D at the current Mach number: sqrt(C_D0 / k') (Section V).
    MaxLiftDrag,
    /// Incidence for which L = n m g0 (n signed: negative lift turns the path down).
    LoadLimited { load_factor: f64 },
    /// Incidence solved so that dtheta/dt = `rate_rad_s` (signed): a finite pitch-over.
    TurnAtRate { rate_rad_s: f64 },
    /// The wing at the incidence the phase's schedule gives ([`Flight::scheduled_angle_rad`]).
    Scheduled,
    /// The body at the attitude the phase's pitch program gives: angle of attack =
    /// attitude - theta, thrust along the body axis.
    Attitude,
}

impl Mode {
    /// The incidence this mode commands at `flight`, rad.
    pub fn incidence(&self, flight: &Flight) -> f64 {
        match *self {
            Mode::Vertical => 0.0,
            Mode::Fixed { alpha_rad } => alpha_rad,
            Mode::HoldFlightPath => flight.incidence_for_lift(flight.lift_to_hold_path_n()),
            Mode::MaxLiftDrag if flight.dynamic_pressure_pa > 0.0 => (flight.aero)
                .alpha_for_max_lift_to_drag_unlimited()
                .map_or(UNREACHABLE_INCIDENCE_RAD, |a| {
                    a.min(UNREACHABLE_INCIDENCE_RAD)
                }),
            Mode::MaxLiftDrag => UNREACHABLE_INCIDENCE_RAD,
            Mode::LoadLimited { load_factor } => {
                flight.incidence_for_lift(load_factor * flight.mass_kg * flight.g0_m_s2)
            }
            Mode::TurnAtRate { rate_rad_s } => {
                flight.incidence_for_lift(flight.lift_for_turn_rate_n(rate_rad_s))
            }
            Mode::Scheduled => flight.scheduled_angle_rad,
            Mode::Attitude => flight.scheduled_angle_rad - flight.flight_path_angle_rad,
        }
    }

    /// Whether the incidence this mode commands can change along a leg (every mode but
    /// vertical flight and a fixed incidence).
    pub fn varies_incidence(&self) -> bool {
        !matches!(self, Mode::Vertical | Mode::Fixed { .. })
    }

    /// The turn rate this mode holds exactly, rad/s, if it holds one: its lift is then the
    /// one that gives that rate ([`Flight::lift_for_turn_rate_n`]), not the coefficients'.
    pub fn held_turn_rate(&self) -> Option<f64> {
        match *self {
            Mode::HoldFlightPath => Some(0.0),
            Mode::TurnAtRate { rate_rad_s } => Some(rate_rad_s),
            _ => None,
        }
    }

    /// The mode's name in messages and summaries.
    pub fn name(&self) -> &'static str {
        match self {
            Mode::Vertical => "vertical",
            Mode::Fixed { .. } => "fixed incidence",
            Mode::HoldFlightPath => "holding the flight path",
            Mode::MaxLiftDrag => "maximum L/D",
            Mode::LoadLimited { .. } => "load-factor limited",
            Mode::TurnAtRate { .. } => "pitching over",
            Mode::Scheduled => "scheduled incidence",
            Mode::Attitude => "pitch program",
        }
    }
}

/// What a switch watches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SwitchValue {
    /// incidence of `to` - incidence of `from`, rad.
    IncidenceGap { to: Mode, from: Mode },
    /// |incidence of `from`| - `limit_rad`.
    IncidenceOverLimit { from: Mode, limit_rad: f64 },
    /// theta - `target_rad`.
    FlightPathAngle { target_rad: f64 },
}

impl SwitchValue {
    pub fn value(&self, flight: &Flight) -> f64 {
        match *self {
            SwitchValue::IncidenceGap { to, from } => to.incidence(flight) - from.incidence(flight),
            SwitchValue::IncidenceOverLimit { from, limit_rad } => {
                from.incidence(flight).abs() - limit_rad
            }
            SwitchValue::FlightPathAngle { target_rad } => {
                flight.flight_path_angle_rad - target_rad
            }
        }
    }
}

/// A change of mode: when `value` crosses zero in `direction`, the law enters `to`, recorded
/// as the event `event`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Switch {
    pub value: SwitchValue,
    pub direction: Direction,
    pub to: ToMode,
    pub event: &'static str,
}

/// The mode a switch enters: fixed, the wing at alpha_max on the side the current mode's
/// incidence is on (known only at the switch), or the phase's own law after a pitch-over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ToMode {
    Mode(Mode),
    AlphaMaxOnSideOf { from: Mode, alpha_max_rad: f64 },
    PhaseLaw,
}

impl ToMode {
    /// The mode entered at `flight` in a phase flown under `law`, and the event of a limited
    /// start of that law (see [`initial_mode`]).
    pub fn resolve(&self, law: &GuidanceLaw, flight: &Flight) -> (Mode, Option<&'static str>) {
        match *self {
            ToMode::Mode(m) => (m, None),
            ToMode::AlphaMaxOnSideOf {
                from,
                alpha_max_rad,
            } => (alpha_max_on_side_of(from, alpha_max_rad, flight), None),
            ToMode::PhaseLaw => initial_mode(law, flight),
        }
    }
}

/// The wing at +/-`alpha_max_rad`, on the side of the incidence `from` commands at `flight`.
pub fn alpha_max_on_side_of(from: Mode, alpha_max_rad: f64, flight: &Flight) -> Mode {
    Mode::Fixed {
        alpha_rad: alpha_max_rad.copysign(from.incidence(flight)),
    }
}

/// The mode `law` starts a phase in at `flight`, and the event name if that start is itself
/// a limited state (a climb that cannot hold its angle from the start).
pub fn initial_mode(law: &GuidanceLaw, flight: &Flight) -> (Mode, Option<&'static str>) {
    match *law {
        GuidanceLaw::IncidenceSchedule(_) => (Mode::Scheduled, None),
        GuidanceLaw::PitchProgram(_) => (Mode::Attitude, None),
        GuidanceLaw::Vertical => (Mode::Vertical, None),
        GuidanceLaw::Ballistic => (Mode::Fixed { alpha_rad: 0.0 }, None),
        GuidanceLaw::ConstantIncidence { alpha_rad } => (Mode::Fixed { alpha_rad }, None),
        GuidanceLaw::ConstantFlightPathAngle { alpha_max_rad, .. } => {
            constant_flight_path_angle::initial_mode(alpha_max_rad, flight)
        }
        GuidanceLaw::MaxLiftDrag {
            alpha_max_rad,
            max_load_factor,
        } => max_lift_drag::initial_mode(alpha_max_rad, max_load_factor, flight),
        GuidanceLaw::EquilibriumGlide {
            theta_rad,
            alpha_max_rad,
        } => equilibrium_glide::initial_mode(theta_rad, alpha_max_rad, flight),
    }
}

/// The switches `law` watches while in `mode`.
pub fn switches(law: &GuidanceLaw, mode: Mode) -> Vec<Switch> {
    match *law {
        GuidanceLaw::Vertical
        | GuidanceLaw::Ballistic
        | GuidanceLaw::ConstantIncidence { .. }
        | GuidanceLaw::IncidenceSchedule(_)
        | GuidanceLaw::PitchProgram(_) => vec![],
        GuidanceLaw::ConstantFlightPathAngle {
            theta_rad,
            alpha_max_rad,
        } => constant_flight_path_angle::switches(theta_rad, alpha_max_rad, mode),
        GuidanceLaw::MaxLiftDrag {
            alpha_max_rad,
            max_load_factor,
        } => max_lift_drag::switches(alpha_max_rad, max_load_factor, mode),
        GuidanceLaw::EquilibriumGlide {
            theta_rad,
            alpha_max_rad,
        } => equilibrium_glide::switches(theta_rad, alpha_max_rad, mode),
    }
}
