//! Fig. 21 (Section VI): thrust of Cases I-III against altitude, with Table II's sea-level
//! thrusts.

use super::inputs::{Inputs, grid};
use crate::atmosphere::AtmosphereModel;
use crate::report::figures::chart::grouped;
use crate::report::figures::display::{FT, LBF};
use crate::report::figures::verdicts;
use crate::report::figures::{Axis, Chart, MarkKind};
use crate::suite::Outcome;

/// Table II's sea-level thrusts, lbf, by case.
const TABLE_II_SEA_LEVEL_LBF: [(&str, f64); 3] =
    [("I", 52000.0), ("II", 34000.0), ("III", 18000.0)];

/// Fig. 21, in the U.S. 1976 atmosphere (the scenarios' default) to 200,000 ft.
pub fn fig21(inputs: &Inputs, outcomes: &[Outcome]) -> Chart {
    let model = AtmosphereModel::UsStandard1976;
    let altitudes_ft = grid(0.0, 200_000.0, 1000.0);
    let mut chart = Chart::new(
        "fig21-thrust-vs-altitude",
        "Fig. 21  Thrust variation with altitude",
        Axis::new("altitude (ft)"),
        Axis::new("thrust (lb)"),
    );
    for p in &inputs.programs {
        for seg in &p.program.segments {
            let points = altitudes_ft
                .iter()
                .map(|&h| {
                    let pressure = model.ambient(h * FT).pressure_pa;
                    (h, seg.law.thrust(seg.burn_rate_kg_s, pressure) / LBF)
                })
                .collect();
            let label = if p.program.segments.len() > 1 {
                format!("Case {} ({})", p.case, seg.name)
            } else {
                format!("Case {}", p.case)
            };
            chart = add_or_merge(chart, label, points);
        }
    }
    for (case, thrust) in TABLE_II_SEA_LEVEL_LBF {
        let scenario = format!("audit-table-ii-case-{}", case.to_ascii_lowercase());
        let check = verdicts::find(outcomes, &scenario, "sea-level-thrust");
        let computed = check.and_then(|r| r.computed_si).map(|f| f / LBF);
        let text = match computed {
            Some(f) => format!(
                "Table II, Case {case}: {} lb, computed {} lb ({})",
                grouped(thrust),
                grouped(f),
                verdicts::label(check)
            ),
            None => format!(
                "Table II, Case {case}: {} lb (not checked)",
                grouped(thrust)
            ),
        };
        // The label goes on the lower of the two points, and so under both (the rising
        // curve starts at them and goes up to the right).
        match computed {
            Some(f) if f < thrust => {
                chart = chart.mark(0.0, thrust, "", MarkKind::Reference).mark(
                    0.0,
                    f,
                    text,
                    MarkKind::Computed,
                );
            }
            Some(f) => {
                chart = chart.mark(0.0, thrust, text, MarkKind::Reference).mark(
                    0.0,
                    f,
                    "",
                    MarkKind::Computed,
                );
            }
            None => chart = chart.mark(0.0, thrust, text, MarkKind::Reference),
        }
    }
    chart.caption(
        "Thesis Section VI, F = F_v + (P_e − P_0) A_e, P_0 from the U.S. Standard Atmosphere \
         1976 (NOAA-S/T 76-1562); thrust laws from propulsion/case-{i,ii,iii}.yaml (Table II).",
    )
}

/// Add a series, or, when a drawn one has the same points (the boosts of Cases II and III
/// burn like Case I), name it in that one's label so that no curve hides another.
fn add_or_merge(mut chart: Chart, label: String, points: Vec<(f64, f64)>) -> Chart {
    match chart.series.iter_mut().find(|s| s.points == points) {
        Some(same) => {
            same.label = format!("{} = {label}", same.label);
            chart
        }
        None => chart.line(label, points),
    }
}
