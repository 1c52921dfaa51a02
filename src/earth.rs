//! Earth model: gravity and the shape of the ground the range is measured on.
//!
//! Source: thesis Section VII. Its integrations use a flat Earth and constant g; it names the
//! two corrections for high, long flights, g_y = g (R/(R+y))^2 and the range measured along
//! the curved surface, and omits them. Both are options here.

/// IUGG mean Earth radius R1, m (Moritz, "Geodetic Reference System 1980", 2000).
pub const MEAN_RADIUS_M: f64 = 6_371_008.8;

#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub enum EarthShape {
    /// Flat Earth (the thesis's Section VII integrations).
    #[default]
    Flat,
    /// Spherical Earth: range along the surface, V cos(theta)/(R+y) in theta'.
    Round,
}

impl EarthShape {
    /// The scenario file's word for it (`earth: { shape: ... }`).
    pub fn name(self) -> &'static str {
        match self {
            EarthShape::Flat => "flat",
            EarthShape::Round => "round",
        }
    }
}

#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub enum GravityModel {
    /// g = g0 everywhere (the thesis's integrations).
    #[default]
    Constant,
    /// g = GM / (R + y)^2; with the default GM = g0 R^2 this is g0 (R/(R+y))^2
    /// (thesis Section VII).
    InverseSquare,
}

impl GravityModel {
    /// The scenario file's word for it (`earth: { gravity: ... }`).
    pub fn name(self) -> &'static str {
        match self {
            GravityModel::Constant => "constant",
            GravityModel::InverseSquare => "inverse_square",
        }
    }
}

/// The checked Earth model, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Earth {
    pub shape: EarthShape,
    pub gravity: GravityModel,
    /// Radius R, m.
    pub radius_m: f64,
    /// Surface gravity g0, m/s^2 (the constant-gravity value).
    pub g0_m_s2: f64,
    /// Gravitational parameter GM, m^3/s^2 (used by the inverse-square law).
    pub gm_m3_s2: f64,
}

impl Earth {
    /// Gravitational acceleration at geometric altitude `altitude_m`, m/s^2:
    /// g0 (constant) or GM/(R+y)^2 (inverse square, thesis Section VII).
    pub fn gravity(&self, altitude_m: f64) -> f64 {
        match self.gravity {
            GravityModel::Constant => self.g0_m_s2,
            GravityModel::InverseSquare => {
                let r = self.radius_m + altitude_m;
                self.gm_m3_s2 / (r * r)
            }
        }
    }

    /// Factor R/(R+y) that turns horizontal speed into speed along the surface (round Earth);
    /// 1 on a flat Earth.
    pub fn surface_factor(&self, altitude_m: f64) -> f64 {
        match self.shape {
            EarthShape::Flat => 1.0,
            EarthShape::Round => self.radius_m / (self.radius_m + altitude_m),
        }
    }

    /// Turn rate of the local horizontal, V cos(theta)/(R+y), rad/s, that a round Earth adds
    /// to theta' (zero on a flat Earth).
    pub fn horizon_turn_rate(&self, altitude_m: f64, horizontal_speed_m_s: f64) -> f64 {
        match self.shape {
            EarthShape::Flat => 0.0,
            EarthShape::Round => horizontal_speed_m_s / (self.radius_m + altitude_m),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn earth(gravity: GravityModel, shape: EarthShape) -> Earth {
        Earth {
            shape,
            gravity,
            radius_m: MEAN_RADIUS_M,
            g0_m_s2: 9.80665,
            gm_m3_s2: 9.80665 * MEAN_RADIUS_M * MEAN_RADIUS_M,
        }
    }

    #[test]
    fn inverse_square_matches_the_thesis_form() {
        let e = earth(GravityModel::InverseSquare, EarthShape::Flat);
        let y = 300_000.0;
        let thesis = 9.80665 * (MEAN_RADIUS_M / (MEAN_RADIUS_M + y)).powi(2);
        assert!((e.gravity(y) - thesis).abs() < 1e-12);
        assert!((e.gravity(0.0) - 9.80665).abs() < 1e-12);
    }

    #[test]
    fn flat_earth_has_no_curvature_terms() {
        let e = earth(GravityModel::Constant, EarthShape::Flat);
        assert_eq!(e.gravity(1e6), 9.80665);
        assert_eq!(e.surface_factor(1e5), 1.0);
        assert_eq!(e.horizon_turn_rate(1e5, 2000.0), 0.0);
        let r = earth(GravityModel::Constant, EarthShape::Round);
        assert!((r.surface_factor(MEAN_RADIUS_M) - 0.5).abs() < 1e-15);
    }
}
