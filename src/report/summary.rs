//! `summary.json`: the scenario's events, phases and checks.

use super::csv::{COLUMNS, values};
use crate::scenario::Scenario;
use crate::sim::{SimError, SolverStats, Trajectory};
use crate::validate::{CheckResult, Tolerance};
use serde_json::{Map, Value, json};

fn number(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

fn stats(s: &SolverStats) -> Value {
    json!({
        "rhs_evaluations": s.rhs_evaluations,
        "accepted_steps": s.accepted_steps,
        "rejected_steps": s.rejected_steps,
    })
}

/// One check as JSON: reference, computed and deviation in the check's unit.
pub fn check_json(r: &CheckResult) -> Value {
    let c = &r.check;
    let in_unit = |si: f64| number(si / c.unit_factor);
    json!({
        "id": c.id,
        "source": c.source,
        "quantity": c.measure.quantity_label(),
        "at": c.measure.at_label(),
        "relative_to": c.relative_to.as_ref().map(|p| p.display().to_string()),
        "unit": c.unit,
        "reference": in_unit(c.reference_si),
        "computed": r.computed_si.map_or(Value::Null, in_unit),
        "deviation": r.deviation().map_or(Value::Null, number),
        "relative_deviation": r.relative_deviation().map_or(Value::Null, number),
        "tolerance": match c.tolerance {
            Tolerance::Relative(f) => json!({"relative": number(f)}),
            Tolerance::Absolute(a) => json!({"absolute": in_unit(a)}),
        },
        "verdict": r.verdict.label(),
        "erratum": c.erratum,
        "note": r.note,
    })
}

/// One event: its names, phase and state (the CSV's columns).
fn event_json(e: &crate::sim::record::EventRecord) -> Value {
    let mut state = Map::new();
    for (name, v) in COLUMNS.iter().zip(values(&e.sample)) {
        state.insert((*name).to_string(), number(v));
    }
    json!({
        "name": e.name,
        "aliases": e.aliases,
        "phase": e.phase,
        "state": state,
    })
}

/// Phase `k` as flown: its times, end, solver work and, for a non-vertical phase, its
/// altitude oscillation.
fn phase_json(sc: &Scenario, traj: &Trajectory, k: usize) -> Value {
    let p = &traj.phases[k];
    let mut phase = json!({
        "name": p.name,
        "guidance": p.guidance,
        "start_s": number(p.start_s),
        "end_s": number(p.end_s),
        "end_reason": p.end_reason.name(),
        "solver": stats(&p.stats),
        "event_location": stats(&p.event_location_stats),
    });
    if !sc.phases[k].guidance.is_vertical() {
        let o = traj.altitude_oscillation(k);
        phase["altitude_oscillation"] = json!({
            "extrema": o.extrema,
            "largest_swing_m": number(o.largest_swing_m),
        });
    }
    phase
}

/// The whole summary; `failure` is the error that ended the run, if it failed (its
/// `status` is then `failed`, else `completed`).
pub fn summary_json(
    sc: &Scenario,
    traj: &Trajectory,
    checks: &[CheckResult],
    failure: Option<&SimError>,
) -> Value {
    let events: Vec<Value> = traj.events.iter().map(event_json).collect();
    let phases: Vec<Value> = (0..traj.phases.len())
        .map(|k| phase_json(sc, traj, k))
        .collect();
    json!({
        "scenario": sc.name,
        "description": sc.description,
        "file": sc.file.display().to_string(),
        "status": if failure.is_some() { "failed" } else { "completed" },
        "error": failure.map(|e| e.to_string()),
        "models": {
            "atmosphere": sc.atmosphere.name(),
            "atmosphere_source": sc.atmosphere.source(),
            "aerodynamics": sc.vehicle.aerodynamics.sources().into_iter()
                .map(|(k, v)| (k.to_string(), Value::String(v)))
                .collect::<Map<String, Value>>(),
            "thrust_program": sc.program.name,
            "earth_shape": sc.earth.shape.name(),
            "gravity": sc.earth.gravity.name(),
            "integrator": sc.solver.method.name(),
            "event_location": sc.solver.location.name(),
            "rtol": number(sc.solver.rtol),
            "atol": number(sc.solver.atol),
        },
        "events": events,
        "phases": phases,
        "checks": checks.iter().map(check_json).collect::<Vec<_>>(),
        "records": sc.records.iter().map(|r| {
            let value = crate::validate::record_value(r, traj);
            json!({
                "quantity": r.quantity.name(),
                "at": r.at.label(),
                "unit": r.unit,
                "value": value.as_ref().map_or(Value::Null, |v| number(v / r.unit_factor)),
                "note": value.err(),
            })
        }).collect::<Vec<_>>(),
        "warnings": traj.warnings,
    })
}
