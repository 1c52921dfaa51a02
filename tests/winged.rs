//! Winged flight (thesis Section II, Fig. 2): the guidance laws, their located mode changes,
//! and the round-Earth terms they rest on.

#[allow(dead_code)] // each test binary uses some of the shared helpers
mod common;

use common::{bundled, event, fly, scenario};
use wingrange::aero::AeroModel;
use wingrange::inspect;
use wingrange::scenario::Scenario;
use wingrange::sim::Sample;

fn phase_index(sc: &Scenario, name: &str) -> usize {
    sc.phases
        .iter()
        .position(|p| p.name == name)
        .unwrap_or(usize::MAX)
}

/// Configuration A, Case `case`, 10 s vertical, climb at `theta_deg`, then `glide`.
fn climb_and_glide(case: &str, theta_deg: f64, glide: &str) -> String {
    format!(
        "vehicle: ../scenarios/vehicles/config-a.yaml
propulsion: ../scenarios/propulsion/case-{case}.yaml
phases:
  - {{ name: boost, guidance: vertical, until: [ {{ elapsed: 10 s }} ] }}
  - {{ name: climb, turn_to: {theta_deg} deg, guidance: {{ constant_flight_path_angle: {theta_deg} deg }}, until: [ burnout ] }}
  - {{ name: glide, guidance: {glide}, until: [ impact ] }}
"
    )
}

#[test]
fn constant_flight_path_angle_holds_theta_to_1e_9_rad_while_lift_is_available() {
    let sc = bundled("scenarios/thesis/horizontal-a-case-i.yaml");
    let t = fly(&sc);
    let climb = phase_index(&sc, "climb");
    let target = 61.11_f64.to_radians();
    let samples: Vec<&Sample> = t.samples.iter().filter(|s| s.phase == climb).collect();
    assert!(samples.len() > 20, "{} samples", samples.len());
    for s in samples {
        let gap = (s.state.flight_path_angle_rad - target).abs();
        assert!(gap <= 1e-9, "t = {}: theta off by {gap} rad", s.time_s);
        let alpha = s.forces.wing_incidence_rad;
        assert!(
            alpha > 0.0 && alpha <= 14.0_f64.to_radians(),
            "alpha {alpha}"
        );
    }
}

/// Case III's long cruise takes the 30 deg climb above the altitude where the wing can hold
/// the path: the change to alpha_max is an event located to 1e-9 s, after which theta falls.
#[test]
fn the_lift_limited_transition_is_located_to_1e_9_s() {
    let sc = scenario(&climb_and_glide("iii", 30.0, "{ max_lift_drag: {} }"));
    let t = fly(&sc);
    let at = event(&t, "climb.lift_limited");
    let alpha_max = 14.0_f64.to_radians();
    assert_eq!(at.forces.wing_incidence_rad, alpha_max);
    // The samples just before: the last step in hold, and the hold mode's view at the event.
    let k = t
        .samples
        .iter()
        .rposition(|s| s.time_s == at.time_s && s.forces.wing_incidence_rad != alpha_max)
        .unwrap_or(0);
    let (before, on) = (&t.samples[k - 1], &t.samples[k]);
    let rate = (on.forces.wing_incidence_rad - before.forces.wing_incidence_rad)
        / (on.time_s - before.time_s);
    let late_by = (on.forces.wing_incidence_rad - alpha_max) / rate;
    assert!(
        rate > 0.0,
        "the needed incidence rises into the limit: {rate}"
    );
    assert!((0.0..=1e-9).contains(&late_by), "located {late_by} s late");
    let burnout = event(&t, "burnout");
    assert!(burnout.state.flight_path_angle_rad < 30.0_f64.to_radians() - 1e-3);
}

/// At 27 deg, configuration A, Case I, the instantaneous turn puts theta exactly on the angle
/// the climb must hold, and the wing cannot yet hold it (M 0.83): the climb starts at
/// alpha_max, theta dips and is back on 27 deg 0.03 s later, inside the first step. That
/// return must be located (`climb.lift_recovered`) and the path held after it. Before a start
/// on a watched function's root was read on the side the flight departs to, the ends of that
/// step (0, then above) hid the crossing: the wing stayed at alpha_max and the vehicle looped
/// (a range of -294,282 ft in the fine sweep, between 1,429,434 ft at 26 deg and 1,500,740 ft
/// at 28 deg).
#[test]
fn a_climb_limited_at_its_own_angle_recovers_inside_its_first_step() {
    let sc = scenario(&climb_and_glide("i", 27.0, "{ max_lift_drag: {} }"));
    let t = fly(&sc);
    let limited = event(&t, "climb.lift_limited").time_s;
    let recovered = event(&t, "climb.lift_recovered").time_s;
    assert!(
        recovered > limited && recovered < limited + 1.0,
        "limited at {limited} s, recovered at {recovered} s"
    );
    assert!(t.warnings.is_empty(), "{:?}", t.warnings);
    let (climb, target) = (phase_index(&sc, "climb"), 27.0_f64.to_radians());
    for s in (t.samples.iter()).filter(|s| s.phase == climb && s.time_s > recovered) {
        let gap = (s.state.flight_path_angle_rad - target).abs();
        assert!(gap <= 1e-9, "t = {}: theta off by {gap} rad", s.time_s);
    }
    let range_ft = event(&t, "impact").state.range_m / 0.3048;
    assert!(
        (1_429_434.0..1_500_740.0).contains(&range_ft),
        "range {range_ft} ft, not between the 26 and 28 deg members'"
    );
}

#[test]
fn the_max_lift_drag_glide_flies_the_incidence_of_inspect_max_ld() {
    let sc = scenario(&climb_and_glide("i", 40.0, "{ max_lift_drag: {} }"));
    let AeroModel::BuildUp(b) = &sc.vehicle.aerodynamics.model else {
        panic!("build-up expected");
    };
    let t = fly(&sc);
    let glide = phase_index(&sc, "glide");
    let mut compared = 0;
    for s in t.samples.iter().filter(|s| s.phase == glide) {
        let mach = s.forces.mach;
        if mach < 1.2 {
            continue;
        }
        let table = inspect::max_lift_to_drag(b, &[mach]);
        let expected_deg = table.rows[0][1];
        let flown_deg = s.forces.wing_incidence_rad.to_degrees();
        assert!(
            (flown_deg - expected_deg).abs() <= 1e-9,
            "t = {}: M {mach}: flown {flown_deg} deg, inspect {expected_deg} deg",
            s.time_s
        );
        compared += 1;
    }
    assert!(compared > 50, "{compared} samples compared");
}

#[test]
fn a_max_lift_drag_dive_through_mach_1_completes_in_bounded_steps() {
    let sc = scenario(
        "vehicle: ../scenarios/vehicles/config-a.yaml
initial: { altitude: 12 km, velocity: 600 m/s, flight_path_angle: -30 deg }
phases:
  - { name: dive, guidance: { max_lift_drag: {} }, until: [ impact ] }
",
    );
    let t = fly(&sc);
    let machs: Vec<f64> = t.samples.iter().map(|s| s.forces.mach).collect();
    assert!(
        machs[0] > 1.5 && machs.iter().any(|&m| m < 0.9),
        "{machs:?}"
    );
    let work = &t.phases[0].stats;
    assert!(work.accepted_steps + work.rejected_steps < 3000, "{work:?}");
}

/// Round Earth, inverse-square gravity, vacuum, horizontal at circular speed: the orbit is a
/// circle, so the altitude holds and the range after one period is the Earth's circumference.
#[test]
fn a_circular_orbit_holds_its_altitude_to_1e_6_over_one_period() {
    let r = 6_371_008.8_f64;
    let gm = 9.80665 * r * r;
    let h = 300_000.0;
    let speed = (gm / (r + h)).sqrt();
    let period = 2.0 * std::f64::consts::PI * ((r + h).powi(3) / gm).sqrt();
    let sc = scenario(&format!(
        "vehicle:
  name: satellite
  body: {{ length: 1 m, diameter: 0.1 m }}
  mass: {{ structure: 1 kg, propellant: 0 kg }}
  aerodynamics: {{ reference_area: 0.01 m^2 }}
atmosphere: vacuum
earth: {{ shape: round, gravity: inverse_square }}
initial: {{ altitude: {h} m, velocity: {speed} m/s, flight_path_angle: 0 deg }}
solver: {{ rtol: 1.0e-12, atol: 1.0e-12 }}
phases:
  - {{ name: orbit, guidance: ballistic, until: [ {{ elapsed: {period} s }} ] }}
"
    ));
    let t = fly(&sc);
    for s in &t.samples {
        let drift = (s.state.altitude_m - h).abs() / h;
        assert!(drift <= 1e-6, "t = {}: altitude drift {drift}", s.time_s);
    }
    let end = t.samples.last().map_or(0.0, |s| s.state.range_m);
    let circumference = 2.0 * std::f64::consts::PI * r;
    assert!((end / circumference - 1.0).abs() <= 1e-6, "range {end}");
}

/// A two-stage vertical shot in vacuum: the stage drops exactly what the stack held beyond the
/// upper stage, the impulse carries over, and the upper stage's velocity gain is the rocket
/// equation's V_e ln(m0/m1) less g t.
#[test]
fn staging_balances_mass_and_impulse_and_the_upper_stage_follows_the_rocket_equation() {
    let sc = scenario(
        "vehicle:
  name: stack
  body: { length: 10 m, diameter: 1 m }
  mass: { payload: 1000 kg, structure: 2000 kg, propellant: 6000 kg }
  aerodynamics: { reference_area: 0.785 m^2 }
propulsion:
  name: first stage
  segments:
    - { name: first, burn_rate: 100 kg/s, thrust: { exhaust_velocity: 2500 m/s } }
atmosphere: vacuum
solver: { rtol: 1.0e-12, atol: 1.0e-12 }
phases:
  - { name: boost, guidance: vertical, until: [ burnout ] }
  - { name: coast, guidance: vertical, until: [ { elapsed: 5 s } ] }
  - name: second
    stage:
      vehicle:
        name: upper stage
        body: { length: 4 m, diameter: 0.5 m }
        mass: { payload: 200 kg, structure: 200 kg, propellant: 600 kg }
        aerodynamics: { reference_area: 0.2 m^2 }
      propulsion:
        name: second stage
        segments:
          - { name: upper, burn_rate: 20 kg/s, thrust: { exhaust_velocity: 3000 m/s } }
    guidance: vertical
    until: [ burnout ]
",
    );
    let t = fly(&sc);
    let before = event(&t, "coast.end");
    let staged = event(&t, "second.staging");
    let upper_burnout = event(&t, "upper.burnout");
    assert_eq!(before.time_s, staged.time_s);
    assert!(
        (staged.state.mass_kg - 1000.0).abs() <= 1e-9,
        "{}",
        staged.state.mass_kg
    );
    assert!((before.state.mass_kg - staged.state.mass_kg - 2000.0).abs() <= 1e-9);
    assert_eq!(before.state.impulse_n_s, staged.state.impulse_n_s);
    let gain = upper_burnout.state.velocity_m_s - staged.state.velocity_m_s;
    let expected = 3000.0 * (1000.0_f64 / 400.0).ln() - 9.80665 * 30.0;
    assert!(
        (gain / expected - 1.0).abs() <= 1e-9,
        "gain {gain}, expected {expected}"
    );
    let impulse = upper_burnout.state.impulse_n_s - staged.state.impulse_n_s;
    assert!(
        (impulse / (60_000.0 * 30.0) - 1.0).abs() <= 1e-9,
        "{impulse}"
    );
}

/// A light, draggy body falling from 30 km reaches terminal velocity and lands: ordinary
/// flight that ode_solvers' stiffness heuristic used to abort ("the problem seems to become
/// stiff"), completed within the step budget.
#[test]
fn a_descent_at_terminal_velocity_completes() {
    let sc = scenario(
        "vehicle:
  name: feather
  body: { length: 0.3 m, diameter: 0.3 m }
  mass: { structure: 0.05 kg, propellant: 0 kg }
  aerodynamics: { reference_area: 0.07 m^2, drag: { mach: [0, 5], values: [1.2, 1.2] } }
initial: { altitude: 30 km, velocity: 1 m/s, flight_path_angle: -90 deg }
phases:
  - { name: fall, guidance: vertical, until: [ impact ] }
",
    );
    let t = fly(&sc);
    let impact = event(&t, "impact");
    // Terminal speed at sea level: sqrt(2 m g / (rho C_D S)) = 3.08 m/s.
    let terminal = (2.0 * 0.05 * 9.80665 / (1.225 * 1.2 * 0.07_f64)).sqrt();
    assert!(
        (impact.state.velocity_m_s / terminal - 1.0).abs() < 0.01,
        "{}",
        impact.state.velocity_m_s
    );
    let work = &t.phases[0].stats;
    assert!(work.accepted_steps < 20_000, "{work:?}");
}
