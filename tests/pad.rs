//! The pad hold: a vehicle at rest on the surface stays there until its thrust exceeds its
//! weight, and the liftoff is a located event.

use std::path::Path;
use wingrange::scenario::load_str;
use wingrange::sim::{SimError, Trajectory, simulate};

const G: f64 = 9.80665;

fn run(yaml: &str) -> Result<Trajectory, Box<SimError>> {
    let sc = match load_str(Path::new("tests/inline.yaml"), yaml) {
        Ok(sc) => sc,
        Err(e) => panic!("{e}"),
    };
    simulate(&sc)
}

/// A 1,000 kg vacuum rocket burning 10 kg/s, with the segments `segments`.
fn rocket(segments: &str, propellant_kg: f64) -> String {
    format!(
        "vehicle:
  name: pad test
  body: {{ length: 5 m, diameter: 0.5 m }}
  mass: {{ structure: {} kg, propellant: {propellant_kg} kg }}
  aerodynamics: {{ reference_area: 0.2 m^2 }}
propulsion:
  segments:
{segments}
atmosphere: vacuum
earth: {{ shape: flat, gravity: constant }}
solver: {{ rtol: 1.0e-12, atol: 1.0e-12 }}
phases:
  - {{ name: boost, guidance: vertical, until: [ burnout ] }}
",
        1000.0 - propellant_kg
    )
}

fn event<'a>(t: &'a Trajectory, name: &'a str) -> &'a wingrange::sim::Sample {
    match t.events_named(name).next() {
        Some(e) => &e.sample,
        None => panic!("no event {name}: {:?}", t.events),
    }
}

/// F = 0.8 m0 g: the vehicle holds until m = F / g = 800 kg, at t = 20 s; then
/// V(t) = V_e ln(m_L / m) - g (t - t_L) (vertical vacuum flight, thesis Section II).
#[test]
fn a_vehicle_below_its_weight_holds_until_the_thrust_exceeds_it() {
    let ve = 0.8 * 1000.0 * G / 10.0;
    let segment = format!(
        "    - {{ name: main, burn_rate: 10 kg/s, thrust: {{ exhaust_velocity: {ve} m/s }} }}"
    );
    let traj = run(&rocket(&segment, 500.0)).unwrap_or_else(|e| panic!("{e}"));
    let liftoff = event(&traj, "liftoff");
    assert!((liftoff.time_s - 20.0).abs() < 1e-9, "{}", liftoff.time_s);
    assert_eq!(liftoff.state.altitude_m, 0.0);
    assert_eq!(liftoff.state.velocity_m_s, 0.0);
    assert!((liftoff.state.mass_kg - 800.0).abs() < 1e-9);
    assert!((liftoff.state.impulse_n_s - 20.0 * 10.0 * ve).abs() < 1e-6);
    assert!(traj.events_named("boost.liftoff").next().is_some());
    // No sample is ever below the surface.
    assert!(traj.samples.iter().all(|s| s.state.altitude_m >= 0.0));
    let burnout = event(&traj, "burnout");
    let expected = ve * (800.0_f64 / 500.0).ln() - G * 30.0;
    assert!((burnout.time_s - 50.0).abs() < 1e-9);
    assert!(
        (burnout.state.velocity_m_s - expected).abs() < 1e-7,
        "{} vs {expected}",
        burnout.state.velocity_m_s
    );
}

/// A thrust that stays below the weight is a run failure that says so, with the ratios.
#[test]
fn a_vehicle_that_never_lifts_off_is_an_error() {
    let ve = 0.4 * 1000.0 * G / 10.0;
    let segment = format!(
        "    - {{ name: main, burn_rate: 10 kg/s, thrust: {{ exhaust_velocity: {ve} m/s }} }}"
    );
    let e = match run(&rocket(&segment, 500.0)) {
        Ok(t) => panic!("expected a failure, got {:?}", t.events),
        Err(e) => e,
    };
    let text = e.to_string();
    assert!(text.contains("never lifts off"), "{text}");
    assert!(
        text.contains("thrust-to-weight ratio 0.4 at ignition, 0.8 at burnout"),
        "{text}"
    );
    assert_eq!(e.state.altitude_m, 0.0);
    assert!((e.time_s - 50.0).abs() < 1e-9);
}

/// The V-2's preliminary stage (thrust below weight) burns out on the pad; the main stage
/// lifts the vehicle at its ignition.
#[test]
fn a_preliminary_stage_below_the_weight_burns_out_on_the_pad() {
    let low = 0.5 * 1000.0 * G / 10.0;
    let high = 2.0 * 1000.0 * G / 10.0;
    let segments = format!(
        "    - {{ name: preliminary, burn_rate: 10 kg/s, duration: 3 s, thrust: {{ exhaust_velocity: {low} m/s }} }}
    - {{ name: main, burn_rate: 10 kg/s, thrust: {{ exhaust_velocity: {high} m/s }} }}"
    );
    let traj = run(&rocket(&segments, 500.0)).unwrap_or_else(|e| panic!("{e}"));
    let pad_burnout = event(&traj, "preliminary.burnout");
    assert_eq!(pad_burnout.time_s, 3.0);
    assert_eq!(pad_burnout.state.altitude_m, 0.0);
    let liftoff = event(&traj, "liftoff");
    assert_eq!(liftoff.time_s, 3.0);
    assert!((liftoff.state.mass_kg - 970.0).abs() < 1e-9);
}

/// Thrust above weight at ignition: the liftoff is the launch itself, with the same numbers as
/// without the hold (the thesis's vertical scenarios).
#[test]
fn an_immediate_liftoff_is_a_name_of_launch() {
    let ve = 2.0 * 1000.0 * G / 10.0;
    let segment = format!(
        "    - {{ name: main, burn_rate: 10 kg/s, thrust: {{ exhaust_velocity: {ve} m/s }} }}"
    );
    let traj = run(&rocket(&segment, 500.0)).unwrap_or_else(|e| panic!("{e}"));
    let launch = &traj.events[0];
    assert_eq!(launch.name, "launch");
    assert!(launch.answers_to("liftoff") && launch.answers_to("boost.liftoff"));
    assert_eq!(traj.events_named("liftoff").count(), 1);
    let burnout = event(&traj, "burnout");
    let expected = ve * 2.0_f64.ln() - G * 50.0;
    assert!((burnout.state.velocity_m_s - expected).abs() < 1e-7);
}

/// No engine at all, at rest on the ground: the loader (so `wingrange check` too) says the
/// vehicle never lifts off, instead of the run failing at t = 0 or the vehicle sinking
/// through the pad.
#[test]
fn no_thrust_program_on_the_pad_is_an_error() {
    let yaml = "vehicle:
  name: pad test
  body: { length: 5 m, diameter: 0.5 m }
  mass: { structure: 1000 kg, propellant: 0 kg }
  aerodynamics: { reference_area: 0.2 m^2 }
atmosphere: vacuum
phases:
  - { name: boost, guidance: vertical, until: [ impact ] }
";
    let e = match load_str(Path::new("tests/inline.yaml"), yaml) {
        Ok(_) => panic!("a vehicle with no thrust program on the pad was accepted"),
        Err(e) => e.to_string(),
    };
    assert!(
        e.contains("no thrust") && e.contains("never lifts off"),
        "{e}"
    );
}
