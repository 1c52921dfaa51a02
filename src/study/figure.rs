//! A sweep's figure: its first result against its last axis, one line per combination of the
//! other axes, each line's best point on the grid marked, and the optimiser's optimum of the
//! line where an optimisation of the same result over the same field is in the same reports
//! folder (the thesis's range against climb angle, for every configuration and thrust
//! program, with the optimum climb angle). Drawn from the studies' own files (`study.csv`,
//! `summary.json`), so a merged study gets the same figure as a single run.

use super::Study;
use crate::report::figures::chart::grouped;
use crate::report::figures::{Axis, Chart, MarkKind};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

/// The number and unit of a value as the study writes it (`40 deg` -> (40, "deg")).
fn number_and_unit(shown: &str) -> Option<(f64, &str)> {
    let mut parts = shown.split_whitespace();
    let number = parts.next()?.parse().ok()?;
    Some((number, parts.next().unwrap_or("")))
}

/// The stem of a value that names a file (`../../vehicles/config-a.yaml` -> `config-a`); any
/// other value as it is (`1000 m/s`).
pub fn short(shown: &str) -> &str {
    let Some(stem) = shown
        .strip_suffix(".yaml")
        .or_else(|| shown.strip_suffix(".yml"))
    else {
        return shown;
    };
    stem.rsplit('/').next().unwrap_or(stem)
}

/// The figure of `study` from its `study.csv` at `csv_file`; `None` unless the study is a
/// sweep whose last varied axis (one of more than one value) is numeric and which has a
/// result. The other varied axes make the lines. The optima of the optimisations in the
/// reports folder that holds `csv_file`'s folder are marked on their lines ([`optima`]).
pub fn sweep_chart(study: &Study, csv_file: &Path) -> std::io::Result<Option<Chart>> {
    let varied: Vec<&super::sweep::Axis> =
        study.axes.iter().filter(|a| a.values.len() > 1).collect();
    let (Some((&last, others)), Some(result)) = (varied.split_last(), study.results.first()) else {
        return Ok(None);
    };
    if study.monte_carlo.is_some() || study.optimize.is_some() {
        return Ok(None);
    }
    let Some((_, unit)) = last.values.first().and_then(|v| number_and_unit(&v.shown)) else {
        return Ok(None);
    };
    let Some(lines) = sweep_lines(csv_file, &last.name, &result.label, others)? else {
        return Ok(None);
    };
    let reports = csv_file.parent().and_then(Path::parent);
    let found = match reports {
        Some(r) => optima(r, &study.name, last, others, &result.label, unit)?,
        None => Vec::new(),
    };
    let mut chart = Chart::new(
        format!("{}-against-{}", slug(&result.label), slug(&last.name)),
        format!("{}: {} against {}", study.name, result.label, last.name),
        Axis::new(if unit.is_empty() {
            last.name.clone()
        } else {
            format!("{} ({unit})", last.name)
        }),
        Axis::new(result.label.clone()),
    );
    for (key, points) in lines {
        let best = points.iter().copied().filter(|p| p.1.is_finite()).fold(
            None,
            |b: Option<(f64, f64)>, p| match b {
                Some(q) if q.1 >= p.1 => Some(q),
                _ => Some(p),
            },
        );
        let optimum = found.iter().find(|o| o.key == key);
        let name = if key.is_empty() {
            result.label.clone()
        } else {
            key
        };
        // The values go into the legend: labels on the plot would collide.
        let name = match (optimum, best) {
            (Some(o), _) => format!("{name} (optimum {} {unit}: {})", fixed(o.x), shown(o.y)),
            (None, Some((x, _))) => format!("{name} (best {x} {unit})"),
            (None, None) => name,
        };
        chart = chart.line(name, points);
        if let Some((x, y)) = best {
            chart = chart.mark(x, y, "", MarkKind::GridBest);
        }
        if let Some(o) = optimum {
            chart = chart.mark(o.x, o.y, "", MarkKind::Optimum);
        }
    }
    Ok(Some(chart.caption(caption(study, others, &found))))
}

/// The caption of a sweep's figure: the study, what a line is, what the marks are.
fn caption(study: &Study, others: &[&super::sweep::Axis], found: &[Optimum]) -> String {
    let per = if others.is_empty() {
        "study".to_string()
    } else {
        others
            .iter()
            .map(|a| a.name.as_str())
            .collect::<Vec<_>>()
            .join(" and ")
    };
    let mut sources: Vec<&str> = found.iter().map(|o| o.study.as_str()).collect();
    sources.dedup();
    let optimum = if sources.is_empty() {
        " No optimisation of this result over this field is in the reports folder.".to_string()
    } else {
        format!(
            " The diamond is the optimiser's optimum of the line (study {}, its study.csv; \
             its abscissa and value in the legend).",
            sources.join(", ")
        )
    };
    format!(
        "Study {} ({}): one line per {per}; the dot marks each line's largest value on the \
         sweep's grid.{optimum}",
        study.name,
        study.file.display(),
    )
}

/// A sweep's lines by key, each its points in member order.
type Lines = BTreeMap<String, Vec<(f64, f64)>>;

/// The lines of a sweep: `result` against the numeric column `x_name` of `study.csv`, keyed
/// by the other varied axes' values (file names by their stem), in key order; `None` when a
/// column is missing.
fn sweep_lines(
    csv_file: &Path,
    x_name: &str,
    result: &str,
    others: &[&super::sweep::Axis],
) -> std::io::Result<Option<Lines>> {
    let mut reader = csv::Reader::from_path(csv_file)?;
    let header = reader.headers()?.clone();
    let column = |name: &str| header.iter().position(|h| h == name);
    let (Some(x_col), Some(y_col)) = (column(x_name), column(result)) else {
        return Ok(None);
    };
    let group_cols: Vec<usize> = others.iter().filter_map(|a| column(&a.name)).collect();
    let mut lines = Lines::new();
    for record in reader.records() {
        let record = record?;
        let get = |c: usize| record.get(c).unwrap_or("");
        let x = number_and_unit(get(x_col)).map(|(x, _)| x);
        let y = get(y_col).parse::<f64>().ok();
        if let (Some(x), Some(y)) = (x, y) {
            let key: Vec<&str> = group_cols.iter().map(|&c| short(get(c))).collect();
            lines.entry(key.join(", ")).or_default().push((x, y));
        }
    }
    Ok(Some(lines))
}

/// An optimiser's best point for one line of a sweep's figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimum {
    /// The line's key: the other axes' values, file names by their stem, joined by ", ".
    pub key: String,
    /// The optimum of the field, in the sweep axis's unit.
    pub x: f64,
    /// The result there.
    pub y: f64,
    /// The optimisation study it comes from.
    pub study: String,
}

/// The optima, in the reports folder `reports`, of each other study (folders in name order)
/// whose `summary.json` declares an optimisation that maximises `result` over one field, set
/// at the same paths as the sweep's `last` axis and in its `unit`, and whose sweep axes are
/// the sweep's `others` (same names and fields, no other varied axis). One per member row of
/// its `study.csv` with an optimum, keyed like the sweep's lines.
pub fn optima(
    reports: &Path,
    sweep: &str,
    last: &super::sweep::Axis,
    others: &[&super::sweep::Axis],
    result: &str,
    unit: &str,
) -> std::io::Result<Vec<Optimum>> {
    let Ok(entries) = std::fs::read_dir(reports) else {
        return Ok(Vec::new());
    };
    let mut names: Vec<String> = entries
        .flatten()
        .filter(|e| e.file_type().is_ok_and(|t| t.is_dir()))
        .filter_map(|e| e.file_name().to_str().map(String::from))
        .filter(|n| n != sweep && !n.starts_with('.'))
        .collect();
    names.sort();
    let mut found = Vec::new();
    for name in names {
        let dir = reports.join(&name);
        let Ok(text) = std::fs::read_to_string(dir.join("summary.json")) else {
            continue;
        };
        let Ok(summary) = serde_json::from_str::<Value>(&text) else {
            continue;
        };
        let s = &summary["study"];
        if !optimises(s, last, others, result, unit) {
            continue;
        }
        let column = format!(
            "optimum:{} [{unit}]",
            s["optimize"]["over"][0]["name"].as_str().unwrap_or("")
        );
        found.extend(optima_rows(
            &dir.join("study.csv"),
            &name,
            others,
            &column,
            result,
        )?);
    }
    Ok(found)
}

/// Whether the `study` section `s` of a summary is an optimisation of the sweep's lines.
fn optimises(
    s: &Value,
    last: &super::sweep::Axis,
    others: &[&super::sweep::Axis],
    result: &str,
    unit: &str,
) -> bool {
    let paths = |a: &super::sweep::Axis| -> Value {
        Value::from(a.paths.iter().map(|p| p.to_string()).collect::<Vec<_>>())
    };
    let opt = &s["optimize"];
    let over = opt["over"].as_array().map_or(&[][..], |v| v.as_slice());
    let [bound] = over else { return false };
    let axes = s["axes"].as_array().map_or(&[][..], |v| v.as_slice());
    let varied = axes
        .iter()
        .filter(|a| a["values"].as_array().is_some_and(|v| v.len() > 1));
    opt["objective"] == result
        && opt["sense"] == "maximize"
        && bound["set"] == paths(last)
        && bound["unit"] == unit
        && varied.clone().count() <= others.len()
        && varied
            .clone()
            .all(|a| others.iter().any(|o| a["name"] == o.name.as_str()))
        && others.iter().all(|o| {
            axes.iter()
                .any(|a| a["name"] == o.name.as_str() && a["set"] == paths(o))
        })
}

/// The optimum of each member row of an optimisation's `study.csv` (its field's `column` and
/// the maximum of `result`), keyed by its values of the sweep's `others` axes.
fn optima_rows(
    csv_file: &Path,
    study: &str,
    others: &[&super::sweep::Axis],
    column: &str,
    result: &str,
) -> std::io::Result<Vec<Optimum>> {
    let mut reader = csv::Reader::from_path(csv_file)?;
    let header = reader.headers()?.clone();
    let at = |name: &str| header.iter().position(|h| h == name);
    let maximum = format!("maximum:{result}");
    let (Some(x_col), Some(y_col)) = (at(column), at(&maximum)) else {
        return Ok(Vec::new());
    };
    let group_cols: Vec<Option<usize>> = others.iter().map(|a| at(&a.name)).collect();
    let mut found = Vec::new();
    for record in reader.records() {
        let record = record?;
        let get = |c: usize| record.get(c).unwrap_or("");
        let key: Vec<&str> = group_cols
            .iter()
            .map(|c| c.map_or("", |c| short(get(c))))
            .collect();
        let (x, y) = (get(x_col).parse::<f64>(), get(y_col).parse::<f64>());
        if let (Ok(x), Ok(y)) = (x, y)
            && x.is_finite()
            && y.is_finite()
        {
            found.push(Optimum {
                key: key.join(", "),
                x,
                y,
                study: study.to_string(),
            });
        }
    }
    Ok(found)
}

/// An optimum's abscissa to 0.01 (the optimiser's tolerance is finer).
fn fixed(x: f64) -> String {
    format!("{x:.2}")
}

/// A result as shown in a legend: grouped when large (`1,384,121`), else 5 significant digits.
pub fn shown(y: f64) -> String {
    if y.abs() >= 1e4 {
        grouped(y)
    } else {
        crate::units::significant(y, 5)
    }
}

pub fn slug(text: &str) -> String {
    let s: String = text
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    s.split('-')
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("-")
}
