//! The crossing rule shared by the event watcher and the event locator.

use super::dynamics::StateVector;
use super::integrate::EventFunction;
use crate::scenario::Direction;

/// A watched value this close to zero at a step's start lies on its root.
pub const ON_ROOT: f64 = 1e-12;

/// How far along the derivative a start on a root is read, s.
const DEPARTURE_S: f64 = 1e-6;

/// `g(t, y)` as a step starts, or, when the start lies on the root (|g| <= [`ON_ROOT`]),
/// `g(t + e, y + e f)` with `f` the derivative there and e = 1 us: the side of zero the flight
/// departs towards. A leg that begins on the root of a function it watches (a mode entered
/// at its own switching value: the constant-theta climb starts lift-limited at exactly the
/// angle it must return to) then sees a return across zero inside its first step as a
/// crossing, where the signs of the step's ends alone (0, then the same side) would hide it.
/// A start that departs away from the triggering side is still not a crossing, as
/// [`crosses`] requires.
pub fn departing_value(
    event: &dyn EventFunction,
    (t, y): (f64, &StateVector),
    derivative: &mut dyn FnMut() -> StateVector,
) -> f64 {
    let g = event.value(t, y);
    if g.abs() > ON_ROOT {
        return g;
    }
    let ahead = event.value(t + DEPARTURE_S, &(y + derivative() * DEPARTURE_S));
    if ahead.is_finite() { ahead } else { g }
}

/// Whether the step from `before` to `after` (values of watched - threshold) is a crossing
/// in `direction`. A value exactly on the threshold at the step's start does not count, so a
/// phase that begins on its threshold (at rest on the ground, say) is not ended at once.
pub fn crosses(before: f64, after: f64, direction: Direction) -> bool {
    let rising = before < 0.0 && after >= 0.0;
    let falling = before > 0.0 && after <= 0.0;
    match direction {
        Direction::Rising => rising,
        Direction::Falling => falling,
        Direction::Either => rising || falling,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_rules() {
        assert!(crosses(1.0, -1.0, Direction::Falling));
        assert!(crosses(1.0, 0.0, Direction::Falling));
        assert!(!crosses(0.0, -1.0, Direction::Falling));
        assert!(!crosses(-1.0, 1.0, Direction::Falling));
        assert!(crosses(-1.0, 1.0, Direction::Either));
        assert!(crosses(-1.0, 0.0, Direction::Rising));
    }
}
