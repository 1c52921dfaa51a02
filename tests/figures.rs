//! Figures and the PDF report: each figure's data pinned by a snapshot (numbers, not pixels),
//! every PNG decoded and looked at (size, not blank, text in the title band), every SVG parsed
//! as XML, the same bytes twice, the PDF parsed and its text read back.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use wingrange::report::figures::chart::{HEIGHT, WIDTH};
use wingrange::report::figures::thesis::{self, Figures};
use wingrange::report::figures::{Chart, render, scenario};
use wingrange::report::pdf::{self, ReportInfo};
use wingrange::study;
use wingrange::suite::{self, Outcome};

/// Points kept per series in the snapshots.
const SNAPSHOT_POINTS: usize = 21;

fn snapshot_settings() -> insta::Settings {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
    settings.set_prepend_module_to_snapshot(false);
    settings
}

/// The audits, the vertical trajectories and Fig. 24's, run once for every test here.
fn outcomes() -> &'static [Outcome] {
    static RUNS: OnceLock<Vec<Outcome>> = OnceLock::new();
    RUNS.get_or_init(|| {
        let mut files: Vec<PathBuf> = match suite::discover(Path::new("scenarios/thesis/audit")) {
            Ok(f) => f,
            Err(e) => panic!("{e}"),
        };
        for name in ["a-case-i", "a-case-iii", "d-case-i", "d-case-iii"] {
            files.push(PathBuf::from(format!(
                "scenarios/thesis/vertical-{name}.yaml"
            )));
        }
        files.push(PathBuf::from("scenarios/thesis/horizontal-a-case-i.yaml"));
        match suite::load_all(&files, &Default::default()) {
            Ok(scenarios) => suite::run_all(scenarios, 2),
            Err(e) => panic!("{e:?}"),
        }
    })
}

fn figures() -> &'static Figures {
    static FIGURES: OnceLock<Figures> = OnceLock::new();
    FIGURES.get_or_init(|| thesis::all(Path::new("scenarios"), outcomes()))
}

/// The per-scenario plots of the vertical A, Case I run.
fn scenario_charts() -> Vec<Chart> {
    let o = outcomes()
        .iter()
        .find(|o| o.scenario.name == "vertical-a-case-i")
        .unwrap_or_else(|| panic!("vertical-a-case-i was not run"));
    let traj = o.run.as_ref().unwrap_or_else(|e| panic!("{e}"));
    scenario::charts(&o.scenario.name, &scenario::caption(&o.scenario), traj)
}

/// The test studies (an optimisation at each speed, a sweep with checks over the same
/// speeds, a sensitivity, a Monte Carlo), run once into a temporary reports folder: their
/// figures and their report sections. The optimisation runs first, so the sweep's figure
/// marks its optima.
fn studies() -> &'static (Vec<Chart>, Vec<pdf::StudySection>) {
    static STUDIES: OnceLock<(Vec<Chart>, Vec<pdf::StudySection>)> = OnceLock::new();
    STUDIES.get_or_init(|| {
        let reports =
            std::env::temp_dir().join(format!("wingrange-figures-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&reports);
        let options = wingrange::scenario::LoadOptions::confined_to_current_dir();
        let (mut charts, mut sections) = (Vec::new(), Vec::new());
        for file in [
            "tests/studies/vacuum-ballistic-optima.yaml",
            "tests/studies/vacuum-ballistic-checks.yaml",
            "tests/studies/vacuum-vertical-sensitivity.yaml",
            "tests/studies/vacuum-vertical-monte-carlo.yaml",
        ] {
            let s = match study::load(Path::new(file), &options) {
                Ok(Some(s)) => s,
                other => panic!("{file}: {other:?}"),
            };
            let ran = study::run(&s, &options, 2, &reports).unwrap_or_else(|e| panic!("{e}"));
            charts.extend(study::figures(&s, &ran.dir).unwrap_or_else(|e| panic!("{e}")));
            sections.push(
                study::in_report::section(Path::new(file), &options, &reports)
                    .unwrap_or_else(|e| panic!("{e}")),
            );
        }
        let _ = std::fs::remove_dir_all(&reports);
        (charts, sections)
    })
}

fn all_charts() -> Vec<Chart> {
    let mut charts = figures().charts.clone();
    charts.extend(scenario_charts());
    charts.extend(studies().0.iter().cloned());
    charts
}

#[test]
fn study_figures_are_drawn_and_their_data_match_their_snapshot() {
    let slugs: Vec<&str> = studies().0.iter().map(|c| c.slug.as_str()).collect();
    assert_eq!(
        slugs,
        [
            "range-impact-m-against-theta",
            "tornado-velocity-burnout-ft-s",
            "histogram-velocity-burnout-ft-s",
            "histogram-altitude-burnout-ft",
            "scatter-velocity-burnout-ft-s-altitude-burnout-ft",
            "convergence-velocity-burnout-ft-s",
        ]
    );
    let text: String = studies()
        .0
        .iter()
        .map(|c| c.data_text(SNAPSHOT_POINTS))
        .collect();
    snapshot_settings().bind(|| insta::assert_snapshot!("figures__studies", text));
}

#[test]
fn a_sweep_figure_marks_the_optimisers_optima_on_its_lines() {
    use wingrange::report::figures::MarkKind;
    let sweep = &studies().0[0];
    let optima: Vec<(f64, f64)> = sweep
        .marks
        .iter()
        .filter(|m| m.kind == MarkKind::Optimum)
        .map(|m| (m.x, m.y))
        .collect();
    // R = v^2 sin(2 theta) / g: largest at 45 deg, v^2 / g, at 500 and 1000 m/s.
    let g = 9.80665;
    let expected = [
        (45.0, 500.0_f64.powi(2) / g),
        (45.0, 1000.0_f64.powi(2) / g),
    ];
    assert_eq!(optima.len(), 2, "{:?}", sweep.marks);
    for (x, y) in expected {
        assert!(
            optima
                .iter()
                .any(|o| (o.0 - x).abs() < 1e-5 && (o.1 / y - 1.0).abs() < 1e-9),
            "no optimum at ({x}, {y}): {optima:?}"
        );
    }
    let legend: Vec<&str> = sweep.series.iter().map(|s| s.label.as_str()).collect();
    assert!(
        legend.contains(&"1000 m/s (optimum 45.00 deg: 101,972)"),
        "{legend:?}"
    );
    assert!(
        sweep.caption.contains("vacuum-ballistic-optima"),
        "{}",
        sweep.caption
    );
}

#[test]
fn the_monte_carlo_convergence_figure_is_the_running_mean_and_its_standard_error() {
    let values = [1.0, 3.0, 2.0, 6.0];
    let run = study::charts::running_mean(&values);
    let means: Vec<f64> = run.iter().map(|r| r.1).collect();
    assert_eq!(means, [1.0, 2.0, 2.0, 3.0]);
    assert!(run[0].2.is_nan(), "no standard error from one sample");
    // n = 4: s^2 = (4 + 0 + 1 + 9) / 3, standard error s / 2.
    assert!((run[3].2 - (14.0_f64 / 3.0).sqrt() / 2.0).abs() < 1e-12);
    let chart = studies()
        .0
        .iter()
        .find(|c| c.slug.starts_with("convergence-"))
        .unwrap_or_else(|| panic!("no convergence figure"));
    let band = &chart.series[0].points;
    let mean = &chart.series[1].points;
    assert_eq!(band.len(), 2 * (mean.len() - 1), "band from 2 samples on");
    let last = mean[mean.len() - 1];
    assert_eq!(chart.x.range, Some((0.0, last.0)));
    // The band's upper edge ends above the final mean, its lower edge (drawn back) below.
    let (upper, lower) = (band[mean.len() - 2], band[mean.len() - 1]);
    assert_eq!(upper.0, last.0);
    assert!(
        upper.1 > last.1 && lower.1 < last.1,
        "{upper:?} {lower:?} {last:?}"
    );
}

#[test]
fn every_thesis_figure_is_drawn() {
    let slugs: Vec<&str> = figures().charts.iter().map(|c| c.slug.as_str()).collect();
    let numbers: Vec<String> = slugs.iter().map(|s| s[3..5].to_string()).collect();
    for n in [
        1, 2, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
    ] {
        assert!(
            numbers.contains(&format!("{n:02}")),
            "Fig. {n} missing: {slugs:?}"
        );
    }
    let notes = &figures().notes;
    assert!(notes.is_empty(), "{notes:?}");
    for c in &figures().charts {
        assert!(
            !c.caption.is_empty(),
            "{} has no caption naming its models",
            c.slug
        );
    }
}

#[test]
fn figure_data_match_their_snapshots() {
    for chart in &figures().charts {
        // Runs are pinned by resampling (independent of the integrator's steps).
        let text = if chart.slug.starts_with("fig2") && chart.x.label.starts_with("time") {
            chart.resampled_text(SNAPSHOT_POINTS)
        } else {
            chart.data_text(SNAPSHOT_POINTS)
        };
        snapshot_settings()
            .bind(|| insta::assert_snapshot!(format!("figures__{}", chart.slug), text));
    }
}

#[test]
fn scenario_plot_data_match_their_snapshot() {
    let text: String = scenario_charts()
        .iter()
        .map(|c| c.resampled_text(SNAPSHOT_POINTS))
        .collect();
    snapshot_settings()
        .bind(|| insta::assert_snapshot!("figures__scenario-vertical-a-case-i", text));
}

/// Decode a PNG: its RGB pixels.
fn decode(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().unwrap_or_else(|e| panic!("{e}"));
    let mut pixels = vec![0; reader.output_buffer_size().unwrap_or(0)];
    let info = reader
        .next_frame(&mut pixels)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(info.color_type, png::ColorType::Rgb);
    pixels.truncate(info.buffer_size());
    (info.width, info.height, pixels)
}

/// Share of pixels that are not white in rows `rows`.
fn ink(pixels: &[u8], width: u32, rows: std::ops::Range<u32>) -> f64 {
    let row_bytes = width as usize * 3;
    let band = &pixels[rows.start as usize * row_bytes..rows.end as usize * row_bytes];
    let dark = band
        .chunks(3)
        .filter(|p| p.iter().any(|&c| c < 200))
        .count();
    dark as f64 / (band.len() / 3) as f64
}

#[test]
fn every_png_decodes_has_its_size_and_is_not_blank() {
    for chart in all_charts() {
        let bytes = render::png(&chart).unwrap_or_else(|e| panic!("{}: {e}", chart.slug));
        let (w, h, pixels) = decode(&bytes);
        assert_eq!((w, h), (WIDTH, HEIGHT), "{}", chart.slug);
        let whole = ink(&pixels, w, 0..h);
        assert!(
            whole > 0.01,
            "{}: only {whole} of the pixels drawn",
            chart.slug
        );
        let title = ink(&pixels, w, 10..40);
        assert!(
            title > 0.005,
            "{}: no text in the title band ({title})",
            chart.slug
        );
    }
}

#[test]
fn every_svg_is_xml_with_the_title_and_axis_labels_as_text() {
    for chart in all_charts() {
        let svg = render::svg(&chart).unwrap_or_else(|e| panic!("{}: {e}", chart.slug));
        let doc =
            roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{}: {e}", chart.slug));
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.text().unwrap_or("").to_string())
            .collect();
        for wanted in [&chart.title, &chart.x.label, &chart.y.label] {
            assert!(
                texts.iter().any(|t| t.contains(wanted.as_str())),
                "{}: no text '{wanted}'",
                chart.slug
            );
        }
        assert!(
            svg.contains("DejaVu Sans"),
            "{}: the font is not named",
            chart.slug
        );
    }
}

#[test]
fn the_same_figure_gives_the_same_bytes() {
    let charts = all_charts();
    for chart in charts.iter().take(4) {
        assert_eq!(render::png(chart), render::png(chart), "{}", chart.slug);
        assert_eq!(render::svg(chart), render::svg(chart), "{}", chart.slug);
    }
}

fn report_pdf() -> Vec<u8> {
    let info = ReportInfo {
        version: "test".into(),
        date: "2025-12-15".into(),
        revision: Some("abcdef".into()),
        tally: "1 passed, 2 failed, 3 errata".into(),
        notes: figures().notes.clone(),
        studies: studies().1.clone(),
        study_notes: vec!["study x: no results".into()],
    };
    pdf::render(&info, outcomes(), &figures().charts).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_pdf_parses_and_holds_the_validation_rows_and_the_tally() {
    let bytes = report_pdf();
    assert_eq!(bytes, report_pdf(), "the PDF is not deterministic");
    let doc = lopdf::Document::load_mem(&bytes).unwrap_or_else(|e| panic!("{e}"));
    let pages: Vec<u32> = doc.get_pages().keys().copied().collect();
    assert!(
        pages.len() > figures().charts.len(),
        "{} pages",
        pages.len()
    );
    let text = doc.extract_text(&pages).unwrap_or_else(|e| panic!("{e}"));
    let flat: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        flat.contains("Tally: 1 passed, 2 failed, 3 errata"),
        "no tally"
    );
    for o in outcomes() {
        for r in &o.checks {
            let row = format!("{} / {}", o.scenario.name, r.check.id);
            assert!(flat.contains(&row), "no row for {row}");
            assert!(
                flat.contains(r.verdict.label()),
                "no verdict {}",
                r.verdict.label()
            );
        }
    }
    assert!(flat.contains("zero-lift-drag-m8"), "no Fig. 11 check row");
    for row in [
        "Study vacuum-ballistic-checks",
        "vacuum-ballistic-checks / deliberately-wrong",
        "vacuum-vertical-sensitivity / elasticity-to-ve",
        "vacuum-vertical-monte-carlo / mean-burnout-velocity",
        "Not included: study x: no results",
    ] {
        assert!(flat.contains(row), "no '{row}' in the studies' pages");
    }
    assert!(flat.contains("Errata"), "no errata section");
}

#[test]
fn fig_24_is_drawn_from_the_horizontal_scenario_when_it_was_run() {
    // Stand-in: a vertical run under the horizontal scenario's name exercises the same code
    // (the real scenario is being written separately).
    let files = [PathBuf::from("scenarios/thesis/vertical-a-case-i.yaml")];
    let mut scenarios =
        suite::load_all(&files, &Default::default()).unwrap_or_else(|e| panic!("{e:?}"));
    scenarios[0].name = thesis::HORIZONTAL_SCENARIO.to_string();
    let runs = suite::run_all(scenarios, 1);
    let drawn = thesis::trajectory_figures(&runs);
    let fig24 = drawn
        .charts
        .iter()
        .find(|c| c.slug.starts_with("fig24"))
        .unwrap_or_else(|| panic!("no Fig. 24: {:?}", drawn.notes));
    assert!(fig24.y2.is_some(), "velocity needs its own axis");
    let labels: Vec<&str> = fig24.marks.iter().map(|m| m.label.as_str()).collect();
    assert!(labels.iter().any(|l| l.contains("1,384,000")), "{labels:?}");
    assert!(
        labels.iter().any(|l| l.contains("6360 ft/s, M 6.5")),
        "{labels:?}"
    );
    let (w, h, _) = decode(&render::png(fig24).unwrap_or_else(|e| panic!("{e}")));
    assert_eq!((w, h), (WIDTH, HEIGHT));
    let fig2 = drawn.charts.iter().find(|c| c.slug.starts_with("fig02"));
    let phases = fig2.map_or(0, |c| c.series.len());
    assert_eq!(phases, 3, "Fig. 2 has a curve per phase");
}

#[test]
fn labels_render_on_a_machine_without_fonts() {
    // The embedded font is the only one used: with fontconfig pointed at nothing, a run's
    // plots still have text in their title bands.
    let dir = std::env::temp_dir().join(format!("wingrange-nofonts-{}", std::process::id()));
    let empty = dir.join("no-fonts");
    let _ = std::fs::create_dir_all(&empty);
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_wingrange"))
        .args(["run", "scenarios/thesis/vacuum-vertical.yaml", "--reports"])
        .arg(&dir)
        .env("FONTCONFIG_FILE", empty.join("fonts.conf"))
        .env("FONTCONFIG_PATH", &empty)
        .env("XDG_DATA_HOME", &empty)
        .env("HOME", &empty)
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(status.code().is_some());
    let png = std::fs::read(dir.join("vacuum-vertical/altitude-velocity-time.png"))
        .unwrap_or_else(|e| panic!("{e}"));
    let (w, _, pixels) = decode(&png);
    assert!(ink(&pixels, w, 10..40) > 0.005, "no title text");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_data_renders_without_panicking() {
    use wingrange::report::figures::{Axis, MarkKind};
    let odd: [Vec<(f64, f64)>; 5] = [
        vec![],
        vec![(f64::NAN, f64::NAN)],
        vec![(1.0, 1.0)],
        vec![(0.0, 1e300), (1.0, -1e300), (f64::INFINITY, 0.0)],
        vec![(5.0, 5.0), (5.0, 5.0)],
    ];
    for (k, points) in odd.into_iter().enumerate() {
        for equal_aspect in [false, true] {
            let mut chart = Chart::new(
                format!("odd-{k}"),
                "odd data",
                Axis::new("x"),
                Axis::new("y"),
            )
            .line("series", points.clone())
            .mark(f64::NAN, 1.0, "nowhere", MarkKind::Reference);
            chart.equal_aspect = equal_aspect;
            let png = render::png(&chart);
            let svg = render::svg(&chart);
            // No panic, and either a figure or an error saying why.
            assert!(
                png.is_ok() && svg.is_ok(),
                "{k}: {:?} {:?}",
                png.err(),
                svg.err()
            );
        }
    }
}

#[test]
fn a_declared_plot_checks_its_units_and_draws_its_quantities() {
    use wingrange::report::figures::declared::{DeclaredPlot, declared};
    use wingrange::validate::QuantityName;
    let o = outcomes()
        .iter()
        .find(|o| o.scenario.name == "vertical-d-case-i")
        .unwrap_or_else(|| panic!("not run"));
    let traj = o.run.as_ref().unwrap_or_else(|e| panic!("{e}"));
    let plot = DeclaredPlot {
        x: QuantityName::Altitude,
        x_unit: "km".into(),
        y: vec![QuantityName::Mach],
        y_unit: String::new(),
    };
    let chart = declared("d-i", "caption", traj, &plot).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(chart.slug, "mach-altitude");
    assert_eq!(chart.x.label, "altitude (km)");
    let top = chart.series[0]
        .points
        .iter()
        .map(|p| p.0)
        .fold(0.0, f64::max);
    assert!((top - 260.9).abs() < 1.0, "summit {top} km");
    assert!(render::png(&chart).is_ok());
    let wrong = DeclaredPlot {
        y_unit: "lbf".into(),
        ..plot.clone()
    };
    let e = declared("d-i", "", traj, &wrong).err().unwrap_or_default();
    assert!(e.contains("'lbf' is not a unit of mach"), "{e}");
    let none = DeclaredPlot { y: vec![], ..plot };
    assert!(declared("d-i", "", traj, &none).is_err());
}
