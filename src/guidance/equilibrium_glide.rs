//! Walther's equilibrium glide (the thesis's Ref. 5, as Section II reports it): a maximum-L/D
//! glide begun above the altitude where the aerodynamic forces balance at a constant glide
//! angle drops into denser air and approaches that angle in an oscillation (the phugoid), and
//! range is best when the glide begins with as few oscillations as possible.
//!
//! This law flies that prescription. Until the path has steepened to the glide angle
//! theta_g the wing is at zero incidence (above the sensible atmosphere this is the ballistic
//! arc, and lower down no pull-up starts a phugoid); when theta reaches theta_g
//! (`glide_entered`) the angle is held as the constant-angle climb holds its own: the lift is
//! L = m (g cos(theta_g) - V^2 cos(theta_g)/(R + y)), the weight component normal to the path,
//! so dtheta/dt = 0 and the path is the straight glide whose forces are in equilibrium in the
//! normal direction. Where that needs more than alpha_max (air still too thin) the wing is
//! held at alpha_max and theta follows the equations of motion until it is back on theta_g
//! (`lift_limited`, `lift_recovered`). A phase entered already steeper than theta_g starts
//! in that limited state, pulling up. At maximum L/D the equilibrium glide angle is
//! theta_g = -atan(1/(L/D)max); the scenario states theta_g.

use super::{Flight, Mode, Switch, SwitchValue, ToMode, constant_flight_path_angle};
use crate::scenario::{Direction, event_names};

/// Within this of the glide angle, rad, the glide has begun.
const ON_ANGLE_RAD: f64 = 1e-9;

/// The approach: the wing at zero incidence.
const APPROACH: Mode = Mode::Fixed { alpha_rad: 0.0 };

/// Above the glide angle: the approach. On it: hold (or alpha_max where the wing cannot).
/// Below it: pull up at alpha_max (`lift_limited` at entry).
pub fn initial_mode(
    theta_rad: f64,
    alpha_max_rad: f64,
    flight: &Flight,
) -> (Mode, Option<&'static str>) {
    let gap = flight.flight_path_angle_rad - theta_rad;
    if gap > ON_ANGLE_RAD {
        (APPROACH, None)
    } else if gap < -ON_ANGLE_RAD {
        let pull_up = Mode::Fixed {
            alpha_rad: alpha_max_rad,
        };
        (pull_up, Some(event_names::LIFT_LIMITED))
    } else {
        constant_flight_path_angle::initial_mode(alpha_max_rad, flight)
    }
}

/// In the approach: watch theta reach the glide angle. Then: the constant-angle law's
/// switches.
pub fn switches(theta_rad: f64, alpha_max_rad: f64, mode: Mode) -> Vec<Switch> {
    if mode == APPROACH {
        return vec![Switch {
            value: SwitchValue::FlightPathAngle {
                target_rad: theta_rad,
            },
            direction: Direction::Falling,
            to: ToMode::PhaseLaw,
            event: event_names::GLIDE_ENTERED,
        }];
    }
    constant_flight_path_angle::switches(theta_rad, alpha_max_rad, mode)
}
