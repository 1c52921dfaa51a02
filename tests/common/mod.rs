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

/// Panics unless the flight took more than 50 accepted steps and rejected at most one step in
/// ten accepted (over all its phases).
pub fn assert_few_rejected_steps(t: &Trajectory) {
    let (accepted, rejected) = t.phases.iter().fold((0, 0), |(a, r), p| {
        (a + p.stats.accepted_steps, r + p.stats.rejected_steps)
    });
    assert!(accepted > 50, "{accepted}");
    assert!(
        10 * rejected <= accepted,
        "{rejected} rejected for {accepted}"
    );
}
