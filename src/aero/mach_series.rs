//! A coefficient sampled on a uniform Mach grid, for the component models that are
//! expensive to evaluate (the cone's conical flow).

/// A coefficient sampled every `step` in Mach from `start`, interpolated by the cubic
/// spline through the samples (C2: the integrator's steps see no jump in the second
/// derivative at the samples, as they would with a C1 Hermite interpolant; C. de Boor,
/// *A Practical Guide to Splines*, 1978, Chapter IV; not-a-knot ends,
/// [`super::smooth::spline_curvatures`]), held at its end values outside the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct MachSeries {
    pub start: f64,
    pub step: f64,
    pub values: Vec<f64>,
    /// The spline's second derivative at each sample, per grid step squared.
    curvatures: Vec<f64>,
}

impl MachSeries {
    /// The series of `values` sampled every `step` from `start`.
    pub fn new(start: f64, step: f64, values: Vec<f64>) -> Self {
        let unit: Vec<(f64, f64)> = (values.iter().enumerate())
            .map(|(i, &v)| (i as f64, v))
            .collect();
        let curvatures = super::smooth::spline_curvatures(&unit);
        MachSeries {
            start,
            step,
            values,
            curvatures,
        }
    }

    /// Sample `f` on [start, end] every `step`.
    pub fn sample(start: f64, end: f64, step: f64, mut f: impl FnMut(f64) -> f64) -> Self {
        let n = ((end - start) / step).round() as usize + 1;
        Self::new(
            start,
            step,
            (0..n).map(|i| f(start + step * i as f64)).collect(),
        )
    }

    /// The spline at `mach`: with s the position in its cell [i, i + 1] in grid steps,
    /// S = (1 - s) v_i + s v_i+1 + ((1 - s)^3 - (1 - s)) c_i / 6 + (s^3 - s) c_i+1 / 6.
    pub fn value(&self, mach: f64) -> f64 {
        let n = self.values.len();
        if n == 0 {
            return 0.0;
        }
        if n == 1 {
            return self.values[0];
        }
        let x = ((mach - self.start) / self.step).clamp(0.0, (n - 1) as f64);
        // x >= 0 after the clamp (and NaN casts to 0 either way), so the cast is the floor
        // without a call to the library's floor.
        let i = (x as usize).min(n - 2);
        let (s, r) = (x - i as f64, 1.0 - (x - i as f64));
        let (v, c) = (&self.values, &self.curvatures);
        super::smooth::spline_between((r, s), (v[i], c[i]), (v[i + 1], c[i + 1]), 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spline passes through the samples, reproduces a cubic away from the ends to
    /// rounding, and its second derivative is continuous at the samples.
    #[test]
    fn the_spline_interpolates_and_is_c2() {
        let f = |m: f64| 0.3 + m * (0.2 + m * (-0.05 + 0.004 * m));
        let s = MachSeries::sample(1.0, 5.0, 0.1, f);
        for k in 0..=40 {
            let m = 1.0 + 0.1 * k as f64;
            assert!((s.value(m) - f(m)).abs() < 1e-14, "{m}");
        }
        for m in [2.03, 3.57, 4.41] {
            assert!(
                (s.value(m) - f(m)).abs() < 1e-13,
                "{m}: {} {}",
                s.value(m),
                f(m)
            );
        }
        let d2 = |m: f64| {
            let h = 1e-4;
            (s.value(m + h) - 2.0 * s.value(m) + s.value(m - h)) / (h * h)
        };
        for knot in [2.0, 3.0, 4.0] {
            let (below, above) = (d2(knot - 2e-4), d2(knot + 2e-4));
            assert!((below - above).abs() < 1e-3, "{knot}: {below} {above}");
        }
        assert_eq!(s.value(0.5), f(1.0));
    }
}
