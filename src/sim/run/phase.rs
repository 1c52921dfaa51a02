//! One phase, flown leg by leg: the set-up at its start, one `match` on each leg's
//! [`LegStop`], one helper that records a leg's steps, and the phase's record at its end.
//!
//! Post-conditions of [`Runner::fly_phase`]: every accepted step of every leg is recorded
//! once (a leg's first point is the previous leg's last); the phase's end event is recorded
//! at the returned time and state; the phase's [`PhaseRecord`] carries the work of its legs
//! and of its event location.

use super::aim::aimed_end;
use super::leg_pieces::LegPieces;
use super::{
    LegStop, PITCH_OVER_DONE_RAD, PhaseLog, PitchingOver, Runner, SimError, enter, next_timed_stop,
};
use crate::guidance::{self, Mode, Switch, ToMode, pitch_over};
use crate::scenario::{MAX_STORED_STEPS, Phase};
use crate::sim::dynamics::{Dynamics, PhaseSchedule, State, StateVector};
use crate::sim::events::crosses;
use crate::sim::integrate::{EventFunction, Leg, StepPoint};
use crate::sim::record::{PhaseEnd, PhaseRecord, Sample};
use crate::sim::watch::{LegMemo, Role, watch_list};

/// Known times closer than this to the flight's time `t_s`, s, are reached at it: 64
/// rounding errors of `t_s` (of 1 s below it), far below any step the integrator can take
/// (ode_solvers refuses steps under 10 rounding errors of the time).
fn coincident_s(t_s: f64) -> f64 {
    64.0 * f64::EPSILON * t_s.abs().max(1.0)
}

/// Where the phase being flown is: the state between legs.
struct PhaseFlight {
    t: f64,
    y: StateVector,
    mode: Mode,
    /// The finite pitch-over still turning, if any.
    pitching: Option<PitchingOver>,
    /// The next leg's first trial step: the last free step of the previous leg.
    step_hint: Option<f64>,
    /// The known time last reached without a leg: the same one again means no progress.
    reached_without_leg: Option<f64>,
    /// The pieces the next leg departs into, when a breakpoint has chosen them.
    next_pieces: Option<LegPieces>,
    /// The derivative at (`t`, `y`), when the last leg's end or location read it.
    rate: Option<StateVector>,
    /// The last leg's start, with its derivative, if known ([`aimed_end`]).
    last_start: Option<StepPoint>,
    /// Whether the last leg ended at an end of its piece of the Mach or incidence range:
    /// only such a leg's successor is aimed ([`aimed_end`]; an aimed leg that ended before
    /// its join is not, nor one that follows another kind of stop).
    at_join: bool,
    log: PhaseLog,
}

impl Runner<'_> {
    /// Fly phase `k` from (`t`, `state`); returns the time, state and reason at its end.
    pub(super) fn fly_phase(
        &mut self,
        k: usize,
        t: f64,
        state: State,
    ) -> Result<(f64, State, PhaseEnd), Box<SimError>> {
        let start = t;
        let mut flight = self.begin_phase(k, t, state)?;
        let end = loop {
            if let Some(end) = self.next_leg(k, start, &mut flight)? {
                break end;
            }
        };
        self.finish_phase(k, start, &flight, end);
        Ok((flight.t, self.scaling.to_state(&flight.y), end))
    }

    /// Phase `k` entered at (`t`, `state`): staged, turned, held on the pad, its schedule
    /// and pitch-over set, its first mode chosen.
    fn begin_phase(
        &mut self,
        k: usize,
        t: f64,
        state: State,
    ) -> Result<PhaseFlight, Box<SimError>> {
        let phase = &self.sc.phases[k];
        let start = t;
        let state = self.stage(k, t, state)?;
        let state = enter(phase, state).map_err(|r| self.fail(&phase.name, t, state, r))?;
        let (t, state) = self.hold_on_pad(k, t, state)?;
        let y = self.scaling.to_vector(&state);
        self.schedule = phase.guidance.schedule().map(|schedule| PhaseSchedule {
            schedule,
            phase_start_s: start,
        });
        let pitching = phase
            .pitch_over
            .filter(|p| (p.to_rad - state.flight_path_angle_rad).abs() > PITCH_OVER_DONE_RAD)
            .map(|p| (p, pitch_over::turn_mode(&p, state.flight_path_angle_rad)));
        let mode = self.initial_mode(k, (t, &y), pitching);
        Ok(PhaseFlight {
            t,
            y,
            mode,
            pitching,
            step_hint: None,
            reached_without_leg: None,
            next_pieces: None,
            rate: None,
            last_start: None,
            at_join: false,
            log: PhaseLog::default(),
        })
    }

    /// Fly one leg of phase `k` (started at `start`), record it, and handle why it stopped;
    /// returns the phase's end if the leg ended the phase.
    fn next_leg(
        &mut self,
        k: usize,
        start: f64,
        flight: &mut PhaseFlight,
    ) -> Result<Option<PhaseEnd>, Box<SimError>> {
        let phase = &self.sc.phases[k];
        let chosen = flight.next_pieces.take();
        let dynamics = self.leg_dynamics_reusing(flight.mode, (flight.t, &flight.y), chosen);
        let (t_stop, timed) = next_timed_stop(self.engine, phase, start, flight.t);
        if t_stop - flight.t <= coincident_s(flight.t) {
            // Two known times a few rounding errors apart (a segment's end summed from
            // durations, a phase's end from its start): no step fits between them, so the
            // later is reached where the flight is. Reaching it moves the flight on (the next
            // segment, node or phase); the same time twice would be a loop.
            if flight.reached_without_leg == Some(t_stop) {
                return Err(self.fail(
                    &phase.name,
                    t_stop,
                    self.scaling.to_state(&flight.y),
                    "the flight reached the same known time twice without moving on (a \
                     segment's end, a schedule node or a phase end): please report this \
                     scenario"
                        .into(),
                ));
            }
            flight.reached_without_leg = Some(t_stop);
            let sample = Sample::observe(t_stop, k, &flight.y, &dynamics);
            flight.t = t_stop;
            return self.timed_end(k, timed, &dynamics, (sample, &flight.y));
        }
        let switches = match flight.pitching {
            Some((pitch_over, turn)) => pitch_over::switches(&pitch_over, turn, flight.mode),
            None => guidance::switches(&phase.guidance, flight.mode),
        };
        let memo = LegMemo::default();
        let watch = watch_list(phase, &switches, &dynamics, &memo);
        let from = (flight.t, flight.y);
        let start = StepPoint {
            t: flight.t,
            y: flight.y,
            f: flight.rate,
        };
        let aim = (flight.at_join)
            .then(|| aimed_end(&watch, &start, flight.last_start.as_ref(), flight.step_hint))
            .flatten()
            .filter(|&aim| aim < t_stop);
        flight.last_start = Some(start);
        let leg_stop = aim.unwrap_or(t_stop);
        let (leg, stop, location) =
            self.fly_leg(phase, &dynamics, from, (leg_stop, flight.step_hint), &watch)?;
        // An aimed leg's last step was cut to reach the aimed time: the one before it is the
        // controller's.
        let cut = aim.is_some_and(|aim| leg.times.last() == Some(&aim));
        let hint = if cut {
            leg.step_from_end(2)
        } else {
            leg.step_hint()
        };
        flight.step_hint = hint.or(flight.step_hint);
        flight.at_join = match &stop {
            LegStop::Located(found, Role::Breakpoint) => {
                watch[found.index].aim_window_s().is_some()
            }
            _ => false,
        };
        flight.rate = match &stop {
            LegStop::Located(found, _) => found.rate,
            _ => leg.rates.last().copied().flatten(),
        };
        flight.log.stats.add(leg.stats);
        flight.log.location_stats.add(location);
        self.check_storage(phase, from, &leg)?;
        let located = match &stop {
            LegStop::Located(found, _) => Some((found.time_s, found.state)),
            _ => None,
        };
        self.locate_extrema(k, &leg, located, &dynamics)?;
        self.dense_output(k, &leg, located, &dynamics)?;
        let end_sample = self.record_leg(k, &leg, &stop, leg_stop, &dynamics, flight);
        match (stop, end_sample) {
            // An aimed end reached before the join: the next leg is aimed again.
            (LegStop::Reached, Some(_)) if aim.is_some() => Ok(None),
            (LegStop::Reached, Some(sample)) => {
                self.timed_end(k, timed, &dynamics, (sample, &flight.y))
            }
            (LegStop::Located(_, Role::Breakpoint), Some(_)) => {
                self.switch_at_breakpoint(k, (&dynamics, &switches), flight)?;
                Ok(None)
            }
            (LegStop::Located(_, role), Some(sample)) => self.on_located(k, role, sample, flight),
            _ => Ok(None),
        }
    }

    /// Refuse a leg that would store more than [`MAX_STORED_STEPS`] steps in the run.
    fn check_storage(
        &self,
        phase: &Phase,
        (t, y): (f64, StateVector),
        leg: &Leg,
    ) -> Result<(), Box<SimError>> {
        if self.traj.samples.len() as u64 + leg.states.len() as u64 <= MAX_STORED_STEPS {
            return Ok(());
        }
        Err(self.fail(
            &phase.name,
            t,
            self.scaling.to_state(&y),
            format!(
                "the run would store more than {MAX_STORED_STEPS} steps (memory and \
                 trajectory.csv grow with each): shorten the flight, raise \
                 solver.max_step, or loosen solver.rtol"
            ),
        ))
    }

    /// Record the leg's accepted steps and move `flight` to where the next leg starts: the
    /// leg's end time (`Reached`), the located event (`Located`; the step past it is not
    /// part of the flight), or the last step (`Unconfirmed`). Returns the sample recorded at
    /// a reached time or a located event.
    fn record_leg(
        &mut self,
        k: usize,
        leg: &Leg,
        stop: &LegStop,
        t_stop: f64,
        dynamics: &Dynamics<'_>,
        flight: &mut PhaseFlight,
    ) -> Option<Sample> {
        let n = leg.states.len();
        let last = leg.states.last().copied().unwrap_or(flight.y);
        let end = match stop {
            LegStop::Unconfirmed => {
                self.record_steps(leg, n, k, dynamics);
                (flight.t, flight.y) = (leg.times[n - 1], last);
                return None;
            }
            LegStop::Reached => (t_stop, last),
            LegStop::Located(found, _) => (found.time_s, found.state),
        };
        self.record_steps(leg, n.saturating_sub(1), k, dynamics);
        (flight.t, flight.y) = end;
        let sample = Sample::observe(end.0, k, &end.1, dynamics);
        self.push_sample(sample);
        Some(sample)
    }

    /// Handle a located crossing of a watched function with `role`, recorded at `sample`:
    /// a guidance mode change, a notice, or the phase's end.
    fn on_located(
        &mut self,
        k: usize,
        role: Role,
        sample: Sample,
        flight: &mut PhaseFlight,
    ) -> Result<Option<PhaseEnd>, Box<SimError>> {
        let end = match role {
            // Handled by [`Self::switch_at_breakpoint`].
            Role::Breakpoint => None,
            Role::Switch(switch) => {
                self.take_switch(k, &switch, flight)?;
                None
            }
            Role::Notice(event) => {
                self.notice(k, event, sample);
                None
            }
            Role::End(condition) => Some(PhaseEnd::Condition(condition)),
            Role::Ground => Some(PhaseEnd::Ground),
        };
        if let Some(end) = end {
            self.push_end_event(k, end, sample);
        }
        Ok(end)
    }

    /// Enter the mode `switch` leads to where `flight` is, and record the switch.
    fn take_switch(
        &mut self,
        k: usize,
        switch: &Switch,
        flight: &mut PhaseFlight,
    ) -> Result<(), Box<SimError>> {
        let (t, y) = (flight.t, flight.y);
        if switch.to == ToMode::PhaseLaw {
            flight.pitching = None;
        }
        flight.mode = self.switch_mode(k, switch, (t, &y), &mut flight.log)?;
        flight.rate = None;
        let sample = Sample::observe(t, k, &y, &self.dynamics(flight.mode, t));
        self.push_phase_event(k, switch.event, sample);
        Ok(())
    }

    /// At a located breakpoint the next leg evaluates other formulas (its piece of the
    /// atmosphere or of the Mach range). A guidance switch whose value jumps across its
    /// threshold there is taken there, as the model would take it within a step of the
    /// join: the maximum-L/D law's incidence becomes unreachable where the transonic
    /// bridge's induced drag ends at M 0.8, and the wing must go to alpha_max. `before` is
    /// the ending leg's right-hand side and the switches it watched.
    fn switch_at_breakpoint(
        &mut self,
        k: usize,
        (before, switches): (&Dynamics<'_>, &[Switch]),
        flight: &mut PhaseFlight,
    ) -> Result<(), Box<SimError>> {
        let after = self.leg_dynamics(flight.mode, (flight.t, &flight.y));
        let s = self.scaling.to_state(&flight.y);
        let value =
            |d: &Dynamics<'_>, switch: &Switch| switch.value.value(&d.flight(flight.t, &s).0);
        let jumped = switches.iter().find(|switch| {
            crosses(
                value(before, switch),
                value(&after, switch),
                switch.direction,
            )
        });
        match jumped {
            Some(switch) => self.take_switch(k, switch, flight),
            None => {
                flight.next_pieces = Some(LegPieces::of(&after, (flight.t, &flight.y)));
                Ok(())
            }
        }
    }

    /// Phase `k`'s record (and a warning for a pitch-over it did not finish).
    fn finish_phase(&mut self, k: usize, start: f64, flight: &PhaseFlight, end: PhaseEnd) {
        let phase = &self.sc.phases[k];
        if let Some((pitch_over, _)) = flight.pitching {
            self.traj.warnings.push(format!(
                "phase '{}' ended at t = {:.3} s before its pitch_over reached {} deg (theta \
                 is {:.3} deg): the turn is too slow for the phase (a higher rate or load \
                 factor, or a longer phase)",
                phase.name,
                flight.t,
                pitch_over.to_rad.to_degrees(),
                self.scaling
                    .to_state(&flight.y)
                    .flight_path_angle_rad
                    .to_degrees()
            ));
        }
        self.traj.phases.push(PhaseRecord {
            name: phase.name.clone(),
            guidance: phase.guidance.name(),
            start_s: start,
            end_s: flight.t,
            end_reason: end,
            stats: flight.log.stats,
            event_location_stats: flight.log.location_stats,
        });
    }
}
