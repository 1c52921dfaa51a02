//! The smooth pieces of a vehicle's Mach range, as integration legs evaluate them.
//!
//! The thesis build-up changes formula at a few Mach numbers (its joins): the transonic
//! bridge's ends at M 0.8 and 1.2 (Sections IV-V), and the base-pressure correlation's
//! joins (M 1 and 1.25 for Love and McCoy). Each join is C1 only: the second derivative
//! of C_D in Mach jumps there (by 23 at M 1.2 and 14 at M 0.8 for configuration A). An
//! 8th-order step that straddles such a jump has a local error of order h^3 times the jump,
//! not h^9: its error estimate rejects it, and the steps approaching the join shrink.
//!
//! The remedy is the one the atmosphere's kinks get (`crate::atmosphere::Piece`; M. B.
//! Carver, "Efficient integration over discontinuities in ordinary differential equation
//! simulations", Mathematics and Computers in Simulation 20, 1978): a leg flies in one
//! [`MachPiece`], the Mach numbers between two consecutive joins. Every join then evaluates
//! the formula that holds in the piece ([`crate::aero::smooth::hermite_join`]'s `branch`),
//! continued smoothly past the piece's ends, so no step of the leg sees a join; the leg
//! watches the piece's ends as breakpoints, and at a located crossing the next leg starts
//! in the neighbouring piece. Inside its piece the coefficients are bit for bit the
//! model's.

/// How far inside a piece the Mach number that picks the joins' branches is held, when the
/// flight's own Mach number lies past the piece's ends (the build-up's pieces are at least
/// 0.05 wide, a table's at least 1e-6).
const INSIDE: f64 = 1e-9;

/// A Mach number this close to a join (relative) lies on it ([`MachPiece::at`]): a located
/// crossing of a piece's end lies within about 1e-8 of it.
pub const ON_JOIN: f64 = 1e-12;

/// The incidences, rad, between two consecutive incidence nodes of a vehicle's declared
/// tables: a leg evaluates one incidence cell's formula, continued past its ends, as it
/// evaluates one piece of the Mach range (the same arithmetic on the incidence axis).
pub type IncidencePiece = MachPiece;

/// The Mach numbers between two consecutive joins of a vehicle's aerodynamics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MachPiece {
    /// The join below (-inf for the lowest piece).
    pub lower: f64,
    /// The join above (+inf for the highest piece).
    pub upper: f64,
}

impl MachPiece {
    /// The whole Mach range: every join picks its formula by the flight's own Mach number.
    pub const WHOLE: MachPiece = MachPiece {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
    };

    /// The piece of `joins` (increasing) that holds `mach`. A Mach number on a join (within
    /// [`ON_JOIN`] of it, relative) belongs to the piece the flight departs into: above it
    /// when `rising()` (asked only then), below it otherwise. (A leg that starts on an end
    /// of its piece and departs outwards would not see that end crossed.)
    pub fn at(joins: &[f64], mach: f64, rising: impl FnOnce() -> bool) -> MachPiece {
        // Only the joins either side of `mach` can be within ON_JOIN of it.
        let above = joins.partition_point(|&j| j <= mach);
        let on = joins[above.saturating_sub(1)..joins.len().min(above + 1)]
            .iter()
            .find(|&&j| (mach - j).abs() <= ON_JOIN * j.abs());
        let k = match on {
            Some(&j) if rising() => joins.partition_point(|&x| x <= j),
            Some(&j) => joins.partition_point(|&x| x < j),
            None => joins.partition_point(|&j| j <= mach),
        };
        MachPiece {
            lower: if k == 0 {
                f64::NEG_INFINITY
            } else {
                joins[k - 1]
            },
            upper: joins.get(k).copied().unwrap_or(f64::INFINITY),
        }
    }

    /// The Mach numbers in both pieces (of two sets of joins: the vehicle's and a
    /// schedule's).
    pub fn and(self, other: MachPiece) -> MachPiece {
        MachPiece {
            lower: self.lower.max(other.lower),
            upper: self.upper.min(other.upper),
        }
    }

    /// The Mach number that picks each join's formula at flight Mach number `mach`: `mach`
    /// itself inside the piece, and past its ends the nearest Mach number inside it.
    pub fn branch(&self, mach: f64) -> f64 {
        if mach > self.lower + INSIDE && mach < self.upper - INSIDE {
            return mach;
        }
        mach.clamp(self.lower + INSIDE, self.upper - INSIDE)
    }

    /// The piece's finite ends: the Mach numbers a leg in it watches.
    pub fn ends(&self) -> impl Iterator<Item = f64> {
        [self.lower, self.upper]
            .into_iter()
            .filter(|m| m.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_lie_between_joins_and_hold_their_branch_inside() {
        let joins = [0.8, 1.0, 1.2, 1.25];
        let at = |mach: f64| MachPiece::at(&joins, mach, || panic!("not on a join"));
        assert_eq!(at(0.3).upper, 0.8);
        assert_eq!(at(0.3).lower, f64::NEG_INFINITY);
        let p = at(1.1);
        assert_eq!((p.lower, p.upper), (1.0, 1.2));
        assert_eq!(at(7.0).upper, f64::INFINITY);
        // On a join, the piece the flight departs into.
        assert_eq!(MachPiece::at(&joins, 1.2, || true).lower, 1.2);
        assert_eq!(
            MachPiece::at(&joins, 1.2 * (1.0 - 1e-13), || true).lower,
            1.2
        );
        assert_eq!(MachPiece::at(&joins, 1.2, || false).upper, 1.2);
        assert_eq!(
            MachPiece::at(&joins, 0.8, || false).lower,
            f64::NEG_INFINITY
        );
        assert_eq!(p.branch(1.13), 1.13);
        assert!(p.branch(1.5) < 1.2 && p.branch(1.5) > 1.19);
        assert!(p.branch(0.9) > 1.0 && p.branch(0.9) < 1.01);
        assert_eq!(MachPiece::WHOLE.branch(3.0), 3.0);
        assert_eq!(p.ends().collect::<Vec<_>>(), [1.0, 1.2]);
        assert_eq!(MachPiece::WHOLE.ends().count(), 0);
        assert_eq!(MachPiece::at(&[], 2.0, || true), MachPiece::WHOLE);
    }
}
