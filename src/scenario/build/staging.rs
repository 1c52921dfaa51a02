//! Staging: a phase that drops mass and may switch vehicle and thrust program. The mass
//! bookkeeping is checked here: the stack must hold more than the stage leaves.

use super::propulsion::build_program;
use super::vehicle::build_vehicle;
use super::{Collector, include, prefix_for, unedited};
use crate::propulsion::ThrustProgram;
use crate::scenario::model::{Stage, Vehicle};
use crate::scenario::raw;
use crate::units::{Mass, Quantity};
use serde_saphyr::Spanned;

/// What the loader knows of the stack as the phases go by.
pub(super) struct Stack {
    /// Mass once the thrust program in use has burnt out, kg.
    pub mass_after_burn_kg: f64,
    /// The vehicle flown now.
    pub vehicle: Option<Vehicle>,
}

/// Check and build the stage of phase `path`, and update `stack`.
pub(super) fn build_stage(
    c: &mut Collector,
    stage: Spanned<raw::StageFile>,
    path: &str,
    stack: &mut Stack,
) -> Option<Stage> {
    let at = Some(stage.referenced);
    let raw::StageFile {
        vehicle,
        propulsion,
        jettison,
    } = stage.value;
    let file = c.file;
    let before = stack.mass_after_burn_kg;
    let (dropped, new_vehicle) = dropped_mass(c, vehicle, jettison.as_ref(), (path, before))?;
    let nothing_happens = dropped == 0.0 && new_vehicle.is_none() && propulsion.is_none();
    let drops_a_part = dropped > 0.0 && dropped < before;
    if nothing_happens || (dropped != 0.0 && !drops_a_part) {
        let what = match &new_vehicle {
            Some(v) => format!("its vehicle weighs {} kg", v.launch_mass_kg),
            None => format!("it would drop {dropped} kg"),
        };
        c.error(
            at,
            &format!("{path}.stage"),
            format!(
                "the stack holds {before} kg here (launch mass less the propellant burnt and \
                 the mass dropped before) and {what}: a stage drops some of the stack, more \
                 than nothing and less than all of it"
            ),
        );
    }
    let propellant = new_vehicle.as_ref().map(|v| v.propellant_kg);
    let program = match propulsion {
        Some(p) => included(
            c,
            file,
            p,
            &format!("{path}.stage.propulsion"),
            |f, pre, p| build_program(f, pre, p, propellant),
        ),
        None => None,
    };
    let after = before - dropped - program.as_ref().map_or(0.0, ThrustProgram::propellant_kg);
    let something_left = after > 0.0;
    if !something_left {
        c.error(
            at,
            &format!("{path}.stage.propulsion"),
            format!(
                "the program burns more propellant than the {} kg the stage has",
                before - dropped
            ),
        );
    }
    stack.mass_after_burn_kg = after;
    if let Some(v) = &new_vehicle {
        stack.vehicle = Some(v.clone());
    }
    Some(Stage {
        jettison_kg: dropped,
        vehicle: new_vehicle.map(Box::new),
        program,
    })
}

/// What a stage drops from a stack of `before` kg, and the vehicle it switches to: the
/// stack's excess over a new `vehicle`, or the `jettison`ed mass (not both).
fn dropped_mass(
    c: &mut Collector,
    vehicle: Option<Spanned<raw::IncludeOr<raw::VehicleFile>>>,
    jettison: Option<&Spanned<Quantity<Mass>>>,
    (path, before): (&str, f64),
) -> Option<(f64, Option<Vehicle>)> {
    let file = c.file;
    match (vehicle, jettison) {
        (Some(_), Some(j)) => {
            c.error(
                Some(j.referenced),
                &format!("{path}.stage.jettison"),
                "give `vehicle` (the mass dropped is what the stack has beyond it) or \
                 `jettison`, not both",
            );
            None
        }
        (Some(v), None) => {
            let built = included(c, file, v, &format!("{path}.stage.vehicle"), |f, p, v| {
                build_vehicle(f, p, v)
            })?;
            Some((before - built.launch_mass_kg, Some(built)))
        }
        (None, Some(j)) => Some((j.value.si, None)),
        (None, None) => Some((0.0, None)),
    }
}

/// The included or inline file `field`, built by `build`, its problems recorded in `c`.
fn included<R: serde::de::DeserializeOwned, T>(
    c: &mut Collector,
    file: &std::path::Path,
    field: Spanned<raw::IncludeOr<R>>,
    path: &str,
    build: impl FnOnce(&std::path::Path, String, R) -> Result<T, crate::scenario::InputError>,
) -> Option<T> {
    match include(c, file, field, path, &unedited) {
        Ok(Some(included)) => {
            c.found.extend(included.found);
            let from = included.file;
            match build(&from, prefix_for(file, &from, path), included.value) {
                Ok(v) => Some(v),
                Err(e) => {
                    c.found.extend(e.diagnostics);
                    None
                }
            }
        }
        Ok(None) => None,
        Err(e) => {
            c.found.extend(e.diagnostics);
            None
        }
    }
}
