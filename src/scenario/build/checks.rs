//! Expectations of a run and audits of model quantities, with their references.

use super::audits::{AuditScope, resolve_audit};
use super::{Collector, resolve};
use crate::scenario::event_names::{self, EventNames};
use crate::scenario::raw;
use crate::scenario::{Check, CheckPoint, Measure, Record, Tolerance};
use crate::units::{self};
use serde_saphyr::Spanned;
use std::collections::BTreeSet;

/// A reference value and its tolerance, parsed for a quantity of `dimension`.
struct Reference {
    si: f64,
    unit: String,
    unit_factor: f64,
    tolerance: Tolerance,
}

/// A reference in SI, its unit and the unit's SI factor.
pub type ParsedReference = (f64, String, f64);

/// A reference value and its tolerance as written, parsed for a quantity of `dimension`:
/// the reference in SI with its unit (the SI unit when it has none) and factor, and the
/// tolerance (`<p> %` relative, else absolute in the dimension, never negative); each with
/// its message when it is refused. The scenario's checks and a study's `expect` share it.
pub fn parse_reference(
    reference: &str,
    tolerance: &str,
    dimension: units::Dimension,
) -> (Result<ParsedReference, String>, Result<Tolerance, String>) {
    let reference = units::parse_dimensioned(reference, dimension).map(|(si, unit, factor)| {
        let unit = if unit.is_empty() {
            units::si_unit(dimension).to_string()
        } else {
            unit
        };
        (si, unit, factor)
    });
    let tol_text = tolerance.trim();
    let tolerance = if let Some(percent) = tol_text.strip_suffix('%') {
        match percent.trim().parse::<f64>() {
            Ok(p) if p.is_finite() && p >= 0.0 => Ok(Tolerance::Relative(p / 100.0)),
            _ => Err(format!("'{tol_text}' is not a percentage >= 0")),
        }
    } else {
        match units::parse_dimensioned(tol_text, dimension) {
            Ok((si, _, _)) if si >= 0.0 => Ok(Tolerance::Absolute(si)),
            Ok(_) => Err("must not be negative".to_string()),
            Err(msg) => Err(format!(
                "{msg} (or a percentage of the reference, e.g. '0.5 %')"
            )),
        }
    };
    (reference, tolerance)
}

fn build_reference(
    c: &mut Collector,
    path: &str,
    reference: &Spanned<String>,
    tolerance: &Spanned<String>,
    dimension: units::Dimension,
) -> Reference {
    let (parsed, tol) = parse_reference(&reference.value, &tolerance.value, dimension);
    let (si, unit, unit_factor) = parsed.unwrap_or_else(|msg| {
        c.error(
            Some(reference.referenced),
            &format!("{path}.reference"),
            msg,
        );
        (f64::NAN, units::si_unit(dimension).to_string(), 1.0)
    });
    let tolerance = tol.unwrap_or_else(|msg| {
        let fallback = if tolerance.value.trim().ends_with('%') {
            Tolerance::Relative(0.0)
        } else {
            Tolerance::Absolute(0.0)
        };
        c.error(
            Some(tolerance.referenced),
            &format!("{path}.tolerance"),
            msg,
        );
        fallback
    });
    Reference {
        si,
        unit,
        unit_factor,
        tolerance,
    }
}

/// The point of the run `at` names, refused with the valid names if no event can answer to it
/// or if several can.
fn check_point(
    c: &mut Collector,
    at: &Spanned<String>,
    path: &str,
    events: &EventNames,
) -> CheckPoint {
    let point = CheckPoint::parse(&at.value);
    if let CheckPoint::InPhase { phase, .. } = &point
        && !events.known.contains(&event_names::phase_end(phase))
    {
        let phases: Vec<&str> = events
            .known
            .iter()
            .filter_map(|n| n.strip_suffix(".end"))
            .collect();
        c.error(
            Some(at.referenced),
            path,
            format!(
                "no phase of this scenario is called '{phase}'; '<phase>.max' and \
                 '<phase>.min' take one of: {}",
                phases.join(", ")
            ),
        );
    } else if let CheckPoint::Event(name) = &point
        && let Some(owners) = events.ambiguous.get(name)
    {
        c.error(
            Some(at.referenced),
            path,
            format!(
                "'{name}' is ambiguous: it can name the events of {}; write '<phase>.end' or '<phase>.<condition>' for one of them{}",
                owners.join(" and "),
                if owners.iter().any(|o| o.starts_with("segment ")) {
                    " (or rename the segment)"
                } else {
                    ""
                }
            ),
        );
    } else if let CheckPoint::Event(name) = &point
        && events.complete
        && !events.known.contains(name)
    {
        let known: Vec<&str> = events.known.iter().map(String::as_str).collect();
        c.error(
            Some(at.referenced),
            path,
            format!(
                "no event of this scenario is called '{name}'; events: {}, or max, min, end, \
                 <phase>.max, <phase>.min",
                known.join(", ")
            ),
        );
    }
    point
}

/// The quantities to report, each with the unit it is printed in.
pub(super) fn build_records(
    c: &mut Collector,
    records: Vec<raw::RecordFile>,
    events: &EventNames,
) -> Vec<Record> {
    let mut out = Vec::new();
    for (k, r) in records.into_iter().enumerate() {
        let path = format!("record[{k}]");
        let at = check_point(c, &r.at, &format!("{path}.at"), events);
        let dimension = r.quantity.dimension();
        let (unit, unit_factor) = match &r.unit {
            None => (units::si_unit(dimension).to_string(), 1.0),
            Some(u) => match units::parse_dimensioned(&format!("1 {}", u.value), dimension) {
                Ok((factor, unit, _)) => (unit, factor),
                Err(msg) => {
                    c.error(Some(u.referenced), &format!("{path}.unit"), msg);
                    (String::new(), 1.0)
                }
            },
        };
        out.push(Record {
            quantity: r.quantity,
            at,
            unit,
            unit_factor,
        });
    }
    out
}

pub(super) fn build_checks(
    c: &mut Collector,
    checks: Vec<raw::CheckFile>,
    audits: Vec<raw::AuditFile>,
    events: &EventNames,
    scope: &AuditScope,
) -> Vec<Check> {
    let mut ids = BTreeSet::new();
    let mut out = Vec::new();
    let mut unique = |c: &mut Collector, id: &str, at, path: &str| {
        if !ids.insert(id.to_string()) {
            c.error(
                Some(at),
                &format!("{path}.id"),
                format!("check id '{id}' is used twice"),
            );
        }
    };
    for (k, e) in checks.into_iter().enumerate() {
        let path = format!("expect[{k}]");
        unique(c, &e.id.value, e.id.referenced, &path);
        let at = check_point(c, &e.at, &format!("{path}.at"), events);
        let dimension = if e.relative_to.is_some() {
            <units::Ratio as units::Kind>::DIMENSION
        } else {
            e.quantity.dimension()
        };
        let r = build_reference(c, &path, &e.reference, &e.tolerance, dimension);
        let file = c.file;
        let relative_to = e.relative_to.as_ref().and_then(|r| {
            resolve(
                c,
                file,
                &r.value,
                r.referenced,
                &format!("{path}.relative_to"),
            )
        });
        out.push(Check {
            id: e.id.value,
            source: e.source,
            measure: Measure::Run {
                quantity: e.quantity,
                at,
            },
            reference_si: r.si,
            unit: r.unit,
            unit_factor: r.unit_factor,
            tolerance: r.tolerance,
            erratum: e.erratum,
            note: e.note,
            relative_to,
        });
    }
    for (k, a) in audits.into_iter().enumerate() {
        let path = format!("audit[{k}]");
        unique(c, &a.id.value, a.id.referenced, &path);
        let dimension = a.model.value.dimension();
        let r = build_reference(c, &path, &a.reference, &a.tolerance, dimension);
        let model_path = format!("{path}.model");
        let audit = resolve_audit(c, a.model.value, a.model.referenced, &model_path, scope);
        out.push(Check {
            id: a.id.value,
            source: a.source,
            measure: Measure::Model(audit),
            reference_si: r.si,
            unit: r.unit,
            unit_factor: r.unit_factor,
            tolerance: r.tolerance,
            erratum: a.erratum,
            note: a.note,
            relative_to: None,
        });
    }
    out
}
