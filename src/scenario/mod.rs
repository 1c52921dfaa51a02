//! Scenario files: the YAML language, its loading, and its validation into a checked model.
//!
//! `raw` mirrors the file; `build` is the single step from raw file to [`Scenario`], which
//! collects every problem it finds; `yaml` reads a file with its errors' places and paths.

mod build;
mod checks;
mod diagnostic;
mod end_condition;
pub mod event_names;
mod guard;
mod model;
pub mod overrides;
pub mod raw;
pub mod read_once;
mod yaml;

pub use build::{
    DEFAULT_TIME_LIMIT_S, Edit, LoadOptions, load_program, load_vehicle, parse_reference,
};
pub use checks::{Check, CheckPoint, Measure, ModelAudit, Plot, QuantityName, Record, Tolerance};
pub use diagnostic::{Diagnostic, InputError};
pub use end_condition::{Direction, EndCondition, Watched};
pub use guard::{MAX_STEPS_LIMIT, MAX_STORED_STEPS};
pub use model::{
    GuidanceLaw, InitialState, Location, Method, Phase, PitchOver, Scenario, Schedule,
    ScheduleAxis, SolverSettings, Stage, TurnRate, Vehicle,
};
use std::path::Path;
pub use yaml::{parse_str, read_text, snippet};

/// Read, parse and validate the scenario at `file` (and the files it names), with included
/// files confined to the current directory.
pub fn load(file: &Path) -> Result<Scenario, InputError> {
    build::load(file).and_then(guarded).map_err(placed)
}

/// [`load`] with explicit options.
pub fn load_with(file: &Path, options: &LoadOptions) -> Result<Scenario, InputError> {
    build::load_with(file, options)
        .and_then(guarded)
        .map_err(placed)
}

/// [`load_with`], each file's text passed through `edit` before it is parsed (the study
/// module's overrides).
pub fn load_edited(
    file: &Path,
    options: &LoadOptions,
    edit: Edit<'_>,
) -> Result<Scenario, InputError> {
    build::load_edited(file, options, edit).and_then(guarded)
}

/// Parse and validate scenario `text` as if read from `file`.
pub fn load_str(file: &Path, text: &str) -> Result<Scenario, InputError> {
    build::load_str(file, text).and_then(guarded)
}

/// `sc` if it keeps the limits of [`guard`].
fn guarded(sc: Scenario) -> Result<Scenario, InputError> {
    guard::check(&sc).map(|()| sc)
}

/// `e` with each diagnostic that has no place ([`guard`] sees the built model, not the
/// file) placed at its field path in the file as written, with the line shown. Only for files
/// read unedited: an edited file's lines are not the ones on disk.
fn placed(mut e: InputError) -> InputError {
    for d in e.diagnostics.iter_mut().filter(|d| d.line == 0) {
        if let Some((file, line, column)) = overrides::place_of(&d.file, &d.path) {
            d.snippet = read_text(&file)
                .ok()
                .and_then(|text| snippet(&text, line, column));
            (d.file, d.line, d.column) = (file, line, column);
        }
    }
    e
}

/// JSON Schema of the scenario format, for editors.
pub fn json_schema() -> serde_json::Value {
    let schema = schemars::schema_for!(raw::ScenarioFile);
    serde_json::to_value(schema).unwrap_or(serde_json::Value::Null)
}
