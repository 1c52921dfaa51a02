//! The checked expectations of a scenario: what a check measures (a quantity of the run at a
//! point of it, or a model quantity), its reference value, tolerance and source. Judging
//! them against a run is [`crate::validate`]'s work.

pub use super::raw::QuantityName;
use super::raw::audit::ModelQuantity;
use crate::atmosphere::AtmosphereModel;
use std::path::PathBuf;

/// Where in the run a check reads its quantity.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CheckPoint {
    Event(String),
    /// The largest value over the run.
    Max,
    /// The smallest value over the run.
    Min,
    /// The largest (`max`) or smallest value within one phase: `<phase>.max`, `<phase>.min`.
    InPhase {
        phase: String,
        max: bool,
        /// The text it was written as.
        label: String,
    },
    End,
}

impl CheckPoint {
    pub fn parse(text: &str) -> CheckPoint {
        let in_phase = |phase: &str, max| CheckPoint::InPhase {
            phase: phase.to_string(),
            max,
            label: text.to_string(),
        };
        match text {
            "max" => CheckPoint::Max,
            "min" => CheckPoint::Min,
            "end" => CheckPoint::End,
            other => match (other.strip_suffix(".max"), other.strip_suffix(".min")) {
                (Some(phase), _) if !phase.is_empty() => in_phase(phase, true),
                (_, Some(phase)) if !phase.is_empty() => in_phase(phase, false),
                _ => CheckPoint::Event(other.to_string()),
            },
        }
    }
    pub fn label(&self) -> &str {
        match self {
            CheckPoint::Event(name) => name,
            CheckPoint::Max => "max",
            CheckPoint::Min => "min",
            CheckPoint::InPhase { label, .. } => label,
            CheckPoint::End => "end",
        }
    }
    /// `Some(true)` for a maximum, `Some(false)` for a minimum, `None` for a point.
    pub fn extremum(&self) -> Option<bool> {
        match self {
            CheckPoint::Max => Some(true),
            CheckPoint::Min => Some(false),
            CheckPoint::InPhase { max, .. } => Some(*max),
            CheckPoint::Event(_) | CheckPoint::End => None,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tolerance {
    /// Fraction of |reference|.
    Relative(f64),
    /// Absolute, SI.
    Absolute(f64),
}

/// What a check measures.
#[derive(Debug, Clone, PartialEq)]
pub enum Measure {
    /// A quantity of the run at a point of it.
    Run {
        quantity: QuantityName,
        at: CheckPoint,
    },
    /// A quantity of the scenario's models (an audit of the thesis's arithmetic).
    Model(ModelAudit),
    /// A result of a study (`optimum:theta`, a result over members, an elasticity), as the
    /// study describes it; the study reads it from its outputs and judges it.
    Study(String),
}

impl Measure {
    pub fn quantity_label(&self) -> String {
        match self {
            Measure::Run { quantity, .. } => quantity.name().to_string(),
            Measure::Model(a) => a.quantity.label(),
            Measure::Study(what) => what.clone(),
        }
    }
    pub fn at_label(&self) -> &str {
        match self {
            Measure::Run { at, .. } => at.label(),
            Measure::Model(_) => "model",
            Measure::Study(_) => "study",
        }
    }
}

/// A model quantity to audit, its arguments resolved when the scenario was built: the
/// vehicle has every part the quantity needs ([`ModelQuantity::needs`]), the thrust segment it
/// names exists (held by its index), and its atmosphere is chosen.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelAudit {
    /// The quantity as written; its numeric arguments are used as given.
    pub quantity: ModelQuantity,
    /// Index in the thrust program of the segment the quantity names, if it names one.
    pub segment: Option<usize>,
    /// The atmosphere it is computed in: its own, else the scenario's.
    pub atmosphere: AtmosphereModel,
}

/// A checked expectation.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    pub id: String,
    pub source: String,
    pub measure: Measure,
    /// Reference value, SI (a plain ratio for `relative_to` checks).
    pub reference_si: f64,
    /// Unit the reference was written in, and its SI factor: results print in it.
    pub unit: String,
    pub unit_factor: f64,
    pub tolerance: Tolerance,
    pub erratum: Option<String>,
    /// The scenario's explanation of a known disagreement.
    pub note: Option<String>,
    /// Another scenario: the computed value is then this run's / that run's - 1.
    pub relative_to: Option<PathBuf>,
}

/// A quantity of the run to report without judging it.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub quantity: QuantityName,
    pub at: CheckPoint,
    /// Unit it is printed in, and its SI factor.
    pub unit: String,
    pub unit_factor: f64,
}

/// A plot a scenario declares: x and y quantities (by their check names) and the unit of each
/// axis (empty for a ratio such as Mach). Checked at load: the units fit the quantities and
/// every y quantity shares the y axis's dimension.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    pub x: QuantityName,
    pub x_unit: String,
    pub y: Vec<QuantityName>,
    pub y_unit: String,
}
