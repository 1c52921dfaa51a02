//! Smooth (C1) interpolation and joins, so that the coefficients the integrator sees have no
//! kinks for it to stumble over: an adaptive Runge-Kutta step across a jump in slope loses an
//! order of accuracy, and its error estimate does not notice.

/// The value of `left` below `x0`, of `right` above `x1`, and between them the cubic Hermite
/// polynomial through both ends' values and slopes (slopes by central differences): a C1 join
/// of two models valid on either side of a gap.
///
/// `branch` picks which of the three formulas is evaluated at `x`: the one whose interval
/// holds `branch` (left up to `x0`, the bridge between, right from `x1`). Off a leg
/// `branch = x`, and the join is the C1 function above. A leg locked to one piece of the
/// Mach range (`crate::aero::MachPiece`) passes a Mach number inside its piece, so every
/// step it takes sees one smooth formula, continued past the piece's ends: the bridge as
/// its own cubic, `left` and `right` by their second-order Taylor polynomials at `x0` and
/// `x1` (`continuation`), never evaluated outside their own side of the gap.
pub fn hermite_join(
    x: f64,
    branch: f64,
    (x0, x1): (f64, f64),
    left: impl Fn(f64) -> f64,
    right: impl Fn(f64) -> f64,
) -> f64 {
    if branch <= x0 {
        return if x <= x0 {
            left(x)
        } else {
            continuation(&left, x0, -1.0).at(x0, x)
        };
    }
    if branch >= x1 {
        return if x >= x1 {
            right(x)
        } else {
            continuation(&right, x1, 1.0).at(x1, x)
        };
    }
    let (a, b) = bridge_ends((x0, x1), &left, &right);
    hermite(x, a, b)
}

/// A [`hermite_join`] of two fixed formulas with what it reads at the gap's ends (the
/// bridge's end values and slopes, the formulas' continuations) computed once:
/// [`Join::value`] is `hermite_join` bit for bit, evaluating a formula only at `x` on its
/// own side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Join {
    x0: f64,
    x1: f64,
    bridge: ((f64, f64, f64), (f64, f64, f64)),
    left: Taylor,
    right: Taylor,
}

impl Join {
    /// The join of `left` (up to `x0`) and `right` (from `x1`).
    pub fn new(
        (x0, x1): (f64, f64),
        left: impl Fn(f64) -> f64,
        right: impl Fn(f64) -> f64,
    ) -> Join {
        Join {
            x0,
            x1,
            bridge: bridge_ends((x0, x1), &left, &right),
            left: continuation(&left, x0, -1.0),
            right: continuation(&right, x1, 1.0),
        }
    }

    /// [`hermite_join`] at `x` with the formula `branch` picks; `left` and `right` must be
    /// the formulas the join was made of.
    pub fn value(
        &self,
        x: f64,
        branch: f64,
        left: impl Fn(f64) -> f64,
        right: impl Fn(f64) -> f64,
    ) -> f64 {
        let (x0, x1) = (self.x0, self.x1);
        if branch <= x0 {
            return if x <= x0 {
                left(x)
            } else {
                self.left.at(x0, x)
            };
        }
        if branch >= x1 {
            return if x >= x1 {
                right(x)
            } else {
                self.right.at(x1, x)
            };
        }
        hermite(x, self.bridge.0, self.bridge.1)
    }
}

/// The bridge's ends: each formula's value at its end of the gap and its slope there by a
/// central difference.
fn bridge_ends(
    (x0, x1): (f64, f64),
    left: &impl Fn(f64) -> f64,
    right: &impl Fn(f64) -> f64,
) -> ((f64, f64, f64), (f64, f64, f64)) {
    let h = 1e-6 * (x1 - x0).max(1e-3);
    let d0 = (left(x0 + h) - left(x0 - h)) / (2.0 * h);
    let d1 = (right(x1 + h) - right(x1 - h)) / (2.0 * h);
    ((x0, left(x0), d0), (x1, right(x1), d1))
}

/// Difference step of [`continuation`]'s one-sided derivatives.
const CONTINUATION_STEP: f64 = 1e-3;

/// A formula's second-order Taylor polynomial at the end of its interval: value, slope and
/// curvature there.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Taylor {
    value: f64,
    slope: f64,
    curvature: f64,
}

impl Taylor {
    /// f(e) + f'(e) (x - e) + f''(e) (x - e)^2 / 2.
    fn at(&self, e: f64, x: f64) -> f64 {
        let u = x - e;
        self.value + u * (self.slope + 0.5 * u * self.curvature)
    }
}

/// `f` continued past the end `e` of its interval by its second-order Taylor polynomial
/// there, with f' and f'' from one-sided second-order differences taken on the interval's
/// side (`side` = -1 when the interval lies below `e`, +1 above): C2 where the formula meets
/// its continuation, and `f` is never evaluated outside its interval.
fn continuation(f: &impl Fn(f64) -> f64, e: f64, side: f64) -> Taylor {
    let d = side * CONTINUATION_STEP;
    let (f0, f1, f2) = (f(e), f(e + d), f(e + 2.0 * d));
    Taylor {
        value: f0,
        slope: (-3.0 * f0 + 4.0 * f1 - f2) / (2.0 * d),
        curvature: (f0 - 2.0 * f1 + f2) / (d * d),
    }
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
    let k = match cell_or_held(points, x) {
        Ok(k) => k,
        Err(held) => return held,
    };
    let n = points.len();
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
    let (p0, p1) = (points[k], points[k + 1]);
    hermite(x, (p0.0, p0.1, slope(k)), (p1.0, p1.1, slope(k + 1)))
}

/// The second derivatives at the knots of the not-a-knot cubic spline through `points`
/// (increasing x; C. de Boor, *A Practical Guide to Splines*, 1978, Chapter IV): C2 at
/// every knot, the third derivative also continuous at the second and the second-last
/// (so a cubic is reproduced exactly). Inside, with h_i = x_i+1 - x_i and c the second
/// derivatives,
///
/// h_i-1 c_i-1 + 2 (h_i-1 + h_i) c_i + h_i c_i+1 = 6 (s_i - s_i-1),  s_i = (y_i+1 - y_i) / h_i,
///
/// and at the ends h_1 c_0 - (h_0 + h_1) c_1 + h_0 c_2 = 0 (and its mirror), eliminated
/// into the first and last rows; the tridiagonal system is solved by the Thomas algorithm.
/// Fewer than four points: zero curvature (the interpolant is piecewise linear).
pub fn spline_curvatures(points: &[(f64, f64)]) -> Vec<f64> {
    let n = points.len();
    if n < 4 {
        return vec![0.0; n];
    }
    let h = |i: usize| points[i + 1].0 - points[i].0;
    let slope = |i: usize| (points[i + 1].1 - points[i].1) / h(i);
    // Rows for c_1 .. c_n-2: (sub, diagonal, super, rhs).
    let m = n - 2;
    let mut rows: Vec<[f64; 4]> = (1..=m)
        .map(|i| {
            [
                h(i - 1),
                2.0 * (h(i - 1) + h(i)),
                h(i),
                6.0 * (slope(i) - slope(i - 1)),
            ]
        })
        .collect();
    // c_0 = ((h0 + h1) c_1 - h0 c_2) / h1, and its mirror at the far end.
    let (h0, h1) = (h(0), h(1));
    rows[0][1] += h0 * (h0 + h1) / h1;
    rows[0][2] -= h0 * h0 / h1;
    let (ha, hb) = (h(n - 2), h(n - 3));
    rows[m - 1][1] += ha * (ha + hb) / hb;
    rows[m - 1][0] -= ha * ha / hb;
    for i in 1..m {
        let w = rows[i][0] / rows[i - 1][1];
        rows[i][1] -= w * rows[i - 1][2];
        rows[i][3] -= w * rows[i - 1][3];
    }
    let mut c = vec![0.0; n];
    for i in (0..m).rev() {
        let next = if i + 1 < m { c[i + 2] } else { 0.0 };
        c[i + 1] = (rows[i][3] - rows[i][2] * next) / rows[i][1];
    }
    c[0] = ((h0 + h1) * c[1] - h0 * c[2]) / h1;
    c[n - 1] = ((ha + hb) * c[n - 2] - ha * c[n - 3]) / hb;
    c
}

/// The cubic spline through `points` with knot curvatures `c` ([`spline_curvatures`]) at
/// `x`, held at the end values outside: on [x_i, x_i+1] with a = (x_i+1 - x)/h_i and
/// b = 1 - a, S = a y_i + b y_i+1 + ((a^3 - a) c_i + (b^3 - b) c_i+1) h_i^2 / 6.
pub fn spline(points: &[(f64, f64)], c: &[f64], x: f64) -> f64 {
    match cell_or_held(points, x) {
        Ok(i) => spline_cell(points, c, i, x),
        Err(held) => held,
    }
}

/// The cell of `points` (increasing x) that holds `x`, or the value an interpolant held at
/// its ends takes there (the end value outside, NaN without points).
fn cell_or_held(points: &[(f64, f64)], x: f64) -> Result<usize, f64> {
    let n = points.len();
    match n {
        0 => return Err(f64::NAN),
        1 => return Err(points[0].1),
        _ => {}
    }
    if x <= points[0].0 {
        return Err(points[0].1);
    }
    if x >= points[n - 1].0 {
        return Err(points[n - 1].1);
    }
    Ok((points.partition_point(|p| p.0 <= x) - 1).min(n - 2))
}

/// [`spline`] on cell `i`, at any `x` (extrapolated as the cell's cubic outside it).
pub fn spline_cell(points: &[(f64, f64)], c: &[f64], i: usize, x: f64) -> f64 {
    let ((x0, y0), (x1, y1)) = (points[i], points[i + 1]);
    let h = x1 - x0;
    let a = (x1 - x) / h;
    spline_between((a, 1.0 - a), (y0, c[i]), (y1, c[i + 1]), h)
}

/// A cubic spline's value on one cell of width `h` from its ends' values y and curvatures c,
/// at the point with weights a = (x1 - x)/h and b = 1 - a (the caller's, so that a grid's
/// own arithmetic stays bit for bit): a y0 + b y1 + ((a^3 - a) c0 + (b^3 - b) c1) h^2 / 6.
pub fn spline_between(
    (a, b): (f64, f64),
    (y0, c0): (f64, f64),
    (y1, c1): (f64, f64),
    h: f64,
) -> f64 {
    a * y0 + b * y1 + ((a * a * a - a) * c0 + (b * b * b - b) * c1) * h * h / 6.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_join_is_c1() {
        let left = |x: f64| 1.0 + x;
        let right = |x: f64| 3.0 * x * x;
        let f = |x: f64| hermite_join(x, x, (1.0, 2.0), left, right);
        for x in [1.0, 2.0] {
            let (a, b) = (f(x - 1e-9), f(x + 1e-9));
            assert!((a - b).abs() < 1e-7);
            let slope = |x: f64| (f(x + 1e-6) - f(x - 1e-6)) / 2e-6;
            assert!((slope(x - 1e-4) - slope(x + 1e-4)).abs() < 1e-2);
        }
    }

    /// Locked to a branch, the join evaluates that branch's formula past its interval: the
    /// bridge's cubic as itself, a side's formula by its Taylor polynomial (exact for a
    /// quadratic), and a side's formula is never called outside its side.
    #[test]
    fn a_locked_branch_is_continued_smoothly() {
        let left = |x: f64| {
            assert!(x <= 1.0 + 1e-5, "left called at {x}");
            1.0 + x
        };
        let right = |x: f64| {
            assert!(x >= 2.0 - 1e-5, "right called at {x}");
            3.0 * x * x
        };
        let join = |x: f64, branch: f64| hermite_join(x, branch, (1.0, 2.0), left, right);
        for x in [1.3, 1.9, 2.1] {
            assert!((join(x, 0.5) - (1.0 + x)).abs() < 1e-9);
        }
        for x in [1.5, 1.95, 1.6] {
            assert!((join(x, 3.0) - 3.0 * x * x).abs() < 1e-9);
        }
        let cubic = |x: f64| hermite(x, (1.0, 2.0, 1.0), (2.0, 12.0, 12.0));
        for x in [0.9, 1.5, 2.2] {
            assert!((join(x, 1.5) - cubic(x)).abs() < 1e-6, "{x}");
        }
    }

    /// The not-a-knot spline reproduces a cubic on uneven knots and is C2 at them.
    #[test]
    fn the_spline_reproduces_a_cubic() {
        let f = |x: f64| 0.3 + x * (0.2 + x * (-0.05 + 0.004 * x));
        let points: Vec<(f64, f64)> = [1.0, 1.25, 1.5, 2.0, 2.5, 3.5, 4.0, 6.0]
            .iter()
            .map(|&x| (x, f(x)))
            .collect();
        let c = spline_curvatures(&points);
        for x in [1.1, 1.3, 1.77, 2.2, 3.0, 3.9, 5.5] {
            assert!((spline(&points, &c, x) - f(x)).abs() < 1e-13, "{x}");
        }
        let d2 = |x: f64| {
            let h = 1e-4;
            let s = |x| spline(&points, &c, x);
            (s(x + h) - 2.0 * s(x) + s(x - h)) / (h * h)
        };
        assert!((d2(2.0 - 3e-4) - d2(2.0 + 3e-4)).abs() < 1e-3);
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
