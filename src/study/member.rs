//! One member of a study: the scenario loaded with the member's overrides, flown, and its
//! results read. A member that cannot be loaded or flown is a result too, with its reason.

use crate::scenario::overrides::{Override, load_with_overrides};
use crate::scenario::{LoadOptions, Scenario};
use crate::sim;
use crate::units;
use crate::validate::{self, CheckPoint, Measure, QuantityName};
use std::path::Path;

/// A result reported for each member: a quantity at a point of the run, in a unit.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultSpec {
    /// `range@impact [mi]`, as written (the column's name).
    pub label: String,
    pub quantity: QuantityName,
    pub point: CheckPoint,
    pub unit: String,
    pub factor: f64,
}

/// The results reported when a study names none.
pub const DEFAULT_RESULTS: [&str; 4] = [
    "range@impact [ft]",
    "altitude@max [ft]",
    "velocity@burnout [ft/s]",
    "mach@burnout",
];

/// Every quantity a result may name.
const QUANTITIES: [QuantityName; 13] = [
    QuantityName::Time,
    QuantityName::Altitude,
    QuantityName::Range,
    QuantityName::Velocity,
    QuantityName::VerticalVelocity,
    QuantityName::FlightPathAngle,
    QuantityName::Mass,
    QuantityName::Mach,
    QuantityName::DynamicPressure,
    QuantityName::Thrust,
    QuantityName::Drag,
    QuantityName::Lift,
    QuantityName::TotalImpulse,
];

/// The SI unit a result is shown in when it names none.
fn default_unit(q: QuantityName) -> &'static str {
    use QuantityName::*;
    match q {
        Time => "s",
        Altitude | Range => "m",
        Velocity | VerticalVelocity => "m/s",
        FlightPathAngle => "deg",
        Mass => "kg",
        Mach => "",
        DynamicPressure => "Pa",
        Thrust | Drag | Lift => "N",
        TotalImpulse => "N s",
    }
}

impl ResultSpec {
    /// Parse `<quantity>@<point>` with an optional `[unit]`.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (head, unit) = match text.split_once('[') {
            Some((h, u)) => {
                let u = u.strip_suffix(']').ok_or_else(|| {
                    format!("'{text}': a unit is written in brackets, `range@impact [mi]`")
                })?;
                (h.trim(), Some(u.trim()))
            }
            None => (text.trim(), None),
        };
        let (q, at) = head.split_once('@').ok_or_else(|| {
            format!(
                "'{}' is not a result: write `<quantity>@<event>`, e.g. `range@impact`, \
                 `altitude@max`, `velocity@burnout`",
                crate::text::bounded(&crate::text::escape_controls(text), 80)
            )
        })?;
        let names: Vec<&str> = QUANTITIES.iter().map(|q| q.name()).collect();
        let quantity = *QUANTITIES
            .iter()
            .find(|x| x.name() == q.trim())
            .ok_or_else(|| {
                let hint = crate::scenario::overrides::closest(q.trim(), &names)
                    .map(|c| format!("; did you mean `{c}`?"))
                    .unwrap_or_default();
                format!(
                    "unknown quantity `{}`, expected one of {}{hint}",
                    q.trim(),
                    names.join(", ")
                )
            })?;
        let unit = unit.unwrap_or(default_unit(quantity)).to_string();
        let factor = if unit.is_empty() {
            if quantity.dimension() != units::Dimension::default() {
                return Err(format!("'{text}': {} needs a unit", quantity.name()));
            }
            1.0
        } else {
            let u = units::parse_unit(&unit)?;
            if u.dimension != quantity.dimension() {
                return Err(format!(
                    "'{text}': [{unit}] is not a unit of {}",
                    quantity.name()
                ));
            }
            u.factor
        };
        Ok(ResultSpec {
            label: text.trim().to_string(),
            quantity,
            point: CheckPoint::parse(at.trim()),
            unit,
            factor,
        })
    }
}

/// How a member ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Flown; its results are read (a result whose event did not happen is empty).
    Ok,
    /// Refused at load: the member's values make no valid scenario.
    Refused,
    /// The run failed (a numerical fault, infeasible guidance, a limit reached).
    Failed,
}

impl Status {
    pub fn label(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Refused => "refused",
            Status::Failed => "failed",
        }
    }
}

/// A check of the base scenario reported as a column: its id and unit.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckColumn {
    pub id: String,
    pub unit: String,
}

impl CheckColumn {
    /// The trajectory checks of `sc` that a member can report (not `relative_to` ones).
    pub fn of(sc: &Scenario) -> Vec<CheckColumn> {
        sc.checks
            .iter()
            .filter(|c| c.relative_to.is_none() && matches!(c.measure, Measure::Run { .. }))
            .map(|c| CheckColumn {
                id: c.id.clone(),
                unit: c.unit.clone(),
            })
            .collect()
    }

    pub fn label(&self) -> String {
        if self.unit.is_empty() {
            format!("check:{}", self.id)
        } else {
            format!("check:{} [{}]", self.id, self.unit)
        }
    }
}

/// What one member gave.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub status: Status,
    /// The results, then the check columns; `None` where not available.
    pub values: Vec<Option<f64>>,
    /// Why the member was refused or failed; empty when it flew.
    pub reason: String,
    /// The run's warnings (a left table, a loop of the glide, ...).
    pub warnings: Vec<String>,
}

/// A message on one line (reasons go into one CSV cell).
fn one_line(text: &str) -> String {
    text.split('\n')
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" | ")
}

/// Load `file` with `overrides`, fly it and read `results` and `checks`.
pub fn run_member(
    file: &Path,
    options: &LoadOptions,
    overrides: &[Override],
    results: &[ResultSpec],
    checks: &[CheckColumn],
) -> Outcome {
    let width = results.len() + checks.len();
    let sc = match load_with_overrides(file, options, overrides) {
        Ok(sc) => sc,
        Err(e) => {
            // Diagnostics without their snippets: the reason is one cell.
            let reason = e
                .diagnostics
                .iter()
                .map(|d| {
                    let mut d = d.clone();
                    d.snippet = None;
                    d.to_string()
                })
                .collect::<Vec<_>>()
                .join("; ");
            return Outcome {
                status: Status::Refused,
                values: vec![None; width],
                reason: one_line(&reason),
                warnings: Vec::new(),
            };
        }
    };
    let traj = match sim::simulate(&sc) {
        Ok(t) => t,
        Err(e) => {
            return Outcome {
                status: Status::Failed,
                values: vec![None; width],
                reason: one_line(&e.to_string()),
                warnings: Vec::new(),
            };
        }
    };
    let mut values: Vec<Option<f64>> = results
        .iter()
        .map(|r| {
            validate::read(&traj, r.quantity, &r.point)
                .ok()
                .map(|v| v / r.factor)
                .filter(|v| v.is_finite())
        })
        .collect();
    for col in checks {
        let value = sc.checks.iter().find(|c| c.id == col.id).and_then(|c| {
            validate::evaluate(c, &sc, &traj, None)
                .computed_si
                .map(|v| v / c.unit_factor)
        });
        values.push(value);
    }
    Outcome {
        status: Status::Ok,
        values,
        reason: String::new(),
        warnings: traj.warnings.iter().map(|w| one_line(w)).collect(),
    }
}
