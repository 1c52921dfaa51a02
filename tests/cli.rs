//! The command line: exit codes, the closing line, determinism of the written reports.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn wingrange(args: &[&str]) -> Output {
    match Command::new(env!("CARGO_BIN_EXE_wingrange"))
        .args(args)
        .output()
    {
        Ok(o) => o,
        Err(e) => panic!("cannot run wingrange: {e}"),
    }
}

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wingrange-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn closing_counts(stdout: &str) -> (usize, usize) {
    let last = stdout.lines().last().unwrap_or("");
    let words: Vec<&str> = last.split([' ', ',']).filter(|w| !w.is_empty()).collect();
    assert!(
        matches!(
            words.as_slice(),
            [_, "passed", _, "failed"] | [_, "passed", _, "failed", _, "errata"]
        ),
        "closing line is '{last}'"
    );
    (words[0].parse().unwrap_or(0), words[2].parse().unwrap_or(0))
}

#[test]
fn run_prints_a_line_per_check_and_the_closing_tally_with_a_matching_exit_code() {
    let reports = temp_dir("run");
    let out = wingrange(&[
        "run",
        "scenarios",
        "--reports",
        reports.to_str().unwrap_or(""),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let (passed, failed) = closing_counts(&stdout);
    let check_lines = stdout.lines().count() - 1;
    assert!(check_lines >= passed + failed);
    assert_eq!(
        out.status.code(),
        Some(if failed > 0 { 1 } else { 0 }),
        "{stdout}"
    );
    for name in ["vacuum-vertical", "vertical-a-case-i"] {
        assert!(reports.join(name).join("trajectory.csv").is_file());
        assert!(reports.join(name).join("summary.json").is_file());
    }
    let _ = std::fs::remove_dir_all(&reports);
}

#[test]
fn reports_are_byte_identical_across_runs() {
    let (a, b) = (temp_dir("det-a"), temp_dir("det-b"));
    for dir in [&a, &b] {
        wingrange(&[
            "run",
            "scenarios/thesis",
            "--reports",
            dir.to_str().unwrap_or(""),
        ]);
    }
    let files = |d: &Path| -> Vec<(PathBuf, Vec<u8>)> {
        let mut out = vec![];
        for entry in std::fs::read_dir(d).into_iter().flatten().flatten() {
            for f in std::fs::read_dir(entry.path())
                .into_iter()
                .flatten()
                .flatten()
            {
                let rel = f
                    .path()
                    .strip_prefix(d)
                    .map(Path::to_path_buf)
                    .unwrap_or_default();
                out.push((rel, std::fs::read(f.path()).unwrap_or_default()));
            }
        }
        out.sort();
        out
    };
    let (fa, fb) = (files(&a), files(&b));
    assert!(!fa.is_empty());
    assert!(fa == fb, "the two runs wrote different reports");
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn bad_input_exits_with_code_2_and_says_where() {
    let out = wingrange(&["check", "tests/bad-scenarios/missing-unit.yaml"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("tests/bad-scenarios/missing-unit.yaml:"),
        "{stderr}"
    );
    let out = wingrange(&[
        "run",
        "tests/bad-scenarios/missing-unit.yaml",
        "--reports",
        "/nonexistent",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn check_accepts_the_bundled_scenarios_and_schema_is_json() {
    let out = wingrange(&[
        "check",
        "scenarios/thesis/vacuum-vertical.yaml",
        "scenarios/thesis/vertical-a-case-i.yaml",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = wingrange(&["schema"]);
    let schema: serde_json::Value = match serde_json::from_slice(&out.stdout) {
        Ok(v) => v,
        Err(e) => panic!("schema is not JSON: {e}"),
    };
    assert!(schema["properties"]["phases"].is_object(), "{schema}");
}

/// `check` takes folders as `run` does: `check scenarios/thesis/audit` checks every scenario
/// file in it, one `ok:` line each, and a folder with none is an error naming it.
#[test]
fn check_searches_folders_as_run_does() {
    let folder = "scenarios/thesis/audit";
    let mut files: Vec<String> = std::fs::read_dir(folder)
        .map(|d| {
            d.flatten()
                .map(|e| e.path().display().to_string())
                .filter(|p| p.ends_with(".yaml"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    assert!(files.len() >= 2, "{files:?}");
    let out = wingrange(&["check", folder]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let checked: Vec<&str> = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("ok: "))
        .filter_map(|l| l.split(" (").next())
        .collect();
    assert_eq!(checked, files, "{stdout}");
    let empty = temp_dir("check-empty");
    let _ = std::fs::create_dir_all(&empty);
    let out = wingrange(&["check", empty.to_str().unwrap_or_default()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("no scenario file"), "{stderr}");
    let _ = std::fs::remove_dir_all(&empty);
}

/// A run killed at any moment (SIGKILL) leaves every report either the previous run's or the
/// new one's, complete: outputs are written to a temporary file and renamed. A temporary
/// that a kill leaves behind is hidden and removed by the next run.
#[test]
fn a_killed_run_leaves_complete_reports() {
    let reports = temp_dir("kill");
    let out = reports.to_str().unwrap_or("").to_string();
    let first = wingrange(&["run", "scenarios/thesis", "--reports", &out, "--jobs", "1"]);
    assert!(first.status.code().is_some());
    let complete = |dir: &Path| {
        for folder in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            // Hidden entries are a run's staging folders and the lock, not reports.
            if folder.file_name().to_string_lossy().starts_with('.') {
                continue;
            }
            for file in std::fs::read_dir(folder.path())
                .into_iter()
                .flatten()
                .flatten()
            {
                let name = file.file_name().to_string_lossy().into_owned();
                let text = std::fs::read_to_string(file.path()).unwrap_or_default();
                if name == "summary.json" {
                    assert!(
                        serde_json::from_str::<serde_json::Value>(&text).is_ok(),
                        "{name} is partial"
                    );
                } else if name == "trajectory.csv" {
                    assert!(
                        text.ends_with('\n') && text.starts_with("t_s,"),
                        "{name} is partial"
                    );
                } else if name.ends_with(".png") {
                    let bytes = std::fs::read(file.path()).unwrap_or_default();
                    assert!(
                        bytes.starts_with(b"\x89PNG") && bytes.ends_with(b"IEND\xaeB`\x82"),
                        "{name} is partial"
                    );
                } else if name.ends_with(".svg") {
                    assert!(text.trim_end().ends_with("</svg>"), "{name} is partial");
                } else {
                    assert!(
                        name.starts_with('.') && name.contains(".tmp-"),
                        "unexpected file {name}"
                    );
                }
            }
        }
    };
    for delay_ms in [5, 20, 60, 120, 250, 400] {
        let mut child = match Command::new(env!("CARGO_BIN_EXE_wingrange"))
            .args(["run", "scenarios/thesis", "--reports", &out, "--jobs", "1"])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
        {
            Ok(c) => c,
            Err(e) => panic!("{e}"),
        };
        std::thread::sleep(std::time::Duration::from_millis(delay_ms));
        let _ = child.kill(); // SIGKILL on Unix
        let _ = child.wait();
        complete(&reports);
    }
    // The next run removes any temporary a kill left behind.
    wingrange(&["run", "scenarios/thesis", "--reports", &out, "--jobs", "1"]);
    for folder in std::fs::read_dir(&reports).into_iter().flatten().flatten() {
        let name = folder.file_name().to_string_lossy().into_owned();
        assert!(!name.contains("-wingrange-"), "{name} left behind");
        for file in std::fs::read_dir(folder.path())
            .into_iter()
            .flatten()
            .flatten()
        {
            let name = file.file_name().to_string_lossy().into_owned();
            assert!(!name.contains(".tmp-"), "{name} left behind");
        }
    }
    let _ = std::fs::remove_dir_all(&reports);
}

/// A what-if with `record:` and no check: each number is printed in its unit, the run is a
/// declared outcome (exit 0), and the numbers are in `summary.json`.
#[test]
fn records_print_their_numbers_without_a_reference() {
    let dir = temp_dir("record");
    let reports = dir.join("reports");
    let out = wingrange(&[
        "run",
        "tests/cases/record-only.yaml",
        "--reports",
        reports.to_str().unwrap_or_default(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    let line = stdout
        .lines()
        .find(|l| l.contains("time at impact"))
        .unwrap_or_else(|| panic!("no record line: {stdout}"));
    // Vacuum, 100 m/s straight up from the ground: impact at 2 V / g = 20.394 s.
    assert!(
        line.starts_with("record") && line.contains("20.39432") && line.ends_with(" s"),
        "{line}"
    );
    assert!(stdout.contains("altitude at apogee: 1672.76"), "{stdout}");
    let summary = std::fs::read_to_string(reports.join("record-only/summary.json"));
    assert!(summary.is_ok_and(|s| s.contains("\"records\"") && s.contains("\"unit\": \"ft\"")));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--events`: a table of each run's events with their time, altitude, velocity, Mach and
/// mass, after the checks and records.
#[test]
fn events_prints_a_table_of_the_runs_events() {
    let dir = temp_dir("events");
    let reports = dir.join("reports");
    let out = wingrange(&[
        "run",
        "tests/cases/record-only.yaml",
        "--events",
        "--reports",
        reports.to_str().unwrap_or_default(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    let lines: Vec<&str> = stdout.lines().collect();
    let header = lines
        .iter()
        .position(|l| l.starts_with("events of record-only:"))
        .unwrap_or_else(|| panic!("no events table: {stdout}"));
    let columns = lines[header + 1];
    for word in [
        "event",
        "phase",
        "time s",
        "altitude m",
        "velocity m/s",
        "Mach",
        "mass kg",
    ] {
        assert!(columns.contains(word), "{columns}");
    }
    let rows: Vec<Vec<&str>> = lines[header + 2..]
        .iter()
        .take_while(|l| l.starts_with("  "))
        .map(|l| l.split_whitespace().collect())
        .collect();
    let names: Vec<&str> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(names, ["launch", "apogee", "impact"], "{stdout}");
    // Apogee of 100 m/s straight up in vacuum: t = V / g = 10.1972 s, y = V^2 / (2 g) = 509.86 m.
    assert_eq!(&rows[1][1..4], ["up", "10.1972", "509.86"], "{stdout}");
    // Without --events no table.
    let plain = wingrange(&[
        "run",
        "tests/cases/record-only.yaml",
        "--reports",
        reports.to_str().unwrap_or_default(),
    ]);
    assert!(!String::from_utf8_lossy(&plain.stdout).contains("events of"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `output: { interval: 1 s }`: a row every second from the integrator and one per event, the
/// altitude of each on the closed form y = V t - g t^2 / 2.
#[test]
fn the_output_interval_writes_a_row_per_second_and_per_event() {
    let dir = temp_dir("interval");
    let reports = dir.join("reports");
    let out = wingrange(&[
        "run",
        "tests/cases/output-interval.yaml",
        "--reports",
        reports.to_str().unwrap_or_default(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv =
        std::fs::read_to_string(reports.join("output-interval/trajectory.csv")).unwrap_or_default();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .take(3)
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let g = 9.80665;
    let (apogee, impact) = (100.0 / g, 200.0 / g);
    let mut expected: Vec<f64> = (0..=20).map(f64::from).collect();
    expected.insert(11, apogee);
    expected.push(impact);
    assert_eq!(times.len(), expected.len(), "{times:?}");
    for (t, e) in times.iter().zip(&expected) {
        assert!((t - e).abs() < 1e-9, "{times:?}");
    }
    for r in &rows {
        let y = 100.0 * r[0] - g * r[0] * r[0] / 2.0;
        assert!((r[2] - y).abs() < 1e-8, "t = {}: {} vs {y}", r[0], r[2]);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `check` counts in words that agree with the number: `2 phases, 1 check`.
#[test]
fn check_pluralises_its_counts() {
    let out = wingrange(&["check", "tests/cases/record-only.yaml"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("(2 phases, 0 checks)"), "{stdout}");
    let dir = temp_dir("plural");
    let _ = std::fs::create_dir_all(&dir);
    let file = dir.join("one.yaml");
    let text = std::fs::read_to_string("tests/cases/record-only.yaml").unwrap_or_default();
    let one = text.replace(
        "  - { name: down, guidance: vertical, until: [ impact ] }\n",
        "",
    ) + "expect:\n  - { id: t, quantity: time, at: apogee, reference: 10.2 s, tolerance: 1 %, source: closed form }\n";
    let one = one.replace("at: impact }", "at: apogee }");
    assert!(std::fs::write(&file, one).is_ok());
    let out = wingrange(&[
        "check",
        "--allow-outside-tree",
        file.to_str().unwrap_or_default(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("(1 phase, 1 check)"),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A scenario outside the folder wingrange runs in (`check ../proj/x.yaml`) has its includes
/// resolved beside it and confined to its own folder: its own vehicle file loads, a file
/// above its folder is still refused, and a typo in a name gets the file meant.
#[test]
fn includes_resolve_from_the_scenario_files_folder_wherever_wingrange_runs() {
    let dir = temp_dir("elsewhere");
    let (proj, other) = (dir.join("proj"), dir.join("other"));
    let vehicle = "name: ball\nbody: { length: 1 m, diameter: 0.1 m }\nmass: { structure: 1 kg, propellant: 0 kg }\naerodynamics: { reference_area: 0.01 m^2 }\n";
    let scenario = |include: &str| {
        format!(
            "vehicle: {include}\natmosphere: vacuum\ninitial: {{ velocity: 100 m/s }}\nphases:\n  - {{ name: up, guidance: vertical, until: [ apogee ] }}\nrecord:\n  - {{ quantity: time, at: apogee }}\n"
        )
    };
    for (file, text) in [
        (proj.join("vehicles/ball.yaml"), vehicle.to_string()),
        (dir.join("above.yaml"), vehicle.to_string()),
        (proj.join("x.yaml"), scenario("vehicles/ball.yaml")),
        (proj.join("up.yaml"), scenario("../above.yaml")),
        (proj.join("typo.yaml"), scenario("vehicles/bal.yaml")),
    ] {
        let _ = std::fs::create_dir_all(file.parent().unwrap_or(&dir));
        assert!(std::fs::write(&file, text).is_ok());
    }
    let _ = std::fs::create_dir_all(&other);
    let check = |file: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_wingrange"))
            .args(["check", file])
            .current_dir(&other)
            .output()
            .unwrap_or_else(|e| panic!("cannot run wingrange: {e}"));
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let (code, stderr) = check("../proj/x.yaml");
    assert_eq!(code, Some(0), "{stderr}");
    let (code, stderr) = check("../proj/up.yaml");
    assert_eq!(code, Some(2));
    assert!(stderr.contains("is outside the scenario tree"), "{stderr}");
    let (code, stderr) = check("../proj/typo.yaml");
    assert_eq!(code, Some(2));
    assert!(
        stderr.contains("did you mean '../proj/vehicles/ball.yaml'?"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Negative values in `inspect`'s range options need no `=`: `--alpha -4,0,4`.
#[test]
fn inspect_takes_negative_values_without_an_equals_sign() {
    let out = wingrange(&[
        "inspect",
        "lift",
        "--vehicle",
        "scenarios/vehicles/config-b.yaml",
        "--mach",
        "2",
        "--alpha",
        "-4,0,4",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("-4"), "{stdout}");
}

/// A `relative_to` check flies the scenario it names, but reports and counts only the checks
/// of the file run: the base's own check is not run a second time (or at all, when the base
/// is not among the files), and the base writes no report folder.
#[test]
fn relative_to_flies_the_base_without_running_its_checks() {
    let dir = temp_dir("relative");
    let reports = dir.join("reports");
    let run = |files: &[&str]| {
        let mut args = vec!["run"];
        args.extend_from_slice(files);
        args.extend(["--reports", reports.to_str().unwrap_or_default()]);
        let out = wingrange(&args);
        let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
        assert_eq!(out.status.code(), Some(0), "{stdout}");
        stdout
    };
    let alone = run(&["tests/cases/relative-whatif.yaml"]);
    assert!(
        alone.contains("pass       relative-whatif / apogee-gain"),
        "{alone}"
    );
    assert!(!alone.contains("base-apogee"), "{alone}");
    assert_eq!(closing_counts(&alone), (1, 0), "{alone}");
    assert!(reports.join("relative-whatif/summary.json").is_file());
    assert!(!reports.join("relative-base").exists());
    // Both named: each check once.
    let both = run(&[
        "tests/cases/relative-whatif.yaml",
        "tests/cases/relative-base.yaml",
    ]);
    assert_eq!(both.matches("base-apogee").count(), 1, "{both}");
    assert_eq!(closing_counts(&both), (2, 0), "{both}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `inspect drag` and `inspect lift` read a table vehicle's coefficients as the run does
/// (interpolated, ends held), and say which reference area they are on; `inspect table`
/// refuses a grid where the build-up is undefined instead of writing `n/a` into the YAML.
#[test]
fn inspect_reads_table_vehicles_and_never_writes_an_undefined_coefficient() {
    let table_vehicle = "tests/bad-scenarios/includes/winged.yaml";
    let drag = wingrange(&[
        "inspect",
        "drag",
        "--vehicle",
        table_vehicle,
        "--mach",
        "0:1.2:0.6",
        "--alpha",
        "7",
    ]);
    let stdout = String::from_utf8_lossy(&drag.stdout);
    assert_eq!(
        drag.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&drag.stderr)
    );
    let lines: Vec<&str> = stdout.lines().collect();
    // 6.25 ft^2 = 0.580644 m^2; C_D at Mach 0.6 halfway between 0.22 and 1.02.
    assert!(lines[0].contains("reference area 0.580644 m^2"), "{stdout}");
    let row: Vec<&str> = lines[3].split_whitespace().collect();
    assert_eq!(row, ["0.6", "0.62"], "{stdout}");
    let lift = wingrange(&[
        "inspect",
        "lift",
        "--vehicle",
        table_vehicle,
        "--mach",
        "1",
        "--alpha",
        "7",
        "--format",
        "csv",
    ]);
    let stdout = String::from_utf8_lossy(&lift.stdout);
    assert_eq!(lift.status.code(), Some(0), "{stdout}");
    // C_L at Mach 1, 7 deg: halfway between 0.9 (Mach 0) and 0.6 (Mach 2); C_D at Mach 1 is
    // 0.22 + (1.02 - 0.22) / 1.2 on the 1-D drag table.
    let values: Vec<f64> = stdout
        .lines()
        .nth(2)
        .unwrap_or_default()
        .split(',')
        .filter_map(|v| v.parse().ok())
        .collect();
    let cd = 0.22 + (1.02 - 0.22) / 1.2;
    assert_eq!(values.len(), 3, "{stdout}");
    assert!((values[1] - 0.75).abs() < 1e-12 && (values[2] - 0.75 / cd).abs() < 1e-12);
    let build_up = wingrange(&[
        "inspect",
        "drag",
        "--vehicle",
        "scenarios/vehicles/config-a.yaml",
        "--mach",
        "2",
    ]);
    let stdout = String::from_utf8_lossy(&build_up.stdout);
    assert!(
        stdout.starts_with("coefficients on the reference area d^2 = 0.580644 m^2"),
        "{stdout}"
    );
    let table = wingrange(&[
        "inspect",
        "table",
        "--vehicle",
        "tests/cases/van-driest-vehicle.yaml",
        "--mach",
        "0:2:1",
    ]);
    let stderr = String::from_utf8_lossy(&table.stderr);
    assert_ne!(table.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&table.stdout).is_empty());
    assert!(stderr.contains("undefined at Mach 0"), "{stderr}");
    let above = wingrange(&[
        "inspect",
        "table",
        "--vehicle",
        "tests/cases/van-driest-vehicle.yaml",
        "--mach",
        "0.5:2:0.5",
    ]);
    let yaml = String::from_utf8_lossy(&above.stdout);
    assert_eq!(above.status.code(), Some(0), "{yaml}");
    assert!(!yaml.contains("n/a") && yaml.contains("grid:"), "{yaml}");
}
