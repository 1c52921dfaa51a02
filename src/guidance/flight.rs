//! The flight condition a guidance law reads: what it needs to command an incidence.

use crate::aero::IncidenceCurves;

use super::UNREACHABLE_INCIDENCE_RAD;

/// The vehicle's flight condition at one instant, SI.
#[derive(Debug, Clone, Copy)]
pub struct Flight<'a> {
    pub mach: f64,
    pub dynamic_pressure_pa: f64,
    pub reference_area_m2: f64,
    pub mass_kg: f64,
    /// Local gravity g, m/s^2.
    pub gravity_m_s2: f64,
    /// Surface gravity g0 (for load factors), m/s^2.
    pub g0_m_s2: f64,
    pub velocity_m_s: f64,
    pub flight_path_angle_rad: f64,
    /// Turn rate of the local horizontal, V cos(theta) / (R + y), rad/s (0 on a flat Earth).
    pub horizon_turn_rate_rad_s: f64,
    /// The vehicle's C_D and C_L as functions of the incidence at this flight condition
    /// (Mach and Reynolds numbers; [`crate::aero::NO_FORCES`] where there is no dynamic
    /// pressure).
    pub aero: IncidenceCurves<'a>,
    /// The angle the phase's schedule gives now (incidence or attitude), rad; 0 without one.
    pub scheduled_angle_rad: f64,
}

impl Flight<'_> {
    /// The lift that makes dtheta/dt = 0, N. From Section VII's normal equation with the
    /// round-Earth term, V dtheta/dt = L/m - g cos(theta) + V^2 cos(theta)/(R + y):
    /// L = m (g cos(theta) - V (V cos(theta)/(R + y))); on a flat Earth L = W cos(theta),
    /// the thesis's L'' (Section II).
    pub fn lift_to_hold_path_n(&self) -> f64 {
        self.lift_for_turn_rate_n(0.0)
    }

    /// The lift that makes dtheta/dt = `rate_rad_s`, N: from the same normal equation,
    /// L = m (V (dtheta/dt - V cos(theta)/(R + y)) + g cos(theta)).
    pub fn lift_for_turn_rate_n(&self, rate_rad_s: f64) -> f64 {
        self.mass_kg
            * (self.velocity_m_s * (rate_rad_s - self.horizon_turn_rate_rad_s)
                + self.gravity_m_s2 * self.flight_path_angle_rad.cos())
    }

    /// The incidence giving lift `lift_n`, rad; [`UNREACHABLE_INCIDENCE_RAD`] (with the sign
    /// of the lift) where no incidence up to it does (no air, or too little).
    pub fn incidence_for_lift(&self, lift_n: f64) -> f64 {
        let per_cl = self.dynamic_pressure_pa * self.reference_area_m2;
        let unreachable = UNREACHABLE_INCIDENCE_RAD.copysign(lift_n);
        if per_cl <= 0.0 {
            return unreachable;
        }
        (self.aero)
            .incidence_for_lift(lift_n / per_cl, UNREACHABLE_INCIDENCE_RAD)
            .unwrap_or(unreachable)
    }
}
