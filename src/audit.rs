//! Model quantities: numbers the thesis derives from its inputs (Table I geometry, Table II
//! power plant, its equations' constants), recomputed here so that a scenario's `audit:`
//! checks can hold them against the printed values without flying a trajectory.

use crate::aero::{AeroModel, FlightCondition};
use crate::atmosphere::AtmosphereModel;
use crate::geometry::{Geometry, Surface};
use crate::scenario::raw::audit::{AtCenterOfPressure, ModelQuantity, SurfaceName};
use crate::scenario::{ModelAudit, Scenario};
use crate::stability;
use crate::units::{self, STANDARD_GRAVITY};

const FT: f64 = units::FT_M;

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

/// The nozzle exit pressure P_e of the audit's segment, Pa.
fn exit_pressure(sc: &Scenario, audit: &ModelAudit) -> Result<f64, String> {
    match segment(sc, audit)?.law {
        crate::propulsion::ThrustLaw::Nozzle {
            exit_pressure_pa, ..
        } => Ok(exit_pressure_pa),
        _ => Err("the segment has no nozzle exit pressure".into()),
    }
}

/// The thrust segment the audit names (resolved to an index when the scenario was built).
fn segment<'a>(
    sc: &'a Scenario,
    audit: &ModelAudit,
) -> Result<&'a crate::propulsion::Segment, String> {
    audit
        .segment
        .and_then(|k| sc.program.segments.get(k))
        .ok_or_else(|| "the audit names no thrust segment".to_string())
}

/// l_cp in ft, the unit of the stability equations' printed constants.
fn ft(at: &AtCenterOfPressure) -> f64 {
    at.center_of_pressure.si / FT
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

/// Evaluate `audit` for scenario `sc`, SI (ratios plain).
pub fn evaluate(audit: &ModelAudit, sc: &Scenario) -> Result<f64, String> {
    use ModelQuantity::*;
    let q = &audit.quantity;
    match q {
        GrossMass | PropellantFraction | WeightPerArea | Fineness | NoseHalfAngle
        | BodyWettedArea | TipChord(_) => mass_or_geometry(q, sc),
        WaveDragFactor
        | InducedDragPerDegreeSquared
        | LiftSlopePerDegree
        | ZeroLiftDrag(_)
        | AlphaForMaxLiftToDrag(_)
        | MaxLiftDragIncidence(_)
        | AlphaMaxImpliedZeroLiftDrag(_)
        | InducedDragPerLiftSquared => aerodynamic(q, sc),
        SeaLevelThrust(_)
        | IspThrust(_)
        | ChamberPressureFromExit(_)
        | BurnTime(_)
        | OptimumExpansionAltitude(_)
        | SpeedOfSound(_)
        | Mach(_) => propulsion_or_air(audit, sc),
        _ => stability_constant(q, sc),
    }
}

/// A quantity of the vehicle's masses or of its Table I geometry.
fn mass_or_geometry(q: &ModelQuantity, sc: &Scenario) -> Result<f64, String> {
    use ModelQuantity::*;
    let v = &sc.vehicle;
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
        _ => {
            return Err(format!(
                "{} is not a quantity of the masses or the geometry",
                q.label()
            ));
        }
    })
}

/// A quantity of the aerodynamic build-up (Sections IV-V) or of Table I's alpha_max.
fn aerodynamic(q: &ModelQuantity, sc: &Scenario) -> Result<f64, String> {
    use ModelQuantity::*;
    let v = &sc.vehicle;
    Ok(match q {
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
        ZeroLiftDrag(at) => zero_lift_drag(sc, at.mach)?,
        AlphaForMaxLiftToDrag(at) => match &v.aerodynamics.model {
            AeroModel::BuildUp(b) => b
                .alpha_for_max_lift_to_drag(&FlightCondition::sea_level(at.mach, 0.0))
                .ok_or("no maximum L/D at this Mach number")?,
            AeroModel::Tables(_) => return Err("needs the build-up aerodynamics".into()),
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
            AeroModel::Tables(_) => return Err("needs the build-up aerodynamics".into()),
        },
        AlphaMaxImpliedZeroLiftDrag(at) => {
            let g = geometry(sc)?;
            let w = surface(g, SurfaceName::Wing)?;
            let alpha = w.alpha_max_rad.ok_or("the wing gives no alpha_max")?;
            let beta = stability::beta(at.mach);
            4.0 * alpha * alpha / beta * w.area_m2 / g.body.diameter_m.powi(2)
        }
        InducedDragPerLiftSquared => 0.25,
        _ => return Err(format!("{} is not an aerodynamic quantity", q.label())),
    })
}

/// A constant of the stability equations (Section III, Eqs. 3-8) or a centre of pressure.
fn stability_constant(q: &ModelQuantity, sc: &Scenario) -> Result<f64, String> {
    use ModelQuantity::*;
    let lcp = |s: &StabilityFt| s.l_cg - 0.5 * s.d;
    let trapezoid_arm =
        stability::TAIL_LIFT_ARM_PER_ROOT_CHORD * TRAPEZOID_CHORD_SQUARED_PER_AREA.sqrt();
    Ok(match q {
        RequiredCenterOfPressure => lcp(&stability_ft(geometry(sc)?)?) * FT,
        Eq3LinearCoefficient(at) => 3.0 * ft(at) / DELTA_CHORD_SQUARED_PER_AREA.sqrt(),
        Eq3Constant(at) => stability_ft(geometry(sc)?)?.eq3_constant(ft(at)),
        Eq4LinearCoefficient(at) => ft(at) / trapezoid_arm,
        Eq4Constant(at) => {
            let s = stability_ft(geometry(sc)?)?;
            (s.l_nose - ft(at)) * s.d * s.d / (4.0 * trapezoid_arm)
        }
        Eq8WingCoefficient(at) => {
            let s = stability_ft(geometry(sc)?)?;
            (s.l_cg - ft(at)) / trapezoid_arm
        }
        Eq5BodyFactor => stability_ft(geometry(sc)?)?.eq5_body_factor(),
        Eq6Constant(at) => {
            let s = stability_ft(geometry(sc)?)?;
            s.eq3_constant(ft(at)) / s.eq5_body_factor()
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
        _ => return Err(format!("{} is not a stability constant", q.label())),
    })
}

/// A quantity of a thrust segment (Table II, Section VI) or of the atmosphere.
fn propulsion_or_air(audit: &ModelAudit, sc: &Scenario) -> Result<f64, String> {
    use ModelQuantity::*;
    let q = &audit.quantity;
    Ok(match q {
        IspThrust(s) => segment(sc, audit)?.burn_rate_kg_s * STANDARD_GRAVITY * s.isp.si,
        ChamberPressureFromExit(n) => {
            exit_pressure(sc, audit)? / exit_to_chamber_pressure(n.expansion_ratio, n.gamma)?
        }
        SeaLevelThrust(_) => {
            let seg = segment(sc, audit)?;
            seg.law.thrust(seg.burn_rate_kg_s, SEA_LEVEL_PRESSURE_PA)
        }
        BurnTime(_) => {
            let seg = segment(sc, audit)?;
            seg.end_s - seg.start_s
        }
        OptimumExpansionAltitude(_) => {
            altitude_of_pressure(audit.atmosphere, exit_pressure(sc, audit)?)?
        }
        SpeedOfSound(f) => audit.atmosphere.ambient(f.altitude.si).speed_of_sound_m_s,
        Mach(f) => f.velocity.si / audit.atmosphere.ambient(f.altitude.si).speed_of_sound_m_s,
        _ => {
            return Err(format!(
                "{} is not a quantity of a thrust segment or the air",
                q.label()
            ));
        }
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
