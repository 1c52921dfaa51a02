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
    bracket_in_cell(grid, x, x)
}

/// The cell of `grid` (strictly increasing, at least two nodes) that holds `x`, with
/// `grid[0] < x < grid[n - 1]`: the index `i` with `grid[i] <= x < grid[i + 1]`, as a
/// binary search gives it. The search starts where `x` would fall on an evenly spaced grid
/// and steps a cell either way (interpolation search): on the evenly spaced grids tables
/// and schedules are mostly written on, one or two comparisons find it; otherwise the
/// binary search does.
pub fn cell_of(grid: &[f64], x: f64) -> usize {
    let last = grid.len() - 1;
    let guess = ((x - grid[0]) / (grid[last] - grid[0]) * last as f64) as usize;
    let mut i = guess.min(last - 1);
    for _ in 0..2 {
        if grid[i] > x {
            i -= 1;
        } else if grid[i + 1] <= x {
            i += 1;
        } else {
            return i;
        }
    }
    if grid[i] <= x && x < grid[i + 1] {
        return i;
    }
    grid.partition_point(|&g| g <= x) - 1
}

/// The cell of `grid` that holds `branch` and the weight of its upper node at `x`: as
/// [`bracket`] at `x` when `branch` = `x`, and otherwise the weight continued linearly past
/// the cell's nodes (0, the first node's value held, below the grid; 1, the last node's,
/// above it). A leg locked to one cell of a piecewise-linear function
/// ([`crate::aero::MachPiece`]) so never steps across a kink.
pub fn bracket_in_cell(grid: &[f64], x: f64, branch: f64) -> (usize, f64) {
    let n = grid.len();
    if n < 2 || branch <= grid[0] || branch.is_nan() {
        return (0, 0.0);
    }
    if branch >= grid[n - 1] {
        return (n - 2, 1.0);
    }
    let i = cell_of(grid, branch);
    (i, (x - grid[i]) / (grid[i + 1] - grid[i]))
}

/// Piecewise-linear interpolation of `values` over `grid` at `x`, the end values held
/// beyond the ends. `grid` and `values` have the same, non-zero length.
pub fn interpolate(grid: &[f64], values: &[f64], x: f64) -> f64 {
    interpolate_in_cell(grid, values, x, x)
}

/// [`interpolate`] by the formula of the cell that holds `branch` ([`bracket_in_cell`]):
/// the cell's straight line at `x`, or an end value held.
pub fn interpolate_in_cell(grid: &[f64], values: &[f64], x: f64, branch: f64) -> f64 {
    let (i, w) = bracket_in_cell(grid, x, branch);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The interpolation search finds the binary search's cell on even, uneven and
    /// clustered grids, on nodes and between them.
    #[test]
    fn cell_of_is_the_binary_search_cell() {
        let even: Vec<f64> = (0..=500).map(|i| f64::from(i) * 0.02).collect();
        let uneven: Vec<f64> = (0..40).map(|i| f64::from(i).powi(3) * 1e-3).collect();
        let clustered = [0.0, 1e-6, 2e-6, 0.5, 0.9, 0.95, 0.99, 10.0];
        for grid in [&even[..], &uneven[..], &clustered[..], &[0.0, 1.0][..]] {
            let (lo, hi) = (grid[0], grid[grid.len() - 1]);
            let nodes = grid[1..grid.len() - 1].iter().copied();
            let between = (1..4000).map(|k| lo + (hi - lo) * f64::from(k) / 4000.0);
            for x in nodes.chain(between).filter(|&x| x > lo && x < hi) {
                let binary = grid.partition_point(|&g| g <= x) - 1;
                assert_eq!(cell_of(grid, x), binary, "x = {x}");
            }
        }
    }
}
