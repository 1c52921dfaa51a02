//! The `audit:` block's model quantities as written: which number of the models an audit
//! recomputes, with its arguments (a Mach number, a thrust segment by name, an atmosphere).
//! `super::super::build` resolves the names and checks that the vehicle has what each quantity
//! needs; [`crate::audit`] computes them.

use super::AtmosphereChoice;
use crate::units::{self, Dimension, Kind};
use schemars::JsonSchema;
use serde::Deserialize;

/// Which surface of the vehicle.
#[derive(Debug, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SurfaceName {
    Wing,
    Tail,
}

/// A Mach number argument.
#[derive(Debug, Clone, Copy, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AtMach {
    pub mach: f64,
}

/// A Mach number, and optionally a zero-lift drag coefficient (on d^2) to use instead of the
/// build-up's.
#[derive(Debug, Clone, Copy, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AtMachWithDrag {
    pub mach: f64,
    /// C_D0 on d^2, e.g. Fig. 11's 0.09; absent: the build-up's at this Mach number.
    pub zero_lift_drag: Option<f64>,
}

/// The centre of pressure the stability equations aim at (Section III uses 13.4 ft).
#[derive(Debug, Clone, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AtCenterOfPressure {
    pub center_of_pressure: units::Quantity<units::Length>,
}

/// A thrust segment argument, by name.
#[derive(Debug, Clone, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OfSegment {
    pub segment: String,
}

/// A thrust segment in an atmosphere (the scenario's unless given).
#[derive(Debug, Clone, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SegmentInAtmosphere {
    pub segment: String,
    /// Atmosphere to use instead of the scenario's.
    pub atmosphere: Option<AtmosphereChoice>,
}

/// An altitude in an atmosphere (the scenario's unless given).
#[derive(Debug, Clone, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AtAltitude {
    pub altitude: units::Quantity<units::Length>,
    /// Atmosphere to use instead of the scenario's.
    pub atmosphere: Option<AtmosphereChoice>,
}

/// A segment with a specific impulse, for F = Isp x burn rate (Section VI).
#[derive(Debug, Clone, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SegmentIsp {
    pub segment: String,
    pub isp: units::Quantity<units::Time>,
}

/// A segment's nozzle with its expansion ratio and the gas's ratio of specific heats.
#[derive(Debug, Clone, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SegmentNozzle {
    pub segment: String,
    pub expansion_ratio: f64,
    pub gamma: f64,
}

/// A flight condition argument: altitude and speed.
#[derive(Debug, Clone, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AtFlight {
    pub altitude: units::Quantity<units::Length>,
    pub velocity: units::Quantity<units::Velocity>,
    /// Atmosphere to use instead of the scenario's.
    pub atmosphere: Option<AtmosphereChoice>,
}

/// A quantity of the scenario's models, not of a trajectory.
#[derive(Debug, Clone, Deserialize, JsonSchema, PartialEq)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ModelQuantity {
    /// Payload + structure + propellant.
    GrossMass,
    /// Propellant / gross (nu).
    PropellantFraction,
    /// mu = W0 / A: gross weight over body cross-section (Table I), as a pressure.
    WeightPerArea,
    /// Body length / diameter.
    Fineness,
    /// atan(d / (2 l_n)).
    NoseHalfAngle,
    /// Cone plus cylinder wetted area.
    BodyWettedArea,
    /// Tip chord of a trapezoidal panel.
    TipChord(SurfaceName),
    /// (16/3)(t/c)^2 of the wing, or of the tail on a wingless vehicle (Section IV: 0.0192).
    WaveDragFactor,
    /// 4 (pi/180)^2: induced drag per deg^2 (Section IV: 0.00122).
    InducedDragPerDegreeSquared,
    /// 4 (pi/180): lift slope per deg (Section V: 0.070).
    LiftSlopePerDegree,
    /// l_cp = l_cg - d/2 (Section III: 13.4 ft).
    RequiredCenterOfPressure,
    /// Eq. 3's 20.9 = 3 l_cp / sqrt(3.7) and 209 = 3 (l_N - l_cp) d^2 / sqrt(3.7) (ft units).
    Eq3LinearCoefficient(AtCenterOfPressure),
    Eq3Constant(AtCenterOfPressure),
    /// Eq. 4's 25.3 = l_cp / (0.55 sqrt(0.93)) and 63.5 = (l_N - l_cp) d^2 / (4 0.55 sqrt(0.93)).
    Eq4LinearCoefficient(AtCenterOfPressure),
    Eq4Constant(AtCenterOfPressure),
    /// Eq. 8's 2.4 = (l_W - l_cp) / (0.55 sqrt(0.93)).
    Eq8WingCoefficient(AtCenterOfPressure),
    /// Eq. 5's 0.66 = K d sqrt(3.7) / d^2 with K = 0.86.
    Eq5BodyFactor,
    /// Eq. 6's 317 = Eq. 3's constant / Eq. 5's factor.
    Eq6Constant(AtCenterOfPressure),
    /// The per-configuration Eq. 8 coefficients (292 / 42.2 for A ...), from Table I.
    Eq8MomentCoefficient,
    Eq8AreaCoefficient,
    /// Tail lifting area for a 0.5-caliber margin (Eq. 8) with the slender-body nose slope.
    Eq8TailLiftingArea(AtMach),
    /// The nose lift slope (per rad, on d^2) that makes Eq. 8 give Table I's tail area.
    Eq8ImpliedNoseSlope(AtMach),
    /// Centre of pressure, forward of the base (Eq. 7, slender-body nose).
    CenterOfPressure(AtMach),
    /// C_D at zero wing incidence on the vehicle's reference area (d^2 with the build-up).
    ZeroLiftDrag(AtMach),
    /// Wing incidence for maximum L/D (held at alpha_max), sea-level Reynolds number.
    AlphaForMaxLiftToDrag(AtMach),
    /// Wing incidence of maximum L/D without the alpha_max limit, sqrt(C_D0 / k') with
    /// C_Di = k' alpha^2 (Section V), from the build-up's C_D0 or a given one: what Table I's
    /// alpha_max is by assumption 4 (the incidence of maximum L/D at M 8).
    MaxLiftDragIncidence(AtMachWithDrag),
    /// Zero-lift drag that Table I's alpha_max implies at M 8: C_Di(alpha_max) on d^2.
    AlphaMaxImpliedZeroLiftDrag(AtMach),
    /// C_Di / (sqrt(M^2-1) C_LW^2) by linear theory: 1/4 (Section V prints 0.00305).
    InducedDragPerLiftSquared,
    /// Thrust of a segment at sea level (101,325 Pa).
    SeaLevelThrust(OfSegment),
    /// Isp x burn rate x g0 (Section VI: F_sea level = I_sp W_p-dot).
    IspThrust(SegmentIsp),
    /// Chamber pressure that the nozzle's exit pressure implies: P_c = P_e / (p_e/p_c), with
    /// p_e/p_c from the isentropic area ratio (Sutton, Rocket Propulsion Elements, Eq. 3-25).
    ChamberPressureFromExit(SegmentNozzle),
    /// Burn time of a segment.
    BurnTime(OfSegment),
    /// Altitude where the ambient pressure equals the segment's nozzle exit pressure, in the
    /// scenario's atmosphere (optimum expansion, Section VI).
    OptimumExpansionAltitude(SegmentInAtmosphere),
    /// Speed of sound at an altitude.
    SpeedOfSound(AtAltitude),
    /// Mach number of a speed at an altitude.
    Mach(AtFlight),
}

impl ModelQuantity {
    /// The dimension of the quantity (what the reference's unit must be).
    pub fn dimension(&self) -> Dimension {
        use ModelQuantity::*;
        match self {
            GrossMass => units::Mass::DIMENSION,
            WeightPerArea => units::Pressure::DIMENSION,
            NoseHalfAngle | AlphaForMaxLiftToDrag(_) | MaxLiftDragIncidence(_) => {
                units::Angle::DIMENSION
            }
            BodyWettedArea => units::Area::DIMENSION,
            TipChord(_) | RequiredCenterOfPressure | CenterOfPressure(_) => {
                units::Length::DIMENSION
            }
            Eq8TailLiftingArea(_) => units::Area::DIMENSION,
            SeaLevelThrust(_) | IspThrust(_) => units::Force::DIMENSION,
            ChamberPressureFromExit(_) => units::Pressure::DIMENSION,
            BurnTime(_) => units::Time::DIMENSION,
            OptimumExpansionAltitude(_) => units::Length::DIMENSION,
            SpeedOfSound(_) => units::Velocity::DIMENSION,
            _ => units::Ratio::DIMENSION,
        }
    }

    /// Short label for reports.
    pub fn label(&self) -> String {
        let text = format!("{self:?}");
        text.split('(').next().unwrap_or("").to_string()
    }
}

/// What the vehicle must have for a model quantity to be computed: checked when the scenario
/// is built, so an audit never fails on a missing part when it is judged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Need {
    /// The full Table I geometry (body with its nose).
    Geometry,
    /// The centre of gravity (the stability equations' l_cg).
    CenterOfGravity,
    Wing,
    Tail,
    /// A wing or, on a wingless vehicle, a tail.
    AnySurface,
    /// The wing's alpha_max.
    AlphaMax,
    /// The thesis's build-up aerodynamics (not tables).
    BuildUp,
}

impl ModelQuantity {
    /// What the vehicle must have for this quantity (the thrust segment aside).
    pub fn needs(&self) -> &'static [Need] {
        use ModelQuantity::*;
        use Need::*;
        match self {
            GrossMass
            | PropellantFraction
            | InducedDragPerDegreeSquared
            | LiftSlopePerDegree
            | Eq3LinearCoefficient(_)
            | Eq4LinearCoefficient(_)
            | InducedDragPerLiftSquared
            | ZeroLiftDrag(_)
            | SeaLevelThrust(_)
            | IspThrust(_)
            | ChamberPressureFromExit(_)
            | BurnTime(_)
            | OptimumExpansionAltitude(_)
            | SpeedOfSound(_)
            | Mach(_) => &[],
            WeightPerArea
            | Fineness
            | NoseHalfAngle
            | BodyWettedArea
            | Eq8MomentCoefficient
            | Eq8AreaCoefficient
            | Eq8TailLiftingArea(_)
            | CenterOfPressure(_) => &[Geometry],
            TipChord(SurfaceName::Wing) => &[Geometry, Wing],
            TipChord(SurfaceName::Tail) | Eq8ImpliedNoseSlope(_) => &[Geometry, Tail],
            WaveDragFactor => &[Geometry, AnySurface],
            RequiredCenterOfPressure
            | Eq3Constant(_)
            | Eq4Constant(_)
            | Eq8WingCoefficient(_)
            | Eq5BodyFactor
            | Eq6Constant(_) => &[Geometry, CenterOfGravity],
            AlphaForMaxLiftToDrag(_) => &[BuildUp],
            MaxLiftDragIncidence(_) => &[BuildUp, Geometry, Wing],
            AlphaMaxImpliedZeroLiftDrag(_) => &[Geometry, Wing, AlphaMax],
        }
    }

    /// The thrust segment the quantity names, and whether it must have a nozzle exit pressure.
    pub fn segment(&self) -> Option<(&str, bool)> {
        use ModelQuantity::*;
        match self {
            SeaLevelThrust(s) | BurnTime(s) => Some((&s.segment, false)),
            IspThrust(s) => Some((&s.segment, false)),
            ChamberPressureFromExit(s) => Some((&s.segment, true)),
            OptimumExpansionAltitude(s) => Some((&s.segment, true)),
            _ => None,
        }
    }

    /// The atmosphere the quantity asks for instead of the scenario's.
    pub fn atmosphere(&self) -> Option<AtmosphereChoice> {
        use ModelQuantity::*;
        match self {
            OptimumExpansionAltitude(s) => s.atmosphere,
            SpeedOfSound(a) => a.atmosphere,
            Mach(f) => f.atmosphere,
            _ => None,
        }
    }

    /// What is wrong with the quantity's own numbers, if anything.
    pub fn argument_problem(&self) -> Option<&'static str> {
        match self {
            ModelQuantity::ChamberPressureFromExit(n)
                if !(n.expansion_ratio > 1.0 && n.gamma > 1.0) =>
            {
                Some("need an expansion ratio above 1 and gamma above 1")
            }
            _ => None,
        }
    }
}
