//! Model quantities: numbers the thesis derives from its inputs (Table I geometry, Table II
//! power plant, its equations' constants), recomputed here so that a scenario's `audit:`
//! checks can hold them against the printed values without flying a trajectory.

use crate::aero::{AeroModel, FlightCondition};
use crate::atmosphere::AtmosphereModel;
use crate::geometry::{Geometry, Surface};
use crate::scenario::Scenario;
use crate::scenario::raw::AtmosphereChoice;
use crate::stability;
use crate::units::{self, Dimension, Kind, STANDARD_GRAVITY};
use schemars::JsonSchema;
use serde::Deserialize;

const FT: f64 = units::FT_M;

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

fn geometry(sc: &Scenario) -> Result<&Geometry, String> {
    sc.vehicle
        .geometry
        .as_ref()
        .ok_or_else(|| "the vehicle gives no full geometry (body.nose_length)".to_string())
}

fn surface(g: &Geometry, which: SurfaceName) -> Result<&Surface, String> {
    match which {
        SurfaceName::Wing => g.wing.as_ref().ok_or("the vehicle has no wing".into()),
        SurfaceName::Tail => g.tail.as_ref().ok_or("the vehicle has no tail".into()),
    }
}

/// The nozzle exit pressure P_e of segment `name`, Pa.
fn exit_pressure(sc: &Scenario, name: &str) -> Result<f64, String> {
    match segment(sc, name)?.law {
        crate::propulsion::ThrustLaw::Nozzle {
            exit_pressure_pa, ..
        } => Ok(exit_pressure_pa),
        _ => Err(format!("segment '{name}' has no nozzle exit pressure")),
    }
}

fn segment<'a>(sc: &'a Scenario, name: &str) -> Result<&'a crate::propulsion::Segment, String> {
    sc.program
        .segments
        .iter()
        .find(|s| s.name == name)
        .ok_or_else(|| format!("no thrust segment is called '{name}'"))
}

impl AtCenterOfPressure {
    fn ft(&self) -> f64 {
        self.center_of_pressure.si / FT
    }
}

/// Lengths and areas in the thesis's ft units for the stability equations' constants.
struct StabilityFt {
    l_cg: f64,
    d: f64,
    l_nose: f64,
}

impl StabilityFt {
    /// Eq. 3's constant, 3 (l_N - l_cp) d^2 / sqrt(3.7).
    fn eq3_constant(&self, l_cp: f64) -> f64 {
        3.0 * (self.l_nose - l_cp) * self.d * self.d / DELTA_CHORD_SQUARED_PER_AREA.sqrt()
    }

    /// Eq. 5's factor, K d sqrt(3.7) / d^2.
    fn eq5_body_factor(&self) -> f64 {
        SPREITER_K * self.d * DELTA_CHORD_SQUARED_PER_AREA.sqrt() / (self.d * self.d)
    }
}

fn stability_ft(g: &Geometry) -> Result<StabilityFt, String> {
    Ok(StabilityFt {
        l_cg: g
            .center_of_gravity_m
            .ok_or("the vehicle gives no centre of gravity")?
            / FT,
        d: g.body.diameter_m / FT,
        l_nose: g.body.length_m / FT,
    })
}

/// Root chord^2 / area of the thesis's two fin planforms (Section III: C_R1^2 = 3.7 S_T1
/// for the delta, C_R2^2 = 0.93 S_T2 for the trapezoid).
const DELTA_CHORD_SQUARED_PER_AREA: f64 = 3.7;
const TRAPEZOID_CHORD_SQUARED_PER_AREA: f64 = 0.93;
/// Spreiter's body effectiveness factor for the delta fins (Section III).
const SPREITER_K: f64 = 0.86;

/// Evaluate `q` for scenario `sc`, SI (ratios plain).
pub fn evaluate(q: &ModelQuantity, sc: &Scenario) -> Result<f64, String> {
    use ModelQuantity::*;
    let v = &sc.vehicle;
    let lcp = |s: &StabilityFt| s.l_cg - 0.5 * s.d;
    let trapezoid_arm =
        stability::TAIL_LIFT_ARM_PER_ROOT_CHORD * TRAPEZOID_CHORD_SQUARED_PER_AREA.sqrt();
    Ok(match q {
        GrossMass => v.launch_mass_kg,
        PropellantFraction => v.propellant_kg / v.launch_mass_kg,
        WeightPerArea => {
            v.launch_mass_kg * STANDARD_GRAVITY / geometry(sc)?.body.cross_section_m2()
        }
        Fineness => geometry(sc)?.body.fineness(),
        NoseHalfAngle => geometry(sc)?.body.nose_half_angle_rad(),
        BodyWettedArea => geometry(sc)?.body.wetted_area_m2(),
        TipChord(which) => surface(geometry(sc)?, *which)?.tip_chord_m(),
        WaveDragFactor => {
            let g = geometry(sc)?;
            let s = g
                .wing
                .as_ref()
                .or(g.tail.as_ref())
                .ok_or("the vehicle has no surfaces")?;
            crate::aero::buildup::wave_drag_factor(s.thickness_ratio)
        }
        InducedDragPerDegreeSquared => 4.0 * (std::f64::consts::PI / 180.0).powi(2),
        LiftSlopePerDegree => 4.0 * std::f64::consts::PI / 180.0,
        RequiredCenterOfPressure => lcp(&stability_ft(geometry(sc)?)?) * FT,
        Eq3LinearCoefficient(at) => 3.0 * at.ft() / DELTA_CHORD_SQUARED_PER_AREA.sqrt(),
        Eq3Constant(at) => stability_ft(geometry(sc)?)?.eq3_constant(at.ft()),
        Eq4LinearCoefficient(at) => at.ft() / trapezoid_arm,
        Eq4Constant(at) => {
            let s = stability_ft(geometry(sc)?)?;
            (s.l_nose - at.ft()) * s.d * s.d / (4.0 * trapezoid_arm)
        }
        Eq8WingCoefficient(at) => {
            let s = stability_ft(geometry(sc)?)?;
            (s.l_cg - at.ft()) / trapezoid_arm
        }
        Eq5BodyFactor => stability_ft(geometry(sc)?)?.eq5_body_factor(),
        Eq6Constant(at) => {
            let s = stability_ft(geometry(sc)?)?;
            s.eq3_constant(at.ft()) / s.eq5_body_factor()
        }
        Eq8MomentCoefficient => stability::eq8_coefficients_imperial(geometry(sc)?).0,
        Eq8AreaCoefficient => stability::eq8_coefficients_imperial(geometry(sc)?).1,
        Eq8TailLiftingArea(at) => {
            let g = geometry(sc)?;
            let s_w = g.wing.map_or(0.0, |w| w.lifting_area_m2()) / (FT * FT);
            stability::eq8_tail_area_ft2(at.mach, stability::nose_lift_slope_on_d2(), s_w)
                .ok_or("no tail area gives the margin")?
                * FT
                * FT
        }
        Eq8ImpliedNoseSlope(at) => {
            let g = geometry(sc)?;
            let s_w = g.wing.map_or(0.0, |w| w.lifting_area_m2()) / (FT * FT);
            let s_t = surface(g, SurfaceName::Tail)?.lifting_area_m2() / (FT * FT);
            stability::eq8_implied_nose_slope(at.mach, s_t, s_w)
        }
        CenterOfPressure(at) => stability::center_of_pressure_m(
            geometry(sc)?,
            at.mach,
            stability::nose_lift_slope_on_d2(),
        ),
        ZeroLiftDrag(at) => zero_lift_drag(sc, at.mach)?,
        AlphaForMaxLiftToDrag(at) => match &v.aerodynamics.model {
            AeroModel::BuildUp(b) => b
                .alpha_for_max_lift_to_drag(&FlightCondition::sea_level(at.mach, 0.0))
                .ok_or("no maximum L/D at this Mach number")?,
            AeroModel::Tables { .. } => return Err("needs the build-up aerodynamics".into()),
        },
        MaxLiftDragIncidence(at) => match &v.aerodynamics.model {
            AeroModel::BuildUp(b) => {
                surface(geometry(sc)?, SurfaceName::Wing)?;
                let c = FlightCondition::sea_level(at.mach, 0.0);
                let cd0 = at.zero_lift_drag.unwrap_or(b.drag(&c).zero_lift());
                let per_rad2 = b
                    .drag(&FlightCondition {
                        alpha_rad: 1.0,
                        ..c
                    })
                    .wing_induced;
                if per_rad2 <= 0.0 {
                    return Err("no induced drag at this Mach number (subsonic)".into());
                }
                (cd0 / per_rad2).sqrt()
            }
            AeroModel::Tables { .. } => return Err("needs the build-up aerodynamics".into()),
        },
        AlphaMaxImpliedZeroLiftDrag(at) => {
            let g = geometry(sc)?;
            let w = surface(g, SurfaceName::Wing)?;
            let alpha = w.alpha_max_rad.ok_or("the wing gives no alpha_max")?;
            let beta = stability::beta(at.mach);
            4.0 * alpha * alpha / beta * w.area_m2 / g.body.diameter_m.powi(2)
        }
        InducedDragPerLiftSquared => 0.25,
        IspThrust(s) => segment(sc, &s.segment)?.burn_rate_kg_s * STANDARD_GRAVITY * s.isp.si,
        ChamberPressureFromExit(n) => {
            exit_pressure(sc, &n.segment)? / exit_to_chamber_pressure(n.expansion_ratio, n.gamma)?
        }
        SeaLevelThrust(s) => {
            let seg = segment(sc, &s.segment)?;
            seg.law.thrust(seg.burn_rate_kg_s, SEA_LEVEL_PRESSURE_PA)
        }
        BurnTime(s) => {
            let seg = segment(sc, &s.segment)?;
            seg.end_s - seg.start_s
        }
        OptimumExpansionAltitude(s) => altitude_of_pressure(
            s.atmosphere.map_or(sc.atmosphere, AtmosphereChoice::model),
            exit_pressure(sc, &s.segment)?,
        )?,
        SpeedOfSound(f) => speed_of_sound(sc, f.atmosphere, f.altitude.si),
        Mach(f) => f.velocity.si / speed_of_sound(sc, f.atmosphere, f.altitude.si),
    })
}

/// Standard sea-level pressure, Pa (U.S. Standard Atmosphere 1976; 29.92 inHg).
pub const SEA_LEVEL_PRESSURE_PA: f64 = 101_325.0;

/// C_D at zero incidence on the vehicle's reference area (sea-level Reynolds number).
pub fn zero_lift_drag(sc: &Scenario, mach: f64) -> Result<f64, String> {
    Ok(sc
        .vehicle
        .aerodynamics
        .coefficients(&FlightCondition::sea_level(mach, 0.0))
        .0)
}

fn speed_of_sound(sc: &Scenario, atmosphere: Option<AtmosphereChoice>, altitude_m: f64) -> f64 {
    atmosphere
        .map_or(sc.atmosphere, AtmosphereChoice::model)
        .ambient(altitude_m)
        .speed_of_sound_m_s
}

/// The altitude where `model` has pressure `p`, m (bisection, 0-100 km).
fn altitude_of_pressure(model: AtmosphereModel, p: f64) -> Result<f64, String> {
    let pressure = |h: f64| model.ambient(h).pressure_pa;
    let (mut lo, mut hi) = (0.0, 100_000.0);
    if !(pressure(hi) < p && p <= pressure(lo)) {
        return Err(format!("no altitude between 0 and 100 km has {p} Pa"));
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if pressure(mid) > p {
            lo = mid
        } else {
            hi = mid
        }
    }
    Ok(0.5 * (lo + hi))
}

/// p_e/p_c of an ideal nozzle with area ratio `epsilon` = A_e/A_t (supersonic branch):
/// epsilon = [((g+1)/2)^(1/(g-1)) r^(1/g) sqrt((g+1)/(g-1) (1 - r^((g-1)/g)))]^-1
/// (Sutton & Biblarz, Rocket Propulsion Elements, Eq. 3-25), solved for r by bisection.
pub fn exit_to_chamber_pressure(epsilon: f64, gamma: f64) -> Result<f64, String> {
    if !(epsilon > 1.0 && gamma > 1.0) {
        return Err("need an expansion ratio above 1 and gamma above 1".into());
    }
    let g = gamma;
    let inverse_area = |r: f64| {
        ((g + 1.0) / 2.0).powf(1.0 / (g - 1.0))
            * r.powf(1.0 / g)
            * ((g + 1.0) / (g - 1.0) * (1.0 - r.powf((g - 1.0) / g))).sqrt()
    };
    let critical = (2.0 / (g + 1.0)).powf(g / (g - 1.0));
    let (mut lo, mut hi) = (1e-12, critical);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if 1.0 / inverse_area(mid) > epsilon {
            lo = mid
        } else {
            hi = mid
        }
    }
    Ok(0.5 * (lo + hi))
}
