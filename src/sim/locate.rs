//! Event location: the time where an event function crosses zero inside one accepted step.
//!
//! The search needs the state at trial times t in [t_a, t_b]. It reads it in one of two ways
//! (`solver.location`):
//!
//! * **On the step's continuous extension** (the default, DOP853 only): the 7th-order
//!   polynomial DOP853 builds from the step's own stages and three more evaluations
//!   ([`super::continuous_extension`]; Hairer, Norsett & Wanner, Solving ODEs I, Section
//!   II.6), as scipy's `solve_ivp` and Hairer's code locate events. A trial reads the
//!   state and its rate off the polynomial, at no evaluation, and the Newton steps below
//!   use that rate; every event, breakpoints included, is bracketed to
//!   [`EVENT_TIME_TOLERANCE_S`]. The state carries the extension's error, of the order of
//!   the step's tolerance (docs/performance.md, "Breakpoints on DOP853's continuous
//!   extension").
//! * **On exact trial steps** (`exact_step`, and always with Dopri5): y(t) is found by
//!   integrating from the step's start (t_a, y_a) with a first trial step of exactly
//!   t - t_a. Because the step from t_a to t_b was accepted, the shorter step is accepted
//!   too, so y(t) is one Runge-Kutta step: a smooth function of t of the method's order,
//!   with no step-selection noise. Every trial costs one such step, so the search spends as
//!   few as it can: each exact trial state y(t), with its derivative f = dy/dt (the step's
//!   last stage), gives a Newton step t - g / (dg/dt), with dg/dt the central difference of
//!   g along f; when the Newton step is below a quarter of the tolerance, the next trial is
//!   twice the Newton step past the root (at least a few ulps of t), which closes the
//!   bracket a distance of the order of that step from the root. An event that settles for
//!   less ([`EventFunction::settle_within_s`]: the ends of a leg's pieces) stops at the
//!   first exact state past its crossing within that distance.
//!
//! Either way the first trial is the crossing of the event function on the cubic Hermite
//! interpolant of the accepted step (its end states and derivatives, which the solver
//! computed anyway), found without any right-hand-side evaluation; a trial outside the
//! bracket falls back to the Illinois variant of regula falsi (Dowell & Jarratt, BIT 11,
//! 1971) on the bracket's ends. The search ends when the bracket is no wider than
//! [`EVENT_TIME_TOLERANCE_S`]. The event is placed at the bracket's after-crossing end, so
//! the condition holds in the state handed to the next phase.

use super::continuous_extension::{DenseStep, Stages};
use super::dynamics::{Dynamics, StateVector};
use super::events::{crosses, departing_value, departs_from_root};
use super::integrate::{
    EventFunction, LegFailure, LegOptions, SolverStats, StepPoint, integrate_leg,
};
use crate::scenario::{Location, Method, SolverSettings};
use std::borrow::Cow;

/// Width of the final bracket around an event time, s.
pub const EVENT_TIME_TOLERANCE_S: f64 = 1e-10;

/// Iteration cap of the bracketing search (bisection alone needs about 40 from a 5 s step).
const MAX_ITERATIONS: usize = 200;

/// Iteration cap of the search on the interpolant (no right-hand-side evaluations).
const MAX_INTERPOLANT_ITERATIONS: usize = 60;

/// Time offset of the central difference of g along the derivative, s.
const DIFFERENCE_STEP_S: f64 = 1e-4;

/// A located event: which function, when, the state there, its derivative when the search
/// read it (on the continuous extension, or the step's end), and the work it took.
#[derive(Debug, Clone)]
pub struct Located {
    pub index: usize,
    pub time_s: f64,
    pub state: StateVector,
    pub rate: Option<StateVector>,
    pub stats: SolverStats,
}

/// The event functions' values at an accepted step's two ends, as the caller computed them
/// already (the leg's watcher, at every accepted point): the search reads them instead of
/// evaluating each function there again. `start` holds the values as the watcher compared
/// them, a start on a root read ahead already or not ([`departing_value`] reads it so).
#[derive(Debug, Clone, Copy)]
pub struct StepValues<'a> {
    pub start: &'a [f64],
    pub end: &'a [f64],
}

/// What the search needs to find the state at a trial time inside the step: the step's
/// continuous extension, or exact trial steps from the step's start.
struct Stepper<'a> {
    settings: &'a SolverSettings,
    dynamics: &'a Dynamics<'a>,
    start: (f64, StateVector),
    stats: SolverStats,
    dense: Option<DenseStep>,
}

impl Stepper<'_> {
    /// The state at `t` and the derivative there: on the step's continuous extension (its
    /// rate) when there is one, else one step from the step's start (its last stage).
    fn state_at(&mut self, t: f64) -> Result<(StateVector, Option<StateVector>), LegFailure> {
        let (ta, ya) = self.start;
        if t - ta <= 0.0 {
            return Ok((ya, None));
        }
        if let Some(dense) = &self.dense {
            let (y, f) = dense.with_rate(t);
            return Ok((y, Some(f)));
        }
        let one = LegOptions::first_step(Some(t - ta));
        let leg = integrate_leg(self.settings, self.dynamics, (ta, ya), t, &[], one)?;
        self.stats.add(leg.stats);
        Ok((
            leg.states.last().copied().unwrap_or(ya),
            leg.rates.last().copied().flatten(),
        ))
    }
}

/// The cubic Hermite interpolant of one accepted step from its end states and derivatives.
struct Hermite {
    a: StepPoint,
    fa: StateVector,
    b: StepPoint,
    fb: StateVector,
}

impl Hermite {
    /// y(t) = h00 y_a + h10 h f_a + h01 y_b + h11 h f_b, with s = (t - t_a)/h and the cubic
    /// Hermite basis ([`crate::numeric::cubic_hermite_basis`]).
    fn at(&self, t: f64) -> StateVector {
        let h = self.b.t - self.a.t;
        let [h00, h10, h01, h11] = crate::numeric::cubic_hermite_basis((t - self.a.t) / h);
        self.a.y * h00 + self.fa * (h10 * h) + self.b.y * h01 + self.fb * (h11 * h)
    }

    /// The crossing of `event` on the interpolant inside (`a`, `b`), by Illinois.
    fn crossing(&self, event: &dyn EventFunction, a: f64, b: f64) -> Option<f64> {
        let g = |t: f64| event.value(t, &self.at(t));
        let direction = event.direction();
        let (mut lo, mut hi) = ((a, g(a)), (b, g(b)));
        if !crosses(lo.1, hi.1, direction) {
            return None;
        }
        let mut kept_side = 0i8;
        for _ in 0..MAX_INTERPOLANT_ITERATIONS {
            if hi.0 - lo.0 <= EVENT_TIME_TOLERANCE_S {
                break;
            }
            let t = secant_or_midpoint(lo, hi);
            let gt = g(t);
            illinois(&mut lo, &mut hi, (t, gt), direction, &mut kept_side);
            if gt == 0.0 {
                break;
            }
        }
        Some(hi.0)
    }
}

/// The secant of the bracket's ends, or its midpoint when the secant leaves it.
fn secant_or_midpoint((a, ga): (f64, f64), (b, gb): (f64, f64)) -> f64 {
    let secant = b - gb * (b - a) / (gb - ga);
    if secant > a && secant < b && secant.is_finite() {
        secant
    } else {
        0.5 * (a + b)
    }
}

/// Move the bracket end on the side of (`t`, `g`); halve the other end's value when the same
/// side moves twice (the Illinois rule). Returns whether `t` is past the crossing.
fn illinois(
    (a, ga): &mut (f64, f64),
    (b, gb): &mut (f64, f64),
    (t, g): (f64, f64),
    direction: crate::scenario::Direction,
    kept_side: &mut i8,
) -> bool {
    if crosses(*ga, g, direction) {
        (*b, *gb) = (t, g);
        if *kept_side == -1 {
            *ga *= 0.5;
        }
        *kept_side = -1;
        true
    } else {
        (*a, *ga) = (t, g);
        if *kept_side == 1 {
            *gb *= 0.5;
        }
        *kept_side = 1;
        false
    }
}

/// The next trial after an exact state (`t`, `y`, `f`) with value `g`: a Newton step on
/// g(t), with dg/dt = (g(y + e f) - g(y - e f)) / 2e; when that step is below a quarter of
/// `tolerance`, twice the step, across the root (towards the other end of the bracket).
fn newton_trial(
    event: &dyn EventFunction,
    (t, y, f): (f64, &StateVector, &StateVector),
    g: f64,
    past: bool,
    tolerance: f64,
) -> Option<f64> {
    let step = newton_step(event, (t, y, f), g)?;
    if step.abs() >= 0.25 * tolerance {
        return Some(t + step);
    }
    // Newton converges quadratically: the root is within far less than `step` of t + step.
    // Overshoot it by |step| (at least a few ulps of t), so the bracket closes on a width of
    // about 2 |step| and the after-crossing end lies that close to the root.
    let across = (2.0 * step.abs()).max(8.0 * f64::EPSILON * t.abs().max(1.0));
    Some(if past { t - across } else { t + across })
}

/// The Newton step -g / (dg/dt) from an exact state (`t`, `y`, `f`) with value `g`, where
/// dg/dt = (g(y + e f) - g(y - e f)) / 2e; `None` where it is not finite.
fn newton_step(
    event: &dyn EventFunction,
    (t, y, f): (f64, &StateVector, &StateVector),
    g: f64,
) -> Option<f64> {
    Some(-g / event.rate(t, y, f)).filter(|step| step.is_finite())
}

/// dg/dt at (`t`, `y`) along the derivative `f` there: the central difference
/// (g(t + e, y + e f) - g(t - e, y - e f)) / 2e, e = 1e-4 s (`DIFFERENCE_STEP_S`), the rate
/// of an event function that does not give its own ([`EventFunction::rate`]).
pub fn difference_rate<E: EventFunction + ?Sized>(
    event: &E,
    (t, y, f): (f64, &StateVector, &StateVector),
) -> f64 {
    let e = DIFFERENCE_STEP_S;
    (event.value(t + e, &(y + f * e)) - event.value(t - e, &(y - f * e))) / (2.0 * e)
}

/// The end of one step as the search starts from it: the derivative at the step's start is
/// computed (one evaluation) when the solver did not report it.
fn with_derivative(
    p: StepPoint,
    dynamics: &Dynamics<'_>,
    stats: &mut SolverStats,
) -> (StepPoint, StateVector) {
    let f = p.f.unwrap_or_else(|| {
        let mut f = StateVector::zeros();
        dynamics.vector_derivative(p.t, &p.y, &mut f);
        stats.rhs_evaluations += 1;
        f
    });
    (p, f)
}

/// What the search reads its trial states off, besides exact trial steps.
#[derive(Debug, Clone, Copy)]
pub enum Trials<'a> {
    /// The accepted step's logged stages, when the leg kept them: its continuous extension
    /// is built from them (three evaluations) where the settings locate on it.
    Stages(Option<&'a Stages>),
    /// A continuous extension built already ([`extension_of`]), of a step that may end
    /// past the searched one (the step an event cut short).
    Extension(&'a DenseStep),
}

/// DOP853's continuous extension of the accepted step from `a` (whose derivative is `fa`)
/// to (`t_b`, `y_b`), from its logged `stages`, where the settings locate on it (DOP853,
/// `location: interpolant`); `None` elsewhere or when the stages are not this step's.
pub fn extension_of(
    settings: &SolverSettings,
    dynamics: &Dynamics<'_>,
    (a, fa): (&StepPoint, &StateVector),
    (t_b, y_b): (f64, &StateVector),
    stages: &Stages,
) -> Option<DenseStep> {
    if (settings.method, settings.location) != (Method::Dop853, Location::Interpolant) {
        return None;
    }
    let rhs = |t: f64, y: &StateVector, dy: &mut StateVector| {
        dynamics.vector_derivative(t, y, dy);
    };
    DenseStep::new(&rhs, (a.t, &a.y, fa), (t_b, y_b), stages)
}

/// Find the earliest crossing among `events` in the accepted step `a` -> `b` (of crossings
/// at the same time, the first listed), reading trial states as `trials` allows. Returns
/// `None` if no event changes sign on that step.
///
/// The functions that change sign are searched in the order of their crossings on the
/// interpolant, so the earliest is usually located first and every later one is dismissed
/// by its value at the located state, without a trial step (a fast fall through the 0.5 km
/// grid of the atmosphere's molecular-weight ratio crosses a dozen breakpoints in one step).
pub fn locate_first(
    settings: &SolverSettings,
    dynamics: &Dynamics<'_>,
    (a, b): (StepPoint, StepPoint),
    trials: Trials<'_>,
    events: &[&dyn EventFunction],
    known: Option<StepValues<'_>>,
) -> Result<Option<Located>, LegFailure> {
    let mut stepper = Stepper {
        settings,
        dynamics,
        start: (a.t, a.y),
        stats: SolverStats::default(),
        dense: None,
    };
    let mut fa = a.f;
    let mut derivative =
        || *fa.get_or_insert_with(|| with_derivative(a, dynamics, &mut stepper.stats).1);
    let at_start = match known {
        Some(k) if !k.start.iter().any(|&g| departs_from_root(g)) => Cow::Borrowed(k.start),
        _ => Cow::Owned(
            (0..events.len())
                .map(|i| {
                    let g = known.map_or_else(|| events[i].value(a.t, &a.y), |k| k.start[i]);
                    departing_value(events[i], (a.t, &a.y), g, &mut derivative)
                })
                .collect(),
        ),
    };
    let at_end = known.map_or_else(
        || Cow::Owned(events.iter().map(|e| e.value(b.t, &b.y)).collect()),
        |k| Cow::Borrowed(k.end),
    );
    let changing: Vec<usize> = (0..events.len())
        .filter(|&i| crosses(at_start[i], at_end[i], events[i].direction()))
        .collect();
    let watches_excursions = events.iter().any(|e| e.watches_excursions());
    if changing.is_empty() && !watches_excursions {
        return Ok(None);
    }
    let (pa, fa) = with_derivative(StepPoint { f: fa, ..a }, dynamics, &mut stepper.stats);
    let (pb, fb) = with_derivative(b, dynamics, &mut stepper.stats);
    let hermite = Hermite {
        a: pa,
        fa,
        b: pb,
        fb,
    };
    if let Some(index) = settled_at_end(events, (&changing, &at_end), &hermite) {
        return Ok(Some(Located {
            index,
            time_s: pb.t,
            state: pb.y,
            rate: Some(fb),
            stats: stepper.stats,
        }));
    }
    stepper.dense = match trials {
        Trials::Stages(Some(stages)) => {
            let dense = extension_of(settings, dynamics, (&pa, &fa), (pb.t, &pb.y), stages);
            if dense.is_some() {
                stepper.stats.rhs_evaluations += DenseStep::EVALUATIONS;
            }
            dense
        }
        Trials::Stages(None) => None,
        Trials::Extension(dense) => Some(*dense),
    };
    let order = search_order(events, &changing, &hermite);
    let best = search_in_order(&mut stepper, events, (&at_start, &at_end), &order, b)?;
    Ok(best.map(|mut found| {
        found.stats = stepper.stats;
        found
    }))
}

/// The one function that changed sign over the step when the step's end is a state it
/// settles for ([`EventFunction::aim_window_s`]): past its crossing, with the root at
/// most that long before it (a Newton step from the exact end), and no other function
/// crossing or making an excursion inside the step. A leg aimed at the end of its piece
/// (`sim::run::aim`) ends so, and the search, the continuous extension's three evaluations
/// included, is not needed.
fn settled_at_end(
    events: &[&dyn EventFunction],
    (changing, at_end): (&[usize], &[f64]),
    hermite: &Hermite,
) -> Option<usize> {
    let &[index] = changing else {
        return None;
    };
    let event = events[index];
    let within = event.aim_window_s()?;
    let b = &hermite.b;
    let step = newton_step(event, (b.t, &b.y, &hermite.fb), at_end[index])?;
    if !(-within..=0.0).contains(&step) || excursions(events, changing, hermite).next().is_some() {
        return None;
    }
    Some(index)
}

/// One search of [`locate_first`]: the event, its first trial, and where its bracket ends
/// (the step's end, or the peak of an excursion that comes back inside the step).
struct Search {
    index: usize,
    first: Option<f64>,
    end: f64,
}

/// The searches of the functions that change sign over the step and of those with an
/// excursion inside it, in the order of their crossings on the interpolant.
fn search_order(
    events: &[&dyn EventFunction],
    changing: &[usize],
    hermite: &Hermite,
) -> Vec<Search> {
    let (ta, tb) = (hermite.a.t, hermite.b.t);
    let search = |index: usize, end: f64| Search {
        index,
        first: hermite.crossing(events[index], ta, end),
        end,
    };
    let mut order: Vec<Search> = (changing.iter().map(|&i| search(i, tb)))
        .chain(excursions(events, changing, hermite).map(|(i, peak)| search(i, peak)))
        .collect();
    order.sort_by(|x, y| {
        x.first
            .unwrap_or(x.end)
            .total_cmp(&y.first.unwrap_or(y.end))
    });
    order
}

/// Run the searches in `order` on the accepted step that ends at `b`; every search after a
/// crossing found is bounded by it (or dismissed by the function's value there).
fn search_in_order(
    stepper: &mut Stepper<'_>,
    events: &[&dyn EventFunction],
    (at_start, at_end): (&[f64], &[f64]),
    order: &[Search],
    b: StepPoint,
) -> Result<Option<Located>, LegFailure> {
    let mut best: Option<Located> = None;
    for &Search {
        index,
        first,
        end: search_end,
    } in order
    {
        let event = events[index];
        let ga = at_start[index];
        let (mut end, mut g_end, mut y_end) = (b.t, at_end[index], b.y);
        if search_end < b.t {
            // An excursion: the exact state at its peak must confirm the crossing.
            let (y_peak, _) = stepper.state_at(search_end)?;
            (end, g_end, y_end) = (search_end, event.value(search_end, &y_peak), y_peak);
            if !crosses(ga, g_end, event.direction()) {
                continue;
            }
        }
        // An earlier event found already bounds the search.
        if let Some(found) = &best {
            let g_found = event.value(found.time_s, &found.state);
            if !crosses(ga, g_found, event.direction()) {
                continue;
            }
            (end, g_end, y_end) = (found.time_s, g_found, found.state);
        }
        let (ta, _) = stepper.start;
        let (time_s, state, rate) = bracket(stepper, event, (ta, ga), (end, g_end, y_end), first)?;
        let earlier = best
            .as_ref()
            .is_none_or(|f| (time_s, index) < (f.time_s, f.index));
        if earlier {
            best = Some(Located {
                index,
                time_s,
                state,
                rate,
                stats: SolverStats::default(),
            });
        }
    }
    Ok(best)
}

/// The functions among `events` that do not change sign over the step (not in `changing`)
/// but whose interpolant crosses their threshold and comes back
/// ([`EventFunction::excursion`]), with the
/// time of the excursion's peak.
fn excursions<'e>(
    events: &'e [&dyn EventFunction],
    changing: &'e [usize],
    hermite: &'e Hermite,
) -> impl Iterator<Item = (usize, f64)> + 'e {
    let (a, b) = (
        (hermite.a.t, &hermite.a.y, &hermite.fa),
        (hermite.b.t, &hermite.b.y, &hermite.fb),
    );
    (0..events.len())
        .filter(|i| !changing.contains(i))
        .filter_map(move |i| Some((i, events[i].excursion(a, b)?)))
}

/// Shrink the bracket [`a`, `b`] of one event's crossing with trial states (the `stepper`'s:
/// on the continuous extension or exact), starting from the trial `first`; returns the
/// bracket's after-crossing end, its state and, when a trial read it, the derivative there.
/// On exact trial steps an event that settles for less ([`EventFunction::settle_within_s`])
/// stops at the first exact state past its crossing whose Newton step puts the root no more
/// than that before it.
fn bracket(
    stepper: &mut Stepper<'_>,
    event: &dyn EventFunction,
    mut lo: (f64, f64),
    (b, gb, mut yb): (f64, f64, StateVector),
    first: Option<f64>,
) -> Result<(f64, StateVector, Option<StateVector>), LegFailure> {
    let direction = event.direction();
    let mut hi = (b, gb);
    let mut fb = None;
    let mut kept_side = 0i8;
    // Far from t = 0 the bracket cannot shrink below a few ulps of t.
    let tolerance = EVENT_TIME_TOLERANCE_S.max(4.0 * f64::EPSILON * b.abs());
    // On the continuous extension a trial costs no evaluation: every event is bracketed to
    // the tolerance.
    let settle = event.settle_within_s().filter(|_| stepper.dense.is_none());
    // An event that settles for a state just past its crossing aims just past it.
    let mut trial = first.map(|t| t + 0.5 * settle.unwrap_or(0.0));
    for _ in 0..MAX_ITERATIONS {
        if hi.0 - lo.0 <= tolerance {
            break;
        }
        let t = match trial.take() {
            Some(t) if t > lo.0 && t < hi.0 => t,
            _ => secant_or_midpoint(lo, hi),
        };
        let (y, f) = stepper.state_at(t)?;
        let g = event.value(t, &y);
        let past = illinois(&mut lo, &mut hi, (t, g), direction, &mut kept_side);
        if past {
            (yb, fb) = (y, f);
        }
        if g == 0.0 {
            break;
        }
        if let (Some(within), true, Some(f)) = (settle, past, f)
            && newton_step(event, (t, &y, &f), g)
                .is_some_and(|step| (-within..=0.0).contains(&step))
        {
            break;
        }
        trial = f.and_then(|f| newton_trial(event, (t, &y, &f), g, past, tolerance));
    }
    Ok((hi.0, yb, fb))
}
