//! Reports: `reports/<scenario>/trajectory.csv`, `summary.json` and the run's plots (the
//! folder replaced whole by each run), the thesis figures and the studies' figures in
//! `reports/figures/`, the PDF report, all written atomically, and the console lines of the
//! check verdicts.

mod atomic;
pub mod console;
pub mod csv;
pub mod figures;
mod lock;
pub mod pdf;
pub mod summary;

pub use atomic::{
    DurableBatch, defer_durability, remove_stale_temporaries, replace_folder, replace_folder_with,
    write_atomic,
};
pub use figures::PlotFiles;
pub use lock::{LOCK_FILE, ReportsLock, lock_reports};

use crate::scenario::Scenario;
use crate::sim::{SimError, Trajectory};
use crate::suite::Outcome;
use crate::validate::CheckResult;
use std::path::Path;

/// Write the scenario's report folder `dir`, replacing whatever it held: `summary.json`, and
/// `trajectory.csv` when the scenario flew, and its plots in the formats `plots` asks for. A
/// run that failed gets a summary saying so, with the events recorded before the failure,
/// and its trajectory up to the failing leg (no plots), so the folder never shows an earlier
/// run's verdicts and there is still something to read and plot.
pub fn write_scenario_report(
    dir: &Path,
    sc: &Scenario,
    run: Result<&Trajectory, &SimError>,
    checks: &[CheckResult],
    plots: PlotFiles,
) -> std::io::Result<()> {
    let flown = match run {
        Ok(traj) => traj,
        Err(e) => &e.partial,
    };
    let summary = summary::summary_json(sc, flown, checks, run.err());
    let mut json = serde_json::to_string_pretty(&summary).map_err(std::io::Error::other)?;
    json.push('\n');
    // An audit-only scenario flies nothing: it has a summary but no trajectory.
    let csv = (!sc.phases.is_empty() && !flown.samples.is_empty())
        .then(|| csv::trajectory_csv(sc, flown));
    let plots = match (run, &csv) {
        (Ok(traj), Some(_)) if plots != PlotFiles::None => scenario_plots(sc, traj, plots)?,
        _ => Vec::new(),
    };
    let mut files: Vec<(&str, &[u8])> = vec![("summary.json", json.as_bytes())];
    if let Some(csv) = &csv {
        files.push(("trajectory.csv", csv.as_bytes()));
    }
    files.extend(
        plots
            .iter()
            .map(|(name, bytes)| (name.as_str(), bytes.as_slice())),
    );
    replace_folder(dir, &files)
}

/// The standard plots of a flown scenario and its declared `plots:`, in the formats `files`
/// asks for: (file name, bytes).
fn scenario_plots(
    sc: &Scenario,
    traj: &Trajectory,
    files: PlotFiles,
) -> std::io::Result<Vec<(String, Vec<u8>)>> {
    let caption = figures::scenario::caption(sc);
    let mut plots = Vec::new();
    for chart in figures::scenario::charts(&sc.name, &caption, traj) {
        plots.extend(figures::rendered_as(&chart, files)?);
    }
    for plot in &sc.plots {
        let chart = figures::declared::declared(&sc.name, &caption, traj, plot)
            .map_err(std::io::Error::other)?;
        plots.extend(figures::rendered_as(&chart, files)?);
    }
    Ok(plots)
}

/// Draw every thesis figure (models from the scenario tree at `scenarios`, runs from
/// `outcomes`) into `dir` as PNG and SVG. Returns the figures and a note for each that could
/// not be drawn.
pub fn write_thesis_figures(
    dir: &Path,
    scenarios: &Path,
    outcomes: &[Outcome],
) -> std::io::Result<figures::thesis::Figures> {
    let drawn = figures::thesis::all(scenarios, outcomes);
    for chart in &drawn.charts {
        figures::write_chart(dir, chart)?;
    }
    Ok(drawn)
}

/// Draw the figures of the studies in the report into `dir` as `<study>-<slug>.png` and
/// `.svg`: drawn again from the studies' files when the report is made, so a sweep's figure
/// carries the optima of optimisations run after it.
pub fn write_study_figures(dir: &Path, studies: &[pdf::StudySection]) -> std::io::Result<()> {
    for study in studies {
        for chart in &study.charts {
            let mut named = chart.clone();
            named.slug = format!("{}-{}", study.name, chart.slug);
            figures::write_chart(dir, &named)?;
        }
    }
    Ok(())
}

/// Write the PDF report to `path` atomically (a failure leaves the previous one intact).
pub fn write_pdf_report(
    path: &Path,
    info: &pdf::ReportInfo,
    outcomes: &[Outcome],
    charts: &[figures::Chart],
) -> std::io::Result<()> {
    let bytes = pdf::render(info, outcomes, charts).map_err(std::io::Error::other)?;
    write_atomic(path, &bytes)
}
