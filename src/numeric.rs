//! Small numerical tools shared by the models.

/// The cubic Hermite basis at s in [0, 1]: [h00, h10, h01, h11] with h00 = 2s^3 - 3s^2 + 1,
/// h10 = s^3 - 2s^2 + s, h01 = 3s^2 - 2s^3, h11 = s^3 - s^2, so that
/// p(s) = h00 y0 + h10 w d0 + h01 y1 + h11 w d1 takes the values y and slopes d (per unit of
/// x, over an interval of width w) at both ends (Hairer, Norsett & Wanner, *Solving ODEs I*,
/// Section II.6).
pub fn cubic_hermite_basis(s: f64) -> [f64; 4] {
    let (s2, s3) = (s * s, s * s * s);
    [
        2.0 * s3 - 3.0 * s2 + 1.0,
        s3 - 2.0 * s2 + s,
        3.0 * s2 - 2.0 * s3,
        s3 - s2,
    ]
}

/// Where `x` falls in `grid` (strictly increasing): index of the left node and the weight
/// of the right one, with `x` clamped to the grid's ends (a NaN gives the first node).
pub fn bracket(grid: &[f64], x: f64) -> (usize, f64) {
    let n = grid.len();
    if n < 2 || x <= grid[0] || x.is_nan() {
        return (0, 0.0);
    }
    if x >= grid[n - 1] {
        return (n - 2, 1.0);
    }
    let right = grid.partition_point(|&g| g <= x);
    let i = right - 1;
    (i, (x - grid[i]) / (grid[i + 1] - grid[i]))
}

/// Piecewise-linear interpolation of `values` over `grid` at `x`, the end values held
/// beyond the ends. `grid` and `values` have the same, non-zero length.
pub fn interpolate(grid: &[f64], values: &[f64], x: f64) -> f64 {
    let (i, w) = bracket(grid, x);
    let right = (i + 1).min(values.len() - 1);
    values[i] * (1.0 - w) + values[right] * w
}

/// Iteration cap of the root searches.
pub const MAX_ROOT_ITERATIONS: usize = 200;

/// Illinois (modified regula falsi) root of `f` in [a, b], f(a) f(b) <= 0, until the
/// bracket is narrower than `tol` (Dowell & Jarratt, BIT 11, 1971). `None` if `f`
/// is not finite or the iteration cap is hit.
pub fn illinois(
    mut f: impl FnMut(f64) -> f64,
    (mut a, mut b): (f64, f64),
    tol: f64,
) -> Option<f64> {
    let mut side = 0;
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..MAX_ROOT_ITERATIONS {
        if fa == 0.0 || fb == 0.0 || (b - a).abs() <= tol {
            return Some(if fa.abs() < fb.abs() { a } else { b });
        }
        let c = (a * fb - b * fa) / (fb - fa);
        if c <= a.min(b) || c >= a.max(b) {
            return Some(c.clamp(a.min(b), a.max(b))); // no float left between a and b
        }
        let fc = f(c);
        if !fc.is_finite() {
            return None;
        }
        if fc.signum() == fb.signum() {
            ((b, fb), fa) = ((c, fc), if side == -1 { 0.5 * fa } else { fa });
            side = -1;
        } else {
            ((a, fa), fb) = ((c, fc), if side == 1 { 0.5 * fb } else { fb });
            side = 1;
        }
    }
    None
}
