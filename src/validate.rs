//! The harness: each expectation of a scenario evaluated on its run, with a verdict.
//!
//! A check names a quantity at an event (or its maximum, minimum, or final value over the
//! run), a reference value with its unit, a tolerance and a source. A check marked
//! `erratum` documents a place where the thesis is known to be wrong: its verdict is
//! `erratum` while the model disagrees with the thesis, and `unexpected-agreement` (counted as
//! a failure, so someone looks) if the two ever agree.

use crate::audit;
use crate::scenario::Scenario;
pub use crate::scenario::{Check, CheckPoint, Measure, QuantityName, Tolerance};
use crate::sim::{Sample, Trajectory};
use crate::units::significant;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    Pass,
    Fail,
    /// The thesis is known to be wrong here and the model disagrees with it, as expected.
    Erratum,
    /// A known erratum now agrees with the model: counted as a failure.
    UnexpectedAgreement,
}

impl Verdict {
    pub fn label(self) -> &'static str {
        match self {
            Verdict::Pass => "pass",
            Verdict::Fail => "FAIL",
            Verdict::Erratum => "erratum",
            Verdict::UnexpectedAgreement => "FAIL (erratum agrees)",
        }
    }
    pub fn is_failure(self) -> bool {
        matches!(self, Verdict::Fail | Verdict::UnexpectedAgreement)
    }
}

/// A check's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckResult {
    pub check: Check,
    /// Computed value, SI; `None` when it could not be read (event never happened).
    pub computed_si: Option<f64>,
    pub verdict: Verdict,
    /// Why there is no value, or other remarks.
    pub note: Option<String>,
}

impl CheckResult {
    /// computed - reference, in the check's unit.
    pub fn deviation(&self) -> Option<f64> {
        self.computed_si
            .map(|c| (c - self.check.reference_si) / self.check.unit_factor)
    }
    /// (computed - reference) / |reference|.
    pub fn relative_deviation(&self) -> Option<f64> {
        let r = self.check.reference_si;
        self.computed_si
            .filter(|_| r != 0.0)
            .map(|c| (c - r) / r.abs())
    }
    /// The tolerance in the check's unit (absolute) or as a fraction (relative).
    pub fn tolerance_text(&self) -> String {
        match self.check.tolerance {
            Tolerance::Relative(f) => format!("{} %", significant(f * 100.0, 6)),
            Tolerance::Absolute(a) => {
                let unit = &self.check.unit;
                let value = significant(a / self.check.unit_factor, 6);
                if unit.is_empty() {
                    value
                } else {
                    format!("{value} {unit}")
                }
            }
        }
    }
}

/// The SI value of `quantity` in `sample`.
pub fn quantity_of(quantity: QuantityName, sample: &Sample) -> f64 {
    sample.quantity(quantity)
}

/// The samples an extremum at `point` ranges over: every sample and located extremum of the
/// run, or those of one phase's time span [start, end] (its start is the previous phase's
/// end).
fn extremum_samples<'a>(
    traj: &'a Trajectory,
    point: &CheckPoint,
) -> Result<Vec<&'a Sample>, String> {
    let all = traj.samples.iter().chain(&traj.extrema);
    let CheckPoint::InPhase { phase, .. } = point else {
        return Ok(all.collect());
    };
    let Some(record) = traj.phases.iter().find(|p| &p.name == phase) else {
        return Err(format!("phase '{phase}' was not flown in this run"));
    };
    let (start, end) = (record.start_s, record.end_s);
    Ok(all
        .filter(|s| s.time_s >= start && s.time_s <= end)
        .collect())
}

/// The quantity's value at `point` of `traj`, SI.
pub fn read(traj: &Trajectory, quantity: QuantityName, point: &CheckPoint) -> Result<f64, String> {
    match point {
        CheckPoint::Max | CheckPoint::Min | CheckPoint::InPhase { .. } => {
            let values = extremum_samples(traj, point)?
                .into_iter()
                .map(|s| quantity_of(quantity, s));
            let extreme = if point.extremum() == Some(true) {
                values.reduce(f64::max)
            } else {
                values.reduce(f64::min)
            };
            extreme.ok_or("the run has no samples".into())
        }
        CheckPoint::End => traj
            .samples
            .last()
            .map(|s| quantity_of(quantity, s))
            .ok_or("the run has no samples".into()),
        CheckPoint::Event(name) => {
            let found: Vec<&Sample> = traj.events_named(name).map(|e| &e.sample).collect();
            match found.as_slice() {
                [] => Err(format!("event '{name}' did not happen in this run")),
                [first, rest @ ..] => {
                    if rest.iter().any(|s| s.time_s != first.time_s) {
                        Err(format!(
                            "event name '{name}' is ambiguous: it happened {} times; name the \
                             phase, e.g. '<phase>.end'",
                            found.len()
                        ))
                    } else {
                        Ok(quantity_of(quantity, first))
                    }
                }
            }
        }
    }
}

/// Evaluate `check` on scenario `sc` and its run `traj`; `other` is the run named by
/// `relative_to`, if any.
pub fn evaluate(
    check: &Check,
    sc: &Scenario,
    traj: &Trajectory,
    other: Option<&Trajectory>,
) -> CheckResult {
    let computed = match &check.measure {
        Measure::Model(q) => audit::evaluate(q, sc),
        Measure::Study(what) => Err(format!("'{what}' is a study's result: its study judges it")),
        Measure::Run { quantity, at } => read(traj, *quantity, at).and_then(|value| match other {
            None => Ok(value),
            Some(base) => {
                let base_value = read(base, *quantity, at)?;
                Ok(value / base_value - 1.0)
            }
        }),
    };
    let (computed_si, note) = match computed {
        Ok(v) if v.is_finite() => (Some(v), check.note.clone()),
        Ok(v) => (
            None,
            Some(format!("the computed value is not a finite number ({v})")),
        ),
        Err(e) => (None, Some(e)),
    };
    let (verdict, why) = verdict(check, computed_si);
    CheckResult {
        check: check.clone(),
        computed_si,
        verdict,
        note: why.or(note),
    }
}

/// The allowed gap |computed - reference|, SI: `None` unless the reference, the tolerance and
/// the gap they allow are all finite and the tolerance is not negative.
pub fn allowed_gap(reference_si: f64, tolerance: Tolerance) -> Option<f64> {
    let (gap, given) = match tolerance {
        Tolerance::Relative(f) => (f * reference_si.abs(), f),
        Tolerance::Absolute(a) => (a, a),
    };
    let finite = reference_si.is_finite() && given.is_finite() && gap.is_finite();
    (finite && given >= 0.0).then_some(gap)
}

/// Whether `computed` agrees with `reference_si` within `tolerance`: `None` when the reference
/// or tolerance cannot be judged (not finite, negative), `Some(false)` when the computed value
/// is not finite or off by more than the tolerance.
pub fn holds(reference_si: f64, tolerance: Tolerance, computed: f64) -> Option<bool> {
    let allowed = allowed_gap(reference_si, tolerance)?;
    Some(computed.is_finite() && (computed - reference_si).abs() <= allowed)
}

/// The verdict of `check` on `computed` (SI; `None` when it could not be read), and why the
/// check could not be judged when its own numbers are not finite. A check holds only when the
/// reference, the tolerance and the computed value are all finite and the gap is within the
/// tolerance; a check that cannot be judged fails, erratum or not.
pub fn verdict(check: &Check, computed: Option<f64>) -> (Verdict, Option<String>) {
    if allowed_gap(check.reference_si, check.tolerance).is_none() {
        let why = "the reference or tolerance is not a finite number: the check cannot be judged";
        return (Verdict::Fail, Some(why.to_string()));
    }
    let Some(computed) = computed.filter(|c| c.is_finite()) else {
        return (Verdict::Fail, None);
    };
    let within = holds(check.reference_si, check.tolerance, computed) == Some(true);
    let verdict = match (&check.erratum, within) {
        (None, true) => Verdict::Pass,
        (None, false) => Verdict::Fail,
        (Some(_), false) => Verdict::Erratum,
        (Some(_), true) => Verdict::UnexpectedAgreement,
    };
    (verdict, None)
}

/// The value of `record` in `traj`, SI, or why there is none.
pub fn record_value(record: &crate::scenario::Record, traj: &Trajectory) -> Result<f64, String> {
    read(traj, record.quantity, &record.at)
}
