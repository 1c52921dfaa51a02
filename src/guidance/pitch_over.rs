//! A finite pitch-over: the what-if of thesis assumption 1 (Section II: the turn from the
//! vertical is instantaneous and costs no energy).
//!
//! A phase with `pitch_over` begins by turning its flight path by wing lift towards `to`,
//! either at a constant rate (the incidence solved each instant so that dtheta/dt = +/-rate:
//! L = m (V (dtheta/dt - V cos(theta)/(R + y)) + g cos(theta))) or at a constant load factor
//! (|L| = n m g0, towards `to`). Where the turn needs more than alpha_max (assumption 4) the
//! wing is held at alpha_max and the turn is slower (`lift_limited`, `lift_recovered`). When
//! theta reaches `to` (`pitch_over_end`, a located event) the phase's own law takes over, as
//! it would after an instantaneous `turn_to`. The range lost against the instantaneous turn
//! is what assumption 1 hides.

use super::{Flight, Mode, Switch, SwitchValue, ToMode};
use crate::scenario::{Direction, PitchOver, TurnRate, event_names};

/// The turning mode of `pitch_over` entered at flight-path angle `theta_rad`: signed
/// towards `to`.
pub fn turn_mode(pitch_over: &PitchOver, theta_rad: f64) -> Mode {
    let toward = (pitch_over.to_rad - theta_rad).signum();
    match pitch_over.how {
        TurnRate::Rate(rate) => Mode::TurnAtRate {
            rate_rad_s: rate * toward,
        },
        TurnRate::LoadFactor(n) => Mode::LoadLimited {
            load_factor: n * toward,
        },
    }
}

fn limit(turn: Mode, alpha_max_rad: f64) -> ToMode {
    ToMode::AlphaMaxOnSideOf {
        from: turn,
        alpha_max_rad,
    }
}

/// The turn if the wing can fly it at `flight`, else the wing at alpha_max
/// (`lift_limited` at entry).
pub fn initial_mode(
    pitch_over: &PitchOver,
    turn: Mode,
    flight: &Flight,
) -> (Mode, Option<&'static str>) {
    if turn.incidence(flight).abs() <= pitch_over.alpha_max_rad {
        return (turn, None);
    }
    let limited = super::alpha_max_on_side_of(turn, pitch_over.alpha_max_rad, flight);
    (limited, Some(event_names::LIFT_LIMITED))
}

/// In the turn (`mode` == `turn`) or at alpha_max: watch theta reach `to`, and the turn's
/// incidence cross alpha_max.
pub fn switches(pitch_over: &PitchOver, turn: Mode, mode: Mode) -> Vec<Switch> {
    let over_limit = SwitchValue::IncidenceOverLimit {
        from: turn,
        limit_rad: pitch_over.alpha_max_rad,
    };
    let limit_switch = if mode == turn {
        Switch {
            value: over_limit,
            direction: Direction::Rising,
            to: limit(turn, pitch_over.alpha_max_rad),
            event: event_names::LIFT_LIMITED,
        }
    } else {
        Switch {
            value: over_limit,
            direction: Direction::Falling,
            to: ToMode::Mode(turn),
            event: event_names::LIFT_RECOVERED,
        }
    };
    vec![
        Switch {
            value: SwitchValue::FlightPathAngle {
                target_rad: pitch_over.to_rad,
            },
            direction: Direction::Either,
            to: ToMode::PhaseLaw,
            event: event_names::PITCH_OVER_END,
        },
        limit_switch,
    ]
}
