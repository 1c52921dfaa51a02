//! The build-up aerodynamics of configurations A-D: continuity, symmetry, the thesis's
//! closed forms, the maximum-L/D condition, tables written from the build-up, and pinned
//! series of C_D0, L/D_max and the centre of pressure.

use std::path::Path;
use wingrange::aero::{AeroModel, BuildUp};
use wingrange::inspect::{self, sea_level_condition};
use wingrange::scenario::{Vehicle, load_str, load_vehicle};
use wingrange::units::significant;

fn vehicle(config: char) -> Vehicle {
    let file = format!("scenarios/vehicles/config-{config}.yaml");
    match load_vehicle(Path::new(&file)) {
        Ok(v) => v,
        Err(e) => panic!("{e}"),
    }
}

fn build_up(v: &Vehicle) -> &BuildUp {
    match &v.aerodynamics.model {
        AeroModel::BuildUp(b) => b,
        AeroModel::Tables(_) => panic!("{} uses tables", v.name),
    }
}

const CONFIGS: [char; 4] = ['a', 'b', 'c', 'd'];

#[test]
fn drag_and_lift_are_finite_and_continuous_from_mach_0_to_10() {
    for config in CONFIGS {
        let v = vehicle(config);
        let b = build_up(&v);
        for alpha_deg in [0.0, 6.0, 14.0] {
            let alpha = f64::to_radians(alpha_deg);
            let cd = |m: f64| b.drag(&sea_level_condition(m, alpha)).total();
            let cl = |m: f64| b.lift(m, alpha);
            let mut previous = (cd(0.0), cl(0.0));
            for k in 1..=10_000 {
                let m = k as f64 * 1e-3;
                let now = (cd(m), cl(m));
                assert!(now.0.is_finite() && now.1.is_finite(), "{config} M {m}");
                // A Lipschitz bound: no jump anywhere on the 0.001 grid.
                assert!(
                    (now.0 - previous.0).abs() < 0.02,
                    "{config} C_D jumps at M {m}"
                );
                assert!(
                    (now.1 - previous.1).abs() < 0.05,
                    "{config} C_L jumps at M {m}"
                );
                previous = now;
            }
            for joint in [0.8, 1.0, 1.2] {
                let (lo, hi) = (joint - 1e-9, joint + 1e-9);
                assert!((cd(lo) - cd(hi)).abs() < 1e-6, "{config} C_D at M {joint}");
                assert!((cl(lo) - cl(hi)).abs() < 1e-6, "{config} C_L at M {joint}");
            }
        }
    }
}

#[test]
fn lift_is_odd_and_drag_even_in_incidence() {
    for config in CONFIGS {
        let v = vehicle(config);
        let b = build_up(&v);
        for m in [0.5, 0.95, 1.1, 2.0, 6.0] {
            for a in [0.02, 0.1, 0.24] {
                assert!((b.lift(m, -a) + b.lift(m, a)).abs() < 1e-15);
                let d = |x: f64| b.drag(&sea_level_condition(m, x)).total();
                assert!((d(-a) - d(a)).abs() < 1e-15);
            }
        }
    }
}

/// Section IV's formulas, written out independently: wing and tail wave drag
/// 0.0192/sqrt(M^2-1) on their areas, induced drag 0.00122 alpha^2/sqrt(M^2-1) (alpha in deg),
/// lift 0.070 alpha/sqrt(M^2-1), all converted to d^2 = 6.25 ft^2.
#[test]
fn supersonic_terms_follow_sections_iv_and_v() {
    let v = vehicle('a');
    let b = build_up(&v);
    for m in [1.5_f64, 2.0, 4.0, 8.0] {
        let beta = (m * m - 1.0).sqrt();
        let alpha_deg: f64 = 14.0;
        let d = b.drag(&sea_level_condition(m, alpha_deg.to_radians()));
        assert!((d.wing_wave - 0.0192 / beta * 20.0 / 6.25).abs() < 1e-12);
        assert!((d.tail_wave - 0.0192 / beta * 92.0 / 6.25).abs() < 1e-12);
        let induced = 4.0 * (std::f64::consts::PI / 180.0).powi(2) * alpha_deg * alpha_deg / beta;
        assert!((d.wing_induced - induced * 20.0 / 6.25).abs() < 1e-12);
        let lift = 4.0 * alpha_deg.to_radians() / beta * 20.0 / 6.25;
        assert!((b.lift(m, alpha_deg.to_radians()) - lift).abs() < 1e-12);
        assert!((d.wing_friction - 0.002 * 20.0 / 6.25).abs() < 1e-12);
    }
}

/// Section V: at the incidence of maximum L/D the induced drag equals the parasite drag,
/// unless alpha_max holds the wing first.
#[test]
fn maximum_lift_to_drag_has_induced_equal_to_parasite_drag() {
    for config in ['a', 'b', 'c'] {
        let v = vehicle(config);
        let b = build_up(&v);
        let alpha_max = v.wing_alpha_max_rad.unwrap_or(f64::NAN);
        for m in [1.3, 1.5, 2.0, 4.0, 8.0] {
            let c = sea_level_condition(m, 0.0);
            let Some(alpha) = b.alpha_for_max_lift_to_drag(&c) else {
                panic!("{config} M {m}: no maximum");
            };
            let at = wingrange::aero::FlightCondition {
                alpha_rad: alpha,
                ..c
            };
            let d = b.drag(&at);
            if alpha < alpha_max - 1e-12 {
                assert!((d.wing_induced - d.zero_lift()).abs() < 1e-12 * d.zero_lift());
            } else {
                assert!(d.wing_induced <= d.zero_lift());
            }
            // L/D there beats L/D at nearby incidences.
            let ld = |a: f64| {
                b.lift(m, a)
                    / b.drag(&wingrange::aero::FlightCondition { alpha_rad: a, ..c })
                        .total()
            };
            assert!(
                ld(alpha) >= ld(alpha * 0.95)
                    && (alpha >= alpha_max || ld(alpha) >= ld(alpha * 1.05))
            );
        }
    }
}

/// A table written from the build-up, read back as a vehicle, reproduces the build-up at its
/// grid points (to the 8 significant digits it is written with).
#[test]
fn build_up_written_as_tables_reads_back() {
    let v = vehicle('a');
    let b = build_up(&v);
    let machs = [0.0, 0.5, 0.9, 1.1, 1.5, 2.0, 4.0, 8.0];
    let alphas = [-4.0, 0.0, 4.0, 8.0, 14.0];
    let tables =
        inspect::aerodynamics_tables_yaml(b, &machs, &alphas).unwrap_or_else(|e| panic!("{e}"));
    let yaml = format!(
        "vehicle:\n  name: A from tables\n  body: {{ length: 35 ft, diameter: 2.5 ft }}\n  mass: {{ structure: 4500 lb, propellant: 10500 lb }}\n{}\ninitial: {{ altitude: 1 km }}\nphases:\n  - {{ name: up, guidance: vertical, until: [ apogee ] }}\n",
        tables
            .lines()
            .filter(|l| !l.starts_with('#'))
            .map(|l| format!("  {l}\n"))
            .collect::<String>()
    );
    let sc = match load_str(Path::new("tests/tables.yaml"), &yaml) {
        Ok(sc) => sc,
        Err(e) => panic!("{e}\n{yaml}"),
    };
    for &m in &machs {
        for &a in &alphas {
            let c = sea_level_condition(m, f64::to_radians(a));
            let (cd, cl) = sc.vehicle.aerodynamics.coefficients(&c);
            let expected = (b.drag(&c).total(), b.lift(m, c.alpha_rad));
            assert!(
                (cd - expected.0).abs() <= 1e-7 * expected.0.abs(),
                "C_D at M {m}, {a} deg"
            );
            assert!(
                (cl - expected.1).abs() <= 1e-7 * expected.1.abs().max(1e-12),
                "C_L at M {m}, {a} deg"
            );
        }
    }
}

/// Regression pins of the series the figure reports draw (Figs 5, 11-14, 17), 6 digits.
#[test]
fn aerodynamic_series_match_their_snapshots() {
    let machs = [0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0];
    for config in CONFIGS {
        let v = vehicle(config);
        let b = build_up(&v);
        let mut text =
            String::from("mach cd0 alpha_max_ld_deg max_l_over_d center_of_pressure_m\n");
        let geometry = v
            .geometry
            .unwrap_or_else(|| panic!("{config} has geometry"));
        for &m in &machs {
            let c = sea_level_condition(m, 0.0);
            let alpha = b
                .alpha_for_max_lift_to_drag(&c)
                .map_or(f64::NAN, f64::to_degrees);
            let ld = b.max_lift_to_drag(&c).unwrap_or(f64::NAN);
            let cp = if m > 1.0 {
                wingrange::stability::center_of_pressure_m(
                    &geometry,
                    m,
                    wingrange::stability::nose_lift_slope_on_d2(),
                )
            } else {
                f64::NAN
            };
            text.push_str(&format!(
                "{m} {} {} {} {}\n",
                significant(b.drag(&c).zero_lift(), 6),
                significant(alpha, 6),
                significant(ld, 6),
                significant(cp, 6)
            ));
        }
        let mut settings = insta::Settings::clone_current();
        settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
        settings.set_prepend_module_to_snapshot(false);
        settings.bind(|| insta::assert_snapshot!(format!("aero__config-{config}"), text));
    }
}
