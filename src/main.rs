//! The `wingrange` command line.

use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use wingrange::report::{
    self,
    console::{Printer, Tally},
};
use wingrange::scenario::overrides::{Override, load_with_overrides};
use wingrange::validate;
use wingrange::{files, scenario, study, suite, text};

/// `eprintln!` that a closed standard error cannot turn into a panic.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

#[derive(Parser)]
#[command(
    name = "wingrange",
    version,
    about = "A declarative test range for winged-rocket trajectories"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run scenarios (files or folders; default `scenarios/`), print each check's verdict and
    /// write reports. Exit code 0: all checks passed; 1: a check failed; 2: bad input.
    Run {
        paths: Vec<PathBuf>,
        /// Folder the reports go to.
        #[arg(long, default_value = "reports")]
        reports: PathBuf,
        /// Scenarios simulated at once (default: the machine's cores). Results do not depend
        /// on it.
        #[arg(long)]
        jobs: Option<usize>,
        /// Let scenarios include files outside the folder wingrange runs in.
        #[arg(long)]
        allow_outside_tree: bool,
        /// Override a field of each named scenario (or of a file it includes) without
        /// editing it: `--set phases[1].turn_to="35 deg"`. The value is YAML text with its
        /// unit, validated like the file. Repeatable.
        #[arg(long = "set", value_name = "PATH=VALUE")]
        set: Vec<String>,
        /// Run only the K-th of N deterministic slices of each study named (a cluster's
        /// job array), into `<reports>/<study>.shard-K-of-N/`; `wingrange merge` combines
        /// them.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
        /// Print each scenario's events (time, altitude, velocity, Mach, mass) after its
        /// checks and records.
        #[arg(long)]
        events: bool,
        /// Plot files in each scenario's report folder: `none` for batch work (the plots
        /// cost far more than the trajectory). `summary.json`, `trajectory.csv` and the
        /// verdicts are the same for every choice.
        #[arg(long, value_enum, default_value_t = report::PlotFiles::Both)]
        plots: report::PlotFiles,
    },
    /// Combine a study's shards (`run --shard K/N`) into the `study.csv` and `summary.json`
    /// a single run writes.
    Merge {
        #[arg(required = true)]
        studies: Vec<PathBuf>,
        #[arg(long, default_value = "reports")]
        reports: PathBuf,
        #[arg(long)]
        allow_outside_tree: bool,
    },
    /// Run scenarios like `run`, then draw the thesis figures into `<reports>/figures/` and
    /// write `<reports>/report.pdf` (what `wingrange` with no command does).
    Report {
        paths: Vec<PathBuf>,
        /// Folder the reports go to.
        #[arg(long, default_value = "reports")]
        reports: PathBuf,
        /// Scenarios simulated at once (default: the machine's cores).
        #[arg(long)]
        jobs: Option<usize>,
        /// Scenario tree the model figures take their vehicles and programs from.
        #[arg(long, default_value = "scenarios")]
        scenarios: PathBuf,
        /// Let scenarios include files outside the folder wingrange runs in.
        #[arg(long)]
        allow_outside_tree: bool,
    },
    /// Parse and validate scenario files without running them (files or folders, as for
    /// `run`).
    Check {
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Let scenarios include files outside the folder wingrange runs in.
        #[arg(long)]
        allow_outside_tree: bool,
        /// Override a field, as for `run`.
        #[arg(long = "set", value_name = "PATH=VALUE")]
        set: Vec<String>,
    },
    /// Print the JSON Schema of the scenario format.
    Schema,
    /// Print a model quantity over a range, without flying a trajectory.
    Inspect(InspectArgs),
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum What {
    /// Temperature, pressure, density, speed of sound vs altitude.
    Atmosphere,
    /// Thrust of each segment vs altitude.
    Thrust,
    /// Drag coefficient components (on d^2) vs Mach at one incidence.
    Drag,
    /// C_L and L/D vs Mach at each incidence.
    Lift,
    /// Incidence for maximum L/D and that L/D vs Mach.
    MaxLd,
    /// Centre of pressure and static margin vs Mach.
    CenterOfPressure,
    /// Fin area required for a 0.5-caliber margin vs Mach (Eqs 3, 4, 6).
    FinArea,
    /// The build-up as a Mach x incidence table in the scenario format (YAML).
    Table,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Format {
    Csv,
    Table,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum AtmosphereArg {
    Us1976,
    Naca1925,
    Vacuum,
}

#[derive(clap::Args)]
struct InspectArgs {
    what: What,
    /// Take vehicle, propulsion and atmosphere from this scenario.
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// A vehicle file.
    #[arg(long)]
    vehicle: Option<PathBuf>,
    /// A propulsion file.
    #[arg(long)]
    propulsion: Option<PathBuf>,
    /// Atmosphere (overrides the scenario's).
    #[arg(long, value_enum)]
    atmosphere: Option<AtmosphereArg>,
    /// Mach numbers, start:end:step, or `0..10 step 0.5`.
    #[arg(long, default_value = "0:10:0.5", allow_hyphen_values = true)]
    mach: String,
    /// Wing incidences, deg, comma-separated (negative ones too: `--alpha -4,0,4`).
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    alpha: String,
    /// Altitudes, m, start:end:step; or with units, `0 ft..40000 ft step 2000 ft`.
    #[arg(long, default_value = "0:100000:5000", allow_hyphen_values = true)]
    altitude: String,
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
}

fn load_options(allow_outside_tree: bool) -> scenario::LoadOptions {
    if allow_outside_tree {
        scenario::LoadOptions::default()
    } else {
        scenario::LoadOptions::confined_to_current_dir()
    }
}

fn default_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// What to do after the scenarios ran: nothing more, or the thesis figures and the PDF.
enum After<'a> {
    Nothing,
    FiguresAndPdf { scenarios: &'a Path },
}

/// The `--set` assignments, or the exit code of a malformed one.
fn overrides(set: &[String]) -> Result<Vec<Override>, ExitCode> {
    let mut out = Vec::new();
    let mut bad = false;
    for s in set {
        match Override::parse_assignment(s) {
            Ok(o) => out.push(o),
            Err(e) => {
                say!("error: {}", text::message(&e));
                bad = true;
            }
        }
    }
    if bad { Err(ExitCode::from(2)) } else { Ok(out) }
}

/// Lock the reports folder for this run and clear what killed runs left in it.
fn claim_reports(reports: &Path) -> Result<report::ReportsLock, ExitCode> {
    let lock = report::lock_reports(reports).map_err(|e| {
        say!("error: {e}");
        ExitCode::from(1)
    })?;
    report::remove_stale_temporaries(reports);
    Ok(lock)
}

/// How `run` runs and what it prints beyond the verdicts.
#[derive(Debug, Clone, Copy)]
struct RunSettings {
    /// Scenarios simulated at once.
    jobs: usize,
    /// Print each run's events table.
    events: bool,
    /// Plot files in each scenario's report folder.
    plots: report::PlotFiles,
}

fn run(
    paths: &[PathBuf],
    reports: &Path,
    settings: RunSettings,
    allow_outside_tree: bool,
    set: &[Override],
    shard: Option<study::shard::Shard>,
    after: After<'_>,
) -> ExitCode {
    let files = match scenario_files(paths, allow_outside_tree) {
        Ok(f) => f,
        Err(code) => return code,
    };
    let options = load_options(allow_outside_tree);
    let (studies, files) = match split_studies(&files, &options) {
        Ok(split) => split,
        Err(code) => return code,
    };
    if !studies.is_empty() && !set.is_empty() {
        say!("error: --set applies to scenarios; a study sets its fields in its `study:` block");
        return ExitCode::from(2);
    }
    if shard.is_some() && (!files.is_empty() || studies.is_empty()) {
        say!("error: --shard applies to study files (with a `study:` block) only");
        return ExitCode::from(2);
    }
    if files.is_empty() {
        return run_studies(&studies, &options, reports, settings.jobs, shard);
    }
    let scenarios = match load_judgeable(&files, &options, set, settings.jobs) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let _lock = match claim_reports(reports) {
        Ok(lock) => lock,
        Err(code) => return code,
    };
    // One flush to disk for the run's report files, at the end (not one per file).
    let durable = report::defer_durability();
    let mut out = Printer::new(std::io::stdout().lock());
    let mut tally = Tally::default();
    let mut run_failed = false;
    let outcomes = suite::run_files(scenarios, &files, settings.jobs);
    let written = write_reports(&outcomes, reports, settings);
    for (outcome, written) in outcomes.iter().zip(written) {
        let events = settings.events;
        run_failed |= report_outcome(outcome, written, reports, events, &mut out, &mut tally);
    }
    tally.unwritten += finish_reports(after, reports, &outcomes, &tally, durable);
    out.line(&tally.closing_line());
    // A closed standard output (`| head -1`) is a quiet end: the reports are written.
    out.finish();
    drop(_lock);
    let studies_code = if studies.is_empty() {
        ExitCode::SUCCESS
    } else {
        run_studies(&studies, &options, reports, settings.jobs, None)
    };
    if tally.failed > 0 || run_failed || tally.unwritten > 0 {
        ExitCode::from(1)
    } else {
        studies_code
    }
}

/// The files that hold a `study:` block, loaded, and the other files; or the exit code of a
/// bad study.
/// The run's last writes: the figures and the PDF when `after` asks for them, then the one
/// flush to disk of every report file. Returns how many of those could not be written.
fn finish_reports(
    after: After<'_>,
    reports: &Path,
    outcomes: &[suite::Outcome],
    tally: &Tally,
    durable: report::DurableBatch,
) -> usize {
    let mut unwritten = 0;
    if let After::FiguresAndPdf { scenarios } = after {
        match write_figures_and_pdf(reports, scenarios, outcomes, tally) {
            Ok(notes) => notes
                .iter()
                .for_each(|n| say!("note: {}", text::message(n))),
            Err(e) => {
                say!(
                    "error: cannot write the figures or the PDF report: {}",
                    files::plain_io_error(&e)
                );
                unwritten += 1;
            }
        }
    }
    if let Err(e) = durable.finish() {
        say!(
            "error: cannot flush the reports to disk: {}",
            files::plain_io_error(&e)
        );
        unwritten += 1;
    }
    unwritten
}

/// The scenarios of `files` loaded on up to `jobs` threads (with `--set` overrides) and
/// judgeable (each has a check or a record), or the exit code after printing why not;
/// warnings are printed.
fn load_judgeable(
    files: &[PathBuf],
    options: &scenario::LoadOptions,
    set: &[Override],
    jobs: usize,
) -> Result<Vec<scenario::Scenario>, ExitCode> {
    let scenarios = suite::load_all_on(files, options, set, jobs).map_err(|errors| {
        for e in errors {
            say!("{e}");
        }
        ExitCode::from(2)
    })?;
    match suite::judgeable(&scenarios, files) {
        Ok(warnings) => {
            for w in warnings {
                say!("warning: {}", text::message(&w));
            }
            Ok(scenarios)
        }
        Err(e) => {
            say!("error: {}", text::message(&e));
            Err(ExitCode::from(2))
        }
    }
}

/// Write every scenario's report folder into `reports`, on up to `settings.jobs` threads
/// (each folder's bytes do not depend on the others, nor on the order they are written in):
/// what writing each returned, in the outcomes' order; `None` for a reference-only outcome,
/// which has no folder.
fn write_reports(
    outcomes: &[suite::Outcome],
    reports: &Path,
    settings: RunSettings,
) -> Vec<Option<std::io::Result<()>>> {
    let write = |outcome: &suite::Outcome| {
        let sc = &outcome.scenario;
        let run = outcome.run.as_ref().map_err(|e| &**e);
        let dir = reports.join(&sc.name);
        (!outcome.reference)
            .then(|| report::write_scenario_report(&dir, sc, run, &outcome.checks, settings.plots))
    };
    suite::on_threads(outcomes, settings.jobs, write)
        .into_iter()
        .map(|w| w.unwrap_or_else(|| Some(Err(std::io::Error::other("the writer panicked")))))
        .collect()
}

/// Print one scenario's warnings or run error, the error of writing its report folder
/// (`written`), its check and record lines (and its events table with `events`), counting
/// the verdicts in `tally`. Returns whether its run failed.
fn report_outcome(
    outcome: &suite::Outcome,
    written: Option<std::io::Result<()>>,
    reports: &Path,
    events: bool,
    out: &mut Printer<impl std::io::Write>,
    tally: &mut Tally,
) -> bool {
    let sc = &outcome.scenario;
    let name = text::escape_controls(&sc.name);
    if outcome.reference {
        // Flown as the base of a `relative_to` check only: its failure is the reason of
        // that check's verdict; it has no report folder and its own checks are not run.
        if let Err(e) = &outcome.run {
            say!("error: {}", text::message(&e.to_string()));
        }
        return false;
    }
    match &outcome.run {
        Ok(traj) => traj
            .warnings
            .iter()
            .for_each(|w| say!("warning: {name}: {}", text::message(w))),
        Err(e) => say!("error: {}", text::message(&e.to_string())),
    }
    if let Some(Err(e)) = written {
        let dir = reports.join(&sc.name);
        say!(
            "error: {name}: cannot write the report folder {}: {}",
            dir.display(),
            files::plain_io_error(&e)
        );
        tally.unwritten += 1;
    }
    for r in &outcome.checks {
        out.line(&report::console::check_line(&sc.name, r));
        tally.add(r.verdict);
    }
    if let Ok(traj) = &outcome.run {
        for r in &sc.records {
            let value = validate::record_value(r, traj);
            out.line(&report::console::record_line(&sc.name, r, &value));
        }
        if events && !sc.phases.is_empty() {
            for line in report::console::events_table(&sc.name, traj) {
                out.line(&line);
            }
        }
    }
    outcome.run.is_err()
}

fn split_studies(
    files: &[PathBuf],
    options: &scenario::LoadOptions,
) -> Result<(Vec<study::Study>, Vec<PathBuf>), ExitCode> {
    let mut studies = Vec::new();
    let mut rest = Vec::new();
    let mut bad = false;
    for f in files {
        match study::load(f, options) {
            Ok(Some(s)) => studies.push(s),
            Ok(None) => rest.push(f.clone()),
            // A scenario's own errors are reported when it is loaded as a scenario.
            Err(e) if scenario::load_with(f, options).is_err() => {
                let _ = e;
                rest.push(f.clone());
            }
            Err(e) => {
                say!("{e}");
                bad = true;
            }
        }
    }
    if bad {
        Err(ExitCode::from(2))
    } else {
        Ok((studies, rest))
    }
}

/// Run each study into `reports/<study>/`; one closing line per study.
/// The console line of a finished study (or shard, or merge): its member counts and table.
fn study_line(
    name: &str,
    shard: &str,
    verb: &str,
    c: &study::output::Counts,
    dir: &Path,
) -> String {
    format!(
        "study {}{shard}: {verb}{}, {} ok, {} refused, {} failed, {} with warnings -> {}",
        text::escape_controls(name),
        text::counted(c.members(), "member"),
        c.ok,
        c.refused,
        c.failed,
        c.warned,
        dir.join("study.csv").display()
    )
}

fn run_studies(
    studies: &[study::Study],
    options: &scenario::LoadOptions,
    reports: &Path,
    jobs: usize,
    shard: Option<study::shard::Shard>,
) -> ExitCode {
    let names: Vec<&str> = studies.iter().map(|s| s.name.as_str()).collect();
    let unique: std::collections::BTreeSet<&str> = names.iter().copied().collect();
    if unique.len() != names.len() {
        say!("error: two studies would write the same report folder: give each a `study.name`");
        return ExitCode::from(2);
    }
    let _lock = match claim_reports(reports) {
        Ok(lock) => lock,
        Err(code) => return code,
    };
    let mut out = Printer::new(std::io::stdout().lock());
    let mut code = ExitCode::SUCCESS;
    let mut tally = Tally::default();
    for s in studies {
        match study::run_shard(s, options, jobs, reports, shard) {
            Ok(ran) => {
                let c = ran.counts;
                let shard = shard.map_or(String::new(), |sh| format!(" shard {}/{}", sh.k, sh.n));
                out.line(&study_line(&s.name, &shard, "", &c, &ran.dir));
                print_study_checks(&mut out, &mut tally, &s.name, &ran.checks);
            }
            Err(e) => {
                say!(
                    "error: study {}: cannot write its report folder: {}",
                    text::escape_controls(&s.name),
                    files::plain_io_error(&e)
                );
                code = ExitCode::from(1);
            }
        }
    }
    studies_end(out, tally, code)
}

/// The verdicts of a study's checks, one console line each, counted in `tally`.
fn print_study_checks(
    out: &mut Printer<std::io::StdoutLock<'_>>,
    tally: &mut Tally,
    name: &str,
    checks: &[validate::CheckResult],
) {
    for r in checks {
        out.line(&report::console::check_line(name, r));
        tally.add(r.verdict);
    }
}

/// The closing tally of the studies' checks (when they have any); exit 1 when one failed.
fn studies_end(
    mut out: Printer<std::io::StdoutLock<'_>>,
    tally: Tally,
    code: ExitCode,
) -> ExitCode {
    if tally != Tally::default() {
        out.line(&tally.closing_line());
    }
    out.finish();
    if tally.failed > 0 {
        ExitCode::from(1)
    } else {
        code
    }
}

/// `wingrange merge`: each study's shards into its report folder.
fn merge(studies: &[PathBuf], reports: &Path, options: &scenario::LoadOptions) -> ExitCode {
    let _lock = match report::lock_reports(reports) {
        Ok(lock) => lock,
        Err(e) => {
            say!("error: {e}");
            return ExitCode::from(1);
        }
    };
    let mut out = Printer::new(std::io::stdout().lock());
    let mut code = ExitCode::SUCCESS;
    let mut tally = Tally::default();
    for f in studies {
        let s = match study::load(f, options) {
            Ok(Some(s)) => s,
            Ok(None) => {
                say!("error: {} has no `study:` block", f.display());
                code = ExitCode::from(2);
                continue;
            }
            Err(e) => {
                say!("{e}");
                code = ExitCode::from(2);
                continue;
            }
        };
        match study::merge(&s, reports) {
            Ok(ran) => {
                let c = ran.counts;
                out.line(&study_line(&s.name, "", "merged ", &c, &ran.dir));
                print_study_checks(&mut out, &mut tally, &s.name, &ran.checks);
            }
            Err(e) => {
                say!("error: {}", text::message(&e));
                code = ExitCode::from(1);
            }
        }
    }
    studies_end(out, tally, code)
}

/// The scenario files `paths` name (folders searched), or the exit code of bad input after
/// saying why there are none.
fn scenario_files(paths: &[PathBuf], allow_outside_tree: bool) -> Result<Vec<PathBuf>, ExitCode> {
    suite::scenario_files(paths, allow_outside_tree).map_err(|e| {
        say!("error: {}", text::message(&e));
        ExitCode::from(2)
    })
}

fn check(paths: &[PathBuf], allow_outside_tree: bool, set: &[Override]) -> ExitCode {
    let options = &load_options(allow_outside_tree);
    // Folders are searched as `run` searches them, so `check DIR` checks what `run DIR` runs.
    let files = match scenario_files(paths, allow_outside_tree) {
        Ok(f) => f,
        Err(code) => return code,
    };
    let mut bad = false;
    let mut out = Printer::new(std::io::stdout().lock());
    for f in &files {
        match load_with_overrides(f, options, set) {
            Ok(sc) => match study::load(f, options) {
                Ok(Some(s)) => out.line(&format!(
                    "ok: {} ({}, {}; study {}: {} members, {})",
                    f.display(),
                    text::counted(sc.phases.len(), "phase"),
                    text::counted(sc.checks.len(), "check"),
                    text::escape_controls(&s.name),
                    s.members,
                    text::counted(s.expect.len(), "check")
                )),
                Ok(None) => out.line(&format!(
                    "ok: {} ({}, {})",
                    f.display(),
                    text::counted(sc.phases.len(), "phase"),
                    text::counted(sc.checks.len(), "check")
                )),
                Err(e) => {
                    say!("{e}");
                    bad = true;
                }
            },
            Err(e) => {
                say!("{e}");
                bad = true;
            }
        }
    }
    if bad {
        ExitCode::from(2)
    } else {
        ExitCode::SUCCESS
    }
}

/// The models `inspect` reads: the vehicle and thrust program (from their own files, else
/// from the scenario) and the atmosphere (the option's, else the scenario's, else U.S. 1976).
fn inspected_models(
    args: &InspectArgs,
) -> Result<
    (
        Option<scenario::Vehicle>,
        Option<wingrange::propulsion::ThrustProgram>,
        wingrange::atmosphere::AtmosphereModel,
    ),
    String,
> {
    use wingrange::atmosphere::AtmosphereModel;
    let scenario = match &args.scenario {
        Some(f) => Some(scenario::load(f).map_err(|e| e.to_string())?),
        None => None,
    };
    let vehicle = match (&args.vehicle, &scenario) {
        (Some(f), _) => Some(scenario::load_vehicle(f).map_err(|e| e.to_string())?),
        (None, Some(sc)) => Some(sc.vehicle.clone()),
        (None, None) => None,
    };
    let program = match (&args.propulsion, &scenario) {
        (Some(f), _) => {
            let propellant = vehicle.as_ref().map(|v| v.propellant_kg);
            Some(scenario::load_program(f, propellant).map_err(|e| e.to_string())?)
        }
        (None, Some(sc)) => Some(sc.program.clone()),
        (None, None) => None,
    };
    let atmosphere = match (args.atmosphere, &scenario) {
        (Some(AtmosphereArg::Us1976), _) | (None, None) => AtmosphereModel::UsStandard1976,
        (Some(AtmosphereArg::Naca1925), _) => AtmosphereModel::Naca1925,
        (Some(AtmosphereArg::Vacuum), _) => AtmosphereModel::Vacuum,
        (None, Some(sc)) => sc.atmosphere,
    };
    Ok((vehicle, program, atmosphere))
}

fn inspect(args: &InspectArgs) -> Result<String, String> {
    use wingrange::inspect as series;
    let (vehicle, program, atmosphere) = inspected_models(args)?;
    // `start:end:step` in the option's unit, or a range with units, `0 ft..40 km step 2 km`.
    let machs = || match args.mach.contains("..") {
        true => study::sweep::range_si(&args.mach, wingrange::units::Dimension::default())
            .map_err(|e| format!("--mach: {e}")),
        false => series::Range::parse(&args.mach).map(|r| r.points()),
    };
    let altitudes = || match args.altitude.contains("..") {
        true => {
            study::sweep::range_si(&args.altitude, wingrange::units::Dimension::new(1, 0, 0, 0))
                .map_err(|e| format!("--altitude: {e}"))
        }
        false => series::Range::parse(&args.altitude).map(|r| r.points()),
    };
    let alphas: Vec<f64> = args
        .alpha
        .split(',')
        .map(|a| {
            a.trim()
                .parse::<f64>()
                .map_err(|_| format!("--alpha: '{a}' is not a number"))
        })
        .collect::<Result<_, _>>()?;
    let need_vehicle = || {
        vehicle
            .as_ref()
            .ok_or("give --vehicle or --scenario".to_string())
    };
    let build_up = || need_vehicle().and_then(|v| series::build_up(&v.aerodynamics).cloned());
    let geometry =
        || need_vehicle().and_then(|v| v.geometry.ok_or("the vehicle has no full geometry".into()));
    let table = match args.what {
        What::Atmosphere => series::atmosphere(atmosphere, &altitudes()?),
        What::Thrust => {
            let p = program.as_ref().ok_or("give --propulsion or --scenario")?;
            series::thrust(p, atmosphere, &altitudes()?)
        }
        What::Drag | What::Lift => {
            let aero = &need_vehicle()?.aerodynamics;
            let table = match args.what {
                What::Drag => series::drag_of(aero, &machs()?, alphas[0].to_radians()),
                _ => series::lift_of(aero, &machs()?, &alphas),
            };
            let note = series::reference_area_note(aero);
            return Ok(match args.format {
                Format::Csv => format!("# {note}\n{}", table.to_csv()),
                Format::Table => format!("{note}\n{}", table.to_table(6)),
            });
        }
        What::MaxLd => series::max_lift_to_drag(&build_up()?, &machs()?),
        What::CenterOfPressure => series::center_of_pressure(&geometry()?, &machs()?),
        What::FinArea => series::fin_area_required(&machs()?, 60f64.to_radians()),
        What::Table => {
            return series::aerodynamics_tables_yaml(&build_up()?, &machs()?, &alphas);
        }
    };
    Ok(match args.format {
        Format::Csv => table.to_csv(),
        Format::Table => table.to_table(6),
    })
}

/// The thesis figures and the figures of the studies with results into `<reports>/figures/`,
/// and `<reports>/report.pdf`; the notes say which figures could not be drawn.
fn write_figures_and_pdf(
    reports: &Path,
    scenarios: &Path,
    outcomes: &[suite::Outcome],
    tally: &Tally,
) -> std::io::Result<Vec<String>> {
    let drawn = report::write_thesis_figures(&reports.join("figures"), scenarios, outcomes)?;
    let (mut studies, mut study_notes) = (Vec::new(), Vec::new());
    for f in study::in_report::bundled(scenarios) {
        match study::in_report::section(&f, &load_options(false), reports) {
            Ok(s) => studies.push(s),
            Err(note) => study_notes.push(note),
        }
    }
    report::write_study_figures(&reports.join("figures"), &studies)?;
    let info = report::pdf::ReportInfo {
        version: env!("CARGO_PKG_VERSION").to_string(),
        date: report_date(),
        revision: git(&["rev-parse", "--short=12", "HEAD"]),
        tally: tally.closing_line(),
        notes: drawn.notes.clone(),
        studies,
        study_notes,
    };
    // The PDF's tables list the scenarios run; the `relative_to` bases flown for them
    // (`suite::load_all` puts them last) drew their figures only.
    let run = outcomes.iter().take_while(|o| !o.reference).count();
    report::write_pdf_report(
        &reports.join("report.pdf"),
        &info,
        &outcomes[..run],
        &drawn.charts,
    )?;
    Ok(drawn.notes)
}

/// The report's date: SOURCE_DATE_EPOCH, else the date of the checked-out commit, else none
/// (never the clock, so that the same inputs give the same PDF).
fn report_date() -> String {
    let epoch = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .or_else(|| git(&["log", "-1", "--format=%ct"]));
    epoch
        .and_then(|e| e.trim().parse::<i64>().ok())
        .map(report::pdf::date_from_unix)
        .unwrap_or_default()
}

/// The trimmed output of `git args`, if git runs and succeeds.
fn git(args: &[&str]) -> Option<String> {
    let out = std::process::Command::new("git").args(args).output().ok()?;
    let text = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (out.status.success() && !text.is_empty()).then_some(text)
}

/// `wingrange run`: the shard and the `--set` overrides read, then [`run`] with no figures.
fn run_command(
    paths: &[PathBuf],
    reports: &Path,
    settings: RunSettings,
    allow_outside_tree: bool,
    set: &[String],
    shard: Option<String>,
) -> ExitCode {
    let shard = match shard.as_deref().map(study::shard::Shard::parse) {
        None => None,
        Some(Ok(sh)) => Some(sh),
        Some(Err(e)) => {
            say!("error: {}", text::message(&e));
            return ExitCode::from(2);
        }
    };
    match overrides(set) {
        Ok(set) => run(
            paths,
            reports,
            settings,
            allow_outside_tree,
            &set,
            shard,
            After::Nothing,
        ),
        Err(code) => code,
    }
}

/// `text` printed to standard output (ending quietly on a closed pipe), or its error to
/// standard error with exit code `error_code`.
fn printed(text: Result<String, String>, error_code: u8) -> ExitCode {
    match text {
        Ok(text) => {
            let mut out = Printer::new(std::io::stdout().lock());
            out.text(&text);
            out.finish();
            ExitCode::SUCCESS
        }
        Err(e) => {
            say!("{e}");
            ExitCode::from(error_code)
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        None => run(
            &[],
            Path::new("reports"),
            RunSettings {
                jobs: default_jobs(),
                events: false,
                plots: report::PlotFiles::Both,
            },
            false,
            &[],
            None,
            After::FiguresAndPdf {
                scenarios: Path::new("scenarios"),
            },
        ),
        Some(Command::Report {
            paths,
            reports,
            jobs,
            scenarios,
            allow_outside_tree,
        }) => run(
            &paths,
            &reports,
            RunSettings {
                jobs: jobs.unwrap_or_else(default_jobs),
                events: false,
                plots: report::PlotFiles::Both,
            },
            allow_outside_tree,
            &[],
            None,
            After::FiguresAndPdf {
                scenarios: &scenarios,
            },
        ),
        Some(Command::Run {
            paths,
            reports,
            jobs,
            allow_outside_tree,
            set,
            shard,
            events,
            plots,
        }) => {
            let settings = RunSettings {
                jobs: jobs.unwrap_or_else(default_jobs),
                events,
                plots,
            };
            run_command(&paths, &reports, settings, allow_outside_tree, &set, shard)
        }
        Some(Command::Merge {
            studies,
            reports,
            allow_outside_tree,
        }) => merge(&studies, &reports, &load_options(allow_outside_tree)),
        Some(Command::Check {
            files,
            allow_outside_tree,
            set,
        }) => match overrides(&set) {
            Ok(set) => check(&files, allow_outside_tree, &set),
            Err(code) => code,
        },
        Some(Command::Inspect(args)) => printed(inspect(&args), 2),
        Some(Command::Schema) => printed(
            serde_json::to_string_pretty(&scenario::json_schema())
                .map(|json| json + "\n")
                .map_err(|e| format!("error: {e}")),
            1,
        ),
    }
}
