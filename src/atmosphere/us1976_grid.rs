//! Precomputed grid of the upper atmosphere (86-1000 km) for
//! [`super::us1976_upper`]: one 4th-order Runge-Kutta integration of the
//! number-density equations, then ln P and ln ρ with their exact slopes on
//! uniform segments, evaluated by cubic Hermite interpolation.

use super::Ambient;
use super::us1976_tables::{
    AVOGADRO, BOLTZMANN, GAMMA, H, R_STAR, SPECIES, Z_H_START, Z_M_CHANGE, Z7, Z11, Z12,
};
use super::us1976_upper::{
    Side, State, derivatives, hydrogen_density, kinetic_temperature, log_density_slopes,
};

/// One classical Runge-Kutta step of length `h` (m) from `z`.
fn rk4_step(z: f64, h: f64, side: Side, t11: f64, y: &State) -> State {
    let shift =
        |a: &State, k: &State, c: f64| -> State { std::array::from_fn(|j| a[j] + c * k[j]) };
    let k1 = derivatives(z, side, t11, y);
    let k2 = derivatives(z + 0.5 * h, side, t11, &shift(y, &k1, 0.5 * h));
    let k3 = derivatives(z + 0.5 * h, side, t11, &shift(y, &k2, 0.5 * h));
    let k4 = derivatives(z + h, side, t11, &shift(y, &k3, h));
    std::array::from_fn(|j| y[j] + h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]))
}

/// One grid node: [ln P, d(ln P)/dZ, ln ρ, d(ln ρ)/dZ] (P in Pa, ρ in kg/m³,
/// slopes in 1/m).
type Node = [f64; 4];

/// Uniform stretch of the table between two switch altitudes.
#[derive(Debug)]
struct Segment {
    z0: f64,
    dz: f64,
    nodes: Vec<Node>,
}

/// The precomputed upper-atmosphere table.
#[derive(Debug)]
pub struct UpperTable {
    segments: Vec<Segment>,
    /// ln ρ, d(ln ρ)/dZ and mean molecular weight M (kg/kmol) at 1000 km.
    top: (f64, f64, f64),
}

/// Segments (start m, end m, node spacing m, RK4 sub-steps per node): RK4
/// steps of 25 m below 150 km, 100 m to 500 km, 200 m above.
const LAYOUT: [(f64, f64, f64, usize); 4] = [
    (Z7, Z_M_CHANGE, 125.0, 5),
    (Z_M_CHANGE, Z_H_START, 125.0, 5),
    (Z_H_START, Z11, 1000.0, 10),
    (Z11, Z12, 2000.0, 10),
];

/// Node states of the integration, per segment of [`LAYOUT`], plus T11 and
/// the hydrogen constants τ5 = τ₁₅₀(500 km) and I5 = I₁₅₀(500 km).
struct Integration {
    states: Vec<Vec<State>>,
    t11: f64,
    tau5: f64,
    i5: f64,
}

/// Integrates the number-density equations from 86 to 1000 km (RK4 on ln n,
/// τ₁₅₀ and I₁₅₀), recording the state at every grid node. `refine`
/// multiplies the node density (and so the step density).
fn integrate(refine: usize) -> Integration {
    let t11 = kinetic_temperature(Z11).0;
    let mut y: State = [0.0; 7];
    for (i, s) in SPECIES[..5].iter().enumerate() {
        y[i] = s.n_ref.ln();
    }
    let mut states: Vec<Vec<State>> = Vec::new();
    for &(z_lo, z_hi, dz, sub) in &LAYOUT {
        let side = Side::of_segment(z_lo, z_hi);
        let dz = dz / refine as f64;
        let count = ((z_hi - z_lo) / dz).round() as usize;
        let h = dz / sub as f64;
        let mut seg = vec![y];
        for j in 0..count {
            for k in 0..sub {
                let z = z_lo + j as f64 * dz + k as f64 * h;
                y = rk4_step(z, h, side, t11, &y);
            }
            seg.push(y);
        }
        states.push(seg);
    }
    let at_500 = states[2][states[2].len() - 1];
    Integration {
        states,
        t11,
        tau5: at_500[5],
        i5: at_500[6],
    }
}

impl UpperTable {
    /// Integrates the number-density equations from 86 to 1000 km and stores
    /// the ln P / ln ρ grid. `refine` multiplies the node and step density
    /// (1 for the production table; tests use 4 to check convergence).
    pub fn build(refine: usize) -> UpperTable {
        let run = integrate(refine);
        let mut segments = Vec::new();
        for (&(z_lo, z_hi, dz, _), seg) in LAYOUT.iter().zip(&run.states) {
            let side = Side::of_segment(z_lo, z_hi);
            let dz = dz / refine as f64;
            let nodes = seg
                .iter()
                .enumerate()
                .map(|(j, st)| node(z_lo + j as f64 * dz, side, st, &run))
                .collect();
            segments.push(Segment {
                z0: z_lo,
                dz,
                nodes,
            });
        }
        blend_into_lower(&mut segments);
        let last = segments[3].nodes[segments[3].nodes.len() - 1];
        let (t_top, _) = kinetic_temperature(Z12);
        let m_top = (last[2] - last[0]).exp() * R_STAR * t_top;
        UpperTable {
            segments,
            top: (last[2], last[3], m_top),
        }
    }

    /// Interpolated (ln P, ln ρ) at `z` (m), 86 km ≤ z ≤ 1000 km, by cubic
    /// Hermite interpolation of the node values and slopes.
    fn log_p_rho(&self, z: f64) -> (f64, f64) {
        let last = self.segments.len() - 1;
        let seg = self
            .segments
            .iter()
            .find(|s| z <= s.z0 + s.dz * (s.nodes.len() - 1) as f64)
            .unwrap_or(&self.segments[last]);
        let x = ((z - seg.z0) / seg.dz).max(0.0);
        let j = (x as usize).min(seg.nodes.len() - 2);
        let t = x - j as f64;
        let (a, b) = (&seg.nodes[j], &seg.nodes[j + 1]);
        (
            hermite(a[0], a[1], b[0], b[1], seg.dz, t),
            hermite(a[2], a[3], b[2], b[3], seg.dz, t),
        )
    }

    /// Ambient state at geometric altitude `z` (m), z ≥ 86 km (see the module
    /// documentation for the definitions and the extension above 1000 km).
    pub fn ambient(&self, z: f64) -> Ambient {
        let (t, _) = kinetic_temperature(z);
        if z > Z12 {
            let (ln_rho, slope, m) = self.top;
            let rho = (ln_rho + slope * (z - Z12)).exp();
            return Ambient {
                temperature_k: t,
                pressure_pa: rho * R_STAR * t / m,
                density_kg_m3: rho,
                speed_of_sound_m_s: (GAMMA * R_STAR * t / m).sqrt(),
            };
        }
        let (ln_p, ln_rho) = self.log_p_rho(z);
        let (p, rho) = (ln_p.exp(), ln_rho.exp());
        Ambient {
            temperature_k: t,
            pressure_pa: p,
            density_kg_m3: rho,
            speed_of_sound_m_s: (GAMMA * p / rho).sqrt(),
        }
    }
}

/// Number densities (1/m³) of N2, O, O2, Ar, He, H at each altitude of
/// `zs` (m), which must be grid nodes of [`LAYOUT`] (multiples of 0.125 km
/// below 150 km, of 1 km to 500 km, of 2 km above). Runs the whole
/// integration (slow: for tests against the standard's Table VIII).
#[cfg(test)]
pub fn number_densities(zs: &[f64]) -> Vec<[f64; 6]> {
    let run = integrate(1);
    zs.iter()
        .map(|&z| {
            let s = LAYOUT
                .iter()
                .position(|l| z < l.1)
                .unwrap_or(LAYOUT.len() - 1);
            let (z_lo, z_hi, dz, _) = LAYOUT[s];
            let y = run.states[s][((z - z_lo) / dz).round() as usize];
            let side = Side::of_segment(z_lo, z_hi);
            let h = hydrogen_density(z, side, &y, run.t11, run.tau5, run.i5).0;
            [
                y[0].exp(),
                y[1].exp(),
                y[2].exp(),
                y[3].exp(),
                y[4].exp(),
                h,
            ]
        })
        .collect()
}

/// e-folding length of the 86 km matching correction, m.
const BLEND_LENGTH: f64 = 1_000.0;

/// Makes P and ρ continuous at 86 km. The standard's nᵢ(86 km) (Table 9)
/// give P and ρ 1.1·10⁻⁵ and 0.85·10⁻⁵ above the lower closed forms at
/// Z = 86 km (mostly because they match the layer base H = 84.852 km',
/// Z = 85.99995 km, 2.4·10⁻⁶ off after 7-digit rounding; Table I prints
/// 0.37338 Pa and 6.958·10⁻⁶ kg/m³ on both sides). The mismatch δ of ln P and of ln ρ is removed with a correction
/// δ·exp(−(Z − 86 km)/1 km), below 2·10⁻⁷ above 90 km.
fn blend_into_lower(segments: &mut [Segment]) {
    let lower = super::us1976_lower::ambient(Z7);
    let first = segments[0].nodes[0];
    let dp = lower.pressure_pa.ln() - first[0];
    let drho = lower.density_kg_m3.ln() - first[2];
    for seg in segments.iter_mut() {
        for (j, nd) in seg.nodes.iter_mut().enumerate() {
            let w = (-(seg.z0 + j as f64 * seg.dz - Z7) / BLEND_LENGTH).exp();
            nd[0] += dp * w;
            nd[1] -= dp * w / BLEND_LENGTH;
            nd[2] += drho * w;
            nd[3] -= drho * w / BLEND_LENGTH;
        }
    }
}

/// Hermite cubic on [0, 1] through (0, y0) and (1, y1) with slopes d0, d1 per
/// metre over a node spacing `h` (m); `t` is the fraction of the interval.
fn hermite(y0: f64, d0: f64, y1: f64, d1: f64, h: f64, t: f64) -> f64 {
    let t2 = t * t;
    let t3 = t2 * t;
    (2.0 * t3 - 3.0 * t2 + 1.0) * y0
        + (t3 - 2.0 * t2 + t) * h * d0
        + (-2.0 * t3 + 3.0 * t2) * y1
        + (t3 - t2) * h * d1
}

/// Node values from an integration state: P = k·T·Σnᵢ, ρ = Σnᵢ·Mᵢ/N_A and
/// their logarithmic slopes d(ln P)/dZ = Σ(dnᵢ/dZ)/Σnᵢ + (dT/dZ)/T,
/// d(ln ρ)/dZ = Σ Mᵢ·(dnᵢ/dZ)/Σ Mᵢ·nᵢ.
fn node(z: f64, side: Side, y: &State, run: &Integration) -> Node {
    let (t, dt) = kinetic_temperature(z);
    let slopes = log_density_slopes(z, side, &y[..5]);
    let (nh, dnh) = hydrogen_density(z, side, y, run.t11, run.tau5, run.i5);
    let m_h = SPECIES[H].m;
    let (mut n, mut dn, mut mn, mut mdn) = (nh, dnh, nh * m_h, dnh * m_h);
    for i in 0..5 {
        let ni = y[i].exp();
        n += ni;
        dn += ni * slopes[i];
        mn += ni * SPECIES[i].m;
        mdn += ni * slopes[i] * SPECIES[i].m;
    }
    [
        (BOLTZMANN * t * n).ln(),
        dn / n + dt / t,
        (mn / AVOGADRO).ln(),
        mdn / mn,
    ]
}
