//! `wingrange run --plots`: which plot files a scenario's report folder gets, and that the
//! choice changes nothing else (summary, CSV, console lines, exit code); and that the report
//! folders, written on several threads, are the same bytes at any `--jobs`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Scenarios with standard plots, a declared `plots:` entry (horizontal A-I) and a check.
const SCENARIOS: [&str; 3] = [
    "scenarios/thesis/vacuum-vertical.yaml",
    "scenarios/thesis/vertical-a-case-iii.yaml",
    "scenarios/thesis/horizontal-a-case-i.yaml",
];

/// `wingrange run SCENARIOS --reports <dir> <extra>`; the reports folder is emptied first.
fn run(tag: &str, extra: &[&str]) -> (Output, PathBuf) {
    let dir = std::env::temp_dir().join(format!("wingrange-plots-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let dir_arg = dir.to_string_lossy().into_owned();
    let out = Command::new(env!("CARGO_BIN_EXE_wingrange"))
        .arg("run")
        .args(SCENARIOS)
        .args(["--reports", &dir_arg])
        .args(extra)
        .output()
        .unwrap_or_else(|e| panic!("cannot run wingrange: {e}"));
    (out, dir)
}

/// Every file of every report folder under `dir` (hidden entries, the lock and staging
/// folders, left out): path relative to `dir` -> bytes.
fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    for folder in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        if folder.file_name().to_string_lossy().starts_with('.') {
            continue;
        }
        for f in std::fs::read_dir(folder.path())
            .into_iter()
            .flatten()
            .flatten()
        {
            let rel = f.path().strip_prefix(dir).map(Path::to_path_buf);
            let bytes = std::fs::read(f.path()).unwrap_or_else(|e| panic!("{e}"));
            out.insert(rel.unwrap_or_default(), bytes);
        }
    }
    out
}

fn has_extension(path: &Path, ext: &str) -> bool {
    path.extension().is_some_and(|e| e == ext)
}

/// The files that are not plots.
fn without_plots(all: &BTreeMap<PathBuf, Vec<u8>>) -> BTreeMap<PathBuf, Vec<u8>> {
    all.iter()
        .filter(|(p, _)| !has_extension(p, "png") && !has_extension(p, "svg"))
        .map(|(p, b)| (p.clone(), b.clone()))
        .collect()
}

#[test]
fn plots_none_writes_no_plot_and_the_same_summaries_csvs_and_verdicts() {
    let (full_out, full_dir) = run("both", &["--jobs", "1"]);
    let (none_out, none_dir) = run("none", &["--jobs", "1", "--plots", "none"]);
    let (full, none) = (files(&full_dir), files(&none_dir));
    let pngs = full.keys().filter(|p| has_extension(p, "png")).count();
    assert!(
        pngs > 3 * 5,
        "{pngs} PNGs: the standard five per scenario and a declared one"
    );
    assert!(
        full.keys()
            .any(|p| p.ends_with("horizontal-a-case-i/summary.json"))
    );
    assert!(
        none.keys()
            .all(|p| !has_extension(p, "png") && !has_extension(p, "svg")),
        "plots written with --plots none: {:?}",
        none.keys().collect::<Vec<_>>()
    );
    assert!(
        none == without_plots(&full),
        "summaries or CSVs differ with --plots none"
    );
    assert_eq!(none_out.stdout, full_out.stdout);
    assert_eq!(none_out.status.code(), full_out.status.code());
    for (tag, only, other) in [("png", "png", "svg"), ("svg", "svg", "png")] {
        let (_, dir) = run(tag, &["--jobs", "1", "--plots", tag]);
        let written = files(&dir);
        assert!(
            written.keys().all(|p| !has_extension(p, other)),
            "--plots {tag}"
        );
        let expected: BTreeMap<_, _> = full
            .iter()
            .filter(|(p, _)| !has_extension(p, other))
            .map(|(p, b)| (p.clone(), b.clone()))
            .collect();
        assert!(
            written == expected,
            "--plots {tag}: not the {only} files of a full run"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
    let _ = std::fs::remove_dir_all(&full_dir);
    let _ = std::fs::remove_dir_all(&none_dir);
}

#[test]
fn report_folders_written_on_two_threads_are_the_bytes_written_on_one() {
    let (one_out, one_dir) = run("jobs1", &["--jobs", "1"]);
    let (two_out, two_dir) = run("jobs2", &["--jobs", "2"]);
    let (one, two) = (files(&one_dir), files(&two_dir));
    assert!(one.len() > 3 * 12, "{} files", one.len());
    assert!(one == two, "--jobs 2 wrote other reports than --jobs 1");
    assert_eq!(one_out.stdout, two_out.stdout);
    let _ = std::fs::remove_dir_all(&one_dir);
    let _ = std::fs::remove_dir_all(&two_dir);
}

#[test]
fn plots_rejects_an_unknown_choice_and_help_lists_the_choices() {
    let (out, dir) = run("bad", &["--plots", "jpeg"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("jpeg") && stderr.contains("none"),
        "{stderr}"
    );
    assert!(!dir.exists(), "a refused run wrote reports");
    let help = Command::new(env!("CARGO_BIN_EXE_wingrange"))
        .args(["run", "--help"])
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let help = String::from_utf8_lossy(&help.stdout);
    for choice in ["png", "svg", "both", "none", "--plots"] {
        assert!(
            help.contains(choice),
            "{choice} not in `run --help`:\n{help}"
        );
    }
}
