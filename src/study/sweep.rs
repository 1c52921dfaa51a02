//! Sweeps: the values of an axis (a list, or a range with units) and the cartesian product
//! of the axes, member by member.

use crate::scenario::overrides::{FieldPath, Override};
use crate::scenario::raw::study::Scalar;
use crate::units::{self, significant};

/// Most values one range may give.
pub const MAX_RANGE_VALUES: usize = 10_000_000;

/// Most members one study may have.
pub const MAX_MEMBERS: usize = 100_000_000;

/// One checked axis: the fields set together and their values.
#[derive(Debug, Clone)]
pub struct Axis {
    /// Column name in `study.csv`.
    pub name: String,
    pub paths: Vec<FieldPath>,
    pub values: Vec<Scalar>,
}

/// A number with a unit, split: `20 deg` -> (20, "deg", SI factor, dimension).
pub struct Written {
    pub number: f64,
    pub unit: String,
    pub factor: f64,
    pub dimension: units::Dimension,
}

/// Split `text` into its number and unit (a bare number is dimensionless).
pub fn written(text: &str) -> Result<Written, String> {
    let (number, unit) = units::split_value(text)?;
    let u = if unit.is_empty() {
        units::Unit {
            factor: 1.0,
            dimension: units::Dimension::default(),
        }
    } else {
        units::parse_unit(unit)?
    };
    Ok(Written {
        number,
        unit: unit.to_string(),
        factor: u.factor,
        dimension: u.dimension,
    })
}

/// A number in `unit` as a scalar value (`35 deg`, or `1e-8` without a unit).
pub fn with_unit(number: f64, unit: &str) -> Scalar {
    let shown = if unit.is_empty() {
        number.to_string()
    } else {
        format!("{number} {unit}")
    };
    if unit.is_empty() {
        Scalar {
            yaml: shown.clone(),
            shown,
        }
    } else {
        Scalar::text(&shown)
    }
}

/// The values of `<start>..<end> step <step>`, each in the unit of `start`; the end is
/// included when the steps reach it (to 1e-9 of a step).
pub fn range_values(text: &str) -> Result<Vec<Scalar>, String> {
    let shape = || {
        format!(
            "'{}' is not a range: write `<start>..<end> step <step>` with units, e.g. \
             `10 deg..80 deg step 1 deg`",
            crate::text::bounded(&crate::text::escape_controls(text), 80)
        )
    };
    let (start, rest) = text.split_once("..").ok_or_else(shape)?;
    let (end, step) = rest.split_once(" step ").ok_or_else(shape)?;
    let (start, end, step) = (
        written(start.trim())?,
        written(end.trim())?,
        written(step.trim())?,
    );
    for (w, what) in [(&end, "end"), (&step, "step")] {
        if w.dimension != start.dimension {
            return Err(format!(
                "the range's {what} '{} {}' is not of the start's dimension ('{}')",
                w.number, w.unit, start.unit
            ));
        }
    }
    let to_start = |w: &Written| w.number * w.factor / start.factor;
    let (a, b, h) = (start.number, to_start(&end), to_start(&step));
    if h.is_nan() || h <= 0.0 {
        return Err(format!("the range's step must be positive, got {h}"));
    }
    if b < a {
        return Err(format!("the range ends ({b}) before it starts ({a})"));
    }
    let n = ((b - a) / h + 1e-9).floor();
    if n.is_nan() || n >= MAX_RANGE_VALUES as f64 {
        return Err(format!(
            "the range has more than {MAX_RANGE_VALUES} values: take a larger step"
        ));
    }
    let n = n as usize;
    Ok((0..=n)
        .map(|k| {
            let v = a + k as f64 * h;
            let number: f64 = significant(v, 12).parse().unwrap_or(v);
            with_unit(number, &start.unit)
        })
        .collect())
}

/// The values of a range with units (`0 ft..40000 ft step 2000 ft`) in SI, checked to be of
/// dimension `expected` (the `inspect` options).
pub fn range_si(text: &str, expected: units::Dimension) -> Result<Vec<f64>, String> {
    let values = range_values(text)?;
    if values.len() > 1_000_001 {
        return Err(format!("'{text}' has more than a million points"));
    }
    values
        .iter()
        .map(|v| {
            let w = written(&v.shown)?;
            if w.dimension != expected {
                return Err(format!(
                    "'{text}' is not {}",
                    if expected == units::Dimension::default() {
                        "a plain number".to_string()
                    } else {
                        expected.describe()
                    }
                ));
            }
            Ok(w.number * w.factor)
        })
        .collect()
}

/// The members of the cartesian product of `axes`: member `i`'s value index on each axis
/// (the first axis varying slowest).
pub fn member_indices(axes: &[Axis], i: usize) -> Vec<usize> {
    let mut rest = i;
    let mut out = vec![0; axes.len()];
    for (k, axis) in axes.iter().enumerate().rev() {
        let n = axis.values.len().max(1);
        out[k] = rest % n;
        rest /= n;
    }
    out
}

/// Members in the product, or `None` if more than [`MAX_MEMBERS`].
pub fn member_count(axes: &[Axis]) -> Option<usize> {
    axes.iter()
        .try_fold(1usize, |n, a| n.checked_mul(a.values.len()))
        .filter(|&n| n <= MAX_MEMBERS)
}

/// The overrides of member `i`.
pub fn member_overrides(axes: &[Axis], i: usize) -> Vec<Override> {
    let idx = member_indices(axes, i);
    let mut out = Vec::new();
    for (axis, &k) in axes.iter().zip(&idx) {
        let value = &axis.values[k];
        for path in &axis.paths {
            out.push(Override {
                path: path.clone(),
                value: value.yaml.clone(),
                origin: format!("study member {i} ({} = {})", axis.name, value.shown),
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_with_units() {
        let v = range_values("20 deg..80 deg step 20 deg").expect("range");
        let shown: Vec<&str> = v.iter().map(|s| s.shown.as_str()).collect();
        assert_eq!(shown, ["20 deg", "40 deg", "60 deg", "80 deg"]);
        let v = range_values("0.1 ft..0.3 ft step 0.1 ft").expect("range");
        assert_eq!(v.len(), 3);
        assert_eq!(v[2].shown, "0.3 ft");
        let v = range_values("0 ft..1 ft step 6 in").expect("range");
        assert_eq!(v.len(), 3);
        assert!(range_values("0 ft..1 s step 1 ft").is_err());
        assert!(range_values("1 deg..0 deg step 1 deg").is_err());
        assert!(range_values("0 deg..1 deg step 0 deg").is_err());
        assert!(range_values("0 deg..1e300 deg step 1e-300 deg").is_err());
        assert!(range_values("0 deg to 1 deg").is_err());
    }

    #[test]
    fn product_order_is_first_axis_slowest() {
        let axis = |n: usize| Axis {
            name: "a".into(),
            paths: vec![],
            values: (0..n).map(|k| Scalar::text(&k.to_string())).collect(),
        };
        let axes = [axis(2), axis(3)];
        assert_eq!(member_count(&axes), Some(6));
        assert_eq!(member_indices(&axes, 0), [0, 0]);
        assert_eq!(member_indices(&axes, 1), [0, 1]);
        assert_eq!(member_indices(&axes, 3), [1, 0]);
        assert_eq!(member_indices(&axes, 5), [1, 2]);
    }
}
