//! The smooth pieces of an atmosphere's profile, as integration legs evaluate them.
//!
//! A profile is smooth between two consecutive breakpoints ([`AtmosphereModel::breakpoints_m`]:
//! layer bases, the nodes of Table 8's molecular-weight ratio) and has a kink at each. An
//! explicit Runge-Kutta step that straddles a kink has a local error of the order of h^2
//! times the jump in slope, not h^(p+1): its error estimate rejects it, and the steps before
//! the kink shrink one by one until one ends short of it. Ending the leg where the flight
//! crosses the breakpoint does not prevent this, because the crossing is only found after a
//! step across it has been accepted.
//!
//! The remedy is to lock the formulas a leg evaluates (M. B. Carver, "Efficient integration
//! over discontinuities in ordinary differential equation simulations", Mathematics and
//! Computers in Simulation 20, 1978; Hairer, Norsett & Wanner, *Solving Ordinary
//! Differential Equations I*, Section II.6): a leg flies in one [`Piece`], whose own
//! formulas are continued smoothly past its bounds; the leg watches the two bounds, and at
//! a located crossing the next leg starts in the neighbouring piece. Inside its piece a
//! piece's value is bit for bit the model's; past a bound (only inside the step that
//! crosses it, which the event search then cuts at the crossing) it is the continuation.

use super::AtmosphereModel;
use super::naca1925::{Z_ISOTHERMAL_M, naca1925_layer, naca1925_layer_speed_of_sound_and_slope};
use super::us1976_lower::{self, WeightPiece};
use super::{Ambient, us1976_tables};
use std::sync::OnceLock;

/// Farthest past a piece's bounds its formulas are continued, m; beyond, the model itself.
/// (Every layer's formulas stay physical over 10 km: the steepest lapse, 6.5 K/km, moves a
/// temperature of at least 186 K by 65 K.) A step reaching that far past a bound sees the
/// model's kink there as before: it is rejected, or crosses the bound and is cut there.
const CONTINUATION_M: f64 = 10_000.0;

/// A state this close to a breakpoint lies on it, m: its piece is the one the flight
/// departs into (a located crossing lies within about 1e-10 s of flight past it).
const ON_BREAKPOINT_M: f64 = 1e-3;

/// One smooth piece of an atmosphere's profile: the altitudes between two consecutive
/// breakpoints and the formulas that hold there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    model: AtmosphereModel,
    /// The breakpoint below, m (-inf for the lowest piece).
    pub lower_m: f64,
    /// The breakpoint above, m (+inf for the highest piece).
    pub upper_m: f64,
    formulas: Formulas,
}

/// The formulas a piece evaluates.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Formulas {
    /// U.S. 1976 below 86 km: Table 4's layer and Table 8's piece (`None` when the flight
    /// does not read the kinetic temperature, the only quantity Table 8 enters: its nodes
    /// are then no breakpoints, and Table 8 is evaluated as it is).
    Us1976Lower {
        layer: usize,
        weight: Option<WeightPiece>,
    },
    /// NACA 1925: the troposphere or the isothermal layer.
    Naca1925 { isothermal: bool },
    /// The model as it is (vacuum; U.S. 1976 above 86 km, whose own kinks the integrator
    /// still steps across; the whole profile of [`Piece::whole`]).
    Model,
}

impl Piece {
    /// The whole profile as one piece: the model everywhere, no bounds (for evaluating single
    /// states, not for integrating across breakpoints).
    pub fn whole(model: AtmosphereModel) -> Piece {
        Piece {
            model,
            lower_m: f64::NEG_INFINITY,
            upper_m: f64::INFINITY,
            formulas: Formulas::Model,
        }
    }

    /// The piece of `model`'s profile that a flight at `altitude_m` is in, or departs into
    /// (`climbing` or not) when it lies on a breakpoint; between the breakpoints of what the
    /// flight reads ([`AtmosphereModel::breakpoints_read_m`]: `temperature_read`, whether
    /// its aerodynamics read the kinetic temperature).
    pub fn at(
        model: AtmosphereModel,
        altitude_m: f64,
        climbing: bool,
        temperature_read: bool,
    ) -> Piece {
        let breakpoints = breakpoints(model, temperature_read);
        let below = breakpoints
            .iter()
            .filter(|&&b| {
                if (altitude_m - b).abs() <= ON_BREAKPOINT_M {
                    climbing
                } else {
                    b < altitude_m
                }
            })
            .count();
        let lower_m = below
            .checked_sub(1)
            .map_or(f64::NEG_INFINITY, |i| breakpoints[i]);
        let upper_m = breakpoints.get(below).copied().unwrap_or(f64::INFINITY);
        Piece {
            model,
            lower_m,
            upper_m,
            formulas: formulas(model, (lower_m, upper_m), temperature_read),
        }
    }

    /// The piece's finite bounds, m: the breakpoints a leg in it watches.
    /// Whether the piece evaluates the model as it is, kinks included (vacuum, and U.S.
    /// 1976 above 86 km: air too thin for its roughness to cost steps).
    pub fn is_model_as_is(&self) -> bool {
        self.formulas == Formulas::Model
    }

    pub fn bounds(&self) -> impl Iterator<Item = f64> + use<> {
        [self.lower_m, self.upper_m]
            .into_iter()
            .filter(|b| b.is_finite())
    }

    /// The ambient state at `altitude_m` by the piece's formulas: the model's own inside
    /// the piece, their smooth continuation up to 10 km past its bounds, the
    /// model beyond.
    pub fn ambient(&self, altitude_m: f64) -> Ambient {
        let near = self.continues_to(altitude_m);
        match self.formulas {
            Formulas::Us1976Lower { layer, weight } if near => {
                us1976_lower::ambient_on(altitude_m, layer, weight)
            }
            Formulas::Naca1925 { isothermal } if near => naca1925_layer(altitude_m, isothermal),
            _ => self.model.ambient(altitude_m),
        }
    }

    /// Whether the piece's own formulas hold at `altitude_m`: inside it or within
    /// [`CONTINUATION_M`] past its bounds.
    fn continues_to(&self, altitude_m: f64) -> bool {
        altitude_m >= self.lower_m - CONTINUATION_M && altitude_m <= self.upper_m + CONTINUATION_M
    }

    /// The speed of sound of [`Self::ambient`], m/s, without the pressure and density
    /// where the piece's formulas give it alone ([`Self::speed_of_sound_and_slope`]).
    pub fn speed_of_sound(&self, altitude_m: f64) -> f64 {
        self.speed_of_sound_and_slope(altitude_m).0
    }

    /// The speed of sound of [`Self::ambient`], m/s, and where the piece's own formulas give
    /// it alone (a layer of U.S. 1976 below 86 km or of NACA 1925, continued), without the
    /// pressure and density and with its slope da/dz, 1/s: what a watched Mach number and its
    /// rate read. `None` for the model as it is (its slope is the watch's difference then).
    pub fn speed_of_sound_and_slope(&self, altitude_m: f64) -> (f64, Option<f64>) {
        let near = self.continues_to(altitude_m);
        let (a, slope) = match self.formulas {
            Formulas::Us1976Lower { layer, .. } if near => {
                us1976_lower::speed_of_sound_and_slope_on(altitude_m, layer)
            }
            Formulas::Naca1925 { isothermal } if near => {
                naca1925_layer_speed_of_sound_and_slope(altitude_m, isothermal)
            }
            _ => return (self.model.ambient(altitude_m).speed_of_sound_m_s, None),
        };
        (a, Some(slope))
    }
}

/// [`AtmosphereModel::breakpoints_read_m`], built once per process for each model and
/// reading (a leg chooses its piece from them).
fn breakpoints(model: AtmosphereModel, temperature_read: bool) -> &'static [f64] {
    static LISTS: [[OnceLock<Vec<f64>>; 2]; 3] = [const { [const { OnceLock::new() }; 2] }; 3];
    let index = match model {
        AtmosphereModel::UsStandard1976 => 0,
        AtmosphereModel::Naca1925 => 1,
        AtmosphereModel::Vacuum => 2,
    };
    LISTS[index][usize::from(temperature_read)]
        .get_or_init(|| model.breakpoints_read_m(temperature_read))
}

/// The formulas of `model` between the breakpoints `lower_m` and `upper_m`, read at a point
/// inside (1 m below the upper bound of the lowest piece).
fn formulas(
    model: AtmosphereModel,
    (lower_m, upper_m): (f64, f64),
    temperature_read: bool,
) -> Formulas {
    let inside = if lower_m.is_finite() && upper_m.is_finite() {
        0.5 * (lower_m + upper_m)
    } else if upper_m.is_finite() {
        upper_m - 1.0
    } else {
        lower_m + 1.0
    };
    match model {
        AtmosphereModel::UsStandard1976 if upper_m <= us1976_tables::Z7 => {
            let (layer, weight) = us1976_lower::pieces_at(inside);
            Formulas::Us1976Lower {
                layer,
                weight: temperature_read.then_some(weight),
            }
        }
        AtmosphereModel::Naca1925 => Formulas::Naca1925 {
            isothermal: inside >= Z_ISOTHERMAL_M,
        },
        _ => Formulas::Model,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MODELS: [AtmosphereModel; 3] = [
        AtmosphereModel::UsStandard1976,
        AtmosphereModel::Naca1925,
        AtmosphereModel::Vacuum,
    ];

    /// Inside its piece a piece evaluates the model bit for bit.
    #[test]
    fn a_piece_is_the_model_inside_it() {
        for (model, temperature_read) in MODELS.into_iter().flat_map(|m| [(m, true), (m, false)]) {
            for k in 0..=4000 {
                let z = -2_000.0 + 50.0 * k as f64;
                let piece = Piece::at(model, z, true, temperature_read);
                assert!(piece.lower_m <= z && z < piece.upper_m, "{model:?} {z}");
                let (a, b) = (piece.ambient(z), model.ambient(z));
                assert!(
                    a == b || (a.speed_of_sound_m_s.is_nan() && b.speed_of_sound_m_s.is_nan()),
                    "{model:?} at {z} m: {a:?} against {b:?}"
                );
            }
        }
    }

    /// A piece's speed of sound alone is its ambient state's, bit for bit, inside the piece,
    /// over its continuation and beyond it (where the model itself answers).
    #[test]
    fn the_speed_of_sound_alone_is_the_ambient_states() {
        for (model, temperature_read) in MODELS.into_iter().flat_map(|m| [(m, true), (m, false)]) {
            for start in [1_000.0, 15_000.0, 50_000.0, 84_000.0, 120_000.0] {
                let piece = Piece::at(model, start, true, temperature_read);
                for k in 0..=600 {
                    let z = -2_000.0 + 250.0 * k as f64;
                    let (alone, ambient) =
                        (piece.speed_of_sound(z), piece.ambient(z).speed_of_sound_m_s);
                    assert!(
                        alone.to_bits() == ambient.to_bits()
                            || (alone.is_nan() && ambient.is_nan()),
                        "{model:?} piece of {start} m at {z} m: {alone} against {ambient}"
                    );
                }
            }
        }
    }

    /// Past a bound the piece continues its own layer smoothly (the model has a kink there):
    /// 200 m above the tropopause, U.S. 1976's troposphere piece is still cooling at
    /// 6.5 K/km while the model is isothermal.
    #[test]
    fn past_a_bound_the_layer_is_continued() {
        let model = AtmosphereModel::UsStandard1976;
        let troposphere = Piece::at(model, 5_000.0, true, true);
        let top = troposphere.upper_m;
        assert!((top - us1976_lower::geometric(11_000.0)).abs() < 1e-6);
        let above = top + 200.0;
        let continued = troposphere.ambient(above).temperature_k;
        let model_t = model.ambient(above).temperature_k;
        assert!((model_t - 216.65).abs() < 1e-9);
        assert!(continued < model_t - 1.2 && continued > model_t - 1.4);
        // Finite and positive over the whole continuation, and the model beyond it.
        for dz in [1.0, 1_000.0, 9_999.0] {
            let a = troposphere.ambient(top + dz);
            assert!(a.temperature_k > 0.0 && a.pressure_pa > 0.0 && a.density_kg_m3 > 0.0);
        }
        assert_eq!(
            troposphere.ambient(top + 20_000.0),
            model.ambient(top + 20_000.0)
        );
    }

    /// On a breakpoint, the piece is the one the flight departs into.
    #[test]
    fn on_a_breakpoint_the_direction_chooses() {
        let model = AtmosphereModel::UsStandard1976;
        let b = model.breakpoints_m()[0];
        let up = Piece::at(model, b + 1e-7, true, true);
        let down = Piece::at(model, b + 1e-7, false, true);
        assert_eq!(up.lower_m, b);
        assert_eq!(down.upper_m, b);
        assert_eq!(Piece::at(model, b + 1.0, false, true).lower_m, b);
        assert_eq!(up.bounds().count(), 2);
        // Table 8's nodes are breakpoints only where the kinetic temperature is read.
        let nodes = |read: bool| {
            let p = Piece::at(model, 83_200.0, true, read);
            (p.lower_m, p.upper_m)
        };
        assert_eq!(nodes(true), (83_000.0, 83_500.0));
        let (lower, upper) = nodes(false);
        assert!((lower - us1976_lower::geometric(71_000.0)).abs() < 1e-6);
        assert!((upper - us1976_lower::geometric(84_852.0)).abs() < 1e-6);
        assert_eq!(Piece::at(model, 0.0, true, true).bounds().count(), 1);
        assert_eq!(
            Piece::at(AtmosphereModel::Vacuum, 0.0, true, true)
                .bounds()
                .count(),
            0
        );
    }
}
