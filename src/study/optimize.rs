//! Optimisation of one result over fields within bounds, with argmin: Brent's method for one
//! field, Nelder-Mead (bounded by clamping, with a penalty outside) for several.

use super::member::{CheckColumn, Outcome, ResultSpec, run_member};
use super::sweep::with_unit;
use crate::scenario::LoadOptions;
use crate::scenario::overrides::{FieldPath, Override};
use crate::scenario::raw::study::Scalar;
use argmin::core::{CostFunction, Executor, State, TerminationStatus};
use argmin::solver::brent::BrentOpt;
use argmin::solver::neldermead::NelderMead;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A field the optimiser varies, in the unit of its bounds.
#[derive(Debug, Clone)]
pub struct Bound {
    pub name: String,
    pub paths: Vec<FieldPath>,
    pub min: f64,
    pub max: f64,
    pub unit: String,
}

/// A checked `optimize:` block.
#[derive(Debug, Clone)]
pub struct Optimize {
    pub objective: ResultSpec,
    pub maximize: bool,
    pub over: Vec<Bound>,
    /// On the fields, in their units.
    pub tolerance: f64,
    pub max_evaluations: u64,
}

/// What one optimisation found.
#[derive(Debug, Clone)]
pub struct Found {
    /// The best point, one value per field (in its unit).
    pub x: Vec<f64>,
    /// The objective there, in its unit.
    pub objective: Option<f64>,
    pub evaluations: usize,
    /// Evaluations whose member was refused or failed (the optimiser saw a penalty).
    pub failed_evaluations: usize,
    /// `converged`, `max evaluations reached`, or the optimiser's own reason.
    pub convergence: String,
    /// The member flown at the optimum, with every result.
    pub at_optimum: Outcome,
}

/// Cost of a point whose member was refused or failed (larger than any range or height).
const PENALTY: f64 = 1e300;

#[derive(Clone, Copy)]
struct Problem<'a> {
    file: &'a Path,
    options: &'a LoadOptions,
    fixed: &'a [Override],
    opt: &'a Optimize,
    evaluations: &'a AtomicUsize,
    failed: &'a AtomicUsize,
}

impl Problem<'_> {
    fn overrides(&self, x: &[f64]) -> Vec<Override> {
        let mut out = self.fixed.to_vec();
        for (b, &v) in self.opt.over.iter().zip(x) {
            let value: Scalar = with_unit(v, &b.unit);
            for p in &b.paths {
                out.push(Override {
                    path: p.clone(),
                    value: value.yaml.clone(),
                    origin: format!("the optimiser ({} = {})", b.name, value.shown),
                });
            }
        }
        out
    }

    /// The cost at a point inside the bounds: the objective, negated to maximise.
    fn cost_inside(&self, x: &[f64]) -> f64 {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let outcome = run_member(
            self.file,
            self.options,
            &self.overrides(x),
            std::slice::from_ref(&self.opt.objective),
            &[],
        );
        match outcome.values.first().copied().flatten() {
            Some(v) if self.opt.maximize => -v,
            Some(v) => v,
            None => {
                self.failed.fetch_add(1, Ordering::Relaxed);
                PENALTY
            }
        }
    }

    /// Outside the bounds: the cost at the nearest point inside, plus a penalty growing with
    /// the distance, so that Nelder-Mead turns back.
    fn cost_bounded(&self, x: &[f64]) -> f64 {
        let mut outside = 0.0;
        let clamped: Vec<f64> = x
            .iter()
            .zip(&self.opt.over)
            .map(|(&v, b)| {
                let c = v.clamp(b.min, b.max);
                outside += ((v - c) / (b.max - b.min)).abs();
                c
            })
            .collect();
        let inside = self.cost_inside(&clamped);
        if outside > 0.0 {
            inside + outside * (1.0 + inside.abs())
        } else {
            inside
        }
    }
}

struct OneD<'a>(Problem<'a>);

impl CostFunction for OneD<'_> {
    type Param = f64;
    type Output = f64;
    fn cost(&self, x: &f64) -> Result<f64, argmin::core::Error> {
        Ok(self
            .0
            .cost_inside(&[x.clamp(self.0.opt.over[0].min, self.0.opt.over[0].max)]))
    }
}

struct ManyD<'a>(Problem<'a>);

impl CostFunction for ManyD<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        Ok(self.0.cost_bounded(x))
    }
}

fn convergence(status: &TerminationStatus) -> String {
    match status {
        TerminationStatus::Terminated(r) => match r {
            argmin::core::TerminationReason::SolverConverged => "converged".into(),
            argmin::core::TerminationReason::MaxItersReached => {
                "not converged: max evaluations reached".into()
            }
            other => format!("stopped: {}", other.text()),
        },
        TerminationStatus::NotTerminated => "not terminated".into(),
    }
}

/// Optimise `opt` for the scenario `file` with the fixed overrides `fixed` (a sweep
/// member's), then fly the optimum with every result and check column.
pub fn optimize(
    file: &Path,
    options: &LoadOptions,
    fixed: &[Override],
    opt: &Optimize,
    results: &[ResultSpec],
    checks: &[CheckColumn],
) -> Found {
    let evaluations = AtomicUsize::new(0);
    let failed = AtomicUsize::new(0);
    let problem = Problem {
        file,
        options,
        fixed,
        opt,
        evaluations: &evaluations,
        failed: &failed,
    };
    let (x, convergence) = if opt.over.len() == 1 {
        brent(problem, opt)
    } else {
        match nelder_mead(problem, opt) {
            Ok(found) => found,
            Err(e) => return failed_found(opt, e, results, checks),
        }
    };
    let at_optimum = run_member(file, options, &problem.overrides(&x), results, checks);
    let objective = {
        let o = run_member(
            file,
            options,
            &problem.overrides(&x),
            std::slice::from_ref(&opt.objective),
            &[],
        );
        o.values.first().copied().flatten()
    };
    Found {
        x,
        objective,
        evaluations: evaluations.load(Ordering::Relaxed),
        failed_evaluations: failed.load(Ordering::Relaxed),
        convergence,
        at_optimum,
    }
}

/// One field: Brent's method on [min, max]; the best value and how the search ended.
fn brent(problem: Problem<'_>, opt: &Optimize) -> (Vec<f64>, String) {
    let b = &opt.over[0];
    // Brent's test is |x - m| <= 2 tol - (b - a)/2 with tol = eps |x| + t.
    let solver =
        BrentOpt::new(b.min, b.max).set_tolerance(f64::EPSILON.sqrt(), opt.tolerance / 3.0);
    match Executor::new(OneD(problem), solver)
        .configure(|s| s.max_iters(opt.max_evaluations))
        .run()
    {
        Ok(res) => {
            let state = res.state();
            let x = state.get_best_param().copied().unwrap_or(f64::NAN);
            (vec![x], convergence(state.get_termination_status()))
        }
        Err(e) => (vec![f64::NAN], format!("optimiser error: {e}")),
    }
}

/// Several fields: Nelder-Mead from a simplex about the bounds' centre (each vertex a quarter
/// of a range along one field); the best point, clamped to the bounds, and how the search
/// ended, or why the simplex was refused.
fn nelder_mead(problem: Problem<'_>, opt: &Optimize) -> Result<(Vec<f64>, String), String> {
    let centre: Vec<f64> = opt.over.iter().map(|b| 0.5 * (b.min + b.max)).collect();
    let mut simplex = vec![centre.clone()];
    for (k, b) in opt.over.iter().enumerate() {
        let mut p = centre.clone();
        p[k] += 0.25 * (b.max - b.min);
        simplex.push(p);
    }
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(opt.tolerance)
        .map_err(|e| format!("optimiser error: {e}"))?;
    Ok(
        match Executor::new(ManyD(problem), solver)
            .configure(|s| s.max_iters(opt.max_evaluations))
            .run()
        {
            Ok(res) => {
                let state = res.state();
                let x: Vec<f64> = state
                    .get_best_param()
                    .map(|p| {
                        p.iter()
                            .zip(&opt.over)
                            .map(|(&v, b)| v.clamp(b.min, b.max))
                            .collect()
                    })
                    .unwrap_or_else(|| vec![f64::NAN; opt.over.len()]);
                (x, convergence(state.get_termination_status()))
            }
            Err(e) => (
                vec![f64::NAN; opt.over.len()],
                format!("optimiser error: {e}"),
            ),
        },
    )
}

fn failed_found(
    opt: &Optimize,
    reason: String,
    results: &[ResultSpec],
    checks: &[CheckColumn],
) -> Found {
    Found {
        x: vec![f64::NAN; opt.over.len()],
        objective: None,
        evaluations: 0,
        failed_evaluations: 0,
        convergence: reason.clone(),
        at_optimum: Outcome {
            status: super::member::Status::Failed,
            values: vec![None; results.len() + checks.len()],
            reason,
            warnings: Vec::new(),
        },
    }
}
