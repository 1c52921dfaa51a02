//! One leg of integration with ode_solvers (Dop853 or Dopri5), stopping after the first
//! accepted step on which a watched event function changes sign.
//!
//! ode_solvers' `solout` runs after each accepted step and can stop the integration there,
//! one step past the event; the event itself is then located by [`super::locate`].

use super::continuous_extension::{StageLog, Stages};
use super::dynamics::{Dynamics, Forces, StateVector};
use super::events::{StepEnd, crosses, departed, departs_from_root};
use super::locate::StepValues;
use crate::scenario::Direction;
use crate::scenario::{Method, SolverSettings};
use nalgebra::SVector;
use ode_solvers::{Dop853, Dopri5, OutputType, System};
use std::cell::{Cell, OnceCell};

/// A function of time and state whose sign change is an event.
pub trait EventFunction {
    /// The value whose zero is the event.
    fn value(&self, t: f64, y: &StateVector) -> f64;
    fn direction(&self) -> Direction;
    /// dg/dt at (`t`, `y`) along the derivative `f` there (the Newton steps of the location,
    /// a leg's aim at a join, the excursion tests): by default the central difference of the
    /// value along `f` ([`super::locate::difference_rate`]).
    fn rate(&self, t: f64, y: &StateVector, f: &StateVector) -> f64 {
        super::locate::difference_rate(self, (t, y, f))
    }
    /// The time of the peak of an excursion past zero inside the accepted step `a` -> `b`
    /// whose ends both lie on one side ([`super::events::excursion`]): a crossing too, for
    /// a function the leg must not cross unseen (the ends of a leg's pieces of the
    /// atmosphere and of the Mach range, whose formulas the leg continues past them).
    /// `None` when there is none, and for every function that does not watch excursions.
    fn excursion(&self, _a: StepEnd<'_>, _b: StepEnd<'_>) -> Option<f64> {
        None
    }
    /// Whether [`Self::excursion`] is ever `Some`: the leg then needs the derivative at its
    /// start.
    fn watches_excursions(&self) -> bool {
        false
    }
    /// `Some(d)` when the event needs only an exact state past its crossing with the root
    /// at most `d` seconds before it, not a bracket of 1e-10 s (a leg's switch from one
    /// piece of the atmosphere to the next: switching `d` late changes the state by about
    /// the jump in slope times V d^2, far below the tolerances).
    fn settle_within_s(&self) -> Option<f64> {
        None
    }
    /// `Some(d)` when a step's end at most `d` seconds past the crossing is taken as it is,
    /// on the continuous extension too, and a leg may be aimed at the crossing
    /// (`sim::run::aim`): an end of the leg's piece of the Mach or incidence range.
    fn aim_window_s(&self) -> Option<f64> {
        None
    }
}

/// Solver work counters.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SolverStats {
    pub rhs_evaluations: u64,
    pub accepted_steps: u64,
    pub rejected_steps: u64,
}

impl SolverStats {
    pub fn add(&mut self, other: SolverStats) {
        self.rhs_evaluations += other.rhs_evaluations;
        self.accepted_steps += other.accepted_steps;
        self.rejected_steps += other.rejected_steps;
    }
}

/// What stopped a leg early.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// Reached the requested end time.
    Reached,
    /// A watched function changed sign on the last step.
    Event,
    /// The state stopped being finite on the last step.
    NonFinite,
}

/// The accepted steps of one leg.
#[derive(Debug, Clone)]
pub struct Leg {
    pub times: Vec<f64>,
    pub states: Vec<StateVector>,
    pub stats: SolverStats,
    pub stop: Stop,
    /// The derivative f(t, y) at each of `states`, as the solver reported it (the
    /// first-same-as-last stage of the step that ends there, computed anyway); at the leg's
    /// start, the solver's first stage once it accepted a step, else the one the leg
    /// computed there before it, or `None`.
    pub rates: Vec<Option<StateVector>>,
    /// The forces at each of `states` where the solver's evaluation there read the same
    /// time as the point's (its last evaluation before accepting the step: DOP853's and
    /// Dopri5's first-same-as-last stage); `None` at the start and where the time it read
    /// differs in its last bits (a right-hand side in autonomous form reads its own tau).
    pub forces: Vec<Option<Forces>>,
    /// The right-hand-side evaluations of the leg's last accepted step after its first
    /// stage ([`super::continuous_extension`]), when a watched function fired on it or the
    /// leg was asked to keep them ([`LegOptions::keep_last_stages`]).
    pub last_stages: Option<Stages>,
    /// The watched functions' values as the watcher compared them at the start and the end
    /// of the leg's last accepted step (both at the leg's start before a step was
    /// accepted), in the order of the leg's events, the start's first: what the location of
    /// a crossing on that step reads instead of evaluating them again
    /// ([`super::locate::StepValues`]). One buffer for both ends: a leg allocates it once.
    pub values: Vec<f64>,
}

/// How a leg starts and what it keeps.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LegOptions {
    /// The trial size of the first step (`None` lets the solver choose).
    pub first_step: Option<f64>,
    /// Keep the last accepted step's stages ([`Leg::last_stages`]) whether or not a watched
    /// function fired on it: a step taken again to search it on its continuous extension.
    pub keep_last_stages: bool,
}

impl LegOptions {
    /// A leg whose first step is tried at `h`, keeping no stages.
    pub fn first_step(h: Option<f64>) -> LegOptions {
        LegOptions {
            first_step: h,
            keep_last_stages: false,
        }
    }
}

/// One point of an accepted step: time, state and, when the solver reported it, the
/// derivative there (the step's first-same-as-last stage, computed anyway).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepPoint {
    pub t: f64,
    pub y: StateVector,
    pub f: Option<StateVector>,
}

impl Leg {
    /// The watched values at the two ends of the leg's last accepted step
    /// ([`Self::values`]).
    pub fn last_step_values(&self) -> StepValues<'_> {
        let (start, end) = self.values.split_at(self.values.len() / 2);
        StepValues { start, end }
    }

    /// The leg's last accepted step, (start, end), if it took one.
    pub fn last_step(&self) -> Option<(StepPoint, StepPoint)> {
        let n = self.states.len();
        if n < 2 {
            return None;
        }
        Some((self.point(n - 2), self.point(n - 1)))
    }

    /// The leg's `i`-th accepted point (its start is the 0th) with its derivative, if known.
    pub fn point(&self, i: usize) -> StepPoint {
        StepPoint {
            t: self.times[i],
            y: self.states[i],
            f: self.rates.get(i).copied().flatten(),
        }
    }

    /// A trial size for the first step of the leg that continues this one: the length of
    /// its last step the controller chose freely (the final step of a leg that reached its
    /// end time was cut to reach it). Starting there instead of from the solver's initial
    /// guess saves the guess's two evaluations and the steps that grow from it.
    pub fn step_hint(&self) -> Option<f64> {
        match self.stop {
            Stop::Event => self.step_from_end(1),
            Stop::Reached => self.step_from_end(2),
            Stop::NonFinite => None,
        }
    }

    /// The length of the leg's `k`-th step from its end (1: the last), if it took that many.
    pub fn step_from_end(&self, k: usize) -> Option<f64> {
        let n = self.times.len();
        let i = n.checked_sub(k).filter(|&i| i >= 1)?;
        Some(self.times[i] - self.times[i - 1]).filter(|h| h.is_finite() && *h > 0.0)
    }
}

/// Why a leg failed inside the solver, and where: the last accepted step.
#[derive(Debug, Clone, PartialEq)]
pub struct LegFailure {
    pub time_s: f64,
    /// The state at `time_s`, when the solver accepted any step.
    pub state: Option<StateVector>,
    pub reason: String,
}

struct Watcher<'a, 'b> {
    dynamics: &'a Dynamics<'a>,
    events: &'a [&'a dyn EventFunction],
    /// The watched values at the last accepted step's start and end ([`Leg::values`]), the
    /// leg's start's before a step is accepted.
    values: &'b mut Vec<f64>,
    /// Whether the end's values hold a value on its root at the leg's start whose departing value
    /// waits for the derivative there ([`start_values`]).
    departures_pending: bool,
    /// The last accepted point (the leg's start at first).
    previous: (f64, StateVector),
    /// The derivative at each accepted point, the leg's start first ([`Leg::rates`]).
    rates: &'b mut Vec<Option<StateVector>>,
    /// The forces at each accepted point ([`Leg::forces`]).
    forces: &'b mut Vec<Option<Forces>>,
    /// The last evaluation's forces and the time the right-hand side read.
    last_forces: Cell<Option<(f64, Forces)>>,
    /// Whether a watched function crossed on the last accepted step.
    fired: &'b mut bool,
    /// Every right-hand-side evaluation, the last few kept.
    log: StageLog,
    /// The solver's first evaluation: the derivative at the leg's start (both methods begin
    /// with f(t_0, y_0), as their first stage or the initial step's guess).
    first: OnceCell<StateVector>,
    /// The last accepted step's evaluations, kept when a watched function fired on it.
    last_stages: &'b mut Option<Stages>,
    /// Whether to keep the last step's evaluations even when nothing fired on it.
    keep_last_stages: bool,
}

impl System<f64, StateVector> for Watcher<'_, '_> {
    fn system(&self, t: f64, y: &StateVector, dy: &mut StateVector) {
        let forces = self.dynamics.vector_derivative_and_forces(t, y, dy);
        self.note(t, dy, (t, forces));
    }

    fn solout(&mut self, t: f64, y: &StateVector, dy: &StateVector) -> bool {
        if let [start @ None] = self.rates.as_mut_slice() {
            *start = self.first.get().copied();
        }
        let before = self.rates.last().copied().flatten();
        if self.departures_pending {
            self.take_departures(before);
        }
        self.rates.push(Some(*dy));
        let known = self.last_forces.get().filter(|(read, _)| *read == t);
        self.forces.push(known.map(|(_, forces)| forces));
        if !y.iter().all(|v| v.is_finite()) {
            return true;
        }
        let (ta, ya) = self.previous;
        let start = before.map(|fa| (ta, ya, fa));
        let mut fired = false;
        let (before, last) = self.values.split_at_mut(self.events.len());
        before.copy_from_slice(last);
        for (event, last) in self.events.iter().zip(last.iter_mut()) {
            let now = event.value(t, y);
            fired |= crosses(*last, now, event.direction());
            if let Some((ta, ya, fa)) = start.filter(|_| event.watches_excursions()) {
                fired |= event.excursion((ta, &ya, &fa), (t, y, dy)).is_some();
            }
            *last = now;
        }
        self.previous = (t, *y);
        *self.fired = fired;
        if fired || self.keep_last_stages {
            *self.last_stages = self.log.last_stages();
        }
        fired
    }
}

impl Watcher<'_, '_> {
    /// The departing values ([`departing_value`]) of the functions on their root at the leg's
    /// start, from the derivative there: the solver's first stage (`start`), which both
    /// methods evaluate before they accept a step, so it is always there by now.
    #[cold]
    #[inline(never)]
    fn take_departures(&mut self, start: Option<StateVector>) {
        self.departures_pending = false;
        let Some(f0) = start else { return };
        let (t0, y0) = self.previous;
        let start = &mut self.values[self.events.len()..];
        for (event, last) in self.events.iter().zip(start.iter_mut()) {
            if departs_from_root(*last) {
                *last = departed(*event, (t0, &y0), *last, &f0);
            }
        }
    }

    /// Keep the evaluation f(t, y) = `dy`, and its forces with the time the right-hand
    /// side read.
    fn note(&self, t: f64, dy: &StateVector, forces: (f64, Forces)) {
        self.log.record(t, dy);
        self.last_forces.set(Some(forces));
        if self.first.get().is_none() {
            let _ = self.first.set(*dy);
        }
    }
}

/// The state with the time appended, tau = t: the autonomous form of a right-hand side that
/// reads the time, dy/dt = f(tau, y), dtau/dt = 1.
type TimedVector = SVector<f64, 7>;

/// A watcher that integrates the autonomous form ([`TimedVector`]). ode_solvers 0.6.2's
/// DOP853 evaluates its 12th stage at the step's start instead of its end (the node c_12 is
/// 0 in its tableau, where Hairer's DOP853 and scipy have 1: srenevey/ode-solvers pull
/// request 42, open). An autonomous system never reads that time, so it is unaffected; one
/// that reads the time loses the method's order: the A-4's pitch program took 19,555 steps
/// of about 2 ms in its 50 s powered phase, against Dopri5's 105. Integrated in the
/// autonomous form the right-hand side reads tau, which the stages carry correctly; tau's
/// own error estimate is zero (every stage of dtau/dt is 1).
struct Timed<'a, 'b>(Watcher<'a, 'b>);

impl Timed<'_, '_> {
    fn state(y: &StateVector, t: f64) -> TimedVector {
        TimedVector::from_fn(|i, _| if i < 6 { y[i] } else { t })
    }

    fn strip(y: &TimedVector) -> StateVector {
        StateVector::from_fn(|i, _| y[i])
    }
}

impl System<f64, TimedVector> for Timed<'_, '_> {
    fn system(&self, t: f64, y: &TimedVector, dy: &mut TimedVector) {
        let mut d = StateVector::zeros();
        let forces = (self.0.dynamics).vector_derivative_and_forces(y[6], &Timed::strip(y), &mut d);
        self.0.note(t, &d, (y[6], forces));
        *dy = Timed::state(&d, 1.0);
    }

    fn solout(&mut self, t: f64, y: &TimedVector, dy: &TimedVector) -> bool {
        self.0.solout(t, &Timed::strip(y), &Timed::strip(dy))
    }
}

/// Step-size controller constants of one method: safety factor, stabilisation parameter
/// beta, and the bounds of the step-size ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    pub safety: f64,
    pub beta: f64,
    pub min_ratio: f64,
    pub max_ratio: f64,
}

impl Controller {
    /// Each method's published defaults (Hairer, Norsett & Wanner, Solving ODEs I, codes
    /// DOP853 and DOPRI5).
    pub fn of(method: Method) -> Controller {
        match method {
            Method::Dop853 => Controller {
                safety: 0.9,
                beta: 0.0,
                min_ratio: 0.333,
                max_ratio: 6.0,
            },
            Method::Dopri5 => Controller {
                safety: 0.9,
                beta: 0.04,
                min_ratio: 0.2,
                max_ratio: 10.0,
            },
        }
    }
}

/// ode_solvers' stiffness test is never run: its heuristic aborts ordinary flight (a light
/// body near terminal velocity, whose step is bounded by stability rather than accuracy,
/// "seems to become stiff"), while the explicit method still converges. The work of a leg is
/// bounded by `max_steps` instead.
const NEVER_TEST_STIFFNESS: u32 = u32::MAX;

/// The accepted points a leg's record reserves room for at its start: most legs end at a
/// breakpoint a few steps on.
const TYPICAL_LEG_POINTS: usize = 8;

/// The watched values at a leg's start, twice (as the start and the end of the steps so
/// far, [`Leg::values`]), and whether one lies on its root ([`departs_from_root`]): its
/// departing value ([`departing_value`]) needs the derivative at
/// the start, which the watcher reads from the solver's first stage ([`Watcher::first`],
/// computed anyway) as the first step is accepted, not from an evaluation of its own (a leg
/// that starts at the breakpoint that ended the last one starts on that breakpoint's root).
fn start_values((t0, y0): (f64, &StateVector), events: &[&dyn EventFunction]) -> (Vec<f64>, bool) {
    let mut values = Vec::with_capacity(2 * events.len());
    values.extend(events.iter().map(|e| e.value(t0, y0)));
    values.extend_from_within(..);
    let on_root = values.iter().any(|&g| departs_from_root(g));
    (values, on_root)
}

/// Integrate from (`t0`, `y0`) to `t1`, stopping after the first step where an event fires,
/// starting and keeping as `options` say.
pub fn integrate_leg(
    settings: &SolverSettings,
    dynamics: &Dynamics<'_>,
    (t0, y0): (f64, StateVector),
    t1: f64,
    events: &[&dyn EventFunction],
    options: LegOptions,
) -> Result<Leg, LegFailure> {
    let (mut values, on_root) = start_values((t0, &y0), events);
    let mut rates = Vec::with_capacity(TYPICAL_LEG_POINTS);
    rates.push(None);
    let mut forces = Vec::with_capacity(TYPICAL_LEG_POINTS);
    forces.push(None);
    let mut fired = false;
    let mut last_stages = None;
    let watcher = Watcher {
        dynamics,
        events,
        values: &mut values,
        departures_pending: on_root,
        previous: (t0, y0),
        rates: &mut rates,
        forces: &mut forces,
        last_forces: Cell::new(None),
        fired: &mut fired,
        log: StageLog::default(),
        first: OnceCell::new(),
        last_stages: &mut last_stages,
        keep_last_stages: options.keep_last_stages,
    };
    if t1 <= t0 {
        return Ok(Leg {
            times: vec![t0],
            states: vec![y0],
            stats: SolverStats::default(),
            stop: Stop::Reached,
            rates,
            forces,
            last_stages: None,
            values,
        });
    }
    let (outcome, times, states) = solve(settings, watcher, (t0, y0), t1, options.first_step);
    let stats = outcome.map_err(|e| {
        let mut failure = LegFailure::from_solver(e, settings);
        if let (Some(&t), Some(&y)) = (times.last(), states.last()) {
            (failure.time_s, failure.state) = (t, Some(y));
        }
        failure
    })?;
    let stop = classify(&states, fired);
    Ok(Leg {
        times,
        states,
        stats: SolverStats {
            rhs_evaluations: u64::from(stats.num_eval),
            accepted_steps: u64::from(stats.accepted_steps),
            rejected_steps: u64::from(stats.rejected_steps),
        },
        stop,
        rates,
        forces,
        last_stages,
        values,
    })
}

/// What the solver returns for one leg.
type Solved = (
    Result<ode_solvers::dop_shared::Stats, ode_solvers::dop_shared::IntegrationError>,
    Vec<f64>,
    Vec<StateVector>,
);

/// One call of the solver that `settings` names, with `watcher` watching, from (`t0`, `y0`) to
/// `t1`; a right-hand side that reads the time is integrated by DOP853 in autonomous form
/// ([`Timed`]).
fn solve(
    settings: &SolverSettings,
    watcher: Watcher<'_, '_>,
    (t0, y0): (f64, StateVector),
    t1: f64,
    first_step: Option<f64>,
) -> Solved {
    let h_max = settings.max_step_s.min(t1 - t0);
    let c = Controller::of(settings.method);
    macro_rules! run {
        ($solver:ident, $system:expr, $y0:expr) => {{
            let mut solver = $solver::from_param(
                $system,
                t0,
                t1,
                0.0,
                $y0,
                settings.rtol,
                settings.atol,
                c.safety,
                c.beta,
                c.min_ratio,
                c.max_ratio,
                h_max,
                first_step.map_or(0.0, |h| h.min(h_max)),
                settings.max_steps,
                NEVER_TEST_STIFFNESS,
                OutputType::Sparse,
            );
            let outcome = solver.integrate();
            (outcome, solver.x_out().clone(), solver.y_out().clone())
        }};
    }
    match settings.method {
        Method::Dop853 if watcher.dynamics.depends_on_time() => {
            let (outcome, times, timed) = run!(Dop853, Timed(watcher), Timed::state(&y0, t0));
            (outcome, times, timed.iter().map(Timed::strip).collect())
        }
        Method::Dop853 => run!(Dop853, watcher, y0),
        Method::Dopri5 => run!(Dopri5, watcher, y0),
    }
}

impl LegFailure {
    /// The integrator's error in wingrange's words, with what a user can do about it.
    fn from_solver(e: ode_solvers::dop_shared::IntegrationError, s: &SolverSettings) -> Self {
        use ode_solvers::dop_shared::IntegrationError as E;
        match e {
            E::MaxNumStepReached { x, n_step: n } => LegFailure {
                time_s: x,
                state: None,
                reason: format!(
                    "the integrator took its maximum of {n} steps in one leg (solver.max_steps = {}): raise `solver.max_steps`, loosen `solver.rtol`, or check the guidance for a law that keeps switching",
                    s.max_steps
                ),
            },
            E::StepSizeUnderflow { x } => LegFailure {
                time_s: x,
                state: None,
                reason: "the step size fell below what the time can resolve (step-size underflow): the right-hand side is not smooth here (a guidance law or a model with a jump), or the tolerances are too tight; loosen `solver.rtol` or check the guidance"
                    .to_string(),
            },
            E::StiffnessDetected { x } => LegFailure {
                time_s: x,
                state: None,
                reason: "the integrator judged the problem stiff".to_string(),
            },
        }
    }
}

/// Why the leg ended: a state no longer finite, a watched function that crossed on its last
/// step (`fired`, as the watcher saw it), or neither.
fn classify(states: &[StateVector], fired: bool) -> Stop {
    match states.last() {
        Some(y) if !y.iter().all(|v| v.is_finite()) => Stop::NonFinite,
        Some(_) if fired => Stop::Event,
        _ => Stop::Reached,
    }
}
