//! Limits a checked scenario must keep, applied to what `build` returns: the sums it formed are
//! finite, names and ids are printable, and a run cannot exhaust memory.
//!
//! These rules see the checked model, not the file, so their diagnostics carry the field path
//! but no line and column. A rule that `build` takes over (with the field's place) is never
//! reached here, because `build` refuses first.

use super::GuidanceLaw;
use super::diagnostic::{Diagnostic, InputError};
use super::model::{Phase, Scenario};
use crate::scenario::Measure;
use crate::{text, units};
use std::f64::consts::FRAC_PI_2;

/// Largest `solver.max_steps` (steps of one integration leg).
pub const MAX_STEPS_LIMIT: u32 = 1_000_000;

/// Largest number of steps a scenario may store: phases x `solver.max_steps`. Each stored step
/// is a sample in memory (about 130 bytes) and a row of `trajectory.csv` (about 200 bytes).
pub const MAX_STORED_STEPS: u64 = 4_000_000;

/// Every limit `sc` breaks, or `Ok`.
pub fn check(sc: &Scenario) -> Result<(), InputError> {
    let mut found = Vec::new();
    let mut error = |path: &str, message: String| {
        found.push(Diagnostic::new(&sc.file, None, path, message));
    };
    if let Err(m) = launch_mass(&sc.vehicle) {
        error("vehicle.mass", m);
    }
    for (what, name, path) in names(sc) {
        if let Some(m) = text::control_character(name, what) {
            error(&path, m);
        }
    }
    for (k, seg) in sc.program.segments.iter().enumerate() {
        if !(seg.propellant_kg > 0.0 && seg.end_s > seg.start_s) {
            error(
                &format!("propulsion.segments[{k}]"),
                format!(
                    "segment '{}' burns no propellant ({} kg; the vehicle carries {} kg), so its \
                     burnout never comes: give the vehicle propellant for it, or remove the segment",
                    text::escape_controls(&seg.name),
                    units::significant(seg.propellant_kg, 6),
                    units::significant(sc.vehicle.propellant_kg, 6),
                ),
            );
        }
    }
    let at_launch = refused_at_launch(sc);
    let from_rest = at_launch.is_some();
    if let Some((path, message)) = at_launch {
        error(path, message);
    }
    if let Some((k, phase)) = ballistic_from_the_vertical(sc).filter(|_| !from_rest) {
        error(
            &format!("phases[{k}].guidance"),
            format!(
                "phase '{}' is ballistic but starts on the vertical (the launch flight path angle \
                 is {} deg and every phase before it is vertical): a ballistic path's angle is \
                 undefined where the speed passes through zero at the top, so its apogee cannot \
                 be found; fly it with `guidance: vertical`, or launch below 90 deg",
                text::escape_controls(&phase.name),
                units::significant(sc.initial.flight_path_angle_rad.to_degrees(), 6),
            ),
        );
    }
    let steps = sc.solver.max_steps;
    if steps > MAX_STEPS_LIMIT {
        error(
            "solver.max_steps",
            format!("{steps} is more than the limit of {MAX_STEPS_LIMIT} steps per leg"),
        );
    } else if u64::from(steps) * sc.phases.len() as u64 > MAX_STORED_STEPS {
        error(
            "solver.max_steps",
            format!(
                "{} phases x solver.max_steps {steps} could store {} steps, more than the limit \
                 of {MAX_STORED_STEPS} (about {} MB of memory and {} MB of trajectory.csv): \
                 lower solver.max_steps or use fewer phases",
                sc.phases.len(),
                u64::from(steps) * sc.phases.len() as u64,
                MAX_STORED_STEPS * 130 / 1_000_000,
                MAX_STORED_STEPS * 200 / 1_000_000,
            ),
        );
    }
    if found.is_empty() {
        Ok(())
    } else {
        Err(InputError { diagnostics: found })
    }
}

/// The launch mass, kg, or why it is not a finite number (the sum of finite masses can
/// overflow).
fn launch_mass(v: &super::model::Vehicle) -> Result<f64, String> {
    let masses = [
        v.payload_kg,
        v.structure_kg,
        v.propellant_kg,
        v.residual_propellant_kg,
    ];
    let (what, parts) = if v.residual_propellant_kg == 0.0 {
        ("payload + structure + propellant", &masses[..3])
    } else {
        (
            "payload + structure + propellant + residual propellant",
            &masses[..],
        )
    };
    units::finite_sum(&format!("the launch mass in kg ({what})"), parts)
}

/// What the run would refuse at t = 0, entering the first phase from the launch state (the
/// rules of the phase entry in `sim`, applied here so that `wingrange check` finds them): a
/// law that needs a flight path started from rest, vertical guidance on a tilted path, or a
/// vehicle at rest on the pad with no thrust program to lift it.
fn refused_at_launch(sc: &Scenario) -> Option<(&'static str, String)> {
    let first = sc.phases.first()?;
    let init = &sc.initial;
    let name = text::escape_controls(&first.name);
    let theta_deg = units::significant(init.flight_path_angle_rad.to_degrees(), 6);
    if first.guidance.is_vertical() {
        if init.velocity_m_s != 0.0 && init.flight_path_angle_rad.cos().abs() > 1e-9 {
            return Some((
                "phases[0].guidance",
                format!(
                    "phase '{name}' flies vertical guidance, but the launch flight path angle \
                     is {theta_deg} deg (initial.flight_path_angle): vertical guidance flies \
                     straight up or down; launch at 90 deg, or steer the first phase with a law \
                     that follows the path (e.g. `ballistic`)"
                ),
            ));
        }
        let on_pad = init.velocity_m_s == 0.0 && init.altitude_m <= 0.0;
        if on_pad && sc.program.segments.is_empty() {
            let propellant = if sc.vehicle.propellant_kg > 0.0 {
                format!(
                    " (its {} kg of propellant is never burnt)",
                    units::significant(sc.vehicle.propellant_kg, 6)
                )
            } else {
                String::new()
            };
            return Some((
                "propulsion",
                format!(
                    "the vehicle starts at rest on the pad and the scenario has no thrust \
                     program{propellant}: it never lifts off; add `propulsion:`, or start it \
                     with a speed or an altitude (`initial:`)"
                ),
            ));
        }
        return None;
    }
    (init.velocity_m_s.abs() <= 1e-9).then(|| {
        (
            "phases[0].guidance",
            format!(
                "phase '{name}' flies {} guidance from rest (the initial velocity is 0 m/s): the \
                     flight path is undefined at zero speed; give `initial: {{ velocity: ... }}`, \
                     or fly the first phase with `guidance: vertical` (it holds on the pad until \
                     the thrust exceeds the weight)",
                first.guidance.name()
            ),
        )
    })
}

/// The first ballistic phase of `sc` if it would start exactly on the vertical: the launch is
/// at +/-90 deg and only vertical phases come before it (a vertical phase holds the angle).
fn ballistic_from_the_vertical(sc: &Scenario) -> Option<(usize, &Phase)> {
    let vertical = (sc.initial.flight_path_angle_rad.abs() - FRAC_PI_2).abs() < 1e-12;
    let (k, phase) = sc
        .phases
        .iter()
        .enumerate()
        .find(|(_, p)| !p.guidance.is_vertical())?;
    // A turn at the phase's start (`turn_to`) off the vertical leaves it.
    let turned_off = phase
        .turn_to_rad
        .is_some_and(|t| (t.abs() - FRAC_PI_2).abs() >= 1e-12);
    (vertical && !turned_off && phase.guidance == GuidanceLaw::Ballistic).then_some((k, phase))
}

/// The names and ids of `sc` that reach outputs: (what it is, the text, its field path).
fn names(sc: &Scenario) -> Vec<(&'static str, &str, String)> {
    let mut out = vec![
        (
            "a vehicle name",
            sc.vehicle.name.as_str(),
            "vehicle.name".to_string(),
        ),
        (
            "a thrust program name",
            sc.program.name.as_str(),
            "propulsion.name".to_string(),
        ),
    ];
    for (k, p) in sc.phases.iter().enumerate() {
        out.push(("a phase name", p.name.as_str(), format!("phases[{k}].name")));
    }
    for (k, s) in sc.program.segments.iter().enumerate() {
        out.push((
            "a segment name",
            s.name.as_str(),
            format!("propulsion.segments[{k}].name"),
        ));
    }
    let (mut expect, mut audit) = (0, 0);
    for c in &sc.checks {
        let (list, k) = match c.measure {
            Measure::Run { .. } | Measure::Study(_) => ("expect", &mut expect),
            Measure::Model(_) => ("audit", &mut audit),
        };
        out.push(("a check id", c.id.as_str(), format!("{list}[{k}].id")));
        *k += 1;
    }
    out
}
