//! Interior extrema located exactly: the maxima and minima a scenario's checks and records
//! ask for, found between two accepted steps as the root of the quantity's time derivative.
//!
//! For a state component (altitude, range, velocity, flight-path angle, mass, impulse),
//! dq/dt is that component of the equations of motion, f(y). For any other quantity q(y)
//! (a column of a sample the forces give), dq/dt = grad q . f(y) is taken as the central
//! difference of q along the flow, (q(y + h f) - q(y - h f)) / (2 h), with
//! h = [`SLOPE_STEP_S`]: its truncation error is O(h^2 q''') and its round-off about
//! eps |q| / h, so the root in time is off by that over |q''|, and the extremum's value by
//! a term of second order in it. A sign change of dq/dt
//! between two steps (falling for a maximum, rising for a minimum) is located by
//! [`locate_first`], with the method's own one-step interpolant, to 1e-10 s. The integration
//! itself is not changed: the steps and the located events are the run's as before. At an
//! accepted point f(y) is the one the solver computed there ([`Leg::rates`]), not evaluated
//! again.

use super::{Runner, SimError};
use crate::scenario::{Direction, Location, Method, QuantityName};
use crate::sim::continuous_extension::DenseStep;
use crate::sim::dynamics::{Dynamics, StateVector};
use crate::sim::events::crosses;
use crate::sim::integrate::{EventFunction, Leg, LegFailure, LegOptions, StepPoint, integrate_leg};
use crate::sim::locate::{Trials, extension_of, locate_first};
use crate::sim::record::Sample;

/// Time step of the central difference along the flow, s.
const SLOPE_STEP_S: f64 = 1e-3;

/// The time derivative of one quantity, whose zero in `direction` is an extremum.
struct Slope<'a> {
    dynamics: &'a Dynamics<'a>,
    quantity: QuantityName,
    phase: usize,
    direction: Direction,
}

impl Slope<'_> {
    /// The slope at an accepted point, from the derivative the solver computed there when it
    /// did (every accepted step's end), else from one evaluation.
    fn at(&self, p: &StepPoint) -> f64 {
        let f = p.f.unwrap_or_else(|| {
            let mut f = StateVector::zeros();
            self.dynamics.vector_derivative(p.t, &p.y, &mut f);
            f
        });
        self.with_rate(p.t, &p.y, &f)
    }

    /// The slope at (`t`, `y`), where the state's derivative is `f`.
    fn with_rate(&self, t: f64, y: &StateVector, f: &StateVector) -> f64 {
        // The scaled state is linear in the physical one, so its rate converts as it does.
        let rate = self.dynamics.scaling.to_state(f);
        match self.quantity {
            QuantityName::Altitude => return rate.altitude_m,
            QuantityName::Range => return rate.range_m,
            QuantityName::Velocity => return rate.velocity_m_s,
            QuantityName::FlightPathAngle => return rate.flight_path_angle_rad,
            QuantityName::Mass => return rate.mass_kg,
            QuantityName::TotalImpulse => return rate.impulse_n_s,
            _ => {}
        }
        let q = |h: f64| {
            Sample::observe(t + h, self.phase, &(y + f * h), self.dynamics).quantity(self.quantity)
        };
        (q(SLOPE_STEP_S) - q(-SLOPE_STEP_S)) / (2.0 * SLOPE_STEP_S)
    }
}

impl EventFunction for Slope<'_> {
    fn value(&self, t: f64, y: &StateVector) -> f64 {
        self.at(&StepPoint { t, y: *y, f: None })
    }
    fn direction(&self) -> Direction {
        self.direction
    }
}

/// The (quantity, direction) pairs the scenario's checks and records ask the extremum of
/// (the direction the derivative crosses zero in: falling for a maximum).
pub(super) fn requested(sc: &crate::scenario::Scenario) -> Vec<(QuantityName, Direction)> {
    let checks = sc.checks.iter().filter_map(|c| match &c.measure {
        crate::scenario::Measure::Run { quantity, at } => Some((*quantity, at)),
        crate::scenario::Measure::Model(_) | crate::scenario::Measure::Study(_) => None,
    });
    let records = sc.records.iter().map(|r| (r.quantity, &r.at));
    let mut out = Vec::new();
    for (quantity, at) in checks.chain(records) {
        let Some(max) = at.extremum() else { continue };
        let direction = if max {
            Direction::Falling
        } else {
            Direction::Rising
        };
        // Time only grows: its extrema are the run's ends.
        if quantity != QuantityName::Time && !out.contains(&(quantity, direction)) {
            out.push((quantity, direction));
        }
    }
    out
}

impl Runner<'_> {
    /// Locate the interior extrema of phase `k`'s leg between its steps (up to `end`, the
    /// located event the leg stopped at, when it did) and keep them in the trajectory.
    pub(super) fn locate_extrema(
        &mut self,
        k: usize,
        leg: &Leg,
        end: Option<(f64, StateVector)>,
        dynamics: &Dynamics<'_>,
    ) -> Result<(), Box<SimError>> {
        if self.extrema.is_empty() || leg.states.is_empty() {
            return Ok(());
        }
        let points = super::leg_points(leg, end);
        let phase = &self.sc.phases[k].name;
        for &(quantity, direction) in &self.extrema {
            let slope = Slope {
                dynamics,
                quantity,
                phase: k,
                direction,
            };
            let values: Vec<f64> = points.iter().map(|p| slope.at(p)).collect();
            for (i, pair) in values.windows(2).enumerate() {
                if !crosses(pair[0], pair[1], direction) {
                    continue;
                }
                let step = (points[i], points[i + 1]);
                let extension = (self.step_extension(leg, i, dynamics))
                    .map_err(|f| self.leg_failure(phase, f, &points[i].y))?;
                let trials = extension
                    .as_ref()
                    .map_or(Trials::Stages(None), Trials::Extension);
                let found = locate_first(&self.sc.solver, dynamics, step, trials, &[&slope], None)
                    .map_err(|f| self.leg_failure(phase, f, &points[i].y))?;
                if let Some(found) = found {
                    let sample = Sample::observe(found.time_s, k, &found.state, dynamics);
                    self.traj.extrema.push(sample);
                }
            }
        }
        Ok(())
    }

    /// The continuous extension of `leg`'s accepted step from point `i` to point `i + 1`
    /// (the whole step, also when a located event cut it short), from that step taken again
    /// from point `i` with its stages kept (twelve evaluations: the step was accepted, so
    /// it is taken again as it was); `None` where the settings locate on exact trial steps.
    fn step_extension(
        &self,
        leg: &Leg,
        i: usize,
        dynamics: &Dynamics<'_>,
    ) -> Result<Option<DenseStep>, LegFailure> {
        let settings = &self.sc.solver;
        if (settings.method, settings.location) != (Method::Dop853, Location::Interpolant) {
            return Ok(None);
        }
        let a = leg.point(i);
        let t_b = leg.times[i + 1];
        let again = LegOptions {
            first_step: Some(t_b - a.t),
            keep_last_stages: true,
        };
        let one = integrate_leg(settings, dynamics, (a.t, a.y), t_b, &[], again)?;
        let (Some(stages), Some(&y_b), [_, _]) = (
            one.last_stages.as_ref(),
            one.states.last(),
            one.times.as_slice(),
        ) else {
            return Ok(None);
        };
        let Some(fa) = one.rates[0].or(a.f) else {
            return Ok(None);
        };
        Ok(extension_of(
            settings,
            dynamics,
            (&a, &fa),
            (t_b, &y_b),
            stages,
        ))
    }
}
