//! What a leg watches: each function whose sign change stops the integrator, tagged with
//! what its crossing means.

use super::dynamics::{Dynamics, LENGTH_SCALE_M, StateVector};
use super::integrate::EventFunction;
use crate::guidance::{Switch, SwitchValue};
use crate::scenario::{Direction, EndCondition, Phase, Watched, event_names};
use std::f64::consts::FRAC_PI_2;

/// What a watched crossing means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    /// One of the phase's end conditions.
    End(EndCondition),
    /// The surface reached falling: the flight ends in any phase.
    Ground,
    /// A kink of the atmosphere's profile: a new leg starts, the phase goes on.
    Breakpoint,
    /// The guidance law changes mode.
    Switch(Switch),
    /// Something worth recording that changes nothing: the event's name.
    Notice(&'static str),
}

/// The value whose zero is the crossing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Probe {
    /// A watched quantity minus a threshold.
    Quantity { watched: Watched, value: f64 },
    /// A guidance switch function.
    Guidance(SwitchValue),
}

/// One watched function of one leg.
pub struct Watch<'a> {
    dynamics: &'a Dynamics<'a>,
    probe: Probe,
    direction: Direction,
    pub role: Role,
}

impl EventFunction for Watch<'_> {
    fn value(&self, t: f64, y: &StateVector) -> f64 {
        let s = self.dynamics.scaling.to_state(y);
        match self.probe {
            Probe::Quantity { watched, value } => {
                let observed = match watched {
                    Watched::Altitude => s.altitude_m,
                    Watched::Speed => s.velocity_m_s.abs(),
                    Watched::VerticalVelocity => s.velocity_m_s * s.flight_path_angle_rad.sin(),
                    Watched::FlightPathAngleMagnitude => s.flight_path_angle_rad.abs(),
                    Watched::Mach => {
                        let ambient = self.dynamics.air.ambient(s.altitude_m);
                        s.velocity_m_s.abs() / ambient.speed_of_sound_m_s
                    }
                };
                observed - value
            }
            Probe::Guidance(switch) => {
                let (flight, _) = self.dynamics.flight(t, &s);
                switch.value(&flight, self.dynamics.environment.aerodynamics)
            }
        }
    }
    fn direction(&self) -> Direction {
        self.direction
    }
    /// A bound of the leg's piece of the atmosphere is watched for excursions too: past it
    /// the leg evaluates its piece's continued formulas, so a step that crosses it and comes
    /// back must not go unseen.
    fn excursion_component(&self) -> Option<(usize, f64)> {
        match (self.role, self.probe) {
            (
                Role::Breakpoint,
                Probe::Quantity {
                    watched: Watched::Altitude,
                    value,
                },
            ) => Some((ALTITUDE_COMPONENT, value / LENGTH_SCALE_M)),
            _ => None,
        }
    }
    /// A bound of the leg's piece of the atmosphere, or any other breakpoint, is a change of
    /// formulas, not an event anyone reads: a state up to [`BREAKPOINT_SETTLE_S`] past it
    /// will do.
    fn settle_within_s(&self) -> Option<f64> {
        (self.role == Role::Breakpoint).then_some(BREAKPOINT_SETTLE_S)
    }
}

/// How far past a breakpoint the next leg may start, s. Over that time the leg flies the
/// previous piece's formulas continued (`atmosphere::Piece`): at 8 km/s and the largest jump
/// in slope of the profiles (6.5 K/km in temperature), the state moves by about 1e-12 of its
/// scale. Other events are located to 1e-10 s.
pub const BREAKPOINT_SETTLE_S: f64 = 1e-6;

/// The altitude's index in the scaled state vector ([`StateVector`]).
const ALTITUDE_COMPONENT: usize = 1;

/// Everything a leg of `phase` watches under `dynamics`: the phase's crossing conditions,
/// the ground (unless the phase ends on `impact` itself), a loop (theta past 90 deg, in a
/// phase that is not vertical), the guidance mode's `switches`, the Mach numbers at which
/// the phase's schedule has a kink and the bounds of the leg's piece of the atmosphere's
/// profile (the breakpoints it can cross first), in that order (the first of simultaneous crossings
/// wins).
pub fn watch_list<'a>(
    phase: &Phase,
    switches: &[Switch],
    dynamics: &'a Dynamics<'a>,
) -> Vec<Watch<'a>> {
    let quantity = |watched, value, direction, role| Watch {
        dynamics,
        probe: Probe::Quantity { watched, value },
        direction,
        role,
    };
    let mut list: Vec<Watch<'a>> = phase
        .ends
        .iter()
        .filter_map(|end| match *end {
            EndCondition::Crossing {
                watched,
                value,
                direction,
                ..
            } => Some(quantity(watched, value, direction, Role::End(*end))),
            _ => None,
        })
        .collect();
    if !phase.ends.contains(&EndCondition::IMPACT) {
        list.push(quantity(
            Watched::Altitude,
            0.0,
            Direction::Falling,
            Role::Ground,
        ));
    }
    if !phase.guidance.is_vertical() {
        list.push(quantity(
            Watched::FlightPathAngleMagnitude,
            FRAC_PI_2,
            Direction::Rising,
            Role::Notice(event_names::LOOPED),
        ));
    }
    list.extend(switches.iter().map(|s| Watch {
        dynamics,
        probe: Probe::Guidance(s.value),
        direction: s.direction,
        role: Role::Switch(*s),
    }));
    let mach_kinks = dynamics.schedule.map_or(&[][..], |p| {
        crate::guidance::schedule::mach_nodes(p.schedule)
    });
    list.extend(
        mach_kinks
            .iter()
            .map(|&mach| quantity(Watched::Mach, mach, Direction::Either, Role::Breakpoint)),
    );
    list.extend(dynamics.air.bounds().map(|altitude| {
        quantity(
            Watched::Altitude,
            altitude,
            Direction::Either,
            Role::Breakpoint,
        )
    }));
    list
}
