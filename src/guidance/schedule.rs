//! Scheduled steering: `incidence_schedule` and `pitch_program` read an angle from a table
//! ([`crate::scenario::Schedule`]).
//!
//! - `incidence_schedule`: the wing incidence alpha_w(t) or alpha_w(M), the body at zero
//!   angle of attack and the thrust along the path (Section II, assumption 3), for what-if
//!   steering a climb or glide law does not give.
//! - `pitch_program`: the attitude phi(t), the thrust direction above the local horizontal.
//!   The angle of attack is alpha = phi - theta; the thrust F acts along the body axis, so
//!   the equations of motion (Section VII) gain its normal component:
//!   m dV/dt = F cos(alpha) - D - m g sin(theta),
//!   m V dtheta/dt = F sin(alpha) + L - m g cos(theta) (+ the round-Earth term),
//!   with C_D and C_L the vehicle's at alpha (for the build-up, alpha is taken as the wing
//!   incidence: the body's own lift at incidence is not modelled, as the thesis's build-up
//!   has the body at zero angle of attack). This is how a wingless rocket such as the A-4 is
//!   steered off the vertical: by turning its thrust.
//!
//! A table is piecewise linear, so the commanded angle is continuous in time (or Mach) and
//! each law is one mode. The integrator never steps across a kink: a time schedule's nodes
//! are leg boundaries, and a Mach schedule's are joins of the leg's piece of the Mach range
//! ([`crate::aero::MachPiece`]), so a leg reads one cell's line, continued past its nodes,
//! and watches the nodes as breakpoints.

use crate::scenario::{Schedule, ScheduleAxis};

/// The time since launch of the first node of `schedule` (time schedules only) after `t_s`,
/// in a phase begun at `phase_start_s`: the time a leg should stop at. Compared in time
/// since launch, the sum the leg stops at, so a leg stopped on a node finds the next one.
pub fn next_node_s(schedule: &Schedule, phase_start_s: f64, t_s: f64) -> Option<f64> {
    match schedule.axis {
        ScheduleAxis::Elapsed => (schedule.at.iter())
            .map(|&node| phase_start_s + node)
            .find(|&at| at > t_s),
        ScheduleAxis::Mach => None,
    }
}

/// The Mach numbers at which `schedule` has a kink (Mach schedules only): the joins of the
/// pieces of the Mach range a leg flying it is locked to.
pub fn mach_nodes(schedule: &Schedule) -> &[f64] {
    match schedule.axis {
        ScheduleAxis::Mach => &schedule.at,
        ScheduleAxis::Elapsed => &[],
    }
}

/// The scheduled angle, rad, at `elapsed_s` into the phase and Mach `mach`, a Mach
/// schedule read by the cell that holds `branch_mach` (the leg's piece of the Mach range:
/// [`crate::aero::FlightCondition::branch_mach`]).
pub fn angle(schedule: &Schedule, elapsed_s: f64, (mach, branch_mach): (f64, f64)) -> f64 {
    match schedule.axis {
        ScheduleAxis::Elapsed => schedule.angle_at(elapsed_s),
        ScheduleAxis::Mach => schedule.angle_in_cell(mach, branch_mach),
    }
}
