//! Powered climb at a constant flight-path angle (thesis Section II, phase 2 of Fig. 2).
//!
//! The wing incidence is solved each instant so that dtheta/dt = 0, i.e. the lift is
//! L = m (g cos(theta) - V^2 cos(theta) / (R + y)) (the thesis's L'' = W cos(theta) on a
//! flat Earth). Where that needs more than alpha_max (assumption 4), the wing is held at
//! alpha_max and theta follows the equations of motion until it is back on the commanded
//! angle. Above the sensible atmosphere no incidence gives the lift, so the limited state is
//! the ballistic flight the thesis describes there ("if the rocket is above the atmosphere,
//! the trajectory is ballistic").
//!
//! Modes: `HoldFlightPath` -> (|alpha| reaches alpha_max: `lift_limited`) -> wing at
//! +/-alpha_max -> (theta back at the commanded angle: `lift_recovered`) -> `HoldFlightPath`.

use super::{Flight, Mode, Switch, SwitchValue, ToMode};
use crate::scenario::{Direction, event_names};

/// The events this law records.
pub const EVENTS: &[&str] = &[event_names::LIFT_LIMITED, event_names::LIFT_RECOVERED];

/// Hold the path if the wing can, else start at alpha_max (`lift_limited` at entry).
pub fn initial_mode(alpha_max_rad: f64, flight: &Flight) -> (Mode, Option<&'static str>) {
    let hold = Mode::HoldFlightPath;
    if hold.incidence(flight).abs() <= alpha_max_rad {
        (hold, None)
    } else {
        let limited = super::alpha_max_on_side_of(hold, alpha_max_rad, flight);
        (limited, Some(EVENTS[0]))
    }
}

fn limit(alpha_max_rad: f64) -> ToMode {
    ToMode::AlphaMaxOnSideOf {
        from: Mode::HoldFlightPath,
        alpha_max_rad,
    }
}

/// While holding: watch the needed incidence reach alpha_max. While limited: watch theta
/// come back to the commanded angle.
pub fn switches(theta_rad: f64, alpha_max_rad: f64, mode: Mode) -> Vec<Switch> {
    match mode {
        Mode::HoldFlightPath => vec![Switch {
            value: SwitchValue::IncidenceOverLimit {
                from: Mode::HoldFlightPath,
                limit_rad: alpha_max_rad,
            },
            direction: Direction::Rising,
            to: limit(alpha_max_rad),
            event: EVENTS[0],
        }],
        _ => vec![Switch {
            value: SwitchValue::FlightPathAngle {
                target_rad: theta_rad,
            },
            direction: Direction::Either,
            to: ToMode::Mode(Mode::HoldFlightPath),
            event: EVENTS[1],
        }],
    }
}
