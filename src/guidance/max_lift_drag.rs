//! Glide at maximum lift-drag ratio (thesis Section II, phase 3 of Fig. 2).
//!
//! The wing is set at the incidence of maximum L/D for the current Mach number, Section V's
//! C_D0 = C_Di, alpha = sqrt(C_D0 / k') (the same function as `inspect max-ld`), limited by
//! the wing's alpha_max (assumption 4) and, when the scenario gives one, by a load factor
//! n = L / (m g0): the incidence flown is the smallest of the three candidates. Each
//! candidate is smooth in the state, so the law is continuous; the change of which one is
//! smallest is a located event (`alpha_limited`, `alpha_recovered`, `load_limited`,
//! `load_recovered`), never a silent clip inside a step. Subsonic the build-up has no
//! induced drag (Section IV), so maximum L/D is at alpha_max there.

use super::{Flight, Mode, Switch, SwitchValue, ToMode};
use crate::scenario::{Direction, event_names};

/// The events this law records (the last two only with a load-factor limit).
pub const EVENTS: &[&str] = &[
    event_names::ALPHA_LIMITED,
    event_names::ALPHA_RECOVERED,
    event_names::LOAD_LIMITED,
    event_names::LOAD_RECOVERED,
];

fn candidates(alpha_max_rad: f64, max_load_factor: Option<f64>) -> Vec<Mode> {
    let mut modes = vec![
        Mode::MaxLiftDrag,
        Mode::Fixed {
            alpha_rad: alpha_max_rad,
        },
    ];
    if let Some(load_factor) = max_load_factor {
        modes.push(Mode::LoadLimited { load_factor });
    }
    modes
}

/// The candidate with the smallest incidence (the first of equals), and its event if that
/// is a limit.
pub fn initial_mode(
    alpha_max_rad: f64,
    max_load_factor: Option<f64>,
    flight: &Flight,
) -> (Mode, Option<&'static str>) {
    let mut best = Mode::MaxLiftDrag;
    let mut smallest = best.incidence(flight);
    for m in candidates(alpha_max_rad, max_load_factor) {
        let alpha = m.incidence(flight);
        if alpha < smallest {
            (best, smallest) = (m, alpha);
        }
    }
    let event = (best != Mode::MaxLiftDrag).then(|| entered(Mode::MaxLiftDrag, best));
    (best, event)
}

/// The event of going from `from` to `to`.
fn entered(from: Mode, to: Mode) -> &'static str {
    match (from, to) {
        (_, Mode::Fixed { .. }) => EVENTS[0],
        (Mode::Fixed { .. }, _) if to == Mode::MaxLiftDrag => EVENTS[1],
        (_, Mode::LoadLimited { .. }) => EVENTS[2],
        _ => EVENTS[3],
    }
}

/// From the active candidate, watch every other one fall below it.
pub fn switches(alpha_max_rad: f64, max_load_factor: Option<f64>, mode: Mode) -> Vec<Switch> {
    candidates(alpha_max_rad, max_load_factor)
        .into_iter()
        .filter(|&other| other != mode)
        .map(|other| Switch {
            value: SwitchValue::IncidenceGap {
                to: other,
                from: mode,
            },
            direction: Direction::Falling,
            to: ToMode::Mode(other),
            event: entered(mode, other),
        })
        .collect()
}
