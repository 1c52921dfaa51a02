//! A study in the PDF report: the bundled study files (the `study/` folders of a scenario
//! tree), and for each one whose results are in the reports folder, its section (checks
//! judged from its files, its tables, its figures). Results written by another version of
//! the study file are left out with a note, so the report never mixes them up.

use super::Study;
use crate::report::pdf::{StudySection, Table};
use crate::scenario::LoadOptions;
use crate::units::significant;
use std::path::{Path, PathBuf};

/// Study files in the `study/` folders under `root`, sorted (links are not followed).
pub fn bundled(root: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut pending = vec![root.to_path_buf()];
    while let Some(dir) = pending.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            let Ok(kind) = entry.file_type() else {
                continue;
            };
            let in_study = dir
                .file_name()
                .is_some_and(|n| crate::suite::STUDY_FOLDERS.iter().any(|s| n == *s));
            if kind.is_dir() {
                pending.push(path);
            } else if kind.is_file() && in_study && path.extension().is_some_and(|e| e == "yaml") {
                found.push(path);
            }
        }
    }
    found.sort();
    found
}

/// The keys of a summary's `study` section that define the study (not its outcome).
const DEFINITION: [&str; 7] = [
    "name",
    "axes",
    "results",
    "checks",
    "optimize",
    "sensitivity",
    "monte_carlo",
];

/// The section of the study in `file`, from `reports/<name>/`; `Err` with a note when it
/// cannot be shown (no results, results of another version of the file, a bad file).
pub fn section(file: &Path, options: &LoadOptions, reports: &Path) -> Result<StudySection, String> {
    let study = match super::load(file, options) {
        Ok(Some(s)) => s,
        Ok(None) => return Err(format!("{}: no `study:` block", file.display())),
        Err(e) => {
            return Err(format!(
                "{}: does not load ({} problems)",
                file.display(),
                e.diagnostics.len()
            ));
        }
    };
    let dir = reports.join(&study.name);
    let run_it = format!("run `wingrange run {}`", file.display());
    let stored = std::fs::read_to_string(dir.join("summary.json")).map_err(|_| {
        format!(
            "study {}: no results in {} ({run_it})",
            study.name,
            dir.display()
        )
    })?;
    let stored: serde_json::Value = serde_json::from_str(&stored).map_err(|_| {
        format!(
            "study {}: {} is not JSON ({run_it})",
            study.name,
            dir.join("summary.json").display()
        )
    })?;
    let now = super::output::summary(&study, &super::output::Counts::default(), &[]);
    let same = DEFINITION
        .iter()
        .all(|k| stored["study"][k] == now["study"][k]);
    if !same || stored["study"]["members"] != study.members {
        return Err(format!(
            "study {}: the results in {} are of another version of the study file ({run_it})",
            study.name,
            dir.display()
        ));
    }
    let fail =
        |e: std::io::Error| format!("study {}: {}", study.name, crate::files::plain_io_error(&e));
    let checks = super::expect::judge(&study, &dir).map_err(fail)?;
    let charts = super::figures(&study, &dir).map_err(fail)?;
    let tables = tables(&study, &dir).map_err(fail)?;
    Ok(StudySection {
        name: study.name.clone(),
        description: format!(
            "{} ({}: {} ok, {} refused, {} failed). Results as written into {} by the \
             last run of {}.",
            describe(&study),
            crate::text::counted(study.members, "member"),
            stored["study"]["ok"],
            stored["study"]["refused"],
            stored["study"]["failed"],
            dir.display(),
            file.display()
        ),
        checks,
        tables,
        charts,
    })
}

fn describe(study: &Study) -> String {
    if study.monte_carlo.is_some() {
        "A Monte Carlo".into()
    } else if study.sensitivity.is_some() && study.axes.is_empty() {
        "Sensitivities at the base scenario".into()
    } else {
        let axes: Vec<String> = study
            .axes
            .iter()
            .map(|a| {
                format!(
                    "{} ({})",
                    a.name,
                    crate::text::counted(a.values.len(), "value")
                )
            })
            .collect();
        let what = if study.optimize.is_some() {
            "An optimisation for each member of a sweep over"
        } else {
            "A sweep over"
        };
        format!(
            "{what} {}",
            if axes.is_empty() {
                "nothing".into()
            } else {
                axes.join(" x ")
            }
        )
    }
}

/// Most rows of `study.csv` shown in a table (a longer sweep is shown by its figure).
const MAX_ROWS: usize = 60;

/// A cell: a number to 6 significant digits, a file by its stem, other text as it is.
fn cell(text: &str) -> String {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => significant(v, 6),
        _ => super::figure::short(text).to_string(),
    }
}

/// A CSV file as a table of the columns `keep` picks (all without it).
fn csv_table(
    path: &Path,
    title: &str,
    keep: &dyn Fn(&str) -> bool,
) -> std::io::Result<Option<Table>> {
    let mut reader = csv::Reader::from_path(path)?;
    let header = reader.headers()?.clone();
    let columns: Vec<usize> = (0..header.len()).filter(|&c| keep(&header[c])).collect();
    let mut rows = Vec::new();
    for record in reader.records() {
        let r = record?;
        if rows.len() == MAX_ROWS {
            return Ok(None);
        }
        rows.push(
            columns
                .iter()
                .map(|&c| cell(r.get(c).unwrap_or("")))
                .collect(),
        );
    }
    Ok(Some(Table {
        title: title.to_string(),
        header: columns.iter().map(|&c| header[c].to_string()).collect(),
        rows,
    }))
}

fn tables(study: &Study, dir: &Path) -> std::io::Result<Vec<Table>> {
    let mut out = Vec::new();
    if study.monte_carlo.is_some() {
        out.extend(csv_table(
            &dir.join("monte_carlo.csv"),
            "Statistics over the samples (monte_carlo.csv)",
            &|_| true,
        )?);
        return Ok(out);
    }
    if study.sensitivity.is_some() {
        out.extend(csv_table(
            &dir.join("sensitivity.csv"),
            "Elasticities, ranked (sensitivity.csv)",
            &|h| h != "reason",
        )?);
    }
    let skip = [
        "member",
        "reason",
        "warnings",
        "failed_evaluations",
        "convergence",
    ];
    match csv_table(&dir.join("study.csv"), "Members (study.csv)", &|h| {
        !skip.contains(&h) && !h.starts_with("check:")
    })? {
        Some(t) => out.push(t),
        None => out.push(Table {
            title: format!(
                "{} members: too many for a table, see study.csv and the figure",
                study.members
            ),
            ..Table::default()
        }),
    }
    Ok(out)
}
