//! Studies: overrides by path (`--set`), sweeps, the optimiser, determinism across thread
//! counts, and the thesis's completed program pinned by a snapshot.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use wingrange::scenario::LoadOptions;
use wingrange::study;

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wingrange-study-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn load(file: &str) -> study::Study {
    match study::load(Path::new(file), &LoadOptions::confined_to_current_dir()) {
        Ok(Some(s)) => s,
        Ok(None) => panic!("{file} has no study"),
        Err(e) => panic!("{e}"),
    }
}

/// Run `file`'s study on `jobs` threads; its `study.csv` as records (header first).
fn run(file: &str, jobs: usize, reports: &Path) -> Vec<Vec<String>> {
    let s = load(file);
    let ran = study::run(&s, &LoadOptions::confined_to_current_dir(), jobs, reports)
        .expect("the study runs");
    let mut r = csv::Reader::from_path(ran.dir.join("study.csv")).expect("study.csv");
    let mut rows = vec![
        r.headers()
            .expect("header")
            .iter()
            .map(String::from)
            .collect(),
    ];
    for rec in r.records() {
        rows.push(rec.expect("row").iter().map(String::from).collect());
    }
    rows
}

fn column(rows: &[Vec<String>], name: &str) -> usize {
    rows[0]
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", rows[0]))
}

fn value(rows: &[Vec<String>], row: usize, name: &str) -> f64 {
    let c = column(rows, name);
    rows[row][c]
        .parse()
        .unwrap_or_else(|_| panic!("{name}: '{}'", rows[row][c]))
}

#[test]
fn the_optimiser_finds_45_deg_and_v2_over_g_for_a_vacuum_shot() {
    let reports = temp_dir("optimum");
    let rows = run("tests/studies/vacuum-ballistic-optimum.yaml", 1, &reports);
    let theta = value(&rows, 1, "optimum:theta [deg]");
    let range = value(&rows, 1, "maximum:range@impact [m]");
    let v2_over_g = 1000.0_f64.powi(2) / 9.80665;
    assert!((theta - 45.0).abs() < 1e-6, "theta = {theta}");
    assert!((range / v2_over_g - 1.0).abs() < 1e-9, "range = {range}");
    assert_eq!(rows[1][column(&rows, "convergence")], "converged");
    let evaluations = value(&rows, 1, "evaluations");
    assert!(evaluations > 3.0 && evaluations < 100.0, "{evaluations}");
    let _ = std::fs::remove_dir_all(&reports);
}

#[test]
fn a_sweep_is_byte_identical_on_one_and_two_threads_and_failed_members_are_rows() {
    let (a, b) = (temp_dir("jobs1"), temp_dir("jobs2"));
    let rows = run("tests/studies/vacuum-ballistic-sweep.yaml", 1, &a);
    run("tests/studies/vacuum-ballistic-sweep.yaml", 2, &b);
    // The sweep's figure (its first result against its last axis) is drawn too, as PNG and
    // SVG, the same bytes on either thread count.
    let figure = "range-impact-m-against-theta";
    let png = std::fs::read(
        a.join("vacuum-ballistic-sweep")
            .join(format!("{figure}.png")),
    );
    assert!(
        png.is_ok_and(|p| p.starts_with(b"\x89PNG")),
        "no sweep figure"
    );
    for f in [
        "study.csv".to_string(),
        "summary.json".to_string(),
        format!("{figure}.png"),
        format!("{figure}.svg"),
    ] {
        let x = std::fs::read(a.join("vacuum-ballistic-sweep").join(&f)).expect("read");
        let y = std::fs::read(b.join("vacuum-ballistic-sweep").join(&f)).expect("read");
        assert!(x == y, "{f} differs between --jobs 1 and --jobs 2");
    }
    // 3 speeds x 5 angles x 1 step; the first axis varies slowest.
    assert_eq!(rows.len(), 1 + 15);
    assert_eq!(rows[1][column(&rows, "speed")], "500 m/s");
    assert_eq!(rows[2][column(&rows, "theta")], "30 deg");
    // Range v^2 sin(2 theta) / g at 1000 m/s, 30 deg.
    let r = value(&rows, 7, "range@impact [m]");
    let exact = 1e6 * 60f64.to_radians().sin() / 9.80665;
    assert!((r / exact - 1.0).abs() < 1e-9, "{r} vs {exact}");
    // A shot at 0 m/s cannot be ballistic (refused at load, as `check` refuses it): rows with
    // their reason, the study goes on.
    let status = column(&rows, "status");
    let failed: Vec<&Vec<String>> = rows[1..]
        .iter()
        .filter(|r| r[status] == "refused")
        .collect();
    assert_eq!(failed.len(), 5);
    assert!(
        failed
            .iter()
            .all(|r| !r[column(&rows, "reason")].is_empty())
    );
    let summary =
        std::fs::read_to_string(a.join("vacuum-ballistic-sweep/summary.json")).expect("summary");
    assert!(summary.contains("\"refused\": 5"), "{summary}");
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn a_bad_study_is_a_load_error_with_places_and_suggestions() {
    let e = match study::load(
        Path::new("tests/studies/bad-study.yaml"),
        &LoadOptions::confined_to_current_dir(),
    ) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("bad-study.yaml loaded"),
    };
    for says in [
        "did you mean `range`?",
        "did you mean `flight_path_angle`?",
        "'10 ft' is a length, expected a velocity",
        "`phases` has 1 entries ([0] to [0]); there is no [3]",
        "bad-study.yaml:8:22: initial.velocity",
    ] {
        assert!(e.contains(says), "missing '{says}' in:\n{e}");
    }
}

fn wingrange(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_wingrange"))
        .args(args)
        .output()
        .expect("wingrange runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn set_overrides_fields_of_the_scenario_and_of_included_files() {
    let f = "scenarios/thesis/horizontal-a-case-i.yaml";
    let (code, out, err) = wingrange(&[
        "check",
        f,
        "--set",
        "phases[1].turn_to=35 deg",
        "--set",
        "phases[1].guidance.constant_flight_path_angle=35 deg",
        "--set",
        "vehicle.wing.area=24 ft^2",
        "--set",
        "propulsion.segments[0].burn_rate=260 lb/s",
        "--set",
        "solver.rtol=1e-9",
    ]);
    assert_eq!(code, 0, "{out}{err}");
    for (set, says) in [
        (
            "phases[1].turn_to=35 ft",
            "'35 ft' is a length, expected an angle",
        ),
        ("vehicle.wing.aera=20 ft^2", "did you mean `area`?"),
        ("phasse[1].turn_to=3 deg", "did you mean `phases`?"),
        ("phases[7].turn_to=3 deg", "there is no [7]"),
        ("vehicle.wing.area=0 ft^2", "must be positive"),
        ("solver.rtol=1", "rtol"),
        ("no-equals-sign", "write path=value"),
    ] {
        let (code, _, err) = wingrange(&["check", f, "--set", set]);
        assert_eq!(code, 2, "--set {set}: {err}");
        assert!(err.contains(says), "--set {set}: {err}");
    }
    // The place is the original file's, and the message names the override.
    let (_, _, err) = wingrange(&["check", f, "--set", "phases[1].turn_to=35 ft"]);
    assert!(
        err.contains(
            "horizontal-a-case-i.yaml:33:14: phases[1].turn_to: `--set phases[1].turn_to=35 ft`"
        ),
        "{err}"
    );
}

/// Significant digits of the snapshot (the thesis's own numbers have 3 or 4).
fn pinned(cell: &str) -> String {
    match cell.parse::<f64>() {
        Ok(v) => format!("{v:.5e}"),
        Err(_) => cell.to_string(),
    }
}

#[test]
fn the_thesis_program_table_is_pinned() {
    let reports = temp_dir("program");
    let mut text = String::new();
    for file in [
        "scenarios/thesis/study/program-abc.yaml",
        "scenarios/thesis/study/program-d.yaml",
    ] {
        let rows = run(file, 2, &reports);
        let keep = [
            "configuration",
            "program",
            "theta",
            "range@impact [ft]",
            "range@impact [mi]",
            "altitude@max [ft]",
            "velocity@burnout [ft/s]",
            "mach@burnout",
            "status",
        ];
        let cols: Vec<usize> = keep.iter().map(|k| column(&rows, k)).collect();
        let warnings = column(&rows, "warnings");
        let _ = writeln!(text, "{}", keep.join(" | "));
        for r in &rows[1..] {
            let cells: Vec<String> = cols.iter().map(|&c| pinned(&r[c])).collect();
            let looped = if r[warnings].contains("looped") {
                " (looped)"
            } else {
                ""
            };
            let _ = writeln!(text, "{}{looped}", cells.join(" | "));
        }
    }
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| insta::assert_snapshot!("thesis_program_36", text));
    let _ = std::fs::remove_dir_all(&reports);
}

#[test]
fn elasticities_of_the_vacuum_burnout_velocity_match_the_closed_form() {
    let reports = temp_dir("sensitivity");
    let s = load("tests/studies/vacuum-vertical-sensitivity.yaml");
    let ran = study::run(&s, &LoadOptions::confined_to_current_dir(), 2, &reports)
        .expect("the study runs");
    let mut r = csv::Reader::from_path(ran.dir.join("sensitivity.csv")).expect("csv");
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.expect("row")).collect();
    let get = |field: &str| -> f64 {
        let row = rows
            .iter()
            .find(|x| &x[2] == field)
            .unwrap_or_else(|| panic!("no row for {field}"));
        row[5].parse().expect("elasticity")
    };
    let (ft, lb, g): (f64, f64, f64) = (0.3048, 0.45359237, 9.80665);
    let (ve, ms, mp, mdot) = (6440.0 * ft, 4500.0 * lb, 10500.0 * lb, 262.5 * lb);
    let m0 = ms + mp;
    let vb = ve * (m0 / ms).ln() - g * mp / mdot;
    let to_ve = ve * (m0 / ms).ln() / vb;
    let to_mp = mp * (ve / m0 - g / mdot) / vb;
    assert!(
        (get("V_e") - to_ve).abs() < 1e-6,
        "{} vs {to_ve}",
        get("V_e")
    );
    assert!(
        (get("m_p") - to_mp).abs() < 1e-6,
        "{} vs {to_mp}",
        get("m_p")
    );
    // Ranked by |elasticity|: V_e (1.2) before m_p (0.5).
    assert_eq!(&rows[0][2], "V_e");
    assert_eq!(&rows[0][1], "1");
    let _ = std::fs::remove_dir_all(&reports);
}

#[test]
fn monte_carlo_of_a_linear_case_matches_the_normal_it_must_be_and_is_thread_independent() {
    let (a, b) = (temp_dir("mc1"), temp_dir("mc2"));
    let s = load("tests/studies/vacuum-vertical-monte-carlo.yaml");
    let options = LoadOptions::confined_to_current_dir();
    let ran = study::run(&s, &options, 1, &a).expect("the study runs");
    study::run(&s, &options, 2, &b).expect("the study runs");
    for f in ["study.csv", "monte_carlo.csv", "summary.json"] {
        let x = std::fs::read(ran.dir.join(f)).expect("read");
        let y = std::fs::read(b.join("vacuum-vertical-monte-carlo").join(f)).expect("read");
        assert!(x == y, "{f} differs between --jobs 1 and --jobs 2");
    }
    let mut r = csv::Reader::from_path(ran.dir.join("monte_carlo.csv")).expect("csv");
    let row = r.records().next().expect("a row").expect("row");
    let get = |k: usize| -> f64 { row[k].parse().expect("number") };
    let (n, mean, std, p5, p50, p95) = (get(1), get(2), get(3), get(4), get(5), get(6));
    let (ft, lb, g): (f64, f64, f64) = (0.3048, 0.45359237, 9.80665);
    let (ve, ms, mp, mdot) = (6440.0 * ft, 4500.0 * lb, 10500.0 * lb, 262.5 * lb);
    let m0 = ms + mp;
    let mu = (ve * (m0 / ms).ln() - g * mp / mdot) / ft;
    let sigma = 0.01 * ve * (m0 / ms).ln() / ft;
    assert_eq!(n, 400.0);
    // Within 4 standard errors of each estimate.
    let se_mean = sigma / n.sqrt();
    let se_std = sigma / (2.0 * n).sqrt();
    let density = |z: f64| (-z * z / 2.0).exp() / (2.0 * std::f64::consts::PI).sqrt();
    let se_q = |p: f64, z: f64| (p * (1.0 - p) / n).sqrt() * sigma / density(z);
    assert!((mean - mu).abs() < 4.0 * se_mean, "mean {mean} vs {mu}");
    assert!((std - sigma).abs() < 4.0 * se_std, "std {std} vs {sigma}");
    assert!((p50 - mu).abs() < 4.0 * se_q(0.5, 0.0), "p50 {p50}");
    assert!(
        (p5 - (mu - 1.644854 * sigma)).abs() < 4.0 * se_q(0.05, 1.644854),
        "p5 {p5}"
    );
    assert!(
        (p95 - (mu + 1.644854 * sigma)).abs() < 4.0 * se_q(0.05, 1.644854),
        "p95 {p95}"
    );
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn four_shards_merged_are_byte_identical_to_one_run_and_a_missing_shard_is_named() {
    use study::shard::Shard;
    let (one, four) = (temp_dir("shard1"), temp_dir("shard4"));
    let options = LoadOptions::confined_to_current_dir();
    for file in [
        "tests/studies/vacuum-vertical-monte-carlo.yaml",
        "tests/studies/vacuum-ballistic-sweep.yaml",
    ] {
        let s = load(file);
        let whole = study::run(&s, &options, 2, &one).expect("runs");
        for k in [3, 1, 4, 2] {
            study::run_shard(&s, &options, 1, &four, Some(Shard { k, n: 4 })).expect("shard");
        }
        let merged = study::merge(&s, &four).expect("merges");
        for f in ["study.csv", "summary.json", "monte_carlo.csv"] {
            let a = std::fs::read(whole.dir.join(f));
            let b = std::fs::read(merged.dir.join(f));
            assert_eq!(a.is_ok(), b.is_ok(), "{file}: {f}");
            if let (Ok(a), Ok(b)) = (a, b) {
                assert!(
                    a == b,
                    "{file}: {f} differs between 1 run and 4 shards merged"
                );
            }
        }
        assert_eq!(whole.counts, merged.counts);
    }
    let s = load("tests/studies/vacuum-ballistic-sweep.yaml");
    let gone = four.join(Shard { k: 3, n: 4 }.folder(&s.name));
    std::fs::remove_dir_all(&gone).expect("remove a shard");
    match study::merge(&s, &four) {
        Err(e) => assert!(e.contains("shard 3/4") && e.contains("missing"), "{e}"),
        Ok(_) => panic!("merged without shard 3/4"),
    }
    let _ = std::fs::remove_dir_all(&one);
    let _ = std::fs::remove_dir_all(&four);
}

/// The console lines of `wingrange args` that are verdicts, and the closing tally.
fn verdict_lines(out: &str) -> Vec<&str> {
    out.lines().filter(|l| !l.starts_with("study ")).collect()
}

#[test]
fn study_checks_have_verdicts_a_tally_and_an_exit_code_and_a_merge_judges_alike() {
    let (one, four) = (temp_dir("checks-one"), temp_dir("checks-four"));
    let file = "tests/studies/vacuum-ballistic-checks.yaml";
    let one_arg = one.display().to_string();
    let (code, out, err) = wingrange(&["run", file, "--reports", &one_arg, "--jobs", "2"]);
    assert_eq!(code, 1, "a failed study check exits 1:\n{out}{err}");
    // Standard output is a pipe here, not a terminal: no progress bar.
    assert!(!out.contains('\r') && !out.contains("ETA"), "{out:?}");
    let lines = verdict_lines(&out);
    for (k, (verdict, id)) in [
        ("pass", "best-range"),
        ("pass", "best-range-at-500"),
        ("pass", "range-at-30-deg"),
        ("FAIL", "deliberately-wrong"),
        ("FAIL", "no-value"),
    ]
    .iter()
    .enumerate()
    {
        let want = format!("{verdict:<10} vacuum-ballistic-checks / {id}: reference ");
        assert!(lines[k].starts_with(&want), "line {k}: {}", lines[k]);
    }
    assert!(
        lines[0].ends_with("[member 7 (speed = 1000 m/s, theta = 45 deg)]"),
        "{}",
        lines[0]
    );
    assert!(
        lines[4]
            .contains("member 11 (speed = 0 m/s, theta = 30 deg) gives no value (status refused"),
        "{}",
        lines[4]
    );
    assert_eq!(lines.last(), Some(&"3 passed, 2 failed"), "{out}");
    let summary =
        std::fs::read_to_string(one.join("vacuum-ballistic-checks/summary.json")).expect("summary");
    let json: serde_json::Value = serde_json::from_str(&summary).expect("json");
    let verdicts: Vec<&str> = json["study"]["expect"]
        .as_array()
        .expect("expect")
        .iter()
        .map(|c| c["verdict"].as_str().unwrap_or(""))
        .collect();
    assert_eq!(verdicts, ["pass", "pass", "pass", "FAIL", "FAIL"]);
    // Shards are not judged; the merge judges the whole, with the same lines and bytes.
    let four_arg = four.display().to_string();
    for k in 1..=4 {
        let shard = format!("{k}/4");
        let (code, out, err) = wingrange(&["run", file, "--reports", &four_arg, "--shard", &shard]);
        assert_eq!(code, 0, "{out}{err}");
        assert_eq!(
            verdict_lines(&out),
            Vec::<&str>::new(),
            "a shard has no verdicts"
        );
    }
    let (code, merged, err) = wingrange(&["merge", file, "--reports", &four_arg]);
    assert_eq!(code, 1, "{merged}{err}");
    assert_eq!(verdict_lines(&merged), lines);
    let again = std::fs::read_to_string(four.join("vacuum-ballistic-checks/summary.json"))
        .expect("summary");
    assert_eq!(again, summary);
    let _ = std::fs::remove_dir_all(&one);
    let _ = std::fs::remove_dir_all(&four);
}

#[test]
fn the_closed_form_checks_of_the_test_studies_pass() {
    let reports = temp_dir("closed-forms");
    for (file, checks) in [
        ("tests/studies/vacuum-ballistic-optimum.yaml", 2),
        ("tests/studies/vacuum-vertical-sensitivity.yaml", 2),
        ("tests/studies/vacuum-vertical-monte-carlo.yaml", 2),
    ] {
        let s = load(file);
        let ran = study::run(&s, &LoadOptions::confined_to_current_dir(), 2, &reports)
            .expect("the study runs");
        assert_eq!(ran.checks.len(), checks, "{file}");
        for r in &ran.checks {
            assert_eq!(
                r.verdict,
                wingrange::validate::Verdict::Pass,
                "{file}: {}",
                wingrange::report::console::check_line(&s.name, r)
            );
        }
    }
    let _ = std::fs::remove_dir_all(&reports);
}

/// The bad-study corpus: each file in `tests/bad-studies/` holds one kind of mistake in a
/// `study.expect` block (its first line says which). Each must be refused by `study::load`
/// with a place, and its message is pinned (`snapshots/bad_study__<stem>.snap`).
#[test]
fn every_bad_study_check_is_refused_with_a_placed_message() {
    let mut files: Vec<PathBuf> = std::fs::read_dir("tests/bad-studies")
        .expect("the corpus")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    assert!(files.len() >= 10, "{} files", files.len());
    for path in &files {
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default();
        let text = match study::load(path, &LoadOptions::confined_to_current_dir()) {
            Ok(_) => panic!("{} was accepted", path.display()),
            Err(e) => e.to_string(),
        };
        let place = format!("{}:", path.display());
        assert!(
            text.lines()
                .filter(|l| l.starts_with("error: "))
                .all(|l| l.starts_with(&format!("error: {place}")) && !l.contains(":0:0:")),
            "{}: an error without its place:\n{text}",
            path.display()
        );
        let mut settings = insta::Settings::clone_current();
        settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
        settings.set_prepend_module_to_snapshot(false);
        settings.set_description(path.display().to_string());
        settings.bind(|| insta::assert_snapshot!(format!("bad_study__{stem}"), text));
    }
}
