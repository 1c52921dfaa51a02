//! `max` and `min`, over the run or one phase (`<phase>.max`), located between steps as a
//! root of the quantity's derivative: checked against closed forms of vacuum flight.

use std::path::Path;
use wingrange::scenario::{CheckPoint, QuantityName, load_str};
use wingrange::sim::simulate;
use wingrange::validate::read;

const G: f64 = 9.80665;

/// A 1,000 m/s shot at 45 deg in vacuum, with a phase change at 20 s and `records`.
fn shot(records: &str) -> String {
    format!(
        "vehicle:
  name: ball
  body: {{ length: 1 m, diameter: 0.1 m }}
  mass: {{ structure: 1 kg, propellant: 0 kg }}
  aerodynamics: {{ reference_area: 0.01 m^2 }}
atmosphere: vacuum
earth: {{ shape: flat, gravity: constant }}
initial: {{ velocity: 1000 m/s, flight_path_angle: 45 deg }}
phases:
  - {{ name: early, guidance: ballistic, until: [ {{ elapsed: 20 s }} ] }}
  - {{ name: flight, guidance: ballistic, until: [ impact ] }}
record:
{records}
"
    )
}

fn value(yaml: &str, quantity: QuantityName, at: &str) -> f64 {
    let sc = load_str(Path::new("tests/inline.yaml"), yaml).unwrap_or_else(|e| panic!("{e}"));
    let traj = simulate(&sc).unwrap_or_else(|e| panic!("{e}"));
    read(&traj, quantity, &CheckPoint::parse(at)).unwrap_or_else(|e| panic!("{e}"))
}

/// The summit, y = (V sin theta)^2 / (2 g), is no event of this scenario: it falls between
/// two steps several seconds apart, and is found to 1e-9 relative.
#[test]
fn the_maximum_altitude_between_steps_is_the_closed_form_summit() {
    let yaml = shot(
        "  - { quantity: altitude, at: max }\n  - { quantity: altitude, at: flight.max }\n  - { quantity: altitude, at: early.max }\n  - { quantity: velocity, at: flight.min }",
    );
    let v = 1000.0 * std::f64::consts::FRAC_1_SQRT_2;
    let summit = v * v / (2.0 * G);
    for at in ["max", "flight.max"] {
        let y = value(&yaml, QuantityName::Altitude, at);
        assert!(
            ((y - summit) / summit).abs() < 1e-9,
            "{at}: {y} vs {summit}"
        );
    }
    // The steps alone miss it: the located extremum is what makes the number exact.
    let sc = load_str(Path::new("tests/inline.yaml"), &yaml).unwrap_or_else(|e| panic!("{e}"));
    let traj = simulate(&sc).unwrap_or_else(|e| panic!("{e}"));
    let stepped = traj
        .samples
        .iter()
        .map(|s| s.state.altitude_m)
        .fold(0.0, f64::max);
    assert!((summit - stepped) / summit > 1e-6, "{stepped} vs {summit}");
    assert!(!traj.extrema.is_empty());
    // Within the first 20 s the altitude only grows: its maximum is the phase's end.
    let early = value(&yaml, QuantityName::Altitude, "early.max");
    let at_20 = v * 20.0 - G * 200.0;
    assert!(((early - at_20) / at_20).abs() < 1e-9, "{early} vs {at_20}");
    // The least speed is the horizontal component, at the summit.
    let slowest = value(&yaml, QuantityName::Velocity, "flight.min");
    assert!(((slowest - v) / v).abs() < 1e-9, "{slowest} vs {v}");
}

/// On exact trial steps (`solver.location: exact_step`) the summit is found as on the
/// default continuous extension, to 1e-9 relative, and the two agree to 1e-11.
#[test]
fn the_summit_on_exact_trial_steps_agrees_with_the_continuous_extension() {
    let records = "  - { quantity: altitude, at: max }";
    let on_extension = shot(records);
    let on_exact_steps =
        on_extension.replace("phases:\n", "solver: { location: exact_step }\nphases:\n");
    assert_ne!(on_extension, on_exact_steps);
    let v = 1000.0 * std::f64::consts::FRAC_1_SQRT_2;
    let summit = v * v / (2.0 * G);
    let a = value(&on_extension, QuantityName::Altitude, "max");
    let b = value(&on_exact_steps, QuantityName::Altitude, "max");
    for y in [a, b] {
        assert!(((y - summit) / summit).abs() < 1e-9, "{y} vs {summit}");
    }
    assert!(((a - b) / summit).abs() < 1e-11, "{a} vs {b}");
}
