//! A phase's guidance law and its finite pitch-over, checked against the vehicle flying it.

use super::Collector;
use crate::aero::AeroModel;
use crate::scenario::model::Vehicle;
use crate::scenario::raw;
use crate::scenario::{GuidanceLaw, PitchOver, Schedule, ScheduleAxis, TurnRate};
use crate::units::{self, Angle, Quantity};
use serde_saphyr::{Location, Spanned};
use std::f64::consts::{FRAC_PI_2, PI};

/// Where a law's problems are reported.
struct Place<'v> {
    at: Option<Location>,
    path: String,
    vehicle: Option<&'v Vehicle>,
}

impl Place<'_> {
    /// Record an error if the vehicle has no lift model.
    fn needs_lift(&self, c: &mut Collector, law: &str) {
        if self.vehicle.is_some_and(|v| !v.aerodynamics.has_lift()) {
            c.error(
                self.at,
                &self.path,
                format!("{law} needs lift: a wing (with build_up) or a lift table"),
            );
        }
    }

    /// The wing's largest incidence (Table I, assumption 4); 0 stands in when it cannot be
    /// known, after an error has been recorded.
    fn alpha_max(&self, c: &mut Collector, law: &str) -> f64 {
        self.needs_lift(c, law);
        let max = self.vehicle.and_then(|v| v.wing_alpha_max_rad);
        if self.vehicle.is_some() && max.is_none() {
            c.error(
                self.at,
                &self.path,
                format!("{law} needs the wing's alpha_max (vehicle.wing.alpha_max)"),
            );
        }
        max.unwrap_or(0.0)
    }

    /// Record an error if incidence `a` at `field` is beyond the wing's alpha_max.
    fn within_alpha_max(&self, c: &mut Collector, a: &Quantity<Angle>, field: &str) {
        if let Some(max) = self.vehicle.and_then(|v| v.wing_alpha_max_rad)
            && a.si.abs() > max + 1e-12
        {
            c.error(
                self.at,
                &format!("{}.{field}", self.path),
                format!(
                    "{a} is more than the wing's alpha_max of {} deg",
                    max.to_degrees()
                ),
            );
        }
    }
}

/// The guidance law of a phase, with the vehicle's wing limits it needs.
pub(super) fn build_guidance(
    c: &mut Collector,
    g: &Spanned<raw::GuidanceFile>,
    path: &str,
    vehicle: Option<&Vehicle>,
) -> GuidanceLaw {
    let place = Place {
        at: Some(g.referenced),
        path: format!("{path}.guidance"),
        vehicle,
    };
    match &g.value {
        raw::GuidanceFile::Vertical => GuidanceLaw::Vertical,
        raw::GuidanceFile::Ballistic => GuidanceLaw::Ballistic,
        raw::GuidanceFile::ConstantIncidence(a) => {
            place.needs_lift(c, "constant_incidence");
            if let Err(m) = units::check_angle(a, units::INCIDENCE_RANGE) {
                c.error(place.at, &format!("{}.constant_incidence", place.path), m);
            }
            place.within_alpha_max(c, a, "constant_incidence");
            GuidanceLaw::ConstantIncidence { alpha_rad: a.si }
        }
        raw::GuidanceFile::ConstantFlightPathAngle(theta) => {
            constant_flight_path_angle(c, &place, theta)
        }
        raw::GuidanceFile::MaxLiftDrag(m) => max_lift_drag(c, &place, m),
        raw::GuidanceFile::IncidenceSchedule(s) => incidence_schedule(c, &place, s),
        raw::GuidanceFile::EquilibriumGlide(e) => {
            let alpha_max_rad = place.alpha_max(c, "equilibrium_glide");
            if !(e.angle.si < 0.0 && e.angle.si > -FRAC_PI_2) {
                c.error(
                    place.at,
                    &format!("{}.equilibrium_glide.angle", place.path),
                    format!(
                        "{} is not a glide angle: it must lie strictly between -90 deg and 0 \
                         deg (a glide descends)",
                        e.angle
                    ),
                );
            }
            GuidanceLaw::EquilibriumGlide {
                theta_rad: e.angle.si,
                alpha_max_rad,
            }
        }
        raw::GuidanceFile::PitchProgram(p) => {
            let at: Vec<f64> = p.elapsed.iter().map(|t| t.si).collect();
            let field = format!("{}.pitch_program", place.path);
            let schedule = schedule(
                c,
                place.at,
                &field,
                (ScheduleAxis::Elapsed, at),
                &p.attitude,
            );
            for (j, a) in p.attitude.iter().enumerate() {
                if a.si.abs() > PI {
                    let here = format!("{field}.attitude[{j}]");
                    c.error(
                        place.at,
                        &here,
                        format!("{a} is not an attitude: it must lie within +/-180 deg"),
                    );
                }
            }
            GuidanceLaw::PitchProgram(schedule)
        }
    }
}

fn constant_flight_path_angle(
    c: &mut Collector,
    place: &Place<'_>,
    theta: &Quantity<Angle>,
) -> GuidanceLaw {
    let alpha_max_rad = place.alpha_max(c, "constant_flight_path_angle");
    if theta.si.abs() >= FRAC_PI_2 {
        c.error(
            place.at,
            &format!("{}.constant_flight_path_angle", place.path),
            format!(
                "{theta} is not a climb angle: it must lie strictly between -90 deg \
                 and 90 deg (use `vertical` for 90 deg)"
            ),
        );
    }
    GuidanceLaw::ConstantFlightPathAngle {
        theta_rad: theta.si,
        alpha_max_rad,
    }
}

fn max_lift_drag(c: &mut Collector, place: &Place<'_>, m: &raw::MaxLiftDragFile) -> GuidanceLaw {
    let alpha_max_rad = place.alpha_max(c, "max_lift_drag");
    if place
        .vehicle
        .is_some_and(|v| !matches!(v.aerodynamics.model, AeroModel::BuildUp(_)))
    {
        c.error(
            place.at,
            &place.path,
            "max_lift_drag needs the build-up aerodynamics (`aerodynamics: { build_up: \
             {} }`): its incidence is Section V's maximum-L/D condition C_D0 = C_Di",
        );
    }
    if let Some(n) = m.max_load_factor
        && !(n.is_finite() && n > 0.0)
    {
        c.error(
            place.at,
            &format!("{}.max_lift_drag.max_load_factor", place.path),
            format!("must be a positive number (lift over weight), got {n}"),
        );
    }
    GuidanceLaw::MaxLiftDrag {
        alpha_max_rad,
        max_load_factor: m.max_load_factor,
    }
}

fn incidence_schedule(
    c: &mut Collector,
    place: &Place<'_>,
    s: &raw::IncidenceScheduleFile,
) -> GuidanceLaw {
    place.needs_lift(c, "incidence_schedule");
    let field = format!("{}.incidence_schedule", place.path);
    let axis = match (&s.elapsed, &s.mach) {
        (Some(t), None) => (ScheduleAxis::Elapsed, t.iter().map(|t| t.si).collect()),
        (None, Some(m)) => (ScheduleAxis::Mach, m.clone()),
        _ => {
            c.error(
                place.at,
                &field,
                "give the schedule's abscissae as exactly one of `elapsed` (times since the \
                 phase began) or `mach` (Mach numbers)",
            );
            return GuidanceLaw::IncidenceSchedule(Schedule {
                axis: ScheduleAxis::Elapsed,
                at: vec![0.0],
                angle_rad: vec![0.0],
            });
        }
    };
    for (j, a) in s.incidence.iter().enumerate() {
        if let Err(m) = units::check_angle(a, units::INCIDENCE_RANGE) {
            c.error(place.at, &format!("{field}.incidence[{j}]"), m);
        }
        place.within_alpha_max(c, a, &format!("incidence_schedule.incidence[{j}]"));
    }
    GuidanceLaw::IncidenceSchedule(schedule(c, place.at, &field, axis, &s.incidence))
}

/// A schedule from its abscissae and angles: as many of each, at least one, the abscissae
/// finite, non-negative and strictly increasing.
fn schedule(
    c: &mut Collector,
    at: Option<Location>,
    field: &str,
    (axis, abscissae): (ScheduleAxis, Vec<f64>),
    angles: &[Quantity<Angle>],
) -> Schedule {
    let name = match axis {
        ScheduleAxis::Elapsed => "elapsed",
        ScheduleAxis::Mach => "mach",
    };
    if abscissae.len() != angles.len() || angles.is_empty() {
        c.error(
            at,
            field,
            format!(
                "the schedule has {} `{name}` values and {} angles: give one angle per \
                 point, at least one point",
                abscissae.len(),
                angles.len()
            ),
        );
    }
    let ordered = abscissae.windows(2).all(|w| w[0] < w[1]);
    let valid = abscissae.iter().all(|x| x.is_finite() && *x >= 0.0);
    if !(ordered && valid) {
        c.error(
            at,
            &format!("{field}.{name}"),
            "the points must be finite, non-negative and strictly increasing",
        );
    }
    let n = abscissae.len().min(angles.len()).max(1);
    let mut angle_rad: Vec<f64> = angles.iter().map(|a| a.si).collect();
    angle_rad.resize(n, 0.0);
    let mut at_points = abscissae;
    at_points.resize(n, 0.0);
    Schedule {
        axis,
        at: at_points,
        angle_rad,
    }
}

/// A phase's turn at its start: `turn_to`'s instantaneous one (rad) or a finite `pitch_over`.
pub(super) fn build_turn(
    c: &mut Collector,
    p: &raw::PhaseFile,
    path: &str,
    guidance: &GuidanceLaw,
    vehicle: Option<&Vehicle>,
) -> (Option<f64>, Option<PitchOver>) {
    let turn_to_rad = p.turn_to.as_ref().map(|t| {
        let within = t.value.si.abs() <= FRAC_PI_2;
        if guidance.is_vertical() || !within {
            let why = if guidance.is_vertical() {
                "a vertical phase flies at +/-90 deg: turn_to belongs to the phase that leaves the vertical"
            } else {
                "a flight-path angle lies between -90 deg and 90 deg"
            };
            c.error(Some(t.referenced), &format!("{path}.turn_to"), why);
        }
        t.value.si
    });
    let pitch_over = p
        .pitch_over
        .as_ref()
        .and_then(|po| build_pitch_over(c, po, path, guidance, vehicle));
    if let (Some(_), Some(t)) = (&p.pitch_over, &p.turn_to) {
        c.error(
            Some(t.referenced),
            &format!("{path}.turn_to"),
            "a phase turns either instantly (`turn_to`) or by a finite `pitch_over`, not both",
        );
    }
    (turn_to_rad, pitch_over)
}

/// A phase's finite pitch-over, checked against its law and its vehicle's wing.
fn build_pitch_over(
    c: &mut Collector,
    po: &Spanned<raw::PitchOverFile>,
    path: &str,
    law: &GuidanceLaw,
    vehicle: Option<&Vehicle>,
) -> Option<PitchOver> {
    let place = Place {
        at: Some(po.referenced),
        path: format!("{path}.pitch_over"),
        vehicle,
    };
    let p = &po.value;
    let alpha_max_rad = place.alpha_max(c, "pitch_over");
    if law.is_vertical() || law.schedule().is_some() {
        c.error(
            place.at,
            &place.path,
            format!(
                "a pitch_over turns the path by wing lift before the phase's own law; `{}` \
                 steers the whole phase itself",
                law.name()
            ),
        );
    }
    if p.to.si.abs() >= FRAC_PI_2 {
        c.error(
            place.at,
            &format!("{}.to", place.path),
            format!(
                "{} is not a flight-path angle strictly between -90 deg and 90 deg",
                p.to
            ),
        );
    }
    if let GuidanceLaw::ConstantFlightPathAngle { theta_rad, .. } = law
        && (theta_rad - p.to.si).abs() > 1e-12
    {
        c.error(
            place.at,
            &format!("{}.to", place.path),
            format!(
                "the climb holds {} deg, so the pitch-over must end there, not at {}",
                theta_rad.to_degrees(),
                p.to
            ),
        );
    }
    let how = match (&p.rate, p.load_factor) {
        (Some(r), None) if r.si > 0.0 && r.si.is_finite() => TurnRate::Rate(r.si),
        (None, Some(n)) if n > 0.0 && n.is_finite() => TurnRate::LoadFactor(n),
        _ => {
            c.error(
                place.at,
                &place.path,
                "give exactly one of `rate` (a positive angular rate, e.g. `2 deg/s`) or \
                 `load_factor` (a positive lift over weight, e.g. `2`)",
            );
            return None;
        }
    };
    Some(PitchOver {
        to_rad: p.to.si,
        how,
        alpha_max_rad,
    })
}
