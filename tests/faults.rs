//! Numerical faults end the run with an error that names scenario, phase, time and the full
//! state; huge inputs are refused; results converge as the tolerance tightens.

use std::path::Path;
use wingrange::scenario::load_str;
use wingrange::sim::{SimError, Trajectory, simulate};

fn scenario_run(yaml: &str) -> Result<Trajectory, Box<SimError>> {
    match load_str(Path::new("tests/fault.yaml"), yaml) {
        Ok(sc) => simulate(&sc),
        Err(e) => panic!("{e}"),
    }
}

fn rocket(thrust: &str, solver: &str, phases: &str) -> String {
    format!(
        "name: fault
vehicle:
  name: v
  body: {{ length: 10 m, diameter: 1 m }}
  mass: {{ structure: 1000 kg, propellant: 1000 kg }}
  aerodynamics: {{ reference_area: 1 m^2 }}
propulsion:
  segments: [ {{ name: burn, burn_rate: 10 kg/s, thrust: {{ constant: {thrust} }} }} ]
atmosphere: vacuum
solver: {solver}
phases:
{phases}"
    )
}

fn expect_error(result: Result<Trajectory, Box<SimError>>, phase: &str, words: &str) -> SimError {
    match result {
        Ok(_) => panic!("the run should have failed ({words})"),
        Err(e) => {
            let text = e.to_string();
            assert_eq!(e.phase, phase, "{text}");
            assert!(text.contains(words), "{text}");
            assert!(
                text.contains("scenario 'fault'") && text.contains("t = "),
                "{text}"
            );
            assert!(
                text.contains("altitude") && text.contains("mass") && text.contains("velocity"),
                "{text}"
            );
            *e
        }
    }
}

#[test]
fn an_overflowing_state_is_reported_with_phase_time_and_state() {
    let yaml = rocket(
        "1e306 N",
        "{}",
        "  - { name: up, guidance: vertical, until: [ burnout ] }\n",
    );
    // The integrator sees the state blow up as a step-size underflow or as a non-finite
    // state, depending on where the overflow happens; either way the error says where.
    let e = match scenario_run(&yaml) {
        Ok(_) => panic!("an overflowing run succeeded"),
        Err(e) => e,
    };
    let words = if e.reason.contains("underflow") {
        "underflow"
    } else {
        "no longer finite"
    };
    let e = expect_error(Err(e), "up", words);
    assert!(e.time_s >= 0.0 && e.time_s < 100.0);
}

#[test]
fn the_step_limit_is_reported() {
    let yaml = rocket(
        "30000 N",
        "{ max_steps: 3, max_step: 0.01 s }",
        "  - { name: up, guidance: vertical, until: [ burnout ] }\n",
    );
    expect_error(scenario_run(&yaml), "up", "steps");
}

#[test]
fn a_phase_reaching_its_time_limit_is_an_error_unless_declared() {
    let phases = "  - { name: up, guidance: vertical, until: [ apogee ], time_limit: 5 s }\n";
    expect_error(
        scenario_run(&rocket("30000 N", "{}", phases)),
        "up",
        "time limit of 5 s",
    );
    let declared =
        "  - { name: up, guidance: vertical, until: [ apogee, time_limit ], time_limit: 5 s }\n";
    let t = scenario_run(&rocket("30000 N", "{}", declared)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(t.phases[0].end_reason.name(), "time_limit");
    assert_eq!(t.phases[0].end_s, 5.0);
}

#[test]
fn a_flight_path_needs_a_speed() {
    let refusal = |phases: &str| {
        load_str(
            Path::new("tests/fault.yaml"),
            &rocket("30000 N", "{}", phases),
        )
        .map(|_| String::new())
        .unwrap_or_else(|e| e.to_string())
    };
    // From rest, a ballistic first phase is refused at load (what the run would refuse at
    // t = 0: the flight path is undefined at zero speed), so `check` finds it.
    let from_rest = "  - { name: up, guidance: ballistic, until: [ apogee ] }\n\
                     initial: { flight_path_angle: 80 deg }\n";
    let message = refusal(from_rest);
    assert!(message.contains("from rest"), "{message}");
    // Launched on the vertical (the default 90 deg) with a speed, a ballistic phase is refused
    // at load too: its angle is undefined where the speed passes through zero.
    let vertical = "  - { name: up, guidance: ballistic, until: [ apogee ] }\n\
                    initial: { velocity: 100 m/s }\n";
    let message = refusal(vertical);
    assert!(message.contains("starts on the vertical"), "{message}");
}

/// Dop853 results converge as the tolerance tightens: the apogee altitude (270 km) of a
/// powered vertical flight through the 1976 atmosphere with the thesis's drag build-up,
/// against its value at 1e-12. That needs legs locked to pieces of the atmosphere and of
/// the build-up's Mach range (its transonic joins and the knots of Love's base-pressure
/// spline, `aero::MachPiece`): with the steps crossing those joins the 1e-10 result was
/// 1.4 mm away (docs/performance.md).
///
/// * With events located on exact trial steps (`location: exact_step`) the state at each
///   breakpoint carries the step's own (8th-order) error only, so every tolerance from 1e-6
///   to 1e-10 lies within 0.1 mm.
/// * On DOP853's continuous extension (the default) each breakpoint adds the extension's
///   7th-order error: the error shrinks with the tolerance, stays within the requested
///   relative tolerance of the apogee, and within 0.1 mm at the default 1e-10.
#[test]
fn results_converge_as_the_tolerance_tightens() {
    let apogee = |tol: &str, location: &str| {
        let yaml = format!(
            "vehicle: ../scenarios/vehicles/config-a.yaml\npropulsion: ../scenarios/propulsion/case-iii.yaml\nsolver: {{ rtol: {tol}, atol: {tol}, location: {location} }}\nphases:\n  - {{ name: up, guidance: vertical, until: [ burnout ] }}\n  - {{ name: coast, guidance: vertical, until: [ apogee ] }}\n"
        );
        let t = scenario_run(&yaml).unwrap_or_else(|e| panic!("{e}"));
        t.events_named("apogee")
            .next()
            .map_or(f64::NAN, |e| e.sample.state.altitude_m)
    };
    let tolerances = ["1.0e-6", "1.0e-8", "1.0e-10"];
    for location in ["exact_step", "interpolant"] {
        let converged = apogee("1.0e-12", location);
        let errors: Vec<f64> = (tolerances.iter())
            .map(|t| (apogee(t, location) - converged).abs())
            .collect();
        println!("{location}: apogee {converged} m, errors at {tolerances:?}: {errors:?} m");
        let default_error = errors[2];
        assert!(default_error < 1e-4, "{location}: {errors:?}");
        if location == "exact_step" {
            assert!(errors.iter().all(|e| *e < 1e-4), "{location}: {errors:?}");
            continue;
        }
        for (error, tol) in errors.iter().zip(tolerances) {
            let tol: f64 = tol.parse().unwrap_or(f64::NAN);
            assert!(*error <= tol * converged, "{location}: {errors:?}");
        }
        assert!(errors.windows(2).all(|w| w[1] < w[0]), "{errors:?}");
    }
}

/// A file beyond the size limit is refused before it is parsed.
#[test]
fn a_huge_file_is_refused() {
    let dir = std::env::temp_dir().join(format!("wingrange-huge-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    let file = dir.join("huge.yaml");
    let body = format!(
        "name: huge\ndescription: \"{}\"\n",
        "x".repeat(5 * 1024 * 1024)
    );
    std::fs::write(&file, body).unwrap_or_else(|e| panic!("{e}"));
    let e = match wingrange::scenario::load_with(&file, &Default::default()) {
        Ok(_) => panic!("a 5 MiB file was accepted"),
        Err(e) => e.to_string(),
    };
    assert!(e.contains("the limit is"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
