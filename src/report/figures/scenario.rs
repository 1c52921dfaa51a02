//! The plots every run gets, beside its `trajectory.csv`: altitude against range, altitude
//! and velocity, Mach number, dynamic pressure, flight-path angle and forces against time,
//! with phase boundaries and events marked. They are functions of the [`Trajectory`] alone
//! (plus a name and a caption), so any scenario, and the thesis's Fig. 24, use the same code.

use super::display::{DEG, FT, FT2, LBF};
use super::{Axis, Chart, Line, MarkKind, Side};
use crate::scenario::Scenario;
use crate::sim::{Sample, Trajectory};

/// A plotted quantity of a sample, in display units.
#[derive(Clone, Copy)]
pub struct Quantity {
    pub name: &'static str,
    pub label: &'static str,
    pub of: fn(&Sample) -> f64,
}

pub const TIME: Quantity = Quantity {
    name: "time",
    label: "time (s)",
    of: |s| s.time_s,
};
pub const RANGE: Quantity = Quantity {
    name: "range",
    label: "horizontal range (ft)",
    of: |s| s.state.range_m / FT,
};
pub const ALTITUDE: Quantity = Quantity {
    name: "altitude",
    label: "altitude (ft)",
    of: |s| s.state.altitude_m / FT,
};
pub const VELOCITY: Quantity = Quantity {
    name: "velocity",
    label: "velocity (ft/s)",
    of: |s| s.state.velocity_m_s / FT,
};
pub const MACH: Quantity = Quantity {
    name: "mach",
    label: "Mach number",
    of: |s| s.forces.mach,
};
pub const DYNAMIC_PRESSURE: Quantity = Quantity {
    name: "dynamic-pressure",
    label: "dynamic pressure (lb/ft²)",
    of: |s| s.forces.dynamic_pressure_pa / (LBF / FT2),
};
pub const FLIGHT_PATH_ANGLE: Quantity = Quantity {
    name: "flight-path-angle",
    label: "flight-path angle (deg)",
    of: |s| s.state.flight_path_angle_rad * DEG,
};
pub const THRUST: Quantity = Quantity {
    name: "thrust",
    label: "thrust (lb)",
    of: |s| s.forces.thrust_n / LBF,
};
pub const DRAG: Quantity = Quantity {
    name: "drag",
    label: "drag (lb)",
    of: |s| s.forces.drag_n / LBF,
};
pub const LIFT: Quantity = Quantity {
    name: "lift",
    label: "lift (lb)",
    of: |s| s.forces.lift_n / LBF,
};

/// `(x, y)` of every sample.
pub fn points(traj: &Trajectory, x: Quantity, y: Quantity) -> Vec<(f64, f64)> {
    traj.samples
        .iter()
        .map(|s| ((x.of)(s), (y.of)(s)))
        .collect()
}

/// The thrust program's name, or its segments' names when the file gave it none.
fn program_name(sc: &Scenario) -> String {
    if !sc.program.name.is_empty() {
        return sc.program.name.clone();
    }
    let segments: Vec<&str> = sc
        .program
        .segments
        .iter()
        .map(|s| s.name.as_str())
        .collect();
    match segments.as_slice() {
        [] => "none".to_string(),
        names => format!("an unnamed program (segments: {})", names.join(", ")),
    }
}

/// The models a run used, for its plots' captions.
pub fn caption(sc: &Scenario) -> String {
    let aero: Vec<String> = sc
        .vehicle
        .aerodynamics
        .sources()
        .into_iter()
        .map(|(k, v)| format!("{k}: {v}"))
        .collect();
    format!(
        "Scenario {} ({}). Atmosphere: {}. Thrust: {}. Aerodynamics: {}. Earth: {}, gravity: {}.",
        sc.name,
        sc.file.display(),
        sc.atmosphere.source(),
        program_name(sc),
        if aero.is_empty() {
            "none".to_string()
        } else {
            aero.join("; ")
        },
        sc.earth.shape.name(),
        sc.earth.gravity.name(),
    )
}

/// Events (other than launch) and phase starts without an event, as vertical markers at
/// their times; coinciding ones share a marker.
pub(super) fn time_markers(chart: &mut Chart, traj: &Trajectory) {
    let mut marks: Vec<(f64, String)> = traj
        .events
        .iter()
        .filter(|e| e.sample.time_s > 0.0)
        .map(|e| (e.sample.time_s, e.name.clone()))
        .collect();
    for p in traj.phases.iter().skip(1) {
        if !marks.iter().any(|(t, _)| (t - p.start_s).abs() < 1e-6) {
            marks.push((p.start_s, format!("{} begins", p.name)));
        }
    }
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (t, label) in marks {
        match chart.markers.last_mut() {
            Some(last) if (last.x - t).abs() < 1e-6 => last.label.push_str(&format!(" / {label}")),
            _ => chart.markers.push(super::chart::Marker { x: t, label }),
        }
    }
}

/// Each event as a point on an x-y chart (for plots against range).
pub(super) fn event_marks(
    mut chart: Chart,
    traj: &Trajectory,
    x: impl Fn(&Sample) -> f64,
    y: impl Fn(&Sample) -> f64,
) -> Chart {
    for e in &traj.events {
        chart = chart.mark(x(&e.sample), y(&e.sample), e.name.clone(), MarkKind::Event);
    }
    chart
}

fn against_time(
    name: &str,
    caption: &str,
    traj: &Trajectory,
    title: &str,
    ys: &[Quantity],
    y_label: &str,
) -> Chart {
    let slug = ys.iter().map(|q| q.name).collect::<Vec<_>>().join("-");
    let mut chart = Chart::new(
        format!("{slug}-time"),
        format!("{name}: {title}"),
        Axis::new(TIME.label),
        Axis::new(y_label),
    );
    for q in ys {
        let legend = q.label.split(" (").next().unwrap_or(q.name);
        chart = chart.line(legend, points(traj, TIME, *q));
    }
    time_markers(&mut chart, traj);
    chart.caption(caption)
}

/// Altitude (left axis) and velocity (right axis) against `x`.
pub fn altitude_and_velocity(slug: &str, title: &str, traj: &Trajectory, x: Quantity) -> Chart {
    let mut chart = Chart::new(slug, title, Axis::new(x.label), Axis::new(ALTITUDE.label))
        .line("altitude", points(traj, x, ALTITUDE))
        .styled("velocity", points(traj, x, VELOCITY), Line::Dashed, 1);
    chart.y2 = Some(Axis::new(VELOCITY.label));
    if let Some(s) = chart.series.last_mut() {
        s.side = Side::Right;
    }
    chart
}

/// The plots of one run. A run that moved no distance gets no altitude-range plot.
pub fn charts(name: &str, caption: &str, traj: &Trajectory) -> Vec<Chart> {
    let mut out = vec![];
    let range = traj
        .samples
        .iter()
        .map(|s| s.state.range_m.abs())
        .fold(0.0, f64::max);
    if range > 0.0 {
        let chart = Chart::new(
            "altitude-range",
            format!("{name}: altitude against horizontal range"),
            Axis::new(RANGE.label),
            Axis::new(ALTITUDE.label),
        )
        .line("altitude", points(traj, RANGE, ALTITUDE));
        out.push(event_marks(chart, traj, RANGE.of, ALTITUDE.of).caption(caption));
    }
    let mut both = altitude_and_velocity(
        "altitude-velocity-time",
        &format!("{name}: altitude and velocity against time"),
        traj,
        TIME,
    );
    time_markers(&mut both, traj);
    out.push(both.caption(caption));
    let single = [
        ("Mach number", MACH),
        ("dynamic pressure", DYNAMIC_PRESSURE),
        ("flight-path angle", FLIGHT_PATH_ANGLE),
    ];
    for (title, q) in single {
        out.push(against_time(name, caption, traj, title, &[q], q.label));
    }
    out.push(against_time(
        name,
        caption,
        traj,
        "thrust, drag and lift",
        &[THRUST, DRAG, LIFT],
        "force (lb)",
    ));
    out
}
