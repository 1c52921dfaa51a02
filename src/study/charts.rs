//! The figures of a sensitivity and of a Monte Carlo, drawn from the study's own files (so a
//! merged study draws the same): a tornado of the ranked elasticities of each result
//! (`sensitivity.csv`), a histogram of each result over the samples with its mean and 5/95
//! percentiles, the impact scatter, and the convergence of the first result's mean with the
//! number of samples (`study.csv`).

use super::Study;
use super::figure::slug;
use crate::report::figures::{Axis, Chart, Line};
use crate::units::significant;
use std::path::Path;

/// The tornado of each result of the sensitivity: one bar per field, the largest
/// |elasticity| at the top; blue raises the result, red lowers it.
pub fn tornadoes(study: &Study, dir: &Path) -> std::io::Result<Vec<Chart>> {
    let Some(s) = &study.sensitivity else {
        return Ok(Vec::new());
    };
    let mut reader = csv::Reader::from_path(dir.join("sensitivity.csv"))?;
    let mut rows: Vec<(String, String, Option<f64>)> = Vec::new();
    for record in reader.records() {
        let r = record?;
        let get = |c: usize| r.get(c).unwrap_or("").to_string();
        rows.push((get(0), get(2), get(5).parse().ok()));
    }
    let mut charts = Vec::new();
    for result in &s.results {
        let ranked: Vec<(&str, Option<f64>)> = rows
            .iter()
            .filter(|r| r.0 == result.label)
            .map(|r| (r.1.as_str(), r.2))
            .collect();
        if ranked.is_empty() {
            continue;
        }
        charts.push(tornado(study, &result.label, &ranked));
    }
    Ok(charts)
}

/// Half the height of a bar, in row units.
const HALF_BAR: f64 = 0.35;

fn tornado(study: &Study, result: &str, ranked: &[(&str, Option<f64>)]) -> Chart {
    let n = ranked.len();
    let widest = ranked
        .iter()
        .filter_map(|r| r.1)
        .fold(0.0_f64, |m, e| m.max(e.abs()));
    let widest = if widest > 0.0 { widest } else { 1.0 };
    let (mut raises, mut lowers) = (Vec::new(), Vec::new());
    let mut names = vec![String::new(); n];
    for (k, (field, e)) in ranked.iter().enumerate() {
        // Rank 1 at the top: position n.
        let y = (n - k) as f64;
        names[n - k - 1] = match e {
            Some(e) => format!("{field} ({})", signed(*e)),
            None => format!("{field} (none)"),
        };
        let Some(e) = *e else { continue };
        let bar = [
            (0.0, y - HALF_BAR),
            (e, y - HALF_BAR),
            (e, y + HALF_BAR),
            (0.0, y + HALF_BAR),
            (f64::NAN, f64::NAN),
        ];
        if e >= 0.0 { &mut raises } else { &mut lowers }.extend(bar);
    }
    Chart::new(
        format!("tornado-{}", slug(result)),
        format!("{}: elasticities of {result}", study.name),
        Axis::new("elasticity (dR/R)/(dp/p)").range(-1.15 * widest, 1.15 * widest),
        Axis::new("").range(0.4, n as f64 + 0.6).categories(names),
    )
    .styled("raises the result", raises, Line::Filled, 0)
    .styled("lowers the result", lowers, Line::Filled, 1)
    .caption(format!(
        "Study {} ({}): central differences at relative steps h and h/2, Richardson-combined \
         (sensitivity.csv); ranked by |elasticity|, the largest at the top.",
        study.name,
        study.file.display()
    ))
}

fn signed(v: f64) -> String {
    let t = significant(v, 3);
    if v >= 0.0 { format!("+{t}") } else { t }
}

/// Each result's values over the samples (status ok), from `study.csv`, in sample order.
fn sample_values(study: &Study, dir: &Path) -> std::io::Result<Vec<Vec<f64>>> {
    let mut reader = csv::Reader::from_path(dir.join("study.csv"))?;
    let header = reader.headers()?.clone();
    let columns: Vec<Option<usize>> = study
        .results
        .iter()
        .map(|r| header.iter().position(|h| h == r.label))
        .collect();
    let mut values = vec![Vec::new(); study.results.len()];
    for record in reader.records() {
        let r = record?;
        for (v, c) in values.iter_mut().zip(&columns) {
            if let Some(x) = c
                .and_then(|c| r.get(c))
                .and_then(|t| t.parse::<f64>().ok())
                .filter(|x| x.is_finite())
            {
                v.push(x);
            }
        }
    }
    Ok(values)
}

/// Bins of a histogram of `n` samples: about the square root of n, from 10 to 40.
fn bin_count(n: usize) -> usize {
    ((n as f64).sqrt().round() as usize).clamp(10, 40)
}

/// A Monte Carlo's figures: a histogram of each result and the impact scatter.
pub fn monte_carlo(study: &Study, dir: &Path) -> std::io::Result<Vec<Chart>> {
    if study.monte_carlo.is_none() {
        return Ok(Vec::new());
    }
    let values = sample_values(study, dir)?;
    let mut charts: Vec<Chart> = study
        .results
        .iter()
        .zip(&values)
        .filter(|(_, v)| v.len() > 1)
        .map(|(r, v)| histogram(study, &r.label, v))
        .collect();
    charts.extend(scatter(study, &values));
    if let (Some(first), Some(v)) = (study.results.first(), values.first())
        && v.len() > 2
    {
        charts.push(convergence(study, &first.label, v));
    }
    Ok(charts)
}

/// The mean and the standard error of the mean of the first n values, for n = 1, 2, ...:
/// (n, mean, s / sqrt(n)), s the sample standard deviation of those n (NaN for n = 1).
/// Welford's update (B. P. Welford, Technometrics 4(3), 1962, 419-420): mean_n = mean_{n-1}
/// + (x_n - mean_{n-1}) / n, M_n = M_{n-1} + (x_n - mean_{n-1})(x_n - mean_n), s^2 = M_n/(n-1).
pub fn running_mean(values: &[f64]) -> Vec<(f64, f64, f64)> {
    let (mut mean, mut m2) = (0.0, 0.0);
    values
        .iter()
        .enumerate()
        .map(|(k, &x)| {
            let n = (k + 1) as f64;
            let delta = x - mean;
            mean += delta / n;
            m2 += delta * (x - mean);
            let se = if k > 0 {
                (m2 / (n - 1.0)).sqrt() / n.sqrt()
            } else {
                f64::NAN
            };
            (n, mean, se)
        })
        .collect()
}

/// Samples from which the convergence figure's vertical range is taken: the band of the
/// first few samples is wide and would flatten the rest.
const SETTLED: usize = 20;

/// The convergence of a Monte Carlo: the running mean of `label` against the number of
/// samples, with its +/- 1 standard-error band.
fn convergence(study: &Study, label: &str, values: &[f64]) -> Chart {
    let run = running_mean(values);
    let band: Vec<(f64, f64)> = run
        .iter()
        .skip(1)
        .map(|&(n, m, se)| (n, m + se))
        .chain(run.iter().skip(1).rev().map(|&(n, m, se)| (n, m - se)))
        .collect();
    let from = SETTLED.min(run.len() - 1);
    let (lo, hi) = run[from..]
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &(_, m, se)| {
            (a.min(m - se), b.max(m + se))
        });
    let pad = 0.1 * (hi - lo).max(f64::EPSILON * hi.abs());
    let (n, mean, se) = run[run.len() - 1];
    let means: Vec<(f64, f64)> = run.iter().map(|&(n, m, _)| (n, m)).collect();
    Chart::new(
        format!("convergence-{}", slug(label)),
        format!("{}: running mean of {label}", study.name),
        Axis::new("samples").range(0.0, n),
        Axis::new(label.to_string()).range(lo - pad, hi + pad),
    )
    .styled("+/- 1 standard error of the mean", band, Line::Filled, 0)
    .styled("mean of the first n samples", means, Line::Solid, 1)
    .styled(
        format!("mean of all {n} samples: {}", super::figure::shown(mean)),
        vec![(0.0, mean), (n, mean)],
        Line::Dashed,
        7,
    )
    .caption(format!(
        "Study {} ({}): the mean of the first n samples that gave a result, in sample order \
         (study.csv), and its standard error s/sqrt(n), s the standard deviation of those n \
         (Welford's update); after {n} samples {} +/- {} ({} %). The vertical range is that of \
         the band from {} samples on.",
        study.name,
        study.file.display(),
        super::figure::shown(mean),
        significant(se, 3),
        significant(100.0 * se / mean.abs(), 2),
        from + 1,
    ))
}

fn histogram(study: &Study, label: &str, values: &[f64]) -> Chart {
    let stats = super::monte_carlo::stats(values);
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let bins = bin_count(values.len());
    let width = if hi > lo {
        (hi - lo) / bins as f64
    } else {
        1.0
    };
    let mut counts = vec![0usize; bins];
    for &v in values {
        let k = (((v - lo) / width) as usize).min(bins - 1);
        counts[k] += 1;
    }
    let mut bars = Vec::new();
    for (k, &c) in counts.iter().enumerate() {
        let (a, b) = (lo + k as f64 * width, lo + (k + 1) as f64 * width);
        bars.extend([
            (a, 0.0),
            (b, 0.0),
            (b, c as f64),
            (a, c as f64),
            (f64::NAN, f64::NAN),
        ]);
    }
    let top = counts.iter().copied().max().unwrap_or(1) as f64;
    let mut chart = Chart::new(
        format!("histogram-{}", slug(label)),
        format!("{}: {label} over {} samples", study.name, values.len()),
        Axis::new(label.to_string()),
        Axis::new("samples per bin").range(0.0, top * 1.15),
    )
    .styled(format!("{bins} bins"), bars, Line::Filled, 0);
    for (x, name) in [
        (stats.p5, "5 %"),
        (stats.mean, "mean"),
        (stats.p50, "50 %"),
        (stats.p95, "95 %"),
    ] {
        chart.markers.push(crate::report::figures::chart::Marker {
            x,
            label: format!("{name}: {}", super::figure::shown(x)),
        });
    }
    chart.caption(format!(
        "Study {} ({}): seed {}, standard deviation {}; the dashed lines are the mean and the 5, \
         50 and 95 % percentiles (linear between order statistics).",
        study.name,
        study.file.display(),
        study.monte_carlo.as_ref().map_or(0, |m| m.seed),
        significant(stats.std, 4)
    ))
}

/// The impact scatter: each sample's first result (the range at impact) against its first
/// result of another quantity. On a flat Earth in the vertical plane the impact point is the
/// range, so the scatter is along the range; the other result shows what moves it.
fn scatter(study: &Study, values: &[Vec<f64>]) -> Option<Chart> {
    let first = study.results.first()?;
    let other = study
        .results
        .iter()
        .position(|r| r.quantity != first.quantity)?;
    let (xs, ys) = (&values[0], &values[other]);
    if xs.len() != ys.len() || xs.len() < 2 {
        return None;
    }
    let points: Vec<(f64, f64)> = xs.iter().copied().zip(ys.iter().copied()).collect();
    let y_label = study.results[other].label.clone();
    Some(
        Chart::new(
            format!("scatter-{}-{}", slug(&first.label), slug(&y_label)),
            format!(
                "{}: impact scatter, {} against {y_label}",
                study.name, first.label
            ),
            Axis::new(first.label.clone()),
            Axis::new(y_label),
        )
        .styled(format!("{} samples", points.len()), points, Line::Points, 0)
        .caption(format!(
            "Study {} ({}): one dot per sample that gave both results. On a flat Earth in the \
             vertical plane the impact point is the range at impact, so the scatter is along it.",
            study.name,
            study.file.display()
        )),
    )
}
