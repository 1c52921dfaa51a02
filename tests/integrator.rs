//! The integrator keeps its order on a right-hand side that reads the time (a pitch program
//! in time since the phase began): ode_solvers 0.6.2's DOP853 evaluates its 12th stage at
//! the wrong time, which wingrange avoids by integrating such legs in autonomous form
//! (`sim::integrate`, `Timed`).

#[allow(dead_code)] // each test binary uses some of the shared helpers
mod common;

use common::{bundled, event, fly};
use wingrange::scenario::Method;

/// The A-4's 50 s pitch program takes a few hundred steps, not tens of thousands (19,555
/// accepted steps with the stage at the wrong time), and its range at the default tolerance
/// lies within 5e-9 of Dopri5's at 1e-12 (2.5e-9 measured; 2.0e-8 with the stage at the
/// wrong time).
#[test]
fn a_pitch_program_in_time_is_flown_at_the_methods_order() {
    let mut sc = bundled("scenarios/whatif/a4-pitch-program.yaml");
    let dop853 = fly(&sc);
    let powered = dop853
        .phases
        .iter()
        .find(|p| p.name == "powered")
        .expect("a powered phase");
    assert!(
        powered.stats.accepted_steps < 500,
        "{} steps",
        powered.stats.accepted_steps
    );
    sc.solver.method = Method::Dopri5;
    sc.solver.rtol = 1e-12;
    sc.solver.atol = 1e-12;
    let dopri5 = fly(&sc);
    let range = |t| event(t, "impact").state.range_m;
    let (a, b) = (range(&dop853), range(&dopri5));
    assert!(((a - b) / b).abs() < 5e-9, "{a} against {b}");
}
