//! The `study:` block as written: serde structures that mirror the YAML (the scenario
//! file's `study` key, [`crate::scenario::raw::ScenarioFile::study`]).

use schemars::JsonSchema;
use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde_saphyr::Spanned;
use std::fmt;

/// Runs of the scenario with fields varied by path: a sweep (the cartesian product of its
/// axes) and, optionally, an optimisation for each sweep member.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// Names the report folder `reports/<name>/`; default the scenario's name.
    #[schemars(with = "Option<String>")]
    pub name: Option<Spanned<String>>,
    /// Axes of the sweep; members are their cartesian product, the first axis varying
    /// slowest. Absent: one member, the scenario as written.
    #[serde(default)]
    pub sweep: Vec<AxisFile>,
    /// Results reported for each member, `<quantity>@<event, max, min or end>` with an
    /// optional unit in brackets: `range@impact [mi]`, `altitude@max [ft]`. Default:
    /// range@impact, altitude@max, velocity@burnout, mach@burnout. The scenario's `expect`
    /// checks are reported too.
    #[serde(default)]
    #[schemars(with = "Vec<String>")]
    pub results: Vec<Spanned<String>>,
    /// Maximise or minimise one result over fields within bounds, for each sweep member.
    pub optimize: Option<OptimizeFile>,
    /// Elasticities of results to fields at the base scenario, by central differences.
    pub sensitivity: Option<SensitivityFile>,
    /// Samples of the scenario with fields dispersed at random (instead of a sweep).
    pub monte_carlo: Option<MonteCarloFile>,
    /// Checks on the study's results (the optimum, a member's result, the best over the
    /// members, a Monte Carlo statistic, an elasticity), with the verdicts of `expect`.
    #[serde(default)]
    pub expect: Vec<ExpectFile>,
}

/// A check on a study's result: give one of `result`, `optimum` and `elasticity`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExpectFile {
    #[schemars(with = "String")]
    pub id: Spanned<String>,
    /// One of the study's `results` (`range@impact [ft]`; at the optimum when optimising).
    #[schemars(with = "Option<String>")]
    pub result: Option<Spanned<String>>,
    /// The optimiser's value of a field it varies, by its name (`theta`).
    #[schemars(with = "Option<String>")]
    pub optimum: Option<Spanned<String>>,
    /// An elasticity of the `sensitivity:` block.
    pub elasticity: Option<ElasticityFile>,
    /// The member whose value is read, by the values of the varied axes
    /// (`{ configuration: config-a, theta: 40 deg }`); a file value may be named by its stem.
    #[serde(default)]
    #[schemars(with = "std::collections::BTreeMap<String, String>")]
    pub member: std::collections::BTreeMap<String, Spanned<Scalar>>,
    /// The largest or smallest value over the members (those `member` selects).
    pub best: Option<Best>,
    /// A Monte Carlo's statistic of the result over the samples.
    pub statistic: Option<Statistic>,
    /// Reference value with its unit, as for a scenario's `expect`.
    #[schemars(with = "String")]
    pub reference: Spanned<String>,
    /// `<p> %` of the reference, or absolute with a unit.
    #[schemars(with = "String")]
    pub tolerance: Spanned<String>,
    /// Where the reference comes from (a thesis figure, a closed form).
    pub source: String,
    pub erratum: Option<String>,
    pub note: Option<String>,
}

/// An elasticity (dR/R)/(dp/p): `result` R and `field` p by their names in `sensitivity`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ElasticityFile {
    #[schemars(with = "String")]
    pub result: Spanned<String>,
    #[schemars(with = "String")]
    pub field: Spanned<String>,
}

/// Which end of the members' values a check reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Best {
    Max,
    Min,
}

/// A statistic of a Monte Carlo's result (`monte_carlo.csv`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Statistic {
    Mean,
    Std,
    P5,
    P50,
    P95,
}

impl Statistic {
    /// The column of `monte_carlo.csv`.
    pub fn column(self) -> &'static str {
        match self {
            Statistic::Mean => "mean",
            Statistic::Std => "std",
            Statistic::P5 => "p5",
            Statistic::P50 => "p50",
            Statistic::P95 => "p95",
        }
    }
}

/// Monte Carlo: `samples` members, each with its fields drawn from their dispersions.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MonteCarloFile {
    /// Number of samples N (members).
    pub samples: u64,
    /// Seed of the random numbers: sample i's numbers derive from it and i alone.
    pub seed: u64,
    pub dispersions: Vec<DispersionFile>,
}

/// One dispersed field: give one of `normal`, `uniform`, `truncated_normal`. Widths are
/// a percentage of the file's value (`1 %`) or a quantity of the field's dimension
/// (`0.5 deg`).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DispersionFile {
    #[schemars(with = "OneOrMany")]
    pub set: Spanned<OneOrMany>,
    pub name: Option<String>,
    /// Standard deviation of a normal about the file's value.
    #[schemars(with = "Option<String>")]
    pub normal: Option<Spanned<Scalar>>,
    /// Half width of a uniform about the file's value.
    #[schemars(with = "Option<String>")]
    pub uniform: Option<Spanned<Scalar>>,
    /// A normal truncated at `limit` standard deviations.
    pub truncated_normal: Option<TruncatedFile>,
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TruncatedFile {
    #[schemars(with = "String")]
    pub sigma: Spanned<Scalar>,
    /// Truncation, in standard deviations (at least 0.5).
    pub limit: f64,
}

/// Elasticities (dR/R)/(dp/p) at the base scenario, ranked (`sensitivity.csv`).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SensitivityFile {
    /// Results R, as in `results`; default the study's results.
    #[serde(default)]
    #[schemars(with = "Vec<String>")]
    pub results: Vec<Spanned<String>>,
    /// Fields p, each a number with a unit written in the file (or a file it includes).
    pub fields: Vec<SensitivityFieldFile>,
    /// Relative step h of the central differences (also taken at h/2); default 0.01.
    pub step: Option<f64>,
}

/// A field perturbed by a sensitivity.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SensitivityFieldFile {
    /// A path, or paths set together (their value is the first path's).
    #[schemars(with = "OneOrMany")]
    pub set: Spanned<OneOrMany>,
    pub name: Option<String>,
}

/// One axis of a sweep: fields set together to each of the values.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AxisFile {
    /// A field path (`vehicle.wing.area`) or a list of them, all set to the same value
    /// (`[phases[1].turn_to, phases[1].guidance.constant_flight_path_angle]`).
    #[schemars(with = "OneOrMany")]
    pub set: Spanned<OneOrMany>,
    /// Column name in `study.csv`; default the first path.
    pub name: Option<String>,
    /// A list of values (YAML, with units: `[20 deg, 40 deg]`, file names) or a range
    /// `"<start>..<end> step <step>"` with units (`10 deg..80 deg step 1 deg`).
    #[schemars(with = "ValuesSchema")]
    pub values: Spanned<Values>,
}

/// Maximise or minimise a result over fields within bounds.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OptimizeFile {
    /// The result to maximise, as in `results` (`range@impact`).
    #[schemars(with = "Option<String>")]
    pub maximize: Option<Spanned<String>>,
    /// The result to minimise.
    #[schemars(with = "Option<String>")]
    pub minimize: Option<Spanned<String>>,
    /// The fields varied, each within its bounds: one by Brent's method, several by
    /// Nelder-Mead (argmin).
    pub over: Vec<BoundFile>,
    /// Convergence tolerance on the fields, in the unit of `min` (default 1e-6 of it).
    pub tolerance: Option<f64>,
    /// Most optimiser iterations per optimisation (about one evaluation each for Brent);
    /// default 200.
    pub max_evaluations: Option<u64>,
}

/// A field varied by the optimiser.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BoundFile {
    #[schemars(with = "OneOrMany")]
    pub set: Spanned<OneOrMany>,
    pub name: Option<String>,
    /// Lower bound with its unit (`10 deg`); the optimiser works in this unit.
    #[schemars(with = "String")]
    pub min: Spanned<Scalar>,
    /// Upper bound with its unit.
    #[schemars(with = "String")]
    pub max: Spanned<Scalar>,
}

/// A path or a list of paths.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum OneOrMany {
    One(String),
    Many(Vec<String>),
}

impl OneOrMany {
    pub fn items(&self) -> Vec<&str> {
        match self {
            OneOrMany::One(s) => vec![s.as_str()],
            OneOrMany::Many(v) => v.iter().map(String::as_str).collect(),
        }
    }
}

/// A scalar as YAML text: a string (`20 deg`, a file name) or a number (`1e-8`).
#[derive(Debug, Clone, PartialEq)]
pub struct Scalar {
    /// The value as YAML text, ready to be written into a file.
    pub yaml: String,
    /// The value as shown in a report.
    pub shown: String,
}

impl Scalar {
    pub fn text(s: &str) -> Self {
        Scalar {
            yaml: yaml_text(s),
            shown: s.to_string(),
        }
    }
    fn number(s: String) -> Self {
        Scalar {
            yaml: s.clone(),
            shown: s,
        }
    }
}

/// `s` as a YAML scalar: plain when that reads back as the same text, else double-quoted.
pub fn yaml_text(s: &str) -> String {
    let plain = !s.is_empty()
        && s.trim() == s
        && !s.contains([
            ':', '#', ',', '[', ']', '{', '}', '"', '\'', '\n', '\r', '\t',
        ])
        && !s.starts_with(['&', '*', '!', '|', '>', '%', '@', '`', '-', '?'])
        && s.parse::<f64>().is_err()
        && !matches!(s, "true" | "false" | "null" | "~");
    if plain {
        s.to_string()
    } else {
        serde_json::to_string(s).unwrap_or_else(|_| format!("\"{s}\""))
    }
}

struct ScalarVisitor;

impl<'de> Visitor<'de> for ScalarVisitor {
    type Value = Scalar;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a value: text with its unit (`20 deg`), a file name, or a number")
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Scalar, E> {
        Ok(Scalar::text(v))
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Scalar, E> {
        if v.is_finite() {
            Ok(Scalar::number(v.to_string()))
        } else {
            Err(E::custom(format!("{v} is not a finite number")))
        }
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Scalar, E> {
        Ok(Scalar::number(v.to_string()))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Scalar, E> {
        Ok(Scalar::number(v.to_string()))
    }
}

impl<'de> Deserialize<'de> for Scalar {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ScalarVisitor)
    }
}

/// An axis's values: a list, or a range written as text.
#[derive(Debug)]
pub enum Values {
    List(Vec<Scalar>),
    Range(String),
}

impl<'de> Deserialize<'de> for Values {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Values;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a list of values, or a range `<start>..<end> step <step>`")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Values, E> {
                Ok(Values::Range(v.to_string()))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Values, A::Error> {
                let mut out = Vec::new();
                while let Some(s) = seq.next_element::<Scalar>()? {
                    out.push(s);
                }
                Ok(Values::List(out))
            }
        }
        d.deserialize_any(V)
    }
}

/// Schema of [`Values`].
pub struct ValuesSchema;

impl JsonSchema for ValuesSchema {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "StudyValues".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "anyOf": [
                {"type": "array", "items": {"anyOf": [{"type": "string"}, {"type": "number"}]}},
                {"type": "string", "pattern": "^.+\\.\\..+ step .+$",
                 "description": "a range with units: '10 deg..80 deg step 1 deg'"}
            ]
        })
    }
}
