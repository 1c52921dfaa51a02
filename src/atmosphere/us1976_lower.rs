//! U.S. Standard Atmosphere 1976, lower part: geometric altitude −5 km to
//! 86 km (NOAA-S/T 76-1562 Part 1, §1.2 and §1.3; Tables 4 and 8).
//!
//! Seven layers in geopotential altitude H, each with a constant gradient of
//! the molecular-scale temperature T_M; pressure from the closed-form
//! hydrostatic equations; density and speed of sound from T_M and the
//! sea-level mean molecular weight M0. The kinetic temperature is
//! T = T_M · (M/M0), with M/M0 = 1 below 80 km and from Table 8 (linear
//! interpolation) between 80 and 86 km.
//!
//! Below −5 km the first layer's formulas are extrapolated. The geometric
//! altitude is floored at [`Z_FLOOR`] so that the geopotential transform never
//! reaches its pole at Z = −r0 (every output stays finite).

use super::Ambient;
use super::us1976_tables::{
    G0, GAMMA, LAYER_BASE_H, LAYER_LAPSE, M_RATIO, M_RATIO_DZ, M_RATIO_Z_START, M0, P0, R_STAR, R0,
    T0,
};
use std::sync::OnceLock;

/// Lowest geometric altitude used by the extrapolation below −5 km, m.
/// (At −1000 km the first-layer formulas give about 8000 K and 4·10¹² Pa:
/// meaningless but finite.)
pub const Z_FLOOR: f64 = -1.0e6;

/// Geopotential altitude from geometric altitude, eq. (18):
/// H = r0·Z/(r0 + Z). `z` in m, result in geopotential metres (m').
pub fn geopotential(z: f64) -> f64 {
    R0 * z / (R0 + z)
}

/// Geometric altitude from geopotential altitude, eq. (19):
/// Z = r0·H/(r0 − H). `h` in m', result in m.
pub fn geometric(h: f64) -> f64 {
    R0 * h / (R0 - h)
}

/// Molecular-scale temperature T_M,b (K) and pressure P_b (Pa) at the base of
/// each layer b = 0..7, built once from T0 = 288.15 K and P0 = 101325 Pa by
/// eqs. (23) and (33a)/(33b) (216.65 K, 22632.06 Pa, ..., 186.946 K,
/// 0.3733836 Pa, the values usually quoted with Table 4).
fn layer_bases() -> &'static [(f64, f64); 8] {
    static BASES: OnceLock<[(f64, f64); 8]> = OnceLock::new();
    BASES.get_or_init(|| {
        let mut bases = [(T0, P0); 8];
        for b in 1..8 {
            let (tb, pb) = bases[b - 1];
            let dh = LAYER_BASE_H[b] - LAYER_BASE_H[b - 1];
            bases[b] = (
                tb + LAYER_LAPSE[b - 1] * dh,
                layer_pressure(pb, tb, LAYER_LAPSE[b - 1], dh),
            );
        }
        bases
    })
}

/// Hydrostatic pressure across part of a layer, eqs. (33a) and (33b):
/// P = P_b·[T_M,b/(T_M,b + L_M,b·ΔH)]^(g0'·M0/(R*·L_M,b)) if L_M,b ≠ 0, and
/// P = P_b·exp(−g0'·M0·ΔH/(R*·T_M,b)) if L_M,b = 0.
/// `pb` in Pa, `tb` in K, `lapse` in K/m', `dh` = H − H_b in m'; result in Pa.
fn layer_pressure(pb: f64, tb: f64, lapse: f64, dh: f64) -> f64 {
    if lapse == 0.0 {
        pb * (-G0 * M0 * dh / (R_STAR * tb)).exp()
    } else {
        pb * (tb / (tb + lapse * dh)).powf(G0 * M0 / (R_STAR * lapse))
    }
}

/// Index b of the layer containing geopotential altitude `h` (m'): the
/// largest b with H_b ≤ h, and 0 below sea level (extrapolation).
fn layer_index(h: f64) -> usize {
    LAYER_BASE_H.iter().rposition(|&hb| hb <= h).unwrap_or(0)
}

/// Layer `b`'s formulas (eqs. 23, 33a, 33b) at geopotential altitude `h` (m'), continued past
/// the layer's ends when `h` lies outside it: T_M in K, P in Pa.
fn layer_temperature_and_pressure(h: f64, b: usize) -> (f64, f64) {
    let (tb, pb) = layer_bases()[b];
    let dh = h - LAYER_BASE_H[b];
    (
        layer_temperature(h, b),
        layer_pressure(pb, tb, LAYER_LAPSE[b], dh),
    )
}

/// The speed of sound of [`ambient_on`] at `z` on Table 4's `layer`, m/s, without its
/// pressure (the speed of sound reads only T_M, eq. 50: what a watch of the Mach number
/// needs, without the pressure's power law), and its slope da/dz, 1/s: with
/// a = sqrt(gamma R* T_M / M0) (eq. 50), T_M = T_b + L_b (H - H_b) (eq. 23) and
/// H = r0 Z / (r0 + Z) (eq. 18), da/dZ = a / (2 T_M) L_b (r0 / (r0 + Z))^2.
pub fn speed_of_sound_and_slope_on(z: f64, layer: usize) -> (f64, f64) {
    let tm = layer_temperature(geopotential(z), layer);
    let a = speed_of_sound(tm);
    let dh_dz = (R0 / (R0 + z)).powi(2);
    (a, a / (2.0 * tm) * LAYER_LAPSE[layer] * dh_dz)
}

/// T_M of layer `b` at geopotential altitude `h` (eq. 23), continued past its ends, K.
fn layer_temperature(h: f64, b: usize) -> f64 {
    let (tb, _) = layer_bases()[b];
    tb + LAYER_LAPSE[b] * (h - LAYER_BASE_H[b])
}

/// a = sqrt(gamma R* T_M / M0) (eq. 50), m/s.
fn speed_of_sound(tm: f64) -> f64 {
    (GAMMA * R_STAR * tm / M0).sqrt()
}

/// Which piece of the M/M0 profile (Table 8) an altitude lies on: 1 below 80 km, the
/// linear interpolation between Table 8's entries `k` and `k + 1`, or the 86 km value held
/// above.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WeightPiece {
    Below,
    Between(usize),
    Above,
}

impl WeightPiece {
    /// The piece geometric altitude `z` (m) lies on (a node belongs to the piece above it).
    pub fn of(z: f64) -> WeightPiece {
        let x = (z - M_RATIO_Z_START) / M_RATIO_DZ;
        let last = M_RATIO.len() - 1;
        if x.is_nan() || x < 0.0 {
            WeightPiece::Below
        } else if x >= last as f64 {
            WeightPiece::Above
        } else {
            WeightPiece::Between(x as usize) // 0 <= x < last
        }
    }

    /// M/M0 at geometric altitude `z` (m) by this piece's formula, continued past its ends.
    fn ratio(self, z: f64) -> f64 {
        match self {
            WeightPiece::Below => 1.0,
            WeightPiece::Above => M_RATIO[M_RATIO.len() - 1],
            WeightPiece::Between(i) => {
                let x = (z - M_RATIO_Z_START) / M_RATIO_DZ;
                M_RATIO[i] + (M_RATIO[i + 1] - M_RATIO[i]) * (x - i as f64)
            }
        }
    }
}

/// Ratio M/M0 of the mean molecular weight at geometric altitude `z` (m):
/// 1 below 80 km, Table 8 linearly interpolated from 80 to 86 km (held at the
/// 86 km value above). Dimensionless. (The tests' reading of Table 8.)
#[cfg(test)]
pub fn molecular_weight_ratio(z: f64) -> f64 {
    WeightPiece::of(z).ratio(z)
}

/// The layer of Table 4 and the piece of Table 8 at geometric altitude `z` (m): the
/// formulas [`ambient_on`] evaluates there.
pub fn pieces_at(z: f64) -> (usize, WeightPiece) {
    (layer_index(geopotential(z)), WeightPiece::of(z))
}

/// Ambient state at geometric altitude `z` (m) for z < 86 km:
/// kinetic temperature T = T_M·(M/M0) (eq. 22, Table 8) in K,
/// pressure from eqs. (33a)/(33b) in Pa,
/// density ρ = P·M0/(R*·T_M) (Part 1 §1.3, mass density) in kg/m³,
/// speed of sound C_s = (γ·R*·T_M/M0)^½ (Part 1 §1.3, speed of sound) in m/s.
/// Below −5 km the first layer is extrapolated; below [`Z_FLOOR`] the
/// altitude is clamped there.
pub fn ambient(z: f64) -> Ambient {
    let z = if z < Z_FLOOR { Z_FLOOR } else { z };
    let (layer, weight) = pieces_at(z);
    ambient_on(z, layer, Some(weight))
}

/// The ambient state at geometric altitude `z` (m) by the formulas of Table 4's `layer` and
/// Table 8's piece `weight` (`None`: Table 8 as it is, kinks and all), whether or not `z`
/// lies in them: [`ambient`] where it does, and
/// the same smooth formulas continued past the layer's ends where it does not (what a leg of
/// integration that started in that layer evaluates, so that no step sees the kink at the
/// layer's end; see `sim::watch`).
pub fn ambient_on(z: f64, layer: usize, weight: Option<WeightPiece>) -> Ambient {
    let (tm, p) = layer_temperature_and_pressure(geopotential(z), layer);
    let weight = weight.unwrap_or_else(|| WeightPiece::of(z));
    Ambient {
        temperature_k: tm * weight.ratio(z),
        pressure_pa: p,
        density_kg_m3: p * M0 / (R_STAR * tm),
        speed_of_sound_m_s: speed_of_sound(tm),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The speed of sound on each layer (continued 2 km below its base too) is the full
    /// ambient state's, and its slope is its derivative there: a central difference of 1 m agrees to 1e-9
    /// of the slope (2e-10 measured: the difference's own error).
    #[test]
    fn the_speed_of_sound_slope_is_its_derivative() {
        for (layer, &base_h) in LAYER_BASE_H.iter().enumerate() {
            let base = geometric(base_h);
            for z in [-2_000.0, 0.0, 1_000.0, 5_000.0].map(|dz| base + dz) {
                let (a, slope) = speed_of_sound_and_slope_on(z, layer);
                assert_eq!(a, ambient_on(z, layer, None).speed_of_sound_m_s);
                let at = |z| speed_of_sound_and_slope_on(z, layer).0;
                let difference = (at(z + 1.0) - at(z - 1.0)) / 2.0;
                assert!(
                    (slope - difference).abs() <= 1e-9 * slope.abs(),
                    "layer {layer} at {z} m: {slope} against {difference}"
                );
            }
        }
    }

    /// Table 4 base values recomputed from eqs. (23), (33a), (33b).
    #[test]
    fn layer_bases_match_table_4() {
        let expected = [
            (288.15, 101_325.0),
            (216.65, 22_632.06),
            (216.65, 5_474.889),
            (228.65, 868.0187),
            (270.65, 110.9063),
            (270.65, 66.93887),
            (214.65, 3.956_420),
            (186.946, 0.373_383_6),
        ];
        for (b, &(t, p)) in expected.iter().enumerate() {
            let (tb, pb) = layer_bases()[b];
            assert!((tb - t).abs() < 1e-9, "T_M,{b} = {tb}");
            assert!(((pb - p) / p).abs() < 1e-6, "P_{b} = {pb}");
        }
    }

    #[test]
    fn geopotential_round_trip() {
        for z in [-5_000.0, 0.0, 11_019.0, 86_000.0] {
            assert!((geometric(geopotential(z)) - z).abs() < 1e-6);
        }
        // 86 km geometric is 84.852 km' (Table 4 / Table I).
        assert!((geopotential(86_000.0) - 84_852.05).abs() < 0.01);
    }

    #[test]
    fn molecular_weight_ratio_table_8() {
        assert_eq!(molecular_weight_ratio(50_000.0), 1.0);
        assert_eq!(molecular_weight_ratio(80_000.0), 1.0);
        assert!((molecular_weight_ratio(85_000.0) - 0.999_694).abs() < 1e-12);
        assert!((molecular_weight_ratio(85_250.0) - 0.999_667_5).abs() < 1e-12);
        assert!((molecular_weight_ratio(86_000.0) - 0.999_579).abs() < 1e-12);
        assert_eq!(molecular_weight_ratio(f64::NAN), 1.0);
    }

    #[test]
    fn finite_far_below() {
        for z in [-5_000.0, -1.0e5, -6.0e6, -1.0e9, f64::MIN] {
            let a = ambient(z);
            assert!(a.temperature_k.is_finite() && a.pressure_pa.is_finite());
            assert!(a.density_kg_m3.is_finite() && a.speed_of_sound_m_s.is_finite());
        }
    }
}
