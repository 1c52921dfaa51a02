//! Known times a few rounding errors apart. A thrust segment's end and a phase's end are
//! both known times; when they differ by a rounding error no integrator step fits between
//! them. Found by a Monte Carlo of configuration B with Case III whose burn rate was
//! dispersed: 271 of 2,000 members failed with a step-size underflow at t = 10 s, where the
//! 10 s boost segment ended at 10 s x r / r (10 s - 2e-15 s for some r) and the boost
//! phase at 10 s.

#[allow(dead_code)] // each test binary uses some of the shared helpers
mod common;

use common::{event, fly, scenario};
use std::path::Path;
use wingrange::scenario::LoadOptions;
use wingrange::scenario::overrides::{FieldPath, Override, load_with_overrides};

/// A segment written with a duration lasts that duration exactly, whatever its burn rate;
/// the Case III boost of the failing members now flies.
#[test]
fn a_written_duration_is_kept_exactly_at_any_burn_rate() {
    let file = Path::new("scenarios/thesis/vertical-a-case-iii.yaml");
    for rate in [
        "262.7 lb/s",
        "262.83386003192675 lb/s",
        "261.3517158286531 lb/s",
    ] {
        let set = Override::new(
            FieldPath::parse("propulsion.segments[0].burn_rate").expect("path"),
            rate,
            "test".into(),
        )
        .expect("override");
        let sc = load_with_overrides(file, &LoadOptions::default(), &[set])
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(sc.program.segments[0].end_s, 10.0, "{rate}");
        let t = fly(&sc);
        assert!(event(&t, "impact").time_s > 500.0, "{rate}");
    }
}

/// The `propulsion:` and `atmosphere:` lines of the tests' scenarios: segments of 0.1 s,
/// 0.2 s and the rest at Case I's burn rate and nozzle, the second ending at 0.1 s + 0.2 s =
/// 0.30000000000000004 s.
fn summed_segments() -> String {
    let nozzle = "thrust: { nozzle: { velocity_thrust: 58000 lbf, exit_pressure: 6.3 psi, \
                  exit_area: 700 in^2 } }";
    format!(
        "propulsion:
  segments:
    - {{ name: a, burn_rate: 262.5 lb/s, duration: 0.1 s, {nozzle} }}
    - {{ name: b, burn_rate: 262.5 lb/s, duration: 0.2 s, {nozzle} }}
    - {{ name: c, burn_rate: 262.5 lb/s, {nozzle} }}
atmosphere: us1976"
    )
}

/// A segment's end summed from durations (0.1 s + 0.2 s = 0.30000000000000004 s) a rounding
/// error after a phase's end (0.3 s): the next phase reaches the segment's end where it
/// starts, instead of failing on a leg no step fits in.
#[test]
fn a_segment_end_a_rounding_error_after_a_phase_end_is_reached_where_the_flight_is() {
    let sc = scenario(&format!(
        "vehicle: ../scenarios/vehicles/config-d.yaml
{}
phases:
  - {{ name: one, guidance: vertical, until: [ {{ time: 0.3 s }} ] }}
  - {{ name: two, guidance: vertical, until: [ burnout ] }}
record:
  - {{ quantity: altitude, at: burnout, unit: m }}
",
        summed_segments()
    ));
    assert_eq!(sc.program.segments[1].end_s, 0.1 + 0.2);
    assert!(sc.program.segments[1].end_s > 0.3);
    let t = fly(&sc);
    let phase_end = event(&t, "one.end");
    let segment_end = event(&t, "b.burnout");
    assert_eq!(phase_end.time_s, 0.3);
    assert_eq!(segment_end.time_s, 0.1 + 0.2);
    assert_eq!(segment_end.state.altitude_m, phase_end.state.altitude_m);
    assert!(event(&t, "burnout").time_s > 30.0);
}

/// A phase begun at a segment's end summed from durations (0.1 s + 0.2 s) with a schedule in
/// time since the phase began: its node at 0.1 s is reached at 0.30000000000000004 s + 0.1 s
/// = 0.4 s, where 0.4 s - 0.30000000000000004 s rounds below 0.1 s. Nodes and segment ends
/// are compared in time since launch, the sums a leg stops at, so the flight goes on to the
/// next node instead of finding the same one again (a leg of no length: a step-size
/// underflow before).
#[test]
fn a_schedule_node_reached_in_a_phase_begun_at_a_summed_time_is_passed() {
    let sc = scenario(&format!(
        "vehicle: ../scenarios/vehicles/config-a.yaml
{}
phases:
  - {{ name: one, guidance: vertical, until: [ segment_burnout ] }}
  - {{ name: two, guidance: vertical, until: [ segment_burnout ] }}
  - name: three
    turn_to: 80 deg
    guidance: {{ incidence_schedule: {{ elapsed: [0 s, 0.1 s, 0.2 s, 2 s], incidence: [0 deg, 1 deg, 2 deg, 0 deg] }} }}
    until: [ {{ elapsed: 5 s }} ]
record:
  - {{ quantity: altitude, at: three.end, unit: m }}
",
        summed_segments()
    ));
    let start = sc.program.segments[1].end_s;
    assert!(
        (start + 0.1) - start < 0.1,
        "the rounding this test is about"
    );
    let t = fly(&sc);
    let end = event(&t, "three.end");
    assert_eq!(end.time_s, start + 5.0);
    assert!(end.state.altitude_m > 0.0);
}
