//! Smooth (C1) interpolation and joins, so that the coefficients the integrator sees have no
//! kinks for it to stumble over: an adaptive Runge-Kutta step across a jump in slope loses an
//! order of accuracy, and its error estimate does not notice.

/// The value of `left` below `x0`, of `right` above `x1`, and between them the cubic Hermite
/// polynomial through both ends' values and slopes (slopes by central differences): a C1 join
/// of two models valid on either side of a gap.
pub fn hermite_join(
    x: f64,
    (x0, x1): (f64, f64),
    left: impl Fn(f64) -> f64,
    right: impl Fn(f64) -> f64,
) -> f64 {
    if x <= x0 {
        return left(x);
    }
    if x >= x1 {
        return right(x);
    }
    let h = 1e-6 * (x1 - x0).max(1e-3);
    let d0 = (left(x0 + h) - left(x0 - h)) / (2.0 * h);
    let d1 = (right(x1 + h) - right(x1 - h)) / (2.0 * h);
    hermite(x, (x0, left(x0), d0), (x1, right(x1), d1))
}

/// Cubic Hermite polynomial on [x0, x1] with values y and slopes d at the ends.
pub fn hermite(x: f64, (x0, y0, d0): (f64, f64, f64), (x1, y1, d1): (f64, f64, f64)) -> f64 {
    let w = x1 - x0;
    let [h00, h10, h01, h11] = crate::numeric::cubic_hermite_basis((x - x0) / w);
    h00 * y0 + h10 * w * d0 + h01 * y1 + h11 * w * d1
}

/// Monotone piecewise-cubic interpolation through `points` (increasing x), held at the ends:
/// Fritsch & Carlson, "Monotone piecewise cubic interpolation", SIAM J. Numer. Anal. 17 (1980).
/// C1, and monotone wherever the data are (no overshoot between points).
pub fn monotone_cubic(points: &[(f64, f64)], x: f64) -> f64 {
    let n = points.len();
    match n {
        0 => return f64::NAN,
        1 => return points[0].1,
        _ => {}
    }
    if x <= points[0].0 {
        return points[0].1;
    }
    if x >= points[n - 1].0 {
        return points[n - 1].1;
    }
    let secant = |k: usize| (points[k + 1].1 - points[k].1) / (points[k + 1].0 - points[k].0);
    let slope = |k: usize| -> f64 {
        if k == 0 {
            return secant(0);
        }
        if k == n - 1 {
            return secant(n - 2);
        }
        let (a, b) = (secant(k - 1), secant(k));
        if a * b <= 0.0 {
            0.0
        } else {
            // The weighted harmonic mean of Fritsch & Butland keeps the slopes in the region
            // where the cubic stays monotone.
            let (h0, h1) = (points[k].0 - points[k - 1].0, points[k + 1].0 - points[k].0);
            let (w0, w1) = (2.0 * h1 + h0, h1 + 2.0 * h0);
            (w0 + w1) / (w0 / a + w1 / b)
        }
    };
    let k = points.partition_point(|p| p.0 <= x) - 1;
    let (p0, p1) = (points[k], points[k + 1]);
    hermite(x, (p0.0, p0.1, slope(k)), (p1.0, p1.1, slope(k + 1)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_join_is_c1() {
        let left = |x: f64| 1.0 + x;
        let right = |x: f64| 3.0 * x * x;
        let f = |x: f64| hermite_join(x, (1.0, 2.0), left, right);
        for x in [1.0, 2.0] {
            let (a, b) = (f(x - 1e-9), f(x + 1e-9));
            assert!((a - b).abs() < 1e-7);
            let slope = |x: f64| (f(x + 1e-6) - f(x - 1e-6)) / 2e-6;
            assert!((slope(x - 1e-4) - slope(x + 1e-4)).abs() < 1e-2);
        }
    }

    #[test]
    fn monotone_cubic_passes_through_the_points_without_overshoot() {
        let points = [
            (1.0, 0.188),
            (1.25, 0.183),
            (1.5, 0.175),
            (2.0, 0.145),
            (3.0, 0.093),
        ];
        for p in points {
            assert!((monotone_cubic(&points, p.0) - p.1).abs() < 1e-15);
        }
        let mut previous = monotone_cubic(&points, 1.0);
        for k in 1..=2000 {
            let v = monotone_cubic(&points, 1.0 + k as f64 * 1e-3);
            assert!(v <= previous + 1e-15);
            previous = v;
        }
    }
}
