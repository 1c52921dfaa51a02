//! One step from raw file to checked model: every semantic rule, every problem collected.
//! One file per section of the scenario: `vehicle`, `propulsion`, `environment`, `phases`,
//! `checks`.

mod audits;
mod checks;
pub use checks::parse_reference;
mod environment;
mod guidance;
mod phases;
mod plots;
mod propulsion;
mod staging;
mod vehicle;

use super::diagnostic::{Collector, Diagnostic, InputError};
use super::event_names::predicted_event_names;
use super::model::{Scenario, Vehicle};
use super::raw::{self, IncludeOr};
use super::read_once::{self, ReadOnce, Source};
use super::yaml;
use crate::propulsion::ThrustProgram;
use crate::units::{self};
use audits::AuditScope;
use checks::{build_checks, build_records};
use environment::{build_earth, build_initial, build_solver};
use phases::{PhaseContext, build_phases};
use plots::build_plots;
use propulsion::build_program;
use serde_saphyr::{Location, Spanned};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use vehicle::build_vehicle;

/// Default guard on a phase's duration, s.
pub const DEFAULT_TIME_LIMIT_S: f64 = 20_000.0;

/// Where the files a scenario names may come from.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// Included files (vehicles, propulsion, `relative_to` scenarios) must resolve, after
    /// symbolic links, inside this folder; `None` allows any path.
    pub tree: Option<PathBuf>,
    /// Read each file once and keep its text (a study's members share their inputs);
    /// `None` reads the disk every time.
    pub read_once: Option<Arc<ReadOnce>>,
}

impl LoadOptions {
    /// Confine included files to the current directory (the command line's default).
    pub fn confined_to_current_dir() -> Self {
        LoadOptions {
            tree: std::env::current_dir()
                .ok()
                .and_then(|d| d.canonicalize().ok()),
            read_once: None,
        }
    }

    /// These options, reading each file once from now on (a fresh cache).
    pub fn reading_once(&self) -> Self {
        LoadOptions {
            read_once: Some(Arc::default()),
            ..self.clone()
        }
    }

    /// `file` as these options read it: from the cache, or from disk.
    pub fn source(&self, file: &Path) -> Arc<Source> {
        match &self.read_once {
            Some(files) => files.source(file),
            None => Arc::new(Source::read(file)),
        }
    }

    /// The text of `file`, as [`Self::source`] gives it.
    pub fn read_text(&self, file: &Path) -> Result<String, InputError> {
        read_once::text_of(self.read_once.as_deref(), file)
    }
}

/// Read, parse and validate the scenario at `file` (and the files it names), with included
/// files confined to the current directory.
pub fn load(file: &Path) -> Result<Scenario, InputError> {
    load_with(file, &LoadOptions::confined_to_current_dir())
}

/// [`load`] with explicit options.
pub fn load_with(file: &Path, options: &LoadOptions) -> Result<Scenario, InputError> {
    load_edited(file, options, &unedited)
}

/// A hook between reading an input file and parsing it: given the file's path (as the
/// loader resolved it) and its text, the text to parse. The study module's overrides
/// (`--set`, study members) use it; the loader validates the result like any file.
pub type Edit<'a> = &'a (dyn Fn(&Path, String) -> Result<String, InputError> + Sync);

/// The edit that changes nothing.
pub(super) fn unedited(_: &Path, text: String) -> Result<String, InputError> {
    Ok(text)
}

/// [`load_with`], with every file's text (the scenario's and its included vehicle and
/// propulsion files') passed through `edit` before it is parsed.
pub fn load_edited(
    file: &Path,
    options: &LoadOptions,
    edit: Edit<'_>,
) -> Result<Scenario, InputError> {
    let text = edit(file, options.read_text(file)?)?;
    parse_and_build(file, &text, options, edit)
}

/// Parse scenario `text` (of `file`) and build it. When the scenario has type errors that
/// the reading got past, its included files are still read and checked, so their problems
/// are reported with the scenario's. The scenario's own semantic problems are reported with
/// them only when its only errors were keys no file has (set aside, the file means what it
/// says); after any other error they would be judged on the placeholders the reading put in,
/// not on the file as written, and are found once its type errors are fixed.
fn parse_and_build(
    file: &Path,
    text: &str,
    options: &LoadOptions,
    edit: Edit<'_>,
) -> Result<Scenario, InputError> {
    let collected = yaml::parse_collected::<raw::ScenarioFile>(file, text)?;
    let mut diagnostics = collected.diagnostics;
    let Some(raw) = collected.value else {
        return Err(InputError { diagnostics });
    };
    if diagnostics.is_empty() {
        return build(file, raw, options, edit);
    }
    let own = collected.meaning_kept;
    if let Err(e) = build(file, raw, options, edit) {
        diagnostics.extend(e.diagnostics.into_iter().filter(|d| own || d.file != file));
    }
    diagnostics.sort_by_key(|d| d.file != file);
    Err(InputError { diagnostics })
}

/// Read and validate a vehicle file on its own.
pub fn load_vehicle(file: &Path) -> Result<Vehicle, InputError> {
    let raw: raw::VehicleFile = yaml::read_file(file)?;
    build_vehicle(file, String::new(), raw)
}

/// Read and validate a propulsion file on its own (the last segment, if open-ended, burns
/// `propellant_kg`).
pub fn load_program(file: &Path, propellant_kg: Option<f64>) -> Result<ThrustProgram, InputError> {
    let raw: raw::PropulsionFile = yaml::read_file(file)?;
    build_program(file, String::new(), raw, propellant_kg)
}

/// Parse and validate scenario `text` as if read from `file` (files it names are resolved
/// relative to `file`'s folder).
pub fn load_str(file: &Path, text: &str) -> Result<Scenario, InputError> {
    parse_and_build(
        file,
        text,
        &LoadOptions::confined_to_current_dir(),
        &unedited,
    )
}

/// The folder `file`'s includes must stay in: the options' tree (the folder wingrange runs
/// in), or, for a scenario file outside it (`wingrange check ../x.yaml`), the scenario file's
/// own folder, so that a file's includes beside or below it resolve wherever it is run from.
fn tree_for(file: &Path, options: &LoadOptions) -> Option<PathBuf> {
    let tree = options.tree.clone()?;
    let folder = file
        .canonicalize()
        .ok()
        .and_then(|f| f.parent().map(Path::to_path_buf));
    match folder {
        Some(folder) if !folder.starts_with(&tree) => Some(folder),
        _ => Some(tree),
    }
}

/// A file named by `name` (relative to the directory of `from`), with a diagnostic if absent.
fn resolve(
    c: &mut Collector,
    from: &Path,
    name: &str,
    at: Location,
    path: &str,
) -> Option<PathBuf> {
    let dir = from.parent().unwrap_or(Path::new("."));
    let target = dir.join(name);
    if let Some(real) = read_once::real_file(c.read_once.as_deref(), &target) {
        if let Some(tree) = &c.tree
            && !real.starts_with(tree)
        {
            c.error(
                Some(at),
                path,
                format!(
                    "'{}' is outside the scenario tree {} (the folder wingrange runs in, \
                     or the scenario file's own folder when it lies outside that): \
                     included files must stay inside it unless you pass \
                     --allow-outside-tree",
                    real.display(),
                    tree.display()
                ),
            );
            return None;
        }
        Some(target)
    } else {
        c.error(
            Some(at),
            path,
            format!(
                "file '{}' does not exist (resolved from the folder of {}){}",
                target.display(),
                from.display(),
                near_file(&target)
            ),
        );
        None
    }
}

/// `; did you mean '<file>'?` for the files beside `target` whose name is at most two edits
/// from its name (a typo in an include), or nothing.
fn near_file(target: &Path) -> String {
    let (Some(dir), Some(name)) = (target.parent(), target.file_name()) else {
        return String::new();
    };
    let name = name.to_string_lossy();
    let Ok(entries) = std::fs::read_dir(if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    }) else {
        return String::new();
    };
    let mut near: Vec<String> = entries
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|other| crate::text::edit_distance(other, &name) <= 2)
        .collect();
    near.sort();
    match near.first() {
        Some(other) => format!("; did you mean '{}'?", dir.join(other).display()),
        None => String::new(),
    }
}

/// A file's value as included: the value, the file it was read from, and the problems its
/// reading got past (a key no file has, set aside: the value means what the file says).
struct Included<T> {
    value: T,
    file: PathBuf,
    found: Vec<Diagnostic>,
}

/// The inline value, or the parsed contents of the named file.
fn include<T: serde::de::DeserializeOwned>(
    c: &mut Collector,
    from: &Path,
    field: Spanned<IncludeOr<T>>,
    path: &str,
    edit: Edit<'_>,
) -> Result<Option<Included<T>>, InputError> {
    let name = match field.value {
        IncludeOr::Inline(value) => {
            let file = from.to_path_buf();
            let found = Vec::new();
            return Ok(Some(Included { value, file, found }));
        }
        IncludeOr::File(name) => name,
    };
    let Some(target) = resolve(c, from, &name, field.referenced, path) else {
        return Ok(None);
    };
    let text = edit(&target, c.read_text(&target)?)?;
    let at = (from, field.referenced);
    let collected =
        yaml::parse_collected::<T>(&target, &text).map_err(|e| included_as(e, path, at, &text))?;
    let found = collected.diagnostics;
    match collected.value {
        Some(value) if found.is_empty() || collected.meaning_kept => {
            let found = included_as(InputError { diagnostics: found }, path, at, &text);
            let found = found.diagnostics;
            Ok(Some(Included {
                value,
                file: target,
                found,
            }))
        }
        _ => Err(included_as(
            InputError { diagnostics: found },
            path,
            at,
            &text,
        )),
    }
}

/// `e`, the errors of a file included as the scenario's `role` (`vehicle`, `propulsion`)
/// by the file `from` at `at`, each naming that file and role, and the kind of wingrange
/// file it is when it reads as another (a propulsion file named as the vehicle).
fn included_as(
    mut e: InputError,
    role: &str,
    (from, at): (&Path, Location),
    text: &str,
) -> InputError {
    // Nothing to annotate: the file is not read again as the other kinds.
    if e.diagnostics.is_empty() {
        return e;
    }
    let reads_as = |kind: &str| {
        let here = Path::new("included");
        match kind {
            "vehicle" => yaml::parse_str::<raw::VehicleFile>(here, text).is_ok(),
            "propulsion" => yaml::parse_str::<raw::PropulsionFile>(here, text).is_ok(),
            _ => yaml::parse_str::<raw::ScenarioFile>(here, text).is_ok(),
        }
    };
    let other = ["vehicle", "propulsion", "scenario"]
        .into_iter()
        .find(|kind| *kind != role && reads_as(kind))
        .map(|kind| format!("; it reads as a {kind} file, not a {role} file"))
        .unwrap_or_default();
    for d in &mut e.diagnostics {
        d.message.push_str(&format!(
            " (this file is the `{role}` that {}:{}:{} includes{other})",
            from.display(),
            at.line(),
            at.column()
        ));
    }
    e
}

/// The built part of an included file, or `None` with its diagnostics moved to `errors`.
fn kept<T>(built: Result<Option<T>, InputError>, errors: &mut Vec<Diagnostic>) -> Option<T> {
    built.unwrap_or_else(|e| {
        errors.extend(e.diagnostics);
        None
    })
}

/// The scenario's vehicle, inline or from the file it names.
fn included_vehicle(
    c: &mut Collector,
    file: &Path,
    field: Spanned<IncludeOr<raw::VehicleFile>>,
    edit: Edit<'_>,
    errors: &mut Vec<Diagnostic>,
) -> Option<Vehicle> {
    let included = kept(include(c, file, field, "vehicle", edit), errors)?;
    errors.extend(included.found);
    let vfile = included.file;
    let built = build_vehicle(&vfile, prefix_for(file, &vfile, "vehicle"), included.value);
    kept(built.map(Some), errors)
}

/// The scenario's thrust program, inline or from the file it names; no `propulsion:` is a
/// program without segments. `propellant_kg` is the vehicle's, when it was built.
fn included_program(
    c: &mut Collector,
    file: &Path,
    field: Option<Spanned<IncludeOr<raw::PropulsionFile>>>,
    propellant_kg: Option<f64>,
    edit: Edit<'_>,
    errors: &mut Vec<Diagnostic>,
) -> Option<ThrustProgram> {
    let Some(field) = field else {
        return Some(ThrustProgram {
            name: "no engine".into(),
            segments: vec![],
        });
    };
    let included = kept(include(c, file, field, "propulsion", edit), errors)?;
    errors.extend(included.found);
    let pfile = included.file;
    let prefix = prefix_for(file, &pfile, "propulsion");
    let built = build_program(&pfile, prefix, included.value, propellant_kg);
    kept(built.map(Some), errors)
}

/// The scenario's name (its report folder's): as written, else the file's stem; refused
/// unless it is letters, digits, '-', '_' and '.', not starting with '.'.
fn scenario_name(c: &mut Collector, written: Option<Spanned<String>>, file: &Path) -> String {
    let at = written.as_ref().map(|n| n.referenced);
    let name = written.map(|n| n.value).unwrap_or_else(|| {
        file.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into())
    });
    if !crate::text::is_folder_name(&name) {
        c.error(
            at,
            "name",
            format!("'{name}' cannot name a report folder: use letters, digits, '-', '_', '.'"),
        );
    }
    name
}

/// The CSV's output interval, s, if the scenario sets one.
fn output_interval(c: &mut Collector, output: Option<&Spanned<raw::OutputFile>>) -> Option<f64> {
    output.map(|o| {
        positive(c, &o.value.interval, Some(o.referenced), "output.interval");
        o.value.interval.si
    })
}

fn build(
    file: &Path,
    raw: raw::ScenarioFile,
    options: &LoadOptions,
    edit: Edit<'_>,
) -> Result<Scenario, InputError> {
    let mut c = Collector::new(file);
    c.tree = tree_for(file, options);
    c.read_once = options.read_once.clone();
    let mut errors = Vec::new();
    let vehicle = included_vehicle(&mut c, file, raw.vehicle, edit, &mut errors);
    let propellant_kg = vehicle.as_ref().map(|v| v.propellant_kg);
    let program = included_program(
        &mut c,
        file,
        raw.propulsion,
        propellant_kg,
        edit,
        &mut errors,
    );
    let atmosphere = raw.atmosphere.model();
    let earth = build_earth(&mut c, raw.earth.as_ref());
    let solver = build_solver(&mut c, raw.solver.as_ref());
    let initial = build_initial(&mut c, raw.initial.as_ref());
    let context = PhaseContext {
        trajectory_checks: !raw.expect.is_empty(),
        atmosphere,
        vehicle: vehicle.as_ref(),
        program: program.as_ref(),
    };
    let phases = build_phases(&mut c, raw.phases, context);
    let name = scenario_name(&mut c, raw.name, file);
    let event_names = predicted_event_names(&phases, program.as_ref(), &initial);
    let scope = AuditScope {
        vehicle: vehicle.as_ref(),
        program: program.as_ref(),
        atmosphere,
    };
    let checks = build_checks(&mut c, raw.expect, raw.audit, &event_names, &scope);
    let records = build_records(&mut c, raw.record, &event_names);
    let plots = build_plots(&mut c, raw.plots);
    let output_interval_s = output_interval(&mut c, raw.output.as_ref());
    errors.extend(std::mem::take(&mut c.found));
    match (vehicle, program) {
        (Some(vehicle), Some(program)) if errors.is_empty() => Ok(Scenario {
            name,
            description: raw.description.unwrap_or_default(),
            file: file.to_path_buf(),
            vehicle,
            program,
            atmosphere,
            earth,
            solver,
            initial,
            phases,
            checks,
            records,
            plots,
            output_interval_s,
        }),
        _ => Err(InputError {
            diagnostics: errors,
        }),
    }
}

/// A number to check, with the text to show it by (a quantity in the unit it was written in).
trait Shown {
    fn si(&self) -> f64;
    fn shown(&self) -> String;
}

impl Shown for f64 {
    fn si(&self) -> f64 {
        *self
    }
    fn shown(&self) -> String {
        self.to_string()
    }
}

impl<K: units::Kind> Shown for &units::Quantity<K> {
    fn si(&self) -> f64 {
        self.si
    }
    fn shown(&self) -> String {
        format!("'{self}'")
    }
}

/// Require `value > 0`.
fn positive(c: &mut Collector, value: impl Shown, at: Option<Location>, path: &str) {
    let ok = value.si() > 0.0;
    if !ok {
        c.error(at, path, format!("must be positive, got {}", value.shown()));
    }
}

/// Require `value >= 0`.
fn non_negative(c: &mut Collector, value: impl Shown, at: Option<Location>, path: &str) {
    let ok = value.si() >= 0.0;
    if !ok {
        c.error(
            at,
            path,
            format!("must be zero or positive, got {}", value.shown()),
        );
    }
}

/// `vehicle.` when the vehicle is written inline in `scenario`, nothing in its own file.
fn prefix_for(scenario: &Path, file: &Path, field: &str) -> String {
    if scenario == file {
        format!("{field}.")
    } else {
        String::new()
    }
}
