//! The phase loop.
//!
//! A phase is flown in legs. A leg is one call of the integrator with a fixed right-hand
//! side (one guidance [`Mode`], one thrust segment) and a list of watched functions
//! ([`super::watch`]); it stops at the next known time or just past the first sign change,
//! and the loop ([`phase`]) handles each [`LegStop`] in one `match` arm:
//! - `Reached`: a known time (segment burnout, a time condition, the phase's guard);
//! - `Located`: an event located to 1e-10 s: a phase end, the ground, a guidance switch or
//!   an atmosphere breakpoint, by the watched function's [`Role`];
//! - `Unconfirmed`: a sign change the search could not confirm: the next leg starts at the
//!   step's end.
//!
//! Post-conditions: after a located event the state is the one at the event's located time
//! (on the crossing's far side), and the next leg or phase starts from it exactly. The
//! ground ends the flight in whichever phase reaches it.

use super::dynamics::{Dynamics, Environment, PhaseSchedule, Scaling, State, StateVector};
use super::error::SimError;
use super::integrate::{
    EventFunction, Leg, LegFailure, LegOptions, SolverStats, StepPoint, Stop, integrate_leg,
};
use super::locate::{Located, Trials, locate_first};
use super::record::{EventRecord, PhaseEnd, Sample, Trajectory};
use super::watch::{Role, Watch};
use crate::aero::{IncidencePiece, MachPiece};
use crate::atmosphere::Piece;
use crate::guidance::{self, Mode, Switch, pitch_over, schedule};
use crate::propulsion::{Segment, ThrustProgram};
use crate::scenario::{EndCondition, Phase, PitchOver, Scenario, event_names};
use std::f64::consts::FRAC_PI_2;

mod aim;
mod dense;
mod extrema;
mod leg_pieces;
mod pad;
mod phase;

/// The accepted points of `leg` with the derivatives the solver reported there, its last
/// one replaced by `end` when the leg stopped at a located event (the step past it is not
/// part of the flight).
fn leg_points(leg: &Leg, end: Option<(f64, StateVector)>) -> Vec<StepPoint> {
    let steps = leg.states.len() - usize::from(end.is_some());
    let mut points: Vec<StepPoint> = (0..steps).map(|i| leg.point(i)).collect();
    points.extend(end.map(|(t, y)| StepPoint { t, y, f: None }));
    points
}

/// Why a leg stopped.
#[expect(
    clippy::large_enum_variant,
    reason = "one short-lived value per leg, matched at once: boxing it would allocate per leg"
)]
enum LegStop {
    /// At the leg's planned end time.
    Reached,
    /// At a located crossing of the watched function with this role.
    Located(Located, Role),
    /// Past a sign change the search could not confirm.
    Unconfirmed,
}

/// More guidance mode changes than this within [`CHATTER_WINDOW_S`] are chattering.
const CHATTER_SWITCHES: usize = 50;
const CHATTER_WINDOW_S: f64 = 1.0;
/// A pitch-over entered this close to its angle, rad, is already done: it is skipped.
const PITCH_OVER_DONE_RAD: f64 = 1e-12;

/// Why a leg stopped at a known time.
#[derive(Debug, Default, Clone, Copy)]
struct TimedStops {
    segment_end: bool,
    condition: Option<EndCondition>,
    time_limit: bool,
}

/// The thrust program in use, and the time it started (0, or the staging phase's start).
#[derive(Debug, Clone, Copy)]
struct Engine<'a> {
    program: &'a ThrustProgram,
    start_s: f64,
}

impl<'a> Engine<'a> {
    /// The segment burning at time `t` since launch (at a segment's end, as
    /// [`next_timed_stop`] sums it, the next one).
    fn segment_at(&self, t: f64) -> Option<&'a Segment> {
        let i = self.program.segment_index_at(self.start_s, t)?;
        Some(&self.program.segments[i])
    }
}

/// The next known time at which something happens in `phase`, and what happens there.
fn next_timed_stop(
    engine: Engine<'_>,
    phase: &Phase,
    phase_start: f64,
    t: f64,
) -> (f64, TimedStops) {
    let limit = phase_start + phase.time_limit_s;
    let mut candidates: Vec<(f64, Option<EndCondition>)> = vec![(limit, None)];
    for end in &phase.ends {
        match *end {
            EndCondition::Elapsed(d) => candidates.push((phase_start + d, Some(*end))),
            EndCondition::Time(at) => candidates.push((at.max(t), Some(*end))),
            _ => {}
        }
    }
    let segment_end = engine.segment_at(t).map(|s| engine.start_s + s.end_s);
    let mut t_stop = candidates.iter().map(|c| c.0).fold(f64::INFINITY, f64::min);
    // A schedule's kinks in time: a leg ends at each, so no step straddles one.
    if let Some(node) = phase
        .guidance
        .schedule()
        .and_then(|s| schedule::next_node_s(s, phase_start, t))
    {
        t_stop = t_stop.min(node);
    }
    if let Some(end) = segment_end {
        t_stop = t_stop.min(end);
    }
    let stops = TimedStops {
        segment_end: segment_end == Some(t_stop),
        condition: candidates
            .iter()
            .find(|c| c.0 == t_stop && c.1.is_some())
            .and_then(|c| c.1),
        time_limit: limit == t_stop,
    };
    (t_stop, stops)
}

/// The state as the phase being entered flies it: turned to its `turn_to` angle
/// (instantly, keeping the speed: Section II, assumption 1), and with the sign conventions
/// of vertical flight.
fn enter(phase: &Phase, mut s: State) -> Result<State, String> {
    let (sin, cos) = s.flight_path_angle_rad.sin_cos();
    if phase.guidance.is_vertical() {
        if cos.abs() > 1e-9 && s.velocity_m_s != 0.0 {
            return Err(format!(
                "vertical guidance needs a vertical flight path; theta is {} deg",
                s.flight_path_angle_rad.to_degrees()
            ));
        }
        s.velocity_m_s *= if sin < 0.0 { -1.0 } else { 1.0 };
        s.flight_path_angle_rad = FRAC_PI_2;
        return Ok(s);
    }
    if s.velocity_m_s < 0.0 {
        s.velocity_m_s = -s.velocity_m_s;
        s.flight_path_angle_rad = -s.flight_path_angle_rad;
    }
    if let Some(theta) = phase.turn_to_rad {
        s.flight_path_angle_rad = theta;
    }
    if s.velocity_m_s <= 1e-9 {
        return Err(format!(
            "{} guidance needs a nonzero speed to define the flight path; V = {} m/s",
            phase.guidance.name(),
            s.velocity_m_s
        ));
    }
    if let crate::scenario::GuidanceLaw::ConstantFlightPathAngle { theta_rad, .. } = phase.guidance
        && phase.pitch_over.is_none()
        && (s.flight_path_angle_rad - theta_rad).abs() > 1e-9
    {
        return Err(format!(
            "constant_flight_path_angle holds {} deg but the phase starts at {} deg: add \
             `turn_to: {} deg` to the phase (an instantaneous turn, thesis assumption 1)",
            theta_rad.to_degrees(),
            s.flight_path_angle_rad.to_degrees(),
            theta_rad.to_degrees()
        ));
    }
    Ok(s)
}

/// Work and mode changes of the phase being flown.
#[derive(Default)]
struct PhaseLog {
    stats: SolverStats,
    location_stats: SolverStats,
    switch_times: Vec<f64>,
}

struct Runner<'a> {
    sc: &'a Scenario,
    scaling: Scaling,
    environment: Environment<'a>,
    engine: Engine<'a>,
    traj: Trajectory,
    table_warned: bool,
    /// The schedule of the phase being flown, if its law reads one.
    schedule: Option<PhaseSchedule<'a>>,
    /// The quantities whose interior extrema are located ([`extrema`]).
    extrema: Vec<(crate::scenario::QuantityName, crate::scenario::Direction)>,
}

/// A phase's finite pitch-over while it is being flown: its settings and its turning mode.
type PitchingOver = (PitchOver, Mode);

impl<'a> Runner<'a> {
    fn fail(&self, phase: &str, time_s: f64, state: State, reason: String) -> Box<SimError> {
        Box::new(SimError {
            scenario: self.sc.name.clone(),
            phase: phase.to_string(),
            time_s,
            state,
            reason,
            partial: Trajectory::default(),
        })
    }

    /// A solver failure, with the state at the failure (or at the leg's start, `y`, when
    /// the solver accepted no step).
    fn leg_failure(&self, phase: &str, f: LegFailure, y: &StateVector) -> Box<SimError> {
        let state = self.scaling.to_state(&f.state.unwrap_or(*y));
        self.fail(phase, f.time_s, state, f.reason)
    }

    /// The right-hand side at time `t` in `mode`, over the whole atmosphere's profile (for
    /// single states: samples, probes of the flight condition).
    fn dynamics(&self, mode: Mode, t: f64) -> Dynamics<'a> {
        Dynamics {
            environment: self.environment,
            air: Piece::whole(self.environment.atmosphere),
            mach_piece: MachPiece::WHOLE,
            incidence_piece: IncidencePiece::WHOLE,
            mode,
            segment: self.engine.segment_at(t),
            scaling: self.scaling,
            schedule: self.schedule,
        }
    }

    /// Apply phase `k`'s stage at (`t`, `state`): drop its mass, switch vehicle and program.
    fn stage(&mut self, k: usize, t: f64, mut state: State) -> Result<State, Box<SimError>> {
        let phase = &self.sc.phases[k];
        let Some(stage) = &phase.stage else {
            return Ok(state);
        };
        if let Some(burning) = self.engine.segment_at(t) {
            return Err(self.fail(
                &phase.name,
                t,
                state,
                format!(
                    "the phase stages while segment '{}' still burns: stage after its burnout",
                    burning.name
                ),
            ));
        }
        state.mass_kg -= stage.jettison_kg;
        if let Some(v) = &stage.vehicle {
            self.environment.aerodynamics = &v.aerodynamics;
        }
        if let Some(program) = &stage.program {
            self.engine = Engine {
                program,
                start_s: t,
            };
        }
        let y = self.scaling.to_vector(&state);
        let sample = Sample::observe(t, k, &y, &self.dynamics(Mode::Vertical, t));
        self.push_phase_event(k, event_names::STAGING, sample);
        Ok(state)
    }

    fn push_sample(&mut self, sample: Sample) {
        let aero = self.environment.aerodynamics;
        let f = &sample.forces;
        let phase = &self.sc.phases[sample.phase];
        let alpha = f.wing_incidence_rad;
        if !self.table_warned
            && f.dynamic_pressure_pa > 0.0
            && !aero.covers(f.mach, alpha)
            && aero.has_forces()
        {
            self.table_warned = true;
            self.traj.warnings.push(format!(
                "at t = {:.3} s (phase '{}') Mach {:.3} at incidence {:.3} deg is outside the \
                 aerodynamic model's range; its end values are held",
                sample.time_s,
                phase.name,
                f.mach,
                alpha.to_degrees()
            ));
        }
        self.traj.samples.push(sample);
    }

    /// Samples at the leg's accepted steps `1..end` (its first point is the previous
    /// sample).
    fn record_steps(&mut self, leg: &Leg, end: usize, k: usize, dynamics: &Dynamics<'_>) {
        for i in 1..end {
            let known = leg.forces.get(i).copied().flatten();
            let sample = Sample::observe_with(leg.times[i], k, &leg.states[i], dynamics, known);
            self.push_sample(sample);
        }
    }

    fn push_event(&mut self, name: String, mut aliases: Vec<String>, sample: Sample) {
        let phase = self.sc.phases[sample.phase].name.clone();
        let mut seen = std::collections::BTreeSet::from([name.clone()]);
        aliases.retain(|a| seen.insert(a.clone()));
        self.traj.events.push(EventRecord {
            name,
            aliases,
            phase,
            sample,
        });
    }

    /// An event of phase `k` that does not end it (a guidance mode change).
    fn push_phase_event(&mut self, k: usize, event: &str, sample: Sample) {
        let alias = event_names::in_phase(&self.sc.phases[k].name, event);
        self.push_event(event.to_string(), vec![alias], sample);
    }

    /// A noticed event: recorded, and said in the run's warnings.
    fn notice(&mut self, k: usize, event: &str, sample: Sample) {
        self.push_phase_event(k, event, sample);
        let phase = &self.sc.phases[k];
        self.traj.warnings.push(format!(
            "at t = {:.3} s (phase '{}', guidance {}) the flight-path angle passed 90 deg: the vehicle {event} (a constant-incidence glide entered faster than its equilibrium speed climbs and can loop, the phugoid; a lower max_load_factor limits the pull-up)",
            sample.time_s,
            phase.name,
            phase.guidance.name()
        ));
    }

    /// The event that ends phase `k` on `end`.
    fn push_end_event(&mut self, k: usize, end: PhaseEnd, sample: Sample) {
        let name = end.name();
        let aliases = event_names::phase_end_aliases(&self.sc.phases[k].name, name);
        self.push_event(name.to_string(), aliases, sample);
    }

    /// Integrate one leg from (`t`, `y`) and say why it stopped.
    fn fly_leg(
        &self,
        phase: &Phase,
        dynamics: &Dynamics<'_>,
        (t, y): (f64, StateVector),
        (t_stop, first_step): (f64, Option<f64>),
        watch: &[Watch<'_>],
    ) -> Result<(Leg, LegStop, SolverStats), Box<SimError>> {
        let settings = &self.sc.solver;
        let functions: Vec<&dyn EventFunction> =
            watch.iter().map(|w| w as &dyn EventFunction).collect();
        let options = LegOptions::first_step(first_step);
        let leg = integrate_leg(settings, dynamics, (t, y), t_stop, &functions, options)
            .map_err(|f| self.leg_failure(&phase.name, f, &y))?;
        let last = leg.states.last().copied().unwrap_or(y);
        let stop = match leg.stop {
            Stop::NonFinite => {
                let at = leg.times.last().copied().unwrap_or(t);
                return Err(self.fail(
                    &phase.name,
                    at,
                    self.scaling.to_state(&last),
                    "the state is no longer finite (NaN or infinity)".to_string(),
                ));
            }
            Stop::Reached => (LegStop::Reached, SolverStats::default()),
            Stop::Event => {
                let Some((step_a, step_b)) = leg.last_step() else {
                    return Ok((leg, LegStop::Unconfirmed, SolverStats::default()));
                };
                let trials = Trials::Stages(leg.last_stages.as_ref());
                let known = Some(leg.last_step_values());
                let step = (step_a, step_b);
                let found = locate_first(settings, dynamics, step, trials, &functions, known)
                    .map_err(|f| self.leg_failure(&phase.name, f, &last))?;
                match found {
                    Some(found) => {
                        let stats = found.stats;
                        let role = watch[found.index].role;
                        (LegStop::Located(found, role), stats)
                    }
                    None => (LegStop::Unconfirmed, SolverStats::default()),
                }
            }
        };
        Ok((leg, stop.0, stop.1))
    }

    /// The mode phase `k` starts in at (`t`, `y`), in its pitch-over if `pitching`; a start
    /// in a limited state is recorded.
    fn initial_mode(
        &mut self,
        k: usize,
        (t, y): (f64, &StateVector),
        pitching: Option<PitchingOver>,
    ) -> Mode {
        let law = &self.sc.phases[k].guidance;
        let probe = self.dynamics(Mode::Vertical, t);
        let (flight, _) = probe.flight(t, &self.scaling.to_state(y));
        let (mode, event) = match pitching {
            Some((pitch_over, turn)) => pitch_over::initial_mode(&pitch_over, turn, &flight),
            None => guidance::initial_mode(law, &flight),
        };
        if let Some(event) = event {
            let sample = Sample::observe(t, k, y, &self.dynamics(mode, t));
            self.push_phase_event(k, event, sample);
        }
        mode
    }

    /// Enter the mode `switch` leads to at (`t`, `y`), refusing chattering.
    fn switch_mode(
        &mut self,
        k: usize,
        switch: &Switch,
        (t, y): (f64, &StateVector),
        log: &mut PhaseLog,
    ) -> Result<Mode, Box<SimError>> {
        let phase = &self.sc.phases[k];
        let probe = self.dynamics(Mode::Vertical, t);
        let state = self.scaling.to_state(y);
        let (flight, _) = probe.flight(t, &state);
        let (mode, limited) = switch.to.resolve(&phase.guidance, &flight);
        if let Some(event) = limited {
            let sample = Sample::observe(t, k, y, &self.dynamics(mode, t));
            self.push_phase_event(k, event, sample);
        }
        log.switch_times.push(t);
        let recent = log
            .switch_times
            .iter()
            .rev()
            .take_while(|&&s| t - s <= CHATTER_WINDOW_S)
            .count();
        if recent > CHATTER_SWITCHES {
            return Err(self.fail(
                &phase.name,
                t,
                state,
                format!(
                    "guidance '{}' changed mode {recent} times within {CHATTER_WINDOW_S} s \
                     (chattering; the last change was '{}', into '{}'): the law has no \
                     smooth solution here; check its limits (alpha_max, max_load_factor)",
                    phase.guidance.name(),
                    switch.event,
                    mode.name()
                ),
            ));
        }
        Ok(mode)
    }

    /// The phase end at a known time, if any: a burnout, a time condition, or the guard
    /// declared as a normal end. Reaching an undeclared guard is an error.
    fn timed_end(
        &mut self,
        k: usize,
        timed: TimedStops,
        dynamics: &Dynamics<'_>,
        (sample, y): (Sample, &StateVector),
    ) -> Result<Option<PhaseEnd>, Box<SimError>> {
        let phase = &self.sc.phases[k];
        if let Some(end) = self.segment_end_event(k, timed, dynamics, sample) {
            return Ok(Some(end));
        }
        if let Some(condition) = timed.condition {
            let end = PhaseEnd::Condition(condition);
            self.push_end_event(k, end, sample);
            return Ok(Some(end));
        }
        if !timed.time_limit {
            return Ok(None);
        }
        if phase.ends.contains(&EndCondition::TimeLimit) {
            let end = PhaseEnd::Condition(EndCondition::TimeLimit);
            self.push_end_event(k, end, sample);
            return Ok(Some(end));
        }
        Err(self.fail(
            &phase.name,
            sample.time_s,
            self.scaling.to_state(y),
            format!(
                "the phase reached its time limit of {} s without meeting any of its end \
                 conditions (add `time_limit` to `until` if this is intended, or raise \
                 `time_limit`)",
                phase.time_limit_s
            ),
        ))
    }

    /// Record a segment burnout at `sample` if one happened; returns the phase's end if that
    /// burnout ends the phase.
    fn segment_end_event(
        &mut self,
        k: usize,
        timed: TimedStops,
        dynamics: &Dynamics<'_>,
        sample: Sample,
    ) -> Option<PhaseEnd> {
        if !timed.segment_end {
            return None;
        }
        let phase = &self.sc.phases[k];
        let segment = dynamics.segment?;
        let last = self.engine.program.segments.last().map(|s| &s.name) == Some(&segment.name);
        let own_name = event_names::segment_burnout(&segment.name);
        let ends = |c: EndCondition| phase.ends.contains(&c);
        let phase_end = if last && ends(EndCondition::Burnout) {
            Some(EndCondition::Burnout)
        } else if ends(EndCondition::SegmentBurnout) {
            Some(EndCondition::SegmentBurnout)
        } else {
            None
        };
        // One event per instant: a burnout that ends the phase carries the phase's names too.
        let (name, mut aliases) = match phase_end {
            Some(c) => (
                c.name().to_string(),
                event_names::phase_end_aliases(&phase.name, c.name()),
            ),
            None => (own_name.clone(), vec![]),
        };
        if phase_end.is_some() {
            aliases.insert(0, own_name);
        }
        if last && phase_end != Some(EndCondition::Burnout) {
            aliases.push(event_names::BURNOUT.to_string());
        }
        self.push_event(name, aliases, sample);
        phase_end.map(PhaseEnd::Condition)
    }
}

/// Fly every phase of `sc` in order, until the last ends or the vehicle reaches the ground.
pub fn simulate(sc: &Scenario) -> Result<Trajectory, Box<SimError>> {
    if sc.phases.is_empty() {
        return Ok(Trajectory::default());
    }
    let scaling = Scaling {
        mass_kg: sc.vehicle.launch_mass_kg,
    };
    let mut runner = Runner {
        sc,
        scaling,
        environment: Environment {
            atmosphere: sc.atmosphere,
            earth: &sc.earth,
            aerodynamics: &sc.vehicle.aerodynamics,
        },
        engine: Engine {
            program: &sc.program,
            start_s: 0.0,
        },
        traj: Trajectory::default(),
        table_warned: false,
        schedule: None,
        extrema: extrema::requested(sc),
    };
    let mut state = State {
        range_m: sc.initial.range_m,
        altitude_m: sc.initial.altitude_m,
        velocity_m_s: sc.initial.velocity_m_s,
        flight_path_angle_rad: sc.initial.flight_path_angle_rad,
        mass_kg: sc.vehicle.launch_mass_kg,
        impulse_n_s: 0.0,
    };
    let launch_vector = scaling.to_vector(&state);
    runner.schedule = sc.phases[0]
        .guidance
        .schedule()
        .map(|schedule| PhaseSchedule {
            schedule,
            phase_start_s: 0.0,
        });
    let (flight, _) = runner.dynamics(Mode::Vertical, 0.0).flight(0.0, &state);
    let (first_mode, _) = guidance::initial_mode(&sc.phases[0].guidance, &flight);
    let launch_dynamics = runner.dynamics(first_mode, 0.0);
    let launch = Sample::observe(0.0, 0, &launch_vector, &launch_dynamics);
    runner.push_sample(launch);
    runner.push_event(event_names::LAUNCH.into(), vec![], launch);
    let mut t = 0.0;
    for k in 0..sc.phases.len() {
        let end;
        (t, state, end) = runner.fly_phase(k, t, state).map_err(|mut e| {
            e.partial = std::mem::take(&mut runner.traj);
            e
        })?;
        if end.is_impact() && k + 1 < sc.phases.len() {
            let rest: Vec<&str> = sc.phases[k + 1..].iter().map(|p| p.name.as_str()).collect();
            runner.traj.warnings.push(format!(
                "the vehicle reached the ground in phase '{}' at t = {:.3} s; phases not \
                 flown: {}",
                sc.phases[k].name,
                t,
                rest.join(", ")
            ));
            break;
        }
    }
    Ok(runner.traj)
}
