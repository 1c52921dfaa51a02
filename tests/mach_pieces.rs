//! Legs flown in one piece of the build-up's Mach range (`aero::MachPiece`): inside its
//! piece a leg's coefficients are the model's, the steps at the joins are not rejected,
//! results converge with the tolerance, a guidance switch that the joins make jump is
//! still taken, and on a fine table the legs are aimed at their cells' far nodes.

#[allow(dead_code)] // each test binary uses some of the shared helpers
mod common;

use common::{bundled, fly};
use wingrange::aero::{AeroModel, FlightCondition, MachPiece};

/// Inside its piece, a leg evaluates the build-up bit for bit (configuration A, exact and
/// tabulated, every piece, incidences 0-10 deg); past its ends, the continuation stays
/// close to the model: within 3 % of C_D at 0.02 in Mach past a join (2.1 % measured, at
/// M 0.8, where the bridge's cubic and the subsonic formulas part; below 0.03 % at the knots
/// of Love's spline).
#[test]
fn a_piece_evaluates_the_model_inside_and_continues_it_outside() {
    let vehicle = bundled("scenarios/thesis/vertical-a-case-iii.yaml").vehicle;
    let aero = &vehicle.aerodynamics;
    let joins = aero.mach_joins().to_vec();
    assert!(joins.len() >= 4, "{joins:?}");
    let mut tabulated = aero.clone();
    if let AeroModel::BuildUp(b) = &mut tabulated.model {
        b.evaluation = wingrange::aero::Evaluation::Tabulated;
    }
    for model in [aero, &tabulated] {
        for k in 0..=600 {
            let mach = 0.3 + k as f64 * 0.01;
            let piece = MachPiece::at(&joins, mach, || true);
            for alpha_deg in [0.0, 4.0, 10.0] {
                let c = FlightCondition::sea_level(mach, f64::to_radians(alpha_deg));
                assert_eq!(
                    model.coefficients(&c.in_piece(piece)),
                    model.coefficients(&c),
                    "M {mach}, {alpha_deg} deg"
                );
            }
        }
        for &join in &joins {
            for (side, past) in [(-1.0, 0.02), (1.0, -0.02)] {
                let piece = MachPiece::at(&joins, join + side * 1e-6, || true);
                let c = FlightCondition::sea_level(join + past, 0.0);
                let (continued, model_cd) = (
                    model.coefficients(&c.in_piece(piece)).0,
                    model.coefficients(&c).0,
                );
                assert!(
                    (continued - model_cd).abs() < 0.03 * model_cd,
                    "join {join}, {past:+}: {continued} vs {model_cd}"
                );
            }
        }
    }
}

/// Vertical A, Case III to impact rejects at most one step in ten accepted (stepping
/// across the joins, it rejected 43 for 166).
#[test]
fn a_flight_across_the_joins_rejects_few_steps() {
    common::assert_few_rejected_steps(&fly(&bundled("scenarios/thesis/vertical-a-case-iii.yaml")));
}

/// Vertical A, Case III's impact time at rtol = atol = 1e-10 and 1e-11 lies within 1e-7 s of
/// its value at 1e-12 (4e-10 s measured; with the steps crossing the joins it was 1.2e-6 s
/// away, and no tighter tolerance brought it closer).
#[test]
fn the_impact_time_converges_with_the_tolerance() {
    let impact = |tol: f64| {
        let mut sc = bundled("scenarios/thesis/vertical-a-case-iii.yaml");
        (sc.solver.rtol, sc.solver.atol) = (tol, tol);
        common::event(&fly(&sc), "impact").time_s
    };
    let reference = impact(1e-12);
    for tol in [1e-10, 1e-11] {
        let t = impact(tol);
        assert!((t - reference).abs() < 1e-7, "{tol}: {t} vs {reference}");
    }
}

/// The maximum-L/D glide of Fig. 24 with a finite pitch-over decelerates through M 0.8, where
/// the bridge's induced drag ends and maximum L/D is no longer reached below alpha_max: the
/// wing goes to alpha_max there, at the breakpoint, and never beyond it (locked to the piece
/// above M 0.8 without that switch, the glide kept the maximum-L/D mode and flew at 90 deg).
#[test]
fn the_glide_goes_to_alpha_max_at_the_bridge_end() {
    let t = fly(&bundled("scenarios/whatif/fig24-finite-pitch-over.yaml"));
    let glide = t
        .phases
        .iter()
        .position(|p| p.name == "glide")
        .expect("a glide phase");
    let alpha_max = 14.0_f64.to_radians() + 1e-12;
    let subsonic: Vec<_> = (t.samples.iter())
        .filter(|s| s.phase == glide && s.forces.mach < 0.8 && s.forces.dynamic_pressure_pa > 0.0)
        .collect();
    assert!(!subsonic.is_empty());
    for s in subsonic {
        assert!(
            s.forces.wing_incidence_rad.abs() <= alpha_max,
            "t = {} s, M {}: {} deg",
            s.time_s,
            s.forces.mach,
            s.forces.wing_incidence_rad.to_degrees()
        );
    }
}

/// Configuration D's masses and Case III's thrust with the drag table `mach` -> `values`
/// (lists as YAML writes them), flown vertically to apogee at tolerance `tol`.
fn vertical_on_drag_table((mach, values): (&str, &str), tol: f64) -> wingrange::sim::Trajectory {
    let yaml = format!(
        "name: table-drag
vehicle:
  name: D from a drag table
  body: {{ length: 35 ft, diameter: 2.5 ft }}
  mass: {{ payload: 500 lb, structure: 3800 lb, propellant: 10500 lb }}
  aerodynamics:
    reference_area: 0.580644 m^2
    drag:
      mach: [{mach}]
      values: [{values}]
propulsion: ../scenarios/propulsion/case-iii.yaml
atmosphere: us1976
earth: {{ shape: flat, gravity: constant }}
solver: {{ rtol: {tol:e}, atol: {tol:e} }}
phases:
  - {{ name: powered, guidance: vertical, until: [ burnout ] }}
  - {{ name: coast, guidance: vertical, until: [ apogee ] }}
"
    );
    fly(&common::scenario(&yaml))
}

/// The Mach nodes of [`table_drag_vertical`]'s table, and its C_D there (the build-up's,
/// rounded).
const COARSE_MACH: [f64; 14] = [
    0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 8.0, 10.0,
];
const COARSE_CD: [f64; 14] = [
    0.211, 0.236, 0.593, 0.530, 0.415, 0.350, 0.307, 0.280, 0.257, 0.239, 0.225, 0.203, 0.179,
    0.166,
];

/// A list as YAML writes it.
fn listed(values: impl Iterator<Item = String>) -> String {
    values.collect::<Vec<_>>().join(", ")
}

/// [`vertical_on_drag_table`] on [`COARSE_MACH`] and [`COARSE_CD`], nodes 0.5 to 2 in Mach
/// apart.
fn table_drag_vertical(tol: f64) -> wingrange::sim::Trajectory {
    let mach = listed(COARSE_MACH.iter().map(|m| m.to_string()));
    let values = listed(COARSE_CD.iter().map(|c| c.to_string()));
    vertical_on_drag_table((&mach, &values), tol)
}

/// A flight on a declared table flies one cell of it at a time (its nodes are joins): the
/// apogee altitude at rtol = atol = 1e-9 and 1e-10 lies within 1e-4 m of its value at 1e-12,
/// and few steps are rejected (1.3e-5 m measured; stepping across the nodes, the apogee was
/// 3.3e-2 m away at 1e-9 and 2.4e-3 m at 1e-10).
#[test]
fn a_flight_on_a_table_converges_with_the_tolerance() {
    let apogee = |tol: f64| {
        let t = table_drag_vertical(tol);
        common::event(&t, "apogee").state.altitude_m
    };
    let reference = apogee(1e-12);
    for tol in [1e-9, 1e-10] {
        let h = apogee(tol);
        assert!((h - reference).abs() < 1e-4, "{tol}: {h} vs {reference}");
    }
    common::assert_few_rejected_steps(&table_drag_vertical(1e-10));
}

/// `tests/cases/coarse-tables-climb.yaml` (Fig. 24's climb on coarse two-dimensional tables,
/// to burnout) at tolerance `tol`.
fn climb_on_coarse_tables(tol: f64) -> wingrange::sim::Trajectory {
    let mut sc = bundled("tests/cases/coarse-tables-climb.yaml");
    (sc.solver.rtol, sc.solver.atol) = (tol, tol);
    fly(&sc)
}

/// A climb on wing lift over two-dimensional tables flies one cell of them at a time in Mach
/// and in incidence (the incidence nodes are joins too, watched on the guidance's incidence):
/// the burnout altitude at rtol = atol = 1e-9 and 1e-10 lies within 2e-5 m of its value at
/// 1e-13 (7.3e-6 and 1.0e-6 m measured; 2.6e-4 and 5.1e-5 m when the steps crossed the
/// tables' nodes), and the flight costs at most 400 RHS evaluations at 1e-10 (310 measured;
/// 1,145 when the steps crossed the nodes).
#[test]
fn a_climb_on_two_dimensional_tables_flies_one_cell_at_a_time() {
    let burnout = |t: &wingrange::sim::Trajectory| common::event(t, "burnout").state.altitude_m;
    let reference = burnout(&climb_on_coarse_tables(1e-13));
    for tol in [1e-9, 1e-10] {
        let h = burnout(&climb_on_coarse_tables(tol));
        assert!((h - reference).abs() < 2e-5, "{tol}: {h} vs {reference}");
    }
    let nominal = climb_on_coarse_tables(1e-10);
    let rhs: u64 = (nominal.phases.iter())
        .map(|p| p.stats.rhs_evaluations + p.event_location_stats.rhs_evaluations)
        .sum();
    assert!(rhs <= 400, "{rhs} RHS evaluations");
}

/// [`table_drag_vertical`]'s table resampled every 0.02 in Mach (501 nodes, the peer's
/// spacing), flown to apogee at tolerance `tol`.
fn fine_table_drag_vertical(tol: f64) -> wingrange::sim::Trajectory {
    let nodes: Vec<f64> = (0..=500).map(|k| k as f64 * 0.02).collect();
    let cd = |m: f64| {
        let i = COARSE_MACH
            .partition_point(|&c| c <= m)
            .clamp(1, COARSE_MACH.len() - 1);
        let w = (m - COARSE_MACH[i - 1]) / (COARSE_MACH[i] - COARSE_MACH[i - 1]);
        COARSE_CD[i - 1] + w * (COARSE_CD[i] - COARSE_CD[i - 1])
    };
    let mach = listed(nodes.iter().map(|m| format!("{m:.2}")));
    let values = listed(nodes.iter().map(|&m| format!("{:.6}", cd(m))));
    vertical_on_drag_table((&mach, &values), tol)
}

/// On a fine table the cells are shorter than a step, and a leg is aimed at its cell's far
/// node (`sim::run::aim`): it lands just past it and is taken as it ends, with no search
/// and no evaluation of the continuous extension. So the location spends at most 600
/// evaluations at 1e-10 (357 measured, of 5,868; 1,140 of 6,638 with the aims switched
/// off, 3 for each node crossed), and the apogee lies within 1e-5 m of its value at 1e-13
/// (1.1e-7 m measured).
#[test]
fn legs_on_a_fine_table_are_aimed_at_their_nodes() {
    let nominal = fine_table_drag_vertical(1e-10);
    let location: u64 = (nominal.phases.iter())
        .map(|p| p.event_location_stats.rhs_evaluations)
        .sum();
    let total: u64 = (nominal.phases.iter())
        .map(|p| p.stats.rhs_evaluations + p.event_location_stats.rhs_evaluations)
        .sum();
    let apogee = |t: &wingrange::sim::Trajectory| common::event(t, "apogee").state.altitude_m;
    let reference = apogee(&fine_table_drag_vertical(1e-13));
    assert!(
        location <= 600,
        "{location} evaluations to locate, of {total}"
    );
    let h = apogee(&nominal);
    assert!((h - reference).abs() < 1e-5, "{h} vs {reference}");
}
