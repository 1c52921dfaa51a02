//! Thrust programs: segments burnt one after another, each with a burn rate and a thrust law.
//!
//! Source: thesis Section VI and Table II. A program starts at launch (t = 0); segment k burns
//! from `start_s` to `end_s` at a constant rate, so every segment change is a known time.

/// How thrust depends on the flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ThrustLaw {
    /// F = F_v + (P_e - P_0) f_e: velocity thrust plus pressure thrust of a fixed nozzle
    /// (thesis Section VI). Newtons, pascals, square metres.
    Nozzle {
        velocity_thrust_n: f64,
        exit_pressure_pa: f64,
        exit_area_m2: f64,
    },
    /// F constant, N.
    Constant { thrust_n: f64 },
    /// F = mdot V_e (thesis Section II's vacuum trajectory), V_e in m/s.
    ExhaustVelocity { exhaust_velocity_m_s: f64 },
    /// F = mdot g0 Isp, Isp in s, g0 = 9.80665 m/s^2 (definition of specific impulse).
    SpecificImpulse { isp_s: f64 },
}

/// Sea-level pressure of the nozzle law's sea-level form, Pa: the U.S. Standard Atmosphere
/// 1976's P_0 at zero altitude (one standard atmosphere).
pub const SEA_LEVEL_PRESSURE_PA: f64 = 101_325.0;

/// The velocity thrust F_v of a nozzle whose thrust at sea level is `sea_level_thrust_n`:
/// the nozzle law F = F_v + (P_e - P_0) A_e at P_0 = 101,325 Pa solved for F_v,
/// F_v = F_sl - (P_e - 101,325 Pa) A_e. N, Pa, m^2.
pub fn velocity_thrust_from_sea_level(
    sea_level_thrust_n: f64,
    exit_pressure_pa: f64,
    exit_area_m2: f64,
) -> f64 {
    sea_level_thrust_n - (exit_pressure_pa - SEA_LEVEL_PRESSURE_PA) * exit_area_m2
}

impl ThrustLaw {
    /// Thrust, N, at burn rate `burn_rate_kg_s` and ambient pressure `ambient_pa`.
    pub fn thrust(&self, burn_rate_kg_s: f64, ambient_pa: f64) -> f64 {
        match *self {
            ThrustLaw::Nozzle {
                velocity_thrust_n,
                exit_pressure_pa,
                exit_area_m2,
            } => velocity_thrust_n + (exit_pressure_pa - ambient_pa) * exit_area_m2,
            ThrustLaw::Constant { thrust_n } => thrust_n,
            ThrustLaw::ExhaustVelocity {
                exhaust_velocity_m_s,
            } => burn_rate_kg_s * exhaust_velocity_m_s,
            ThrustLaw::SpecificImpulse { isp_s } => {
                burn_rate_kg_s * crate::units::STANDARD_GRAVITY * isp_s
            }
        }
    }
}

/// One burn segment of a program.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub name: String,
    pub burn_rate_kg_s: f64,
    pub propellant_kg: f64,
    pub law: ThrustLaw,
    /// Time since launch at which the segment ignites, s.
    pub start_s: f64,
    /// Time since launch at which its propellant is exhausted, s.
    pub end_s: f64,
}

/// A checked thrust program.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrustProgram {
    pub name: String,
    pub segments: Vec<Segment>,
}

impl ThrustProgram {
    /// Index of the segment burning at time `t_s` since launch, the program started at
    /// `start_s` (the segment whose `[start_s + start, start_s + end)` holds it). Compared
    /// in time since launch, the very sums a flight stops at: at a segment's end the next one
    /// burns, even where `(start_s + end) - start_s` rounds below `end`.
    pub fn segment_index_at(&self, start_s: f64, t_s: f64) -> Option<usize> {
        (self.segments.iter()).position(|s| t_s >= start_s + s.start_s && t_s < start_s + s.end_s)
    }

    /// Time of vehicle burnout (the last segment's end), s.
    pub fn burnout_s(&self) -> f64 {
        self.segments.last().map_or(0.0, |s| s.end_s)
    }

    /// Total propellant burnt, kg.
    pub fn propellant_kg(&self) -> f64 {
        self.segments.iter().map(|s| s.propellant_kg).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{Area, Force, Pressure, Quantity};

    fn q<K: crate::units::Kind>(text: &str) -> f64 {
        Quantity::<K>::parse(text).map(|q| q.si).unwrap_or(f64::NAN)
    }

    /// Thesis Section VI, Case I: F = 58,000 + (6.3 - P_0) 700 lb, P_0 in psi.
    #[test]
    fn case_i_sea_level_thrust_is_52120_lbf() {
        let law = ThrustLaw::Nozzle {
            velocity_thrust_n: q::<Force>("58000 lbf"),
            exit_pressure_pa: q::<Pressure>("6.3 psi"),
            exit_area_m2: q::<Area>("700 in^2"),
        };
        let sea_level = 101_325.0;
        let thrust_lbf = law.thrust(0.0, sea_level) / q::<Force>("1 lbf");
        let expected = 58_000.0 + (6.3 - sea_level / q::<Pressure>("1 psi")) * 700.0;
        assert!((thrust_lbf - expected).abs() < 1e-9);
        assert!((thrust_lbf - 52_122.84).abs() < 0.01, "{thrust_lbf}");
        // In vacuum the pressure thrust is P_e f_e.
        assert!((law.thrust(0.0, 0.0) / q::<Force>("1 lbf") - 62_410.0).abs() < 1e-6);
    }

    /// The sea-level form gives back the velocity thrust: Case I's 52,122.84 lbf at sea level
    /// with P_e = 6.3 psi and A_e = 700 in^2 is F_v = 58,000 lbf.
    #[test]
    fn velocity_thrust_from_the_sea_level_thrust() {
        let (pe, ae) = (q::<Pressure>("6.3 psi"), q::<Area>("700 in^2"));
        let f_v = q::<Force>("58000 lbf");
        let law = ThrustLaw::Nozzle {
            velocity_thrust_n: f_v,
            exit_pressure_pa: pe,
            exit_area_m2: ae,
        };
        let f_sl = law.thrust(0.0, SEA_LEVEL_PRESSURE_PA);
        let back = velocity_thrust_from_sea_level(f_sl, pe, ae);
        assert!((back - f_v).abs() < 1e-9 * f_v, "{back} vs {f_v}");
    }

    #[test]
    fn isp_and_exhaust_velocity_laws() {
        let mdot = 10.0;
        let isp = ThrustLaw::SpecificImpulse { isp_s: 200.0 };
        assert!((isp.thrust(mdot, 1e5) - 10.0 * 9.80665 * 200.0).abs() < 1e-9);
        let ve = ThrustLaw::ExhaustVelocity {
            exhaust_velocity_m_s: 2000.0,
        };
        assert_eq!(ve.thrust(mdot, 0.0), 20_000.0);
    }

    #[test]
    fn segment_lookup_is_half_open() {
        let law = ThrustLaw::Constant { thrust_n: 1.0 };
        let seg = |name: &str, start_s, end_s| Segment {
            name: name.into(),
            burn_rate_kg_s: 1.0,
            propellant_kg: end_s - start_s,
            law,
            start_s,
            end_s,
        };
        let p = ThrustProgram {
            name: "p".into(),
            segments: vec![seg("boost", 0.0, 10.0), seg("cruise", 10.0, 88.75)],
        };
        assert_eq!(p.segment_index_at(0.0, 0.0), Some(0));
        assert_eq!(p.segment_index_at(0.0, 10.0), Some(1));
        assert_eq!(p.segment_index_at(0.0, 88.75), None);
        assert_eq!(p.burnout_s(), 88.75);
        assert_eq!(p.propellant_kg(), 88.75);
    }
}
