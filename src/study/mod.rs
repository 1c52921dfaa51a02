//! Studies without code: a scenario's `study:` block varies its fields (and those of the
//! files it includes) by path, over a sweep (the cartesian product of its axes) and, if
//! asked, optimises one result for each sweep member.
//!
//! The block as written is the scenario's raw layer (`scenario::raw::study`); field paths and
//! overrides, shared with `--set`, are `scenario::overrides`. One file per concept: `sweep` (values, ranges with units, the product), `member`
//! (one member loaded, flown and read), `optimize` (argmin: Brent, Nelder-Mead), `output`
//! (`study.csv`, the summary). Members are independent runs: they are computed in parallel
//! (rayon) in chunks and written in member order, so the outputs do not depend on the
//! number of threads, and memory does not grow with the number of members.

pub mod charts;
pub mod expect;
pub mod figure;
pub mod in_report;
pub mod member;
pub mod monte_carlo;
pub mod optimize;
pub mod output;
pub mod progress;
pub mod sensitivity;
pub mod shard;
pub mod sweep;

use crate::scenario::overrides::{self as paths, FieldPath, Override};
use crate::scenario::{self, Diagnostic, InputError, LoadOptions, raw};
use member::{CheckColumn, DEFAULT_RESULTS, Outcome, ResultSpec, run_member};
use optimize::{Bound, Found, Optimize};
use output::Counts;
use rayon::prelude::*;
use serde_saphyr::Spanned;
use std::collections::BTreeSet;
use std::io::Write;
use std::path::{Path, PathBuf};
use sweep::Axis;

/// A checked study.
#[derive(Debug, Clone)]
pub struct Study {
    /// Names the report folder.
    pub name: String,
    /// The scenario file (the study's base).
    pub file: PathBuf,
    pub axes: Vec<Axis>,
    pub results: Vec<ResultSpec>,
    pub checks: Vec<CheckColumn>,
    pub optimize: Option<Optimize>,
    pub sensitivity: Option<sensitivity::Sensitivity>,
    pub monte_carlo: Option<monte_carlo::MonteCarlo>,
    /// Members: of the sweep (1 without one), or the Monte Carlo samples.
    pub members: usize,
    /// Checks on the study's results (`study.expect`).
    pub expect: Vec<expect::StudyCheck>,
}

/// The result specifications written at `path` (`study.results`), each refused with its place.
fn parse_results(
    file: &Path,
    written: &[Spanned<String>],
    path: &str,
    errors: &mut Vec<Diagnostic>,
) -> Vec<ResultSpec> {
    written
        .iter()
        .enumerate()
        .filter_map(|(k, r)| match ResultSpec::parse(&r.value) {
            Ok(spec) => Some(spec),
            Err(e) => {
                errors.push(diag(file, Some(r.referenced), &format!("{path}[{k}]"), e));
                None
            }
        })
        .collect()
}

/// Members computed between two writes of `study.csv` per thread.
const CHUNK_PER_THREAD: usize = 16;

fn diag(
    file: &Path,
    at: Option<serde_saphyr::Location>,
    path: &str,
    message: String,
) -> Diagnostic {
    let mut d = Diagnostic::new(file, at, path, message);
    if let Ok(text) = scenario::read_text(file) {
        d.snippet = scenario::snippet(&text, d.line, d.column);
    }
    d
}

/// The paths of `set`, checked.
fn parse_paths(
    file: &Path,
    set: &Spanned<raw::study::OneOrMany>,
    at: &str,
    errors: &mut Vec<Diagnostic>,
) -> Vec<FieldPath> {
    let items = set.value.items();
    if items.is_empty() {
        errors.push(diag(
            file,
            Some(set.referenced),
            at,
            "name at least one field path".into(),
        ));
    }
    items
        .into_iter()
        .filter_map(|p| match FieldPath::parse(p) {
            Ok(p) => Some(p),
            Err(e) => {
                errors.push(diag(file, Some(set.referenced), at, e));
                None
            }
        })
        .collect()
}

/// The diagnostics of loading `file` with `overrides` that the overrides themselves cause
/// (a path that does not exist, a value of the wrong dimension, a refused value); problems
/// of the combination with other fields are the members' own.
fn own_problems(file: &Path, options: &LoadOptions, overrides: &[Override]) -> Vec<Diagnostic> {
    match paths::load_with_overrides(file, options, overrides) {
        Ok(_) => Vec::new(),
        Err(e) => e
            .diagnostics
            .into_iter()
            .filter(|d| overrides.iter().any(|o| d.message.starts_with(&o.origin)))
            .collect(),
    }
}

/// Whether the YAML `text` may hold a `study:` key. A key spells `study` in the text, plainly
/// or quoted, unless a double-quoted escape spells a letter of it; so a text with neither
/// `study` nor a backslash has none, and `run` need not parse every scenario file twice (a
/// scenario with a large table spent about as long in this parse as in its flight).
fn may_hold_study(text: &str) -> bool {
    text.contains("study") || text.contains('\\')
}

/// Read the study of the scenario `file`; `Ok(None)` if it has no `study:` block.
pub fn load(file: &Path, options: &LoadOptions) -> Result<Option<Study>, InputError> {
    let text = scenario::read_text(file)?;
    if !may_hold_study(&text) {
        return Ok(None);
    }
    let raw: raw::ScenarioFile = scenario::parse_str(file, &text)?;
    let Some(sf) = raw.study else {
        return Ok(None);
    };
    let base = scenario::load_with(file, options)?;
    let mut errors = Vec::new();
    let name = study_name(file, sf.name.as_ref(), &base.name, &mut errors);
    let mut seen: BTreeSet<String> = BTreeSet::new();
    let axes = sf
        .sweep
        .iter()
        .enumerate()
        .map(|(k, a)| {
            build_axis(
                file,
                a,
                &format!("study.sweep[{k}]"),
                &mut seen,
                &mut errors,
            )
        })
        .collect::<Vec<_>>();
    let results: Vec<ResultSpec> = if sf.results.is_empty() {
        DEFAULT_RESULTS
            .iter()
            .filter_map(|r| ResultSpec::parse(r).ok())
            .collect()
    } else {
        parse_results(file, &sf.results, "study.results", &mut errors)
    };
    let optimize = sf
        .optimize
        .as_ref()
        .and_then(|o| build_optimize(file, o, &mut seen, &mut errors));
    let sensitivity = sf
        .sensitivity
        .as_ref()
        .and_then(|s| build_sensitivity(file, s, &results, &mut errors));
    let monte_carlo = sf.monte_carlo.as_ref().and_then(|m| {
        build_monte_carlo(file, m, !axes.is_empty() || optimize.is_some(), &mut errors)
    });
    let members = sweep::member_count(&axes).unwrap_or_else(|| {
        errors.push(diag(
            file,
            None,
            "study.sweep",
            format!("the sweep has more than {} members", sweep::MAX_MEMBERS),
        ));
        0
    });
    let members = monte_carlo.as_ref().map_or(members, |m| m.samples);
    errors.extend(values_on_their_own(file, options, &axes, optimize.as_ref()));
    let mut study = Study {
        name,
        file: file.to_path_buf(),
        axes,
        results,
        checks: CheckColumn::of(&base),
        optimize,
        sensitivity,
        monte_carlo,
        members,
        expect: Vec::new(),
    };
    study.expect = expect::build(file, &sf.expect, &study, &mut errors);
    if !errors.is_empty() {
        return Err(InputError {
            diagnostics: errors,
        });
    }
    Ok(Some(study))
}

/// The study's report folder name: as written (refused unless it can name a folder), else
/// the scenario's.
fn study_name(
    file: &Path,
    written: Option<&Spanned<String>>,
    scenario_name: &str,
    errors: &mut Vec<Diagnostic>,
) -> String {
    let Some(n) = written else {
        return scenario_name.to_string();
    };
    if !crate::text::is_folder_name(&n.value) {
        errors.push(diag(
            file,
            Some(n.referenced),
            "study.name",
            format!(
                "'{}' cannot name a report folder: use letters, digits, '-', '_', '.'",
                crate::text::bounded(&crate::text::escape_controls(&n.value), 80)
            ),
        ));
    }
    n.value.clone()
}

/// The field paths of `set` (the `set` field of the axis or bound at `at`), each refused
/// with `twice` when an earlier axis or bound has set it already (`seen` records them).
fn set_once(
    file: &Path,
    set: &Spanned<raw::study::OneOrMany>,
    at: &str,
    seen: &mut BTreeSet<String>,
    errors: &mut Vec<Diagnostic>,
    twice: &str,
) -> Vec<FieldPath> {
    let paths = parse_paths(file, set, &format!("{at}.set"), errors);
    for p in &paths {
        if !seen.insert(p.to_string()) {
            let message = format!("`{p}` {twice}");
            errors.push(diag(
                file,
                Some(set.referenced),
                &format!("{at}.set"),
                message,
            ));
        }
    }
    paths
}

/// One axis of the sweep (`at` is its field path): its paths (each set by one axis only, as
/// recorded in `seen`), its values, its name.
fn build_axis(
    file: &Path,
    a: &raw::study::AxisFile,
    at: &str,
    seen: &mut BTreeSet<String>,
    errors: &mut Vec<Diagnostic>,
) -> Axis {
    let paths = set_once(file, &a.set, at, seen, errors, "is set by two axes");
    let values_at = Some(a.values.referenced);
    let values = match &a.values.value {
        raw::study::Values::List(v) => v.clone(),
        raw::study::Values::Range(r) => sweep::range_values(r).unwrap_or_else(|e| {
            errors.push(diag(file, values_at, &format!("{at}.values"), e));
            Vec::new()
        }),
    };
    if values.is_empty() && matches!(a.values.value, raw::study::Values::List(_)) {
        let message = "an axis needs at least one value".to_string();
        errors.push(diag(file, values_at, &format!("{at}.values"), message));
    }
    let name = a
        .name
        .clone()
        .unwrap_or_else(|| paths.first().map(|p| p.to_string()).unwrap_or_default());
    Axis {
        name,
        paths,
        values,
    }
}

/// Every axis value and optimiser bound tried on its own, the other fields as written: a
/// path that does not exist or a value the field refuses is the study's error, not a
/// member's.
fn values_on_their_own(
    file: &Path,
    options: &LoadOptions,
    axes: &[Axis],
    optimize: Option<&Optimize>,
) -> Vec<Diagnostic> {
    let set = |paths: &[FieldPath], value: &raw::study::Scalar, origin: String| -> Vec<Override> {
        paths
            .iter()
            .map(|p| Override {
                path: p.clone(),
                value: value.yaml.clone(),
                origin: origin.clone(),
            })
            .collect()
    };
    let mut errors = Vec::new();
    for a in axes {
        for (k, v) in a.values.iter().enumerate() {
            let origin = format!("study axis {} value [{k}] ({})", a.name, v.shown);
            errors.extend(own_problems(file, options, &set(&a.paths, v, origin)));
        }
    }
    for b in optimize.map_or(&[][..], |o| &o.over) {
        for x in [b.min, b.max] {
            let v = sweep::with_unit(x, &b.unit);
            let origin = format!("study optimize bound {} ({})", b.name, v.shown);
            errors.extend(own_problems(file, options, &set(&b.paths, &v, origin)));
        }
    }
    errors
}

/// A width of a dispersion: `1 %` of the base value, or a quantity in the base's dimension;
/// in the base's unit.
fn width(base: f64, unit: &str, text: &raw::study::Scalar) -> Result<f64, String> {
    let w = sweep::written(&text.shown)?;
    let value = if w.unit == "%" {
        base.abs() * w.number / 100.0
    } else {
        let b = sweep::written(&format!("1 {unit}")).or_else(|_| sweep::written("1"))?;
        if w.dimension != b.dimension {
            return Err(format!(
                "'{}' is not of the field's dimension (its value is in '{unit}'); or give a percentage, `1 %`",
                text.shown
            ));
        }
        w.number * w.factor / b.factor
    };
    if value.is_nan() || value <= 0.0 || value.is_infinite() {
        return Err(format!("the width '{}' must be positive", text.shown));
    }
    Ok(value)
}

fn build_monte_carlo(
    file: &Path,
    m: &raw::study::MonteCarloFile,
    with_sweep: bool,
    errors: &mut Vec<Diagnostic>,
) -> Option<monte_carlo::MonteCarlo> {
    let at = "study.monte_carlo";
    if with_sweep {
        errors.push(diag(
            file,
            None,
            at,
            "a Monte Carlo is its own study: give it without `sweep` and `optimize`".into(),
        ));
    }
    if m.samples == 0 || m.samples > sweep::MAX_MEMBERS as u64 {
        errors.push(diag(
            file,
            None,
            &format!("{at}.samples"),
            format!("samples must be from 1 to {}", sweep::MAX_MEMBERS),
        ));
    }
    let mut dispersions = Vec::new();
    for (k, d) in m.dispersions.iter().enumerate() {
        let at = format!("{at}.dispersions[{k}]");
        let paths = parse_paths(file, &d.set, &format!("{at}.set"), errors);
        if paths.is_empty() {
            continue;
        }
        let (base, unit) = match paths::current_value(file, &paths[0])
            .and_then(|t| sweep::written(&t).map(|w| (w.number, w.unit)))
        {
            Ok(b) => b,
            Err(e) => {
                errors.push(diag(file, Some(d.set.referenced), &format!("{at}.set"), e));
                continue;
            }
        };
        let law = dispersion_law(d, base, &unit);
        match law {
            Ok(law) => dispersions.push(monte_carlo::Dispersion {
                name: d.name.clone().unwrap_or_else(|| paths[0].to_string()),
                paths,
                base,
                unit,
                law,
            }),
            Err((place, e)) => errors.push(diag(file, Some(place), &at, e)),
        }
    }
    Some(monte_carlo::MonteCarlo {
        samples: usize::try_from(m.samples).unwrap_or(0),
        seed: m.seed,
        dispersions,
    })
}

/// The law of dispersion `d` about the written value `base` (in `unit`): exactly one of
/// `normal`, `uniform`, `truncated_normal`, its width read in the field's own unit; the
/// error's place and message otherwise.
fn dispersion_law(
    d: &raw::study::DispersionFile,
    base: f64,
    unit: &str,
) -> Result<monte_carlo::Law, (serde_saphyr::Location, String)> {
    match (&d.normal, &d.uniform, &d.truncated_normal) {
        (Some(s), None, None) => width(base, unit, &s.value)
            .map(|sigma| monte_carlo::Law::Normal { sigma })
            .map_err(|e| (s.referenced, e)),
        (None, Some(s), None) => width(base, unit, &s.value)
            .map(|half_width| monte_carlo::Law::Uniform { half_width })
            .map_err(|e| (s.referenced, e)),
        (None, None, Some(t)) => {
            if t.limit.is_nan() || t.limit < 0.5 || t.limit.is_infinite() {
                Err((
                    t.sigma.referenced,
                    "limit must be at least 0.5 standard deviations".into(),
                ))
            } else {
                width(base, unit, &t.sigma.value)
                    .map(|sigma| monte_carlo::Law::TruncatedNormal {
                        sigma,
                        limit: t.limit,
                    })
                    .map_err(|e| (t.sigma.referenced, e))
            }
        }
        _ => Err((
            d.set.referenced,
            "give one of `normal`, `uniform`, `truncated_normal`".into(),
        )),
    }
}

fn build_sensitivity(
    file: &Path,
    s: &raw::study::SensitivityFile,
    study_results: &[ResultSpec],
    errors: &mut Vec<Diagnostic>,
) -> Option<sensitivity::Sensitivity> {
    let results: Vec<ResultSpec> = if s.results.is_empty() {
        study_results.to_vec()
    } else {
        parse_results(file, &s.results, "study.sensitivity.results", errors)
    };
    let mut fields = Vec::new();
    for (k, f) in s.fields.iter().enumerate() {
        let at = format!("study.sensitivity.fields[{k}].set");
        let paths = parse_paths(file, &f.set, &at, errors);
        if paths.is_empty() {
            continue;
        }
        match sensitivity::base_value(file, &paths) {
            Ok((base, unit)) => fields.push(sensitivity::Field {
                name: f.name.clone().unwrap_or_else(|| paths[0].to_string()),
                paths,
                base,
                unit,
            }),
            Err(e) => errors.push(diag(file, Some(f.set.referenced), &at, e)),
        }
    }
    let step = s.step.unwrap_or(0.01);
    if step.is_nan() || step <= 0.0 || step >= 0.5 {
        errors.push(diag(
            file,
            None,
            "study.sensitivity.step",
            format!("the relative step must be between 0 and 0.5, got {step}"),
        ));
    }
    Some(sensitivity::Sensitivity {
        results,
        fields,
        step,
    })
}

fn build_optimize(
    file: &Path,
    o: &raw::study::OptimizeFile,
    seen: &mut BTreeSet<String>,
    errors: &mut Vec<Diagnostic>,
) -> Option<Optimize> {
    let (spec, maximize) = match (&o.maximize, &o.minimize) {
        (Some(m), None) => (m, true),
        (None, Some(m)) => (m, false),
        _ => {
            errors.push(diag(
                file,
                None,
                "study.optimize",
                "give exactly one of `maximize` and `minimize`".into(),
            ));
            return None;
        }
    };
    let objective = match ResultSpec::parse(&spec.value) {
        Ok(r) => r,
        Err(e) => {
            errors.push(diag(file, Some(spec.referenced), "study.optimize", e));
            return None;
        }
    };
    if o.over.is_empty() {
        errors.push(diag(
            file,
            Some(spec.referenced),
            "study.optimize.over",
            "name at least one field to vary".into(),
        ));
    }
    let over: Vec<Bound> = (o.over.iter().enumerate())
        .filter_map(|(k, b)| {
            let at = format!("study.optimize.over[{k}]");
            build_bound(file, b, &at, seen, errors)
        })
        .collect();
    let tolerance = o.tolerance.unwrap_or_else(|| {
        over.first()
            .map_or(1e-6, |b| 1e-6 * b.min.abs().max(b.max.abs()).max(1e-300))
    });
    if tolerance.is_nan() || tolerance <= 0.0 || tolerance.is_infinite() {
        errors.push(diag(
            file,
            None,
            "study.optimize.tolerance",
            "the tolerance must be a positive number".into(),
        ));
    }
    let max_evaluations = o.max_evaluations.unwrap_or(200);
    if max_evaluations == 0 || max_evaluations > 1_000_000 {
        errors.push(diag(
            file,
            None,
            "study.optimize.max_evaluations",
            "max_evaluations must be from 1 to 1000000".into(),
        ));
    }
    Some(Optimize {
        objective,
        maximize,
        over,
        tolerance,
        max_evaluations,
    })
}

/// One field the optimiser varies (`at` is its field path): its paths (each set once, as
/// recorded in `seen`), and `min` < `max` of one dimension, in `min`'s unit.
fn build_bound(
    file: &Path,
    b: &raw::study::BoundFile,
    at: &str,
    seen: &mut BTreeSet<String>,
    errors: &mut Vec<Diagnostic>,
) -> Option<Bound> {
    let paths = set_once(
        file,
        &b.set,
        at,
        seen,
        errors,
        "is set twice (by the sweep or another bound)",
    );
    let mut refuse = |at_max: bool, message: String| {
        let (place, field) = if at_max {
            (b.max.referenced, "max")
        } else {
            (b.min.referenced, "min")
        };
        errors.push(diag(file, Some(place), &format!("{at}.{field}"), message));
        None
    };
    let lo = match sweep::written(&b.min.value.shown) {
        Ok(lo) => lo,
        Err(e) => return refuse(false, e),
    };
    let hi = match sweep::written(&b.max.value.shown) {
        Ok(hi) => hi,
        Err(e) => return refuse(true, e),
    };
    if lo.dimension != hi.dimension {
        return refuse(true, "`max` is not of the dimension of `min`".into());
    }
    let max = hi.number * hi.factor / lo.factor;
    if max.is_nan() || max <= lo.number {
        return refuse(true, "`max` must be larger than `min`".into());
    }
    let name = (b.name.clone())
        .unwrap_or_else(|| paths.first().map(|p| p.to_string()).unwrap_or_default());
    Some(Bound {
        name,
        paths,
        min: lo.number,
        max,
        unit: lo.unit,
    })
}

/// What a study run gave.
#[derive(Debug, Clone, PartialEq)]
pub struct Ran {
    pub counts: Counts,
    pub dir: PathBuf,
    /// The verdicts of the study's checks (none for a shard: a slice is not judged).
    pub checks: Vec<crate::validate::CheckResult>,
}

/// One member: its outcome, and the optimisation when the study optimises.
fn compute(study: &Study, options: &LoadOptions, i: usize) -> (Outcome, Option<Found>) {
    let overrides = match &study.monte_carlo {
        Some(mc) => mc.overrides(i),
        None => sweep::member_overrides(&study.axes, i),
    };
    match &study.optimize {
        None => (
            run_member(
                &study.file,
                options,
                &overrides,
                &study.results,
                &study.checks,
            ),
            None,
        ),
        Some(opt) => {
            let found = optimize::optimize(
                &study.file,
                options,
                &overrides,
                opt,
                &study.results,
                &study.checks,
            );
            (found.at_optimum.clone(), Some(found))
        }
    }
}

/// Run `study` on `jobs` threads into `reports/<name>/` (`study.csv`, `summary.json`),
/// replacing the folder whole. Rows are written in member order as chunks complete.
pub fn run(
    study: &Study,
    options: &LoadOptions,
    jobs: usize,
    reports: &Path,
) -> std::io::Result<Ran> {
    run_shard(study, options, jobs, reports, None)
}

/// [`run`], or with `shard = Some(Shard { k, n })` only the k-th of n contiguous slices of
/// the members, into `reports/<name>.shard-<k>-of-<n>/` (`study.csv` with the slice's rows,
/// `shard.json`; shard 1 also computes the sensitivity). [`merge`] combines the slices.
pub fn run_shard(
    study: &Study,
    options: &LoadOptions,
    jobs: usize,
    reports: &Path,
    shard: Option<shard::Shard>,
) -> std::io::Result<Ran> {
    // The members share their input files, read from disk once.
    let options = &options.reading_once();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(std::io::Error::other)?;
    let (first, last) = shard.map_or((0, study.members), |sh| sh.slice(study.members));
    let dir = match shard {
        Some(sh) => reports.join(sh.folder(&study.name)),
        None => reports.join(&study.name),
    };
    let mut counts = Counts::default();
    let mut checks = Vec::new();
    use std::io::IsTerminal as _;
    let bar = progress::Progress::new(&study.name, last - first, std::io::stdout().is_terminal());
    let written = crate::report::replace_folder_with(&dir, |staging| {
        let csv_file = std::fs::File::create(staging.join("study.csv"))?;
        let mut w = csv::Writer::from_writer(std::io::BufWriter::new(csv_file));
        w.write_record(output::header(study))?;
        let chunk = CHUNK_PER_THREAD * jobs.max(1);
        // A Monte Carlo's results, sample by sample (one number per sample and result).
        let mut samples: Vec<Vec<f64>> = vec![Vec::new(); study.results.len()];
        let mut start = first;
        while start < last {
            let end = (start + chunk).min(last);
            let rows = computed(study, options, &pool, &bar, start..end);
            for (k, (outcome, found)) in rows.iter().enumerate() {
                counts.add(outcome);
                if study.monte_carlo.is_some() {
                    for (j, v) in outcome.values.iter().enumerate().take(study.results.len()) {
                        if let Some(v) = v {
                            samples[j].push(*v);
                        }
                    }
                }
                w.write_record(output::row(study, start + k, outcome, found.as_ref()))?;
            }
            start = end;
        }
        let buffered = w
            .into_inner()
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        let file = buffered.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        if let Some(s) = study
            .sensitivity
            .as_ref()
            .filter(|_| shard.is_none_or(|sh| sh.k == 1))
        {
            let lines = sensitivity::compute(&study.file, options, s, &pool);
            write_sensitivity(&staging.join("sensitivity.csv"), &lines)?;
        }
        if let Some(sh) = shard {
            write_synced(
                &staging.join("shard.json"),
                &shard::description(study, sh, first, last),
            )?;
        } else {
            checks = finish(study, staging, &samples, &counts)?;
        }
        Ok(())
    });
    bar.finish();
    written?;
    Ok(Ran {
        counts,
        dir,
        checks,
    })
}

/// Members `range` of `study` computed on `pool`, in member order, each ticking `bar`.
fn computed(
    study: &Study,
    options: &LoadOptions,
    pool: &rayon::ThreadPool,
    bar: &progress::Progress,
    range: std::ops::Range<usize>,
) -> Vec<(Outcome, Option<Found>)> {
    pool.install(|| {
        range
            .into_par_iter()
            .map(|i| {
                let row = compute(study, options, i);
                bar.tick();
                row
            })
            .collect()
    })
}

/// `sensitivity.csv` of the elasticities `lines`, flushed to disk.
fn write_sensitivity(path: &Path, lines: &[sensitivity::Line]) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(std::fs::File::create(path)?);
    w.write_record(sensitivity::HEADER)?;
    for r in sensitivity::rows(lines) {
        w.write_record(r)?;
    }
    let f = w
        .into_inner()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    f.sync_all()
}

fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = std::fs::File::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// The files a whole study adds to its `study.csv` (and `sensitivity.csv`): `monte_carlo.csv`
/// (from the samples' results), the figures and `summary.json` with the verdicts of the
/// study's checks, which it returns.
fn finish(
    study: &Study,
    staging: &Path,
    samples: &[Vec<f64>],
    counts: &Counts,
) -> std::io::Result<Vec<crate::validate::CheckResult>> {
    if study.monte_carlo.is_some() {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(monte_carlo::HEADER)?;
        for (r, values) in study.results.iter().zip(samples) {
            w.write_record(monte_carlo::row(&r.label, &monte_carlo::stats(values)))?;
        }
        let bytes = w
            .into_inner()
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        write_synced(&staging.join("monte_carlo.csv"), &bytes)?;
    }
    for chart in figures(study, staging)? {
        for (name, bytes) in crate::report::figures::rendered(&chart)? {
            write_synced(&staging.join(name), &bytes)?;
        }
    }
    let checks = expect::judge(study, staging)?;
    let mut json = serde_json::to_string_pretty(&output::summary(study, counts, &checks))
        .map_err(std::io::Error::other)?;
    json.push('\n');
    write_synced(&staging.join("summary.json"), json.as_bytes())?;
    Ok(checks)
}

/// The figures of `study` from its output files in `dir`: a sweep's result against its last
/// axis, a sensitivity's tornadoes, a Monte Carlo's histograms and impact scatter.
pub fn figures(study: &Study, dir: &Path) -> std::io::Result<Vec<crate::report::figures::Chart>> {
    let mut charts: Vec<_> = figure::sweep_chart(study, &dir.join("study.csv"))?
        .into_iter()
        .collect();
    charts.extend(charts::tornadoes(study, dir)?);
    charts.extend(charts::monte_carlo(study, dir)?);
    Ok(charts)
}

/// Combine the shards of `study` under `reports` into `reports/<name>/`, the same files a
/// single run writes; a missing shard, or shards of different splits, is an error naming
/// them.
pub fn merge(study: &Study, reports: &Path) -> Result<Ran, String> {
    let shards = shard::find(study, reports)?;
    let dir = reports.join(&study.name);
    let mut counts = Counts::default();
    let header = output::header(study);
    let result_columns: Vec<usize> = (0..study.results.len())
        .map(|j| {
            header
                .iter()
                .position(|h| *h == study.results[j].label)
                .unwrap_or(0)
        })
        .collect();
    let status_column = header.len() - 3;
    let warnings_column = header.len() - 1;
    let mut samples: Vec<Vec<f64>> = vec![Vec::new(); study.results.len()];
    let mut checks = Vec::new();
    crate::report::replace_folder_with(&dir, |staging| {
        let csv_file = std::fs::File::create(staging.join("study.csv"))?;
        let mut w = csv::Writer::from_writer(std::io::BufWriter::new(csv_file));
        w.write_record(&header)?;
        for folder in &shards {
            let mut r = csv::Reader::from_path(folder.join("study.csv"))?;
            let theirs: Vec<String> = r.headers()?.iter().map(String::from).collect();
            if theirs != header {
                return Err(std::io::Error::other(format!(
                    "{}: its columns are not this study's (was the study file changed?)",
                    folder.join("study.csv").display()
                )));
            }
            for rec in r.records() {
                let rec = rec?;
                let get = |c: usize| rec.get(c).unwrap_or("");
                match get(status_column) {
                    "ok" => counts.ok += 1,
                    "refused" => counts.refused += 1,
                    _ => counts.failed += 1,
                }
                if !get(warnings_column).is_empty() {
                    counts.warned += 1;
                }
                if study.monte_carlo.is_some() {
                    for (j, &c) in result_columns.iter().enumerate() {
                        if let Ok(v) = get(c).parse::<f64>() {
                            samples[j].push(v);
                        }
                    }
                }
                w.write_record(&rec)?;
            }
        }
        let buffered = w
            .into_inner()
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        let file = buffered.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        if let Some(first) = shards.first()
            && study.sensitivity.is_some()
        {
            let bytes = std::fs::read(first.join("sensitivity.csv"))?;
            write_synced(&staging.join("sensitivity.csv"), &bytes)?;
        }
        checks = finish(study, staging, &samples, &counts)?;
        Ok(())
    })
    .map_err(|e| format!("study {}: {}", study.name, crate::files::plain_io_error(&e)))?;
    if counts.members() != study.members {
        return Err(format!(
            "study {}: the shards hold {} members, the study has {}",
            study.name,
            counts.members(),
            study.members
        ));
    }
    Ok(Ran {
        counts,
        dir,
        checks,
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn only_a_text_spelling_study_or_holding_an_escape_may_hold_a_study_block() {
        assert!(super::may_hold_study("name: x\nstudy:\n  sweep: []\n"));
        assert!(super::may_hold_study("{ name: x, \"stu\\x64y\": {} }"));
        assert!(!super::may_hold_study("name: x\nphases: []\n"));
    }
}
