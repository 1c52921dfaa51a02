//! Coefficient tables: C_D(M) or C_D(M, alpha_w), C_L(M, alpha_w).
//!
//! Interpolation: piecewise linear in Mach number, and bilinear in (Mach, wing incidence) for
//! two-dimensional tables. Piecewise-linear interpolation is monotone wherever the data are
//! and never overshoots them. Outside the table the end values are held (no extrapolation);
//! the run records a warning when the flight leaves the table's range.

use crate::numeric::bracket_in_cell;

/// A coefficient tabulated against Mach number, optionally also against incidence, or a
/// constant ([`CoefficientTable::constant`]: no Mach numbers, one value, valid everywhere).
#[derive(Debug, Clone, PartialEq)]
pub struct CoefficientTable {
    /// Strictly increasing Mach numbers; empty for a constant.
    pub mach: Vec<f64>,
    /// Strictly increasing wing incidences, rad; empty for a table in Mach only.
    pub alpha_rad: Vec<f64>,
    /// Row-major values: `values[i * alpha.len().max(1) + j]` at `mach[i]`, `alpha[j]`.
    pub values: Vec<f64>,
    pub source: String,
}

impl CoefficientTable {
    /// The table's source as written, or, when the file gives none, what it is: `constant
    /// 0.15 (no source given)` or `declared (no source given)`.
    pub fn described(&self) -> String {
        match (
            self.source.is_empty(),
            self.mach.is_empty(),
            self.values.first(),
        ) {
            (false, _, _) => self.source.clone(),
            (true, true, Some(v)) => {
                format!(
                    "constant {} (no source given)",
                    crate::units::significant(*v, 6)
                )
            }
            (true, _, _) => "declared (no source given)".to_string(),
        }
    }

    /// The coefficient `value` at every Mach number and incidence (`drag: 0.15`).
    pub fn constant(value: f64, source: String) -> Self {
        CoefficientTable {
            mach: vec![],
            alpha_rad: vec![],
            values: vec![value],
            source,
        }
    }

    /// Whether the table is a constant (no Mach numbers).
    pub fn is_constant(&self) -> bool {
        self.mach.is_empty()
    }

    /// Interpolated value at (`mach`, `alpha_rad`); ends held constant.
    pub fn value(&self, mach: f64, alpha_rad: f64) -> f64 {
        self.value_in_cell((mach, mach), (alpha_rad, alpha_rad))
    }

    /// The value at (`mach`, `alpha_rad`) by the formula of the cell that holds
    /// (`branch_mach`, `branch_alpha_rad`): the cell's bilinear formula continued past its
    /// nodes (or the end values, held, past the table's ends). A leg locked to one cell
    /// ([`super::MachPiece`] and [`super::IncidencePiece`], whose joins are the table's
    /// nodes) so never steps across a kink; with the branches equal to the flight's own
    /// values (off a leg, and inside the cell) it is the table's value, bit for bit.
    pub fn value_in_cell(
        &self,
        (mach, branch_mach): (f64, f64),
        (alpha_rad, branch_alpha_rad): (f64, f64),
    ) -> f64 {
        if self.is_constant() {
            return self.values[0];
        }
        let columns = self.alpha_rad.len().max(1);
        let at = |i: usize, j: usize| self.values[(i * columns + j).min(self.values.len() - 1)];
        let (i, wm) = bracket_in_cell(&self.mach, mach, branch_mach);
        let i1 = (i + 1).min(self.mach.len() - 1);
        if self.alpha_rad.is_empty() {
            return at(i, 0) * (1.0 - wm) + at(i1, 0) * wm;
        }
        let (j, wa) = bracket_in_cell(&self.alpha_rad, alpha_rad, branch_alpha_rad);
        let j1 = (j + 1).min(self.alpha_rad.len() - 1);
        let row = |i: usize| at(i, j) * (1.0 - wa) + at(i, j1) * wa;
        row(i) * (1.0 - wm) + row(i1) * wm
    }

    /// True when (`mach`, `alpha_rad`) lies inside the tabulated range.
    pub fn covers(&self, mach: f64, alpha_rad: f64) -> bool {
        let inside = |g: &[f64], x: f64| g.is_empty() || (x >= g[0] && x <= g[g.len() - 1]);
        inside(&self.mach, mach) && inside(&self.alpha_rad, alpha_rad)
    }
}

/// A vehicle's declared tables, C_D and C_L (`None`: no drag, no lift), with the joins of
/// the pieces of the Mach and incidence ranges a leg flying on them is locked to.
#[derive(Debug, Clone)]
pub struct DeclaredTables {
    pub drag: Option<CoefficientTable>,
    pub lift: Option<CoefficientTable>,
    /// The tables' Mach nodes, where their values have kinks ([`cell_joins`]).
    mach_joins: Vec<f64>,
    /// The tables' incidence nodes, rad.
    incidence_joins: Vec<f64>,
}

impl DeclaredTables {
    pub fn new(drag: Option<CoefficientTable>, lift: Option<CoefficientTable>) -> Self {
        let tables = || [&drag, &lift].into_iter().flatten();
        let mach_joins = cell_joins(tables().map(|t| &t.mach[..]));
        let incidence_joins = cell_joins(tables().map(|t| &t.alpha_rad[..]));
        DeclaredTables {
            drag,
            lift,
            mach_joins,
            incidence_joins,
        }
    }

    /// The joins of the pieces of the Mach range: both tables' Mach nodes.
    pub fn mach_joins(&self) -> &[f64] {
        &self.mach_joins
    }

    /// The joins of the pieces of the incidence range: both tables' incidence nodes, rad.
    pub fn incidence_joins(&self) -> &[f64] {
        &self.incidence_joins
    }
}

/// The narrowest piece a table's nodes bound ([`cell_joins`]), in Mach or rad; a
/// [`super::MachPiece`] holds its branch 1e-9 inside its ends.
const NARROWEST_PIECE: f64 = 1e-6;

/// The joins of the pieces a leg flying on tables with the node sets `grids` (on one axis:
/// Mach or incidence) is locked to: every node, increasing, a node less than
/// [`NARROWEST_PIECE`] above the one before it left out (a piece then spans two cells, each
/// evaluated as the table is).
fn cell_joins<'a>(grids: impl Iterator<Item = &'a [f64]>) -> Vec<f64> {
    let mut nodes: Vec<f64> = grids.flatten().copied().collect();
    nodes.sort_by(f64::total_cmp);
    let mut joins: Vec<f64> = Vec::with_capacity(nodes.len());
    for m in nodes {
        if joins.last().is_none_or(|&last| m - last >= NARROWEST_PIECE) {
            joins.push(m);
        }
    }
    joins
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table_1d() -> CoefficientTable {
        CoefficientTable {
            mach: vec![0.0, 1.0, 2.0],
            alpha_rad: vec![],
            values: vec![0.2, 0.6, 0.4],
            source: String::new(),
        }
    }

    #[test]
    fn linear_in_mach_and_held_at_the_ends() {
        let t = table_1d();
        assert!((t.value(0.5, 0.0) - 0.4).abs() < 1e-15);
        assert!((t.value(1.5, 0.0) - 0.5).abs() < 1e-15);
        assert_eq!(t.value(-1.0, 0.0), 0.2);
        assert_eq!(t.value(9.0, 0.0), 0.4);
        assert!(t.covers(2.0, 0.0) && !t.covers(2.1, 0.0));
    }

    #[test]
    fn bilinear_and_odd_in_incidence_when_the_data_are() {
        let t = CoefficientTable {
            mach: vec![2.0, 4.0],
            alpha_rad: vec![-0.1, 0.0, 0.1],
            values: vec![-0.2, 0.0, 0.2, -0.1, 0.0, 0.1],
            source: String::new(),
        };
        assert!((t.value(3.0, 0.05) - 0.075).abs() < 1e-15);
        assert!((t.value(3.0, -0.05) + t.value(3.0, 0.05)).abs() < 1e-15);
    }

    #[test]
    fn a_constant_holds_everywhere_and_covers_every_condition() {
        let t = CoefficientTable::constant(0.15, String::new());
        for (mach, alpha) in [(0.0, 0.0), (0.9, 0.1), (25.0, -0.3)] {
            assert_eq!(t.value(mach, alpha), 0.15);
            assert!(t.covers(mach, alpha));
        }
    }

    /// Locked to a cell, the value is the table's inside it, bit for bit, its straight line
    /// continued past the cell's nodes, and the end value held in the cells past the ends.
    #[test]
    fn a_cell_is_the_table_inside_and_its_line_continued_outside() {
        let t = table_1d();
        for k in 1..100 {
            let m = k as f64 * 0.01;
            assert_eq!(t.value_in_cell((m, 0.5), (0.0, 0.0)), t.value(m, 0.0));
            assert_eq!(
                t.value_in_cell((m + 1.0, 1.5), (0.0, 0.0)),
                t.value(m + 1.0, 0.0)
            );
        }
        // The first cell's line (slope 0.4) continued past M 1; the second's (-0.2) below it.
        assert!((t.value_in_cell((1.1, 0.5), (0.0, 0.0)) - 0.64).abs() < 1e-15);
        assert!((t.value_in_cell((0.9, 1.5), (0.0, 0.0)) - 0.62).abs() < 1e-15);
        // Past the ends, the end values, wherever the step goes.
        assert_eq!(t.value_in_cell((0.1, -0.5), (0.0, 0.0)), 0.2);
        assert_eq!(t.value_in_cell((1.9, 2.5), (0.0, 0.0)), 0.4);
    }

    /// A two-dimensional table locked to an incidence cell continues that cell's line in
    /// incidence past its nodes, and is the table inside it.
    #[test]
    fn an_incidence_cell_continues_its_line() {
        let t = CoefficientTable {
            mach: vec![2.0, 4.0],
            alpha_rad: vec![0.0, 0.1, 0.2],
            values: vec![0.0, 0.1, 0.15, 0.0, 0.2, 0.3],
            source: String::new(),
        };
        // At M 2 the first cell's slope is 1 per rad: 0.15 at 0.15 rad, where the table has
        // 0.125.
        assert!((t.value_in_cell((2.0, 2.0), (0.15, 0.05)) - 0.15).abs() < 1e-15);
        assert!((t.value(2.0, 0.15) - 0.125).abs() < 1e-15);
        for alpha in [0.01, 0.05, 0.09] {
            assert_eq!(
                t.value_in_cell((3.0, 3.0), (alpha, 0.05)),
                t.value(3.0, alpha)
            );
        }
    }

    /// The joins are every table's nodes, once, increasing; a node closer than the narrowest
    /// piece to the one below it is left out.
    #[test]
    fn the_joins_are_the_union_of_the_nodes() {
        let other = CoefficientTable {
            mach: vec![0.5, 1.0 + 1e-9, 3.0],
            ..table_1d()
        };
        let constant = CoefficientTable::constant(0.1, String::new());
        let tables = [table_1d(), other, constant];
        let joins = cell_joins(tables.iter().map(|t| &t.mach[..]));
        assert_eq!(joins, vec![0.0, 0.5, 1.0, 2.0, 3.0]);
    }

    #[test]
    fn interpolation_never_overshoots_the_data() {
        let t = table_1d();
        for k in 0..=200 {
            let v = t.value(k as f64 * 0.01, 0.0);
            assert!((0.2..=0.6).contains(&v));
        }
    }
}
