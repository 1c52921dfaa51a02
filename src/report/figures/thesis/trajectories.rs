//! Figs 22-24 (Section VIII) from real runs: the vertical trajectories of A and D, Cases I
//! and III, with the summits the thesis implies; A, Case I flown horizontally.

use crate::report::figures::display::FT;
use crate::report::figures::scenario::{self as plots, ALTITUDE, Quantity, RANGE, TIME, VELOCITY};
use crate::report::figures::verdicts;
use crate::report::figures::{Axis, Chart, Line, MarkKind};
use crate::sim::Trajectory;
use crate::suite::Outcome;

/// The vertical runs of Figs 22-23: scenario, label, line, colour, implied summit (ft).
const VERTICAL: [(&str, &str, Line, usize, f64); 4] = [
    ("vertical-a-case-i", "A, Case I", Line::Solid, 0, 800_000.0),
    (
        "vertical-a-case-iii",
        "A, Case III",
        Line::Solid,
        1,
        880_000.0,
    ),
    ("vertical-d-case-i", "D, Case I", Line::Dashed, 0, 872_000.0),
    (
        "vertical-d-case-iii",
        "D, Case III",
        Line::Dashed,
        1,
        955_000.0,
    ),
];

/// The scenario Fig. 24 is drawn from.
pub const HORIZONTAL_SCENARIO: &str = "horizontal-a-case-i";

/// The outcome of the scenario named `name`, or of the file `<name>.yaml`.
fn outcome<'a>(outcomes: &'a [Outcome], name: &str) -> Option<&'a Outcome> {
    outcomes
        .iter()
        .find(|o| o.scenario.name == name || o.scenario.file.file_stem().is_some_and(|s| s == name))
}

fn trajectory<'a>(outcomes: &'a [Outcome], name: &str) -> Option<&'a Trajectory> {
    outcome(outcomes, name).and_then(|o| o.run.as_ref().ok())
}

fn caption(outcomes: &[Outcome], names: &[&str]) -> String {
    let parts: Vec<String> = names
        .iter()
        .filter_map(|n| outcomes.iter().find(|o| o.scenario.name == *n))
        .map(|o| plots::caption(&o.scenario))
        .collect();
    let shared = parts.first().cloned().unwrap_or_default();
    format!(
        "Runs of scenarios/thesis/{{{}}}.yaml; the first's models (the others differ only in \
         vehicle and program): {shared}",
        names.join(", ")
    )
}

fn vertical(
    outcomes: &[Outcome],
    slug: &str,
    title: &str,
    y: Quantity,
    summits: bool,
) -> Result<Chart, String> {
    let mut chart = Chart::new(slug, title, Axis::new(TIME.label), Axis::new(y.label));
    let mut flown = vec![];
    for (name, label, line, color, summit_ft) in VERTICAL {
        let Some(traj) = trajectory(outcomes, name) else {
            continue;
        };
        flown.push(name);
        let mut label = label.to_string();
        if summits {
            let check = verdicts::find(outcomes, name, "implied-summit");
            if let Some(apogee) = traj.events_named("apogee").next() {
                let t = apogee.sample.time_s;
                let computed = apogee.sample.state.altitude_m / FT;
                label = format!(
                    "{label}: summit {} ft, thesis {} ft ({})",
                    thousands(computed),
                    thousands(summit_ft),
                    verdicts::label(check)
                );
                chart = chart.mark(t, summit_ft, "", MarkKind::Reference).mark(
                    t,
                    computed,
                    "",
                    MarkKind::Computed,
                );
            }
        }
        chart = chart.styled(label, plots::points(traj, TIME, y), line, color);
    }
    if flown.is_empty() {
        return Err(format!("{slug}: none of the vertical scenarios was run"));
    }
    Ok(chart.caption(caption(outcomes, &flown)))
}

/// `1234567` as `1,234,567`.
fn thousands(v: f64) -> String {
    crate::report::figures::chart::grouped(v)
}

/// Fig. 22: altitude against time, with the implied summits (thesis: twice the summit is the
/// maximum ballistic range it states).
pub fn fig22(outcomes: &[Outcome]) -> Result<Chart, String> {
    vertical(
        outcomes,
        "fig22-altitude-vertical",
        "Fig. 22  Altitude versus time, vertical trajectories",
        ALTITUDE,
        true,
    )
}

/// Fig. 23: velocity against time.
pub fn fig23(outcomes: &[Outcome]) -> Result<Chart, String> {
    vertical(
        outcomes,
        "fig23-velocity-vertical",
        "Fig. 23  Velocity versus time, vertical trajectories",
        VELOCITY,
        false,
    )
}

/// Fig. 24: altitude and velocity against range of A, Case I, with the stated range at
/// impact (1,384,000 ft) and maximum velocity (6360 ft/s, M 6.5) marked; skipped (an error
/// saying why) when the scenario was not run.
pub fn fig24(outcomes: &[Outcome]) -> Result<Chart, String> {
    let run = outcome(outcomes, HORIZONTAL_SCENARIO);
    let traj = run.and_then(|o| o.run.as_ref().ok()).ok_or_else(|| {
        format!(
            "Fig. 24 skipped: scenario {HORIZONTAL_SCENARIO} was not run \
             (scenarios/thesis/{HORIZONTAL_SCENARIO}.yaml)"
        )
    })?;
    let name = run.map_or(HORIZONTAL_SCENARIO, |o| o.scenario.name.as_str());
    let mut chart = plots::altitude_and_velocity(
        "fig24-horizontal-a-case-i",
        "Fig. 24  Altitude and velocity versus horizontal range, configuration A, Case I",
        traj,
        RANGE,
    );
    let impact = verdicts::find_measure(outcomes, name, "range", "impact");
    if let Some(e) = traj.events_named("impact").next() {
        let x = e.sample.state.range_m / FT;
        // The two points are a pixel apart: one label names both.
        chart = chart.mark(1_384_000.0, 0.0, "", MarkKind::Reference).mark(
            x,
            0.0,
            format!(
                "impact at {} ft, thesis 1,384,000 ft ({})",
                thousands(x),
                verdicts::label(impact)
            ),
            MarkKind::Computed,
        );
    }
    if let Some(top) = traj
        .samples
        .iter()
        .max_by(|a, b| a.state.velocity_m_s.total_cmp(&b.state.velocity_m_s))
    {
        let (x, v) = ((RANGE.of)(top), (VELOCITY.of)(top));
        let check = verdicts::find_measure(outcomes, name, "velocity", "max");
        let mach = verdicts::find_measure(outcomes, name, "mach", "burnout");
        chart = chart
            .mark(x, 6360.0, "thesis: 6360 ft/s, M 6.5", MarkKind::Reference)
            .on_right()
            .mark(
                x,
                v,
                format!(
                    "{v:.0} ft/s ({}), M {:.2} ({})",
                    verdicts::label(check),
                    top.forces.mach,
                    verdicts::label(mach)
                ),
                MarkKind::Computed,
            )
            .on_right();
    }
    Ok(chart.caption(caption(outcomes, &[name])))
}

/// Fig. 2: the trajectory's phases (vertical boost, climb, glide in the thesis), altitude
/// against range of the horizontal run, one curve per phase; skipped without that run.
pub fn fig2(outcomes: &[Outcome]) -> Result<Chart, String> {
    let run = outcome(outcomes, HORIZONTAL_SCENARIO);
    let (Some(o), Some(traj)) = (run, run.and_then(|o| o.run.as_ref().ok())) else {
        return Err(format!(
            "Fig. 2 skipped: it is drawn from scenario {HORIZONTAL_SCENARIO}, which was not run"
        ));
    };
    let mut chart = Chart::new(
        "fig02-trajectory-phases",
        "Fig. 2  Rocket trajectory: its phases",
        Axis::new(RANGE.label),
        Axis::new(ALTITUDE.label),
    );
    for (index, phase) in o.scenario.phases.iter().enumerate() {
        let points: Vec<(f64, f64)> = traj
            .samples
            .iter()
            .filter(|s| s.phase == index)
            .map(|s| ((RANGE.of)(s), (ALTITUDE.of)(s)))
            .collect();
        if !points.is_empty() {
            chart = chart.styled(
                format!("{}: {}", index + 1, phase.name),
                points,
                Line::Solid,
                index,
            );
        }
    }
    Ok(chart.caption(caption(outcomes, &[o.scenario.name.as_str()])))
}
