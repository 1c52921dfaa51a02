//! Aerodynamic coefficients.
//!
//! Forces follow thesis Section VII: D = C_D q S_ref and L = C_L q S_ref with
//! q = rho V^2 / 2 and the reference area declared per vehicle (the thesis uses d^2).

pub mod base_pressure;
pub mod buildup;
pub mod buildup_table;
pub mod conical;
pub mod friction;
pub mod mach_piece;
pub mod mach_series;
mod nose_table;
pub mod smooth;
mod table;

pub use buildup::{BuildUp, Evaluation, FlightCondition};
pub use buildup_table::BuildUpTable;
pub use mach_piece::{IncidencePiece, MachPiece};
pub use table::{CoefficientTable, DeclaredTables};

/// How closely [`Aerodynamics::incidence_for_lift`] solves for the incidence, rad.
pub const INCIDENCE_TOLERANCE_RAD: f64 = 1e-13;

/// Where a vehicle's coefficients come from.
#[derive(Debug, Clone)]
pub enum AeroModel {
    /// Declared tables: C_D(M) or C_D(M, alpha_w); C_L(M, alpha_w). `None`: no drag / lift.
    /// Made by [`AeroModel::tables`].
    Tables(Box<DeclaredTables>),
    /// The thesis's build-up from the geometry (on d^2).
    BuildUp(Box<BuildUp>),
}

/// A vehicle's aerodynamics: reference area and coefficient model.
#[derive(Debug, Clone)]
pub struct Aerodynamics {
    /// S_ref, m^2.
    pub reference_area_m2: f64,
    pub model: AeroModel,
}

impl AeroModel {
    /// Declared tables, the pieces of whose Mach range lie between their nodes.
    pub fn tables(drag: Option<CoefficientTable>, lift: Option<CoefficientTable>) -> Self {
        AeroModel::Tables(Box::new(DeclaredTables::new(drag, lift)))
    }
}

impl Aerodynamics {
    /// Whether the coefficients read the air's kinetic temperature: only Van Driest II
    /// friction does (through Sutherland's viscosity in the Reynolds number). The
    /// atmosphere's kinks in that temperature alone (U.S. 1976's Table 8 nodes) matter to a
    /// flight only then.
    pub fn reads_temperature(&self) -> bool {
        matches!(&self.model, AeroModel::BuildUp(b) if b.friction_depends_on_reynolds())
    }

    /// The Mach numbers at which the coefficients change formula with a jump in their second
    /// derivative ([`MachPiece`]: a leg flies between two of them); a table's nodes, where
    /// its slope jumps.
    pub fn mach_joins(&self) -> &[f64] {
        match &self.model {
            AeroModel::BuildUp(b) => &b.joins,
            AeroModel::Tables(t) => t.mach_joins(),
        }
    }

    /// The incidences, rad, at which the coefficients' slope in incidence jumps: a declared
    /// table's incidence nodes ([`IncidencePiece`]: a leg flies between two of them); none
    /// for the build-up, which is smooth in incidence.
    pub fn incidence_joins(&self) -> &[f64] {
        match &self.model {
            AeroModel::BuildUp(_) => &[],
            AeroModel::Tables(t) => t.incidence_joins(),
        }
    }

    /// (C_D, C_L) on the reference area at flight condition `c`.
    pub fn coefficients(&self, c: &FlightCondition) -> (f64, f64) {
        match &self.model {
            AeroModel::Tables(t) => {
                let value = |t: &CoefficientTable| t.value_in_cell(c.machs(), c.incidences());
                (
                    t.drag.as_ref().map_or(0.0, value),
                    t.lift.as_ref().map_or(0.0, value),
                )
            }
            AeroModel::BuildUp(b) => b.coefficients(c),
        }
    }

    /// C_L on the reference area at flight condition `c`: the second of
    /// [`Self::coefficients`], without the drag (the incidence search reads only the lift).
    pub fn lift_coefficient(&self, c: &FlightCondition) -> f64 {
        match &self.model {
            AeroModel::Tables(t) => t
                .lift
                .as_ref()
                .map_or(0.0, |t| t.value_in_cell(c.machs(), c.incidences())),
            AeroModel::BuildUp(b) => b.lift_coefficient(c),
        }
    }

    /// The wing incidence, rad, at which C_L = `cl` at flight condition `c` (whose incidence is
    /// ignored), searched in [-`limit`, `limit`]. C_L is taken to increase with incidence (the
    /// build-up's is linear, Section V, so the first secant step is exact; a table's is
    /// piecewise linear). `None` when no incidence in the range gives `cl`.
    /// A tabulated build-up solves it in closed form: alpha = C_L / Lambda(M).
    pub fn incidence_for_lift(&self, c: &FlightCondition, cl: f64, limit: f64) -> Option<f64> {
        if let Some(t) = self.table_terms(c).filter(|t| t.lift_per_alpha > 0.0) {
            let alpha = cl / t.lift_per_alpha;
            return (alpha.abs() <= limit).then_some(alpha);
        }
        let gap = |alpha_rad: f64| self.lift_coefficient(&FlightCondition { alpha_rad, ..*c }) - cl;
        let at_zero = gap(0.0);
        let (lo, hi, g_lo, g_hi) = if at_zero <= 0.0 {
            (0.0, limit, at_zero, gap(limit))
        } else {
            (-limit, 0.0, gap(-limit), at_zero)
        };
        if g_lo.signum() == g_hi.signum() && g_lo != 0.0 && g_hi != 0.0 {
            return None;
        }
        // The ends' values are known: the search evaluates only inside the bracket.
        let known = |alpha: f64| match alpha {
            a if a == lo => g_lo,
            a if a == hi => g_hi,
            a => gap(a),
        };
        crate::numeric::illinois(known, (lo, hi), INCIDENCE_TOLERANCE_RAD)
    }

    /// The tabulated build-up's Mach terms at `c`, when the model is one and `c` is inside
    /// its table.
    fn table_terms(&self, c: &FlightCondition) -> Option<buildup_table::MachTerms> {
        match &self.model {
            AeroModel::BuildUp(b) => b.tabulated()?.terms(c.mach, c.branch_mach),
            AeroModel::Tables(_) => None,
        }
    }

    /// True when the model is valid at the flight condition (tables: inside their range).
    pub fn covers(&self, mach: f64, alpha_rad: f64) -> bool {
        match &self.model {
            AeroModel::Tables(t) => [&t.drag, &t.lift]
                .into_iter()
                .flatten()
                .all(|t| t.covers(mach, alpha_rad)),
            AeroModel::BuildUp(_) => mach <= 10.0,
        }
    }

    /// Each model in use with its source, for reports.
    pub fn sources(&self) -> Vec<(&'static str, String)> {
        match &self.model {
            AeroModel::Tables(t) => [("drag table", &t.drag), ("lift table", &t.lift)]
                .into_iter()
                .filter_map(|(name, t)| t.as_ref().map(|t| (name, t.described())))
                .collect(),
            AeroModel::BuildUp(b) => b.sources(),
        }
    }

    /// The incidence of maximum L/D at `c` without the alpha_max limit (Section V's
    /// C_D0 = C_Di); `None` for tables or where there is no induced drag (subsonic).
    /// A tabulated build-up gives sqrt(C_D0 / K) from its table.
    pub fn alpha_for_max_lift_to_drag_unlimited(&self, c: &FlightCondition) -> Option<f64> {
        match &self.model {
            AeroModel::BuildUp(b) => match (b.tabulated(), self.table_terms(c)) {
                (Some(table), Some(t)) => {
                    let friction = if table.friction_exact {
                        b.friction_drag(c)
                    } else {
                        0.0
                    };
                    let k = t.induced_per_alpha2;
                    (b.geometry.wing.is_some() && k > 0.0)
                        .then(|| ((t.zero_lift + friction) / k).sqrt())
                }
                _ => b.alpha_for_max_lift_to_drag_unlimited(c),
            },
            AeroModel::Tables(_) => None,
        }
    }

    /// True when the vehicle has any lift model.
    pub fn has_lift(&self) -> bool {
        match &self.model {
            AeroModel::Tables(t) => t.lift.is_some(),
            AeroModel::BuildUp(b) => b.geometry.wing.is_some(),
        }
    }

    /// True when the vehicle has any aerodynamic force at all.
    pub fn has_forces(&self) -> bool {
        match &self.model {
            AeroModel::Tables(t) => t.drag.is_some() || t.lift.is_some(),
            AeroModel::BuildUp(_) => true,
        }
    }
}
