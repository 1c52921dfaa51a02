//! Checks on a study's results (`study.expect`): the optimiser's value of a field, a result
//! of one member or the best over the members, a Monte Carlo statistic, an elasticity. Each
//! is checked at load (the names it uses, the member it selects, the reference's dimension)
//! and judged from the study's own output files, so a merged study gets the same verdicts as
//! a single run. The verdicts are those of a scenario's checks ([`crate::validate::verdict`]).

use super::Study;
use crate::scenario::overrides::closest;
use crate::scenario::raw::study::{Best, ExpectFile, Statistic};
use crate::scenario::{Check, Diagnostic, Measure};
use crate::units::Dimension;
use crate::validate::{self, CheckResult};
use serde_saphyr::{Location, Spanned};
use std::collections::BTreeSet;
use std::path::Path;

/// What a study check reads.
#[derive(Debug, Clone, PartialEq)]
pub enum What {
    /// Result `j` of the study (`study.results[j]`).
    Result(usize),
    /// The optimiser's value of field `b` (`optimize.over[b]`).
    Optimum(usize),
    /// The elasticity of a sensitivity's result to a field, by their names.
    Elasticity { result: String, field: String },
}

/// A checked study check.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyCheck {
    /// Id, reference, tolerance, source; its measure says what it reads.
    pub check: Check,
    pub what: What,
    /// The member selected: (axis index, value index) for each axis named.
    pub member: Vec<(usize, usize)>,
    pub best: Option<Best>,
    pub statistic: Option<Statistic>,
    /// SI factor of the value as the study writes it (in the result's or bound's unit).
    pub factor: f64,
}

/// Where the problems of one check are reported.
struct Place<'a> {
    file: &'a Path,
    at: Location,
    path: String,
    errors: &'a mut Vec<Diagnostic>,
}

impl Place<'_> {
    fn error(&mut self, at: Option<Location>, field: &str, message: String) {
        let path = if field.is_empty() {
            self.path.clone()
        } else {
            format!("{}.{field}", self.path)
        };
        self.errors.push(super::diag(
            self.file,
            Some(at.unwrap_or(self.at)),
            &path,
            message,
        ));
    }
}

/// `; did you mean `x`?` when a candidate is close to `given`.
fn hint(given: &str, candidates: &[&str]) -> String {
    closest(given, candidates)
        .map(|c| format!("; did you mean `{c}`?"))
        .unwrap_or_default()
}

/// A name among `names`, or an error listing them.
fn find(given: &Spanned<String>, names: &[&str], what: &str) -> Result<usize, String> {
    let g = given.value.trim();
    names.iter().position(|n| *n == g).ok_or_else(|| {
        format!(
            "`{}` is not {what}; {}: {}{}",
            crate::text::bounded(&crate::text::escape_controls(g), 80),
            if names.len() == 1 {
                "it is"
            } else {
                "they are"
            },
            names
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", "),
            hint(g, names)
        )
    })
}

/// Check the `expect` list of a study; the checks that are right.
pub fn build(
    file: &Path,
    written: &[ExpectFile],
    study: &Study,
    errors: &mut Vec<Diagnostic>,
) -> Vec<StudyCheck> {
    let mut ids = BTreeSet::new();
    let mut out = Vec::new();
    for (k, e) in written.iter().enumerate() {
        let before = errors.len();
        let mut place = Place {
            file,
            at: e.id.referenced,
            path: format!("study.expect[{k}]"),
            errors,
        };
        if let Some(m) = crate::text::control_character(&e.id.value, "a check id") {
            place.error(None, "id", m);
        } else if !ids.insert(e.id.value.clone()) {
            place.error(
                None,
                "id",
                format!("check id '{}' is used twice", e.id.value),
            );
        }
        let checked = build_one(&mut place, e, study);
        if let Some(c) = checked.filter(|_| errors.len() == before) {
            out.push(c);
        }
    }
    out
}

/// What `e` reads, its dimension and the SI factor of the value as written.
fn what_of(place: &mut Place<'_>, e: &ExpectFile, study: &Study) -> Option<(What, Dimension, f64)> {
    let labels: Vec<&str> = study.results.iter().map(|r| r.label.as_str()).collect();
    match (&e.result, &e.optimum, &e.elasticity) {
        (Some(r), None, None) => match find(r, &labels, "a result of this study") {
            Ok(j) => {
                let spec = &study.results[j];
                Some((What::Result(j), spec.quantity.dimension(), spec.factor))
            }
            Err(m) => {
                place.error(Some(r.referenced), "result", m);
                None
            }
        },
        (None, Some(o), None) => {
            let Some(opt) = &study.optimize else {
                place.error(
                    Some(o.referenced),
                    "optimum",
                    "the study has no `optimize` block: there is no optimum to check".into(),
                );
                return None;
            };
            let names: Vec<&str> = opt.over.iter().map(|b| b.name.as_str()).collect();
            match find(o, &names, "a field the optimiser varies") {
                Ok(b) => {
                    let unit = &opt.over[b].unit;
                    let w = super::sweep::written(&format!("1 {unit}"))
                        .or_else(|_| super::sweep::written("1"))
                        .ok()?;
                    Some((What::Optimum(b), w.dimension, w.factor))
                }
                Err(m) => {
                    place.error(Some(o.referenced), "optimum", m);
                    None
                }
            }
        }
        (None, None, Some(el)) => {
            let Some(s) = &study.sensitivity else {
                place.error(
                    Some(el.result.referenced),
                    "elasticity",
                    "the study has no `sensitivity` block: there is no elasticity to check".into(),
                );
                return None;
            };
            let results: Vec<&str> = s.results.iter().map(|r| r.label.as_str()).collect();
            let fields: Vec<&str> = s.fields.iter().map(|f| f.name.as_str()).collect();
            let r = find(&el.result, &results, "a result of the sensitivity")
                .map_err(|m| place.error(Some(el.result.referenced), "elasticity.result", m));
            let f = find(&el.field, &fields, "a field of the sensitivity")
                .map_err(|m| place.error(Some(el.field.referenced), "elasticity.field", m));
            let (r, f) = (r.ok()?, f.ok()?);
            let what = What::Elasticity {
                result: results[r].to_string(),
                field: fields[f].to_string(),
            };
            Some((what, Dimension::default(), 1.0))
        }
        _ => {
            place.error(
                None,
                "",
                "give exactly one of `result`, `optimum` and `elasticity`".into(),
            );
            None
        }
    }
}

/// The member `e.member` selects: (axis, value) pairs, each value found on its axis by the
/// text written (or a file's stem).
fn member_of(place: &mut Place<'_>, e: &ExpectFile, study: &Study) -> Vec<(usize, usize)> {
    let names: Vec<&str> = study.axes.iter().map(|a| a.name.as_str()).collect();
    let mut out = Vec::new();
    for (name, value) in &e.member {
        let Some(a) = names.iter().position(|n| n == name) else {
            place.error(
                Some(value.referenced),
                &format!("member.{name}"),
                format!(
                    "the study has no axis `{name}`; axes: {}{}",
                    if names.is_empty() {
                        "none".to_string()
                    } else {
                        names.join(", ")
                    },
                    hint(name, &names)
                ),
            );
            continue;
        };
        let shown: Vec<&str> = study.axes[a]
            .values
            .iter()
            .map(|v| v.shown.as_str())
            .collect();
        let given = value.value.shown.trim();
        let found = shown
            .iter()
            .position(|v| *v == given)
            .or_else(|| shown.iter().position(|v| super::figure::short(v) == given));
        match found {
            Some(v) => out.push((a, v)),
            None => {
                let stems: Vec<&str> = shown.iter().map(|v| super::figure::short(v)).collect();
                place.error(
                    Some(value.referenced),
                    &format!("member.{name}"),
                    format!(
                        "`{}` is not a value of axis `{name}`; its values: {}{}",
                        crate::text::bounded(&crate::text::escape_controls(given), 80),
                        crate::text::bounded(&shown.join(", "), 400),
                        hint(given, &[shown.as_slice(), stems.as_slice()].concat())
                    ),
                );
            }
        }
    }
    out
}

/// How the members and statistics of `e` fit its study.
fn selection_fits(
    place: &mut Place<'_>,
    e: &ExpectFile,
    study: &Study,
    what: &What,
    member: &[(usize, usize)],
) {
    let mc = study.monte_carlo.is_some();
    if let What::Elasticity { .. } = what {
        if !e.member.is_empty() || e.best.is_some() || e.statistic.is_some() {
            place.error(
                None,
                "",
                "an elasticity is taken at the base scenario: give no `member`, `best` or `statistic`".into(),
            );
        }
        return;
    }
    if mc {
        if e.statistic.is_none() {
            place.error(
                None,
                "statistic",
                "a Monte Carlo's result is read as a statistic over its samples: give `statistic: mean` (or std, p5, p50, p95)".into(),
            );
        }
        if !e.member.is_empty() || e.best.is_some() {
            place.error(
                None,
                "",
                "a Monte Carlo's samples are not named: give `statistic`, not `member` or `best`"
                    .into(),
            );
        }
        return;
    }
    if e.statistic.is_some() {
        place.error(
            None,
            "statistic",
            "`statistic` applies to a Monte Carlo study only".into(),
        );
    }
    let unnamed: Vec<&str> = study
        .axes
        .iter()
        .enumerate()
        .filter(|(a, axis)| axis.values.len() > 1 && !member.iter().any(|m| m.0 == *a))
        .map(|(_, axis)| axis.name.as_str())
        .collect();
    if e.best.is_none() && !unnamed.is_empty() && e.member.len() == member.len() {
        place.error(
            None,
            "member",
            format!(
                "several members match: name a value of each varied axis in `member` (not named: {}), or take `best: max` or `best: min` over them",
                unnamed.join(", ")
            ),
        );
    }
}

fn build_one(place: &mut Place<'_>, e: &ExpectFile, study: &Study) -> Option<StudyCheck> {
    let (what, dimension, factor) = what_of(place, e, study)?;
    let member = if study.monte_carlo.is_none() {
        member_of(place, e, study)
    } else {
        Vec::new()
    };
    selection_fits(place, e, study, &what, &member);
    let (reference, tolerance) =
        crate::scenario::parse_reference(&e.reference.value, &e.tolerance.value, dimension);
    let reference = reference
        .map_err(|m| place.error(Some(e.reference.referenced), "reference", m))
        .ok();
    let tolerance = tolerance
        .map_err(|m| place.error(Some(e.tolerance.referenced), "tolerance", m))
        .ok();
    let ((si, unit, unit_factor), tolerance) = (reference?, tolerance?);
    Some(StudyCheck {
        check: Check {
            id: e.id.value.clone(),
            source: e.source.clone(),
            measure: Measure::Study(describe(study, &what, &member, e.best, e.statistic)),
            reference_si: si,
            unit,
            unit_factor,
            tolerance,
            erratum: e.erratum.clone(),
            note: e.note.clone(),
            relative_to: None,
        },
        what,
        member,
        best: e.best,
        statistic: e.statistic,
        factor,
    })
}

/// What a check reads, in words: `max over members of range@impact [ft]`,
/// `optimum:theta (configuration = config-a)`.
fn describe(
    study: &Study,
    what: &What,
    member: &[(usize, usize)],
    best: Option<Best>,
    statistic: Option<Statistic>,
) -> String {
    let mut text = match what {
        What::Result(j) => study.results[*j].label.clone(),
        What::Optimum(b) => study
            .optimize
            .as_ref()
            .map_or(String::new(), |o| format!("optimum:{}", o.over[*b].name)),
        What::Elasticity { result, field } => format!("elasticity of {result} to {field}"),
    };
    if let Some(s) = statistic {
        text = format!("{} of {text}", s.column());
    }
    if let Some(b) = best {
        text = format!(
            "{} over members of {text}",
            if b == Best::Max { "max" } else { "min" }
        );
    }
    if !member.is_empty() {
        let named: Vec<String> = member
            .iter()
            .map(|&(a, v)| {
                let axis = &study.axes[a];
                format!(
                    "{} = {}",
                    axis.name,
                    super::figure::short(&axis.values[v].shown)
                )
            })
            .collect();
        text = format!("{text} ({})", named.join(", "));
    }
    text
}

/// Judge every check of `study` on the output files in `dir` (`study.csv`,
/// `monte_carlo.csv`, `sensitivity.csv`).
pub fn judge(study: &Study, dir: &Path) -> std::io::Result<Vec<CheckResult>> {
    let from_rows = read_members(study, dir)?;
    study
        .expect
        .iter()
        .zip(from_rows)
        .map(|(c, row_value)| {
            let value = match (&c.what, c.statistic) {
                (What::Elasticity { result, field }, _) => elasticity(dir, result, field)?,
                (What::Result(j), Some(s)) => statistic(dir, &study.results[*j].label, s)?,
                _ => row_value,
            };
            let (computed, why) = match value {
                Read::Value(v, where_) => (Some(v * c.factor), where_),
                Read::Missing(why) => (None, Some(why)),
            };
            let (verdict, unjudged) = validate::verdict(&c.check, computed);
            Ok(CheckResult {
                check: c.check.clone(),
                computed_si: computed,
                verdict,
                note: unjudged.or(join_notes(why, c.check.note.clone())),
            })
        })
        .collect()
}

fn join_notes(a: Option<String>, b: Option<String>) -> Option<String> {
    match (a, b) {
        (Some(a), Some(b)) => Some(format!("{a}; {b}")),
        (a, b) => a.or(b),
    }
}

/// A value read from the outputs (with the member it came from, for a `best`), or why none.
#[derive(Debug, Clone)]
enum Read {
    Value(f64, Option<String>),
    Missing(String),
}

/// The column of `study.csv` a member-read check reads.
fn column_of(study: &Study, what: &What) -> Option<usize> {
    let first = 1 + match &study.monte_carlo {
        Some(mc) => mc.dispersions.len(),
        None => study.axes.len(),
    };
    let optimize = study.optimize.as_ref().map_or(0, |o| o.over.len() + 4);
    match what {
        What::Optimum(b) => Some(first + b),
        What::Result(j) => Some(first + optimize + j),
        What::Elasticity { .. } => None,
    }
}

/// Read `study.csv` once: for each check, its member's value or the best over its members.
fn read_members(study: &Study, dir: &Path) -> std::io::Result<Vec<Read>> {
    let mut reads: Vec<Read> = study
        .expect
        .iter()
        .map(|_| Read::Missing("no member matches".into()))
        .collect();
    let mut reader = csv::Reader::from_path(dir.join("study.csv"))?;
    let width = reader.headers()?.len();
    let status = width - 3;
    for record in reader.records() {
        let record = record?;
        let get = |c: usize| record.get(c).unwrap_or("");
        for (c, read) in study.expect.iter().zip(reads.iter_mut()) {
            let Some(col) = column_of(study, &c.what) else {
                continue;
            };
            let selected = c
                .member
                .iter()
                .all(|&(a, v)| get(1 + a) == study.axes[a].values[v].shown);
            if !selected {
                continue;
            }
            let member = match &study.monte_carlo {
                Some(_) => format!("member {}", get(0)),
                None => format!(
                    "member {} ({})",
                    get(0),
                    study
                        .axes
                        .iter()
                        .enumerate()
                        .map(|(a, axis)| format!(
                            "{} = {}",
                            axis.name,
                            super::figure::short(get(1 + a))
                        ))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            };
            let value = get(col).parse::<f64>().ok().filter(|v| v.is_finite());
            *read = match (value, c.best, &*read) {
                (Some(v), Some(best), Read::Value(old, _)) => {
                    let better = if best == Best::Max {
                        v > *old
                    } else {
                        v < *old
                    };
                    if better {
                        Read::Value(v, Some(member.clone()))
                    } else {
                        continue;
                    }
                }
                (Some(v), Some(_), Read::Missing(_)) => Read::Value(v, Some(member.clone())),
                (Some(v), None, _) => Read::Value(v, None),
                (None, Some(_), Read::Value(..)) => continue,
                (None, _, _) => Read::Missing(format!(
                    "{member} gives no value (status {}{})",
                    get(status),
                    if get(status + 1).is_empty() {
                        String::new()
                    } else {
                        format!(": {}", get(status + 1))
                    }
                )),
            };
        }
    }
    Ok(reads)
}

/// A statistic of result `label` from `monte_carlo.csv`.
fn statistic(dir: &Path, label: &str, s: Statistic) -> std::io::Result<Read> {
    let mut reader = csv::Reader::from_path(dir.join("monte_carlo.csv"))?;
    let header = reader.headers()?.clone();
    let col = header.iter().position(|h| h == s.column());
    for record in reader.records() {
        let record = record?;
        if record.get(0) == Some(label) {
            let v = col
                .and_then(|c| record.get(c))
                .and_then(|t| t.parse::<f64>().ok());
            return Ok(match v.filter(|v| v.is_finite()) {
                Some(v) => Read::Value(v, None),
                None => Read::Missing(format!("no sample gave a {} of {label}", s.column())),
            });
        }
    }
    Ok(Read::Missing(format!(
        "monte_carlo.csv has no row for {label}"
    )))
}

/// The elasticity of `result` to `field` from `sensitivity.csv`.
fn elasticity(dir: &Path, result: &str, field: &str) -> std::io::Result<Read> {
    let mut reader = csv::Reader::from_path(dir.join("sensitivity.csv"))?;
    for record in reader.records() {
        let record = record?;
        if record.get(0) == Some(result) && record.get(2) == Some(field) {
            let v = record.get(5).and_then(|t| t.parse::<f64>().ok());
            return Ok(match v.filter(|v| v.is_finite()) {
                Some(v) => Read::Value(v, None),
                None => Read::Missing(format!(
                    "no elasticity: {}",
                    record.get(9).unwrap_or("the perturbed runs gave no value")
                )),
            });
        }
    }
    Ok(Read::Missing(format!(
        "sensitivity.csv has no elasticity of {result} to {field}"
    )))
}
