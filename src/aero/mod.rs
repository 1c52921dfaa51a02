//! Aerodynamic coefficients.
//!
//! Forces follow thesis Section VII: D = C_D q S_ref and L = C_L q S_ref with
//! q = rho V^2 / 2 and the reference area declared per vehicle (the thesis uses d^2).

pub mod base_pressure;
pub mod buildup;
pub mod buildup_table;
pub mod conical;
mod curves;
pub mod friction;
pub mod mach_piece;
pub mod mach_series;
mod nose_table;
pub mod smooth;
mod table;

pub use buildup::{BuildUp, Evaluation, FlightCondition};
pub use buildup_table::BuildUpTable;
pub use curves::{IncidenceCurves, LinearInIncidence, NO_FORCES};
pub use mach_piece::{IncidencePiece, MachPiece};
pub use table::{CoefficientTable, DeclaredTables};

/// How closely [`IncidenceCurves::incidence_for_lift`] searches a declared table for an
/// incidence, rad.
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
        self.curves(c).coefficients(c.alpha_rad)
    }

    /// C_D and C_L as functions of the incidence at flight condition `c` (whose incidence is
    /// ignored): the build-up's terms that do not depend on it evaluated once. A tabulated
    /// build-up reads them from its table (the friction added exactly when it depends on
    /// the Reynolds number), and outside the table from the component models.
    #[inline]
    pub fn curves(&self, c: &FlightCondition) -> IncidenceCurves<'_> {
        match &self.model {
            AeroModel::Tables(tables) => IncidenceCurves::Tables {
                tables,
                machs: c.machs(),
                incidence_piece: c.incidence_piece,
            },
            AeroModel::BuildUp(b) => IncidenceCurves::Linear(b.incidence_terms(c)),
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
