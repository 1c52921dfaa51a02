//! The pad hold: a vehicle at rest on the surface stays there until its thrust exceeds its
//! weight.
//!
//! On the pad the state does not move: V = 0, y = 0, and the ground carries whatever part of
//! the weight the thrust does not (the reaction of the pad). Only the propellant burns:
//! dm/dt = -mdot, dI/dt = F. Within one segment F is constant on the pad (the nozzle law at
//! the surface pressure) and m falls linearly, so the liftoff, F = m g, is found in closed
//! form: t_liftoff = t + (m - F/g) / mdot. At liftoff dV/dt = F/m - g = 0 and then grows as
//! the mass falls (vertical flight: thesis Section VII with theta = 90 deg). A hold that
//! outlasts the last segment is the error "never lifts off".

use super::{Runner, SimError, State};
use crate::guidance::Mode;
use crate::scenario::{EndCondition, Phase, event_names};
use crate::sim::record::Sample;

/// `s` after burning on the pad for `dt` at thrust `thrust_n` and burn rate `mdot`.
fn burnt(mut s: State, thrust_n: f64, mdot: f64, dt: f64) -> State {
    s.mass_kg -= mdot * dt;
    s.impulse_n_s += thrust_n * dt;
    s
}

impl Runner<'_> {
    /// Hold phase `k` on the pad from (`t`, `state`) until liftoff; returns the liftoff time
    /// and state (unchanged when the phase does not start on the pad). The liftoff is
    /// recorded: as `liftoff`, or as a name of the launch event when it is immediate.
    pub(super) fn hold_on_pad(
        &mut self,
        k: usize,
        t: f64,
        state: State,
    ) -> Result<(f64, State), Box<SimError>> {
        // The flight's first phase at launch, by the rule the loader predicts `liftoff` by.
        let phase = &self.sc.phases[k];
        if !(k == 0 && t == 0.0 && event_names::starts_on_pad(&self.sc.initial, phase)) {
            return Ok((t, state));
        }
        let (mut t, mut s) = (t, state);
        let first_ratio = self.thrust_to_weight(t, &s);
        loop {
            let dynamics = self.dynamics(Mode::Vertical, t);
            let f = dynamics.forces(t, &s);
            let Some(segment) = dynamics.segment else {
                return Err(self.never_lifts_off(phase, t, s, first_ratio));
            };
            let (thrust, mdot) = (f.thrust_n, segment.burn_rate_kg_s);
            let lift_mass = thrust / f.gravity_m_s2;
            let segment_end = self.engine.start_s + segment.end_s;
            let t_lift = if s.mass_kg <= lift_mass {
                t
            } else if mdot > 0.0 {
                t + (s.mass_kg - lift_mass) / mdot
            } else {
                f64::INFINITY
            };
            if t_lift < segment_end {
                s = burnt(s, thrust, mdot, t_lift - t);
                t = t_lift;
                self.guard_hold(phase, t, s)?;
                self.record_liftoff(k, t, s);
                return Ok((t, s));
            }
            s = burnt(s, thrust, mdot, segment_end - t);
            t = segment_end;
            self.guard_hold(phase, t, s)?;
            if phase.ends.contains(&EndCondition::SegmentBurnout) {
                let reason = format!(
                    "segment '{}' burns out at t = {t:.3} s with the vehicle still on the pad \
                     (thrust below weight), and the phase ends on `segment_burnout`: end it \
                     on a later event, or raise the thrust",
                    segment.name
                );
                return Err(self.fail(&phase.name, t, s, reason));
            }
            let y = self.scaling.to_vector(&s);
            let sample = Sample::observe(t, k, &y, &self.dynamics(Mode::Vertical, t));
            self.push_sample(sample);
            let name = event_names::segment_burnout(&segment.name);
            self.push_event(name, vec![], sample);
        }
    }

    /// F / (m g) at (`t`, `s`) on the pad (0 with no segment burning).
    fn thrust_to_weight(&self, t: f64, s: &State) -> f64 {
        let f = self.dynamics(Mode::Vertical, t).forces(t, s);
        f.thrust_n / (s.mass_kg * f.gravity_m_s2)
    }

    /// Refuse a hold that outlasts a time end of the phase (its `time`, `elapsed` or time
    /// limit would fall while the vehicle is still on the pad).
    fn guard_hold(&self, phase: &Phase, t: f64, s: State) -> Result<(), Box<SimError>> {
        let limit = (phase.time_limit_s < t).then_some(phase.time_limit_s);
        let timed = phase.ends.iter().find_map(|end| match *end {
            EndCondition::Elapsed(d) | EndCondition::Time(d) if d < t => Some(d),
            _ => None,
        });
        match timed.or(limit) {
            None => Ok(()),
            Some(end) => Err(self.fail(
                &phase.name,
                t,
                s,
                format!(
                    "the phase would end at t = {end} s, while the vehicle is still on the \
                     pad (it lifts off at t = {t:.3} s, when the thrust first exceeds the \
                     weight)"
                ),
            )),
        }
    }

    fn never_lifts_off(&self, phase: &Phase, t: f64, s: State, first: f64) -> Box<SimError> {
        let reason = if self.engine.program.segments.is_empty() {
            "the vehicle starts at rest on the pad with no thrust program: it never lifts off \
             (add `propulsion:`, or start it with a speed or an altitude)"
                .to_string()
        } else {
            format!(
                "the vehicle never lifts off: its thrust stays below its weight on the pad \
                 until the last segment burns out (thrust-to-weight ratio {} at ignition, {} \
                 at burnout); raise the thrust or lower the launch mass",
                crate::units::significant(first, 4),
                crate::units::significant(self.last_ratio(&s), 4)
            )
        };
        self.fail(&phase.name, t, s, reason)
    }

    /// F / (m g) of the last segment at its burnout mass `s`.
    fn last_ratio(&self, s: &State) -> f64 {
        let Some(last) = self.engine.program.segments.last() else {
            return 0.0;
        };
        let t = self.engine.start_s + last.start_s;
        self.thrust_to_weight(t, s)
    }

    /// Record the liftoff of phase `k` at (`t`, `s`): a name of the launch event when the
    /// vehicle lifts off at once, else its own event and sample.
    fn record_liftoff(&mut self, k: usize, t: f64, s: State) {
        let names = [
            event_names::LIFTOFF.to_string(),
            event_names::in_phase(&self.sc.phases[k].name, event_names::LIFTOFF),
        ];
        let launch = self
            .traj
            .events
            .iter_mut()
            .find(|e| e.name == event_names::LAUNCH);
        if let Some(launch) = launch.filter(|e| e.sample.time_s == t) {
            launch.aliases.extend(names);
            return;
        }
        let y = self.scaling.to_vector(&s);
        let sample = Sample::observe(t, k, &y, &self.dynamics(Mode::Vertical, t));
        self.push_sample(sample);
        let [name, alias] = names;
        self.push_event(name, vec![alias], sample);
    }
}
