//! Compute-only time of one trajectory: `cargo run --release --example trajectory_time --
//! <scenario.yaml> [repeats] [exact|tabulated] [tolerance]` loads the scenario once,
//! simulates it `repeats` times (default 201) and prints, as JSON, the median wall time per
//! trajectory in seconds, the RHS evaluations of one trajectory (integration and event
//! location), its stored samples, and the last sample's time, range and altitude. Used by
//! `bench/peer/peer.py`. `tabulated` evaluates the vehicle's build-up from its table
//! (`build_up: { evaluation: tabulated }`); a tolerance sets the solver's rtol and atol.

use std::path::Path;
use std::time::Instant;
use wingrange::aero::{AeroModel, Evaluation};
use wingrange::scenario::load;
use wingrange::sim::simulate;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let file = args
        .get(1)
        .expect("usage: trajectory_time <scenario.yaml> [repeats]");
    let repeats: usize = args.get(2).map_or(201, |r| r.parse().expect("repeats"));
    let mut sc = load(Path::new(file)).unwrap_or_else(|e| panic!("{e}"));
    if args.get(3).is_some_and(|a| a == "tabulated")
        && let AeroModel::BuildUp(b) = &mut sc.vehicle.aerodynamics.model
    {
        b.evaluation = Evaluation::Tabulated;
    }
    if let Some(tolerance) = args.get(4) {
        sc.solver.rtol = tolerance.parse().expect("tolerance");
        sc.solver.atol = sc.solver.rtol;
    }
    let mut times = Vec::with_capacity(repeats);
    let mut last = None;
    for _ in 0..repeats {
        let t0 = Instant::now();
        let t = simulate(std::hint::black_box(&sc)).unwrap_or_else(|e| panic!("{e}"));
        times.push(t0.elapsed().as_secs_f64());
        last = Some(std::hint::black_box(t));
    }
    times.sort_by(f64::total_cmp);
    let t = last.expect("at least one repeat");
    let rhs: u64 = t
        .phases
        .iter()
        .map(|p| p.stats.rhs_evaluations + p.event_location_stats.rhs_evaluations)
        .sum();
    let end = t.samples.last().expect("a sample");
    println!(
        "{{\"median_s\": {:e}, \"repeats\": {repeats}, \"samples\": {}, \"rhs\": {rhs}, \
         \"end_time_s\": {:.12e}, \"end_range_m\": {:.12e}, \"end_altitude_m\": {:.12e}}}",
        times[repeats / 2],
        t.samples.len(),
        end.time_s,
        end.state.range_m,
        end.state.altitude_m
    );
    if args.get(5).is_some_and(|a| a == "events") {
        for e in &t.events {
            let s = &e.sample.state;
            println!(
                "{:>16} t {:.12e} s  altitude {:.12e} m  range {:.12e} m  V {:.12e} m/s",
                e.name, e.sample.time_s, s.altitude_m, s.range_m, s.velocity_m_s
            );
        }
    }
}
