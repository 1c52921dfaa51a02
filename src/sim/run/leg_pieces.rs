//! The pieces a leg flies in: of the atmosphere's profile, of the Mach range (between the
//! vehicle's joins and its phase's Mach schedule's nodes) and of the incidence range
//! (between a declared table's incidence nodes). Each piece's formulas are continued past
//! its ends, and the leg watches the ends as breakpoints (`watch::watch_list`), so no step
//! sees a kink (docs/models.md, "A leg flies in one piece of the Mach range").

use super::Runner;
use crate::aero::{IncidencePiece, MachPiece};
use crate::atmosphere::Piece;
use crate::guidance::Mode;
use crate::sim::dynamics::{Dynamics, StateVector};
use crate::sim::events::DEPARTURE_S;
use std::cell::OnceCell;

/// The pieces a leg flies in, with the time, state and mode they were chosen at: the pieces
/// a located breakpoint's next leg departs into, chosen once for the breakpoint's switches
/// and again for the leg ([`Runner::leg_dynamics_reusing`]).
#[derive(Clone, Copy)]
pub(super) struct LegPieces {
    at: (f64, StateVector, Mode),
    air: Piece,
    mach: MachPiece,
    incidence: IncidencePiece,
}

impl LegPieces {
    /// The pieces of `dynamics`, chosen at (`t`, `y`).
    pub(super) fn of(dynamics: &Dynamics<'_>, (t, y): (f64, &StateVector)) -> Self {
        LegPieces {
            at: (t, *y, dynamics.mode),
            air: dynamics.air,
            mach: dynamics.mach_piece,
            incidence: dynamics.incidence_piece,
        }
    }
}

impl<'a> Runner<'a> {
    /// [`Self::leg_dynamics`], with the pieces of `chosen` when they were chosen at the same
    /// time, state and mode (the same pieces, without choosing them again).
    pub(super) fn leg_dynamics_reusing(
        &self,
        mode: Mode,
        (t, y): (f64, &StateVector),
        chosen: Option<LegPieces>,
    ) -> Dynamics<'a> {
        match chosen {
            Some(p) if p.at == (t, *y, mode) => Dynamics {
                air: p.air,
                mach_piece: p.mach,
                incidence_piece: p.incidence,
                ..self.dynamics(mode, t)
            },
            _ => self.leg_dynamics(mode, (t, y)),
        }
    }

    /// The right-hand side of a leg that starts at (`t`, `y`) in `mode`: in the piece of the
    /// atmosphere's profile the flight is in there, or departs into from a breakpoint, and in
    /// the pieces of the Mach and incidence ranges that hold its Mach number and incidence
    /// there (on a join: the one it departs into).
    pub(super) fn leg_dynamics(&self, mode: Mode, (t, y): (f64, &StateVector)) -> Dynamics<'a> {
        let s = self.scaling.to_state(y);
        let climbing = s.velocity_m_s * s.flight_path_angle_rad.sin() > 0.0;
        let aero = self.environment.aerodynamics;
        let air = Piece::at(
            self.environment.atmosphere,
            s.altitude_m,
            climbing,
            aero.reads_temperature(),
        );
        let whole = Dynamics {
            air,
            ..self.dynamics(mode, t)
        };
        // Where the atmosphere is evaluated as it is (above 86 km), so are the aerodynamics
        // and the schedule (whose nodes are then watched as they are).
        if air.is_model_as_is() {
            return whole;
        }
        // Whether a quantity rises from (t, y), read along the derivative as a start on a
        // watched root is ([`DEPARTURE_S`]); the derivative is taken once.
        let derivative = OnceCell::new();
        let departs_upwards = |quantity: &dyn Fn(f64, &StateVector) -> f64| {
            let f: &StateVector = derivative.get_or_init(|| {
                let mut f = StateVector::zeros();
                self.dynamics(mode, t).vector_derivative(t, y, &mut f);
                f
            });
            quantity(t + DEPARTURE_S, &(y + f * DEPARTURE_S)) > quantity(t, y)
        };
        let mach_of = |_: f64, y: &StateVector| {
            let s = self.scaling.to_state(y);
            s.velocity_m_s.abs() / air.speed_of_sound(s.altitude_m)
        };
        let mach = mach_of(t, y);
        let schedule_nodes = (self.schedule).map_or(&[][..], |p| {
            crate::guidance::schedule::mach_nodes(p.schedule)
        });
        let rising = || departs_upwards(&mach_of);
        let mach_piece = MachPiece::at(aero.mach_joins(), mach, rising).and(MachPiece::at(
            schedule_nodes,
            mach,
            rising,
        ));
        let in_mach_piece = Dynamics {
            mach_piece,
            ..whole
        };
        let incidence_joins = aero.incidence_joins();
        if incidence_joins.is_empty() || !mode.varies_incidence() {
            return in_mach_piece;
        }
        let incidence_of = |t: f64, y: &StateVector| in_mach_piece.incidence(t, y);
        let incidence_piece = IncidencePiece::at(incidence_joins, incidence_of(t, y), || {
            departs_upwards(&incidence_of)
        });
        Dynamics {
            incidence_piece,
            ..in_mach_piece
        }
    }
}
