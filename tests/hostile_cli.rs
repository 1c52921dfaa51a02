//! The command line against hostile surroundings: FIFOs, devices, symbolic-link loops, a
//! closed standard output, report folders that two scenarios or two runs would share, and runs
//! that cannot mean anything. Every child process runs under a timeout, so a hang fails the
//! test instead of stalling CI.

use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Longest any one command may take here.
const TIMEOUT: Duration = Duration::from_secs(60);

fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wingrange-hostile-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    dir
}

fn spawn(args: &[&str], stdout: Stdio) -> Child {
    Command::new(env!("CARGO_BIN_EXE_wingrange"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run wingrange: {e}"))
}

/// Wait for `child`, killing it and failing the test after [`TIMEOUT`].
fn finish(mut child: Child, what: &str) -> Output {
    let start = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(_)) => break,
            Ok(None) if start.elapsed() > TIMEOUT => {
                let _ = child.kill();
                let _ = child.wait();
                panic!("{what}: still running after {TIMEOUT:?}");
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => panic!("{what}: {e}"),
        }
    }
    child
        .wait_with_output()
        .unwrap_or_else(|e| panic!("{what}: {e}"))
}

fn wingrange(args: &[&str]) -> Output {
    finish(spawn(args, Stdio::piped()), &args.join(" "))
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn text(p: &Path) -> &str {
    p.to_str().unwrap_or_else(|| panic!("non-UTF-8 path {p:?}"))
}

/// A small self-contained scenario (inline vehicle and engine, vacuum): one phase to burnout
/// at 40 s and one check of it.
fn tiny(name: &str, phase: &str, checks: bool) -> String {
    let expect = if checks {
        "expect:\n  - { id: burnout-time, quantity: time, at: burnout, reference: 40 s, \
         tolerance: 1 %, source: \"t_p = 10500 / 262.5\" }\n"
    } else {
        ""
    };
    format!(
        "name: {name}\nvehicle:\n  name: tiny\n  body: {{ length: 35 ft, diameter: 2.5 ft }}\n  \
         mass: {{ payload: 500 lb, structure: 4000 lb, propellant: 10500 lb }}\n  \
         aerodynamics: {{ reference_area: 6.25 ft^2 }}\npropulsion:\n  name: p\n  segments:\n    \
         - {{ name: boost, burn_rate: 262.5 lb/s, thrust: {{ exhaust_velocity: 6440 ft/s }} }}\n\
         atmosphere: vacuum\nearth: {{ shape: flat, gravity: constant }}\nphases:\n  - name: '{phase}'\n    \
         guidance: vertical\n    until: [ burnout ]\n{expect}"
    )
}

fn write(path: &Path, body: &str) {
    if let Some(dir) = path.parent() {
        let _ = std::fs::create_dir_all(dir);
    }
    std::fs::write(path, body).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

#[test]
fn a_closed_stdout_is_a_quiet_end_and_every_report_is_written() {
    let reports = scratch("pipe");
    let args = [
        "run",
        "scenarios/thesis",
        "--reports",
        text(&reports),
        "--jobs",
        "1",
    ];
    let mut child = spawn(&args, Stdio::piped());
    let Some(stdout) = child.stdout.take() else {
        panic!("no stdout")
    };
    let mut first = String::new();
    let _ = BufReader::new(stdout).read_line(&mut first); // `| head -1`, then the pipe closes
    let out = finish(child, "run | head -1");
    assert!(!first.is_empty());
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{:?}: {}",
        out.status,
        stderr(&out)
    );
    assert!(!stderr(&out).contains("panicked"), "{}", stderr(&out));
    let scenarios = wingrange::suite::discover(Path::new("scenarios/thesis")).unwrap_or_default();
    assert!(scenarios.len() >= 5);
    let written = std::fs::read_dir(&reports)
        .into_iter()
        .flatten()
        .flatten()
        .filter(|e| e.path().join("summary.json").is_file())
        .count();
    assert_eq!(written, scenarios.len(), "not every report was written");
    let _ = std::fs::remove_dir_all(&reports);
}

#[test]
fn a_fifo_is_refused_at_once_and_skipped_by_discovery() {
    let dir = scratch("fifo");
    let fifo = dir.join("pipe.yaml");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("skipped: mkfifo is not available");
        return;
    }
    let reports = dir.join("r");
    for args in [
        vec!["check", text(&fifo)],
        vec!["run", text(&fifo), "--reports", text(&reports)],
    ] {
        let out = wingrange(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("is a FIFO"),
            "{args:?}: {}",
            stderr(&out)
        );
    }
    write(&dir.join("tiny.yaml"), &tiny("tiny", "boost", true));
    let out = wingrange(&["run", text(&dir), "--reports", text(&dir.join("r"))]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_device_is_refused_without_reading_it() {
    if !Path::new("/dev/zero").exists() {
        return;
    }
    for args in [
        vec!["check", "/dev/zero"],
        vec!["run", "/dev/zero", "--reports", "/nonexistent"],
        vec!["check", "/dev/stdin"],
    ] {
        let out = wingrange(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let message = stderr(&out);
        assert!(
            message.contains("is a device") || message.contains("is a FIFO"),
            "{args:?}: {message}"
        );
    }
}

#[cfg(unix)]
#[test]
fn a_symlink_loop_ends_and_links_out_of_the_tree_are_not_followed() {
    let dir = scratch("loop");
    let tree = dir.join("tree");
    write(&tree.join("tiny.yaml"), &tiny("tiny", "boost", true));
    let link = |target: &Path, name: &str| {
        std::os::unix::fs::symlink(target, tree.join(name)).unwrap_or_else(|e| panic!("{e}"));
    };
    link(Path::new("."), "a");
    link(Path::new("."), "b");
    write(
        &dir.join("outside/other.yaml"),
        &tiny("other", "boost", true),
    );
    link(&dir.join("outside"), "out");
    let out = wingrange(&["run", text(&tree), "--reports", text(&dir.join("r"))]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.ends_with("1 passed, 0 failed\n"), "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn two_scenarios_with_one_report_name_are_refused_naming_both() {
    let dir = scratch("dup");
    write(&dir.join("one/same.yaml"), &tiny("same", "boost", true));
    write(&dir.join("two/same.yaml"), &tiny("same", "boost", true));
    let out = wingrange(&["run", text(&dir), "--reports", text(&dir.join("r"))]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let message = stderr(&out);
    for file in ["one/same.yaml", "two/same.yaml"] {
        assert!(message.contains(file), "{message}");
    }
    assert!(!dir.join("r/same").exists(), "a report was written");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_run_with_nothing_to_judge_is_an_error_naming_what_was_searched() {
    let dir = scratch("empty");
    let out = wingrange(&["run", text(&dir), "--reports", text(&dir.join("r"))]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("no scenario file"),
        "{}",
        stderr(&out)
    );
    assert!(stderr(&out).contains(text(&dir)), "{}", stderr(&out));
    write(
        &dir.join("unchecked.yaml"),
        &tiny("unchecked", "boost", false),
    );
    let out = wingrange(&["run", text(&dir), "--reports", text(&dir.join("r"))]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("no check in"), "{}", stderr(&out));
    assert!(stderr(&out).contains("unchecked.yaml"), "{}", stderr(&out));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_report_folder_always_describes_the_latest_run() {
    let dir = scratch("stale");
    let file = dir.join("s.yaml");
    let reports = dir.join("r");
    write(&file, &tiny("s", "boost", true));
    // Not wingrange's: stays, whatever its name says.
    write(&reports.join(".notes.tmp-1"), "mine");
    let out = wingrange(&["run", text(&file), "--reports", text(&reports)]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let summary = |name: &str| std::fs::read_to_string(reports.join("s").join(name));
    assert!(summary("summary.json").is_ok_and(|s| s.contains("\"status\": \"completed\"")));
    assert!(summary("trajectory.csv").is_ok());
    // The same scenario, now failing in flight: a 1 s guard on a 40 s burn.
    let failing = tiny("s", "boost", true).replace(
        "until: [ burnout ]",
        "until: [ burnout ]\n    time_limit: 1 s",
    );
    write(&file, &failing);
    let out = wingrange(&["run", text(&file), "--reports", text(&reports)]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let json = summary("summary.json").unwrap_or_default();
    assert!(json.contains("\"status\": \"failed\""), "{json}");
    assert!(!json.contains("\"verdict\": \"pass\""), "{json}");
    // The failed run's own trajectory, up to the failure at 1 s, not the previous one.
    let csv = summary("trajectory.csv").unwrap_or_default();
    let last_time =
        (csv.lines().skip(1).last()).and_then(|row| row.split(',').next()?.parse::<f64>().ok());
    assert!(
        csv.lines().count() > 2 && last_time.is_some_and(|t| t <= 1.0 + 1e-9),
        "not the failed run's trajectory up to 1 s (last time {last_time:?}):\n{csv}"
    );
    assert!(
        reports.join(".notes.tmp-1").is_file(),
        "a file wingrange did not write was removed"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_second_run_into_one_reports_folder_is_refused_with_a_clear_message() {
    let dir = scratch("lock");
    let file = dir.join("s.yaml");
    write(&file, &tiny("s", "boost", true));
    let reports = dir.join("r");
    let held = wingrange::report::lock_reports(&reports);
    assert!(held.is_ok(), "{held:?}");
    let out = wingrange(&["run", text(&file), "--reports", text(&reports)]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("another wingrange run"),
        "{}",
        stderr(&out)
    );
    drop(held);
    let out = wingrange(&["run", text(&file), "--reports", text(&reports)]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn scenario_text_in_trajectory_csv_is_quoted() {
    let dir = scratch("csv");
    let file = dir.join("s.yaml");
    write(&file, &tiny("s", "boost, the \"first\" one", true));
    let out = wingrange(&["run", text(&file), "--reports", text(&dir.join("r"))]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let mut csv_text = String::new();
    let opened = std::fs::File::open(dir.join("r/s/trajectory.csv"))
        .and_then(|mut f| f.read_to_string(&mut csv_text));
    assert!(opened.is_ok(), "{opened:?}");
    let mut reader = csv::Reader::from_reader(csv_text.as_bytes());
    let columns = reader.headers().map(|h| h.len()).unwrap_or(0);
    assert_eq!(columns, wingrange::report::csv::COLUMNS.len());
    let rows: Vec<csv::StringRecord> = reader.records().flatten().collect();
    assert!(rows.len() > 2);
    for row in &rows {
        assert_eq!(row.len(), columns, "{row:?}");
        assert_eq!(row.get(columns - 1), Some("boost, the \"first\" one"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_reports_folder_that_cannot_be_made_is_named_and_fails_the_run() {
    let dir = scratch("unwritable");
    let file = dir.join("s.yaml");
    write(&file, &tiny("s", "boost", true));
    let blocker = dir.join("a-file");
    write(&blocker, "not a folder");
    let reports = blocker.join("reports");
    let out = wingrange(&["run", text(&file), "--reports", text(&reports)]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains(text(&reports)), "{}", stderr(&out));
    assert!(!stderr(&out).contains("os error"), "{}", stderr(&out));
    let _ = std::fs::remove_dir_all(&dir);
}
