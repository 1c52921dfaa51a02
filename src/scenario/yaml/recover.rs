//! Recovery from one reading error, so that the reading goes on to the next: an edit of the
//! text that sets the failing entry aside or writes a placeholder of the right type over the
//! failing value. An edit is kept only when a reading of the edited text gets past it with no
//! error the edit itself caused (see [`accepted`]), so recovery never invents a problem.
//!
//! What each kind of error is recovered by:
//! - a quantity that cannot be read: a quantity of its kind (the message's example, else the
//!   written number in an SI unit);
//! - an unknown key: the name it was probably meant as (`did you mean`), else the entry set
//!   aside; a key given twice: the second entry set aside;
//! - an unknown name of a choice (`guidance: verticle`): the suggested name, else the entry
//!   set aside (an optional field), else another of the names;
//! - a value of the wrong type (a list where a map belongs, text where a number belongs):
//!   the entry set aside (an optional field), else `{}`, `[]`, `0` or `x` in its place;
//! - a missing required field: the list item it belongs to set aside (later items' indices
//!   in field paths are mapped back);
//! - anything else (a syntax error): no recovery, the reading stops.

use super::extent::{Lines, Place, Span};
use super::{Failure, parse_once};
use serde::de::{DeserializeOwned, IgnoredAny};

/// A placeholder written over a value: at 1-based `line`, from 1-based `column`, `delta`
/// characters longer than what it replaced (an entry set aside is blanked with spaces, so
/// its delta is 0).
pub(super) struct Placeholder {
    pub line: u64,
    pub column: u64,
    pub delta: i64,
}

/// An edit that lets the reading go on: the new text, where columns moved, and the list
/// item set aside (its list's field path and index), if any.
pub(super) struct Edit {
    pub text: String,
    pub placeholder: Placeholder,
    pub removed_item: Option<(String, usize)>,
    /// The edit set aside a key no file has: the file means what it did.
    pub keeps_meaning: bool,
    /// The map (its field path) and the names whose absence (a missing field) or second
    /// entry (a key given twice) found later in it is the edit's doing, not the file's.
    pub caused: Option<(String, Vec<String>)>,
}

/// Whether `failure` is a missing field or a key given twice that an edit `caused`.
pub(super) fn caused_by(failure: &Failure, caused: &(String, Vec<String>)) -> bool {
    let (map, names) = caused;
    failure.path == *map && names_one(&failure.message, names)
}

/// Whether `message` says that one of `names` is missing, or given twice.
fn names_one(message: &str, names: &[String]) -> bool {
    names.iter().any(|n| {
        message == format!("missing field `{n}`") || message == format!("key '{n}' is given twice")
    })
}

/// Characters of re-reading that recovery may spend on one file: enough for thousands of
/// tries on a hand-written scenario of a few kilobytes, and a bound that keeps a hostile file
/// linear (every try reads the whole text).
pub(super) const MAX_RECOVERY_WORK: usize = 16 * 1024 * 1024;

/// The re-reading left to recovery on one file, bytes.
pub(super) struct Work {
    pub left: usize,
}

impl Work {
    /// Whether a reading of `text` may still be spent, and spend it.
    fn spend(&mut self, text: &str) -> bool {
        let ok = self.left >= text.len();
        self.left = self.left.saturating_sub(text.len());
        ok
    }
}

/// What kind of error a reading failed with, by its message.
enum Kind {
    Quantity(Option<String>),
    UnknownKey(Option<String>),
    Duplicate,
    UnknownVariant(Option<String>, Vec<String>),
    MissingField,
    WrongType,
    Other,
}

/// The kind of the error with (translated) `message`. The messages naming a key or a choice
/// come first: they may list names such as `unit` that the units' messages are told by.
fn kind_of(message: &str) -> Kind {
    if message.starts_with("unknown field `") {
        return Kind::UnknownKey(quoted_after(message, "did you mean `", '`'));
    }
    if let Some(rest) = message.strip_prefix("unknown variant `") {
        let suggestion = quoted_after(message, "did you mean `", '`');
        let names = rest.split("; did you mean").next().unwrap_or(rest);
        let expected = names
            .split('`')
            .skip(2)
            .step_by(2)
            .map(String::from)
            .collect();
        return Kind::UnknownVariant(suggestion, expected);
    }
    if message.starts_with("missing field `") {
        return Kind::MissingField;
    }
    if message.ends_with("is given twice") {
        return Kind::Duplicate;
    }
    let is_quantity = [
        "unit",
        "does not start with a number",
        "is not a finite number",
        "e.g. '",
    ]
    .iter()
    .any(|m| message.contains(m));
    if is_quantity {
        return Kind::Quantity(quoted_after(message, "e.g. '", '\''));
    }
    if message.contains("is more than a full turn") {
        return Kind::Quantity(Some("0 deg".into()));
    }
    let wrong_type = [
        "invalid type:",
        "invalid value:",
        "expected a ",
        "invalid boolean",
        "invalid floating point",
        "expected string scalar",
    ];
    // `expected a ...` also covers the translated messages (`expected a list here`,
    // `expected a number here`, `expected a choice here`).
    if wrong_type.iter().any(|w| message.starts_with(w)) {
        return Kind::WrongType;
    }
    Kind::Other
}

/// The text after `start` up to `end` in `message` (`e.g. '35 ft'` -> `35 ft`).
fn quoted_after(message: &str, start: &str, end: char) -> Option<String> {
    let rest = &message[message.find(start)? + start.len()..];
    Some(rest[..rest.find(end)?].to_string())
}

/// One edit to try: write `with` over `span` (`None`: blank it), setting aside the list item
/// `item`. An error within `guard` (the span, or for a renamed key its whole entry) after
/// the edit is the edit's doing, and so is a missing field or a key given twice among the
/// `names` (the entry set aside, or the name a misspelt key was given). `keeps_meaning`: the
/// file reads as written but for a key no file has (the edit set it aside), so its semantic
/// problems are still its own.
struct Candidate {
    span: Span,
    guard: Span,
    with: Option<String>,
    names: Vec<String>,
    item: Option<(String, usize)>,
    keeps_meaning: bool,
}

impl Candidate {
    fn replace(span: Span, with: impl Into<String>) -> Self {
        Candidate {
            span,
            guard: span,
            with: Some(with.into()),
            names: Vec::new(),
            item: None,
            keeps_meaning: false,
        }
    }

    /// How many characters longer the edit makes the span's first line.
    fn delta(&self, lines: &Lines) -> i64 {
        let Span { start, end } = self.span;
        let replaced = if end.line == start.line {
            end.column.saturating_sub(start.column)
        } else {
            lines.rows[start.line].len().saturating_sub(start.column)
        };
        let written = self.with.as_ref().map_or(replaced, |w| w.chars().count());
        written as i64 - replaced as i64
    }
}

/// An edit of `text` (read as a `T`, failing with `failure`) that gets past the failure,
/// within the `work` left; `None` when none does.
pub(super) fn recover<T: DeserializeOwned>(
    text: &str,
    failure: &Failure,
    work: &mut Work,
) -> Option<Edit> {
    let location = failure.location?;
    let at = Place {
        line: usize::try_from(location.line()).ok()?.checked_sub(1)?,
        column: usize::try_from(location.column()).ok()?.checked_sub(1)?,
    };
    let lines = Lines::new(text);
    lines.rows.get(at.line)?.get(at.column)?;
    let mut syntax = None;
    for candidate in candidates(&lines, at, failure) {
        let patched = apply(&lines, &candidate);
        if !work.spend(&patched) {
            return None;
        }
        if accepted::<T>(&lines, text, &patched, &candidate, &mut syntax, work) {
            return Some(edit_of(patched, &lines, candidate, &failure.path));
        }
    }
    None
}

/// The place an error was reported at, seen as an entry: the key named by the field path's
/// last step, and the value (the error is at one or the other).
struct Target<'a> {
    lines: &'a Lines,
    at: Place,
    name: Option<&'a str>,
    key: Option<Place>,
    value: Option<Place>,
}

impl<'a> Target<'a> {
    fn new(lines: &'a Lines, at: Place, path: &'a str) -> Self {
        let name = path.rsplit('.').next().filter(|n| !n.ends_with(']'));
        let keyed_here = name.is_some_and(|n| lines.is_key(at) && text_at(lines, at) == n);
        let (key, value) = if keyed_here {
            (Some(at), lines.value_of(at))
        } else {
            (name.and_then(|n| lines.key_of(at, n)), Some(at))
        };
        Target {
            lines,
            at,
            name,
            key,
            value,
        }
    }

    /// The entry set aside, unless it is alone in its map; `also` is a name whose absence
    /// would be the edit's doing too.
    fn set_aside(&self, also: Option<&String>) -> Option<Candidate> {
        let entry = self.key.and_then(|k| self.lines.entry(k));
        let names = self.name.map(String::from).into_iter().chain(also.cloned());
        entry
            .filter(|e| self.lines.has_sibling(*e))
            .map(|span| Candidate {
                names: names.collect(),
                with: None,
                ..Candidate::replace(span, "")
            })
    }

    /// Each of `with` written over the value.
    fn over_value(&self, with: &[String]) -> Vec<Candidate> {
        let Some(span) = self.value.map(|v| self.lines.node(v)) else {
            return Vec::new();
        };
        with.iter()
            .map(|w| Candidate::replace(span, w.clone()))
            .collect()
    }

    /// The key renamed as suggested (its entry must then read), else set aside.
    fn unknown_key(&self, suggestion: Option<String>) -> Vec<Candidate> {
        let scalar = self.lines.scalar_span(self.at);
        let renamed = suggestion.as_ref().map(|s| Candidate {
            names: vec![s.clone()],
            guard: self.lines.entry(self.at).unwrap_or(scalar),
            ..Candidate::replace(scalar, s.clone())
        });
        let unmeant = self.set_aside(suggestion.as_ref()).map(|c| Candidate {
            keeps_meaning: suggestion.is_none(),
            ..c
        });
        renamed.into_iter().chain(unmeant).collect()
    }

    /// The suggested name of a choice (its entry must then read), else the entry set aside,
    /// else each of the `expected` names.
    fn unknown_variant(&self, suggestion: Option<String>, expected: Vec<String>) -> Vec<Candidate> {
        let Some(variant) = self.value.map(|v| variant_place(self.lines, v)) else {
            return Vec::new();
        };
        let scalar = self.lines.scalar_span(variant);
        let named = suggestion.map(|s| Candidate {
            guard: self.lines.entry(variant).unwrap_or(scalar),
            ..Candidate::replace(scalar, s)
        });
        let others = expected.into_iter().map(|e| Candidate::replace(scalar, e));
        named
            .into_iter()
            .chain(self.set_aside(None))
            .chain(others)
            .collect()
    }
}

/// The edits to try for `failure` at `at`, best first.
fn candidates(lines: &Lines, at: Place, failure: &Failure) -> Vec<Candidate> {
    let target = Target::new(lines, at, &failure.path);
    match kind_of(&failure.message) {
        Kind::Quantity(example) => {
            target.over_value(&quantity_placeholders(lines, target.value, example))
        }
        Kind::UnknownKey(suggestion) => target.unknown_key(suggestion),
        Kind::UnknownVariant(suggestion, expected) => target.unknown_variant(suggestion, expected),
        Kind::WrongType => {
            let with = ["{}", "[]", "0", "x"].map(String::from);
            let set_aside = target.set_aside(None);
            set_aside
                .into_iter()
                .chain(target.over_value(&with))
                .collect()
        }
        Kind::Duplicate => {
            let entry = lines.entry(at).filter(|e| lines.has_sibling(*e));
            let blank = |span| Candidate {
                with: None,
                ..Candidate::replace(span, "")
            };
            entry.map(blank).into_iter().collect()
        }
        Kind::MissingField => list_item(lines, at, &failure.path).into_iter().collect(),
        Kind::Other => Vec::new(),
    }
}

/// The set-aside of the list item at field `path` (`phases[1]`) whose map starts at `at`.
fn list_item(lines: &Lines, at: Place, path: &str) -> Option<Candidate> {
    let (list, index) = path.strip_suffix(']')?.rsplit_once('[')?;
    let index: usize = index.parse().ok()?;
    let span = lines.list_item(at)?;
    Some(Candidate {
        span,
        guard: span,
        with: None,
        names: Vec::new(),
        item: Some((list.to_string(), index)),
        keeps_meaning: false,
    })
}

/// Where the name of a choice written at `value` is: the value itself, or the first key of
/// a map (`{ constant_incidenc: 3 deg }`).
fn variant_place(lines: &Lines, value: Place) -> Place {
    let row = &lines.rows[value.line];
    if row.get(value.column) == Some(&'{') {
        let k = (value.column + 1..row.len()).find(|&k| row[k] != ' ');
        return Place {
            column: k.unwrap_or(value.column),
            ..value
        };
    }
    value
}

/// The scalar's text at `at` (a key's name, unquoted).
fn text_at(lines: &Lines, at: Place) -> String {
    let span = lines.scalar_span(at);
    let row = &lines.rows[at.line];
    let end = if span.end.line == at.line {
        span.end.column
    } else {
        row.len()
    };
    row[at.column..end.min(row.len())]
        .iter()
        .collect::<String>()
        .trim_matches(['\'', '"'])
        .to_string()
}

/// Quantities to try over an unreadable one at `value`: the message's example, then the
/// written number in an SI unit of each kind.
fn quantity_placeholders(
    lines: &Lines,
    value: Option<Place>,
    example: Option<String>,
) -> Vec<String> {
    let number = value.map_or_else(|| "1".to_string(), |v| leading_number(&text_at(lines, v)));
    let units = [
        "m", "s", "kg", "N", "Pa", "m^2", "kg/s", "m/s", "m/s^2", "deg", "N s",
    ];
    example
        .into_iter()
        .chain(units.iter().map(|u| format!("{number} {u}")))
        .collect()
}

/// The number a scalar starts with (`35` of `35 furlong`, `2.5` of `2.5ft`), or `1`.
fn leading_number(scalar: &str) -> String {
    let candidate: String = scalar
        .chars()
        .take_while(|c| c.is_ascii_digit() || "+-.eE".contains(*c))
        .collect();
    (0..=candidate.len())
        .rev()
        .map(|k| &candidate[..k])
        .find(|n| n.parse::<f64>().is_ok_and(f64::is_finite))
        .unwrap_or("1")
        .to_string()
}

/// The text with `candidate` applied: its text over the span's start, the rest of the span
/// blanked with spaces (lines are kept, so line numbers do not move).
fn apply(lines: &Lines, candidate: &Candidate) -> String {
    let Span { start, end } = candidate.span;
    let mut rows: Vec<String> = Vec::with_capacity(lines.rows.len());
    for (k, row) in lines.rows.iter().enumerate() {
        if k < start.line || k > end.line {
            rows.push(row.iter().collect());
            continue;
        }
        let from = if k == start.line {
            start.column.min(row.len())
        } else {
            0
        };
        let to = if k == end.line {
            end.column.min(row.len())
        } else {
            row.len()
        };
        let head: String = row[..from].iter().collect();
        let tail: String = row[to.max(from)..].iter().collect();
        let middle = match (&candidate.with, k == start.line) {
            (Some(with), true) => with.clone(),
            (Some(_), false) => " ".repeat(to.saturating_sub(from)),
            (None, _) => " ".repeat(to.saturating_sub(from)),
        };
        rows.push(format!("{head}{middle}{tail}"));
    }
    rows.join("\n")
}

/// The edit made by `candidate`, with the placeholder's column shift.
fn edit_of(text: String, lines: &Lines, candidate: Candidate, path: &str) -> Edit {
    let start = candidate.span.start;
    let map = match path.rsplit_once('.') {
        Some((map, _)) => map.to_string(),
        None if path.ends_with(']') => path.to_string(),
        None => String::new(),
    };
    let caused = (!candidate.names.is_empty()).then(|| (map, candidate.names.clone()));
    Edit {
        caused,
        text,
        placeholder: Placeholder {
            line: start.line as u64 + 1,
            column: start.column as u64 + 1,
            delta: candidate.delta(lines),
        },
        removed_item: candidate.item,
        keeps_meaning: candidate.keeps_meaning,
    }
}

/// Whether the edited text `patched` reads past the edit: it reads, or its first error lies
/// at or after the edited span's end (a later problem of the file), or before the span is a
/// missing field other than the one set aside (its map's problem, found when the map ends);
/// and the error is not a syntax error the edit made (one the text before the edit had not
/// at that line).
fn accepted<T: DeserializeOwned>(
    lines: &Lines,
    text: &str,
    patched: &str,
    candidate: &Candidate,
    syntax: &mut Option<Option<(u64, String)>>,
    work: &mut Work,
) -> bool {
    let Err(failure) = parse_once::<T>(patched) else {
        return true;
    };
    let Some(location) = failure.location else {
        return false;
    };
    let place = Place {
        line: location.line().saturating_sub(1) as usize,
        column: location.column().saturating_sub(1) as usize,
    };
    let start = candidate.span.start;
    let mut end = candidate.guard.end;
    if end.line == start.line {
        end.column = end
            .column
            .saturating_add_signed(candidate.delta(lines) as isize);
    }
    if names_one(&failure.message, &candidate.names) {
        return false;
    }
    let missing = failure.message.starts_with("missing field `");
    if !(place >= end || (place < start && missing)) {
        return false;
    }
    if !work.spend(patched) {
        return false;
    }
    let place_of = |f: &Failure| f.location.map(|l| (l.line(), l.column()));
    match parse_once::<IgnoredAny>(patched) {
        Ok(_) => true,
        Err(s) if s.message != failure.message || place_of(&s) != place_of(&failure) => true,
        Err(_) => {
            if !work.spend(text) {
                return false;
            }
            let before = syntax.get_or_insert_with(|| {
                parse_once::<IgnoredAny>(text)
                    .err()
                    .map(|f| (f.location.map_or(0, |l| l.line()), f.message))
            });
            before.as_ref() == Some(&(location.line(), failure.message))
        }
    }
}
