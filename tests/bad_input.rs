//! The bad-input corpus: every file in `tests/bad-scenarios/` holds one kind of mistake (its
//! first line says which). Each must be refused by `wingrange::scenario::load`, and the error
//! text is snapshotted (`snapshots/bad_input__<file-stem>.snap`) so a change in any message is
//! seen and reviewed. `tests/bad-scenarios/includes/` holds the vehicle and propulsion files
//! the scenarios include; it is not part of the corpus.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

/// The corpus, relative to the crate root (cargo runs tests there), so printed paths are
/// relative and the snapshots are the same on every machine.
const CORPUS: &str = "tests/bad-scenarios";

/// Files whose problem has no place in the file, so their diagnostics need not carry a
/// line:column.
const NO_PLACE: &[&str] = &[
    "empty-file",
    "propellant-without-propulsion-on-the-pad",
    "step-budget-1000-phases",
];

/// Files the loader is known to report without a line:column although the problem has a
/// place in the file (the diagnostic prints `:0:0:`). Loader defects, kept here so that the
/// list is visible and shrinks when they are fixed: a file listed here that gains a place
/// fails the test until it is removed from the list. (The refusals of `scenario::guard`,
/// which sees the built model, are placed at their field path in the file as written.)
const KNOWN_UNPLACED: &[&str] = &[];

/// Bad files the loader is known to accept (a loader defect each). Their snapshot records
/// the acceptance; a file listed here that becomes refused fails the test until it is
/// removed from the list.
const KNOWN_ACCEPTED: &[&str] = &[];

/// Files with several independent problems, and how many diagnostics each must report (the
/// loader collects every semantic problem instead of stopping at the first).
const DIAGNOSTIC_COUNTS: &[(&str, usize)] = &[
    ("audit-needs-what-the-vehicle-lacks", 4),
    ("included-files-each-with-errors", 5),
    ("included-vehicle-with-type-errors", 3),
    ("list-map-unknown-key-and-unit", 3),
    ("several-semantic-problems", 5),
    ("several-unit-errors", 4),
    ("three-unknown-keys", 3),
];

/// The corpus files, sorted, outside `includes/`.
fn corpus() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(CORPUS)
        .unwrap_or_else(|e| panic!("cannot read {CORPUS}: {e}"))
        .map(|entry| entry.map(|e| e.path()))
        .collect::<Result<_, _>>()
        .unwrap_or_else(|e| panic!("cannot list {CORPUS}: {e}"));
    files.retain(|p| p.is_file() && p.extension().is_some_and(|e| e == "yaml"));
    files.sort();
    files
}

/// True when `text` holds `:<line>:<column>:` with both numbers at least 1.
fn has_place(text: &str) -> bool {
    let bytes = text.as_bytes();
    let digits_at = |mut k: usize| -> Option<usize> {
        let start = k;
        while k < bytes.len() && bytes[k].is_ascii_digit() {
            k += 1;
        }
        let nonzero = bytes[start..k].iter().any(|&b| b != b'0');
        (k > start && nonzero).then_some(k)
    };
    (0..bytes.len()).any(|k| {
        bytes[k] == b':'
            && digits_at(k + 1)
                .filter(|&j| bytes.get(j) == Some(&b':'))
                .and_then(|j| digits_at(j + 1))
                .is_some_and(|j| bytes.get(j) == Some(&b':'))
    })
}

/// The message text of a caught panic.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "(no message)".to_string())
}

/// Load `path` and judge the outcome: the text to snapshot, and the problems found.
fn examine(path: &Path, stem: &str) -> (String, Vec<String>) {
    let mut problems = Vec::new();
    let outcome = catch_unwind(AssertUnwindSafe(|| wingrange::scenario::load(path)));
    let text = match outcome {
        Err(payload) => {
            problems.push(format!("the loader panicked: {}", panic_text(&*payload)));
            return (String::new(), problems);
        }
        Ok(Ok(_)) => {
            if !KNOWN_ACCEPTED.contains(&stem) {
                problems.push("was accepted (load returned Ok)".to_string());
            }
            "ACCEPTED: load returned Ok, no diagnostic".to_string()
        }
        Ok(Err(e)) => {
            if KNOWN_ACCEPTED.contains(&stem) {
                problems.push("is now refused: remove it from KNOWN_ACCEPTED".to_string());
            }
            e.to_string()
        }
    };
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/");
    let text = text.replace(root, "");
    if text.starts_with("ACCEPTED") {
        return (text, problems);
    }
    let placed = has_place(&text);
    if KNOWN_UNPLACED.contains(&stem) {
        if placed {
            problems.push("has a line:column now: remove it from KNOWN_UNPLACED".to_string());
        }
    } else if !NO_PLACE.contains(&stem) && !placed {
        problems.push(format!("no line:column in the error text:\n{text}"));
    }
    if let Some(&(_, want)) = DIAGNOSTIC_COUNTS.iter().find(|(s, _)| *s == stem) {
        let found = text.lines().filter(|l| l.starts_with("error: ")).count();
        if found != want {
            problems.push(format!(
                "{found} diagnostic(s) reported, expected all {want}"
            ));
        }
    }
    (text, problems)
}

#[test]
fn every_bad_scenario_is_refused_with_a_clear_message() {
    let files = corpus();
    assert!(files.len() >= 20, "only {} files in {CORPUS}", files.len());
    let mut failures = Vec::new();
    for path in &files {
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let (text, problems) = examine(path, &stem);
        for p in problems {
            failures.push(format!("{}: {p}", path.display()));
        }
        if text.is_empty() {
            continue;
        }
        let mut settings = insta::Settings::clone_current();
        settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
        settings.set_prepend_module_to_snapshot(false);
        settings.set_description(format!("{CORPUS}/{stem}.yaml"));
        let snapshot = catch_unwind(AssertUnwindSafe(|| {
            settings.bind(|| insta::assert_snapshot!(format!("bad_input__{stem}"), text));
        }));
        if let Err(payload) = snapshot {
            failures.push(format!(
                "{}: snapshot mismatch: {}",
                path.display(),
                panic_text(&*payload)
            ));
        }
    }
    let counted: Vec<&str> = DIAGNOSTIC_COUNTS.iter().map(|c| c.0).collect();
    for list in [NO_PLACE, KNOWN_UNPLACED, KNOWN_ACCEPTED, &counted] {
        for stem in list {
            if !files
                .iter()
                .any(|f| f.file_stem().is_some_and(|s| s == *stem))
            {
                failures.push(format!(
                    "{stem} is listed but {CORPUS}/{stem}.yaml does not exist"
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} problem(s) in the bad-input corpus:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
