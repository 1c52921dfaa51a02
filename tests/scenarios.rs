//! Every bundled scenario, run and pinned: regression snapshots of events, phases and check
//! verdicts (floats to 6 significant digits, so the snapshots hold across platforms).

use std::fmt::Write;
use std::path::Path;
use wingrange::report::csv::{COLUMNS, values};
use wingrange::scenario::Scenario;
use wingrange::scenario::event_names::predicted_event_names;
use wingrange::sim::Trajectory;
use wingrange::suite;
use wingrange::units::significant;
use wingrange::validate::Verdict;

/// Significant digits kept in snapshots.
const DIGITS: usize = 6;

/// Values below this magnitude (SI) are round-off around a zero (speed at apogee, altitude at
/// impact) and print as 0, so that the snapshots do not pin noise.
const NOISE_FLOOR: f64 = 1e-6;

fn pinned(v: f64) -> String {
    if v.abs() < NOISE_FLOOR {
        "0".into()
    } else {
        significant(v, DIGITS)
    }
}

fn snapshot_settings() -> insta::Settings {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
    settings.set_prepend_module_to_snapshot(false);
    settings
}

/// One definition of event names: every name and alias a run records is one the loader
/// predicts, so a check's `at:` can name every event that happens (and the loader refuses
/// only names that cannot). A bare name that several phases can record is predicted as
/// ambiguous (an `at:` must then name the phase).
fn every_recorded_name_is_predicted(sc: &Scenario, traj: &Trajectory) {
    let predicted = predicted_event_names(&sc.phases, Some(&sc.program), &sc.initial);
    for e in &traj.events {
        for name in std::iter::once(&e.name).chain(&e.aliases) {
            assert!(
                predicted.known.contains(name) || predicted.ambiguous.contains_key(name),
                "{}: the run records `{name}` but the loader does not predict it (known: {:?})",
                sc.name,
                predicted.known
            );
        }
    }
}

#[test]
fn every_bundled_scenario_runs_and_matches_its_snapshot() {
    let files = suite::discover(Path::new("scenarios")).expect("scenarios/ is readable");
    assert!(
        files.len() >= 5,
        "expected the thesis scenarios, found {files:?}"
    );
    let scenarios = match suite::load_all(
        &files,
        &wingrange::scenario::LoadOptions::confined_to_current_dir(),
    ) {
        Ok(s) => s,
        Err(errors) => panic!(
            "{}",
            errors
                .iter()
                .map(|e| e.to_string())
                .collect::<Vec<_>>()
                .join("\n")
        ),
    };
    for outcome in suite::run_all(scenarios, 2) {
        let sc = &outcome.scenario;
        let traj = match &outcome.run {
            Ok(t) => t,
            Err(e) => panic!("{e}"),
        };
        every_recorded_name_is_predicted(sc, traj);
        let mut text = String::new();
        let _ = writeln!(text, "events:");
        for e in &traj.events {
            let _ = write!(
                text,
                "  {} [{}] in {}:",
                e.name,
                e.aliases.join(", "),
                e.phase
            );
            for (name, v) in COLUMNS.iter().zip(values(&e.sample)) {
                let _ = write!(text, " {name}={}", pinned(v));
            }
            text.push('\n');
        }
        let _ = writeln!(text, "phases:");
        for p in &traj.phases {
            let _ = writeln!(
                text,
                "  {} ({}): {} s -> {} s, ended by {}",
                p.name,
                p.guidance,
                significant(p.start_s, DIGITS),
                significant(p.end_s, DIGITS),
                p.end_reason.name()
            );
        }
        let _ = writeln!(text, "checks:");
        for r in &outcome.checks {
            let c = &r.check;
            let computed = r
                .computed_si
                .map_or("n/a".into(), |v| significant(v / c.unit_factor, DIGITS));
            let _ = writeln!(
                text,
                "  {}: {} (reference {} {}, computed {computed})",
                c.id,
                r.verdict.label(),
                significant(c.reference_si / c.unit_factor, DIGITS),
                c.unit
            );
            if c.id.starts_with("closed-form") {
                assert_eq!(
                    r.verdict,
                    Verdict::Pass,
                    "{}: {} is a check against an exact solution",
                    sc.name,
                    c.id
                );
            }
        }
        for w in &traj.warnings {
            let _ = writeln!(text, "warning: {w}");
        }
        snapshot_settings()
            .bind(|| insta::assert_snapshot!(format!("scenario__{}", sc.name), text));
    }
}
