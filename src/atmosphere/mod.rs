//! Ambient-atmosphere models: pure functions of geometric altitude, SI units.
//!
//! * [`AtmosphereModel::UsStandard1976`]: the U.S. Standard Atmosphere 1976
//!   (NOAA-S/T 76-1562 / NASA-TM-X-74335) over its whole range, −5 km to
//!   1000 km, with documented extrapolation outside it ([`us1976`]);
//! * [`AtmosphereModel::Naca1925`]: the NACA standard atmosphere of NACA
//!   Report No. 218 (1925), the thesis' own, isothermal above 10.8 km and
//!   continued to any altitude ([`naca1925`]);
//! * [`AtmosphereModel::Vacuum`]: no atmosphere at all.

mod naca1925;
mod piece;
mod us1976_grid;
mod us1976_lower;
mod us1976_tables;
mod us1976_upper;

pub use naca1925::naca1925;
pub use piece::Piece;

#[cfg(test)]
mod naca1925_tests;
#[cfg(test)]
mod us1976_reference;
#[cfg(test)]
mod us1976_tests;

/// Ambient conditions at one altitude, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ambient {
    /// Kinetic temperature, K.
    pub temperature_k: f64,
    /// Static pressure, Pa.
    pub pressure_pa: f64,
    /// Mass density, kg/m³.
    pub density_kg_m3: f64,
    /// Speed of sound, m/s. f64::NAN where undefined (vacuum).
    pub speed_of_sound_m_s: f64,
}

/// Which atmosphere model (written `us1976`, `naca1925`, `vacuum` in scenario files).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AtmosphereModel {
    /// U.S. Standard Atmosphere 1976, see [`us1976`].
    #[default]
    UsStandard1976,
    /// NACA standard atmosphere, NACA Report No. 218 (1925), see [`naca1925`]:
    /// not physical above about 30 km (its isothermal layer is continued).
    Naca1925,
    /// No atmosphere: zero temperature, pressure and density, undefined
    /// (NaN) speed of sound, at every altitude.
    Vacuum,
}

impl AtmosphereModel {
    /// Geometric altitudes, m, where the model's profile has a kink or a step (layer bases,
    /// the 80-86 km molecular-weight table's nodes, the 150 km hydrogen onset): the
    /// integrator ends a step exactly there rather than stepping across.
    pub fn breakpoints_m(&self) -> Vec<f64> {
        use us1976_tables as t;
        match self {
            AtmosphereModel::UsStandard1976 => {
                let mut b: Vec<f64> = t::LAYER_BASE_H[1..]
                    .iter()
                    .map(|&h| us1976_lower::geometric(h))
                    .collect();
                b.extend(
                    (0..t::M_RATIO.len()).map(|k| t::M_RATIO_Z_START + t::M_RATIO_DZ * k as f64),
                );
                b.extend([t::Z7, t::Z8, t::Z9, t::Z10, t::Z_H_START]);
                b.sort_by(f64::total_cmp);
                b.dedup_by(|a, c| (*a - *c).abs() < 1.0);
                b
            }
            AtmosphereModel::Naca1925 => vec![naca1925::Z_ISOTHERMAL_M],
            AtmosphereModel::Vacuum => vec![],
        }
    }

    /// The breakpoints of what a flight reads of the profile: all of them when it reads the
    /// kinetic temperature, else without the nodes of U.S. 1976's Table 8 (M/M0 enters
    /// nothing but the kinetic temperature: pressure, density and the speed of sound follow
    /// the molecular-scale temperature, which has no kink there).
    pub fn breakpoints_read_m(&self, temperature_read: bool) -> Vec<f64> {
        let mut b = self.breakpoints_m();
        if !temperature_read && *self == AtmosphereModel::UsStandard1976 {
            use us1976_tables as t;
            let last = t::M_RATIO.len() - 1;
            let node = |z: f64| {
                let x = (z - t::M_RATIO_Z_START) / t::M_RATIO_DZ;
                x > -0.5 && x < last as f64 - 0.5 && (x - x.round()).abs() < 1e-9
            };
            b.retain(|&z| !node(z));
        }
        b
    }

    /// Ambient state at geometric altitude `altitude_m` (metres above the reference surface).
    pub fn ambient(&self, altitude_m: f64) -> Ambient {
        match self {
            AtmosphereModel::UsStandard1976 => us1976(altitude_m),
            AtmosphereModel::Naca1925 => naca1925(altitude_m),
            AtmosphereModel::Vacuum => VACUUM,
        }
    }

    /// Short human name and a source citation string, for reports.
    pub fn name(&self) -> &'static str {
        match self {
            AtmosphereModel::UsStandard1976 => "U.S. Standard Atmosphere 1976",
            AtmosphereModel::Naca1925 => "NACA Standard Atmosphere 1925",
            AtmosphereModel::Vacuum => "Vacuum",
        }
    }

    /// Source citation of the model, for reports.
    pub fn source(&self) -> &'static str {
        match self {
            AtmosphereModel::UsStandard1976 => {
                "U.S. Standard Atmosphere, 1976, NOAA-S/T 76-1562 / NASA-TM-X-74335 \
                 (NOAA, NASA, USAF; U.S. Government Printing Office, Washington, D.C., 1976)"
            }
            AtmosphereModel::Naca1925 => {
                "W. S. Diehl, Standard Atmosphere - Tables and Data, NACA Report No. 218 \
                 (1925), after W. R. Gregg, NACA Report No. 147 (1922); isothermal -55 C \
                 layer continued above the report's 20 km"
            }
            AtmosphereModel::Vacuum => "no atmosphere (p = ρ = T = 0)",
        }
    }
}

/// The vacuum state: T = 0 K, P = 0 Pa, ρ = 0 kg/m³, speed of sound NaN.
const VACUUM: Ambient = Ambient {
    temperature_k: 0.0,
    pressure_pa: 0.0,
    density_kg_m3: 0.0,
    speed_of_sound_m_s: f64::NAN,
};

/// Geometric altitude (m) where the standard switches from the geopotential
/// layer model to the diffusion model: 86 km.
const US1976_SPLIT_M: f64 = 86_000.0;

/// U.S. Standard Atmosphere 1976 at geometric altitude `altitude_m` (m).
///
/// * below 86 km: seven geopotential layers of linear molecular-scale
///   temperature, closed-form hydrostatic pressure (eqs. 23, 33a, 33b),
///   ρ = P·M0/(R*·T_M), C_s = (γ·R*·T_M/M0)^½, kinetic temperature
///   T = T_M·M/M0 (Table 8 between 80 and 86 km);
/// * 86 to 1000 km: closed-form kinetic temperature, species number densities
///   from the standard's diffusion equations (integrated once, then
///   interpolated), P = Σn·k·T, ρ = Σn·M/N_A, and — not tabulated by the
///   standard — C_s = (γ·R*·T/M)^½ with M the mixture's mean molecular weight;
/// * below −5 km the first layer is extrapolated (altitude floored at
///   −1000 km); above 1000 km T follows the exponential formula, ρ decays
///   with its 1000 km scale height at constant mean molecular weight.
///
/// Never panics; finite for every finite input (NaN in, NaN out). SI units.
pub fn us1976(altitude_m: f64) -> Ambient {
    if altitude_m.is_nan() {
        return Ambient {
            temperature_k: f64::NAN,
            pressure_pa: f64::NAN,
            density_kg_m3: f64::NAN,
            speed_of_sound_m_s: f64::NAN,
        };
    }
    if altitude_m < US1976_SPLIT_M {
        us1976_lower::ambient(altitude_m)
    } else {
        us1976_upper::ambient(altitude_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel_step(a: f64, b: f64) -> f64 {
        ((b - a) / a).abs()
    }

    /// Largest relative jump of T, P, ρ, C_s across `z` (±1 µm).
    fn jump(z: f64) -> [f64; 4] {
        let (a, b) = (us1976(z - 1e-6), us1976(z + 1e-6));
        [
            rel_step(a.temperature_k, b.temperature_k),
            rel_step(a.pressure_pa, b.pressure_pa),
            rel_step(a.density_kg_m3, b.density_kg_m3),
            rel_step(a.speed_of_sound_m_s, b.speed_of_sound_m_s),
        ]
    }

    #[test]
    fn continuous_at_86_km() {
        let j = jump(US1976_SPLIT_M);
        assert!(j.iter().all(|&x| x < 1e-7), "{j:?}");
        // Also the exact split value against just below it.
        let (a, b) = (us1976(US1976_SPLIT_M - 1e-9), us1976(US1976_SPLIT_M));
        assert!(rel_step(a.pressure_pa, b.pressure_pa) < 1e-9);
        assert!(rel_step(a.density_kg_m3, b.density_kg_m3) < 1e-9);
        assert!(rel_step(a.speed_of_sound_m_s, b.speed_of_sound_m_s) < 1e-9);
        assert!(rel_step(a.temperature_k, b.temperature_k) < 1e-7);
    }

    #[test]
    fn continuous_at_layer_boundaries() {
        let r0 = 6_356_766.0;
        let mut zs: Vec<f64> = [11e3, 20e3, 32e3, 47e3, 51e3, 71e3, 84_852.0]
            .iter()
            .map(|h| r0 * h / (r0 - h))
            .collect();
        zs.extend([
            80e3, 91e3, 95e3, 97e3, 100e3, 110e3, 115e3, 120e3, 500e3, 1000e3,
        ]);
        for z in zs {
            let j = jump(z);
            assert!(j.iter().all(|&x| x < 1e-8), "jump at {z} m: {j:?}");
        }
    }

    /// The standard starts atomic hydrogen at 150 km (n_H = 0 below): P and ρ
    /// step up by the hydrogen share, 7.2·10⁻⁶ and 3.1·10⁻⁷ (equivalent to
    /// 0.2 m and 0.01 m of altitude), T and C_s by less.
    #[test]
    fn hydrogen_onset_step_at_150_km() {
        let (a, b) = (us1976(150e3 - 1e-6), us1976(150e3 + 1e-6));
        let dp = b.pressure_pa / a.pressure_pa - 1.0;
        let drho = b.density_kg_m3 / a.density_kg_m3 - 1.0;
        assert!(dp > 6e-6 && dp < 8e-6, "{dp}");
        assert!(drho > 2e-7 && drho < 4e-7, "{drho}");
        assert!(rel_step(a.temperature_k, b.temperature_k) < 1e-10);
        assert!(rel_step(a.speed_of_sound_m_s, b.speed_of_sound_m_s) < 1e-5);
    }

    #[test]
    fn pressure_and_density_decrease_monotonically() {
        let mut prev = us1976(-20_000.0);
        let mut z = -20_000.0;
        while z < 2_000_000.0 {
            z += 5.0;
            let a = us1976(z);
            assert!(
                a.pressure_pa < prev.pressure_pa,
                "P not decreasing at {z} m"
            );
            assert!(
                a.density_kg_m3 < prev.density_kg_m3,
                "rho not decreasing at {z} m"
            );
            prev = a;
        }
    }

    /// The stored grid reproduces a 4× finer integration and grid.
    #[test]
    fn upper_interpolation_is_converged() {
        let fine = us1976_grid::UpperTable::build(4);
        let mut worst: f64 = 0.0;
        let mut z = 86_000.0;
        while z <= 1_000_000.0 {
            let (a, b) = (us1976(z), fine.ambient(z));
            worst = worst.max(rel_step(b.pressure_pa, a.pressure_pa));
            worst = worst.max(rel_step(b.density_kg_m3, a.density_kg_m3));
            z += 37.3;
        }
        assert!(worst < 2e-7, "{worst}");
    }

    #[test]
    fn above_1000_km_constant_scale_height_and_composition() {
        let m = |a: &Ambient| a.density_kg_m3 * 8_314.32 * a.temperature_k / a.pressure_pa;
        let (a, b, c) = (us1976(1.0e6), us1976(1.1e6), us1976(1.2e6));
        assert!(
            rel_step(
                b.density_kg_m3 / a.density_kg_m3,
                c.density_kg_m3 / b.density_kg_m3
            ) < 1e-9
        );
        assert!(rel_step(m(&a), m(&c)) < 1e-9 && (m(&a) - 3.94).abs() < 0.005);
        assert!(c.temperature_k <= 1000.0 && c.temperature_k > 999.9999);
        let far = us1976(1.0e9);
        assert_eq!(far.density_kg_m3, 0.0);
        assert!(far.speed_of_sound_m_s.is_finite() && far.temperature_k.is_finite());
    }

    #[test]
    fn finite_for_every_finite_input() {
        let zs = [
            f64::MIN,
            -1e300,
            -1e7,
            -6_356_766.0,
            -6.3e6,
            -1e6,
            -5e3,
            -1.0,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            1.0,
            85_999.999_999,
            86_000.0,
            149_999.999,
            150_000.0,
            499_999.999,
            500_000.0,
            999_999.999,
            1e6,
            1e6 + 1e-6,
            1e7,
            1e300,
            f64::MAX,
        ];
        for z in zs {
            let a = us1976(z);
            for v in [
                a.temperature_k,
                a.pressure_pa,
                a.density_kg_m3,
                a.speed_of_sound_m_s,
            ] {
                assert!(v.is_finite() && v >= 0.0, "{z}: {a:?}");
            }
        }
        for z in [f64::INFINITY, f64::NEG_INFINITY] {
            let a = us1976(z);
            assert!(
                !a.temperature_k.is_nan() && !a.density_kg_m3.is_nan(),
                "{a:?}"
            );
        }
        let a = us1976(f64::NAN);
        assert!(a.temperature_k.is_nan() && a.pressure_pa.is_nan());
    }

    #[test]
    fn vacuum_model() {
        for z in [-1e4, 0.0, 5e4, 1e6, 1e9, f64::NAN] {
            let a = AtmosphereModel::Vacuum.ambient(z);
            assert_eq!(
                (a.temperature_k, a.pressure_pa, a.density_kg_m3),
                (0.0, 0.0, 0.0)
            );
            assert!(a.speed_of_sound_m_s.is_nan());
        }
        assert_eq!(AtmosphereModel::Vacuum.name(), "Vacuum");
        assert!(!AtmosphereModel::Vacuum.source().is_empty());
    }

    #[test]
    fn dispatcher_and_citation() {
        let m = AtmosphereModel::UsStandard1976;
        assert_eq!(m.ambient(12_345.0), us1976(12_345.0));
        assert_eq!(m.ambient(123_456.0), us1976(123_456.0));
        assert_eq!(m.name(), "U.S. Standard Atmosphere 1976");
        assert!(m.source().contains("NOAA-S/T 76-1562") && m.source().contains("NASA-TM-X-74335"));
        let sl = m.ambient(0.0);
        assert_eq!((sl.temperature_k, sl.pressure_pa), (288.15, 101_325.0));
    }
}
