//! The thrust program: segments with known burn times and their thrust laws (Table II,
//! Section VI).

use super::{Collector, InputError, non_negative, positive};
use crate::propulsion::{Segment, ThrustLaw, ThrustProgram};
use crate::scenario::raw;
use serde_saphyr::Location;
use std::collections::BTreeSet;
use std::path::Path;

pub(super) fn build_program(
    file: &Path,
    prefix: String,
    p: raw::PropulsionFile,
    vehicle_propellant_kg: Option<f64>,
) -> Result<ThrustProgram, InputError> {
    let mut c = Collector::new(file);
    c.prefix = prefix;
    let list_at = p.segments.referenced;
    let count = p.segments.value.len();
    let mut start = 0.0;
    let mut burnt = 0.0;
    let mut segments = Vec::new();
    let mut name_places = Vec::new();
    for (k, s) in p.segments.value.into_iter().enumerate() {
        let path = format!("segments[{k}]");
        name_places.push(s.name.referenced);
        let rate = s.burn_rate.value.si;
        positive(
            &mut c,
            &s.burn_rate.value,
            Some(s.burn_rate.referenced),
            &format!("{path}.burn_rate"),
        );
        let left = vehicle_propellant_kg.map(|total| total - burnt);
        let propellant = segment_propellant(&mut c, &s, &path, k + 1 == count, left);
        burnt += propellant;
        if let Some(total) = vehicle_propellant_kg
            && burnt > total * (1.0 + 1e-12)
        {
            over_burn(&mut c, &s, &path, (burnt, total, propellant));
        }
        let law = build_law(&mut c, &s.thrust, &path, s.burn_rate.referenced);
        // A written duration is the segment's length as written: `propellant / rate` need not
        // give it back (10 s x r / r can be 10 s - 2e-15 s, a hair from a phase's 10 s end).
        let duration = match &s.duration {
            _ if rate <= 0.0 => 0.0,
            Some(d) => d.value.si,
            None => propellant / rate,
        };
        segments.push(Segment {
            name: s.name.value,
            burn_rate_kg_s: rate,
            propellant_kg: propellant,
            law,
            start_s: start,
            end_s: start + duration,
        });
        start += duration;
    }
    if let Some(total) = vehicle_propellant_kg
        && count > 0
        && burnt < total * (1.0 - 1e-12)
    {
        c.error(
            Some(list_at),
            "segments",
            format!(
                "the segments burn {:.6} kg of the vehicle's {:.6} kg of propellant; let the last \
                 segment omit `duration` and `propellant` to burn what is left",
                burnt, total
            ),
        );
    }
    unique_names(&mut c, &segments, &name_places);
    let program = ThrustProgram {
        name: p.name.unwrap_or_default(),
        segments,
    };
    c.finish(program)
}

/// The propellant segment `s` burns: its `duration` x burn rate, its `propellant`, or, for the
/// `last` segment giving neither, what is `left` of the vehicle's (0 when unknown).
fn segment_propellant(
    c: &mut Collector,
    s: &raw::SegmentFile,
    path: &str,
    last: bool,
    left: Option<f64>,
) -> f64 {
    match (&s.duration, &s.propellant) {
        (Some(d), None) => {
            positive(c, &d.value, Some(d.referenced), &format!("{path}.duration"));
            d.value.si * s.burn_rate.value.si
        }
        (None, Some(m)) => {
            positive(
                c,
                &m.value,
                Some(m.referenced),
                &format!("{path}.propellant"),
            );
            m.value.si
        }
        (None, None) if last => left.unwrap_or(0.0),
        (None, None) => {
            c.error(Some(s.burn_rate.referenced), path, "give `duration` or `propellant` (only the last segment may omit both and burn what is left)");
            0.0
        }
        (Some(d), Some(_)) => {
            c.error(
                Some(d.referenced),
                path,
                "give `duration` or `propellant`, not both",
            );
            0.0
        }
    }
}

/// A segment name used twice is an error at its second use.
fn unique_names(c: &mut Collector, segments: &[Segment], places: &[Location]) {
    let mut names = BTreeSet::new();
    for (k, (seg, at)) in segments.iter().zip(places).enumerate() {
        if !names.insert(seg.name.as_str()) {
            c.error(
                Some(*at),
                &format!("segments[{k}].name"),
                format!("segment name '{}' is used twice", seg.name),
            );
        }
    }
}

/// The error of a segment that burns past the vehicle's propellant: at its `duration` or
/// `propellant` field, with the numbers and the value that would fit.
fn over_burn(
    c: &mut Collector,
    s: &raw::SegmentFile,
    path: &str,
    (burnt, total, propellant): (f64, f64, f64),
) {
    use crate::units::significant;
    let fits = (propellant - (burnt - total)).max(0.0);
    let rate = s.burn_rate.value.si;
    let (at, field, fix) = match (&s.duration, &s.propellant) {
        (Some(d), _) => (
            d.referenced,
            "duration",
            format!("`duration: {} s`", significant(fits / rate, 6)),
        ),
        (None, Some(m)) => (
            m.referenced,
            "propellant",
            format!("`propellant: {} kg`", significant(fits, 6)),
        ),
        (None, None) => (s.burn_rate.referenced, "burn_rate", String::new()),
    };
    let suggestion = if fix.is_empty() {
        String::new()
    } else {
        format!(": {fix} burns what is left, or give the vehicle more propellant")
    };
    c.error(
        Some(at),
        &format!("{path}.{field}"),
        format!(
            "the segments burn {} kg by the end of this one, more than the vehicle's {} kg of \
             propellant{suggestion}",
            significant(burnt, 9),
            significant(total, 9)
        ),
    );
}

fn build_law(c: &mut Collector, law: &raw::ThrustLawFile, path: &str, at: Location) -> ThrustLaw {
    let path = format!("{path}.thrust");
    let at = Some(at);
    match law {
        raw::ThrustLawFile::Nozzle {
            velocity_thrust,
            sea_level_thrust,
            exit_pressure,
            exit_area,
        } => {
            let path = format!("{path}.nozzle");
            non_negative(c, exit_pressure, at, &format!("{path}.exit_pressure"));
            non_negative(c, exit_area, at, &format!("{path}.exit_area"));
            let (pe, ae) = (exit_pressure.si, exit_area.si);
            let velocity_thrust_n = match (velocity_thrust, sea_level_thrust) {
                (Some(f_v), None) => {
                    positive(c, f_v, at, &format!("{path}.velocity_thrust"));
                    f_v.si
                }
                (None, Some(f_sl)) => sea_level_form(c, f_sl, (pe, ae), at, &path),
                (Some(_), Some(_)) | (None, None) => {
                    c.error(
                        at,
                        &path,
                        "give `velocity_thrust` (F_v) or `sea_level_thrust` (F_sl, from which \
                         F_v = F_sl - (P_e - 101325 Pa) A_e), exactly one",
                    );
                    0.0
                }
            };
            ThrustLaw::Nozzle {
                velocity_thrust_n,
                exit_pressure_pa: pe,
                exit_area_m2: ae,
            }
        }
        raw::ThrustLawFile::Constant(f) => {
            non_negative(c, f, at, &format!("{path}.constant"));
            ThrustLaw::Constant { thrust_n: f.si }
        }
        raw::ThrustLawFile::ExhaustVelocity(v) => {
            positive(c, v, at, &format!("{path}.exhaust_velocity"));
            ThrustLaw::ExhaustVelocity {
                exhaust_velocity_m_s: v.si,
            }
        }
        raw::ThrustLawFile::SpecificImpulse(isp) => {
            positive(c, isp, at, &format!("{path}.specific_impulse"));
            ThrustLaw::SpecificImpulse { isp_s: isp.si }
        }
    }
}

/// F_v of a nozzle given by its sea-level thrust `f_sl` and its exit pressure and area
/// (`pe_ae`): F_v = F_sl - (P_e - 101,325 Pa) A_e, which must be positive.
fn sea_level_form(
    c: &mut Collector,
    f_sl: &crate::units::Quantity<crate::units::Force>,
    (pe, ae): (f64, f64),
    at: Option<Location>,
    path: &str,
) -> f64 {
    use crate::propulsion::velocity_thrust_from_sea_level;
    use crate::units::significant;
    positive(c, f_sl, at, &format!("{path}.sea_level_thrust"));
    let f_v = velocity_thrust_from_sea_level(f_sl.si, pe, ae);
    if f_sl.si > 0.0 && f_v <= 0.0 {
        c.error(
            at,
            &format!("{path}.sea_level_thrust"),
            format!(
                "gives a velocity thrust F_v = F_sl - (P_e - 101325 Pa) A_e = {} N, not \
                 positive: check the exit pressure and area",
                significant(f_v, 6)
            ),
        );
    }
    f_v
}
