//! The vehicle: Table I's body, surfaces and masses, and its aerodynamics (declared tables or
//! the Section IV-V build-up).

use super::{Collector, InputError, non_negative, positive};
use crate::aero::base_pressure::BaseCorrelation;
use crate::aero::buildup::{
    BuildUpOptions, LINEAR_THEORY_INDUCED_FACTOR, NoseWave, SkinFriction,
    THESIS_PRINTED_INDUCED_FACTOR,
};
use crate::aero::friction::THESIS_SKIN_FRICTION;
use crate::aero::{AeroModel, Aerodynamics, BuildUp, CoefficientTable, Evaluation};
use crate::geometry::{Body, Geometry, Surface};
use crate::scenario::model::Vehicle;
use crate::scenario::raw;
use crate::units::{self};
use serde_saphyr::Spanned;
use std::path::Path;

pub(super) fn build_vehicle(
    file: &Path,
    prefix: String,
    v: raw::VehicleFile,
) -> Result<Vehicle, InputError> {
    let mut c = Collector::new(file);
    c.prefix = prefix;
    let d = &v.body.diameter;
    positive(&mut c, &d.value, Some(d.referenced), "body.diameter");
    positive(&mut c, &v.body.length, Some(d.referenced), "body.length");
    let masses = build_masses(&mut c, &v.mass);
    let mut surfaces = [None, None];
    for (k, (surface, name)) in [(v.wing.as_ref(), "wing"), (v.tail.as_ref(), "tail")]
        .into_iter()
        .enumerate()
    {
        surfaces[k] = surface.map(|s| build_surface(&mut c, s, name, k == 0));
    }
    let geometry = build_geometry(&mut c, &v, surfaces);
    let aerodynamics = build_aerodynamics(&mut c, &v.aerodynamics, geometry.as_ref(), d);
    let vehicle = Vehicle {
        name: v.name,
        source: v.source.unwrap_or_default(),
        launch_mass_kg: masses.payload_kg
            + masses.structure_kg
            + masses.propellant_kg
            + masses.residual_propellant_kg,
        payload_kg: masses.payload_kg,
        structure_kg: masses.structure_kg,
        propellant_kg: masses.propellant_kg,
        residual_propellant_kg: masses.residual_propellant_kg,
        diameter_m: d.value.si,
        wing_alpha_max_rad: surfaces[0].and_then(|w| w.alpha_max_rad),
        geometry,
        aerodynamics,
    };
    c.finish(vehicle)
}

/// The masses of Table I, in kg, checked: the payload (default 0), structure, the
/// propellant the program burns, and the residual propellant it never burns (default 0).
struct Masses {
    payload_kg: f64,
    structure_kg: f64,
    propellant_kg: f64,
    residual_propellant_kg: f64,
}

fn build_masses(c: &mut Collector, m: &raw::MassFile) -> Masses {
    let optional = |c: &mut Collector, q: &Option<Spanned<units::Quantity<units::Mass>>>, path| {
        q.as_ref().map_or(0.0, |q| {
            non_negative(c, &q.value, Some(q.referenced), path);
            q.value.si
        })
    };
    let payload_kg = optional(c, &m.payload, "mass.payload");
    let residual_propellant_kg = optional(c, &m.residual_propellant, "mass.residual_propellant");
    let (s, p) = (&m.structure, &m.propellant);
    positive(c, &s.value, Some(s.referenced), "mass.structure");
    non_negative(c, &p.value, Some(p.referenced), "mass.propellant");
    Masses {
        payload_kg,
        structure_kg: s.value.si,
        propellant_kg: p.value.si,
        residual_propellant_kg,
    }
}

/// A wing (`wing`) or tail planform, checked; `name` is its field.
fn build_surface(
    c: &mut Collector,
    spanned: &Spanned<raw::SurfaceFile>,
    name: &str,
    wing: bool,
) -> Surface {
    let s = &spanned.value;
    let at = Some(spanned.referenced);
    positive(c, &s.area, at, &format!("{name}.area"));
    positive(c, &s.span, at, &format!("{name}.span"));
    positive(c, &s.root_chord, at, &format!("{name}.root_chord"));
    if !(s.thickness_ratio > 0.0 && s.thickness_ratio < 0.5) {
        let got = format!(
            "must be a ratio between 0 and 0.5, got {}",
            s.thickness_ratio
        );
        c.error(at, &format!("{name}.thickness_ratio"), got);
    }
    let angles = [
        (
            "leading_edge_sweep",
            Some(&s.leading_edge_sweep),
            units::SWEEP_RANGE,
        ),
        ("alpha_max", s.alpha_max.as_ref(), units::ALPHA_MAX_RANGE),
        ("roll", s.roll.as_ref(), units::ROLL_RANGE),
    ];
    for (field, angle, range) in angles {
        if let Some(Err(m)) = angle.map(|a| units::check_angle(a, range)) {
            c.error(at, &format!("{name}.{field}"), m);
        }
    }
    let panels = s.panels.unwrap_or(if wing { 2 } else { 4 });
    if panels == 0 {
        c.error(at, &format!("{name}.panels"), "must be at least 1");
    }
    // The tails are "rotated 45 deg from plane of wing" (Figs 11-13).
    let default_roll = if wing {
        0.0
    } else {
        std::f64::consts::FRAC_PI_4
    };
    let surface = Surface {
        area_m2: s.area.si,
        panel_span_m: s.span.si,
        root_chord_m: s.root_chord.si,
        leading_edge_sweep_rad: s.leading_edge_sweep.si,
        thickness_ratio: s.thickness_ratio,
        panels: panels.max(1),
        panel_roll_rad: s.roll.as_ref().map_or(default_roll, |r| r.si),
        alpha_max_rad: s.alpha_max.as_ref().map(|a| a.si),
    };
    if panels > 0 && surface.tip_chord_m() < 0.0 {
        c.error(
            at,
            &format!("{name}.area"),
            format!(
                "a trapezoidal panel of span {} m and root chord {} m cannot have {} m^2: the tip chord would be negative",
                s.span.si, s.root_chord.si, surface.panel_area_m2()
            ),
        );
    }
    surface
}

/// Table I's full geometry, when the file gives the nose length (the build-up needs it).
fn build_geometry(
    c: &mut Collector,
    v: &raw::VehicleFile,
    [wing, tail]: [Option<Surface>; 2],
) -> Option<Geometry> {
    let at = Some(v.body.diameter.referenced);
    if let Some(Err(m)) = v
        .body
        .nose_half_angle
        .as_ref()
        .map(|a| units::check_angle(a, units::HALF_ANGLE_RANGE))
    {
        c.error(at, "body.nose_half_angle", m);
    }
    let geometry = v.body.nose_length.as_ref().map(|nose| Geometry {
        body: Body {
            length_m: v.body.length.si,
            diameter_m: v.body.diameter.value.si,
            nose_length_m: nose.si,
        },
        wing,
        tail,
        center_of_gravity_m: v.center_of_gravity.as_ref().map(|q| q.si),
        stated_nose_half_angle_rad: v.body.nose_half_angle.as_ref().map(|q| q.si),
    });
    if let Some(g) = &geometry
        && !(g.body.nose_length_m > 0.0 && g.body.nose_length_m < g.body.length_m)
    {
        c.error(
            at,
            "body.nose_length",
            "must be positive and shorter than the body",
        );
    }
    geometry
}

fn build_aerodynamics(
    c: &mut Collector,
    a: &raw::AeroFile,
    geometry: Option<&Geometry>,
    diameter: &Spanned<units::Quantity<units::Length>>,
) -> Aerodynamics {
    let d2 = diameter.value.si * diameter.value.si;
    match &a.build_up {
        Some(b) => build_up_model(c, a, b, geometry, d2),
        None => table_model(c, a, d2),
    }
}

/// The Section IV-V build-up from the geometry, on d^2 (`d2`).
fn build_up_model(
    c: &mut Collector,
    a: &raw::AeroFile,
    b: &Spanned<raw::BuildUpFile>,
    geometry: Option<&Geometry>,
    d2: f64,
) -> Aerodynamics {
    let at = Some(b.referenced);
    if a.drag.is_some() || a.lift.is_some() {
        c.error(
            at,
            "aerodynamics",
            "give `build_up` or tables (`drag`, `lift`), not both",
        );
    }
    if let Some(area) = &a.reference_area
        && (area.value.si - d2).abs() > 1e-9 * d2
    {
        c.error(
            Some(area.referenced),
            "aerodynamics.reference_area",
            format!(
                "the build-up's coefficients are on d^2 = {d2} m^2; omit reference_area or give d^2"
            ),
        );
    }
    let Some(g) = geometry else {
        c.error(at, "aerodynamics.build_up", "the build-up needs the full geometry: body.nose_length, and the wing and tail planforms");
        return no_aerodynamics(d2);
    };
    match BuildUp::new(*g, &build_up_options(&b.value)) {
        Ok(b) => Aerodynamics {
            reference_area_m2: d2,
            model: AeroModel::BuildUp(Box::new(b)),
        },
        Err(e) => {
            c.error(at, "aerodynamics.build_up", e);
            no_aerodynamics(d2)
        }
    }
}

fn build_up_options(b: &raw::BuildUpFile) -> BuildUpOptions {
    BuildUpOptions {
        friction: match b.skin_friction {
            raw::FrictionChoice::Thesis => SkinFriction::Constant(THESIS_SKIN_FRICTION),
            raw::FrictionChoice::VanDriestII => SkinFriction::VanDriestII,
        },
        base: match b.base_pressure {
            raw::BaseChoice::Love1957 => BaseCorrelation::Love1957,
            raw::BaseChoice::Mccoy1981 => BaseCorrelation::McCoy1981,
            raw::BaseChoice::Fleeman2001 => BaseCorrelation::Fleeman2001,
        },
        nose: match b.nose_wave {
            raw::NoseChoice::TaylorMaccoll => NoseWave::TaylorMaccoll,
            raw::NoseChoice::SlenderCone => NoseWave::SlenderCone,
        },
        induced_factor: match b.induced_drag {
            raw::InducedChoice::LinearTheory => LINEAR_THEORY_INDUCED_FACTOR,
            raw::InducedChoice::ThesisPrinted => THESIS_PRINTED_INDUCED_FACTOR,
        },
        evaluation: match b.evaluation {
            raw::EvaluationChoice::Exact => Evaluation::Exact,
            raw::EvaluationChoice::Tabulated => Evaluation::Tabulated,
        },
    }
}

/// Declared coefficients (a constant drag, or tables) on the file's reference area.
fn table_model(c: &mut Collector, a: &raw::AeroFile, d2: f64) -> Aerodynamics {
    let Some(area) = &a.reference_area else {
        c.error(
            None,
            "aerodynamics.reference_area",
            "tables need the reference area their coefficients are on, e.g. '6.25 ft^2' (d^2)",
        );
        return no_aerodynamics(d2);
    };
    positive(
        c,
        &area.value,
        Some(area.referenced),
        "aerodynamics.reference_area",
    );
    if let Some(t) = &a.lift
        && t.alpha.is_none()
    {
        c.error(
            Some(t.mach.referenced),
            "aerodynamics.lift",
            "a lift table needs `alpha` (wing incidences) and a `grid`: lift depends on incidence",
        );
    }
    let drag = a.drag.as_ref().and_then(|d| build_drag(c, d));
    let lift = a
        .lift
        .as_ref()
        .filter(|t| t.alpha.is_some())
        .and_then(|t| build_table(c, t, "aerodynamics.lift"));
    Aerodynamics {
        reference_area_m2: area.value.si,
        model: AeroModel::tables(drag, lift),
    }
}

/// `drag:` as a constant (`drag: 0.15`, a finite number >= 0) or a table.
fn build_drag(c: &mut Collector, d: &Spanned<raw::DragFile>) -> Option<CoefficientTable> {
    match &d.value {
        raw::DragFile::Constant(cd) if cd.is_finite() && *cd >= 0.0 => {
            Some(CoefficientTable::constant(*cd, String::new()))
        }
        raw::DragFile::Constant(cd) => {
            c.error(
                Some(d.referenced),
                "aerodynamics.drag",
                format!("a constant drag coefficient must be a finite number >= 0, got {cd}"),
            );
            None
        }
        raw::DragFile::Table(t) => build_table(c, t, "aerodynamics.drag"),
    }
}

fn no_aerodynamics(reference_area_m2: f64) -> Aerodynamics {
    Aerodynamics {
        reference_area_m2,
        model: AeroModel::tables(None, None),
    }
}

fn strictly_increasing(values: &[f64]) -> bool {
    values.windows(2).all(|w| w[0] < w[1])
}

fn build_table(c: &mut Collector, t: &raw::TableFile, path: &str) -> Option<CoefficientTable> {
    let at = Some(t.mach.referenced);
    let mach = &t.mach.value;
    let before = c.found.len();
    if mach.is_empty() || !strictly_increasing(mach) || mach.iter().any(|m| *m < 0.0) {
        c.error(
            at,
            &format!("{path}.mach"),
            "must be a non-empty list of increasing Mach numbers >= 0",
        );
    }
    let alpha: Vec<f64> = t.alpha.iter().flatten().map(|a| a.si).collect();
    if t.alpha.is_some() && (alpha.is_empty() || !strictly_increasing(&alpha)) {
        c.error(
            at,
            &format!("{path}.alpha"),
            "must be a non-empty list of increasing angles",
        );
    }
    let values: Vec<f64> = match (&t.values, &t.grid, t.alpha.is_some()) {
        (Some(v), None, false) => {
            if v.value.len() != mach.len() {
                c.error(
                    Some(v.referenced),
                    &format!("{path}.values"),
                    format!(
                        "has {} entries for {} Mach numbers",
                        v.value.len(),
                        mach.len()
                    ),
                );
            }
            v.value.clone()
        }
        (None, Some(g), true) => {
            if g.value.len() != mach.len() || g.value.iter().any(|row| row.len() != alpha.len()) {
                c.error(
                    Some(g.referenced),
                    &format!("{path}.grid"),
                    format!(
                        "must have {} rows (one per Mach number) of {} values (one per alpha)",
                        mach.len(),
                        alpha.len()
                    ),
                );
            }
            g.value.iter().flatten().copied().collect()
        }
        _ => {
            c.error(
                at,
                path,
                "give `values` (one per Mach number) without `alpha`, or `alpha` with a `grid`",
            );
            vec![]
        }
    };
    if values.iter().any(|v| !v.is_finite()) {
        c.error(at, path, "coefficients must be finite numbers");
    }
    (c.found.len() == before).then(|| CoefficientTable {
        mach: mach.clone(),
        alpha_rad: alpha,
        values,
        source: t.source.clone().unwrap_or_default(),
    })
}
