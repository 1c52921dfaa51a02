//! Monte Carlo: dispersions (normal, uniform, truncated normal) on numeric fields, N samples.
//! Sample i's random numbers come from the seed, i and the dispersion's index alone (a
//! SplitMix64 stream per (seed, i, k)), so a seed gives the same samples at any thread count
//! and in any order of computation. Statistics: mean, standard deviation, the 5/50/95
//! percentiles, and the mean after N/8, N/4, N/2 and N samples (its convergence).

use super::sweep::with_unit;
use crate::scenario::overrides::{FieldPath, Override};
use crate::scenario::raw::study::Scalar;

/// How a field is dispersed about its value in the file (all in the field's unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Law {
    Normal {
        sigma: f64,
    },
    Uniform {
        half_width: f64,
    },
    /// A normal truncated at +/- `limit` standard deviations (by rejection).
    TruncatedNormal {
        sigma: f64,
        limit: f64,
    },
}

/// A dispersed field.
#[derive(Debug, Clone)]
pub struct Dispersion {
    pub name: String,
    pub paths: Vec<FieldPath>,
    pub base: f64,
    pub unit: String,
    pub law: Law,
}

/// A checked `monte_carlo:` block.
#[derive(Debug, Clone)]
pub struct MonteCarlo {
    pub samples: usize,
    pub seed: u64,
    pub dispersions: Vec<Dispersion>,
}

/// SplitMix64 (Steele, Lea and Flood 2014): a stream of 64-bit numbers from one seed.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in (0, 1), never 0 (53 random bits).
    fn uniform(&mut self) -> f64 {
        ((self.next() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    /// Standard normal (Box-Muller, one of the pair).
    fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// Most draws of a truncated normal before it falls back to the nearest bound.
const MAX_REJECTIONS: usize = 10_000;

impl MonteCarlo {
    /// The stream of sample `i`, dispersion `k`.
    fn stream(&self, i: usize, k: usize) -> SplitMix {
        let mut s = SplitMix(self.seed);
        let a = s.next();
        let mut s = SplitMix(a ^ (i as u64).wrapping_mul(0xD1B5_4A32_D192_ED03));
        let b = s.next();
        SplitMix(b ^ (k as u64).wrapping_mul(0x8CB9_2BA7_2F3D_8DD7))
    }

    /// The value of dispersion `k` in sample `i`, in its unit.
    pub fn value(&self, i: usize, k: usize) -> f64 {
        let d = &self.dispersions[k];
        let mut r = self.stream(i, k);
        d.base
            + match d.law {
                Law::Normal { sigma } => sigma * r.normal(),
                Law::Uniform { half_width } => half_width * (2.0 * r.uniform() - 1.0),
                Law::TruncatedNormal { sigma, limit } => {
                    let mut z = f64::NAN;
                    for _ in 0..MAX_REJECTIONS {
                        let x = r.normal();
                        if x.abs() <= limit {
                            z = x;
                            break;
                        }
                    }
                    sigma * if z.is_nan() { 0.0 } else { z }
                }
            }
    }

    /// Sample `i`'s values as written into the file.
    pub fn inputs(&self, i: usize) -> Vec<Scalar> {
        (0..self.dispersions.len())
            .map(|k| with_unit(self.value(i, k), &self.dispersions[k].unit))
            .collect()
    }

    /// Sample `i`'s overrides.
    pub fn overrides(&self, i: usize) -> Vec<Override> {
        let mut out = Vec::new();
        for (d, v) in self.dispersions.iter().zip(self.inputs(i)) {
            for p in &d.paths {
                out.push(Override {
                    path: p.clone(),
                    value: v.yaml.clone(),
                    origin: format!("Monte Carlo sample {i} ({} = {})", d.name, v.shown),
                });
            }
        }
        out
    }
}

/// Statistics of one result over the samples that gave it.
#[derive(Debug, Clone, PartialEq)]
pub struct Stats {
    pub n: usize,
    pub mean: f64,
    pub std: f64,
    pub p5: f64,
    pub p50: f64,
    pub p95: f64,
    /// Mean of the first N/8, N/4, N/2 samples (of those that gave a value).
    pub running_means: [f64; 3],
}

/// The `q` quantile of sorted `v` (linear between order statistics, Hyndman-Fan type 7).
pub fn quantile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let h = (v.len() - 1) as f64 * q;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    v[lo] + (h - lo as f64) * (v[hi] - v[lo])
}

/// The statistics of `values` (in sample order).
pub fn stats(values: &[f64]) -> Stats {
    let n = values.len();
    let mean_of = |v: &[f64]| {
        if v.is_empty() {
            f64::NAN
        } else {
            v.iter().sum::<f64>() / v.len() as f64
        }
    };
    let mean = mean_of(values);
    let std = if n > 1 {
        (values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        f64::NAN
    };
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    Stats {
        n,
        mean,
        std,
        p5: quantile(&sorted, 0.05),
        p50: quantile(&sorted, 0.5),
        p95: quantile(&sorted, 0.95),
        running_means: [8, 4, 2].map(|d| mean_of(&values[..(n / d).max(1).min(n)])),
    }
}

/// `monte_carlo.csv`'s header.
pub const HEADER: [&str; 10] = [
    "result",
    "samples",
    "mean",
    "std",
    "p5",
    "p50",
    "p95",
    "mean_first_eighth",
    "mean_first_quarter",
    "mean_first_half",
];

/// One row of `monte_carlo.csv`.
pub fn row(label: &str, s: &Stats) -> Vec<String> {
    let n = |v: f64| super::output::number(Some(v));
    vec![
        label.to_string(),
        s.n.to_string(),
        n(s.mean),
        n(s.std),
        n(s.p5),
        n(s.p50),
        n(s.p95),
        n(s.running_means[0]),
        n(s.running_means[1]),
        n(s.running_means[2]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_depend_on_seed_and_index_only() {
        let mc = MonteCarlo {
            samples: 10,
            seed: 7,
            dispersions: vec![Dispersion {
                name: "x".into(),
                paths: vec![],
                base: 10.0,
                unit: "m".into(),
                law: Law::Normal { sigma: 1.0 },
            }],
        };
        let a: Vec<f64> = (0..10).map(|i| mc.value(i, 0)).collect();
        let b: Vec<f64> = (0..10).rev().map(|i| mc.value(i, 0)).collect();
        assert!(a.iter().zip(b.iter().rev()).all(|(x, y)| x == y));
        assert!(a.windows(2).all(|w| w[0] != w[1]));
        let other = MonteCarlo {
            seed: 8,
            ..mc.clone()
        };
        assert_ne!(other.value(0, 0), a[0]);
    }

    #[test]
    fn uniform_and_truncated_laws_stay_in_bounds() {
        let mut mc = MonteCarlo {
            samples: 1000,
            seed: 1,
            dispersions: vec![Dispersion {
                name: "x".into(),
                paths: vec![],
                base: 0.0,
                unit: String::new(),
                law: Law::Uniform { half_width: 2.0 },
            }],
        };
        assert!((0..1000).all(|i| mc.value(i, 0).abs() <= 2.0));
        mc.dispersions[0].law = Law::TruncatedNormal {
            sigma: 1.0,
            limit: 1.5,
        };
        assert!((0..1000).all(|i| mc.value(i, 0).abs() <= 1.5));
        let s = stats(&[1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!((s.mean, s.p50), (3.0, 3.0));
        assert!((s.p5 - 1.2).abs() < 1e-12);
    }
}
