//! Skin friction: the thesis's constant coefficient, and the turbulent flat plate by Van Driest II.
//!
//! All coefficients are mean (length-averaged) skin-friction coefficients C_F = D_f/(q S_wet)
//! with q = rho_e u_e^2 / 2 at the boundary-layer edge (here the free stream), fully turbulent
//! from the leading edge, smooth wall, zero pressure gradient.

/// The thesis's skin-friction coefficient on wetted (body) or planform (wing, tail) area
/// (Section IV: "a constant skin friction coefficient of .002 based on total surface area").
pub const THESIS_SKIN_FRICTION: f64 = 0.002;

/// Sutherland's constant beta of the U.S. Standard Atmosphere 1976, kg/(s m K^0.5).
pub const SUTHERLAND_BETA: f64 = 1.458e-6;
/// Sutherland's constant S of the U.S. Standard Atmosphere 1976, K.
pub const SUTHERLAND_S_K: f64 = 110.4;
/// Turbulent recovery factor used by default, r ~ Pr^(1/3) = 0.89 (0.88 is also in use).
pub const TURBULENT_RECOVERY_FACTOR: f64 = 0.89;

/// Dynamic viscosity of air, Pa s, by Sutherland's law mu = beta T^1.5/(T + S) with
/// beta = 1.458e-6 kg/(s m K^0.5), S = 110.4 K (U.S. Standard Atmosphere 1976, NOAA-S/T 76-1562,
/// Eq. 51). NaN for a non-positive or non-finite temperature.
pub fn sutherland_viscosity(temperature_k: f64) -> f64 {
    if !(temperature_k.is_finite() && temperature_k > 0.0) {
        return f64::NAN;
    }
    // T^1.5 as T sqrt(T): a square root instead of a general power (every right-hand side
    // computes the Reynolds number).
    SUTHERLAND_BETA * temperature_k * temperature_k.sqrt() / (temperature_k + SUTHERLAND_S_K)
}

/// Reynolds number Re = rho V L / mu(T), with mu by [`sutherland_viscosity`] (SI units).
pub fn reynolds_number(
    density_kg_m3: f64,
    speed_m_s: f64,
    length_m: f64,
    temperature_k: f64,
) -> f64 {
    density_kg_m3 * speed_m_s.abs() * length_m / sutherland_viscosity(temperature_k)
}

/// Incompressible turbulent mean skin friction by the Karman-Schoenherr relation
/// 0.242/sqrt(C_F) = log10(Re C_F) (K. E. Schoenherr, Trans. SNAME 40, 1932; the incompressible
/// law of Hopkins & Inouye, NASA TN D-6353 / AIAA J. 9(6), 1971). Solved for x = 1/sqrt(C_F),
/// where g(x) = 0.242 x + 2 log10 x - log10 Re rises monotonically from -inf to +inf, by
/// Newton's method kept inside a bracket (bisection when a step leaves it): one root, always
/// found. NaN unless Re is finite and positive.
pub fn karman_schoenherr(reynolds: f64) -> f64 {
    if !(reynolds.is_finite() && reynolds > 0.0) {
        return f64::NAN;
    }
    let log_re = reynolds.log10();
    let g = |x: f64| 0.242 * x + 2.0 * x.log10() - log_re;
    let (mut lo, mut hi) = (1.0, 64.0);
    while g(lo) > 0.0 {
        lo *= 0.5;
    }
    while g(hi) < 0.0 {
        hi *= 2.0;
    }
    let mut x = 0.5 * (lo + hi);
    for _ in 0..200 {
        let gx = g(x);
        if gx > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        let newton = x - gx / (0.242 + 2.0 / (x * std::f64::consts::LN_10));
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        let done = (next - x).abs() <= 4.0 * f64::EPSILON * x;
        x = next;
        if done {
            break;
        }
    }
    1.0 / (x * x)
}

/// Prandtl-Schlichting's explicit fit to the same incompressible line,
/// C_F = 0.455/(log10 Re)^2.58 (H. Schlichting, *Boundary-Layer Theory*; also D. P. Raymer,
/// *Aircraft Design: A Conceptual Approach*, Eq. 12.27 at M = 0). Within 3 % of
/// [`karman_schoenherr`] for 1e6 <= Re <= 1e8.
pub fn prandtl_schlichting(reynolds: f64) -> f64 {
    0.455 / reynolds.log10().powf(2.58)
}

/// The wall temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Wall {
    /// T_w = T_aw = T_e (1 + r (gamma - 1)/2 M^2).
    Adiabatic,
    /// T_w/T_e given.
    TemperatureRatio(f64),
}

/// Van Driest II's transformation factors at one flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VanDriestFactors {
    /// F_c = C_F,inc/C_F.
    pub f_c: f64,
    /// F_Re_theta = mu_e/mu_w.
    pub f_theta: f64,
    /// T_w/T_e.
    pub wall_ratio: f64,
}

/// Van Driest II turbulent flat-plate mean skin friction (E. R. van Driest, "The problem of
/// aerodynamic heating", Aeronautical Engineering Review 15(10), 1956), in the transformation
/// form of E. J. Hopkins & M. Inouye, NASA TN D-6353 (AIAA J. 9(6), 1971, p. 996) and of the
/// NASA Langley Turbulence Modeling Resource's flat-plate case (C. L. Rumsey, equations of
/// `temp1ZPG`):
///
/// C_F = C_F,inc(F_Rx Re_x) / F_c, F_Rx = F_Re_theta / F_c, F_Re_theta = mu_e/mu_w,
/// F_c = (T_aw/T_e - 1)/(asin A + asin B)^2, A = (2a^2 - b)/sqrt(b^2 + 4a^2),
/// B = b/sqrt(b^2 + 4a^2), a = sqrt(r (gamma-1)/2 M^2 T_e/T_w), b = T_aw/T_w - 1,
/// T_aw/T_e = 1 + r (gamma - 1)/2 M^2,
///
/// with C_F,inc by [`karman_schoenherr`] and mu by [`sutherland_viscosity`]. Substituted, the law
/// reads 0.242 (asin A + asin B)/(a sqrt(C_F T_w/T_e)) = log10(Re_x C_F mu_e/mu_w), solved
/// through [`karman_schoenherr`] at the transformed Reynolds number. Of twenty theories
/// Spalding & Chi (J. Fluid Mech. 18, 1964) found Van Driest II closest to the data (r.m.s.
/// error 11 %); it is used here for 0 <= M <= 10.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VanDriestII {
    pub gamma: f64,
    pub recovery_factor: f64,
    pub wall: Wall,
}

impl Default for VanDriestII {
    /// Air (gamma 1.4), r = 0.89, adiabatic wall.
    fn default() -> Self {
        Self {
            gamma: 1.4,
            recovery_factor: TURBULENT_RECOVERY_FACTOR,
            wall: Wall::Adiabatic,
        }
    }
}

impl VanDriestII {
    /// The factors at Mach `mach` (its magnitude) and edge temperature `edge_temperature_k`.
    ///
    /// asin A + asin B is evaluated as atan2(sin, cos) of the sum, with
    /// sin = 2a[(2a^2 - b) + b/sqrt(F)]/Q^2 and cos = 4a^2/(Q^2 sqrt(F)) - (2a^2 - b) b/Q^2,
    /// Q^2 = b^2 + 4a^2, F = T_w/T_e (using sqrt(1 - A^2) = 2a/(Q sqrt(F))), which stays exact
    /// as M -> 0; below r (gamma-1)/2 M^2 = 1e-12 the limit F_c = ((1 + sqrt F)/2)^2 is used.
    /// NaN fields for inputs out of their domain (gamma <= 1, r <= 0, T_e or T_w/T_e <= 0).
    pub fn factors(&self, mach: f64, edge_temperature_k: f64) -> VanDriestFactors {
        let m = 0.5 * (self.gamma - 1.0) * mach * mach;
        let rm = self.recovery_factor * m;
        let taw_te = 1.0 + rm;
        let f = match self.wall {
            Wall::Adiabatic => taw_te,
            Wall::TemperatureRatio(ratio) => ratio,
        };
        let valid = self.gamma > 1.0
            && self.recovery_factor > 0.0
            && f > 0.0
            && rm.is_finite()
            && edge_temperature_k > 0.0;
        if !valid {
            return VanDriestFactors {
                f_c: f64::NAN,
                f_theta: f64::NAN,
                wall_ratio: f,
            };
        }
        let sqrt_f = f.sqrt();
        let f_c = if rm < 1e-12 {
            0.25 * (1.0 + sqrt_f) * (1.0 + sqrt_f)
        } else {
            let a2 = rm / f;
            let b = taw_te / f - 1.0;
            let q2 = b * b + 4.0 * a2;
            let sin = 2.0 * a2.sqrt() * ((2.0 * a2 - b) + b / sqrt_f) / q2;
            let cos = 4.0 * a2 / (q2 * sqrt_f) - (2.0 * a2 - b) * b / q2;
            let theta = sin.atan2(cos);
            rm / (theta * theta)
        };
        let f_theta =
            sutherland_viscosity(edge_temperature_k) / sutherland_viscosity(edge_temperature_k * f);
        VanDriestFactors {
            f_c,
            f_theta,
            wall_ratio: f,
        }
    }

    /// Mean skin-friction coefficient at Mach `mach`, length Reynolds number `reynolds` (edge
    /// conditions) and edge temperature `edge_temperature_k`. Finite and positive for every
    /// 0 <= M <= 10, 1e5 <= Re <= 1e9, T_e > 0; NaN for inputs out of their domain.
    pub fn mean_skin_friction(&self, mach: f64, reynolds: f64, edge_temperature_k: f64) -> f64 {
        let k = self.factors(mach, edge_temperature_k);
        karman_schoenherr(reynolds * k.f_theta / k.f_c) / k.f_c
    }
}

/// [`VanDriestII::default`]'s mean skin friction (adiabatic wall, r = 0.89, gamma = 1.4) at
/// (Mach, length Reynolds number, free-stream temperature K): the build-up's friction law.
pub fn van_driest_ii(mach: f64, reynolds: f64, temperature_k: f64) -> f64 {
    VanDriestII::default().mean_skin_friction(mach, reynolds, temperature_k)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn direct_f_c(mach: f64, f: f64) -> f64 {
        // The Turbulence Modeling Resource's equations written out with asin.
        let rm = 0.89 * 0.2 * mach * mach;
        let (a, b) = ((rm / f).sqrt(), (1.0 + rm) / f - 1.0);
        let q = (b * b + 4.0 * a * a).sqrt();
        rm / (((2.0 * a * a - b) / q).asin() + (b / q).asin()).powi(2)
    }

    #[test]
    fn karman_schoenherr_solves_its_equation_and_matches_prandtl_schlichting() {
        for re in [1e5, 1e6, 1e7, 1e8, 1e9] {
            let cf = karman_schoenherr(re);
            assert!(
                (0.242 / cf.sqrt() - (re * cf).log10()).abs() < 1e-12,
                "Re {re}"
            );
        }
        // 0.004409, 0.002934, 0.002072 against 0.004471, 0.003004, 0.002128 (1.4 % to 2.7 %).
        for re in [1e6, 1e7, 1e8] {
            let (ks, ps) = (karman_schoenherr(re), prandtl_schlichting(re));
            assert!((ps / ks - 1.0).abs() < 0.03, "Re {re}: {ks} {ps}");
        }
        assert!((karman_schoenherr(1e7) - 0.0029343).abs() < 1e-7);
        assert!(karman_schoenherr(0.0).is_nan() && karman_schoenherr(f64::INFINITY).is_nan());
    }

    #[test]
    fn van_driest_ii_reduces_to_karman_schoenherr_at_low_mach() {
        for re in [1e5, 1e7, 1e9] {
            let ks = karman_schoenherr(re);
            assert!((van_driest_ii(0.0, re, 288.15) / ks - 1.0).abs() < 1e-12);
            assert!((van_driest_ii(1e-4, re, 288.15) / ks - 1.0).abs() < 1e-8);
        }
        // A heated wall at M -> 0: F_c -> ((1 + sqrt F)/2)^2 continuously.
        let hot = VanDriestII {
            wall: Wall::TemperatureRatio(2.0),
            ..VanDriestII::default()
        };
        let limit = 0.25 * (1.0 + 2f64.sqrt()).powi(2);
        assert!((hot.factors(0.0, 288.15).f_c - limit).abs() < 1e-12);
        assert!((hot.factors(1e-4, 288.15).f_c / limit - 1.0).abs() < 1e-8);
    }

    #[test]
    fn stable_form_equals_the_asin_form() {
        for mach in [0.1, 0.5, 1.0, 2.0, 4.0, 6.0, 10.0] {
            for ratio in [0.3, 1.0, 2.0, 1.0 + 0.178 * mach * mach] {
                let vd = VanDriestII {
                    wall: Wall::TemperatureRatio(ratio),
                    ..Default::default()
                };
                let (got, want) = (vd.factors(mach, 250.0).f_c, direct_f_c(mach, ratio));
                assert!((got / want - 1.0).abs() < 1e-10, "M {mach} F {ratio}");
            }
        }
        // Adiabatic F_c at M 2 and 4 (r = 0.89).
        assert!((VanDriestII::default().factors(2.0, 250.0).f_c - 1.449398).abs() < 1e-6);
        assert!((VanDriestII::default().factors(4.0, 250.0).f_c - 2.654186).abs() < 1e-6);
    }

    #[test]
    fn van_driest_ii_follows_raymers_compressible_fit_at_low_supersonic_mach() {
        // Raymer, Aircraft Design, Eq. 12.27: C_F = 0.455/[(log10 Re)^2.58 (1 + 0.144 M^2)^0.65].
        // Within 3.5 % to M 2 (adiabatic wall, T_e 216.65 K); they part above (12 % at M 4).
        for mach in [0.5f64, 1.0, 1.5, 2.0] {
            for re in [1e7, 1e8] {
                let raymer = prandtl_schlichting(re) / (1.0 + 0.144 * mach * mach).powf(0.65);
                let vd = van_driest_ii(mach, re, 216.65);
                assert!(
                    (vd / raymer - 1.0).abs() < 0.035,
                    "M {mach} Re {re}: {vd} {raymer}"
                );
            }
        }
    }

    #[test]
    fn skin_friction_falls_with_mach_and_reynolds_and_is_never_nan() {
        for t in [216.65, 288.15] {
            for k in 0..=40 {
                let re = 10f64.powf(5.0 + 0.1 * k as f64);
                let mut prev = f64::INFINITY;
                for i in 0..=200 {
                    let cf = van_driest_ii(0.05 * i as f64, re, t);
                    assert!(
                        cf.is_finite() && cf > 0.0 && cf < prev,
                        "Re {re} M {}",
                        0.05 * i as f64
                    );
                    prev = cf;
                }
            }
            for i in 0..=200 {
                let mut prev = f64::INFINITY;
                for k in 0..=40 {
                    let cf = van_driest_ii(0.05 * i as f64, 10f64.powf(5.0 + 0.1 * k as f64), t);
                    assert!(cf < prev);
                    prev = cf;
                }
            }
        }
        let cold = VanDriestII {
            wall: Wall::TemperatureRatio(0.2),
            ..Default::default()
        };
        assert!(cold.mean_skin_friction(10.0, 1e9, 216.65).is_finite());
        assert!(van_driest_ii(2.0, 1e7, -1.0).is_nan());
    }

    #[test]
    fn sutherland_and_reynolds() {
        // Eq. 51 by hand: 1.7894e-5 Pa s at 288.15 K (sea level), 1.4216e-5 at 216.65 K.
        assert!((sutherland_viscosity(288.15) - 1.7894e-5).abs() < 1e-9);
        assert!((sutherland_viscosity(216.65) - 1.4216e-5).abs() < 1e-9);
        let re = reynolds_number(1.225, 340.294, 10.668, 288.15);
        assert!((re / (1.225 * 340.294 * 10.668 / 1.7894e-5) - 1.0).abs() < 1e-4);
        assert!(sutherland_viscosity(0.0).is_nan());
    }
}
