//! The names a run's events answer to: one place defines them, for the loader's
//! predictions (what a check's `at:` may name) and the runner's records.

use super::EndCondition;
use super::model::{GuidanceLaw, InitialState, Phase};
use crate::propulsion::ThrustProgram;
use std::collections::{BTreeMap, BTreeSet};

/// Launch: the first sample of every run.
pub const LAUNCH: &str = "launch";
/// The vehicle leaves the pad: the first instant its thrust exceeds its weight (a name of
/// `launch` when that is at once).
pub const LIFTOFF: &str = "liftoff";
/// The vehicle's last segment is exhausted.
pub const BURNOUT: &str = "burnout";
/// The segment burning when a phase began (or a later one) is exhausted.
pub const SEGMENT_BURNOUT: &str = "segment_burnout";
/// The vehicle reaches the surface falling: the flight ends, whichever phase is running.
pub const IMPACT: &str = "impact";
pub const APOGEE: &str = "apogee";
/// Constant flight-path angle: the wing reaches alpha_max / the angle is regained.
pub const LIFT_LIMITED: &str = "lift_limited";
pub const LIFT_RECOVERED: &str = "lift_recovered";
/// Maximum L/D: held at alpha_max / back at the max-L/D incidence.
pub const ALPHA_LIMITED: &str = "alpha_limited";
pub const ALPHA_RECOVERED: &str = "alpha_recovered";
/// Maximum L/D: held at the load-factor limit / back below it.
pub const LOAD_LIMITED: &str = "load_limited";
pub const LOAD_RECOVERED: &str = "load_recovered";

/// Equilibrium glide: the path has steepened to the glide angle, which is held from here.
pub const GLIDE_ENTERED: &str = "glide_entered";

/// A phase's finite pitch-over reaches its angle; the phase's own law takes over.
pub const PITCH_OVER_END: &str = "pitch_over_end";

/// A non-vertical phase's flight path passes the vertical: the vehicle loops (constant
/// incidence entered too fast for its altitude: Lanchester's phugoid).
pub const LOOPED: &str = "looped";

/// A phase's stage: mass dropped, vehicle or program switched, at the phase's start.
pub const STAGING: &str = "staging";

/// `<segment>.burnout`.
pub fn segment_burnout(segment: &str) -> String {
    format!("{segment}.burnout")
}

/// `<phase>.end`: whatever ended the phase.
pub fn phase_end(phase: &str) -> String {
    format!("{phase}.end")
}

/// `<phase>.<event>`: an event of one phase.
pub fn in_phase(phase: &str, event: &str) -> String {
    format!("{phase}.{event}")
}

/// The other names of the event that ends `phase` on `condition`: `<phase>.end` and
/// `<phase>.<condition>`.
pub fn phase_end_aliases(phase: &str, condition: &str) -> Vec<String> {
    vec![phase_end(phase), in_phase(phase, condition)]
}

/// The events a phase's guidance law can record (mode changes).
pub fn guidance_events(law: &GuidanceLaw) -> &'static [&'static str] {
    match law {
        GuidanceLaw::ConstantFlightPathAngle { .. } => &[LIFT_LIMITED, LIFT_RECOVERED],
        GuidanceLaw::EquilibriumGlide { .. } => &[GLIDE_ENTERED, LIFT_LIMITED, LIFT_RECOVERED],
        GuidanceLaw::MaxLiftDrag {
            max_load_factor: Some(_),
            ..
        } => &[ALPHA_LIMITED, ALPHA_RECOVERED, LOAD_LIMITED, LOAD_RECOVERED],
        GuidanceLaw::MaxLiftDrag { .. } => &[ALPHA_LIMITED, ALPHA_RECOVERED],
        _ => &[],
    }
}

/// The names phase `p`'s events answer to, added to `known`; the bare names (without the
/// phase) added to `bare` with the phase as an owner.
fn phase_event_names(
    p: &Phase,
    known: &mut BTreeSet<String>,
    bare: &mut BTreeMap<String, Vec<String>>,
) {
    known.insert(phase_end(&p.name));
    // The ground ends the flight in any phase, so `impact` happens at most once.
    known.insert(in_phase(&p.name, IMPACT));
    let notices = [
        (!p.guidance.is_vertical()).then_some(LOOPED),
        p.stage.is_some().then_some(STAGING),
    ];
    for name in notices.into_iter().flatten() {
        known.insert(in_phase(&p.name, name));
        let owners = bare.entry(name.to_string()).or_default();
        owners.push(format!("phase {}", p.name));
    }
    let ends = p
        .ends
        .iter()
        .map(EndCondition::name)
        .filter(|&n| n != IMPACT);
    let pitch_over: &[&str] = match p.pitch_over {
        Some(_) => &[PITCH_OVER_END, LIFT_LIMITED, LIFT_RECOVERED],
        None => &[],
    };
    let events = guidance_events(&p.guidance).iter().chain(pitch_over);
    for name in ends.chain(events.copied()) {
        let owners = bare.entry(name.to_string()).or_default();
        let owner = format!("phase {}", p.name);
        if !owners.contains(&owner) {
            owners.push(owner);
        }
        known.insert(in_phase(&p.name, name));
    }
}

/// The names events of this scenario can answer to.
pub struct EventNames {
    pub known: BTreeSet<String>,
    /// Bare condition names that several phases can end with: name -> those phases.
    pub ambiguous: BTreeMap<String, Vec<String>>,
    /// False when the propulsion could not be read, so segment events are unknown.
    pub complete: bool,
}

pub fn possible_event_names(phases: &[Phase], program: Option<&ThrustProgram>) -> EventNames {
    let mut known: BTreeSet<String> = [LAUNCH.to_string(), IMPACT.to_string()].into();
    let mut bare: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for p in phases {
        phase_event_names(p, &mut known, &mut bare);
    }
    for stage_program in phases
        .iter()
        .filter_map(|p| p.stage.as_ref()?.program.as_ref())
    {
        for s in &stage_program.segments {
            known.insert(segment_burnout(&s.name));
        }
    }
    let engine = program.is_some_and(|p| !p.segments.is_empty());
    let mut collisions = BTreeMap::new();
    if let Some(program) = program {
        let count = program.segments.len();
        for (k, s) in program.segments.iter().enumerate() {
            let name = segment_burnout(&s.name);
            // A phase of the same name that ends on a burnout names a second event with the
            // same words, unless it is this (the last) segment's.
            let phase_too = phases.iter().any(|p| {
                p.name == s.name
                    && p.ends
                        .iter()
                        .any(|e| matches!(e, EndCondition::Burnout | EndCondition::SegmentBurnout))
            });
            if phase_too && k + 1 < count {
                collisions.insert(
                    name.clone(),
                    vec![format!("segment {}", s.name), format!("phase {}", s.name)],
                );
            }
            known.insert(name);
        }
    }
    if engine {
        // The vehicle burns out once, whichever phase that ends.
        bare.remove(BURNOUT);
        known.insert(BURNOUT.into());
    }
    let ambiguous = bare
        .into_iter()
        .chain(collisions)
        .filter_map(|(name, owners)| {
            if owners.len() == 1 {
                known.insert(name);
                None
            } else {
                Some((name, owners))
            }
        })
        .collect();
    EventNames {
        known,
        ambiguous,
        complete: program.is_some(),
    }
}

/// The event names a check's `at:` may use in a scenario: [`possible_event_names`], and
/// `liftoff` (bare and in the first phase) when the flight starts on the pad. The loader
/// checks every `at:` against it; `tests/scenarios.rs` checks every name and alias a bundled
/// scenario's run records against it.
pub fn predicted_event_names(
    phases: &[Phase],
    program: Option<&ThrustProgram>,
    initial: &InitialState,
) -> EventNames {
    let mut names = possible_event_names(phases, program);
    if let Some(first) = phases.first().filter(|p| starts_on_pad(initial, p)) {
        names.known.insert(LIFTOFF.to_string());
        names.known.insert(in_phase(&first.name, LIFTOFF));
    }
    names
}

/// Whether the flight starts on the pad (at rest on the surface, flown vertically): it then
/// holds there until its thrust exceeds its weight, and records `liftoff`.
pub fn starts_on_pad(initial: &InitialState, first: &Phase) -> bool {
    initial.velocity_m_s == 0.0 && initial.altitude_m <= 0.0 && first.guidance.is_vertical()
}
