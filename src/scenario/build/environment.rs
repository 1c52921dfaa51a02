//! Earth model, solver settings and the state at launch.

use super::{Collector, non_negative, positive};
use crate::earth::{Earth, MEAN_RADIUS_M};
use crate::scenario::model::{InitialState, Location, Method, SolverSettings};
use crate::scenario::raw;
use crate::units::STANDARD_GRAVITY;
use serde_saphyr::Spanned;

pub(super) fn build_earth(c: &mut Collector, e: Option<&Spanned<raw::EarthFile>>) -> Earth {
    let default = raw::EarthFile::default();
    let at = e.map(|e| e.referenced);
    let e = e.map_or(&default, |e| &e.value);
    let radius = e.radius.as_ref().map_or(MEAN_RADIUS_M, |r| r.si);
    let g0 = e.g0.as_ref().map_or(STANDARD_GRAVITY, |g| g.si);
    let gm = e.gm.as_ref().map_or(g0 * radius * radius, |g| g.si);
    positive(c, radius, at, "earth.radius");
    positive(c, g0, at, "earth.g0");
    positive(c, gm, at, "earth.gm");
    Earth {
        shape: e.shape.model(),
        gravity: e.gravity.model(),
        radius_m: radius,
        g0_m_s2: g0,
        gm_m3_s2: gm,
    }
}

pub(super) fn build_solver(
    c: &mut Collector,
    s: Option<&Spanned<raw::SolverFile>>,
) -> SolverSettings {
    let default = raw::SolverFile::default();
    let at = s.map(|s| s.referenced);
    let s = s.map_or(&default, |s| &s.value);
    let d = SolverSettings::default();
    let settings = SolverSettings {
        method: match s.method {
            raw::SolverMethod::Dop853 => Method::Dop853,
            raw::SolverMethod::Dopri5 => Method::Dopri5,
        },
        location: match s.location {
            raw::SolverLocation::Interpolant => Location::Interpolant,
            raw::SolverLocation::ExactStep => Location::ExactStep,
        },
        rtol: s.rtol.unwrap_or(d.rtol),
        atol: s.atol.unwrap_or(d.atol),
        max_step_s: s.max_step.as_ref().map_or(d.max_step_s, |m| m.si),
        max_steps: s.max_steps.unwrap_or(d.max_steps),
    };
    for (value, name) in [
        (settings.rtol, "solver.rtol"),
        (settings.atol, "solver.atol"),
    ] {
        if !(value > 0.0 && value < 1.0) {
            c.error(at, name, format!("must be between 0 and 1, got {value}"));
        } else if value < 1e-14 {
            c.error(
                at,
                name,
                format!("{value} is below what double precision can deliver (1e-14)"),
            );
        }
    }
    positive(c, settings.max_step_s, at, "solver.max_step");
    if settings.max_steps == 0 {
        c.error(at, "solver.max_steps", "must be at least 1");
    }
    settings
}

pub(super) fn build_initial(
    c: &mut Collector,
    i: Option<&Spanned<raw::InitialFile>>,
) -> InitialState {
    let default = raw::InitialFile::default();
    let at = i.map(|i| i.referenced);
    let i = i.map_or(&default, |i| &i.value);
    let state = InitialState {
        altitude_m: i.altitude.as_ref().map_or(0.0, |q| q.si),
        range_m: i.range.as_ref().map_or(0.0, |q| q.si),
        velocity_m_s: i.velocity.as_ref().map_or(0.0, |q| q.si),
        flight_path_angle_rad: i
            .flight_path_angle
            .as_ref()
            .map_or(std::f64::consts::FRAC_PI_2, |q| q.si),
    };
    non_negative(c, state.velocity_m_s, at, "initial.velocity");
    if state.flight_path_angle_rad.abs() > std::f64::consts::FRAC_PI_2 + 1e-12 {
        c.error(
            at,
            "initial.flight_path_angle",
            "must lie between -90 deg and 90 deg",
        );
    }
    state
}
