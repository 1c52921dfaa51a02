//! NACA standard atmosphere of 1925: W. S. Diehl, "Standard Atmosphere —
//! Tables and Data", NACA Report No. 218 (1925), which tabulates the standard
//! of W. R. Gregg, "Standard Atmosphere", NACA Report No. 147 (1922). It is
//! the "NACA Standard Atmosphere" the 1949 thesis says it used.
//!
//! Definition (Toussaint's formula, Report 147: t = 15 − 0.0065·Z, t in °C,
//! Z in m; −55 °C isothermal above; Report 218 tabulates it to 20 km):
//! * T = T0 − a·z for z < z_T, T = T_i above, with T0 = 15 °C = 288 K (0 °C
//!   = 273 K, as the NACA-standard formulas state it, "T0 = 288 degrees A";
//!   not the 288.16 K of ICAO 1952), a = 0.0065 K/m (0.003566 °F/ft),
//!   T_i = −55 °C = 218 K, so z_T = (T0 − T_i)/a = 10 769.23 m = 35 332 ft;
//! * p0 = 760 mmHg = 29.921 26 inHg (760/25.4; the "29.92") = 101 325 Pa
//!   exactly (1 mmHg = 101 325/760 Pa = 133.3224 Pa);
//! * constant gravity, z geometric: NACA TN 1200 (1947) extends Report 218
//!   with "the same arbitrary constant value for the acceleration of gravity
//!   as was used in the preparation of the existing standard tables";
//!   g0 = 9.80665 m/s² = 32.174 ft/s², the value that turns the quoted
//!   ρ0 = 0.12497 kgf·s²/m⁴ into the quoted 1.2255 kg/m³;
//! * gas constant from n = a·R/g0 = 0.190284, the NACA-standard exponent of
//!   the altimeter-setting formula (Smithsonian Meteorological Tables, 6th
//!   ed., p. 269, as quoted in public code) and of the NWS pressure altitude
//!   145 366.45 ft·[1 − (p/p0)^0.190284] (145 366.45 ft = 288 K/a):
//!   R/g0 = 29.2745 m/K (the quoted "29.27"), R = 287.084 J/(kg·K), which
//!   reproduces ρ0 = 0.12497 kgf·s²/m⁴ = 1.2255 kg/m³ = 0.002378 slug/ft³
//!   (R/g0 = 29.27 exactly would give 0.12499; T0 = 288.16 K, 0.12490).
//!
//! Equations: troposphere p = p0·(T/T0)^(1/n) (hydrostatics dp/dz = −ρ·g0
//! with ρ = p/(R·T)); isothermal p = p_T·exp(−g0·(z − z_T)/(R·T_i)), scale
//! height R·T_i/g0 = 6381.8 m; ρ = p/(R·T); speed of sound a_s = √(γ·R·T),
//! γ = 1.4 (not tabulated by Report 218).
//!
//! Range: Report 218 stops at 20 km. Above it the isothermal layer is simply
//! continued to any altitude, which is what a 1949 user of the report would
//! have done; it is NOT physical above about 30 km (no warm layer near 50 km,
//! no thermosphere: at 50 km T is 52.65 K below the 1976 standard's). Below
//! sea level the lapse layer is extrapolated (z floored at −1000 km).

use super::Ambient;

/// Sea-level temperature, K (15 °C with 0 °C = 273 K).
pub const T0_K: f64 = 288.0;
/// Temperature lapse rate below the isothermal layer, K/m.
pub const LAPSE_K_M: f64 = 0.0065;
/// Temperature of the isothermal layer, K (−55 °C).
pub const T_ISOTHERMAL_K: f64 = 218.0;
/// Altitude where the isothermal layer begins, m: (T0 − T_i)/a = 10 769.23 m.
pub const Z_ISOTHERMAL_M: f64 = (T0_K - T_ISOTHERMAL_K) / LAPSE_K_M;
/// Sea-level pressure, Pa (760 mmHg).
pub const P0_PA: f64 = 101_325.0;
/// Constant acceleration of gravity, m/s².
pub const G0_M_S2: f64 = 9.80665;
/// n = a·R/g0, the exponent of p/p0 in the altitude–pressure formula.
pub const N_EXPONENT: f64 = 0.190284;
/// Gas constant for air, J/(kg·K): n·g0/a = 287.084.
pub const R_AIR: f64 = N_EXPONENT * G0_M_S2 / LAPSE_K_M;
/// Ratio of specific heats used for the speed of sound.
pub const GAMMA: f64 = 1.4;
/// Lowest altitude used by the extrapolation below sea level, m.
const Z_FLOOR_M: f64 = -1.0e6;

/// NACA 1925 standard atmosphere at geometric altitude `altitude_m` (m), SI.
/// Never panics; finite for every finite input (NaN in, NaN out).
pub fn naca1925(altitude_m: f64) -> Ambient {
    if altitude_m.is_nan() {
        let nan = f64::NAN;
        return Ambient {
            temperature_k: nan,
            pressure_pa: nan,
            density_kg_m3: nan,
            speed_of_sound_m_s: nan,
        };
    }
    let z = altitude_m.max(Z_FLOOR_M);
    naca1925_layer(z, z >= Z_ISOTHERMAL_M)
}

/// The troposphere's formulas (`isothermal` false: T = T0 - a z, p = p0 (T/T0)^(1/n)) or
/// the isothermal layer's (p falling with the scale height R T_i / g0 from its base) at
/// altitude `z` (m), continued past the layer's end when `z` lies outside it (what a leg of
/// integration that started in that layer evaluates; see `sim::watch`).
pub fn naca1925_layer(z: f64, isothermal: bool) -> Ambient {
    let t = layer_temperature(z, isothermal);
    let p = if isothermal {
        let p_t = P0_PA * (T_ISOTHERMAL_K / T0_K).powf(1.0 / N_EXPONENT);
        let h = R_AIR * T_ISOTHERMAL_K / G0_M_S2;
        p_t * (-(z - Z_ISOTHERMAL_M) / h).exp()
    } else {
        P0_PA * (t / T0_K).powf(1.0 / N_EXPONENT)
    };
    Ambient {
        temperature_k: t,
        pressure_pa: p,
        density_kg_m3: p / (R_AIR * t),
        speed_of_sound_m_s: speed_of_sound(t),
    }
}

/// The speed of sound of [`naca1925_layer`] at `z`, m/s, without the pressure, and its
/// slope da/dz, 1/s: with a = sqrt(gamma R T) and T = T_0 - lapse z in the troposphere (constant in the isothermal layer),
/// da/dz = -a lapse / (2 T) (0 in the isothermal layer).
pub fn naca1925_layer_speed_of_sound_and_slope(z: f64, isothermal: bool) -> (f64, f64) {
    let t = layer_temperature(z, isothermal);
    let a = speed_of_sound(t);
    let slope = if isothermal {
        0.0
    } else {
        -a * LAPSE_K_M / (2.0 * t)
    };
    (a, slope)
}

/// The temperature of the troposphere's formula or of the isothermal layer at `z`, K.
fn layer_temperature(z: f64, isothermal: bool) -> f64 {
    if isothermal {
        T_ISOTHERMAL_K
    } else {
        T0_K - LAPSE_K_M * z
    }
}

/// a = sqrt(gamma R T), m/s.
fn speed_of_sound(t: f64) -> f64 {
    (GAMMA * R_AIR * t).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The speed of sound in each layer is the full ambient state's, and its slope is its
    /// derivative there (a central difference of 1 m agrees to 1e-9 of it), and zero in the
    /// isothermal layer.
    #[test]
    fn the_speed_of_sound_slope_is_its_derivative() {
        for z in [0.0, 5_000.0, 10_000.0] {
            let (a, slope) = naca1925_layer_speed_of_sound_and_slope(z, false);
            assert_eq!(a, naca1925_layer(z, false).speed_of_sound_m_s);
            let at = |z| naca1925_layer_speed_of_sound_and_slope(z, false).0;
            let difference = (at(z + 1.0) - at(z - 1.0)) / 2.0;
            assert!(
                (slope - difference).abs() <= 1e-9 * slope.abs(),
                "{z} m: {slope} against {difference}"
            );
        }
        assert_eq!(
            naca1925_layer_speed_of_sound_and_slope(15_000.0, true).1,
            0.0
        );
    }
}
