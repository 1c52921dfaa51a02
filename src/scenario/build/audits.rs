//! Audits resolved when the scenario is built: the thrust segment an audit names becomes an
//! index, its atmosphere is chosen, and every part of the vehicle its quantity needs is found
//! now, so judging an audit later never fails on a lookup.

use super::Collector;
use crate::aero::AeroModel;
use crate::atmosphere::AtmosphereModel;
use crate::propulsion::{ThrustLaw, ThrustProgram};
use crate::scenario::ModelAudit;
use crate::scenario::model::Vehicle;
use crate::scenario::raw::audit::{ModelQuantity, Need};
use serde_saphyr::Location;

/// What an audit is resolved against: the built vehicle and program (absent when they had
/// errors of their own, whose diagnostics are already collected) and the scenario's
/// atmosphere.
pub(super) struct AuditScope<'a> {
    pub vehicle: Option<&'a Vehicle>,
    pub program: Option<&'a ThrustProgram>,
    pub atmosphere: AtmosphereModel,
}

/// `quantity` resolved in `scope`; each problem is reported at `at`, field `path`.
pub(super) fn resolve_audit(
    c: &mut Collector,
    quantity: ModelQuantity,
    at: Location,
    path: &str,
    scope: &AuditScope,
) -> ModelAudit {
    let mut refuse = |message: String| c.error(Some(at), path, message);
    if let Some(vehicle) = scope.vehicle {
        for need in quantity.needs() {
            if let Some(missing) = missing(vehicle, *need) {
                refuse(missing.to_string());
            }
        }
    }
    if let Some(problem) = quantity.argument_problem() {
        refuse(problem.to_string());
    }
    let segment = match (quantity.segment(), scope.program) {
        (Some((name, needs_nozzle)), Some(program)) => {
            let found = program.segments.iter().position(|s| s.name == name);
            match found.map(|k| &program.segments[k].law) {
                None => refuse(format!("no thrust segment is called '{name}'")),
                Some(ThrustLaw::Nozzle { .. }) => {}
                Some(_) if needs_nozzle => {
                    refuse(format!("segment '{name}' has no nozzle exit pressure"))
                }
                Some(_) => {}
            }
            found
        }
        _ => None,
    };
    let atmosphere = quantity
        .atmosphere()
        .map_or(scope.atmosphere, |a| a.model());
    ModelAudit {
        quantity,
        segment,
        atmosphere,
    }
}

/// Why `vehicle` lacks what `need` asks for, if it does.
fn missing(vehicle: &Vehicle, need: Need) -> Option<&'static str> {
    let geometry = vehicle.geometry.as_ref();
    let has = match need {
        Need::Geometry => geometry.is_some(),
        Need::CenterOfGravity => geometry.is_none_or(|g| g.center_of_gravity_m.is_some()),
        Need::Wing => geometry.is_none_or(|g| g.wing.is_some()),
        Need::Tail => geometry.is_none_or(|g| g.tail.is_some()),
        Need::AnySurface => geometry.is_none_or(|g| g.wing.is_some() || g.tail.is_some()),
        Need::AlphaMax => {
            geometry.is_none_or(|g| g.wing.as_ref().is_none_or(|w| w.alpha_max_rad.is_some()))
        }
        Need::BuildUp => matches!(vehicle.aerodynamics.model, AeroModel::BuildUp(_)),
    };
    (!has).then_some(match need {
        Need::Geometry => "the vehicle gives no full geometry (body.nose_length)",
        Need::CenterOfGravity => "the vehicle gives no centre of gravity",
        Need::Wing => "the vehicle has no wing",
        Need::Tail => "the vehicle has no tail",
        Need::AnySurface => "the vehicle has no surfaces",
        Need::AlphaMax => "the wing gives no alpha_max",
        Need::BuildUp => "needs the build-up aerodynamics",
    })
}
