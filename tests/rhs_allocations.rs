//! The right-hand side allocates nothing: a counting global allocator counts the heap
//! allocations made on this test's thread while the equations of motion are evaluated, for
//! every guidance mode, with and without a burning segment, on the thesis's build-up and
//! tabulated vehicles (the build-up evaluated exactly and from its table; declared one- and
//! two-dimensional tables, in one cell and over the whole range), across the speed range and
//! both parts of the U.S. 1976 atmosphere
//! (issue 13: a study runs millions of these calls).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::Path;
use wingrange::aero::{AeroModel, Evaluation, IncidencePiece, MachPiece};
use wingrange::atmosphere::Piece;
use wingrange::guidance::Mode;
use wingrange::scenario::{Scenario, Schedule, ScheduleAxis, load};
use wingrange::sim::State;
use wingrange::sim::dynamics::{Dynamics, Environment, PhaseSchedule, Scaling, StateVector};

/// The system allocator, counting the allocations of threads that asked to be counted.
struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn note_allocation() {
    // `try_with`: the thread-locals may already be gone while a thread ends.
    let counting = COUNTING.try_with(Cell::get).unwrap_or(false);
    if counting {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
    }
}

// SAFETY: every call is forwarded unchanged to `System`; counting touches only const
// thread-locals, which never allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note_allocation();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note_allocation();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note_allocation();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Allocations made on this thread by `f`.
fn allocations_in(f: impl FnOnce()) -> u64 {
    ALLOCATIONS.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.with(Cell::get)
}

fn scenario(file: &str) -> Scenario {
    load(Path::new(file)).unwrap_or_else(|e| panic!("{e}"))
}

/// States over the flight envelope: altitudes in both parts of the atmosphere, speeds from
/// rest through the transonic bridge to hypersonic, climbing and descending.
fn envelope(launch_mass_kg: f64) -> Vec<State> {
    let mut states = Vec::new();
    for altitude_m in [0.0, 9_000.0, 30_000.0, 85_000.0, 120_000.0, 400_000.0] {
        for velocity_m_s in [0.0, 150.0, 330.0, 800.0, 2_000.0] {
            for theta_deg in [90.0, 20.0, -10.0_f64] {
                states.push(State {
                    range_m: 1_000.0,
                    altitude_m,
                    velocity_m_s,
                    flight_path_angle_rad: theta_deg.to_radians(),
                    mass_kg: 0.7 * launch_mass_kg,
                    impulse_n_s: 1e6,
                });
            }
        }
    }
    states
}

/// Every mode, every segment of the program (and none), every state of the envelope:
/// returns the number of evaluations made and the allocations they made. The first pass
/// over the envelope is not counted: the atmosphere builds its tables once per process, on
/// first use (`OnceLock`); what is asserted is the cost of every call after that.
fn evaluate_everywhere(sc: &Scenario) -> (u64, u64) {
    let scaling = Scaling {
        mass_kg: sc.vehicle.launch_mass_kg,
    };
    let environment = Environment {
        atmosphere: sc.atmosphere,
        earth: &sc.earth,
        aerodynamics: &sc.vehicle.aerodynamics,
    };
    let modes = [
        Mode::Vertical,
        Mode::Fixed { alpha_rad: 0.05 },
        Mode::HoldFlightPath,
        Mode::MaxLiftDrag,
        Mode::LoadLimited { load_factor: 3.0 },
        Mode::TurnAtRate { rate_rad_s: -0.02 },
        Mode::Scheduled,
        Mode::Attitude,
    ];
    let table = Schedule {
        axis: ScheduleAxis::Elapsed,
        at: vec![0.0, 50.0],
        angle_rad: vec![0.1, 0.8],
    };
    let schedule = Some(PhaseSchedule {
        schedule: &table,
        phase_start_s: 0.0,
    });
    let segments: Vec<_> = sc.program.segments.iter().map(Some).chain([None]).collect();
    let vectors: Vec<StateVector> = envelope(scaling.mass_kg)
        .iter()
        .map(|s| scaling.to_vector(s))
        .collect();
    // The whole profile, and one piece of it continued past its bounds (a leg's).
    let airs = [
        Piece::whole(environment.atmosphere),
        Piece::at(environment.atmosphere, 30_000.0, true, true),
    ];
    // The whole Mach range, and the transonic piece between the bridge's ends continued.
    let mach_pieces = [
        MachPiece::WHOLE,
        MachPiece::at(&[0.8, 1.0, 1.2, 1.25], 1.1, || true),
    ];
    // The whole incidence range, and the cell of a declared table between 5 and 10 deg.
    let incidence_pieces = [
        IncidencePiece::WHOLE,
        IncidencePiece::at(&[0.0, 5f64.to_radians(), 10f64.to_radians()], 0.1, || true),
    ];
    let pass = |sum: &mut f64| -> u64 {
        let mut dy = StateVector::zeros();
        let mut evaluations = 0;
        for &mode in &modes {
            for &segment in &segments {
                let pieces = airs.into_iter().zip(mach_pieces).zip(incidence_pieces);
                for ((air, mach_piece), incidence_piece) in pieces {
                    let dynamics = Dynamics {
                        environment,
                        air,
                        mach_piece,
                        incidence_piece,
                        mode,
                        segment,
                        scaling,
                        schedule,
                    };
                    for (k, y) in vectors.iter().enumerate() {
                        dynamics.vector_derivative(k as f64, y, &mut dy);
                        *sum += dy.sum();
                        evaluations += 1;
                    }
                }
            }
        }
        evaluations
    };
    let mut sum = 0.0;
    pass(&mut sum);
    let mut evaluations = 0;
    let allocations = allocations_in(|| evaluations = pass(&mut sum));
    std::hint::black_box(sum);
    (evaluations, allocations)
}

#[test]
fn the_right_hand_side_makes_no_heap_allocation() {
    for file in [
        "scenarios/thesis/vertical-a-case-iii.yaml",
        "scenarios/thesis/horizontal-a-case-i.yaml",
        "bench/peer/dropped-sphere.yaml",
        "tests/cases/coarse-tables-climb.yaml",
    ] {
        for evaluation in [Evaluation::Exact, Evaluation::Tabulated] {
            let mut sc = scenario(file);
            if let AeroModel::BuildUp(b) = &mut sc.vehicle.aerodynamics.model {
                b.evaluation = evaluation;
            }
            let (evaluations, allocations) = evaluate_everywhere(&sc);
            assert!(evaluations >= 400, "{file}: only {evaluations} evaluations");
            assert_eq!(
                allocations, 0,
                "{file} ({evaluation:?}): {allocations} heap allocations in {evaluations} \
                 right-hand-side calls"
            );
        }
    }
}

#[test]
fn the_counter_sees_an_allocation() {
    // The counter itself can fail: a vector of one element allocates.
    let n = allocations_in(|| {
        let v = vec![std::hint::black_box(1u8)];
        std::hint::black_box(&v);
    });
    assert!(n >= 1, "the counting allocator saw {n} allocations");
}
