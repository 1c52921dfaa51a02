//! Equations of motion of a 2-D point mass (thesis Section VII, with the Earth options of
//! [`crate::earth`]), on a scaled state vector.
//!
//! Along the path:   m dV/dt = F - D - m g sin(theta)
//! Normal to it:     V dtheta/dt = L/m - g cos(theta) + V^2 cos(theta)/(R+y) [round Earth]
//! Position:         dx/dt = V cos(theta) R/(R+y) [R/(R+y) = 1 on a flat Earth],
//!                   dy/dt = V sin(theta)
//! Mass:             dm/dt = -mdot of the burning segment;  impulse: dI/dt = F.
//! Thrust acts along the flight path (zero angle of attack, Section II assumption 3);
//! D = C_D q S_ref, L = C_L q S_ref, q = rho V^2/2 (Section VII), with C_D and C_L at the
//! wing incidence the guidance mode commands. While a mode holds the flight path (or a
//! turn rate), the lift is exactly the one that makes dtheta/dt = 0 (that rate) and
//! dtheta/dt is set to it. Under a pitch program the thrust acts along the body, at the angle
//! of attack alpha to the path: F cos(alpha) along it and F sin(alpha) normal to it
//! ([`crate::guidance::schedule`]).
//!
//! In a vertical phase theta is held at +/-90 deg and V is the signed speed along the
//! vertical: dV/dt = (F - D sign V)/m - g, dtheta/dt = 0, dx/dt = 0, dy/dt = V.

use crate::aero::{Aerodynamics, FlightCondition, IncidencePiece, MachPiece, NO_FORCES};
use crate::atmosphere::{Ambient, AtmosphereModel, Piece};
use crate::earth::Earth;
use crate::guidance::{Flight, Mode};
use crate::propulsion::Segment;
use crate::scenario::Schedule;
use nalgebra::SVector;

/// The integrated state, scaled so that one absolute tolerance suits every component:
/// [x / 1 km, y / 1 km, V / (1 km/s), theta (rad), m / m_launch, impulse / (m_launch 1 km/s)].
pub type StateVector = SVector<f64, 6>;

pub const LENGTH_SCALE_M: f64 = 1000.0;
pub const SPEED_SCALE_M_S: f64 = 1000.0;

/// The state in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    pub range_m: f64,
    pub altitude_m: f64,
    /// Speed along the path, m/s (signed in vertical phases).
    pub velocity_m_s: f64,
    pub flight_path_angle_rad: f64,
    pub mass_kg: f64,
    pub impulse_n_s: f64,
}

/// Converts between [`State`] and the scaled [`StateVector`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scaling {
    pub mass_kg: f64,
}

impl Scaling {
    pub fn to_vector(&self, s: &State) -> StateVector {
        StateVector::from([
            s.range_m / LENGTH_SCALE_M,
            s.altitude_m / LENGTH_SCALE_M,
            s.velocity_m_s / SPEED_SCALE_M_S,
            s.flight_path_angle_rad,
            s.mass_kg / self.mass_kg,
            s.impulse_n_s / (self.mass_kg * SPEED_SCALE_M_S),
        ])
    }

    pub fn to_state(&self, v: &StateVector) -> State {
        State {
            range_m: v[0] * LENGTH_SCALE_M,
            altitude_m: v[1] * LENGTH_SCALE_M,
            velocity_m_s: v[2] * SPEED_SCALE_M_S,
            flight_path_angle_rad: v[3],
            mass_kg: v[4] * self.mass_kg,
            impulse_n_s: v[5] * self.mass_kg * SPEED_SCALE_M_S,
        }
    }
}

/// The physical models a trajectory uses.
#[derive(Debug, Clone, Copy)]
pub struct Environment<'a> {
    pub atmosphere: AtmosphereModel,
    pub earth: &'a Earth,
    pub aerodynamics: &'a Aerodynamics,
}

/// Forces and flight condition at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forces {
    pub mach: f64,
    pub dynamic_pressure_pa: f64,
    pub thrust_n: f64,
    pub drag_n: f64,
    pub lift_n: f64,
    pub gravity_m_s2: f64,
    pub burn_rate_kg_s: f64,
    /// Wing incidence commanded, rad (under a pitch program: the angle of attack).
    pub wing_incidence_rad: f64,
    /// Angle from the flight path to the thrust, rad (0 but under a pitch program).
    pub thrust_angle_rad: f64,
}

/// The schedule a phase's law reads, and when that phase began (its time axis), s.
#[derive(Debug, Clone, Copy)]
pub struct PhaseSchedule<'a> {
    pub schedule: &'a Schedule,
    pub phase_start_s: f64,
}

/// The right-hand side for one leg: a fixed guidance mode, a fixed burning segment (or
/// none) and one smooth piece of the atmosphere's profile ([`Piece`]: the leg watches its
/// bounds, so no step of it sees a kink of the profile).
#[derive(Debug, Clone, Copy)]
pub struct Dynamics<'a> {
    pub environment: Environment<'a>,
    /// The piece of the atmosphere's profile the leg flies in ([`Piece::whole`] off a leg).
    pub air: Piece,
    /// The piece of the Mach range (between two joins of the vehicle's aerodynamics or of
    /// the phase's Mach schedule) whose formulas the leg evaluates ([`MachPiece::WHOLE`] off
    /// a leg).
    pub mach_piece: MachPiece,
    /// The piece of the incidence range (between two incidence nodes of the vehicle's
    /// declared tables) whose cell formulas the leg evaluates ([`IncidencePiece::WHOLE`] off
    /// a leg, and on a leg whose incidence is constant).
    pub incidence_piece: IncidencePiece,
    pub mode: Mode,
    pub segment: Option<&'a Segment>,
    pub scaling: Scaling,
    pub schedule: Option<PhaseSchedule<'a>>,
}

impl<'a> Dynamics<'a> {
    /// Whether the right-hand side reads the time, not only the state: a schedule of more
    /// than one node in time since the phase began (a pitch program or an incidence schedule
    /// by `elapsed`; one node is a constant).
    pub fn depends_on_time(&self) -> bool {
        self.schedule.is_some_and(|p| {
            p.schedule.axis == crate::scenario::ScheduleAxis::Elapsed && p.schedule.at.len() > 1
        })
    }

    /// The flight condition guidance reads at time `t`, state `s`, with the ambient air.
    #[inline(always)]
    pub fn flight(&self, t: f64, s: &State) -> (Flight<'a>, Ambient) {
        let env = &self.environment;
        let ambient = self.air.ambient(s.altitude_m);
        let speed = s.velocity_m_s.abs();
        let mach = speed / ambient.speed_of_sound_m_s;
        let theta = s.flight_path_angle_rad;
        let condition = FlightCondition::in_air(mach, 0.0, &ambient)
            .in_piece(self.mach_piece)
            .in_incidence_piece(self.incidence_piece);
        let dynamic_pressure_pa = 0.5 * ambient.density_kg_m3 * speed * speed;
        let flight = Flight {
            mach,
            dynamic_pressure_pa,
            aero: if dynamic_pressure_pa > 0.0 {
                env.aerodynamics.curves(&condition)
            } else {
                NO_FORCES
            },
            reference_area_m2: env.aerodynamics.reference_area_m2,
            mass_kg: s.mass_kg,
            gravity_m_s2: env.earth.gravity(s.altitude_m),
            g0_m_s2: env.earth.g0_m_s2,
            velocity_m_s: speed,
            flight_path_angle_rad: theta,
            horizon_turn_rate_rad_s: env
                .earth
                .horizon_turn_rate(s.altitude_m, speed * theta.cos()),
            scheduled_angle_rad: self.schedule.map_or(0.0, |p| {
                let machs = (mach, condition.branch_mach);
                crate::guidance::schedule::angle(p.schedule, t - p.phase_start_s, machs)
            }),
        };
        (flight, ambient)
    }

    /// The wing incidence the leg's guidance mode commands at time `t`, scaled state `y`,
    /// rad.
    pub fn incidence(&self, t: f64, y: &StateVector) -> f64 {
        let (flight, _) = self.flight(t, &self.scaling.to_state(y));
        self.mode.incidence(&flight)
    }

    /// Thrust, aerodynamic forces and gravity at time `t`, state `s`.
    ///
    /// Always inlined: whether LLVM inlined it into the solver's loop (through
    /// [`Self::vector_derivative_and_forces`]) moved with unrelated changes to the leg's
    /// watcher, by 1-3 % of a trajectory's instructions either way (docs/performance.md,
    /// "Legs aimed at the far node of their cell").
    #[inline(always)]
    pub fn forces(&self, t: f64, s: &State) -> Forces {
        let env = &self.environment;
        let (flight, ambient) = self.flight(t, s);
        let q = flight.dynamic_pressure_pa;
        let alpha = self.mode.incidence(&flight);
        let (cd, cl) = if q > 0.0 {
            flight.aero.coefficients(alpha)
        } else {
            (0.0, 0.0)
        };
        let area = env.aerodynamics.reference_area_m2;
        let lift_n = match self.mode.held_turn_rate() {
            Some(rate) => flight.lift_for_turn_rate_n(rate),
            None => cl * q * area,
        };
        let (burn_rate_kg_s, thrust_n) = match self.segment {
            Some(seg) => (
                seg.burn_rate_kg_s,
                seg.law.thrust(seg.burn_rate_kg_s, ambient.pressure_pa),
            ),
            None => (0.0, 0.0),
        };
        Forces {
            mach: flight.mach,
            dynamic_pressure_pa: q,
            thrust_n,
            drag_n: cd * q * area,
            lift_n,
            gravity_m_s2: flight.gravity_m_s2,
            burn_rate_kg_s,
            wing_incidence_rad: alpha,
            thrust_angle_rad: if self.mode == Mode::Attitude {
                alpha
            } else {
                0.0
            },
        }
    }

    /// Time derivative of the SI state at time `t`, with the forces it came from.
    #[inline]
    pub fn derivative_and_forces(&self, t: f64, s: &State) -> (State, Forces) {
        let f = self.forces(t, s);
        let m = s.mass_kg;
        let v = s.velocity_m_s;
        let (dv, dtheta, dx, dy) = if self.mode == Mode::Vertical {
            let drag = f.drag_n * v.signum();
            ((f.thrust_n - drag) / m - f.gravity_m_s2, 0.0, 0.0, v)
        } else {
            let (sin, cos) = s.flight_path_angle_rad.sin_cos();
            let earth = self.environment.earth;
            // The thrust is along the flight path except under attitude guidance: sin 0 and
            // cos 0 exactly, without the call.
            let (thrust_sin, thrust_cos) = if f.thrust_angle_rad == 0.0 {
                (0.0, 1.0)
            } else {
                f.thrust_angle_rad.sin_cos()
            };
            let dv = (f.thrust_n * thrust_cos - f.drag_n) / m - f.gravity_m_s2 * sin;
            let dtheta = match self.mode.held_turn_rate() {
                Some(rate) => rate,
                None => {
                    ((f.thrust_n * thrust_sin + f.lift_n) / m - f.gravity_m_s2 * cos) / v
                        + earth.horizon_turn_rate(s.altitude_m, v * cos)
                }
            };
            let dx = v * cos * earth.surface_factor(s.altitude_m);
            (dv, dtheta, dx, v * sin)
        };
        let rate = State {
            range_m: dx,
            altitude_m: dy,
            velocity_m_s: dv,
            flight_path_angle_rad: dtheta,
            mass_kg: -f.burn_rate_kg_s,
            impulse_n_s: f.thrust_n,
        };
        (rate, f)
    }

    /// Derivative of the scaled state vector (what the integrator calls).
    pub fn vector_derivative(&self, t: f64, y: &StateVector, dy: &mut StateVector) {
        self.vector_derivative_and_forces(t, y, dy);
    }

    /// [`Self::vector_derivative`], returning the forces it came from (what a recorded
    /// sample shows at an accepted point, [`crate::sim::record::Sample::observe`]).
    #[inline]
    pub fn vector_derivative_and_forces(
        &self,
        t: f64,
        y: &StateVector,
        dy: &mut StateVector,
    ) -> Forces {
        let (d, forces) = self.derivative_and_forces(t, &self.scaling.to_state(y));
        *dy = self.scaling.to_vector(&d);
        forces
    }
}
