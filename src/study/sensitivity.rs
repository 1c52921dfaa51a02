//! Sensitivities at the base scenario: the elasticity (dR/R)/(dp/p) of each result R to each
//! field p, by central differences at relative steps h and h/2, combined by Richardson
//! extrapolation (error O(h^4)); the difference between the two steps' estimates checks the
//! step. A ranked table per result.

use super::member::{ResultSpec, run_member};
use super::sweep::{with_unit, written};
use crate::scenario::LoadOptions;
use crate::scenario::overrides::{FieldPath, Override, current_value};
use rayon::prelude::*;
use std::path::Path;

/// A field perturbed, with its base value as written.
#[derive(Debug, Clone)]
pub struct Field {
    pub name: String,
    pub paths: Vec<FieldPath>,
    /// The base value's number and unit (the unit as written in the file).
    pub base: f64,
    pub unit: String,
}

/// A checked `sensitivity:` block.
#[derive(Debug, Clone)]
pub struct Sensitivity {
    pub results: Vec<ResultSpec>,
    pub fields: Vec<Field>,
    /// Relative step h.
    pub step: f64,
}

/// Read the base value of `paths[0]` in `file` as a number with a unit.
pub fn base_value(file: &Path, paths: &[FieldPath]) -> Result<(f64, String), String> {
    let first = paths.first().ok_or("name a field")?;
    let text = current_value(file, first)?;
    let w = written(&text).map_err(|e| format!("`{first}` = '{text}': {e}"))?;
    if w.number == 0.0 {
        return Err(format!(
            "`{first}` is 0 in the file: an elasticity (dR/R)/(dp/p) needs p != 0"
        ));
    }
    Ok((w.number, w.unit))
}

/// One line of the ranked table.
#[derive(Debug, Clone)]
pub struct Line {
    pub result: String,
    pub field: String,
    pub base_value: String,
    pub base_result: Option<f64>,
    /// Richardson's combination of the two steps.
    pub elasticity: Option<f64>,
    pub elasticity_h: Option<f64>,
    pub elasticity_h2: Option<f64>,
    /// |E(h) - E(h/2)|, the step check.
    pub step_difference: Option<f64>,
    pub reason: String,
}

fn overrides(field: &Field, value: f64, tag: &str) -> Vec<Override> {
    let v = with_unit(value, &field.unit);
    field
        .paths
        .iter()
        .map(|p| Override {
            path: p.clone(),
            value: v.yaml.clone(),
            origin: format!("the sensitivity ({} {tag} = {})", field.name, v.shown),
        })
        .collect()
}

/// The results of the scenario with field `f` at p(1-h), p(1+h), p(1-h/2) and p(1+h/2), and
/// the first reason a run gave no value.
fn perturbed(
    file: &Path,
    options: &LoadOptions,
    s: &Sensitivity,
    f: &Field,
) -> (Vec<Vec<Option<f64>>>, String) {
    let h = s.step;
    let mut reason = String::new();
    let values = [-h, h, -h / 2.0, h / 2.0]
        .iter()
        .map(|&d| {
            let set = overrides(f, f.base * (1.0 + d), &format!("{:+}", d));
            let o = run_member(file, options, &set, &s.results, &[]);
            if !o.reason.is_empty() && reason.is_empty() {
                reason = o.reason.clone();
            }
            o.values
        })
        .collect();
    (values, reason)
}

/// Compute every elasticity; the lines ranked by |elasticity| within each result (fields
/// whose runs failed last).
pub fn compute(
    file: &Path,
    options: &LoadOptions,
    s: &Sensitivity,
    pool: &rayon::ThreadPool,
) -> Vec<Line> {
    let base = run_member(file, options, &[], &s.results, &[]);
    let h = s.step;
    // Per field: results at p(1-h), p(1+h), p(1-h/2), p(1+h/2).
    let runs: Vec<(Vec<Vec<Option<f64>>>, String)> = pool.install(|| {
        (s.fields.par_iter())
            .map(|f| perturbed(file, options, s, f))
            .collect()
    });
    let mut lines = Vec::new();
    for (k, r) in s.results.iter().enumerate() {
        let r0 = base.values.get(k).copied().flatten();
        let mut block: Vec<Line> = s
            .fields
            .iter()
            .zip(&runs)
            .map(|(f, (values, reason))| {
                let at = |j: usize| values.get(j).and_then(|v| v.get(k)).copied().flatten();
                let e = |minus: Option<f64>, plus: Option<f64>, step: f64| match (minus, plus, r0) {
                    (Some(m), Some(p), Some(r0)) if r0 != 0.0 => Some((p - m) / (2.0 * step * r0)),
                    _ => None,
                };
                let eh = e(at(0), at(1), h);
                let eh2 = e(at(2), at(3), h / 2.0);
                let (elasticity, diff) = match (eh, eh2) {
                    (Some(a), Some(b)) => (Some((4.0 * b - a) / 3.0), Some((a - b).abs())),
                    _ => (None, None),
                };
                let reason = if elasticity.is_none() && reason.is_empty() {
                    match r0 {
                        Some(0.0) => "the base result is 0: no elasticity".to_string(),
                        None => format!("the base run gives no {}: {}", r.label, base.reason),
                        _ => "a perturbed run gives no value".to_string(),
                    }
                } else {
                    reason.clone()
                };
                Line {
                    result: r.label.clone(),
                    field: f.name.clone(),
                    base_value: with_unit(f.base, &f.unit).shown,
                    base_result: r0,
                    elasticity,
                    elasticity_h: eh,
                    elasticity_h2: eh2,
                    step_difference: diff,
                    reason,
                }
            })
            .collect();
        block.sort_by(|a, b| {
            let key = |l: &Line| l.elasticity.map_or(-1.0, f64::abs);
            key(b)
                .total_cmp(&key(a))
                .then_with(|| a.field.cmp(&b.field))
        });
        lines.extend(block);
    }
    lines
}

/// `sensitivity.csv`'s header.
pub const HEADER: [&str; 10] = [
    "result",
    "rank",
    "field",
    "base_value",
    "base_result",
    "elasticity",
    "elasticity_h",
    "elasticity_h/2",
    "step_difference",
    "reason",
];

/// The rows of `sensitivity.csv` (rank counted within each result).
pub fn rows(lines: &[Line]) -> Vec<Vec<String>> {
    let n = super::output::number;
    let mut rank = 0;
    let mut last = String::new();
    lines
        .iter()
        .map(|l| {
            if l.result != last {
                rank = 0;
                last = l.result.clone();
            }
            rank += 1;
            vec![
                l.result.clone(),
                rank.to_string(),
                l.field.clone(),
                l.base_value.clone(),
                n(l.base_result),
                n(l.elasticity),
                n(l.elasticity_h),
                n(l.elasticity_h2),
                n(l.step_difference),
                l.reason.clone(),
            ]
        })
        .collect()
}
