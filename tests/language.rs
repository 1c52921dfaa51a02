//! The language's plain forms: a constant drag coefficient (`drag: 0.15`), residual
//! propellant carried and never burnt, and the nozzle law given by its sea-level thrust.

use std::path::Path;
use wingrange::propulsion::ThrustLaw;
use wingrange::scenario::{Scenario, load_str};
use wingrange::sim::{Sample, Trajectory, simulate};

const G: f64 = 9.80665;
const LBF: f64 = 4.448_221_615_260_5;
const PSI: f64 = 6_894.757_293_168_361;
const IN2: f64 = 0.000_645_16;

fn load(yaml: &str) -> Scenario {
    match load_str(Path::new("tests/inline.yaml"), yaml) {
        Ok(sc) => sc,
        Err(e) => panic!("{e}\n{yaml}"),
    }
}

fn fly(sc: &Scenario) -> Trajectory {
    simulate(sc).unwrap_or_else(|e| panic!("{e}"))
}

fn event<'a>(t: &'a Trajectory, name: &'a str) -> &'a Sample {
    match t.events_named(name).next() {
        Some(e) => &e.sample,
        None => panic!("no event '{name}'"),
    }
}

/// A ball shot up at 2,000 m/s (Mach 6 and more near the ground) in the US 1976 air, with
/// the drag written `drag`.
fn ball(drag: &str) -> String {
    format!(
        "vehicle:
  name: ball
  body: {{ length: 1 m, diameter: 0.1 m }}
  mass: {{ structure: 10 kg, propellant: 0 kg }}
  aerodynamics: {{ reference_area: 0.01 m^2, drag: {drag} }}
atmosphere: us1976
initial: {{ velocity: 2000 m/s, flight_path_angle: 90 deg }}
phases:
  - {{ name: up, guidance: vertical, until: [ apogee ] }}
"
    )
}

/// `drag: 0.15` flies as a table holding 0.15 at every Mach number, and, having no
/// range to leave, never warns that the flight left it (the table does, above its Mach 1).
#[test]
fn a_constant_drag_coefficient_is_a_table_without_a_range() {
    let constant = fly(&load(&ball("0.15")));
    let table = fly(&load(&ball("{ mach: [0, 1], values: [0.15, 0.15] }")));
    let (a, b) = (event(&constant, "apogee"), event(&table, "apogee"));
    // The same to rounding (the table's interpolation may differ from 0.15 by an ulp).
    assert!((a.state.altitude_m - b.state.altitude_m).abs() < 1e-9 * b.state.altitude_m);
    assert!((a.time_s - b.time_s).abs() < 1e-9 * b.time_s);
    assert!(constant.warnings.is_empty(), "{:?}", constant.warnings);
    assert!(
        table.warnings.iter().any(|w| w.contains("outside")),
        "{:?}",
        table.warnings
    );
    // And drag it is: the apogee is far below the vacuum's V^2 / (2 g) = 203.9 km.
    assert!(a.state.altitude_m < 0.5 * 2000.0_f64.powi(2) / (2.0 * G));
}

/// A 1,000 kg vacuum rocket (exhaust velocity 2,000 m/s, 10 kg/s) with `mass` written as given.
fn rocket(mass: &str) -> String {
    format!(
        "vehicle:
  name: rocket
  body: {{ length: 5 m, diameter: 0.5 m }}
  mass: {mass}
  aerodynamics: {{ reference_area: 0.2 m^2 }}
propulsion:
  segments:
    - {{ name: boost, burn_rate: 10 kg/s, thrust: {{ exhaust_velocity: 2000 m/s }} }}
atmosphere: vacuum
earth: {{ shape: flat, gravity: constant }}
solver: {{ rtol: 1.0e-12, atol: 1.0e-12 }}
phases:
  - {{ name: boost, guidance: vertical, until: [ burnout ] }}
"
    )
}

/// Residual propellant is carried, not burnt: 50 kg of 550 kg of propellant left in the tanks
/// gives a 1,000 kg launch, 500 kg burnt in 50 s, and 500 kg at burnout (structure 450 kg +
/// 50 kg residual), where the rocket equation gives V = V_e ln(m0/m1) - g t_b.
#[test]
fn residual_propellant_is_carried_to_burnout_and_not_burnt() {
    let sc = load(&rocket(
        "{ structure: 450 kg, propellant: 500 kg, residual_propellant: 50 kg }",
    ));
    assert_eq!(sc.vehicle.launch_mass_kg, 1000.0);
    assert_eq!(sc.program.propellant_kg(), 500.0);
    let t = fly(&sc);
    let burnout = event(&t, "burnout");
    assert!((burnout.time_s - 50.0).abs() < 1e-9, "{}", burnout.time_s);
    assert!((burnout.state.mass_kg - 500.0).abs() < 1e-9);
    let v = 2000.0 * 2.0_f64.ln() - G * 50.0;
    assert!((burnout.state.velocity_m_s - v).abs() < 1e-6 * v);
    // The same vehicle with the residual folded into the structure flies the same.
    let folded = fly(&load(&rocket("{ structure: 500 kg, propellant: 500 kg }")));
    let b = event(&folded, "burnout");
    assert!((b.state.velocity_m_s - burnout.state.velocity_m_s).abs() < 1e-9 * v);
}

/// Case I (Table II) written with its sea-level thrust: F_v = F_sl - (P_e - 101325 Pa) A_e
/// gives back the 58,000 lbf velocity thrust of Section VI.
#[test]
fn the_nozzle_law_from_the_sea_level_thrust_gives_the_velocity_thrust() {
    let (pe, ae) = (6.3 * PSI, 700.0 * IN2);
    let f_sl_lbf = (58_000.0 * LBF + (pe - 101_325.0) * ae) / LBF;
    let yaml = rocket("{ structure: 500 kg, propellant: 500 kg }").replace(
        "{ exhaust_velocity: 2000 m/s }",
        &format!(
            "{{ nozzle: {{ sea_level_thrust: {f_sl_lbf} lbf, exit_pressure: 6.3 psi, exit_area: 700 in^2 }} }}"
        ),
    );
    let sc = load(&yaml);
    match sc.program.segments[0].law {
        ThrustLaw::Nozzle {
            velocity_thrust_n, ..
        } => assert!(
            (velocity_thrust_n / LBF - 58_000.0).abs() < 1e-9 * 58_000.0,
            "{}",
            velocity_thrust_n / LBF
        ),
        other => panic!("{other:?}"),
    }
    // And at sea level it gives the sea-level thrust back: 52,122.84 lbf.
    let f = sc.program.segments[0].law.thrust(10.0, 101_325.0) / LBF;
    assert!(
        (f - f_sl_lbf).abs() < 1e-9 * f_sl_lbf && (f - 52_122.84).abs() < 0.01,
        "{f}"
    );
}
