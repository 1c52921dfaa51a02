//! A study's outputs: `study.csv`, one row per member written as it comes (rows stream to
//! disk in member order), and the `study` section of `summary.json`.

use super::Study;
use super::member::{Outcome, Status};
use super::optimize::Found;
use crate::validate::CheckResult;
use serde_json::{Value, json};

/// A number as written in `study.csv`: shortest round-trip form; empty when not available.
pub fn number(v: Option<f64>) -> String {
    match v {
        Some(v) if v.is_finite() => v.to_string(),
        _ => String::new(),
    }
}

/// The header of `study.csv`.
pub fn header(study: &Study) -> Vec<String> {
    let mut h = vec!["member".to_string()];
    match &study.monte_carlo {
        Some(mc) => h.extend(mc.dispersions.iter().map(|d| d.name.clone())),
        None => h.extend(study.axes.iter().map(|a| a.name.clone())),
    }
    if let Some(opt) = &study.optimize {
        h.extend(
            opt.over
                .iter()
                .map(|b| format!("optimum:{} [{}]", b.name, b.unit)),
        );
        h.push(format!(
            "{}:{}",
            if opt.maximize { "maximum" } else { "minimum" },
            opt.objective.label
        ));
        h.push("evaluations".into());
        h.push("failed_evaluations".into());
        h.push("convergence".into());
    }
    h.extend(study.results.iter().map(|r| r.label.clone()));
    h.extend(study.checks.iter().map(|c| c.label()));
    h.extend(["status", "reason", "warnings"].map(String::from));
    h
}

/// The row of member `i`.
pub fn row(study: &Study, i: usize, outcome: &Outcome, found: Option<&Found>) -> Vec<String> {
    let mut r = vec![i.to_string()];
    match &study.monte_carlo {
        Some(mc) => r.extend(mc.inputs(i).into_iter().map(|v| v.shown)),
        None => {
            let idx = super::sweep::member_indices(&study.axes, i);
            r.extend(
                study
                    .axes
                    .iter()
                    .zip(&idx)
                    .map(|(a, &k)| a.values[k].shown.clone()),
            );
        }
    }
    if let Some(opt) = &study.optimize {
        match found {
            Some(f) => {
                r.extend(f.x.iter().map(|&x| number(Some(x))));
                r.push(number(f.objective));
                r.push(f.evaluations.to_string());
                r.push(f.failed_evaluations.to_string());
                r.push(f.convergence.clone());
            }
            None => r.extend(std::iter::repeat_n(String::new(), opt.over.len() + 4)),
        }
    }
    r.extend(outcome.values.iter().map(|&v| number(v)));
    r.push(outcome.status.label().to_string());
    r.push(outcome.reason.clone());
    r.push(outcome.warnings.join(" | "));
    r
}

/// Counts of the members by status.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    pub ok: usize,
    pub refused: usize,
    pub failed: usize,
    pub warned: usize,
}

impl Counts {
    pub fn add(&mut self, o: &Outcome) {
        match o.status {
            Status::Ok => self.ok += 1,
            Status::Refused => self.refused += 1,
            Status::Failed => self.failed += 1,
        }
        if !o.warnings.is_empty() {
            self.warned += 1;
        }
    }
    pub fn members(&self) -> usize {
        self.ok + self.refused + self.failed
    }
}

/// The `study` section of `summary.json`, with the verdicts of the study's checks.
pub fn summary(study: &Study, counts: &Counts, checks: &[CheckResult]) -> Value {
    let axes: Vec<Value> = study
        .axes
        .iter()
        .map(|a| {
            json!({
                "name": a.name,
                "set": a.paths.iter().map(|p| p.to_string()).collect::<Vec<_>>(),
                "values": a.values.iter().map(|v| v.shown.clone()).collect::<Vec<_>>(),
            })
        })
        .collect();
    let optimize = study.optimize.as_ref().map(|o| {
        json!({
            "objective": o.objective.label,
            "sense": if o.maximize { "maximize" } else { "minimize" },
            "method": if o.over.len() == 1 { "Brent (argmin BrentOpt)" } else { "Nelder-Mead (argmin NelderMead), bounds by clamping" },
            "over": o.over.iter().map(|b| json!({
                "name": b.name,
                "set": b.paths.iter().map(|p| p.to_string()).collect::<Vec<_>>(),
                "min": b.min, "max": b.max, "unit": b.unit,
            })).collect::<Vec<_>>(),
            "tolerance": o.tolerance,
            "max_evaluations": o.max_evaluations,
        })
    });
    json!({
        "study": {
            "name": study.name,
            "scenario": study.file.display().to_string(),
            "members": counts.members(),
            "ok": counts.ok,
            "refused": counts.refused,
            "failed": counts.failed,
            "with_warnings": counts.warned,
            "axes": axes,
            "results": study.results.iter().map(|r| r.label.clone()).collect::<Vec<_>>(),
            "checks": study.checks.iter().map(|c| c.label()).collect::<Vec<_>>(),
            "optimize": optimize,
            "sensitivity": study.sensitivity.as_ref().map(|s| json!({
                "results": s.results.iter().map(|r| r.label.clone()).collect::<Vec<_>>(),
                "fields": s.fields.iter().map(|f| json!({
                    "name": f.name,
                    "set": f.paths.iter().map(|p| p.to_string()).collect::<Vec<_>>(),
                    "base": f.base, "unit": f.unit,
                })).collect::<Vec<_>>(),
                "step": s.step,
                "method": "central differences at h and h/2, Richardson-combined",
            })),
            "monte_carlo": study.monte_carlo.as_ref().map(|m| json!({
                "samples": m.samples,
                "seed": m.seed,
                "random_numbers": "SplitMix64 per (seed, sample, dispersion); normal by Box-Muller; truncated normal by rejection",
                "dispersions": m.dispersions.iter().map(|d| json!({
                    "name": d.name,
                    "set": d.paths.iter().map(|p| p.to_string()).collect::<Vec<_>>(),
                    "base": d.base, "unit": d.unit,
                    "law": match d.law {
                        super::monte_carlo::Law::Normal { sigma } => json!({"normal": {"sigma": sigma}}),
                        super::monte_carlo::Law::Uniform { half_width } => json!({"uniform": {"half_width": half_width}}),
                        super::monte_carlo::Law::TruncatedNormal { sigma, limit } => json!({"truncated_normal": {"sigma": sigma, "limit": limit}}),
                    },
                })).collect::<Vec<_>>(),
            })),
            "expect": checks.iter().map(crate::report::summary::check_json).collect::<Vec<_>>(),
            "outputs": if study.monte_carlo.is_some() { vec!["study.csv", "monte_carlo.csv"] } else if study.sensitivity.is_some() { vec!["study.csv", "sensitivity.csv"] } else { vec!["study.csv"] },
        }
    })
}
