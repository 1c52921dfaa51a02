//! What a leg watches: each function whose sign change stops the integrator, tagged with
//! what its crossing means.

use super::dynamics::{Dynamics, LENGTH_SCALE_M, StateVector};
use super::events::{StepEnd, excursion, scalar_excursion};
use super::integrate::EventFunction;
use super::locate::difference_rate;
use crate::atmosphere::Piece;
use crate::guidance::{Flight, Switch, SwitchValue};
use crate::scenario::{Direction, EndCondition, Phase, Watched, event_names};
use std::cell::Cell;
use std::f64::consts::FRAC_PI_2;

/// What a watched crossing means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    /// One of the phase's end conditions.
    End(EndCondition),
    /// The surface reached falling: the flight ends in any phase.
    Ground,
    /// A kink of the atmosphere's profile: a new leg starts, the phase goes on.
    Breakpoint,
    /// The guidance law changes mode.
    Switch(Switch),
    /// Something worth recording that changes nothing: the event's name.
    Notice(&'static str),
}

/// The value whose zero is the crossing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Probe {
    /// A watched quantity minus a threshold.
    Quantity { watched: Watched, value: f64 },
    /// A guidance switch function.
    Guidance(SwitchValue),
    /// The commanded wing incidence minus a threshold, rad.
    Incidence { value_rad: f64 },
}

/// The values a leg's watches share: the speed of sound at the last few altitudes its
/// watched Mach numbers were taken at, the guidance's incidence at the last few states
/// its watched incidences were, and the flight condition at the last state a guidance
/// switch was evaluated at. The ends of a leg's pieces of the Mach and incidence ranges
/// (and a schedule's Mach nodes) read the same states (a step's end, and the probes of its
/// rate), and a mode's switches (alpha_max, the load limit, another mode's incidence) all
/// read a step's end, so each state's atmosphere, incidence and flight condition are
/// evaluated once, not once per watch. The values are the models' own, bit for bit.
#[derive(Default)]
pub struct LegMemo<'a> {
    sound_speeds: Recent<f64, (f64, Option<f64>)>,
    incidences: Recent<(f64, StateVector), f64>,
    flight: Cell<Option<(f64, StateVector, Flight<'a>)>>,
}

impl<'a> LegMemo<'a> {
    /// The flight condition `dynamics` reads at (`t`, `y`).
    fn flight(&self, dynamics: &Dynamics<'a>, t: f64, y: &StateVector) -> Flight<'a> {
        if let Some((tk, yk, flight)) = self.flight.get()
            && tk == t
            && yk == *y
        {
            return flight;
        }
        let (flight, _) = dynamics.flight(t, &dynamics.scaling.to_state(y));
        self.flight.set(Some((t, *y, flight)));
        flight
    }

    /// The speed of sound at `altitude_m` in `air`, m/s, and its slope da/dz where the
    /// piece's formulas give it ([`Piece::speed_of_sound_and_slope`]), 1/s.
    fn speed_of_sound(&self, air: &Piece, altitude_m: f64) -> (f64, Option<f64>) {
        (self.sound_speeds).get(altitude_m, || air.speed_of_sound_and_slope(altitude_m))
    }

    /// The incidence `dynamics` commands at (`t`, `y`), rad.
    fn incidence(&self, dynamics: &Dynamics<'_>, t: f64, y: &StateVector) -> f64 {
        self.incidences.get((t, *y), || dynamics.incidence(t, y))
    }
}

/// The values of a function at its last [`RECENT`] arguments.
struct Recent<K, V> {
    kept: Cell<[Option<(K, V)>; RECENT]>,
    /// The slot the next new argument takes.
    next: Cell<usize>,
}

/// How many arguments [`Recent`] keeps: a step's start and end and their probes.
const RECENT: usize = 4;

impl<K: Copy, V: Copy> Default for Recent<K, V> {
    fn default() -> Self {
        Recent {
            kept: Cell::new([None; RECENT]),
            next: Cell::new(0),
        }
    }
}

impl<K: Copy + PartialEq, V: Copy> Recent<K, V> {
    /// The value at `key`: a kept one, or `compute()`, then kept.
    fn get(&self, key: K, compute: impl FnOnce() -> V) -> V {
        let mut kept = self.kept.get();
        if let Some((_, v)) = kept.iter().flatten().find(|(k, _)| *k == key) {
            return *v;
        }
        let v = compute();
        let slot = self.next.get();
        kept[slot] = Some((key, v));
        self.kept.set(kept);
        self.next.set((slot + 1) % RECENT);
        v
    }
}

/// One watched function of one leg.
pub struct Watch<'a> {
    dynamics: &'a Dynamics<'a>,
    memo: &'a LegMemo<'a>,
    probe: Probe,
    direction: Direction,
    pub role: Role,
    /// The leg evaluates its formulas continued past this threshold (an end of its piece of
    /// the atmosphere or of the Mach range): a crossing and return inside one step must not
    /// go unseen ([`EventFunction::excursion`]).
    continued: bool,
}

impl EventFunction for Watch<'_> {
    fn value(&self, t: f64, y: &StateVector) -> f64 {
        match self.probe {
            Probe::Quantity { watched, value } => {
                let s = self.dynamics.scaling.to_state(y);
                let observed = match watched {
                    Watched::Altitude => s.altitude_m,
                    Watched::Speed => s.velocity_m_s.abs(),
                    Watched::VerticalVelocity => s.velocity_m_s * s.flight_path_angle_rad.sin(),
                    Watched::FlightPathAngleMagnitude => s.flight_path_angle_rad.abs(),
                    Watched::Mach => {
                        let (sound, _) =
                            (self.memo).speed_of_sound(&self.dynamics.air, s.altitude_m);
                        s.velocity_m_s.abs() / sound
                    }
                };
                observed - value
            }
            Probe::Guidance(switch) => switch.value(&self.memo.flight(self.dynamics, t, y)),
            Probe::Incidence { value_rad } => self.memo.incidence(self.dynamics, t, y) - value_rad,
        }
    }
    fn direction(&self) -> Direction {
        self.direction
    }
    /// A watched quantity's rate from the state's derivative: the altitude's, the speed's,
    /// the flight-path angle's components, V' sin(theta) + V cos(theta) theta' for the
    /// vertical velocity, and for the Mach number M = |V| / a(z)
    /// M' = sign(V) V' / a - |V| (da/dz) z' / a^2 with the piece's own slope of the speed of
    /// sound; the central difference along `f` for a guidance switch, the incidence, and a
    /// Mach number in the model as it is (above 86 km).
    fn rate(&self, t: f64, y: &StateVector, f: &StateVector) -> f64 {
        let Probe::Quantity { watched, .. } = self.probe else {
            return difference_rate(self, (t, y, f));
        };
        let scaling = &self.dynamics.scaling;
        // The scaled state is linear in the physical one, so its rate converts as it does.
        let (s, d) = (scaling.to_state(y), scaling.to_state(f));
        let (v, theta) = (s.velocity_m_s, s.flight_path_angle_rad);
        match watched {
            Watched::Altitude => d.altitude_m,
            Watched::Speed => v.signum() * d.velocity_m_s,
            Watched::VerticalVelocity => {
                d.velocity_m_s * theta.sin() + v * theta.cos() * d.flight_path_angle_rad
            }
            Watched::FlightPathAngleMagnitude => theta.signum() * d.flight_path_angle_rad,
            Watched::Mach => match self.memo.speed_of_sound(&self.dynamics.air, s.altitude_m) {
                (a, Some(slope)) => {
                    v.signum() * d.velocity_m_s / a - v.abs() * slope * d.altitude_m / (a * a)
                }
                (_, None) => difference_rate(self, (t, y, f)),
            },
        }
    }
    /// An end of the leg's piece of the atmosphere is watched for excursions on the step's
    /// interpolant of the altitude; an end of its piece of the Mach or incidence range, on
    /// the cubic Hermite interpolant of the Mach number or incidence from its values and
    /// rates at the step's ends ([`EventFunction::rate`]).
    fn excursion(&self, a: StepEnd<'_>, b: StepEnd<'_>) -> Option<f64> {
        if !self.continued {
            return None;
        }
        if let Probe::Quantity {
            watched: Watched::Altitude,
            value,
        } = self.probe
        {
            return excursion(a, b, ALTITUDE_COMPONENT, value / LENGTH_SCALE_M);
        }
        let rate = |(t, y, f): StepEnd<'_>| (self.value(t, y), self.rate(t, y, f));
        scalar_excursion((a.0, b.0), rate(a), rate(b))
    }
    fn watches_excursions(&self) -> bool {
        self.continued
    }
    /// A bound of the leg's piece of the atmosphere, or any other breakpoint, is a change of
    /// formulas, not an event anyone reads: a state up to [`BREAKPOINT_SETTLE_S`] past it
    /// will do, and up to [`MACH_JOIN_SETTLE_S`] past an end of the leg's piece of the Mach
    /// or incidence range.
    fn settle_within_s(&self) -> Option<f64> {
        match (self.role, self.is_piece_join()) {
            (Role::Breakpoint, true) => Some(MACH_JOIN_SETTLE_S),
            (Role::Breakpoint, false) => Some(BREAKPOINT_SETTLE_S),
            _ => None,
        }
    }
    /// [`MACH_JOIN_SETTLE_S`] for an end of the leg's piece of the Mach or incidence range.
    fn aim_window_s(&self) -> Option<f64> {
        (self.role == Role::Breakpoint && self.is_piece_join()).then_some(MACH_JOIN_SETTLE_S)
    }
}

impl Watch<'_> {
    /// Whether this is an end of the leg's piece of the Mach or incidence range, whose
    /// formulas the leg continues past it.
    fn is_piece_join(&self) -> bool {
        let join = matches!(
            self.probe,
            Probe::Quantity {
                watched: Watched::Mach,
                ..
            } | Probe::Incidence { .. }
        );
        self.continued && join
    }
}

/// How far past a breakpoint the next leg may start, s. Over that time the leg flies the
/// previous piece's formulas continued (`atmosphere::Piece`): at 8 km/s and the largest jump
/// in slope of the profiles (6.5 K/km in temperature), the state moves by about 1e-12 of its
/// scale. Other events are located to 1e-10 s.
pub const BREAKPOINT_SETTLE_S: f64 = 1e-6;

/// How far past a join of the aerodynamics' Mach range the next leg may start, s. Over that
/// time the leg flies its piece's formulas continued, which part from the next piece's as
/// (jump in d^2 C/dM^2) dM^2 / 2 at a C1 join: with the build-up's largest jump (23, at
/// M 1.2), dM/dt = 0.05 /s and C_D about 0.2, the drag is off by 1.4e-9 of itself at the
/// window's end, and the velocity by about 1e-12 m/s after it. A wide window lets the first
/// trial state, aimed half a window past the crossing on the step's interpolant, land past
/// it.
pub const MACH_JOIN_SETTLE_S: f64 = 1e-4;

/// The altitude's index in the scaled state vector ([`StateVector`]).
const ALTITUDE_COMPONENT: usize = 1;

/// Everything a leg of `phase` watches under `dynamics`: the phase's crossing conditions,
/// the ground (unless the phase ends on `impact` itself), a loop (theta past 90 deg, in a
/// phase that is not vertical), the guidance mode's `switches`, the Mach numbers at which
/// the phase's schedule has a kink (where the leg flies the whole Mach range; elsewhere they
/// are ends of its piece), the ends of the leg's piece of the Mach range
/// and the bounds of its piece of the atmosphere's profile (the breakpoints it can cross
/// first), in that order (the first of simultaneous crossings wins).
/// The values several watches read are shared through `memo`.
pub fn watch_list<'a>(
    phase: &Phase,
    switches: &[Switch],
    dynamics: &'a Dynamics<'a>,
    memo: &'a LegMemo<'a>,
) -> Vec<Watch<'a>> {
    let quantity = |watched, value, direction, role| Watch {
        dynamics,
        memo,
        probe: Probe::Quantity { watched, value },
        direction,
        role,
        continued: false,
    };
    let mut list: Vec<Watch<'a>> = phase
        .ends
        .iter()
        .filter_map(|end| match *end {
            EndCondition::Crossing {
                watched,
                value,
                direction,
                ..
            } => Some(quantity(watched, value, direction, Role::End(*end))),
            _ => None,
        })
        .collect();
    if !phase.ends.contains(&EndCondition::IMPACT) {
        list.push(quantity(
            Watched::Altitude,
            0.0,
            Direction::Falling,
            Role::Ground,
        ));
    }
    if !phase.guidance.is_vertical() {
        list.push(quantity(
            Watched::FlightPathAngleMagnitude,
            FRAC_PI_2,
            Direction::Rising,
            Role::Notice(event_names::LOOPED),
        ));
    }
    list.extend(switches.iter().map(|s| Watch {
        dynamics,
        memo,
        probe: Probe::Guidance(s.value),
        direction: s.direction,
        role: Role::Switch(*s),
        continued: false,
    }));
    // A Mach schedule's nodes are the ends of the leg's piece of the Mach range, except
    // where the atmosphere (and with it the aerodynamics and the schedule) is evaluated as it
    // is, above 86 km (`run::leg_pieces`): there they are watched as they are.
    let as_is = dynamics.air.is_model_as_is();
    let mach_kinks = (dynamics.schedule.filter(|_| as_is)).map_or(&[][..], |p| {
        crate::guidance::schedule::mach_nodes(p.schedule)
    });
    list.extend(
        mach_kinks
            .iter()
            .map(|&mach| quantity(Watched::Mach, mach, Direction::Either, Role::Breakpoint)),
    );
    let continued = |probe| Watch {
        dynamics,
        memo,
        probe,
        direction: Direction::Either,
        role: Role::Breakpoint,
        continued: true,
    };
    let quantity_at = |watched| move |value| continued(Probe::Quantity { watched, value });
    list.extend((dynamics.mach_piece.ends()).map(quantity_at(Watched::Mach)));
    list.extend(
        (dynamics.incidence_piece.ends())
            .map(|value_rad| continued(Probe::Incidence { value_rad })),
    );
    list.extend((dynamics.air.bounds()).map(quantity_at(Watched::Altitude)));
    list
}
