//! Model quantities over a range, without a trajectory: the series `wingrange inspect`
//! prints and the figure reports draw (atmosphere, thrust, C_D, C_L, L/D, alpha for maximum
//! L/D, centre of pressure, fin area required).

use crate::aero::{AeroModel, Aerodynamics, BuildUp, FlightCondition};
use crate::atmosphere::AtmosphereModel;
use crate::geometry::Geometry;
use crate::propulsion::ThrustProgram;
use crate::stability;
use crate::units::significant;

/// A table of numbers with named columns (units in the names).
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Series {
    fn new(columns: &[&str]) -> Self {
        Series {
            columns: columns.iter().map(|c| c.to_string()).collect(),
            rows: vec![],
        }
    }

    /// CSV, numbers in shortest round-trip form, undefined values empty.
    pub fn to_csv(&self) -> String {
        let mut out = self.columns.join(",");
        out.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row
                .iter()
                .map(|v| {
                    if v.is_finite() {
                        v.to_string()
                    } else {
                        String::new()
                    }
                })
                .collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }

    /// An aligned text table, `digits` significant digits.
    pub fn to_table(&self, digits: usize) -> String {
        let cells: Vec<Vec<String>> = std::iter::once(self.columns.clone())
            .chain(self.rows.iter().map(|r| {
                r.iter()
                    .map(|v| {
                        if v.is_finite() {
                            significant(*v, digits)
                        } else {
                            "-".into()
                        }
                    })
                    .collect()
            }))
            .collect();
        let widths: Vec<usize> = (0..self.columns.len())
            .map(|j| cells.iter().map(|r| r[j].len()).max().unwrap_or(0))
            .collect();
        let mut out = String::new();
        for row in cells {
            let line: Vec<String> = row
                .iter()
                .zip(&widths)
                .map(|(c, w)| format!("{c:>w$}"))
                .collect();
            out.push_str(line.join("  ").trim_end());
            out.push('\n');
        }
        out
    }
}

/// An inclusive range `start..=end` by `step`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub start: f64,
    pub end: f64,
    pub step: f64,
}

impl Range {
    /// Parse `start:end:step` (plain numbers in the caller's unit).
    pub fn parse(text: &str) -> Result<Range, String> {
        let parts: Vec<&str> = text.split(':').collect();
        let number = |s: &str| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("'{s}' in '{text}' is not a number"))
        };
        let range = match parts.as_slice() {
            [a] => Range {
                start: number(a)?,
                end: number(a)?,
                step: 1.0,
            },
            [a, b, c] => Range {
                start: number(a)?,
                end: number(b)?,
                step: number(c)?,
            },
            _ => return Err(format!("'{text}' is not start:end:step")),
        };
        if range.step <= 0.0 || range.end < range.start {
            return Err(format!("'{text}': need start <= end and step > 0"));
        }
        if (range.end - range.start) / range.step > 1e6 {
            return Err(format!("'{text}' has more than a million points"));
        }
        Ok(range)
    }

    pub fn points(&self) -> Vec<f64> {
        let n = ((self.end - self.start) / self.step + 1e-9).floor() as usize;
        (0..=n).map(|i| self.start + self.step * i as f64).collect()
    }
}

/// Flight condition at Mach `mach` and wing incidence `alpha_rad`, sea-level Reynolds number
/// ([`FlightCondition::sea_level`]).
pub fn sea_level_condition(mach: f64, alpha_rad: f64) -> FlightCondition {
    FlightCondition::sea_level(mach, alpha_rad)
}

/// Temperature, pressure, density, speed of sound against geometric altitude (m).
pub fn atmosphere(model: AtmosphereModel, altitudes_m: &[f64]) -> Series {
    let mut s = Series::new(&[
        "altitude_m",
        "temperature_k",
        "pressure_pa",
        "density_kg_m3",
        "speed_of_sound_m_s",
    ]);
    for &h in altitudes_m {
        let a = model.ambient(h);
        s.rows.push(vec![
            h,
            a.temperature_k,
            a.pressure_pa,
            a.density_kg_m3,
            a.speed_of_sound_m_s,
        ]);
    }
    s
}

/// Thrust of every segment of `program` against altitude in `model`.
pub fn thrust(program: &ThrustProgram, model: AtmosphereModel, altitudes_m: &[f64]) -> Series {
    let mut columns = vec!["altitude_m".to_string()];
    columns.extend(
        program
            .segments
            .iter()
            .map(|s| format!("{}_thrust_n", s.name)),
    );
    let mut s = Series {
        columns,
        rows: vec![],
    };
    for &h in altitudes_m {
        let p = model.ambient(h).pressure_pa;
        let mut row = vec![h];
        row.extend(
            program
                .segments
                .iter()
                .map(|seg| seg.law.thrust(seg.burn_rate_kg_s, p)),
        );
        s.rows.push(row);
    }
    s
}

/// The build-up of a vehicle, or an error saying the vehicle uses tables.
pub fn build_up(aero: &Aerodynamics) -> Result<&BuildUp, String> {
    match &aero.model {
        AeroModel::BuildUp(b) => Ok(b),
        AeroModel::Tables(_) => Err("this needs a vehicle with `build_up` aerodynamics".into()),
    }
}

/// The line that states the reference area the coefficients of `aero` are on: d^2 for the
/// build-up (the thesis's, Section VII), the declared `reference_area` for tables.
pub fn reference_area_note(aero: &Aerodynamics) -> String {
    let area = significant(aero.reference_area_m2, 6);
    match &aero.model {
        AeroModel::BuildUp(_) => format!("coefficients on the reference area d^2 = {area} m^2"),
        AeroModel::Tables(_) => format!(
            "coefficients on the reference area {area} m^2 (the vehicle's `reference_area`)"
        ),
    }
}

/// C_D against Mach at wing incidence `alpha_rad`: every drag component for the build-up
/// ([`drag`]), the interpolated C_D for tables ([`table_drag`]).
pub fn drag_of(aero: &Aerodynamics, machs: &[f64], alpha_rad: f64) -> Series {
    match &aero.model {
        AeroModel::BuildUp(b) => drag(b, machs, alpha_rad),
        AeroModel::Tables(_) => table_drag(aero, machs, alpha_rad),
    }
}

/// C_L and L/D against Mach for each incidence in `alphas_deg`, from either model.
pub fn lift_of(aero: &Aerodynamics, machs: &[f64], alphas_deg: &[f64]) -> Series {
    match &aero.model {
        AeroModel::BuildUp(b) => lift(b, machs, alphas_deg),
        AeroModel::Tables(_) => table_lift(aero, machs, alphas_deg),
    }
}

/// A table vehicle's C_D (interpolated as in flight, ends held) against Mach at `alpha_rad`.
pub fn table_drag(aero: &Aerodynamics, machs: &[f64], alpha_rad: f64) -> Series {
    let mut s = Series::new(&["mach", "cd"]);
    for &m in machs {
        let (cd, _) = aero.coefficients(&sea_level_condition(m, alpha_rad));
        s.rows.push(vec![m, cd]);
    }
    s
}

/// A table vehicle's C_L and L/D (interpolated as in flight) against Mach for each incidence.
pub fn table_lift(aero: &Aerodynamics, machs: &[f64], alphas_deg: &[f64]) -> Series {
    lift_series(machs, alphas_deg, &|m, alpha| {
        aero.coefficients(&sea_level_condition(m, alpha))
    })
}

/// Columns `cl_<a>deg`, `l_over_d_<a>deg` per incidence, rows per Mach number, from
/// `coefficients` (Mach, incidence in rad) -> (C_D, C_L).
fn lift_series(
    machs: &[f64],
    alphas_deg: &[f64],
    coefficients: &dyn Fn(f64, f64) -> (f64, f64),
) -> Series {
    let mut columns = vec!["mach".to_string()];
    for a in alphas_deg {
        columns.push(format!("cl_{a}deg"));
        columns.push(format!("l_over_d_{a}deg"));
    }
    let mut s = Series {
        columns,
        rows: vec![],
    };
    for &m in machs {
        let mut row = vec![m];
        for a in alphas_deg {
            let (cd, cl) = coefficients(m, a.to_radians());
            row.push(cl);
            row.push(cl / cd);
        }
        s.rows.push(row);
    }
    s
}

/// Every drag component (on d^2) against Mach at wing incidence `alpha_rad`.
pub fn drag(b: &BuildUp, machs: &[f64], alpha_rad: f64) -> Series {
    let mut s = Series::new(&[
        "mach",
        "body_friction",
        "nose_wave",
        "base",
        "wing_friction",
        "wing_wave",
        "tail_friction",
        "tail_wave",
        "wing_induced",
        "cd0",
        "cd",
    ]);
    for &m in machs {
        let d = b.drag(&sea_level_condition(m, alpha_rad));
        s.rows.push(vec![
            m,
            d.body_friction,
            d.nose_wave,
            d.base,
            d.wing_friction,
            d.wing_wave,
            d.tail_friction,
            d.tail_wave,
            d.wing_induced,
            d.zero_lift(),
            d.total(),
        ]);
    }
    s
}

/// C_L and L/D against Mach for each incidence in `alphas_deg`.
pub fn lift(b: &BuildUp, machs: &[f64], alphas_deg: &[f64]) -> Series {
    lift_series(machs, alphas_deg, &|m, alpha| {
        (
            b.drag(&sea_level_condition(m, alpha)).total(),
            b.lift(m, alpha),
        )
    })
}

/// alpha for maximum L/D (held at alpha_max) and that L/D, against Mach (Figs 16, 17).
pub fn max_lift_to_drag(b: &BuildUp, machs: &[f64]) -> Series {
    let mut s = Series::new(&["mach", "alpha_max_ld_deg", "max_l_over_d", "cd0"]);
    for &m in machs {
        let c = sea_level_condition(m, 0.0);
        let alpha = b
            .alpha_for_max_lift_to_drag(&c)
            .map_or(f64::NAN, f64::to_degrees);
        let ld = b.max_lift_to_drag(&c).unwrap_or(f64::NAN);
        s.rows.push(vec![m, alpha, ld, b.drag(&c).zero_lift()]);
    }
    s
}

/// Centre of pressure (m from the base) and static margin (calibers) against Mach (Fig. 5),
/// slender-body nose.
pub fn center_of_pressure(g: &Geometry, machs: &[f64]) -> Series {
    let mut s = Series::new(&["mach", "center_of_pressure_m", "static_margin_calibers"]);
    let n = stability::nose_lift_slope_on_d2();
    for &m in machs {
        s.rows.push(vec![
            m,
            stability::center_of_pressure_m(g, m, n),
            stability::static_margin_calibers(g, m, n),
        ]);
    }
    s
}

/// Fin area required for a 0.5-caliber margin (ft^2, the thesis's equations), against Mach
/// (Fig. 4): delta without and with body effect (Eqs 3, 6), trapezoidal (Eq. 4).
pub fn fin_area_required(machs: &[f64], delta_sweep_rad: f64) -> Series {
    let mut s = Series::new(&[
        "mach",
        "delta_ft2",
        "delta_with_body_ft2",
        "trapezoidal_ft2",
        "delta_lift_slope_per_rad",
    ]);
    let n = stability::nose_lift_slope_on_d2();
    for &m in machs {
        let t = stability::delta_lift_slope(m, delta_sweep_rad);
        let r = stability::fin_area_required_ft2(m, n, t);
        let or_nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
        s.rows.push(vec![
            m,
            or_nan(r.delta),
            or_nan(r.delta_with_body),
            or_nan(r.trapezoidal),
            t,
        ]);
    }
    s
}

/// The build-up written out as scenario-format tables (YAML): C_D on a Mach x incidence grid
/// and C_L on the same grid, on d^2, for pasting into a vehicle file's `aerodynamics`. An
/// error, not an `n/a` in the YAML, where a coefficient is undefined on the grid (Van Driest
/// II skin friction at Mach 0).
pub fn aerodynamics_tables_yaml(
    b: &BuildUp,
    machs: &[f64],
    alphas_deg: &[f64],
) -> Result<String, String> {
    for &m in machs {
        for a in alphas_deg {
            let c = sea_level_condition(m, a.to_radians());
            if !(b.drag(&c).total().is_finite() && b.lift(m, c.alpha_rad).is_finite()) {
                return Err(format!(
                    "the build-up's coefficients are undefined at Mach {m}, incidence {a} deg \
                     (the Van Driest II skin friction needs Mach > 0): start --mach above it"
                ));
            }
        }
    }
    Ok(tables_yaml(b, machs, alphas_deg))
}

fn tables_yaml(b: &BuildUp, machs: &[f64], alphas_deg: &[f64]) -> String {
    let d2 = b.geometry.body.diameter_m.powi(2);
    let list = |values: &[f64]| {
        values
            .iter()
            .map(|v| significant(*v, 8))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let alphas: Vec<String> = alphas_deg
        .iter()
        .map(|a| format!("{} deg", significant(*a, 8)))
        .collect();
    let grid = |f: &dyn Fn(f64, f64) -> f64| -> String {
        machs
            .iter()
            .map(|&m| {
                let row: Vec<f64> = alphas_deg.iter().map(|a| f(m, a.to_radians())).collect();
                format!("      - [{}]\n", list(&row))
            })
            .collect()
    };
    let drag = grid(&|m, a| b.drag(&sea_level_condition(m, a)).total());
    let lift = grid(&|m, a| b.lift(m, a));
    format!(
        "# Written by `wingrange inspect table`: the Section IV-V build-up of this geometry on d^2,\n\
         # at the sea-level Reynolds number, interpolated linearly between the grid points.\n\
         aerodynamics:\n  reference_area: {d2} m^2\n  drag:\n    source: \"wingrange build-up\"\n    mach: [{}]\n    alpha: [{}]\n    grid:\n{drag}  lift:\n    source: \"wingrange build-up\"\n    mach: [{}]\n    alpha: [{}]\n    grid:\n{lift}",
        list(machs),
        alphas.join(", "),
        list(machs),
        alphas.join(", "),
    )
}
