//! The coefficients as functions of the wing incidence at one flight condition.
//!
//! A right-hand side asks the aerodynamics two things at one state: the incidence its
//! guidance commands (which may itself read the coefficients: maximum L/D, a lift to hold
//! the path) and C_D, C_L there. Everything that does not depend on the incidence is
//! evaluated once, here, for both. The thesis's build-up is linear in incidence (Section V):
//! C_D = C_D0 + K alpha_w^2, C_L = Lambda alpha_w, so three Mach functions describe it at a
//! flight condition; a declared table is read at the condition's Mach number and the asked
//! incidence.

use super::{CoefficientTable, DeclaredTables, INCIDENCE_TOLERANCE_RAD, IncidencePiece};

/// The build-up's three Mach functions at one flight condition (Section V), on the
/// reference area: C_D = C_D0 + K alpha_w^2, C_L = Lambda alpha_w (alpha_w in rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearInIncidence {
    /// C_D0 (friction included).
    pub zero_lift: f64,
    /// K, per rad^2.
    pub induced_per_alpha2: f64,
    /// Lambda, per rad.
    pub lift_per_alpha: f64,
}

/// No aerodynamic force at all (no air, or a vehicle without coefficients).
pub const NO_FORCES: IncidenceCurves<'static> = IncidenceCurves::Linear(LinearInIncidence {
    zero_lift: 0.0,
    induced_per_alpha2: 0.0,
    lift_per_alpha: 0.0,
});

/// C_D(alpha_w) and C_L(alpha_w) at one flight condition, on the reference area.
#[derive(Debug, Clone, Copy)]
pub enum IncidenceCurves<'a> {
    /// The build-up, exact or tabulated (Section V).
    Linear(LinearInIncidence),
    /// Declared tables at the condition's Mach number and branch ([`super::FlightCondition::machs`]),
    /// read in the cells of its incidence piece.
    Tables {
        tables: &'a DeclaredTables,
        machs: (f64, f64),
        incidence_piece: IncidencePiece,
    },
}

impl IncidenceCurves<'_> {
    /// (C_D, C_L) at wing incidence `alpha_rad`.
    pub fn coefficients(&self, alpha_rad: f64) -> (f64, f64) {
        match self {
            IncidenceCurves::Linear(l) => (
                l.zero_lift + l.induced_per_alpha2 * alpha_rad * alpha_rad,
                l.lift_per_alpha * alpha_rad,
            ),
            IncidenceCurves::Tables {
                tables,
                machs,
                incidence_piece,
            } => (
                in_cell(&tables.drag, *machs, *incidence_piece, alpha_rad),
                in_cell(&tables.lift, *machs, *incidence_piece, alpha_rad),
            ),
        }
    }

    /// C_L at wing incidence `alpha_rad` (the second of [`Self::coefficients`], without the
    /// drag: the incidence search reads only the lift).
    pub fn lift(&self, alpha_rad: f64) -> f64 {
        match self {
            IncidenceCurves::Linear(l) => l.lift_per_alpha * alpha_rad,
            IncidenceCurves::Tables {
                tables,
                machs,
                incidence_piece,
            } => in_cell(&tables.lift, *machs, *incidence_piece, alpha_rad),
        }
    }

    /// The wing incidence, rad, at which C_L = `cl`, in [-`limit`, `limit`]; `None` when no
    /// incidence in the range gives `cl`. The build-up's C_L is linear (Section V):
    /// alpha = C_L / Lambda. A table's C_L is taken to increase with incidence (piecewise
    /// linearly) and searched for.
    pub fn incidence_for_lift(&self, cl: f64, limit: f64) -> Option<f64> {
        if let IncidenceCurves::Linear(l) = self {
            let alpha = if l.lift_per_alpha > 0.0 {
                cl / l.lift_per_alpha
            } else if cl == 0.0 {
                0.0
            } else {
                return None;
            };
            return (alpha.abs() <= limit).then_some(alpha);
        }
        let gap = |alpha_rad: f64| self.lift(alpha_rad) - cl;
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

    /// The incidence of maximum L/D without the alpha_max limit: C_D0 = C_Di (Section V),
    /// alpha = sqrt(C_D0 / K). `None` for declared tables and where there is no induced drag
    /// (subsonic, or no wing).
    pub fn alpha_for_max_lift_to_drag_unlimited(&self) -> Option<f64> {
        let IncidenceCurves::Linear(l) = self else {
            return None;
        };
        let k = l.induced_per_alpha2;
        (k > 0.0).then(|| (l.zero_lift / k).sqrt())
    }
}

/// A declared table's value at (`machs`, `alpha_rad`) by the formulas of its cells that hold
/// the Mach branch and `incidence_piece`'s branch of `alpha_rad`; 0 without the table.
fn in_cell(
    table: &Option<CoefficientTable>,
    machs: (f64, f64),
    incidence_piece: IncidencePiece,
    alpha_rad: f64,
) -> f64 {
    let alphas = (alpha_rad, incidence_piece.branch(alpha_rad));
    table
        .as_ref()
        .map_or(0.0, |t| t.value_in_cell(machs, alphas))
}
