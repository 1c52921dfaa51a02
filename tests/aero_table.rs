//! The tabulated build-up (`build_up: { evaluation: tabulated }`, `aero::buildup_table`)
//! against the exact one: its interpolation error over a dense off-grid Mach sample for
//! configurations A-D under every component model, the incidence exact, the guidance
//! laws' closed forms, and the exact build-up above the table.
//!
//! `cargo test --test aero_table -- --nocapture` prints the measured errors (quoted in
//! docs/models.md).

use std::path::Path;
use wingrange::aero::base_pressure::BaseCorrelation;
use wingrange::aero::buildup::{
    BuildUpOptions, LINEAR_THEORY_INDUCED_FACTOR, NoseWave, SkinFriction,
    THESIS_PRINTED_INDUCED_FACTOR,
};
use wingrange::aero::{AeroModel, Aerodynamics, BuildUp, Evaluation, FlightCondition};
use wingrange::scenario::load_vehicle;

fn geometry(config: char) -> wingrange::geometry::Geometry {
    let file = format!("scenarios/vehicles/config-{config}.yaml");
    let v = load_vehicle(Path::new(&file)).unwrap_or_else(|e| panic!("{e}"));
    match &v.aerodynamics.model {
        AeroModel::BuildUp(b) => b.geometry,
        AeroModel::Tables(_) => panic!("{file} uses tables"),
    }
}

fn build_up(config: char, options: BuildUpOptions) -> BuildUp {
    BuildUp::new(geometry(config), &options).unwrap_or_else(|e| panic!("{e}"))
}

fn options(evaluation: Evaluation) -> BuildUpOptions {
    BuildUpOptions {
        friction: SkinFriction::Constant(0.002),
        base: BaseCorrelation::Love1957,
        nose: NoseWave::TaylorMaccoll,
        induced_factor: LINEAR_THEORY_INDUCED_FACTOR,
        evaluation,
    }
}

/// Mach numbers from 0 to 10 that fall between the table's nodes (a step incommensurate
/// with the node spacing), and the nodes' neighbourhoods of the bridge's ends.
fn dense_machs() -> Vec<f64> {
    let mut m: Vec<f64> = (0..=27_000).map(|k| k as f64 * 3.7e-4).collect();
    for edge in [0.8, 1.0, 1.2, 1.25] {
        m.extend((1..=50).flat_map(|k| [edge - k as f64 * 1e-5, edge + k as f64 * 1e-5]));
    }
    m.retain(|x| *x <= 10.0);
    m
}

/// The largest relative errors of C_D (at alpha 0, 4 and 14 deg) and C_L (at 4 deg) of the
/// tabulated build-up against the exact one, with the Mach numbers where they occur, at
/// flight condition `condition(M, alpha)`.
fn worst_errors(
    exact: &BuildUp,
    tabulated: &BuildUp,
    condition: impl Fn(f64, f64) -> FlightCondition,
) -> ((f64, f64), (f64, f64)) {
    let (mut cd_worst, mut cl_worst) = ((0.0, 0.0), (0.0, 0.0));
    for m in dense_machs() {
        for alpha_deg in [0.0_f64, 4.0, 14.0] {
            let c = condition(m, alpha_deg.to_radians());
            let (cd_e, cl_e) = exact.coefficients(&c);
            let (cd_t, cl_t) = tabulated.coefficients(&c);
            let cd_rel = (cd_t - cd_e).abs() / cd_e.abs();
            if cd_rel > cd_worst.0 {
                cd_worst = (cd_rel, m);
            }
            if alpha_deg == 4.0 && cl_e != 0.0 {
                let cl_rel = (cl_t - cl_e).abs() / cl_e.abs();
                if cl_rel > cl_worst.0 {
                    cl_worst = (cl_rel, m);
                }
            }
        }
    }
    (cd_worst, cl_worst)
}

/// The measured worst errors (see the printout), rounded up once: the test fails if a
/// change to the table or the build-up makes the table worse than this.
const MAX_RELATIVE_ERROR: f64 = 1e-8;

#[test]
fn the_table_matches_the_exact_build_up_under_every_model() {
    let mut overall: f64 = 0.0;
    for config in ['a', 'b', 'c', 'd'] {
        for base in BaseCorrelation::ALL {
            for nose in [NoseWave::TaylorMaccoll, NoseWave::SlenderCone] {
                for induced in [LINEAR_THEORY_INDUCED_FACTOR, THESIS_PRINTED_INDUCED_FACTOR] {
                    let make = |evaluation| BuildUpOptions {
                        base,
                        nose,
                        induced_factor: induced,
                        ..options(evaluation)
                    };
                    let exact = build_up(config, make(Evaluation::Exact));
                    let tabulated = build_up(config, make(Evaluation::Tabulated));
                    let (cd, cl) = worst_errors(&exact, &tabulated, FlightCondition::sea_level);
                    println!(
                        "config {config} {base:?} {nose:?} k {induced:.2}: C_D {:.2e} at M {:.4}, C_L {:.2e} at M {:.4}",
                        cd.0, cd.1, cl.0, cl.1
                    );
                    overall = overall.max(cd.0).max(cl.0);
                }
            }
        }
    }
    println!("worst relative error: {overall:.2e}");
    assert!(overall <= MAX_RELATIVE_ERROR, "{overall:e}");
}

#[test]
fn reynolds_dependent_friction_stays_exact_at_every_altitude() {
    let make = |evaluation| BuildUpOptions {
        friction: SkinFriction::VanDriestII,
        ..options(evaluation)
    };
    let exact = build_up('a', make(Evaluation::Exact));
    let tabulated = build_up('a', make(Evaluation::Tabulated));
    for altitude_m in [0.0, 20e3, 60e3] {
        let air = wingrange::atmosphere::us1976(altitude_m);
        let (cd, cl) = worst_errors(&exact, &tabulated, |m, a| {
            FlightCondition::in_air(m, a, &air)
        });
        println!(
            "Van Driest II at {altitude_m} m: C_D {:.2e} at M {:.4}, C_L {:.2e}",
            cd.0, cd.1, cl.0
        );
        assert!(cd.0 <= MAX_RELATIVE_ERROR && cl.0 <= MAX_RELATIVE_ERROR);
    }
}

#[test]
fn the_guidance_inverse_problems_agree_with_the_exact_build_up() {
    let wrap = |b: BuildUp| Aerodynamics {
        reference_area_m2: 1.0,
        model: AeroModel::BuildUp(Box::new(b)),
    };
    let b = build_up('a', options(Evaluation::Exact));
    let exact = wrap(b.clone());
    let tabulated = wrap(build_up('a', options(Evaluation::Tabulated)));
    for m in [0.5, 1.1, 1.7, 3.3, 6.8] {
        let c = FlightCondition::sea_level(m, 0.0);
        let (exact, tabulated) = (exact.curves(&c), tabulated.curves(&c));
        let want = exact.incidence_for_lift(0.05, 0.5).unwrap();
        // The closed form gives the asked lift, and the drag there is the build-up's own.
        assert!((exact.lift(want) - 0.05).abs() <= 1e-15, "M {m}: {want}");
        let at = FlightCondition::sea_level(m, want);
        let (cd, cl) = exact.coefficients(want);
        let (cd_b, cl_b) = (b.drag(&at).total(), b.lift_at(&at));
        assert!((cd - cd_b).abs() <= 1e-15 * cd_b && (cl - cl_b).abs() <= 1e-15 * cl_b);
        let got = tabulated.incidence_for_lift(0.05, 0.5).unwrap();
        assert!(
            (got - want).abs() <= 1e-6 * want.abs(),
            "M {m}: {got} {want}"
        );
        assert_eq!(tabulated.incidence_for_lift(50.0, 0.5), None);
        let (want, got) = (
            exact.alpha_for_max_lift_to_drag_unlimited(),
            tabulated.alpha_for_max_lift_to_drag_unlimited(),
        );
        match (want, got) {
            (Some(w), Some(g)) => assert!((g - w).abs() <= 1e-6 * w, "M {m}: {g} {w}"),
            (None, None) => {}
            other => panic!("M {m}: {other:?}"),
        }
    }
}

#[test]
fn above_the_table_the_exact_build_up_is_used() {
    let exact = build_up('a', options(Evaluation::Exact));
    let tabulated = build_up('a', options(Evaluation::Tabulated));
    let c = FlightCondition::sea_level(12.0, 0.1);
    assert_eq!(exact.coefficients(&c), tabulated.coefficients(&c));
    assert!(tabulated.tabulated().is_some() && exact.tabulated().is_none());
}
