//! Helpers shared by the flight tests: load a scenario, fly it, find an event.

use std::path::Path;
use wingrange::scenario::{Scenario, load, load_str};
use wingrange::sim::{Sample, Trajectory, simulate};

/// The scenario written inline in `yaml` (paths relative to `tests/`).
pub fn scenario(yaml: &str) -> Scenario {
    match load_str(Path::new("tests/inline.yaml"), yaml) {
        Ok(sc) => sc,
        Err(e) => panic!("{e}"),
    }
}

/// A bundled scenario file, relative to the crate root.
pub fn bundled(path: &str) -> Scenario {
    match load(Path::new(path)) {
        Ok(sc) => sc,
        Err(e) => panic!("{e}"),
    }
}

pub fn fly(sc: &Scenario) -> Trajectory {
    match simulate(sc) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    }
}

/// The first event named `name`.
pub fn event<'a>(t: &'a Trajectory, name: &'a str) -> &'a Sample {
    match t.events_named(name).next() {
        Some(e) => &e.sample,
        None => panic!("no event {name}"),
    }
}
