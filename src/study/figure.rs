//! A sweep's figure: its first result against its last axis, one line per combination of the
//! other axes, each line's best point marked (the thesis's range against climb angle, for
//! every configuration and thrust program). Drawn from `study.csv` itself, so a merged study
//! gets the same figure as a single run.

use super::Study;
use crate::report::figures::{Axis, Chart, MarkKind};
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
/// result. The other varied axes make the lines.
pub fn sweep_chart(study: &Study, csv_file: &Path) -> std::io::Result<Option<Chart>> {
    let varied: Vec<&super::sweep::Axis> =
        study.axes.iter().filter(|a| a.values.len() > 1).collect();
    let (Some((&last, others)), Some(result)) = (varied.split_last(), study.results.first()) else {
        return Ok(None);
    };
    if study.monte_carlo.is_some() || study.optimize.is_some() {
        return Ok(None);
    }
    let Some(unit) = last.values.first().and_then(|v| number_and_unit(&v.shown)) else {
        return Ok(None);
    };
    let mut reader = csv::Reader::from_path(csv_file)?;
    let header = reader.headers()?.clone();
    let column = |name: &str| header.iter().position(|h| h == name);
    let (Some(x_col), Some(y_col)) = (column(&last.name), column(&result.label)) else {
        return Ok(None);
    };
    let group_cols: Vec<usize> = others.iter().filter_map(|a| column(&a.name)).collect();
    let mut lines: BTreeMap<String, Vec<(f64, f64)>> = BTreeMap::new();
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
    let mut chart = Chart::new(
        format!("{}-against-{}", slug(&result.label), slug(&last.name)),
        format!("{}: {} against {}", study.name, result.label, last.name),
        Axis::new(if unit.1.is_empty() {
            last.name.clone()
        } else {
            format!("{} ({})", last.name, unit.1)
        }),
        Axis::new(result.label.clone()),
    );
    for (label, points) in lines {
        let best = points.iter().copied().filter(|p| p.1.is_finite()).fold(
            None,
            |b: Option<(f64, f64)>, p| match b {
                Some(q) if q.1 >= p.1 => Some(q),
                _ => Some(p),
            },
        );
        let name = if label.is_empty() {
            result.label.clone()
        } else {
            label
        };
        // The best point's value goes into the legend: labels on the plot would collide.
        let name = match best {
            Some((x, _)) => format!("{name} (best {x} {})", unit.1),
            None => name,
        };
        chart = chart.line(name, points);
        if let Some((x, y)) = best {
            chart = chart.mark(x, y, "", MarkKind::Computed);
        }
    }
    Ok(Some(chart.caption(format!(
        "Study {} ({}): one line per {}; the dot marks each line's largest value on the sweep's grid (its abscissa in the legend).",
        study.name,
        study.file.display(),
        if group_cols.is_empty() { "study".to_string() } else {
            study.axes[..study.axes.len() - 1].iter().map(|a| a.name.as_str()).collect::<Vec<_>>().join(" and ")
        }
    ))))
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
