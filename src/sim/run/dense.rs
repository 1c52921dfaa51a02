//! Dense output: the state every `output.interval` of time since launch, for
//! `trajectory.csv`.
//!
//! A row at time t between two accepted steps t_a < t <= t_b is one Runge-Kutta step of the
//! run's own method from (t_a, y_a) with a step of exactly t - t_a: the step from t_a to t_b
//! was accepted, so the shorter one is too, and y(t) is the integrator's solution at t, of
//! the method's order (the same construction as the event locator's, [`crate::sim::locate`]).
//! The rows are not decimated steps, and the integration itself is unchanged.

use super::{Runner, SimError};
use crate::scenario::MAX_STORED_STEPS;
use crate::sim::dynamics::{Dynamics, StateVector};
use crate::sim::integrate::{Leg, LegOptions, integrate_leg};
use crate::sim::record::Sample;

impl Runner<'_> {
    /// The rows of the output grid that fall in phase `k`'s leg (up to `end`, the located
    /// event it stopped at, when it did), kept in the trajectory.
    pub(super) fn dense_output(
        &mut self,
        k: usize,
        leg: &Leg,
        end: Option<(f64, StateVector)>,
        dynamics: &Dynamics<'_>,
    ) -> Result<(), Box<SimError>> {
        let Some(interval) = self.sc.output_interval_s else {
            return Ok(());
        };
        if leg.states.is_empty() {
            return Ok(());
        }
        let points = super::leg_points(leg, end);
        let phase = &self.sc.phases[k].name;
        for pair in points.windows(2) {
            let ((ta, ya), (tb, yb)) = ((pair[0].t, pair[0].y), (pair[1].t, pair[1].y));
            // Grid times n * interval in (ta, tb].
            let mut n = (ta / interval).floor() + 1.0;
            while n * interval <= tb {
                let t = n * interval;
                let y = if t == tb {
                    yb
                } else {
                    let step = LegOptions::first_step(Some(t - ta));
                    let one = integrate_leg(&self.sc.solver, dynamics, (ta, ya), t, &[], step)
                        .map_err(|f| self.leg_failure(phase, f, &ya))?;
                    one.states.last().copied().unwrap_or(ya)
                };
                if self.traj.dense.len() as u64 >= MAX_STORED_STEPS {
                    let reason = format!(
                        "output.interval of {interval} s would write more than \
                         {MAX_STORED_STEPS} rows: raise the interval"
                    );
                    return Err(self.fail(phase, t, self.scaling.to_state(&y), reason));
                }
                self.traj.dense.push(Sample::observe(t, k, &y, dynamics));
                n += 1.0;
            }
        }
        Ok(())
    }
}
