//! Physical quantities written with their units, as scenario files carry them.
//!
//! A scenario writes every dimensional number as text, `"35 ft"`, `"262.5 lb/s"`,
//! `"700 in^2"`. This module parses such text into SI values and checks the dimension
//! against what the field expects, so `"52000 lb"` in a thrust field (a mass where a
//! force is needed) is refused with a message that says both.
//!
//! Conversion factors are exact where the definition is exact (NIST SP 811, 2008 edition,
//! Appendix B): ft = 0.3048 m, in = 0.0254 m, mi = 1609.344 m, lb = 0.45359237 kg,
//! lbf = lb x 9.80665 m/s^2 = 4.4482216152605 N, psi = lbf/in^2, slug = lbf s^2/ft.
//! Angles are a dimension of their own here, so that `"60 deg"` cannot fill a length.

use schemars::JsonSchema;
use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::marker::PhantomData;

/// Exponents of length, mass, time and angle.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct Dimension {
    pub length: i8,
    pub mass: i8,
    pub time: i8,
    pub angle: i8,
}

impl Dimension {
    pub const fn new(length: i8, mass: i8, time: i8, angle: i8) -> Self {
        Dimension {
            length,
            mass,
            time,
            angle,
        }
    }
    /// self x other^power, or `None` if an exponent leaves +/-`MAX_EXPONENT`.
    fn mul(self, other: Dimension, power: i32) -> Option<Dimension> {
        let term = |a: i8, b: i8| {
            let e = i32::from(a) + i32::from(b) * power;
            (e.abs() <= MAX_EXPONENT).then_some(e as i8)
        };
        Some(Dimension {
            length: term(self.length, other.length)?,
            mass: term(self.mass, other.mass)?,
            time: term(self.time, other.time)?,
            angle: term(self.angle, other.angle)?,
        })
    }
    /// The kind's name for a dimension ("a force"), or the exponents if none fits.
    pub fn describe(self) -> String {
        kind_info(self)
            .map(|k| k.description.to_string())
            .unwrap_or_else(|| {
                format!(
                    "a quantity of dimension L^{} M^{} T^{} angle^{}",
                    self.length, self.mass, self.time, self.angle
                )
            })
    }
}

/// Largest power a unit symbol may carry, and largest exponent of a dimension: far beyond any
/// physical unit (m^3/s^2 is the most a scenario needs), and small enough for exact f64 factors.
const MAX_POWER: i32 = 9;
const MAX_EXPONENT: i32 = 12;

/// The pound (avoirdupois), kg (exact, NIST SP 811).
pub const LB_KG: f64 = 0.453_592_37;
/// The international foot, m (exact, NIST SP 811).
pub const FT_M: f64 = 0.3048;
const IN_M: f64 = 0.0254;
/// Standard gravity, m/s^2 (exact, CGPM 1901); defines lbf from lb.
pub const STANDARD_GRAVITY: f64 = 9.806_65;
/// The pound-force, N (lb x standard gravity).
pub const LBF_N: f64 = LB_KG * STANDARD_GRAVITY;

const L: Dimension = Dimension::new(1, 0, 0, 0);
const M: Dimension = Dimension::new(0, 1, 0, 0);
const T: Dimension = Dimension::new(0, 0, 1, 0);
const A: Dimension = Dimension::new(0, 0, 0, 1);
const NONE: Dimension = Dimension::new(0, 0, 0, 0);
const FORCE: Dimension = Dimension::new(1, 1, -2, 0);
const PRESSURE: Dimension = Dimension::new(-1, 1, -2, 0);

/// The unit symbols accepted, with their SI factor and dimension.
pub const UNITS: &[(&str, f64, Dimension)] = &[
    ("m", 1.0, L),
    ("km", 1000.0, L),
    ("ft", FT_M, L),
    ("in", IN_M, L),
    ("mi", 1609.344, L),
    ("nmi", 1852.0, L),
    ("s", 1.0, T),
    ("min", 60.0, T),
    ("h", 3600.0, T),
    ("kg", 1.0, M),
    ("g", 1e-3, M),
    ("t", 1000.0, M),
    ("lb", LB_KG, M),
    ("slug", LBF_N / FT_M, M),
    ("N", 1.0, FORCE),
    ("kN", 1000.0, FORCE),
    ("MN", 1e6, FORCE),
    ("lbf", LBF_N, FORCE),
    ("kgf", STANDARD_GRAVITY, FORCE),
    ("Pa", 1.0, PRESSURE),
    ("kPa", 1000.0, PRESSURE),
    ("MPa", 1e6, PRESSURE),
    ("bar", 1e5, PRESSURE),
    ("psi", LBF_N / (IN_M * IN_M), PRESSURE),
    ("atm", 101_325.0, PRESSURE),
    ("deg", std::f64::consts::PI / 180.0, A),
    ("rad", 1.0, A),
    ("%", 0.01, NONE),
];

/// A parsed unit expression such as `lbf/ft^2`: its SI factor and dimension.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub factor: f64,
    pub dimension: Dimension,
}

/// Parse a unit expression: symbols from [`UNITS`] joined by `*`, `/` or a space, each with
/// an optional integer power `^n`. `/` divides by the one symbol that follows it
/// (`ft/s^2` = ft s^-2, `lbf/ft^2` = lbf ft^-2).
pub fn parse_unit(text: &str) -> Result<Unit, String> {
    let mut unit = Unit {
        factor: 1.0,
        dimension: NONE,
    };
    let mut divide = false;
    let mut any = false;
    let spaced = text.replace('/', " / ").replace('*', " ");
    for token in spaced.split_whitespace() {
        if token == "/" {
            if divide || !any {
                return Err(format!("misplaced '/' in unit '{text}'"));
            }
            divide = true;
            continue;
        }
        let (symbol, power) = match token.split_once('^') {
            Some((s, p)) => (
                s,
                p.parse::<i32>()
                    .map_err(|_| format!("bad power '^{p}' in unit '{text}'"))?,
            ),
            None => (token, 1),
        };
        let Some(&(_, factor, dimension)) = UNITS.iter().find(|u| u.0 == symbol) else {
            return Err(format!(
                "unknown unit '{symbol}'{} (known units: {})",
                did_you_mean(symbol),
                UNITS.iter().map(|u| u.0).collect::<Vec<_>>().join(", ")
            ));
        };
        if !(-MAX_POWER..=MAX_POWER).contains(&power) {
            return Err(format!(
                "power '^{power}' in unit '{text}' is out of range (-{MAX_POWER} to {MAX_POWER})"
            ));
        }
        let power = if divide { -power } else { power };
        unit.factor *= factor.powi(power);
        unit.dimension = unit
            .dimension
            .mul(dimension, power)
            .ok_or_else(|| format!("unit '{text}' has powers beyond any physical quantity"))?;
        divide = false;
        any = true;
    }
    if divide {
        return Err(format!("unit '{text}' ends with '/'"));
    }
    if !any {
        return Err("no unit".to_string());
    }
    Ok(unit)
}

/// A suggestion for an unknown unit symbol: `m2` is `m^2` (a power without `^`), else the
/// known symbols one edit away (`lbs` -> `lb` or `lbf`); empty when there is none.
fn did_you_mean(symbol: &str) -> String {
    let digits = symbol.trim_start_matches(|c: char| !c.is_ascii_digit());
    let stem = &symbol[..symbol.len() - digits.len()];
    if !digits.is_empty()
        && digits.chars().all(|c| c.is_ascii_digit())
        && UNITS.iter().any(|u| u.0 == stem)
    {
        return format!("; did you mean '{stem}^{digits}'?");
    }
    let near = UNITS
        .iter()
        .map(|u| u.0)
        .filter(|u| crate::text::edit_distance(u, symbol) == 1 && symbol.len() > 1)
        .collect::<Vec<_>>();
    match near.as_slice() {
        [] => String::new(),
        some => format!("; did you mean '{}'?", some.join("' or '")),
    }
}

/// Split `"35 ft"` into its finite number and unit text.
pub fn split_value(text: &str) -> Result<(f64, &str), String> {
    let text = text.trim();
    let end = text
        .find(|c: char| c.is_whitespace() || c == '%')
        .unwrap_or(text.len());
    let (number, unit) = text.split_at(end);
    let value: f64 = number.parse().map_err(|_| {
        let digits = number
            .find(|c: char| c.is_alphabetic() && c != 'e' && c != 'E')
            .filter(|&k| k > 0 && number[..k].parse::<f64>().is_ok());
        match digits {
            Some(k) => format!(
                "'{text}': put a space between the number and its unit: '{} {}'",
                &number[..k],
                &number[k..]
            ),
            None => format!("'{text}' does not start with a number"),
        }
    })?;
    if !value.is_finite() {
        return Err(format!("'{number}' is not a finite number"));
    }
    Ok((value, unit.trim()))
}

/// Parse `"35 ft"` as a quantity of dimension `expected`: (SI value, unit text, SI factor of
/// the unit). A bare number is accepted only for a dimensionless quantity.
pub fn parse_dimensioned(text: &str, expected: Dimension) -> Result<(f64, String, f64), String> {
    let (value, unit_text) = split_value(text)?;
    if unit_text.is_empty() {
        if expected == NONE {
            return Ok((value, String::new(), 1.0));
        }
        return Err(format!(
            "'{}' has no unit: expected {}, e.g. '{}'",
            text.trim(),
            expected.describe(),
            example(expected)
        ));
    }
    let unit = parse_unit(unit_text)?;
    if unit.dimension != expected {
        // `g` is the gram: an acceleration written in g's (or g0) is read as a mass.
        let gram = unit_text.split(['/', '*', ' ']).any(|u| u == "g")
            && expected == Dimension::new(1, 0, -2, 0);
        let hint = if gram {
            " ('g' is the gram; write the acceleration in m/s^2 or ft/s^2: 1 g0 = 9.80665 m/s^2)"
        } else {
            ""
        };
        return Err(format!(
            "'{}' is {}, expected {}, e.g. '{}'{hint}",
            text.trim(),
            unit.dimension.describe(),
            expected.describe(),
            example(expected)
        ));
    }
    let si = value * unit.factor;
    if !si.is_finite() || !unit.factor.is_finite() || unit.factor == 0.0 {
        return Err(format!(
            "'{}' is beyond the largest number wingrange can hold (about 1.8e308) once converted to SI units ({})",
            text.trim(),
            si_text(expected)
        ));
    }
    if expected == A && si.abs() > FULL_TURN_RAD {
        return Err(format!(
            "'{}' is more than a full turn (360 deg); no angle of a scenario can be",
            text.trim()
        ));
    }
    Ok((si, unit_text.to_string(), unit.factor))
}

/// One full turn, rad, with room for the rounding of `360 deg`.
const FULL_TURN_RAD: f64 = 2.0 * std::f64::consts::PI * (1.0 + 1e-12);

/// The SI unit of `dimension` for messages (`m`, `N s`), or "SI" for a ratio.
fn si_text(dimension: Dimension) -> &'static str {
    match si_unit(dimension) {
        "" => "a plain number",
        unit => unit,
    }
}

/// `sum` of SI parts that are each finite, or a message naming `what` when the sum is not
/// (`1e308 kg` of payload and of structure are each finite, their sum is not).
pub fn finite_sum(what: &str, parts: &[f64]) -> Result<f64, String> {
    let sum: f64 = parts.iter().sum();
    if sum.is_finite() {
        Ok(sum)
    } else {
        Err(format!(
            "{what}, {}, is beyond the largest number wingrange can hold (about 1.8e308)",
            parts
                .iter()
                .map(|&p| significant(p, 6))
                .collect::<Vec<_>>()
                .join(" + ")
        ))
    }
}

/// The physical range of an angle field, deg (both ends included unless marked open).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngleRange {
    pub min_deg: f64,
    pub max_deg: f64,
    /// Whether `min_deg` itself is refused (a half angle of 0 is no cone).
    pub open_min: bool,
    /// Whether `max_deg` itself is refused (a sweep of 90 deg is no wing).
    pub open_max: bool,
    /// What the angle is, for the message ("a wing's alpha_max").
    pub what: &'static str,
}

/// `alpha_max` of a wing: above 0, at most 90 deg.
pub const ALPHA_MAX_RANGE: AngleRange = AngleRange {
    min_deg: 0.0,
    max_deg: 90.0,
    open_min: true,
    open_max: false,
    what: "a wing's alpha_max",
};
/// An incidence (`constant_incidence`, a lift table's `alpha`): -90 to 90 deg.
pub const INCIDENCE_RANGE: AngleRange = AngleRange {
    min_deg: -90.0,
    max_deg: 90.0,
    open_min: false,
    open_max: false,
    what: "an incidence",
};
/// A leading-edge sweep: -90 to 90 deg, both ends refused.
pub const SWEEP_RANGE: AngleRange = AngleRange {
    min_deg: -90.0,
    max_deg: 90.0,
    open_min: true,
    open_max: true,
    what: "a sweep angle",
};
/// A nose cone's half angle: above 0, below 90 deg.
pub const HALF_ANGLE_RANGE: AngleRange = AngleRange {
    min_deg: 0.0,
    max_deg: 90.0,
    open_min: true,
    open_max: true,
    what: "a cone's half angle",
};
/// A roll angle: -180 to 180 deg.
pub const ROLL_RANGE: AngleRange = AngleRange {
    min_deg: -180.0,
    max_deg: 180.0,
    open_min: false,
    open_max: false,
    what: "a roll angle",
};

/// Check the angle `q` against `range`: `Err` with a message saying the range, for the
/// caller to record at the field's place, e.g.
/// `if let Err(m) = units::check_angle(&q.value, units::SWEEP_RANGE) { c.error(Some(q.referenced), path, m) }`.
pub fn check_angle(q: &Quantity<Angle>, range: AngleRange) -> Result<(), String> {
    let deg = q.si.to_degrees();
    let below = if range.open_min {
        deg <= range.min_deg
    } else {
        deg < range.min_deg
    };
    let above = if range.open_max {
        deg >= range.max_deg
    } else {
        deg > range.max_deg
    };
    if deg.is_finite() && !below && !above {
        return Ok(());
    }
    let bracket = |open: bool, closed: char, opened: char| if open { opened } else { closed };
    let written = q.to_string();
    let in_degrees = format!("{} deg", significant(deg, 6));
    let value = if written == in_degrees {
        written
    } else {
        format!("{written} is {in_degrees}")
    };
    Err(format!(
        "{value}; {} must be in {}{}, {}{} deg",
        range.what,
        bracket(range.open_min, '[', '('),
        significant(range.min_deg, 6),
        significant(range.max_deg, 6),
        bracket(range.open_max, ']', ')'),
    ))
}

/// A marker type naming the dimension a field expects.
pub trait Kind {
    const DIMENSION: Dimension;
}

/// What the messages and the schema say of a kind: its dimension, how it is described, an
/// example written with units, and the SI unit its values print in.
struct KindInfo {
    dimension: Dimension,
    description: &'static str,
    example: &'static str,
    si_unit: &'static str,
}

/// The one table of quantity kinds: each becomes a marker type (`Length`, ...) and a row of
/// [`KINDS`], from which [`Dimension::describe`], the examples and [`si_unit`] read.
macro_rules! kinds {
    ($($name:ident = $dim:expr, $description:literal, $example:literal, $si:literal;)*) => {
        $(
            #[doc = concat!("Quantity kind marker: ", $description, " (", $si, "), e.g. `", $example, "`.")]
            #[derive(Clone, Copy, Debug, PartialEq)]
            pub struct $name;
            impl Kind for $name {
                const DIMENSION: Dimension = $dim;
            }
        )*
        /// The quantity kinds a scenario field can expect.
        const KINDS: &[KindInfo] = &[$(KindInfo {
            dimension: $dim,
            description: $description,
            example: $example,
            si_unit: $si,
        }),*];
    };
}

kinds! {
    Length = L, "a length", "35 ft", "m";
    Time = T, "a time", "40 s", "s";
    Mass = M, "a mass", "10500 lb", "kg";
    Force = FORCE, "a force", "52000 lbf", "N";
    Pressure = PRESSURE, "a pressure", "6.3 psi", "Pa";
    Angle = A, "an angle", "60 deg", "rad";
    Area = Dimension::new(2, 0, 0, 0), "an area", "700 in^2", "m^2";
    Velocity = Dimension::new(1, 0, -1, 0), "a velocity", "6440 ft/s", "m/s";
    AngularRate = Dimension::new(0, 0, -1, 1), "an angular rate", "2 deg/s", "rad/s";
    Acceleration = Dimension::new(1, 0, -2, 0), "an acceleration", "32.174 ft/s^2", "m/s^2";
    MassFlowRate = Dimension::new(0, 1, -1, 0), "a mass flow rate", "262.5 lb/s", "kg/s";
    Density = Dimension::new(-3, 1, 0, 0), "a density", "1.225 kg/m^3", "kg/m^3";
    GravitationalParameter = Dimension::new(3, 0, -2, 0), "a gravitational parameter",
        "3.986004418e14 m^3/s^2", "m^3/s^2";
    Impulse = Dimension::new(1, 1, -1, 0), "an impulse", "2.1e6 lbf s", "N s";
    Ratio = NONE, "a dimensionless number", "0.7", "";
}

/// The row of [`KINDS`] of `dimension`, if it is a kind.
fn kind_info(dimension: Dimension) -> Option<&'static KindInfo> {
    KINDS.iter().find(|k| k.dimension == dimension)
}

/// A number with a unit, parsed from scenario text and held in SI.
#[derive(Clone, Debug, PartialEq)]
pub struct Quantity<K> {
    /// The value in SI units (m, kg, s, N, Pa, rad and their products).
    pub si: f64,
    /// The unit as written, e.g. `ft`, kept to print results in the user's unit.
    pub unit: String,
    /// SI value of one `unit`.
    pub factor: f64,
    kind: PhantomData<K>,
}

impl<K: Kind> Quantity<K> {
    /// Parse `"35 ft"`, checking the dimension is `K`'s.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (si, unit, factor) = parse_dimensioned(text, K::DIMENSION)?;
        Ok(Quantity {
            si,
            unit,
            factor,
            kind: PhantomData,
        })
    }

    /// A quantity given directly in SI (printed in SI units).
    pub fn from_si(si: f64) -> Self {
        Quantity {
            si,
            unit: si_unit(K::DIMENSION).to_string(),
            factor: 1.0,
            kind: PhantomData,
        }
    }

    /// The value in the unit it was written in.
    pub fn in_own_unit(&self) -> f64 {
        self.si / self.factor
    }
}

/// The SI unit text used to print a dimension (empty for a ratio or an unnamed dimension).
pub fn si_unit(dimension: Dimension) -> &'static str {
    kind_info(dimension).map_or("", |k| k.si_unit)
}

fn example(dimension: Dimension) -> &'static str {
    kind_info(dimension).map_or("1 m", |k| k.example)
}

impl<K: Kind> fmt::Display for Quantity<K> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.in_own_unit(), self.unit)
    }
}

impl<'de, K: Kind> Deserialize<'de> for Quantity<K> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct QuantityVisitor<K>(PhantomData<K>);
        impl<K: Kind> Visitor<'_> for QuantityVisitor<K> {
            type Value = Quantity<K>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(
                    f,
                    "{} with its unit, e.g. '{}'",
                    K::DIMENSION.describe(),
                    example(K::DIMENSION)
                )
            }
            fn visit_str<E: de::Error>(self, text: &str) -> Result<Self::Value, E> {
                Quantity::parse(text).map_err(E::custom)
            }
            fn visit_f64<E: de::Error>(self, value: f64) -> Result<Self::Value, E> {
                Quantity::parse(&readable(value)).map_err(E::custom)
            }
            fn visit_i64<E: de::Error>(self, value: i64) -> Result<Self::Value, E> {
                Quantity::parse(&value.to_string()).map_err(E::custom)
            }
            fn visit_u64<E: de::Error>(self, value: u64) -> Result<Self::Value, E> {
                Quantity::parse(&value.to_string()).map_err(E::custom)
            }
        }
        deserializer.deserialize_any(QuantityVisitor(PhantomData))
    }
}

impl<K: Kind> Serialize for Quantity<K> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<K: Kind> JsonSchema for Quantity<K> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        let name = K::DIMENSION.describe();
        let name = name.trim_start_matches("a ").trim_start_matches("an ");
        let mut camel = String::from("Quantity_");
        camel.push_str(&name.replace(' ', "_"));
        camel.into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let units: Vec<&str> = UNITS.iter().filter(|u| u.2 != NONE).map(|u| u.0).collect();
        schemars::json_schema!({
            "type": "string",
            "pattern": r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(\s+\S.*|\s*%)\s*$",
            "description": format!(
                "{} written as '<number> <unit>', e.g. '{}'. Unit symbols: {}; combine with '/', '*' or a space and powers '^n'.",
                K::DIMENSION.describe(), example(K::DIMENSION), units.join(", ")
            ),
            "examples": [example(K::DIMENSION)]
        })
    }
}

/// `v` exactly (shortest round-trip digits), in exponent form when plain decimals would be long:
/// `1e300`, not a 301-digit integer.
pub fn readable(v: f64) -> String {
    let magnitude = v.abs();
    if v.is_finite() && magnitude != 0.0 && !(1e-5..1e16).contains(&magnitude) {
        format!("{v:e}")
    } else {
        v.to_string()
    }
}

/// `v` to `digits` significant digits for display: plain decimals between 1e-4 and 1e10,
/// exponent form outside, trailing zeros dropped.
pub fn significant(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return "n/a".into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let digits = digits.max(1);
    let magnitude = v.abs().log10().floor() as i32;
    let trim = |text: String| -> String {
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        }
    };
    if !(-4..=9).contains(&magnitude) {
        let text = format!("{:.*e}", digits - 1, v);
        return match text.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim(mantissa.to_string())),
            None => text,
        };
    }
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    trim(format!("{v:.decimals$}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn si<K: Kind>(text: &str) -> f64 {
        match Quantity::<K>::parse(text) {
            Ok(q) => q.si,
            Err(e) => panic!("{text}: {e}"),
        }
    }

    #[test]
    fn metric_units_users_write() {
        assert_eq!(si::<Pressure>("1 bar"), 1e5);
        assert_eq!(si::<Pressure>("2 MPa"), 2e6);
        assert_eq!(si::<Force>("0.27 MN"), 270_000.0);
        assert_eq!(si::<Mass>("12.8 t"), 12_800.0);
        let m2 = Quantity::<Area>::parse("0.5 m2").err().unwrap_or_default();
        assert!(m2.contains("did you mean 'm^2'?"), "{m2}");
        let lbs = Quantity::<Mass>::parse("5 lbs").err().unwrap_or_default();
        assert!(lbs.contains("did you mean 'lb' or 'lbf'?"), "{lbs}");
        let gram = Quantity::<Acceleration>::parse("1 g")
            .err()
            .unwrap_or_default();
        assert!(gram.contains("'g' is the gram"), "{gram}");
        let mass = Quantity::<Mass>::parse("1 g");
        assert!(mass.is_ok());
    }

    #[test]
    fn exact_imperial_factors() {
        assert_eq!(si::<Length>("35 ft"), 35.0 * 0.3048);
        assert_eq!(si::<Force>("1 lbf"), 4.448_221_615_260_5);
        assert!((si::<Force>("52000 lbf") - 231_307.524_0).abs() < 1e-3);
        assert!((si::<Pressure>("1 psi") - 6_894.757_293_168).abs() < 1e-8);
        assert!((si::<Mass>("1 slug") - 14.593_902_937_206).abs() < 1e-9);
        assert_eq!(si::<Length>("1.5e5 m"), 1.5e5);
        assert_eq!(si::<Length>("3 mi"), 3.0 * 1609.344);
    }

    #[test]
    fn compound_units() {
        assert!((si::<MassFlowRate>("262.5 lb/s") - 262.5 * LB_KG).abs() < 1e-12);
        assert!((si::<Area>("700 in^2") - 700.0 * IN_M * IN_M).abs() < 1e-15);
        assert!((si::<Acceleration>("32.174 ft/s^2") - 9.806_635_2).abs() < 1e-9);
        assert!((si::<Pressure>("2116.2 lbf/ft^2") - 101_323.6).abs() < 1.0);
        assert!((si::<Density>("0.0023769 slug/ft^3") - 1.225).abs() < 1e-4);
        assert_eq!(si::<Time>("2 min"), 120.0);
        assert!((si::<Angle>("60 deg") - std::f64::consts::FRAC_PI_3).abs() < 1e-15);
        assert!((si::<Impulse>("1 lbf s") - LBF_N).abs() < 1e-12);
        assert!((si::<GravitationalParameter>("3.986e14 m^3/s^2") - 3.986e14).abs() < 1.0);
        assert_eq!(si::<Ratio>("9 %"), 0.09);
        assert_eq!(si::<Ratio>("0.7"), 0.7);
    }

    #[test]
    fn missing_unit_is_an_error() {
        let e = Quantity::<Length>::parse("35").unwrap_err();
        assert!(
            e.contains("has no unit") && e.contains("expected a length"),
            "{e}"
        );
    }

    #[test]
    fn wrong_kind_names_both() {
        let e = Quantity::<Force>::parse("52000 lb").unwrap_err();
        assert!(e.contains("is a mass, expected a force"), "{e}");
        let e = Quantity::<Length>::parse("60 deg").unwrap_err();
        assert!(e.contains("is an angle"), "{e}");
    }

    #[test]
    fn malformed_text_is_refused() {
        for bad in [
            "ft",
            "",
            "1e999 m",
            "NaN m",
            "inf ft",
            "3 furlong",
            "3 m/",
            "3 /m",
            "2 m^x",
        ] {
            assert!(Quantity::<Length>::parse(bad).is_err(), "{bad} accepted");
        }
    }

    #[test]
    fn quantities_beyond_f64_after_conversion_are_refused() {
        assert!(Quantity::<Time>::parse("1e306 h").is_err());
        assert!(Quantity::<Time>::parse("1e300 h").is_ok());
        let e = Quantity::<Length>::parse("1e308 mi").unwrap_err();
        assert!(e.contains("once converted to SI units (m)"), "{e}");
        assert!(Quantity::<Force>::parse("1e307 kN").is_err());
    }

    #[test]
    fn angles_beyond_a_full_turn_are_refused_and_ranges_checked() {
        assert!(Quantity::<Angle>::parse("360 deg").is_ok());
        assert!(Quantity::<Angle>::parse("-3600 deg").is_err());
        assert!(Quantity::<Angle>::parse("370 deg").is_err());
        let angle = |t: &str| Quantity::<Angle>::parse(t).unwrap();
        assert!(check_angle(&angle("12 deg"), ALPHA_MAX_RANGE).is_ok());
        assert!(check_angle(&angle("90 deg"), ALPHA_MAX_RANGE).is_ok());
        assert!(check_angle(&angle("0 deg"), ALPHA_MAX_RANGE).is_err());
        let e = check_angle(&angle("100 deg"), SWEEP_RANGE).unwrap_err();
        assert_eq!(e, "100 deg; a sweep angle must be in (-90, 90) deg");
        assert!(check_angle(&angle("-10 deg"), HALF_ANGLE_RANGE).is_err());
        assert!(check_angle(&angle("-0.2 rad"), INCIDENCE_RANGE).is_ok());
    }

    #[test]
    fn sums_that_overflow_are_refused() {
        assert_eq!(finite_sum("the launch mass", &[1.0, 2.0]), Ok(3.0));
        let e = finite_sum("the launch mass", &[1e308, 1e308]).unwrap_err();
        assert!(e.starts_with("the launch mass, 1e308 + 1e308, is"), "{e}");
    }

    #[test]
    fn readable_numbers_use_exponents_when_long() {
        assert_eq!(readable(1e300), "1e300");
        assert_eq!(readable(35.5), "35.5");
        assert_eq!(readable(1e-7), "1e-7");
        assert_eq!(readable(0.0), "0");
        assert_eq!(readable(123456.0), "123456");
    }

    #[test]
    fn significant_digits_for_display() {
        assert_eq!(significant(1413.2, 4), "1413");
        assert_eq!(significant(0.05, 6), "0.05");
        assert_eq!(significant(1.0e-7, 6), "1e-7");
        assert_eq!(significant(-1.503e-9, 4), "-1.503e-9");
        assert_eq!(significant(748_801.504, 9), "748801.504");
    }

    #[test]
    fn keeps_the_written_unit_for_printing() {
        let q = Quantity::<Length>::parse("766000 ft").unwrap();
        assert_eq!(q.unit, "ft");
        assert!((q.in_own_unit() - 766_000.0).abs() < 1e-6);
    }
}
