//! Compute-only time of one trajectory: `cargo run --release --example trajectory_time --
//! <scenario.yaml> [repeats]` loads the scenario once, simulates it `repeats` times (default
//! 201) and prints, as JSON, the median wall time per trajectory in seconds and the RHS
//! evaluations of one trajectory. Used by `bench/peer/peer.py`. A third argument `tabulated`
//! evaluates the vehicle's build-up from its table (`build_up: { evaluation: tabulated }`).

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
    let mut times = Vec::with_capacity(repeats);
    let mut samples = 0;
    for _ in 0..repeats {
        let t0 = Instant::now();
        let t = simulate(std::hint::black_box(&sc)).unwrap_or_else(|e| panic!("{e}"));
        times.push(t0.elapsed().as_secs_f64());
        samples = std::hint::black_box(t.samples.len());
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{{\"median_s\": {:e}, \"repeats\": {repeats}, \"samples\": {samples}}}",
        times[repeats / 2]
    );
}
