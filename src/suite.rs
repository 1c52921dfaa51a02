//! Running a set of scenarios: discovery, loading, simulation and check evaluation, with the
//! cross-scenario checks (`relative_to`) resolved against the other runs.

use crate::scenario::{self, InputError, Scenario};
use crate::sim::{self, SimError, Trajectory};
use crate::validate::{self, CheckResult, Verdict};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Folders under a scenario tree that hold shared include files, not scenarios.
pub const INCLUDE_FOLDERS: [&str; 2] = ["vehicles", "propulsion"];

/// Folders under a scenario tree that hold studies (scenarios with a `study:` block, often
/// long): not searched when a folder above them is run; name them (or their folder) to run.
pub const STUDY_FOLDERS: [&str; 1] = ["study"];

/// Every scenario file under `root` (`*.yaml`, outside the include folders), sorted; symbolic
/// links that lead out of `root` are not followed.
pub fn discover(root: &Path) -> std::io::Result<Vec<PathBuf>> {
    discover_with(root, false)
}

/// [`discover`], following links out of `root` when `follow_links_out` is set. Each folder
/// is visited once (by device and inode), so links back into the tree (`a -> .`) end.
pub fn discover_with(root: &Path, follow_links_out: bool) -> std::io::Result<Vec<PathBuf>> {
    let tree = root.canonicalize()?;
    let mut visited = BTreeSet::new();
    let mut found = Vec::new();
    let mut pending = vec![root.to_path_buf()];
    while let Some(dir) = pending.pop() {
        if !visited.insert(identity(&dir)?) {
            continue;
        }
        for entry in std::fs::read_dir(&dir)? {
            let entry = entry?;
            let path = entry.path();
            if entry.file_type()?.is_symlink() {
                let inside = path.canonicalize().is_ok_and(|t| t.starts_with(&tree));
                if !inside && !follow_links_out {
                    continue;
                }
            }
            // A dangling link, or an entry removed meanwhile, is no scenario.
            let Ok(meta) = std::fs::metadata(&path) else {
                continue;
            };
            let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
            if meta.is_dir() {
                if !name.is_some_and(|n| {
                    INCLUDE_FOLDERS.contains(&n.as_str()) || STUDY_FOLDERS.contains(&n.as_str())
                }) {
                    pending.push(path);
                }
            } else if meta.is_file() && path.extension().is_some_and(|e| e == "yaml" || e == "yml")
            {
                found.push(path);
            }
        }
    }
    found.sort();
    found.dedup();
    Ok(found)
}

/// What identifies a folder however it is reached: device and inode (the canonical path where
/// there are none).
#[cfg(unix)]
fn identity(dir: &Path) -> std::io::Result<(u64, u64, PathBuf)> {
    use std::os::unix::fs::MetadataExt;
    let meta = std::fs::metadata(dir)?;
    Ok((meta.dev(), meta.ino(), PathBuf::new()))
}

#[cfg(not(unix))]
fn identity(dir: &Path) -> std::io::Result<(u64, u64, PathBuf)> {
    Ok((0, 0, dir.canonicalize()?))
}

/// The scenario files named by `paths` (folders searched; `scenarios` when none), or why there
/// are none: a run that finds nothing to run is an error naming what was searched.
pub fn scenario_files(paths: &[PathBuf], follow_links_out: bool) -> Result<Vec<PathBuf>, String> {
    let paths = if paths.is_empty() {
        vec![PathBuf::from("scenarios")]
    } else {
        paths.to_vec()
    };
    let mut files = Vec::new();
    for p in &paths {
        if p.is_dir() {
            let found = discover_with(p, follow_links_out)
                .map_err(|e| format!("{}: {}", p.display(), crate::files::plain_io_error(&e)))?;
            files.extend(found);
        } else if let Some(why) = crate::files::not_regular(p) {
            return Err(format!("{} {why}", p.display()));
        } else {
            files.push(p.clone());
        }
    }
    if files.is_empty() {
        let searched: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        return Err(format!(
            "no scenario file (*.yaml, *.yml) in {} (folders named {} hold included files and \
             are not searched): nothing to run",
            searched.join(", "),
            INCLUDE_FOLDERS.join(" and ")
        ));
    }
    Ok(files)
}

/// Whether the run can mean something: every report folder has one scenario, and some check
/// is there to pass or fail (else a run pointed at the wrong folder would end green). `Ok`
/// holds a warning for each scenario without checks among others.
/// Scenarios loaded only as the bases of `relative_to` checks (not among `files`) are left
/// out: they write no report folder and their checks are not run.
pub fn judgeable(scenarios: &[Scenario], files: &[PathBuf]) -> Result<Vec<String>, String> {
    let named: BTreeSet<PathBuf> = files.iter().map(|f| key(f)).collect();
    let scenarios: Vec<&Scenario> = scenarios
        .iter()
        .filter(|s| named.contains(&key(&s.file)))
        .collect();
    let duplicates = duplicate_report_names(&scenarios);
    if !duplicates.is_empty() {
        return Err(duplicates.join("\nerror: "));
    }
    let judges_nothing = |sc: &&Scenario| sc.checks.is_empty() && sc.records.is_empty();
    if scenarios.iter().all(judges_nothing) {
        let shown: Vec<String> = files
            .iter()
            .take(10)
            .map(|f| f.display().to_string())
            .collect();
        let more = files.len().saturating_sub(shown.len());
        let more = if more > 0 {
            format!(" and {more} more")
        } else {
            String::new()
        };
        return Err(format!(
            "no check in {}{more}: a run with no `expect:`, `audit:` or `record:` cannot pass \
             or fail, or show a number",
            shown.join(", ")
        ));
    }
    Ok(scenarios
        .iter()
        .filter(|sc| judges_nothing(sc))
        .map(|sc| {
            format!(
                "{}: no check (`expect:`, `audit:` or `record:`); it is run and reported, and \
                 judges nothing",
                sc.file.display()
            )
        })
        .collect())
}

/// Scenarios that would write the same report folder (`reports/<name>/`): one message per
/// name, naming every file.
pub fn duplicate_report_names(scenarios: &[&Scenario]) -> Vec<String> {
    let mut by_name: BTreeMap<&str, Vec<&Path>> = BTreeMap::new();
    for sc in scenarios {
        by_name.entry(&sc.name).or_default().push(&sc.file);
    }
    by_name
        .into_iter()
        .filter(|(_, files)| files.len() > 1)
        .map(|(name, files)| {
            let files: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
            format!(
                "{} would all write the report folder '{name}': give each a different `name:`",
                files.join(" and ")
            )
        })
        .collect()
}

/// The outcome of one scenario.
#[derive(Debug)]
pub struct Outcome {
    pub scenario: Scenario,
    pub run: RunResult,
    /// The scenario's own checks, evaluated; none for a [`Outcome::reference`] run.
    pub checks: Vec<CheckResult>,
    /// Whether the scenario was flown only as the base of another file's `relative_to`
    /// check: it was not among the files run, so its own checks are neither evaluated nor
    /// reported, and it writes no report folder.
    pub reference: bool,
}

fn key(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| path.to_path_buf())
}

/// Load every file; scenarios named by `relative_to` checks are loaded too, after the files
/// (so the scenarios of `files` come first, in order, without repeats).
pub fn load_all(
    files: &[PathBuf],
    options: &scenario::LoadOptions,
) -> Result<Vec<Scenario>, Vec<InputError>> {
    load_all_with(files, options, &[])
}

/// [`load_all`] with `overrides` (`--set`) applied to each of `files` (not to the scenarios
/// their `relative_to` checks name).
pub fn load_all_with(
    files: &[PathBuf],
    options: &scenario::LoadOptions,
    overrides: &[crate::scenario::overrides::Override],
) -> Result<Vec<Scenario>, Vec<InputError>> {
    load_all_on(files, options, overrides, 1)
}

/// [`load_all_with`], `files` themselves loaded on up to `jobs` threads (each file's load is
/// independent of the others'); the scenarios and errors, and their order, do not depend on
/// `jobs`.
pub fn load_all_on(
    files: &[PathBuf],
    options: &scenario::LoadOptions,
    overrides: &[crate::scenario::overrides::Override],
    jobs: usize,
) -> Result<Vec<Scenario>, Vec<InputError>> {
    let load = |file: &PathBuf, named: bool| {
        if named && !overrides.is_empty() {
            crate::scenario::overrides::load_with_overrides(file, options, overrides)
        } else {
            scenario::load_with(file, options)
        }
    };
    let mut named = on_threads(files, jobs, |f| load(f, true));
    let mut loaded: BTreeMap<PathBuf, usize> = BTreeMap::new();
    let mut scenarios = Vec::new();
    let mut errors = Vec::new();
    let mut queue: Vec<PathBuf> = files.to_vec();
    let mut k = 0;
    while k < queue.len() {
        let file = queue[k].clone();
        k += 1;
        if loaded.contains_key(&key(&file)) {
            continue;
        }
        let loaded_file = match named.get_mut(k - 1).and_then(Option::take) {
            Some(done) => done,
            None => load(&file, k <= files.len()),
        };
        match loaded_file {
            Ok(sc) => {
                for check in &sc.checks {
                    if let Some(other) = &check.relative_to {
                        queue.push(other.clone());
                    }
                }
                loaded.insert(key(&file), scenarios.len());
                scenarios.push(sc);
            }
            Err(e) => {
                loaded.insert(key(&file), usize::MAX);
                errors.push(e);
            }
        }
    }
    if errors.is_empty() {
        Ok(scenarios)
    } else {
        Err(errors)
    }
}

/// A run's outcome: the trajectory, or the numerical failure that ended it.
pub type RunResult = Result<Trajectory, Box<SimError>>;

/// Simulate every scenario (scenarios without phases fly nothing), on up to `jobs` threads.
/// Each run is single-threaded and independent of the others, so the results do not depend
/// on `jobs`.
pub fn simulate_all(scenarios: &[Scenario], jobs: usize) -> Vec<RunResult> {
    on_threads(scenarios, jobs, sim::simulate)
        .into_iter()
        .map(|r| r.unwrap_or_else(|| Ok(Trajectory::default())))
        .collect()
}

/// `f` of every item, on up to `jobs` threads, each taking the next item not yet taken; the
/// results in the items' order, so they do not depend on `jobs` when `f` of one item does not
/// depend on the others. `None` where `f` panicked.
pub fn on_threads<T: Sync, R: Send>(
    items: &[T],
    jobs: usize,
    f: impl Fn(&T) -> R + Sync,
) -> Vec<Option<R>> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<R>>> = Mutex::new((0..items.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..jobs.clamp(1, items.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(item) = items.get(i) else { break };
                    let r = f(item);
                    if let Ok(mut all) = results.lock() {
                        all[i] = Some(r);
                    }
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Simulate every scenario on up to `jobs` threads and evaluate its checks.
pub fn run_all(scenarios: Vec<Scenario>, jobs: usize) -> Vec<Outcome> {
    let files: Vec<PathBuf> = scenarios.iter().map(|s| s.file.clone()).collect();
    run_files(scenarios, &files, jobs)
}

/// [`run_all`] for a run of `files`: the scenarios loaded only because a `relative_to`
/// check of one of `files` names them are flown (their trajectories are the checks' bases),
/// but their own checks are not evaluated; their outcomes are marked
/// [`Outcome::reference`].
pub fn run_files(scenarios: Vec<Scenario>, files: &[PathBuf], jobs: usize) -> Vec<Outcome> {
    let named: BTreeSet<PathBuf> = files.iter().map(|f| key(f)).collect();
    let reference: Vec<bool> = scenarios
        .iter()
        .map(|s| !named.contains(&key(&s.file)))
        .collect();
    let runs = simulate_all(&scenarios, jobs);
    let index: BTreeMap<PathBuf, usize> = scenarios
        .iter()
        .enumerate()
        .map(|(i, s)| (key(&s.file), i))
        .collect();
    let checks: Vec<Vec<CheckResult>> = scenarios
        .iter()
        .zip(&runs)
        .zip(&reference)
        .map(|((sc, run), &reference)| match run {
            _ if reference => Vec::new(),
            Ok(traj) => sc
                .checks
                .iter()
                .map(|c| {
                    let other = c.relative_to.as_ref().map(|p| {
                        index
                            .get(&key(p))
                            .map(|&j| &runs[j])
                            .ok_or_else(|| format!("{} was not run", p.display()))
                    });
                    match other {
                        None => validate::evaluate(c, sc, traj, None),
                        Some(Ok(Ok(base))) => validate::evaluate(c, sc, traj, Some(base)),
                        Some(Ok(Err(e))) => {
                            unrunnable(c, format!("the compared scenario failed: {}", e.reason))
                        }
                        Some(Err(e)) => unrunnable(c, e),
                    }
                })
                .collect(),
            Err(e) => sc
                .checks
                .iter()
                .map(|c| unrunnable(c, format!("the run failed: {}", e.reason)))
                .collect(),
        })
        .collect();
    // The runs move into their outcomes: a trajectory is not copied.
    scenarios
        .into_iter()
        .zip(runs)
        .zip(checks)
        .zip(reference)
        .map(|(((scenario, run), checks), reference)| Outcome {
            scenario,
            run,
            checks,
            reference,
        })
        .collect()
}

fn unrunnable(check: &validate::Check, note: String) -> CheckResult {
    CheckResult {
        check: check.clone(),
        computed_si: None,
        verdict: Verdict::Fail,
        note: Some(note),
    }
}
