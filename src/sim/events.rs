//! The crossing rule shared by the event watcher and the event locator.

use super::dynamics::StateVector;
use super::integrate::EventFunction;
use crate::scenario::Direction;

/// A watched value this close to zero at a step's start lies on its root.
pub const ON_ROOT: f64 = 1e-12;

/// How far along the derivative a start on a root is read, s.
pub const DEPARTURE_S: f64 = 1e-6;

/// `g`, the value g(t, y) as a step starts, or, when the start lies on the root (|g| <= [`ON_ROOT`]),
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
    g: f64,
    derivative: &mut dyn FnMut() -> StateVector,
) -> f64 {
    if !departs_from_root(g) {
        return g;
    }
    departed(event, (t, y), g, &derivative())
}

/// The value of `event`, whose value at (`t`, `y`) is `g` on its root, read 1 us ahead along
/// the derivative `f` there ([`departing_value`]); `g` itself if that is not finite.
pub fn departed(
    event: &dyn EventFunction,
    (t, y): (f64, &StateVector),
    g: f64,
    f: &StateVector,
) -> f64 {
    let ahead = event.value(t + DEPARTURE_S, &(y + f * DEPARTURE_S));
    if ahead.is_finite() { ahead } else { g }
}

/// Whether a function whose value is `g` at a step's start lies on its root there, so that
/// [`departing_value`] reads it a moment ahead along the derivative.
pub fn departs_from_root(g: f64) -> bool {
    g.abs() <= ON_ROOT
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

/// One end of an accepted step: time, state and the derivative there.
pub type StepEnd<'a> = (f64, &'a StateVector, &'a StateVector);

/// The time inside the step `a` -> `b` at which the cubic Hermite interpolant of state
/// component `i` (its end values and derivatives; Hairer, Norsett & Wanner, *Solving
/// Ordinary Differential Equations I*, Section II.6) reaches an extremum past `threshold`,
/// when both ends lie strictly on one side of it: the flight crossed the threshold and came
/// back inside one step, which the signs of the step's ends alone do not show. `None`
/// otherwise ([`scalar_excursion`]).
pub fn excursion(a: StepEnd<'_>, b: StepEnd<'_>, i: usize, threshold: f64) -> Option<f64> {
    scalar_excursion(
        (a.0, b.0),
        (a.1[i] - threshold, a.2[i]),
        (b.1[i] - threshold, b.2[i]),
    )
}

/// The time in the step from `ta` to `tb` at which the cubic Hermite interpolant of a value
/// g, from its values and rates (g, dg/dt) at the step's ends, reaches an extremum on the
/// other side of zero, when both ends lie strictly on one side; `None` otherwise.
///
/// With s = (t - t_a)/h, p(s) = h00 g_a + h10 h g'_a + h01 g_b + h11 h g'_b, and
/// dp/ds = A s^2 + B s + C, where A = 6 g_a + 3 h g'_a - 6 g_b + 3 h g'_b,
/// B = -6 g_a - 4 h g'_a + 6 g_b - 2 h g'_b, C = h g'_a.
pub fn scalar_excursion(
    (ta, tb): (f64, f64),
    (ya, rate_a): (f64, f64),
    (yb, rate_b): (f64, f64),
) -> Option<f64> {
    let h = tb - ta;
    let (fa, fb) = (h * rate_a, h * rate_b);
    if !(h > 0.0 && ya * yb > 0.0) {
        return None;
    }
    let (qa, qb, qc) = (
        6.0 * ya + 3.0 * fa - 6.0 * yb + 3.0 * fb,
        -6.0 * ya - 4.0 * fa + 6.0 * yb - 2.0 * fb,
        fa,
    );
    let roots: [f64; 2] = if qa.abs() <= 1e-300 {
        [-qc / qb, f64::NAN]
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc < 0.0 {
            return None;
        }
        let r = disc.sqrt();
        [(-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa)]
    };
    let p = |s: f64| {
        let [h00, h10, h01, h11] = crate::numeric::cubic_hermite_basis(s);
        h00 * ya + h10 * fa + h01 * yb + h11 * fb
    };
    roots
        .into_iter()
        .filter(|&s| s > 0.0 && s < 1.0 && p(s) * ya <= 0.0)
        .reduce(f64::min)
        .map(|s| ta + s * h)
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

    fn vector(x: f64) -> StateVector {
        StateVector::from([0.0, x, 0.0, 0.0, 0.0, 0.0])
    }

    /// y(t) = t (1 - t) on [0, 1] peaks at 0.25 at t = 0.5 (a cubic interpolant is exact
    /// for it): a threshold of 0.2 is crossed and left inside the step, 0.3 is not reached,
    /// and nothing is an excursion when an end lies past the threshold.
    #[test]
    fn an_excursion_inside_one_step() {
        let (ya, yb) = (vector(0.0), vector(0.0));
        let (fa, fb) = (vector(1.0), vector(-1.0));
        let at = |c: f64| excursion((0.0, &ya, &fa), (1.0, &yb, &fb), 1, c);
        let t = at(0.2).expect("crossed");
        assert!((t - 0.5).abs() < 1e-12);
        assert_eq!(at(0.3), None);
        assert_eq!(at(-0.1), None);
        let high = vector(0.25);
        assert_eq!(excursion((0.0, &high, &fa), (1.0, &yb, &fb), 1, 0.2), None);
    }
}
