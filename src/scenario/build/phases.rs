//! Flight phases: guidance and the conditions that end each phase.

use super::guidance::{build_guidance, build_turn};
use super::staging::{Stack, build_stage};
use super::{Collector, DEFAULT_TIME_LIMIT_S, non_negative, positive};
use crate::atmosphere::AtmosphereModel;
use crate::propulsion::ThrustProgram;
use crate::scenario::model::{Phase, Vehicle};
use crate::scenario::raw;
use crate::scenario::{Direction, EndCondition, Watched};
use serde_saphyr::{Location, Spanned};
use std::collections::BTreeSet;

/// What the phases are checked against.
pub(super) struct PhaseContext<'v> {
    pub trajectory_checks: bool,
    pub atmosphere: AtmosphereModel,
    pub vehicle: Option<&'v Vehicle>,
    pub program: Option<&'v ThrustProgram>,
}

pub(super) fn build_phases(
    c: &mut Collector,
    phases: Option<Spanned<Vec<raw::PhaseFile>>>,
    context: PhaseContext<'_>,
) -> Vec<Phase> {
    let PhaseContext {
        trajectory_checks,
        atmosphere,
        vehicle,
        program,
    } = context;
    let mut has_engine = program.is_none_or(|p| !p.segments.is_empty());
    let mut stack = Stack {
        mass_after_burn_kg: vehicle.map_or(f64::INFINITY, |v| v.launch_mass_kg)
            - program.map_or(0.0, ThrustProgram::propellant_kg),
        vehicle: vehicle.cloned(),
    };
    let Some(phases) = phases else {
        if trajectory_checks {
            c.error(
                None,
                "phases",
                "the scenario has `expect` checks of a run but no phases to fly",
            );
        }
        return vec![];
    };
    if phases.value.is_empty() {
        c.error(
            Some(phases.referenced),
            "phases",
            "the scenario needs at least one phase",
        );
    }
    let mut names = BTreeSet::new();
    let mut out = Vec::new();
    for (k, mut p) in phases.value.into_iter().enumerate() {
        let path = format!("phases[{k}]");
        let name_at = Some(p.name.referenced);
        let name = std::mem::take(&mut p.name.value);
        if !names.insert(name.clone()) {
            c.error(
                name_at,
                &format!("{path}.name"),
                format!("phase name '{name}' is used twice"),
            );
        }
        if name.is_empty() || name.contains('.') {
            c.error(
                name_at,
                &format!("{path}.name"),
                "phase names must be non-empty and contain no '.'",
            );
        }
        let stage = p
            .stage
            .take()
            .and_then(|st| build_stage(c, st, &path, &mut stack));
        if let Some(st) = &stage
            && let Some(p) = &st.program
        {
            has_engine |= !p.segments.is_empty();
        }
        let guidance = build_guidance(c, &p.guidance, &path, stack.vehicle.as_ref());
        let (turn_to_rad, pitch_over) = build_turn(c, &p, &path, &guidance, stack.vehicle.as_ref());
        let (ends, time_limit_s) = build_until(c, &p, &path, has_engine, atmosphere);
        out.push(Phase {
            name,
            guidance,
            turn_to_rad,
            pitch_over,
            stage,
            ends,
            time_limit_s,
        });
    }
    out
}

/// The phase's end conditions and its time limit, s.
fn build_until(
    c: &mut Collector,
    p: &raw::PhaseFile,
    path: &str,
    has_engine: bool,
    atmosphere: AtmosphereModel,
) -> (Vec<EndCondition>, f64) {
    let at = Some(p.until.referenced);
    if p.until.value.is_empty() {
        c.error(
            at,
            &format!("{path}.until"),
            "a phase needs at least one end condition: the phase would never end",
        );
    }
    for (j, u) in p.until.value.iter().enumerate() {
        if !has_engine && matches!(u, raw::UntilFile::Burnout | raw::UntilFile::SegmentBurnout) {
            c.error(
                at,
                &format!("{path}.until[{j}]"),
                "the scenario has no propulsion, so a burnout never happens",
            );
        }
    }
    let time_limit_s = p
        .time_limit
        .as_ref()
        .map_or(DEFAULT_TIME_LIMIT_S, |t| t.value.si);
    let limit_at = p.time_limit.as_ref().map(|t| t.referenced);
    positive(c, time_limit_s, limit_at, &format!("{path}.time_limit"));
    let ends = p
        .until
        .value
        .iter()
        .enumerate()
        .map(|(j, u)| build_end(c, u, &format!("{path}.until[{j}]"), at, atmosphere))
        .collect();
    (ends, time_limit_s)
}

fn build_end(
    c: &mut Collector,
    u: &raw::UntilFile,
    path: &str,
    at: Option<Location>,
    atmosphere: AtmosphereModel,
) -> EndCondition {
    let direction = |d: raw::Direction| match d {
        raw::Direction::Either => Direction::Either,
        raw::Direction::Rising => Direction::Rising,
        raw::Direction::Falling => Direction::Falling,
    };
    match u {
        raw::UntilFile::Burnout => EndCondition::Burnout,
        raw::UntilFile::SegmentBurnout => EndCondition::SegmentBurnout,
        raw::UntilFile::Apogee => EndCondition::APOGEE,
        raw::UntilFile::Impact => EndCondition::IMPACT,
        raw::UntilFile::TimeLimit => EndCondition::TimeLimit,
        raw::UntilFile::Elapsed(t) => {
            positive(c, t, at, &format!("{path}.elapsed"));
            EndCondition::Elapsed(t.si)
        }
        raw::UntilFile::Time(t) => {
            non_negative(c, t, at, &format!("{path}.time"));
            EndCondition::Time(t.si)
        }
        raw::UntilFile::Altitude(x) => EndCondition::Crossing {
            watched: Watched::Altitude,
            value: x.crosses.si,
            direction: direction(x.direction),
            name: "altitude",
        },
        raw::UntilFile::Velocity(x) => {
            non_negative(c, &x.crosses, at, &format!("{path}.velocity.crosses"));
            EndCondition::Crossing {
                watched: Watched::Speed,
                value: x.crosses.si,
                direction: direction(x.direction),
                name: "velocity",
            }
        }
        raw::UntilFile::Mach(x) => {
            if atmosphere == AtmosphereModel::Vacuum {
                c.error(at, &format!("{path}.mach"), "a Mach number is undefined in a vacuum atmosphere: this condition could never happen");
            }
            if !(x.crosses.is_finite() && x.crosses >= 0.0) {
                c.error(
                    at,
                    &format!("{path}.mach.crosses"),
                    format!("must be a finite Mach number >= 0, got {}", x.crosses),
                );
            }
            EndCondition::Crossing {
                watched: Watched::Mach,
                value: x.crosses,
                direction: direction(x.direction),
                name: "mach",
            }
        }
    }
}
