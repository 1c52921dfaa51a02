//! Speed of the models and of whole runs (`cargo bench`). Compare the figures as ratios to
//! the `baseline` group, measured in the same run on the same machine: one evaluation of the
//! U.S. 1976 atmosphere below 86 km.

use std::hint::black_box;
use std::path::Path;
use wingrange::aero::{AeroModel, Evaluation, FlightCondition};
use wingrange::atmosphere::us1976;
use wingrange::report::PlotFiles;
use wingrange::scenario::load;
use wingrange::sim::simulate;

fn main() {
    divan::main();
}

#[divan::bench(sample_size = 10_000)]
fn baseline_us1976_below_86_km() -> f64 {
    us1976(black_box(23_456.0)).density_kg_m3
}

#[divan::bench(sample_size = 10_000)]
fn us1976_above_86_km() -> f64 {
    us1976(black_box(234_567.0)).density_kg_m3
}

/// The evaluations of the build-up compared: every component model, or the vehicle's table.
const EVALUATIONS: [Evaluation; 2] = [Evaluation::Exact, Evaluation::Tabulated];

/// `aerodynamics` evaluated as `evaluation` asks (if it is a build-up).
fn evaluated(aerodynamics: &mut wingrange::aero::Aerodynamics, evaluation: Evaluation) {
    if let AeroModel::BuildUp(b) = &mut aerodynamics.model {
        b.evaluation = evaluation;
    }
}

/// The scenario in `file`, its vehicle's build-up evaluated as `evaluation` asks.
fn scenario(file: &str, evaluation: Evaluation) -> wingrange::scenario::Scenario {
    let mut sc = load(Path::new(file)).unwrap_or_else(|e| panic!("{e}"));
    evaluated(&mut sc.vehicle.aerodynamics, evaluation);
    sc
}

#[divan::bench(sample_size = 10_000, args = EVALUATIONS)]
fn build_up_coefficients(bencher: divan::Bencher, evaluation: Evaluation) {
    let mut vehicle =
        wingrange::scenario::load_vehicle(Path::new("scenarios/vehicles/config-a.yaml"))
            .unwrap_or_else(|e| panic!("{e}"));
    evaluated(&mut vehicle.aerodynamics, evaluation);
    let condition = FlightCondition {
        mach: 3.3,
        alpha_rad: 0.1,
        reynolds_per_m: 2e7,
        temperature_k: 220.0,
        branch_mach: 3.3,
        incidence_piece: wingrange::aero::IncidencePiece::WHOLE,
    };
    bencher.bench_local(|| vehicle.aerodynamics.coefficients(black_box(&condition)));
}

/// The one-off cost of a vehicle's table (`build_up: { evaluation: tabulated }`).
#[divan::bench(sample_count = 20)]
fn build_up_table_build(bencher: divan::Bencher) {
    let vehicle = wingrange::scenario::load_vehicle(Path::new("scenarios/vehicles/config-a.yaml"))
        .unwrap_or_else(|e| panic!("{e}"));
    let AeroModel::BuildUp(b) = &vehicle.aerodynamics.model else {
        panic!("configuration A has a build-up");
    };
    bencher.bench_local(|| wingrange::aero::BuildUpTable::new(black_box(b)).cells());
}

#[divan::bench(sample_count = 20, args = EVALUATIONS)]
fn vertical_trajectory_a_case_iii(bencher: divan::Bencher, evaluation: Evaluation) {
    let sc = scenario("scenarios/thesis/vertical-a-case-iii.yaml", evaluation);
    bencher.bench_local(|| simulate(black_box(&sc)).map(|t| t.samples.len()));
}

#[divan::bench(sample_count = 20)]
fn load_scenario_with_build_up() {
    let sc = load(Path::new("scenarios/thesis/vertical-a-case-iii.yaml"));
    black_box(sc.is_ok());
}

#[divan::bench(sample_count = 20, args = EVALUATIONS)]
fn horizontal_trajectory_a_case_i(bencher: divan::Bencher, evaluation: Evaluation) {
    let sc = scenario("scenarios/thesis/horizontal-a-case-i.yaml", evaluation);
    bencher.bench_local(|| simulate(black_box(&sc)).map(|t| t.samples.len()));
}

#[divan::bench(sample_count = 20)]
fn peer_dropped_sphere(bencher: divan::Bencher) {
    let sc = load(Path::new("bench/peer/dropped-sphere.yaml")).unwrap_or_else(|e| panic!("{e}"));
    bencher.bench_local(|| simulate(black_box(&sc)).map(|t| t.samples.len()));
}

/// Trajectory of the vertical A, Case III scenario, with its report's inputs.
fn a_case_iii() -> (wingrange::scenario::Scenario, wingrange::sim::Trajectory) {
    let sc = load(Path::new("scenarios/thesis/vertical-a-case-iii.yaml"))
        .unwrap_or_else(|e| panic!("{e}"));
    let traj = simulate(&sc).unwrap_or_else(|e| panic!("{e}"));
    (sc, traj)
}

/// A scenario report's contents (summary, trajectory CSV, the run's plots in the formats of
/// `run --plots`) computed in memory: the compute part of writing a report, without I/O.
#[divan::bench(sample_count = 10, args = [PlotFiles::Both, PlotFiles::Png, PlotFiles::Svg, PlotFiles::None])]
fn scenario_report_compute(bencher: divan::Bencher, plots: PlotFiles) {
    use wingrange::report::{csv, figures, summary};
    let (sc, traj) = a_case_iii();
    bencher.bench_local(|| {
        let json = summary::summary_json(&sc, &traj, &[], None).to_string();
        let csv = csv::trajectory_csv(&sc, &traj);
        let caption = figures::scenario::caption(&sc);
        let charts = match plots {
            PlotFiles::None => Vec::new(),
            _ => figures::scenario::charts(&sc.name, &caption, &traj),
        };
        let plot_bytes: usize = charts
            .iter()
            .map(|c| {
                figures::rendered_as(c, plots).map_or(0, |r| r.iter().map(|f| f.1.len()).sum())
            })
            .sum();
        json.len() + csv.len() + plot_bytes
    });
}

/// Ten report folders written to disk (under `target/`), each file flushed as it is written
/// (`batched = false`) or all flushed once at the end (`batched = true`, what a run does).
/// The difference to ten `scenario_report_compute` is the I/O.
#[divan::bench(sample_count = 10, args = [false, true])]
fn ten_scenario_reports_written(bencher: divan::Bencher, batched: bool) {
    let (sc, traj) = a_case_iii();
    let root = Path::new("target/bench-reports/written");
    bencher.bench_local(|| {
        let batch = batched.then(wingrange::report::defer_durability);
        for i in 0..10 {
            let dir = root.join(format!("a-{i}"));
            wingrange::report::write_scenario_report(
                &dir,
                &sc,
                Ok(&traj),
                &[],
                wingrange::report::PlotFiles::Both,
            )
            .unwrap_or_else(|e| panic!("{e}"));
        }
        if let Some(batch) = batch {
            batch.finish().unwrap_or_else(|e| panic!("{e}"));
        }
    });
}

/// The fine sweep of configuration D (213 members) on 1 and 2 threads: the speed-up of a
/// study from a second core.
#[divan::bench(sample_count = 3, args = [1, 2])]
fn sweep_fine_d_jobs(bencher: divan::Bencher, jobs: usize) {
    let options = wingrange::scenario::LoadOptions::confined_to_current_dir();
    let study = wingrange::study::load(Path::new("scenarios/thesis/study/fine-d.yaml"), &options)
        .unwrap_or_else(|e| panic!("{e}"))
        .unwrap_or_else(|| panic!("fine-d has a study block"));
    let reports = Path::new("target/bench-reports/sweep");
    bencher.bench_local(|| {
        wingrange::study::run(&study, &options, jobs, reports).map(|r| black_box(r).counts)
    });
}

/// Loading one member of the Fig. 24 Monte Carlo (its four dispersed values applied to the
/// scenario, vehicle and propulsion files, then read and built), without flying it: a
/// study member's cost besides its trajectory (`horizontal_trajectory_a_case_i`). With
/// `read_once` the files are read and parsed into the overrides' trees once, as a study's
/// members share them; without, from disk for each member.
#[divan::bench(sample_count = 50, args = [false, true])]
fn monte_carlo_fig24_member_load(bencher: divan::Bencher, read_once: bool) {
    let options = wingrange::scenario::LoadOptions::confined_to_current_dir();
    let options = if read_once {
        options.reading_once()
    } else {
        options
    };
    let file = Path::new("scenarios/thesis/study/monte-carlo-fig24.yaml");
    let study = wingrange::study::load(file, &options)
        .unwrap_or_else(|e| panic!("{e}"))
        .unwrap_or_else(|| panic!("monte-carlo-fig24 has a study block"));
    let mc = (study.monte_carlo.as_ref()).unwrap_or_else(|| panic!("a Monte Carlo study"));
    let overrides = mc.overrides(7);
    bencher.bench_local(|| {
        wingrange::scenario::overrides::load_with_overrides(file, &options, &overrides)
            .map(|sc| black_box(sc).phases.len())
    });
}
