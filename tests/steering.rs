//! Scheduled steering and the finite pitch-over: `pitch_program`, `incidence_schedule` and a
//! phase's `pitch_over`, against closed forms and their own definitions.

#[allow(dead_code)] // each test binary uses some of the shared helpers
mod common;

use common::{bundled, event, fly, scenario};
use wingrange::scenario::Scenario;
use wingrange::sim::Sample;

/// Thrust held at a fixed attitude phi in vacuum under constant gravity: the velocity vector
/// is v0 (cos phi, sin phi) + V_e ln(m0/m) (cos phi, sin phi) - g t (0, 1), whatever the
/// flight path does meanwhile (here theta falls away from phi under gravity, so the thrust is
/// off the path and both of its components are exercised).
#[test]
fn a_fixed_attitude_in_vacuum_gives_the_rocket_equation_along_the_thrust() {
    let phi = 40.0_f64.to_radians();
    let (v0, ve, mdot, m0, mp) = (100.0_f64, 2500.0_f64, 10.0_f64, 1000.0_f64, 600.0_f64);
    let sc = scenario(&format!(
        "vehicle:
  name: probe
  body: {{ length: 5 m, diameter: 0.5 m }}
  mass: {{ structure: {s} kg, propellant: {mp} kg }}
  aerodynamics: {{ reference_area: 0.2 m^2 }}
propulsion:
  name: motor
  segments: [ {{ name: burn, burn_rate: {mdot} kg/s, thrust: {{ exhaust_velocity: {ve} m/s }} }} ]
atmosphere: vacuum
earth: {{ shape: flat, gravity: constant }}
initial: {{ velocity: {v0} m/s, flight_path_angle: 40 deg }}
phases:
  - name: powered
    guidance: {{ pitch_program: {{ elapsed: [0 s], attitude: [40 deg] }} }}
    until: [ burnout ]
",
        s = m0 - mp
    ));
    let t = fly(&sc);
    let end = event(&t, "burnout");
    let g = 9.80665;
    let burn = mp / mdot;
    let dv = ve * (m0 / (m0 - mp)).ln();
    let vx = (v0 + dv) * phi.cos();
    let vy = (v0 + dv) * phi.sin() - g * burn;
    let (v, theta) = (end.state.velocity_m_s, end.state.flight_path_angle_rad);
    assert!(
        (end.time_s - burn).abs() <= 1e-9,
        "burnout at {}",
        end.time_s
    );
    assert!(
        (v * theta.cos() - vx).abs() <= 1e-7 * vx,
        "vx {} vs {vx}",
        v * theta.cos()
    );
    assert!(
        (v * theta.sin() - vy).abs() <= 1e-7 * vy,
        "vy {} vs {vy}",
        v * theta.sin()
    );
    assert!(
        theta < phi - 0.05,
        "theta {theta} should fall below the attitude"
    );
}

/// The A-4 what-if: the angle of attack is attitude - theta at every sample, with the
/// attitude linear in the phase's time between its nodes, and the node is a sample.
#[test]
fn a_pitch_program_flies_attitude_minus_theta_and_stops_at_its_nodes() {
    let sc = bundled("scenarios/whatif/a4-pitch-program.yaml");
    let t = fly(&sc);
    let start = 4.0;
    let attitude = |tt: f64| {
        let f = ((tt - start) / 50.0).clamp(0.0, 1.0);
        (90.0 + (46.0 - 90.0) * f).to_radians()
    };
    let powered: Vec<&Sample> = t.samples.iter().filter(|s| s.phase == 1).collect();
    assert!(powered.len() > 20);
    for s in &powered {
        let alpha = attitude(s.time_s) - s.state.flight_path_angle_rad;
        let gap = (s.forces.wing_incidence_rad - alpha).abs();
        assert!(gap <= 1e-12, "t = {}: alpha off by {gap} rad", s.time_s);
    }
    let node = powered
        .iter()
        .any(|s| (s.time_s - (start + 50.0)).abs() <= 1e-12);
    assert!(node, "no sample at the program's node, t = 54 s");
    let max_alpha = powered
        .iter()
        .map(|s| s.forces.wing_incidence_rad.abs())
        .fold(0.0, f64::max);
    assert!(
        max_alpha > 1e-3,
        "the thrust never left the path: {max_alpha}"
    );
}

fn glide_with(guidance: &str) -> Scenario {
    scenario(&format!(
        "vehicle: ../scenarios/vehicles/config-a.yaml
propulsion: ../scenarios/propulsion/case-i.yaml
phases:
  - {{ name: boost, guidance: vertical, until: [ {{ elapsed: 10 s }} ] }}
  - {{ name: climb, turn_to: 45 deg, guidance: {{ constant_flight_path_angle: 45 deg }}, until: [ burnout ] }}
  - {{ name: glide, guidance: {guidance}, until: [ impact ] }}
"
    ))
}

/// An incidence schedule flies the incidence its table gives at the sample's Mach number,
/// and a one-point schedule is the constant incidence it states, to the last bit.
#[test]
fn an_incidence_schedule_flies_its_table_and_a_constant_one_equals_constant_incidence() {
    let machs = [1.0, 3.0, 6.0];
    let alphas = [12.0_f64, 8.0, 4.0];
    let sc = glide_with(
        "{ incidence_schedule: { mach: [1, 3, 6], incidence: [12 deg, 8 deg, 4 deg] } }",
    );
    let t = fly(&sc);
    let glide: Vec<&Sample> = t.samples.iter().filter(|s| s.phase == 2).collect();
    assert!(glide.len() > 20);
    for s in &glide {
        let m = s.forces.mach;
        let want = if m <= machs[0] {
            alphas[0]
        } else if m >= machs[2] {
            alphas[2]
        } else {
            let i = usize::from(m > machs[1]);
            let w = (m - machs[i]) / (machs[i + 1] - machs[i]);
            alphas[i] + (alphas[i + 1] - alphas[i]) * w
        };
        let gap = (s.forces.wing_incidence_rad - want.to_radians()).abs();
        assert!(gap <= 1e-12, "M {m}: incidence off by {gap} rad");
    }
    let one_point = fly(&glide_with(
        "{ incidence_schedule: { elapsed: [0 s], incidence: [6 deg] } }",
    ));
    let constant = fly(&glide_with("{ constant_incidence: 6 deg }"));
    let (a, b) = (event(&one_point, "impact"), event(&constant, "impact"));
    assert_eq!(a.state, b.state);
    assert_eq!(a.time_s, b.time_s);
}

/// Fig. 24's climb begun by a pitch-over at `rate` after the 10 s boost, then a ballistic fall.
fn pitch_over_at(rate: &str) -> Scenario {
    scenario(&format!(
        "vehicle: ../scenarios/vehicles/config-a.yaml
propulsion: ../scenarios/propulsion/case-i.yaml
phases:
  - {{ name: boost, guidance: vertical, until: [ {{ elapsed: 10 s }} ] }}
  - name: climb
    pitch_over: {{ to: 61.11 deg, rate: {rate} }}
    guidance: {{ constant_flight_path_angle: 61.11 deg }}
    until: [ burnout ]
  - {{ name: coast, guidance: ballistic, until: [ impact ] }}
"
    ))
}

/// A pitch-over at 1.5 deg/s from the vertical: theta falls linearly, exactly, and the turn
/// ends at the climb angle, located to 1e-9 s at 10 s + 28.89 s / 1.5; then the climb holds
/// the angle. (At 1 deg/s the wing runs out of air at M 4.3 before the turn ends, and the run
/// warns that the phase ended in its pitch-over.)
#[test]
fn a_pitch_over_at_a_rate_turns_linearly_and_ends_at_its_angle() {
    let sc = pitch_over_at("1.5 deg/s");
    let t = fly(&sc);
    assert!(t.events_named("climb.lift_limited").next().is_none());
    let unfinished = t.warnings.iter().any(|w| w.contains("pitch_over"));
    assert!(!unfinished, "{:?}", t.warnings);
    let end = event(&t, "climb.pitch_over_end");
    let expected = 10.0 + (90.0 - 61.11) / 1.5;
    assert!(
        (end.time_s - expected).abs() <= 1e-9,
        "ended at {}",
        end.time_s
    );
    for s in t.samples.iter().filter(|s| s.phase == 1) {
        let theta = if s.time_s <= expected {
            (90.0 - 1.5 * (s.time_s - 10.0)).to_radians()
        } else {
            61.11_f64.to_radians()
        };
        let gap = (s.state.flight_path_angle_rad - theta).abs();
        assert!(gap <= 1e-9, "t = {}: theta off by {gap} rad", s.time_s);
    }
}

/// At a load factor the turn's lift is n m g0, downwards, wherever the wing can give it; the
/// Fig. 24 what-if starts lift-limited (too slow at 10 s) and recovers.
#[test]
fn a_pitch_over_at_a_load_factor_pulls_that_load_once_the_wing_can() {
    let sc = bundled("scenarios/whatif/fig24-finite-pitch-over.yaml");
    let t = fly(&sc);
    let limited = event(&t, "climb.lift_limited").time_s;
    let recovered = event(&t, "climb.lift_recovered").time_s;
    let end = event(&t, "climb.pitch_over_end").time_s;
    assert!(limited < recovered && recovered < end);
    let turning = t
        .samples
        .iter()
        .filter(|s| s.phase == 1 && s.time_s > recovered && s.time_s < end);
    let mut n = 0;
    for s in turning {
        let want = -2.0 * s.state.mass_kg * 9.80665;
        let gap = (s.forces.lift_n - want).abs() / want.abs();
        assert!(
            gap <= 1e-9,
            "t = {}: lift {} vs {want}",
            s.time_s,
            s.forces.lift_n
        );
        n += 1;
    }
    assert!(n > 5, "{n} samples in the turn");
}

/// A pitch-over too slow for its phase (1 deg/s: the wing runs out of air at M 4.3, before
/// 61.11 deg) is not silently cut short: the run warns with the angle reached.
#[test]
fn a_pitch_over_unfinished_at_the_phase_end_is_a_warning() {
    let sc = pitch_over_at("1 deg/s");
    let t = fly(&sc);
    assert!(t.events_named("climb.pitch_over_end").next().is_none());
    let warned = t.warnings.iter().any(|w| {
        w.contains("phase 'climb' ended") && w.contains("before its pitch_over reached 61.11 deg")
    });
    assert!(warned, "{:?}", t.warnings);
}

/// The equilibrium glide: zero incidence until theta falls to the glide angle (located to
/// 1e-9 rad), then theta held there exactly wherever the wing can hold it.
#[test]
fn the_equilibrium_glide_enters_at_its_angle_and_holds_it() {
    let sc = bundled("scenarios/whatif/fig24-equilibrium-glide.yaml");
    let t = fly(&sc);
    let target = (-30.0_f64).to_radians();
    let entered = event(&t, "glide.glide_entered");
    assert!((entered.state.flight_path_angle_rad - target).abs() <= 1e-9);
    let recovered = event(&t, "glide.lift_recovered").time_s;
    let glide: Vec<&Sample> = t.samples.iter().filter(|s| s.phase == 2).collect();
    for s in &glide {
        if s.time_s < entered.time_s {
            assert_eq!(s.forces.wing_incidence_rad, 0.0, "t = {}", s.time_s);
        }
        if s.time_s >= recovered {
            let gap = (s.state.flight_path_angle_rad - target).abs();
            assert!(gap <= 1e-9, "t = {}: theta off by {gap} rad", s.time_s);
        }
    }
    assert!(glide.iter().filter(|s| s.time_s > recovered).count() > 3);
}

/// A glide on a Mach schedule with kinks at seven nodes flies one cell of it at a time (the
/// nodes are joins of its piece of the Mach range, each cell's line continued past them):
/// its range at rtol = atol = 1e-10 lies within 1e-3 m of its value at 1e-12 (1.3e-4 m
/// measured, as when the nodes were watched as they are), and the flight costs at most 1,900
/// RHS evaluations (1,725 measured; 2,432 when the steps met the kinks and located them on
/// exact trial steps).
#[test]
fn a_mach_schedule_glide_flies_one_cell_at_a_time() {
    let glide = |tol: f64| {
        let mut sc = glide_with(
            "{ incidence_schedule: { mach: [0.5, 1, 2, 3, 4, 5, 6], \
             incidence: [10 deg, 12 deg, 9 deg, 7 deg, 5 deg, 4 deg, 3 deg] } }",
        );
        (sc.solver.rtol, sc.solver.atol) = (tol, tol);
        fly(&sc)
    };
    let range = |t: &wingrange::sim::Trajectory| event(t, "impact").state.range_m;
    let (nominal, reference) = (glide(1e-10), glide(1e-12));
    let gap = (range(&nominal) - range(&reference)).abs();
    assert!(gap < 1e-3, "{gap} m");
    let rhs: u64 = (nominal.phases.iter())
        .map(|p| p.stats.rhs_evaluations + p.event_location_stats.rhs_evaluations)
        .sum();
    assert!(rhs <= 1_900, "{rhs} RHS evaluations");
}
