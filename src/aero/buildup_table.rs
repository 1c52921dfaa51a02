//! A vehicle's build-up precomputed on a fine Mach grid (issue 13): what the right-hand side
//! asks of the build-up, at a fraction of its cost.
//!
//! The build-up (Sections IV-V, [`super::buildup`]) depends on incidence in closed form:
//!
//! C_D = C_D0(M, Re) + K(M) alpha_w^2,   C_L = Lambda(M) alpha_w,
//!
//! with K = k S_W / (beta d^2) the induced-drag factor and Lambda = (dC_L/dalpha) S_W / d^2
//! the lift slope on d^2, both of Mach number alone. So a table over incidence would only
//! add error: the table holds three functions of Mach, C_D0 (without the skin friction
//! when friction depends on the Reynolds number: that term stays exact), K and Lambda, and
//! the incidence enters exactly. The guidance laws' inverse problems then have closed forms:
//! the incidence for a lift coefficient is C_L / Lambda, and that of maximum L/D is
//! sqrt(C_D0 / K) (Section V).
//!
//! Interpolation: on each cell between two nodes, the cubic Hermite polynomial through
//! both nodes' values and slopes (C1 across nodes; the error of a cubic Hermite
//! interpolant is h^4 max|f''''| / 384 on a cell of width h). Slopes are taken from the
//! exact build-up by one-sided second-order differences inside each cell,
//! f'(x) = (-3 f(x) + 4 f(x + d) - f(x + 2d)) / (2d), so a slope never straddles a node.
//! The nodes are every [`MACH_STEP`] from 0 to [`MACH_END`], plus every point where the
//! build-up itself is not smooth (the transonic bridge's ends at M 0.8 and 1.2, the base
//! pressure correlation's data points and joins, the nose wave-drag series' grid), so each
//! cell holds one smooth piece: where that piece is a cubic (the bridges, the cells of the
//! base pressure's and the nose series' splines), the table reproduces it to the
//! slopes' rounding. Above [`MACH_END`] (outside the build-up's range, where the run warns)
//! the exact build-up is evaluated. The measured error against the exact build-up is stated
//! in docs/models.md and checked by `tests/aero_table.rs`.

use super::LinearInIncidence;
use super::buildup::{BuildUp, FlightCondition};

/// Node spacing of the table in Mach number.
pub const MACH_STEP: f64 = 0.005;
/// The table's last node: the build-up's range ([`super::Aerodynamics::covers`]).
pub const MACH_END: f64 = 10.0;
/// Nodes closer than this to a non-smooth point of the build-up are moved onto it.
const SNAP: f64 = 1e-9;
/// The difference step of the slopes, at most (a cell's eighth when the cell is shorter).
const SLOPE_STEP: f64 = 1e-5;

/// The three Mach functions of the build-up at one Mach number.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MachTerms {
    /// C_D0 on d^2, without the skin friction if [`BuildUpTable::friction_exact`].
    pub zero_lift: f64,
    /// K in C_Di = K alpha_w^2 (alpha_w in rad), on d^2.
    pub induced_per_alpha2: f64,
    /// Lambda in C_L = Lambda alpha_w (alpha_w in rad), on d^2.
    pub lift_per_alpha: f64,
}

impl MachTerms {
    fn to_array(self) -> [f64; 3] {
        [self.zero_lift, self.induced_per_alpha2, self.lift_per_alpha]
    }
}

/// The tabulated build-up of one vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct BuildUpTable {
    /// Node Mach numbers, increasing, from 0 to [`MACH_END`].
    nodes: Vec<f64>,
    /// For each interval [j, j + 1) [`MACH_STEP`] wide, the first cell that reaches into it.
    buckets: Vec<u32>,
    /// Per cell and function, the cubic's coefficients in s = (M - M_i)/(M_i+1 - M_i),
    /// lowest power first.
    cells: Vec<[[f64; 4]; 3]>,
    /// True when the skin friction depends on the Reynolds number: C_D0 then holds the
    /// wave, base and form drag only, and the friction is evaluated exactly.
    pub friction_exact: bool,
}

impl BuildUpTable {
    /// Tabulate `b` (about 2,000 cells: a few thousand build-up evaluations).
    pub fn new(b: &BuildUp) -> Self {
        let friction_exact = b.friction_depends_on_reynolds();
        let nodes = node_machs(&b.kinks());
        let f = |m: f64| b.mach_terms(m).to_array();
        let cells = nodes
            .windows(2)
            .map(|w| cell(&f, w[0], w[1]))
            .collect::<Vec<_>>();
        let buckets = (0..=(MACH_END / MACH_STEP).round() as usize)
            .map(|j| {
                let m = j as f64 * MACH_STEP;
                (nodes.partition_point(|&x| x <= m).saturating_sub(1)).min(cells.len() - 1) as u32
            })
            .collect();
        BuildUpTable {
            nodes,
            buckets,
            cells,
            friction_exact,
        }
    }

    /// The interpolated terms at `mach`, from the cell that holds `branch` (`mach` itself
    /// off a leg; on a leg locked to a [`super::MachPiece`], a Mach number inside it, so
    /// that past the piece's ends the piece's last cell is continued as its own cubic);
    /// `None` outside [0, [`MACH_END`]].
    pub fn terms(&self, mach: f64, branch: f64) -> Option<MachTerms> {
        if !(0.0..=MACH_END).contains(&mach) {
            return None;
        }
        let i = self.cell_of(branch.clamp(0.0, MACH_END));
        let (m0, m1) = (self.nodes[i], self.nodes[i + 1]);
        let s = (mach - m0) / (m1 - m0);
        let [a, k, l] = self.cells[i].map(|c| c[0] + s * (c[1] + s * (c[2] + s * c[3])));
        Some(MachTerms {
            zero_lift: a,
            induced_per_alpha2: k,
            lift_per_alpha: l,
        })
    }

    /// The index of the cell that holds `mach` (in [0, [`MACH_END`]]).
    fn cell_of(&self, mach: f64) -> usize {
        let j = ((mach / MACH_STEP) as usize).min(self.buckets.len() - 1);
        let mut i = self.buckets[j] as usize;
        while i + 1 < self.cells.len() && self.nodes[i + 1] <= mach {
            i += 1;
        }
        i
    }

    /// Number of cells (for reports and tests).
    pub fn cells(&self) -> usize {
        self.cells.len()
    }

    /// The node Mach numbers.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The build-up's terms at `c` from the table, the friction of `b` added exactly when
    /// it depends on the Reynolds number; `None` outside the table.
    pub fn incidence_terms(&self, b: &BuildUp, c: &FlightCondition) -> Option<LinearInIncidence> {
        let t = self.terms(c.mach, c.branch_mach)?;
        let friction = if self.friction_exact {
            b.friction_drag(c)
        } else {
            0.0
        };
        Some(LinearInIncidence {
            zero_lift: t.zero_lift + friction,
            induced_per_alpha2: t.induced_per_alpha2,
            lift_per_alpha: t.lift_per_alpha,
        })
    }
}

/// Every [`MACH_STEP`] from 0 to [`MACH_END`], with the nodes nearest the build-up's
/// non-smooth points `kinks` moved onto them, and any other kink inside the range added.
fn node_machs(kinks: &[f64]) -> Vec<f64> {
    let n = (MACH_END / MACH_STEP).round() as usize;
    let mut nodes: Vec<f64> = (0..=n).map(|j| j as f64 * MACH_STEP).collect();
    for &k in kinks.iter().filter(|k| **k > 0.0 && **k < MACH_END) {
        let j = (k / MACH_STEP).round() as usize;
        if (nodes[j] - k).abs() <= SNAP {
            nodes[j] = k;
        } else {
            nodes.push(k);
        }
    }
    nodes.sort_by(f64::total_cmp);
    nodes.dedup_by(|a, b| (*a - *b).abs() <= SNAP);
    nodes
}

/// The cubic Hermite polynomial of each function of `f` on [m0, m1], in s = (M - m0)/h.
fn cell(f: &impl Fn(f64) -> [f64; 3], m0: f64, m1: f64) -> [[f64; 4]; 3] {
    let h = m1 - m0;
    let d = SLOPE_STEP.min(h / 8.0);
    let (y0, y0a, y0b) = (f(m0), f(m0 + d), f(m0 + 2.0 * d));
    let (y1, y1a, y1b) = (f(m1), f(m1 - d), f(m1 - 2.0 * d));
    std::array::from_fn(|k| {
        // Slopes per unit s: one-sided, from inside the cell.
        let s0 = (-3.0 * y0[k] + 4.0 * y0a[k] - y0b[k]) / (2.0 * d) * h;
        let s1 = (3.0 * y1[k] - 4.0 * y1a[k] + y1b[k]) / (2.0 * d) * h;
        let (p, q) = (y0[k], y1[k]);
        // p(s) = p + s0 s + (3(q - p) - 2 s0 - s1) s^2 + (2(p - q) + s0 + s1) s^3.
        [
            p,
            s0,
            3.0 * (q - p) - 2.0 * s0 - s1,
            2.0 * (p - q) + s0 + s1,
        ]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinks_become_nodes_and_the_grid_stays_sorted() {
        let nodes = node_machs(&[0.8, 1.2, 5.714285714285714, 1.18 + 0.01 * 7.0]);
        assert!(nodes.windows(2).all(|w| w[1] > w[0]));
        for k in [0.8, 1.2, 5.714285714285714, 1.18 + 0.01 * 7.0] {
            assert!(nodes.contains(&k), "{k}");
        }
        assert_eq!(nodes[0], 0.0);
        assert_eq!(*nodes.last().unwrap(), MACH_END);
    }

    #[test]
    fn a_cubic_is_reproduced_on_a_cell() {
        let f = |m: f64| [m * m * m - 2.0 * m, 3.0, 0.5 * m * m];
        let c = cell(&f, 1.0, 1.5);
        for s in [0.0, 0.3, 0.77, 1.0] {
            let m = 1.0 + 0.5 * s;
            for (k, c) in c.iter().enumerate() {
                let p = c[0] + s * (c[1] + s * (c[2] + s * c[3]));
                let want = f(m)[k];
                assert!((p - want).abs() < 1e-9, "k {k} s {s}: {p} vs {want}");
            }
        }
    }
}
