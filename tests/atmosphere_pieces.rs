//! Legs flown in one smooth piece of the atmosphere's profile (`atmosphere::Piece`): the
//! steps before a layer base are not rejected one after another, results converge with the
//! tolerance, and a step that crosses a layer base and comes back is still seen.

#[allow(dead_code)] // each test binary uses some of the shared helpers
mod common;

use common::{fly, scenario};

/// Configuration A's masses with a constant C_D of 0.15 and Case I's thrust: nothing in the
/// right-hand side has a kink but the atmosphere's profile.
fn constant_drag_vertical(solver: &str, phases: &str) -> String {
    format!(
        "name: pieces
vehicle:
  name: constant-drag A
  body: {{ length: 35 ft, diameter: 2.5 ft }}
  mass: {{ payload: 500 lb, structure: 4000 lb, propellant: 10500 lb }}
  aerodynamics: {{ reference_area: 6.25 ft^2, drag: 0.15 }}
propulsion: ../scenarios/propulsion/case-i.yaml
atmosphere: us1976
earth: {{ shape: flat, gravity: constant }}
solver: {solver}
phases:
{phases}"
    )
}

const TO_IMPACT: &str = "  - { name: powered, guidance: vertical, until: [ burnout ] }
  - { name: coast, guidance: vertical, until: [ apogee ] }
  - { name: fall, guidance: vertical, until: [ impact ] }
";

/// Up to 244 km and back through every layer base: at most one rejected step in ten
/// accepted (stepping across the kinks rejected 76 for 184 accepted).
#[test]
fn a_flight_through_the_layers_rejects_few_steps() {
    common::assert_few_rejected_steps(&fly(&scenario(&constant_drag_vertical("{}", TO_IMPACT))));
}

/// The apogee at rtol = atol = 1e-10, 1e-11 and 1e-12, located on exact trial steps
/// (`location: exact_step`, so the spread is the stepping's own), agrees within 10
/// micrometres (5.5 measured; stepping across the kinks, the three spread over 26
/// micrometres, and the results at 1e-12 and 1e-13 still differed by 22). On DOP853's
/// continuous extension (the default) every layer base crossed adds the extension's error:
/// the three then agree within the relative tolerance of 1e-10 (27 micrometres; 20
/// measured).
#[test]
fn the_apogee_converges_with_the_tolerance() {
    let apogee = |tol: &str, location: &str| {
        let phases = "  - { name: powered, guidance: vertical, until: [ burnout ] }
  - { name: coast, guidance: vertical, until: [ apogee ] }
";
        let solver = format!("{{ rtol: {tol}, atol: {tol}, location: {location} }}");
        let t = fly(&scenario(&constant_drag_vertical(&solver, phases)));
        common::event(&t, "apogee").state.altitude_m
    };
    for (location, bound) in [("exact_step", 1e-5), ("interpolant", 1e-10 * 268_600.0)] {
        let values = ["1.0e-10", "1.0e-11", "1.0e-12"].map(|tol| apogee(tol, location));
        let spread = values.iter().fold(f64::NEG_INFINITY, |m, v| m.max(*v))
            - values.iter().fold(f64::INFINITY, |m, v| m.min(*v));
        assert!(spread < bound, "{location}: {values:?}");
    }
}

/// A coast whose apogee lies 2 m above the tropopause (U.S. 1976's first layer base, at
/// 11,019 m geometric) crosses it and comes back inside one step: the crossing up and the
/// one down are both located (leg ends within a millimetre of the base), so the climb above
/// the base flies the isothermal layer, not the troposphere's lapse continued.
#[test]
fn a_step_that_crosses_a_layer_base_and_comes_back_is_seen() {
    let base: f64 = 11_000.0 * 6_356_766.0 / (6_356_766.0 - 11_000.0);
    let shot = |speed: f64, until: &str| {
        let yaml = format!(
            "name: graze
vehicle:
  name: heavy ball
  body: {{ length: 1 m, diameter: 1 m }}
  mass: {{ structure: 100000 kg, propellant: 0 kg }}
  aerodynamics: {{ reference_area: 0.785 m^2, drag: 0.1 }}
atmosphere: us1976
earth: {{ shape: flat, gravity: constant }}
initial: {{ altitude: 10900 m, velocity: {speed} m/s }}
phases:
  - {{ name: coast, guidance: vertical, until: [ {until} ] }}
"
        );
        fly(&scenario(&yaml))
    };
    // Aim the apogee 2 m above the base: v^2 = v0^2 + 2 g (target - reached), three times.
    let target = base + 2.0;
    let mut speed: f64 = (2.0 * 9.80665 * (target - 10_900.0)).sqrt();
    for _ in 0..3 {
        let reached = common::event(&shot(speed, "apogee"), "apogee")
            .state
            .altitude_m;
        speed = (speed * speed + 2.0 * 9.80665 * (target - reached)).sqrt();
    }
    let apogee = common::event(&shot(speed, "apogee"), "apogee")
        .state
        .altitude_m;
    assert!((apogee - target).abs() < 0.1, "{apogee} against {target}");
    let t = shot(speed, "{ time: 20 s }");
    let near_base: Vec<f64> = (t.samples.iter())
        .filter(|s| (s.state.altitude_m - base).abs() < 1e-3)
        .map(|s| s.time_s)
        .collect();
    assert_eq!(near_base.len(), 2, "{near_base:?}");
}
